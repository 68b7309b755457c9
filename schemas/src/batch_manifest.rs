//! The work list of `flarefit batch`: `batch-manifest.json` in the output directory, one
//! entry per work item (a lens at one zoom position, or a range of its ghosts). Every shard
//! of a batch derives the same list from the same arguments and writes the same bytes
//! (atomically), so `flarefit batch status DIR` and `flarefit batch merge DIR` know every
//! item without the command line that made them.
//!
//! The file is JSON with fixed keys: `format`, `format_version`, `fit_config_hash_sha256`
//! and `items`, each item `id`, `lens`, `table`, `ghosts` (a half-open range `[A, B)` of
//! the lens's ghost list, or null for all of them), `ghost_count` (the lens's ghosts),
//! `lens_hash_sha256`, `estimated_cost` (ghosts × zones) and `problem` (why the lens could
//! not be resolved, or null). Loading checks every name, range and hash, and errors name the
//! file, the field and the value.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::atomic_write::write_atomically;
use crate::codec::{hash_from_hex, read_file_at_most, BoundedReadError};
use crate::coefficient_table::TABLE_FILE_EXTENSION;
use crate::error_text::echo_value;
use crate::file_name_rule::check_name_for_file;

/// File name of the manifest inside a batch's output directory.
pub const BATCH_MANIFEST_FILE_NAME: &str = "batch-manifest.json";

/// The `format` value of a batch manifest.
pub const BATCH_MANIFEST_FORMAT: &str = "flarefit-batch-manifest";

/// The format version this build writes and reads.
pub const BATCH_MANIFEST_VERSION: u32 = 1;

/// Most work items one batch may list.
pub const MAX_BATCH_ITEMS: usize = 100_000;

/// Largest manifest file read (16 MiB: about 50 000 items).
pub const MAX_BATCH_MANIFEST_BYTES: u64 = 16 << 20;

/// The work list of one batch.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BatchManifest {
    /// Always [`BATCH_MANIFEST_FORMAT`].
    pub format: String,
    /// Always [`BATCH_MANIFEST_VERSION`].
    pub format_version: u32,
    /// SHA-256 (hex) of the fit config every item is fitted with.
    pub fit_config_hash_sha256: String,
    /// The items, in the order the batch lists them.
    pub items: Vec<BatchManifestItem>,
}

/// One work item of a batch.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BatchManifestItem {
    /// Unique name of the item, usable as a file name: the table's stem, followed by
    /// `.ghosts-A-B` for a ghost range.
    pub id: String,
    /// The lens as named on the command line (`canon-zoom@long`, a path).
    pub lens: String,
    /// File name of the lens's table in the output directory (null when unresolved).
    pub table: Option<String>,
    /// Half-open range `[A, B)` of the lens's ghost list this item fits; null: every ghost.
    pub ghosts: Option<[usize; 2]>,
    /// Number of ghosts of the lens (0 when unresolved).
    pub ghost_count: usize,
    /// SHA-256 (hex) of the lens at its position, as tables store it (null when unresolved).
    pub lens_hash_sha256: Option<String>,
    /// Estimated cost: ghosts fitted × zones.
    pub estimated_cost: u64,
    /// Why the lens could not be resolved (null when it was).
    pub problem: Option<String>,
}

/// A manifest that cannot be read or used.
#[derive(Debug, thiserror::Error)]
pub enum BatchManifestError {
    /// The file could not be read.
    #[error("batch manifest `{file}`: {message}")]
    Read {
        /// The manifest file.
        file: String,
        /// What went wrong.
        message: String,
    },
    /// The file is not a valid manifest.
    #[error("batch manifest `{file}`: {field} = {value}: {problem}")]
    Invalid {
        /// The manifest file.
        file: String,
        /// The field, e.g. `items[3].ghosts`.
        field: String,
        /// The value found (echoed, cut).
        value: String,
        /// The rule it breaks.
        problem: String,
    },
    /// The file could not be written.
    #[error("batch manifest `{file}`: writing failed: {error}")]
    Write {
        /// The manifest file.
        file: String,
        /// The error.
        error: std::io::Error,
    },
}

/// Path of the manifest of the batch writing into `out_dir`.
pub fn batch_manifest_path(out_dir: &Path) -> PathBuf {
    out_dir.join(BATCH_MANIFEST_FILE_NAME)
}

impl BatchManifest {
    /// A manifest of `items` fitted with the config of hash `fit_config_hash_sha256`.
    pub fn new(fit_config_hash_sha256: String, items: Vec<BatchManifestItem>) -> BatchManifest {
        BatchManifest {
            format: BATCH_MANIFEST_FORMAT.to_string(),
            format_version: BATCH_MANIFEST_VERSION,
            fit_config_hash_sha256,
            items,
        }
    }

    /// The file's bytes: pretty JSON and a final newline (the same manifest gives the same
    /// bytes).
    pub fn to_json_text(&self) -> String {
        let mut text = serde_json::to_string_pretty(self).unwrap_or_default();
        text.push('\n');
        text
    }

    /// Validates the manifest and writes it atomically into `out_dir`.
    pub fn save_in(&self, out_dir: &Path) -> Result<(), BatchManifestError> {
        let path = batch_manifest_path(out_dir);
        let file = path.display().to_string();
        self.validate(&file)?;
        write_atomically(&path, self.to_json_text().as_bytes())
            .map_err(|error| BatchManifestError::Write { file, error })
    }

    /// [`BatchManifest::save_in`] for many writers at once (every shard of a batch writes the
    /// same manifest): nothing is written when the file already holds these bytes, and a
    /// failed write is retried (up to 5 tries, 20–100 ms apart) until the file holds them,
    /// whoever wrote them. A write can fail this way on a shared file system: the orphan
    /// clean-up of [`crate::atomic_write`] judges a temporary's process on the local node
    /// only, so another node's shard may remove this one's temporary.
    pub fn save_shared_in(&self, out_dir: &Path) -> Result<(), BatchManifestError> {
        let path = batch_manifest_path(out_dir);
        let text = self.to_json_text();
        let holds_these_bytes = || {
            read_file_at_most(&path, text.len() as u64 + 1)
                .is_ok_and(|bytes| bytes == text.as_bytes())
        };
        let mut attempt = 0;
        loop {
            if holds_these_bytes() {
                return Ok(());
            }
            match self.save_in(out_dir) {
                Ok(()) => return Ok(()),
                Err(error) if attempt >= 4 => return Err(error),
                Err(_) => {}
            }
            attempt += 1;
            std::thread::sleep(std::time::Duration::from_millis(20 * attempt));
        }
    }

    /// Reads and validates the manifest of the batch in `out_dir`.
    pub fn load_from(out_dir: &Path) -> Result<BatchManifest, BatchManifestError> {
        let path = batch_manifest_path(out_dir);
        let file = path.display().to_string();
        let bytes = read_file_at_most(&path, MAX_BATCH_MANIFEST_BYTES).map_err(|error| {
            BatchManifestError::Read {
                file: file.clone(),
                message: match error {
                    BoundedReadError::Io(error) => error.to_string(),
                    BoundedReadError::TooLarge { bytes, limit } => {
                        format!("{bytes} bytes, more than the {limit} a manifest may have")
                    }
                },
            }
        })?;
        let manifest: BatchManifest =
            serde_json::from_slice(&bytes).map_err(|error| BatchManifestError::Read {
                file: file.clone(),
                message: format!("not a batch manifest: {error}"),
            })?;
        manifest.validate(&file)?;
        Ok(manifest)
    }

    /// Checks the format, version, hashes, names and ranges; errors name `file`.
    pub fn validate(&self, file: &str) -> Result<(), BatchManifestError> {
        let invalid = |field: String, value: &str, problem: &str| BatchManifestError::Invalid {
            file: file.to_string(),
            field,
            value: echo_value(value),
            problem: problem.to_string(),
        };
        if self.format != BATCH_MANIFEST_FORMAT {
            return Err(invalid(
                "format".into(),
                &self.format,
                "must be `flarefit-batch-manifest`",
            ));
        }
        if self.format_version != BATCH_MANIFEST_VERSION {
            return Err(invalid(
                "format_version".into(),
                &self.format_version.to_string(),
                "this build reads version 1",
            ));
        }
        if hash_from_hex(&self.fit_config_hash_sha256).is_none() {
            return Err(invalid(
                "fit_config_hash_sha256".into(),
                &self.fit_config_hash_sha256,
                "must be 64 hexadecimal digits",
            ));
        }
        if self.items.len() > MAX_BATCH_ITEMS {
            return Err(invalid(
                "items".into(),
                &format!("{} items", self.items.len()),
                "a batch lists at most 100000 items",
            ));
        }
        let mut ids = BTreeSet::new();
        for (index, item) in self.items.iter().enumerate() {
            let field = |name: &str| format!("items[{index}].{name}");
            if let Err(problem) = check_name_for_file(&item.id) {
                return Err(invalid(field("id"), &item.id, &problem));
            }
            if !ids.insert(item.id.as_str()) {
                return Err(invalid(field("id"), &item.id, "repeats an earlier item"));
            }
            if let Some(table) = &item.table {
                let stem = table.strip_suffix(&format!(".{TABLE_FILE_EXTENSION}"));
                if let Err(problem) = check_name_for_file(table) {
                    return Err(invalid(field("table"), table, &problem));
                }
                if stem.is_none() {
                    return Err(invalid(field("table"), table, "must end in `.fft`"));
                }
            }
            if let Some(hash) = &item.lens_hash_sha256 {
                if hash_from_hex(hash).is_none() {
                    return Err(invalid(
                        field("lens_hash_sha256"),
                        hash,
                        "must be 64 hexadecimal digits",
                    ));
                }
            }
            if item.table.is_some() != item.lens_hash_sha256.is_some()
                || item.table.is_some() == item.problem.is_some()
            {
                return Err(invalid(
                    field("table"),
                    item.table.as_deref().unwrap_or("null"),
                    "a resolved item has a table and a lens hash and no problem; an unresolved one only a problem",
                ));
            }
            if let Some([start, end]) = item.ghosts {
                if start >= end || end > item.ghost_count {
                    return Err(invalid(
                        field("ghosts"),
                        &format!("[{start}, {end}]"),
                        &format!(
                            "must be a non-empty range within the lens's {} ghosts",
                            item.ghost_count
                        ),
                    ));
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn item(id: &str, ghosts: Option<[usize; 2]>) -> BatchManifestItem {
        BatchManifestItem {
            id: id.to_string(),
            lens: "heliar-tronnier".to_string(),
            table: Some("heliar-tronnier.fft".to_string()),
            ghosts,
            ghost_count: 13,
            lens_hash_sha256: Some("ab".repeat(32)),
            estimated_cost: 26,
            problem: None,
        }
    }

    #[test]
    fn a_manifest_round_trips_through_its_file() {
        let directory = tempfile::tempdir().unwrap();
        let manifest = BatchManifest::new(
            "cd".repeat(32),
            vec![
                item("heliar-tronnier.ghosts-0-7", Some([0, 7])),
                item("heliar-tronnier.ghosts-7-13", Some([7, 13])),
            ],
        );
        manifest.save_in(directory.path()).unwrap();
        assert_eq!(
            BatchManifest::load_from(directory.path()).unwrap(),
            manifest
        );
    }

    #[test]
    fn a_shared_save_leaves_a_manifest_with_the_same_bytes_alone() {
        let directory = tempfile::tempdir().unwrap();
        let manifest = BatchManifest::new("cd".repeat(32), vec![item("a", None)]);
        manifest.save_shared_in(directory.path()).unwrap();
        let path = batch_manifest_path(directory.path());
        let written = std::fs::metadata(&path).unwrap().modified().unwrap();
        std::thread::sleep(std::time::Duration::from_millis(20));
        manifest.save_shared_in(directory.path()).unwrap();
        assert_eq!(
            std::fs::metadata(&path).unwrap().modified().unwrap(),
            written
        );
        let other = BatchManifest::new("cd".repeat(32), vec![item("b", None)]);
        other.save_shared_in(directory.path()).unwrap();
        assert_eq!(BatchManifest::load_from(directory.path()).unwrap(), other);
    }

    #[test]
    fn bad_ranges_names_and_repeats_are_refused_with_the_field() {
        for (items, field) in [
            (vec![item("a", Some([5, 5]))], "items[0].ghosts"),
            (vec![item("a", Some([0, 14]))], "items[0].ghosts"),
            (vec![item("a/b", None)], "items[0].id"),
            (vec![item("a", None), item("a", None)], "items[1].id"),
        ] {
            let manifest = BatchManifest::new("cd".repeat(32), items);
            let text = manifest.validate("m.json").unwrap_err().to_string();
            assert!(text.contains(field), "{text}");
            assert!(text.starts_with("batch manifest `m.json`"), "{text}");
        }
    }
}
