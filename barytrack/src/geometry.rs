//! Small fixed-size linear algebra shared by every module.
//!
//! Frames: a *local* (body) frame has the organism at its origin; the *global*
//! frame is the body frame of the first frame. A [`Pose`] maps body to global:
//! `p_global = rotation * p_body + position`. Lengths are in the input's unit.

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

pub type Vec3 = Vector3<f64>;
pub type Mat3 = Matrix3<f64>;

/// Pose of the organism in the global frame (body → global).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    pub rotation: UnitQuaternion<f64>,
    pub position: Vec3,
}

impl Pose {
    /// The pose of the first frame: the global frame itself.
    pub fn identity() -> Self {
        Pose {
            rotation: UnitQuaternion::identity(),
            position: Vec3::zeros(),
        }
    }

    /// Maps a body-frame point to the global frame.
    pub fn body_to_global(&self, body: &Vec3) -> Vec3 {
        self.rotation * body + self.position
    }

    /// Maps a global point into this body frame.
    pub fn global_to_body(&self, global: &Vec3) -> Vec3 {
        self.rotation.inverse() * (global - self.position)
    }
}

/// The rotation nearest (in the Frobenius norm) to a general 3×3 matrix: the
/// orthogonal polar factor with the reflection removed (Higham, "Computing the
/// polar decomposition", 1986). A zero matrix gives the identity.
pub fn nearest_rotation(matrix: &Mat3) -> UnitQuaternion<f64> {
    if !matrix.iter().all(|v| v.is_finite()) || matrix.norm() == 0.0 {
        return UnitQuaternion::identity();
    }
    let svd = matrix.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        return UnitQuaternion::identity();
    };
    let mut correction = Mat3::identity();
    if (u * v_t).determinant() < 0.0 {
        correction[(2, 2)] = -1.0;
    }
    let rotation = Rotation3::from_matrix_unchecked(u * correction * v_t);
    UnitQuaternion::from_rotation_matrix(&rotation)
}

/// Angle in radians between two orientations.
pub fn rotation_angle_between(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> f64 {
    a.angle_to(b)
}

/// Singular values of a 3×3 matrix, largest first.
pub fn singular_values_descending(matrix: &Mat3) -> [f64; 3] {
    let mut values: Vec<f64> = matrix.singular_values().iter().copied().collect();
    values.sort_by(|a, b| b.total_cmp(a));
    [values[0], values[1], values[2]]
}

/// Whether a condition number is above the limit (NaN counts as above).
pub fn condition_exceeds(condition: f64, limit: f64) -> bool {
    condition.is_nan() || condition > limit
}

/// Ratio of the largest to the smallest of the given non-negative singular
/// values; infinite when the smallest is zero, never NaN.
pub fn condition_from_singular_values(largest: f64, smallest: f64) -> f64 {
    if largest.is_nan() || largest <= 0.0 {
        f64::INFINITY
    } else if smallest > 0.0 {
        largest / smallest
    } else {
        f64::INFINITY
    }
}
