//! The rasterizer switch of the runtime API: the per-ghost baseline or the tiled
//! rasterizer, over the same ray grids, into the same image.

use crate::ghost_raster::{rasterize_ray_grids, RasterStats};
use crate::hdr_image::HdrImage;
use crate::prepared_light::PreparedLight;
use crate::ray_grid::RayGrid;
use crate::render_settings::RenderSettings;
use crate::runtime_error::RuntimeError;
use crate::spectral_weights::SpectralWeights;
use crate::tiled::tiled_rasterizer::{rasterize_tiled, TiledReport};
use crate::tiled::tiled_settings::TiledSettings;

/// Which rasterizer draws the ray grids.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RasterMethod {
    /// Every quad of every ghost drawn on its own ([`rasterize_ray_grids`]).
    PerGhost,
    /// Every ghost in one pass ([`rasterize_tiled`]).
    Tiled(TiledSettings),
}

impl RasterMethod {
    /// `per-ghost` or `tiled` (the latter with default settings).
    pub fn parse(text: &str) -> Result<RasterMethod, RuntimeError> {
        match text {
            "per-ghost" => Ok(RasterMethod::PerGhost),
            "tiled" => Ok(RasterMethod::Tiled(TiledSettings::default())),
            other => Err(RuntimeError::setting(
                "raster",
                other,
                "must be `tiled` or `per-ghost`",
            )),
        }
    }
}

/// What the chosen rasterizer reports.
#[derive(Debug, Clone, PartialEq)]
pub enum RasterOutcome {
    /// The baseline's counts.
    PerGhost(RasterStats),
    /// The tiled rasterizer's report.
    Tiled(TiledReport),
}

impl RasterOutcome {
    /// The level-0 quad counts (the same for both methods).
    pub fn stats(&self) -> RasterStats {
        match self {
            RasterOutcome::PerGhost(stats) => *stats,
            RasterOutcome::Tiled(report) => report.quad_stats,
        }
    }
}

/// Adds the ghosts of `grid` to `image` with `method`.
pub fn rasterize_with(
    method: &RasterMethod,
    grid: &RayGrid<f32>,
    lights: &[PreparedLight],
    spectral: &SpectralWeights,
    settings: &RenderSettings,
    image: &mut HdrImage,
) -> Result<RasterOutcome, RuntimeError> {
    match method {
        RasterMethod::PerGhost => rasterize_ray_grids(grid, lights, spectral, settings, image)
            .map(RasterOutcome::PerGhost),
        RasterMethod::Tiled(tiled) => {
            rasterize_tiled(grid, lights, spectral, settings, tiled, image)
                .map(RasterOutcome::Tiled)
        }
    }
}
