//! The tiled rasterizer on the GPU: stage 1 ([`GpuTiledPrimitives`], or with merging
//! stages 1 and 2 fused, [`GpuTiledMerge`]), stages 3 and 4 ([`GpuTiledCoarseBinning`],
//! [`GpuTiledFineBinning`]) and stage 5 ([`GpuTiledShading`]) chained over one frame, with
//! the bin buffers bounded by [`TiledSettings`] as in the CPU
//! [`crate::tiled::rasterize_tiled`], through the same splitter
//! ([`crate::tiled::overflow_split`]): a batch whose bins would overflow is halved until
//! it fits, and every overflow is reported. The stages hand their results over through the host
//! (each pass reads back): this is the staged path that tests each GPU stage against its
//! CPU mirror and the one that merges; a game's frame is [`crate::gpu::GpuTiledFrame`], which
//! stays on the GPU. The kept quads are put in the CPU mirror's order (grid, then
//! grid row and column of corner v0), so that each pixel sums its quads in the same order
//! in every run and every split.

use std::ops::Range;
use std::time::Instant;

use crate::hdr_image::HdrImage;
use crate::prepared_light::PreparedLight;
use crate::ray_grid::RayGrid;
use crate::render_settings::RenderSettings;
use crate::runtime_error::RuntimeError;
use crate::spectral_weights::SpectralWeights;
use crate::tiled::overflow_split::draw_splitting_on_overflow;
use crate::tiled::tile_bins::BinOverflow;
use crate::tiled::tile_grid::TileGrid;
use crate::tiled::tiled_quad::TiledQuad;
use crate::tiled::{TiledReport, TiledSettings};

use super::tiled_coarse_binning::GpuTiledCoarseBinning;
use super::tiled_fine_binning::GpuTiledFineBinning;
use super::tiled_merge::GpuTiledMerge;
use super::tiled_primitives::{primitive_capacity, GpuTiledPrimitives};
use super::tiled_shading::GpuTiledShading;

/// The compiled passes of the GPU tiled rasterizer.
pub struct GpuTiledRasterizer {
    primitives: GpuTiledPrimitives,
    merge: GpuTiledMerge,
    coarse: GpuTiledCoarseBinning,
    fine: GpuTiledFineBinning,
    shading: GpuTiledShading,
}

/// What every batch of one frame shares.
struct GpuBatchContext<'a> {
    device: &'a wgpu::Device,
    queue: &'a wgpu::Queue,
    quads: &'a [TiledQuad],
    coarse: TileGrid,
    fine: TileGrid,
    tiled: &'a TiledSettings,
    settings: &'a RenderSettings,
}

impl GpuTiledRasterizer {
    /// Compiles every pass on `device`.
    pub fn new(device: &wgpu::Device) -> GpuTiledRasterizer {
        GpuTiledRasterizer {
            primitives: GpuTiledPrimitives::new(device),
            merge: GpuTiledMerge::new(device),
            coarse: GpuTiledCoarseBinning::new(device),
            fine: GpuTiledFineBinning::new(device),
            shading: GpuTiledShading::new(device),
        }
    }

    /// Adds the ghosts of `grid` to `image` on the GPU and returns the image with the
    /// report (its times are the GPU passes' wall times, submit to idle; with merging the
    /// fused stages 1 and 2 count as `merge_ms`, and `primitives_ms` is the host's sort of
    /// the quads, which is in `merge_ms` without merging; the shading work counts are not
    /// measured, 0).
    #[allow(clippy::too_many_arguments)]
    pub fn rasterize(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        grid: &RayGrid<f32>,
        lights: &[PreparedLight],
        spectral: &SpectralWeights,
        settings: &RenderSettings,
        tiled: &TiledSettings,
        image: &HdrImage,
    ) -> Result<(HdrImage, TiledReport), RuntimeError> {
        settings.validate()?;
        tiled.validate(settings.width, settings.height)?;
        if image.width != settings.width || image.height != settings.height {
            return Err(RuntimeError::setting(
                "image",
                format!("{}x{}", image.width, image.height),
                format!(
                    "must match the settings' {}x{}",
                    settings.width, settings.height
                ),
            ));
        }
        let mut report = TiledReport::default();
        let overflowed = |overflow: BinOverflow| RuntimeError::GpuCapacity {
            what: format!("tiled {} quads", overflow.stage),
            value: overflow.needed as u64,
            limit: overflow.capacity as u64,
        };
        let capacity = primitive_capacity(grid);
        let mut quads = if tiled.merge_levels == 0 {
            let built = self
                .primitives
                .build(device, queue, grid, lights, spectral, settings, capacity)?
                .map_err(overflowed)?;
            report.quad_stats = built.stats;
            report.times.primitives_ms = built.milliseconds;
            built.quads
        } else {
            let built = self
                .merge
                .build(
                    device,
                    queue,
                    grid,
                    lights,
                    spectral,
                    settings,
                    tiled.merge_levels,
                    tiled.merge_angle_deg,
                    capacity,
                )?
                .map_err(overflowed)?;
            report.quad_stats = built.stats;
            report.merge_levels = built.merge_levels;
            report.times.merge_ms = built.milliseconds;
            built.quads
        };
        let start = Instant::now();
        quads.sort_unstable_by_key(|q| (q.slot, q.origin));
        let sort_ms = start.elapsed().as_secs_f64() * 1e3;
        if tiled.merge_levels == 0 {
            report.times.merge_ms = sort_ms;
        } else {
            report.times.primitives_ms = sort_ms;
        }
        report.quads = quads.len() as u64;
        let context = GpuBatchContext {
            device,
            queue,
            quads: &quads,
            coarse: TileGrid::new(settings.width, settings.height, tiled.coarse_tile_px),
            fine: TileGrid::new(settings.width, settings.height, tiled.fine_tile_px),
            tiled,
            settings,
        };
        let mut image = image.clone();
        let overflows = draw_splitting_on_overflow(0..quads.len(), &mut |range| {
            self.draw(&context, range, &mut image, &mut report)
        })?;
        report.overflows.extend(overflows);
        Ok((image, report))
    }

    /// Bins and shades quads `range` on the GPU, or returns the overflow of its bins.
    fn draw(
        &self,
        context: &GpuBatchContext,
        range: Range<usize>,
        image: &mut HdrImage,
        report: &mut TiledReport,
    ) -> Result<Option<BinOverflow>, RuntimeError> {
        let (device, queue) = (context.device, context.queue);
        let coarse_bins = self.coarse.bin(
            device,
            queue,
            context.quads,
            range.clone(),
            &context.coarse,
            context.tiled.max_coarse_entries,
        )?;
        let coarse_bins = match coarse_bins {
            Ok((bins, milliseconds)) => {
                report.times.coarse_ms += milliseconds;
                bins
            }
            Err(overflow) => return Ok(Some(overflow)),
        };
        let fine_bins = self.fine.bin(
            device,
            queue,
            context.quads,
            &coarse_bins,
            &context.coarse,
            &context.fine,
            context.tiled.max_fine_entries,
        )?;
        let fine_bins = match fine_bins {
            Ok((bins, milliseconds)) => {
                report.times.fine_ms += milliseconds;
                bins
            }
            Err(overflow) => return Ok(Some(overflow)),
        };
        report.coarse_entries += coarse_bins.entries() as u64;
        report.fine_entries += fine_bins.entries() as u64;
        let (shaded, milliseconds) = self.shading.shade(
            device,
            queue,
            image,
            context.quads,
            &fine_bins,
            &context.fine,
            context.tiled.interpolation,
            &context.settings.masks(),
        )?;
        *image = shaded;
        report.times.shading_ms += milliseconds;
        report.batches += 1;
        Ok(None)
    }
}
