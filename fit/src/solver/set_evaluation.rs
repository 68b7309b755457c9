//! Exact fit of one monomial set for every system (in parallel over systems), and its Ω.

use super::monomial::Monomial;
use super::objective::{system_omega, total_omega};
use super::prepared_system::PreparedSystem;
use super::solver_error::SolverError;
use super::weighted_least_squares::{
    solve_system, solve_system_with_added_term, SolveSettings, SystemSolution,
};
use rayon::prelude::*;

/// Every system's solution for one monomial set.
#[derive(Clone, Debug)]
pub(crate) struct SetEvaluation {
    pub(crate) solutions: Vec<SystemSolution>,
    /// ω(θ) per system.
    pub(crate) system_omegas: Vec<f64>,
    /// Ω, summed in system order.
    pub(crate) omega: f64,
}

impl SetEvaluation {
    /// Whether every system's weighted RMSE is at or under `stop_rmse`.
    pub(crate) fn converged(&self, stop_rmse: f64) -> bool {
        self.system_omegas
            .iter()
            .all(|&omega| omega.sqrt() <= stop_rmse)
    }
}

/// Solves every system for `monomials` from scratch; results and Ω do not depend on the
/// thread count.
pub(crate) fn evaluate_set(
    systems: &[PreparedSystem],
    monomials: &[Monomial],
    settings: SolveSettings,
) -> Result<SetEvaluation, SolverError> {
    let solutions: Vec<SystemSolution> = systems
        .par_iter()
        .map(|system| solve_system(system, monomials, settings))
        .collect();
    collect_evaluation(systems, solutions)
}

/// Solves every system for `monomials`, the set of `previous` plus the term at
/// `added_index`, by extending each system's QR by one column.
pub(crate) fn evaluate_set_with_added_term(
    systems: &[PreparedSystem],
    previous: &SetEvaluation,
    monomials: &[Monomial],
    added_index: usize,
    settings: SolveSettings,
) -> Result<SetEvaluation, SolverError> {
    let solutions: Vec<SystemSolution> = systems
        .par_iter()
        .zip(previous.solutions.par_iter())
        .map(|(system, before)| {
            solve_system_with_added_term(system, &before.scoring, monomials, added_index, settings)
        })
        .collect();
    collect_evaluation(systems, solutions)
}

/// Checks the solutions and sums Ω in system order.
fn collect_evaluation(
    systems: &[PreparedSystem],
    solutions: Vec<SystemSolution>,
) -> Result<SetEvaluation, SolverError> {
    for (system, solution) in solutions.iter().enumerate() {
        if !solution.weighted_rss.is_finite()
            || solution.coefficients.iter().any(|c| !c.is_finite())
        {
            return Err(SolverError::NumericalFailure {
                system,
                detail: "non-finite coefficient or residual",
            });
        }
    }
    let system_omegas: Vec<f64> = solutions
        .iter()
        .zip(systems)
        .map(|(solution, system)| system_omega(solution.weighted_rss, system.rows()))
        .collect();
    let omega = total_omega(system_omegas.iter().copied());
    Ok(SetEvaluation {
        solutions,
        system_omegas,
        omega,
    })
}
