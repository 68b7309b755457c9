//! Blending a ghost's coefficients and sampling domain between zones for one light.

use flarefit_schemas::coefficient_table::{GhostTable, SamplingDomain};

use crate::scalar::EvalScalar;
use crate::zone_interpolation::ZoneWeights;

/// The coefficients of `ghost` at `wavelength` blended with `weights`, in storage order
/// (outputs concatenated, each in term order), computed in `S`: for every term,
/// `((w0·c0 + w1·c1) + w2·c2) + w3·c3`.
pub fn interpolate_coefficients<S: EvalScalar>(
    ghost: &GhostTable,
    weights: &ZoneWeights,
    wavelength: usize,
    out: &mut Vec<S>,
) {
    let total_terms = ghost.total_terms();
    let wavelengths = ghost.wavelength_count();
    out.clear();
    out.resize(total_terms, S::ZERO);
    for (zone, weight) in weights.zones.iter().zip(weights.weights) {
        let start = (*zone as usize * wavelengths + wavelength) * total_terms;
        let weight = S::from_f64(weight);
        for (slot, coefficient) in out
            .iter_mut()
            .zip(&ghost.coefficients[start..start + total_terms])
        {
            *slot = *slot + weight * S::from_f32(*coefficient);
        }
    }
}

/// The sampling domain of `ghost` blended linearly with the domain weights of `weights`,
/// mm on the entrance plane.
pub fn interpolate_domain(ghost: &GhostTable, weights: &ZoneWeights) -> SamplingDomain {
    let [first, second] = weights
        .domain_zones
        .map(|zone| ghost.domains[zone as usize]);
    let [a, b] = weights.domain_weights;
    let mix = |x: f32, y: f32| (a * x as f64 + b * y as f64) as f32;
    SamplingDomain {
        x_min_mm: mix(first.x_min_mm, second.x_min_mm),
        x_max_mm: mix(first.x_max_mm, second.x_max_mm),
        y_min_mm: mix(first.y_min_mm, second.y_min_mm),
        y_max_mm: mix(first.y_max_mm, second.y_max_mm),
    }
}
