//! Stage 1, primitives: the quad of every 2 × 2 neighbourhood of every ray grid (every
//! light, ghost and wavelength), with its flux-conserving gain. A quad is kept unless the
//! baseline culls it (every corner clipped, ρ ≥ 1, or dark, τ ≤ 0, or a corner not finite),
//! so the kept quads are exactly the quads the per-ghost baseline draws.

use rayon::prelude::*;

use crate::ghost_raster::RasterStats;
use crate::iris::MaskParameters;
use crate::quad_setup::{quad_gain, QuadGain, QuadKind};
use crate::ray_grid::{RayGrid, RaySample};

/// The level-0 quads of one grid, row-major over its (G − 1)² cells.
#[derive(Debug, Clone, PartialEq)]
pub struct SlotPrimitives {
    /// Cells per side, G − 1.
    pub cells: usize,
    /// The gain of every cell's quad (kind [`QuadKind::Culled`]: not kept).
    pub gains: Vec<QuadGain>,
    /// Whether a cell may merge: kept, regular, and all four corners valid (finite, τ > 0,
    /// ρ < 1) and unmasked (ρ fade and iris weight 1), so that merging never blurs an edge.
    pub mergeable: Vec<bool>,
}

impl SlotPrimitives {
    /// Quads kept.
    pub fn kept(&self) -> usize {
        self.gains
            .iter()
            .filter(|g| g.kind != QuadKind::Culled)
            .count()
    }
}

/// Whether a ray is valid: finite outputs, τ > 0 and ρ < 1.
pub fn ray_is_valid(ray: &RaySample<f32>) -> bool {
    let finite = ray.sensor_mm.iter().chain(&ray.stop).all(|v| v.is_finite());
    finite && ray.tau > 0.0 && ray.rho < 1.0
}

/// Whether a ray is valid and neither the ρ fade nor the iris dims it.
pub fn ray_is_unmasked(ray: &RaySample<f32>, masks: &MaskParameters) -> bool {
    ray_is_valid(ray)
        && masks.rho_weight(ray.rho) == 1.0
        && masks.iris_weight(ray.stop[0], ray.stop[1]) == 1.0
}

/// The four corner rays of the quad of `size` cells whose corner v0 is ray (`row`,
/// `column`) of `rays` (a G × G grid).
pub fn quad_corners(
    rays: &[RaySample<f32>],
    grid_size: usize,
    row: usize,
    column: usize,
    size: usize,
) -> [&RaySample<f32>; 4] {
    let at = |r: usize, c: usize| &rays[r * grid_size + c];
    [
        at(row, column),
        at(row, column + size),
        at(row + size, column + size),
        at(row + size, column),
    ]
}

/// The gain of a quad of corner rays `quad` with area floor `min_area_mm2`.
pub fn corner_gain(quad: [&RaySample<f32>; 4], min_area_mm2: f32) -> QuadGain {
    quad_gain(
        quad.map(|ray| ray.sensor_mm),
        quad.map(|ray| ray.rho),
        quad.map(|ray| ray.tau),
        min_area_mm2,
    )
}

/// Stage 1 over every grid (in parallel over grids), with the baseline's counts.
pub fn build_primitives(
    grid: &RayGrid<f32>,
    min_area_mm2: f32,
    masks: &MaskParameters,
) -> (Vec<SlotPrimitives>, RasterStats) {
    let n = grid.grid_size;
    let cells = n - 1;
    let primitives: Vec<SlotPrimitives> = (0..grid.slots.len())
        .into_par_iter()
        .map(|slot| {
            let rays = grid.grid(slot);
            let mut gains = Vec::with_capacity(cells * cells);
            let mut mergeable = Vec::with_capacity(cells * cells);
            for row in 0..cells {
                for column in 0..cells {
                    let quad = quad_corners(rays, n, row, column, 1);
                    let gain = corner_gain(quad, min_area_mm2);
                    mergeable.push(
                        gain.kind == QuadKind::Regular
                            && quad.iter().all(|r| ray_is_unmasked(r, masks)),
                    );
                    gains.push(gain);
                }
            }
            SlotPrimitives {
                cells,
                gains,
                mergeable,
            }
        })
        .collect();
    let mut stats = RasterStats::default();
    for slot in &primitives {
        for gain in &slot.gains {
            stats.count(gain.kind);
        }
    }
    (primitives, stats)
}
