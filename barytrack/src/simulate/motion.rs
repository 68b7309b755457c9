//! The organism's crawl: forward along its body x axis, steering towards the
//! nearest food, with a slowly wandering angular velocity and occasional
//! tumbles. Rotations are applied in the body frame, so the local frames of
//! successive frames are rotated against each other about all three axes.

use nalgebra::UnitQuaternion;

use crate::geometry::{Pose, Vec3};
use crate::random::SplitMix64;
use crate::simulate::SimulationConfig;

/// Frames a tumble lasts.
const TUMBLE_FRAMES: u32 = 15;
/// Fraction of the remaining heading error corrected per frame when steering.
const STEERING_GAIN: f64 = 0.15;
/// Memory of the wandering angular velocity per frame.
const WANDER_PERSISTENCE: f64 = 0.95;

#[derive(Debug, Clone)]
pub struct CrawlingMotion {
    pub pose: Pose,
    wander: Vec3,
    tumble: Vec3,
    tumble_frames_left: u32,
}

impl CrawlingMotion {
    /// Starts at the global origin with the identity orientation.
    pub fn new(_config: &SimulationConfig) -> Self {
        CrawlingMotion {
            pose: Pose::identity(),
            wander: Vec3::zeros(),
            tumble: Vec3::zeros(),
            tumble_frames_left: 0,
        }
    }

    /// One frame of motion. `target` is the global position of the food to steer to.
    pub fn advance(
        &mut self,
        config: &SimulationConfig,
        target: Option<&Vec3>,
        rng: &mut SplitMix64,
    ) {
        let max_turn = config.max_turn_degrees.to_radians();
        let heading = Vec3::x();
        let mut angular = Vec3::zeros();
        if let Some(target) = target {
            let toward = self.pose.global_to_body(target);
            if toward.norm() > 0.0 {
                let axis = heading.cross(&toward);
                let angle = axis.norm().atan2(heading.dot(&toward));
                if axis.norm() > 1e-12 {
                    angular += axis.normalize() * (angle * STEERING_GAIN).min(max_turn);
                }
            }
        }
        let kick = Vec3::new(rng.normal(), rng.normal(), rng.normal()) * (0.15 * max_turn);
        self.wander = self.wander * WANDER_PERSISTENCE + kick;
        angular += self.wander;
        if self.tumble_frames_left == 0 && rng.unit() < config.tumble_probability {
            self.tumble = rng.unit_vector() * max_turn;
            self.tumble_frames_left = TUMBLE_FRAMES;
        }
        if self.tumble_frames_left > 0 {
            angular = self.tumble;
            self.tumble_frames_left -= 1;
        }
        if angular.norm() > max_turn {
            angular *= max_turn / angular.norm();
        }
        let rotation = self.pose.rotation * UnitQuaternion::from_scaled_axis(angular);
        self.pose = Pose {
            rotation: rotation.normalize_quaternion_safe(),
            position: self.pose.position + rotation * Vec3::new(config.speed, 0.0, 0.0),
        };
    }
}

trait RenormalizeQuaternion {
    fn normalize_quaternion_safe(self) -> Self;
}

impl RenormalizeQuaternion for UnitQuaternion<f64> {
    /// Removes the drift of the unit norm accumulated over many products.
    fn normalize_quaternion_safe(self) -> Self {
        UnitQuaternion::new_normalize(self.into_inner())
    }
}
