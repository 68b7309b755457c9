//! One frame on the CPU: a light prepared against the source's zones, the source's ray
//! grids, and the runtime's CPU rasterizer (per ghost or tiled) into a linear HDR image of
//! `settings`' size.

use anyhow::Result;
use flarefit_runtime::{
    rasterize_with, HdrImage, InterpolationMode, Light, RasterMethod, RasterOutcome,
    RenderSettings, SpectralWeights,
};

use super::ray_grid_source::RayGridSource;
use super::rendered_frame::RenderedFrame;

/// Renders `light` from `source` on the CPU: `grid` rays per side, zones blended with
/// `mode`, drawn by `method`.
pub fn render_on_cpu(
    source: &dyn RayGridSource,
    light: &Light,
    mode: InterpolationMode,
    grid: usize,
    settings: &RenderSettings,
    method: &RasterMethod,
) -> Result<RenderedFrame> {
    let prepared = source.prepare(light, mode)?;
    let rays = source.ray_grid(&prepared, grid)?;
    let spectral = SpectralWeights::new(&source.wavelengths_nm());
    let mut image = HdrImage::black(settings.width, settings.height);
    let outcome = rasterize_with(
        method,
        &rays,
        std::slice::from_ref(&prepared),
        &spectral,
        settings,
        &mut image,
    )?;
    let stats = outcome.stats();
    let tiled = match outcome {
        RasterOutcome::Tiled(report) => Some(report),
        RasterOutcome::PerGhost(_) => None,
    };
    Ok(RenderedFrame {
        image,
        stats,
        light: prepared,
        tiled,
    })
}
