//! `flarefit export TABLE --scene SCENE.toml [--lens LENS] --out ASSET`: the table cut down
//! to what one scene can show (see [`crate::export`]), validated against the scene's
//! budget, with a report printed and written as JSON (`<ASSET>.export.json` unless
//! `--report` names it).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use anyhow::{bail, Result};
use clap::Args;
use flarefit_schemas::coefficient_table::CoefficientTable;
use flarefit_schemas::scene::load_scene_file;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::fit_command::fit_inputs;
use crate::export::{export_asset, ExportOptions};
use crate::fitting::lens_fit::lens_content_hash;
use crate::lens_argument::resolve_lens_argument;
use crate::output_guard::refuse_output_over_inputs;

/// Arguments of `flarefit export`.
#[derive(Debug, Args)]
pub struct ExportArguments {
    /// The coefficient table to export from.
    pub table: PathBuf,
    /// The scene file (TOML; see `schemas/src/scene/mod.rs`).
    #[arg(long)]
    pub scene: PathBuf,
    /// The lens the table was fitted for (path or library name, `@position`): ghost
    /// energies are traced to confirm, terms are refitted and the budget is checked
    /// against the exact tracer. Without it the full table is the reference.
    #[arg(long)]
    pub lens: Option<String>,
    /// The asset to write.
    #[arg(long)]
    pub out: PathBuf,
    /// The JSON report (default: `<out>.export.json`).
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Rays per side of the reference grid per zone and wavelength.
    #[arg(long, default_value_t = 16)]
    pub reference_grid: usize,
    /// Jittered rays per side per ghost, angle and wavelength of the budget check.
    #[arg(long, default_value_t = 12)]
    pub validation_grid: usize,
    /// Seed of the budget check's jitter.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// No progress bar and no printed report.
    #[arg(long, short)]
    pub quiet: bool,
}

/// The default report path of an asset: `<asset>.export.json` (appended).
pub fn default_report_path(asset: &Path) -> PathBuf {
    let mut name = asset.as_os_str().to_owned();
    name.push(".export.json");
    PathBuf::from(name)
}

/// Runs `flarefit export`.
pub fn run(arguments: &ExportArguments) -> Result<()> {
    for (name, value) in [
        ("--reference-grid", arguments.reference_grid),
        ("--validation-grid", arguments.validation_grid),
    ] {
        if !(2..=256).contains(&value) {
            bail!("{name} = {value}: must be 2 to 256");
        }
    }
    let report_path = arguments
        .report
        .clone()
        .unwrap_or_else(|| default_report_path(&arguments.out));
    let mut inputs: Vec<(&str, &Path)> = vec![
        ("table", arguments.table.as_path()),
        ("scene file", arguments.scene.as_path()),
    ];
    if let Some(lens) = &arguments.lens {
        inputs.extend(fit_inputs(lens, None));
    }
    refuse_output_over_inputs("--out", &arguments.out, &inputs)?;
    inputs.push(("asset", arguments.out.as_path()));
    refuse_output_over_inputs("--report", &report_path, &inputs)?;
    let table = CoefficientTable::load(&arguments.table)?;
    let scene = load_scene_file(&arguments.scene)?;
    let resolved = match &arguments.lens {
        Some(text) => {
            let resolved = resolve_lens_argument(text)?;
            let hash = lens_content_hash(&resolved.file, resolved.position.as_deref());
            if hash != table.header.lens_hash {
                bail!(
                    "lens `{text}` is not the lens table {} was fitted for ({}{}): the lens hashes differ",
                    arguments.table.display(),
                    table.header.lens_name,
                    table
                        .header
                        .lens_position
                        .as_deref()
                        .map_or(String::new(), |p| format!("@{p}"))
                );
            }
            Some(resolved)
        }
        None => None,
    };
    let options = ExportOptions {
        reference_samples_per_axis: arguments.reference_grid,
        validation_samples_per_axis: arguments.validation_grid,
        seed: arguments.seed,
        ..ExportOptions::default()
    };
    let progress = if arguments.quiet || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
        bar.set_style(
            ProgressStyle::with_template("export {spinner} {pos} ghosts cut  {elapsed}")
                .unwrap_or_else(|_| ProgressStyle::default_spinner()),
        );
        bar
    };
    let tick = || progress.inc(1);
    let (asset, report) = export_asset(
        &table,
        &scene,
        resolved.as_ref().map(|r| &r.system),
        &options,
        &tick,
    )?;
    progress.finish_and_clear();
    asset.save(&arguments.out)?;
    report.write_json(&report_path)?;
    if !arguments.quiet {
        for line in report.summary_lines() {
            println!("{line}");
        }
        println!(
            "  wrote {} and the report {}",
            arguments.out.display(),
            report_path.display()
        );
    }
    Ok(())
}
