//! Barycentric coordinates of a point relative to four reference points.
//!
//! Bodonyi & Kunkli (VCIBA 2020), eq. for the organism: with references
//! `p1..p4` in the local frame, solve `A w = x − p4` with
//! `A = [p1−p4, p2−p4, p3−p4]`, then `w4 = 1 − (w1 + w2 + w3)`. For the
//! organism `x = 0`, so the right-hand side is `−p4`. Because barycentric
//! coordinates are invariant under affine maps, the same weights applied to the
//! references' *global* positions give the point's global position.

use crate::geometry::{condition_from_singular_values, Mat3, Vec3};

/// Singular values below `largest * NUMERICAL_RANK_TOLERANCE` are treated as
/// zero in the solve, so that an exactly degenerate set still gives finite
/// (minimum-norm) weights instead of NaN.
pub const NUMERICAL_RANK_TOLERANCE: f64 = 1e-13;

/// A reference tetrahedron in one frame, factorised once for many points.
#[derive(Debug, Clone)]
pub struct BarycentricFrame {
    anchor: Vec3,
    pseudo_inverse: Mat3,
    condition: f64,
}

impl BarycentricFrame {
    /// Factorises `A = [p1−p4, p2−p4, p3−p4]` by SVD.
    pub fn new(references: &[Vec3; 4]) -> Self {
        let anchor = references[3];
        let edges = Mat3::from_columns(&[
            references[0] - anchor,
            references[1] - anchor,
            references[2] - anchor,
        ]);
        let (pseudo_inverse, condition) = truncated_pseudo_inverse(&edges);
        BarycentricFrame {
            anchor,
            pseudo_inverse,
            condition,
        }
    }

    /// The 2-norm condition number of `A` (infinite for a flat or collapsed set).
    pub fn condition(&self) -> f64 {
        self.condition
    }

    /// Barycentric coordinates `(w1, w2, w3, w4)` of `point`; they sum to one.
    pub fn coordinates(&self, point: &Vec3) -> [f64; 4] {
        let w = self.pseudo_inverse * (point - self.anchor);
        [w.x, w.y, w.z, 1.0 - (w.x + w.y + w.z)]
    }

    /// The linear part of the affine map that takes these local references to
    /// the given global ones: `G_d A⁺` with `G_d = [g1−g4, g2−g4, g3−g4]`.
    pub fn linear_map_to(&self, globals: &[Vec3; 4]) -> Mat3 {
        let global_edges = Mat3::from_columns(&[
            globals[0] - globals[3],
            globals[1] - globals[3],
            globals[2] - globals[3],
        ]);
        global_edges * self.pseudo_inverse
    }
}

/// The point with barycentric coordinates `weights` relative to `points`:
/// `Σ w_i p_i` (the paper's `G ŵ`).
pub fn combine(weights: &[f64; 4], points: &[Vec3; 4]) -> Vec3 {
    points[0] * weights[0]
        + points[1] * weights[1]
        + points[2] * weights[2]
        + points[3] * weights[3]
}

/// Condition number of the barycentric system for four points, without
/// keeping the factorisation (used when choosing a reference set).
pub fn reference_condition(references: &[Vec3; 4]) -> f64 {
    let anchor = references[3];
    let edges = Mat3::from_columns(&[
        references[0] - anchor,
        references[1] - anchor,
        references[2] - anchor,
    ]);
    let values = edges.singular_values();
    condition_from_singular_values(values.max(), values.min())
}

/// Pseudo-inverse of a 3×3 matrix from its SVD, with singular values below the
/// rank tolerance dropped, and the matrix's condition number.
pub fn truncated_pseudo_inverse(matrix: &Mat3) -> (Mat3, f64) {
    if !matrix.iter().all(|v| v.is_finite()) {
        return (Mat3::zeros(), f64::INFINITY);
    }
    let svd = matrix.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        return (Mat3::zeros(), f64::INFINITY);
    };
    let largest = svd.singular_values.max();
    let smallest = svd.singular_values.min();
    let cutoff = largest * NUMERICAL_RANK_TOLERANCE;
    let mut inverse_values = Mat3::zeros();
    for i in 0..3 {
        let sigma = svd.singular_values[i];
        if sigma > cutoff && sigma > 0.0 {
            inverse_values[(i, i)] = 1.0 / sigma;
        }
    }
    (
        v_t.transpose() * inverse_values * u.transpose(),
        condition_from_singular_values(largest, smallest),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::random::SplitMix64;

    fn random_point(rng: &mut SplitMix64, scale: f64) -> Vec3 {
        Vec3::new(
            rng.uniform(-scale, scale),
            rng.uniform(-scale, scale),
            rng.uniform(-scale, scale),
        )
    }

    fn random_well_conditioned_matrix(rng: &mut SplitMix64) -> Mat3 {
        loop {
            let m = Mat3::from_fn(|_, _| rng.uniform(-2.0, 2.0));
            let values = m.singular_values();
            if values.min() > 0.2 * values.max() {
                return m;
            }
        }
    }

    /// One case: barycentric coordinates of `point` are the same before and
    /// after the affine map `x → M x + c`, and they reproduce the point.
    fn check_affine_invariance(seed: u64) {
        let mut rng = SplitMix64::new(seed);
        let references = [
            random_point(&mut rng, 5.0),
            random_point(&mut rng, 5.0),
            random_point(&mut rng, 5.0),
            random_point(&mut rng, 5.0),
        ];
        let point = random_point(&mut rng, 5.0);
        let map = random_well_conditioned_matrix(&mut rng);
        let shift = random_point(&mut rng, 50.0);
        let mapped: [Vec3; 4] = references.map(|p| map * p + shift);
        let before = BarycentricFrame::new(&references);
        let after = BarycentricFrame::new(&mapped);
        if before.condition() > 1e4 {
            return;
        }
        let w_before = before.coordinates(&point);
        let w_after = after.coordinates(&(map * point + shift));
        let scale = w_before.iter().fold(1.0f64, |m, w| m.max(w.abs()));
        for i in 0..4 {
            assert!(
                (w_before[i] - w_after[i]).abs() <= 1e-10 * scale,
                "seed {seed}: w{i} {} vs {}",
                w_before[i],
                w_after[i]
            );
        }
        assert!((w_before.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        let rebuilt = combine(&w_before, &references);
        assert!(
            (rebuilt - point).norm() < 1e-10 * (1.0 + point.norm()),
            "seed {seed}"
        );
    }

    #[test]
    fn barycentric_coordinates_are_invariant_under_random_affine_maps() {
        for seed in 0..200 {
            check_affine_invariance(seed);
        }
    }

    #[test]
    fn organism_weights_solve_the_papers_system() {
        // A w = −p4 with the organism at the local origin.
        let references = [
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 2.0, 0.0),
            Vec3::new(0.0, 0.0, 3.0),
            Vec3::new(-1.0, -1.0, -1.0),
        ];
        let w = BarycentricFrame::new(&references).coordinates(&Vec3::zeros());
        let origin = combine(&w, &references);
        assert!(origin.norm() < 1e-14, "{origin}");
        let a = Mat3::from_columns(&[
            references[0] - references[3],
            references[1] - references[3],
            references[2] - references[3],
        ]);
        let residual = a * Vec3::new(w[0], w[1], w[2]) + references[3];
        assert!(residual.norm() < 1e-14);
    }

    #[test]
    fn coplanar_references_give_infinite_or_huge_condition_and_finite_weights() {
        let references = [
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(0.0, 0.0, 0.0),
        ];
        let frame = BarycentricFrame::new(&references);
        assert!(frame.condition() > 1e12, "{}", frame.condition());
        let w = frame.coordinates(&Vec3::new(0.3, 0.2, 5.0));
        assert!(w.iter().all(|v| v.is_finite()));
        let collapsed = BarycentricFrame::new(&[Vec3::zeros(); 4]);
        assert!(collapsed.condition().is_infinite());
        assert!(collapsed
            .coordinates(&Vec3::new(1.0, 2.0, 3.0))
            .iter()
            .all(|v| v.is_finite()));
    }

    #[test]
    fn linear_map_of_a_rotated_frame_is_the_rotation() {
        let rotation = nalgebra::Rotation3::from_euler_angles(0.3, -1.1, 2.0);
        let globals = [
            Vec3::new(1.0, 0.2, 0.0),
            Vec3::new(0.0, 2.0, 0.5),
            Vec3::new(0.3, 0.0, 3.0),
            Vec3::new(-1.0, -1.0, -1.0),
        ];
        let locals = globals.map(|g| rotation.inverse() * (g - Vec3::new(4.0, 5.0, 6.0)));
        let map = BarycentricFrame::new(&locals).linear_map_to(&globals);
        assert!((map - rotation.matrix()).norm() < 1e-12);
    }
}
