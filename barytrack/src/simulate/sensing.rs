//! The simulated organism's sensory cells and detection by range and cone.

use crate::geometry::Vec3;
use crate::io::organism::{Organism, SensoryCell};
use crate::simulate::SimulationConfig;

/// `config.sensors` cells spread over the body sphere (a Fibonacci lattice,
/// starting at the front, +x), each looking outward.
pub fn default_organism(config: &SimulationConfig) -> Organism {
    let n = config.sensors;
    let golden_angle = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let sensors = (0..n)
        .map(|k| {
            let x = if n == 1 {
                1.0
            } else {
                1.0 - 2.0 * k as f64 / (n - 1) as f64
            };
            let r = (1.0 - x * x).max(0.0).sqrt();
            let phi = golden_angle * k as f64;
            let direction = Vec3::new(x, r * phi.cos(), r * phi.sin());
            SensoryCell {
                id: k as u32,
                position: direction * config.body_radius,
                direction,
                range: Some(config.sensor_range),
                half_angle: config.sensor_half_angle_degrees.to_radians(),
            }
        })
        .collect();
    Organism {
        body_radius: config.body_radius,
        sensors,
    }
}

/// Whether `sensor` detects a food at body-frame position `food`.
pub fn detects(sensor: &SensoryCell, food: &Vec3) -> bool {
    let offset = food - sensor.position;
    let distance = offset.norm();
    if distance == 0.0 {
        return true;
    }
    if sensor.range.is_some_and(|range| distance > range) {
        return false;
    }
    let cosine = (offset.dot(&sensor.direction) / distance).clamp(-1.0, 1.0);
    cosine.acos() <= sensor.half_angle
}
