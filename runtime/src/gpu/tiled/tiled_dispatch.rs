//! What the GPU passes of the tiled rasterizer's stages 1, 3 and 4 share: storage buffers
//! from slices (never empty: wgpu rejects zero-sized bindings), 2D dispatches of 64-wide
//! workgroups for more invocations than one dimension holds (the shaders flatten them with
//! `flat_index` of `shaders/tiled_common.wgsl`), and the binding-size check.

use std::borrow::Cow;

use wgpu::util::DeviceExt;

use crate::ghost_raster::RasterStats;
use crate::runtime_error::RuntimeError;
use crate::tiled::tile_bins::BinOverflow;
use crate::tiled::tiled_quad::TiledQuad;

use crate::gpu::gpu_traffic;
use crate::gpu::readback::read_buffer;

/// Invocations per workgroup of the 1D-indexed entry points (`WORKGROUP_SIZE`).
pub const TILED_WORKGROUP_SIZE: u32 = 64;

/// A storage buffer holding `bytes` (16 zero bytes when empty) with usages `extra` too.
pub fn storage_buffer(
    device: &wgpu::Device,
    label: &str,
    bytes: &[u8],
    extra: wgpu::BufferUsages,
) -> wgpu::Buffer {
    let padded: Cow<[u8]> = if bytes.len() < 16 {
        let mut owned = bytes.to_vec();
        owned.resize(16, 0);
        Cow::Owned(owned)
    } else {
        Cow::Borrowed(bytes)
    };
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents: &padded,
        usage: wgpu::BufferUsages::STORAGE | extra,
    })
}

/// A uniform buffer holding `value`.
pub fn uniform_buffer<T: bytemuck::Pod>(
    device: &wgpu::Device,
    label: &str,
    value: &T,
) -> wgpu::Buffer {
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents: bytemuck::bytes_of(value),
        usage: wgpu::BufferUsages::UNIFORM,
    })
}

/// The (x, y) workgroups covering `invocations` 64-wide invocations, or an error when
/// even a square of the device's per-dimension limit cannot hold them.
pub fn dispatch_size(
    device: &wgpu::Device,
    invocations: u64,
    what: &str,
) -> Result<(u32, u32), RuntimeError> {
    let dimension = device.limits().max_compute_workgroups_per_dimension;
    workgroups_2d(invocations, dimension).ok_or_else(|| RuntimeError::GpuCapacity {
        what: format!("{what} workgroups"),
        value: invocations.div_ceil(TILED_WORKGROUP_SIZE as u64),
        limit: dimension as u64 * dimension as u64,
    })
}

/// The (x, y) workgroups, each at most `dimension`, whose x × y × 64 invocations cover
/// `invocations` (at least one group), with x × (y − 1) × 64 < `invocations`.
pub fn workgroups_2d(invocations: u64, dimension: u32) -> Option<(u32, u32)> {
    let groups = invocations.div_ceil(TILED_WORKGROUP_SIZE as u64).max(1);
    let dimension = dimension.max(1) as u64;
    let x = groups.min(dimension);
    let y = groups.div_ceil(x);
    (y <= dimension).then_some((x as u32, y as u32))
}

/// An error unless `bytes` fits one storage binding of `device`.
pub fn check_binding(device: &wgpu::Device, bytes: u64, what: &str) -> Result<(), RuntimeError> {
    let limit = device.limits().max_storage_buffer_binding_size;
    if bytes > limit {
        return Err(RuntimeError::GpuCapacity {
            what: format!("{what} storage binding bytes"),
            value: bytes,
            limit,
        });
    }
    Ok(())
}

/// Waits until the device is idle.
pub fn wait_idle(device: &wgpu::Device) -> Result<(), RuntimeError> {
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map(|_| ())
        .map_err(|error| RuntimeError::Gpu(format!("poll: {error}")))
}

/// Layout entry of a storage buffer at `binding`, visible to compute.
pub fn storage_entry(binding: u32, read_only: bool) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

/// Layout entry of a uniform buffer at `binding`, visible to compute.
pub fn uniform_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

/// Records one compute pass of `pipeline` over `groups` (x, y) workgroups, with
/// `bind_group` at group 0, and submits it (without waiting).
pub fn submit_compute_pass(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    label: &str,
    pipeline: &wgpu::ComputePipeline,
    bind_group: &wgpu::BindGroup,
    groups: (u32, u32),
) {
    let mut encoder =
        device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some(label) });
    {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some(label),
            timestamp_writes: None,
        });
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, bind_group, &[]);
        pass.dispatch_workgroups(groups.0, groups.1, 1);
    }
    gpu_traffic::submit(queue, [encoder.finish()]);
}

/// The first `count` quads of `quad_buffer`, or the overflow of `stage` when the pass
/// counted more than the buffer's `capacity`.
pub fn read_counted_quads(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    quad_buffer: &wgpu::Buffer,
    count: usize,
    capacity: usize,
    stage: &'static str,
) -> Result<Result<Vec<TiledQuad>, BinOverflow>, RuntimeError> {
    if count > capacity {
        return Ok(Err(BinOverflow {
            stage,
            needed: count,
            capacity,
        }));
    }
    if count == 0 {
        return Ok(Ok(Vec::new()));
    }
    let quad_bytes = std::mem::size_of::<TiledQuad>() as u64;
    Ok(Ok(bytemuck::pod_collect_to_vec(&read_buffer(
        device,
        queue,
        quad_buffer,
        0,
        count as u64 * quad_bytes,
    )?)))
}

/// The primitive counts of one pass from its four counters `[quads, degenerate, folded,
/// culled]`.
pub fn raster_stats_from_counters(counters: &[u32]) -> RasterStats {
    RasterStats {
        quads: counters[0] as u64,
        drawn: counters[0].saturating_sub(counters[3]) as u64,
        degenerate: counters[1] as u64,
        folded: counters[2] as u64,
        culled: counters[3] as u64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_dimensional_dispatches_cover_every_invocation_once_within_the_limit() {
        assert_eq!(workgroups_2d(0, 65_535), Some((1, 1)));
        assert_eq!(workgroups_2d(65, 65_535), Some((2, 1)));
        for invocations in [1u64, 63, 64, 65, 640, 641, 6_399, 6_400] {
            let (x, y) = workgroups_2d(invocations, 10).unwrap();
            let per_row = x as u64 * 64;
            assert!(x <= 10 && y <= 10, "{invocations}: {x} × {y}");
            assert!(per_row * y as u64 >= invocations);
            assert!(per_row * (y as u64 - 1) < invocations.max(1));
        }
        assert_eq!(workgroups_2d(6_401, 10), None);
    }
}
