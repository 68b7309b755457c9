//! What semantic validation found wrong with a decoded table or dataset, naming the field
//! (a path such as `ghost 3 (interfaces 7,2).coefficients[12]`) and the value.

use std::fmt::Display;

/// One semantic problem in a decoded table or dataset. The file name is added by the
/// format's own error type.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ValidationProblem {
    /// An array's length disagrees with the sizes given elsewhere (zones, wavelengths,
    /// outputs, terms).
    #[error("{field} has {found} entries, expected {expected} ({rule})")]
    LengthMismatch {
        /// Path of the array.
        field: String,
        /// Length the other fields imply.
        expected: usize,
        /// Length found.
        found: usize,
        /// How `expected` follows from the other fields.
        rule: String,
    },
    /// A NaN or infinite number.
    #[error("{field} is {value}, expected a finite number")]
    NonFinite {
        /// Path of the number.
        field: String,
        /// The value.
        value: f64,
    },
    /// A number or index outside its allowed range.
    #[error("{field} is {value}, allowed: {allowed}")]
    OutOfRange {
        /// Path of the number.
        field: String,
        /// The value, as text.
        value: String,
        /// The allowed range, as text.
        allowed: String,
    },
    /// Any other broken rule (ordering, duplicates, unused entries).
    #[error("{field}: {problem}")]
    Invalid {
        /// Path of the field.
        field: String,
        /// What is wrong.
        problem: String,
    },
}

/// `Err(LengthMismatch)` unless `found == expected`. The closures run only on failure.
pub(crate) fn require_length(
    found: usize,
    expected: usize,
    field: impl FnOnce() -> String,
    rule: impl FnOnce() -> String,
) -> Result<(), ValidationProblem> {
    if found == expected {
        return Ok(());
    }
    Err(ValidationProblem::LengthMismatch {
        field: field(),
        expected,
        found,
        rule: rule(),
    })
}

/// `Err(NonFinite)` unless `value` is finite.
pub(crate) fn require_finite(
    value: f64,
    field: impl FnOnce() -> String,
) -> Result<(), ValidationProblem> {
    if value.is_finite() {
        return Ok(());
    }
    Err(ValidationProblem::NonFinite {
        field: field(),
        value,
    })
}

/// `Err(NonFinite)` for a non-finite value, then `Err(OutOfRange)` unless `in_range(value)`.
pub(crate) fn require_finite_in(
    value: f64,
    in_range: impl FnOnce(f64) -> bool,
    allowed: &str,
    field: impl FnOnce() -> String,
) -> Result<(), ValidationProblem> {
    if !value.is_finite() {
        return Err(ValidationProblem::NonFinite {
            field: field(),
            value,
        });
    }
    if in_range(value) {
        return Ok(());
    }
    Err(ValidationProblem::OutOfRange {
        field: field(),
        value: value.to_string(),
        allowed: allowed.to_string(),
    })
}

/// `Err(OutOfRange)` unless `in_range`.
pub(crate) fn require_in_range(
    in_range: bool,
    value: impl Display,
    allowed: impl FnOnce() -> String,
    field: impl FnOnce() -> String,
) -> Result<(), ValidationProblem> {
    if in_range {
        return Ok(());
    }
    Err(ValidationProblem::OutOfRange {
        field: field(),
        value: value.to_string(),
        allowed: allowed(),
    })
}

/// `Err(Invalid)` unless `holds`.
pub(crate) fn require(
    holds: bool,
    field: impl FnOnce() -> String,
    problem: impl FnOnce() -> String,
) -> Result<(), ValidationProblem> {
    if holds {
        return Ok(());
    }
    Err(ValidationProblem::Invalid {
        field: field(),
        problem: problem(),
    })
}
