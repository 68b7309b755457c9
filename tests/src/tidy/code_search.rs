//! Where Rust code (not comments) uses a name: the search behind "no file is written except
//! through `atomic_write`" and "bincode is called only in `codec.rs`".

use super::repository_files::RepositoryFile;

/// Calls that create or overwrite a file directly. (Written in pieces so that this file does
/// not match its own search.)
pub const FILE_WRITING_CALLS: &[&str] = &[
    concat!("File", "::create"),
    concat!("File", "::options"),
    concat!("Open", "Options"),
    concat!("fs", "::write"),
    concat!("fs", "::copy"),
];

/// Uses of the bincode crate in code.
pub const BINCODE_USES: &[&str] = &[
    concat!("bincode", "::"),
    concat!("extern crate ", "bincode"),
];

/// The flare crates' folders; barytrack is independent and keeps its own rules.
pub const FLARE_CRATE_FOLDERS: &[&str] = &["schemas", "lenses", "fit", "runtime", "tests"];

/// One use of a searched name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CodeUse {
    /// The file, relative to the root.
    pub file: String,
    /// Line number, from 1.
    pub line: usize,
    /// The name found.
    pub name: &'static str,
}

impl std::fmt::Display for CodeUse {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}: {}", self.file, self.line, self.name)
    }
}

/// True for the `.rs` files of the flare crates.
pub fn is_flare_rust_file(file: &RepositoryFile) -> bool {
    file.relative.ends_with(".rs")
        && FLARE_CRATE_FOLDERS
            .iter()
            .any(|folder| file.relative.starts_with(&format!("{folder}/")))
}

/// Every use of one of `names` in the code of the flare crates' `.rs` files; text after
/// `//` on a line (comments, doc comments) does not count.
pub fn code_uses(files: &[RepositoryFile], names: &[&'static str]) -> Vec<CodeUse> {
    let mut found = Vec::new();
    for file in files.iter().filter(|f| is_flare_rust_file(f)) {
        for (line, text) in file.numbered_lines() {
            let code = text.split_once("//").map_or(text, |(code, _)| code);
            for &name in names {
                if code.contains(name) {
                    found.push(CodeUse {
                        file: file.relative.clone(),
                        line,
                        name,
                    });
                }
            }
        }
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(relative: &str, text: &str) -> RepositoryFile {
        RepositoryFile {
            relative: relative.into(),
            text: text.into(),
        }
    }

    #[test]
    fn uses_in_code_count_and_comments_do_not() {
        let create = ["File", "::create"].concat();
        let write = ["fs", "::write"].concat();
        let files = [
            file(
                "runtime/examples/a.rs",
                &format!("//! uses {write}\n    std::{create}(p)?;"),
            ),
            file(
                "fit/src/b.rs",
                &format!("let x = 1; // {write}(p)\nstd::{write}(p, b)?;"),
            ),
            file("barytrack/src/c.rs", &format!("{create}(p)")),
            file("README.md", &format!("{create}")),
        ];
        let found: Vec<String> = code_uses(&files, FILE_WRITING_CALLS)
            .iter()
            .map(ToString::to_string)
            .collect();
        assert_eq!(
            found,
            [
                format!("runtime/examples/a.rs:2: {create}"),
                format!("fit/src/b.rs:2: {write}")
            ]
        );
    }
}
