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
//! so a ray's outputs are the sum of its groups' polynomials. A cubic blend weighs zone k by
//! λ_k + s · (w_k − λ_k) with a per-ray trust s, so each group folds the linear weights λ and,
//! beside them, the corrections w − λ; the outer zones keep their own coefficients, whose
//! rim ratios give s (`zone_blend_evaluation`), and a ray's outputs are the linear sum plus s
//! times the correction sum. Blended coefficients are
//! summed in f64 in the blend's order and rounded once to f32: an error of at most
//! 2⁻²⁴ · Σ_k |λ_k c_k| (and 2⁻²⁴ · Σ_k |(w_k − λ_k) c_k| for a correction), within what
//! [`crate::precision_bound::f32_error_bound`] allows a blended coefficient.

use flarefit_schemas::coefficient_table::GhostTable;

use crate::zone_blend_evaluation::{is_dark, weighted_zones};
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
///
/// A cubic blend is Σ_k (λ_k + s · (w_k − λ_k)) · f_k with a per-ray trust s
/// ([`crate::zone_blend_evaluation`]): `coefficients` fold the linear weights λ,
/// `cubic_corrections` fold w − λ, and the outer zones keep their own coefficients, from
/// which a ray's s is found. A linear blend (w = λ) has no corrections and no outer zones.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NormalizationGroups {
    /// One per group, in the order the blend first names a zone of it.
    pub normalizations: Vec<Normalization>,
    /// Σ_k λ_k · c_k over the zones of each group, group-major: group `g` owns
    /// `coefficients[g · T..(g + 1) · T]` (T terms in storage order).
    pub coefficients: Vec<f32>,
    /// Σ_k (w_k − λ_k) · c_k, laid out as `coefficients`; empty where the blend is linear.
    pub cubic_corrections: Vec<f32>,
    /// The group of each outer zone of the blend, in the blend's order.
    pub outer_zone_groups: Vec<usize>,
    /// Each outer zone's own coefficients, T per zone, in the order of `outer_zone_groups`.
    pub outer_zone_coefficients: Vec<f32>,
    /// Per group: whether some zone of it has a linear weight (a group of outer zones alone
    /// has none, and its linear coefficients are all 0).
    pub has_linear_part: Vec<bool>,
}

impl NormalizationGroups {
    /// Number of groups: polynomial evaluations per ray.
    pub fn group_count(&self) -> usize {
        self.normalizations.len()
    }
}

/// Groups the zones of `weights` with a non-zero weight or fallback weight by normalization
/// (the zones of [`weighted_zones`], as [`crate::zone_blend_evaluation::zone_terms`] takes
/// them; a linear blend, or a cubic one with a dark outer zone, only those with a fallback
/// weight), into `out`. `sums` is reusable f64 storage.
pub fn group_zones_by_normalization(
    ghost: &GhostTable,
    weights: &ZoneWeights,
    wavelength: usize,
    out: &mut NormalizationGroups,
    sums: &mut Vec<f64>,
) {
    out.normalizations.clear();
    out.coefficients.clear();
    out.cubic_corrections.clear();
    out.outer_zone_groups.clear();
    out.outer_zone_coefficients.clear();
    out.has_linear_part.clear();
    sums.clear();
    let total_terms = ghost.total_terms();
    // A dark outer zone is trusted nowhere: the blend is then the linear one at every ray.
    let cubic = weighted_zones(ghost, weights, wavelength)
        .any(|zone| zone.weight != zone.fallback_weight)
        && !weighted_zones(ghost, weights, wavelength).any(|zone| {
            zone.fallback_weight == 0.0 && zone.weight != 0.0 && is_dark(ghost, zone.coefficients)
        });
    // Per group: T sums of λ c, then (cubic blends) T sums of (w − λ) c.
    let per_group = if cubic { 2 * total_terms } else { total_terms };
    for zone in weighted_zones(ghost, weights, wavelength) {
        if !cubic && zone.fallback_weight == 0.0 {
            continue;
        }
        let domain = zone.domain;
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
                out.has_linear_part.push(false);
                sums.resize(sums.len() + per_group, 0.0);
                out.normalizations.len() - 1
            }
        };
        out.has_linear_part[group] |= zone.fallback_weight != 0.0;
        let group_sums = &mut sums[group * per_group..(group + 1) * per_group];
        let (linear, correction) = group_sums.split_at_mut(total_terms);
        for (sum, &c) in linear.iter_mut().zip(zone.coefficients) {
            *sum += zone.fallback_weight * c as f64;
        }
        if cubic {
            let difference = zone.weight - zone.fallback_weight;
            for (sum, &c) in correction.iter_mut().zip(zone.coefficients) {
                *sum += difference * c as f64;
            }
        }
        if cubic && zone.fallback_weight == 0.0 && zone.weight != 0.0 {
            out.outer_zone_groups.push(group);
            out.outer_zone_coefficients
                .extend_from_slice(zone.coefficients);
        }
    }
    for group in sums.chunks_exact(per_group.max(1)) {
        let (linear, correction) = group.split_at(total_terms.min(group.len()));
        out.coefficients
            .extend(linear.iter().map(|&sum| sum as f32));
        if cubic {
            out.cubic_corrections
                .extend(correction.iter().map(|&sum| sum as f32));
        }
    }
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
    /// at the ends the cubic names a zone twice, with weight 0 in the repeated slot.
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
            let folded = |of: &dyn Fn(usize) -> f64, t: usize| -> f32 {
                (0..4)
                    .map(|k| {
                        of(k) * ghost.coefficients[weights.zones[k] as usize * total + t] as f64
                    })
                    .sum::<f64>() as f32
            };
            for t in 0..total {
                let linear = folded(&|k| weights.fallback_weights[k], t);
                assert_eq!(groups.coefficients[t], linear, "{mode:?} term {t}");
                if mode == InterpolationMode::CatmullRom {
                    let correction =
                        folded(&|k| weights.weights[k] - weights.fallback_weights[k], t);
                    assert_eq!(groups.cubic_corrections[t], correction, "term {t}");
                }
            }
            if mode == InterpolationMode::Linear {
                assert!(groups.cubic_corrections.is_empty());
                assert!(groups.outer_zone_groups.is_empty());
            } else {
                // At 0.2 the one outer zone is zone 2: zone 0, named again for the missing
                // centre before it, has weight 0 there (a one-sided tangent).
                assert_eq!(weights.weights[0], 0.0);
                assert_eq!(groups.outer_zone_groups, vec![0]);
                assert_eq!(groups.outer_zone_coefficients.len(), total);
            }
        }
    }

    /// A dark outer zone (τ coefficients 0) makes the blend the linear one: no corrections.
    #[test]
    fn a_dark_outer_zone_leaves_the_linear_blend() {
        let mut ghost = ghost_table_with_moving_domains();
        let total = ghost.total_terms();
        let tau_start: usize = ghost.output_terms.iter().take(4).map(Vec::len).sum();
        let tau_count = ghost.output_terms[4].len();
        assert!(tau_count > 0);
        ghost.coefficients[2 * total + tau_start..2 * total + tau_start + tau_count]
            .iter_mut()
            .for_each(|c| *c = 0.0);
        let weights = zone_weights(&[0.0, 1.0, 2.0], 0.2, InterpolationMode::CatmullRom);
        let mut groups = NormalizationGroups::default();
        group_zones_by_normalization(&ghost, &weights, 0, &mut groups, &mut Vec::new());
        assert!(groups.cubic_corrections.is_empty());
        assert!(groups.outer_zone_groups.is_empty());
        let linear = zone_weights(&[0.0, 1.0, 2.0], 0.2, InterpolationMode::Linear);
        let mut linear_groups = NormalizationGroups::default();
        group_zones_by_normalization(&ghost, &linear, 0, &mut linear_groups, &mut Vec::new());
        assert_eq!(groups.coefficients, linear_groups.coefficients);
    }
}
