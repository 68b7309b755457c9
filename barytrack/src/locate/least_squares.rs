//! Least squares over all visible known foods: the affine map `x → M x + t`
//! minimising `Σ |M l_i + t − g_i|²`. With exactly four foods it is the map of
//! the barycentric method; with more it averages their noise. Solved on
//! centred coordinates by SVD (never the normal equations); the condition
//! number is that of the centred local coordinates, large when the foods are
//! nearly coplanar.

use nalgebra::DMatrix;

use crate::barycentric::NUMERICAL_RANK_TOLERANCE;
use crate::geometry::{condition_from_singular_values, Mat3, Vec3};
use crate::locate::{FrameMap, MethodSolution, VisibleKnownFood};

pub fn solve(visible: &[VisibleKnownFood], max_condition: f64) -> MethodSolution {
    let n = visible.len() as f64;
    let local_centroid = visible.iter().map(|v| v.local).sum::<Vec3>() / n;
    let global_centroid = visible.iter().map(|v| v.global).sum::<Vec3>() / n;
    let local = DMatrix::from_fn(visible.len(), 3, |r, c| {
        visible[r].local[c] - local_centroid[c]
    });
    let global = DMatrix::from_fn(visible.len(), 3, |r, c| {
        visible[r].global[c] - global_centroid[c]
    });
    let svd = local.svd(true, true);
    let largest = svd.singular_values.max();
    let smallest = svd.singular_values.min();
    let condition = condition_from_singular_values(largest, smallest);
    let linear = match (&svd.u, &svd.v_t) {
        (Some(u), Some(v_t)) => {
            // X = V Σ⁺ Uᵀ G solves local · X ≈ global; the map's matrix is Xᵀ.
            let projected = u.transpose() * &global;
            let mut x = Mat3::zeros();
            for k in 0..svd.singular_values.len() {
                let sigma = svd.singular_values[k];
                if sigma > largest * NUMERICAL_RANK_TOLERANCE && sigma > 0.0 {
                    for row in 0..3 {
                        for col in 0..3 {
                            x[(row, col)] += v_t[(k, row)] * projected[(k, col)] / sigma;
                        }
                    }
                }
            }
            x.transpose()
        }
        _ => Mat3::zeros(),
    };
    let translation = global_centroid - linear * local_centroid;
    MethodSolution {
        map: FrameMap::Affine {
            linear,
            translation,
        },
        condition,
        degenerate: crate::geometry::condition_exceeds(condition, max_condition),
    }
}
