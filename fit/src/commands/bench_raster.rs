//! `flarefit bench raster [TABLE...] [--lenses A,B] [--grids 64,128] [--traced]`: per-frame
//! time of the tiled rasterizer against the per-ghost baseline over the same ray grids, in
//! the same run, at 1920×1080 with 64² and 128² grids, for heliar-tronnier (13 ghosts),
//! double-gauss-angenieux (42), itoh-zoom@mid (73), nikon-zoom@mid (142) and
//! canon-zoom@long (312); with the tiled path's per-stage times, the pixel writes and
//! quad–pixel tests of each method, the merge statistics, and the tiled image's error
//! against the baseline's.
//!
//! Both methods run on the CPU mirror: the per-ghost CPU rasterizer is single-threaded, so
//! the ratio is taken against the tiled path on one thread too; the tiled path on every
//! core is printed beside it. Times are CPU wall clock per stage (no GPU timestamp
//! queries), the median over `--frames`. With a table and a wgpu adapter, a second table
//! compares on the GPU the per-ghost rasterization (a whole frame less its evaluation) with
//! the tiled shading pass over the CPU stages' bins (wall clock around submit and a
//! blocking poll), and the whole GPU tiled frame (`GpuTiledRasterizer`: every stage on the
//! GPU, stages 1 and 2 fused when merging, handed over through the host) with its
//! per-stage pass times.
//! The clocks are `crate::rendering::frame_timing`'s.
//! A lens without a TABLE is fitted in-process with `bench render`'s small timing config,
//! or traced exactly over its front aperture with `--traced`.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use flarefit_runtime::gpu::{
    request_headless_gpu, GpuTiledRasterizer, GpuTiledShading, HeadlessGpu,
};
use flarefit_runtime::tiled::coarse_binning::bin_coarse;
use flarefit_runtime::tiled::fine_binning::bin_fine;
use flarefit_runtime::tiled::tile_grid::TileGrid;
use flarefit_runtime::tiled::tiled_rasterizer::build_tiled_quads;
use flarefit_runtime::tiled::{
    per_ghost_work, rasterize_tiled, QuadInterpolation, StageTimes, TiledReport,
};
use flarefit_runtime::{
    rasterize_ray_grids, FlareTable, HdrImage, InterpolationMode, Light, RayGrid, RenderSettings,
    SpectralWeights, TiledSettings,
};

use super::argument_parsers::parse_resolution;
use crate::lens_argument::resolve_lens_argument;
use crate::rendering::frame_timing::{median, repeat_measurement, timed, GpuFrameTimer, WarmUp};
use crate::rendering::timing_table::loaded_or_timing_table;
use crate::rendering::{FittedTableSource, RayGridSource, TracedSource};

/// The lenses of the benchmark.
pub const BENCH_RASTER_LENSES: [&str; 5] = [
    "heliar-tronnier",
    "double-gauss-angenieux",
    "itoh-zoom@mid",
    "nikon-zoom@mid",
    "canon-zoom@long",
];

/// Arguments of `flarefit bench raster`.
#[derive(Debug, Args, Clone)]
pub struct BenchRasterArguments {
    /// Tables to use (matched to the lenses by name and position; others are fitted).
    pub tables: Vec<PathBuf>,
    /// Lenses, comma separated (default: the five of the issue).
    #[arg(long, value_delimiter = ',')]
    pub lenses: Vec<String>,
    /// Grid sizes, comma separated.
    #[arg(long, value_delimiter = ',', default_value = "64,128")]
    pub grids: Vec<usize>,
    /// Frames per measurement (the median is printed).
    #[arg(long, default_value_t = 3)]
    pub frames: usize,
    /// Image size, WIDTHxHEIGHT.
    #[arg(long, default_value = "1920x1080", value_parser = parse_resolution)]
    pub resolution: [u32; 2],
    /// Trace the lenses exactly over their front aperture instead of fitting timing tables.
    #[arg(long)]
    pub traced: bool,
    /// Merge levels of the tiled rasterizer (0: no merging).
    #[arg(long, default_value_t = 2)]
    pub merge_levels: u32,
    /// γ of the merging, degrees.
    #[arg(long, default_value_t = TiledSettings::default().merge_angle_deg)]
    pub merge_angle: f32,
    /// Interpolation inside a quad of the tiled path: `mean-value` or `triangle`.
    #[arg(long, default_value = "mean-value", value_parser = ["mean-value", "triangle"])]
    pub interpolation: String,
}

/// Runs the benchmark.
pub fn run(arguments: &BenchRasterArguments) -> Result<()> {
    let frames = arguments.frames.max(1);
    let loaded: Vec<FlareTable> = arguments
        .tables
        .iter()
        .map(|p| FlareTable::load(p).map_err(anyhow::Error::from))
        .collect::<Result<_>>()?;
    let lenses: Vec<String> = if arguments.lenses.is_empty() {
        BENCH_RASTER_LENSES.iter().map(|s| s.to_string()).collect()
    } else {
        arguments.lenses.clone()
    };
    let tiled = TiledSettings {
        merge_levels: arguments.merge_levels,
        merge_angle_deg: arguments.merge_angle,
        interpolation: if arguments.interpolation == "triangle" {
            QuadInterpolation::TrianglePair
        } else {
            QuadInterpolation::MeanValue
        },
        ..TiledSettings::default()
    };
    let [width, height] = arguments.resolution;
    tiled.validate(width, height)?;
    let single = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    println!(
        "raster benchmark: {width}x{height}, CPU mirror of both methods (wall clock per stage, median of {frames}); \
         per-ghost is single-threaded, tiled shown on 1 and {} threads; merging {} levels at γ = {}°, {:?} interpolation",
        rayon::current_num_threads(),
        tiled.merge_levels,
        tiled.merge_angle_deg,
        tiled.interpolation
    );
    println!(
        "{:<24} {:>6} {:>5} {:>11} {:>11} {:>11} {:>8} | {:>7} {:>7} {:>7} {:>7} {:>7} | {:>12} {:>12} {:>12} {:>12} | {:>9} {:>9} {:>9}",
        "lens", "ghosts", "grid", "per-ghost", "tiled 1t", "tiled all", "ratio",
        "prim", "merge", "coarse", "fine", "shade",
        "pg writes", "pg tests", "tiled writes", "tiled tests",
        "quads", "merged", "L1 err"
    );
    let gpu = if arguments.traced {
        None
    } else {
        pollster::block_on(request_headless_gpu())?
    };
    let mut gpu_rows = Vec::new();
    for lens_name in &lenses {
        let lens = resolve_lens_argument(lens_name)?;
        let source: Box<dyn RayGridSource> = if arguments.traced {
            Box::new(TracedSource::new(lens, None)?)
        } else {
            let (table, fit_seconds) = loaded_or_timing_table(&loaded, &lens)?;
            if let Some(seconds) = fit_seconds {
                eprintln!(
                    "bench raster: fitted a timing table for {} in {seconds:.1} s",
                    lens.system.name
                );
            }
            Box::new(FittedTableSource::new(table))
        };
        let [first, last] = source.sweep_range_deg(Some(20.0));
        let light = Light::white(0.5 * (first + last), 30.0, 1.0);
        let prepared = source.prepare(&light, InterpolationMode::default())?;
        let settings = RenderSettings::new(width, height, source.sensor_mm());
        let spectral = SpectralWeights::new(&source.wavelengths_nm());
        let lights = std::slice::from_ref(&prepared);
        for &grid in &arguments.grids {
            let rays = source.ray_grid(&prepared, grid)?;
            let ghosts = rays.slots.len() / spectral.rgb.len().max(1);
            let row = measure(&rays, lights, &spectral, &settings, &tiled, frames, &single)?;
            let merged = row.report.merge_levels.last().map_or("-".to_string(), |l| {
                format!(
                    "{:.0}%",
                    100.0 * (1.0 - l.quads_after as f64 / l.quads_before.max(1) as f64)
                )
            });
            println!(
                "{:<24} {:>6} {:>5} {:>9.1}ms {:>9.1}ms {:>9.1}ms {:>7.2}x | {:>7.1} {:>7.1} {:>7.1} {:>7.1} {:>7.1} | {:>12} {:>12} {:>12} {:>12} | {:>9} {:>9} {:>9.1e}",
                lens_name,
                ghosts,
                format!("{grid}²"),
                row.per_ghost_ms,
                row.tiled_single_ms,
                row.tiled_all_ms,
                row.per_ghost_ms / row.tiled_single_ms,
                row.report.times.primitives_ms,
                row.report.times.merge_ms,
                row.report.times.coarse_ms,
                row.report.times.fine_ms,
                row.report.times.shading_ms,
                row.per_ghost_writes,
                row.per_ghost_tests,
                row.report.shading.pixel_writes,
                row.report.shading.quad_pixel_tests,
                row.report.quads,
                merged,
                row.l1_error
            );
            if let (Some(gpu), Some(table)) = (&gpu, source.fitted_table()) {
                let per_ghost = time_gpu_per_ghost(gpu, table, &light, grid, &settings, frames);
                let shading = time_gpu_tiled_shading(
                    gpu, &rays, lights, &spectral, &settings, &tiled, frames,
                );
                let frame =
                    time_gpu_tiled_frame(gpu, &rays, lights, &spectral, &settings, &tiled, frames);
                gpu_rows.push((lens_name.clone(), ghosts, grid, per_ghost, shading, frame));
            }
            if !row.report.overflows.is_empty() {
                println!(
                    "  {} bin overflow(s): the frame was drawn in {} batches",
                    row.report.overflows.len(),
                    row.report.batches
                );
            }
        }
    }
    if let Some(gpu) = &gpu {
        println!();
        println!(
            "GPU, {}: per-ghost rasterization (frame − evaluation) against the tiled shading pass \
             over the CPU bins, and the whole GPU tiled frame with its passes",
            gpu.describe()
        );
        println!(
            "{:<24} {:>6} {:>5} {:>16} {:>18} {:>8} | {:>14} {:>8} | {:>8} {:>7} {:>7} {:>7}",
            "lens",
            "ghosts",
            "grid",
            "per-ghost ms",
            "tiled shade ms",
            "ratio",
            "tiled frame ms",
            "ratio",
            "prim+mrg",
            "coarse",
            "fine",
            "shade"
        );
        for (lens, ghosts, grid, per_ghost, shading, frame) in &gpu_rows {
            let cell = |time: &Result<f64>| match time {
                Ok(ms) => format!("{ms:.2}"),
                Err(error) => format!("skipped: {error}"),
            };
            let ratio = match (per_ghost, shading) {
                (Ok(a), Ok(b)) => format!("{:.2}x", a / b),
                _ => "-".to_string(),
            };
            let (frame_cell, frame_ratio, stages) = match (per_ghost, frame) {
                (Ok(a), Ok((ms, t))) => (
                    format!("{ms:.2}"),
                    format!("{:.2}x", a / ms),
                    format!(
                        "{:>8.2} {:>7.2} {:>7.2} {:>7.2}",
                        t.primitives_ms + t.merge_ms,
                        t.coarse_ms,
                        t.fine_ms,
                        t.shading_ms
                    ),
                ),
                (_, Ok((ms, t))) => (
                    format!("{ms:.2}"),
                    "-".to_string(),
                    format!(
                        "{:>8.2} {:>7.2} {:>7.2} {:>7.2}",
                        t.primitives_ms + t.merge_ms,
                        t.coarse_ms,
                        t.fine_ms,
                        t.shading_ms
                    ),
                ),
                (_, Err(error)) => (format!("skipped: {error}"), "-".to_string(), String::new()),
            };
            println!(
                "{:<24} {:>6} {:>5} {:>16} {:>18} {:>8} | {:>14} {:>8} | {}",
                lens,
                ghosts,
                format!("{grid}²"),
                cell(per_ghost),
                cell(shading),
                ratio,
                frame_cell,
                frame_ratio,
                stages
            );
        }
    }
    println!("stage columns: ms of the tiled path on 1 thread; pg = per-ghost; writes = pixel writes (per-ghost: covered triangle–pixel pairs, tiled: pixels of fine tiles with quads, each once); tests = quad–pixel containment tests; L1 err = relative L1 of the tiled image against per-ghost.");
    Ok(())
}

/// One measured row.
struct Row {
    per_ghost_ms: f64,
    tiled_single_ms: f64,
    tiled_all_ms: f64,
    report: TiledReport,
    per_ghost_writes: u64,
    per_ghost_tests: u64,
    l1_error: f64,
}

/// Times both methods over `rays`.
fn measure(
    rays: &RayGrid<f32>,
    lights: &[flarefit_runtime::PreparedLight],
    spectral: &SpectralWeights,
    settings: &RenderSettings,
    tiled: &TiledSettings,
    frames: usize,
    single: &rayon::ThreadPool,
) -> Result<Row> {
    let mut per_ghost_times = Vec::new();
    let mut reference = HdrImage::black(settings.width, settings.height);
    for _ in 0..frames {
        let mut image = HdrImage::black(settings.width, settings.height);
        let (_, seconds) = timed(|| {
            Ok(rasterize_ray_grids(
                rays, lights, spectral, settings, &mut image,
            )?)
        })?;
        per_ghost_times.push(seconds * 1e3);
        reference = image;
    }
    let run_tiled = || -> Result<(f64, TiledReport, HdrImage)> {
        let mut image = HdrImage::black(settings.width, settings.height);
        let (report, seconds) = timed(|| {
            Ok(rasterize_tiled(
                rays, lights, spectral, settings, tiled, &mut image,
            )?)
        })?;
        Ok((seconds * 1e3, report, image))
    };
    let mut single_times = Vec::new();
    let mut reports = Vec::new();
    let mut tiled_image = None;
    for _ in 0..frames {
        let (ms, report, image) = single.install(run_tiled)?;
        single_times.push(ms);
        reports.push(report);
        tiled_image = Some(image);
    }
    let mut all_times = Vec::new();
    for _ in 0..frames {
        all_times.push(run_tiled()?.0);
    }
    let median_index = {
        let mut order: Vec<usize> = (0..reports.len()).collect();
        order.sort_by(|&a, &b| single_times[a].total_cmp(&single_times[b]));
        order[order.len() / 2]
    };
    let report = reports.swap_remove(median_index);
    let work = per_ghost_work(rays, settings);
    let l1_error = tiled_image
        .map(|image| image.relative_l1_difference(&reference))
        .unwrap_or(0.0);
    Ok(Row {
        per_ghost_ms: median(&per_ghost_times),
        tiled_single_ms: median(&single_times),
        tiled_all_ms: median(&all_times),
        report,
        per_ghost_writes: work.pixel_writes,
        per_ghost_tests: work.quad_pixel_tests,
        l1_error,
    })
}

/// Median ms of the GPU per-ghost rasterization: a whole frame less its evaluation.
fn time_gpu_per_ghost(
    gpu: &HeadlessGpu,
    table: &FlareTable,
    light: &Light,
    grid: usize,
    settings: &RenderSettings,
    frames: usize,
) -> Result<f64> {
    let timer = GpuFrameTimer::new(gpu, table, light, grid, settings)?;
    timer.frame_ms()?;
    let raster = repeat_measurement(frames, WarmUp::None, || {
        let evaluation = timer.evaluation_ms()?;
        let frame = timer.frame_ms()?;
        Ok((frame - evaluation).max(0.0))
    })?;
    Ok(median(&raster))
}

/// Median ms of the GPU tiled shading pass over the CPU stages' quads and bins.
fn time_gpu_tiled_shading(
    gpu: &HeadlessGpu,
    rays: &RayGrid<f32>,
    lights: &[flarefit_runtime::PreparedLight],
    spectral: &SpectralWeights,
    settings: &RenderSettings,
    tiled: &TiledSettings,
    frames: usize,
) -> Result<f64> {
    let mut report = TiledReport::default();
    let quads = build_tiled_quads(rays, lights, spectral, settings, tiled, &mut report);
    let coarse = TileGrid::new(settings.width, settings.height, tiled.coarse_tile_px);
    let fine = TileGrid::new(settings.width, settings.height, tiled.fine_tile_px);
    let coarse_bins = bin_coarse(&quads, 0..quads.len(), &coarse, usize::MAX)
        .map_err(|o| anyhow::anyhow!("coarse bins: {o:?}"))?;
    let fine_bins = bin_fine(&quads, &coarse_bins, &coarse, &fine, usize::MAX)
        .map_err(|o| anyhow::anyhow!("fine bins: {o:?}"))?;
    let shading = GpuTiledShading::new(&gpu.device);
    let black = HdrImage::black(settings.width, settings.height);
    let shade = || {
        shading.shade(
            &gpu.device,
            &gpu.queue,
            &black,
            &quads,
            &fine_bins,
            &fine,
            tiled.interpolation,
            &settings.masks(),
        )
    };
    shade()?;
    let mut times = Vec::new();
    for _ in 0..frames {
        times.push(shade()?.1);
    }
    Ok(median(&times))
}

/// Median wall ms of a whole GPU tiled frame (uploads, passes and readbacks), with the pass
/// times of the median frame.
fn time_gpu_tiled_frame(
    gpu: &HeadlessGpu,
    rays: &RayGrid<f32>,
    lights: &[flarefit_runtime::PreparedLight],
    spectral: &SpectralWeights,
    settings: &RenderSettings,
    tiled: &TiledSettings,
    frames: usize,
) -> Result<(f64, StageTimes)> {
    let rasterizer = GpuTiledRasterizer::new(&gpu.device);
    let black = HdrImage::black(settings.width, settings.height);
    let frame = || -> Result<(f64, StageTimes)> {
        let ((_, report), seconds) = timed(|| {
            Ok(rasterizer.rasterize(
                &gpu.device,
                &gpu.queue,
                rays,
                lights,
                spectral,
                settings,
                tiled,
                &black,
            )?)
        })?;
        Ok((seconds * 1e3, report.times))
    };
    frame()?;
    let mut measured = Vec::new();
    for _ in 0..frames {
        measured.push(frame()?);
    }
    measured.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(measured[measured.len() / 2])
}
