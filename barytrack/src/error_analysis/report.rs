//! `barytrack error`: tables, CSV files and plots of an analysis.
//!
//! Writes into the output directory: `error_per_frame.csv`,
//! `noise_sweep.csv`, `summary.txt` (the printed tables), and the plots
//! `error_per_frame.EXT`, `drift_per_switch.EXT` and `error_vs_noise.EXT`
//! (EXT is `svg` or `png`).

use std::fmt::Write as _;
use std::path::Path;

use crate::error::Result;
use crate::error_analysis::run_errors::{analyse_run_errors, RunErrors};
use crate::error_analysis::{sweep_noise, ErrorAnalysisOptions, NoiseSweepCell};
use crate::io::atomic_file::{write_atomically, AtomicFile};
use crate::locate::Method;
use crate::plot::chart::{LineChart, Series};
use crate::plot::{save_canvas, ImageFormat};

/// Runs the whole analysis and writes its files; returns the summary text.
pub fn write_error_analysis(
    run: &Path,
    truth: &Path,
    options: &ErrorAnalysisOptions,
    out: &Path,
    format: ImageFormat,
) -> Result<String> {
    let mut per_frame = AtomicFile::create(&out.join("error_per_frame.csv"))?;
    let run_errors = analyse_run_errors(run, truth, options.settings, Some(&mut per_frame))?;
    per_frame.commit()?;
    let sweep = sweep_noise(run, truth, options)?;
    write_atomically(&out.join("noise_sweep.csv"), sweep_csv(&sweep).as_bytes())?;
    let summary = summary_text(&run_errors, &sweep);
    write_atomically(&out.join("summary.txt"), summary.as_bytes())?;
    let ext = format.extension();
    save_canvas(
        &per_frame_chart(&run_errors).draw(),
        &out.join(format!("error_per_frame.{ext}")),
    )?;
    save_canvas(
        &drift_chart(&run_errors).draw(),
        &out.join(format!("drift_per_switch.{ext}")),
    )?;
    save_canvas(
        &noise_chart(&sweep).draw(),
        &out.join(format!("error_vs_noise.{ext}")),
    )?;
    Ok(summary)
}

/// `noise_sweep.csv`: one row per noise level and method.
pub fn sweep_csv(sweep: &[NoiseSweepCell]) -> String {
    let mut out = String::from("noise,method,rms_position,max_position,final_position,rms_angle_degrees,rms_food,max_food,switches,degenerate_frames,drift_per_switch,status\n");
    for cell in sweep {
        let e = &cell.errors;
        let status = if cell.failure.is_some() {
            "failed"
        } else {
            "ok"
        };
        let _ = writeln!(
            out,
            "{:e},{},{:e},{:e},{:e},{:e},{:e},{:e},{},{},{:e},{status}",
            cell.noise,
            cell.method,
            e.rms_position,
            e.max_position,
            e.final_position,
            e.rms_angle_degrees,
            e.rms_food,
            e.max_food,
            e.switches,
            e.degenerate_frames,
            e.drift_per_switch
        );
    }
    out
}

fn number(v: f64) -> String {
    format!("{v:.2e}")
}

/// The tables printed by `barytrack error`.
pub fn summary_text(run: &RunErrors, sweep: &[NoiseSweepCell]) -> String {
    let mut out = String::from(
        "Errors on the run against its truth (lengths in the run's unit, angles in degrees)\n",
    );
    let _ = writeln!(
        out,
        "{:<7}{:>8}{:>11}{:>11}{:>11}{:>11}{:>11}{:>11}{:>10}{:>14}{:>13}{:>11}{:>7}{:>9}{:>8}{:>13}",
        "method",
        "frames",
        "rms_pos",
        "max_pos",
        "final_pos",
        "rms_angle",
        "rms_food",
        "max_food",
        "switches",
        "drift/switch",
        "jump@switch",
        "step_else",
        "degen",
        "fallback",
        "incons",
        "first_incons"
    );
    for m in &run.methods {
        let e = m.accumulator.summary();
        let _ = writeln!(
            out,
            "{:<7}{:>8}{:>11}{:>11}{:>11}{:>11}{:>11}{:>11}{:>10}{:>14}{:>13}{:>11}{:>7}{:>9}{:>8}{:>13}",
            m.method.name(),
            e.frames,
            number(e.rms_position),
            number(e.max_position),
            number(e.final_position),
            number(e.rms_angle_degrees),
            number(e.rms_food),
            number(e.max_food),
            e.switches,
            number(e.drift_per_switch),
            number(e.mean_jump_at_switch),
            number(e.mean_step_elsewhere),
            e.degenerate_frames,
            e.fallback_frames,
            e.inconsistent_frames,
            e.first_inconsistent_frame
                .map_or_else(|| "-".to_string(), |f| f.to_string())
        );
        if let Some(failure) = &m.failure {
            let _ = writeln!(out, "  {} stopped: {failure}", m.method.name());
        }
    }
    let _ = writeln!(
        out,
        "\nRMS position error against noise level (noise = standard deviation per coordinate)"
    );
    let _ = write!(out, "{:<10}", "noise");
    for m in Method::ALL {
        let _ = write!(out, "{:>11}", m.name());
    }
    out.push('\n');
    let mut levels: Vec<f64> = sweep.iter().map(|c| c.noise).collect();
    levels.dedup();
    for &level in &levels {
        let _ = write!(out, "{:<10}", number(level));
        for m in Method::ALL {
            match sweep.iter().find(|c| c.noise == level && c.method == m) {
                Some(cell) if cell.failure.is_none() => {
                    let _ = write!(out, "{:>11}", number(cell.errors.rms_position));
                }
                _ => {
                    let _ = write!(out, "{:>11}", "failed");
                }
            }
        }
        out.push('\n');
    }
    let _ = writeln!(out, "\nAmplification: RMS position error / noise");
    for &level in levels.iter().filter(|&&l| l > 0.0) {
        let _ = write!(out, "{:<10}", number(level));
        for m in Method::ALL {
            match sweep.iter().find(|c| c.noise == level && c.method == m) {
                Some(cell) if cell.failure.is_none() => {
                    let _ = write!(out, "{:>11}", number(cell.errors.rms_position / level));
                }
                _ => {
                    let _ = write!(out, "{:>11}", "failed");
                }
            }
        }
        out.push('\n');
    }
    let _ = writeln!(out, "\nRMS food position error against noise level");
    for &level in &levels {
        let _ = write!(out, "{:<10}", number(level));
        for m in Method::ALL {
            match sweep.iter().find(|c| c.noise == level && c.method == m) {
                Some(cell) if cell.failure.is_none() => {
                    let _ = write!(out, "{:>11}", number(cell.errors.rms_food));
                }
                _ => {
                    let _ = write!(out, "{:>11}", "failed");
                }
            }
        }
        out.push('\n');
    }
    for cell in sweep.iter().filter(|c| c.failure.is_some()) {
        let _ = writeln!(
            out,
            "  noise {} {} stopped: {}",
            cell.noise,
            cell.method,
            cell.failure.as_deref().unwrap_or("")
        );
    }
    out
}

fn per_frame_chart(run: &RunErrors) -> LineChart {
    LineChart {
        title: "Position error per frame".into(),
        x_label: "frame".into(),
        y_label: "position error (max per bucket)".into(),
        log_x: false,
        log_y: true,
        series: run
            .methods
            .iter()
            .map(|m| Series {
                name: m.method.name().into(),
                points: m.accumulator.per_frame.points(),
                markers: false,
            })
            .collect(),
    }
}

fn drift_chart(run: &RunErrors) -> LineChart {
    LineChart {
        title: "Drift across reference switches".into(),
        x_label: "reference switches so far".into(),
        y_label: "position error at the switch".into(),
        log_x: false,
        log_y: true,
        series: run
            .methods
            .iter()
            .map(|m| Series {
                name: m.method.name().into(),
                points: m.accumulator.per_switch.points(),
                markers: false,
            })
            .collect(),
    }
}

fn noise_chart(sweep: &[NoiseSweepCell]) -> LineChart {
    LineChart {
        title: "RMS position error against noise".into(),
        x_label: "noise standard deviation".into(),
        y_label: "RMS position error".into(),
        log_x: true,
        log_y: true,
        series: Method::ALL
            .iter()
            .map(|&m| Series {
                name: m.name().into(),
                points: sweep
                    .iter()
                    .filter(|c| c.method == m && c.noise > 0.0 && c.failure.is_none())
                    .map(|c| (c.noise, c.errors.rms_position))
                    .collect(),
                markers: true,
            })
            .collect(),
    }
}
