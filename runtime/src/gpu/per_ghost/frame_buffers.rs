//! The buffers the four per-ghost stages share: the per-batch `Frame` uniforms, the
//! `Raster` uniform, the lights, the spectral weights, stage 1's blended domains, the ray
//! grids, the quad gains and counters; and the bind groups of a stage
//! over them (binding 0 the batch's `Frame`, then the stage's buffers in order).

use wgpu::util::DeviceExt;

use super::super::gpu_layout::{FrameUniform, LightParameters, RasterUniform, RAY_BYTES};
use crate::spectral_weights::SpectralWeights;

/// The shared buffers, sized for `lights` lights and batches of `batch_slots` grids.
pub(crate) struct PerGhostBuffers {
    pub frame: wgpu::Buffer,
    pub frame_stride: u64,
    pub raster: wgpu::Buffer,
    pub lights: wgpu::Buffer,
    pub spectral_rgb: wgpu::Buffer,
    pub blended_domains: wgpu::Buffer,
    pub rays: wgpu::Buffer,
    pub gains: wgpu::Buffer,
    pub counters: wgpu::Buffer,
}

/// What sizes the buffers.
pub(crate) struct BufferSizes {
    /// Rays per side of every grid, G.
    pub grid_size: u64,
    /// Most lights per frame.
    pub lights: u64,
    /// Ghosts of the table.
    pub ghosts: u64,
    /// Grids per batch.
    pub batch_slots: u64,
    /// Batches.
    pub batch_count: u64,
}

impl PerGhostBuffers {
    /// Allocates every buffer on `device` for `spectral` and `sizes`.
    pub fn new(
        device: &wgpu::Device,
        spectral: &SpectralWeights,
        sizes: &BufferSizes,
    ) -> PerGhostBuffers {
        let storage = |label: &str, size: u64, extra: wgpu::BufferUsages| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: size.max(16),
                usage: wgpu::BufferUsages::STORAGE | extra,
                mapped_at_creation: false,
            })
        };
        let copy = wgpu::BufferUsages::COPY_SRC | wgpu::BufferUsages::COPY_DST;
        let (n, lights) = (sizes.grid_size, sizes.lights);
        let frame_stride = (std::mem::size_of::<FrameUniform>() as u64)
            .next_multiple_of(device.limits().min_uniform_buffer_offset_alignment as u64);
        let uniform = |label: &str, size: u64| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        let spectral_words: Vec<[f32; 4]> = spectral
            .rgb
            .iter()
            .map(|c| [c[0], c[1], c[2], 0.0])
            .collect();
        PerGhostBuffers {
            frame: uniform("flarefit frame", frame_stride * sizes.batch_count),
            frame_stride,
            raster: uniform(
                "flarefit raster",
                std::mem::size_of::<RasterUniform>() as u64,
            ),
            lights: storage(
                "flarefit lights",
                lights * std::mem::size_of::<LightParameters>() as u64,
                wgpu::BufferUsages::COPY_DST,
            ),
            spectral_rgb: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("flarefit spectral weights"),
                contents: bytemuck::cast_slice(&spectral_words),
                usage: wgpu::BufferUsages::STORAGE,
            }),
            blended_domains: storage("flarefit blended domains", lights * sizes.ghosts * 16, copy),
            rays: storage(
                "flarefit rays",
                lights * sizes.batch_slots * n * n * RAY_BYTES,
                copy,
            ),
            gains: storage(
                "flarefit quad gains",
                lights * sizes.batch_slots * (n - 1) * (n - 1) * 4,
                copy,
            ),
            counters: storage("flarefit quad counters", 5 * 4, copy),
        }
    }

    /// The bind group of a stage's `layout`: batch `batch`'s `Frame` at binding 0, then
    /// `buffers` at bindings 1, 2, ….
    pub fn bind_group(
        &self,
        device: &wgpu::Device,
        label: &str,
        layout: &wgpu::BindGroupLayout,
        batch: u64,
        buffers: &[&wgpu::Buffer],
    ) -> wgpu::BindGroup {
        let frame = wgpu::BindingResource::Buffer(wgpu::BufferBinding {
            buffer: &self.frame,
            offset: batch * self.frame_stride,
            size: wgpu::BufferSize::new(std::mem::size_of::<FrameUniform>() as u64),
        });
        let entries: Vec<wgpu::BindGroupEntry> = std::iter::once(wgpu::BindGroupEntry {
            binding: 0,
            resource: frame,
        })
        .chain(
            buffers
                .iter()
                .enumerate()
                .map(|(binding, buffer)| wgpu::BindGroupEntry {
                    binding: binding as u32 + 1,
                    resource: buffer.as_entire_binding(),
                }),
        )
        .collect();
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(label),
            layout,
            entries: &entries,
        })
    }
}

/// A compute pipeline of `source`'s `main`, its layout derived from the shader.
pub(crate) fn compute_pipeline(
    device: &wgpu::Device,
    label: &str,
    source: &'static str,
) -> wgpu::ComputePipeline {
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(std::borrow::Cow::Borrowed(source)),
    });
    device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some(label),
        layout: None,
        module: &module,
        entry_point: Some("main"),
        compilation_options: Default::default(),
        cache: None,
    })
}
