//! `flarefit bench gpu-frame [TABLE...] [--lens canon-zoom@long] [--frames 100]`: ms per
//! frame of the per-ghost and the GPU-resident tiled frame (both one submission, no
//! mapping) at 1920×1080 with 64² and 128² grids, on the adapter wgpu finds, with GPU
//! timestamps where the adapter has them, else wall time over the frames after warm-up,
//! and the tiled / per-ghost ratio. On a software adapter (lavapipe, llvmpipe) the figures
//! are labelled software rendering: only their ratios mean anything. A lens without a
//! TABLE is fitted in-process with `bench render`'s small timing config.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use flarefit_runtime::gpu::{compare_gpu_frames, request_headless_gpu, FrameClock};
use flarefit_runtime::{FlareTable, Light, RenderSettings};

use crate::lens_argument::resolve_lens_argument;
use crate::rendering::timing_table::loaded_or_timing_table;

/// Arguments of `flarefit bench gpu-frame`.
#[derive(Debug, Args, Clone)]
pub struct BenchGpuFrameArguments {
    /// Tables to use (matched to the lens by name and position; else one is fitted).
    pub tables: Vec<PathBuf>,
    /// The lens.
    #[arg(long, default_value = "canon-zoom@long")]
    pub lens: String,
    /// Frames measured per figure, after as many warm-up frames (at most 10).
    #[arg(long, default_value_t = 100)]
    pub frames: usize,
    /// Ray grid sizes.
    #[arg(long, value_delimiter = ',', default_value = "64,128")]
    pub grids: Vec<usize>,
}

/// Runs the benchmark.
pub fn run(arguments: &BenchGpuFrameArguments) -> Result<()> {
    let loaded: Vec<FlareTable> = arguments
        .tables
        .iter()
        .map(|p| FlareTable::load(p).map_err(anyhow::Error::from))
        .collect::<Result<_>>()?;
    let Some(gpu) = pollster::block_on(request_headless_gpu())? else {
        anyhow::bail!("no wgpu adapter found: nothing to measure");
    };
    let lens = resolve_lens_argument(&arguments.lens)?;
    let (table, fit_seconds) = loaded_or_timing_table(&loaded, &lens)?;
    if let Some(seconds) = fit_seconds {
        eprintln!(
            "bench gpu-frame: fitted a timing table for {} in {seconds:.1} s",
            lens.system.name
        );
    }
    println!("adapter: {}", gpu.describe());
    if gpu.is_software() {
        println!("software rendering: the times below are CPU times of a software rasterizer; only the tiled / per-ghost ratios are figures");
    }
    let range = table.header().zone_range_deg;
    let light = Light::white(0.5 * (range[0] + range[1]) as f64, 30.0, 1.0);
    let sensor = [
        table.header().sensor_width_mm,
        table.header().sensor_height_mm,
    ];
    let settings = RenderSettings::new(1920, 1080, sensor);
    let frames = arguments.frames.max(1);
    println!(
        "{:<18} {:>6} {:>5} {:>14} {:>12} {:>16} {:>10} {:>12}",
        "lens",
        "ghosts",
        "grid",
        "per-ghost ms",
        "tiled ms",
        "tiled/per-ghost",
        "clock",
        "fine entries"
    );
    for &grid in &arguments.grids {
        let measured = compare_gpu_frames(
            &gpu.device,
            &gpu.queue,
            &table,
            &light,
            grid,
            &settings,
            frames.min(10),
            frames,
        );
        match measured {
            Ok(comparison) => println!(
                "{:<18} {:>6} {:>5} {:>14.3} {:>12.3} {:>16.2} {:>10} {:>12}",
                arguments.lens,
                table.ghosts().len(),
                format!("{grid}²"),
                comparison.per_ghost.ms_per_frame,
                comparison.tiled.ms_per_frame,
                comparison.tiled.ms_per_frame / comparison.per_ghost.ms_per_frame,
                match comparison.tiled.clock {
                    FrameClock::GpuTimestamps => "timestamps",
                    FrameClock::WallClock => "wall",
                },
                comparison.entries[1]
            ),
            Err(error) => println!(
                "{:<18} {:>6} {:>5} skipped: {error}",
                arguments.lens,
                table.ghosts().len(),
                format!("{grid}²")
            ),
        }
    }
    Ok(())
}
