//! Reading a TOML file into its serde types and validating it, with every problem located:
//! the parser's line, or the line of the field a validation rule names. Lens files and
//! scene files share this; [`crate::located_error::LocatedError`] adds the file and the kind
//! of document to the [`LocatedProblem`].

use std::path::Path;

use serde::de::DeserializeOwned;

use crate::codec::read_file_at_most;
use crate::error_text::echo_explanation;
use crate::input_limits::MAX_TEXT_FILE_BYTES;
use crate::rule_violation::RuleViolation;
use crate::source_location::{line_column_of_offset, locate_field};

/// A problem of a TOML file, without the file's name.
#[derive(Debug, Clone, PartialEq)]
pub struct LocatedProblem {
    /// 1-based line of the problem, when it could be located.
    pub line: Option<usize>,
    /// The field path (empty for whole-file problems).
    pub field: String,
    /// The offending value as written (empty when there is none).
    pub value: String,
    /// What is wrong.
    pub problem: String,
}

/// Parses `source` into a `T`, then runs `validate` on it.
pub fn parse_validated_toml<T: DeserializeOwned>(
    source: &str,
    validate: impl FnOnce(&T) -> Result<(), RuleViolation>,
) -> Result<T, LocatedProblem> {
    let value: T = toml::from_str(source).map_err(|error| LocatedProblem {
        line: error
            .span()
            .map(|span| line_column_of_offset(source, span.start).line),
        field: String::new(),
        value: String::new(),
        problem: echo_explanation(error.message()),
    })?;
    validate(&value).map_err(|violation| LocatedProblem {
        line: locate_field(source, &violation.field).map(|l| l.line),
        field: violation.field,
        value: violation.value,
        problem: violation.problem,
    })?;
    Ok(value)
}

/// The text of the file at `path`: a regular file of at most
/// [`MAX_TEXT_FILE_BYTES`], in UTF-8 (a pipe, a device or a larger file is refused before
/// reading).
pub fn read_toml_source(path: &Path) -> Result<String, LocatedProblem> {
    let problem = |problem: String| LocatedProblem {
        line: None,
        field: String::new(),
        value: String::new(),
        problem,
    };
    let bytes = read_file_at_most(path, MAX_TEXT_FILE_BYTES)
        .map_err(|error| problem(format!("cannot read: {error}")))?;
    String::from_utf8(bytes).map_err(|error| {
        problem(format!(
            "cannot read: not UTF-8 text (byte {})",
            error.utf8_error().valid_up_to()
        ))
    })
}

/// `Err` unless `value` is finite.
pub(crate) fn require_finite(field: &str, value: f64) -> Result<(), RuleViolation> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(RuleViolation::new(field, value, "must be a finite number"))
    }
}

/// `Err` unless `value` is finite and greater than 0.
pub(crate) fn require_positive(field: &str, value: f64) -> Result<(), RuleViolation> {
    require_finite(field, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(RuleViolation::new(field, value, "must be greater than 0"))
    }
}
