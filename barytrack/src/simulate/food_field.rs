//! The food items around the organism: static in the global frame, eaten when
//! reached, dissolved when left far behind, and replaced at once elsewhere.
//! Every frame carries at least [`MIN_CARRIED_FOODS`] foods over from the one
//! before (the tracker's input contract): when more would go at once, the
//! ones least past their limit stay one more frame. During the coplanar
//! stretch (`coplanar_start`, `coplanar_frames`), new foods appear on one
//! horizontal plane (global z of the organism when the stretch starts).

use crate::geometry::{Pose, Vec3};
use crate::io::truth::TruthFood;
use crate::random::SplitMix64;
use crate::simulate::SimulationConfig;

/// Fewest foods of one frame still present in the next: four known foods
/// are what every method needs.
pub const MIN_CARRIED_FOODS: usize = 4;

#[derive(Debug, Clone, Copy)]
pub struct FieldFood {
    pub item: u64,
    pub global: Vec3,
    pub first_frame: u64,
}

/// The foods present, kept in increasing item order.
#[derive(Debug, Clone)]
pub struct FoodField {
    foods: Vec<FieldFood>,
    next_item: u64,
    /// Global z of the coplanar stretch's plane, once it has started.
    plane_height: Option<f64>,
    removal: Vec<(f64, usize)>,
}

impl FoodField {
    pub fn new(config: &SimulationConfig, pose: &Pose, rng: &mut SplitMix64) -> Self {
        let mut field = FoodField {
            foods: Vec::with_capacity(config.foods),
            next_item: 0,
            plane_height: None,
            removal: Vec::new(),
        };
        field.update_plane(config, pose, 0);
        while field.foods.len() < config.foods {
            field.spawn(config, pose, 0, rng);
        }
        field
    }

    pub fn foods(&self) -> &[FieldFood] {
        &self.foods
    }

    /// Global position of the food nearest to the organism.
    pub fn nearest_to(&self, pose: &Pose) -> Option<Vec3> {
        self.foods
            .iter()
            .min_by(|a, b| {
                (a.global - pose.position)
                    .norm()
                    .total_cmp(&(b.global - pose.position).norm())
            })
            .map(|f| f.global)
    }

    /// A new food at a random direction and distance in `[spawn_min,
    /// spawn_max]`; in the coplanar stretch, on its plane, at an in-plane
    /// distance that gives such a distance where the organism's height above
    /// the plane allows (and at least `spawn_min` in the plane).
    fn spawn(&mut self, config: &SimulationConfig, pose: &Pose, frame: u64, rng: &mut SplitMix64) {
        let global = match self.plane_height {
            Some(height) if config.in_coplanar_stretch(frame) => {
                let distance = rng.uniform(config.spawn_min, config.spawn_max);
                let angle = rng.uniform(0.0, std::f64::consts::TAU);
                let above = pose.position.z - height;
                let in_plane = (distance * distance - above * above)
                    .max(0.0)
                    .sqrt()
                    .max(config.spawn_min);
                Vec3::new(
                    pose.position.x + in_plane * angle.cos(),
                    pose.position.y + in_plane * angle.sin(),
                    height,
                )
            }
            _ => {
                let direction = rng.unit_vector();
                pose.position + direction * rng.uniform(config.spawn_min, config.spawn_max)
            }
        };
        self.foods.push(FieldFood {
            item: self.next_item,
            global,
            first_frame: frame,
        });
        self.next_item += 1;
    }

    /// Starts the coplanar stretch's plane at `frame` if it is the stretch's first.
    fn update_plane(&mut self, config: &SimulationConfig, pose: &Pose, frame: u64) {
        if config.in_coplanar_stretch(frame) {
            self.plane_height.get_or_insert(pose.position.z);
        }
    }

    /// Removes foods eaten or left behind at the organism's new pose and
    /// spawns replacements first seen in `frame`; retired foods go to `retired`.
    pub fn turn_over(
        &mut self,
        config: &SimulationConfig,
        pose: &Pose,
        frame: u64,
        rng: &mut SplitMix64,
        retired: &mut Vec<TruthFood>,
    ) {
        self.update_plane(config, pose, frame);
        // Foods due to go, with how far past their limit they are.
        self.removal.clear();
        for (k, food) in self.foods.iter().enumerate() {
            let distance = (food.global - pose.position).norm();
            if distance < config.eat_distance {
                self.removal.push((config.eat_distance - distance, k));
            } else if distance > config.vanish_distance {
                self.removal.push((distance - config.vanish_distance, k));
            }
        }
        let kept = (self.foods.len() - self.removal.len()).min(MIN_CARRIED_FOODS);
        let reprieved = MIN_CARRIED_FOODS - kept;
        if reprieved > 0 {
            self.removal
                .sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            self.removal.drain(..reprieved.min(self.removal.len()));
        }
        self.removal.sort_by(|a, b| b.1.cmp(&a.1));
        for &(_, k) in &self.removal {
            let food = self.foods.remove(k);
            retired.push(TruthFood {
                item: food.item,
                global: food.global,
                first_frame: food.first_frame,
                last_frame: frame - 1,
            });
        }
        retired.sort_by_key(|f| f.item);
        while self.foods.len() < config.foods {
            self.spawn(config, pose, frame, rng);
        }
    }

    /// All foods still present, as truth records ending at `last_frame`.
    pub fn drain(&mut self, last_frame: u64) -> Vec<TruthFood> {
        self.foods
            .drain(..)
            .map(|f| TruthFood {
                item: f.item,
                global: f.global,
                first_frame: f.first_frame,
                last_frame,
            })
            .collect()
    }
}
