//! What the greedy search and the fixed-set fit return.

use super::monomial::Monomial;
use super::system_flag::SystemFlag;
use serde::{Deserialize, Serialize};

/// One move of the greedy search.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum MoveKind {
    /// Expansion: a new term joined the set.
    AddTerm { added: Monomial },
    /// Expansion in place: `term`'s exponent of `variable` was raised (by 2 for u_0 under
    /// a parity restriction), giving `result`.
    RaiseExponent {
        term: Monomial,
        variable: usize,
        result: Monomial,
    },
    /// Reduction in place: `term`'s exponent of `variable` was lowered, giving `result`.
    LowerExponent {
        term: Monomial,
        variable: usize,
        result: Monomial,
    },
    /// Reduction: a term was dropped without raising Ω beyond `drop_tolerance`.
    DropTerm { removed: Monomial },
    /// A term was replaced by a candidate (at the term budget).
    ReplaceTerm { removed: Monomial, added: Monomial },
    /// After convergence, a term was dropped while every system stayed at or under
    /// `stop_rmse`.
    PruneTerm { removed: Monomial },
}

/// An accepted move and the state it led to.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AcceptedMove {
    pub kind: MoveKind,
    /// Ω after the move (exact refit).
    pub omega: f64,
    /// Number of terms after the move.
    pub terms: usize,
}

/// Why the search ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum StopReason {
    /// Every system's weighted RMSE is at or under `stop_rmse`.
    Converged,
    /// The set is at `max_terms` and no replacement lowers Ω by the margin.
    TermBudgetReached,
    /// Below the term budget, no move lowers Ω by the margin.
    NoImprovingMove,
    /// `max_iterations` scoring rounds were used.
    IterationLimit,
}

/// Coefficients of a fixed monomial set for every system.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CoefficientFit {
    /// Per system, one coefficient per monomial (in the set's order).
    pub coefficients: Vec<Vec<f64>>,
    /// Per system, weighted RMSE √ω(θ) in the output's unit.
    pub system_rmse: Vec<f64>,
    /// Ω = Σ_θ ω(θ)² / |Θ|.
    pub omega: f64,
    /// Per system, 2-norm condition number of √w·V (infinite when rank-deficient or empty).
    pub condition_numbers: Vec<f64>,
    /// Per system, why it was regularized, if it was.
    pub flags: Vec<Option<SystemFlag>>,
}

/// Result of [`greedy_fit`](super::greedy_fit).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GreedyFit {
    /// The shared monomial set, sorted graded-lexicographically.
    pub monomials: Vec<Monomial>,
    /// Per system, one coefficient per monomial.
    pub coefficients: Vec<Vec<f64>>,
    /// Per system, weighted RMSE √ω(θ) in the output's unit.
    pub system_rmse: Vec<f64>,
    /// Final Ω.
    pub omega: f64,
    /// Ω of the start set, then after each accepted move (length = moves.len() + 1).
    /// Non-increasing with the default settings: expansions and replacements lower Ω by
    /// at least `accept_margin`, and a drop may raise it only by `drop_tolerance`
    /// (default 0); `PruneTerm` moves (only with `prune_when_converged`) may raise it
    /// while every system stays at or under `stop_rmse`.
    pub omega_history: Vec<f64>,
    /// Accepted moves in order.
    pub moves: Vec<AcceptedMove>,
    /// Per system, 2-norm condition number of √w·V.
    pub condition_numbers: Vec<f64>,
    /// Per system, why it was regularized, if it was.
    pub flags: Vec<Option<SystemFlag>>,
    /// Why the search ended.
    pub stop_reason: StopReason,
    /// Scoring rounds used.
    pub iterations: usize,
}
