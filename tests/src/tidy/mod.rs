//! Checks that the repository keeps the rules ARCHITECTURE.md and DESIGN.md state, in the
//! manner of rust-analyzer's tidy tests. Each check reads the checkout's files and returns
//! every violation it finds, naming the file and line; `tests/tests/tidy.rs` holds the
//! policy (which files are exempt, and why) and asserts that nothing is left.

pub mod code_search;
pub mod crate_dependencies;
pub mod design_sections;
pub mod gpu_requirement;
pub mod library_command_imports;
pub mod outside_paths;
pub mod repository_files;
pub mod schemas_import_direction;
