//! The work of the per-ghost baseline, counted as the bench compares it with the tiled
//! path: every drawn quad is two triangles, each testing every pixel centre of its
//! bounding box and writing every centre it covers (one blend per covered pixel, as the
//! GPU's additive draw does).

use rayon::prelude::*;

use crate::quad_setup::QuadKind;
use crate::ray_grid::RayGrid;
use crate::render_settings::RenderSettings;
use crate::tiled::primitives::{corner_gain, quad_corners};
use crate::tiled::quad_coverage::{CoverageTriangle, TRIANGLES};
use crate::tiled::tiled_quad::{pixel_span, TiledQuad};

/// Pixel tests and writes of one method over one frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RasterWork {
    /// Pixel writes (blends).
    pub pixel_writes: u64,
    /// Quad–pixel (or triangle–pixel) containment tests.
    pub quad_pixel_tests: u64,
}

/// The per-ghost baseline's work for `grid` at `settings`.
pub fn per_ghost_work(grid: &RayGrid<f32>, settings: &RenderSettings) -> RasterWork {
    let n = grid.grid_size;
    let min_area = settings.min_quad_area_mm2();
    let (width, height) = (settings.width, settings.height);
    (0..grid.slots.len())
        .into_par_iter()
        .map(|slot| {
            let rays = grid.grid(slot);
            let mut work = RasterWork::default();
            for row in 0..n - 1 {
                for column in 0..n - 1 {
                    let corners = quad_corners(rays, n, row, column, 1);
                    let gain = corner_gain(corners, min_area);
                    if gain.kind == QuadKind::Culled {
                        continue;
                    }
                    let quad =
                        TiledQuad::new(corners, settings, 0, 0, [0, 0], [0.0; 3], 0.0, gain.kind);
                    for t in TRIANGLES {
                        let Some(triangle) = CoverageTriangle::new(&quad.corners_px, t) else {
                            continue;
                        };
                        let xs = triangle.pixel.map(|p| p[0]);
                        let ys = triangle.pixel.map(|p| p[1]);
                        let (x0, x1) = pixel_span(&xs, width);
                        let (y0, y1) = pixel_span(&ys, height);
                        for y in y0..y1 {
                            for x in x0..x1 {
                                work.quad_pixel_tests += 1;
                                let p = [x as f64 + 0.5, y as f64 + 0.5];
                                if triangle.weights(p).is_some() {
                                    work.pixel_writes += 1;
                                }
                            }
                        }
                    }
                }
            }
            work
        })
        .reduce(RasterWork::default, |a, b| RasterWork {
            pixel_writes: a.pixel_writes + b.pixel_writes,
            quad_pixel_tests: a.quad_pixel_tests + b.quad_pixel_tests,
        })
}
