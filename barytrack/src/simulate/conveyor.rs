//! A regular fast-travel run with ground truth, for the tests and the error
//! analysis of long travel: the organism moves one length unit per frame
//! along the global x axis while turning steadily about two axes; food `k`
//! appears in frame `k`, about `ahead` units in front of the organism (up to
//! 2 units off its path), and stays for `alive` frames, so each frame lists
//! `alive` foods of which exactly one is new (ordinary, steady turnover).
//! Over a run the organism travels `frames` units; every food is seen ahead,
//! passed and left behind.

use nalgebra::UnitQuaternion;

use crate::geometry::{Pose, Vec3};
use crate::io::foods::{FoodFrame, FoodObservation};
use crate::random::SplitMix64;

/// Distance crawled per frame (length unit).
pub const CONVEYOR_SPEED: f64 = 1.0;

/// A conveyor run: the frames as seen from the organism, its true poses and
/// the true global position of food `k` at index `k`.
#[derive(Debug, Clone)]
pub struct ConveyorRun {
    pub frames: Vec<FoodFrame>,
    pub poses: Vec<Pose>,
    pub foods: Vec<Vec3>,
}

/// Builds a conveyor run of `frames` frames with `alive` (≥ 5) foods per
/// frame placed `ahead` units in front of the organism when they appear.
pub fn conveyor_run(frames: usize, alive: usize, ahead: f64, seed: u64) -> ConveyorRun {
    let mut rng = SplitMix64::new(seed);
    let foods: Vec<Vec3> = (0..frames + alive)
        .map(|k| {
            let off_path = rng.uniform(0.6, 2.0);
            let around = rng.uniform(0.0, std::f64::consts::TAU);
            let along = rng.uniform(-0.5, 0.5);
            Vec3::new(
                k as f64 * CONVEYOR_SPEED + ahead + along,
                off_path * around.cos(),
                off_path * around.sin(),
            )
        })
        .collect();
    let poses: Vec<Pose> = (0..frames)
        .map(|t| Pose {
            rotation: UnitQuaternion::from_euler_angles(0.01 * t as f64, 0.02 * t as f64, 0.0),
            position: Vec3::new(t as f64 * CONVEYOR_SPEED, 0.0, 0.0),
        })
        .collect();
    let frames = poses
        .iter()
        .enumerate()
        .map(|(t, pose)| FoodFrame {
            frame: t as u64,
            first_line: 0,
            observations: (t..t + alive)
                .map(|k| FoodObservation {
                    item: k as u64,
                    local: pose.global_to_body(&foods[k]),
                    line: 0,
                })
                .collect(),
        })
        .collect();
    ConveyorRun {
        frames,
        poses,
        foods,
    }
}
