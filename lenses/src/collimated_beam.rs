//! The light of DESIGN.md ("Light and pupil"): a point at infinity, i.e. a collimated beam at incidence angle θ,
//! tilted in the y–z plane (azimuth 0). Rays start on the entrance plane.

use crate::sequential_trace::Ray;
use crate::vector3::Vector3;

/// The unit direction of a beam at incidence angle `theta_rad` to the axis, tilted toward +y.
pub fn beam_direction(theta_rad: f64) -> Vector3 {
    Vector3::new(0.0, theta_rad.sin(), theta_rad.cos())
}

/// The ray of the beam that crosses the entrance plane z = `entrance_z_mm` at (x, y) mm.
pub fn beam_ray(theta_rad: f64, entrance_z_mm: f64, x_mm: f64, y_mm: f64) -> Ray {
    Ray {
        origin: Vector3::new(x_mm, y_mm, entrance_z_mm),
        direction: beam_direction(theta_rad),
    }
}
