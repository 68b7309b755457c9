//! Error against noise level: the run's schedule of foods (which items are
//! present in which frame) is observed again from the true poses and true
//! food positions with Gaussian noise of each level added, and every method
//! tracks each version. The same unit-variance draws are scaled for every
//! level, so the curves differ only by the level.

use std::path::Path;

use crate::error::Result;
use crate::error_analysis::run_errors::food_error;
use crate::error_analysis::{ErrorAccumulator, ErrorAnalysisOptions, MethodErrors};
use crate::io::foods::FoodFrame;
use crate::io::run_reader::RunReader;
use crate::io::truth::{read_truth_foods, TruthPoseReader, TRUTH_FOODS_FILE, TRUTH_POSES_FILE};
use crate::locate::{FrameEstimate, Method, Tracker};
use crate::random::unit_observation_noise;

/// One method at one noise level.
#[derive(Debug, Clone)]
pub struct NoiseSweepCell {
    pub noise: f64,
    pub method: Method,
    pub errors: MethodErrors,
    pub failure: Option<String>,
}

struct Lane {
    noise: f64,
    method: Method,
    tracker: Tracker,
    accumulator: ErrorAccumulator,
    failure: Option<String>,
}

/// Sweeps `options.noise_levels` over the schedule of `run` with `truth`.
pub fn sweep_noise(
    run: &Path,
    truth: &Path,
    options: &ErrorAnalysisOptions,
) -> Result<Vec<NoiseSweepCell>> {
    let truth_foods_path = truth.join(TRUTH_FOODS_FILE);
    let truth_foods = read_truth_foods(&truth_foods_path)?;
    let mut truth_poses = TruthPoseReader::open(&truth.join(TRUTH_POSES_FILE))?;
    let mut reader = RunReader::open(run)?;
    let foods_path = reader.paths().foods.clone();
    let mut detections = Vec::new();
    let mut lanes: Vec<Lane> = Vec::new();
    for &noise in &options.noise_levels {
        for method in Method::ALL {
            lanes.push(Lane {
                noise,
                method,
                tracker: Tracker::new(method, options.settings, &foods_path),
                accumulator: ErrorAccumulator::default(),
                failure: None,
            });
        }
    }
    let mut schedule = FoodFrame::default();
    let mut exact = FoodFrame::default();
    let mut noisy = FoodFrame::default();
    let mut estimate = FrameEstimate::default();
    let mut located = Vec::new();
    while reader.next_frame_into(&mut schedule, &mut detections)? {
        let pose = truth_poses.pose_of(schedule.frame)?;
        exact.clone_from(&schedule);
        let mut unit_noise = Vec::with_capacity(schedule.observations.len());
        for observation in &mut exact.observations {
            let truth = food_error_truth(
                &truth_foods,
                &truth_foods_path,
                observation.item,
                schedule.frame,
            )?;
            observation.local = pose.global_to_body(&truth);
            unit_noise.push(unit_observation_noise(
                options.noise_seed,
                schedule.frame,
                observation.item,
            ));
        }
        let mut current_level = f64::NAN;
        for lane in &mut lanes {
            if lane.failure.is_some() {
                continue;
            }
            if lane.noise.to_bits() != current_level.to_bits() {
                noisy.clone_from(&exact);
                for (observation, n) in noisy.observations.iter_mut().zip(&unit_noise) {
                    observation.local += n * lane.noise;
                }
                current_level = lane.noise;
            }
            located.clear();
            if let Err(error) = lane.tracker.process(&noisy, &mut estimate, &mut located) {
                lane.failure = Some(error.to_string());
                continue;
            }
            let position_error = (estimate.pose.position - pose.position).norm();
            let angle_error = estimate.pose.rotation.angle_to(&pose.rotation);
            lane.accumulator.add_frame(
                schedule.frame,
                position_error,
                angle_error,
                estimate.reference_switch,
                estimate.degenerate,
            );
            lane.accumulator
                .add_flags(schedule.frame, estimate.fallback, estimate.inconsistent);
            for food in &located {
                lane.accumulator
                    .add_food(food_error(&truth_foods, &truth_foods_path, food)?);
            }
        }
    }
    Ok(lanes
        .into_iter()
        .map(|lane| NoiseSweepCell {
            noise: lane.noise,
            method: lane.method,
            errors: lane.accumulator.summary(),
            failure: lane.failure,
        })
        .collect())
}

fn food_error_truth(
    truth_foods: &std::collections::HashMap<u64, crate::io::truth::TruthFood>,
    path: &Path,
    item: u64,
    frame: u64,
) -> Result<crate::geometry::Vec3, crate::error::InputError> {
    truth_foods.get(&item).map(|t| t.global).ok_or_else(|| {
        crate::error::InputError::new(
            path,
            0,
            format!("item {item} (seen in frame {frame}) has no truth"),
        )
    })
}
