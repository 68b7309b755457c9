//! The commands of the `barytrack` binary, as library functions (the binary
//! only parses arguments and prints).

use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::error::{BarytrackError, Result};
use crate::error_analysis::report::write_error_analysis;
use crate::error_analysis::ErrorAnalysisOptions;
use crate::geometry::Vec3;
use crate::io::truth::{TruthPoseReader, TRUTH_POSES_FILE};
use crate::locate::{Method, TrackerSettings};
use crate::pipeline::{for_each_estimate, locate_run, LocateSummary};
use crate::plot::trajectory::TrajectoryPicture;
use crate::plot::{save_canvas, ImageFormat};
use crate::simulate::{write_simulated_run, SimulationConfig};

/// `barytrack simulate`.
pub fn simulate(config: &SimulationConfig, out: &Path) -> Result<String> {
    let summary = write_simulated_run(config, out)?;
    Ok(format!(
        "wrote {} frames, {} foods, {} detections to {}",
        summary.frames,
        summary.foods_total,
        summary.detections,
        out.display()
    ))
}

/// `barytrack locate`; with `stats` the timing and memory line is appended;
/// with `strict` the first inconsistent frame stops it.
pub fn locate(
    run: &Path,
    method: Method,
    settings: TrackerSettings,
    out: &Path,
    stats: bool,
    strict: bool,
) -> Result<String> {
    let start = Instant::now();
    let summary = locate_run(run, method, settings, out, strict)?;
    let seconds = start.elapsed().as_secs_f64();
    let mut text = format!(
        "{method}: {} frames, {} foods located, {} reference switches, {} degenerate, {} degenerate-fallback and {} inconsistent frames (largest residual {:e}); wrote {} and {}",
        summary.frames,
        summary.foods_located,
        summary.reference_switches,
        summary.degenerate_frames,
        summary.fallback_frames,
        summary.inconsistent_frames,
        summary.max_residual,
        out.display(),
        crate::io::track::foods_path_for(out).display()
    );
    if stats {
        text.push('\n');
        text.push_str(&crate::bench::stats_line(summary.frames, seconds));
    }
    Ok(text)
}

/// `barytrack error`.
pub fn error(
    run: &Path,
    truth: &Path,
    options: &ErrorAnalysisOptions,
    out: &Path,
    format: ImageFormat,
) -> Result<String> {
    let summary = write_error_analysis(run, truth, options, out, format)?;
    Ok(format!(
        "{summary}\nwrote the tables, CSV files and plots to {}",
        out.display()
    ))
}

/// `barytrack plot`: the located path (and the true one when `truth` is given).
pub fn plot(
    run: &Path,
    method: Method,
    settings: TrackerSettings,
    truth: Option<&Path>,
    out: &Path,
) -> Result<String> {
    ImageFormat::from_path(out)?;
    let mut path = Vec::new();
    let mut foods = Vec::new();
    for_each_estimate(
        run,
        method,
        settings,
        &mut LocateSummary::default(),
        |_, estimate, located, _| {
            path.push(estimate.pose.position);
            foods.extend(located.iter().map(|f| f.global));
            Ok(())
        },
    )?;
    let truth_path = match truth {
        Some(directory) => {
            let mut reader = TruthPoseReader::open(&directory.join(TRUTH_POSES_FILE))?;
            let mut points: Vec<Vec3> = Vec::new();
            while let Some((_, pose, _)) = reader.next_pose()? {
                points.push(pose.position);
            }
            Some(points)
        }
        None => None,
    };
    let picture = TrajectoryPicture {
        title: format!(
            "Organism track ({method}, {} frames, {} foods)",
            path.len(),
            foods.len()
        ),
        path,
        truth_path,
        foods,
    };
    save_canvas(&picture.draw(), out)?;
    Ok(format!("wrote {}", out.display()))
}

/// `barytrack bench`.
pub fn bench(frames: u64, directory: &Path, methods: &[Method]) -> Result<String> {
    let executable: PathBuf = std::env::current_exe().map_err(|e| {
        BarytrackError::Runtime(format!("cannot find the barytrack executable: {e}"))
    })?;
    crate::bench::run_bench(&executable, frames, directory, methods)
}
