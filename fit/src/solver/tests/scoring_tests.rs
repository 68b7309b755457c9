//! QR-based move predictions against exact refits of the modified sets.

use super::synthetic::{m, relative_difference, Random};
use crate::solver::candidate_scoring::{
    score_system, ScoringState, SystemScores, EXACT_PATH_RATIO,
};
use crate::solver::incremental_qr::IncrementalQr;
use crate::solver::prepared_system::PreparedSystem;
use crate::solver::weighted_least_squares::{solve_system, SolveSettings};
use crate::solver::{FitSystem, Monomial};

const SETTINGS: SolveSettings = SolveSettings {
    condition_limit: 1e10,
    ridge_lambda: 1e-10,
};

fn refit_rss(system: &PreparedSystem, set: &[Monomial]) -> f64 {
    let solution = solve_system(system, set, SETTINGS);
    assert_eq!(solution.flag, None, "refit of {set:?} was regularized");
    solution.weighted_rss
}

/// A weighted system with a smooth target, some zero weights and lens-like inputs.
fn weighted_system(seed: u64, samples: usize) -> PreparedSystem {
    let mut random = Random::new(seed);
    let inputs: Vec<[f64; 4]> = (0..samples).map(|_| random.pupil_point()).collect();
    let targets = inputs
        .iter()
        .map(|u| (1.0 + u[0]).exp() * (0.5 * u[1]).cos() + 0.01 * random.normal())
        .collect();
    let weights = (0..samples)
        .map(|r| {
            if r % 7 == 0 {
                0.0
            } else {
                random.uniform(0.2, 2.0)
            }
        })
        .collect();
    PreparedSystem::new(&FitSystem::new(inputs, targets, weights).unwrap(), 5).unwrap()
}

fn scores_for(
    system: &PreparedSystem,
    set: &[Monomial],
    pool: &[Monomial],
) -> (ScoringState, SystemScores) {
    let state = ScoringState::new(system, set, SETTINGS.condition_limit);
    let mut column = Vec::new();
    let scores = score_system(system, &state, pool, &mut column);
    (state, scores)
}

fn check_prediction(predicted: f64, exact: f64, what: &str) {
    assert!(
        relative_difference(predicted, exact, 1e-300) <= 1e-10,
        "{what}: predicted {predicted}, exact {exact}"
    );
}

#[test]
fn predictions_match_refits_for_add_drop_and_replace() {
    let system = weighted_system(11, 400);
    let set = vec![
        Monomial::CONSTANT,
        m([1, 0, 0, 0]),
        m([0, 0, 0, 2]),
        m([0, 1, 1, 0]),
    ];
    let pool = vec![
        m([0, 1, 0, 0]),
        m([2, 0, 0, 0]),
        m([1, 0, 0, 1]),
        m([0, 0, 3, 0]),
        m([1, 1, 1, 1]),
        m([0, 2, 0, 0]),
    ];
    let (state, scores) = scores_for(&system, &set, &pool);
    check_prediction(scores.current, refit_rss(&system, &set), "current");
    check_prediction(state.residual_sum_of_squares(), scores.current, "state");
    for (j, removed) in set.iter().enumerate() {
        let without: Vec<Monomial> = set.iter().copied().filter(|x| x != removed).collect();
        check_prediction(
            scores.drop[j],
            refit_rss(&system, &without),
            &format!("drop {removed}"),
        );
        for (a, added) in pool.iter().enumerate() {
            let mut replaced = without.clone();
            replaced.push(*added);
            check_prediction(
                scores.replace[j * pool.len() + a],
                refit_rss(&system, &replaced),
                &format!("replace {removed} by {added}"),
            );
        }
    }
    for (a, added) in pool.iter().enumerate() {
        let mut with = set.clone();
        with.push(*added);
        check_prediction(
            scores.add[a],
            refit_rss(&system, &with),
            &format!("add {added}"),
        );
    }
    // Adding never hurts, dropping never helps.
    assert!(scores.add.iter().all(|&r| r <= scores.current));
    assert!(scores.drop.iter().all(|&r| r >= scores.current));
}

#[test]
fn dependent_candidate_scores_no_gain_but_a_swap_of_equal_span_is_exact() {
    // u3 = 1 − u2 exactly, so span{1, u2} = span{1, u3} = span{u2, u3}.
    let system = weighted_system(12, 300);
    let set = vec![Monomial::CONSTANT, m([0, 0, 1, 0])];
    let pool = vec![m([0, 0, 0, 1]), m([1, 0, 0, 0])];
    let (_, scores) = scores_for(&system, &set, &pool);
    assert_eq!(
        scores.add[0], scores.current,
        "a dependent column must not gain"
    );
    assert!(scores.add[1] < scores.current);
    for j in 0..2 {
        let mut swapped: Vec<Monomial> = set.iter().copied().filter(|x| *x != set[j]).collect();
        swapped.push(pool[0]);
        check_prediction(
            scores.replace[j * pool.len()],
            refit_rss(&system, &swapped),
            "swap",
        );
        check_prediction(
            scores.replace[j * pool.len()],
            scores.current,
            "swap keeps the span",
        );
    }
}

#[test]
fn dependent_term_of_the_set_is_left_out_and_dropping_it_costs_nothing() {
    let system = weighted_system(13, 300);
    let set = vec![Monomial::CONSTANT, m([0, 0, 0, 1]), m([0, 0, 1, 0])];
    let (_, scores) = scores_for(&system, &set, &[]);
    // The last of the three dependent columns is refused; dropping it changes nothing.
    assert_eq!(scores.drop[2], scores.current);
    check_prediction(
        scores.current,
        refit_rss(&system, &set[..2]),
        "rank-2 residual",
    );
}

/// ‖part of `candidate`'s column orthogonal to the set's columns‖² / ‖column‖².
fn orthogonal_ratio(system: &PreparedSystem, set: &[Monomial], candidate: Monomial) -> f64 {
    let rows = system.rows();
    let mut qr = IncrementalQr::new(system.weighted_targets(), set.len());
    let mut column = vec![0.0; rows];
    for monomial in set {
        system.fill_weighted_column(monomial, &mut column);
        qr.append(&mut column, 0.0);
    }
    system.fill_weighted_column(&candidate, &mut column);
    let norm_squared: f64 = column.iter().map(|v| v * v).sum();
    qr.apply_transpose(&mut column);
    column[set.len()..].iter().map(|v| v * v).sum::<f64>() / norm_squared
}

#[test]
fn nearly_dependent_candidates_are_scored_accurately() {
    // Powers of r_p ∈ [0, 1] and of 1 − r_p overlap strongly: some candidates keep less than
    // EXACT_PATH_RATIO of their norm after orthogonalization and take the reflector path.
    let system = weighted_system(14, 2000);
    let set = vec![
        Monomial::CONSTANT,
        m([0, 0, 1, 0]),
        m([0, 0, 2, 0]),
        m([0, 0, 3, 0]),
        m([0, 0, 4, 0]),
        m([1, 0, 0, 0]),
    ];
    let pool = vec![
        m([0, 0, 5, 0]),
        m([0, 0, 0, 5]),
        m([0, 0, 3, 2]),
        m([1, 0, 1, 0]),
        m([0, 1, 0, 0]),
    ];
    let ratios: Vec<f64> = pool
        .iter()
        .map(|&c| orthogonal_ratio(&system, &set, c))
        .collect();
    assert!(ratios.iter().any(|&r| r < EXACT_PATH_RATIO), "{ratios:?}");
    assert!(ratios.iter().any(|&r| r > EXACT_PATH_RATIO), "{ratios:?}");
    let (_, scores) = scores_for(&system, &set, &pool);
    for (a, added) in pool.iter().enumerate() {
        let mut with = set.clone();
        with.push(*added);
        check_prediction(
            scores.add[a],
            refit_rss(&system, &with),
            &format!("add {added} (ratio {:e})", ratios[a]),
        );
        for (j, removed) in set.iter().enumerate() {
            let mut replaced: Vec<Monomial> =
                set.iter().copied().filter(|x| x != removed).collect();
            replaced.push(*added);
            check_prediction(
                scores.replace[j * pool.len() + a],
                refit_rss(&system, &replaced),
                &format!("replace {removed} by {added}"),
            );
        }
    }
}

#[test]
fn a_candidate_almost_parallel_to_a_term_is_scored_through_the_reflectors() {
    // u1 = u0 + 1e-5 ξ: the column u1 keeps about 1e-10 of its squared norm after
    // orthogonalization against u0, far below EXACT_PATH_RATIO; the subtraction
    // ‖a‖² − ‖h‖² alone would keep only about 6 digits of it.
    let mut random = Random::new(15);
    let inputs: Vec<[f64; 4]> = (0..500)
        .map(|_| {
            let x = random.uniform(-1.0, 1.0);
            [
                x,
                x + 1e-5 * random.normal(),
                random.uniform(-1.0, 1.0),
                0.5,
            ]
        })
        .collect();
    let targets = inputs
        .iter()
        .map(|u| u[0] + u[1] + 1e-7 * random.normal())
        .collect();
    let system = PreparedSystem::new(&FitSystem::unweighted(inputs, targets).unwrap(), 5).unwrap();
    let set = vec![m([1, 0, 0, 0])];
    let pool = vec![m([0, 1, 0, 0])];
    let ratio = orthogonal_ratio(&system, &set, pool[0]);
    assert!(ratio < 1e-9 && ratio > 1e-11, "{ratio:e}");
    let (_, scores) = scores_for(&system, &set, &pool);
    check_prediction(
        scores.add[0],
        refit_rss(&system, &[set[0], pool[0]]),
        "add u1",
    );
    assert!(scores.add[0] < 0.01 * scores.current);
}
