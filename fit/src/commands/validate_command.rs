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

use super::argument_parsers::{interpolation_mode, parse_resolution};
use super::fit_command::Preset;
use crate::lens_argument::resolve_lens_argument;
use crate::rendering::tone_mapping::{automatic_exposure, png_bytes};
use crate::validation::evaluation_timing::{between_zone_centres_deg, time_evaluation};
use crate::validation::held_out_error::HeldOutOptions;
use crate::validation::held_out_summary::HeldOutSummary;
use crate::validation::held_out_validation::{
    spread, validate_held_out, HeldOutValidation, HeldOutValidationOptions,
};
use crate::validation::image_comparison::render_and_compare;
use crate::validation::stress_cases::run_stress_suite;
use crate::validation::term_zone_sweep::{run_sweeps, SweepOptions};
use crate::validation::validation_plots::{
    error_against_angle_svg, error_against_run_time_svg, side_by_side,
};
use crate::validation::validation_report::write_headline;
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
    /// Validate several lenses in one run (comma separated): each is fitted in-process with
    /// `--preset` and held out; prints one table. Tables are written into `--out`.
    #[arg(long, value_delimiter = ',', conflicts_with_all = ["lens", "table"])]
    pub lenses: Vec<String>,
    /// The fit preset of `--lenses`.
    #[arg(long, value_enum, default_value = "reference")]
    pub preset: Preset,
    /// Print a JSON summary on stdout (the human-readable tables go to stderr).
    #[arg(long)]
    pub json: bool,
    /// Blend zones linearly (the runtime's `InterpolationMode::Linear`) instead of with the
    /// default cubic.
    #[arg(long)]
    pub linear: bool,
    /// Zone centres held out at off-grid pupil positions, for the between/centre ratio.
    #[arg(long, default_value_t = 48)]
    pub centre_angles: usize,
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

/// A line of human-readable output: stdout, or stderr when stdout carries `--json`.
macro_rules! say {
    ($arguments:expr, $($t:tt)*) => {
        if $arguments.json { eprintln!($($t)*) } else { println!($($t)*) }
    };
}

/// Runs `flarefit validate`.
pub fn run(arguments: &ValidateArguments) -> Result<()> {
    let start = Instant::now();
    if !arguments.lenses.is_empty() {
        return validate_lenses(arguments);
    }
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
            say!(
                arguments,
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
    if arguments.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&JsonSummary {
                lens: &report.lens,
                table: &report.table,
                summary: report.summary.as_ref(),
            })?
        );
    }
    say!(
        arguments,
        "wrote {} in {:.1} s",
        arguments.out.display(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The `--json` summary of one table.
#[derive(serde::Serialize)]
struct JsonSummary<'a> {
    lens: &'a str,
    table: &'a str,
    summary: Option<&'a HeldOutSummary>,
}

fn held_out_validation_options(arguments: &ValidateArguments) -> HeldOutValidationOptions {
    HeldOutValidationOptions {
        random_angles: arguments.random_angles,
        centre_angles: arguments.centre_angles,
        pupil_samples_per_axis: arguments.pupil,
        seed: arguments.seed,
        resolution: arguments.resolution,
        mode: interpolation_mode(arguments.linear),
    }
}

/// Prints the per-ghost held-out table and the headline of one validation.
fn print_held_out(arguments: &ValidateArguments, lens: &str, validation: &HeldOutValidation) {
    let summary = &validation.summary;
    say!(
        arguments,
        "held out: {} angles between zone centres, {} zone centres, {}² pupil samples + ring, per ghost, angle and wavelength; pixels at {}x{}",
        validation.between_angles_deg.len(),
        validation.centre_angles_deg.len(),
        arguments.pupil,
        arguments.resolution[0],
        arguments.resolution[1]
    );
    say!(
        arguments,
        "{:<10} {:>8} {:>8} {:>10} {:>9} {:>9} {:>11} {:>9} {:>10} {:>11} {:>13} {:>8}",
        "ghost",
        "energy",
        "rays",
        "RMSE px",
        "p99 px",
        "max px",
        "τ rel RMSE",
        "τ lost",
        "τ spurious",
        "centre RMSE",
        "centre valid.",
        "ratio"
    );
    for figure in &summary.per_ghost {
        let Some(error) = validation.between.iter().find(|e| e.ghost == figure.ghost) else {
            continue;
        };
        let bright = summary.bright_ghosts.contains(&figure.ghost);
        say!(
            arguments,
            "{:<10} {:>7.2}% {:>8} {:>10.3} {:>9.3} {:>9.3} {:>11.3e} {:>8.3}% {:>9.3}% {:>11} {:>13} {:>8}{}",
            format!("({},{}){}", figure.ghost.0, figure.ghost.1, if bright { "*" } else { "" }),
            100.0 * figure.energy_share,
            error.sensor_px.samples,
            figure.sensor_rmse_px,
            figure.sensor_p99_px,
            figure.sensor_max_px,
            figure.tau_relative_rmse,
            100.0 * error.sensor_validity.lost_share,
            100.0 * error.sensor_validity.spurious_share,
            figure
                .centre_sensor_rmse_px
                .map_or("-".into(), |c| format!("{c:.3}")),
            figure
                .centre_validity_share
                .map_or("-".into(), |v| format!("{:.3}%", 100.0 * v)),
            figure
                .between_over_centre()
                .map_or("-".into(), |r| format!("{r:.2}")),
            if figure.sensor_p99_px > POOR_GHOST_P99_PX { "  ⚠" } else { "" }
        );
    }
    say!(arguments, "(* the ghosts carrying 90 % of the traced energy on the sensor; τ lost: traced flux on the sensor not drawn; τ spurious: drawn flux where the tracer clips; both as shares of the ghost's traced flux; centre RMSE and centre valid.: the same ghost at zone centres, off-grid pupil samples, validity as τ lost + spurious there)");
    say!(
        arguments,
        "validity on the sensor by cause, bright ghosts, % of the ghost's traced flux:\n{:<10} {:>9} {:>9} {:>9} {:>9} | {:>9} {:>9} {:>12} | {}",
        "ghost",
        "lost:stop",
        "rims",
        "τ ≤ 0",
        "off grid",
        "spur:stop",
        "rims",
        "missed/TIR",
        "worst angle (its share of the ghost's flux; of that angle's)"
    );
    for figure in summary
        .per_ghost
        .iter()
        .filter(|f| summary.bright_ghosts.contains(&f.ghost))
    {
        let Some(error) = validation.between.iter().find(|e| e.ghost == figure.ghost) else {
            continue;
        };
        let validity = &error.sensor_validity;
        say!(
            arguments,
            "{:<10} {:>8.3}% {:>8.3}% {:>8.3}% {:>8.3}% | {:>8.3}% {:>8.3}% {:>11.3}% | {}",
            format!("({},{})", figure.ghost.0, figure.ghost.1),
            100.0 * validity.lost_by_cause.stop,
            100.0 * validity.lost_by_cause.rims,
            100.0 * validity.lost_by_cause.other,
            100.0 * validity.lost_outside_domain_share,
            100.0 * validity.spurious_by_cause.stop,
            100.0 * validity.spurious_by_cause.rims,
            100.0 * validity.spurious_by_cause.other,
            error.worst_validity_angle.map_or("-".into(), |w| format!(
                "{:.3}° ({:.3} %; {:.2} %)",
                w.angle_deg,
                100.0 * w.share_of_ghost,
                100.0 * w.share_of_angle
            ))
        );
    }
    let mut headline = String::new();
    write_headline(&mut headline, summary, validation.centre_angles_deg.len());
    say!(arguments, "{}", headline.trim_end());
    for figure in summary
        .per_ghost
        .iter()
        .filter(|f| summary.bright_ghosts.contains(&f.ghost))
    {
        let Some(worst) = validation
            .between
            .iter()
            .find(|e| e.ghost == figure.ghost)
            .and_then(|e| e.worst_ray)
        else {
            continue;
        };
        if worst.sensor_error_px > summary.targets.sensor_max_px {
            say!(
                arguments,
                "worst ray of ({},{}): {:.2} px at {:.3}°, {} nm; reproduce: {}",
                figure.ghost.0,
                figure.ghost.1,
                worst.sensor_error_px,
                worst.angle_deg,
                worst.wavelength_nm,
                worst.trace_command(lens, figure.ghost)
            );
        }
    }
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
    let validation = validate_held_out(
        &lens.system,
        &table,
        &held_out_validation_options(arguments),
    )?;
    let held_out = validation.between_options(&held_out_validation_options(arguments));
    let mut ghosts: Vec<GhostEntry> = validation
        .between
        .iter()
        .cloned()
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
    print_held_out(arguments, lens_name, &validation);
    let image_angles = spread(&held_out.angles_deg, arguments.image_angles);
    let pairs = render_and_compare(
        &lens,
        &flare,
        &image_angles,
        interpolation_mode(arguments.linear),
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
        say!(
            arguments,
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
    // Timed between two zone centres, where the runtime evaluates both zones' polynomials
    // (at a centre it evaluates one).
    let timed_angle = between_zone_centres_deg(
        &table.header.zone_angles_deg,
        0.5 * (range[0] + range[1]) as f64,
    );
    let light = Light::white(timed_angle, 0.0, 1.0);
    let table_timing = time_evaluation(
        &lens,
        &flare,
        &light,
        interpolation_mode(arguments.linear),
        arguments.grid,
        3,
        gpu.as_ref(),
    )?;
    say!(arguments, "run time at {timed_angle:.3}° (between zone centres): CPU f64 {:.1} ns/ray, CPU f32 {:.1} ns/ray ({:.1} one ray at a time), GPU {}, tracer {:.1} ns/ray (tracer / f32 = {:.1}×)", table_timing.cpu_f64_ns, table_timing.cpu_f32_ns, table_timing.cpu_f32_one_ray_ns, table_timing.gpu_ns.map_or("-".into(), |g| format!("{g:.2} ns/ray")), table_timing.tracer_ns, table_timing.tracer_over_f32());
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
            say!(arguments, "sweep {:?} ≤{:>2} terms {:>3} zones: sensor RMSE {:.3} px, p99 {:.3} px; CPU f32 {:.1} ns/ray, tracer {:.1} ns/ray{}", p.kind, p.max_terms, p.zone_count, p.sensor_px_rmse, p.sensor_px_p99, p.timing.cpu_f32_ns, p.timing.tracer_ns, if p.on_pareto_front { "  ★ front" } else { "" });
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
        summary: Some(validation.summary.clone()),
        centre_angles_deg: validation.centre_angles_deg.clone(),
        images,
        sweeps,
        sweep_ghosts,
        table_timing: Some(table_timing),
        gpu_adapter: gpu.as_ref().map(|g| g.describe()),
        stress: Vec::new(),
    })
}

/// One lens of `validate --lenses`.
#[derive(serde::Serialize)]
struct LensValidation {
    lens: String,
    ghosts: usize,
    zones: usize,
    fit_seconds: f64,
    kilobytes_per_ghost: f64,
    table: String,
    summary: HeldOutSummary,
}

/// `flarefit validate --lenses A,B,...`: fits each lens with the preset, holds each table
/// out against the tracer, and prints one row per lens.
fn validate_lenses(arguments: &ValidateArguments) -> Result<()> {
    let start = Instant::now();
    let config = match arguments.preset {
        Preset::Quick => FitConfig::quick_preset(),
        Preset::Reference => FitConfig::default(),
    };
    std::fs::create_dir_all(&arguments.out)
        .with_context(|| format!("creating `{}`", arguments.out.display()))?;
    let mut rows = Vec::with_capacity(arguments.lenses.len());
    for name in &arguments.lenses {
        let lens = resolve_lens_argument(name)?;
        let bar = progress_bar(arguments.quiet, &format!("fit {name}"));
        let progress = crate::fitting::FitProgress {
            ghosts: bar,
            zones: indicatif::ProgressBar::hidden(),
        };
        let (table, report) = crate::fitting::fit_lens(
            &lens.file,
            lens.position.as_deref(),
            &lens.system,
            &config,
            None,
            &progress,
        )?;
        let path = arguments
            .out
            .join(format!("{}.fft", lens.system.name.replace('@', "-")));
        let bytes = table.to_bytes()?;
        write_file(
            &arguments.out,
            &format!("{}.fft", lens.system.name.replace('@', "-")),
            &bytes,
        )?;
        let validation = validate_held_out(
            &lens.system,
            &table,
            &held_out_validation_options(arguments),
        )?;
        say!(
            arguments,
            "\n== {name}: {} ghosts, fitted in {:.1} s ==",
            table.ghosts.len(),
            report.seconds
        );
        print_held_out(arguments, name, &validation);
        rows.push(LensValidation {
            lens: name.clone(),
            ghosts: table.ghosts.len(),
            zones: table.header.zone_angles_deg.len(),
            fit_seconds: report.seconds,
            kilobytes_per_ghost: bytes.len() as f64 / 1000.0 / table.ghosts.len().max(1) as f64,
            table: path.display().to_string(),
            summary: validation.summary,
        });
    }
    say!(arguments, "\nheld-out summary ({:?} preset, pixels at {}x{}; the 90 % ghosts carry 90 % of each lens's traced energy):", arguments.preset, arguments.resolution[0], arguments.resolution[1]);
    say!(
        arguments,
        "{:<24} {:>6} {:>7} {:>8} {:>9} {:>9} {:>9} {:>9} {:>10} {:>13} {:>10} {:>9} {:>12}",
        "lens",
        "ghosts",
        "fit s",
        "KB/ghost",
        "90% set",
        "RMSE px",
        "p99 px",
        "max px",
        "validity",
        "centre valid.",
        "τ rel",
        "ratio",
        "energy OK"
    );
    for row in &rows {
        let w = &row.summary.worst_bright;
        say!(
            arguments,
            "{:<24} {:>6} {:>7.1} {:>8.1} {:>9} {:>9.3} {:>9.3} {:>9.3} {:>9.3}% {:>12.3}% {:>9.3}% {:>9.2} {:>11.1}%",
            row.lens,
            row.ghosts,
            row.fit_seconds,
            row.kilobytes_per_ghost,
            row.summary.bright_ghosts.len(),
            w.sensor_rmse_px,
            w.sensor_p99_px,
            w.sensor_max_px,
            100.0 * w.validity_share,
            100.0 * w.centre_validity_share,
            100.0 * w.tau_relative_rmse,
            w.between_over_centre,
            100.0 * row.summary.energy_meeting.all
        );
    }
    say!(arguments, "(RMSE … ratio: the worst of each lens's 90 % ghosts, between zone centres; validity: τ lost + spurious on the sensor; centre valid.: the same at zone centres, reported, not a target; ratio: between-centre over at-centre RMSE; energy OK: share of the energy in ghosts meeting every target)");
    let json = serde_json::to_string_pretty(&rows)?;
    write_file(&arguments.out, "lenses.json", json.as_bytes())?;
    if arguments.json {
        println!("{json}");
    }
    say!(
        arguments,
        "wrote {} in {:.1} s",
        arguments.out.display(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}
