//! `flarefit batch LENS... --out-dir DIR`: fits many lenses (each zoom position is a lens).
//! Resumable: a table whose header matches the lens and config hashes is skipped, and its
//! JSON sidecar is rewritten from it when missing or stale (a table and its sidecar are one
//! unit). Tables are named `<lens name>[-position].fft` inside `--out-dir`, never outside
//! it. A lens that fails is reported, the rest go on, and the command fails at the end.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::Args;
use flarefit_schemas::codec::content_hash;
use flarefit_schemas::coefficient_table::CoefficientTable;
use flarefit_schemas::error_text::escape_control_characters;

use super::fit_command::{default_table_path_in, fit_and_write, fit_inputs, FitOptions};
use crate::fitting::lens_fit::lens_content_hash;
use crate::lens_argument::{resolve_lens_argument, resolve_lens_argument_quietly};
use crate::output_guard::refuse_output_over_inputs;
use flarefit_schemas::coefficient_table::{sidecar_path, SidecarState};

/// Arguments of `flarefit batch`.
#[derive(Debug, Args)]
pub struct BatchArguments {
    /// Lens files or library names; a zoom without `@position` means every position.
    #[arg(required = true)]
    pub lenses: Vec<String>,
    /// Where the tables go (created if missing).
    #[arg(long)]
    pub out_dir: PathBuf,
    /// Config and overrides (as for `fit`).
    #[command(flatten)]
    pub options: FitOptions,
}

/// Every lens the arguments name, zooms expanded to their positions. A name that does not
/// resolve is kept as it is, so that the batch reports it in turn and goes on.
fn expand_lenses(names: &[String]) -> Vec<String> {
    let mut out = Vec::new();
    for name in names {
        let positions = if name.contains('@') {
            Vec::new()
        } else {
            resolve_lens_argument_quietly(name)
                .map(|resolved| {
                    resolved
                        .file
                        .position_names()
                        .iter()
                        .map(|p| format!("{name}@{p}"))
                        .collect()
                })
                .unwrap_or_default()
        };
        if positions.is_empty() {
            out.push(name.clone());
        } else {
            out.extend(positions);
        }
    }
    out
}

/// Runs the batch.
pub fn run(arguments: &BatchArguments) -> Result<()> {
    let config = arguments.options.resolve(true)?;
    let config_hash = content_hash(config.to_toml_string().as_bytes());
    std::fs::create_dir_all(&arguments.out_dir)
        .with_context(|| format!("creating {}", arguments.out_dir.display()))?;
    let mut failures = Vec::new();
    let (mut fitted, mut skipped) = (0, 0);
    for lens in expand_lenses(&arguments.lenses) {
        let outcome = (|| -> Result<bool> {
            let resolved = resolve_lens_argument(&lens)?;
            let out = default_table_path_in(&arguments.out_dir, &resolved)?;
            let inputs = fit_inputs(&lens, arguments.options.config.as_deref());
            refuse_output_over_inputs("table", &out, &inputs)?;
            refuse_output_over_inputs("sidecar", &sidecar_path(&out), &inputs)?;
            let lens_hash = lens_content_hash(&resolved.file, resolved.position.as_deref());
            if let Ok(existing) = CoefficientTable::load(&out) {
                if existing.header.lens_hash == lens_hash
                    && existing.header.fit_config_hash == config_hash
                {
                    let state = existing.refresh_sidecar(&out)?;
                    if state != SidecarState::UpToDate && !arguments.options.quiet {
                        println!(
                            "{lens}: sidecar {} was {}; rewritten from the table",
                            sidecar_path(&out).display(),
                            if state == SidecarState::WasMissing {
                                "missing"
                            } else {
                                "stale"
                            }
                        );
                    }
                    return Ok(false);
                }
            }
            let report = fit_and_write(&resolved, &config, &out, None, &arguments.options)?;
            if !arguments.options.quiet {
                println!(
                    "{lens}: {} ghosts in {:.1} s -> {}",
                    report.ghosts.len(),
                    report.seconds,
                    out.display()
                );
            }
            Ok(true)
        })();
        match outcome {
            Ok(true) => fitted += 1,
            Ok(false) => {
                skipped += 1;
                if !arguments.options.quiet {
                    println!("{lens}: up to date, skipped");
                }
            }
            Err(error) => {
                let message = escape_control_characters(&format!("{lens}: {error:#}"));
                eprintln!("flarefit: {message}");
                failures.push(lens);
            }
        }
    }
    if !arguments.options.quiet {
        println!(
            "batch: {fitted} fitted, {skipped} up to date, {} failed",
            failures.len()
        );
    }
    if !failures.is_empty() {
        bail!(
            "{} of the lenses failed: {}",
            failures.len(),
            failures.join(", ")
        );
    }
    Ok(())
}
