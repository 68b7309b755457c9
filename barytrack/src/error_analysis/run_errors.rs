//! Errors of the four methods on a run, frame by frame, against its truth.

use std::collections::HashMap;
use std::io::Write;
use std::path::Path;

use crate::error::{BarytrackError, InputError, Result};
use crate::error_analysis::ErrorAccumulator;
use crate::io::atomic_file::AtomicFile;
use crate::io::foods::FoodFrame;
use crate::io::run_reader::RunReader;
use crate::io::truth::{
    read_truth_foods, TruthFood, TruthPoseReader, TRUTH_FOODS_FILE, TRUTH_POSES_FILE,
};
use crate::locate::{FrameEstimate, LocatedFood, Method, Tracker, TrackerSettings};

/// One method's result on a run. `failure` holds the error that stopped it.
#[derive(Debug, Clone)]
pub struct MethodRun {
    pub method: Method,
    pub accumulator: ErrorAccumulator,
    pub failure: Option<String>,
}

#[derive(Debug, Clone)]
pub struct RunErrors {
    pub methods: Vec<MethodRun>,
}

/// Header of `error_per_frame.csv`.
pub fn per_frame_header() -> String {
    let mut header = String::from("frame");
    for m in Method::ALL {
        header.push_str(&format!(
            ",{m}_position,{m}_angle_degrees,{m}_switch,{m}_status"
        ));
    }
    header.push('\n');
    header
}

/// Error of a located food against its truth.
pub fn food_error(
    truth_foods: &HashMap<u64, TruthFood>,
    truth_path: &Path,
    food: &LocatedFood,
) -> Result<f64, InputError> {
    truth_foods
        .get(&food.item)
        .map(|t| (food.global - t.global).norm())
        .ok_or_else(|| {
            InputError::new(
                truth_path,
                0,
                format!(
                    "item {} (located in frame {}) has no truth",
                    food.item, food.frame
                ),
            )
        })
}

/// Runs all four methods over `run`, comparing with `truth` (a directory with
/// `poses.csv` and `foods.csv`); optionally streams `error_per_frame.csv`.
pub fn analyse_run_errors(
    run: &Path,
    truth: &Path,
    settings: TrackerSettings,
    mut per_frame: Option<&mut AtomicFile>,
) -> Result<RunErrors> {
    let truth_foods_path = truth.join(TRUTH_FOODS_FILE);
    let truth_foods = read_truth_foods(&truth_foods_path)?;
    let mut truth_poses = TruthPoseReader::open(&truth.join(TRUTH_POSES_FILE))?;
    let mut reader = RunReader::open(run)?;
    let foods_path = reader.paths().foods.clone();
    let mut detections = Vec::new();
    let mut trackers: Vec<Tracker> = Method::ALL
        .iter()
        .map(|&m| Tracker::new(m, settings, &foods_path))
        .collect();
    let mut methods: Vec<MethodRun> = Method::ALL
        .iter()
        .map(|&method| MethodRun {
            method,
            accumulator: ErrorAccumulator::default(),
            failure: None,
        })
        .collect();
    if let Some(file) = per_frame.as_deref_mut() {
        file.write_all(per_frame_header().as_bytes())?;
    }
    let mut frame = FoodFrame::default();
    let mut estimate = FrameEstimate::default();
    let mut located = Vec::new();
    let mut row = String::new();
    while reader.next_frame_into(&mut frame, &mut detections)? {
        let truth_pose = truth_poses.pose_of(frame.frame)?;
        row.clear();
        row.push_str(&frame.frame.to_string());
        for (tracker, result) in trackers.iter_mut().zip(methods.iter_mut()) {
            if result.failure.is_some() {
                row.push_str(",,,,failed");
                continue;
            }
            located.clear();
            if let Err(error) = tracker.process(&frame, &mut estimate, &mut located) {
                result.failure = Some(error.to_string());
                row.push_str(",,,,failed");
                continue;
            }
            let position_error = (estimate.pose.position - truth_pose.position).norm();
            let angle_error = estimate.pose.rotation.angle_to(&truth_pose.rotation);
            result.accumulator.add_frame(
                frame.frame,
                position_error,
                angle_error,
                estimate.reference_switch,
                estimate.degenerate,
            );
            result
                .accumulator
                .add_flags(frame.frame, estimate.fallback, estimate.inconsistent);
            for food in &located {
                result
                    .accumulator
                    .add_food(food_error(&truth_foods, &truth_foods_path, food)?);
            }
            row.push_str(&format!(
                ",{position_error:e},{:e},{},{}",
                angle_error.to_degrees(),
                estimate.reference_switch as u8,
                crate::io::track::status_of(&estimate)
            ));
        }
        row.push('\n');
        if let Some(file) = per_frame.as_deref_mut() {
            let target = file.target().to_path_buf();
            file.writer()
                .write_all(row.as_bytes())
                .map_err(|e| BarytrackError::io(&target, e))?;
        }
    }
    Ok(RunErrors { methods })
}
