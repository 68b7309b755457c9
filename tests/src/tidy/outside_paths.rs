//! References to paths outside the repository. A fresh clone has nothing beside it, so a
//! source, test or doc that names a path out there works only on one machine.
//!
//! Two kinds are found:
//! - a relative path starting with `../` that names nothing inside the repository, read
//!   either from the file's folder (as `include_str!` reads it) or from its crate's folder
//!   (as `env!("CARGO_MANIFEST_DIR")` paths are);
//! - an absolute path into one of a machine's own top folders ([`MACHINE_FOLDERS`]).

use std::path::Path;

use super::repository_files::RepositoryFile;

/// Top folders that only exist on some machine: `/NAME/...` is a path outside any checkout.
pub const MACHINE_FOLDERS: &[&str] = &["work", "home", "Users", "root", "mnt"];

/// One reference to a path outside the repository.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OutsideReference {
    /// The file, relative to the root.
    pub file: String,
    /// Line number, from 1.
    pub line: usize,
    /// The path as written.
    pub path: String,
}

impl std::fmt::Display for OutsideReference {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}:{}: `{}` names a path outside the repository",
            self.file, self.line, self.path
        )
    }
}

/// Every reference of `files` to a path outside the repository at `root`.
pub fn outside_references(root: &Path, files: &[RepositoryFile]) -> Vec<OutsideReference> {
    let mut found = Vec::new();
    for file in files {
        let crate_folder = crate_folder(root, file.folder());
        for (line, text) in file.numbered_lines() {
            for path in relative_paths(text) {
                let inside = names_something_inside(root, file.folder(), path)
                    || names_something_inside(root, &crate_folder, path);
                if !inside {
                    found.push(reference(file, line, path));
                }
            }
            for path in machine_paths(text) {
                found.push(reference(file, line, path));
            }
        }
    }
    found
}

fn reference(file: &RepositoryFile, line: usize, path: &str) -> OutsideReference {
    OutsideReference {
        file: file.relative.clone(),
        line,
        path: path.to_string(),
    }
}

/// Characters a written path is made of.
fn is_path_character(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.' | '/' | '~' | '+' | '@')
}

/// The maximal path starting at byte `start` of `text`, without a sentence's final dot or
/// comma.
fn path_from(text: &str, start: usize) -> &str {
    let rest = &text[start..];
    let end = rest
        .char_indices()
        .find(|&(_, c)| !is_path_character(c))
        .map_or(rest.len(), |(i, _)| i);
    rest[..end].trim_end_matches(['.', ','])
}

/// True when the path starting at byte `start` is not the tail of a longer word.
fn starts_a_path(text: &str, start: usize) -> bool {
    text[..start]
        .chars()
        .next_back()
        .is_none_or(|c| !is_path_character(c))
}

/// Every path in `text` that starts with `../`.
pub fn relative_paths(text: &str) -> Vec<&str> {
    text.match_indices("../")
        .map(|(i, _)| i)
        .filter(|&i| starts_a_path(text, i))
        .map(|i| path_from(text, i))
        .collect()
}

/// Every absolute path in `text` into one of [`MACHINE_FOLDERS`].
pub fn machine_paths(text: &str) -> Vec<&str> {
    let mut paths = Vec::new();
    for name in MACHINE_FOLDERS {
        for (i, _) in text.match_indices(&format!("/{name}/")) {
            if starts_a_path(text, i) {
                paths.push(path_from(text, i));
            }
        }
    }
    paths
}

/// True when `path`, read from `base` (relative to `root`), stays inside `root` and names an
/// existing file or folder there.
pub fn names_something_inside(root: &Path, base: &str, path: &str) -> bool {
    let mut parts: Vec<&str> = base.split('/').filter(|p| !p.is_empty()).collect();
    for part in path.split('/') {
        match part {
            "" | "." => {}
            ".." => {
                if parts.pop().is_none() {
                    return false;
                }
            }
            name => parts.push(name),
        }
    }
    root.join(parts.join("/")).exists()
}

/// The folder of the crate holding `folder`: the nearest folder at or above it with a
/// `Cargo.toml`, or the root.
fn crate_folder(root: &Path, folder: &str) -> String {
    let mut current = folder.to_string();
    loop {
        if current.is_empty() || root.join(&current).join("Cargo.toml").is_file() {
            return current;
        }
        current = current
            .rsplit_once('/')
            .map_or(String::new(), |(parent, _)| parent.to_string());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `..` and `/` joined at run time, so this file names no such path itself.
    fn up(times: usize, rest: &str) -> String {
        format!("{}{rest}", format!("..{}", '/').repeat(times))
    }

    #[test]
    fn relative_paths_are_cut_at_quotes_and_sentence_ends() {
        let text = format!(
            "see `{}` and \"{}\" or ({}). x{}",
            up(1, "a/b.md"),
            up(2, "c/"),
            up(1, "d.rs"),
            up(1, "e")
        );
        let expected = [up(1, "a/b.md"), up(2, "c/"), up(1, "d.rs")];
        assert_eq!(relative_paths(&text), expected);
    }

    #[test]
    fn machine_paths_are_found_only_where_a_path_starts() {
        let [work, home] = [0, 1].map(|i| format!("/{}/", MACHINE_FOLDERS[i]));
        let text = format!("CARGO_TARGET_DIR={work}wt/target, target{home}x");
        assert_eq!(machine_paths(&text), [format!("{work}wt/target")]);
    }

    #[test]
    fn paths_that_leave_the_repository_or_name_nothing_are_outside() {
        let root = tempfile::tempdir().unwrap();
        let data = root.path().join("lenses/data");
        std::fs::create_dir_all(&data).unwrap();
        flarefit_schemas::atomic_write::write_atomically(
            root.path().join("lenses/Cargo.toml"),
            b"",
        )
        .unwrap();
        assert!(names_something_inside(
            root.path(),
            "lenses/src",
            &up(1, "data")
        ));
        assert!(!names_something_inside(
            root.path(),
            "lenses/src",
            &up(1, "missing")
        ));
        assert!(!names_something_inside(
            root.path(),
            "lenses",
            &up(2, "shared/x")
        ));
        assert!(!names_something_inside(root.path(), "", &up(1, "lenses")));

        let file = |relative: &str, text: String| RepositoryFile {
            relative: relative.into(),
            text,
        };
        let files = [
            file(
                "lenses/src/lib.rs",
                format!("include_str!(\"{}\")", up(1, "data")),
            ),
            file(
                "lenses/src/import/a.rs",
                format!("//! `{}`", up(1, "shared/reference")),
            ),
            file(
                "lenses/src/b.rs",
                format!("join(\"{}\")", up(2, "shared/reference")),
            ),
            file("README.md", format!("read {}", up(1, "shared/DESIGN.md"))),
        ];
        let found = outside_references(root.path(), &files);
        let places: Vec<(&str, usize)> = found.iter().map(|r| (r.file.as_str(), r.line)).collect();
        assert_eq!(
            places,
            [
                ("lenses/src/import/a.rs", 1),
                ("lenses/src/b.rs", 1),
                ("README.md", 1)
            ]
        );
        assert_eq!(found[2].path, up(1, "shared/DESIGN.md"));
    }
}
