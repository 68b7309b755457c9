//! What the rasterizers need besides the ray grids: image size, the map from sensor
//! millimetres to pixels, the iris and the fades, and the quad area floor.

use crate::iris::{Iris, MaskParameters};
use crate::runtime_error::RuntimeError;

/// Sensor millimetres to pixels: pixel `(column, row)` with row 0 at the top,
/// `column = centre_px[0] + x_s / mm_per_pixel`, `row = centre_px[1] − y_s / mm_per_pixel`
/// (square pixels; pixel centres at half-integers).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorMapping {
    /// Sensor millimetres per pixel.
    pub mm_per_pixel: f32,
    /// Pixel position of the optical axis.
    pub centre_px: [f32; 2],
}

impl SensorMapping {
    /// The sensor of `sensor_mm` (width, height) filling a `width` × `height` image,
    /// centred, cropped along the axis whose aspect overflows.
    pub fn cover(sensor_mm: [f32; 2], width: u32, height: u32) -> SensorMapping {
        let per_x = sensor_mm[0] / width as f32;
        let per_y = sensor_mm[1] / height as f32;
        SensorMapping {
            mm_per_pixel: per_x.min(per_y),
            centre_px: [0.5 * width as f32, 0.5 * height as f32],
        }
    }

    /// Pixel position of sensor point (`x_mm`, `y_mm`).
    pub fn to_pixel(&self, x_mm: f32, y_mm: f32) -> [f32; 2] {
        [
            self.centre_px[0] + x_mm / self.mm_per_pixel,
            self.centre_px[1] - y_mm / self.mm_per_pixel,
        ]
    }

    /// Sensor area of one pixel, mm².
    pub fn pixel_area_mm2(&self) -> f32 {
        self.mm_per_pixel * self.mm_per_pixel
    }
}

/// Everything a rasterizer needs besides the ray grids and the lights.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderSettings {
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// Sensor mm to pixels.
    pub mapping: SensorMapping,
    /// Iris shape.
    pub iris: Iris,
    /// Iris size, stop semi-apertures (1: fully open).
    pub iris_opening: f32,
    /// Width of the iris edge fade, stop semi-apertures.
    pub iris_softness: f32,
    /// Width of the ρ fade below 1.
    pub rho_fade_width: f32,
    /// Smallest sensor area a quad counts with, pixels² (caustic clamp).
    pub min_quad_area_px: f32,
}

impl RenderSettings {
    /// Defaults for a `width` × `height` image of a sensor of `sensor_mm`: round iris,
    /// fully open, soft edges of 0.02 and ρ fade 0.05, quad area floor ¼ pixel².
    pub fn new(width: u32, height: u32, sensor_mm: [f32; 2]) -> RenderSettings {
        RenderSettings {
            width,
            height,
            mapping: SensorMapping::cover(sensor_mm, width, height),
            iris: Iris::Round,
            iris_opening: 1.0,
            iris_softness: 0.02,
            rho_fade_width: 0.05,
            min_quad_area_px: 0.25,
        }
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), RuntimeError> {
        let positive = [
            ("mapping.mm_per_pixel", self.mapping.mm_per_pixel),
            ("iris_opening", self.iris_opening),
            ("iris_softness", self.iris_softness),
            ("rho_fade_width", self.rho_fade_width),
            ("min_quad_area_px", self.min_quad_area_px),
        ];
        for (field, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(RuntimeError::setting(
                    field,
                    value,
                    "must be finite and > 0",
                ));
            }
        }
        for (field, value) in [("width", self.width), ("height", self.height)] {
            if !(1..=16384).contains(&value) {
                return Err(RuntimeError::setting(
                    field,
                    value,
                    "must be 1 to 16384 pixels",
                ));
            }
        }
        if self.mapping.centre_px.iter().any(|c| !c.is_finite()) {
            return Err(RuntimeError::setting(
                "mapping.centre_px",
                format!("{:?}", self.mapping.centre_px),
                "must be finite",
            ));
        }
        if let Iris::Polygon {
            blades,
            rotation_deg,
            roundness,
        } = self.iris
        {
            if !(3..=64).contains(&blades) {
                return Err(RuntimeError::setting(
                    "iris.blades",
                    blades,
                    "must be 3 to 64",
                ));
            }
            if !rotation_deg.is_finite() {
                return Err(RuntimeError::setting(
                    "iris.rotation_deg",
                    rotation_deg,
                    "must be finite",
                ));
            }
            if !(0.0..=1.0).contains(&roundness) {
                return Err(RuntimeError::setting(
                    "iris.roundness",
                    roundness,
                    "must be in [0, 1]",
                ));
            }
        }
        Ok(())
    }

    /// The mask parameters of the iris and the fades.
    pub fn masks(&self) -> MaskParameters {
        let (blades, rotation_rad, roundness) = match self.iris {
            Iris::Round => (0, 0.0, 1.0),
            Iris::Polygon {
                blades,
                rotation_deg,
                roundness,
            } => (blades, rotation_deg.to_radians(), roundness),
        };
        MaskParameters {
            blades,
            rotation_rad,
            roundness,
            opening: self.iris_opening,
            iris_softness: self.iris_softness,
            rho_fade_width: self.rho_fade_width,
        }
    }

    /// The quad area floor in mm².
    pub fn min_quad_area_mm2(&self) -> f32 {
        self.min_quad_area_px * self.mapping.pixel_area_mm2()
    }
}
