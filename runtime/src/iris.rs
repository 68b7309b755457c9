//! The iris and the smooth clipping masks: a ray's weight fades to 0 as its stop position
//! (x_a, y_a) reaches the iris edge, and as its relative radius ρ reaches 1. The GPU
//! fragment shader (`shaders/ghost_raster.wgsl`) computes the same functions.

use std::f32::consts::PI;

/// The shape of the iris in the stop plane, in units of the stop's semi-aperture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Iris {
    /// A circle of radius 1.
    Round,
    /// A regular polygon of `blades` sides (≥ 3) inscribed in the unit circle, a vertex at
    /// `rotation_deg` from +x, blended toward the circle by `roundness` in [0, 1].
    Polygon {
        /// Number of blades, ≥ 3.
        blades: u32,
        /// Angle of the first vertex from +x, degrees (counter-clockwise).
        rotation_deg: f32,
        /// 0: straight blades; 1: round.
        roundness: f32,
    },
}

/// The parameters of the masks as the shaders take them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MaskParameters {
    /// Blades (0 for a round iris).
    pub blades: u32,
    /// Rotation, radians.
    pub rotation_rad: f32,
    /// Roundness in [0, 1] (1 for a round iris).
    pub roundness: f32,
    /// Iris radius scale (the opening), stop semi-apertures.
    pub opening: f32,
    /// Width of the iris edge fade, stop semi-apertures (> 0).
    pub iris_softness: f32,
    /// Width of the ρ fade below 1 (> 0).
    pub rho_fade_width: f32,
}

impl MaskParameters {
    /// Distance from the centre to the iris edge in direction `angle_rad`, stop
    /// semi-apertures.
    pub fn edge_radius(&self, angle_rad: f32) -> f32 {
        if self.blades < 3 {
            return self.opening;
        }
        let sector = 2.0 * PI / self.blades as f32;
        let relative = angle_rad - self.rotation_rad;
        let within = relative - (relative / sector).floor() * sector - 0.5 * sector;
        let polygon = (0.5 * sector).cos() / within.cos();
        self.opening * (polygon + self.roundness * (1.0 - polygon))
    }

    /// Weight of a ray crossing the stop at (`x`, `y`): 1 well inside the iris, 0 outside,
    /// a smooth step over the last `iris_softness` inside the edge.
    pub fn iris_weight(&self, x: f32, y: f32) -> f32 {
        let radius = (x * x + y * y).sqrt();
        let edge = self.edge_radius(y.atan2(x));
        smooth_step((edge - radius) / self.iris_softness)
    }

    /// Weight of a ray of relative radius `rho`: 1 below `1 − rho_fade_width`, 0 from 1 on.
    pub fn rho_weight(&self, rho: f32) -> f32 {
        smooth_step((1.0 - rho) / self.rho_fade_width)
    }
}

/// `3t² − 2t³` of `t` clamped to [0, 1].
pub fn smooth_step(t: f32) -> f32 {
    let t = t.clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn masks(blades: u32, rotation_deg: f32, roundness: f32) -> MaskParameters {
        MaskParameters {
            blades,
            rotation_rad: rotation_deg.to_radians(),
            roundness,
            opening: 1.0,
            iris_softness: 0.01,
            rho_fade_width: 0.05,
        }
    }

    #[test]
    fn polygon_vertices_touch_the_circle_and_edges_reach_the_inradius() {
        let hexagon = masks(6, 10.0, 0.0);
        for k in 0..6 {
            let vertex = (10.0 + 60.0 * k as f32).to_radians();
            assert!((hexagon.edge_radius(vertex) - 1.0).abs() < 1e-5);
            let mid_edge = vertex + 30f32.to_radians();
            assert!((hexagon.edge_radius(mid_edge) - 30f32.to_radians().cos()).abs() < 1e-5);
        }
        let round = masks(6, 10.0, 1.0);
        assert!((round.edge_radius(40f32.to_radians()) - 1.0).abs() < 1e-6);
    }

    #[test]
    fn a_polygon_edge_is_straight() {
        let square = masks(4, 45.0, 0.0);
        for y in [-0.6f32, -0.2, 0.0, 0.3, 0.69] {
            let angle = y.atan2(std::f32::consts::FRAC_1_SQRT_2);
            let radius = square.edge_radius(angle);
            assert!((radius * angle.cos() - std::f32::consts::FRAC_1_SQRT_2).abs() < 1e-5);
        }
    }

    #[test]
    fn weights_fade_smoothly_to_zero_at_the_edges() {
        let round = masks(0, 0.0, 1.0);
        assert_eq!(round.iris_weight(0.5, 0.0), 1.0);
        assert_eq!(round.iris_weight(0.0, 1.001), 0.0);
        let halfway = round.iris_weight(0.995, 0.0);
        assert!((halfway - 0.5).abs() < 1e-3, "{halfway}");
        assert_eq!(round.rho_weight(0.9), 1.0);
        assert_eq!(round.rho_weight(1.0), 0.0);
        assert!((round.rho_weight(0.975) - 0.5).abs() < 1e-4);
    }
}
