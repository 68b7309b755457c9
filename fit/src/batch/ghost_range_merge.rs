//! Assembling one lens's table from the partial tables of its ghost ranges. A part holds
//! ghosts `[A, B)` of the lens's ghost list under the whole lens's header, and each ghost's
//! fit depends on that ghost alone, so the parts' ghosts concatenated in range order are
//! the ghosts of an unsharded fit, and the merged table has its bytes.

use std::path::Path;

use anyhow::{bail, Result};
use flarefit_schemas::batch_manifest::{BatchManifest, BatchManifestItem};
use flarefit_schemas::coefficient_table::SidecarState;

use super::item_files::{finished_part, finished_table, part_path, table_path};

/// What [`merge_ghost_ranges`] did for one table.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MergeOutcome {
    /// The table was assembled from this many parts and written with its sidecar.
    Merged {
        /// Parts read.
        parts: usize,
        /// Ghosts in the table.
        ghosts: usize,
    },
    /// The table was already there and finished; its sidecar was in this state (and
    /// rewritten when missing or stale).
    UpToDate(SidecarState),
    /// Another shard merged the same table at the same time (this write failed, the table
    /// is there and finished).
    MergedByAnother,
    /// Some parts are not finished yet: their item ids.
    Incomplete(Vec<String>),
}

/// The tables of `manifest` that are fitted in ghost ranges, in manifest order.
pub fn split_tables(manifest: &BatchManifest) -> Vec<String> {
    let mut tables: Vec<String> = Vec::new();
    for item in &manifest.items {
        if let (Some(table), Some(_)) = (&item.table, item.ghosts) {
            if !tables.contains(table) {
                tables.push(table.clone());
            }
        }
    }
    tables
}

/// The ghost-range items of `table`, sorted by range.
pub fn parts_of<'a>(manifest: &'a BatchManifest, table: &str) -> Vec<&'a BatchManifestItem> {
    let mut parts: Vec<&BatchManifestItem> = manifest
        .items
        .iter()
        .filter(|item| item.table.as_deref() == Some(table) && item.ghosts.is_some())
        .collect();
    parts.sort_by_key(|item| item.ghosts);
    parts
}

/// Merges the parts of `table` (a table of `manifest`) in `out_dir` into the table, unless
/// it is already finished or a part is missing. `Err` when the parts do not cover the lens's
/// ghosts exactly once or do not belong together (another header).
pub fn merge_ghost_ranges(
    out_dir: &Path,
    manifest: &BatchManifest,
    table: &str,
) -> Result<MergeOutcome> {
    let parts = parts_of(manifest, table);
    let Some(first) = parts.first() else {
        bail!("table `{table}` has no ghost ranges in the batch manifest");
    };
    let config_hash = &manifest.fit_config_hash_sha256;
    let Some(out) = table_path(out_dir, first)? else {
        bail!("table `{table}` has no lens");
    };
    let mut next = 0;
    for part in &parts {
        let [start, end] = part.ghosts.unwrap_or_default();
        if start != next || part.ghost_count != first.ghost_count {
            bail!(
                "table `{table}`: the ghost ranges of the manifest do not cover its {} ghosts in order (item `{}` starts at {start}, expected {next})",
                first.ghost_count,
                part.id
            );
        }
        next = end;
    }
    if next != first.ghost_count {
        bail!(
            "table `{table}`: the ghost ranges end at {next}, but the lens has {} ghosts",
            first.ghost_count
        );
    }
    if let Some(existing) = finished_table(&out, first, config_hash) {
        return Ok(MergeOutcome::UpToDate(existing.refresh_sidecar(&out)?));
    }
    let mut missing = Vec::new();
    let mut loaded = Vec::with_capacity(parts.len());
    for part in &parts {
        match finished_part(&part_path(out_dir, part)?, part, config_hash) {
            Some(table) => loaded.push(table),
            None => missing.push(part.id.clone()),
        }
    }
    if !missing.is_empty() {
        return Ok(MergeOutcome::Incomplete(missing));
    }
    let mut pieces = loaded.into_iter();
    let Some(mut merged) = pieces.next() else {
        bail!("table `{table}` has no parts");
    };
    for (index, piece) in pieces.enumerate() {
        if piece.header != merged.header {
            bail!(
                "part `{}` has another table header than part `{}` (another lens or config); refit it",
                parts[index + 1].id,
                first.id
            );
        }
        merged.ghosts.extend(piece.ghosts);
    }
    merged.validate(&out.display().to_string())?;
    if let Err(error) = merged.save_with_sidecar(&out) {
        // Shards finishing together may merge the same table at once, and on a shared file
        // system one node's orphan clean-up can remove another's temporary (see
        // `atomic_write`): the bytes are the same, so a finished table is success.
        if finished_table(&out, first, config_hash).is_some() {
            return Ok(MergeOutcome::MergedByAnother);
        }
        return Err(error.into());
    }
    Ok(MergeOutcome::Merged {
        parts: parts.len(),
        ghosts: merged.ghosts.len(),
    })
}
