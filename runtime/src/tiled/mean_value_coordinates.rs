//! Mean value coordinates of a point in a quadrilateral (Floater 2003; Hormann & Floater
//! 2006): generalized barycentric coordinates, positive inside any simple polygon (convex
//! or not), linear along its edges, reproducing affine functions exactly. They are the
//! interpolation the tiled rasterizer uses inside a quad (after Loop & DeRose 1989).

/// The four weights (summing to 1) of point `p` in quad `corners` (in order around it,
/// either orientation). A point on a corner gets that corner's weight 1; a point on an
/// edge gets the edge's linear weights. None when `p` is outside every sensible use (the
/// weights sum to 0: `p` on the extension of a degenerate quad).
pub fn mean_value_coordinates(corners: &[[f64; 2]; 4], p: [f64; 2]) -> Option<[f64; 4]> {
    let s: [[f64; 2]; 4] = corners.map(|c| [c[0] - p[0], c[1] - p[1]]);
    let r: [f64; 4] = s.map(|v| (v[0] * v[0] + v[1] * v[1]).sqrt());
    let scale = r
        .iter()
        .cloned()
        .fold(0.0f64, f64::max)
        .max(f64::MIN_POSITIVE);
    let tiny = 1e-12 * scale;
    let mut weights = [0.0f64; 4];
    for i in 0..4 {
        if r[i] <= tiny {
            weights[i] = 1.0;
            return Some(weights);
        }
    }
    let mut tangents = [0.0f64; 4];
    for i in 0..4 {
        let j = (i + 1) % 4;
        let cross = s[i][0] * s[j][1] - s[i][1] * s[j][0];
        let dot = s[i][0] * s[j][0] + s[i][1] * s[j][1];
        if cross.abs() <= tiny * scale && dot < 0.0 {
            let t = r[i] / (r[i] + r[j]);
            weights[i] = 1.0 - t;
            weights[j] = t;
            return Some(weights);
        }
        tangents[i] = (r[i] * r[j] - dot) / cross;
    }
    let mut sum = 0.0;
    for i in 0..4 {
        let previous = (i + 3) % 4;
        weights[i] = (tangents[previous] + tangents[i]) / r[i];
        sum += weights[i];
    }
    if sum == 0.0 || !sum.is_finite() {
        return None;
    }
    Some(weights.map(|w| w / sum))
}

#[cfg(test)]
mod tests {
    use super::*;

    const CONVEX: [[f64; 2]; 4] = [[0.0, 0.0], [4.0, 0.5], [3.5, 3.0], [0.5, 2.5]];
    const DART: [[f64; 2]; 4] = [[0.0, 0.0], [4.0, 0.0], [1.5, 1.0], [0.0, 4.0]];

    fn interpolate(corners: &[[f64; 2]; 4], p: [f64; 2], values: [f64; 4]) -> f64 {
        let w = mean_value_coordinates(corners, p).unwrap();
        (0..4).map(|i| w[i] * values[i]).sum()
    }

    #[test]
    fn they_reproduce_affine_functions_in_convex_and_concave_quads() {
        let affine = |q: [f64; 2]| 0.3 + 2.0 * q[0] - 0.7 * q[1];
        for corners in [CONVEX, DART] {
            let values = corners.map(affine);
            for p in [[1.0, 1.0], [2.0, 0.4], [0.6, 2.0], [1.2, 0.9]] {
                let w = mean_value_coordinates(&corners, p).unwrap();
                assert!(w.iter().all(|&w| w > 0.0), "{corners:?} {p:?}: {w:?}");
                let value = interpolate(&corners, p, values);
                assert!(
                    (value - affine(p)).abs() < 1e-12,
                    "{value} vs {}",
                    affine(p)
                );
            }
        }
    }

    #[test]
    fn corners_and_edges_get_their_own_values() {
        let values = [1.0, 2.0, 3.0, 4.0];
        for k in 0..4 {
            assert_eq!(interpolate(&CONVEX, CONVEX[k], values), values[k]);
        }
        let middle = [
            0.5 * (CONVEX[1][0] + CONVEX[2][0]),
            0.5 * (CONVEX[1][1] + CONVEX[2][1]),
        ];
        assert!((interpolate(&CONVEX, middle, values) - 2.5).abs() < 1e-12);
        let orientation_flipped = [CONVEX[3], CONVEX[2], CONVEX[1], CONVEX[0]];
        let p = [1.7, 1.3];
        let a = interpolate(&CONVEX, p, values);
        let b = interpolate(&orientation_flipped, p, [4.0, 3.0, 2.0, 1.0]);
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    }
}
