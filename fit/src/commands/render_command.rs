//! `flarefit render TABLE --angle DEG [--azimuth DEG] [--resolution WxH] [--grid G]
//! [--gpu|--cpu] --out flare.png|flare.exr`: one frame of a table's ghosts for one light.
//! `--traced LENS` draws the same ghosts from the exact tracer's ray grids through the same
//! rasterizer (over the table's blended domains when a table is given, else over the front
//! clear aperture); `--sheet` lays a sweep of angles out as a contact sheet.
//!
//! PNG is tone mapped (`1 − exp(−exposure · v)` per channel, sRGB encoded, exposure chosen
//! so that the 99th percentile of lit pixels' luminance maps to 1 unless `--exposure` is
//! given; one exposure for a whole sheet); EXR holds the linear irradiance. Both are
//! written atomically.

use std::io::Cursor;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{anyhow, bail, Context, Result};
use clap::Args;
use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::{enumerate_ghosts, Ghost, GhostRule};
use flarefit_runtime::coefficient_interpolation::interpolate_domain;
use flarefit_runtime::ghost_raster::{rasterize_ray_grids, RasterStats};
use flarefit_runtime::gpu::{
    best_hdr_format, create_hdr_target, read_texture, request_headless_gpu, sized_tiled_frame,
    GpuFlareRenderer, GpuFrameReadback, GpuRendererConfig, HeadlessGpu,
};
use flarefit_runtime::ray_grid::grid_coordinate;
use flarefit_runtime::{
    evaluate_ray_grids, FlareTable, HdrImage, InterpolationMode, Iris, Light, PreparedLight,
    RayGrid, RayGridSlot, RaySample, RenderSettings, SpectralWeights,
};
use flarefit_runtime::{rasterize_with, RasterMethod, TiledSettings};
use flarefit_schemas::atomic_write::write_atomically;
use flarefit_schemas::coefficient_table::SamplingDomain;
use flarefit_schemas::fit_config::FitConfig;
use rayon::prelude::*;

use super::fit_command::fit_inputs;
use crate::lens_argument::{resolve_lens_argument, ResolvedLens};
use crate::output_guard::refuse_output_over_inputs;
use crate::training::GhostTracer;
use flarefit_schemas::error_text::echo_value;
use flarefit_schemas::input_limits::MAX_SHEET_FRAMES;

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
    /// Blend coefficients between zones with Catmull-Rom instead of linearly.
    #[arg(long)]
    pub cubic: bool,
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

/// Parses `1920x1080`.
pub fn parse_resolution(text: &str) -> Result<[u32; 2], String> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{text}`: expected WIDTHxHEIGHT, like 1920x1080"))?;
    let parse = |part: &str| {
        part.trim()
            .parse::<u32>()
            .ok()
            .filter(|v| (1..=16384).contains(v))
            .ok_or_else(|| format!("`{text}`: sizes must be 1 to 16384 pixels"))
    };
    Ok([parse(w)?, parse(h)?])
}

/// Parses a finite number (`nan` and `inf` are refused).
pub fn parse_finite(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(value) if value.is_finite() => Ok(value),
        _ => Err(format!("`{}`: expected a finite number", echo_value(text))),
    }
}

/// Parses `--exposure`: a finite f32 greater than 0.
pub fn parse_exposure(text: &str) -> Result<f32, String> {
    match text.trim().parse::<f32>() {
        Ok(value) if value.is_finite() && value > 0.0 => Ok(value),
        _ => Err(format!(
            "`{}`: the exposure must be a finite number greater than 0",
            echo_value(text)
        )),
    }
}

/// Parses `--intensity`: a finite f32 of at least 0.
pub fn parse_intensity(text: &str) -> Result<f32, String> {
    match text.trim().parse::<f32>() {
        Ok(value) if value.is_finite() && value >= 0.0 => Ok(value),
        _ => Err(format!(
            "`{}`: the intensity must be a finite number ≥ 0",
            echo_value(text)
        )),
    }
}

/// Parses `--sheet-count`: 1 to [`MAX_SHEET_FRAMES`] frames.
pub fn parse_sheet_count(text: &str) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(count) if (1..=MAX_SHEET_FRAMES).contains(&count) => Ok(count),
        _ => Err(format!(
            "`{}`: a sheet has 1 to {MAX_SHEET_FRAMES} frames",
            echo_value(text)
        )),
    }
}

/// Parses the `--iris` value.
pub fn parse_iris(text: &str) -> Result<Iris> {
    if text.eq_ignore_ascii_case("round") {
        return Ok(Iris::Round);
    }
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let number = |i: usize, default: f32| -> Result<f32> {
        parts.get(i).map_or(Ok(default), |p| {
            p.parse::<f32>()
                .map_err(|_| anyhow!("--iris `{text}`: `{p}` is not a number"))
        })
    };
    let blades: u32 = parts[0].parse().map_err(|_| {
        anyhow!("--iris `{text}`: expected `round` or BLADES[,ROTATION_DEG[,ROUNDNESS]]")
    })?;
    Ok(Iris::Polygon {
        blades,
        rotation_deg: number(1, 0.0)?,
        roundness: number(2, 0.0)?,
    })
}

/// What the ghosts come from.
pub enum GhostSource {
    /// A fitted table.
    Table(FlareTable),
    /// The exact tracer, over the domains of `table` when given.
    Traced {
        /// The lens.
        lens: Box<ResolvedLens>,
        /// The ghosts, each prepared at every wavelength.
        tracers: Vec<GhostTracer>,
        /// Wavelengths, nm.
        wavelengths_nm: Vec<f32>,
        /// The table whose ghosts and domains are reproduced.
        table: Option<FlareTable>,
    },
}

impl GhostSource {
    /// The source the arguments name.
    pub fn from_arguments(table: Option<&Path>, traced: Option<&str>) -> Result<GhostSource> {
        let table = table.map(FlareTable::load).transpose()?;
        match (traced, table) {
            (None, None) => bail!("give a TABLE, or --traced LENS"),
            (None, Some(table)) => Ok(GhostSource::Table(table)),
            (Some(lens), table) => GhostSource::traced(resolve_lens_argument(lens)?, table),
        }
    }

    /// The exact tracer of `lens`, with the ghosts and wavelengths of `table` when given.
    pub fn traced(lens: ResolvedLens, table: Option<FlareTable>) -> Result<GhostSource> {
        let (ghosts, wavelengths_nm): (Vec<Ghost>, Vec<f32>) = match &table {
            Some(table) => (
                table
                    .ghosts()
                    .iter()
                    .map(|g| Ghost {
                        a: g.interfaces[0] as usize,
                        b: g.interfaces[1] as usize,
                    })
                    .collect(),
                table.header().wavelengths_nm.clone(),
            ),
            None => (
                enumerate_ghosts(&lens.system, GhostRule::SameSideOfStop),
                FitConfig::default()
                    .wavelengths_nm
                    .iter()
                    .map(|&w| w as f32)
                    .collect(),
            ),
        };
        if let Some(ghost) = ghosts.iter().find(|g| g.a >= lens.system.interface_count()) {
            bail!(
                "the table's ghost ({},{}) is not a ghost of lens `{}`",
                ghost.a,
                ghost.b,
                lens.system.name
            );
        }
        let wavelengths: Vec<f64> = wavelengths_nm.iter().map(|&w| w as f64).collect();
        let tracers = ghosts
            .into_iter()
            .map(|ghost| GhostTracer::new(&lens.system, ghost, &wavelengths))
            .collect();
        Ok(GhostSource::Traced {
            lens: Box::new(lens),
            tracers,
            wavelengths_nm,
            table,
        })
    }

    /// True when a table gives the zones (a clamp to them is then worth reporting).
    fn has_zones(&self) -> bool {
        !matches!(self, GhostSource::Traced { table: None, .. })
    }

    /// Zone angles the lights are clamped to (a single zone at the light's own angle for an
    /// untabled trace).
    fn zone_angles_deg(&self, incidence_deg: f64) -> Vec<f32> {
        match self {
            GhostSource::Table(table)
            | GhostSource::Traced {
                table: Some(table), ..
            } => table.header().zone_angles_deg.clone(),
            GhostSource::Traced { table: None, .. } => vec![incidence_deg as f32],
        }
    }

    /// Sensor width and height, mm.
    pub fn sensor_mm(&self) -> [f32; 2] {
        match self {
            GhostSource::Table(table) => [
                table.header().sensor_width_mm,
                table.header().sensor_height_mm,
            ],
            GhostSource::Traced { lens, .. } => lens.system.sensor_size_mm.map(|v| v as f32),
        }
    }

    /// Wavelengths, nm.
    pub fn wavelengths_nm(&self) -> Vec<f32> {
        match self {
            GhostSource::Table(table) => table.header().wavelengths_nm.clone(),
            GhostSource::Traced { wavelengths_nm, .. } => wavelengths_nm.clone(),
        }
    }

    /// The angle range of a sheet: the table's zones, else 0 to `last_deg`.
    pub fn sweep_range_deg(&self, last_deg: Option<f64>) -> [f64; 2] {
        match self {
            GhostSource::Table(table)
            | GhostSource::Traced {
                table: Some(table), ..
            } => table.header().zone_range_deg.map(|a| a as f64),
            GhostSource::Traced { table: None, .. } => [0.0, last_deg.unwrap_or(30.0)],
        }
    }

    /// Resolves `light`.
    pub fn prepare(&self, light: &Light, mode: InterpolationMode) -> Result<PreparedLight> {
        let incidence = match light.direction {
            flarefit_runtime::LightDirection::Angles { incidence_deg, .. } => incidence_deg,
            direction => direction
                .angles()
                .map_or(0.0, |angles| angles.incidence_rad.to_degrees()),
        };
        Ok(PreparedLight::new(
            light,
            &self.zone_angles_deg(incidence),
            mode,
        )?)
    }

    /// The ray grids of one light on the CPU (f32).
    pub fn ray_grid(&self, light: &PreparedLight, grid: usize) -> Result<RayGrid<f32>> {
        match self {
            GhostSource::Table(table) => Ok(evaluate_ray_grids::<f32>(
                table,
                std::slice::from_ref(light),
                grid,
            )?),
            GhostSource::Traced {
                lens,
                tracers,
                table,
                ..
            } => {
                flarefit_runtime::cpu_evaluator::check_grid_size(grid)?;
                let front = lens.system.interfaces[0].semi_aperture_mm as f32;
                let aperture = SamplingDomain {
                    x_min_mm: -front,
                    x_max_mm: front,
                    y_min_mm: -front,
                    y_max_mm: front,
                };
                let domains: Vec<SamplingDomain> = match table {
                    Some(table) => table
                        .ghosts()
                        .iter()
                        .map(|g| interpolate_domain(g, &light.weights))
                        .collect(),
                    None => vec![aperture; tracers.len()],
                };
                Ok(traced_ray_grid(tracers, &domains, light, grid))
            }
        }
    }
}

/// The exact tracer's ray grids of one light, `domains[g]` for ghost `g`, laid out like the
/// evaluator's: rays without outputs (missed, totally reflected) get NaN positions, which
/// cull their quads.
pub fn traced_ray_grid(
    tracers: &[GhostTracer],
    domains: &[SamplingDomain],
    light: &PreparedLight,
    grid: usize,
) -> RayGrid<f32> {
    let theta = light.angles.incidence_rad;
    let [cos, sin] = light.rotation();
    let rotate = |[x, y]: [f64; 2]| [(cos * x - sin * y) as f32, (sin * x + cos * y) as f32];
    let per_ghost: Vec<(Vec<RayGridSlot>, Vec<RaySample<f32>>)> = tracers
        .par_iter()
        .zip(domains)
        .enumerate()
        .map(|(ghost, (tracer, domain))| {
            let mut slots = Vec::new();
            let mut samples = Vec::with_capacity(tracer.paths.len() * grid * grid);
            for (wavelength, path) in tracer.paths.iter().enumerate() {
                slots.push(RayGridSlot {
                    light: 0,
                    ghost,
                    wavelength,
                    domain: *domain,
                });
                for row in 0..grid {
                    for column in 0..grid {
                        let [x, y] = domain
                            .denormalize(grid_coordinate(column, grid), grid_coordinate(row, grid));
                        let trace = path.trace(beam_ray(theta, tracer.entrance_z_mm, x, y));
                        samples.push(match trace.outputs {
                            Some(o) => RaySample {
                                sensor_mm: rotate(o.sensor_mm),
                                stop: rotate(o.stop_normalized),
                                tau: o.transmittance as f32,
                                rho: o.relative_radius as f32,
                            },
                            None => RaySample {
                                sensor_mm: [f32::NAN; 2],
                                stop: [f32::NAN; 2],
                                tau: 0.0,
                                rho: f32::INFINITY,
                            },
                        });
                    }
                }
            }
            (slots, samples)
        })
        .collect();
    let mut result = RayGrid {
        grid_size: grid,
        slots: Vec::new(),
        samples: Vec::new(),
    };
    for (slots, samples) in per_ghost {
        result.slots.extend(slots);
        result.samples.extend(samples);
    }
    result
}

/// One frame rendered.
pub struct RenderedFrame {
    /// The image.
    pub image: HdrImage,
    /// What happened to the quads.
    pub stats: RasterStats,
    /// The light as used.
    pub light: PreparedLight,
}

/// Renders one light of `source` on the CPU with the per-ghost rasterizer.
pub fn render_on_cpu(
    source: &GhostSource,
    light: &Light,
    mode: InterpolationMode,
    grid: usize,
    settings: &RenderSettings,
) -> Result<RenderedFrame> {
    let prepared = source.prepare(light, mode)?;
    let rays = source.ray_grid(&prepared, grid)?;
    let spectral = SpectralWeights::new(&source.wavelengths_nm());
    let mut image = HdrImage::black(settings.width, settings.height);
    let stats = rasterize_ray_grids(
        &rays,
        std::slice::from_ref(&prepared),
        &spectral,
        settings,
        &mut image,
    )?;
    Ok(RenderedFrame {
        image,
        stats,
        light: prepared,
    })
}

/// Renders one light of `source` on the CPU with `method`.
pub fn render_on_cpu_with(
    source: &GhostSource,
    light: &Light,
    mode: InterpolationMode,
    grid: usize,
    settings: &RenderSettings,
    method: &RasterMethod,
) -> Result<RenderedFrame> {
    let prepared = source.prepare(light, mode)?;
    let rays = source.ray_grid(&prepared, grid)?;
    let spectral = SpectralWeights::new(&source.wavelengths_nm());
    let mut image = HdrImage::black(settings.width, settings.height);
    let outcome = rasterize_with(
        method,
        &rays,
        std::slice::from_ref(&prepared),
        &spectral,
        settings,
        &mut image,
    )?;
    if let flarefit_runtime::RasterOutcome::Tiled(report) = &outcome {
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
    let stats = outcome.stats();
    Ok(RenderedFrame {
        image,
        stats,
        light: prepared,
    })
}

/// The GPU path: the table uploaded once to a headless device, each frame evaluated and
/// rasterized there and read back. Where the device cannot blend `Rgba32Float`
/// (`FLOAT32_BLENDABLE`), the frame is the GPU-resident tiled one, per-triangle
/// interpolation, no merging: it sums every pixel in f32 whatever the target's format
/// (the per-ghost draw would sum in `Rgba16Float` and lose a few percent of the energy).
pub struct GpuFrameRenderer {
    gpu: HeadlessGpu,
    renderer: GpuFlareRenderer,
    format: flarefit_runtime::wgpu::TextureFormat,
}

/// The tiled settings of the GPU path where f32 does not blend: the per-ghost image's
/// interpolation, no merging.
fn f32_accumulation_settings() -> TiledSettings {
    TiledSettings {
        interpolation: flarefit_runtime::tiled::QuadInterpolation::TrianglePair,
        ..TiledSettings::default()
    }
}

impl GpuFrameRenderer {
    /// Uploads the table of `source` (the exact tracer renders on the CPU mirror only).
    pub fn new(
        source: &GhostSource,
        grid: usize,
        mode: InterpolationMode,
    ) -> Result<GpuFrameRenderer> {
        let GhostSource::Table(table) = source else {
            bail!("--gpu renders tables; --traced renders through the CPU mirror of the rasterizer (use --cpu)");
        };
        let gpu = pollster::block_on(request_headless_gpu())?
            .ok_or_else(|| anyhow!("--gpu: wgpu found no adapter"))?;
        eprintln!("flarefit render: GPU {}", gpu.describe());
        let format = best_hdr_format(&gpu.device);
        if format != flarefit_runtime::wgpu::TextureFormat::Rgba32Float {
            eprintln!("flarefit render: the device cannot blend Rgba32Float; drawing through the GPU-resident tiled frame, which sums in f32");
        }
        let config = GpuRendererConfig {
            grid_size: grid,
            max_lights: 1,
            target_format: format,
            interpolation: mode,
            max_ray_buffer_bytes: None,
        };
        let renderer = GpuFlareRenderer::new(&gpu.device, table, config)?;
        Ok(GpuFrameRenderer {
            gpu,
            renderer,
            format,
        })
    }

    /// Renders one light at `settings`' size.
    pub fn render(&mut self, light: &Light, settings: &RenderSettings) -> Result<RenderedFrame> {
        let prepared =
            self.renderer
                .prepare(&self.gpu.queue, std::slice::from_ref(light), settings)?;
        let target = create_hdr_target(
            &self.gpu.device,
            settings.width,
            settings.height,
            self.format,
        );
        let view = target.create_view(&Default::default());
        if self.format != flarefit_runtime::wgpu::TextureFormat::Rgba32Float {
            let (_, stages) = sized_tiled_frame(
                &self.gpu.device,
                &self.gpu.queue,
                &self.renderer,
                settings,
                &f32_accumulation_settings(),
                &view,
            )?;
            let image = read_texture(&self.gpu.device, &self.gpu.queue, &target)?;
            return Ok(RenderedFrame {
                image,
                stats: stages.stats,
                light: prepared[0],
            });
        }
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        self.renderer.record_frame(&mut encoder, &view, true);
        self.gpu.queue.submit([encoder.finish()]);
        let image = read_texture(&self.gpu.device, &self.gpu.queue, &target)?;
        let stats = self
            .renderer
            .read_stats(&self.gpu.device, &self.gpu.queue)?;
        Ok(RenderedFrame {
            image,
            stats,
            light: prepared[0],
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
    let source =
        GhostSource::from_arguments(arguments.table.as_deref(), arguments.traced.as_deref())?;
    let mode = if arguments.cubic {
        InterpolationMode::CatmullRom
    } else {
        InterpolationMode::Linear
    };
    let angles: Vec<f64> = if arguments.sheet {
        let count = arguments.sheet_count;
        let [first, last] = source.sweep_range_deg(arguments.angle);
        (0..count)
            .map(|i| {
                if count == 1 {
                    first
                } else {
                    first + (last - first) * i as f64 / (count - 1) as f64
                }
            })
            .collect()
    } else {
        vec![arguments
            .angle
            .ok_or_else(|| anyhow!("give --angle DEG (or --sheet)"))?]
    };
    let columns = (angles.len() as f64).sqrt().ceil() as u32;
    let rows = (angles.len() as u32).div_ceil(columns);
    let [width, height] = arguments.resolution;
    let tile = [(width / columns).max(1), (height / rows).max(1)];
    let mut settings = RenderSettings::new(tile[0], tile[1], source.sensor_mm());
    settings.iris = parse_iris(&arguments.iris)?;
    settings.validate()?;
    let mut sheet = HdrImage::black(width, height);
    let method = arguments.raster_method()?;
    if arguments.gpu && method != RasterMethod::PerGhost {
        bail!("--raster tiled runs on the CPU mirror (use --cpu); the GPU path draws per ghost");
    }
    let mut gpu = if arguments.gpu {
        Some(GpuFrameRenderer::new(&source, arguments.grid, mode)?)
    } else {
        None
    };
    for (index, angle) in angles.iter().enumerate() {
        let light = Light::white(*angle, arguments.azimuth, arguments.intensity);
        let frame = match gpu.as_mut() {
            Some(gpu) => gpu.render(&light, &settings)?,
            None => render_on_cpu_with(&source, &light, mode, arguments.grid, &settings, &method)?,
        };
        if let Some(clamp) = frame.light.clamp.filter(|_| source.has_zones()) {
            eprintln!("flarefit render: angle {:.3}° is outside the table's zones {:.3}–{:.3}°; clamped to {:.3}°", clamp.requested_deg, clamp.range_deg[0], clamp.range_deg[1], clamp.used_deg);
        }
        let s = frame.stats;
        println!("θ = {angle:.3}°, φ = {:.3}°: {} quads, {} drawn, {} degenerate (area clamped), {} folded", arguments.azimuth, s.quads, s.drawn, s.degenerate, s.folded);
        let (column, row) = (index as u32 % columns, index as u32 / columns);
        paste(&mut sheet, &frame.image, column * tile[0], row * tile[1]);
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

/// Copies `tile` into `sheet` with its top-left corner at (`x`, `y`).
fn paste(sheet: &mut HdrImage, tile: &HdrImage, x: u32, y: u32) {
    for row in 0..tile.height.min(sheet.height.saturating_sub(y)) {
        for column in 0..tile.width.min(sheet.width.saturating_sub(x)) {
            sheet.pixels[((y + row) * sheet.width + x + column) as usize] = tile.pixel(column, row);
        }
    }
}

/// The image formats `flarefit render` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputKind {
    /// Tone-mapped 8-bit sRGB.
    Png,
    /// Linear f32 RGB.
    Exr,
}

/// The format named by the extension of `path`.
pub fn output_kind(path: &Path) -> Result<OutputKind> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("png") => Ok(OutputKind::Png),
        Some("exr") => Ok(OutputKind::Exr),
        _ => bail!(
            "--out `{}`: the file name must end in .png or .exr",
            path.display()
        ),
    }
}

/// Writes `image` as PNG or EXR by the extension of `path`, atomically.
pub fn write_image(image: &HdrImage, path: &Path, exposure: Option<f32>) -> Result<()> {
    let bytes = match output_kind(path)? {
        OutputKind::Png => png_bytes(image, exposure.unwrap_or_else(|| automatic_exposure(image)))?,
        OutputKind::Exr => exr_bytes(image)?,
    };
    write_atomically(path, &bytes).with_context(|| format!("writing `{}`", path.display()))
}

/// Rec. 709 luminance of linear RGB.
fn luminance(pixel: &[f32; 4]) -> f32 {
    0.2126 * pixel[0] + 0.7152 * pixel[1] + 0.0722 * pixel[2]
}

/// The exposure that maps the 99th percentile of lit pixels' luminance to 1 (1 for a
/// black image).
pub fn automatic_exposure(image: &HdrImage) -> f32 {
    let mut lit: Vec<f32> = image
        .pixels
        .iter()
        .map(luminance)
        .filter(|&l| l > 0.0 && l.is_finite())
        .collect();
    if lit.is_empty() {
        return 1.0;
    }
    let index = ((lit.len() - 1) as f64 * 0.99).round() as usize;
    let (_, percentile, _) = lit.select_nth_unstable_by(index, f32::total_cmp);
    1.0 / *percentile
}

/// sRGB transfer function of a linear value in [0, 1].
fn srgb_encode(linear: f32) -> f32 {
    if linear <= 0.0031308 {
        12.92 * linear
    } else {
        1.055 * linear.powf(1.0 / 2.4) - 0.055
    }
}

/// The tone-mapped 8-bit sRGB PNG of `image`.
pub fn png_bytes(image: &HdrImage, exposure: f32) -> Result<Vec<u8>> {
    let mut rgb = Vec::with_capacity(image.pixels.len() * 3);
    for pixel in &image.pixels {
        for channel in &pixel[..3] {
            let mapped = 1.0 - (-exposure * channel.max(0.0)).exp();
            rgb.push((srgb_encode(mapped.clamp(0.0, 1.0)) * 255.0).round() as u8);
        }
    }
    let buffer = image::RgbImage::from_raw(image.width, image.height, rgb)
        .ok_or_else(|| anyhow!("image buffer size"))?;
    let mut bytes = Vec::new();
    buffer.write_to(&mut Cursor::new(&mut bytes), image::ImageFormat::Png)?;
    Ok(bytes)
}

/// The linear RGB EXR (f32 channels) of `image`.
pub fn exr_bytes(image: &HdrImage) -> Result<Vec<u8>> {
    use exr::prelude::{Image, SpecificChannels, Vec2, WritableImage};
    let channels = SpecificChannels::rgb(|Vec2(x, y): Vec2<usize>| {
        let p = image.pixels[y * image.width as usize + x];
        (p[0], p[1], p[2])
    });
    let mut bytes = Vec::new();
    Image::from_channels((image.width as usize, image.height as usize), channels)
        .write()
        .to_buffered(Cursor::new(&mut bytes))
        .map_err(|e| anyhow!("encoding EXR: {e}"))?;
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resolutions_and_irises_parse_or_explain() {
        assert_eq!(parse_resolution("1920x1080"), Ok([1920, 1080]));
        assert_eq!(parse_resolution("256X144"), Ok([256, 144]));
        assert!(parse_resolution("1920")
            .unwrap_err()
            .contains("WIDTHxHEIGHT"));
        assert!(parse_resolution("0x10").is_err());
        assert_eq!(parse_iris("round").unwrap(), Iris::Round);
        assert_eq!(
            parse_iris("7,12.5,0.25").unwrap(),
            Iris::Polygon {
                blades: 7,
                rotation_deg: 12.5,
                roundness: 0.25
            }
        );
        assert!(parse_iris("seven").is_err());
    }

    fn gradient() -> HdrImage {
        let mut image = HdrImage::black(8, 4);
        for (i, pixel) in image.pixels.iter_mut().enumerate() {
            *pixel = [i as f32 * 0.1, 0.5, 2.0, 0.0];
        }
        image
    }

    #[test]
    fn png_is_tone_mapped_and_exr_keeps_linear_values() {
        let image = gradient();
        let png = image::load_from_memory(&png_bytes(&image, 1.0).unwrap())
            .unwrap()
            .to_rgb8();
        assert_eq!(png.dimensions(), (8, 4));
        let expected = (srgb_encode(1.0 - (-0.5f32).exp()) * 255.0).round() as u8;
        assert_eq!(png.get_pixel(3, 1)[1], expected);
        assert_eq!(png.get_pixel(0, 0)[0], 0);
        let directory = tempfile::tempdir().unwrap();
        let path = directory.path().join("frame.exr");
        write_image(&image, &path, None).unwrap();
        let read = exr::prelude::read_first_rgba_layer_from_file(
            &path,
            |size, _| vec![[0.0f32; 3]; size.width() * size.height()],
            |pixels: &mut Vec<[f32; 3]>, position, (r, g, b, _): (f32, f32, f32, f32)| {
                pixels[position.y() * 8 + position.x()] = [r, g, b]
            },
        )
        .unwrap();
        let pixels = read.layer_data.channel_data.pixels;
        assert_eq!(pixels[9], [9.0f32 * 0.1, 0.5, 2.0]);
        assert!(write_image(&image, &directory.path().join("frame.jpg"), None).is_err());
    }

    #[test]
    fn automatic_exposure_maps_the_99th_percentile_to_one() {
        let mut image = HdrImage::black(10, 10);
        for (i, pixel) in image.pixels.iter_mut().enumerate().skip(50) {
            let value = i as f32;
            *pixel = [value, value, value, 0.0];
        }
        let exposure = automatic_exposure(&image);
        assert!((exposure - 1.0 / 99.0).abs() < 1e-6, "{exposure}");
        assert_eq!(automatic_exposure(&HdrImage::black(2, 2)), 1.0);
    }
}
