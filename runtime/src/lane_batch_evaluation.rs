//! The zone blend of [`crate::zone_blend_evaluation`] evaluated for [`LANES`] rays at once,
//! in structure-of-arrays form: every step (normalization, powers, monomials, terms, blend)
//! runs over a fixed-size array of lanes, which the compiler turns into SIMD instructions.
//!
//! Every lane performs exactly the operations of [`evaluate_zone_blend`] for its ray, in
//! the same order, with no fused multiply-adds, so the results are bit for bit those of the
//! one-ray evaluator (tested), on every CPU (portable, or compiled for AVX2 where the CPU has
//! it). This is the `f64` reference's packet path, and the `f32` path of CPUs without AVX2
//! and FMA; on those that have them, `f32` grids take [`crate::fused_grid_evaluation`].
//!
//! The result depends only on the inputs, never on the thread count. What packets change is
//! the cost: the per-ray bookkeeping (term and monomial indices, bounds checks, loop
//! control) is paid once per [`LANES`] rays.
//!
//! [`evaluate_zone_blend`]: crate::zone_blend_evaluation::evaluate_zone_blend

use flarefit_schemas::coefficient_table::{MAX_MONOMIAL_EXPONENT, OUTPUT_COUNT};

use crate::flare_table::GhostStructure;
use crate::scalar::EvalScalar;
use crate::zone_blend_evaluation::{
    is_cubic_blend, is_cubic_output, normalized_point, trusted_weight, zone_trust, ZoneTerm,
};

/// Rays evaluated together: 8 f32 fill an AVX register, 8 f64 two.
pub const LANES: usize = 8;

/// Powers kept per input: exponents 0 to the format's largest.
const POWER_SLOTS: usize = MAX_MONOMIAL_EXPONENT as usize + 1;

/// One value per lane.
type Lanes<S> = [S; LANES];

/// Reusable storage of the lane evaluator: input powers and monomial values per lane.
#[derive(Debug, Clone)]
pub struct LaneScratch<S> {
    powers: [[Lanes<S>; POWER_SLOTS]; 4],
    monomial_values: Vec<Lanes<S>>,
}

impl<S: EvalScalar> Default for LaneScratch<S> {
    fn default() -> Self {
        LaneScratch {
            powers: [[[S::ONE; LANES]; POWER_SLOTS]; 4],
            monomial_values: Vec::new(),
        }
    }
}

/// The blended outputs of the rays entering at `x_mm[i], y_mm[i]` (entrance plane, mm,
/// azimuth-0 lens frame), written to `out[i]`, for every `i` below `x_mm.len()`, without
/// fused multiply-adds: bit for bit the one-ray evaluator's results (compiled for AVX2 where
/// the CPU has it). The three slices must have the same length (shorter ones bound the rays
/// evaluated).
pub fn evaluate_zone_blend_lanes_unfused<S: EvalScalar>(
    structure: &GhostStructure,
    terms: &[ZoneTerm<S>],
    x_mm: &[S],
    y_mm: &[S],
    out: &mut [[S; OUTPUT_COUNT]],
    scratch: &mut LaneScratch<S>,
) {
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") {
        // SAFETY: the running CPU has AVX2, checked on the line above.
        unsafe { evaluate_lanes_with_avx2(structure, terms, x_mm, y_mm, out, scratch) };
        return;
    }
    evaluate_lanes_portable::<S>(structure, terms, x_mm, y_mm, out, scratch);
}

/// [`evaluate_lanes_portable`] compiled for AVX2: 8 f32 or 4 f64 per instruction instead of
/// SSE2's 4 or 2. No FMA is enabled, so every lane computes the same bits as the portable
/// build and the one-ray evaluator.
///
/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn evaluate_lanes_with_avx2<S: EvalScalar>(
    structure: &GhostStructure,
    terms: &[ZoneTerm<S>],
    x_mm: &[S],
    y_mm: &[S],
    out: &mut [[S; OUTPUT_COUNT]],
    scratch: &mut LaneScratch<S>,
) {
    evaluate_lanes_portable::<S>(structure, terms, x_mm, y_mm, out, scratch);
}

/// The lane evaluator for any CPU (inlined into the AVX2 build above).
#[inline(always)]
fn evaluate_lanes_portable<S: EvalScalar>(
    structure: &GhostStructure,
    terms: &[ZoneTerm<S>],
    x_mm: &[S],
    y_mm: &[S],
    out: &mut [[S; OUTPUT_COUNT]],
    scratch: &mut LaneScratch<S>,
) {
    let count = x_mm.len().min(y_mm.len()).min(out.len());
    let mut start = 0;
    while start < count {
        let end = (start + LANES).min(count);
        let mut x = [S::ZERO; LANES];
        let mut y = [S::ZERO; LANES];
        for lane in 0..LANES {
            // Lanes past the end repeat the last ray; their results are dropped.
            let ray = (start + lane).min(end - 1);
            x[lane] = x_mm[ray];
            y[lane] = y_mm[ray];
        }
        let blended = blend_one_packet::<S>(structure, terms, x, y, scratch);
        for (lane, slot) in out[start..end].iter_mut().enumerate() {
            for (output, value) in slot.iter_mut().enumerate() {
                *value = blended[output][lane];
            }
        }
        start = end;
    }
}

/// Σ_k (λ_k + s · (w_k − λ_k)) · f_k(N_k(p)) for one packet of [`LANES`] entrance points,
/// per output and lane (the cubic weights for the sensor position only), with each lane's
/// trust s in the blend's zones ([`crate::zone_blend_evaluation`]).
#[inline(always)]
fn blend_one_packet<S: EvalScalar>(
    structure: &GhostStructure,
    terms: &[ZoneTerm<S>],
    x_mm: Lanes<S>,
    y_mm: Lanes<S>,
    scratch: &mut LaneScratch<S>,
) -> [Lanes<S>; OUTPUT_COUNT] {
    // A blend names four zones at most; were there more, the rest would be evaluated again.
    let mut per_zone = [[[S::ZERO; LANES]; OUTPUT_COUNT]; 4];
    let mut trust = [S::ONE; LANES];
    let cubic = is_cubic_blend(terms);
    for (index, term) in terms.iter().enumerate() {
        let (outputs, points) = zone_outputs_of_packet(structure, term, &x_mm, &y_mm, scratch);
        if cubic {
            for (lane, lane_trust) in trust.iter_mut().enumerate() {
                let this_zone = zone_trust(
                    term,
                    cubic,
                    points[lane],
                    &std::array::from_fn(|o| outputs[o][lane]),
                );
                if this_zone < *lane_trust {
                    *lane_trust = this_zone;
                }
            }
        }
        if let Some(slot) = per_zone.get_mut(index) {
            *slot = outputs;
        }
    }
    let mut blended = [[S::ZERO; LANES]; OUTPUT_COUNT];
    for (index, term) in terms.iter().enumerate() {
        let outputs = match per_zone.get(index) {
            Some(&outputs) => outputs,
            None => zone_outputs_of_packet(structure, term, &x_mm, &y_mm, scratch).0,
        };
        let weights: Lanes<S> = std::array::from_fn(|lane| trusted_weight(term, trust[lane]));
        for (output, (sum, value)) in blended.iter_mut().zip(&outputs).enumerate() {
            if is_cubic_output(output) {
                for lane in 0..LANES {
                    sum[lane] = sum[lane] + weights[lane] * value[lane];
                }
            } else {
                for lane in 0..LANES {
                    sum[lane] = sum[lane] + term.fallback_weight * value[lane];
                }
            }
        }
    }
    blended
}

/// One zone's own outputs at one packet of entrance points, in its normalization, and each
/// lane's normalized point.
#[inline(always)]
fn zone_outputs_of_packet<S: EvalScalar>(
    structure: &GhostStructure,
    term: &ZoneTerm<S>,
    x_mm: &Lanes<S>,
    y_mm: &Lanes<S>,
    scratch: &mut LaneScratch<S>,
) -> ([Lanes<S>; OUTPUT_COUNT], [[S; 2]; LANES]) {
    // The zone's normalized coordinates, and the inputs (x_p, y_p, r_p, 1 − r_p).
    let mut inputs = [[S::ZERO; LANES]; 4];
    let mut points = [[S::ZERO; 2]; LANES];
    for lane in 0..LANES {
        let [x_p, y_p] = normalized_point(term, [x_mm[lane], y_mm[lane]]);
        points[lane] = [x_p, y_p];
        let r_p = (x_p * x_p + y_p * y_p).sqrt();
        inputs[0][lane] = x_p;
        inputs[1][lane] = y_p;
        inputs[2][lane] = r_p;
        inputs[3][lane] = S::ONE - r_p;
    }
    (
        outputs_of_packet::<S>(structure, &term.coefficients, &inputs, scratch),
        points,
    )
}

/// One zone's outputs at one packet of inputs: powers once per input, each distinct
/// monomial once (from its non-zero powers only), then every output's terms in storage
/// order.
#[inline(always)]
fn outputs_of_packet<S: EvalScalar>(
    structure: &GhostStructure,
    coefficients: &[S],
    inputs: &[Lanes<S>; 4],
    scratch: &mut LaneScratch<S>,
) -> [Lanes<S>; OUTPUT_COUNT] {
    for (input, powers) in scratch.powers.iter_mut().enumerate() {
        powers[0] = [S::ONE; LANES];
        for exponent in 1..=structure.max_exponents[input] as usize {
            let below = powers[exponent - 1];
            for lane in 0..LANES {
                powers[exponent][lane] = below[lane] * inputs[input][lane];
            }
        }
    }
    let powers = &scratch.powers;
    scratch.monomial_values.clear();
    scratch
        .monomial_values
        .extend(structure.monomials.iter().map(|exponents| {
            // x⁰ = 1 factors are skipped: multiplying by 1 is exact, so the product of the
            // others, in the same order, has the bits of the four-factor product.
            let mut value = [S::ONE; LANES];
            let mut factors = exponents
                .iter()
                .enumerate()
                .filter(|(_, &exponent)| exponent > 0)
                .map(|(input, &exponent)| &powers[input][exponent as usize]);
            if let Some(first) = factors.next() {
                value = *first;
            }
            for factor in factors {
                for lane in 0..LANES {
                    value[lane] = value[lane] * factor[lane];
                }
            }
            value
        }));
    let mut outputs = [[S::ZERO; LANES]; OUTPUT_COUNT];
    for (output, value) in outputs.iter_mut().enumerate() {
        let terms = structure.output_term_starts[output]..structure.output_term_starts[output + 1];
        for term in terms {
            let (Some(&coefficient), Some(monomial)) = (
                coefficients.get(term),
                structure
                    .term_monomials
                    .get(term)
                    .and_then(|&m| scratch.monomial_values.get(m as usize)),
            ) else {
                continue;
            };
            for lane in 0..LANES {
                value[lane] = value[lane] + coefficient * monomial[lane];
            }
        }
    }
    outputs
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::monomial_evaluation::EvaluationScratch;
    use crate::test_tables::ghost_table_with_moving_domains;
    use crate::zone_blend_evaluation::{evaluate_zone_blend, zone_terms};
    use crate::zone_interpolation::{zone_weights, InterpolationMode};

    /// Checks the lane evaluator against the one-ray evaluator, bit for bit, for `rays`
    /// entrance points spread over and beyond the domains, at angle `zone_position`.
    fn check_bit_identical<S: EvalScalar + std::fmt::Debug>(rays: usize, zone_position: f64) {
        let ghost = ghost_table_with_moving_domains();
        let structure = GhostStructure::of(&ghost);
        let angles: Vec<f32> = vec![0.0, 1.0, 2.0];
        for mode in [InterpolationMode::Linear, InterpolationMode::CatmullRom] {
            let weights = zone_weights(&angles, zone_position, mode);
            let mut terms = Vec::new();
            zone_terms::<S>(&ghost, &weights, 0, &mut terms);
            let x: Vec<S> = (0..rays)
                .map(|i| S::from_f64(-4.0 + 8.0 * i as f64 / rays.max(1) as f64))
                .collect();
            let y: Vec<S> = (0..rays)
                .map(|i| S::from_f64(3.0 - 0.37 * (i % 7) as f64))
                .collect();
            let mut lanes = vec![[S::ZERO; OUTPUT_COUNT]; rays];
            evaluate_zone_blend_lanes_unfused(
                &structure,
                &terms,
                &x,
                &y,
                &mut lanes,
                &mut LaneScratch::default(),
            );
            let mut scratch = EvaluationScratch::default();
            for ray in 0..rays {
                let one = evaluate_zone_blend(&structure, &terms, [x[ray], y[ray]], &mut scratch);
                for output in 0..OUTPUT_COUNT {
                    assert!(
                        one[output].to_f64().to_bits() == lanes[ray][output].to_f64().to_bits(),
                        "{mode:?}, {rays} rays, ray {ray}, output {output}: {:?} vs {:?}",
                        one[output],
                        lanes[ray][output]
                    );
                }
            }
        }
    }

    #[test]
    fn lanes_match_the_one_ray_evaluator_bit_for_bit() {
        for rays in [0, 1, 7, 8, 9, 23, 64] {
            for position in [0.0, 0.4, 1.0, 1.75] {
                check_bit_identical::<f32>(rays, position);
                check_bit_identical::<f64>(rays, position);
            }
        }
    }

    /// The portable build gives the unfused dispatched build's bits (AVX2 where the CPU
    /// has it).
    #[test]
    fn the_portable_and_the_unfused_dispatched_builds_agree_bit_for_bit() {
        let ghost = ghost_table_with_moving_domains();
        let structure = GhostStructure::of(&ghost);
        let mut terms = Vec::new();
        zone_terms::<f32>(
            &ghost,
            &zone_weights(&[0.0, 1.0, 2.0], 1.3, InterpolationMode::CatmullRom),
            0,
            &mut terms,
        );
        let x: Vec<f32> = (0..37).map(|i| -3.0 + 0.17 * i as f32).collect();
        let y: Vec<f32> = (0..37).map(|i| 2.5 - 0.11 * i as f32).collect();
        let mut dispatched = vec![[0.0f32; OUTPUT_COUNT]; 37];
        let mut portable = vec![[0.0f32; OUTPUT_COUNT]; 37];
        let mut scratch = LaneScratch::default();
        evaluate_zone_blend_lanes_unfused(
            &structure,
            &terms,
            &x,
            &y,
            &mut dispatched,
            &mut scratch,
        );
        evaluate_lanes_portable::<f32>(&structure, &terms, &x, &y, &mut portable, &mut scratch);
        for (d, p) in dispatched.iter().zip(&portable) {
            assert_eq!(d.map(f32::to_bits), p.map(f32::to_bits));
        }
    }

    #[test]
    fn shorter_slices_bound_the_rays_evaluated() {
        let ghost = ghost_table_with_moving_domains();
        let structure = GhostStructure::of(&ghost);
        let mut terms = Vec::new();
        zone_terms::<f64>(
            &ghost,
            &zone_weights(&[0.0, 1.0, 2.0], 0.5, InterpolationMode::Linear),
            0,
            &mut terms,
        );
        let sentinel = [f64::NAN; OUTPUT_COUNT];
        let mut out = vec![sentinel; 5];
        evaluate_zone_blend_lanes_unfused(
            &structure,
            &terms,
            &[0.1, 0.2, 0.3],
            &[0.0; 5],
            &mut out,
            &mut LaneScratch::default(),
        );
        assert!(out[..3].iter().all(|o| o.iter().all(|v| v.is_finite())));
        assert!(out[3..].iter().all(|o| o.iter().all(|v| v.is_nan())));
    }
}
