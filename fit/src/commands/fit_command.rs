//! `flarefit fit [LENS] [--config FIT.toml] [--out TABLE]`: lens in, coefficient table out.
//! With no lens it fits the bundled default lens with the quick preset.

use crate::fitting::flagged_zone_counts::FlaggedZoneCounts;
use crate::fitting::LargerSetChecks;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use anyhow::{bail, Result};
use clap::{Args, ValueEnum};
use flarefit_lenses::{enumerate_ghosts, GhostRule};
use flarefit_schemas::coefficient_table::sidecar_path;
use flarefit_schemas::error_text::echo_value;
use flarefit_schemas::file_name_rule::{path_in_directory, table_file_name};
use flarefit_schemas::fit_config::FitConfig;
use flarefit_schemas::input_limits::MAX_GHOSTS_PER_FIT;
use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::cli::command_line_error;
use crate::fitting::{fit_lens, FitProgress, LensFitReport};
use crate::lens_argument::{resolve_lens_argument, ResolvedLens};
pub use crate::output_guard::fit_inputs;
use crate::output_guard::refuse_output_over_inputs;

/// The lens `flarefit fit` uses when none is named.
pub const DEFAULT_LENS: &str = "heliar-tronnier";

/// Named starting points for the fit config.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Preset {
    /// 81 zones over 0–40° (every 0.5°), 48² grid: a demonstration in well under two minutes.
    Quick,
    /// The reference defaults: 241 zones over 0–60°, 3 wavelengths, 80² grid.
    Reference,
}

/// Config and output overrides shared by `fit`, `batch` and `dataset`.
#[derive(Debug, Args, Clone)]
pub struct FitOptions {
    /// A fit config TOML file (keys absent from it take the preset's values).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Starting point, and where a config file's absent keys come from (default: quick without a lens, reference with one).
    #[arg(long, value_enum)]
    pub preset: Option<Preset>,
    /// Most terms of every output (x_s, y_s and rho_sq_rest too, unless their own flags are given).
    #[arg(long)]
    pub max_terms: Option<usize>,
    /// Most terms of each sensor-position output (x_s, y_s); past the config's
    /// `search.sensor_terms_before_held_out_check` (20) a set is kept only where it also does
    /// better on held-out grid rays.
    #[arg(long)]
    pub max_sensor_terms: Option<usize>,
    /// Most terms of rho_sq_rest (the squared ratio over the rims without their own output).
    #[arg(long)]
    pub max_rest_rim_terms: Option<usize>,
    /// Largest exponent per input.
    #[arg(long)]
    pub max_exponent: Option<u8>,
    /// Number of angle zones.
    #[arg(long)]
    pub zones: Option<usize>,
    /// Largest zone angle, degrees.
    #[arg(long)]
    pub max_angle: Option<f64>,
    /// Wavelengths, nm, comma separated.
    #[arg(long, value_delimiter = ',')]
    pub wavelengths: Vec<f64>,
    /// Samples per side of each zone's grid.
    #[arg(long)]
    pub grid: Option<usize>,
    /// Seed of the subsampling.
    #[arg(long)]
    pub seed: Option<u64>,
    /// No progress bars and no report.
    #[arg(long, short)]
    pub quiet: bool,
}

impl FitOptions {
    /// The effective config: file or preset, then flags.
    pub fn resolve(&self, lens_given: bool) -> Result<FitConfig> {
        self.check_wavelength_flags()?;
        let preset = match self.preset.unwrap_or(if lens_given {
            Preset::Reference
        } else {
            Preset::Quick
        }) {
            Preset::Quick => FitConfig::quick_preset(),
            Preset::Reference => FitConfig::default(),
        };
        let mut config = match &self.config {
            Some(path) => FitConfig::load_over(path, &preset)?,
            None => preset,
        };
        if let Some(v) = self.max_terms {
            // A budget asked for on the command line bounds every output.
            config.search.max_terms = v;
            config.search.max_sensor_terms = v;
            config.search.max_rest_rim_terms = v;
        }
        if let Some(v) = self.max_sensor_terms {
            config.search.max_sensor_terms = v;
        }
        if let Some(v) = self.max_rest_rim_terms {
            config.search.max_rest_rim_terms = v;
        }
        if let Some(v) = self.max_exponent {
            config.search.max_exponent = v;
        }
        if let Some(v) = self.zones {
            config.zones.count = v;
        }
        if let Some(v) = self.max_angle {
            config.zones.max_deg = v;
        }
        if !self.wavelengths.is_empty() {
            config.wavelengths_nm = self.wavelengths.clone();
        }
        if let Some(v) = self.grid {
            config.grid = v;
        }
        if let Some(v) = self.seed {
            config.seed = v;
        }
        if let Err(violation) = config.validate() {
            let field = violation.field.split('[').next().unwrap_or_default();
            let flag = match field {
                "search.max_terms" if self.max_terms.is_some() => Some("--max-terms"),
                "search.max_sensor_terms" if self.max_sensor_terms.is_some() => {
                    Some("--max-sensor-terms")
                }
                "search.max_rest_rim_terms" if self.max_rest_rim_terms.is_some() => {
                    Some("--max-rest-rim-terms")
                }
                "search.max_sensor_terms" | "search.max_rest_rim_terms"
                    if self.max_terms.is_some() =>
                {
                    Some("--max-terms")
                }
                "search.max_exponent" if self.max_exponent.is_some() => Some("--max-exponent"),
                "zones.count" if self.zones.is_some() => Some("--zones"),
                "zones.max_deg" if self.max_angle.is_some() => Some("--max-angle"),
                "wavelengths_nm" if !self.wavelengths.is_empty() => Some("--wavelengths"),
                "grid" if self.grid.is_some() => Some("--grid"),
                _ => None,
            };
            let message = format!(
                "{} = {}: {}",
                violation.field,
                echo_value(&violation.value),
                violation.problem
            );
            return match flag {
                Some(flag) => command_line_error(format!("{flag}: {message}")),
                None => Err(anyhow::anyhow!("fit options: {message}")),
            };
        }
        Ok(config)
    }

    /// `--wavelengths`: each value finite and given once (a repeat is a command-line
    /// error, not a table error later).
    fn check_wavelength_flags(&self) -> Result<()> {
        for (index, wavelength) in self.wavelengths.iter().enumerate() {
            if let Some(first) = self.wavelengths[..index]
                .iter()
                .position(|earlier| *earlier as f32 == *wavelength as f32)
            {
                return command_line_error(format!(
                    "--wavelengths: {wavelength} nm is given twice (values {} and {}); give each wavelength once",
                    first + 1,
                    index + 1
                ));
            }
        }
        Ok(())
    }

    /// Progress bars for one lens, or hidden ones when quiet or not on a terminal.
    pub fn progress(&self, lens: &str) -> FitProgress {
        if self.quiet || !std::io::stderr().is_terminal() {
            return FitProgress::hidden();
        }
        let multi = MultiProgress::with_draw_target(ProgressDrawTarget::stderr());
        let ghosts = multi.add(ProgressBar::new(0));
        ghosts.set_style(
            ProgressStyle::with_template(&format!(
                "{lens} {{bar:30}} {{pos}}/{{len}} ghosts  {{msg}}  ETA {{eta}}"
            ))
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        let zones = multi.add(ProgressBar::new(0));
        zones.set_style(
            ProgressStyle::with_template("  zones {bar:30} {pos}/{len}  ETA {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        FitProgress { ghosts, zones }
    }
}

/// Arguments of `flarefit fit`.
#[derive(Debug, Args)]
pub struct FitArguments {
    /// A lens file path or library name, `@position` for a zoom (default: heliar-tronnier, quick preset).
    pub lens: Option<String>,
    /// The table to write (default: `<lens>.fft` in the current directory).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Read training data written by `flarefit dataset` instead of tracing.
    #[arg(long)]
    pub dataset: Option<PathBuf>,
    /// Config and overrides.
    #[command(flatten)]
    pub options: FitOptions,
}

/// The default table file name of a lens: `<name>[-position].fft`.
pub fn default_table_file_name(resolved: &ResolvedLens) -> String {
    table_file_name(&resolved.file.name, resolved.position.as_deref())
}

/// The default table path of a lens: [`default_table_file_name`] in `directory`, refused
/// when the name would leave it (names are validated when read; this holds regardless).
pub fn default_table_path_in(directory: &Path, resolved: &ResolvedLens) -> Result<PathBuf> {
    path_in_directory(directory, &default_table_file_name(resolved)).map_err(anyhow::Error::msg)
}

/// `Err` when the fit would trace more than [`MAX_GHOSTS_PER_FIT`] ghosts.
pub fn check_ghost_count(resolved: &ResolvedLens, config: &FitConfig) -> Result<()> {
    let rule = if config.all_pairs {
        GhostRule::AllPairs
    } else {
        GhostRule::SameSideOfStop
    };
    let ghosts = enumerate_ghosts(&resolved.system, rule).len();
    if ghosts > MAX_GHOSTS_PER_FIT {
        bail!(
            "lens `{}` has {ghosts} ghosts, more than the {MAX_GHOSTS_PER_FIT} one fit may trace",
            resolved.system.name
        );
    }
    Ok(())
}

/// Fits `resolved` with `config` and writes the table and its JSON sidecar atomically, as
/// one unit (`CoefficientTable::save_with_sidecar`).
pub fn fit_and_write(
    resolved: &ResolvedLens,
    config: &FitConfig,
    out: &Path,
    dataset: Option<&Path>,
    options: &FitOptions,
) -> Result<LensFitReport> {
    check_ghost_count(resolved, config)?;
    let progress = options.progress(&resolved.system.name);
    let (table, report) = fit_lens(
        &resolved.file,
        resolved.position.as_deref(),
        &resolved.system,
        config,
        dataset,
        &progress,
    )?;
    let write_start = std::time::Instant::now();
    table.save_with_sidecar(out)?;
    let mut report = report;
    report.phases.write_s = write_start.elapsed().as_secs_f64();
    Ok(report)
}

/// Prints the short report of a fit.
pub fn print_report(
    name: &str,
    out: &Path,
    report: &LensFitReport,
    config: &FitConfig,
    sensor_width_mm: f64,
) -> Result<()> {
    let bytes = std::fs::metadata(out).map(|m| m.len()).unwrap_or(0);
    let ghosts = report.ghosts.len().max(1);
    let pixel_mm = sensor_width_mm / 1920.0;
    let median = report.median_sensor_rmse_mm();
    let worst = report
        .ghosts
        .iter()
        .map(|(_, g)| g.worst_sensor_rmse_mm)
        .fold(0.0, f64::max);
    let flagged = report
        .ghosts
        .iter()
        .fold(FlaggedZoneCounts::default(), |sum, (_, g)| {
            sum.plus(g.flagged_by_cause)
        });
    let terms = report.mean_terms();
    let table_zone_count = report
        .zone_refinement
        .as_ref()
        .map_or(config.zones.count, |grid| grid.angles_deg.len());
    println!(
        "{name}: {} ghosts × {} zones × {} wavelengths in {:.1} s",
        report.ghosts.len(),
        table_zone_count,
        config.wavelengths_nm.len(),
        report.seconds
    );
    println!(
        "  mean terms per output: x_a {:.1}, y_a {:.1}, x_s {:.1}, y_s {:.1}, tau {:.1}, squared rim ratios rho_sq_1 {:.1}, rho_sq_2 {:.1}, rho_sq_3 {:.1}, rho_sq_rest {:.1}",
        terms[0], terms[1], terms[2], terms[3], terms[4], terms[5], terms[6], terms[7], terms[8]
    );
    let larger = report
        .ghosts
        .iter()
        .fold(LargerSetChecks::default(), |sum, (_, g)| {
            sum.plus(g.larger_sensor_sets)
        });
    if larger.kept + larger.refused > 0 {
        println!(
            "  sensor outputs searched past {} terms (up to {}): {} kept the larger set (lower error on held-out grid rays), {} kept {} (the larger set did worse there)",
            config.search.sensor_terms_before_held_out_check,
            config.search.max_sensor_terms,
            larger.kept,
            larger.refused,
            config.search.sensor_terms_before_held_out_check
        );
    }
    println!(
        "  sensor RMSE (valid rays): median {:.2e} mm ({:.3} px at 1920 px across), worst zone {:.2e} mm ({:.2} px)",
        median,
        median / pixel_mm,
        worst,
        worst / pixel_mm
    );
    println!("  {}", flagged.describe());
    if let Some(refinement) = &report.zone_refinement {
        println!("  {}", refinement.summary());
    }
    println!(
        "  phases: {}",
        report.phases.summary(rayon::current_num_threads())
    );
    println!(
        "  wrote {} ({} bytes, {:.1} KB per ghost) and its .json summary",
        out.display(),
        bytes,
        bytes as f64 / ghosts as f64 / 1000.0
    );
    Ok(())
}

/// Runs `flarefit fit`.
pub fn run(arguments: &FitArguments) -> Result<()> {
    let lens = arguments.lens.as_deref().unwrap_or(DEFAULT_LENS);
    let resolved = resolve_lens_argument(lens)?;
    let config = arguments.options.resolve(arguments.lens.is_some())?;
    let most_monomials: usize = (0..flarefit_schemas::coefficient_table::OUTPUT_COUNT)
        .map(|output| config.search.max_terms_of(output))
        .sum();
    if most_monomials > flarefit_runtime::gpu::MAX_GPU_MONOMIALS {
        eprintln!(
            "flarefit: warning: the term budgets allow {most_monomials} distinct monomials per ghost; the GPU runtime holds {} and refuses a ghost with more when the table is uploaded (the CPU evaluator takes any)",
            flarefit_runtime::gpu::MAX_GPU_MONOMIALS
        );
    }
    let out = match &arguments.out {
        Some(out) => out.clone(),
        None => default_table_path_in(Path::new(""), &resolved)?,
    };
    refuse_output_over_inputs(
        "--out",
        &out,
        &fit_inputs(lens, arguments.options.config.as_deref()),
    )?;
    refuse_output_over_inputs(
        "--out",
        &sidecar_path(&out),
        &fit_inputs(lens, arguments.options.config.as_deref()),
    )?;
    let report = fit_and_write(
        &resolved,
        &config,
        &out,
        arguments.dataset.as_deref(),
        &arguments.options,
    )?;
    if !arguments.options.quiet {
        print_report(
            &resolved.system.name,
            &out,
            &report,
            &config,
            resolved.system.sensor_size_mm[0],
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Flags {
        #[command(flatten)]
        options: FitOptions,
    }

    fn budgets(arguments: &[&str]) -> [usize; 3] {
        let flags =
            Flags::try_parse_from(std::iter::once("fit").chain(arguments.iter().copied())).unwrap();
        let search = flags.options.resolve(true).unwrap().search;
        [
            search.max_terms,
            search.max_sensor_terms,
            search.max_rest_rim_terms,
        ]
    }

    #[test]
    fn max_terms_on_the_command_line_bounds_every_output_unless_overridden() {
        assert_eq!(budgets(&[]), [12, 26, 20]);
        assert_eq!(budgets(&["--max-terms", "7"]), [7, 7, 7]);
        assert_eq!(
            budgets(&["--max-terms", "7", "--max-sensor-terms", "9"]),
            [7, 9, 7]
        );
        assert_eq!(budgets(&["--max-rest-rim-terms", "16"]), [12, 26, 16]);
    }
}
