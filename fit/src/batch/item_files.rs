//! Where a work item's files go inside the batch's output directory, and whether a table
//! or part already there is the finished result of the item:
//!
//! - `DIR/<table>` (and its `.json` sidecar): the table of a lens;
//! - `DIR/parts/<id>.fft`: the partial table of a ghost range (no sidecar);
//! - `DIR/logs/<id>.log`: why the item last failed (absent once it succeeds).

use std::path::{Path, PathBuf};

use anyhow::Result;
use flarefit_schemas::batch_manifest::BatchManifestItem;
use flarefit_schemas::codec::hash_to_hex;
use flarefit_schemas::coefficient_table::{CoefficientTable, TABLE_FILE_EXTENSION};
use flarefit_schemas::file_name_rule::path_in_directory;

/// Folder of the partial tables of ghost ranges, inside the output directory.
pub const PARTS_FOLDER: &str = "parts";

/// Folder of the per-item failure logs, inside the output directory.
pub const LOGS_FOLDER: &str = "logs";

/// The table of the item's lens, `None` when the lens did not resolve.
pub fn table_path(out_dir: &Path, item: &BatchManifestItem) -> Result<Option<PathBuf>> {
    item.table
        .as_deref()
        .map(|table| path_in_directory(out_dir, table).map_err(anyhow::Error::msg))
        .transpose()
}

/// The partial table of a ghost-range item: `DIR/parts/<id>.fft`.
pub fn part_path(out_dir: &Path, item: &BatchManifestItem) -> Result<PathBuf> {
    path_in_directory(
        &out_dir.join(PARTS_FOLDER),
        &format!("{}.{TABLE_FILE_EXTENSION}", item.id),
    )
    .map_err(anyhow::Error::msg)
}

/// The failure log of an item: `DIR/logs/<id>.log`.
pub fn log_path(out_dir: &Path, item: &BatchManifestItem) -> Result<PathBuf> {
    path_in_directory(&out_dir.join(LOGS_FOLDER), &format!("{}.log", item.id))
        .map_err(anyhow::Error::msg)
}

/// True when `table` is the item's lens fitted with the config of `config_hash_hex`
/// and holds `ghosts` ghosts.
pub fn table_matches(
    table: &CoefficientTable,
    item: &BatchManifestItem,
    config_hash_hex: &str,
    ghosts: usize,
) -> bool {
    item.lens_hash_sha256.as_deref() == Some(hash_to_hex(&table.header.lens_hash).as_str())
        && hash_to_hex(&table.header.fit_config_hash) == config_hash_hex
        && table.ghosts.len() == ghosts
}

/// The whole-lens table at `path` when it is the finished table of the item's lens.
pub fn finished_table(
    path: &Path,
    item: &BatchManifestItem,
    config_hash_hex: &str,
) -> Option<CoefficientTable> {
    CoefficientTable::load(path)
        .ok()
        .filter(|table| table_matches(table, item, config_hash_hex, item.ghost_count))
}

/// The partial table at `path` when it is the finished part of a ghost-range item.
pub fn finished_part(
    path: &Path,
    item: &BatchManifestItem,
    config_hash_hex: &str,
) -> Option<CoefficientTable> {
    let [start, end] = item.ghosts?;
    CoefficientTable::load(path)
        .ok()
        .filter(|table| table_matches(table, item, config_hash_hex, end - start))
}
