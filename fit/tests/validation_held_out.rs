//! `flarefit validate`'s measurements against independent truth: the exact tracer's own
//! facts (valid rays pass the stop and land on the sensor), unit changes, determinism, and
//! the whole command on a small table.

use flarefit::commands::validate_command::{run, ValidateArguments};
use flarefit::lens_argument::{resolve_lens_argument, ResolvedLens};
use flarefit::validation::ghost_subset_fit::fit_ghost_subset;
use flarefit::validation::held_out_error::{measure_held_out_error, HeldOutOptions};
use flarefit::validation::held_out_sampling::held_out_angles_deg;
use flarefit::validation::image_comparison::render_and_compare;
use flarefit::validation::stress_fixtures::{brightest_ghosts, stress_fit_config};
use flarefit_runtime::{FlareTable, InterpolationMode, SensorMapping};
use flarefit_schemas::coefficient_table::{CoefficientTable, OUTPUT_COUNT};

fn small_heliar_table() -> (ResolvedLens, CoefficientTable) {
    let lens = resolve_lens_argument("heliar-tronnier").unwrap();
    let ghosts = brightest_ghosts(&lens.system, 2);
    // 13 zones (2.5° apart): ghost (3,1) vanishes between 7.5° and 10°, and with coarser
    // zones the copied coefficients of its empty zones are hundreds of pixels off.
    let table = fit_ghost_subset(&lens, &ghosts, &stress_fit_config(30.0, 13)).unwrap();
    (lens, table)
}

fn options(table: &CoefficientTable, resolution: [u32; 2], seed: u64) -> HeldOutOptions {
    HeldOutOptions {
        // Held-out angles below 7.5°: ghost (3,1) vanishes between the 7.5° and 10° zones, and
        // past 7.5° the runtime blends with coefficients copied into its empty zones (about
        // 120 px off for the rays that still reach the sensor; the report shows it).
        angles_deg: held_out_angles_deg(&table.header.zone_angles_deg, 6, seed)
            .into_iter()
            .filter(|&a| a < 7.5)
            .collect(),
        pupil_samples_per_axis: 12,
        seed,
        resolution,
    }
}

#[test]
fn held_out_errors_are_deterministic_consistent_in_units_and_count_every_ray() {
    let (lens, table) = small_heliar_table();
    let full = options(&table, [1920, 1080], 4);
    let first = measure_held_out_error(&lens.system, &table, &full).unwrap();
    assert_eq!(
        first,
        measure_held_out_error(&lens.system, &table, &full).unwrap()
    );
    let half =
        measure_held_out_error(&lens.system, &table, &options(&table, [960, 540], 4)).unwrap();
    let other_seed =
        measure_held_out_error(&lens.system, &table, &options(&table, [1920, 1080], 5)).unwrap();
    let rays = full.angles_deg.len() * table.header.wavelengths_nm.len() * 12 * 12;
    for ((f, h), o) in first.iter().zip(&half).zip(&other_seed) {
        assert!(f.sensor_mm.samples > rays / 10, "{f:?}");
        let v = f.validity;
        assert_eq!(
            v.both_valid
                + v.both_invalid
                + v.predicted_invalid_traced_valid
                + v.predicted_valid_traced_clipped,
            rays
        );
        assert!((0.0..=1.0).contains(&f.predicted_valid_traced_clipped));
        assert_eq!(f.sensor_mm, h.sensor_mm);
        assert!((f.sensor_px.rmse - 2.0 * h.sensor_px.rmse).abs() <= 1e-9 * f.sensor_px.rmse);
        let [w, h] = lens.system.sensor_size_mm.map(|v| v as f32);
        let mm_per_px = SensorMapping::cover([w, h], 1920, 1080).mm_per_pixel as f64;
        assert!((f.sensor_px.max * mm_per_px - f.sensor_mm.max).abs() <= 1e-12 * f.sensor_mm.max);
        assert_ne!(
            f.sensor_mm.rmse, o.sensor_mm.rmse,
            "another seed must draw other samples"
        );
        assert_eq!(f.per_angle.len(), full.angles_deg.len());
        let per_angle_samples: usize = f.per_angle.iter().map(|(_, s)| s.samples).sum();
        assert_eq!(per_angle_samples, f.sensor_px.samples);
        // The two brightest heliar ghosts fit to a few pixels at 1920 × 1080 with 13 zones
        // and a 20² grid below 7.5° (measured: RMSE ≤ 1.0 px, p99 ≤ 2.9 px).
        assert!(
            f.sensor_px.rmse < 2.0,
            "ghost {:?}: {:?}",
            f.ghost,
            f.sensor_px
        );
        assert!(
            f.sensor_px.p99 < 5.0,
            "ghost {:?}: {:?}",
            f.ghost,
            f.sensor_px
        );
        assert!(
            f.tau_relative.p99 < 0.05,
            "ghost {:?}: {:?}",
            f.ghost,
            f.tau_relative
        );
    }
    assert!(measure_held_out_error(
        &lens.system,
        &table,
        &HeldOutOptions {
            angles_deg: vec![],
            ..full.clone()
        }
    )
    .is_err());
    assert!(measure_held_out_error(
        &lens.system,
        &table,
        &HeldOutOptions {
            angles_deg: vec![f64::NAN],
            ..full
        }
    )
    .is_err());
}

/// Zeroes every coefficient of `outputs` (and stores them losslessly).
fn zero_outputs(table: &mut CoefficientTable, outputs: &[usize]) {
    for ghost in &mut table.ghosts {
        let counts: Vec<usize> = ghost.output_terms.iter().map(Vec::len).collect();
        let total: usize = counts.iter().sum();
        for system in ghost.coefficients.chunks_mut(total) {
            let mut start = 0;
            for (output, &count) in counts.iter().enumerate() {
                if outputs.contains(&output) {
                    system[start..start + count]
                        .iter_mut()
                        .for_each(|c| *c = 0.0);
                }
                start += count;
            }
        }
        ghost.requantize(&[0.0; OUTPUT_COUNT]).unwrap();
    }
}

#[test]
fn with_zeroed_predictions_the_errors_are_the_traced_values_of_valid_rays() {
    let (lens, mut table) = small_heliar_table();
    zero_outputs(&mut table, &[0, 1, 2, 3]);
    let errors =
        measure_held_out_error(&lens.system, &table, &options(&table, [1920, 1080], 9)).unwrap();
    let [w, h] = lens.system.sensor_size_mm;
    let half_diagonal = 0.5 * w.hypot(h);
    for e in &errors {
        // A valid ray passes the stop (|a| ≤ 1) and lands within 1.1 × the sensor.
        assert!(e.aperture.max <= 1.0 + 1e-9, "{:?}", e.aperture);
        assert!(e.aperture.max > 0.3, "{:?}", e.aperture);
        assert!(
            e.sensor_mm.max <= 1.1 * half_diagonal + 1e-9,
            "{:?}",
            e.sensor_mm
        );
        assert!(e.sensor_mm.rmse > 0.5, "{:?}", e.sensor_mm);
    }
}

#[test]
fn table_and_tracer_images_agree_between_zones() {
    let (lens, table) = small_heliar_table();
    let flare = FlareTable::new(table).unwrap();
    let pairs = render_and_compare(
        &lens,
        &flare,
        &[5.0, 15.0],
        InterpolationMode::default(),
        [192, 128],
        32,
    )
    .unwrap();
    for pair in &pairs {
        let d = pair.difference;
        assert_eq!(d.non_finite_pixels, 0);
        assert!(d.traced_total > 0.0);
        assert!(
            d.relative_energy.abs() < 0.1,
            "{:.3}°: {d:?}",
            pair.angle_deg
        );
        assert!(d.relative_l1 < 0.25, "{:.3}°: {d:?}", pair.angle_deg);
        assert!(
            d.psnr_db.is_some_and(|p| p.is_finite() && p > 0.0),
            "{:.3}°: {d:?}",
            pair.angle_deg
        );
    }
}

#[test]
fn the_validate_command_writes_a_complete_report() {
    let (_, table) = small_heliar_table();
    let directory = tempfile::tempdir().unwrap();
    let table_path = directory.path().join("heliar.fft");
    table.save(&table_path).unwrap();
    let out = directory.path().join("report");
    let arguments = ValidateArguments {
        lens: Some("heliar-tronnier".into()),
        table: Some(table_path),
        resolution: [1920, 1080],
        out: out.clone(),
        stress: false,
        stress_case: vec![],
        random_angles: 2,
        pupil: 8,
        seed: 1,
        image_angles: 2,
        image_resolution: [96, 64],
        grid: 16,
        sweep_ghosts: 1,
        sweep_terms: vec![1, 4],
        sweep_zones: vec![2],
        sweep_grid: 16,
        no_sweep: false,
        no_gpu: true,
        quiet: true,
        lenses: vec![],
        preset: flarefit::commands::fit_command::Preset::Reference,
        json: false,
        linear: false,
        centre_angles: 3,
    };
    run(&arguments).unwrap();
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    assert_eq!(json["ghosts"].as_array().unwrap().len(), 2);
    assert!(json["ghosts"][0]["sensor_px"]["samples"].as_u64().unwrap() > 0);
    // The headline: per-ghost energy shares add up to 1, and the centre measurement ran.
    let per_ghost = json["summary"]["per_ghost"].as_array().unwrap();
    let energy: f64 = per_ghost
        .iter()
        .map(|g| g["energy_share"].as_f64().unwrap())
        .sum();
    assert!((energy - 1.0).abs() < 1e-9, "energy shares sum to {energy}");
    assert_eq!(json["centre_angles_deg"].as_array().unwrap().len(), 3);
    assert!(per_ghost
        .iter()
        .all(|g| g["centre_sensor_rmse_px"].is_number() && g["centre_validity_share"].is_number()));
    let worst = &json["ghosts"][0]["worst_ray"];
    assert!(
        worst["sensor_error_px"].as_f64().unwrap()
            >= json["ghosts"][0]["sensor_px"]["max"].as_f64().unwrap() - 1e-9
    );
    assert_eq!(json["images"].as_array().unwrap().len(), 2);
    let sweeps = json["sweeps"].as_array().unwrap();
    assert_eq!(sweeps.len(), 3);
    assert!(sweeps.iter().any(|p| p["on_pareto_front"] == true));
    let rmse = |i: usize| sweeps[i]["sensor_px_rmse"].as_f64().unwrap();
    assert!(
        rmse(0) > rmse(1),
        "one term per output must be worse than four: {} vs {}",
        rmse(0),
        rmse(1)
    );
    let markdown = std::fs::read_to_string(out.join("report.md")).unwrap();
    // Each ghost with validity disagreement lists its worst angle in the report (this
    // small table has some).
    assert!(json["ghosts"]
        .as_array()
        .unwrap()
        .iter()
        .any(|g| !g["worst_validity_angle"].is_null()));
    for ghost in json["ghosts"].as_array().unwrap() {
        let angle = &ghost["worst_validity_angle"];
        if angle.is_null() {
            continue;
        }
        let line = format!(
            "- ({},{}) {:.3}°:",
            ghost["ghost"][0],
            ghost["ghost"][1],
            angle["angle_deg"].as_f64().unwrap()
        );
        assert!(markdown.contains(&line), "report.md lacks {line}");
    }
    for section in [
        "## Per ghost",
        "## Images",
        "## Error against run time",
        "★",
    ] {
        assert!(markdown.contains(section), "report.md lacks {section}");
    }
    for file in ["error_vs_angle.svg", "error_vs_runtime.svg"] {
        let svg = std::fs::read_to_string(out.join(file)).unwrap();
        assert!(
            svg.contains("<polyline") || svg.contains("<circle"),
            "{file}"
        );
        assert!(!svg.contains("NaN"), "{file}");
    }
    let picture = image::open(out.join("images.png")).unwrap();
    assert_eq!(picture.width(), 3 * 96 + 8);
    assert_eq!(picture.height(), 2 * 64 + 4);
    let mut wrong = arguments.clone();
    wrong.lens = Some("brendel-tessar".into());
    let error = run(&wrong).unwrap_err().to_string();
    assert!(
        error.contains("was fitted for lens `heliar-tronnier`"),
        "{error}"
    );
}

#[test]
fn validity_causes_add_up_and_follow_the_outputs_that_decide() {
    let (lens, table) = small_heliar_table();
    let held_out = options(&table, [1920, 1080], 11);
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(1.0);
    for e in measure_held_out_error(&lens.system, &table, &held_out).unwrap() {
        let v = e.sensor_validity;
        let lost = v.lost_by_cause;
        let spurious = v.spurious_by_cause;
        assert!(
            close(
                lost.stop + lost.rims + lost.other,
                v.lost_share - v.lost_outside_domain_share
            ),
            "{v:?}"
        );
        assert!(
            close(
                spurious.stop + spurious.rims + spurious.other,
                v.spurious_share
            ),
            "{v:?}"
        );
    }
    // With every rim ratio and the stop position predicted as 0, the runtime passes every
    // rim and the stop: nothing is lost to them, and light the tracer clips there is drawn.
    let mut open = table.clone();
    zero_outputs(&mut open, &[0, 1, 5, 6, 7, 8]);
    let errors = measure_held_out_error(&lens.system, &open, &held_out).unwrap();
    for e in &errors {
        let v = e.sensor_validity;
        assert_eq!(v.lost_by_cause.stop, 0.0, "{v:?}");
        assert_eq!(v.lost_by_cause.rims, 0.0, "{v:?}");
    }
    assert!(
        errors.iter().any(|e| {
            let s = e.sensor_validity.spurious_by_cause;
            s.stop + s.rims > 0.0
        }),
        "{errors:?}"
    );
    // The worst validity angle is one of the held-out angles, and it brings at most the
    // ghost's whole disagreement and at least the mean over the angles.
    let angles = held_out.angles_deg.len() as f64;
    for e in &errors {
        let total = e.sensor_validity.disagreement_share();
        match e.worst_validity_angle {
            Some(w) => {
                assert!(held_out.angles_deg.contains(&w.angle_deg), "{w:?}");
                assert!(w.share_of_ghost <= total * (1.0 + 1e-12), "{w:?} {total}");
                assert!(
                    w.share_of_ghost >= total / angles * (1.0 - 1e-12),
                    "{w:?} {total}"
                );
                assert!(w.share_of_angle >= 0.0, "{w:?}");
            }
            None => assert_eq!(total, 0.0, "{:?}", e.sensor_validity),
        }
    }
    assert!(errors.iter().any(|e| e.worst_validity_angle.is_some()));
}

/// Zone refinement where a ghost bends in θ: heliar-tronnier's (4,0) leaves the sensor near
/// 39°, where linear interpolation between 0.5° zones misses by tens of pixels however
/// exact the zones are. Fitted over 38–40° with and without added zones and measured
/// against the exact tracer at the same held-out angles (odd multiples of 1/16°, a centre
/// of neither table): the added zones at least halve the sensor RMSE, and none lies where
/// the ghost has left the sensor.
#[test]
fn zone_refinement_lowers_the_held_out_error_where_a_ghost_bends() {
    let lens = resolve_lens_argument("heliar-tronnier").unwrap();
    let ghosts = [[4u16, 0u16]];
    let mut even = stress_fit_config(40.0, 5);
    even.zones.min_deg = 38.0;
    even.wavelengths_nm = vec![550.0];
    let mut refined = even.clone();
    refined.zones.refine.max_added_zones = 4;
    refined.zones.refine.max_depth = 2;
    let even_table = fit_ghost_subset(&lens, &ghosts, &even).unwrap();
    let refined_table = fit_ghost_subset(&lens, &ghosts, &refined).unwrap();
    assert_eq!(even_table.header.zone_count(), 5);
    let added = refined_table.header.added_zone_angles_deg();
    assert!(!added.is_empty() && added.len() <= 4, "{added:?}");
    // Past 39.5° the ghost has left the sensor: nothing there to refine.
    assert!(added.iter().all(|&a| a < 39.5), "zones added at {added:?}");
    let options = HeldOutOptions {
        angles_deg: (0..16).map(|k| 38.0625 + 0.125 * k as f64).collect(),
        pupil_samples_per_axis: 12,
        seed: 3,
        resolution: [1920, 1080],
    };
    let rmse_px = |table: &CoefficientTable| {
        let errors = measure_held_out_error(&lens.system, table, &options).unwrap();
        assert!(
            errors[0].sensor_px.samples > 100,
            "{:?}",
            errors[0].sensor_px
        );
        errors[0].sensor_px.rmse
    };
    let (before, after) = (rmse_px(&even_table), rmse_px(&refined_table));
    println!(
        "(4,0) over 38–40°: {before:.2} px with even zones, {after:.2} px refined at {added:?}"
    );
    assert!(after < 0.5 * before, "{before} px → {after} px");
}

/// Where dispersion carries a ghost past the zone where the fit last sees it lit:
/// heliar-tronnier's (8,6) leaves the sensor near 37.2° at 550 nm but later at 650 nm, so
/// zones 1/16° apart there hold under 5 % valid rays (fitted as the ghost's continuation)
/// while 650 nm rays still light the sensor one and two zones further out. Measured against
/// the exact tracer between those zones (odd multiples of 1/32°): the drawn rays sit within
/// 2 px of the tracer and their τ within 1 % of the ghost's peak. When only the first zone
/// past the edge held the continuation, the next one's frozen geometry and τ = 0 put these
/// rays 17.6 px off at 37.22° with half their light.
#[test]
fn a_ghost_lit_past_its_last_fitted_zone_at_one_wavelength_is_drawn_where_the_tracer_puts_it() {
    let lens = resolve_lens_argument("heliar-tronnier").unwrap();
    let ghosts = [[8u16, 6u16]];
    let mut config = stress_fit_config(37.5, 17);
    config.zones.min_deg = 36.5;
    config.grid = 48;
    config.probe_grid = 32;
    let table = fit_ghost_subset(&lens, &ghosts, &config).unwrap();
    let options = HeldOutOptions {
        angles_deg: (0..8).map(|k| 36.96875 + 0.0625 * k as f64).collect(),
        pupil_samples_per_axis: 16,
        seed: 5,
        resolution: [1920, 1080],
    };
    let errors = measure_held_out_error(&lens.system, &table, &options).unwrap();
    let ghost = &errors[0];
    let lit_past_the_edge: usize = ghost
        .per_angle
        .iter()
        .filter(|(angle, _)| *angle > 37.2)
        .map(|(_, statistics)| statistics.samples)
        .sum();
    println!(
        "(8,6) over 36.97–37.41°: sensor max {:.2} px, RMSE {:.3} px, τ RMSE {:.4} of peak, {lit_past_the_edge} drawn rays past 37.2°",
        ghost.sensor_px.max, ghost.sensor_px.rmse, ghost.tau_relative.rmse
    );
    assert!(lit_past_the_edge > 0, "{:?}", ghost.per_angle);
    assert!(ghost.sensor_px.max <= 2.0, "{:?}", ghost.per_angle);
    assert!(ghost.tau_relative.rmse <= 0.01, "{:?}", ghost.tau_relative);
}
