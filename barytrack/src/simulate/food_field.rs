//! The food items around the organism: static in the global frame, eaten when
//! reached, dissolved when left far behind, and replaced at once elsewhere.

use crate::geometry::{Pose, Vec3};
use crate::io::truth::TruthFood;
use crate::random::SplitMix64;
use crate::simulate::SimulationConfig;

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
}

impl FoodField {
    pub fn new(config: &SimulationConfig, pose: &Pose, rng: &mut SplitMix64) -> Self {
        let mut field = FoodField {
            foods: Vec::with_capacity(config.foods),
            next_item: 0,
        };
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

    /// A new food at a random direction and distance in `[spawn_min, spawn_max]`.
    fn spawn(&mut self, config: &SimulationConfig, pose: &Pose, frame: u64, rng: &mut SplitMix64) {
        let direction = rng.unit_vector();
        let distance = rng.uniform(config.spawn_min, config.spawn_max);
        self.foods.push(FieldFood {
            item: self.next_item,
            global: pose.position + direction * distance,
            first_frame: frame,
        });
        self.next_item += 1;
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
        let mut k = 0;
        while k < self.foods.len() {
            let distance = (self.foods[k].global - pose.position).norm();
            if distance < config.eat_distance || distance > config.vanish_distance {
                let food = self.foods.remove(k);
                retired.push(TruthFood {
                    item: food.item,
                    global: food.global,
                    first_frame: food.first_frame,
                    last_frame: frame - 1,
                });
            } else {
                k += 1;
            }
        }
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
