//! A table and its JSON sidecar as one unit. The sidecar is derived from the table alone
//! ([`CoefficientTable::sidecar_text`], which names the table file's SHA-256), so:
//!
//! - writing removes the old sidecar before replacing the table, then writes the new
//!   sidecar: an interrupted or failed write never leaves a table beside another table's
//!   sidecar (at worst a table without one);
//! - [`CoefficientTable::refresh_sidecar`] rewrites a missing or stale sidecar from the
//!   table, which `flarefit batch` runs on every table it skips as up to date.

use std::io;
use std::path::{Path, PathBuf};

use super::coefficient_table_file::CoefficientTable;
use super::table_error::TableError;
use super::table_summary::sidecar_path;

/// What [`CoefficientTable::refresh_sidecar`] found beside the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SidecarState {
    /// The sidecar was there and matched the table.
    UpToDate,
    /// There was no sidecar; it was written.
    WasMissing,
    /// The sidecar described another table (or was damaged); it was rewritten.
    WasStale,
}

impl CoefficientTable {
    /// Writes the table to `path` and its sidecar beside it as one unit (see the module
    /// documentation); returns the sidecar's path. When writing the table fails, the old
    /// table (if any) stays and gets its own sidecar back (best effort).
    pub fn save_with_sidecar(&self, path: impl AsRef<Path>) -> Result<PathBuf, TableError> {
        let path = path.as_ref();
        let sidecar = sidecar_path(path);
        match std::fs::remove_file(&sidecar) {
            Ok(()) => {}
            Err(error) if error.kind() == io::ErrorKind::NotFound => {}
            Err(error) => {
                return Err(TableError::Write {
                    file: sidecar.display().to_string(),
                    error,
                })
            }
        }
        if let Err(error) = self.save(path) {
            if let Ok(old) = CoefficientTable::load(path) {
                let _ = old.write_sidecar(path);
            }
            return Err(error);
        }
        self.write_sidecar(path)
    }

    /// Compares the sidecar of `table_path` (which holds this table) with the one derived
    /// from this table, and rewrites it when it is missing or differs.
    pub fn refresh_sidecar(
        &self,
        table_path: impl AsRef<Path>,
    ) -> Result<SidecarState, TableError> {
        let table_path = table_path.as_ref();
        let sidecar = sidecar_path(table_path);
        let expected = self.sidecar_text(&sidecar.display().to_string())?;
        let state = match crate::codec::read_file_at_most(&sidecar, expected.len() as u64 + 1) {
            Ok(bytes) if bytes == expected.as_bytes() => return Ok(SidecarState::UpToDate),
            Ok(_) | Err(crate::codec::BoundedReadError::TooLarge { .. }) => SidecarState::WasStale,
            Err(crate::codec::BoundedReadError::Io(error))
                if error.kind() == io::ErrorKind::NotFound =>
            {
                SidecarState::WasMissing
            }
            Err(crate::codec::BoundedReadError::Io(_)) => SidecarState::WasStale,
        };
        self.write_sidecar(table_path)?;
        Ok(state)
    }
}
