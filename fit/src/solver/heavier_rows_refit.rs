//! Refitting a fixed-set fit of one block system after some of its rows weigh more, from the
//! fit's triangular factor instead of its whole design matrix.
//!
//! Multiplying the weight w_r of row r by f adds (f − 1) w_r (v_r·c − y_r)² to the
//! objective. With √w·V = Q R and z = Qᵀ √w·y, the objective is ‖R c − z[..k]‖² +
//! ‖z[k..]‖², so the reweighted fit is the least squares of R stacked on the added rows
//! √((f − 1) w_r) v_r with targets z[..k] stacked on √((f − 1) w_r) y_r, plus the constant
//! ‖z[k..]‖²: updating a QR factorization by adding rows (Golub & Van Loan, "Matrix
//! Computations", 4th ed., §6.5.3). That is one Householder QR of (k + m) × k for m heavier
//! rows instead of n × k, the same minimizer up to rounding.
//!
//! Only a fit that needed no regularization has a factor to update; an update whose
//! factor is rank-deficient or past the condition limit gives `None`, and the caller
//! solves the reweighted system from scratch (which regularizes and flags it, as any
//! solve would).

use super::block_powers::{BlockPowers, BlockSystem};
use super::fixed_set_fit::{block_evaluation, coefficient_fit};
use super::greedy_config::GreedyConfig;
use super::greedy_result::CoefficientFit;
use super::incremental_qr::{AppendOutcome, IncrementalQr};
use super::monomial::Monomial;
use super::objective::{system_omega, weighted_rmse};
use super::solver_error::SolverError;
use super::weighted_least_squares::{condition_and_rank, SystemSolution};

/// The triangular factor of a well-conditioned fixed-set fit of one system: R of √w·V (the
/// set's columns in order), z[..k] = (Qᵀ √w·y)[..k] and the residual ‖z[k..]‖².
#[derive(Clone, Debug, PartialEq)]
pub struct TriangularFactor {
    /// The set, in the order of R's columns (k = its length).
    monomials: Vec<Monomial>,
    /// R, column-major k × k, zero below the diagonal.
    r: Vec<f64>,
    /// (Qᵀ √w·y)[..k].
    rotated_targets: Vec<f64>,
    /// The weighted residual sum of squares of the fit: ‖(Qᵀ √w·y)[k..]‖² of the system's
    /// own QR, plus that of every update since.
    residual: f64,
    /// Samples of the system with w > 0 (|θ| of its ω; reweighting keeps it).
    weighted_rows: usize,
}

/// The rows of a system that weigh more in the refit: block rows, the weight each gains
/// ((f − 1) w_r ≥ 0) and its target (output units).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HeavierRows {
    /// Block rows (sample indices).
    pub rows: Vec<u32>,
    /// The weight added to each.
    pub added_weights: Vec<f64>,
    /// The target at each.
    pub targets: Vec<f64>,
}

/// [`fit_coefficients_on_block`](super::fit_coefficients_on_block) of `system`, with the
/// triangular factor of the fit where it needed no regularization (`None` otherwise).
pub fn fit_coefficients_on_block_with_factor(
    block: &BlockPowers,
    system: &BlockSystem,
    monomials: &[Monomial],
    config: &GreedyConfig,
) -> Result<(CoefficientFit, Option<TriangularFactor>), SolverError> {
    let (prepared, evaluation) = block_evaluation(block, system, monomials, config)?;
    let factor = evaluation
        .solutions
        .first()
        .and_then(|solution| factor_of(solution, monomials, prepared.rows()));
    Ok((coefficient_fit(evaluation), factor))
}

/// The fit of the system of `factor` with the rows of `heavier` weighing more, from the
/// factor: coefficients of `monomials` (the factor's set, in order), the weighted RMSE √ω
/// and Ω of the reweighted system, its condition number, no flag, and the updated factor
/// for a further refit. `None` when `monomials` is not the factor's set, a heavier row is
/// outside the block or has a non-finite or negative added weight or a non-finite target,
/// or the updated system is rank-deficient or past `config.condition_limit` (solve it from
/// scratch then).
pub fn refit_with_heavier_rows(
    factor: &TriangularFactor,
    block: &BlockPowers,
    monomials: &[Monomial],
    heavier: &HeavierRows,
    config: &GreedyConfig,
) -> Option<(CoefficientFit, TriangularFactor)> {
    let k = factor.monomials.len();
    let m = heavier.rows.len();
    if monomials != factor.monomials.as_slice()
        || heavier.added_weights.len() != m
        || heavier.targets.len() != m
        || config.max_exponent != block.max_exponent()
        || heavier.rows.iter().any(|&row| row as usize >= block.rows())
    {
        return None;
    }
    let weights_valid = heavier
        .added_weights
        .iter()
        .all(|w| w.is_finite() && *w >= 0.0);
    if !weights_valid || !heavier.targets.iter().all(|y| y.is_finite()) {
        return None;
    }
    let scales: Vec<f64> = heavier.added_weights.iter().map(|w| w.sqrt()).collect();
    let stacked_rows = k + m;
    let mut rhs = Vec::with_capacity(stacked_rows);
    rhs.extend_from_slice(&factor.rotated_targets);
    rhs.extend(scales.iter().zip(&heavier.targets).map(|(s, y)| s * y));
    // Column j: R's column j, then the heavier rows' weighted monomial j.
    let mut columns = Vec::with_capacity(stacked_rows * k);
    for (j, monomial) in monomials.iter().enumerate() {
        columns.extend_from_slice(&factor.r[j * k..(j + 1) * k]);
        block
            .table()
            .push_scaled_column_of_rows(monomial, &scales, &heavier.rows, &mut columns);
    }
    let mut qr = IncrementalQr::new(&rhs, k);
    let relative_tolerance = 1.0 / config.condition_limit;
    let outcomes = qr.append_columns(&mut columns, k, relative_tolerance);
    if outcomes.iter().any(|&o| o != AppendOutcome::Appended) {
        return None;
    }
    let (condition, rank) = condition_and_rank(&qr, factor.weighted_rows);
    if rank < k || !(condition <= config.condition_limit) {
        return None;
    }
    let coefficients = qr.solve();
    let residual = qr.residual_sum_of_squares() + factor.residual;
    if !residual.is_finite() || coefficients.iter().any(|c| !c.is_finite()) {
        return None;
    }
    let omega = system_omega(residual, factor.weighted_rows);
    let fit = CoefficientFit {
        coefficients: vec![coefficients],
        system_rmse: vec![weighted_rmse(omega)],
        omega: omega * omega,
        condition_numbers: vec![condition],
        flags: vec![None],
    };
    Some((
        fit,
        triangular_factor(&qr, monomials, residual, factor.weighted_rows),
    ))
}

/// The factor of `solution` (of the set `monomials`) when it was solved without
/// regularization from a QR of every column of its set, in the set's order.
fn factor_of(
    solution: &SystemSolution,
    monomials: &[Monomial],
    weighted_rows: usize,
) -> Option<TriangularFactor> {
    let qr = solution.scoring.qr();
    (solution.flag.is_none() && solution.scoring.is_in_set_order())
        .then(|| triangular_factor(qr, monomials, qr.residual_sum_of_squares(), weighted_rows))
}

/// R and (Qᵀ b)[..k] of a QR whose every column was factored in the order of `monomials`,
/// with the weighted residual sum of squares `residual` of the system it stands for.
fn triangular_factor(
    qr: &IncrementalQr,
    monomials: &[Monomial],
    residual: f64,
    weighted_rows: usize,
) -> TriangularFactor {
    let k = qr.rank();
    let mut r = vec![0.0; k * k];
    for column in 0..k {
        for row in 0..=column {
            r[column * k + row] = qr.r(row, column);
        }
    }
    TriangularFactor {
        monomials: monomials.to_vec(),
        r,
        rotated_targets: qr.transformed_rhs()[..k].to_vec(),
        residual,
        weighted_rows,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::fit_coefficients_on_block;

    /// A block of a smooth 2-D function on a grid with a few rows weighing zero, and a
    /// cubic set of 10 terms.
    fn block_and_system() -> (BlockPowers, BlockSystem, Vec<Monomial>) {
        let n = 24;
        let mut inputs = Vec::new();
        let mut targets = Vec::new();
        let mut weights = Vec::new();
        for i in 0..n {
            for j in 0..n {
                let x = -1.0 + 2.0 * i as f64 / (n - 1) as f64;
                let y = -1.0 + 2.0 * j as f64 / (n - 1) as f64;
                inputs.push([x, y, 0.3, -0.2]);
                targets.push((1.3 * x).sin() + 0.4 * y * y * y + (0.7 * x * y).exp());
                weights.push(if (i + j) % 17 == 0 {
                    0.0
                } else {
                    1.0 + 0.5 * x * x
                });
            }
        }
        let monomials: Vec<Monomial> = (0..=3u8)
            .flat_map(|a| (0..=3u8 - a).map(move |b| Monomial::new([a, b, 0, 0])))
            .collect();
        let system = BlockSystem {
            rows: (0..(n * n) as u32).collect(),
            targets,
            weights,
        };
        (BlockPowers::new(&inputs, 4), system, monomials)
    }

    fn config() -> GreedyConfig {
        GreedyConfig {
            max_exponent: 4,
            ..GreedyConfig::default()
        }
    }

    /// The system with the weights of `rows` multiplied by `factor`, and those rows as
    /// [`HeavierRows`].
    fn reweighted(system: &BlockSystem, rows: &[usize], factor: f64) -> (BlockSystem, HeavierRows) {
        let mut heavier_system = system.clone();
        let mut heavier = HeavierRows::default();
        for &row in rows {
            let weight = system.weights[row];
            if weight > 0.0 {
                heavier_system.weights[row] = weight * factor;
                heavier.rows.push(system.rows[row]);
                heavier.added_weights.push(weight * (factor - 1.0));
                heavier.targets.push(system.targets[row]);
            }
        }
        (heavier_system, heavier)
    }

    fn relative_difference(a: &[f64], b: &[f64]) -> f64 {
        let scale = b.iter().map(|v| v.abs()).fold(0.0, f64::max);
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
            / scale
    }

    /// `updated` is `direct` to rounding: coefficients within `tolerance` of the largest,
    /// RMSE, Ω and condition number within 1e-9, 1e-8 and 1e-8 relative.
    fn assert_same_fit(updated: &CoefficientFit, direct: &CoefficientFit, tolerance: f64) {
        let coefficients = (&updated.coefficients[0], &direct.coefficients[0]);
        assert!(relative_difference(coefficients.0, coefficients.1) < tolerance);
        let rmse = (updated.system_rmse[0], direct.system_rmse[0]);
        assert!((rmse.0 - rmse.1).abs() <= 1e-9 * rmse.1, "{rmse:?}");
        assert!((updated.omega - direct.omega).abs() <= 1e-8 * direct.omega);
        let condition = (updated.condition_numbers[0], direct.condition_numbers[0]);
        assert!(
            (condition.0 - condition.1).abs() <= 1e-8 * condition.1,
            "{condition:?}"
        );
        assert_eq!(updated.flags, vec![None]);
    }

    #[test]
    fn two_updates_match_solving_the_reweighted_systems_from_scratch() {
        let (block, system, monomials) = block_and_system();
        let (_, factor) =
            fit_coefficients_on_block_with_factor(&block, &system, &monomials, &config()).unwrap();
        let factor = factor.expect("a well-conditioned fit keeps its factor");
        let first_rows: Vec<usize> = (0..system.rows.len()).filter(|r| r % 7 == 3).collect();
        let (once, heavier) = reweighted(&system, &first_rows, 64.0);
        let (updated, factor) =
            refit_with_heavier_rows(&factor, &block, &monomials, &heavier, &config()).unwrap();
        let direct = fit_coefficients_on_block(&block, &once, &monomials, &config()).unwrap();
        assert_same_fit(&updated, &direct, 1e-11);
        // A second pass on rows partly reweighted already.
        let second_rows: Vec<usize> = (0..system.rows.len()).filter(|r| r % 5 == 3).collect();
        let (twice, heavier) = reweighted(&once, &second_rows, 64.0);
        let (updated, _) =
            refit_with_heavier_rows(&factor, &block, &monomials, &heavier, &config()).unwrap();
        let direct = fit_coefficients_on_block(&block, &twice, &monomials, &config()).unwrap();
        assert_same_fit(&updated, &direct, 1e-10);
    }

    #[test]
    fn no_heavier_rows_leave_the_fit_as_it_was() {
        let (block, system, monomials) = block_and_system();
        let (fit, factor) =
            fit_coefficients_on_block_with_factor(&block, &system, &monomials, &config()).unwrap();
        let (same, _) = refit_with_heavier_rows(
            &factor.unwrap(),
            &block,
            &monomials,
            &HeavierRows::default(),
            &config(),
        )
        .unwrap();
        assert!(relative_difference(&same.coefficients[0], &fit.coefficients[0]) < 1e-12);
    }

    #[test]
    fn a_regularized_fit_has_no_factor_and_a_bad_update_is_refused() {
        let (block, system, mut monomials) = block_and_system();
        // 10 terms over 8 rows: under-sampled, so regularized and without a factor.
        assert_eq!(monomials.len(), 10);
        let few = BlockSystem {
            rows: system.rows[..8].to_vec(),
            targets: system.targets[..8].to_vec(),
            weights: vec![1.0; 8],
        };
        let (fit, factor) =
            fit_coefficients_on_block_with_factor(&block, &few, &monomials, &config()).unwrap();
        assert!(fit.flags[0].is_some());
        assert!(factor.is_none());
        let (_, factor) =
            fit_coefficients_on_block_with_factor(&block, &system, &monomials, &config()).unwrap();
        let factor = factor.unwrap();
        let bad = HeavierRows {
            rows: vec![0],
            added_weights: vec![f64::NAN],
            targets: vec![1.0],
        };
        assert!(refit_with_heavier_rows(&factor, &block, &monomials, &bad, &config()).is_none());
        let outside = HeavierRows {
            rows: vec![block.rows() as u32],
            added_weights: vec![1.0],
            targets: vec![1.0],
        };
        assert!(
            refit_with_heavier_rows(&factor, &block, &monomials, &outside, &config()).is_none()
        );
        // One row weighing 1e30 more takes the condition number past the limit.
        let heavy = HeavierRows {
            rows: vec![5],
            added_weights: vec![1e30],
            targets: vec![system.targets[5]],
        };
        assert!(refit_with_heavier_rows(&factor, &block, &monomials, &heavy, &config()).is_none());
        let none = HeavierRows::default();
        assert!(refit_with_heavier_rows(&factor, &block, &monomials, &none, &config()).is_some());
        assert!(
            refit_with_heavier_rows(&factor, &block, &monomials[..9], &none, &config()).is_none()
        );
        // Another set of the same length is not the factor's.
        monomials[9] = Monomial::new([4, 0, 0, 0]);
        assert!(refit_with_heavier_rows(&factor, &block, &monomials, &none, &config()).is_none());
    }
}
