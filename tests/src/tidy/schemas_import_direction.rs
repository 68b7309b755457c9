//! Imports inside `schemas` run one way. Scene and fit-config validation share the located
//! error path (`rule_violation`, `validated_toml`, `located_error`) and never import the
//! lens format; the coefficient table encodes one way: the in-memory ghost
//! (`ghost_table.rs`) knows nothing of its encoding, and the encoder's arithmetic
//! (`coefficient_stream.rs`, `coefficient_quantization.rs`) knows no table type.

use super::code_search::{code_uses, CodeUse};
use super::repository_files::RepositoryFile;

/// (importing file or folder, names its code must not use). Names are written in pieces
/// so that this file does not match its own search.
pub const FORBIDDEN_IMPORTS: &[(&str, &[&str])] = &[
    ("schemas/src/scene/", &[concat!("crate::", "lens")]),
    ("schemas/src/fit_config.rs", &[concat!("crate::", "lens")]),
    (
        "schemas/src/validated_toml.rs",
        &[concat!("crate::", "lens")],
    ),
    (
        "schemas/src/located_error.rs",
        &[concat!("crate::", "lens")],
    ),
    (
        "schemas/src/rule_violation.rs",
        &[concat!("crate::", "lens")],
    ),
    (
        "schemas/src/coefficient_table/ghost_table.rs",
        &[
            concat!("encoded_", "ghost_table"),
            concat!("Encoded", "GhostTable"),
            concat!("coefficient_", "stream"),
        ],
    ),
    (
        "schemas/src/coefficient_table/coefficient_stream.rs",
        &[concat!("ghost_", "table"), concat!("Ghost", "Table")],
    ),
    (
        "schemas/src/coefficient_table/coefficient_quantization.rs",
        &[concat!("ghost_", "table"), concat!("Ghost", "Table")],
    ),
];

/// Every use, in code (not comments), of a name its file must not use.
pub fn imports_against_the_direction(files: &[RepositoryFile]) -> Vec<CodeUse> {
    FORBIDDEN_IMPORTS
        .iter()
        .flat_map(|&(importer, names)| {
            code_uses(files, names)
                .into_iter()
                .filter(move |u| u.file.starts_with(importer))
        })
        .collect()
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
    fn imports_against_the_direction_are_found_and_comments_are_not() {
        let lens = concat!("crate::", "lens");
        let files = [
            file(
                "schemas/src/scene/scene_validation.rs",
                &format!("use {lens}::x;"),
            ),
            file(
                "schemas/src/lens/lens_validation.rs",
                &format!("use {lens}::x;"),
            ),
            file(
                "schemas/src/coefficient_table/coefficient_quantization.rs",
                &format!("//! used by {}\nuse x;", concat!("ghost_", "table")),
            ),
            file(
                "schemas/src/coefficient_table/ghost_table.rs",
                &format!("use super::{}::E;", concat!("encoded_", "ghost_table")),
            ),
        ];
        let found: Vec<String> = imports_against_the_direction(&files)
            .iter()
            .map(ToString::to_string)
            .collect();
        assert_eq!(
            found,
            [
                format!("schemas/src/scene/scene_validation.rs:1: {lens}"),
                format!(
                    "schemas/src/coefficient_table/ghost_table.rs:1: {}",
                    concat!("encoded_", "ghost_table")
                ),
            ]
        );
    }
}
