//! The greedy sparse polynomial search of Bodonyi, Csoba & Kunkli (2025), "Real-time ray
//! transfer for lens flare rendering using sparse polynomials": one monomial set shared by
//! all systems, grown from a single term by expansion, reduction and replacement moves,
//! each judged by Ω(Θ) = Σ_θ ω(θ)² / |Θ|.
//!
//! Each round scores every candidate move for every system from the current QR
//! factorizations ([`candidate_scoring`](super::candidate_scoring)), in parallel over
//! systems; the per-system predictions are then summed in system order, the moves sorted
//! by (predicted Ω, move index), and the best few refitted exactly. A move is accepted on
//! its exact Ω only, so the recorded Ω history is what the coefficients give. Nothing
//! depends on the thread count.
//!
//! Round order: once converged, optionally prune; otherwise first a drop that does not
//! raise Ω beyond `drop_tolerance`, then the best expansion / in-place / replacement move
//! that lowers Ω by `accept_margin`; when none helps, widen the candidate reach up to
//! `max_reach`, then stop.

use super::candidate_scoring::{score_system, SystemScores};
use super::fixed_set_fit::{coefficient_fit, solve_settings, validate_monomial_set};
use super::greedy_config::GreedyConfig;
use super::greedy_moves::{
    admissible, apply_move, candidate_ring, drop_moves, improving_moves, start_candidates,
    CandidateMove,
};
use super::greedy_result::{AcceptedMove, GreedyFit, MoveKind, StopReason};
use super::monomial::Monomial;
use super::prepared_system::{prepare_systems, PreparedSystem};
use super::set_evaluation::{evaluate_set, evaluate_set_with_added_term, SetEvaluation};
use super::solver_error::SolverError;
use super::FitSystem;
use rayon::prelude::*;

/// Greedy sparse fit of `systems` from the best single admissible monomial of degree ≤
/// `config.start_max_degree`.
pub fn greedy_fit(systems: &[FitSystem], config: &GreedyConfig) -> Result<GreedyFit, SolverError> {
    config.validate()?;
    let prepared = prepare_systems(systems, config.max_exponent)?;
    let (set, evaluation) = best_start(&prepared, config)?;
    search(&prepared, set, evaluation, config)
}

/// Greedy sparse fit of `systems` from the given start set (at most `max_terms`
/// admissible monomials).
pub fn greedy_fit_from(
    systems: &[FitSystem],
    start: &[Monomial],
    config: &GreedyConfig,
) -> Result<GreedyFit, SolverError> {
    config.validate()?;
    validate_monomial_set(start, config.max_exponent)?;
    if start.len() > config.max_terms {
        return Err(SolverError::InvalidMonomialSet {
            reason: format!(
                "{} start terms exceed max_terms = {}",
                start.len(),
                config.max_terms
            ),
        });
    }
    if let Some(m) = start.iter().find(|m| !admissible(m, config)) {
        return Err(SolverError::InvalidMonomialSet {
            reason: format!("start monomial {m} violates the parity restriction"),
        });
    }
    let prepared = prepare_systems(systems, config.max_exponent)?;
    let mut set = start.to_vec();
    set.sort();
    let evaluation = evaluate_set(&prepared, &set, solve_settings(config))?;
    search(&prepared, set, evaluation, config)
}

/// The single admissible monomial of lowest Ω (first in monomial order on ties).
fn best_start(
    systems: &[PreparedSystem],
    config: &GreedyConfig,
) -> Result<(Vec<Monomial>, SetEvaluation), SolverError> {
    let mut best: Option<(Vec<Monomial>, SetEvaluation)> = None;
    for candidate in start_candidates(config) {
        let set = vec![candidate];
        let evaluation = evaluate_set(systems, &set, solve_settings(config))?;
        if best
            .as_ref()
            .is_none_or(|(_, b)| evaluation.omega < b.omega)
        {
            best = Some((set, evaluation));
        }
    }
    best.ok_or(SolverError::NoAdmissibleStart {
        start_max_degree: config.start_max_degree,
        max_exponent: config.max_exponent,
    })
}

/// Predicted Ω of each move: per system, the exact current residual shifted by the QR
/// prediction's change, then Σ_θ ω² / |Θ| in system order.
fn predicted_omegas(
    moves: &[CandidateMove],
    scores: &[SystemScores],
    systems: &[PreparedSystem],
    evaluation: &SetEvaluation,
    pool_len: usize,
) -> Vec<f64> {
    let mut sums = vec![0.0; moves.len()];
    for ((score, system), solution) in scores.iter().zip(systems).zip(&evaluation.solutions) {
        let rows = system.rows();
        if rows == 0 {
            continue;
        }
        for (sum, candidate) in sums.iter_mut().zip(moves) {
            let predicted = candidate.source.residual(score, pool_len);
            let rss = (solution.weighted_rss + (predicted - score.current)).max(0.0);
            let omega = rss / rows as f64;
            *sum += omega * omega;
        }
    }
    let count = systems.len() as f64;
    sums.iter().map(|s| s / count).collect()
}

/// The exact evaluation of the set after `kind`: an added term extends the current QR
/// factorizations by one column, other moves refactor (k is small).
fn evaluate_move(
    kind: &MoveKind,
    next: &[Monomial],
    systems: &[PreparedSystem],
    current: &SetEvaluation,
    config: &GreedyConfig,
) -> Result<SetEvaluation, SolverError> {
    match *kind {
        MoveKind::AddTerm { added } => {
            let added_index = next.iter().position(|m| *m == added).unwrap_or(next.len());
            evaluate_set_with_added_term(
                systems,
                current,
                next,
                added_index,
                solve_settings(config),
            )
        }
        _ => evaluate_set(systems, next, solve_settings(config)),
    }
}

/// Refits the best predicted moves (in order of predicted Ω, then index) that pass
/// `plausible`, at most `verification_limit` of them, and returns the first whose exact
/// evaluation passes `acceptable`.
#[allow(clippy::too_many_arguments)]
fn verify_best(
    moves: &[CandidateMove],
    predicted: &[f64],
    set: &[Monomial],
    systems: &[PreparedSystem],
    current: &SetEvaluation,
    config: &GreedyConfig,
    plausible: impl Fn(f64) -> bool,
    acceptable: impl Fn(&SetEvaluation) -> bool,
) -> Result<Option<(MoveKind, Vec<Monomial>, SetEvaluation)>, SolverError> {
    let mut order: Vec<usize> = (0..moves.len()).collect();
    order.sort_by(|&a, &b| predicted[a].total_cmp(&predicted[b]).then(a.cmp(&b)));
    for &index in order
        .iter()
        .filter(|&&i| plausible(predicted[i]))
        .take(config.verification_limit)
    {
        let kind = moves[index].kind;
        let next = apply_move(set, &kind);
        let evaluation = evaluate_move(&kind, &next, systems, current, config)?;
        if acceptable(&evaluation) {
            return Ok(Some((kind, next, evaluation)));
        }
    }
    Ok(None)
}

/// Every system's predictions for `pool`, from the QR kept with each system's solution.
fn all_scores(
    systems: &[PreparedSystem],
    evaluation: &SetEvaluation,
    pool: &[Monomial],
) -> Vec<SystemScores> {
    systems
        .par_iter()
        .zip(evaluation.solutions.par_iter())
        .map_init(Vec::new, |column, (system, solution)| {
            score_system(system, &solution.scoring, pool, column)
        })
        .collect()
}

/// The search loop from `set` (sorted) with its exact `evaluation`.
fn search(
    systems: &[PreparedSystem],
    mut set: Vec<Monomial>,
    mut evaluation: SetEvaluation,
    config: &GreedyConfig,
) -> Result<GreedyFit, SolverError> {
    let mut omega_history = vec![evaluation.omega];
    let mut moves: Vec<AcceptedMove> = Vec::new();
    let mut iterations = 0usize;
    let mut reach = 1u8;

    let stop_reason = loop {
        let converged = evaluation.converged(config.stop_rmse);
        if converged && !(config.prune_when_converged && set.len() > 1) {
            break StopReason::Converged;
        }
        if iterations >= config.max_iterations {
            break StopReason::IterationLimit;
        }
        iterations += 1;
        let current = evaluation.omega;
        let pool = if converged {
            Vec::new()
        } else {
            candidate_ring(&set, reach, config)
        };
        let scores = all_scores(systems, &evaluation, &pool);

        let drops = drop_moves(&set);
        let drop_predicted = predicted_omegas(&drops, &scores, systems, &evaluation, pool.len());
        let accepted = if converged {
            let found = verify_best(
                &drops,
                &drop_predicted,
                &set,
                systems,
                &evaluation,
                config,
                |_| true,
                |e| e.converged(config.stop_rmse),
            )?;
            match found {
                Some((MoveKind::DropTerm { removed }, next, e)) => {
                    Some((MoveKind::PruneTerm { removed }, next, e))
                }
                other => other,
            }
        } else {
            let drop_limit = current * (1.0 + config.drop_tolerance);
            let found = verify_best(
                &drops,
                &drop_predicted,
                &set,
                systems,
                &evaluation,
                config,
                |o| o <= drop_limit,
                |e| e.omega <= drop_limit,
            )?;
            match found {
                Some(found) => Some(found),
                None => {
                    let candidates = improving_moves(&set, &pool, config);
                    let predicted =
                        predicted_omegas(&candidates, &scores, systems, &evaluation, pool.len());
                    let limit = current * (1.0 - config.accept_margin);
                    let improves = |o: f64| o < current && o <= limit;
                    verify_best(
                        &candidates,
                        &predicted,
                        &set,
                        systems,
                        &evaluation,
                        config,
                        improves,
                        |e| improves(e.omega),
                    )?
                }
            }
        };

        match accepted {
            Some((kind, next, next_evaluation)) => {
                set = next;
                evaluation = next_evaluation;
                reach = 1;
                omega_history.push(evaluation.omega);
                moves.push(AcceptedMove {
                    kind,
                    omega: evaluation.omega,
                    terms: set.len(),
                });
            }
            None if converged => break StopReason::Converged,
            None if reach < config.max_reach => reach += 1,
            None if set.len() >= config.max_terms => break StopReason::TermBudgetReached,
            None => break StopReason::NoImprovingMove,
        }
    };

    let fit = coefficient_fit(evaluation);
    Ok(GreedyFit {
        monomials: set,
        coefficients: fit.coefficients,
        system_rmse: fit.system_rmse,
        omega: fit.omega,
        omega_history,
        moves,
        condition_numbers: fit.condition_numbers,
        flags: fit.flags,
        stop_reason,
        iterations,
    })
}
