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
//! Cost: one polynomial evaluation per zone of the blend with a non-zero weight: two between
//! zone centres (linear), one at a centre, up to four with Catmull-Rom. The GPU kernel
//! `shaders/grid_evaluation.wgsl` does the same operations in the same order.

use flarefit_schemas::coefficient_table::{GhostTable, SamplingDomain, OUTPUT_COUNT};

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
    /// x_p = (x − x_min) · scale_x − 1, mm⁻¹ (and the same for y).
    pub scale: [S; 2],
    /// (x_min, y_min), mm.
    pub origin_mm: [S; 2],
    /// Coefficients, outputs concatenated in term order.
    pub coefficients: Vec<S>,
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

/// The zones of `weights` with a non-zero weight, in the blend's order (a zone named twice
/// comes twice), each with its weight, its sampling domain and its coefficients at
/// `wavelength` in storage order; a zone without a domain or coefficients is left out.
pub fn weighted_zones<'a>(
    ghost: &'a GhostTable,
    weights: &'a ZoneWeights,
    wavelength: usize,
) -> impl Iterator<Item = (u32, f64, &'a SamplingDomain, &'a [f32])> + 'a {
    let total_terms = ghost.total_terms();
    let wavelengths = ghost.wavelength_count();
    weights
        .zones
        .iter()
        .zip(&weights.weights)
        .filter(|(_, &weight)| weight != 0.0)
        .filter_map(move |(&zone, &weight)| {
            let domain = ghost.domains.get(zone as usize)?;
            let start = (zone as usize * wavelengths + wavelength) * total_terms;
            let coefficients = ghost.coefficients.get(start..start + total_terms)?;
            Some((zone, weight, domain, coefficients))
        })
}

/// The zones of `weights` with a non-zero weight, in the blend's order (a zone named twice,
/// as Catmull-Rom does at the ends, is evaluated twice, as on the GPU), each with its
/// normalization and its coefficients at `wavelength`, into `out`.
pub fn zone_terms<S: EvalScalar>(
    ghost: &GhostTable,
    weights: &ZoneWeights,
    wavelength: usize,
    out: &mut Vec<ZoneTerm<S>>,
) {
    out.clear();
    for (zone, weight, domain, coefficients) in weighted_zones(ghost, weights, wavelength) {
        out.push(ZoneTerm {
            zone,
            weight: S::from_f64(weight),
            scale: [
                S::from_f64(2.0 / (domain.x_max_mm as f64 - domain.x_min_mm as f64)),
                S::from_f64(2.0 / (domain.y_max_mm as f64 - domain.y_min_mm as f64)),
            ],
            origin_mm: [
                S::from_f64(domain.x_min_mm as f64),
                S::from_f64(domain.y_min_mm as f64),
            ],
            coefficients: coefficients.iter().map(|&c| S::from_f32(c)).collect(),
        });
    }
}

/// The blended outputs `[x_a, y_a, x_s, y_s, tau, rho]` of the ray entering at
/// `entrance_mm` (entrance plane, mm, azimuth-0 lens frame): Σ_k w_k · f_k(N_k(p)), summed
/// in the order of `terms`.
pub fn evaluate_zone_blend<S: EvalScalar>(
    structure: &GhostStructure,
    terms: &[ZoneTerm<S>],
    entrance_mm: [S; 2],
    scratch: &mut EvaluationScratch<S>,
) -> [S; OUTPUT_COUNT] {
    let mut blended = [S::ZERO; OUTPUT_COUNT];
    for term in terms {
        let x_p = (entrance_mm[0] - term.origin_mm[0]) * term.scale[0] - S::ONE;
        let y_p = (entrance_mm[1] - term.origin_mm[1]) * term.scale[1] - S::ONE;
        let outputs = evaluate_outputs(
            structure,
            &term.coefficients,
            polynomial_inputs(x_p, y_p),
            scratch,
        );
        for (sum, value) in blended.iter_mut().zip(outputs) {
            *sum = *sum + term.weight * value;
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
