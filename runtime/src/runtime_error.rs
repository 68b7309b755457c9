//! Errors of the runtime: bad tables, bad settings, and GPU failures.

use flarefit_schemas::coefficient_table::TableError;

/// Everything that can go wrong in the runtime; every variant names the field or the
/// resource and the value.
#[derive(Debug, thiserror::Error)]
pub enum RuntimeError {
    /// The table failed to load or to validate.
    #[error(transparent)]
    Table(#[from] TableError),
    /// A setting is out of its range.
    #[error("{field} = {value}: {problem}")]
    InvalidSetting {
        /// The setting, e.g. `grid_size`.
        field: String,
        /// Its value as given.
        value: String,
        /// The rule it breaks.
        problem: String,
    },
    /// The table needs more than the GPU implementation supports (e.g. monomials per ghost).
    #[error("{what}: {value} exceeds the GPU limit {limit}")]
    GpuCapacity {
        /// What was too large.
        what: String,
        /// Its value.
        value: u64,
        /// The limit.
        limit: u64,
    },
    /// A GPU operation failed (adapter, device, mapping, validation).
    #[error("GPU: {0}")]
    Gpu(String),
}

impl RuntimeError {
    /// An [`RuntimeError::InvalidSetting`].
    pub fn setting(field: &str, value: impl ToString, problem: impl ToString) -> RuntimeError {
        RuntimeError::InvalidSetting {
            field: field.to_string(),
            value: value.to_string(),
            problem: problem.to_string(),
        }
    }
}
