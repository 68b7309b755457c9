//! A rule broken by a parsed document (lens, scene or fit config), before it is located in
//! the source: the field path, the value and the rule. [`crate::validated_toml`] adds the
//! line and [`crate::located_error`] the file.

use std::fmt;

/// A rule broken by a parsed document, before it is located in the source.
#[derive(Debug, Clone, PartialEq)]
pub struct RuleViolation {
    /// The field path, e.g. `interface[3].semi_aperture_mm`.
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
