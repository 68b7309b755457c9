//! Choosing, per ghost, the lens rims that get a rim-ratio output of their own.
//!
//! The runtime draws a ray when its largest rim ratio ρ is at most 1. ρ is a maximum over
//! the rims a path crosses, kinked where the deciding rim changes; fitting one polynomial
//! to it misplaces the clipped edge there. Each of the three rims that decide most of the
//! ghost's clipped edge therefore gets its own smooth output (`rho_sq_1` … `rho_sq_3`:
//! squared ratios, smooth even where the ray crosses the interface on its axis), the other
//! rims share `rho_sq_rest`, and the runtime takes the maximum (see `lenses::RimGroups`).
//!
//! The choice is per ghost, not per zone: the runtime blends neighbouring zones'
//! coefficients output by output, so an output must mean the same rim in every zone.

use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::{OpticalSystem, RimGroups, SHARED_RIM_GROUP};
use flarefit_schemas::coefficient_table::{SamplingDomain, DEDICATED_RIM_COUNT, NO_RIM_INTERFACE};
use rayon::prelude::*;

use super::sample_classification::FITTED_SENSOR_MARGIN;
use super::sample_weights::RELATIVE_RADIUS_BAND;
use super::zone_block::{grid_position_mm, GhostTracer};

/// Rays per side of the grid traced over each zone's domain to choose the rims.
pub const RIM_SELECTION_GRID: usize = 16;

/// Most zones (evenly spread over those given) traced to choose the rims.
pub const RIM_SELECTION_ZONES: usize = 48;

/// The clear semi-aperture (mm) of every interface of `system` whose rim clips rays; `None`
/// for the stop, which the outputs (x_a, y_a) judge.
pub fn rim_semi_apertures_mm(system: &OpticalSystem) -> Vec<Option<f64>> {
    system
        .interfaces
        .iter()
        .map(|interface| (!interface.is_stop).then_some(interface.semi_aperture_mm))
        .collect()
}

/// How often each rim lies within the band around 1 on rays at the edge of the valid
/// region: rays that reach the end plane within the fitted sensor margin, with the stop
/// radius and every rim ratio at most 1 + band. Counted on a
/// [`RIM_SELECTION_GRID`]² grid over each of `zones` ((beam angle in rad, domain)) at the
/// middle wavelength; summed over zones in order, so the counts do not depend on threads.
pub fn rim_edge_counts(tracer: &GhostTracer, zones: &[(f64, SamplingDomain)]) -> Vec<u64> {
    let rims = &tracer.rim_semi_apertures_mm;
    let path = &tracer.paths[tracer.paths.len() / 2];
    let spread: Vec<(f64, SamplingDomain)> = if zones.len() > RIM_SELECTION_ZONES {
        (0..RIM_SELECTION_ZONES)
            .map(|i| zones[i * (zones.len() - 1) / (RIM_SELECTION_ZONES - 1)])
            .collect()
    } else {
        zones.to_vec()
    };
    let per_zone: Vec<Vec<u64>> = spread
        .par_iter()
        .map(|&(theta_rad, domain)| {
            let mut counts = vec![0u64; rims.len()];
            let mut ratios = vec![0.0f64; rims.len()];
            let n = RIM_SELECTION_GRID;
            for index in 0..n * n {
                let [x, y] = grid_position_mm(&domain, n, index % n, index / n);
                ratios.iter_mut().for_each(|r| *r = 0.0);
                let ray = beam_ray(theta_rad, tracer.entrance_z_mm, x, y);
                let trace = path.trace_observed(ray, |interface, point| {
                    if let Some(Some(semi_aperture)) = rims.get(interface) {
                        let ratio = point.x.hypot(point.y) / semi_aperture;
                        ratios[interface] = ratios[interface].max(ratio);
                    }
                });
                let Some(outputs) = trace.outputs else {
                    continue;
                };
                let on_sensor = (0..2).all(|axis| {
                    outputs.sensor_mm[axis].abs()
                        <= FITTED_SENSOR_MARGIN * tracer.sensor_half_mm[axis]
                });
                let stop_radius = outputs.stop_normalized[0].hypot(outputs.stop_normalized[1]);
                let largest = ratios.iter().fold(0.0f64, |a, &b| a.max(b));
                if !on_sensor
                    || stop_radius > 1.0 + RELATIVE_RADIUS_BAND
                    || largest > 1.0 + RELATIVE_RADIUS_BAND
                {
                    continue;
                }
                for (count, &ratio) in counts.iter_mut().zip(&ratios) {
                    if (ratio - 1.0).abs() <= RELATIVE_RADIUS_BAND {
                        *count += 1;
                    }
                }
            }
            counts
        })
        .collect();
    let mut total = vec![0u64; rims.len()];
    for counts in per_zone {
        total.iter_mut().zip(counts).for_each(|(t, c)| *t += c);
    }
    total
}

/// The rims with the largest counts (ties: the lower interface), at most one per dedicated
/// group, rims that were never at the edge left out.
pub fn rims_by_edge_count(counts: &[u64]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..counts.len()).filter(|&i| counts[i] > 0).collect();
    order.sort_by_key(|&i| (std::cmp::Reverse(counts[i]), i));
    order.truncate(SHARED_RIM_GROUP);
    order
}

/// The rim groups of `tracer`'s ghost over the lit `zones` ((beam angle in rad, domain)):
/// the three rims deciding most of its clipped edge get a group each.
pub fn select_rim_groups(tracer: &GhostTracer, zones: &[(f64, SamplingDomain)]) -> RimGroups {
    let counts = rim_edge_counts(tracer, zones);
    RimGroups::with_dedicated(counts.len(), &rims_by_edge_count(&counts))
}

/// The table's record of `groups` ([`flarefit_schemas::coefficient_table::GhostTable`]'s
/// `rim_interfaces`).
pub fn rim_interfaces_of(groups: &RimGroups) -> [u16; DEDICATED_RIM_COUNT] {
    let dedicated = groups.dedicated();
    std::array::from_fn(|k| {
        dedicated
            .get(k)
            .copied()
            .flatten()
            .map_or(NO_RIM_INTERFACE, |i| i as u16)
    })
}

/// The rim groups a table or dataset records as `rim_interfaces`, for a system of
/// `interface_count` interfaces.
pub fn rim_groups_of(
    interface_count: usize,
    rim_interfaces: [u16; DEDICATED_RIM_COUNT],
) -> RimGroups {
    let dedicated: Vec<usize> = rim_interfaces
        .iter()
        .take_while(|&&i| i != NO_RIM_INTERFACE)
        .map(|&i| i as usize)
        .collect();
    RimGroups::with_dedicated(interface_count, &dedicated)
}

#[cfg(test)]
mod tests {
    use super::*;
    use flarefit_lenses::library::load_library_lens;
    use flarefit_lenses::Ghost;

    #[test]
    fn the_most_frequent_edge_rims_are_chosen_and_recorded_both_ways() {
        assert_eq!(rims_by_edge_count(&[0, 5, 9, 5, 0]), vec![2, 1, 3]);
        assert_eq!(rims_by_edge_count(&[7, 5, 9, 5, 8]), vec![2, 4, 0]);
        assert_eq!(rims_by_edge_count(&[0, 0, 3]), vec![2]);
        assert!(rims_by_edge_count(&[0, 0]).is_empty());
        let groups = RimGroups::with_dedicated(6, &[4, 1, 5]);
        assert_eq!(rim_interfaces_of(&groups), [4, 1, 5]);
        assert_eq!(rim_groups_of(6, [4, 1, 5]), groups);
        let one = RimGroups::with_dedicated(6, &[3]);
        let only_three = [3, NO_RIM_INTERFACE, NO_RIM_INTERFACE];
        assert_eq!(rim_interfaces_of(&one), only_three);
        assert_eq!(rim_groups_of(6, only_three), one);
        assert_eq!(
            rim_groups_of(6, [NO_RIM_INTERFACE; DEDICATED_RIM_COUNT]),
            RimGroups::shared(6)
        );
    }

    /// On heliar-tronnier's bright ghost (3,0) the chosen rims are rims the rays meet at
    /// the edge of the valid region, and the stop is never one of them.
    #[test]
    fn the_chosen_rims_are_crossed_at_the_ghosts_edge() {
        let file = load_library_lens("heliar-tronnier").unwrap();
        let system = OpticalSystem::from_lens_file(&file, None).unwrap();
        let tracer = GhostTracer::new(&system, Ghost { a: 3, b: 0 }, &[550.0]);
        let domain = SamplingDomain {
            x_min_mm: -16.0,
            x_max_mm: 16.0,
            y_min_mm: -16.0,
            y_max_mm: 16.0,
        };
        let zones: Vec<(f64, SamplingDomain)> = [5.0f64, 15.0, 25.0]
            .iter()
            .map(|d| (d.to_radians(), domain))
            .collect();
        let counts = rim_edge_counts(&tracer, &zones);
        let stop = system.interfaces.iter().position(|i| i.is_stop).unwrap();
        assert_eq!(counts[stop], 0);
        let groups = select_rim_groups(&tracer, &zones);
        let dedicated = groups.dedicated();
        let first = dedicated[0].expect("a rim clips ghost (3,0)");
        assert!(counts[first] > 0);
        assert!(counts.iter().all(|&c| c <= counts[first]));
        assert_eq!(select_rim_groups(&tracer, &zones), groups);
    }
}
