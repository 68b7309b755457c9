//! `flarefit batch LENS... --out-dir DIR [--shard I/N | --shards N] [--ghost-chunk K]`:
//! fits many lenses (each zoom position is a lens), as one process or as one shard of
//! many; `flarefit batch status DIR` and `flarefit batch merge DIR`. The work is in
//! [`crate::batch`]; this module parses the arguments and prints.
//!
//! Resumable: a table whose header matches the lens and config hashes is skipped, and its
//! JSON sidecar is rewritten from it when missing or stale (a table and its sidecar are one
//! unit). Tables are named `<lens name>[-position].fft` inside `--out-dir`, never outside
//! it. A lens that fails is reported (and its log written), the rest go on, and the command
//! fails at the end.

use std::path::PathBuf;

use anyhow::{bail, Result};
use clap::{Args, Subcommand};
use flarefit_schemas::coefficient_table::{sidecar_path, SidecarState};
use flarefit_schemas::error_text::escape_control_characters;

use super::fit_command::FitOptions;
use crate::batch::ghost_range_merge::{merge_ghost_ranges, split_tables, MergeOutcome};
use crate::batch::item_status::{batch_status, ItemState};
use crate::batch::shard_run::{item_label, ItemOutcome, ShardRun};
use crate::batch::shard_selection::{select_shard, ShardSelection};
use crate::batch::work_items::plan_batch;
use crate::cli::command_line_error;
use flarefit_schemas::batch_manifest::BatchManifest;

/// Arguments of `flarefit batch`.
#[derive(Debug, Args)]
pub struct BatchArguments {
    /// `status` or `merge` of a batch's output directory (none: run the batch).
    #[command(subcommand)]
    pub command: Option<BatchCommand>,
    /// Lens files or library names; a zoom without `@position` means every position.
    #[arg(required = true)]
    pub lenses: Vec<String>,
    /// Where the tables go (created if missing); every shard writes into the same one.
    #[arg(long, required = true)]
    pub out_dir: Option<PathBuf>,
    /// Run shard I of N (from 0): the items the cost-balanced partition gives it.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// The number of shards, with the index from JOB_COMPLETION_INDEX (Kubernetes) or
    /// SLURM_ARRAY_TASK_ID (Slurm, then the task id itself is the index).
    #[arg(long, value_name = "N")]
    pub shards: Option<usize>,
    /// Split every lens with more than K ghosts into ghost ranges of at most K, fitted as
    /// separate items into `DIR/parts/` and merged into one table.
    #[arg(long, value_name = "K")]
    pub ghost_chunk: Option<usize>,
    /// Config and overrides (as for `fit`).
    #[command(flatten)]
    pub options: FitOptions,
}

/// `flarefit batch status|merge`.
#[derive(Debug, Subcommand)]
pub enum BatchCommand {
    /// Which items of the batch in DIR are done, missing or failed (and why).
    Status {
        /// The batch's output directory.
        out_dir: PathBuf,
        /// Also name each item's shard under this shard count.
        #[arg(long, value_name = "N")]
        shards: Option<usize>,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Assemble the tables fitted in ghost ranges (`--ghost-chunk`) from their parts.
    Merge {
        /// The batch's output directory.
        out_dir: PathBuf,
    },
}

/// Runs `flarefit batch`.
pub fn run(arguments: &BatchArguments) -> Result<()> {
    match &arguments.command {
        Some(BatchCommand::Status {
            out_dir,
            shards,
            json,
        }) => return run_status(out_dir, *shards, *json),
        Some(BatchCommand::Merge { out_dir }) => return run_merge(out_dir),
        None => {}
    }
    let Some(out_dir) = &arguments.out_dir else {
        return command_line_error("--out-dir DIR is required");
    };
    if arguments.ghost_chunk == Some(0) {
        return command_line_error("--ghost-chunk 0: a ghost range holds at least 1 ghost");
    }
    let environment = |name: &str| std::env::var_os(name).map(|v| v.to_string_lossy().into_owned());
    let shard = match select_shard(arguments.shard.as_deref(), arguments.shards, &environment) {
        Ok(shard) => shard,
        Err(message) => return command_line_error(message),
    };
    let options = &arguments.options;
    let config = options.resolve(true)?;
    let plan = plan_batch(&arguments.lenses, &config, arguments.ghost_chunk);
    let run = ShardRun {
        plan: &plan,
        shard,
        out_dir,
        config: &config,
        config_file: options.config.as_deref(),
    };
    let quiet = options.quiet;
    let progress = |lens: &str| options.progress(lens);
    let mut print_item = |item: &flarefit_schemas::batch_manifest::BatchManifestItem,
                          outcome: &ItemOutcome| {
        let label = item_label(item);
        match outcome {
            ItemOutcome::Fitted { ghosts, seconds } if !quiet => {
                let written = match item.ghosts {
                    Some(_) => format!("part {}", item.id),
                    None => out_dir
                        .join(item.table.as_deref().unwrap_or_default())
                        .display()
                        .to_string(),
                };
                println!("{label}: {ghosts} ghosts in {seconds:.1} s -> {written}");
            }
            ItemOutcome::UpToDate(state) if !quiet => {
                if let Some(state @ (SidecarState::WasMissing | SidecarState::WasStale)) = state {
                    let table = out_dir.join(item.table.as_deref().unwrap_or_default());
                    println!(
                        "{label}: sidecar {} was {}; rewritten from the table",
                        sidecar_path(&table).display(),
                        if *state == SidecarState::WasMissing {
                            "missing"
                        } else {
                            "stale"
                        }
                    );
                }
                println!("{label}: up to date, skipped");
            }
            ItemOutcome::Failed(error) => {
                let message = escape_control_characters(&format!("{label}: {error}"));
                eprintln!("flarefit: {message}");
            }
            _ => {}
        }
    };
    let summary = run.run(&progress, &mut print_item)?;
    let mut merge_failures = Vec::new();
    for (table, outcome) in &summary.merges {
        match outcome {
            Ok(MergeOutcome::Merged { parts, ghosts }) if !quiet => {
                println!("{table}: merged {parts} ghost ranges ({ghosts} ghosts)")
            }
            Ok(_) => {}
            Err(error) => {
                eprintln!(
                    "flarefit: {}",
                    escape_control_characters(&format!("merging {table}: {error}"))
                );
                merge_failures.push(table.clone());
            }
        }
    }
    if !quiet {
        let of_shard = if shard == ShardSelection::WHOLE_BATCH {
            String::new()
        } else {
            format!(
                " (shard {shard}, {} items of {})",
                summary.fitted + summary.up_to_date + summary.failed.len(),
                plan.manifest.items.len()
            )
        };
        println!(
            "batch{of_shard}: {} fitted, {} up to date, {} failed",
            summary.fitted,
            summary.up_to_date,
            summary.failed.len()
        );
    }
    if !summary.failed.is_empty() {
        bail!(
            "{} of the lenses failed: {}",
            summary.failed.len(),
            summary.failed.join(", ")
        );
    }
    if !merge_failures.is_empty() {
        bail!("merging failed for {}", merge_failures.join(", "));
    }
    Ok(())
}

/// `flarefit batch status DIR`.
fn run_status(out_dir: &std::path::Path, shards: Option<usize>, json: bool) -> Result<()> {
    if shards == Some(0) {
        return command_line_error("--shards 0: the number of shards must be at least 1");
    }
    let status = batch_status(out_dir, shards)?;
    let [done, missing, failed] = status.counts();
    if json {
        let items: Vec<serde_json::Value> = status
            .items
            .iter()
            .map(|item| {
                let (state, detail) = match &item.state {
                    ItemState::Done => ("done", None),
                    ItemState::Missing(note) => ("missing", Some(note.clone())),
                    ItemState::Failed(reason) => ("failed", Some(reason.clone())),
                };
                serde_json::json!({
                    "id": item.id,
                    "lens": item.lens,
                    "state": state,
                    "detail": detail,
                    "shard": item.shard,
                })
            })
            .collect();
        let value = serde_json::json!({
            "items": items,
            "counts": { "done": done, "missing": missing, "failed": failed },
            "merges_pending": status.merges_pending,
        });
        println!("{}", serde_json::to_string_pretty(&value)?);
        return Ok(());
    }
    for item in &status.items {
        let shard = item
            .shard
            .map(|s| format!(" [shard {s}]"))
            .unwrap_or_default();
        let line = match &item.state {
            ItemState::Done => format!("done     {}{shard}", item.id),
            ItemState::Missing(note) => format!("missing  {}{shard}: {note}", item.id),
            ItemState::Failed(reason) => format!("failed   {}{shard}: {reason}", item.id),
        };
        println!("{}", escape_control_characters(&line));
    }
    for table in &status.merges_pending {
        println!("merge    {table}: every ghost range is done; run `flarefit batch merge`");
    }
    println!(
        "status: {} items: {done} done, {missing} missing, {failed} failed; {} tables to merge",
        status.items.len(),
        status.merges_pending.len()
    );
    Ok(())
}

/// `flarefit batch merge DIR`.
fn run_merge(out_dir: &std::path::Path) -> Result<()> {
    let manifest = BatchManifest::load_from(out_dir)?;
    let mut incomplete = Vec::new();
    for table in split_tables(&manifest) {
        match merge_ghost_ranges(out_dir, &manifest, &table)? {
            MergeOutcome::Merged { parts, ghosts } => {
                println!("{table}: merged {parts} ghost ranges ({ghosts} ghosts)")
            }
            MergeOutcome::UpToDate(_) | MergeOutcome::MergedByAnother => {
                println!("{table}: up to date")
            }
            MergeOutcome::Incomplete(missing) => {
                incomplete.push(format!("{table} (missing {})", missing.join(", ")))
            }
        }
    }
    if !incomplete.is_empty() {
        bail!(
            "{} tables cannot be merged yet: {}",
            incomplete.len(),
            incomplete.join("; ")
        );
    }
    Ok(())
}
