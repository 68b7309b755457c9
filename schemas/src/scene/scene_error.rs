//! Errors of reading and validating a scene file: the file, the line where the TOML
//! parser or the locator found the field, the field path and the offending value.

use std::fmt;

use crate::error_text::{echo_explanation, echo_path, echo_value};

/// What went wrong with a scene file.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneError {
    /// The file as the user named it.
    pub file: String,
    /// 1-based line of the field, when it could be located.
    pub line: Option<usize>,
    /// The field path, e.g. `budget.sensor_px` (empty for whole-file errors).
    pub field: String,
    /// The offending value as written (empty when there is none).
    pub value: String,
    /// What rule the value breaks.
    pub problem: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "scene file `{}`", echo_path(&self.file))?;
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

impl std::error::Error for SceneError {}

impl SceneError {
    /// The error of `problem` in `file`.
    pub fn located(file: &str, problem: crate::validated_toml::LocatedProblem) -> SceneError {
        SceneError {
            file: file.to_string(),
            line: problem.line,
            field: problem.field,
            value: problem.value,
            problem: problem.problem,
        }
    }
}
