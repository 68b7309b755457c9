//! Errors of importing and exporting foreign lens formats. Each names the file, the place in
//! it (a 1-based line for the text formats, a 0-based `<element>` index for XML), the field
//! and the offending value.

use std::fmt;

use flarefit_schemas::rule_violation::RuleViolation;

/// Where in a source file a problem sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SourcePlace {
    /// A 1-based line of a text format (TSV, pbrt `.dat`, or an XML syntax error).
    Line(usize),
    /// A 0-based `<element>` of a LensFlareFramework XML file.
    Element(usize),
    /// The file as a whole (a file-level field, or nothing more precise).
    File,
}

impl SourcePlace {
    /// `", line 12"`, `", element[3]"` or `""`: what follows the file name in a message.
    pub fn suffix(&self) -> String {
        match self {
            SourcePlace::Line(line) => format!(", line {line}"),
            SourcePlace::Element(index) => format!(", element[{index}]"),
            SourcePlace::File => String::new(),
        }
    }
}

impl fmt::Display for SourcePlace {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SourcePlace::Line(line) => write!(f, "line {line}"),
            SourcePlace::Element(index) => write!(f, "element[{index}]"),
            SourcePlace::File => write!(f, "the whole file"),
        }
    }
}

/// What went wrong while importing, merging or exporting a lens.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ImportError {
    /// The file could not be read.
    #[error("cannot read `{file}`: {message}")]
    Read {
        /// The file as the user named it.
        file: String,
        /// The operating system's message.
        message: String,
    },
    /// The file is not well-formed in its format (for example broken XML).
    #[error("`{file}`{}: {problem}", .place.suffix())]
    Syntax {
        /// The file as the user named it.
        file: String,
        /// Where the parser stopped.
        place: SourcePlace,
        /// The parser's message.
        problem: String,
    },
    /// One field holds a value that cannot be used.
    #[error("`{file}`{}: {field} = `{value}`: {problem}", .place.suffix())]
    Field {
        /// The file as the user named it.
        file: String,
        /// The line or element of the field.
        place: SourcePlace,
        /// The field: a column or tag name, or a lens-file path such as
        /// `interface[3].semi_aperture_mm` when the converted lens breaks a rule.
        field: String,
        /// The offending value as written.
        value: String,
        /// What rule the value breaks.
        problem: String,
    },
    /// The file as a whole does not describe a lens (no stop, no rows, unknown format).
    #[error("`{file}`: {problem}")]
    File {
        /// The file as the user named it.
        file: String,
        /// What is missing or contradictory.
        problem: String,
    },
    /// The positions given to [`super::merge_zoom_positions`] are not one zoom lens.
    #[error("zoom lens `{name}`: {problem}")]
    Zoom {
        /// Name of the zoom lens being assembled.
        name: String,
        /// What differs between the positions.
        problem: String,
    },
    /// The lens cannot be written in the requested format.
    #[error("cannot export lens `{name}` as {format}: {problem}")]
    Export {
        /// Name of the lens.
        name: String,
        /// The target format.
        format: String,
        /// What the format cannot express.
        problem: String,
    },
}

impl ImportError {
    /// A [`ImportError::Field`] error.
    pub fn field(
        file: &str,
        place: SourcePlace,
        field: impl Into<String>,
        value: impl fmt::Display,
        problem: impl Into<String>,
    ) -> ImportError {
        ImportError::Field {
            file: file.to_string(),
            place,
            field: field.into(),
            value: value.to_string(),
            problem: problem.into(),
        }
    }

    /// A [`ImportError::File`] error.
    pub fn file(file: &str, problem: impl Into<String>) -> ImportError {
        ImportError::File {
            file: file.to_string(),
            problem: problem.into(),
        }
    }

    /// The place the error points at, when it points into a file.
    pub fn place(&self) -> Option<SourcePlace> {
        match self {
            ImportError::Syntax { place, .. } | ImportError::Field { place, .. } => Some(*place),
            _ => None,
        }
    }
}

/// Turns a rule broken by a converted lens into an error that points at the source: the
/// interface index of the violated field (`interface[3]...`) is mapped to its row or element
/// by `place_of_interface`.
pub fn violation_to_import_error(
    file: &str,
    violation: RuleViolation,
    place_of_interface: impl Fn(usize) -> SourcePlace,
) -> ImportError {
    let place =
        interface_index_of_field(&violation.field).map_or(SourcePlace::File, place_of_interface);
    ImportError::Field {
        file: file.to_string(),
        place,
        field: violation.field,
        value: violation.value,
        problem: format!("the converted lens breaks a rule: {}", violation.problem),
    }
}

/// The `N` of a field path that starts with `interface[N]`.
fn interface_index_of_field(field: &str) -> Option<usize> {
    let rest = field.strip_prefix("interface[")?;
    let close = rest.find(']')?;
    rest[..close].parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_file_place_field_and_value() {
        let error = ImportError::field(
            "a.tsv",
            SourcePlace::Line(7),
            "radius_mm",
            "4x",
            "is not a number",
        );
        assert_eq!(
            error.to_string(),
            "`a.tsv`, line 7: radius_mm = `4x`: is not a number"
        );
        let error = ImportError::field(
            "b.xml",
            SourcePlace::Element(3),
            "height",
            "-1",
            "must be > 0",
        );
        assert_eq!(
            error.to_string(),
            "`b.xml`, element[3]: height = `-1`: must be > 0"
        );
        let error = ImportError::field(
            "b.xml",
            SourcePlace::File,
            "filmWidth",
            "x",
            "is not a number",
        );
        assert_eq!(
            error.to_string(),
            "`b.xml`: filmWidth = `x`: is not a number"
        );
    }

    #[test]
    fn violations_point_at_the_interface_row() {
        let violation = RuleViolation::new("interface[2].semi_aperture_mm", 41.0, "too wide");
        let error = violation_to_import_error("c.tsv", violation, |i| SourcePlace::Line(10 + i));
        assert_eq!(error.place(), Some(SourcePlace::Line(12)));
        assert!(
            error
                .to_string()
                .contains("interface[2].semi_aperture_mm = `41`"),
            "{error}"
        );
        let violation = RuleViolation::new("sensor.width_mm", -1.0, "must be > 0");
        let error = violation_to_import_error("c.tsv", violation, |i| SourcePlace::Line(10 + i));
        assert_eq!(error.place(), Some(SourcePlace::File));
    }
}
