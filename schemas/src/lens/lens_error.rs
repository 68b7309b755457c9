//! Errors of reading and validating a lens file. Each names the file, the line where the
//! TOML parser or the locator could find it, the field path and the offending value.

use std::fmt;

use crate::error_text::{echo_explanation, echo_path, echo_value};

/// What went wrong with a lens file.
#[derive(Debug, Clone, PartialEq)]
pub struct LensError {
    /// The file as the user named it (or `<string>`).
    pub file: String,
    /// 1-based line of the field, when it could be located.
    pub line: Option<usize>,
    /// The field path, e.g. `interface[3].semi_aperture_mm` (empty for whole-file errors).
    pub field: String,
    /// The offending value as written (empty when there is none).
    pub value: String,
    /// What rule the value breaks.
    pub problem: String,
}

impl fmt::Display for LensError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "lens file `{}`", echo_path(&self.file))?;
        if let Some(line) = self.line {
            write!(f, ", line {line}")?;
        }
        if !self.field.is_empty() {
            write!(f, ": {}", echo_value(&self.field))?;
            if !self.value.is_empty() {
                write!(f, " = {}", echo_value(&self.value))?;
            }
        }
        write!(f, ": {}", echo_explanation(&self.problem))
    }
}

impl std::error::Error for LensError {}

impl LensError {
    /// The error of `problem` in `file`.
    pub fn located(file: &str, problem: crate::validated_toml::LocatedProblem) -> LensError {
        LensError {
            file: file.to_string(),
            line: problem.line,
            field: problem.field,
            value: problem.value,
            problem: problem.problem,
        }
    }
}

/// A rule broken by a parsed lens file, before it is located in the source.
#[derive(Debug, Clone, PartialEq)]
pub struct RuleViolation {
    /// The field path.
    pub field: String,
    /// The offending value.
    pub value: String,
    /// The rule.
    pub problem: String,
}

impl RuleViolation {
    /// A violation of `field` holding `value`.
    pub fn new(
        field: impl Into<String>,
        value: impl fmt::Display,
        problem: impl Into<String>,
    ) -> Self {
        RuleViolation {
            field: field.into(),
            value: value.to_string(),
            problem: problem.into(),
        }
    }
}
