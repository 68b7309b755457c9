//! Rigid fit: the rotation and translation minimising `Σ |R l_i + t − g_i|²`
//! (Kabsch, "A solution for the best rotation to relate two sets of vectors",
//! Acta Cryst. A32, 1976), with the reflection correction. It gives the
//! organism's orientation directly. Coplanar foods are fine for it; it is
//! degenerate only when they are (nearly) collinear, so its condition number
//! is `sqrt(s1/s2)` of the cross-covariance's singular values (the ratio of the
//! two largest spreads of the local coordinates).

use nalgebra::{Rotation3, UnitQuaternion};

use crate::geometry::{condition_from_singular_values, Mat3, Vec3};
use crate::locate::{FrameMap, MethodSolution, VisibleKnownFood};

pub fn solve(visible: &[VisibleKnownFood], max_condition: f64) -> MethodSolution {
    let n = visible.len() as f64;
    let local_centroid = visible.iter().map(|v| v.local).sum::<Vec3>() / n;
    let global_centroid = visible.iter().map(|v| v.global).sum::<Vec3>() / n;
    let mut covariance = Mat3::zeros();
    for v in visible {
        covariance += (v.local - local_centroid) * (v.global - global_centroid).transpose();
    }
    let svd = covariance.svd(true, true);
    let mut values: Vec<f64> = svd.singular_values.iter().copied().collect();
    values.sort_by(|a, b| b.total_cmp(a));
    let condition = condition_from_singular_values(values[0], values[1]).sqrt();
    let rotation = match (svd.u, svd.v_t) {
        (Some(u), Some(v_t)) if covariance.iter().all(|c| c.is_finite()) => {
            let v = v_t.transpose();
            let mut correction = Mat3::identity();
            if (v * u.transpose()).determinant() < 0.0 {
                // Flip the axis of the smallest singular value.
                let smallest = (0..3)
                    .min_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b]))
                    .unwrap_or(2);
                correction[(smallest, smallest)] = -1.0;
            }
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
                v * correction * u.transpose(),
            ))
        }
        _ => UnitQuaternion::identity(),
    };
    let translation = global_centroid - rotation * local_centroid;
    MethodSolution {
        map: FrameMap::Rigid {
            rotation,
            translation,
        },
        condition,
        degenerate: crate::geometry::condition_exceeds(condition, max_condition),
    }
}
