//! The command layer sits on top: no library module of `fit` imports `crate::commands`.
//! Commands parse arguments and print; what they compute lives in library modules
//! (`rendering/`, `validation/`, `fitting/`, ...), which validation, the bench commands and
//! other crates' tests can then use without depending on a command line.

use super::code_search::{code_uses, CodeUse};
use super::repository_files::RepositoryFile;

/// The command layer: the command modules, the clap types and the binary's `main`.
pub const COMMAND_LAYER: &[&str] = &["fit/src/commands/", "fit/src/cli.rs", "fit/src/main.rs"];

/// The library modules checked: every file of `fit/src` outside [`COMMAND_LAYER`].
pub const LIBRARY_FOLDER: &str = "fit/src/";

/// Paths into the command layer as code writes them. (Written in pieces so that this file
/// does not match its own search.)
pub const COMMAND_PATHS: &[&str] = &[
    concat!("crate::", "commands"),
    concat!("super::", "commands"),
    concat!("flarefit::", "commands"),
    concat!("crate::", "cli"),
    concat!("super::", "cli"),
];

/// True for a library module of `fit`.
fn is_library_module(file: &str) -> bool {
    file.starts_with(LIBRARY_FOLDER) && !COMMAND_LAYER.iter().any(|layer| file.starts_with(layer))
}

/// Every use of a [`COMMAND_PATHS`] path in the code (not comments) of a library module.
pub fn library_imports_of_commands(files: &[RepositoryFile]) -> Vec<CodeUse> {
    code_uses(files, COMMAND_PATHS)
        .into_iter()
        .filter(|u| is_library_module(&u.file))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(relative: &str, text: String) -> RepositoryFile {
        RepositoryFile {
            relative: relative.into(),
            text,
        }
    }

    #[test]
    fn only_library_modules_importing_commands_are_found() {
        let import = format!("use {}::render_command::run;", COMMAND_PATHS[0]);
        let files = [
            file("fit/src/validation/a.rs", format!("use x;\n{import}")),
            file("fit/src/commands/bench_all.rs", import.clone()),
            file("fit/src/cli.rs", import.clone()),
            file("fit/src/main.rs", import.clone()),
            file("fit/src/rendering/b.rs", format!("//! see {import}")),
            file("fit/tests/c.rs", import.clone()),
            file(
                "fit/src/export/d.rs",
                format!("use {}::bench_render;", COMMAND_PATHS[1]),
            ),
        ];
        let found: Vec<String> = library_imports_of_commands(&files)
            .iter()
            .map(ToString::to_string)
            .collect();
        assert_eq!(
            found,
            [
                format!("fit/src/validation/a.rs:2: {}", COMMAND_PATHS[0]),
                format!("fit/src/export/d.rs:1: {}", COMMAND_PATHS[1]),
            ]
        );
    }
}
