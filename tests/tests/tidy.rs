//! The repository's own rules, checked on its files in the manner of rust-analyzer's tidy
//! tests (the checks are in `flarefit_integration_tests::tidy`; the exemptions, each with
//! its reason, are here). A new violation fails, and so does an exemption nothing needs any
//! more.

use std::collections::BTreeSet;

use clap::CommandFactory;

use flarefit_integration_tests::tidy::code_search::{
    code_uses, CodeUse, BINCODE_USES, FILE_WRITING_CALLS,
};
use flarefit_integration_tests::tidy::crate_dependencies::{dependency_closure, workspace_crates};
use flarefit_integration_tests::tidy::design_sections::{markdown_headings, section_citations};
use flarefit_integration_tests::tidy::gpu_requirement::{
    adapter_requests_ignoring_the_requirement, ci_requires_gpu,
};
use flarefit_integration_tests::tidy::library_command_imports::library_imports_of_commands;
use flarefit_integration_tests::tidy::outside_paths::outside_references;
use flarefit_integration_tests::tidy::repository_files::{
    repository_files, repository_root, RepositoryFile,
};
use flarefit_integration_tests::tidy::schemas_import_direction::imports_against_the_direction;

fn checked_files() -> Vec<RepositoryFile> {
    let files = repository_files(&repository_root()).unwrap();
    assert!(
        files.iter().any(|f| f.relative == "lenses/src/library.rs"),
        "the walk found the sources"
    );
    files
}

/// The one file that may write files directly: the atomic write itself (and its tests).
const ATOMIC_WRITE_FILE: &str = "schemas/src/atomic_write.rs";

/// (file, call) pairs exempt from "no file is written except through atomic_write", one
/// entry per use.
const DIRECT_WRITES_ALLOWED: &[(&str, &str, &str)] = &[
    (
        "schemas/src/coefficient_table/tests_corruption.rs",
        concat!("File", "::create"),
        "a sparse file past the size limit, made with set_len: its bytes cannot be written",
    ),
    (
        "schemas/src/dataset/tests_dataset_corruption.rs",
        concat!("File", "::create"),
        "a sparse file past the size limit, made with set_len: its bytes cannot be written",
    ),
];

/// (file, path) pairs exempt from "nothing refers to a path outside the repository".
const OUTSIDE_PATHS_ALLOWED: &[(&str, &str, &str)] = &[
    (
        "schemas/src/dataset/tests_manifest.rs",
        concat!("..", "/escape.ffd"),
        "a manifest entry that tries to leave the dataset folder; the test checks it is rejected",
    ),
    (
        "schemas/src/file_name_rule.rs",
        concat!("..", "/../escaped-lens"),
        "a hostile lens name; the test checks the name rule refuses it",
    ),
    (
        "fit/tests/adversarial_inputs.rs",
        concat!("..", "/../escaped-lens"),
        "a hostile lens name written into a lens file; the test checks batch refuses it",
    ),
    (
        "fit/tests/adversarial_inputs.rs",
        concat!("..", "/../escaped-lens"),
        "the same name, expected in the located error message",
    ),
    (
        "fit/tests/adversarial_inputs.rs",
        concat!("..", "/up"),
        "a hostile lens name; the test checks batch refuses it",
    ),
    (
        "schemas/src/file_name_rule.rs",
        concat!("..", "/x.fft"),
        "a hostile output name; the test checks it cannot leave its directory",
    ),
    (
        "schemas/src/lens/tests_adversarial.rs",
        concat!("..", "/../escaped-lens"),
        "a hostile lens name; the test checks lens validation refuses it",
    ),
    (
        "schemas/src/lens/tests_adversarial.rs",
        concat!("..", "/up"),
        "a hostile lens name; the test checks lens validation refuses it",
    ),
];

#[test]
fn no_source_test_or_doc_names_a_path_outside_the_repository() {
    let found = outside_references(&repository_root(), &checked_files());
    let (allowed, violations): (Vec<_>, Vec<_>) = found.into_iter().partition(|r| {
        OUTSIDE_PATHS_ALLOWED
            .iter()
            .any(|&(file, path, _)| r.file == file && r.path == path)
    });
    let report: Vec<String> = violations.iter().map(ToString::to_string).collect();
    assert!(report.is_empty(), "{}", report.join("\n"));
    assert_eq!(
        allowed.len(),
        OUTSIDE_PATHS_ALLOWED.len(),
        "an exemption is no longer needed: {allowed:?}"
    );
}

#[test]
fn files_are_written_only_through_atomic_write() {
    let uses: Vec<CodeUse> = code_uses(&checked_files(), FILE_WRITING_CALLS)
        .into_iter()
        .filter(|u| u.file != ATOMIC_WRITE_FILE)
        .collect();
    let mut found: Vec<(&str, &str)> = uses.iter().map(|u| (u.file.as_str(), u.name)).collect();
    found.sort();
    let mut allowed: Vec<(&str, &str)> = DIRECT_WRITES_ALLOWED
        .iter()
        .map(|&(file, call, _)| (file, call))
        .collect();
    allowed.sort();
    let report: Vec<String> = uses.iter().map(ToString::to_string).collect();
    assert_eq!(
        found,
        allowed,
        "write files through flarefit_schemas::atomic_write::write_atomically:\n{}",
        report.join("\n")
    );
}

#[test]
fn bincode_is_called_only_in_the_codec() {
    let uses = code_uses(&checked_files(), BINCODE_USES);
    let outside: Vec<String> = uses
        .iter()
        .filter(|u| u.file != "schemas/src/codec.rs")
        .map(ToString::to_string)
        .collect();
    assert!(outside.is_empty(), "{}", outside.join("\n"));
    assert!(
        !uses.is_empty(),
        "the codec uses bincode, so the search must see it"
    );

    let crates = workspace_crates(&repository_root()).unwrap();
    let declaring: Vec<&str> = crates
        .iter()
        .filter(|c| c.dependencies.contains("bincode") || c.dev_dependencies.contains("bincode"))
        .map(|c| c.name.as_str())
        .collect();
    assert_eq!(declaring, ["flarefit-schemas"]);
}

#[test]
fn library_modules_never_import_the_command_layer() {
    let files = checked_files();
    let found: Vec<String> = library_imports_of_commands(&files)
        .iter()
        .map(ToString::to_string)
        .collect();
    assert!(
        found.is_empty(),
        "move what these use into a library module (e.g. fit/src/rendering/):\n{}",
        found.join("\n")
    );
}

#[test]
fn schemas_imports_run_one_way() {
    let found: Vec<String> = imports_against_the_direction(&checked_files())
        .iter()
        .map(ToString::to_string)
        .collect();
    assert!(found.is_empty(), "{}", found.join("\n"));
}

#[test]
fn runtime_never_depends_on_lenses_fit_or_bevy() {
    let crates = workspace_crates(&repository_root()).unwrap();
    let closure = dependency_closure(&crates, "flarefit-runtime");
    assert!(
        closure.contains("flarefit-schemas") && closure.contains("wgpu"),
        "{closure:?}"
    );
    for forbidden in ["flarefit-lenses", "flarefit", "flarefit-bevy"] {
        assert!(
            !closure.contains(forbidden),
            "runtime reaches {forbidden}: {closure:?}"
        );
    }
    // A game on another engine must not compile Bevy.
    let bevy: Vec<&String> = closure.iter().filter(|d| d.starts_with("bevy")).collect();
    assert!(bevy.is_empty(), "runtime reaches {bevy:?}");
    let integration = dependency_closure(&crates, "flarefit-bevy");
    assert!(
        integration.contains("flarefit-runtime") && integration.contains("bevy_render"),
        "{integration:?}"
    );
}

#[test]
fn schemas_and_barytrack_depend_on_no_other_workspace_crate() {
    let crates = workspace_crates(&repository_root()).unwrap();
    let members: BTreeSet<String> = crates.iter().map(|c| c.name.clone()).collect();
    assert_eq!(members.len(), 7, "{members:?}");
    for name in ["flarefit-schemas", "barytrack"] {
        let reached: Vec<String> = dependency_closure(&crates, name)
            .into_iter()
            .filter(|d| members.contains(d))
            .collect();
        assert!(reached.is_empty(), "{name} depends on {reached:?}");
    }
    for member in &crates {
        assert!(
            !dependency_closure(&crates, &member.name).contains("barytrack"),
            "{} depends on barytrack",
            member.name
        );
    }
}

#[test]
fn every_cited_design_section_exists() {
    let files = checked_files();
    let design = files
        .iter()
        .find(|f| f.relative == "DESIGN.md")
        .expect("DESIGN.md at the root");
    let headings = markdown_headings(&design.text);
    let citations = section_citations(&files);
    assert!(citations.len() >= 5, "{citations:?}");
    let missing: Vec<String> = citations
        .iter()
        .filter(|c| !headings.contains(&c.section))
        .map(|c| {
            format!(
                "{}:{}: no section \"{}\" in DESIGN.md",
                c.file, c.line, c.section
            )
        })
        .collect();
    assert!(
        missing.is_empty(),
        "{}\nheadings: {headings:?}",
        missing.join("\n")
    );
}

#[test]
fn a_skipped_gpu_test_fails_ci() {
    let files = checked_files();
    let silent = adapter_requests_ignoring_the_requirement(&files);
    assert!(
        silent.is_empty(),
        "GPU tests that skip without honouring FLAREFIT_REQUIRE_GPU: {silent:?}"
    );
    let ci = files
        .iter()
        .find(|f| f.relative == ".ci/run")
        .expect(".ci/run");
    assert!(
        ci_requires_gpu(&ci.text),
        ".ci/run must export FLAREFIT_REQUIRE_GPU=1 for the whole run"
    );
}

/// Every command path of the `flarefit` binary ("lens list", "bench render", ...): the
/// subcommands that have no subcommands of their own.
fn command_paths(command: &clap::Command, prefix: &str, paths: &mut Vec<String>) {
    for sub in command.get_subcommands().filter(|s| s.get_name() != "help") {
        let path = format!("{prefix}{}", sub.get_name());
        if sub.has_subcommands() {
            command_paths(sub, &format!("{path} "), paths);
        } else {
            paths.push(path);
        }
    }
}

#[test]
fn the_readme_command_table_lists_every_command() {
    let mut paths = Vec::new();
    command_paths(&flarefit::cli::Cli::command(), "", &mut paths);
    assert!(paths.contains(&"bench render".to_string()), "{paths:?}");
    let readme = std::fs::read_to_string(repository_root().join("README.md")).unwrap();
    let table: Vec<&str> = readme
        .lines()
        .filter(|l| l.starts_with("| `flarefit "))
        .collect();
    let missing: Vec<&String> = paths
        .iter()
        .filter(|path| {
            let written = format!("`flarefit {path}");
            !table.iter().any(|row| {
                row.contains(&format!("{written} ")) || row.contains(&format!("{written}`"))
            })
        })
        .collect();
    assert!(
        missing.is_empty(),
        "README's command table misses {missing:?}"
    );
}

#[test]
fn the_code_map_names_every_integration_test() {
    let architecture = std::fs::read_to_string(repository_root().join("ARCHITECTURE.md")).unwrap();
    let tests_folder = repository_root().join("tests/tests");
    let mut names: Vec<String> = std::fs::read_dir(&tests_folder)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".rs"))
        .collect();
    names.sort();
    assert!(names.len() >= 5, "{names:?}");
    let missing: Vec<&String> = names
        .iter()
        .filter(|n| !architecture.contains(&format!("`{n}`")))
        .collect();
    assert!(
        missing.is_empty(),
        "ARCHITECTURE.md's code map misses tests/tests/{missing:?}"
    );
}
