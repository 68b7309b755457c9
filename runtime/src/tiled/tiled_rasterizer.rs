//! The CPU tiled rasterizer: the five stages in order over one frame's ray grids, with the
//! bin buffers bounded by [`TiledSettings`]: a frame whose bins would overflow is split
//! into batches of consecutive quads (halving until each fits), drawn one after the other,
//! and every overflow is reported. Quads are shaded in ascending order in every batch, so
//! each pixel sums its quads in the same order whatever the split.

use std::ops::Range;
use std::time::Instant;

use crate::ghost_raster::RasterStats;
use crate::hdr_image::HdrImage;
use crate::prepared_light::PreparedLight;
use crate::ray_grid::RayGrid;
use crate::render_settings::RenderSettings;
use crate::runtime_error::RuntimeError;
use crate::spectral_weights::SpectralWeights;
use crate::tiled::coarse_binning::bin_coarse;
use crate::tiled::fine_binning::bin_fine;
use crate::tiled::merge::{merge_and_emit, MergeLevelStats};
use crate::tiled::overflow_split::draw_splitting_on_overflow;
use crate::tiled::primitives::build_primitives;
use crate::tiled::shading::{shade, ShadingCounts};
use crate::tiled::tile_bins::BinOverflow;
use crate::tiled::tile_grid::TileGrid;
use crate::tiled::tiled_quad::TiledQuad;
use crate::tiled::tiled_settings::TiledSettings;

/// Wall-clock milliseconds of each stage.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StageTimes {
    /// Stage 1.
    pub primitives_ms: f64,
    /// Stage 2.
    pub merge_ms: f64,
    /// Stage 3.
    pub coarse_ms: f64,
    /// Stage 4.
    pub fine_ms: f64,
    /// Stage 5.
    pub shading_ms: f64,
}

impl StageTimes {
    /// The sum of the stages.
    pub fn total_ms(&self) -> f64 {
        self.primitives_ms + self.merge_ms + self.coarse_ms + self.fine_ms + self.shading_ms
    }
}

/// What the tiled rasterizer did with one frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TiledReport {
    /// The level-0 quads, counted as the baseline counts them.
    pub quad_stats: RasterStats,
    /// Quads before and after each merge level.
    pub merge_levels: Vec<MergeLevelStats>,
    /// Quads binned and shaded (after merging).
    pub quads: u64,
    /// (coarse tile, quad) entries, over every batch.
    pub coarse_entries: u64,
    /// (fine tile, quad) entries, over every batch.
    pub fine_entries: u64,
    /// Batches drawn (1 unless a bin buffer overflowed).
    pub batches: u32,
    /// Every overflow met (each made the work split).
    pub overflows: Vec<BinOverflow>,
    /// Work of the shading stage.
    pub shading: ShadingCounts,
    /// CPU wall time of each stage.
    pub times: StageTimes,
}

/// The quads of stages 1 and 2, with their counts.
pub fn build_tiled_quads(
    grid: &RayGrid<f32>,
    lights: &[PreparedLight],
    spectral: &SpectralWeights,
    settings: &RenderSettings,
    tiled: &TiledSettings,
    report: &mut TiledReport,
) -> Vec<TiledQuad> {
    let start = Instant::now();
    let (primitives, stats) =
        build_primitives(grid, settings.min_quad_area_mm2(), &settings.masks());
    report.quad_stats = stats;
    report.times.primitives_ms += elapsed_ms(start);
    let start = Instant::now();
    let (quads, levels) = merge_and_emit(
        grid,
        lights,
        spectral,
        settings,
        &primitives,
        tiled.merge_levels,
        tiled.merge_angle_deg,
    );
    report.merge_levels = levels;
    report.quads = quads.len() as u64;
    report.times.merge_ms += elapsed_ms(start);
    quads
}

/// Adds the ghosts of `grid` to `image` through the tiled rasterizer.
pub fn rasterize_tiled(
    grid: &RayGrid<f32>,
    lights: &[PreparedLight],
    spectral: &SpectralWeights,
    settings: &RenderSettings,
    tiled: &TiledSettings,
    image: &mut HdrImage,
) -> Result<TiledReport, RuntimeError> {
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
    if grid.grid_size < 2 || grid.samples.len() != grid.slots.len() * grid.rays_per_grid() {
        return Err(RuntimeError::setting(
            "ray_grid",
            format!(
                "{} rays in {} grids of {}²",
                grid.samples.len(),
                grid.slots.len(),
                grid.grid_size
            ),
            "must hold grids of at least 2² rays, slots × G² rays in all",
        ));
    }
    let mut report = TiledReport::default();
    let quads = build_tiled_quads(grid, lights, spectral, settings, tiled, &mut report);
    let coarse = TileGrid::new(settings.width, settings.height, tiled.coarse_tile_px);
    let fine = TileGrid::new(settings.width, settings.height, tiled.fine_tile_px);
    let context = BatchContext {
        quads: &quads,
        coarse: &coarse,
        fine: &fine,
        tiled,
        settings,
    };
    let overflows = draw_splitting_on_overflow(0..quads.len(), &mut |range| {
        context.draw(range, image, &mut report)
    })?;
    report.overflows.extend(overflows);
    Ok(report)
}

/// What every batch shares.
struct BatchContext<'a> {
    quads: &'a [TiledQuad],
    coarse: &'a TileGrid,
    fine: &'a TileGrid,
    tiled: &'a TiledSettings,
    settings: &'a RenderSettings,
}

impl BatchContext<'_> {
    /// Bins and shades quads `range`, or returns the overflow of its bins.
    fn draw(
        &self,
        range: Range<usize>,
        image: &mut HdrImage,
        report: &mut TiledReport,
    ) -> Result<Option<BinOverflow>, RuntimeError> {
        let start = Instant::now();
        let coarse_bins = bin_coarse(
            self.quads,
            range.clone(),
            self.coarse,
            self.tiled.max_coarse_entries,
        );
        report.times.coarse_ms += elapsed_ms(start);
        let coarse_bins = match coarse_bins {
            Ok(bins) => bins,
            Err(overflow) => return Ok(Some(overflow)),
        };
        let start = Instant::now();
        let fine_bins = bin_fine(
            self.quads,
            &coarse_bins,
            self.coarse,
            self.fine,
            self.tiled.max_fine_entries,
        );
        report.times.fine_ms += elapsed_ms(start);
        let fine_bins = match fine_bins {
            Ok(bins) => bins,
            Err(overflow) => return Ok(Some(overflow)),
        };
        report.coarse_entries += coarse_bins.entries() as u64;
        report.fine_entries += fine_bins.entries() as u64;
        let start = Instant::now();
        let counts = shade(
            image,
            self.quads,
            &fine_bins,
            self.fine,
            self.tiled.interpolation,
            &self.settings.masks(),
        );
        report.times.shading_ms += elapsed_ms(start);
        report.shading.pixel_writes += counts.pixel_writes;
        report.shading.quad_pixel_tests += counts.quad_pixel_tests;
        report.shading.covered += counts.covered;
        report.batches += 1;
        Ok(None)
    }
}

fn elapsed_ms(start: Instant) -> f64 {
    start.elapsed().as_secs_f64() * 1e3
}
