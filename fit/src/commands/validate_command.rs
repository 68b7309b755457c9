//! `flarefit validate LENS TABLE [--resolution WxH] [--out DIR]`: the table's polynomials
//! held against the exact tracer (held-out angles and pupil samples, per ghost and output),
//! image-level differences through the same rasterizer, and error against run time over
//! term budgets and zone spacings (refitting the brightest few ghosts). `--stress` runs the
//! stress suite (alone when no LENS and TABLE are given). Writes `report.json`,
//! `report.md`, `error_vs_angle.svg`, `error_vs_runtime.svg` and `images.png` into DIR.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use clap::Args;
use flarefit_runtime::gpu::request_headless_gpu;
use flarefit_runtime::{FlareTable, Light, SensorMapping};
use flarefit_schemas::atomic_write::write_atomically;
use flarefit_schemas::fit_config::FitConfig;
use indicatif::{ProgressBar, ProgressStyle};

use super::render_command::{automatic_exposure, parse_resolution, png_bytes};
use crate::lens_argument::resolve_lens_argument;
use crate::validation::evaluation_timing::time_evaluation;
use crate::validation::held_out_error::{measure_held_out_error, HeldOutOptions};
use crate::validation::held_out_sampling::held_out_angles_deg;
use crate::validation::image_comparison::render_and_compare;
use crate::validation::stress_cases::run_stress_suite;
use crate::validation::term_zone_sweep::{run_sweeps, SweepOptions};
use crate::validation::validation_plots::{
    error_against_angle_svg, error_against_run_time_svg, side_by_side,
};
use crate::validation::validation_report::{
    GhostEntry, ImageEntry, ValidationReport, POOR_GHOST_P99_PX,
};

/// Arguments of `flarefit validate`.
#[derive(Debug, Args, Clone)]
pub struct ValidateArguments {
    /// The lens the table was fitted from (library name or path, `@position`).
    pub lens: Option<String>,
    /// The coefficient table.
    pub table: Option<PathBuf>,
    /// Pixel errors are at this image size over the sensor, WIDTHxHEIGHT.
    #[arg(long, default_value = "1920x1080", value_parser = parse_resolution)]
    pub resolution: [u32; 2],
    /// Output directory.
    #[arg(long, default_value = "validation")]
    pub out: PathBuf,
    /// Run the stress suite too (alone without LENS and TABLE).
    #[arg(long)]
    pub stress: bool,
    /// Only these stress cases (comma separated).
    #[arg(long, value_delimiter = ',')]
    pub stress_case: Vec<String>,
    /// Random held-out angles besides the zone midpoints.
    #[arg(long, default_value_t = 8)]
    pub random_angles: usize,
    /// Held-out pupil samples per axis, per ghost, angle and wavelength.
    #[arg(long, default_value_t = 24)]
    pub pupil: usize,
    /// Seed of the held-out angles and jitter.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Angles of the image comparison (spread over the held-out angles).
    #[arg(long, default_value_t = 4)]
    pub image_angles: usize,
    /// Size of the compared images, WIDTHxHEIGHT.
    #[arg(long, default_value = "960x540", value_parser = parse_resolution)]
    pub image_resolution: [u32; 2],
    /// Rays per side of each ghost's grid in the images and timings.
    #[arg(long, default_value_t = 64)]
    pub grid: usize,
    /// Ghosts the sweeps refit (the brightest by energy rank).
    #[arg(long, default_value_t = 3)]
    pub sweep_ghosts: usize,
    /// Term budgets of the term sweep (at most k terms per output).
    #[arg(long, value_delimiter = ',', default_value = "1,2,3,4,6,8,12")]
    pub sweep_terms: Vec<usize>,
    /// Zone counts of the zone sweep (over the table's angle range).
    #[arg(long, value_delimiter = ',', default_value = "3,6,11,21")]
    pub sweep_zones: Vec<usize>,
    /// Training grid of the sweep refits (rays per side).
    #[arg(long, default_value_t = 32)]
    pub sweep_grid: usize,
    /// Skip the sweeps.
    #[arg(long)]
    pub no_sweep: bool,
    /// Do not look for a GPU adapter.
    #[arg(long)]
    pub no_gpu: bool,
    /// No progress bars.
    #[arg(long, short)]
    pub quiet: bool,
}

/// A progress bar (hidden when quiet or when stderr is not a terminal).
pub fn progress_bar(quiet: bool, label: &str) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template(&format!(
            "{label} {{bar:30}} {{pos}}/{{len}} {{msg}} ETA {{eta}}"
        ))
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar
}

fn write_file(directory: &Path, name: &str, bytes: &[u8]) -> Result<()> {
    let path = directory.join(name);
    write_atomically(&path, bytes).with_context(|| format!("writing `{}`", path.display()))
}

/// Runs `flarefit validate`.
pub fn run(arguments: &ValidateArguments) -> Result<()> {
    let start = Instant::now();
    let mut report = match (&arguments.lens, &arguments.table) {
        (Some(lens), Some(table)) => validate_table(arguments, lens, table)?,
        (None, None) if arguments.stress => ValidationReport::default(),
        _ => bail!("give LENS and TABLE (or --stress alone for the stress suite)"),
    };
    if arguments.stress {
        let outcomes = run_stress_suite(
            &arguments.stress_case,
            &progress_bar(arguments.quiet, "stress"),
        )?;
        for o in &outcomes {
            println!(
                "stress {:<52} {}",
                o.name,
                if o.passed {
                    "meets bound".to_string()
                } else {
                    format!("FLAGGED: {}", o.flag_reason.as_deref().unwrap_or(""))
                }
            );
        }
        report.stress = outcomes;
    }
    std::fs::create_dir_all(&arguments.out)
        .with_context(|| format!("creating `{}`", arguments.out.display()))?;
    write_file(&arguments.out, "report.json", report.to_json()?.as_bytes())?;
    write_file(&arguments.out, "report.md", report.to_markdown().as_bytes())?;
    if !report.ghosts.is_empty() {
        write_file(
            &arguments.out,
            "error_vs_angle.svg",
            error_against_angle_svg(&report).as_bytes(),
        )?;
    }
    if !report.sweeps.is_empty() {
        write_file(
            &arguments.out,
            "error_vs_runtime.svg",
            error_against_run_time_svg(&report).as_bytes(),
        )?;
    }
    println!(
        "wrote {} in {:.1} s",
        arguments.out.display(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}

fn validate_table(
    arguments: &ValidateArguments,
    lens_name: &str,
    table_path: &Path,
) -> Result<ValidationReport> {
    let lens = resolve_lens_argument(lens_name)?;
    let flare = FlareTable::load(table_path)?;
    let table = flare.table().clone();
    if table.header.lens_name != lens.file.name || table.header.lens_position != lens.position {
        bail!(
            "table `{}` was fitted for lens `{}{}`, not `{lens_name}`",
            table_path.display(),
            table.header.lens_name,
            table
                .header
                .lens_position
                .as_deref()
                .map(|p| format!("@{p}"))
                .unwrap_or_default()
        );
    }
    let held_out = HeldOutOptions {
        angles_deg: held_out_angles_deg(
            &table.header.zone_angles_deg,
            arguments.random_angles,
            arguments.seed,
        ),
        pupil_samples_per_axis: arguments.pupil,
        seed: arguments.seed,
        resolution: arguments.resolution,
    };
    let errors = measure_held_out_error(&lens.system, &table, &held_out)?;
    let mut ghosts: Vec<GhostEntry> = errors
        .into_iter()
        .zip(&table.ghosts)
        .map(|(error, ghost)| GhostEntry {
            energy_rank: ghost.energy_rank as f64,
            error,
        })
        .collect();
    ghosts.sort_by(|a, b| {
        b.energy_rank
            .total_cmp(&a.energy_rank)
            .then(a.error.ghost.cmp(&b.error.ghost))
    });
    println!(
        "{:<10} {:>8} {:>12} {:>10} {:>10} {:>12} {:>14} {:>14}",
        "ghost",
        "rays",
        "sensor px",
        "p99 px",
        "max px",
        "τ rel RMSE",
        "valid→clipped",
        "invalid→valid"
    );
    for g in &ghosts {
        let e = &g.error;
        println!(
            "{:<10} {:>8} {:>12.3} {:>10.3} {:>10.3} {:>12.3e} {:>13.2}% {:>13.2}%{}",
            format!("({},{})", e.ghost.0, e.ghost.1),
            e.sensor_px.samples,
            e.sensor_px.rmse,
            e.sensor_px.p99,
            e.sensor_px.max,
            e.tau_relative.rmse,
            100.0 * e.predicted_valid_traced_clipped,
            100.0 * e.predicted_invalid_traced_valid,
            if e.sensor_px.p99 > POOR_GHOST_P99_PX {
                "  ⚠"
            } else {
                ""
            }
        );
    }
    let image_angles = spread(&held_out.angles_deg, arguments.image_angles);
    let pairs = render_and_compare(
        &lens,
        &flare,
        &image_angles,
        arguments.image_resolution,
        arguments.grid,
    )?;
    let images: Vec<ImageEntry> = pairs
        .iter()
        .map(|p| ImageEntry {
            angle_deg: p.angle_deg,
            difference: p.difference,
        })
        .collect();
    for i in &images {
        println!(
            "image {:>7.3}°: relative L1 {:.4}, L2 {:.4}, energy {:+.3} %, PSNR {}",
            i.angle_deg,
            i.difference.relative_l1,
            i.difference.relative_l2,
            100.0 * i.difference.relative_energy,
            i.difference
                .psnr_db
                .map_or("identical".into(), |p| format!("{p:.1} dB"))
        );
    }
    if !pairs.is_empty() {
        let sheet = side_by_side(&pairs);
        let traced_only: Vec<_> = pairs.iter().map(|p| p.traced.clone()).collect();
        let exposure = traced_only
            .iter()
            .map(automatic_exposure)
            .fold(f32::INFINITY, f32::min);
        std::fs::create_dir_all(&arguments.out)
            .with_context(|| format!("creating `{}`", arguments.out.display()))?;
        write_file(
            &arguments.out,
            "images.png",
            &png_bytes(&sheet, if exposure.is_finite() { exposure } else { 1.0 })?,
        )?;
    }
    let gpu = if arguments.no_gpu {
        None
    } else {
        pollster::block_on(request_headless_gpu())?
    };
    let range = table.header.zone_range_deg;
    let light = Light::white(0.5 * (range[0] + range[1]) as f64, 0.0, 1.0);
    let table_timing = time_evaluation(&lens, &flare, &light, arguments.grid, 3, gpu.as_ref())?;
    println!("run time: CPU f64 {:.1} ns/ray, CPU f32 {:.1} ns/ray, GPU {}, tracer {:.1} ns/ray (tracer / f32 = {:.1}×)", table_timing.cpu_f64_ns, table_timing.cpu_f32_ns, table_timing.gpu_ns.map_or("-".into(), |g| format!("{g:.2} ns/ray")), table_timing.tracer_ns, table_timing.tracer_over_f32());
    let sweep_ghosts: Vec<[u16; 2]> = ghosts
        .iter()
        .take(arguments.sweep_ghosts.max(1))
        .map(|g| [g.error.ghost.0 as u16, g.error.ghost.1 as u16])
        .collect();
    let sweeps = if arguments.no_sweep {
        Vec::new()
    } else {
        let base_config = FitConfig::from_toml_str(
            &table.header.fit_config_toml,
            &format!("{} (fit config)", table_path.display()),
        )
        .map_err(|e| anyhow::anyhow!("{e}"))?;
        let options = SweepOptions {
            base_config,
            ghosts: sweep_ghosts.clone(),
            grid: arguments.sweep_grid,
            term_budgets: arguments.sweep_terms.clone(),
            zone_counts: arguments.sweep_zones.clone(),
            held_out: HeldOutOptions {
                pupil_samples_per_axis: arguments.pupil.min(16),
                ..held_out.clone()
            },
            random_angles: arguments.random_angles.min(4),
            timing_grid: arguments.grid,
            timing_repeats: 3,
        };
        let points = run_sweeps(
            &lens,
            &options,
            gpu.as_ref(),
            &progress_bar(arguments.quiet, "sweep"),
        )?;
        for p in &points {
            println!("sweep {:?} ≤{:>2} terms {:>3} zones: sensor RMSE {:.3} px, p99 {:.3} px; CPU f32 {:.1} ns/ray, tracer {:.1} ns/ray{}", p.kind, p.max_terms, p.zone_count, p.sensor_px_rmse, p.sensor_px_p99, p.timing.cpu_f32_ns, p.timing.tracer_ns, if p.on_pareto_front { "  ★ front" } else { "" });
        }
        points
    };
    Ok(ValidationReport {
        lens: lens_name.to_string(),
        table: table_path.display().to_string(),
        resolution: arguments.resolution,
        mm_per_pixel: SensorMapping::cover(
            [table.header.sensor_width_mm, table.header.sensor_height_mm],
            arguments.resolution[0],
            arguments.resolution[1],
        )
        .mm_per_pixel as f64,
        zone_angles_deg: table
            .header
            .zone_angles_deg
            .iter()
            .map(|&a| a as f64)
            .collect(),
        held_out_angles_deg: held_out.angles_deg.clone(),
        pupil_samples_per_axis: arguments.pupil,
        ghosts,
        images,
        sweeps,
        sweep_ghosts,
        table_timing: Some(table_timing),
        gpu_adapter: gpu.as_ref().map(|g| g.describe()),
        stress: Vec::new(),
    })
}

/// `count` values spread evenly over `values` (all when fewer).
fn spread(values: &[f64], count: usize) -> Vec<f64> {
    if values.len() <= count {
        return values.to_vec();
    }
    (0..count)
        .map(|i| values[i * (values.len() - 1) / (count.max(2) - 1)])
        .collect()
}
