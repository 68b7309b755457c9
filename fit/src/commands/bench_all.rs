//! `flarefit bench` (no subcommand, or `bench all`): the trace, fit, eval and render
//! benchmarks for each lens, every figure printed with its ratio to a baseline measured in
//! the same run: the tracer on all cores against one thread; fit time against tracing its
//! training rays alone; polynomial ns/ray against the exact tracer's (one thread, same
//! rays), f32 against f64, GPU against CPU f32; and a frame's time from the polynomials
//! (CPU, GPU) against the same frame from the exact tracer through the same rasterizer.
//! Each lens is fitted in-process with `bench render`'s small timing config. Software
//! adapters (lavapipe) are good for ratios only. The clocks are
//! `crate::rendering::frame_timing`'s.

use std::time::Instant;

use anyhow::Result;
use clap::Args;
use flarefit_runtime::gpu::request_headless_gpu;
use flarefit_runtime::{FlareTable, InterpolationMode, Light, RasterMethod, RenderSettings};

use super::argument_parsers::parse_resolution;
use crate::fitting::{fit_lens, FitProgress};
use crate::lens_argument::{resolve_lens_argument, ResolvedLens};
use crate::rendering::frame_timing::{mean, run_seconds, WarmUp};
use crate::rendering::timing_table::{timing_config, BENCH_LENSES};
use crate::rendering::{render_on_cpu, FittedTableSource, RayGridSource, TracedSource};
use crate::validation::evaluation_timing::{time_evaluation, time_gpu_frame};

/// Arguments of `flarefit bench` with no subcommand.
#[derive(Debug, Args, Clone)]
pub struct BenchAllArguments {
    /// Lenses, comma separated (default: heliar-tronnier, itoh-zoom@mid, canon-zoom@long).
    #[arg(long, value_delimiter = ',')]
    pub lenses: Vec<String>,
    /// Repeats of each timing.
    #[arg(long, default_value_t = 3)]
    pub repeats: usize,
    /// Rays per side of each ghost's grid.
    #[arg(long, default_value_t = 64)]
    pub grid: usize,
    /// Frame size of the render benchmark, WIDTHxHEIGHT.
    #[arg(long, default_value = "1920x1080", value_parser = parse_resolution)]
    pub resolution: [u32; 2],
    /// Frames per render measurement.
    #[arg(long, default_value_t = 1)]
    pub frames: usize,
    /// Do not look for a GPU adapter.
    #[arg(long)]
    pub no_gpu: bool,
}

/// Runs every benchmark.
pub fn run(arguments: &BenchAllArguments) -> Result<()> {
    let lenses: Vec<String> = if arguments.lenses.is_empty() {
        BENCH_LENSES.iter().map(|s| s.to_string()).collect()
    } else {
        arguments.lenses.clone()
    };
    let gpu = if arguments.no_gpu {
        None
    } else {
        pollster::block_on(request_headless_gpu())?
    };
    let threads = rayon::current_num_threads();
    let config = timing_config();
    println!(
        "flarefit bench: {threads} threads; GPU: {}",
        gpu.as_ref()
            .map_or("none found (GPU figures skipped)".into(), |g| g.describe())
    );
    println!(
        "fit config: {} zones over {}–{}°, {}² grid, ≤{} terms per output (x_s, y_s ≤{}, rho_sq_rest ≤{}); eval on {}² rays per ghost and wavelength; frame {}x{}",
        config.zones.count, config.zones.min_deg, config.zones.max_deg, config.grid, config.search.max_terms, config.search.max_sensor_terms, config.search.max_rest_rim_terms, arguments.grid, arguments.resolution[0], arguments.resolution[1]
    );
    for name in &lenses {
        let lens = resolve_lens_argument(name)?;
        bench_lens(name, &lens, arguments, gpu.as_ref(), threads)?;
    }
    Ok(())
}

fn bench_lens(
    name: &str,
    lens: &ResolvedLens,
    arguments: &BenchAllArguments,
    gpu: Option<&flarefit_runtime::gpu::HeadlessGpu>,
    threads: usize,
) -> Result<()> {
    let config = timing_config();
    let fit_start = Instant::now();
    let (table, _) = fit_lens(
        &lens.file,
        lens.position.as_deref(),
        &lens.system,
        &config,
        None,
        &FitProgress::hidden(),
    )?;
    let fit_s = fit_start.elapsed().as_secs_f64();
    let ghosts = table.ghosts.len();
    let bytes = table.byte_size()?;
    let flare = FlareTable::new(table)?;
    let range = flare.header().zone_range_deg;
    let light = Light::white(0.5 * (range[0] + range[1]) as f64, 30.0, 1.0);
    let timing = time_evaluation(
        lens,
        &flare,
        &light,
        InterpolationMode::default(),
        arguments.grid,
        arguments.repeats,
        gpu,
    )?;
    let traced = TracedSource::new(
        ResolvedLens {
            file: lens.file.clone(),
            position: lens.position.clone(),
            system: lens.system.clone(),
        },
        Some(flare.clone()),
    )?;
    let prepared = traced.prepare(&light, InterpolationMode::default())?;
    let rays = (ghosts * flare.wavelength_count() * arguments.grid * arguments.grid) as f64;
    let tracer_all_ns = mean(&run_seconds(arguments.repeats, WarmUp::OneRun, || {
        traced.ray_grid(&prepared, arguments.grid).map(drop)
    })?) * 1e9
        / rays;
    let training_rays =
        (ghosts * config.zones.count * config.wavelengths_nm.len() * config.grid * config.grid)
            as f64;
    let training_trace_s = training_rays * tracer_all_ns * 1e-9;
    let [w, h] = arguments.resolution;
    let settings = RenderSettings::new(
        w,
        h,
        [
            flare.header().sensor_width_mm,
            flare.header().sensor_height_mm,
        ],
    );
    let polynomial = FittedTableSource::new(flare.clone());
    // No warm-up: a CPU frame has no first-run cost worth a whole extra frame.
    let frame = |source: &dyn RayGridSource| {
        run_seconds(arguments.frames, WarmUp::None, || {
            render_on_cpu(
                source,
                &light,
                InterpolationMode::default(),
                arguments.grid,
                &settings,
                &RasterMethod::PerGhost,
            )
            .map(drop)
        })
        .map(|seconds| mean(&seconds) * 1e3)
    };
    let cpu_frame_ms = frame(&polynomial)?;
    let traced_frame_ms = frame(&traced)?;
    let gpu_frame_ms = gpu.map(|gpu| {
        time_gpu_frame(
            gpu,
            &flare,
            &light,
            arguments.grid,
            &settings,
            arguments.frames,
        )
        .map_err(|e| format!("{e:#}"))
    });
    println!();
    println!(
        "{name}: {ghosts} ghosts, {} wavelengths, table {:.1} KB",
        flare.wavelength_count(),
        bytes as f64 / 1000.0
    );
    println!(
        "  {:<44} {:>14} {:>12}  baseline",
        "figure", "value", "ratio"
    );
    let row = |figure: &str, value: String, ratio: f64, baseline: &str| {
        println!("  {figure:<44} {value:>14} {ratio:>11.2}×  {baseline}");
    };
    row(
        "trace: exact tracer, 1 thread",
        format!("{:.1} ns/ray", timing.tracer_ns),
        1.0,
        "itself",
    );
    row(
        &format!("trace: exact tracer, {threads} threads"),
        format!("{tracer_all_ns:.1} ns/ray"),
        timing.tracer_ns / tracer_all_ns,
        "speedup over 1 thread",
    );
    row(
        "fit: whole lens (timing config)",
        format!("{fit_s:.2} s"),
        fit_s / training_trace_s,
        "× tracing its training rays alone",
    );
    row(
        "eval: CPU f64, 1 thread",
        format!("{:.1} ns/ray", timing.cpu_f64_ns),
        timing.tracer_ns / timing.cpu_f64_ns,
        "faster than the exact tracer",
    );
    row(
        "eval: CPU f32, 1 thread",
        format!("{:.1} ns/ray", timing.cpu_f32_ns),
        timing.tracer_ns / timing.cpu_f32_ns,
        "faster than the exact tracer",
    );
    row(
        "eval: CPU f32, packets against one ray",
        format!("{:.1} ns/ray", timing.cpu_f32_one_ray_ns),
        timing.cpu_f32_one_ray_ns / timing.cpu_f32_ns,
        "speedup of SIMD packets (same bits)",
    );
    row(
        "eval: CPU f32 against f64",
        format!("{:.1} ns/ray", timing.cpu_f32_ns),
        timing.cpu_f64_ns / timing.cpu_f32_ns,
        "speedup of f32 over f64",
    );
    match (timing.gpu_ns, &timing.gpu_skipped) {
        (Some(g), _) => row(
            "eval: GPU",
            format!("{g:.2} ns/ray"),
            timing.cpu_f32_ns / g,
            "speedup over CPU f32 (1 thread)",
        ),
        (None, Some(error)) => println!("  {:<44} skipped: {error}", "eval: GPU"),
        (None, None) => println!("  {:<44} {:>14}", "eval: GPU", "no adapter"),
    }
    row(
        "render: traced frame, CPU",
        format!("{traced_frame_ms:.1} ms"),
        1.0,
        "itself",
    );
    row(
        "render: polynomial frame, CPU",
        format!("{cpu_frame_ms:.1} ms"),
        traced_frame_ms / cpu_frame_ms,
        "faster than the traced frame",
    );
    match gpu_frame_ms {
        Some(Ok(g)) => row(
            "render: polynomial frame, GPU",
            format!("{g:.1} ms"),
            cpu_frame_ms / g,
            "speedup over the CPU frame",
        ),
        Some(Err(error)) => println!("  {:<44} skipped: {error}", "render: polynomial frame, GPU"),
        None => println!(
            "  {:<44} {:>14}",
            "render: polynomial frame, GPU", "no adapter"
        ),
    }
    Ok(())
}
