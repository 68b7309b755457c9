//! The zone blend of [`crate::zone_blend_evaluation`] evaluated for [`LANES`] rays at once,
//! in structure-of-arrays form: every step (normalization, powers, monomials, terms, blend)
//! runs over a fixed-size array of lanes, which the compiler turns into SIMD instructions.
//!
//! Two arithmetics, chosen at run time:
//! - unfused ([`evaluate_zone_blend_lanes_unfused`]): every lane performs exactly the
//!   operations of [`evaluate_zone_blend`] for its ray, in the same order, with no fused
//!   multiply-adds, so the results are bit for bit those of the one-ray evaluator (tested),
//!   on every CPU (portable, or compiled for AVX2 where the CPU has it);
//! - fused ([`evaluate_zone_blend_lanes`] in `f32` on an x86-64 CPU with AVX2 and FMA,
//!   detected at run time): the same operations in the same order, but each multiply-add
//!   (normalization, r_p², every term, the blend) is one FMA rounded once. Its bits differ
//!   from the unfused ones; it is held against `f64` within
//!   [`crate::precision_bound::f32_error_bound`] (tested), which fusing can only tighten.
//!   `f64`, the reference, is never fused.
//!
//! Either way the result depends only on the inputs and the CPU's features, never on the
//! thread count. What packets change is the cost: the per-ray bookkeeping (term and monomial
//! indices, bounds checks, loop control) is paid once per [`LANES`] rays.
//!
//! [`evaluate_zone_blend`]: crate::zone_blend_evaluation::evaluate_zone_blend

use flarefit_schemas::coefficient_table::{MAX_MONOMIAL_EXPONENT, OUTPUT_COUNT};

use crate::flare_table::GhostStructure;
use crate::scalar::EvalScalar;
use crate::zone_blend_evaluation::ZoneTerm;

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
/// azimuth-0 lens frame), written to `out[i]`, for every `i` below `x_mm.len()`, in the
/// fastest arithmetic the CPU has: fused in `f32` where it has AVX2 and FMA, else
/// [`evaluate_zone_blend_lanes_unfused`]. The three slices must have the same length
/// (shorter ones bound the rays evaluated).
pub fn evaluate_zone_blend_lanes<S: EvalScalar>(
    structure: &GhostStructure,
    terms: &[ZoneTerm<S>],
    x_mm: &[S],
    y_mm: &[S],
    out: &mut [[S; OUTPUT_COUNT]],
    scratch: &mut LaneScratch<S>,
) {
    #[cfg(target_arch = "x86_64")]
    if fused_lanes_available::<S>() {
        // SAFETY: the running CPU has AVX2 and FMA (`fused_lanes_available`).
        unsafe { evaluate_lanes_with_avx2_fma(structure, terms, x_mm, y_mm, out, scratch) };
        return;
    }
    evaluate_zone_blend_lanes_unfused(structure, terms, x_mm, y_mm, out, scratch);
}

/// Whether [`evaluate_zone_blend_lanes`] fuses its multiply-adds for `S` on this CPU:
/// `S` is `f32` and the CPU has AVX2 and FMA.
pub fn fused_lanes_available<S: EvalScalar>() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        S::FUSES_ON_FMA_CPUS
            && std::is_x86_feature_detected!("avx2")
            && std::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// [`evaluate_zone_blend_lanes`] without fused multiply-adds on any CPU: bit for bit the
/// one-ray evaluator's results (compiled for AVX2 where the CPU has it).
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
    evaluate_lanes_portable::<S, false>(structure, terms, x_mm, y_mm, out, scratch);
}

/// The fused lane evaluator compiled for AVX2 and FMA: every multiply-add one `vfmadd`.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn evaluate_lanes_with_avx2_fma<S: EvalScalar>(
    structure: &GhostStructure,
    terms: &[ZoneTerm<S>],
    x_mm: &[S],
    y_mm: &[S],
    out: &mut [[S; OUTPUT_COUNT]],
    scratch: &mut LaneScratch<S>,
) {
    evaluate_lanes_portable::<S, true>(structure, terms, x_mm, y_mm, out, scratch);
}

/// `a · b + c`: rounded once when `FUSED` (only instantiated where FMA is enabled), else the
/// product and the sum each rounded, as the one-ray evaluator does.
#[inline(always)]
fn multiply_add<S: EvalScalar, const FUSED: bool>(a: S, b: S, c: S) -> S {
    if FUSED {
        a.fused_multiply_add(b, c)
    } else {
        a * b + c
    }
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
    evaluate_lanes_portable::<S, false>(structure, terms, x_mm, y_mm, out, scratch);
}

/// The lane evaluator for any CPU (inlined into the AVX2 and AVX2 + FMA builds above),
/// multiply-adds fused when `FUSED`.
#[inline(always)]
fn evaluate_lanes_portable<S: EvalScalar, const FUSED: bool>(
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
        let blended = blend_one_packet::<S, FUSED>(structure, terms, x, y, scratch);
        for (lane, slot) in out[start..end].iter_mut().enumerate() {
            for (output, value) in slot.iter_mut().enumerate() {
                *value = blended[output][lane];
            }
        }
        start = end;
    }
}

/// Σ_k w_k · f_k(N_k(p)) for one packet of [`LANES`] entrance points, per output and lane.
#[inline(always)]
fn blend_one_packet<S: EvalScalar, const FUSED: bool>(
    structure: &GhostStructure,
    terms: &[ZoneTerm<S>],
    x_mm: Lanes<S>,
    y_mm: Lanes<S>,
    scratch: &mut LaneScratch<S>,
) -> [Lanes<S>; OUTPUT_COUNT] {
    let mut blended = [[S::ZERO; LANES]; OUTPUT_COUNT];
    for term in terms {
        // The zone's normalized coordinates, and the inputs (x_p, y_p, r_p, 1 − r_p).
        let mut inputs = [[S::ZERO; LANES]; 4];
        for lane in 0..LANES {
            let x_p = multiply_add::<S, FUSED>(
                x_mm[lane] - term.origin_mm[0],
                term.scale[0],
                S::ZERO - S::ONE,
            );
            let y_p = multiply_add::<S, FUSED>(
                y_mm[lane] - term.origin_mm[1],
                term.scale[1],
                S::ZERO - S::ONE,
            );
            let r_p = multiply_add::<S, FUSED>(x_p, x_p, y_p * y_p).sqrt();
            inputs[0][lane] = x_p;
            inputs[1][lane] = y_p;
            inputs[2][lane] = r_p;
            inputs[3][lane] = S::ONE - r_p;
        }
        let outputs =
            outputs_of_packet::<S, FUSED>(structure, &term.coefficients, &inputs, scratch);
        for (sum, value) in blended.iter_mut().zip(&outputs) {
            for lane in 0..LANES {
                sum[lane] = multiply_add::<S, FUSED>(term.weight, value[lane], sum[lane]);
            }
        }
    }
    blended
}

/// One zone's outputs at one packet of inputs: powers once per input, each distinct
/// monomial once (from its non-zero powers only), then every output's terms in storage
/// order.
#[inline(always)]
fn outputs_of_packet<S: EvalScalar, const FUSED: bool>(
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
                value[lane] = multiply_add::<S, FUSED>(coefficient, monomial[lane], value[lane]);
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
        evaluate_lanes_portable::<f32, false>(
            &structure,
            &terms,
            &x,
            &y,
            &mut portable,
            &mut scratch,
        );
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
        evaluate_zone_blend_lanes(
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

    /// Where the CPU fuses, the f32 lanes use it: their bits differ from the unfused lanes'
    /// on some rays (one rounding instead of two), and they never differ by more than a few
    /// ulps of the largest term (the grid tests hold them against f64 within the bound).
    /// `f64` is never fused, and the fused results do not depend on how a row is split.
    #[test]
    fn fused_f32_lanes_differ_from_unfused_by_rounding_only() {
        assert!(
            !fused_lanes_available::<f64>(),
            "f64 is the unfused reference"
        );
        let ghost = ghost_table_with_moving_domains();
        let structure = GhostStructure::of(&ghost);
        let mut terms = Vec::new();
        zone_terms::<f32>(
            &ghost,
            &zone_weights(&[0.0, 1.0, 2.0], 0.6, InterpolationMode::Linear),
            0,
            &mut terms,
        );
        let rays = 203;
        let x: Vec<f32> = (0..rays).map(|i| -3.0 + 0.031 * i as f32).collect();
        let y: Vec<f32> = (0..rays).map(|i| 2.5 - 0.027 * i as f32).collect();
        let mut fused = vec![[0.0f32; OUTPUT_COUNT]; rays];
        let mut unfused = vec![[0.0f32; OUTPUT_COUNT]; rays];
        let mut scratch = LaneScratch::default();
        evaluate_zone_blend_lanes(&structure, &terms, &x, &y, &mut fused, &mut scratch);
        evaluate_zone_blend_lanes_unfused(&structure, &terms, &x, &y, &mut unfused, &mut scratch);
        let mut differing = 0;
        for (f, u) in fused.iter().zip(&unfused) {
            for (a, b) in f.iter().zip(u) {
                differing += usize::from(a.to_bits() != b.to_bits());
                assert!((a - b).abs() <= 1e-4 * (1.0 + b.abs()), "{a} vs {b}");
            }
        }
        if fused_lanes_available::<f32>() {
            assert!(
                differing > 0,
                "the fused lanes gave the unfused bits everywhere"
            );
        } else {
            assert_eq!(differing, 0);
        }
        let mut split = vec![[0.0f32; OUTPUT_COUNT]; rays];
        for start in (0..rays).step_by(13) {
            let end = (start + 13).min(rays);
            evaluate_zone_blend_lanes(
                &structure,
                &terms,
                &x[start..end],
                &y[start..end],
                &mut split[start..end],
                &mut scratch,
            );
        }
        for (a, b) in split.iter().zip(&fused) {
            assert_eq!(a.map(f32::to_bits), b.map(f32::to_bits));
        }
    }
}
