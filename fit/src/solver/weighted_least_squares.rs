//! Weighted least squares of one system for a fixed monomial set:
//! min_c Σ_r w(r) (Σ_k c_k v_k(u(r)) − y(r))², solved by Householder QR of the weighted
//! design matrix √w·V (never the normal equations), with Tikhonov regularization for
//! ill-conditioned or under-determined systems.
//!
//! Regularized solve (Tikhonov; see Golub & Van Loan, "Matrix Computations", 4th ed.,
//! §6.1.4): the columns are first scaled to unit norm, D = diag(1/‖a_j‖), then
//! min_x ‖A D x − b‖² + λ ‖x‖² is solved as the least-squares problem of the augmented
//! matrix [A D; √λ I] by the same QR, and c = D x. So λ (`ridge_lambda`) is relative to
//! unit-norm columns and does not depend on the weights' or inputs' scale.

use super::candidate_scoring::ScoringState;
use super::incremental_qr::{AppendOutcome, IncrementalQr};
use super::monomial::Monomial;
use super::prepared_system::PreparedSystem;
use super::system_flag::SystemFlag;
use super::vector_kernels::{axpy, squared_norm};
use nalgebra::DMatrix;

/// The fit of one system for a fixed monomial set.
#[derive(Clone, Debug)]
pub(crate) struct SystemSolution {
    /// Coefficient per monomial, in the set's order.
    pub(crate) coefficients: Vec<f64>,
    /// Σ_r w(r) (ŷ(r) − y(r))², computed from the coefficients.
    pub(crate) weighted_rss: f64,
    /// 2-norm condition number of √w·V (σ_max / σ_min of R; infinite when rank-deficient
    /// or empty).
    pub(crate) condition: f64,
    /// Why the system was regularized, if it was.
    pub(crate) flag: Option<SystemFlag>,
    /// The QR of the set's columns, kept for scoring the next moves.
    pub(crate) scoring: ScoringState,
}

/// Numerical settings of the solve.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SolveSettings {
    pub(crate) condition_limit: f64,
    pub(crate) ridge_lambda: f64,
}

/// Solves one system's weighted least squares for `monomials`, factoring from scratch.
pub(crate) fn solve_system(
    system: &PreparedSystem,
    monomials: &[Monomial],
    settings: SolveSettings,
) -> SystemSolution {
    let terms = monomials.len();
    if system.rows() == 0 {
        return empty_solution(terms, settings);
    }
    let columns = weighted_columns(system, monomials);
    // The scoring QR refuses columns within 1 / condition_limit of dependence; when it
    // factored every column, its R is the R of √w·V (up to the column order).
    let scoring = ScoringState::from_columns(
        system.weighted_targets(),
        &columns,
        terms,
        settings.condition_limit,
    );
    finish_solution(system, &columns, scoring, settings)
}

/// Solves one system for `monomials`, the set of `previous` with the term at
/// `added_index` inserted (the other terms in the same order as in `previous`'s set): the
/// previous QR is extended by one column (apply its reflectors to the new column, build
/// one new reflector) instead of refactored.
pub(crate) fn solve_system_with_added_term(
    system: &PreparedSystem,
    previous: &ScoringState,
    monomials: &[Monomial],
    added_index: usize,
    settings: SolveSettings,
) -> SystemSolution {
    let rows = system.rows();
    if rows == 0 {
        return empty_solution(monomials.len(), settings);
    }
    let columns = weighted_columns(system, monomials);
    let added = &columns[added_index * rows..(added_index + 1) * rows];
    let scoring = previous.with_appended_term(added, added_index);
    finish_solution(system, &columns, scoring, settings)
}

/// The solution of a system without samples of positive weight.
fn empty_solution(terms: usize, settings: SolveSettings) -> SystemSolution {
    SystemSolution {
        coefficients: vec![0.0; terms],
        weighted_rss: 0.0,
        condition: f64::INFINITY,
        flag: Some(SystemFlag::Empty),
        scoring: ScoringState::from_columns(&[], &[], terms, settings.condition_limit),
    }
}

/// The weighted columns √w·v_k of `monomials`, one after another.
fn weighted_columns(system: &PreparedSystem, monomials: &[Monomial]) -> Vec<f64> {
    let mut columns = Vec::with_capacity(system.rows() * monomials.len());
    for monomial in monomials {
        system.push_weighted_column(monomial, &mut columns);
    }
    columns
}

/// Condition number, flag, coefficients and residual from the factored `scoring` state
/// of the weighted `columns`.
fn finish_solution(
    system: &PreparedSystem,
    columns: &[f64],
    scoring: ScoringState,
    settings: SolveSettings,
) -> SystemSolution {
    let rows = system.rows();
    let terms = columns.len() / rows;
    let (condition, numerical_rank) = if scoring.is_complete() {
        condition_and_rank(scoring.qr(), rows)
    } else {
        full_condition_and_rank(system, columns, terms)
    };
    let flag = if rows < terms || numerical_rank < terms {
        Some(SystemFlag::UnderSampled {
            samples: rows,
            terms,
            rank: numerical_rank.min(rows),
        })
    } else if condition > settings.condition_limit || !scoring.is_complete() {
        Some(SystemFlag::IllConditioned { condition })
    } else {
        None
    };

    let coefficients = match flag {
        None => scoring.term_coefficients(),
        Some(_) => ridge_solution(system, columns, terms, settings.ridge_lambda),
    };
    let weighted_rss = weighted_residual_sum_of_squares(system, columns, &coefficients);
    SystemSolution {
        coefficients,
        weighted_rss,
        condition,
        flag,
        scoring,
    }
}

/// Condition number and numerical rank from a QR of all columns (no dependence
/// tolerance); infinite condition when a column is exactly dependent.
fn full_condition_and_rank(system: &PreparedSystem, columns: &[f64], terms: usize) -> (f64, usize) {
    let rows = system.rows();
    let mut qr = IncrementalQr::new(system.weighted_targets(), terms);
    let mut scratch = vec![0.0; rows];
    let mut all_appended = true;
    for k in 0..terms {
        scratch.copy_from_slice(&columns[k * rows..(k + 1) * rows]);
        all_appended &= qr.append(&mut scratch, 0.0) == AppendOutcome::Appended;
    }
    if all_appended {
        condition_and_rank(&qr, rows)
    } else {
        (f64::INFINITY, qr.rank())
    }
}

/// Condition number σ_max/σ_min of the square R factor and its numerical rank
/// (singular values above σ_max · max(n, k) · ε).
pub(crate) fn condition_and_rank(qr: &IncrementalQr, rows: usize) -> (f64, usize) {
    let k = qr.rank();
    let r = DMatrix::from_fn(k, k, |i, j| qr.r(i, j));
    let Some(svd) = nalgebra::linalg::SVD::try_new(r, false, false, f64::EPSILON, 1000) else {
        return (f64::INFINITY, 0);
    };
    let singular_values = svd.singular_values;
    let largest = singular_values.max();
    let smallest = singular_values.min();
    let threshold = largest * (rows.max(k) as f64) * f64::EPSILON;
    let rank = singular_values.iter().filter(|&&s| s > threshold).count();
    let condition = if smallest > 0.0 {
        largest / smallest
    } else {
        f64::INFINITY
    };
    (condition, rank)
}

/// Tikhonov solution with unit-norm columns: QR of [A D; √λ I], c = D x.
fn ridge_solution(
    system: &PreparedSystem,
    columns: &[f64],
    terms: usize,
    ridge_lambda: f64,
) -> Vec<f64> {
    let rows = system.rows();
    let augmented_rows = rows + terms;
    let mut rhs = vec![0.0; augmented_rows];
    rhs[..rows].copy_from_slice(system.weighted_targets());
    let mut qr = IncrementalQr::new(&rhs, terms);
    let ridge = ridge_lambda.sqrt();
    let mut scales = vec![1.0; terms];
    let mut appended = Vec::with_capacity(terms);
    let mut augmented = vec![0.0; augmented_rows];
    for k in 0..terms {
        let column = &columns[k * rows..(k + 1) * rows];
        let norm = squared_norm(column).sqrt();
        if norm > 0.0 {
            scales[k] = 1.0 / norm;
        }
        for (a, c) in augmented[..rows].iter_mut().zip(column) {
            *a = c * scales[k];
        }
        augmented[rows..].fill(0.0);
        augmented[rows + k] = ridge;
        if qr.append(&mut augmented, 0.0) == AppendOutcome::Appended {
            appended.push(k);
        }
    }
    let solution = qr.solve();
    let mut coefficients = vec![0.0; terms];
    for (x, &k) in solution.iter().zip(&appended) {
        coefficients[k] = x * scales[k];
    }
    coefficients
}

/// Σ_r w (ŷ − y)² = ‖√w·V c − √w·y‖², from the weighted columns.
fn weighted_residual_sum_of_squares(
    system: &PreparedSystem,
    columns: &[f64],
    coefficients: &[f64],
) -> f64 {
    let rows = system.rows();
    let mut residual: Vec<f64> = system.weighted_targets().iter().map(|b| -b).collect();
    for (k, &c) in coefficients.iter().enumerate() {
        axpy(c, &columns[k * rows..(k + 1) * rows], &mut residual);
    }
    squared_norm(&residual)
}
