//! The per-item log: `DIR/logs/<id>.log` records why an item failed (the lens, the ghost
//! range, the shard and the error), written atomically; a later success removes it. The
//! text has no time stamp, so a rerun that fails the same way writes the same bytes.

use std::path::Path;

use anyhow::{Context, Result};
use flarefit_schemas::atomic_write::write_atomically;
use flarefit_schemas::batch_manifest::BatchManifestItem;
use flarefit_schemas::codec::read_file_at_most;
use flarefit_schemas::error_text::escape_control_characters;

use super::item_files::{log_path, LOGS_FOLDER};
use super::shard_selection::ShardSelection;

/// Largest log read back (status shows only its error line).
const MAX_LOG_BYTES: u64 = 1 << 20;

/// Writes the failure log of `item`, failed in `shard` with `error` (one line, escaped).
pub fn write_failure_log(
    out_dir: &Path,
    item: &BatchManifestItem,
    shard: ShardSelection,
    error: &str,
) -> Result<()> {
    std::fs::create_dir_all(out_dir.join(LOGS_FOLDER))
        .with_context(|| format!("creating {}", out_dir.join(LOGS_FOLDER).display()))?;
    let path = log_path(out_dir, item)?;
    let ghosts = match item.ghosts {
        Some([start, end]) => format!("{start}..{end} of {}", item.ghost_count),
        None => format!("all {}", item.ghost_count),
    };
    let text = format!(
        "item: {}\nlens: {}\nghosts: {ghosts}\nshard: {shard}\nerror: {}\n",
        item.id,
        item.lens,
        escape_control_characters(error)
    );
    write_atomically(&path, text.as_bytes())
        .with_context(|| format!("writing the failure log {}", path.display()))
}

/// Removes the failure log of `item`, if any (the item succeeded).
pub fn remove_failure_log(out_dir: &Path, item: &BatchManifestItem) -> Result<()> {
    let path = log_path(out_dir, item)?;
    match std::fs::remove_file(&path) {
        Ok(()) => Ok(()),
        Err(error) if error.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(error) => Err(error).with_context(|| format!("removing {}", path.display())),
    }
}

/// The `error:` line of the item's failure log, `None` when there is no log.
pub fn failure_reason(out_dir: &Path, item: &BatchManifestItem) -> Option<String> {
    let path = log_path(out_dir, item).ok()?;
    let bytes = read_file_at_most(&path, MAX_LOG_BYTES).ok()?;
    let text = String::from_utf8_lossy(&bytes);
    let reason = text
        .lines()
        .find_map(|line| line.strip_prefix("error: "))
        .unwrap_or("the log names no error");
    Some(format!("{reason} (log {})", path.display()))
}
