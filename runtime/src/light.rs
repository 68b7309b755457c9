//! A light: a point at infinity seen by the camera, its direction, intensity and colour.
//!
//! Frame (DESIGN.md, "Frames"): lens frame, x right, y up, +z along the optical axis from the object
//! side toward the sensor. The fitted beam at azimuth 0 travels along
//! `(0, sin θ, cos θ)`; a light at azimuth φ is that beam rotated by φ about +z, so it
//! travels along `(−sin φ sin θ, cos φ sin θ, cos θ)`.

/// Where the light is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightDirection {
    /// Incidence angle θ to the axis and azimuth φ about it, degrees.
    Angles {
        /// θ, degrees, in [0, 90).
        incidence_deg: f64,
        /// φ, degrees; 0 is the fitted plane (beam travelling toward +y).
        azimuth_deg: f64,
    },
    /// The direction from the camera toward the light, lens frame (any length > 0); a
    /// light straight ahead is `(0, 0, −1)`.
    TowardLight([f64; 3]),
}

/// θ and φ of a light, radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightAngles {
    /// Incidence angle to the axis, radians, in [0, π].
    pub incidence_rad: f64,
    /// Azimuth about the axis, radians.
    pub azimuth_rad: f64,
}

impl LightDirection {
    /// θ and φ of the direction; `None` for a zero-length or non-finite vector or angle.
    pub fn angles(&self) -> Option<LightAngles> {
        match *self {
            LightDirection::Angles {
                incidence_deg,
                azimuth_deg,
            } => (incidence_deg.is_finite() && azimuth_deg.is_finite()).then(|| LightAngles {
                incidence_rad: incidence_deg.to_radians(),
                azimuth_rad: azimuth_deg.to_radians(),
            }),
            LightDirection::TowardLight([x, y, z]) => {
                let length = (x * x + y * y + z * z).sqrt();
                if !length.is_finite() || length == 0.0 {
                    return None;
                }
                let travel = [-x / length, -y / length, -z / length];
                let sideways = travel[0].hypot(travel[1]);
                let azimuth_rad = if sideways == 0.0 {
                    0.0
                } else {
                    (-travel[0]).atan2(travel[1])
                };
                Some(LightAngles {
                    incidence_rad: sideways.atan2(travel[2]),
                    azimuth_rad,
                })
            }
        }
    }
}

/// One light of a frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Light {
    /// Where it is.
    pub direction: LightDirection,
    /// Irradiance of the beam on a plane normal to it, in the image's units per mm²
    /// (the image then holds irradiance in the same units per mm² of sensor).
    pub intensity: f32,
    /// Linear sRGB tint multiplying the spectrum's colour; `[1, 1, 1]` is an equal-energy
    /// white light.
    pub colour: [f32; 3],
}

impl Light {
    /// A white light of `intensity` at incidence `incidence_deg` and azimuth `azimuth_deg`.
    pub fn white(incidence_deg: f64, azimuth_deg: f64, intensity: f32) -> Light {
        Light {
            direction: LightDirection::Angles {
                incidence_deg,
                azimuth_deg,
            },
            intensity,
            colour: [1.0, 1.0, 1.0],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_vector(toward: [f64; 3], incidence_deg: f64, azimuth_deg: f64) {
        let angles = LightDirection::TowardLight(toward).angles().unwrap();
        assert!(
            (angles.incidence_rad.to_degrees() - incidence_deg).abs() < 1e-9,
            "{toward:?}: θ {}",
            angles.incidence_rad.to_degrees()
        );
        assert!(
            (angles.azimuth_rad.to_degrees() - azimuth_deg).abs() < 1e-9,
            "{toward:?}: φ {}",
            angles.azimuth_rad.to_degrees()
        );
    }

    #[test]
    fn direction_vectors_give_the_angles_of_the_travelling_beam() {
        check_vector([0.0, 0.0, -1.0], 0.0, 0.0);
        let (s, c) = 30f64.to_radians().sin_cos();
        check_vector([0.0, -s, -c], 30.0, 0.0);
        check_vector([s, 0.0, -c], 30.0, 90.0);
        check_vector([-s, 0.0, -c], 30.0, -90.0);
        check_vector([0.0, 2.0 * s, -2.0 * c], 30.0, 180.0);
    }

    #[test]
    fn angles_round_trip_through_the_travel_direction() {
        for (theta, phi) in [(10.0f64, 37.0f64), (45.0, -120.0), (5.0, 179.0)] {
            let (t, p) = (theta.to_radians(), phi.to_radians());
            let travel = [-p.sin() * t.sin(), p.cos() * t.sin(), t.cos()];
            check_vector([-travel[0], -travel[1], -travel[2]], theta, phi);
        }
    }

    #[test]
    fn degenerate_directions_have_no_angles() {
        assert!(LightDirection::TowardLight([0.0; 3]).angles().is_none());
        assert!(LightDirection::TowardLight([f64::NAN, 0.0, 1.0])
            .angles()
            .is_none());
        let bad = LightDirection::Angles {
            incidence_deg: f64::INFINITY,
            azimuth_deg: 0.0,
        };
        assert!(bad.angles().is_none());
    }
}
