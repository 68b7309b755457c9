//! `flarefit bench render [TABLE...]`: per-frame GPU time split into evaluation (stages 1–3)
//! and rasterization (stage 4) at 1920×1080 with 64² and 128² grids, on the adapter wgpu
//! finds (named; none with `--no-gpu`), for heliar-tronnier, itoh-zoom@mid and
//! canon-zoom@long; and CPU evaluation ns/ray next to the exact tracer's ns/ray for the same
//! rays, single thread: f32 as a game gets it (fused multiply-adds where the CPU has FMA),
//! f32 unfused (the one-ray evaluator's bits), f32 into one grid reused from frame to
//! frame (no allocation, as a game's frame loop calls it) and the same with the light
//! halfway between the two zone centres nearest it, with the default cubic blend (four
//! zones) and the linear one (two), measured alternately in the same run, and f64. The light is at the middle of the table's angle
//! range, a zone centre wherever the table has an odd number of zones (the timing tables
//! and the reference tables do); the tracer is timed at that light.
//! Grids beyond the device's storage binding limit are drawn in batches (column `batches`).
//!
//! A lens without a TABLE given is fitted in-process with a small timing config (5 zones,
//! 24² grid): its term structure is what timing depends on. Times are wall clock around a
//! submit and a blocking poll, averaged over `--frames`; software adapters (llvmpipe) are
//! good for ratios only. The clocks are `crate::rendering::frame_timing`'s.

use std::path::PathBuf;

use anyhow::Result;
use flarefit_runtime::fused_grid_evaluation::fused_evaluation_available;
use flarefit_runtime::gpu::{request_headless_gpu, HeadlessGpu};
use flarefit_runtime::{
    evaluate_ray_grids, evaluate_ray_grids_by, evaluate_ray_grids_into, FlareTable,
    InterpolationMode, Light, PreparedLight, RenderSettings, RowEvaluation,
};

use crate::lens_argument::{resolve_lens_argument, ResolvedLens};
use crate::rendering::frame_timing::{mean, median, run_seconds, GpuFrameTimer, WarmUp};
use crate::rendering::timing_table::{loaded_or_timing_table, BENCH_LENSES};
use crate::rendering::{RayGridSource, TracedSource};
use crate::validation::evaluation_timing::between_zone_centres_deg;

/// Runs the benchmark over `tables` (matched to the lenses by lens name and position) and
/// `frames` frames per measurement.
pub fn run(tables: &[PathBuf], frames: usize, no_gpu: bool) -> Result<()> {
    let frames = frames.max(1);
    let loaded: Vec<FlareTable> = tables
        .iter()
        .map(|p| FlareTable::load(p).map_err(anyhow::Error::from))
        .collect::<Result<_>>()?;
    let gpu = if no_gpu {
        None
    } else {
        pollster::block_on(request_headless_gpu())?
    };
    match &gpu {
        Some(gpu) => println!("adapter: {}", gpu.describe()),
        None if no_gpu => println!("adapter: not requested (--no-gpu)"),
        None => println!("adapter: none found (GPU columns skipped)"),
    }
    println!(
        "{:<18} {:>6} {:>5} {:>8} {:>12} {:>12} {:>12}",
        "lens", "ghosts", "grid", "batches", "GPU eval ms", "GPU rast ms", "frame ms"
    );
    let mut cpu_rows = Vec::new();
    for lens_name in BENCH_LENSES {
        let lens = resolve_lens_argument(lens_name)?;
        let (table, fit_seconds) = loaded_or_timing_table(&loaded, &lens)?;
        if let Some(seconds) = fit_seconds {
            eprintln!(
                "bench render: fitted a timing table for {} in {seconds:.1} s",
                lens.system.name
            );
        }
        let range = table.header().zone_range_deg;
        let light = Light::white(0.5 * (range[0] + range[1]) as f64, 30.0, 1.0);
        for grid in [64usize, 128] {
            let cells = match &gpu {
                Some(gpu) => match time_gpu(gpu, &table, &light, grid, frames) {
                    Ok((eval, raster, batches)) => [
                        batches.to_string(),
                        format!("{eval:.2}"),
                        format!("{raster:.2}"),
                        format!("{:.2}", eval + raster),
                    ],
                    Err(error) => [
                        String::new(),
                        format!("skipped: {error}"),
                        String::new(),
                        String::new(),
                    ],
                },
                None => ["-".into(), "-".into(), "-".into(), "-".into()],
            };
            println!(
                "{:<18} {:>6} {:>5} {:>8} {:>12} {:>12} {:>12}",
                lens_name,
                table.ghosts().len(),
                format!("{grid}²"),
                cells[0],
                cells[1],
                cells[2],
                cells[3]
            );
        }
        let between = Light::white(
            between_zone_centres_deg(
                &table.header().zone_angles_deg,
                0.5 * (range[0] + range[1]) as f64,
            ),
            30.0,
            1.0,
        );
        cpu_rows.push((
            lens_name,
            time_cpu(&table, lens, [&light, &between], frames)?,
        ));
    }
    println!();
    println!(
        "CPU f32 lanes: {}",
        if fused_evaluation_available() {
            "AVX2 + FMA (fused multiply-adds)"
        } else {
            "unfused (no AVX2 + FMA on this CPU)"
        }
    );
    println!(
        "{:<18} {:>14} {:>18} {:>17} {:>18} {:>25} {:>20} {:>14} {:>14} {:>17} {:>22} {:>21} {:>22}",
        "lens",
        "CPU f32 ns/ray",
        "f32 unfused ns/ray",
        "f32 reused ns/ray",
        "f32 between ns/ray",
        "f32 between linear ns/ray",
        "cubic / linear blend",
        "CPU f64 ns/ray",
        "tracer ns/ray",
        "tracer / CPU f32",
        "tracer / f32 unfused",
        "tracer / f32 reused",
        "tracer / f32 between"
    );
    for (lens_name, timing) in cpu_rows {
        println!(
            "{:<18} {:>14.1} {:>18.1} {:>17.1} {:>18.1} {:>25.1} {:>20.2} {:>14.1} {:>14.1} {:>17.1} {:>22.1} {:>21.1} {:>22.1}",
            lens_name,
            timing.f32_ns,
            timing.f32_unfused_ns,
            timing.f32_reused_ns,
            timing.f32_between_ns,
            timing.f32_between_linear_ns,
            timing.f32_between_ns / timing.f32_between_linear_ns,
            timing.f64_ns,
            timing.tracer_ns,
            timing.tracer_ns / timing.f32_ns,
            timing.tracer_ns / timing.f32_unfused_ns,
            timing.tracer_ns / timing.f32_reused_ns,
            timing.tracer_ns / timing.f32_between_ns
        );
    }
    Ok(())
}

/// Mean milliseconds per frame of evaluation (stages 1–3 of every batch) and of
/// rasterization (a whole frame's time less the evaluation's) at 1920×1080, with the
/// frame's batch count.
fn time_gpu(
    gpu: &HeadlessGpu,
    table: &FlareTable,
    light: &Light,
    grid: usize,
    frames: usize,
) -> Result<(f64, f64, usize)> {
    let settings = RenderSettings::new(
        1920,
        1080,
        [
            table.header().sensor_width_mm,
            table.header().sensor_height_mm,
        ],
    );
    let timer = GpuFrameTimer::new(gpu, table, light, grid, &settings)?;
    timer.evaluation_ms()?;
    timer.frame_ms()?;
    let (mut evaluation, mut frame) = (Vec::new(), Vec::new());
    for _ in 0..frames {
        evaluation.push(timer.evaluation_ms()?);
        frame.push(timer.frame_ms()?);
    }
    let raster = (mean(&frame) - mean(&evaluation)).max(0.0);
    Ok((mean(&evaluation), raster, timer.batch_count()))
}

/// ns/ray of one lens's CPU evaluation and of the exact tracer, single thread.
struct CpuTiming {
    /// f32 packets as [`evaluate_ray_grids`] gives them (fused where the CPU has FMA).
    f32_ns: f64,
    /// f32 packets without fused multiply-adds.
    f32_unfused_ns: f64,
    /// f32 packets as `f32_ns`, into one grid reused from frame to frame
    /// ([`evaluate_ray_grids_into`]): no allocation.
    f32_reused_ns: f64,
    /// `f32_reused_ns` with the light halfway between two zone centres (the default cubic
    /// blend: four zones).
    f32_between_ns: f64,
    /// `f32_between_ns` with the linear blend (two zones).
    f32_between_linear_ns: f64,
    /// f64 packets.
    f64_ns: f64,
    /// The exact tracer over the same domains and grid.
    tracer_ns: f64,
}

/// ns/ray of the CPU evaluator (64² grid) and of the exact tracer over the same domains and
/// grid, all single thread, at `light` (and the f32 reused grid also at `between`, halfway
/// between two zone centres); each evaluator's figure is the median of `frames` runs, the
/// f32 runs alternating so that all see the same machine load.
fn time_cpu(
    table: &FlareTable,
    lens: ResolvedLens,
    [light, between]: [&Light; 2],
    frames: usize,
) -> Result<CpuTiming> {
    let grid = 64;
    let zones = &table.header().zone_angles_deg;
    let prepared = PreparedLight::new(light, zones, InterpolationMode::default())?;
    let between_linear = PreparedLight::new(between, zones, InterpolationMode::Linear)?;
    let between = PreparedLight::new(between, zones, InterpolationMode::default())?;
    let rays = (table.ghosts().len() * table.wavelength_count() * grid * grid) as f64;
    let lights = std::slice::from_ref(&prepared);
    let f32_run = |method: RowEvaluation| -> Result<f64> {
        let seconds = run_seconds(1, WarmUp::None, || {
            evaluate_ray_grids_by::<f32>(table, lights, grid, method)
                .map(drop)
                .map_err(Into::into)
        })?;
        Ok(seconds[0] * 1e9 / rays)
    };
    let mut frame_grid = evaluate_ray_grids::<f32>(table, lights, grid)?;
    let mut reused_run = |lights: &[PreparedLight]| -> Result<f64> {
        let seconds = run_seconds(1, WarmUp::None, || {
            evaluate_ray_grids_into(table, lights, grid, RowEvaluation::Packets, &mut frame_grid)
                .map_err(Into::into)
        })?;
        Ok(seconds[0] * 1e9 / rays)
    };
    let (mut fused, mut unfused, mut reused, mut reused_between, mut reused_between_linear) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    f32_run(RowEvaluation::Packets)?;
    for _ in 0..frames {
        unfused.push(f32_run(RowEvaluation::UnfusedPackets)?);
        fused.push(f32_run(RowEvaluation::Packets)?);
        reused.push(reused_run(lights)?);
        reused_between.push(reused_run(std::slice::from_ref(&between))?);
        reused_between_linear.push(reused_run(std::slice::from_ref(&between_linear))?);
    }
    let ns_per_ray = |f: &dyn Fn() -> Result<()>| -> Result<f64> {
        let seconds = run_seconds(frames, WarmUp::None, f)?;
        Ok(median(&seconds) * 1e9 / rays)
    };
    let f64_ns = ns_per_ray(&|| {
        evaluate_ray_grids::<f64>(table, lights, grid)
            .map(drop)
            .map_err(Into::into)
    })?;
    let source = TracedSource::new(lens, Some(table.clone()))?;
    let single = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let tracer_ns =
        single.install(|| ns_per_ray(&|| source.ray_grid(&prepared, grid).map(drop)))?;
    Ok(CpuTiming {
        f32_ns: median(&fused),
        f32_unfused_ns: median(&unfused),
        f32_reused_ns: median(&reused),
        f32_between_ns: median(&reused_between),
        f32_between_linear_ns: median(&reused_between_linear),
        f64_ns,
        tracer_ns,
    })
}
