//! Which pixel centres a quad covers, exactly as the per-ghost baseline decides it: the
//! quad is the triangles (v0, v1, v2) and (v0, v2, v3); a centre on an edge belongs to one
//! of the two directions of the edge, so shared edges are drawn once.

/// Twice the signed area of (a, b, p): > 0 when p is left of a → b in a y-up frame.
pub fn edge_function(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
}

/// Whether a centre exactly on directed edge a → b belongs to the triangle.
pub fn owns_edge(a: [f64; 2], b: [f64; 2]) -> bool {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    dy > 0.0 || (dy == 0.0 && dx > 0.0)
}

/// The corner indices of the quad's two triangles.
pub const TRIANGLES: [[usize; 3]; 2] = [[0, 1, 2], [0, 2, 3]];

/// A triangle prepared for coverage tests: corners reordered to positive orientation.
#[derive(Debug, Clone, Copy)]
pub struct CoverageTriangle {
    /// Corner positions, pixels, in positive orientation.
    pub pixel: [[f64; 2]; 3],
    /// Which quad corner each of `pixel` is.
    pub corner: [usize; 3],
    /// Twice the area (> 0).
    pub area: f64,
    /// Whether the corners were already in positive orientation (not swapped).
    pub positive: bool,
}

impl CoverageTriangle {
    /// Triangle `corners` of quad `corners_px`, or None when it has no area (or is not
    /// finite): the baseline draws nothing for it.
    pub fn new(corners_px: &[[f32; 2]; 4], corners: [usize; 3]) -> Option<CoverageTriangle> {
        let [mut a, mut b, c] = corners;
        let position = |k: usize| corners_px[k].map(|v| v as f64);
        let mut area = edge_function(position(a), position(b), position(c));
        if area == 0.0 || !area.is_finite() {
            return None;
        }
        let positive = area > 0.0;
        if !positive {
            std::mem::swap(&mut a, &mut b);
            area = -area;
        }
        Some(CoverageTriangle {
            pixel: [position(a), position(b), position(c)],
            corner: [a, b, c],
            area,
            positive,
        })
    }

    /// The barycentric weights of `pixel` centre `p` for corners `self.corner`, or None
    /// when the triangle does not own the centre.
    pub fn weights(&self, p: [f64; 2]) -> Option<[f64; 3]> {
        let [a, b, c] = self.pixel;
        let edges = [(b, c), (c, a), (a, b)];
        let mut weights = [0.0f64; 3];
        for (k, (from, to)) in edges.iter().enumerate() {
            let e = edge_function(*from, *to, p);
            if e < 0.0 || (e == 0.0 && !owns_edge(*from, *to)) {
                return None;
            }
            weights[k] = e / self.area;
        }
        Some(weights)
    }
}
