//! `flarefit batch status DIR`: every item of the batch's manifest as done, missing or
//! failed, read from the files alone (no lens is resolved, nothing is fitted or written).
//!
//! - done: the item's table (or, for a ghost range, its part or the merged table) is there
//!   and holds the manifest's lens and config;
//! - failed: not done, and its failure log says why (or its lens did not resolve);
//! - missing: neither (not run yet, still running, killed, or a stale table).

use std::path::Path;

use anyhow::Result;
use flarefit_schemas::batch_manifest::{BatchManifest, BatchManifestItem};

use super::balanced_partition::partition_by_cost;
use super::ghost_range_merge::{parts_of, split_tables};
use super::item_files::{finished_part, finished_table, part_path, table_path};
use super::item_log::failure_reason;

/// The state of one item.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ItemState {
    /// Finished.
    Done,
    /// Not finished and no recorded failure: what is there instead.
    Missing(String),
    /// Not finished: why it failed.
    Failed(String),
}

/// One item's state, with the shard that runs it when the shard count is known.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ItemStatus {
    /// The item's id.
    pub id: String,
    /// Its lens as named.
    pub lens: String,
    /// Its state.
    pub state: ItemState,
    /// Its shard under `--shards N` (the batch's partition), when N was given.
    pub shard: Option<usize>,
}

/// The state of a whole batch.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BatchStatus {
    /// Every item, in manifest order.
    pub items: Vec<ItemStatus>,
    /// Tables fitted in ghost ranges whose parts are all done but which are not merged yet.
    pub merges_pending: Vec<String>,
}

impl BatchStatus {
    /// Items done, missing and failed.
    pub fn counts(&self) -> [usize; 3] {
        let mut counts = [0; 3];
        for item in &self.items {
            counts[match item.state {
                ItemState::Done => 0,
                ItemState::Missing(_) => 1,
                ItemState::Failed(_) => 2,
            }] += 1;
        }
        counts
    }
}

/// The status of the batch in `out_dir` (its manifest must be there); `shard_count` assigns
/// each item its shard as `flarefit batch --shards N` would.
pub fn batch_status(out_dir: &Path, shard_count: Option<usize>) -> Result<BatchStatus> {
    let manifest = BatchManifest::load_from(out_dir)?;
    let owners = shard_count.map(|count| {
        let costs: Vec<u64> = manifest.items.iter().map(|i| i.estimated_cost).collect();
        partition_by_cost(&costs, count)
    });
    let mut items = Vec::with_capacity(manifest.items.len());
    for (index, item) in manifest.items.iter().enumerate() {
        items.push(ItemStatus {
            id: item.id.clone(),
            lens: item.lens.clone(),
            state: item_state(out_dir, &manifest, item)?,
            shard: owners.as_ref().map(|owners| owners[index]),
        });
    }
    let mut merges_pending = Vec::new();
    for table in split_tables(&manifest) {
        let parts = parts_of(&manifest, &table);
        let whole_done = match parts.first() {
            Some(first) => table_path(out_dir, first)?
                .and_then(|path| finished_table(&path, first, &manifest.fit_config_hash_sha256))
                .is_some(),
            None => true,
        };
        let parts_done = parts.iter().all(|part| {
            part_path(out_dir, part)
                .ok()
                .and_then(|path| finished_part(&path, part, &manifest.fit_config_hash_sha256))
                .is_some()
        });
        if parts_done && !whole_done {
            merges_pending.push(table);
        }
    }
    Ok(BatchStatus {
        items,
        merges_pending,
    })
}

/// The state of one item.
fn item_state(
    out_dir: &Path,
    manifest: &BatchManifest,
    item: &BatchManifestItem,
) -> Result<ItemState> {
    if let Some(problem) = &item.problem {
        return Ok(ItemState::Failed(format!("lens not resolved: {problem}")));
    }
    let config_hash = &manifest.fit_config_hash_sha256;
    let Some(table) = table_path(out_dir, item)? else {
        return Ok(ItemState::Failed("the item names no table".to_string()));
    };
    if finished_table(&table, item, config_hash).is_some() {
        return Ok(ItemState::Done);
    }
    let (path, what) = if item.ghosts.is_some() {
        let part = part_path(out_dir, item)?;
        if finished_part(&part, item, config_hash).is_some() {
            return Ok(ItemState::Done);
        }
        (part, "part")
    } else {
        (table, "table")
    };
    if let Some(reason) = failure_reason(out_dir, item) {
        return Ok(ItemState::Failed(reason));
    }
    Ok(ItemState::Missing(if path.exists() {
        format!("{what} {} is stale or damaged", path.display())
    } else {
        format!("no {what} {}", path.display())
    }))
}
