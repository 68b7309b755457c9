//! The exact quad–tile overlap test of the binning stages: a quad overlaps a tile when one
//! of its triangles meets the rectangle of the tile's pixel centres (separating axes: the
//! two image axes and the triangle's three edge normals), in f32 as the GPU computes it.
//! The rectangle is grown by [`OVERLAP_MARGIN_PX`] so that rounding never drops a pixel
//! the shading would cover; a triangle without area in f32 is binned by its bounding box.

use crate::tiled::quad_coverage::TRIANGLES;
use crate::tiled::tiled_quad::TiledQuad;

/// Margin added around a tile's pixel centres, pixels.
pub const OVERLAP_MARGIN_PX: f32 = 1e-3;

/// A rectangle of pixel centres: `[x0, x1] × [y0, y1]`, pixels (closed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CentreBox {
    /// Smallest x.
    pub x0: f32,
    /// Largest x.
    pub x1: f32,
    /// Smallest y.
    pub y0: f32,
    /// Largest y.
    pub y1: f32,
}

impl CentreBox {
    /// The centres of pixels `[px0, px1) × [py0, py1)` (non-empty), grown by the margin.
    pub fn of_pixels(px0: u32, px1: u32, py0: u32, py1: u32) -> CentreBox {
        CentreBox {
            x0: px0 as f32 + 0.5 - OVERLAP_MARGIN_PX,
            x1: px1 as f32 - 0.5 + OVERLAP_MARGIN_PX,
            y0: py0 as f32 + 0.5 - OVERLAP_MARGIN_PX,
            y1: py1 as f32 - 0.5 + OVERLAP_MARGIN_PX,
        }
    }
}

/// Whether triangle (a, b, c) meets `rect`.
pub fn triangle_meets_box(a: [f32; 2], b: [f32; 2], c: [f32; 2], rect: &CentreBox) -> bool {
    let min_x = a[0].min(b[0]).min(c[0]);
    let max_x = a[0].max(b[0]).max(c[0]);
    let min_y = a[1].min(b[1]).min(c[1]);
    let max_y = a[1].max(b[1]).max(c[1]);
    if !(max_x >= rect.x0 && min_x <= rect.x1 && max_y >= rect.y0 && min_y <= rect.y1) {
        return false;
    }
    let twice_area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if twice_area == 0.0 || !twice_area.is_finite() {
        return true;
    }
    let side = twice_area.signum();
    let box_corners = [
        [rect.x0, rect.y0],
        [rect.x1, rect.y0],
        [rect.x1, rect.y1],
        [rect.x0, rect.y1],
    ];
    for (from, to) in [(a, b), (b, c), (c, a)] {
        let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
        let mut beyond = true;
        for corner in box_corners {
            let e = side * (dx * (corner[1] - from[1]) - dy * (corner[0] - from[0]));
            if e >= 0.0 {
                beyond = false;
                break;
            }
        }
        if beyond {
            return false;
        }
    }
    true
}

/// Whether `quad` overlaps `rect`.
pub fn quad_meets_box(quad: &TiledQuad, rect: &CentreBox) -> bool {
    TRIANGLES.iter().any(|&[i, j, k]| {
        triangle_meets_box(
            quad.corners_px[i],
            quad.corners_px[j],
            quad.corners_px[k],
            rect,
        )
    })
}
