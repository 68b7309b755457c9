//! Replace a file's contents all at once: readers see either the old file or the new one,
//! never a half-written mix, and a failed write leaves the old file and no temporary file.
//!
//! Method: write a temporary file in the target's directory (same file system, so the
//! rename is atomic), flush it to disk with fsync, rename it over the target, then fsync the
//! directory so the rename itself survives a crash (best effort: some file systems refuse a
//! directory fsync). When the target is a symbolic link, the link itself is replaced.
//!
//! A process killed mid-write (kill -9, SIGXFSZ) leaves its temporary file
//! `.NAME.tmp-PID-N` behind. The next write of the same target removes the temporaries of
//! that target whose process no longer runs ([`remove_orphaned_temporaries`]); where the
//! platform cannot tell (no `/proc`), they are left and reported by that function.

use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Writes `bytes` to `path` atomically (see the module documentation). The permissions of
/// an existing target are kept.
pub fn write_atomically(path: impl AsRef<Path>, bytes: &[u8]) -> io::Result<()> {
    write_atomically_with(path.as_ref(), |file| file.write_all(bytes))
}

/// [`write_atomically`] with the content written by `write_contents`; tests use it to fail
/// halfway through.
fn write_atomically_with(
    path: &Path,
    write_contents: impl FnOnce(&mut File) -> io::Result<()>,
) -> io::Result<()> {
    let (directory, file_name) = split_target(path)?;
    // Best effort: a failure to clean up an old orphan must not stop this write.
    let _ = remove_orphaned_temporaries(path);
    let (temporary_path, mut temporary_file) = create_temporary_file(&directory, &file_name)?;
    let written = fill_and_sync(&mut temporary_file, path, write_contents);
    drop(temporary_file);
    let renamed = written.and_then(|()| fs::rename(&temporary_path, path));
    if let Err(error) = renamed {
        // The write already failed; a failure to clean up must not hide the first error.
        let _ = fs::remove_file(&temporary_path);
        return Err(error);
    }
    sync_directory(&directory);
    Ok(())
}

/// The directory holding `path` ("." for a bare file name) and the file name itself.
fn split_target(path: &Path) -> io::Result<(PathBuf, String)> {
    let file_name = path.file_name().ok_or_else(|| {
        io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("`{}` does not name a file", path.display()),
        )
    })?;
    let directory = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    };
    Ok((directory, file_name.to_string_lossy().into_owned()))
}

/// The temporaries of writes of `path` that were interrupted: files `.NAME.tmp-PID-N`
/// beside it whose process `PID` no longer runs. They are removed where the platform can
/// tell that the process is gone (`/proc`); the result lists each one with `true` when it
/// was removed, `false` when it was left (platform cannot tell).
pub fn remove_orphaned_temporaries(path: &Path) -> io::Result<Vec<(PathBuf, bool)>> {
    let (directory, file_name) = split_target(path)?;
    let prefix = format!(".{}.tmp-", temporary_stem(&file_name));
    let can_tell = Path::new("/proc/self").exists();
    let mut found = Vec::new();
    for entry in fs::read_dir(&directory)? {
        let entry = entry?;
        let name = entry.file_name();
        let Some(rest) = name.to_str().and_then(|name| name.strip_prefix(&prefix)) else {
            continue;
        };
        let Some(pid) = temporary_owner(rest) else {
            continue;
        };
        let orphan = entry.path();
        if !can_tell {
            found.push((orphan, false));
            continue;
        }
        if pid != std::process::id() && !Path::new("/proc").join(pid.to_string()).exists() {
            let removed = fs::remove_file(&orphan).is_ok();
            found.push((orphan, removed));
        }
    }
    Ok(found)
}

/// The process id of a temporary's `PID-N` suffix, when it has that form.
fn temporary_owner(suffix: &str) -> Option<u32> {
    let (pid, serial) = suffix.split_once('-')?;
    let digits = |text: &str| !text.is_empty() && text.bytes().all(|b| b.is_ascii_digit());
    (digits(pid) && digits(serial)).then(|| pid.parse().ok())?
}

/// The part of the target's file name a temporary's name starts with (64 characters).
fn temporary_stem(file_name: &str) -> String {
    file_name.chars().take(64).collect()
}

/// Creates a new, uniquely named hidden file beside the target.
fn create_temporary_file(directory: &Path, file_name: &str) -> io::Result<(PathBuf, File)> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let short_name = temporary_stem(file_name);
    let mut attempts = 0;
    loop {
        let serial = COUNTER.fetch_add(1, Ordering::Relaxed);
        let candidate =
            directory.join(format!(".{short_name}.tmp-{}-{serial}", std::process::id()));
        match OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&candidate)
        {
            Ok(file) => return Ok((candidate, file)),
            Err(error) if error.kind() == io::ErrorKind::AlreadyExists && attempts < 100 => {
                attempts += 1;
            }
            Err(error) => return Err(error),
        }
    }
}

/// Writes the contents, copies the permissions of an existing target and fsyncs the data.
fn fill_and_sync(
    file: &mut File,
    target: &Path,
    write_contents: impl FnOnce(&mut File) -> io::Result<()>,
) -> io::Result<()> {
    write_contents(file)?;
    if let Ok(existing) = fs::metadata(target) {
        if existing.is_file() {
            file.set_permissions(existing.permissions())?;
        }
    }
    file.sync_all()
}

/// Makes the rename durable where the platform allows it.
fn sync_directory(directory: &Path) {
    #[cfg(unix)]
    if let Ok(handle) = File::open(directory) {
        // Best effort: the new contents are already in place; some file systems refuse this.
        let _ = handle.sync_all();
    }
    #[cfg(not(unix))]
    let _ = directory;
}

#[cfg(test)]
mod tests {
    use super::*;

    fn directory_entries(directory: &Path) -> Vec<String> {
        let mut names: Vec<String> = fs::read_dir(directory)
            .unwrap()
            .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn writes_a_new_file_and_leaves_nothing_else() {
        let directory = tempfile::tempdir().unwrap();
        let target = directory.path().join("table.fft");
        write_atomically(&target, b"first").unwrap();
        assert_eq!(fs::read(&target).unwrap(), b"first");
        assert_eq!(directory_entries(directory.path()), ["table.fft"]);
    }

    #[test]
    fn replaces_an_existing_file() {
        let directory = tempfile::tempdir().unwrap();
        let target = directory.path().join("table.fft");
        fs::write(&target, b"old contents that are longer").unwrap();
        write_atomically(&target, b"new").unwrap();
        assert_eq!(fs::read(&target).unwrap(), b"new");
        assert_eq!(directory_entries(directory.path()), ["table.fft"]);
    }

    #[test]
    fn failure_while_writing_keeps_the_old_file_and_removes_the_temporary() {
        let directory = tempfile::tempdir().unwrap();
        let target = directory.path().join("table.fft");
        fs::write(&target, b"old").unwrap();
        let result = write_atomically_with(&target, |file| {
            file.write_all(b"half of the new")?;
            Err(io::Error::other("disk full"))
        });
        assert_eq!(result.unwrap_err().to_string(), "disk full");
        assert_eq!(fs::read(&target).unwrap(), b"old");
        assert_eq!(directory_entries(directory.path()), ["table.fft"]);
    }

    #[test]
    fn failure_to_rename_keeps_the_target_and_removes_the_temporary() {
        let directory = tempfile::tempdir().unwrap();
        let target = directory.path().join("occupied");
        fs::create_dir(&target).unwrap();
        fs::write(target.join("inside"), b"keep").unwrap();
        assert!(write_atomically(&target, b"new").is_err());
        assert_eq!(fs::read(target.join("inside")).unwrap(), b"keep");
        assert_eq!(directory_entries(directory.path()), ["occupied"]);
    }

    #[test]
    fn missing_directory_is_an_error_and_creates_nothing() {
        let directory = tempfile::tempdir().unwrap();
        let target = directory.path().join("absent").join("table.fft");
        let error = write_atomically(&target, b"new").unwrap_err();
        assert_eq!(error.kind(), io::ErrorKind::NotFound);
        assert!(directory_entries(directory.path()).is_empty());
    }

    #[test]
    fn long_file_names_still_fit_the_temporary_name() {
        let directory = tempfile::tempdir().unwrap();
        let name = "t".repeat(240);
        write_atomically(directory.path().join(&name), b"long").unwrap();
        assert_eq!(directory_entries(directory.path()), [name]);
    }

    #[test]
    fn path_without_a_file_name_is_refused() {
        let error = write_atomically(Path::new("/"), b"x").unwrap_err();
        assert_eq!(error.kind(), io::ErrorKind::InvalidInput);
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn orphaned_temporaries_of_dead_processes_are_removed_by_the_next_write() {
        let directory = tempfile::tempdir().unwrap();
        let target = directory.path().join("table.fft");
        // No process has pid 4294967294 (above Linux's pid_max); ours still runs.
        let orphan = directory.path().join(".table.fft.tmp-4294967294-7");
        let live = directory
            .path()
            .join(format!(".table.fft.tmp-{}-999", std::process::id()));
        let other_target = directory.path().join(".other.fft.tmp-4294967294-1");
        for file in [&orphan, &live, &other_target] {
            fs::write(file, b"half").unwrap();
        }
        write_atomically(&target, b"new").unwrap();
        assert!(!orphan.exists());
        assert!(live.exists(), "a temporary of a running process is kept");
        assert!(other_target.exists(), "another target's temporary is kept");
        assert_eq!(fs::read(&target).unwrap(), b"new");
    }

    #[cfg(unix)]
    #[test]
    fn keeps_the_permissions_of_the_replaced_file() {
        use std::os::unix::fs::PermissionsExt;
        let directory = tempfile::tempdir().unwrap();
        let target = directory.path().join("table.fft");
        fs::write(&target, b"old").unwrap();
        fs::set_permissions(&target, fs::Permissions::from_mode(0o640)).unwrap();
        write_atomically(&target, b"new").unwrap();
        let mode = fs::metadata(&target).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o640);
    }
}
