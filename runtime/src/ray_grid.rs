//! Ray grids: for each light, ghost and wavelength, a G × G grid of predicted rays over the
//! ghost's sampling domain, row-major (row along y, column along x), edge to edge: ray
//! (row, column) has normalized entrance position
//! `x_p = −1 + 2·column/(G − 1)`, `y_p = −1 + 2·row/(G − 1)`.

use flarefit_schemas::coefficient_table::SamplingDomain;

use crate::ghost_culling;
use crate::scalar::EvalScalar;

/// One predicted ray, positions already rotated by the light's azimuth.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RaySample<S> {
    /// (x_s, y_s): sensor position, mm.
    pub sensor_mm: [S; 2],
    /// (x_a, y_a): stop position over the stop's semi-aperture.
    pub stop: [S; 2],
    /// τ: transmitted fraction.
    pub tau: S,
    /// ρ: relative radius, the largest of the predicted rim ratios (> 1: clipped by a lens
    /// rim).
    pub rho: S,
}

impl<S: EvalScalar> RaySample<S> {
    /// Whether the runtime draws this ray: the one rule of [`ghost_culling::ray_is_drawn`]
    /// (inside the stop's unit disk, ρ ≤ 1, τ > 0), applied to this sample in f64. The
    /// azimuth rotation does not change the stop radius, so a rotated sample is judged like
    /// the unrotated one.
    pub fn predicted_valid(&self) -> bool {
        ghost_culling::ray_is_drawn(
            [self.stop[0].to_f64(), self.stop[1].to_f64()],
            self.tau.to_f64(),
            self.rho.to_f64(),
        )
    }
}

/// What one grid of a [`RayGrid`] belongs to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayGridSlot {
    /// Index into the frame's lights.
    pub light: usize,
    /// Index into the table's ghosts.
    pub ghost: usize,
    /// Index into the table's wavelengths.
    pub wavelength: usize,
    /// The blended sampling domain, mm on the entrance plane, in the fitted frame (the
    /// light at azimuth 0), not rotated: the ray at normalized (x_p, y_p) enters at
    /// `domain.denormalize(x_p, y_p)` in that frame, which is that point rotated by the
    /// light's azimuth φ in the lens frame, while its [`RaySample`]'s sensor and stop
    /// positions are already rotated by φ. Areas (as
    /// [`RayGridSlot::entrance_cell_area_mm2`]) do not depend on the frame.
    pub domain: SamplingDomain,
}

impl RayGridSlot {
    /// Entrance-plane area of one grid cell (the quad between 2 × 2 neighbouring rays), mm²,
    /// for a `grid_size` × `grid_size` grid.
    pub fn entrance_cell_area_mm2(&self, grid_size: usize) -> f64 {
        let cells = (grid_size.max(2) - 1) as f64;
        let width = self.domain.x_max_mm as f64 - self.domain.x_min_mm as f64;
        let height = self.domain.y_max_mm as f64 - self.domain.y_min_mm as f64;
        width * height / (cells * cells)
    }
}

/// The ray grids of one frame: `samples[slot · G² + row · G + column]`, slots light-major,
/// then ghost, then wavelength.
#[derive(Debug, Clone, PartialEq)]
pub struct RayGrid<S> {
    /// G: rays per side.
    pub grid_size: usize,
    /// One per grid.
    pub slots: Vec<RayGridSlot>,
    /// Every ray of every grid.
    pub samples: Vec<RaySample<S>>,
}

impl<S> RayGrid<S> {
    /// Rays per grid, G².
    pub fn rays_per_grid(&self) -> usize {
        self.grid_size * self.grid_size
    }

    /// The rays of grid `slot`.
    pub fn grid(&self, slot: usize) -> &[RaySample<S>] {
        let n = self.rays_per_grid();
        &self.samples[slot * n..(slot + 1) * n]
    }
}

/// Normalized entrance coordinate of grid index `index` of `grid_size` (−1 at 0, 1 at the
/// last), computed as `index · (2 / (G − 1)) − 1` in f64.
pub fn grid_coordinate(index: usize, grid_size: usize) -> f64 {
    index as f64 * (2.0 / (grid_size - 1) as f64) - 1.0
}

/// The same in f32 (`shaders/grid_evaluation.wgsl` computes it identically).
pub fn grid_coordinate_f32(index: usize, grid_size: usize) -> f32 {
    index as f32 * (2.0 / (grid_size - 1) as f32) - 1.0
}
