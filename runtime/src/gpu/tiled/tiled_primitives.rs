//! The GPU pass of the tiled rasterizer's stage 1 (`shaders/tiled_primitives.wgsl`): the
//! kept level-0 quads of every ray grid as [`TiledQuad`] records, compacted through an
//! atomic counter into a buffer of explicit capacity, with the baseline's quad counts.
//! Mirrors [`crate::tiled::primitives`] followed by [`crate::tiled::merge`] with merging
//! off: the same keep rule and the same records, in another order (the GPU's).

use std::borrow::Cow;
use std::time::Instant;

use crate::ghost_raster::{slot_flux_rgb, RasterStats};
use crate::prepared_light::PreparedLight;
use crate::ray_grid::RayGrid;
use crate::render_settings::RenderSettings;
use crate::runtime_error::RuntimeError;
use crate::spectral_weights::SpectralWeights;
use crate::tiled::tile_bins::BinOverflow;
use crate::tiled::tiled_quad::TiledQuad;

use super::tiled_dispatch::{
    check_binding, dispatch_size, raster_stats_from_counters, read_counted_quads, storage_buffer,
    submit_compute_pass, uniform_buffer, wait_idle,
};
use crate::gpu::readback::read_buffer;
use crate::gpu::shader_sources;

/// The uniform of the primitives pass (mirrors `Primitives` in the shader).
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub(crate) struct PrimitivesUniform {
    pub(crate) grid_size: u32,
    pub(crate) slot_count: u32,
    pub(crate) capacity: u32,
    pub(crate) padding: u32,
    pub(crate) mm_per_pixel: f32,
    pub(crate) centre_x: f32,
    pub(crate) centre_y: f32,
    pub(crate) min_quad_area_mm2: f32,
}

/// What the GPU stage 1 produced.
#[derive(Debug, Clone, PartialEq)]
pub struct GpuPrimitives {
    /// The kept quads, in the GPU's order.
    pub quads: Vec<TiledQuad>,
    /// The level-0 quads counted as the baseline counts them.
    pub stats: RasterStats,
    /// Wall time of the submitted pass (submit to idle), milliseconds.
    pub milliseconds: f64,
}

/// The compiled primitives pipeline.
pub struct GpuTiledPrimitives {
    pipeline: wgpu::ComputePipeline,
}

/// The most quads stage 1 can keep for `grid`: every cell of every grid.
pub fn primitive_capacity(grid: &RayGrid<f32>) -> usize {
    let cells = grid.grid_size.saturating_sub(1);
    grid.slots.len() * cells * cells
}

impl GpuTiledPrimitives {
    /// Compiles the pass on `device`.
    pub fn new(device: &wgpu::Device) -> GpuTiledPrimitives {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("flarefit tiled primitives"),
            source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(shader_sources::TILED_PRIMITIVES)),
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("flarefit tiled primitives"),
            layout: None,
            module: &module,
            entry_point: Some("main"),
            compilation_options: Default::default(),
            cache: None,
        });
        GpuTiledPrimitives { pipeline }
    }

    /// The kept quads of every grid of `grid` (at most `capacity`; more is an overflow,
    /// reported with the quads needed), their counts, and the pass time.
    #[allow(clippy::too_many_arguments)]
    pub fn build(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        grid: &RayGrid<f32>,
        lights: &[PreparedLight],
        spectral: &SpectralWeights,
        settings: &RenderSettings,
        capacity: usize,
    ) -> Result<Result<GpuPrimitives, BinOverflow>, RuntimeError> {
        let n = grid.grid_size;
        if n < 2 || grid.samples.len() != grid.slots.len() * grid.rays_per_grid() {
            return Err(RuntimeError::setting(
                "ray_grid",
                format!(
                    "{} rays in {} grids of {}²",
                    grid.samples.len(),
                    grid.slots.len(),
                    n
                ),
                "must hold grids of at least 2² rays, slots × G² rays in all",
            ));
        }
        let cells_total = primitive_capacity(grid) as u64;
        let capacity = capacity.min(u32::MAX as usize);
        if cells_total > u32::MAX as u64 {
            return Err(RuntimeError::GpuCapacity {
                what: "tiled primitives cells".into(),
                value: cells_total,
                limit: u32::MAX as u64,
            });
        }
        let quad_bytes = std::mem::size_of::<TiledQuad>() as u64;
        check_binding(
            device,
            grid.samples.len() as u64 * 24,
            "tiled primitives rays",
        )?;
        check_binding(
            device,
            capacity as u64 * quad_bytes,
            "tiled primitives quads",
        )?;
        let (groups_x, groups_y) = dispatch_size(device, cells_total, "tiled primitives")?;
        let rays: Vec<[f32; 6]> = grid
            .samples
            .iter()
            .map(|r| {
                [
                    r.sensor_mm[0],
                    r.sensor_mm[1],
                    r.stop[0],
                    r.stop[1],
                    r.tau,
                    r.rho,
                ]
            })
            .collect();
        let flux: Vec<[f32; 4]> = grid
            .slots
            .iter()
            .map(|slot| {
                let [r, g, b] = slot_flux_rgb(slot, n, lights, spectral);
                [r, g, b, 0.0]
            })
            .collect();
        let uniform = PrimitivesUniform {
            grid_size: n as u32,
            slot_count: grid.slots.len() as u32,
            capacity: capacity as u32,
            padding: 0,
            mm_per_pixel: settings.mapping.mm_per_pixel,
            centre_x: settings.mapping.centre_px[0],
            centre_y: settings.mapping.centre_px[1],
            min_quad_area_mm2: settings.min_quad_area_mm2(),
        };
        let uniform_buffer = uniform_buffer(device, "flarefit tiled primitives uniform", &uniform);
        let ray_buffer = storage_buffer(
            device,
            "flarefit tiled rays",
            bytemuck::cast_slice(&rays),
            wgpu::BufferUsages::empty(),
        );
        let flux_buffer = storage_buffer(
            device,
            "flarefit tiled slot flux",
            bytemuck::cast_slice(&flux),
            wgpu::BufferUsages::empty(),
        );
        let quad_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("flarefit tiled primitive quads"),
            size: (capacity as u64 * quad_bytes).max(quad_bytes),
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let counter_buffer = storage_buffer(
            device,
            "flarefit tiled primitive counters",
            &[0u8; 20],
            wgpu::BufferUsages::COPY_SRC,
        );
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("flarefit tiled primitives"),
            layout: &self.pipeline.get_bind_group_layout(0),
            entries: &[
                (0, &uniform_buffer),
                (1, &ray_buffer),
                (2, &flux_buffer),
                (3, &quad_buffer),
                (4, &counter_buffer),
            ]
            .map(|(binding, buffer)| wgpu::BindGroupEntry {
                binding,
                resource: buffer.as_entire_binding(),
            }),
        });
        let start = Instant::now();
        submit_compute_pass(
            device,
            queue,
            "flarefit tiled primitives",
            &self.pipeline,
            &bind_group,
            (groups_x, groups_y),
        );
        wait_idle(device)?;
        let milliseconds = start.elapsed().as_secs_f64() * 1e3;
        let counters: Vec<u32> =
            bytemuck::pod_collect_to_vec(&read_buffer(device, queue, &counter_buffer, 0, 20)?);
        let quads = match read_counted_quads(
            device,
            queue,
            &quad_buffer,
            counters[0] as usize,
            capacity,
            "primitives",
        )? {
            Ok(quads) => quads,
            Err(overflow) => return Ok(Err(overflow)),
        };
        let stats = raster_stats_from_counters(&counters[1..5]);
        Ok(Ok(GpuPrimitives {
            quads,
            stats,
            milliseconds,
        }))
    }
}
