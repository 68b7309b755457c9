//! A [`GpuTiledFrame`] whose bin buffers hold what the frame needs and little more: built
//! with the smallest valid capacities (one entry per tile), drawn, and rebuilt with the
//! overflowing buffer grown to the next power of two of the entries needed (up to one
//! storage binding) until nothing overflows. The scans and sorts of the frame run over
//! its capacities, not its counts (their dispatches are fixed when it is built), so
//! oversized buffers cost time: on lavapipe a 1920×1080 frame of 1,813 quads took 55 s
//! with the default 2²² / 2²⁴ entries and 6.1 s sized. The sizing frames read their needs
//! back (the debug readback), so this belongs to offline renders and benchmarks; a game
//! sizes its capacities once for its scenes and reads nothing.

use crate::render_settings::RenderSettings;
use crate::runtime_error::RuntimeError;
use crate::tiled::tiled_settings::tile_count;
use crate::tiled::TiledSettings;

use super::tiled_frame::{GpuTiledFrame, TiledFrameStages};
use crate::gpu::gpu_traffic;
use crate::gpu::GpuFlareRenderer;

/// The sized frame for `tiled`'s tiles and interpolation (its capacities are replaced),
/// after drawing the prepared frame into `target` (cleared first), with what its stages
/// left.
pub fn sized_tiled_frame(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    renderer: &GpuFlareRenderer,
    settings: &RenderSettings,
    tiled: &TiledSettings,
    target: &wgpu::TextureView,
) -> Result<(GpuTiledFrame, TiledFrameStages), RuntimeError> {
    let limit = (device.limits().max_storage_buffer_binding_size / 8) as usize;
    let mut tiled = TiledSettings {
        max_coarse_entries: tile_count(settings.width, settings.height, tiled.coarse_tile_px),
        max_fine_entries: tile_count(settings.width, settings.height, tiled.fine_tile_px),
        ..*tiled
    };
    loop {
        let frame = GpuTiledFrame::new(device, renderer, settings, &tiled)?;
        frame.prepare(queue, settings)?;
        let mut encoder = device.create_command_encoder(&Default::default());
        frame.record(&mut encoder, renderer, target, true);
        gpu_traffic::submit(queue, [encoder.finish()]);
        let stages = frame.read_stages(device, queue)?;
        let Some(overflow) = stages.overflows.first() else {
            return Ok((frame, stages));
        };
        let wanted = overflow.needed.next_power_of_two();
        if wanted > limit {
            return Err(RuntimeError::GpuCapacity {
                what: format!("tiled frame {} bin entries", overflow.stage),
                value: overflow.needed as u64,
                limit: limit as u64,
            });
        }
        match overflow.stage {
            "coarse" => tiled.max_coarse_entries = wanted,
            _ => tiled.max_fine_entries = wanted,
        }
    }
}
