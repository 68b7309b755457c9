//! Evaluating a ghost between zones: every zone of the blend evaluates its own polynomials
//! at the same entrance-plane point, in its own normalized coordinates, and the outputs are
//! blended with the zone weights.
//!
//! Why outputs and not coefficients: each zone's polynomials are fitted over that zone's
//! sampling domain, normalized to [−1, 1]². Where neighbouring zones' domains differ (a
//! ghost that moves or is clipped as the light turns), a blend of their coefficients is
//! evaluated at one normalized position, which is a different entrance point for each zone,
//! so it interpolates the ray map along a slanted line in (θ, entrance point) space and
//! misses it by the map's curvature times the domains' shift squared (heliar-tronnier's
//! (8,6) ghost: 10 px halfway between zones 0.5° apart). Blending outputs at one entrance
//! point interpolates along θ alone, and reproduces each zone exactly at its centre.
//!
//! A cubic blend (Catmull-Rom, [`crate::zone_interpolation`]) also weighs the two outer
//! zones, one centre further on each side. Each zone's polynomials hold only where that
//! zone's own rays reach the sensor: the fit weighs clipped rays 0.02 or 0, so an outer
//! zone evaluated where its rays are clipped, or where it is a dark copy with τ = 0, is
//! off by pixels (double-gauss-angenieux's (12,11) fading out near 14°: 2.58 px held-out max
//! with the cubic weights alone, 0.49 px linear; 0.53 px with the trust below). So every ray weighs the cubic blend by its trust in the
//! outer zones, s = the least over the zones of [`zone_trust`] (for an outer zone 1 where
//! its own largest squared rim ratio is at most 1, falling linearly to 0 at
//! 1 + [`OUTER_ZONE_TRUST_BAND`], and 0 everywhere for a dark one; for every zone the same
//! ramp from its domain's edge to [`OUTER_ZONE_DOMAIN_MARGIN`] past it), and takes
//! Σ_k (λ_k + s · (w_k − λ_k)) · f_k(N_k(p)), with w the cubic and λ the linear weights
//! ([`crate::ZoneWeights::fallback_weights`]): the cubic blend where both outer zones
//! trust the ray, the linear one where either does not, continuous in between. Only the
//! sensor position is blended so ([`CUBIC_OUTPUTS`]); the stop position, τ and the rim
//! ratios take the linear weights λ. A linear blend has w = λ and takes its weights
//! unchanged.
//!
//! Cost: one polynomial evaluation per zone of the blend with a non-zero weight: two between
//! zone centres (linear), one at a centre, up to four with Catmull-Rom. The GPU kernel
//! `shaders/grid_evaluation.wgsl` does the same operations in the same order.

use flarefit_schemas::coefficient_table::{
    largest_rim_ratio_squared, GhostTable, Output, SamplingDomain, OUTPUT_COUNT,
};

use crate::flare_table::GhostStructure;
use crate::monomial_evaluation::{evaluate_outputs, polynomial_inputs, EvaluationScratch};
use crate::scalar::EvalScalar;
use crate::zone_interpolation::ZoneWeights;

/// One zone of a blend: its weight, the affine map from entrance-plane millimetres to its
/// normalized coordinates, and its coefficients at one wavelength in storage order.
#[derive(Debug, Clone)]
pub struct ZoneTerm<S> {
    /// The zone.
    pub zone: u32,
    /// Its weight in the blend.
    pub weight: S,
    /// Its weight in the linear blend the cubic one falls back to (equal to `weight` in a
    /// linear blend; 0 for a cubic blend's outer zones).
    pub fallback_weight: S,
    /// x_p = (x − x_min) · scale_x − 1, mm⁻¹ (and the same for y).
    pub scale: [S; 2],
    /// (x_min, y_min), mm.
    pub origin_mm: [S; 2],
    /// Coefficients, outputs concatenated in term order.
    pub coefficients: Vec<S>,
    /// Whether every τ coefficient is 0 at this wavelength (a dark copy of a neighbour).
    pub dark: bool,
}

/// The map from normalized coordinates of a domain to the entrance plane:
/// x = x_min + (x_p + 1) · half_width (and the same for y).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DomainPlacement<S> {
    /// (x_min, y_min), mm.
    pub origin_mm: [S; 2],
    /// Half width and half height, mm.
    pub half_size_mm: [S; 2],
}

impl<S: EvalScalar> DomainPlacement<S> {
    /// The placement of `domain`.
    pub fn of(domain: &SamplingDomain) -> DomainPlacement<S> {
        DomainPlacement {
            origin_mm: [
                S::from_f64(domain.x_min_mm as f64),
                S::from_f64(domain.y_min_mm as f64),
            ],
            half_size_mm: [
                S::from_f64(0.5 * (domain.x_max_mm as f64 - domain.x_min_mm as f64)),
                S::from_f64(0.5 * (domain.y_max_mm as f64 - domain.y_min_mm as f64)),
            ],
        }
    }

    /// The entrance-plane point (mm) of normalized position (`x_p`, `y_p`).
    pub fn entrance_mm(&self, x_p: S, y_p: S) -> [S; 2] {
        [
            self.origin_mm[0] + (x_p + S::ONE) * self.half_size_mm[0],
            self.origin_mm[1] + (y_p + S::ONE) * self.half_size_mm[1],
        ]
    }
}

/// The zones of `weights` with a non-zero weight or fallback weight, in the blend's order (a
/// zone named twice comes twice), each with its weight, its fallback weight, its sampling
/// domain and its coefficients at `wavelength` in storage order; a zone without a domain or
/// coefficients is left out.
pub fn weighted_zones<'a>(
    ghost: &'a GhostTable,
    weights: &'a ZoneWeights,
    wavelength: usize,
) -> impl Iterator<Item = WeightedZone<'a>> + 'a {
    let total_terms = ghost.total_terms();
    let wavelengths = ghost.wavelength_count();
    (0..weights.zones.len())
        .filter(|&slot| weights.weights[slot] != 0.0 || weights.fallback_weights[slot] != 0.0)
        .filter_map(move |slot| {
            let zone = weights.zones[slot];
            let domain = ghost.domains.get(zone as usize)?;
            let start = (zone as usize * wavelengths + wavelength) * total_terms;
            let coefficients = ghost.coefficients.get(start..start + total_terms)?;
            Some(WeightedZone {
                zone,
                weight: weights.weights[slot],
                fallback_weight: weights.fallback_weights[slot],
                domain,
                coefficients,
            })
        })
}

/// Whether every τ coefficient of one zone's `coefficients` (at one wavelength, in storage
/// order) is 0: the zone is a dark copy of a neighbour, and the ghost is gone there.
pub fn is_dark(ghost: &GhostTable, coefficients: &[f32]) -> bool {
    let tau = Output::Transmittance as usize;
    let start: usize = ghost.output_terms.iter().take(tau).map(Vec::len).sum();
    let count = ghost.output_terms.get(tau).map_or(0, Vec::len);
    coefficients
        .get(start..start + count)
        .is_some_and(|tau_coefficients| tau_coefficients.iter().all(|&c| c == 0.0))
}

/// One zone of a blend as [`weighted_zones`] lists it.
#[derive(Debug, Clone, Copy)]
pub struct WeightedZone<'a> {
    /// The zone.
    pub zone: u32,
    /// Its weight in the blend.
    pub weight: f64,
    /// Its weight in the linear blend ([`ZoneWeights::fallback_weights`]).
    pub fallback_weight: f64,
    /// Its sampling domain.
    pub domain: &'a SamplingDomain,
    /// Its coefficients at one wavelength, in storage order.
    pub coefficients: &'a [f32],
}

/// The zones of `weights` with a non-zero weight or fallback weight ([`weighted_zones`]), in
/// the blend's order, each with both weights, its normalization, its coefficients at
/// `wavelength` and whether it is dark, into `out`. (The end zone the cubic names twice has
/// weight 0 in its repeated slot, and is left out there, as on the GPU.)
pub fn zone_terms<S: EvalScalar>(
    ghost: &GhostTable,
    weights: &ZoneWeights,
    wavelength: usize,
    out: &mut Vec<ZoneTerm<S>>,
) {
    out.clear();
    for WeightedZone {
        zone,
        weight,
        fallback_weight,
        domain,
        coefficients,
    } in weighted_zones(ghost, weights, wavelength)
    {
        out.push(ZoneTerm {
            zone,
            weight: S::from_f64(weight),
            fallback_weight: S::from_f64(fallback_weight),
            scale: [
                S::from_f64(2.0 / (domain.x_max_mm as f64 - domain.x_min_mm as f64)),
                S::from_f64(2.0 / (domain.y_max_mm as f64 - domain.y_min_mm as f64)),
            ],
            origin_mm: [
                S::from_f64(domain.x_min_mm as f64),
                S::from_f64(domain.y_min_mm as f64),
            ],
            coefficients: coefficients.iter().map(|&c| S::from_f32(c)).collect(),
            dark: is_dark(ghost, coefficients),
        });
    }
}

/// Squared rim ratio past 1 over which an outer zone's trust falls from 1 to 0: 1/32 (ρ up
/// to 1.016), so that rays the outer zone clips by more take the linear blend. Measured held
/// out: 1/1000 and 0.03 gave the same figures on double-gauss-angenieux; 0.15 (the fit's
/// boundary band) let its (12,11) miss by 1.07 px; a ramp of 1/4 below 1 instead (every ray
/// the zone clips on the linear blend) cost heliar-tronnier's (4,0) 0.059 → 0.085 px RMSE
/// and its quick table 0.066 → 0.109 px: the rays near an outer zone's rim are where a ghost
/// bends fastest.
pub const OUTER_ZONE_TRUST_BAND: f64 = 1.0 / 32.0;

/// How far the cubic blend trusts an outer zone at a ray, from that zone's own outputs
/// there: (1 + [`OUTER_ZONE_TRUST_BAND`] − ρ²) / [`OUTER_ZONE_TRUST_BAND`] within [0, 1], ρ² its
/// largest squared rim ratio; 0 where a ratio is NaN. A dark zone (every τ coefficient 0: a
/// copy of a neighbour where the ghost is gone) is trusted nowhere ([`ZoneTerm::dark`]).
pub fn outer_zone_trust<S: EvalScalar>(outputs: &[S; OUTPUT_COUNT]) -> S {
    clamped_to_unit(
        (S::from_f64(1.0 + OUTER_ZONE_TRUST_BAND) - largest_rim_ratio_squared(outputs))
            * S::from_f64(1.0 / OUTER_ZONE_TRUST_BAND),
    )
}

/// Whether `term` is an outer zone of a cubic blend: weighed by the cubic blend, not by
/// the linear one.
pub fn is_outer_zone<S: EvalScalar>(term: &ZoneTerm<S>) -> bool {
    term.fallback_weight == S::ZERO && term.weight != S::ZERO
}

/// Normalized distance past the edge of a zone's domain over which the cubic's trust in it
/// falls from 1 to 0: 1/16, for every zone of a cubic blend. Past its domain a zone
/// extrapolates (thousands of millimetres on the sensor), the cubic's correction to the
/// linear blend with it, and f32's error in the trust times that correction moved the f32
/// sensor positions of a fitted heliar table (6° zones) 3.46 µm from f64's where the
/// linear blend's stay within 0.49 µm; with this ramp on every zone the cubic's are within
/// the same 0.49 µm.
pub const OUTER_ZONE_DOMAIN_MARGIN: f64 = 1.0 / 16.0;

/// The cubic's trust in a zone at a ray from the zone's normalized coordinates there: 1
/// inside its domain (|x_p|, |y_p| ≤ 1), falling linearly to 0 at
/// 1 + [`OUTER_ZONE_DOMAIN_MARGIN`].
pub fn outer_zone_domain_trust<S: EvalScalar>(x_p: S, y_p: S) -> S {
    let magnitude = |v: S| if v < S::ZERO { S::ZERO - v } else { v };
    let (x, y) = (magnitude(x_p), magnitude(y_p));
    // A NaN x_p gives NaN here (and trust 0); the fused and GPU paths choose alike.
    let farther = if y > x { y } else { x };
    clamped_to_unit(
        (S::from_f64(1.0 + OUTER_ZONE_DOMAIN_MARGIN) - farther)
            * S::from_f64(1.0 / OUTER_ZONE_DOMAIN_MARGIN),
    )
}

/// `value` clamped to [0, 1]; 0 for NaN.
fn clamped_to_unit<S: EvalScalar>(value: S) -> S {
    if value >= S::ONE {
        S::ONE
    } else if value > S::ZERO {
        value
    } else {
        S::ZERO
    }
}

/// The outputs a cubic blend interpolates cubically: the sensor position (x_s, y_s), where
/// the ghost is drawn. The stop position, τ and the squared rim ratios blend linearly: held
/// out, the cubic hardly moved their figures (validity within 0.03 % of the ghosts' light on
/// every reference table, τ RMSE unchanged), and the outer zones then need only their
/// sensor and rim outputs: heliar-tronnier's CPU f32 cost between zone centres 3–4× the
/// linear blend's with every output cubic, 1.9× with the sensor position alone.
pub const CUBIC_OUTPUTS: std::ops::Range<usize> =
    Output::SensorX as usize..Output::SensorY as usize + 1;

/// Whether output `output` (storage index) is blended cubically ([`CUBIC_OUTPUTS`]).
pub fn is_cubic_output(output: usize) -> bool {
    CUBIC_OUTPUTS.contains(&output)
}

/// Whether `terms` blend cubically: some zone's weight differs from its linear one.
pub fn is_cubic_blend<S: EvalScalar>(terms: &[ZoneTerm<S>]) -> bool {
    terms.iter().any(|term| term.weight != term.fallback_weight)
}

/// What zone `term` of a blend says about the cubic at a ray where its normalized
/// coordinates are `x_p`, `y_p` and its own outputs `outputs`: 1 in a linear blend; in a
/// cubic one [`outer_zone_domain_trust`] for every zone (past its domain a zone
/// extrapolates, and the cubic's correction with it), and for an outer zone also
/// [`outer_zone_trust`], or 0 where it is dark.
pub fn zone_trust<S: EvalScalar>(
    term: &ZoneTerm<S>,
    cubic: bool,
    [x_p, y_p]: [S; 2],
    outputs: &[S; OUTPUT_COUNT],
) -> S {
    if !cubic {
        return S::ONE;
    }
    let domain = outer_zone_domain_trust(x_p, y_p);
    if !is_outer_zone(term) {
        return domain;
    }
    if term.dark {
        return S::ZERO;
    }
    let rims = outer_zone_trust(outputs);
    if domain < rims {
        domain
    } else {
        rims
    }
}

/// The weight of `term` at a ray with trust `trust` in the outer zones:
/// λ + s · (w − λ), or w itself where the blend is linear (w = λ).
pub fn trusted_weight<S: EvalScalar>(term: &ZoneTerm<S>, trust: S) -> S {
    if term.weight == term.fallback_weight {
        term.weight
    } else {
        term.fallback_weight + trust * (term.weight - term.fallback_weight)
    }
}

/// The entrance point `entrance_mm` in the normalized coordinates of `term`'s zone.
pub fn normalized_point<S: EvalScalar>(term: &ZoneTerm<S>, entrance_mm: [S; 2]) -> [S; 2] {
    [
        (entrance_mm[0] - term.origin_mm[0]) * term.scale[0] - S::ONE,
        (entrance_mm[1] - term.origin_mm[1]) * term.scale[1] - S::ONE,
    ]
}

/// One zone's own outputs at the normalized point `[x_p, y_p]`.
fn evaluate_zone_term<S: EvalScalar>(
    structure: &GhostStructure,
    term: &ZoneTerm<S>,
    [x_p, y_p]: [S; 2],
    scratch: &mut EvaluationScratch<S>,
) -> [S; OUTPUT_COUNT] {
    evaluate_outputs(
        structure,
        &term.coefficients,
        polynomial_inputs(x_p, y_p),
        scratch,
    )
}

/// The blended outputs `[x_a, y_a, x_s, y_s, tau, rho…]` of the ray entering at
/// `entrance_mm` (entrance plane, mm, azimuth-0 lens frame): Σ_k (λ_k + s · (w_k − λ_k)) ·
/// f_k(N_k(p)), summed in the order of `terms` (see the module's doc for s).
pub fn evaluate_zone_blend<S: EvalScalar>(
    structure: &GhostStructure,
    terms: &[ZoneTerm<S>],
    entrance_mm: [S; 2],
    scratch: &mut EvaluationScratch<S>,
) -> [S; OUTPUT_COUNT] {
    // A blend names four zones at most; were there more, the rest would be evaluated again.
    let mut per_zone = [[S::ZERO; OUTPUT_COUNT]; 4];
    let mut trust = S::ONE;
    let cubic = is_cubic_blend(terms);
    for (index, term) in terms.iter().enumerate() {
        let point = normalized_point(term, entrance_mm);
        let outputs = evaluate_zone_term(structure, term, point, scratch);
        let this_zone = zone_trust(term, cubic, point, &outputs);
        if this_zone < trust {
            trust = this_zone;
        }
        if let Some(slot) = per_zone.get_mut(index) {
            *slot = outputs;
        }
    }
    let mut blended = [S::ZERO; OUTPUT_COUNT];
    for (index, term) in terms.iter().enumerate() {
        let outputs = match per_zone.get(index) {
            Some(&outputs) => outputs,
            None => evaluate_zone_term(
                structure,
                term,
                normalized_point(term, entrance_mm),
                scratch,
            ),
        };
        let weight = trusted_weight(term, trust);
        for (output, (sum, value)) in blended.iter_mut().zip(outputs).enumerate() {
            let weight = if is_cubic_output(output) {
                weight
            } else {
                term.fallback_weight
            };
            *sum = *sum + weight * value;
        }
    }
    blended
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_tables::ghost_table_with_moving_domains;
    use crate::zone_interpolation::{zone_weights, InterpolationMode};

    /// At a zone centre the blend is that zone's polynomial at that point, and between two
    /// centres it is the weighted sum of both zones' values at the same entrance point.
    #[test]
    fn the_blend_interpolates_outputs_at_a_fixed_entrance_point() {
        let ghost = ghost_table_with_moving_domains();
        let structure = GhostStructure::of(&ghost);
        let angles: Vec<f32> = vec![0.0, 1.0, 2.0];
        let mut scratch = EvaluationScratch::<f64>::default();
        let mut terms = Vec::new();
        let point = [0.3, -0.2];
        let single = |zone: u32, scratch: &mut EvaluationScratch<f64>| {
            let mut one = Vec::new();
            let w = zone_weights(&angles, zone as f64, InterpolationMode::Linear);
            zone_terms::<f64>(&ghost, &w, 0, &mut one);
            assert_eq!(one.len(), 1, "a zone centre uses one zone");
            evaluate_zone_blend(&structure, &one, point, scratch)
        };
        let at_1 = single(1, &mut scratch);
        let at_2 = single(2, &mut scratch);
        let w = zone_weights(&angles, 1.25, InterpolationMode::Linear);
        zone_terms::<f64>(&ghost, &w, 0, &mut terms);
        assert_eq!(terms.len(), 2);
        let blended = evaluate_zone_blend(&structure, &terms, point, &mut scratch);
        for output in 0..OUTPUT_COUNT {
            let expected = 0.75 * at_1[output] + 0.25 * at_2[output];
            assert!(
                (blended[output] - expected).abs() <= 1e-12 * (1.0 + expected.abs()),
                "output {output}: {} vs {expected}",
                blended[output]
            );
        }
        // The zones' domains differ, so the zones see the point at different normalized
        // positions: the two single-zone values are not those of one normalized point.
        assert_ne!(terms[0].origin_mm, terms[1].origin_mm);
    }

    /// The trust in an outer zone: 1 up to ρ² = 1, linear down to 0 at 1 + band, 0 beyond
    /// and for NaN; the largest of the four ratios decides.
    #[test]
    fn outer_zone_trust_falls_from_one_to_zero_over_the_band() {
        let band = OUTER_ZONE_TRUST_BAND;
        let trust_at = |largest: f64| {
            let mut outputs = [0.0f64; OUTPUT_COUNT];
            outputs[5..].copy_from_slice(&[0.2, largest, -3.0, 0.1]);
            outer_zone_trust(&outputs)
        };
        for (largest, expected) in [
            (0.5, 1.0),
            (1.0, 1.0),
            (1.0 + 0.25 * band, 0.75),
            (1.0 + 0.5 * band, 0.5),
            (1.0 + band, 0.0),
            (3.0, 0.0),
            (f64::NAN, 0.0),
        ] {
            let trust = trust_at(largest);
            assert!((trust - expected).abs() < 1e-12, "ρ² {largest}: {trust}");
        }
    }

    /// The cubic's trust in a zone is 1 inside its domain and falls to 0 over the margin past
    /// its edge, on either axis and side.
    #[test]
    fn the_domain_trust_falls_to_zero_past_the_margin() {
        let margin = OUTER_ZONE_DOMAIN_MARGIN;
        for (point, expected) in [
            ([0.5, -0.9], 1.0),
            ([1.0, 0.0], 1.0),
            ([1.0 + 0.5 * margin, 0.2], 0.5),
            ([0.0, -1.0 - 0.25 * margin], 0.75),
            ([0.0, -1.0 - margin], 0.0),
            ([-3.0, 0.0], 0.0),
        ] {
            let trust = outer_zone_domain_trust(point[0], point[1]);
            assert!((trust - expected).abs() < 1e-12, "{point:?}: {trust}");
        }
    }

    /// Between zone centres the cubic blend takes the cubic weights for the sensor position
    /// where its outer zone trusts the ray (here: its rim ratios 0), the linear weights for
    /// the other outputs, and the linear weights for all where the outer zone is dark.
    #[test]
    fn the_cubic_blend_falls_back_to_the_linear_one_where_an_outer_zone_is_not_trusted() {
        let ghost = ghost_table_with_moving_domains();
        let structure = GhostStructure::of(&ghost);
        let angles: Vec<f32> = vec![0.0, 1.0, 2.0];
        let mut scratch = EvaluationScratch::<f64>::default();
        let point = [0.3, -0.2];
        let cubic = zone_weights(&angles, 0.4, InterpolationMode::CatmullRom);
        let mut terms = Vec::new();
        zone_terms::<f64>(&ghost, &cubic, 0, &mut terms);
        let outer: Vec<usize> = (0..terms.len())
            .filter(|&k| is_outer_zone(&terms[k]))
            .collect();
        assert_eq!(outer.len(), 1, "zone 2 is the one outer zone at 0.4°");
        let rims = structure.output_term_starts[5]..structure.output_term_starts[OUTPUT_COUNT];
        terms[outer[0]].coefficients[rims]
            .iter_mut()
            .for_each(|c| *c = 0.0);
        let own: Vec<[f64; OUTPUT_COUNT]> = terms
            .iter()
            .map(|term| {
                evaluate_zone_term(
                    &structure,
                    term,
                    normalized_point(term, point),
                    &mut scratch,
                )
            })
            .collect();
        let trusted = evaluate_zone_blend(&structure, &terms, point, &mut scratch);
        let mut dark_terms = terms.clone();
        dark_terms[outer[0]].dark = true;
        let dark = evaluate_zone_blend(&structure, &dark_terms, point, &mut scratch);
        let blend_of = |weight: &dyn Fn(&ZoneTerm<f64>) -> f64, output: usize| -> f64 {
            terms
                .iter()
                .zip(&own)
                .map(|(term, f)| weight(term) * f[output])
                .sum()
        };
        let mut linear_terms = Vec::new();
        let linear = zone_weights(&angles, 0.4, InterpolationMode::Linear);
        zone_terms::<f64>(&ghost, &linear, 0, &mut linear_terms);
        let linear_blend = evaluate_zone_blend(&structure, &linear_terms, point, &mut scratch);
        for output in 0..OUTPUT_COUNT {
            let cubic_value = blend_of(&|t| t.weight, output);
            let linear_value = blend_of(&|t| t.fallback_weight, output);
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + b.abs());
            // Only the sensor position is blended cubically.
            let expected = if is_cubic_output(output) {
                assert!(
                    !close(cubic_value, linear_value),
                    "output {output}: the blends differ"
                );
                cubic_value
            } else {
                linear_value
            };
            assert!(close(trusted[output], expected), "output {output}");
            assert!(close(dark[output], linear_value), "output {output}");
            assert!(close(linear_blend[output], linear_value), "output {output}");
        }
    }

    /// A zone whose τ coefficients are all 0 is dark; one with any other is not.
    #[test]
    fn a_zone_is_dark_where_every_tau_coefficient_is_zero() {
        let ghost = ghost_table_with_moving_domains();
        let total = ghost.total_terms();
        let mut coefficients = ghost.coefficients[..total].to_vec();
        assert!(!is_dark(&ghost, &coefficients));
        let start: usize = ghost.output_terms.iter().take(4).map(Vec::len).sum();
        let count = ghost.output_terms[4].len();
        coefficients[start..start + count]
            .iter_mut()
            .for_each(|c| *c = 0.0);
        assert!(is_dark(&ghost, &coefficients));
        coefficients[start + count - 1] = 1e-30;
        assert!(!is_dark(&ghost, &coefficients));
    }

    /// A placement maps the domain's corners to (±1, ±1) and back.
    #[test]
    fn placement_and_normalization_are_inverse() {
        let domain = SamplingDomain {
            x_min_mm: -3.0,
            x_max_mm: 3.0,
            y_min_mm: -7.5,
            y_max_mm: -1.5,
        };
        let placement = DomainPlacement::<f64>::of(&domain);
        assert_eq!(placement.entrance_mm(-1.0, -1.0), [-3.0, -7.5]);
        assert_eq!(placement.entrance_mm(1.0, 1.0), [3.0, -1.5]);
        let p = placement.entrance_mm(0.25, -0.5);
        let n = domain.normalized_inputs(p[0], p[1]);
        assert!((n[0] - 0.25).abs() < 1e-12 && (n[1] + 0.5).abs() < 1e-12);
    }
}
