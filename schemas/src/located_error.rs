//! The one error of every hand-written TOML document (lens file, scene file, fit config):
//! the kind of document, the file as the user named it, the line where the parser or the
//! locator found the problem, the field path, the offending value and the rule broken.
//!
//! Printed as ``KIND `FILE`, line N: FIELD = VALUE: RULE``; the line, field and value are
//! left out where there is none.

use std::fmt;

use crate::error_text::{echo_explanation, echo_path, echo_value};
use crate::validated_toml::LocatedProblem;

/// Which kind of document a [`LocatedError`] is about; it opens the message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DocumentKind {
    /// A lens prescription (`schemas::lens`).
    LensFile,
    /// A scene of `flarefit export` (`schemas::scene`).
    SceneFile,
    /// A fit configuration (`schemas::fit_config`).
    FitConfig,
}

impl DocumentKind {
    /// The words that open the message: `lens file`, `scene file`, `fit config`.
    pub fn label(self) -> &'static str {
        match self {
            DocumentKind::LensFile => "lens file",
            DocumentKind::SceneFile => "scene file",
            DocumentKind::FitConfig => "fit config",
        }
    }
}

/// What went wrong with a document, located in its file.
#[derive(Debug, Clone, PartialEq)]
pub struct LocatedError {
    /// The kind of document.
    pub kind: DocumentKind,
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

impl LocatedError {
    /// The error of `problem` in `file`, a document of `kind`.
    pub fn located(kind: DocumentKind, file: &str, problem: LocatedProblem) -> LocatedError {
        LocatedError {
            kind,
            file: file.to_string(),
            line: problem.line,
            field: problem.field,
            value: problem.value,
            problem: problem.problem,
        }
    }
}

impl fmt::Display for LocatedError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} `{}`", self.kind.label(), echo_path(&self.file))?;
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

impl std::error::Error for LocatedError {}

#[cfg(test)]
mod tests {
    use super::*;

    fn error(kind: DocumentKind, line: Option<usize>, field: &str, value: &str) -> LocatedError {
        LocatedError {
            kind,
            file: "my.toml".to_string(),
            line,
            field: field.to_string(),
            value: value.to_string(),
            problem: "refractive index must be ≥ 1".to_string(),
        }
    }

    #[test]
    fn every_kind_prints_file_line_field_value_and_rule() {
        assert_eq!(
            error(DocumentKind::LensFile, Some(20), "interface[0].n_d", "0.9").to_string(),
            "lens file `my.toml`, line 20: interface[0].n_d = 0.9: refractive index must be ≥ 1"
        );
        assert_eq!(
            error(DocumentKind::SceneFile, Some(3), "budget.sensor_px", "").to_string(),
            "scene file `my.toml`, line 3: budget.sensor_px: refractive index must be ≥ 1"
        );
        assert_eq!(
            error(DocumentKind::FitConfig, None, "", "").to_string(),
            "fit config `my.toml`: refractive index must be ≥ 1"
        );
    }

    #[test]
    fn a_located_problem_keeps_its_line_field_and_value() {
        let problem = LocatedProblem {
            line: Some(7),
            field: "grid".to_string(),
            value: "2".to_string(),
            problem: "must be 4 to 1024".to_string(),
        };
        let located = LocatedError::located(DocumentKind::FitConfig, "fit.toml", problem);
        assert_eq!(
            located.to_string(),
            "fit config `fit.toml`, line 7: grid = 2: must be 4 to 1024"
        );
    }
}
