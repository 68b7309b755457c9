use super::*;
use crate::simulate::{write_simulated_run, SimulationConfig};

#[test]
fn error_grows_smoothly_with_noise_for_every_method() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    write_simulated_run(
        &SimulationConfig {
            frames: 1000,
            seed: 4,
            ..SimulationConfig::default()
        },
        &run,
    )
    .unwrap();
    let levels = vec![0.0, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3];
    let options = ErrorAnalysisOptions {
        noise_levels: levels.clone(),
        ..ErrorAnalysisOptions::default()
    };
    let sweep = sweep_noise(&run, &run.join("truth"), &options).unwrap();
    assert_eq!(sweep.len(), levels.len() * 4);
    for method in crate::locate::Method::ALL {
        let cells: Vec<&NoiseSweepCell> = sweep.iter().filter(|c| c.method == method).collect();
        assert!(cells.iter().all(|c| c.failure.is_none()), "{method}");
        assert!(
            cells[0].errors.rms_position < 1e-9,
            "{method}: noise-free error {}",
            cells[0].errors.rms_position
        );
        for pair in cells[1..].windows(2) {
            let ratio = pair[1].errors.rms_position / pair[0].errors.rms_position;
            // A tenfold noise level gives about a tenfold error (linear regime).
            assert!(
                (7.0..14.0).contains(&ratio),
                "{method}: noise {} -> {}: error ratio {ratio}",
                pair[0].noise,
                pair[1].noise
            );
            let food_ratio = pair[1].errors.rms_food / pair[0].errors.rms_food;
            assert!(
                (7.0..14.0).contains(&food_ratio),
                "{method}: food error ratio {food_ratio}"
            );
        }
        let per_unit_noise = cells[3].errors.rms_position / cells[3].noise;
        assert!(
            per_unit_noise > 0.1 && per_unit_noise < 1e4,
            "{method}: {per_unit_noise}"
        );
    }
    // The least-squares methods average over all visible foods: they beat the
    // four-reference methods at every noise level.
    for level in &levels[1..] {
        let rms = |m| {
            sweep
                .iter()
                .find(|c| c.noise == *level && c.method == m)
                .unwrap()
                .errors
                .rms_position
        };
        assert!(
            rms(crate::locate::Method::LeastSquares) < rms(crate::locate::Method::Paper),
            "noise {level}"
        );
        assert!(
            rms(crate::locate::Method::Rigid) < rms(crate::locate::Method::Paper),
            "noise {level}"
        );
    }
}

#[test]
fn error_report_files_are_written_and_consistent() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    write_simulated_run(
        &SimulationConfig {
            frames: 300,
            seed: 2,
            noise: 1e-4,
            ..SimulationConfig::default()
        },
        &run,
    )
    .unwrap();
    let out = dir.path().join("report");
    let options = ErrorAnalysisOptions {
        noise_levels: vec![0.0, 1e-4],
        ..ErrorAnalysisOptions::default()
    };
    let summary = report::write_error_analysis(
        &run,
        &run.join("truth"),
        &options,
        &out,
        crate::plot::ImageFormat::Svg,
    )
    .unwrap();
    for name in [
        "error_per_frame.csv",
        "noise_sweep.csv",
        "summary.txt",
        "error_per_frame.svg",
        "drift_per_switch.svg",
        "error_vs_noise.svg",
    ] {
        assert!(out.join(name).exists(), "{name}");
    }
    assert!(summary.contains("paper") && summary.contains("rigid"));
    let per_frame = std::fs::read_to_string(out.join("error_per_frame.csv")).unwrap();
    assert_eq!(per_frame.lines().count(), 301);
    let first_data = per_frame.lines().nth(1).unwrap();
    assert!(first_data.starts_with("0,0e0,0e0,0,first"), "{first_data}");
    let sweep = std::fs::read_to_string(out.join("noise_sweep.csv")).unwrap();
    assert_eq!(sweep.lines().count(), 1 + 2 * 4);
    // The run was simulated with noise 1e-4 and seed-7 sweep noise differs
    // from the simulator's, but their error levels agree within a factor 3.
    let run_errors =
        run_errors::analyse_run_errors(&run, &run.join("truth"), options.settings, None).unwrap();
    let cells = sweep_noise(&run, &run.join("truth"), &options).unwrap();
    for (m, run_method) in crate::locate::Method::ALL.iter().zip(&run_errors.methods) {
        let swept = cells
            .iter()
            .find(|c| c.method == *m && c.noise == 1e-4)
            .unwrap()
            .errors
            .rms_position;
        let actual = run_method.accumulator.summary().rms_position;
        assert!(
            actual / swept < 3.0 && swept / actual < 3.0,
            "{m}: run {actual} vs sweep {swept}"
        );
    }
    let svg = std::fs::read_to_string(out.join("error_vs_noise.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("best4"));
}

/// RMS position error over noise at `noise` for each method, on a run
/// simulated with `config` (noise-free; the sweep adds the noise).
fn amplification_by_method(
    config: SimulationConfig,
    noise: f64,
) -> Vec<(crate::locate::Method, f64)> {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    write_simulated_run(&config, &run).unwrap();
    let options = ErrorAnalysisOptions {
        noise_levels: vec![noise],
        ..ErrorAnalysisOptions::default()
    };
    sweep_noise(&run, &run.join("truth"), &options)
        .unwrap()
        .into_iter()
        .map(|cell| {
            assert!(
                cell.failure.is_none(),
                "{}: {:?}",
                cell.method,
                cell.failure
            );
            (cell.method, cell.errors.rms_position / noise)
        })
        .collect()
}

#[test]
fn noise_amplification_depends_on_the_setting_and_rigid_is_lowest_everywhere() {
    use crate::locate::Method;
    let settings = [
        (
            "ordinary",
            SimulationConfig {
                frames: 1500,
                ..SimulationConfig::default()
            },
        ),
        (
            "long fast travel",
            SimulationConfig {
                frames: 4000,
                speed: 1.0,
                seed: 3,
                ..SimulationConfig::default()
            },
        ),
        (
            "coplanar stretch",
            SimulationConfig {
                frames: 2000,
                speed: 0.2,
                seed: 2,
                coplanar_start: 200,
                coplanar_frames: 1600,
                ..SimulationConfig::default()
            },
        ),
    ];
    let mut table = Vec::new();
    for (name, config) in settings {
        let amplification = amplification_by_method(config, 1e-5);
        let of = |m: Method| amplification.iter().find(|(k, _)| *k == m).unwrap().1;
        for m in [Method::Paper, Method::BestFour, Method::LeastSquares] {
            assert!(
                of(Method::Rigid) < of(m),
                "{name}: rigid {} vs {m} {}",
                of(Method::Rigid),
                of(m)
            );
        }
        table.push((name, of(Method::Paper), of(Method::Rigid)));
    }
    // Error accumulates with the distance travelled: 4,000 units of fast
    // travel amplify the noise far more than 75 units of ordinary crawling.
    assert!(
        table[1].2 > 10.0 * table[0].2,
        "rigid amplification {table:?}"
    );
    // No single figure holds: the paper's amplification changes by more than
    // 2x from one setting to another.
    let low = table.iter().map(|t| t.1).fold(f64::INFINITY, f64::min);
    let high = table.iter().map(|t| t.1).fold(0.0, f64::max);
    assert!(high > 2.0 * low, "paper amplification {table:?}");
}
