//! Cross-crate integration tests live in `tests/tests/`. This library holds what they share:
//! [`tidy`], the checks of the repository's own rules that `tests/tests/tidy.rs` runs.

pub mod tidy;
