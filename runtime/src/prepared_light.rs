//! A light resolved against a table: its angles (incidence clamped to the fitted range),
//! zone weights, and the factors the evaluator and the rasterizers apply.

use crate::flare_table::FlareTable;
use crate::light::{Light, LightAngles, LightDirection};
use crate::runtime_error::RuntimeError;
use crate::zone_interpolation::{zone_weights, AngleClamp, InterpolationMode, ZoneWeights};

/// One light, ready to evaluate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedLight {
    /// The light as given.
    pub light: Light,
    /// θ as used (clamped to the zone range) and φ, radians.
    pub angles: LightAngles,
    /// The zone blend at θ.
    pub weights: ZoneWeights,
    /// Set when θ was clamped.
    pub clamp: Option<AngleClamp>,
}

impl PreparedLight {
    /// Resolves `light` over `zone_angles_deg`.
    pub fn new(
        light: &Light,
        zone_angles_deg: &[f32],
        mode: InterpolationMode,
    ) -> Result<PreparedLight, RuntimeError> {
        let angles = light.direction.angles().ok_or_else(|| {
            RuntimeError::setting(
                "light.direction",
                format!("{:?}", light.direction),
                "needs finite angles or a non-zero finite vector",
            )
        })?;
        if !light.intensity.is_finite() || light.intensity < 0.0 {
            return Err(RuntimeError::setting(
                "light.intensity",
                light.intensity,
                "must be finite and ≥ 0",
            ));
        }
        if light.colour.iter().any(|c| !c.is_finite()) {
            return Err(RuntimeError::setting(
                "light.colour",
                format!("{:?}", light.colour),
                "must be finite",
            ));
        }
        let incidence_deg = match light.direction {
            LightDirection::Angles { incidence_deg, .. } => incidence_deg,
            LightDirection::TowardLight(_) => angles.incidence_rad.to_degrees(),
        };
        let weights = zone_weights(zone_angles_deg, incidence_deg, mode);
        Ok(PreparedLight {
            light: *light,
            angles: LightAngles {
                incidence_rad: weights.angle_deg.to_radians(),
                azimuth_rad: angles.azimuth_rad,
            },
            weights,
            clamp: weights.clamp,
        })
    }

    /// Irradiance on the entrance plane: intensity × cos θ (per mm² of the plane).
    pub fn entrance_irradiance(&self) -> f64 {
        self.light.intensity as f64 * self.angles.incidence_rad.cos()
    }

    /// (cos φ, sin φ) of the azimuth rotation.
    pub fn rotation(&self) -> [f64; 2] {
        let (sin, cos) = self.angles.azimuth_rad.sin_cos();
        [cos, sin]
    }
}

/// The fitted zone centres a light is resolved over, degrees ascending: a table, or its
/// zone angles (`&table.header().zone_angles_deg`) where the table is not at hand.
pub trait ZoneAngles {
    /// The zone centres, degrees.
    fn zone_angles_deg(&self) -> &[f32];
}

impl ZoneAngles for FlareTable {
    fn zone_angles_deg(&self) -> &[f32] {
        &self.header().zone_angles_deg
    }
}

impl ZoneAngles for [f32] {
    fn zone_angles_deg(&self) -> &[f32] {
        self
    }
}

impl ZoneAngles for Vec<f32> {
    fn zone_angles_deg(&self) -> &[f32] {
        self
    }
}

/// Resolves every light over the zones of `zones`: a [`FlareTable`]
/// (`prepare_lights(&lights, &table, mode)`) or its zone angles.
pub fn prepare_lights<Z: ZoneAngles + ?Sized>(
    lights: &[Light],
    zones: &Z,
    mode: InterpolationMode,
) -> Result<Vec<PreparedLight>, RuntimeError> {
    let zone_angles_deg = zones.zone_angles_deg();
    lights
        .iter()
        .map(|light| PreparedLight::new(light, zone_angles_deg, mode))
        .collect()
}
