//! Tests of zone interpolation and the CPU evaluator against independent truth: stored
//! coefficients, direct polynomial evaluation in f64, rotation, and the f32 error bound.

use flarefit_schemas::coefficient_table::{Output, OUTPUT_COUNT};

use crate::coefficient_interpolation::{interpolate_coefficients, interpolate_domain};
use crate::flare_table::FlareTable;
use crate::grid_evaluation::{evaluate_ray_grids, evaluate_ray_grids_by, RowEvaluation};
use crate::light::Light;
use crate::precision_bound::f32_error_bound;
use crate::prepared_light::{prepare_lights, PreparedLight};
use crate::ray_grid::{grid_coordinate, RaySample};
use crate::scalar::EvalScalar;
use crate::test_tables::{header, random_ghost, table};
use crate::zone_blend_evaluation::{OUTER_ZONE_DOMAIN_MARGIN, OUTER_ZONE_TRUST_BAND};
use crate::zone_interpolation::InterpolationMode;

const MODES: [InterpolationMode; 2] = [InterpolationMode::Linear, InterpolationMode::CatmullRom];

fn random_table() -> FlareTable {
    let header = header(5, 0.0, 40.0, &[450.0, 550.0, 650.0]);
    let ghosts = (0..3)
        .map(|g| random_ghost(&header, [g + 3, g], 6 + g as usize, 11 + g as u64))
        .collect();
    table(header, ghosts)
}

fn lights(
    table: &FlareTable,
    angles: &[(f64, f64)],
    mode: InterpolationMode,
) -> Vec<PreparedLight> {
    let lights: Vec<Light> = angles
        .iter()
        .map(|&(theta, phi)| Light::white(theta, phi, 1.0))
        .collect();
    prepare_lights(&lights, &table.header().zone_angles_deg, mode).unwrap()
}

#[test]
fn interpolation_at_a_zone_centre_reproduces_that_zones_coefficients() {
    let table = random_table();
    for mode in MODES {
        for (zone, angle) in table
            .header()
            .zone_angles_deg
            .clone()
            .into_iter()
            .enumerate()
        {
            let light = &lights(&table, &[(angle as f64, 0.0)], mode)[0];
            for ghost in table.ghosts() {
                for wavelength in 0..3 {
                    let stored: Vec<f32> = (0..OUTPUT_COUNT)
                        .flat_map(|o| ghost.coefficients_of(zone, wavelength, o).unwrap().to_vec())
                        .collect();
                    let mut blended32 = Vec::new();
                    interpolate_coefficients::<f32>(
                        ghost,
                        &light.weights,
                        wavelength,
                        &mut blended32,
                    );
                    assert_eq!(blended32, stored, "{mode:?} zone {zone}");
                    let mut blended64 = Vec::new();
                    interpolate_coefficients::<f64>(
                        ghost,
                        &light.weights,
                        wavelength,
                        &mut blended64,
                    );
                    let widened: Vec<f64> = stored.iter().map(|&c| c as f64).collect();
                    assert_eq!(
                        blended64, widened,
                        "{mode:?} zone {zone} weights {:?}",
                        light.weights
                    );
                }
                assert_eq!(
                    interpolate_domain(ghost, &light.weights),
                    ghost.domains[zone]
                );
            }
        }
    }
}

#[test]
fn between_zones_the_linear_blend_is_the_weighted_mean() {
    let table = random_table();
    let light = &lights(&table, &[(25.0, 0.0)], InterpolationMode::Linear)[0];
    let ghost = &table.ghosts()[1];
    let mut blended = Vec::new();
    interpolate_coefficients::<f64>(ghost, &light.weights, 2, &mut blended);
    let at = |zone: usize| -> Vec<f64> {
        (0..OUTPUT_COUNT)
            .flat_map(|o| {
                ghost
                    .coefficients_of(zone, 2, o)
                    .unwrap()
                    .iter()
                    .map(|&c| c as f64)
                    .collect::<Vec<_>>()
            })
            .collect()
    };
    let (low, high) = (at(2), at(3));
    for (k, value) in blended.iter().enumerate() {
        assert!((value - (0.5 * low[k] + 0.5 * high[k])).abs() < 1e-12);
    }
    let domain = interpolate_domain(ghost, &light.weights);
    let mean = 0.5 * (ghost.domains[2].x_max_mm + ghost.domains[3].x_max_mm);
    assert!((domain.x_max_mm - mean).abs() < 1e-6);
}

/// Output `output` of `ghost` structure at (x_p, y_p) by direct summation with `powi`.
fn direct_value(
    table: &FlareTable,
    ghost: usize,
    coefficients: &[f64],
    output: usize,
    x_p: f64,
    y_p: f64,
) -> f64 {
    let structure = &table.structures()[ghost];
    let r_p = x_p.hypot(y_p);
    let inputs = [x_p, y_p, r_p, 1.0 - r_p];
    (structure.output_term_starts[output]..structure.output_term_starts[output + 1])
        .map(|t| {
            let m = structure.monomials[structure.term_monomials[t] as usize];
            coefficients[t] * (0..4).map(|j| inputs[j].powi(m[j] as i32)).product::<f64>()
        })
        .sum()
}

/// Each grid ray lies at an entrance point of the blended domain; every zone of the blend
/// evaluates its own polynomial there, in its own normalized coordinates, and the outputs are
/// blended with the zone weights.
#[test]
fn the_f64_evaluator_matches_direct_summation() {
    let table = random_table();
    for mode in MODES {
        let lights = lights(&table, &[(13.0, 0.0)], mode);
        let weights = &lights[0].weights;
        let grid = evaluate_ray_grids::<f64>(&table, &lights, 9).unwrap();
        for (slot_index, slot) in grid.slots.iter().enumerate() {
            let ghost = &table.ghosts()[slot.ghost];
            let domain = interpolate_domain(ghost, weights);
            let total = ghost.total_terms();
            let zone_coefficients = |zone: usize| -> Vec<f64> {
                let start = (zone * ghost.wavelength_count() + slot.wavelength) * total;
                ghost.coefficients[start..start + total]
                    .iter()
                    .map(|&c| c as f64)
                    .collect()
            };
            for (ray, sample) in grid.grid(slot_index).iter().enumerate() {
                let (x_p, y_p) = (grid_coordinate(ray % 9, 9), grid_coordinate(ray / 9, 9));
                let [x_mm, y_mm] = domain.denormalize(x_p, y_p);
                let zone_outputs: Vec<[f64; OUTPUT_COUNT]> = (0..4)
                    .map(|k| {
                        let zone = weights.zones[k] as usize;
                        let [u, v, _, _] = ghost.domains[zone].normalized_inputs(x_mm, y_mm);
                        std::array::from_fn(|output| {
                            direct_value(&table, slot.ghost, &zone_coefficients(zone), output, u, v)
                        })
                    })
                    .collect();
                // The trust: every zone's 1 inside its domain, 0 from the margin past it on;
                // the outer zones' also 1 up to ρ² = 1, 0 from 1 + band on.
                let cubic = (0..4).any(|k| weights.weights[k] != weights.fallback_weights[k]);
                let inside = |k: usize| {
                    let zone = weights.zones[k] as usize;
                    let [u, v, _, _] = ghost.domains[zone].normalized_inputs(x_mm, y_mm);
                    (1.0 + OUTER_ZONE_DOMAIN_MARGIN - u.abs().max(v.abs()))
                        / OUTER_ZONE_DOMAIN_MARGIN
                };
                let every_zone = (0..4)
                    .filter(|&k| {
                        cubic && (weights.weights[k] != 0.0 || weights.fallback_weights[k] != 0.0)
                    })
                    .map(|k| inside(k).clamp(0.0, 1.0))
                    .fold(1.0f64, f64::min);
                let trust = (0..4)
                    .filter(|&k| weights.fallback_weights[k] == 0.0 && weights.weights[k] != 0.0)
                    .map(|k| {
                        let largest = zone_outputs[k][5..]
                            .iter()
                            .fold(f64::NEG_INFINITY, |a, &b| a.max(b));
                        ((1.0 + OUTER_ZONE_TRUST_BAND - largest) / OUTER_ZONE_TRUST_BAND)
                            .clamp(0.0, 1.0)
                    })
                    .fold(every_zone, f64::min);
                // The cubic blends the sensor position (outputs 2 and 3), the rest linearly.
                let direct: [f64; OUTPUT_COUNT] = std::array::from_fn(|output| {
                    (0..4)
                        .map(|k| {
                            let (w, l) = (weights.weights[k], weights.fallback_weights[k]);
                            let weight = if output == 2 || output == 3 {
                                l + trust * (w - l)
                            } else {
                                l
                            };
                            weight * zone_outputs[k][output]
                        })
                        .sum()
                });
                // ρ² is the largest of the blended squared rim ratios, clamped at 0
                // (compared squared: the root amplifies rounding near 0).
                let pairs = [
                    (sample.stop[0], direct[0]),
                    (sample.stop[1], direct[1]),
                    (sample.sensor_mm[0], direct[2]),
                    (sample.sensor_mm[1], direct[3]),
                    (sample.tau, direct[4]),
                    (
                        sample.rho * sample.rho,
                        direct[5..]
                            .iter()
                            .fold(f64::NEG_INFINITY, |a, &b| a.max(b))
                            .max(0.0),
                    ),
                ];
                for (output, (value, direct)) in pairs.into_iter().enumerate() {
                    assert!(
                        (value - direct).abs() <= 1e-12 * (1.0 + direct.abs()),
                        "{mode:?} output {output}: {value} vs {direct}"
                    );
                }
            }
        }
    }
}

/// A sample's first five outputs and ρ² (the largest squared rim ratio, clamped at 0).
fn outputs_of<S: EvalScalar>(sample: &RaySample<S>) -> [S; 6] {
    [
        sample.stop[0],
        sample.stop[1],
        sample.sensor_mm[0],
        sample.sensor_mm[1],
        sample.tau,
        sample.rho * sample.rho,
    ]
}

/// The largest |f32 − f64| of any output of any ray over the a-priori bound, for `table`
/// under `lights` on a G × G grid with `method`; fails where a ray exceeds the bound.
fn worst_f32_error_over_bound(
    table: &FlareTable,
    lights: &[PreparedLight],
    grid_size: usize,
    method: RowEvaluation,
) -> f64 {
    let grid64 = evaluate_ray_grids::<f64>(table, lights, grid_size).unwrap();
    let grid32 = evaluate_ray_grids_by::<f32>(table, lights, grid_size, method).unwrap();
    let mut worst_ratio = 0.0f64;
    for (slot_index, slot) in grid64.slots.iter().enumerate() {
        let bound = f32_error_bound(
            &table.ghosts()[slot.ghost],
            &table.structures()[slot.ghost],
            &lights[slot.light].weights,
            slot.wavelength,
        );
        for (a, b) in grid32.grid(slot_index).iter().zip(grid64.grid(slot_index)) {
            for (output, (x, y)) in outputs_of(a).iter().zip(outputs_of(b)).enumerate() {
                // ρ² is off by at most the largest squared ratio's bound, plus the
                // rounding of the f32 square root and square (3 · 2⁻²⁴ of ρ²).
                let allowed = if output == 5 {
                    bound[5..].iter().fold(0.0f64, |a, &b| a.max(b))
                        + 3.0 * 2f64.powi(-24) * y.max(1.0)
                } else {
                    bound[output]
                };
                let ratio = (*x as f64 - y).abs() / allowed;
                assert!(
                    ratio <= 1.0,
                    "{method:?} {}: |{x} − {y}| above bound {allowed}",
                    Output::ALL[output].name(),
                );
                worst_ratio = worst_ratio.max(ratio);
            }
        }
    }
    worst_ratio
}

#[test]
fn the_f32_evaluator_stays_within_the_stated_bound_of_f64() {
    let table = random_table();
    let mut worst_ratio = 0.0f64;
    for mode in MODES {
        let lights = lights(&table, &[(0.0, 0.0), (17.3, 0.0), (40.0, 0.0)], mode);
        // The default path (fused where the CPU has AVX2 and FMA) and the unfused packets.
        for method in [RowEvaluation::Packets, RowEvaluation::UnfusedPackets] {
            worst_ratio = worst_ratio.max(worst_f32_error_over_bound(&table, &lights, 33, method));
        }
    }
    eprintln!("f32 vs f64: largest error is {worst_ratio:.3} of the a-priori bound");
    assert!(
        worst_ratio > 0.0,
        "f32 and f64 grids are identical: the f32 path is not f32"
    );
}

/// `random_table` with every zone of each ghost over the domain of its first zone: the
/// zones of a blend share one normalization.
fn random_table_with_shared_domains() -> FlareTable {
    let table = random_table();
    let ghosts = table
        .ghosts()
        .iter()
        .map(|ghost| {
            let mut ghost = ghost.clone();
            let first = ghost.domains[0];
            ghost.domains.iter_mut().for_each(|d| *d = first);
            ghost
        })
        .collect();
    crate::test_tables::table(table.header().clone(), ghosts)
}

/// The default f32 path, where zone domains match (one polynomial per ray, coefficients
/// blended) and where they differ (one per zone), stays within the a-priori bound of f64,
/// between zone centres and at them, on grids that are not a whole number of packets; and
/// where the CPU has AVX2 and FMA it is the fused path (other bits than the unfused ones).
#[test]
fn the_default_f32_path_stays_within_the_bound_where_zone_domains_match_and_where_they_differ() {
    use crate::fused_grid_evaluation::fused_evaluation_available;
    use crate::normalization_groups::{group_zones_by_normalization, NormalizationGroups};
    let angles = [(13.0, 0.0), (20.0, 0.0), (26.5, 0.0)];
    for (shared, table) in [
        (false, random_table()),
        (true, random_table_with_shared_domains()),
    ] {
        for mode in MODES {
            let lights = lights(&table, &angles, mode);
            let mut groups = NormalizationGroups::default();
            group_zones_by_normalization(
                &table.ghosts()[0],
                &lights[0].weights,
                0,
                &mut groups,
                &mut Vec::new(),
            );
            let blended_zones = crate::zone_blend_evaluation::weighted_zones(
                &table.ghosts()[0],
                &lights[0].weights,
                0,
            )
            .count();
            assert!(blended_zones >= 2, "13° lies between zone centres");
            let expected_groups = if shared { 1 } else { blended_zones };
            assert_eq!(groups.group_count(), expected_groups, "{mode:?}");
            let mut worst = 0.0f64;
            for grid in [9, 33] {
                worst = worst.max(worst_f32_error_over_bound(
                    &table,
                    &lights,
                    grid,
                    RowEvaluation::Packets,
                ));
            }
            eprintln!("shared domains {shared}, {mode:?}: worst {worst:.4} of the bound");
            assert!(worst > 0.0);
            let default = evaluate_ray_grids::<f32>(&table, &lights, 33).unwrap();
            let unfused =
                evaluate_ray_grids_by::<f32>(&table, &lights, 33, RowEvaluation::UnfusedPackets)
                    .unwrap();
            let differing = default
                .samples
                .iter()
                .zip(&unfused.samples)
                .filter(|(a, b)| {
                    outputs_of(*a).map(f32::to_bits) != outputs_of(*b).map(f32::to_bits)
                })
                .count();
            if fused_evaluation_available() {
                assert!(differing > 0, "the default path gave the unfused bits");
            } else {
                assert_eq!(differing, 0);
            }
        }
    }
}

/// The default f32 path gives the same bits on every call, and a grid's bits do not depend
/// on the other lights of the frame.
#[test]
fn the_default_f32_path_is_deterministic_and_each_grid_independent_of_the_frame() {
    let table = random_table();
    let mode = InterpolationMode::CatmullRom;
    let both = lights(&table, &[(13.3, 40.0), (37.9, -120.0)], mode);
    for grid in [2, 17] {
        let frame = evaluate_ray_grids::<f32>(&table, &both, grid).unwrap();
        let again = evaluate_ray_grids::<f32>(&table, &both, grid).unwrap();
        let bits = |g: &crate::ray_grid::RayGrid<f32>| -> Vec<[u32; 6]> {
            g.samples
                .iter()
                .map(|s| outputs_of(s).map(f32::to_bits))
                .collect()
        };
        assert_eq!(bits(&frame), bits(&again));
        let per_light = frame.samples.len() / 2;
        for (index, light) in both.iter().enumerate() {
            let alone =
                evaluate_ray_grids::<f32>(&table, std::slice::from_ref(light), grid).unwrap();
            assert_eq!(
                bits(&alone),
                bits(&frame)[index * per_light..(index + 1) * per_light].to_vec()
            );
        }
    }
}

#[test]
fn rotating_the_light_by_phi_rotates_every_predicted_position() {
    let table = random_table();
    for phi in [37.0f64, -90.0, 180.0] {
        let lights = lights(
            &table,
            &[(21.0, 0.0), (21.0, phi)],
            InterpolationMode::CatmullRom,
        );
        let grid = evaluate_ray_grids::<f64>(&table, &lights, 7).unwrap();
        let per_light = grid.slots.len() / 2;
        let (sin, cos) = phi.to_radians().sin_cos();
        let rotate = |[x, y]: [f64; 2]| [cos * x - sin * y, sin * x + cos * y];
        for slot in 0..per_light {
            for (a, b) in grid.grid(slot).iter().zip(grid.grid(slot + per_light)) {
                for (expected, got) in
                    [(rotate(a.sensor_mm), b.sensor_mm), (rotate(a.stop), b.stop)]
                {
                    assert!(
                        (expected[0] - got[0]).abs() < 1e-12
                            && (expected[1] - got[1]).abs() < 1e-12
                    );
                }
                assert_eq!((a.tau, a.rho), (b.tau, b.rho));
            }
        }
    }
}

#[test]
fn angles_beyond_the_table_are_clamped_to_its_last_zone_and_reported() {
    let table = random_table();
    let clamped = lights(&table, &[(55.0, 10.0)], InterpolationMode::Linear);
    let edge = lights(&table, &[(40.0, 10.0)], InterpolationMode::Linear);
    let report = clamped[0].clamp.expect("55° is beyond the 40° zone");
    assert_eq!((report.requested_deg, report.used_deg), (55.0, 40.0));
    assert!(edge[0].clamp.is_none());
    let a = evaluate_ray_grids::<f64>(&table, &clamped, 5).unwrap();
    let b = evaluate_ray_grids::<f64>(&table, &edge, 5).unwrap();
    assert_eq!(a, b);
    assert_eq!(clamped[0].angles.incidence_rad, 40f64.to_radians());
}

#[test]
fn bad_grid_sizes_and_lights_are_errors() {
    let table = random_table();
    let lights_ok = lights(&table, &[(5.0, 0.0)], InterpolationMode::Linear);
    for size in [0, 1, 1025] {
        let error = evaluate_ray_grids::<f32>(&table, &lights_ok, size).unwrap_err();
        assert!(error.to_string().contains("grid_size"), "{error}");
    }
    let dark = Light {
        intensity: -1.0,
        ..Light::white(5.0, 0.0, 1.0)
    };
    let error = prepare_lights(
        &[dark],
        &table.header().zone_angles_deg,
        InterpolationMode::Linear,
    )
    .unwrap_err();
    assert!(error.to_string().contains("light.intensity"), "{error}");
}

/// The unfused packet evaluator gives the one-ray evaluator's bits on whole grids: every light,
/// ghost, wavelength and ray, odd grid sizes included (rows that are not a whole number of
/// packets).
#[test]
fn packets_and_one_ray_at_a_time_give_the_same_bits() {
    let table = random_table();
    for mode in MODES {
        let lights = lights(&table, &[(0.0, 0.0), (13.3, 40.0), (37.9, -120.0)], mode);
        for grid in [2, 9, 16] {
            let packets =
                evaluate_ray_grids_by::<f32>(&table, &lights, grid, RowEvaluation::UnfusedPackets)
                    .unwrap();
            let one_ray =
                evaluate_ray_grids_by::<f32>(&table, &lights, grid, RowEvaluation::OneRayAtATime)
                    .unwrap();
            assert_eq!(packets.samples.len(), one_ray.samples.len());
            for (p, o) in packets.samples.iter().zip(&one_ray.samples) {
                let bits = |s: &RaySample<f32>| outputs_of(s).map(f32::to_bits);
                assert_eq!(bits(p), bits(o), "{mode:?}, grid {grid}");
            }
            let packets =
                evaluate_ray_grids_by::<f64>(&table, &lights, grid, RowEvaluation::UnfusedPackets)
                    .unwrap();
            let one_ray =
                evaluate_ray_grids_by::<f64>(&table, &lights, grid, RowEvaluation::OneRayAtATime)
                    .unwrap();
            for (p, o) in packets.samples.iter().zip(&one_ray.samples) {
                let bits = |s: &RaySample<f64>| outputs_of(s).map(f64::to_bits);
                assert_eq!(bits(p), bits(o), "{mode:?}, grid {grid}");
            }
        }
    }
}

#[test]
fn lights_prepared_over_the_table_equal_those_over_its_zone_angles() {
    let table = random_table();
    let lights = [Light::white(7.5, 20.0, 1.0), Light::white(55.0, -90.0, 2.0)];
    for mode in MODES {
        let over_table = prepare_lights(&lights, &table, mode).unwrap();
        let over_angles = prepare_lights(&lights, &table.header().zone_angles_deg, mode).unwrap();
        let over_slice =
            prepare_lights(&lights, table.header().zone_angles_deg.as_slice(), mode).unwrap();
        assert_eq!(over_table, over_angles);
        assert_eq!(over_table, over_slice);
        // 55° is past the table's 40°: clamped over the table as over the angles.
        assert!(over_table[1].clamp.is_some());
    }
}

#[test]
fn a_ray_sample_is_valid_by_the_culling_rule_whatever_its_rotation() {
    use crate::ghost_culling::predicted_valid;
    let samples = [
        ([0.3, 0.4], 0.5, 0.9),
        ([0.6, 0.8], 0.5, 0.9),
        ([0.61, 0.8], 0.5, 0.9),
        ([0.1, 0.1], 0.0, 0.2),
        ([0.1, 0.1], 0.4, 1.0),
        ([0.1, 0.1], 0.4, 1.01),
    ];
    for (stop, tau, rho) in samples {
        let squared = rho * rho;
        let outputs = [
            stop[0],
            stop[1],
            3.0,
            -2.0,
            tau,
            0.25 * squared,
            squared,
            0.0,
            0.5 * squared,
        ];
        let expected = predicted_valid(&outputs);
        let sample = RaySample::<f64> {
            sensor_mm: [3.0, -2.0],
            stop,
            tau,
            rho,
        };
        assert_eq!(sample.predicted_valid(), expected, "{sample:?}");
        // The same ray at azimuth 30° (stop rotated): same verdict, in f32 too away from
        // the rim.
        let (sin, cos) = 30f64.to_radians().sin_cos();
        let rotated = RaySample::<f64> {
            stop: [cos * stop[0] - sin * stop[1], sin * stop[0] + cos * stop[1]],
            ..sample
        };
        let radius = stop[0].hypot(stop[1]);
        if (radius - 1.0).abs() > 1e-6 {
            assert_eq!(rotated.predicted_valid(), expected, "{rotated:?}");
            let single = RaySample::<f32> {
                sensor_mm: [3.0, -2.0],
                stop: rotated.stop.map(|v| v as f32),
                tau: tau as f32,
                rho: rho as f32,
            };
            assert_eq!(single.predicted_valid(), expected, "{single:?}");
        }
    }
}

/// A grid evaluated into storage that held another frame (other lights and grid size)
/// gives a fresh grid's bits, and a second frame of the same size reuses the storage.
#[test]
fn evaluating_into_a_used_grid_gives_a_fresh_grids_bits_without_reallocating() {
    use crate::grid_evaluation::evaluate_ray_grids_into;
    let table = random_table();
    let mode = InterpolationMode::Linear;
    let earlier = lights(&table, &[(3.0, 10.0), (25.0, 0.0), (31.0, 90.0)], mode);
    let now = lights(&table, &[(13.3, 40.0), (37.9, -120.0)], mode);
    let fresh = evaluate_ray_grids::<f32>(&table, &now, 11).unwrap();
    let mut reused = evaluate_ray_grids::<f32>(&table, &earlier, 17).unwrap();
    evaluate_ray_grids_into(&table, &now, 11, RowEvaluation::Packets, &mut reused).unwrap();
    assert_eq!(reused.grid_size, fresh.grid_size);
    assert_eq!(reused.slots.len(), fresh.slots.len());
    assert_eq!(reused.samples.len(), fresh.samples.len());
    for (a, b) in reused.samples.iter().zip(&fresh.samples) {
        assert_eq!(
            outputs_of(a).map(f32::to_bits),
            outputs_of(b).map(f32::to_bits)
        );
    }
    let storage = reused.samples.as_ptr();
    evaluate_ray_grids_into(&table, &now, 11, RowEvaluation::Packets, &mut reused).unwrap();
    assert_eq!(
        reused.samples.as_ptr(),
        storage,
        "the second frame reallocated"
    );
    assert!(evaluate_ray_grids_into(&table, &now, 1, RowEvaluation::Packets, &mut reused).is_err());
    assert_eq!(
        reused.samples.len(),
        fresh.samples.len(),
        "an error left the grid as it was"
    );
}
