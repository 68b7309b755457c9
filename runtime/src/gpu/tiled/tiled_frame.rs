//! The GPU-resident tiled frame: after the per-ghost renderer's interpolation and grid
//! evaluation, every stage of the tiled rasterizer recorded into the same command encoder,
//! handing over on the GPU, with no buffer mapped and nothing submitted by the runtime (the
//! engine submits its encoder once):
//!
//! 1. `tiled_frame_primitives.wgsl`: kept quads flagged, an exclusive scan of the flags
//!    ([`GpuExclusiveScan`]), each kept quad written at its scanned position: the CPU
//!    mirror's order (grid, row, column) without a sort;
//! 2. `tiled_frame_binning.wgsl`, coarse: per quad its coarse tiles counted, scanned, its
//!    (tile, quad) pairs emitted in quad order, sorted stably by tile ([`GpuRadixSort`]),
//!    tile counts scanned into offsets: the CPU mirror's bins, lists ascending;
//! 3. the same for the fine tiles of each coarse entry;
//! 4. `tiled_shading.wgsl` into an f32 storage image, each pixel written once, summing its
//!    quads in ascending order;
//! 5. `tiled_frame_resolve.wgsl`: the f32 image added into the engine's HDR target.
//!
//! Every dispatch after stage 1 is sized by the counts the previous pass left
//! (`tiled_frame_arguments.wgsl`, indirect dispatch). The bin buffers have the capacities
//! of [`TiledSettings`]; a frame needing more does not split (that would need the host):
//! it records the overflow in its counts (bit 0 coarse, bit 1 fine), draws no ghost, and
//! [`GpuTiledFrame::read_stages`] (the debug readback, for tests and benchmarks only)
//! reports it. Merging is not done here (the staged [`crate::gpu::GpuTiledRasterizer`] does it).

use wgpu::util::DeviceExt;

use crate::ghost_raster::RasterStats;
use crate::render_settings::RenderSettings;
use crate::runtime_error::RuntimeError;
use crate::tiled::tile_bins::{BinOverflow, TileBins};
use crate::tiled::tile_grid::TileGrid;
use crate::tiled::tiled_quad::TiledQuad;
use crate::tiled::TiledSettings;

use super::tiled_dispatch::raster_stats_from_counters;
use super::tiled_shading::ShadingUniform;
use crate::gpu::compute_stage::{groups_2d, ComputeStage, StageBinding};
use crate::gpu::gpu_exclusive_scan::{GpuExclusiveScan, ScanPlan};
use crate::gpu::gpu_layout::FrameUniform;
use crate::gpu::gpu_radix_sort::{GpuRadixSort, RadixSortInput, RadixSortPlan};
use crate::gpu::readback::read_buffer;
use crate::gpu::shader_sources;
use crate::gpu::GpuFlareRenderer;

/// Words of the counts buffer: 0 kept quads, 1 coarse entries needed, 2 fine entries
/// needed, 3 overflow bits, 4 quads considered, 5 degenerate, 6 folded, 7 culled.
const COUNT_WORDS: u64 = 8;
/// Bytes of one entry of the indirect dispatch buffer (x, y, z).
const DISPATCH_BYTES: u64 = 12;
/// Entries of the indirect dispatch buffer (see `tiled_frame_arguments.wgsl`).
const DISPATCH_ENTRIES: u64 = 6;

/// The uniform of a binning stage (mirrors `FrameBinning` in the shader).
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub(crate) struct FrameBinningUniform {
    pub tile_count: u32,
    pub columns: u32,
    pub rows: u32,
    pub tile_px: u32,
    pub width: u32,
    pub height: u32,
    pub coarse_columns: u32,
    pub ratio: u32,
    pub stage: u32,
    pub item_count_index: u32,
    pub item_limit: u32,
    pub capacity: u32,
    pub pair_count_index: u32,
    pub padding: [u32; 3],
}

/// The uniform of the dispatch sizes (mirrors `Arguments` in the shader).
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub(crate) struct ArgumentsUniform {
    pub coarse_capacity: u32,
    pub fine_capacity: u32,
    pub fine_columns: u32,
    pub fine_rows: u32,
    pub max_groups: u32,
    pub padding: [u32; 3],
}

/// The uniform of the resolve pass (mirrors `Resolve` in the shader).
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub(crate) struct ResolveUniform {
    pub width: u32,
    pub height: u32,
    pub padding: [u32; 2],
}

/// The buffers and recorded work of one binning stage.
struct BinningStage {
    bind_group: wgpu::BindGroup,
    item_scan: ScanPlan,
    sort: RadixSortPlan,
    tile_scan: ScanPlan,
    item_tiles: wgpu::Buffer,
    tile_offsets: wgpu::Buffer,
    tile_count: usize,
    capacity: u64,
}

/// The pipelines, buffers and plans of the GPU-resident tiled frame, for one renderer, one
/// image size and one [`TiledSettings`].
pub struct GpuTiledFrame {
    scan: GpuExclusiveScan,
    sort: GpuRadixSort,
    primitives: ComputeStage,
    binning: ComputeStage,
    arguments: ComputeStage,
    shading: wgpu::ComputePipeline,
    resolve: wgpu::RenderPipeline,
    primitives_group: wgpu::BindGroup,
    arguments_group: wgpu::BindGroup,
    shading_group: wgpu::BindGroup,
    resolve_group: wgpu::BindGroup,
    kept_scan: ScanPlan,
    coarse: BinningStage,
    fine: BinningStage,
    fine_unpack_group: wgpu::BindGroup,
    counts: wgpu::Buffer,
    dispatches: wgpu::Buffer,
    quads: wgpu::Buffer,
    image: wgpu::Buffer,
    shading_uniform: wgpu::Buffer,
    cell_groups: (u32, u32),
    cell_capacity: u64,
    width: u32,
    height: u32,
    tiled: TiledSettings,
}

/// What the debug readback of a frame finds on the GPU.
#[derive(Debug, Clone, PartialEq)]
pub struct TiledFrameStages {
    /// The kept quads, in the CPU mirror's order.
    pub quads: Vec<TiledQuad>,
    /// The quads counted as the baseline counts them.
    pub stats: RasterStats,
    /// The coarse bins (none when they overflowed).
    pub coarse_bins: Option<TileBins>,
    /// The fine bins (none when they, or the coarse bins, overflowed).
    pub fine_bins: Option<TileBins>,
    /// The bin buffers that overflowed, with the entries needed.
    pub overflows: Vec<BinOverflow>,
}

fn storage(device: &wgpu::Device, label: &str, bytes: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: bytes.max(16).next_multiple_of(4),
        usage: wgpu::BufferUsages::STORAGE
            | wgpu::BufferUsages::COPY_SRC
            | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

fn uniform<T: bytemuck::Pod>(device: &wgpu::Device, label: &str, value: &T) -> wgpu::Buffer {
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents: bytemuck::bytes_of(value),
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
    })
}

/// Bits needed for keys below `tiles`.
fn key_bits(tiles: usize) -> u32 {
    usize::BITS - tiles.saturating_sub(1).leading_zeros()
}

impl GpuTiledFrame {
    /// Builds the frame for `renderer` (one batch of grids), images of `settings`' size
    /// and `tiled` (no merging, 8 px fine tiles).
    pub fn new(
        device: &wgpu::Device,
        renderer: &GpuFlareRenderer,
        settings: &RenderSettings,
        tiled: &TiledSettings,
    ) -> Result<GpuTiledFrame, RuntimeError> {
        settings.validate()?;
        tiled.validate(settings.width, settings.height)?;
        if tiled.merge_levels != 0 {
            return Err(RuntimeError::setting(
                "tiled.merge_levels",
                tiled.merge_levels,
                "must be 0 for the GPU-resident frame (merging runs in GpuTiledRasterizer)",
            ));
        }
        if tiled.fine_tile_px != 8 {
            return Err(RuntimeError::setting(
                "tiled.fine_tile_px",
                tiled.fine_tile_px,
                "must be 8 for the GPU shading pass (one pixel per invocation)",
            ));
        }
        if renderer.batch_count() != 1 {
            return Err(RuntimeError::GpuCapacity {
                what: "batches of grids for the GPU-resident tiled frame".into(),
                value: renderer.batch_count() as u64,
                limit: 1,
            });
        }
        let config = renderer.config();
        let cells = (config.grid_size as u64 - 1).pow(2);
        let cell_capacity = config.max_lights as u64 * renderer.slot_count() as u64 * cells;
        let (width, height) = (settings.width, settings.height);
        let coarse_grid = TileGrid::new(width, height, tiled.coarse_tile_px);
        let fine_grid = TileGrid::new(width, height, tiled.fine_tile_px);
        let coarse_capacity = (tiled.max_coarse_entries as u64).min(u32::MAX as u64 - 1);
        let fine_capacity = (tiled.max_fine_entries as u64).min(u32::MAX as u64 - 1);
        let quad_bytes = std::mem::size_of::<TiledQuad>() as u64;
        let limit = device.limits().max_storage_buffer_binding_size;
        let dimension = device.limits().max_compute_workgroups_per_dimension;
        for (what, bytes) in [
            ("tiled frame quads", cell_capacity * quad_bytes),
            ("tiled frame coarse pairs", coarse_capacity * 8),
            ("tiled frame fine pairs", fine_capacity * 8),
            ("tiled frame image", width as u64 * height as u64 * 16),
        ] {
            if bytes > limit {
                return Err(RuntimeError::GpuCapacity {
                    what: format!("{what} storage binding bytes"),
                    value: bytes,
                    limit,
                });
            }
        }
        if cell_capacity > u32::MAX as u64 {
            return Err(RuntimeError::GpuCapacity {
                what: "tiled frame cells".into(),
                value: cell_capacity,
                limit: u32::MAX as u64,
            });
        }
        if fine_grid.columns > dimension || fine_grid.rows > dimension {
            return Err(RuntimeError::GpuCapacity {
                what: "fine tiles per dimension".into(),
                value: fine_grid.columns.max(fine_grid.rows) as u64,
                limit: dimension as u64,
            });
        }
        let scan = GpuExclusiveScan::new(device);
        let sort = GpuRadixSort::new(device);
        let primitives = ComputeStage::new(
            device,
            "flarefit tiled frame primitives",
            shader_sources::TILED_FRAME_PRIMITIVES,
            &[
                StageBinding::Uniform,
                StageBinding::Uniform,
                StageBinding::Read,
                StageBinding::Read,
                StageBinding::Read,
                StageBinding::Read,
                StageBinding::ReadWrite,
                StageBinding::ReadWrite,
                StageBinding::ReadWrite,
            ],
            &["flag", "emit"],
        );
        let binning = ComputeStage::new(
            device,
            "flarefit tiled frame binning",
            shader_sources::TILED_FRAME_BINNING,
            &[
                StageBinding::Uniform,
                StageBinding::Read,
                StageBinding::Read,
                StageBinding::ReadWrite,
                StageBinding::ReadWrite,
                StageBinding::ReadWrite,
                StageBinding::Read,
                StageBinding::ReadWrite,
            ],
            &["count", "emit", "unpack"],
        );
        let arguments = ComputeStage::new(
            device,
            "flarefit tiled frame arguments",
            shader_sources::TILED_FRAME_ARGUMENTS,
            &[
                StageBinding::Uniform,
                StageBinding::ReadWrite,
                StageBinding::ReadWrite,
            ],
            &["main"],
        );
        let counts = storage(device, "flarefit tiled frame counts", COUNT_WORDS * 4);
        let dispatches = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("flarefit tiled frame dispatches"),
            size: DISPATCH_ENTRIES * DISPATCH_BYTES,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::INDIRECT,
            mapped_at_creation: false,
        });
        let kept_offsets = storage(
            device,
            "flarefit tiled frame kept offsets",
            cell_capacity * 4,
        );
        let quads = storage(
            device,
            "flarefit tiled frame quads",
            cell_capacity * quad_bytes,
        );
        let image = storage(
            device,
            "flarefit tiled frame image",
            width as u64 * height as u64 * 16,
        );
        let blended_domains = renderer.blended_domain_buffer();
        let frame_binding = wgpu::BindingResource::Buffer(wgpu::BufferBinding {
            buffer: renderer.frame_buffer(),
            offset: 0,
            size: wgpu::BufferSize::new(std::mem::size_of::<FrameUniform>() as u64),
        });
        let primitives_group = primitives.bind_group(
            device,
            &[
                frame_binding,
                renderer.raster_buffer().as_entire_binding(),
                renderer.light_buffer().as_entire_binding(),
                renderer.ray_buffer().as_entire_binding(),
                blended_domains.as_entire_binding(),
                renderer.spectral_buffer().as_entire_binding(),
                kept_offsets.as_entire_binding(),
                quads.as_entire_binding(),
                counts.as_entire_binding(),
            ],
        );
        let kept_scan = scan.plan(device, &kept_offsets, cell_capacity);
        let no_parents = storage(device, "flarefit tiled frame no parents", 16);
        let no_tile_quads = storage(device, "flarefit tiled frame no tile quads", 16);
        let stage = |grid: &TileGrid,
                     parent: Option<(&TileGrid, &wgpu::Buffer)>,
                     item_capacity: u64,
                     capacity: u64,
                     tile_quads: &wgpu::Buffer| {
            let label = if parent.is_some() { "fine" } else { "coarse" };
            let item_tiles = storage(device, label, item_capacity * 4);
            let pairs = storage(device, label, capacity * 8);
            let spare = storage(device, label, capacity * 8);
            let tile_offsets = storage(device, label, (grid.count() as u64 + 1) * 4);
            let uniform_value = FrameBinningUniform {
                tile_count: grid.count() as u32,
                columns: grid.columns,
                rows: grid.rows,
                tile_px: grid.tile_px,
                width,
                height,
                coarse_columns: parent.map_or(0, |(coarse, _)| coarse.columns),
                ratio: parent.map_or(1, |(coarse, _)| coarse.tile_px / grid.tile_px),
                stage: parent.is_some() as u32,
                item_count_index: parent.is_some() as u32,
                item_limit: parent.map_or(u32::MAX, |_| coarse_capacity as u32),
                capacity: capacity as u32,
                pair_count_index: 1 + parent.is_some() as u32,
                padding: [0; 3],
            };
            let uniform_buffer = uniform(device, "flarefit tiled frame binning", &uniform_value);
            let parents = parent.map_or(&no_parents, |(_, sorted)| sorted);
            let sort_plan = sort.plan(
                device,
                &scan,
                &RadixSortInput {
                    pairs: &pairs,
                    spare: &spare,
                    counts: &counts,
                    count_index: 1 + parent.is_some() as u32,
                    capacity,
                    key_bits: key_bits(grid.count()),
                },
            );
            let bind_group = binning.bind_group(
                device,
                &[
                    uniform_buffer.as_entire_binding(),
                    quads.as_entire_binding(),
                    counts.as_entire_binding(),
                    item_tiles.as_entire_binding(),
                    pairs.as_entire_binding(),
                    tile_offsets.as_entire_binding(),
                    parents.as_entire_binding(),
                    tile_quads.as_entire_binding(),
                ],
            );
            let unpack_group = binning.bind_group(
                device,
                &[
                    uniform_buffer.as_entire_binding(),
                    quads.as_entire_binding(),
                    counts.as_entire_binding(),
                    item_tiles.as_entire_binding(),
                    sort_plan.sorted().as_entire_binding(),
                    tile_offsets.as_entire_binding(),
                    parents.as_entire_binding(),
                    tile_quads.as_entire_binding(),
                ],
            );
            let stage = BinningStage {
                bind_group,
                item_scan: scan.plan(device, &item_tiles, item_capacity),
                tile_scan: scan.plan(device, &tile_offsets, grid.count() as u64 + 1),
                sort: sort_plan,
                item_tiles,
                tile_offsets,
                tile_count: grid.count(),
                capacity,
            };
            (stage, unpack_group)
        };
        let (coarse, _) = stage(
            &coarse_grid,
            None,
            cell_capacity,
            coarse_capacity,
            &no_tile_quads,
        );
        let fine_quads = storage(device, "flarefit tiled frame fine quads", fine_capacity * 4);
        let (fine, fine_unpack_group) = stage(
            &fine_grid,
            Some((&coarse_grid, coarse.sort.sorted())),
            coarse_capacity,
            fine_capacity,
            &fine_quads,
        );
        let arguments_uniform = uniform(
            device,
            "flarefit tiled frame arguments",
            &ArgumentsUniform {
                coarse_capacity: coarse_capacity as u32,
                fine_capacity: fine_capacity as u32,
                fine_columns: fine_grid.columns,
                fine_rows: fine_grid.rows,
                max_groups: dimension,
                padding: [0; 3],
            },
        );
        let arguments_group = arguments.bind_group(
            device,
            &[
                arguments_uniform.as_entire_binding(),
                counts.as_entire_binding(),
                dispatches.as_entire_binding(),
            ],
        );
        let shading_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("flarefit tiled frame shading"),
            source: wgpu::ShaderSource::Wgsl(std::borrow::Cow::Borrowed(
                shader_sources::TILED_SHADING,
            )),
        });
        let shading = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("flarefit tiled frame shading"),
            layout: None,
            module: &shading_module,
            entry_point: Some("main"),
            compilation_options: Default::default(),
            cache: None,
        });
        let shading_uniform = uniform(
            device,
            "flarefit tiled frame shading",
            &ShadingUniform::new(&fine_grid, tiled.interpolation, &settings.masks()),
        );
        let shading_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("flarefit tiled frame shading"),
            layout: &shading.get_bind_group_layout(0),
            entries: &[
                (0, &shading_uniform),
                (1, &quads),
                (2, &fine.tile_offsets),
                (3, &fine_quads),
                (4, &image),
            ]
            .map(|(binding, buffer)| wgpu::BindGroupEntry {
                binding,
                resource: buffer.as_entire_binding(),
            }),
        });
        let (resolve, resolve_group) =
            resolve_pipeline(device, config.target_format, &image, width, height);
        Ok(GpuTiledFrame {
            scan,
            sort,
            primitives,
            binning,
            arguments,
            shading,
            resolve,
            primitives_group,
            arguments_group,
            shading_group,
            resolve_group,
            kept_scan,
            coarse,
            fine,
            fine_unpack_group,
            counts,
            dispatches,
            quads,
            image,
            shading_uniform,
            cell_groups: groups_2d(cell_capacity.div_ceil(64), dimension),
            cell_capacity,
            width,
            height,
            tiled: *tiled,
        })
    }

    /// Writes this frame's iris and ρ fade with `queue` (`settings` of the size the frame
    /// was built for; the renderer's [`GpuFlareRenderer::prepare`] takes the same).
    pub fn prepare(
        &self,
        queue: &wgpu::Queue,
        settings: &RenderSettings,
    ) -> Result<(), RuntimeError> {
        settings.validate()?;
        if (settings.width, settings.height) != (self.width, self.height) {
            return Err(RuntimeError::setting(
                "settings",
                format!("{}x{}", settings.width, settings.height),
                format!(
                    "must match the tiled frame's {}x{}",
                    self.width, self.height
                ),
            ));
        }
        let fine = TileGrid::new(self.width, self.height, self.tiled.fine_tile_px);
        let value = ShadingUniform::new(&fine, self.tiled.interpolation, &settings.masks());
        queue.write_buffer(&self.shading_uniform, 0, bytemuck::bytes_of(&value));
        Ok(())
    }

    /// Records the whole frame into `encoder`: the renderer's interpolation and grid
    /// evaluation, every tiled stage, and the resolve into `target` (of the renderer's
    /// format and this frame's size; cleared to black first when `clear` is set).
    pub fn record(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        renderer: &GpuFlareRenderer,
        target: &wgpu::TextureView,
        clear: bool,
    ) {
        for buffer in [
            &self.counts,
            &self.image,
            &self.coarse.item_tiles,
            &self.fine.item_tiles,
            &self.coarse.tile_offsets,
            &self.fine.tile_offsets,
        ] {
            encoder.clear_buffer(buffer, 0, None);
        }
        renderer.record_ray_evaluation(encoder);
        let offset = |entry: u64| entry * DISPATCH_BYTES;
        {
            let mut pass = compute_pass(encoder, "flarefit tiled frame primitives");
            self.primitives
                .dispatch(&mut pass, "flag", &self.primitives_group, self.cell_groups);
            self.scan.record(&mut pass, &self.kept_scan);
            self.primitives
                .dispatch(&mut pass, "emit", &self.primitives_group, self.cell_groups);
        }
        encoder.copy_buffer_to_buffer(self.kept_scan.total(), 0, &self.counts, 0, 4);
        {
            let mut pass = compute_pass(encoder, "flarefit tiled frame coarse count");
            self.record_arguments(&mut pass);
            self.binning.dispatch_indirect(
                &mut pass,
                "count",
                &self.coarse.bind_group,
                &self.dispatches,
                offset(0),
            );
            self.scan.record(&mut pass, &self.coarse.item_scan);
        }
        encoder.copy_buffer_to_buffer(self.coarse.item_scan.total(), 0, &self.counts, 4, 4);
        {
            let mut pass = compute_pass(encoder, "flarefit tiled frame coarse bins");
            self.record_arguments(&mut pass);
            self.binning.dispatch_indirect(
                &mut pass,
                "emit",
                &self.coarse.bind_group,
                &self.dispatches,
                offset(0),
            );
            self.sort.record(
                &mut pass,
                &self.scan,
                &self.coarse.sort,
                &self.dispatches,
                offset(2),
            );
            self.scan.record(&mut pass, &self.coarse.tile_scan);
            self.binning.dispatch_indirect(
                &mut pass,
                "count",
                &self.fine.bind_group,
                &self.dispatches,
                offset(1),
            );
            self.scan.record(&mut pass, &self.fine.item_scan);
        }
        encoder.copy_buffer_to_buffer(self.fine.item_scan.total(), 0, &self.counts, 8, 4);
        {
            let mut pass = compute_pass(encoder, "flarefit tiled frame fine bins and shading");
            self.record_arguments(&mut pass);
            self.binning.dispatch_indirect(
                &mut pass,
                "emit",
                &self.fine.bind_group,
                &self.dispatches,
                offset(1),
            );
            self.sort.record(
                &mut pass,
                &self.scan,
                &self.fine.sort,
                &self.dispatches,
                offset(3),
            );
            self.binning.dispatch_indirect(
                &mut pass,
                "unpack",
                &self.fine_unpack_group,
                &self.dispatches,
                offset(4),
            );
            self.scan.record(&mut pass, &self.fine.tile_scan);
            pass.set_pipeline(&self.shading);
            pass.set_bind_group(0, &self.shading_group, &[]);
            pass.dispatch_workgroups_indirect(&self.dispatches, offset(5));
        }
        let load = if clear {
            wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT)
        } else {
            wgpu::LoadOp::Load
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("flarefit tiled frame resolve"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: target,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load,
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&self.resolve);
        pass.set_bind_group(0, &self.resolve_group, &[]);
        pass.draw(0..3, 0..1);
    }

    fn record_arguments(&self, pass: &mut wgpu::ComputePass) {
        self.arguments
            .dispatch(pass, "main", &self.arguments_group, (1, 1));
    }

    /// The f32 RGBA image of the last frame (`width × height` × 16 bytes, row-major): what
    /// the resolve pass adds into the target.
    pub fn image_buffer(&self) -> &wgpu::Buffer {
        &self.image
    }

    /// Debug and test readback (blocking, maps buffers; never part of a frame): the
    /// quads, counts, bins and overflows the last submitted frame left on the GPU.
    pub fn read_stages(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<TiledFrameStages, RuntimeError> {
        let words = |buffer: &wgpu::Buffer, count: u64| -> Result<Vec<u32>, RuntimeError> {
            if count == 0 {
                return Ok(Vec::new());
            }
            Ok(bytemuck::pod_collect_to_vec(&read_buffer(
                device,
                queue,
                buffer,
                0,
                count * 4,
            )?))
        };
        let counts = words(&self.counts, COUNT_WORDS)?;
        let kept = (counts[0] as u64).min(self.cell_capacity);
        let quad_bytes = std::mem::size_of::<TiledQuad>() as u64;
        let quads: Vec<TiledQuad> = if kept == 0 {
            Vec::new()
        } else {
            bytemuck::pod_collect_to_vec(&read_buffer(
                device,
                queue,
                &self.quads,
                0,
                kept * quad_bytes,
            )?)
        };
        let mut overflows = Vec::new();
        let mut bins = |stage: &BinningStage, needed: u32, name: &'static str| {
            if needed as u64 > stage.capacity {
                overflows.push(BinOverflow {
                    stage: name,
                    needed: needed as usize,
                    capacity: stage.capacity as usize,
                });
                return Ok(None);
            }
            let offsets = words(&stage.tile_offsets, stage.tile_count as u64 + 1)?;
            let pairs = words(stage.sort.sorted(), 2 * needed as u64)?;
            Ok::<_, RuntimeError>(Some(TileBins {
                offsets,
                quads: pairs.chunks_exact(2).map(|pair| pair[1]).collect(),
            }))
        };
        let coarse_bins = bins(&self.coarse, counts[1], "coarse")?;
        let fine_bins = match coarse_bins {
            Some(_) => bins(&self.fine, counts[2], "fine")?,
            None => None,
        };
        Ok(TiledFrameStages {
            quads,
            stats: raster_stats_from_counters(&counts[4..8]),
            coarse_bins,
            fine_bins,
            overflows,
        })
    }
}

fn compute_pass<'a>(encoder: &'a mut wgpu::CommandEncoder, label: &str) -> wgpu::ComputePass<'a> {
    encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
        label: Some(label),
        timestamp_writes: None,
    })
}

/// The resolve pipeline drawing `image` additively into targets of `format`.
fn resolve_pipeline(
    device: &wgpu::Device,
    format: wgpu::TextureFormat,
    image: &wgpu::Buffer,
    width: u32,
    height: u32,
) -> (wgpu::RenderPipeline, wgpu::BindGroup) {
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("flarefit tiled frame resolve"),
        source: wgpu::ShaderSource::Wgsl(std::borrow::Cow::Borrowed(
            shader_sources::TILED_FRAME_RESOLVE,
        )),
    });
    let additive = wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::One,
        dst_factor: wgpu::BlendFactor::One,
        operation: wgpu::BlendOperation::Add,
    };
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("flarefit tiled frame resolve"),
        layout: None,
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("vertex_main"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("fragment_main"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format,
                blend: Some(wgpu::BlendState {
                    color: additive,
                    alpha: additive,
                }),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    });
    let uniform_buffer = uniform(
        device,
        "flarefit tiled frame resolve",
        &ResolveUniform {
            width,
            height,
            padding: [0; 2],
        },
    );
    let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("flarefit tiled frame resolve"),
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: uniform_buffer.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: image.as_entire_binding(),
            },
        ],
    });
    (pipeline, bind_group)
}
