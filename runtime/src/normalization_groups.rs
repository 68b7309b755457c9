//! The zones of a blend grouped by their normalization, with their coefficients blended
//! once per ghost, light and wavelength.
//!
//! The output blend of [`crate::zone_blend_evaluation`] evaluates every zone of the blend
//! in its own normalization: Σ_k w_k · f_k(N_k(p)). Where several zones share one
//! normalization N (their sampling domains are the same rectangle: 40 % of neighbouring
//! zones on heliar-tronnier's reference table, 89 % on canon-zoom@long's), their
//! polynomials share the monomial values at every ray, and Σ_k w_k · f_k(N(p)) is the one
//! polynomial with coefficients Σ_k w_k · c_k evaluated at N(p): exact, with one evaluation
//! instead of one per zone. Zones with different normalizations stay separate groups, each
//! evaluated at the same entrance point in its own normalized coordinates, as before.
//!
//! The weights are folded into the coefficients of every group (a single zone's included),
//! so a ray's outputs are the sum of its groups' polynomials. Blended coefficients are
//! summed in f64 in the blend's order and rounded once to f32: an error of at most
//! 2⁻²⁴ · Σ_k |w_k c_k|, within what [`crate::precision_bound::f32_error_bound`] allows a
//! blended coefficient.

use flarefit_schemas::coefficient_table::GhostTable;

use crate::zone_blend_evaluation::weighted_zones;
use crate::zone_interpolation::ZoneWeights;

/// The affine map from entrance-plane millimetres to one group's normalized coordinates:
/// x_p = (x − x_min) · scale_x − 1 (and the same for y), in f32 as
/// [`crate::zone_blend_evaluation::zone_terms`] computes it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Normalization {
    /// (x_min, y_min), mm.
    pub origin_mm: [f32; 2],
    /// 2 / width and 2 / height, mm⁻¹.
    pub scale: [f32; 2],
}

/// The blend of one ghost at one light and wavelength as groups of zones that share a
/// normalization.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NormalizationGroups {
    /// One per group, in the order the blend first names a zone of it.
    pub normalizations: Vec<Normalization>,
    /// Σ_k w_k · c_k over the zones of each group, group-major: group `g` owns
    /// `coefficients[g · T..(g + 1) · T]` (T terms in storage order).
    pub coefficients: Vec<f32>,
}

impl NormalizationGroups {
    /// Number of groups: polynomial evaluations per ray.
    pub fn group_count(&self) -> usize {
        self.normalizations.len()
    }
}

/// Groups the zones of `weights` with a non-zero weight by normalization (the zones of
/// [`weighted_zones`], as [`crate::zone_blend_evaluation::zone_terms`] takes them), into
/// `out`. `sums` is reusable f64 storage.
pub fn group_zones_by_normalization(
    ghost: &GhostTable,
    weights: &ZoneWeights,
    wavelength: usize,
    out: &mut NormalizationGroups,
    sums: &mut Vec<f64>,
) {
    out.normalizations.clear();
    out.coefficients.clear();
    sums.clear();
    let total_terms = ghost.total_terms();
    for (_, weight, domain, coefficients) in weighted_zones(ghost, weights, wavelength) {
        let normalization = Normalization {
            origin_mm: [domain.x_min_mm, domain.y_min_mm],
            scale: [
                (2.0 / (domain.x_max_mm as f64 - domain.x_min_mm as f64)) as f32,
                (2.0 / (domain.y_max_mm as f64 - domain.y_min_mm as f64)) as f32,
            ],
        };
        let group = match out.normalizations.iter().position(|n| *n == normalization) {
            Some(group) => group,
            None => {
                out.normalizations.push(normalization);
                sums.resize(sums.len() + total_terms, 0.0);
                out.normalizations.len() - 1
            }
        };
        let group_sums = &mut sums[group * total_terms..(group + 1) * total_terms];
        for (sum, &c) in group_sums.iter_mut().zip(coefficients) {
            *sum += weight * c as f64;
        }
    }
    out.coefficients.extend(sums.iter().map(|&sum| sum as f32));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_tables::ghost_table_with_moving_domains;
    use crate::zone_blend_evaluation::zone_terms;
    use crate::zone_interpolation::{zone_weights, InterpolationMode};

    /// Zones whose domains differ stay one group each, with the normalization
    /// `zone_terms` gives them and their weighted coefficients.
    #[test]
    fn zones_with_different_domains_are_separate_groups() {
        let ghost = ghost_table_with_moving_domains();
        let weights = zone_weights(&[0.0, 1.0, 2.0], 0.3, InterpolationMode::Linear);
        let mut groups = NormalizationGroups::default();
        group_zones_by_normalization(&ghost, &weights, 0, &mut groups, &mut Vec::new());
        let mut terms = Vec::new();
        zone_terms::<f32>(&ghost, &weights, 0, &mut terms);
        assert_eq!(groups.group_count(), 2);
        let total = ghost.total_terms();
        for (group, term) in terms.iter().enumerate() {
            assert_eq!(groups.normalizations[group].origin_mm, term.origin_mm);
            assert_eq!(groups.normalizations[group].scale, term.scale);
            for (t, &c) in term.coefficients.iter().enumerate() {
                let expected = (weights.weights[group] * c as f64) as f32;
                assert_eq!(groups.coefficients[group * total + t], expected);
            }
        }
    }

    /// Zones with the same domain are one group whose coefficients are the blend of theirs;
    /// a zone named twice (Catmull-Rom at the ends) is summed twice.
    #[test]
    fn zones_with_the_same_domain_share_one_group() {
        let mut ghost = ghost_table_with_moving_domains();
        let first = ghost.domains[0];
        ghost.domains.iter_mut().for_each(|d| *d = first);
        let total = ghost.total_terms();
        for (position, mode) in [
            (0.3, InterpolationMode::Linear),
            (0.2, InterpolationMode::CatmullRom),
        ] {
            let weights = zone_weights(&[0.0, 1.0, 2.0], position, mode);
            let mut groups = NormalizationGroups::default();
            group_zones_by_normalization(&ghost, &weights, 0, &mut groups, &mut Vec::new());
            assert_eq!(groups.group_count(), 1, "{mode:?}");
            for t in 0..total {
                let expected: f64 = weights
                    .zones
                    .iter()
                    .zip(&weights.weights)
                    .map(|(&zone, &w)| w * ghost.coefficients[zone as usize * total + t] as f64)
                    .sum();
                assert_eq!(groups.coefficients[t], expected as f32, "{mode:?} term {t}");
            }
        }
    }
}
