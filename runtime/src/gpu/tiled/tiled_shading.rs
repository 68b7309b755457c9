//! The GPU pass of the tiled rasterizer's stage 5 (`shaders/tiled_shading.wgsl`): the
//! quads and fine bins of the CPU stages 1–4 uploaded, one workgroup per fine tile, every
//! pixel written once into a storage buffer that is read back as an [`HdrImage`]. Mirrors
//! [`crate::tiled::shading`] (which computes the coverage and weights in f64; the GPU in
//! f32).

use std::borrow::Cow;

use wgpu::util::DeviceExt;

use crate::hdr_image::HdrImage;
use crate::iris::MaskParameters;
use crate::runtime_error::RuntimeError;
use crate::tiled::tile_bins::TileBins;
use crate::tiled::tile_grid::TileGrid;
use crate::tiled::tiled_quad::TiledQuad;
use crate::tiled::tiled_settings::QuadInterpolation;

use super::tiled_dispatch::submit_compute_pass;
use crate::gpu::readback::read_buffer;
use crate::gpu::shader_sources;

/// The uniform of the shading pass (mirrors `Shading` in the shader).
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub(crate) struct ShadingUniform {
    pub(crate) width: u32,
    pub(crate) height: u32,
    pub(crate) fine_tile_px: u32,
    pub(crate) fine_columns: u32,
    pub(crate) interpolation: u32,
    pub(crate) blades: u32,
    pub(crate) rotation_rad: f32,
    pub(crate) roundness: f32,
    pub(crate) opening: f32,
    pub(crate) iris_softness: f32,
    pub(crate) rho_fade_width: f32,
    pub(crate) padding: f32,
}

impl ShadingUniform {
    /// The uniform shading the tiles of `fine` with `interpolation` and `masks`.
    pub(crate) fn new(
        fine: &TileGrid,
        interpolation: QuadInterpolation,
        masks: &MaskParameters,
    ) -> ShadingUniform {
        ShadingUniform {
            width: fine.width,
            height: fine.height,
            fine_tile_px: fine.tile_px,
            fine_columns: fine.columns,
            interpolation: match interpolation {
                QuadInterpolation::TrianglePair => 0,
                QuadInterpolation::MeanValue => 1,
            },
            blades: masks.blades,
            rotation_rad: masks.rotation_rad,
            roundness: masks.roundness,
            opening: masks.opening,
            iris_softness: masks.iris_softness,
            rho_fade_width: masks.rho_fade_width,
            padding: 0.0,
        }
    }
}

/// The compiled shading pipeline.
pub struct GpuTiledShading {
    pipeline: wgpu::ComputePipeline,
}

impl GpuTiledShading {
    /// Compiles the pass on `device`.
    pub fn new(device: &wgpu::Device) -> GpuTiledShading {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("flarefit tiled shading"),
            source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(shader_sources::TILED_SHADING)),
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("flarefit tiled shading"),
            layout: None,
            module: &module,
            entry_point: Some("main"),
            compilation_options: Default::default(),
            cache: None,
        });
        GpuTiledShading { pipeline }
    }

    /// Shades `quads` through `fine_bins` (tiles of `fine`) onto `image` (added to its
    /// pixels) on the GPU and returns the result, with the wall time of the submitted
    /// pass (submit to idle), milliseconds.
    #[allow(clippy::too_many_arguments)]
    pub fn shade(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        image: &HdrImage,
        quads: &[TiledQuad],
        fine_bins: &TileBins,
        fine: &TileGrid,
        interpolation: QuadInterpolation,
        masks: &MaskParameters,
    ) -> Result<(HdrImage, f64), RuntimeError> {
        let limits = device.limits();
        let largest = (quads.len() * std::mem::size_of::<TiledQuad>())
            .max(fine_bins.quads.len() * 4)
            .max(image.pixels.len() * 16) as u64;
        if largest > limits.max_storage_buffer_binding_size as u64 {
            return Err(RuntimeError::GpuCapacity {
                what: "tiled shading storage binding bytes".into(),
                value: largest,
                limit: limits.max_storage_buffer_binding_size as u64,
            });
        }
        let dimension = limits.max_compute_workgroups_per_dimension;
        if fine.columns > dimension || fine.rows > dimension {
            return Err(RuntimeError::GpuCapacity {
                what: "fine tiles per dimension".into(),
                value: fine.columns.max(fine.rows) as u64,
                limit: dimension as u64,
            });
        }
        if fine.tile_px != 8 {
            return Err(RuntimeError::setting(
                "tiled.fine_tile_px",
                fine.tile_px,
                "must be 8 for the GPU shading pass (one pixel per invocation)",
            ));
        }
        if fine_bins.tile_count() != fine.count() {
            return Err(RuntimeError::setting(
                "fine_bins",
                fine_bins.tile_count(),
                format!("must hold the {} fine tiles", fine.count()),
            ));
        }
        let uniform = ShadingUniform::new(fine, interpolation, masks);
        let storage = |label: &str, bytes: &[u8], extra: wgpu::BufferUsages| {
            let padded: Cow<[u8]> = if bytes.is_empty() {
                Cow::Owned(vec![0u8; 16])
            } else {
                Cow::Borrowed(bytes)
            };
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: &padded,
                usage: wgpu::BufferUsages::STORAGE | extra,
            })
        };
        let uniform_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("flarefit tiled shading uniform"),
            contents: bytemuck::bytes_of(&uniform),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let quad_buffer = storage(
            "flarefit tiled quads",
            bytemuck::cast_slice(quads),
            wgpu::BufferUsages::empty(),
        );
        let offset_buffer = storage(
            "flarefit fine tile offsets",
            bytemuck::cast_slice(&fine_bins.offsets),
            wgpu::BufferUsages::empty(),
        );
        let index_buffer = storage(
            "flarefit fine tile quads",
            bytemuck::cast_slice(&fine_bins.quads),
            wgpu::BufferUsages::empty(),
        );
        let image_buffer = storage(
            "flarefit tiled image",
            bytemuck::cast_slice(&image.pixels),
            wgpu::BufferUsages::COPY_SRC,
        );
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("flarefit tiled shading"),
            layout: &self.pipeline.get_bind_group_layout(0),
            entries: &[
                (0, &uniform_buffer),
                (1, &quad_buffer),
                (2, &offset_buffer),
                (3, &index_buffer),
                (4, &image_buffer),
            ]
            .map(|(binding, buffer)| wgpu::BindGroupEntry {
                binding,
                resource: buffer.as_entire_binding(),
            }),
        });
        let start = std::time::Instant::now();
        submit_compute_pass(
            device,
            queue,
            "flarefit tiled shading",
            &self.pipeline,
            &bind_group,
            (fine.columns, fine.rows),
        );
        device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|error| RuntimeError::Gpu(format!("poll: {error}")))?;
        let milliseconds = start.elapsed().as_secs_f64() * 1e3;
        let bytes = read_buffer(
            device,
            queue,
            &image_buffer,
            0,
            (image.pixels.len() * 16) as u64,
        )?;
        let pixels: Vec<[f32; 4]> = bytemuck::cast_slice::<u8, [f32; 4]>(&bytes).to_vec();
        Ok((
            HdrImage {
                width: image.width,
                height: image.height,
                pixels,
            },
            milliseconds,
        ))
    }
}
