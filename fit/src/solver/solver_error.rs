//! Errors of the sparse polynomial solver. Bad input is reported with the system, sample,
//! field and value; the solver never panics on input.

use thiserror::Error;

/// What is wrong with one [`FitSystem`](super::FitSystem).
#[derive(Clone, Debug, PartialEq, Error)]
pub enum FitSystemError {
    /// `targets` or `weights` does not have one entry per input sample.
    #[error("field `{field}` has {found} entries, expected {expected} (one per input sample)")]
    LengthMismatch {
        field: &'static str,
        expected: usize,
        found: usize,
    },
    /// An input coordinate is NaN or infinite.
    #[error("field `inputs`: sample {sample}, input {input} is {value} (must be finite)")]
    NonFiniteInput {
        sample: usize,
        input: usize,
        value: f64,
    },
    /// A target is NaN or infinite.
    #[error("field `targets`: sample {sample} is {value} (must be finite)")]
    NonFiniteTarget { sample: usize, value: f64 },
    /// A weight is negative, NaN or infinite.
    #[error("field `weights`: sample {sample} is {value} (must be finite and >= 0)")]
    InvalidWeight { sample: usize, value: f64 },
    /// A system over a block names a row the block does not have.
    #[error("field `rows`: sample {sample} is row {row}, but the block has {block_rows} rows")]
    RowOutsideBlock {
        sample: usize,
        row: usize,
        block_rows: usize,
    },
    /// Inputs, targets or weights are so large that the weighted design matrix or its
    /// squared norms would overflow f64 (inputs should be scaled to about [−1, 1]).
    #[error(
        "inputs, targets or weights too large: {quantity} = {value} would overflow f64 \
         (scale inputs to about [-1, 1])"
    )]
    MagnitudeOverflow { quantity: &'static str, value: f64 },
}

/// Errors returned by [`greedy_fit`](super::greedy_fit) and
/// [`fit_coefficients`](super::fit_coefficients).
#[derive(Clone, Debug, PartialEq, Error)]
pub enum SolverError {
    /// No systems were given.
    #[error("no polynomial systems to fit")]
    NoSystems,
    /// One system's data is invalid.
    #[error("system {system}: {error}")]
    InvalidSystem {
        system: usize,
        #[source]
        error: FitSystemError,
    },
    /// A configuration field is out of range.
    #[error("GreedyConfig field `{field}` = {value}: {requirement}")]
    InvalidConfig {
        field: &'static str,
        value: String,
        requirement: &'static str,
    },
    /// A fixed monomial set given to the solver is unusable.
    #[error("invalid monomial set: {reason}")]
    InvalidMonomialSet { reason: String },
    /// No monomial satisfies the start-degree, exponent and parity restrictions.
    #[error(
        "no admissible start monomial: none of degree <= {start_max_degree} with exponents \
         <= {max_exponent} satisfies the parity restriction"
    )]
    NoAdmissibleStart {
        start_max_degree: u8,
        max_exponent: u8,
    },
    /// A solve produced a non-finite value (should not happen; reported instead of NaN).
    #[error("system {system}: numerical failure: {detail}")]
    NumericalFailure { system: usize, detail: &'static str },
}
