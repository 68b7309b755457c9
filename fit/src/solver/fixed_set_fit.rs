//! Coefficients of a fixed monomial set (refitting and validation).

use super::block_powers::{BlockPowers, BlockSystem};
use super::greedy_config::GreedyConfig;
use super::greedy_result::CoefficientFit;
use super::monomial::Monomial;
use super::objective::weighted_rmse;
use super::prepared_system::{prepare_systems, PreparedSystem};
use super::set_evaluation::{evaluate_set, SetEvaluation};
use super::solver_error::SolverError;
use super::weighted_least_squares::SolveSettings;
use super::FitSystem;

/// The numerical settings of `config` used by every solve.
pub(crate) fn solve_settings(config: &GreedyConfig) -> SolveSettings {
    SolveSettings {
        condition_limit: config.condition_limit,
        ridge_lambda: config.ridge_lambda,
    }
}

/// Checks that `monomials` is non-empty, free of duplicates and within `max_exponent`.
pub(crate) fn validate_monomial_set(
    monomials: &[Monomial],
    max_exponent: u8,
) -> Result<(), SolverError> {
    if monomials.is_empty() {
        return Err(SolverError::InvalidMonomialSet {
            reason: "the set is empty".to_string(),
        });
    }
    if let Some(m) = monomials.iter().find(|m| m.max_exponent() > max_exponent) {
        return Err(SolverError::InvalidMonomialSet {
            reason: format!("monomial {m} has an exponent above max_exponent = {max_exponent}"),
        });
    }
    let mut sorted = monomials.to_vec();
    sorted.sort();
    if let Some(pair) = sorted.windows(2).find(|pair| pair[0] == pair[1]) {
        return Err(SolverError::InvalidMonomialSet {
            reason: format!("monomial {} appears more than once", pair[0]),
        });
    }
    Ok(())
}

/// Turns a set evaluation into the public per-system result.
pub(crate) fn coefficient_fit(evaluation: SetEvaluation) -> CoefficientFit {
    let system_rmse = evaluation
        .system_omegas
        .iter()
        .map(|&o| weighted_rmse(o))
        .collect();
    let condition_numbers = evaluation.solutions.iter().map(|s| s.condition).collect();
    let flags = evaluation.solutions.iter().map(|s| s.flag).collect();
    CoefficientFit {
        coefficients: evaluation
            .solutions
            .into_iter()
            .map(|s| s.coefficients)
            .collect(),
        system_rmse,
        omega: evaluation.omega,
        condition_numbers,
        flags,
    }
}

/// Weighted least-squares coefficients of the fixed set `monomials` (in the given order)
/// for every system, with the same regularization rules as the greedy search. Uses
/// `condition_limit`, `ridge_lambda` and `max_exponent` of `config`.
pub fn fit_coefficients(
    systems: &[FitSystem],
    monomials: &[Monomial],
    config: &GreedyConfig,
) -> Result<CoefficientFit, SolverError> {
    config.validate()?;
    validate_monomial_set(monomials, config.max_exponent)?;
    let prepared = prepare_systems(systems, config.max_exponent)?;
    let evaluation = evaluate_set(&prepared, monomials, solve_settings(config))?;
    Ok(coefficient_fit(evaluation))
}

/// [`fit_coefficients`] of the one system `system` over the samples of `block`, reading the
/// block's shared power table instead of building one: the same result, bit for bit, and
/// the same errors as `fit_coefficients` on `system.to_fit_system(inputs)`. The config's
/// `max_exponent` must be the block's.
pub fn fit_coefficients_on_block(
    block: &BlockPowers,
    system: &BlockSystem,
    monomials: &[Monomial],
    config: &GreedyConfig,
) -> Result<CoefficientFit, SolverError> {
    let (_, evaluation) = block_evaluation(block, system, monomials, config)?;
    Ok(coefficient_fit(evaluation))
}

/// The checks and exact solve of [`fit_coefficients_on_block`], with the prepared system.
pub(crate) fn block_evaluation(
    block: &BlockPowers,
    system: &BlockSystem,
    monomials: &[Monomial],
    config: &GreedyConfig,
) -> Result<(PreparedSystem, SetEvaluation), SolverError> {
    config.validate()?;
    validate_monomial_set(monomials, config.max_exponent)?;
    if config.max_exponent != block.max_exponent() {
        return Err(SolverError::InvalidConfig {
            field: "max_exponent",
            value: config.max_exponent.to_string(),
            requirement: "must equal the max_exponent of the block's power table",
        });
    }
    let prepared = PreparedSystem::from_block(block, system)
        .map_err(|error| SolverError::InvalidSystem { system: 0, error })?;
    let evaluation = evaluate_set(
        std::slice::from_ref(&prepared),
        monomials,
        solve_settings(config),
    )?;
    Ok((prepared, evaluation))
}
