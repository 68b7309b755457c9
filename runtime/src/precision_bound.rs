//! An a-priori bound on the difference between the f32 and the f64 evaluator, per output.
//!
//! With u = 2⁻²⁴ (f32 unit roundoff): a grid spans the blended domain, and zone k of the
//! blend evaluates its polynomials in its own normalized coordinates, so its inputs reach
//! s_kj = the largest |x_j| over that rectangle in zone k's normalization, taken at least
//! √2 (inside zone k's own domain x_p, y_p ∈ [−1, 1], r_p ≤ √2, |1 − r_p| ≤ 1, so the
//! factor is √2; between zone centres where the domains differ, a zone's x_p and y_p run
//! past ±1 over the part of the grid outside its own domain). Each input carries an error of
//! at most (a_k − 1)·u of its reach: 3u from the normalization's own roundings, and the
//! entrance point's f32 roundings in millimetres carried in by the zone's scale,
//! 2·|p|·(2 / domain size)/s_kj (`input_error_amplification`; on an off-axis ghost with a
//! small domain, heliar's (4,1) at y ≈ −17 mm, this is most of it). So a monomial v_t of
//! total degree d is off by at most a_k·d·u·M_kt with M_kt = Π_j s_kj^{e_j} (d input errors,
//! d products); a blended coefficient c by at most 4u·Σ_k |w_k c_k|; a sum of T terms adds
//! T·u of each term's magnitude. First order, and doubled for safety:
//! `|f32 − f64| ≤ 2u · Σ_t Σ_k |w_k|·|c_t(zone_k)|·M_kt · (a_k d_t + T + 5)`.
//!
//! The bound holds for both f32 paths, the unfused packets (`lane_batch_evaluation.rs`)
//! and the fused grid evaluator (`fused_grid_evaluation.rs`): a fused multiply-add
//! (normalization, r_p², each term) rounds once where the unfused product and sum round
//! twice, so fusing only removes rounding errors the bound counts; skipping x⁰ = 1 factors
//! of a monomial removes exact products, and forming it from two-factor products in another
//! order keeps d − 1 roundings; the fused path's weights folded into the coefficients (the
//! zones of one normalization summed in f64, `normalization_groups.rs`) round each blended
//! coefficient once, within its 4u·Σ_k |w_k c_k|, and its groups' sums are added as the
//! output blend adds zones. The tests hold each path against f64 within it.
//!
//! A cubic blend weighs zone k by λ_k + s · (w_k − λ_k) at each ray (`zone_blend_evaluation`),
//! so |λ_k| + |w_k − λ_k| stands for |w_k| above, and the trust s itself differs between the
//! precisions: it is (1 + B − ρ²)/B clamped, from an outer zone's own largest squared rim
//! ratio, which f32 misses by at most that zone's bound E alone, and every zone's domain
//! trust (1 + M − max(|x_p|, |y_p|))/M, whose inputs f32 misses by at most I, so s is off by
//! at most min(1, E/B + I/M + 2u), and that multiplies the cubic correction
//! Σ_k (w_k − λ_k) f_k, bounded by C = Σ_t Σ_k |w_k − λ_k|·|c_t(zone_k)|·M_kt: the bound of
//! the sensor position (the cubic's outputs) adds (min(1, E/B + I/M + 2u) + 4u) · C.
//! A dark outer zone is trusted nowhere in either precision, and adds nothing.
//!
//! Until both were counted the bound took s_kj = √2 and a_k = 4 for every zone; a 13-ghost
//! heliar table with 20-term sensor outputs broke it (ghost (4,1), y_s: 5.2e-4 mm measured,
//! the one-ray f32 evaluator as much as the fused one, against 4.5e-4 mm).

use flarefit_schemas::coefficient_table::{
    GhostTable, SamplingDomain, FIRST_RIM_RATIO_OUTPUT, OUTPUT_COUNT,
};

use crate::flare_table::GhostStructure;
use crate::zone_blend_evaluation::{
    is_dark, CUBIC_OUTPUTS, OUTER_ZONE_DOMAIN_MARGIN, OUTER_ZONE_TRUST_BAND,
};
use crate::zone_interpolation::ZoneWeights;

/// f32 unit roundoff, 2⁻²⁴.
pub const F32_UNIT_ROUNDOFF: f64 = 1.0 / 16_777_216.0;

/// The bound of the module documentation for each output of `ghost` at `wavelength` under
/// `weights`, in output units, valid for every ray of the grid (which spans the domain
/// blended with the domain weights). Zones of `weights` missing from `ghost` add nothing.
pub fn f32_error_bound(
    ghost: &GhostTable,
    structure: &GhostStructure,
    weights: &ZoneWeights,
    wavelength: usize,
) -> [f64; OUTPUT_COUNT] {
    let grid = blended_rectangle(ghost, weights);
    let slots = || {
        weights
            .zones
            .iter()
            .zip(weights.weights)
            .zip(weights.fallback_weights)
            .map(|((&zone, weight), fallback)| (zone, weight, fallback))
    };
    // A ray weighs each zone λ + s · (w − λ), s ∈ [0, 1]; |λ| + |w − λ| bounds it and
    // covers the fused path's two folded sums.
    let (mut bound, _) = zone_sum_bound(
        ghost,
        structure,
        grid,
        wavelength,
        slots().map(|(zone, weight, fallback)| (zone, fallback.abs() + (weight - fallback).abs())),
    );
    let outer: Vec<u32> = slots()
        .filter(|&(zone, weight, fallback)| {
            fallback == 0.0 && weight != 0.0 && !zone_is_dark(ghost, zone, wavelength)
        })
        .map(|(zone, _, _)| zone)
        .collect();
    if outer.is_empty() {
        // A linear blend, or a cubic one with a dark outer zone: the linear weights at
        // every ray, in both precisions.
        return bound;
    }
    // The trust s = (1 + B − ρ²) / B, clamped to [0, 1], from an outer zone's own largest
    // squared rim ratio: f32 misses that ratio by at most its own bound, and the
    // subtraction and the product round once each (|1 + B − ρ²| ≤ B on the ramp).
    // The domain trust of every zone, (1 + M − max(|x_p|, |y_p|)) / M clamped, is off by the
    // inputs' own error over M.
    let input_error = slots()
        .filter(|&(_, weight, fallback)| weight != 0.0 || fallback != 0.0)
        .filter_map(|(zone, _, _)| ghost.domains.get(zone as usize))
        .map(|domain| {
            let reach = input_reach(domain, grid);
            input_error_amplification(domain, grid, reach) * reach[0].max(reach[1])
        })
        .fold(0.0f64, f64::max)
        * F32_UNIT_ROUNDOFF;
    let ratio_error = outer
        .iter()
        .map(|&zone| {
            let (own, _) = zone_sum_bound(
                ghost,
                structure,
                grid,
                wavelength,
                [(zone, 1.0)].into_iter(),
            );
            own[FIRST_RIM_RATIO_OUTPUT..]
                .iter()
                .fold(0.0f64, |a, &b| a.max(b))
        })
        .fold(0.0f64, f64::max);
    let trust_error = (ratio_error / OUTER_ZONE_TRUST_BAND
        + input_error / OUTER_ZONE_DOMAIN_MARGIN
        + 2.0 * F32_UNIT_ROUNDOFF)
        .min(1.0);
    // s multiplies the cubic correction Σ_k (w_k − λ_k) f_k, at most C per output; the
    // weights λ + s · (w − λ) round twice more.
    let (_, correction) = zone_sum_bound(
        ghost,
        structure,
        grid,
        wavelength,
        slots().map(|(zone, weight, fallback)| (zone, (weight - fallback).abs())),
    );
    for output in CUBIC_OUTPUTS {
        bound[output] += (trust_error + 4.0 * F32_UNIT_ROUNDOFF) * correction[output];
    }
    bound
}

/// Whether zone `zone` of `ghost` is dark at `wavelength` (every τ coefficient 0); a zone
/// missing from the table is not.
fn zone_is_dark(ghost: &GhostTable, zone: u32, wavelength: usize) -> bool {
    let total_terms = ghost.total_terms();
    let start = (zone as usize * ghost.wavelength_count() + wavelength) * total_terms;
    ghost
        .coefficients
        .get(start..start + total_terms)
        .is_some_and(|coefficients| is_dark(ghost, coefficients))
}

/// For the zones `zones` (zone, weight magnitude), per output: the module's f32 error bound
/// of Σ_k |w_k| f_k over the grid `grid`, and the bound of its magnitude,
/// Σ_t Σ_k |w_k|·|c_t(zone_k)|·M_kt.
fn zone_sum_bound(
    ghost: &GhostTable,
    structure: &GhostStructure,
    grid: [f64; 4],
    wavelength: usize,
    zones: impl Iterator<Item = (u32, f64)>,
) -> ([f64; OUTPUT_COUNT], [f64; OUTPUT_COUNT]) {
    let total_terms = ghost.total_terms();
    let wavelengths = ghost.wavelength_count();
    // Per term: Σ_k |w_k c_k| M_k (what the sum and the coefficient cost) and the same with
    // each zone's input-error amplification (what the monomial's inputs cost).
    let mut magnitude = vec![0.0f64; total_terms];
    let mut amplified = vec![0.0f64; total_terms];
    for (zone, weight) in zones {
        let start = (zone as usize * wavelengths + wavelength) * total_terms;
        let (Some(domain), Some(coefficients)) = (
            ghost.domains.get(zone as usize),
            ghost.coefficients.get(start..start + total_terms),
        ) else {
            continue;
        };
        let reach = input_reach(domain, grid);
        let amplification = input_error_amplification(domain, grid, reach);
        for (term, c) in coefficients.iter().enumerate() {
            let monomial = &structure.monomials[structure.term_monomials[term] as usize];
            let reach_power: f64 = monomial
                .iter()
                .zip(reach)
                .map(|(&e, s)| s.powi(e as i32))
                .product();
            let size = weight.abs() * (*c as f64).abs() * reach_power;
            magnitude[term] += size;
            amplified[term] += size * amplification;
        }
    }
    // Per output: Σ over its terms of `value(term, term count)`.
    let per_output = |value: &dyn Fn(usize, f64) -> f64| -> [f64; OUTPUT_COUNT] {
        std::array::from_fn(|output| {
            let terms =
                structure.output_term_starts[output]..structure.output_term_starts[output + 1];
            let count = terms.len() as f64;
            terms.map(|term| value(term, count)).sum::<f64>()
        })
    };
    let bound = per_output(&|term, count| {
        let degree: f64 = structure.monomials[structure.term_monomials[term] as usize]
            .iter()
            .map(|&e| e as f64)
            .sum();
        (amplified[term] * degree + magnitude[term] * (count + 5.0)) * 2.0 * F32_UNIT_ROUNDOFF
    });
    let size = per_output(&|term, _| magnitude[term]);
    (bound, size)
}

/// The error of one monomial factor, in units of u times the factor's reach:
/// 1 for its own product, 3 for the normalization's subtraction, product and shift, and
/// 2 · |entrance mm| · scale / reach for the entrance point's own two f32 roundings
/// (origin + (g + 1) · half size) carried into the normalized input by the zone's scale
/// (2 / domain size, per mm); the larger of x and y serves r_p and 1 − r_p too.
fn input_error_amplification(domain: &SamplingDomain, grid: [f64; 4], reach: [f64; 4]) -> f64 {
    let carried = |low: f32, high: f32, from: f64, to: f64, reach: f64| {
        let scale = 2.0 / (high as f64 - low as f64);
        2.0 * from.abs().max(to.abs()) * scale / reach
    };
    let x = carried(domain.x_min_mm, domain.x_max_mm, grid[0], grid[1], reach[0]);
    let y = carried(domain.y_min_mm, domain.y_max_mm, grid[2], grid[3], reach[1]);
    4.0 + x.max(y)
}

/// The rectangle the grid spans, `[x_min, x_max, y_min, y_max]` mm on the entrance plane:
/// the domains of `weights.domain_zones` blended with the domain weights, as the evaluator
/// blends them (in f64 here; the f32 rounding of the evaluator's rectangle moves it by far
/// less than the reach's margin). A domain missing from `ghost` leaves the other.
fn blended_rectangle(ghost: &GhostTable, weights: &ZoneWeights) -> [f64; 4] {
    let mut rectangle = [0.0f64; 4];
    let mut total = 0.0;
    for (zone, weight) in weights.domain_zones.iter().zip(weights.domain_weights) {
        if let Some(d) = ghost.domains.get(*zone as usize) {
            let corners = [d.x_min_mm, d.x_max_mm, d.y_min_mm, d.y_max_mm];
            for (slot, corner) in rectangle.iter_mut().zip(corners) {
                *slot += weight * corner as f64;
            }
            total += weight;
        }
    }
    if total > 0.0 {
        rectangle.map(|v| v / total)
    } else {
        rectangle
    }
}

/// The largest |input| over `grid` in the normalization of `domain`, each at least √2, in
/// input order `x_p, y_p, r_p, 1 − r_p`.
fn input_reach(domain: &SamplingDomain, grid: [f64; 4]) -> [f64; 4] {
    let along = |low: f32, high: f32, from: f64, to: f64| {
        let (low, high) = (low as f64, high as f64);
        let normalized = |v: f64| 2.0 * (v - low) / (high - low) - 1.0;
        normalized(from).abs().max(normalized(to).abs())
    };
    let x = along(domain.x_min_mm, domain.x_max_mm, grid[0], grid[1]);
    let y = along(domain.y_min_mm, domain.y_max_mm, grid[2], grid[3]);
    let r = x.hypot(y);
    let root_two = std::f64::consts::SQRT_2;
    [
        x.max(root_two),
        y.max(root_two),
        r.max(root_two),
        (r - 1.0).max(root_two),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn domain(x: [f32; 2], y: [f32; 2]) -> SamplingDomain {
        SamplingDomain {
            x_min_mm: x[0],
            x_max_mm: x[1],
            y_min_mm: y[0],
            y_max_mm: y[1],
        }
    }

    #[test]
    fn inputs_inside_their_own_domain_reach_root_two() {
        let own = domain([2.0, 4.0], [-1.0, 1.0]);
        assert_eq!(
            input_reach(&own, [2.0, 4.0, -1.0, 1.0]),
            [std::f64::consts::SQRT_2; 4]
        );
    }

    #[test]
    fn a_grid_past_the_domain_reaches_further() {
        // Grid x over [2, 6] mm in a domain of [2, 4] mm: x_p runs to 3; y stays inside.
        let reach = input_reach(&domain([2.0, 4.0], [-1.0, 1.0]), [2.0, 6.0, -1.0, 1.0]);
        assert_eq!(reach[0], 3.0);
        assert_eq!(reach[1], std::f64::consts::SQRT_2);
        assert!((reach[2] - 10f64.sqrt()).abs() < 1e-12);
        assert!((reach[3] - (10f64.sqrt() - 1.0)).abs() < 1e-12);
    }

    #[test]
    fn an_off_axis_domain_amplifies_the_entrance_points_rounding() {
        let root_two = std::f64::consts::SQRT_2;
        // Centred on the axis, 2 mm wide: the carried rounding is 2·1·1/√2 of the reach.
        let centred = domain([-1.0, 1.0], [-1.0, 1.0]);
        let grid = [-1.0, 1.0, -1.0, 1.0];
        let a = input_error_amplification(&centred, grid, input_reach(&centred, grid));
        assert!((a - (4.0 + 2.0 / root_two)).abs() < 1e-12, "{a}");
        // The same size at y = −17 mm: seventeen times as much carried in.
        let off_axis = domain([-1.0, 1.0], [-18.0, -16.0]);
        let grid = [-1.0, 1.0, -18.0, -16.0];
        let b = input_error_amplification(&off_axis, grid, input_reach(&off_axis, grid));
        assert!((b - (4.0 + 2.0 * 18.0 / root_two)).abs() < 1e-12, "{b}");
    }
}
