//! The repository's source, test and doc files: every `.rs`, `.md`, `.toml` and `.wgsl`
//! file of the checkout and the scripts of `.ci/`, found by walking the folder tree (so the
//! checks also run on a copy without `.git`).

use std::io;
use std::path::{Path, PathBuf};

/// Extensions of the files the checks read.
pub const TEXT_EXTENSIONS: &[&str] = &["rs", "md", "toml", "wgsl"];

/// Folders never read, relative to the root: build output and ignored bulk output (as in
/// `.gitignore`), and third-party code the rules are not about (Bevy's shader compiler,
/// patched for its `rust-version` only: `runtime/bevy/patched-crates/README.md`). Hidden
/// folders other than `.ci` are skipped too.
pub const SKIPPED_FOLDERS: &[&str] = &[
    "target",
    "datasets/out",
    "run",
    "runtime/bevy/patched-crates",
];

/// One file: its path relative to the repository root (`/`-separated) and its text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RepositoryFile {
    /// Path relative to the root, `/`-separated.
    pub relative: String,
    /// The file's text.
    pub text: String,
}

impl RepositoryFile {
    /// The folder holding the file, relative to the root (`""` at the root).
    pub fn folder(&self) -> &str {
        self.relative
            .rsplit_once('/')
            .map_or("", |(folder, _)| folder)
    }

    /// The file's lines, numbered from 1.
    pub fn numbered_lines(&self) -> impl Iterator<Item = (usize, &str)> {
        self.text.lines().enumerate().map(|(i, line)| (i + 1, line))
    }
}

/// The root of this checkout: the folder above the `tests` crate.
pub fn repository_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the tests crate sits inside the repository")
        .to_path_buf()
}

/// Every file the checks read under `root`, sorted by path. Files that are not UTF-8 are
/// skipped (none of the four kinds should be).
pub fn repository_files(root: &Path) -> io::Result<Vec<RepositoryFile>> {
    let mut files = Vec::new();
    collect(root, "", &mut files)?;
    files.sort_by(|a, b| a.relative.cmp(&b.relative));
    Ok(files)
}

fn collect(root: &Path, relative: &str, files: &mut Vec<RepositoryFile>) -> io::Result<()> {
    for entry in std::fs::read_dir(root.join(relative))? {
        let entry = entry?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let path = if relative.is_empty() {
            name.clone()
        } else {
            format!("{relative}/{name}")
        };
        let kind = entry.file_type()?;
        if kind.is_dir() {
            let hidden = name.starts_with('.') && name != ".ci";
            if !hidden && !SKIPPED_FOLDERS.contains(&path.as_str()) && name != "target" {
                collect(root, &path, files)?;
            }
        } else if kind.is_file() && is_checked(&path) {
            if let Ok(text) = std::fs::read_to_string(root.join(&path)) {
                files.push(RepositoryFile {
                    relative: path,
                    text,
                });
            }
        }
    }
    Ok(())
}

/// True for the files the checks read: the four text kinds and the CI scripts.
fn is_checked(relative: &str) -> bool {
    relative.starts_with(".ci/")
        || Path::new(relative)
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| TEXT_EXTENSIONS.contains(&e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_walk_reads_sources_and_ci_scripts_and_skips_build_output() {
        let root = tempfile::tempdir().unwrap();
        let write = |path: &str, text: &str| {
            let full = root.path().join(path);
            std::fs::create_dir_all(full.parent().unwrap()).unwrap();
            flarefit_schemas::atomic_write::write_atomically(full, text.as_bytes()).unwrap();
        };
        write("a/src/lib.rs", "//! a");
        write("README.md", "# r");
        write(".ci/run", "cargo test");
        write("target/release/x.rs", "skipped");
        write("a/target/y.md", "skipped");
        write("datasets/out/z.toml", "skipped");
        write("runtime/bevy/patched-crates/wesl/src/lib.rs", "skipped");
        write(".git/config.toml", "skipped");
        write("picture.png", "skipped");
        let files = repository_files(root.path()).unwrap();
        let names: Vec<&str> = files.iter().map(|f| f.relative.as_str()).collect();
        assert_eq!(names, [".ci/run", "README.md", "a/src/lib.rs"]);
        assert_eq!(files[2].folder(), "a/src");
        assert_eq!(files[1].folder(), "");
    }
}
