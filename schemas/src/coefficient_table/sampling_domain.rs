//! The rectangle of the entrance plane sampled for one ghost and zone, and the
//! normalization of polynomial inputs over it.

use serde::{Deserialize, Serialize};

use super::validation_problem::{require, require_finite, ValidationProblem};

/// Sampled rectangle on the entrance plane (the plane just in front of the first
/// interface, at `TableHeader::entrance_plane_z_mm`), in mm, lens frame (x right, y up,
/// beam tilted in the y–z plane).
///
/// Inputs are normalized over it: `x_p = 2 (x − x_min) / (x_max − x_min) − 1`, the same
/// for `y_p`, and `r_p = sqrt(x_p² + y_p²)`; the rectangle maps to [−1, 1]².
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SamplingDomain {
    /// Smallest x, mm.
    pub x_min_mm: f32,
    /// Largest x, mm.
    pub x_max_mm: f32,
    /// Smallest y, mm.
    pub y_min_mm: f32,
    /// Largest y, mm.
    pub y_max_mm: f32,
}

impl SamplingDomain {
    /// Polynomial inputs `(x_p, y_p, r_p, 1 − r_p)` of the entrance-plane point
    /// (`x_mm`, `y_mm`).
    pub fn normalized_inputs(&self, x_mm: f64, y_mm: f64) -> [f64; 4] {
        let x_p = normalize(x_mm, self.x_min_mm, self.x_max_mm);
        let y_p = normalize(y_mm, self.y_min_mm, self.y_max_mm);
        let r_p = (x_p * x_p + y_p * y_p).sqrt();
        [x_p, y_p, r_p, 1.0 - r_p]
    }

    /// Entrance-plane point (mm) whose normalized position is (`x_p`, `y_p`).
    pub fn denormalize(&self, x_p: f64, y_p: f64) -> [f64; 2] {
        [
            denormalize(x_p, self.x_min_mm, self.x_max_mm),
            denormalize(y_p, self.y_min_mm, self.y_max_mm),
        ]
    }

    /// Finite bounds with `min < max` on both axes.
    pub fn validate(&self, field: &str) -> Result<(), ValidationProblem> {
        let bounds = [
            ("x_min_mm", self.x_min_mm),
            ("x_max_mm", self.x_max_mm),
            ("y_min_mm", self.y_min_mm),
            ("y_max_mm", self.y_max_mm),
        ];
        for (name, value) in bounds {
            require_finite(value as f64, || format!("{field}.{name}"))?;
        }
        require(
            self.x_min_mm < self.x_max_mm,
            || field.to_string(),
            || {
                format!(
                    "x_min_mm {} is not below x_max_mm {}",
                    self.x_min_mm, self.x_max_mm
                )
            },
        )?;
        require(
            self.y_min_mm < self.y_max_mm,
            || field.to_string(),
            || {
                format!(
                    "y_min_mm {} is not below y_max_mm {}",
                    self.y_min_mm, self.y_max_mm
                )
            },
        )
    }
}

/// Maps `value` in [`min`, `max`] to [−1, 1].
fn normalize(value: f64, min: f32, max: f32) -> f64 {
    let (min, max) = (min as f64, max as f64);
    2.0 * (value - min) / (max - min) - 1.0
}

/// Inverse of [`normalize`].
fn denormalize(normalized: f64, min: f32, max: f32) -> f64 {
    let (min, max) = (min as f64, max as f64);
    min + (normalized + 1.0) * 0.5 * (max - min)
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOMAIN: SamplingDomain = SamplingDomain {
        x_min_mm: -2.0,
        x_max_mm: 6.0,
        y_min_mm: 1.0,
        y_max_mm: 3.0,
    };

    #[test]
    fn corners_and_centre_map_to_the_unit_square() {
        assert_eq!(
            DOMAIN.normalized_inputs(-2.0, 1.0),
            [-1.0, -1.0, 2f64.sqrt(), 1.0 - 2f64.sqrt()]
        );
        assert_eq!(DOMAIN.normalized_inputs(6.0, 3.0)[..2], [1.0, 1.0]);
        assert_eq!(DOMAIN.normalized_inputs(2.0, 2.0), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(DOMAIN.normalized_inputs(4.0, 2.0), [0.5, 0.0, 0.5, 0.5]);
    }

    #[test]
    fn denormalize_inverts_normalize() {
        for (x, y) in [(-2.0, 1.0), (0.3, 2.9), (5.5, 1.25)] {
            let [x_p, y_p, _, _] = DOMAIN.normalized_inputs(x, y);
            let [x_back, y_back] = DOMAIN.denormalize(x_p, y_p);
            assert!((x_back - x).abs() < 1e-12 && (y_back - y).abs() < 1e-12);
        }
    }

    #[test]
    fn validation_rejects_empty_and_non_finite_rectangles() {
        assert!(DOMAIN.validate("d").is_ok());
        let flat = SamplingDomain {
            x_max_mm: -2.0,
            ..DOMAIN
        };
        assert!(matches!(
            flat.validate("d"),
            Err(ValidationProblem::Invalid { .. })
        ));
        let upside_down = SamplingDomain {
            y_min_mm: 4.0,
            ..DOMAIN
        };
        assert!(matches!(
            upside_down.validate("d"),
            Err(ValidationProblem::Invalid { .. })
        ));
        let not_a_number = SamplingDomain {
            y_max_mm: f32::NAN,
            ..DOMAIN
        };
        assert!(matches!(
            not_a_number.validate("d"),
            Err(ValidationProblem::NonFinite { field, .. }) if field == "d.y_max_mm"
        ));
    }
}
