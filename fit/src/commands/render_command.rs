//! `flarefit render TABLE --angle DEG [--azimuth DEG] [--resolution WxH] [--grid G]
//! [--gpu|--cpu] --out flare.png|flare.exr`: one frame of a table's ghosts for one light.
//! `--traced LENS` draws the same ghosts from the exact tracer's ray grids through the same
//! rasterizer (over the table's blended domains when a table is given, else over the front
//! clear aperture); `--sheet` lays a sweep of angles out as a contact sheet.
//!
//! PNG is tone mapped (`1 − exp(−exposure · v)` per channel, sRGB encoded, exposure chosen
//! so that the 99th percentile of lit pixels' luminance maps to 1 unless `--exposure` is
//! given; one exposure for a whole sheet); EXR holds the linear irradiance. Both are
//! written atomically. Frame production is `crate::rendering`; this module parses the
//! arguments and prints.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{anyhow, bail, Result};
use clap::Args;
use flarefit_runtime::gpu::request_headless_gpu;
use flarefit_runtime::tiled::TiledReport;
use flarefit_runtime::{HdrImage, Light, RasterMethod, RenderSettings, TiledSettings};

use super::argument_parsers::{
    interpolation_mode, parse_exposure, parse_finite, parse_intensity, parse_iris,
    parse_resolution, parse_sheet_count,
};
use super::fit_command::fit_inputs;
use crate::output_guard::refuse_output_over_inputs;
use crate::rendering::contact_sheet::{paste, sweep_angles, SheetLayout};
use crate::rendering::image_encoding::{output_kind, write_image};
use crate::rendering::{
    render_on_cpu, source_from_arguments, GpuFrameRenderer, RendererConfigBuilder,
};

/// Arguments of `flarefit render`.
#[derive(Debug, Args, Clone)]
pub struct RenderArguments {
    /// The coefficient table (optional with --traced).
    pub table: Option<PathBuf>,
    /// Render from the exact tracer of this lens instead (library name or path, `@position`).
    #[arg(long)]
    pub traced: Option<String>,
    /// Incidence angle of the light, degrees (not needed with --sheet).
    #[arg(long, allow_negative_numbers = true, value_parser = parse_finite)]
    pub angle: Option<f64>,
    /// Azimuth of the light about the axis, degrees.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true, value_parser = parse_finite)]
    pub azimuth: f64,
    /// Output size, WIDTHxHEIGHT pixels.
    #[arg(long, default_value = "1920x1080", value_parser = parse_resolution)]
    pub resolution: [u32; 2],
    /// Rays per side of each ghost's grid.
    #[arg(long, default_value_t = 64)]
    pub grid: usize,
    /// Evaluate and rasterize on the GPU (wgpu).
    #[arg(long, conflicts_with = "cpu")]
    pub gpu: bool,
    /// Evaluate and rasterize on the CPU (the default).
    #[arg(long)]
    pub cpu: bool,
    /// Output image: .png (tone mapped) or .exr (linear HDR).
    #[arg(long)]
    pub out: PathBuf,
    /// A contact sheet over a sweep of angles (the table's zone range, or 0 to --angle).
    #[arg(long)]
    pub sheet: bool,
    /// Number of angles of the sheet (1 to 256).
    #[arg(long, default_value_t = 9, value_parser = parse_sheet_count)]
    pub sheet_count: usize,
    /// Linear exposure of the PNG, finite and > 0 (default: automatic).
    #[arg(long, value_parser = parse_exposure)]
    pub exposure: Option<f32>,
    /// Iris: `round`, or `BLADES[,ROTATION_DEG[,ROUNDNESS]]` for a polygon.
    #[arg(long, default_value = "round")]
    pub iris: String,
    /// Blend zones linearly instead of with the default cubic.
    #[arg(long)]
    pub linear: bool,
    /// Light intensity (irradiance normal to the beam, per mm²), finite and ≥ 0.
    #[arg(long, default_value_t = 1.0, value_parser = parse_intensity)]
    pub intensity: f32,
    /// Rasterizer: `per-ghost` (each quad of each ghost drawn on its own) or `tiled` (every
    /// ghost in one pass over screen tiles; CPU mirror).
    #[arg(long, default_value = "per-ghost", value_parser = ["per-ghost", "tiled"])]
    pub raster: String,
    /// Merge levels of the tiled rasterizer (0: no merging).
    #[arg(long, default_value_t = TiledSettings::default().merge_levels)]
    pub merge_levels: u32,
    /// γ of the tiled rasterizer's merging, degrees.
    #[arg(long, default_value_t = TiledSettings::default().merge_angle_deg)]
    pub merge_angle: f32,
}

impl RenderArguments {
    /// The rasterizer the arguments choose.
    pub fn raster_method(&self) -> Result<RasterMethod> {
        Ok(match RasterMethod::parse(&self.raster)? {
            RasterMethod::Tiled(defaults) => {
                let tiled = TiledSettings {
                    merge_levels: self.merge_levels,
                    merge_angle_deg: self.merge_angle,
                    ..defaults
                };
                RasterMethod::Tiled(tiled)
            }
            method => method,
        })
    }
}

/// Runs `flarefit render`.
pub fn run(arguments: &RenderArguments) -> Result<()> {
    let start = Instant::now();
    output_kind(&arguments.out)?;
    let mut inputs: Vec<(&str, &Path)> = Vec::new();
    if let Some(table) = &arguments.table {
        inputs.push(("table", table.as_path()));
    }
    if let Some(lens) = &arguments.traced {
        inputs.extend(fit_inputs(lens, None));
    }
    refuse_output_over_inputs("--out", &arguments.out, &inputs)?;
    let source = source_from_arguments(arguments.table.as_deref(), arguments.traced.as_deref())?;
    let mode = interpolation_mode(arguments.linear);
    let angles: Vec<f64> = if arguments.sheet {
        sweep_angles(
            source.sweep_range_deg(arguments.angle),
            arguments.sheet_count,
        )
    } else {
        vec![arguments
            .angle
            .ok_or_else(|| anyhow!("give --angle DEG (or --sheet)"))?]
    };
    let [width, height] = arguments.resolution;
    let layout = SheetLayout::new(angles.len(), arguments.resolution);
    let mut settings = RenderSettings::new(layout.tile[0], layout.tile[1], source.sensor_mm());
    settings.iris = parse_iris(&arguments.iris)?;
    settings.validate()?;
    let mut sheet = HdrImage::black(width, height);
    let method = arguments.raster_method()?;
    if arguments.gpu && method != RasterMethod::PerGhost {
        bail!("--raster tiled runs on the CPU mirror (use --cpu); the GPU path draws per ghost");
    }
    let gpu = if arguments.gpu {
        if source.fitted_table().is_none() {
            bail!("--gpu renders tables; --traced renders through the CPU mirror of the rasterizer (use --cpu)");
        }
        let gpu = pollster::block_on(request_headless_gpu())?
            .ok_or_else(|| anyhow!("--gpu: wgpu found no adapter"))?;
        eprintln!("flarefit render: GPU {}", gpu.describe());
        Some(gpu)
    } else {
        None
    };
    let mut gpu_renderer = match (&gpu, source.fitted_table()) {
        (Some(gpu), Some(table)) => Some(GpuFrameRenderer::new(
            gpu,
            table,
            RendererConfigBuilder::new(arguments.grid).interpolation(mode),
        )?),
        _ => None,
    };
    if gpu_renderer
        .as_ref()
        .is_some_and(|r| r.sums_through_tiled_frame())
    {
        eprintln!("flarefit render: the device cannot blend Rgba32Float; drawing through the GPU-resident tiled frame, which sums in f32");
    }
    for (index, angle) in angles.iter().enumerate() {
        let light = Light::white(*angle, arguments.azimuth, arguments.intensity);
        let frame = match gpu_renderer.as_mut() {
            Some(renderer) => renderer.render(&light, &settings)?,
            None => render_on_cpu(
                source.as_ref(),
                &light,
                mode,
                arguments.grid,
                &settings,
                &method,
            )?,
        };
        if let Some(report) = &frame.tiled {
            print_tiled_report(report);
        }
        if let Some(clamp) = frame.light.clamp.filter(|_| source.has_zones()) {
            eprintln!("flarefit render: angle {:.3}° is outside the table's zones {:.3}–{:.3}°; clamped to {:.3}°", clamp.requested_deg, clamp.range_deg[0], clamp.range_deg[1], clamp.used_deg);
        }
        let s = frame.stats;
        println!("θ = {angle:.3}°, φ = {:.3}°: {} quads, {} drawn, {} degenerate (area clamped), {} folded", arguments.azimuth, s.quads, s.drawn, s.degenerate, s.folded);
        paste(&mut sheet, &frame.image, layout.origin(index));
    }
    write_image(&sheet, &arguments.out, arguments.exposure)?;
    println!(
        "wrote {} ({}x{}, {} frame{}) in {:.2} s",
        arguments.out.display(),
        width,
        height,
        angles.len(),
        if angles.len() == 1 { "" } else { "s" },
        start.elapsed().as_secs_f64()
    );
    Ok(())
}

/// Prints what the tiled rasterizer did with one frame (standard error).
fn print_tiled_report(report: &TiledReport) {
    let levels: Vec<String> = report
        .merge_levels
        .iter()
        .map(|l| format!("level {}: {} → {}", l.level, l.quads_before, l.quads_after))
        .collect();
    eprintln!(
        "flarefit render: tiled: {} quads binned ({}), {} coarse and {} fine entries, {} batch(es){}",
        report.quads,
        if levels.is_empty() { "no merging".to_string() } else { levels.join(", ") },
        report.coarse_entries,
        report.fine_entries,
        report.batches,
        if report.overflows.is_empty() { String::new() } else { format!(", {} bin overflow(s) split", report.overflows.len()) }
    );
}
