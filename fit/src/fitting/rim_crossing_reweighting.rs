//! A zone's squared rim-ratio fits refitted with more weight on the training rays they put
//! on the wrong side of their rim.
//!
//! The runtime only compares each squared rim ratio with 1 (the largest of them decides
//! whether a ray is drawn), so what matters of such a fit is where it crosses 1, and a
//! least-squares fit of the ratio puts that crossing wherever the ratio's overall shape
//! pulls it. After the zone's first solve, the rays of the output's system whose fitted
//! ratio lies on the other side of 1 from the traced one (a ray the rim clips predicted
//! inside it, or the reverse) get `weight_factor` times their weight and the output is
//! solved again, up to `passes` times ([`RimRefitConfig`], where the defaults' measurements
//! are). A pass is kept only if
//! it lowers the τ-weighted share of such rays; otherwise the fit before it stays. If each
//! output puts its own rim on the right side of every ray, their maximum does too.
//!
//! This is iteratively reweighted least squares towards a classification loss, as in
//! boosting-style reweighting (Freund & Schapire 1997, "A decision-theoretic
//! generalization of on-line learning"), applied here to the sign of ρ² − 1 only.

use flarefit_schemas::coefficient_table::Output;
use flarefit_schemas::dataset::DatasetBlock;
use flarefit_schemas::fit_config::RimRefitConfig;

use crate::solver::{
    fit_coefficients_on_block_with_factor, refit_with_heavier_rows, BlockPowers, BlockSystem,
    CoefficientFit, GreedyConfig, HeavierRows, Monomial, SolverError, TriangularFactor,
};
use crate::training::sample_classification::is_valid_class;

/// Σ τ over the valid rays of `block`: what [`worth_reweighting`]'s share is of.
pub fn valid_tau(block: &DatasetBlock) -> f64 {
    let tau = Output::Transmittance.index();
    block
        .samples
        .iter()
        .filter(|s| is_valid_class(s.class))
        .map(|s| s.outputs[tau].max(0.0))
        .sum()
}

/// Whether `misclassified` τ (Σ over rays, as [`misclassified_tau`]) is worth refitting
/// for in a block whose valid rays carry `valid_tau` in all.
pub fn worth_reweighting(config: &RimRefitConfig, misclassified: f64, valid_tau: f64) -> bool {
    misclassified > config.min_misclassified_share * valid_tau
}

/// The fit of one rim-ratio output over `system` (as [`refit_towards_the_rim`] takes it):
/// the plain solve of `monomials`, then the reweighting passes of `refit` from its factor.
#[allow(clippy::too_many_arguments)]
pub fn fit_towards_the_rim(
    refit: &RimRefitConfig,
    powers: &BlockPowers,
    block: &DatasetBlock,
    system: &BlockSystem,
    monomials: &[Monomial],
    config: &GreedyConfig,
    valid_tau: f64,
) -> Result<CoefficientFit, SolverError> {
    let (first, factor) = fit_coefficients_on_block_with_factor(powers, system, monomials, config)?;
    refit_towards_the_rim(
        refit, powers, block, system, monomials, config, first, factor, valid_tau,
    )
}

/// The fit of one rim-ratio output over `system` (the block's system of that output, as
/// [`output_block_system`](super::output_systems::output_block_system) gives it) after the
/// reweighting passes of `refit`: `first` (the plain solve of `monomials`) unless a pass
/// puts less τ on the wrong side of 1; `valid_tau` is Σ τ over the block's valid rays.
/// Each pass updates the triangular factor of the fit before it with the rows that weigh
/// more (`first_factor` is `first`'s, where it had one: see the solver's
/// `heavier_rows_refit`), and solves the reweighted system from scratch only where there is
/// no factor to update or the update is refused.
#[allow(clippy::too_many_arguments)]
pub fn refit_towards_the_rim(
    refit: &RimRefitConfig,
    powers: &BlockPowers,
    block: &DatasetBlock,
    system: &BlockSystem,
    monomials: &[Monomial],
    config: &GreedyConfig,
    first: CoefficientFit,
    first_factor: Option<TriangularFactor>,
    valid_tau: f64,
) -> Result<CoefficientFit, SolverError> {
    let Some(coefficients) = first.coefficients.first() else {
        return Ok(first);
    };
    let mut predictions = powers.polynomial_at_rows(monomials, coefficients, &system.rows);
    let mut wrong = misclassified_tau(block, system, &predictions);
    if !worth_reweighting(refit, wrong, valid_tau) {
        return Ok(first);
    }
    let mut kept = first;
    let mut weighted = system.clone();
    let mut factor = first_factor;
    for _ in 0..refit.passes {
        let Some(next_system) = reweighted_system(&weighted, &predictions, refit.weight_factor)
        else {
            break;
        };
        let updated = factor.as_ref().and_then(|f| {
            let heavier = heavier_rows(&weighted, &predictions, refit.weight_factor);
            refit_with_heavier_rows(f, powers, monomials, &heavier, config)
        });
        let (next, next_factor) = match updated {
            Some((fit, factor)) => (fit, Some(factor)),
            None => fit_coefficients_on_block_with_factor(powers, &next_system, monomials, config)?,
        };
        let Some(next_coefficients) = next.coefficients.first() else {
            break;
        };
        let next_predictions =
            powers.polynomial_at_rows(monomials, next_coefficients, &system.rows);
        let next_wrong = misclassified_tau(block, system, &next_predictions);
        if next_wrong >= wrong || !next_wrong.is_finite() {
            break;
        }
        (kept, predictions, wrong, weighted, factor) =
            (next, next_predictions, next_wrong, next_system, next_factor);
    }
    Ok(kept)
}

/// Whether a fitted squared ratio `predicted` and the traced one `traced` lie on different
/// sides of 1 (exactly 1 counts as inside, as at run time: a ray is clipped where ρ > 1).
pub fn on_the_wrong_side(predicted: f64, traced: f64) -> bool {
    (predicted > 1.0) != (traced > 1.0)
}

/// Σ τ over the rows of `system` whose `predictions` (one per row, in row order) are on the
/// wrong side of 1: light drawn or lost by this output alone, in τ units summed over rays.
pub fn misclassified_tau(block: &DatasetBlock, system: &BlockSystem, predictions: &[f64]) -> f64 {
    let tau = Output::Transmittance.index();
    system
        .rows
        .iter()
        .zip(&system.targets)
        .zip(predictions)
        .filter(|((_, &traced), &predicted)| on_the_wrong_side(predicted, traced))
        .map(|((&row, _), _)| block.samples[row as usize].outputs[tau].max(0.0))
        .sum()
}

/// `system` with the weight of every row whose prediction is on the wrong side of 1
/// multiplied by `factor`; `None` when no row is.
pub fn reweighted_system(
    system: &BlockSystem,
    predictions: &[f64],
    factor: f64,
) -> Option<BlockSystem> {
    let mut any = false;
    let weights = system
        .targets
        .iter()
        .zip(&system.weights)
        .zip(predictions)
        .map(|((&traced, &weight), &predicted)| {
            if on_the_wrong_side(predicted, traced) {
                any = true;
                weight * factor
            } else {
                weight
            }
        })
        .collect();
    any.then(|| BlockSystem {
        rows: system.rows.clone(),
        targets: system.targets.clone(),
        weights,
    })
}

/// The rows of `system` with a positive weight whose `predictions` are on the wrong side of
/// 1, with the weight each gains when multiplied by `factor`: what
/// [`reweighted_system`] changes, as rows added to the fit.
pub fn heavier_rows(system: &BlockSystem, predictions: &[f64], factor: f64) -> HeavierRows {
    let mut heavier = HeavierRows::default();
    for (((&row, &traced), &weight), &predicted) in system
        .rows
        .iter()
        .zip(&system.targets)
        .zip(&system.weights)
        .zip(predictions)
    {
        if weight > 0.0 && on_the_wrong_side(predicted, traced) {
            heavier.rows.push(row);
            heavier.added_weights.push(weight * (factor - 1.0));
            heavier.targets.push(traced);
        }
    }
    heavier
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exactly_one_is_inside_and_a_crossing_either_way_is_wrong() {
        assert!(!on_the_wrong_side(1.0, 0.5));
        assert!(on_the_wrong_side(1.0 + 1e-12, 1.0));
        assert!(on_the_wrong_side(0.9, 1.1));
        assert!(!on_the_wrong_side(1.2, 1.01));
    }

    #[test]
    fn a_block_is_refitted_only_above_the_share() {
        let config = RimRefitConfig::default();
        let share = config.min_misclassified_share;
        assert!(!worth_reweighting(&config, 0.0, 0.0));
        assert!(!worth_reweighting(&config, share * 100.0, 100.0));
        assert!(worth_reweighting(&config, share * 101.0, 100.0));
    }

    #[test]
    fn only_the_rows_on_the_wrong_side_weigh_more() {
        let system = BlockSystem {
            rows: vec![0, 1, 2],
            targets: vec![0.8, 1.1, 1.05],
            weights: vec![1.0, 2.0, 3.0],
        };
        let reweighted = reweighted_system(&system, &[1.2, 1.3, 0.9], 64.0).unwrap();
        assert_eq!(reweighted.weights, vec![64.0, 2.0, 192.0]);
        assert_eq!(reweighted.rows, system.rows);
        assert!(reweighted_system(&system, &[0.8, 1.1, 1.05], 64.0).is_none());
    }

    #[test]
    fn the_heavier_rows_are_what_the_reweighting_adds() {
        let system = BlockSystem {
            rows: vec![4, 5, 6, 7],
            targets: vec![0.8, 1.1, 1.05, 0.9],
            weights: vec![1.0, 2.0, 3.0, 0.0],
        };
        let predictions = [1.2, 1.3, 0.9, 1.4];
        let heavier = heavier_rows(&system, &predictions, 64.0);
        assert_eq!(heavier.rows, vec![4, 6]);
        assert_eq!(heavier.added_weights, vec![63.0, 189.0]);
        assert_eq!(heavier.targets, vec![0.8, 1.05]);
        let reweighted = reweighted_system(&system, &predictions, 64.0).unwrap();
        for ((row, added), target) in heavier
            .rows
            .iter()
            .zip(&heavier.added_weights)
            .zip(&heavier.targets)
        {
            let i = system.rows.iter().position(|r| r == row).unwrap();
            assert_eq!(reweighted.weights[i], system.weights[i] + added);
            assert_eq!(system.targets[i], *target);
        }
        for (i, row) in system.rows.iter().enumerate() {
            if !heavier.rows.contains(row) {
                assert_eq!(reweighted.weights[i], system.weights[i], "row {row}");
            }
        }
    }
}
