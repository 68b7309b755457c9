//! `flarefit export` end to end on a small heliar-tronnier table: the asset meets the
//! scene's budget against the exact tracer, the dropped ghosts stay below the threshold,
//! export is deterministic, the runtime loads and culls the asset, an impossible budget
//! and a bad scene file give clear errors.

use std::path::Path;
use std::process::Command;
use std::sync::OnceLock;

use flarefit::export::budget_validation::measure_against_tracer;
use flarefit::export::ghost_selection::DropReason;
use flarefit::export::{export_asset, ExportOptions};
use flarefit::fitting::{fit_lens, FitProgress};
use flarefit::lens_argument::resolve_lens_argument;
use flarefit_runtime::{
    cull_ghosts, culled_table, evaluate_ray_grids, prepare_lights, CullRule, FlareTable,
    GhostEnergyTable, InterpolationMode, Light,
};
use flarefit_schemas::atomic_write::write_atomically;
use flarefit_schemas::coefficient_table::CoefficientTable;
use flarefit_schemas::fit_config::{FitConfig, ZoneConfig, ZoneRefinementConfig};
use flarefit_schemas::scene::{parse_scene_file, SceneFile};

const LENS: &str = "heliar-tronnier";

/// A small fit: 7 zones over 0–12°, two wavelengths, 24² grid.
fn table() -> &'static CoefficientTable {
    static TABLE: OnceLock<CoefficientTable> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut config = FitConfig::quick_preset();
        config.zones = ZoneConfig {
            min_deg: 0.0,
            max_deg: 12.0,
            count: 7,
            // The zone refinement is tested on its own; this fit keeps its even zones.
            refine: ZoneRefinementConfig {
                max_added_zones: 0,
                ..ZoneRefinementConfig::default()
            },
        };
        config.wavelengths_nm = vec![500.0, 620.0];
        config.grid = 24;
        config.probe_grid = 20;
        config.search.selection_zones = 3;
        config.search.selection_samples = 400;
        let lens = resolve_lens_argument(LENS).unwrap();
        fit_lens(
            &lens.file,
            lens.position.as_deref(),
            &lens.system,
            &config,
            None,
            &FitProgress::hidden(),
        )
        .unwrap()
        .0
    })
}

/// A scene over 0–7° in mono with the given budget and relative threshold.
fn scene_text(sensor_px: f64, tau_relative: f64, relative: f64) -> String {
    format!(
        r#"format = "flarefit-scene"
format_version = 1
name = "test-scene"

[camera]
sensor_width_mm = 53.0
sensor_height_mm = 40.2
resolution = [640, 360]

[angles]
range_deg = [0.0, 7.0]

[iris]
shape = "round"
f_number_range = [4.0, 8.0]

[colour]
mode = "mono"

[budget]
sensor_px = {sensor_px}
tau_relative = {tau_relative}

[threshold]
relative = {relative}
"#
    )
}

fn scene(sensor_px: f64, tau_relative: f64, relative: f64) -> SceneFile {
    parse_scene_file(&scene_text(sensor_px, tau_relative, relative), "test.toml").unwrap()
}

fn options() -> ExportOptions {
    ExportOptions {
        reference_samples_per_axis: 12,
        validation_samples_per_axis: 8,
        energy_samples_per_axis: 12,
        seed: 7,
    }
}

#[test]
fn an_asset_exported_with_the_lens_meets_its_budget_and_threshold() {
    let lens = resolve_lens_argument(LENS).unwrap();
    // 2 px at 640 px across: this small fit (2° zones, 24² grid) reaches 1.3 px for its
    // worst ghost with every term.
    let scene = scene(2.0, 0.05, 0.02);
    let (asset, report) =
        export_asset(table(), &scene, Some(&lens.system), &options(), &|| {}).unwrap();
    assert_eq!(report.check, "exact tracer");
    // The scene opens the iris to f/4 at most: the lens's full-aperture f-number over 4.
    let lens_f_number = flarefit_lenses::paraxial_properties(&lens.system, 587.56).f_number;
    assert!(report.iris_from_lens);
    assert_eq!(report.iris_open_fraction, (lens_f_number / 4.0).min(1.0));
    // Zones 0 to 10° of 0–12° (8° brackets 7°, and the cubic blend weighs 10° beyond it),
    // the wavelength nearest 550.
    assert_eq!(
        asset.header.zone_angles_deg,
        vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]
    );
    assert_eq!(report.dropped_zone_angles_deg, vec![12.0]);
    assert_eq!(asset.header.wavelengths_nm, vec![500.0]);
    assert_eq!(report.dropped_wavelengths_nm, vec![620.0]);

    // The budget, measured again by the validation command's code on the scene's angles.
    let errors = measure_against_tracer(&lens.system, &asset, &scene, 8, 7).unwrap();
    assert_eq!(errors.len(), asset.ghosts.len());
    for error in &errors {
        assert!(error.samples > 0, "{error:?}");
        assert!(error.sensor_px_rmse <= scene.budget.sensor_px, "{error:?}");
        assert!(
            error.tau_relative_rmse <= scene.budget.tau_relative,
            "{error:?}"
        );
    }

    // Dropped ghosts: their traced peak energies sum below 2 % of the brightest ghost's.
    let traced: Vec<f64> = report
        .ghosts
        .iter()
        .map(|g| g.traced_energy.unwrap())
        .collect();
    let brightest = traced.iter().copied().fold(0.0, f64::max);
    assert!(brightest > 0.0);
    assert!((report.threshold_energy - 0.02 * brightest).abs() <= 1e-12 * brightest);
    let dropped: f64 = report
        .ghosts
        .iter()
        .filter(|g| g.dropped == Some(DropReason::BelowThreshold))
        .map(|g| g.traced_energy.unwrap())
        .sum();
    assert!(
        dropped < report.threshold_energy,
        "{dropped} vs {}",
        report.threshold_energy
    );
    let shipped = report.ghosts.iter().filter(|g| g.dropped.is_none()).count();
    assert_eq!(shipped, asset.ghosts.len());
    assert!(
        shipped >= 1 && shipped < table().ghosts.len(),
        "{shipped} ghosts shipped"
    );

    // Smaller in every count it cut, and never more terms per output.
    assert!(report.after.bytes < report.before.bytes / 2, "{report:?}");
    assert!(report.after.terms <= report.before.terms);
    for entry in report.ghosts.iter().filter(|g| g.dropped.is_none()) {
        for (after, before) in entry.terms_after.iter().zip(&entry.terms_before) {
            assert!(after <= before, "{entry:?}");
        }
    }
    assert_eq!(report.after.bytes, asset.byte_size().unwrap());
}

#[test]
fn an_impossible_budget_is_a_clear_error() {
    let lens = resolve_lens_argument(LENS).unwrap();
    let scene = scene(1e-6, 0.05, 0.02);
    let error = export_asset(table(), &scene, Some(&lens.system), &options(), &|| {})
        .unwrap_err()
        .to_string();
    assert!(error.starts_with("impossible budget"), "{error}");
    assert!(
        error.contains("sensor RMSE") && error.contains("budget 0.000001"),
        "{error}"
    );
}

fn flarefit() -> Command {
    Command::new(env!("CARGO_BIN_EXE_flarefit"))
}

fn export_with_the_binary(
    dir: &Path,
    table_path: &Path,
    scene_path: &Path,
    out: &str,
    threads: &str,
) {
    let status = flarefit()
        .env("RAYON_NUM_THREADS", threads)
        .args(["export"])
        .arg(table_path)
        .arg("--scene")
        .arg(scene_path)
        .arg("--out")
        .arg(dir.join(out))
        .args([
            "--reference-grid",
            "10",
            "--validation-grid",
            "6",
            "--quiet",
        ])
        .status()
        .unwrap();
    assert!(status.success());
}

#[test]
fn the_command_is_deterministic_across_thread_counts_and_its_asset_loads_and_culls() {
    let dir = tempfile::tempdir().unwrap();
    let table_path = dir.path().join("heliar.fft");
    table().save(&table_path).unwrap();
    let scene_path = dir.path().join("scene.toml");
    write_atomically(&scene_path, scene_text(0.5, 0.02, 0.01).as_bytes()).unwrap();
    export_with_the_binary(dir.path(), &table_path, &scene_path, "first.fft", "2");
    export_with_the_binary(dir.path(), &table_path, &scene_path, "second.fft", "1");
    let read = |name: &str| std::fs::read(dir.path().join(name)).unwrap();
    assert_eq!(read("first.fft"), read("second.fft"));
    assert_eq!(
        read("first.fft.export.json"),
        read("second.fft.export.json")
    );
    let report: serde_json::Value = serde_json::from_slice(&read("first.fft.export.json")).unwrap();
    assert_eq!(report["check"], "full table");
    assert!(report["worst_sensor_px_rmse"].as_f64().unwrap() <= 0.5);
    assert!(
        report["after"]["bytes"].as_u64().unwrap() < report["before"]["bytes"].as_u64().unwrap()
    );

    let flare = FlareTable::load(dir.path().join("first.fft")).unwrap();
    let energy = GhostEnergyTable::estimate(&flare, 12).unwrap();
    let zones = &flare.header().zone_angles_deg;
    let lights = prepare_lights(
        &[Light::white(6.0, 20.0, 1.0)],
        zones,
        InterpolationMode::Linear,
    )
    .unwrap();
    let top = cull_ghosts(&energy, &lights, CullRule::TopN(3)).unwrap();
    assert_eq!(top.len(), 3.min(flare.ghosts().len()));
    let flux = energy.frame_flux(&lights);
    let dimmest_kept = top.iter().map(|&g| flux[g]).fold(f64::INFINITY, f64::min);
    for ghost in (0..flux.len()).filter(|g| !top.contains(g)) {
        assert!(flux[ghost] <= dimmest_kept);
    }
    let culled = culled_table(&flare, &top).unwrap();
    let grids = evaluate_ray_grids::<f32>(&culled, &lights, 8).unwrap();
    assert_eq!(grids.slots.len(), top.len() * flare.wavelength_count());
}

#[test]
fn a_bad_scene_file_names_its_field_through_the_binary() {
    let dir = tempfile::tempdir().unwrap();
    let table_path = dir.path().join("heliar.fft");
    table().save(&table_path).unwrap();
    let scene_path = dir.path().join("bad.toml");
    write_atomically(&scene_path, scene_text(-2.0, 0.02, 0.01).as_bytes()).unwrap();
    let output = flarefit()
        .arg("export")
        .arg(&table_path)
        .arg("--scene")
        .arg(&scene_path)
        .arg("--out")
        .arg(dir.path().join("never.fft"))
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.starts_with("flarefit: scene file"), "{stderr}");
    assert!(
        stderr.contains("line 21: budget.sensor_px = -2: must be greater than 0"),
        "{stderr}"
    );
    assert!(!dir.path().join("never.fft").exists());
}

#[test]
fn a_scene_the_table_cannot_serve_is_refused_with_the_reason() {
    let text = scene_text(0.5, 0.02, 0.01);
    let refuse = |from: &str, to: &str| {
        assert!(text.contains(from), "{from}");
        let scene = parse_scene_file(&text.replacen(from, to, 1), "s.toml").unwrap();
        export_asset(table(), &scene, None, &options(), &|| {})
            .unwrap_err()
            .to_string()
    };
    let sensor = refuse("sensor_width_mm = 53.0", "sensor_width_mm = 36.0");
    assert!(
        sensor.contains("camera.sensor_width_mm = 36 mm"),
        "{sensor}"
    );
    let angles = refuse("range_deg = [0.0, 7.0]", "range_deg = [0.0, 30.0]");
    assert!(
        angles.contains("leave the table's zones 0°–12°"),
        "{angles}"
    );
    let colour = refuse(
        "mode = \"mono\"",
        "mode = \"wavelengths\"\nwavelengths_nm = [700.0]",
    );
    assert!(colour.contains("asks for 700 nm"), "{colour}");
}

#[test]
fn a_lens_other_than_the_tables_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let table_path = dir.path().join("heliar.fft");
    table().save(&table_path).unwrap();
    let scene_path = dir.path().join("scene.toml");
    write_atomically(&scene_path, scene_text(0.5, 0.02, 0.01).as_bytes()).unwrap();
    let output = flarefit()
        .arg("export")
        .arg(&table_path)
        .arg("--scene")
        .arg(&scene_path)
        .args(["--lens", "brendel-tessar", "--out"])
        .arg(dir.path().join("never.fft"))
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("lens `brendel-tessar` is not the lens table"),
        "{stderr}"
    );
    assert!(stderr.contains("the lens hashes differ"), "{stderr}");
}
