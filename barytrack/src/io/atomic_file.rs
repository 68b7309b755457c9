//! Atomic file output: everything is written to `NAME.tmp` beside the target
//! and renamed over it only once complete, so a failed run never leaves a
//! half-written file nor destroys the previous one.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::error::{BarytrackError, Result};

/// A buffered writer to a temporary file that becomes `target` on [`commit`](Self::commit).
pub struct AtomicFile {
    target: PathBuf,
    temporary: PathBuf,
    writer: Option<BufWriter<File>>,
}

/// The temporary path used while `target` is being written.
pub fn temporary_path(target: &Path) -> PathBuf {
    let mut name = target
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_default();
    name.push(".tmp");
    target.with_file_name(name)
}

impl AtomicFile {
    pub fn create(target: &Path) -> Result<Self> {
        if let Some(parent) = target.parent() {
            if !parent.as_os_str().is_empty() {
                std::fs::create_dir_all(parent).map_err(|e| BarytrackError::io(parent, e))?;
            }
        }
        let temporary = temporary_path(target);
        let file = File::create(&temporary).map_err(|e| BarytrackError::io(&temporary, e))?;
        Ok(AtomicFile {
            target: target.to_path_buf(),
            temporary,
            writer: Some(BufWriter::with_capacity(1 << 16, file)),
        })
    }

    pub fn target(&self) -> &Path {
        &self.target
    }

    /// The buffered writer; write errors are reported with the target's path.
    pub fn writer(&mut self) -> &mut BufWriter<File> {
        self.writer
            .as_mut()
            .expect("writer is present until commit")
    }

    /// Writes all of `bytes`, naming the target path on failure.
    pub fn write_all(&mut self, bytes: &[u8]) -> Result<()> {
        let target = self.target.clone();
        self.writer()
            .write_all(bytes)
            .map_err(|e| BarytrackError::io(&target, e))
    }

    /// Flushes, closes and renames the temporary file over the target.
    pub fn commit(self) -> Result<()> {
        let target = self.target.clone();
        self.commit_as(&target)
    }

    /// Flushes, closes and renames the temporary file to `destination`
    /// instead of the target (which stays untouched): how a stream stopped
    /// by an error keeps what it had written.
    pub fn commit_as(mut self, destination: &Path) -> Result<()> {
        let writer = self.writer.take().expect("commit once");
        let file = writer
            .into_inner()
            .map_err(|e| BarytrackError::io(&self.target, e.into_error()))?;
        file.sync_all()
            .map_err(|e| BarytrackError::io(&self.target, e))?;
        drop(file);
        std::fs::rename(&self.temporary, destination)
            .map_err(|e| BarytrackError::io(destination, e))
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.writer.take().is_some() {
            let _ = std::fs::remove_file(&self.temporary);
        }
    }
}

/// Writes `bytes` to `target` atomically.
pub fn write_atomically(target: &Path, bytes: &[u8]) -> Result<()> {
    let mut file = AtomicFile::create(target)?;
    file.write_all(bytes)?;
    file.commit()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uncommitted_file_leaves_the_old_one_untouched() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("out.csv");
        std::fs::write(&target, b"old").unwrap();
        {
            let mut file = AtomicFile::create(&target).unwrap();
            file.write_all(b"new but unfinished").unwrap();
        }
        assert_eq!(std::fs::read(&target).unwrap(), b"old");
        assert!(!temporary_path(&target).exists());
        write_atomically(&target, b"new").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"new");
        let elsewhere = dir.path().join("out.partial.csv");
        let mut file = AtomicFile::create(&target).unwrap();
        file.write_all(b"stopped").unwrap();
        file.commit_as(&elsewhere).unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"new");
        assert_eq!(std::fs::read(&elsewhere).unwrap(), b"stopped");
        assert!(!temporary_path(&target).exists());
    }
}
