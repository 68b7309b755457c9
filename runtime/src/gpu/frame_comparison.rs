//! The per-ghost and the GPU-resident tiled frame of one table, light and grid timed side
//! by side on one device ([`super::frame_timing`]), for `flarefit bench gpu-frame`. The
//! tiled frame's bin buffers are sized from a first frame's needs
//! ([`super::tiled::tiled_frame_sizing`], before timing).

use crate::flare_table::FlareTable;
use crate::light::Light;
use crate::render_settings::RenderSettings;
use crate::runtime_error::RuntimeError;
use crate::tiled::TiledSettings;

use super::frame_timing::{time_frames, FrameTiming};
use super::hdr_target::{best_hdr_format, create_hdr_target};
use super::tiled::tiled_frame_sizing::sized_tiled_frame;
use super::{GpuFlareRenderer, GpuRendererConfig};

/// Both frames' times, with the tiled frame's bin entries.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameComparison {
    /// The per-ghost frame (evaluation and rasterization).
    pub per_ghost: FrameTiming,
    /// The tiled frame (the same evaluation, then every tiled stage).
    pub tiled: FrameTiming,
    /// Coarse and fine bin entries of the tiled frame.
    pub entries: [usize; 2],
}

/// Times `frames` frames (after `warm_up`) of each rasterizer drawing `table` lit by
/// `light` with `grid`² rays per grid into a target of `settings`.
#[allow(clippy::too_many_arguments)]
pub fn compare_gpu_frames(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    table: &FlareTable,
    light: &Light,
    grid: usize,
    settings: &RenderSettings,
    warm_up: usize,
    frames: usize,
) -> Result<FrameComparison, RuntimeError> {
    let format = best_hdr_format(device);
    let mut renderer =
        GpuFlareRenderer::new(device, table, GpuRendererConfig::new(grid, 1, format))?;
    renderer.prepare(queue, std::slice::from_ref(light), settings)?;
    let target = create_hdr_target(device, settings.width, settings.height, format);
    let view = target.create_view(&Default::default());
    let per_ghost = time_frames(device, queue, warm_up, frames, &|encoder| {
        renderer.record_frame(encoder, &view, true)
    })?;
    let (frame, stages) = sized_tiled_frame(
        device,
        queue,
        &renderer,
        settings,
        &TiledSettings::default(),
        &view,
    )?;
    let entries = [&stages.coarse_bins, &stages.fine_bins]
        .map(|bins| bins.as_ref().map_or(0, |bins| bins.entries()));
    let tiled_timing = time_frames(device, queue, warm_up, frames, &|encoder| {
        frame.record(encoder, &renderer, &view, true)
    })?;
    Ok(FrameComparison {
        per_ghost,
        tiled: tiled_timing,
        entries,
    })
}
