//! The flux-conserving gain of one quad of a ray grid: the quad between rays
//! `v0 = (row, column)`, `v1 = (row, column + 1)`, `v2 = (row + 1, column + 1)`,
//! `v3 = (row + 1, column)` is drawn as triangles (v0, v1, v2) and (v0, v2, v3). Its
//! irradiance is τ × the source flux through its entrance cell ÷ its sensor area, so the
//! gain is 1 / sensor area. A folded quad (a caustic crosses it: its triangles have opposite
//! orientations) counts the sum of its triangles' areas; a quad smaller than the floor counts
//! the floor. The GPU quad setup pass (`shaders/quad_setup.wgsl`) computes the same in f32.

/// What happened to a quad.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QuadKind {
    /// Drawn with its own area.
    Regular,
    /// Drawn with its area raised to the floor.
    Degenerate,
    /// Its triangles have opposite orientations; drawn with the sum of their areas (and
    /// the floor, if that is smaller).
    Folded,
    /// Not drawn: every corner has ρ ≥ 1 or τ ≤ 0, or a corner is not finite.
    Culled,
}

/// The gain of one quad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadGain {
    /// What happened.
    pub kind: QuadKind,
    /// 1 / the sensor area counted, mm⁻² (0 when culled).
    pub gain: f32,
}

/// Signed area of triangle (a, b, c), half the cross product (b − a) × (c − a).
pub fn signed_triangle_area(a: [f32; 2], b: [f32; 2], c: [f32; 2]) -> f32 {
    0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
}

/// The gain of the quad with sensor corners `corners_mm` (v0..v3), relative radii `rho` and
/// transmittances `tau` at the corners, and area floor `min_area_mm2`.
pub fn quad_gain(
    corners_mm: [[f32; 2]; 4],
    rho: [f32; 4],
    tau: [f32; 4],
    min_area_mm2: f32,
) -> QuadGain {
    let culled = QuadGain {
        kind: QuadKind::Culled,
        gain: 0.0,
    };
    let finite = corners_mm
        .iter()
        .flatten()
        .chain(&rho)
        .chain(&tau)
        .all(|v| v.is_finite());
    if !finite || rho.iter().all(|&r| r >= 1.0) || tau.iter().all(|&t| t <= 0.0) {
        return culled;
    }
    let [v0, v1, v2, v3] = corners_mm;
    let first = signed_triangle_area(v0, v1, v2);
    let second = signed_triangle_area(v0, v2, v3);
    let area = first.abs() + second.abs();
    let folded = first * second < 0.0;
    let kind = if folded {
        QuadKind::Folded
    } else if area < min_area_mm2 {
        QuadKind::Degenerate
    } else {
        QuadKind::Regular
    };
    QuadGain {
        kind,
        gain: 1.0 / area.max(min_area_mm2),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CLEAR: [f32; 4] = [0.1; 4];
    const TAU: [f32; 4] = [0.5; 4];

    #[test]
    fn a_unit_square_has_gain_one_in_either_orientation() {
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let gain = quad_gain(square, CLEAR, TAU, 1e-3);
        assert_eq!(
            gain,
            QuadGain {
                kind: QuadKind::Regular,
                gain: 1.0
            }
        );
        let mirrored = square.map(|[x, y]| [-x, y]);
        assert_eq!(quad_gain(mirrored, CLEAR, TAU, 1e-3).gain, 1.0);
    }

    #[test]
    fn folded_and_degenerate_quads_are_clamped() {
        let bow_tie = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]];
        let folded = quad_gain(bow_tie, CLEAR, TAU, 1e-3);
        assert_eq!(folded.kind, QuadKind::Folded);
        assert!((folded.gain - 1.0).abs() < 1e-6, "{folded:?}");
        let sliver = [[0.0, 0.0], [1.0, 0.0], [1.0, 1e-5], [0.0, 1e-5]];
        let degenerate = quad_gain(sliver, CLEAR, TAU, 1e-3);
        assert_eq!(degenerate.kind, QuadKind::Degenerate);
        assert!((degenerate.gain - 1e3).abs() < 1e-3, "{degenerate:?}");
        let point = [[2.0, 2.0]; 4];
        assert_eq!(quad_gain(point, CLEAR, TAU, 0.5).gain, 2.0);
    }

    #[test]
    fn clipped_dark_and_broken_quads_are_culled() {
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert_eq!(
            quad_gain(square, [1.0, 1.2, 3.0, 1.0], TAU, 1e-3).kind,
            QuadKind::Culled
        );
        assert_eq!(
            quad_gain(square, CLEAR, [0.0, -1e-3, 0.0, 0.0], 1e-3).kind,
            QuadKind::Culled
        );
        let broken = [[0.0, 0.0], [f32::NAN, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert_eq!(quad_gain(broken, CLEAR, TAU, 1e-3).kind, QuadKind::Culled);
        assert_eq!(
            quad_gain(square, [1.0, 0.99, 1.0, 1.0], TAU, 1e-3).kind,
            QuadKind::Regular
        );
    }
}
