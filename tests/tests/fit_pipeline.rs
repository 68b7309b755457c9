//! The fitting pipeline end to end on heliar-tronnier with a small config: held-out
//! accuracy against the exact tracer, byte-identical tables across thread counts, and
//! fitting from a written dataset gives the same table as tracing.

use flarefit::fitting::{fit_lens, FitProgress};
use flarefit::lens_argument::resolve_lens_argument;
use flarefit::solver::{evaluate_polynomial, Monomial};
use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::{Ghost, PreparedPath, RayPath, RayStatus};
use flarefit_schemas::coefficient_table::CoefficientTable;
use flarefit_schemas::fit_config::{FitConfig, ZoneConfig, ZoneRefinementConfig};

fn small_config() -> FitConfig {
    let mut config = FitConfig::quick_preset();
    config.zones = ZoneConfig {
        min_deg: 0.0,
        max_deg: 12.0,
        count: 4,
        // A few zones added between the 4° ones: every test of the pipeline below (thread
        // counts, datasets, held-out rays) runs through the zone refinement too.
        refine: ZoneRefinementConfig {
            max_added_zones: 3,
            max_depth: 2,
            ..ZoneRefinementConfig::default()
        },
    };
    config.wavelengths_nm = vec![480.0, 620.0];
    config.grid = 32;
    config.probe_grid = 24;
    config.search.selection_zones = 3;
    config.search.selection_samples = 600;
    config
}

fn fit_heliar(config: &FitConfig) -> CoefficientTable {
    let lens = resolve_lens_argument("heliar-tronnier").unwrap();
    fit_lens(
        &lens.file,
        lens.position.as_deref(),
        &lens.system,
        config,
        None,
        &FitProgress::hidden(),
    )
    .unwrap()
    .0
}

/// A deterministic pseudo-random sequence in [0, 1) (held-out pupil samples).
fn unit_sequence(count: usize, mut state: u64) -> Vec<f64> {
    (0..count)
        .map(|_| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect()
}

#[test]
fn fitted_heliar_predicts_held_out_rays_of_the_exact_tracer() {
    let config = small_config();
    let table = fit_heliar(&config);
    let lens = resolve_lens_argument("heliar-tronnier").unwrap();
    let system = &lens.system;
    assert_eq!(table.ghosts.len(), 13);
    let entrance_z = table.header.entrance_plane_z_mm as f64;
    let half = [
        0.5 * system.sensor_size_mm[0],
        0.5 * system.sensor_size_mm[1],
    ];
    let mut sum_squared = 0.0;
    let mut count = 0usize;
    let mut worst_ghost = (0.0f64, [0u16; 2]);
    for ghost_table in &table.ghosts {
        let [a, b] = ghost_table.interfaces;
        let ghost = Ghost {
            a: a as usize,
            b: b as usize,
        };
        let sets: Vec<Vec<Monomial>> = (0..2)
            .map(|o| {
                ghost_table
                    .monomials_of(2 + o)
                    .unwrap()
                    .into_iter()
                    .map(Monomial::new)
                    .collect()
            })
            .collect();
        let (mut ghost_sum, mut ghost_count) = (0.0, 0usize);
        for (zone, &angle) in table.header.zone_angles_deg.iter().enumerate() {
            let domain = ghost_table.domains[zone];
            for (wavelength_index, &wavelength) in table.header.wavelengths_nm.iter().enumerate() {
                let path = PreparedPath::new(
                    system,
                    &RayPath::ghost(system.interface_count(), ghost),
                    wavelength as f64,
                );
                let xs = unit_sequence(300, 17 + zone as u64 * 31 + wavelength_index as u64);
                let ys = unit_sequence(300, 9001 + zone as u64 * 37 + wavelength_index as u64);
                for (u, v) in xs.iter().zip(&ys) {
                    let [x, y] = domain.denormalize(2.0 * u - 1.0, 2.0 * v - 1.0);
                    let trace = path.trace(beam_ray((angle as f64).to_radians(), entrance_z, x, y));
                    let Some(out) = trace.outputs else { continue };
                    let on_sensor =
                        out.sensor_mm[0].abs() <= half[0] && out.sensor_mm[1].abs() <= half[1];
                    if trace.status != RayStatus::ReachedSensor || !on_sensor {
                        continue;
                    }
                    let inputs = domain.normalized_inputs(x, y);
                    for axis in 0..2 {
                        let coefficients: Vec<f64> = ghost_table
                            .coefficients_of(zone, wavelength_index, 2 + axis)
                            .unwrap()
                            .iter()
                            .map(|&c| c as f64)
                            .collect();
                        let predicted = evaluate_polynomial(&sets[axis], &coefficients, &inputs);
                        let error = predicted - out.sensor_mm[axis];
                        ghost_sum += error * error;
                        ghost_count += 1;
                    }
                }
            }
        }
        if ghost_count > 0 {
            let rmse = (ghost_sum / ghost_count as f64).sqrt();
            if rmse > worst_ghost.0 {
                worst_ghost = (rmse, ghost_table.interfaces);
            }
        }
        sum_squared += ghost_sum;
        count += ghost_count;
    }
    let rmse = (sum_squared / count as f64).sqrt();
    let pixel = system.sensor_size_mm[0] / 1920.0;
    println!("held-out sensor RMSE over {count} coordinates: {rmse:.3e} mm ({:.3} px at 1920 px); worst ghost {:?}: {:.3e} mm", rmse / pixel, worst_ghost.1, worst_ghost.0);
    assert!(count > 10_000, "too few held-out rays: {count}");
    // Measured for this small config (4 zones, 32² grid, 8 terms): 2.0e-3 mm (0.074 px).
    assert!(rmse < 5e-3, "held-out sensor RMSE {rmse} mm");
}

/// The sensor outputs take `max_sensor_terms`, `rho_sq_rest` `max_rest_rim_terms`, every
/// other output `max_terms`; heliar's sensor positions and rest rims need more than four
/// terms, so a budget that was not applied shows.
#[test]
fn sensor_and_rest_rim_outputs_use_their_own_term_budgets() {
    let mut config = small_config();
    config.search.max_terms = 4;
    config.search.max_sensor_terms = 9;
    config.search.max_rest_rim_terms = 7;
    let table = fit_heliar(&config);
    let mut most = [0usize; 9];
    for ghost in &table.ghosts {
        for (output, terms) in ghost.output_terms.iter().enumerate() {
            let budget = match output {
                2 | 3 => 9,
                8 => 7,
                _ => 4,
            };
            assert!(
                terms.len() <= budget,
                "{:?} output {output}",
                ghost.interfaces
            );
            most[output] = most[output].max(terms.len());
        }
    }
    assert!(most[2].max(most[3]) > 4 && most[8] > 4, "{most:?}");
}

#[test]
fn tables_are_byte_identical_across_thread_counts() {
    let config = small_config();
    let bytes_with = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| fit_heliar(&config).to_bytes().unwrap())
    };
    let one = bytes_with(1);
    let two = bytes_with(2);
    assert_eq!(one.len(), two.len());
    assert!(one == two, "tables differ between 1 and 2 threads");
    let mut other_seed = config.clone();
    other_seed.seed += 1;
    assert!(
        fit_heliar(&other_seed).to_bytes().unwrap() != one,
        "the seed must matter (subsampling)"
    );
}

#[test]
fn fitting_from_a_written_dataset_equals_fitting_by_tracing() {
    let mut config = small_config();
    config.zones.count = 2;
    config.grid = 20;
    let directory = tempfile::tempdir().unwrap();
    let lens = resolve_lens_argument("heliar-tronnier").unwrap();
    flarefit::commands::dataset_command::write_dataset(
        &lens,
        &config,
        directory.path(),
        &FitProgress::hidden(),
    )
    .unwrap();
    let traced = fit_lens(
        &lens.file,
        None,
        &lens.system,
        &config,
        None,
        &FitProgress::hidden(),
    )
    .unwrap()
    .0;
    let stored = fit_lens(
        &lens.file,
        None,
        &lens.system,
        &config,
        Some(directory.path()),
        &FitProgress::hidden(),
    )
    .unwrap()
    .0;
    assert!(traced.to_bytes().unwrap() == stored.to_bytes().unwrap());
}

/// Zones the ghost never reaches: the one next to the last lit zone continues the ghost's
/// rays (its polynomials fitted on the clipped rays' unclipped outputs, so the blended ρ
/// and stop outputs clip them), and so does each next one out, up to `CONTINUATION_REACH`
/// zones, while the one before still lights the sensor at some wavelength; zones further
/// out copy the outermost continued geometry (or the lit zone's), with its domain, and
/// carry no energy (τ = 0).
#[test]
fn zones_a_ghost_never_reaches_keep_the_neighbours_geometry_and_carry_no_energy() {
    use flarefit::fitting::zone_fit::CONTINUATION_REACH;
    use flarefit_schemas::coefficient_table::{ZoneFlag, OUTPUT_COUNT};
    let table = fit_heliar(&small_config());
    let wavelengths = table.header.wavelength_count();
    let mut empty_zones = 0;
    let mut continued_zones = 0;
    for ghost in &table.ghosts {
        let dark = |zone: usize| {
            (0..wavelengths).all(|w| {
                ghost
                    .coefficients_of(zone, w, 4)
                    .unwrap()
                    .iter()
                    .all(|&c| c == 0.0)
            })
        };
        for (zone, flag) in ghost.zone_flags.iter().enumerate() {
            let ZoneFlag::UsedNeighbour { zone: neighbour } = *flag else {
                continue;
            };
            empty_zones += 1;
            let neighbour = neighbour as usize;
            assert!(
                (ghost.valid_fraction[zone] as f64)
                    < flarefit::fitting::ghost_fit::MIN_FITTED_VALID_FRACTION,
                "{} zone {zone}",
                ghost.label()
            );
            // From the zone towards the lit one, the lit one last.
            let towards_lit: Vec<usize> = if zone > neighbour {
                (neighbour..zone).rev().collect()
            } else {
                (zone + 1..=neighbour).collect()
            };
            if !dark(zone) {
                continued_zones += 1;
                assert!(
                    neighbour.abs_diff(zone) <= CONTINUATION_REACH,
                    "{} zone {zone}: continued {} zones from the lit zone {neighbour}",
                    ghost.label(),
                    neighbour.abs_diff(zone)
                );
                for &between in &towards_lit[..towards_lit.len() - 1] {
                    assert!(
                        !dark(between),
                        "{} zone {zone} is continued past the dark zone {between}",
                        ghost.label()
                    );
                }
                for wavelength in 0..wavelengths {
                    for output in 0..OUTPUT_COUNT {
                        let c = ghost.coefficients_of(zone, wavelength, output).unwrap();
                        assert!(
                            c.iter().all(|v| v.is_finite()),
                            "{} zone {zone}",
                            ghost.label()
                        );
                    }
                }
                continue;
            }
            // A copy: of the outermost continued zone on the lit side, or of the lit zone.
            let source = *towards_lit
                .iter()
                .find(|&&z| z == neighbour || !dark(z))
                .unwrap();
            assert_eq!(
                ghost.domains[zone],
                ghost.domains[source],
                "{} zone {zone}: the copied polynomials need their domain",
                ghost.label()
            );
            for wavelength in 0..wavelengths {
                for output in (0..OUTPUT_COUNT).filter(|&o| o != 4) {
                    assert_eq!(
                        ghost.coefficients_of(zone, wavelength, output),
                        ghost.coefficients_of(source, wavelength, output),
                        "{} zone {zone} output {output}",
                        ghost.label()
                    );
                }
            }
        }
    }
    assert!(
        continued_zones > 0,
        "no ghost's rays were continued into an empty zone"
    );
    // Heliar's (3,1) ghost, among others, leaves the sensor below 12°.
    assert!(empty_zones > 0, "no ghost has a zone without valid rays");
}
