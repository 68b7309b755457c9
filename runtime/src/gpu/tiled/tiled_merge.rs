//! The GPU pass of the tiled rasterizer's stage 2 (`shaders/tiled_merge.wgsl`), fused with
//! stage 1: the level-0 merge flags of every cell, then each merge level over 2 × 2 blocks,
//! then every quad at its highest merged level emitted as a [`TiledQuad`], compacted
//! through an atomic counter into a buffer of explicit capacity. Mirrors
//! [`crate::tiled::primitives`] and [`crate::tiled::merge`] (the same records in another
//! order); the ρ and iris weights, whose exact value 1 decides whether a quad may merge,
//! use the GPU's `atan2` and `cos`, so a ray within rounding of a fade's start may decide
//! otherwise than on the CPU.

use std::borrow::Cow;
use std::time::Instant;

use crate::ghost_raster::{slot_flux_rgb, RasterStats};
use crate::prepared_light::PreparedLight;
use crate::ray_grid::RayGrid;
use crate::render_settings::RenderSettings;
use crate::runtime_error::RuntimeError;
use crate::spectral_weights::SpectralWeights;
use crate::tiled::merge::MergeLevelStats;
use crate::tiled::tile_bins::BinOverflow;
use crate::tiled::tiled_quad::TiledQuad;

use crate::gpu::readback::read_buffer;
use crate::gpu::shader_sources;

use super::tiled_dispatch::{
    check_binding, dispatch_size, raster_stats_from_counters, read_counted_quads, storage_buffer,
    storage_entry, submit_compute_pass, uniform_entry, wait_idle,
};

/// The uniform of the merge pass (mirrors `Merge` in the shader).
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub(crate) struct MergeUniform {
    pub(crate) grid_size: u32,
    pub(crate) slot_count: u32,
    pub(crate) capacity: u32,
    pub(crate) level: u32,
    pub(crate) level_count: u32,
    pub(crate) cells: u32,
    pub(crate) blades: u32,
    pub(crate) padding0: u32,
    pub(crate) mm_per_pixel: f32,
    pub(crate) centre_x: f32,
    pub(crate) centre_y: f32,
    pub(crate) min_quad_area_mm2: f32,
    pub(crate) cos_gamma: f32,
    pub(crate) rotation_rad: f32,
    pub(crate) roundness: f32,
    pub(crate) opening: f32,
    pub(crate) iris_softness: f32,
    pub(crate) rho_fade_width: f32,
    pub(crate) padding1: [f32; 2],
    pub(crate) level_base: [u32; 8],
}

/// What the GPU stages 1 and 2 produced.
#[derive(Debug, Clone, PartialEq)]
pub struct GpuMergedQuads {
    /// The quads at their highest merged level, in the GPU's order.
    pub quads: Vec<TiledQuad>,
    /// The level-0 quads counted as the baseline counts them.
    pub stats: RasterStats,
    /// Quads before and after each merge level.
    pub merge_levels: Vec<MergeLevelStats>,
    /// Wall time of the submitted passes (submit to idle), milliseconds.
    pub milliseconds: f64,
}

/// The compiled merge pipelines.
pub struct GpuTiledMerge {
    layout: wgpu::BindGroupLayout,
    mark: wgpu::ComputePipeline,
    merge_level: wgpu::ComputePipeline,
    emit: wgpu::ComputePipeline,
}

impl GpuTiledMerge {
    /// Compiles the passes on `device`.
    pub fn new(device: &wgpu::Device) -> GpuTiledMerge {
        let label = "flarefit tiled merge";
        let mut entries = vec![uniform_entry(0)];
        entries.push(storage_entry(1, true));
        entries.push(storage_entry(2, true));
        for binding in 3..=5 {
            entries.push(storage_entry(binding, false));
        }
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some(label),
            entries: &entries,
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some(label),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(label),
            source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(shader_sources::TILED_MERGE)),
        });
        let pipeline = |entry: &str| {
            device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(label),
                layout: Some(&pipeline_layout),
                module: &module,
                entry_point: Some(entry),
                compilation_options: Default::default(),
                cache: None,
            })
        };
        GpuTiledMerge {
            mark: pipeline("mark"),
            merge_level: pipeline("merge_level"),
            emit: pipeline("emit"),
            layout,
        }
    }

    /// The quads of every grid of `grid` merged over `merge_levels` levels (≤ 6) at γ =
    /// `merge_angle_deg` (at most `capacity`; more is an overflow, reported with the quads
    /// needed), their counts, and the passes' time.
    #[allow(clippy::too_many_arguments)]
    pub fn build(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        grid: &RayGrid<f32>,
        lights: &[PreparedLight],
        spectral: &SpectralWeights,
        settings: &RenderSettings,
        merge_levels: u32,
        merge_angle_deg: f32,
        capacity: usize,
    ) -> Result<Result<GpuMergedQuads, BinOverflow>, RuntimeError> {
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
        if merge_levels > 6 {
            return Err(RuntimeError::setting(
                "tiled.merge_levels",
                merge_levels,
                "must be 0 to 6",
            ));
        }
        let cells = n - 1;
        let slots = grid.slots.len();
        let cells_total = (slots * cells * cells) as u64;
        if cells_total > u32::MAX as u64 / 2 {
            return Err(RuntimeError::GpuCapacity {
                what: "tiled merge cells".into(),
                value: cells_total,
                limit: u32::MAX as u64 / 2,
            });
        }
        let level_count = (1..=merge_levels).take_while(|&k| cells >> k > 0).count() as u32;
        let mut level_base = [0u32; 8];
        let mut flag_count = 0usize;
        for (k, base) in level_base
            .iter_mut()
            .enumerate()
            .take(level_count as usize + 1)
        {
            *base = flag_count as u32;
            let side = cells >> k;
            flag_count += slots * side * side;
        }
        let capacity = capacity.min(u32::MAX as usize);
        let quad_bytes = std::mem::size_of::<TiledQuad>() as u64;
        check_binding(device, grid.samples.len() as u64 * 24, "tiled merge rays")?;
        check_binding(device, capacity as u64 * quad_bytes, "tiled merge quads")?;
        check_binding(device, flag_count as u64 * 4, "tiled merge flags")?;
        let per_cell = dispatch_size(device, cells_total, "tiled merge")?;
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
        let masks = settings.masks();
        let mut uniform = MergeUniform {
            grid_size: n as u32,
            slot_count: slots as u32,
            capacity: capacity as u32,
            level: 0,
            level_count,
            cells: cells as u32,
            blades: masks.blades,
            padding0: 0,
            mm_per_pixel: settings.mapping.mm_per_pixel,
            centre_x: settings.mapping.centre_px[0],
            centre_y: settings.mapping.centre_px[1],
            min_quad_area_mm2: settings.min_quad_area_mm2(),
            cos_gamma: merge_angle_deg.to_radians().cos(),
            rotation_rad: masks.rotation_rad,
            roundness: masks.roundness,
            opening: masks.opening,
            iris_softness: masks.iris_softness,
            rho_fade_width: masks.rho_fade_width,
            padding1: [0.0; 2],
            level_base,
        };
        let label = "flarefit tiled merge";
        let uniform_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: std::mem::size_of::<MergeUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let ray_buffer = storage_buffer(
            device,
            label,
            bytemuck::cast_slice(&rays),
            wgpu::BufferUsages::empty(),
        );
        let flux_buffer = storage_buffer(
            device,
            label,
            bytemuck::cast_slice(&flux),
            wgpu::BufferUsages::empty(),
        );
        let quad_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: (capacity as u64 * quad_bytes).max(quad_bytes),
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let counter_buffer =
            storage_buffer(device, label, &[0u8; 64], wgpu::BufferUsages::COPY_SRC);
        let flag_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: (flag_count as u64 * 4).max(16),
            usage: wgpu::BufferUsages::STORAGE,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(label),
            layout: &self.layout,
            entries: &[
                (0, &uniform_buffer),
                (1, &ray_buffer),
                (2, &flux_buffer),
                (3, &quad_buffer),
                (4, &counter_buffer),
                (5, &flag_buffer),
            ]
            .map(|(binding, buffer)| wgpu::BindGroupEntry {
                binding,
                resource: buffer.as_entire_binding(),
            }),
        });
        let start = Instant::now();
        let mut passes = vec![(0u32, &self.mark, per_cell)];
        for level in 1..=level_count {
            let side = (cells >> level) as u64;
            let groups = dispatch_size(device, slots as u64 * side * side, label)?;
            passes.push((level, &self.merge_level, groups));
        }
        passes.push((0, &self.emit, per_cell));
        for (level, pipeline, groups) in passes {
            uniform.level = level;
            queue.write_buffer(&uniform_buffer, 0, bytemuck::bytes_of(&uniform));
            submit_compute_pass(device, queue, label, pipeline, &bind_group, groups);
        }
        wait_idle(device)?;
        let milliseconds = start.elapsed().as_secs_f64() * 1e3;
        let counters: Vec<u32> =
            bytemuck::pod_collect_to_vec(&read_buffer(device, queue, &counter_buffer, 0, 64)?);
        let quads = match read_counted_quads(
            device,
            queue,
            &quad_buffer,
            counters[0] as usize,
            capacity,
            "merge",
        )? {
            Ok(quads) => quads,
            Err(overflow) => return Ok(Err(overflow)),
        };
        let stats = raster_stats_from_counters(&counters[8..12]);
        let mut before = stats.drawn;
        let mut merge_stats = Vec::new();
        for level in 1..=merge_levels {
            let merged = if level <= level_count {
                counters[level as usize] as u64
            } else {
                0
            };
            let after = before - 3 * merged;
            merge_stats.push(MergeLevelStats {
                level,
                quads_before: before,
                merged_blocks: merged,
                quads_after: after,
            });
            before = after;
        }
        Ok(Ok(GpuMergedQuads {
            quads,
            stats,
            merge_levels: merge_stats,
            milliseconds,
        }))
    }
}
