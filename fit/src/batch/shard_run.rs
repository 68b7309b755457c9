//! Running one shard of a batch: write the manifest (every shard writes the same bytes),
//! fit the items the partition gives this shard that are not finished yet, record each
//! failure in its log, then merge every ghost-range table whose parts are all finished.
//! All files go through the atomic writes, so shards running at once, a killed shard and
//! its rerun all leave whole files; a rerun skips what is finished.

use std::path::Path;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use flarefit_schemas::atomic_write::remove_orphaned_temporaries;
use flarefit_schemas::batch_manifest::{batch_manifest_path, BatchManifestItem};
use flarefit_schemas::coefficient_table::{sidecar_path, SidecarState};
use flarefit_schemas::fit_config::FitConfig;
use flarefit_schemas::input_limits::MAX_GHOSTS_PER_FIT;

use super::balanced_partition::partition_by_cost;
use super::ghost_range_merge::{merge_ghost_ranges, split_tables, MergeOutcome};
use super::item_files::{finished_part, finished_table, part_path, table_path, PARTS_FOLDER};
use super::item_log::{remove_failure_log, write_failure_log};
use super::shard_selection::ShardSelection;
use super::work_items::BatchPlan;
use crate::fitting::{fit_lens_ghost_range, FitProgress};
use crate::lens_argument::ResolvedLens;
use crate::output_guard::{fit_inputs, refuse_output_over_inputs};
use crate::training::TrainingTracer;

/// What happened to one item.
#[derive(Debug, Clone, PartialEq)]
pub enum ItemOutcome {
    /// Fitted and written.
    Fitted {
        /// Ghosts fitted.
        ghosts: usize,
        /// Wall time, seconds.
        seconds: f64,
    },
    /// Already finished; for a whole-lens table, the state its sidecar was in (rewritten
    /// when missing or stale).
    UpToDate(Option<SidecarState>),
    /// Failed: the error (also in the item's log).
    Failed(String),
}

/// Everything a shard did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ShardSummary {
    /// Items fitted.
    pub fitted: usize,
    /// Items already finished.
    pub up_to_date: usize,
    /// Items (their lens as named, and the ghost range) that failed.
    pub failed: Vec<String>,
    /// Ghost-range tables this shard merged, or found merged, or could not merge.
    pub merges: Vec<(String, Result<MergeOutcome, String>)>,
}

/// The files and settings of a shard run.
pub struct ShardRun<'a> {
    /// The batch.
    pub plan: &'a BatchPlan,
    /// This process's shard.
    pub shard: ShardSelection,
    /// The shared output directory.
    pub out_dir: &'a Path,
    /// The fit config.
    pub config: &'a FitConfig,
    /// The config file, when one was given (never overwritten).
    pub config_file: Option<&'a Path>,
}

/// The items of `plan` that `shard` runs, as indices into the manifest, in manifest order.
pub fn shard_items(plan: &BatchPlan, shard: ShardSelection) -> Vec<usize> {
    let costs: Vec<u64> = plan
        .manifest
        .items
        .iter()
        .map(|item| item.estimated_cost)
        .collect();
    partition_by_cost(&costs, shard.count)
        .into_iter()
        .enumerate()
        .filter(|&(_, owner)| owner == shard.index)
        .map(|(index, _)| index)
        .collect()
}

/// A short name of an item for messages: its lens as named, and its ghost range.
pub fn item_label(item: &BatchManifestItem) -> String {
    match item.ghosts {
        Some([start, end]) => format!("{} ghosts {start}..{end}", item.lens),
        None => item.lens.clone(),
    }
}

impl ShardRun<'_> {
    /// Runs the shard; `progress` makes the progress bars of a lens, `on_item` hears each
    /// item's outcome as it happens. `Err` only when the output directory or the manifest
    /// cannot be written; item failures are in the summary.
    pub fn run(
        &self,
        progress: &dyn Fn(&str) -> FitProgress,
        on_item: &mut dyn FnMut(&BatchManifestItem, &ItemOutcome),
    ) -> Result<ShardSummary> {
        std::fs::create_dir_all(self.out_dir)
            .with_context(|| format!("creating {}", self.out_dir.display()))?;
        self.plan.manifest.save_shared_in(self.out_dir)?;
        remove_orphans_of(&batch_manifest_path(self.out_dir));
        let mut summary = ShardSummary::default();
        for index in shard_items(self.plan, self.shard) {
            let item = &self.plan.manifest.items[index];
            self.remove_item_orphans(item);
            let outcome = match self.run_item(index, progress) {
                Ok(outcome) => {
                    remove_failure_log(self.out_dir, item)?;
                    outcome
                }
                Err(error) => {
                    let message = format!("{error:#}");
                    write_failure_log(self.out_dir, item, self.shard, &message)?;
                    ItemOutcome::Failed(message)
                }
            };
            match outcome {
                ItemOutcome::Fitted { .. } => summary.fitted += 1,
                ItemOutcome::UpToDate(_) => summary.up_to_date += 1,
                ItemOutcome::Failed(_) => summary.failed.push(item_label(item)),
            }
            on_item(item, &outcome);
        }
        for table in split_tables(&self.plan.manifest) {
            match merge_ghost_ranges(self.out_dir, &self.plan.manifest, &table) {
                Ok(MergeOutcome::Incomplete(_)) => {}
                Ok(outcome) => summary.merges.push((table, Ok(outcome))),
                Err(error) => summary.merges.push((table, Err(format!("{error:#}")))),
            }
        }
        Ok(summary)
    }

    /// Removes the temporaries a killed write of the item's files left (its table, sidecar
    /// and part), which a rerun that finds the item finished would otherwise never replace.
    fn remove_item_orphans(&self, item: &BatchManifestItem) {
        if let Ok(Some(table)) = table_path(self.out_dir, item) {
            remove_orphans_of(&table);
            remove_orphans_of(&sidecar_path(&table));
        }
        if item.ghosts.is_some() && self.out_dir.join(PARTS_FOLDER).is_dir() {
            if let Ok(part) = part_path(self.out_dir, item) {
                remove_orphans_of(&part);
            }
        }
    }

    /// Fits item `index` unless it is finished.
    fn run_item(
        &self,
        index: usize,
        progress: &dyn Fn(&str) -> FitProgress,
    ) -> Result<ItemOutcome> {
        let item = &self.plan.manifest.items[index];
        let Some(resolved) = self.plan.lens_of(index) else {
            bail!(
                "{}",
                item.problem
                    .as_deref()
                    .unwrap_or("the lens did not resolve")
            );
        };
        if item.ghost_count > MAX_GHOSTS_PER_FIT {
            bail!(
                "lens `{}` has {} ghosts, more than the {MAX_GHOSTS_PER_FIT} one fit may trace",
                resolved.system.name,
                item.ghost_count
            );
        }
        let config_hash = &self.plan.manifest.fit_config_hash_sha256;
        let Some(table) = table_path(self.out_dir, item)? else {
            bail!("the item names no table");
        };
        let inputs = fit_inputs(&item.lens, self.config_file);
        refuse_output_over_inputs("table", &table, &inputs)?;
        refuse_output_over_inputs("sidecar", &sidecar_path(&table), &inputs)?;
        if let Some(existing) = finished_table(&table, item, config_hash) {
            let state = match item.ghosts {
                Some(_) => None,
                None => Some(existing.refresh_sidecar(&table)?),
            };
            return Ok(ItemOutcome::UpToDate(state));
        }
        let range = match item.ghosts {
            Some([start, end]) => {
                let part = part_path(self.out_dir, item)?;
                refuse_output_over_inputs("part", &part, &inputs)?;
                if finished_part(&part, item, config_hash).is_some() {
                    return Ok(ItemOutcome::UpToDate(None));
                }
                std::fs::create_dir_all(self.out_dir.join(PARTS_FOLDER)).with_context(|| {
                    format!("creating {}", self.out_dir.join(PARTS_FOLDER).display())
                })?;
                start..end
            }
            None => 0..item.ghost_count,
        };
        let start = Instant::now();
        let fitted = self.fit(resolved, range, progress)?;
        match item.ghosts {
            Some(_) => fitted.save(part_path(self.out_dir, item)?)?,
            None => {
                fitted.save_with_sidecar(&table)?;
            }
        }
        Ok(ItemOutcome::Fitted {
            ghosts: fitted.ghosts.len(),
            seconds: start.elapsed().as_secs_f64(),
        })
    }

    /// The table of ghosts `range` of `resolved`.
    fn fit(
        &self,
        resolved: &ResolvedLens,
        range: std::ops::Range<usize>,
        progress: &dyn Fn(&str) -> FitProgress,
    ) -> Result<flarefit_schemas::coefficient_table::CoefficientTable> {
        let (table, _) = fit_lens_ghost_range(
            &resolved.file,
            resolved.position.as_deref(),
            &resolved.system,
            self.config,
            None,
            range,
            &progress(&resolved.system.name),
            TrainingTracer::fastest(),
        )?;
        Ok(table)
    }
}

/// Best effort: a clean-up that fails must not stop the batch (the next write of the same
/// file tries again).
fn remove_orphans_of(path: &Path) {
    let _ = remove_orphaned_temporaries(path);
}
