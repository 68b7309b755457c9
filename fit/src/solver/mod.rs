//! Problem-independent greedy sparse polynomial solver, after Bodonyi, Csoba & Kunkli
//! (2025), "Real-time ray transfer for lens flare rendering using sparse polynomials".
//!
//! For one ghost and one scalar output, every system θ (incidence-angle zone ×
//! wavelength) has samples with inputs u ∈ R⁴ (scaled to about [−1, 1]), targets y and
//! weights w ≥ 0. All systems share one monomial set {v_k(u) = Π_j u_j^{l_kj}}; each has
//! its own coefficients from weighted least squares. The search minimizes
//! Ω = Σ_θ ω(θ)² / |Θ| with ω(θ) = Σ_r w(r) (ŷ(r) − y(r))² / |θ|, where |θ| counts the
//! samples with w > 0 (samples with w = 0 take no part at all).
//!
//! Search: from the best single monomial, each round predicts every move for every system
//! from the current factorizations, sums the predictions in system order, refits the best
//! few exactly and accepts a move on its exact Ω. Moves: add a neighbour of the set (or
//! the next pure power), raise or lower one exponent in place, drop a term, and at the term
//! budget replace any term by a candidate. Candidates start one exponent step from the set
//! and widen to `max_reach` steps only when nothing nearer helps. An optional parity
//! restriction in u_0 = x_p (`GreedyConfig::parity_in_first_input`) keeps every monomial
//! odd or even in x_p.
//!
//! Numerics: f64 throughout; Householder QR of √w·V per system, extended one column at a
//! time (never the normal equations); candidates scored in O(n·k) each by orthogonalizing
//! against the current basis and projecting the residual, falling back to the reflectors
//! for nearly dependent columns; Givens rotations on the small R factor for removals;
//! Tikhonov regularization (still by QR) for ill-conditioned, under-sampled and empty
//! systems, which are flagged; results bit-identical whatever the thread count (and with
//! or without AVX2, which the hot loops use when the CPU has it).
//!
//! Entry points: [`greedy_fit`], [`greedy_fit_from`], [`fit_coefficients`] and, for the
//! outputs of one block sharing its input powers, [`fit_coefficients_on_block`].

mod block_powers;
mod candidate_scoring;
mod fit_system;
mod fixed_set_fit;
mod greedy_config;
mod greedy_moves;
mod greedy_result;
mod greedy_search;
mod heavier_rows_refit;
mod incremental_qr;
mod monomial;
mod objective;
mod parity;
mod power_table;
mod prepared_system;
mod set_evaluation;
mod solver_error;
mod system_flag;
mod vector_kernels;
mod weighted_least_squares;

pub use block_powers::{BlockPowers, BlockSystem};
pub use fit_system::FitSystem;
pub use fixed_set_fit::{fit_coefficients, fit_coefficients_on_block};
pub use greedy_config::{GreedyConfig, MAX_SUPPORTED_EXPONENT};
pub use greedy_result::{AcceptedMove, CoefficientFit, GreedyFit, MoveKind, StopReason};
pub use greedy_search::{greedy_fit, greedy_fit_from};
pub use heavier_rows_refit::{
    fit_coefficients_on_block_with_factor, refit_with_heavier_rows, HeavierRows, TriangularFactor,
};
pub use monomial::{evaluate_polynomial, Monomial, INPUT_COUNT};
pub use parity::Parity;
pub use solver_error::{FitSystemError, SolverError};
pub use system_flag::SystemFlag;

#[cfg(test)]
mod tests;
