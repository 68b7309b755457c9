//! The run generator with ground truth (`barytrack simulate`).
//!
//! A treadmill simulator: the organism crawls through a field of static food
//! items, steering towards the nearest food with occasional tumbles (sharp
//! random turns, including roll), eating foods it reaches. Foods that are
//! eaten or fall too far behind disappear and are replaced at once by new
//! ones elsewhere, so the number present stays constant. Each frame records
//! every food's position in the organism's body frame (optionally with
//! Gaussian measurement noise) and which sensory cells detect which foods (by
//! range and cone, from the noise-free positions).

pub mod config;
pub mod conveyor;
pub mod food_field;
pub mod motion;
pub mod sensing;
pub mod writer;

pub use config::SimulationConfig;
pub use writer::write_simulated_run;

use crate::geometry::Pose;
use crate::io::detections::Detection;
use crate::io::foods::{FoodFrame, FoodObservation};
use crate::io::organism::Organism;
use crate::io::truth::TruthFood;
use crate::random::{unit_observation_noise, SplitMix64};

/// One simulated frame.
#[derive(Debug, Clone, Default)]
pub struct SimulatedFrame {
    pub foods: FoodFrame,
    pub detections: Vec<Detection>,
    /// True pose of the organism (body → global).
    pub pose: Option<Pose>,
    /// Foods that disappeared after this frame (their truth is complete).
    pub retired: Vec<TruthFood>,
}

/// Generates frames one at a time; memory is bounded by the number of foods.
pub struct Simulator {
    config: SimulationConfig,
    organism: Organism,
    rng: SplitMix64,
    motion: motion::CrawlingMotion,
    field: food_field::FoodField,
    frame: u64,
}

impl Simulator {
    pub fn new(config: SimulationConfig) -> Result<Self, String> {
        config.validate()?;
        let organism = sensing::default_organism(&config);
        let mut rng = SplitMix64::new(config.seed);
        let motion = motion::CrawlingMotion::new(&config);
        let field = food_field::FoodField::new(&config, &motion.pose, &mut rng);
        Ok(Simulator {
            config,
            organism,
            rng,
            motion,
            field,
            frame: 0,
        })
    }

    pub fn organism(&self) -> &Organism {
        &self.organism
    }

    pub fn config(&self) -> &SimulationConfig {
        &self.config
    }

    /// Fills `out` with the next frame; `false` after the last one.
    pub fn next_frame(&mut self, out: &mut SimulatedFrame) -> bool {
        out.foods.observations.clear();
        out.detections.clear();
        out.retired.clear();
        if self.frame >= self.config.frames {
            return false;
        }
        let pose = self.motion.pose;
        out.foods.frame = self.frame;
        out.foods.first_line = 0;
        out.pose = Some(pose);
        for food in self.field.foods() {
            let exact = pose.global_to_body(&food.global);
            let noise =
                unit_observation_noise(self.config.seed, self.frame, food.item) * self.config.noise;
            out.foods.observations.push(FoodObservation {
                item: food.item,
                local: exact + noise,
                line: 0,
            });
            for sensor in &self.organism.sensors {
                if sensing::detects(sensor, &exact) {
                    out.detections.push(Detection {
                        sensor: sensor.id,
                        item: food.item,
                        line: 0,
                    });
                }
            }
        }
        out.detections.sort_by_key(|d| (d.sensor, d.item));
        self.frame += 1;
        if self.frame < self.config.frames {
            let nearest = self.field.nearest_to(&pose);
            self.motion
                .advance(&self.config, nearest.as_ref(), &mut self.rng);
            self.field.turn_over(
                &self.config,
                &self.motion.pose,
                self.frame,
                &mut self.rng,
                &mut out.retired,
            );
        } else {
            out.retired.extend(self.field.drain(self.frame - 1));
        }
        true
    }
}

#[cfg(test)]
mod tests;
