//! Weighted least squares for a fixed set: accuracy against an SVD reference, the
//! regularization flags, and the irrelevance of zero-weight samples.

use super::synthetic::{m, polynomial, Random};
use crate::solver::{fit_coefficients, FitSystem, GreedyConfig, Monomial, SystemFlag};
use nalgebra::{DMatrix, DVector};

/// The weighted least-squares solution by SVD of √w·V (reference).
fn svd_reference(system: &FitSystem, monomials: &[Monomial]) -> Vec<f64> {
    let rows = system.sample_count();
    let matrix = DMatrix::from_fn(rows, monomials.len(), |r, k| {
        system.weights[r].sqrt() * monomials[k].evaluate(&system.inputs[r])
    });
    let rhs = DVector::from_fn(rows, |r, _| system.weights[r].sqrt() * system.targets[r]);
    matrix
        .svd(true, true)
        .solve(&rhs, 0.0)
        .unwrap()
        .iter()
        .copied()
        .collect()
}

#[test]
fn well_conditioned_fit_matches_svd_and_reports_condition() {
    let mut random = Random::new(21);
    let monomials = vec![
        Monomial::CONSTANT,
        m([1, 0, 0, 0]),
        m([0, 2, 0, 0]),
        m([1, 1, 0, 1]),
        m([0, 0, 3, 0]),
    ];
    let inputs: Vec<[f64; 4]> = (0..500).map(|_| random.cube_point()).collect();
    let targets = inputs
        .iter()
        .map(|u| (u[0] + 0.3 * u[1]).sin() + u[2] * u[3])
        .collect();
    let weights = (0..500).map(|_| random.uniform(0.1, 3.0)).collect();
    let system = FitSystem::new(inputs, targets, weights).unwrap();
    let fit = fit_coefficients(
        std::slice::from_ref(&system),
        &monomials,
        &GreedyConfig::default(),
    )
    .unwrap();
    let reference = svd_reference(&system, &monomials);
    for (c, r) in fit.coefficients[0].iter().zip(&reference) {
        assert!((c - r).abs() <= 1e-12 * r.abs().max(1.0), "{c} vs {r}");
    }
    assert_eq!(fit.flags[0], None);
    // The condition number of √w·V from its SVD.
    let matrix = DMatrix::from_fn(500, monomials.len(), |r, k| {
        system.weights[r].sqrt() * monomials[k].evaluate(&system.inputs[r])
    });
    let singular = matrix.singular_values();
    let condition = singular.max() / singular.min();
    assert!((fit.condition_numbers[0] - condition).abs() <= 1e-9 * condition);
    // ω = Σ w (ŷ − y)² / |θ| and RMSE = √ω.
    let weighted_rss: f64 = (0..500)
        .map(|r| {
            let y_hat = polynomial(&monomials, &fit.coefficients[0], &system.inputs[r]);
            system.weights[r] * (y_hat - system.targets[r]).powi(2)
        })
        .sum();
    let rmse = (weighted_rss / 500.0).sqrt();
    assert!((fit.system_rmse[0] - rmse).abs() <= 1e-12 * rmse);
    assert!((fit.omega - (weighted_rss / 500.0).powi(2)).abs() <= 1e-11 * fit.omega);
}

/// One degenerate system: the expected flag and a check on the coefficients.
struct FlagCase {
    name: &'static str,
    system: FitSystem,
    monomials: Vec<Monomial>,
    expected: SystemFlag,
    check: fn(&[f64]),
}

fn check_flag_case(case: FlagCase) {
    let fit = fit_coefficients(
        std::slice::from_ref(&case.system),
        &case.monomials,
        &GreedyConfig::default(),
    )
    .unwrap_or_else(|e| panic!("{}: {e}", case.name));
    let coefficients = &fit.coefficients[0];
    assert!(
        coefficients.iter().all(|c| c.is_finite()),
        "{}: {coefficients:?}",
        case.name
    );
    assert!(
        fit.system_rmse[0].is_finite() && fit.omega.is_finite(),
        "{}",
        case.name
    );
    let flag = fit.flags[0].unwrap_or_else(|| panic!("{}: no flag", case.name));
    match (flag, case.expected) {
        (
            SystemFlag::IllConditioned { condition },
            SystemFlag::IllConditioned { condition: limit },
        ) => {
            assert!(
                condition > limit && condition.is_finite(),
                "{}: condition {condition}",
                case.name
            );
            assert_eq!(fit.condition_numbers[0], condition);
        }
        (flag, expected) => assert_eq!(flag, expected, "{}", case.name),
    }
    (case.check)(coefficients);
}

fn system_from(inputs: Vec<[f64; 4]>, target: impl Fn(&[f64; 4]) -> f64) -> FitSystem {
    let targets = inputs.iter().map(&target).collect();
    FitSystem::unweighted(inputs, targets).unwrap()
}

#[test]
fn degenerate_systems_are_regularized_and_flagged() {
    let mut random = Random::new(22);
    // u1 = u0 (1 + 1e-12 ξ): columns u0 and u1 nearly parallel.
    let nearly_parallel: Vec<[f64; 4]> = (0..200)
        .map(|_| {
            let x = random.uniform(-1.0, 1.0);
            [
                x,
                x * (1.0 + 1e-12 * random.normal()),
                random.uniform(-1.0, 1.0),
                0.5,
            ]
        })
        .collect();
    let three_samples: Vec<[f64; 4]> = (0..3).map(|_| random.cube_point()).collect();
    let pupil: Vec<[f64; 4]> = (0..200).map(|_| random.pupil_point()).collect();
    let zero_first: Vec<[f64; 4]> = (0..50)
        .map(|_| [0.0, random.uniform(-1.0, 1.0), 0.2, 0.8])
        .collect();
    let cases = vec![
        FlagCase {
            name: "nearly parallel columns",
            system: system_from(nearly_parallel, |u| u[0] + u[1] + 0.1),
            monomials: vec![Monomial::CONSTANT, m([1, 0, 0, 0]), m([0, 1, 0, 0])],
            expected: SystemFlag::IllConditioned { condition: 1e10 },
            // The ridge splits the common direction evenly: c_u0 + c_u1 ≈ 2, both ≈ 1.
            check: |c| {
                assert!(
                    (c[0] - 0.1).abs() < 1e-6
                        && (c[1] + c[2] - 2.0).abs() < 1e-6
                        && (c[1] - c[2]).abs() < 1e-3,
                    "{c:?}"
                )
            },
        },
        FlagCase {
            name: "fewer samples than terms",
            system: system_from(three_samples, |u| u[0] - u[1]),
            monomials: vec![
                Monomial::CONSTANT,
                m([1, 0, 0, 0]),
                m([0, 1, 0, 0]),
                m([0, 0, 1, 0]),
                m([0, 0, 0, 1]),
            ],
            expected: SystemFlag::UnderSampled {
                samples: 3,
                terms: 5,
                rank: 3,
            },
            check: |c| assert!(c.iter().all(|x| x.abs() < 10.0), "{c:?}"),
        },
        FlagCase {
            name: "1, r_p and 1 - r_p are dependent",
            system: system_from(pupil, |u| 2.0 + u[2]),
            monomials: vec![Monomial::CONSTANT, m([0, 0, 1, 0]), m([0, 0, 0, 1])],
            expected: SystemFlag::UnderSampled {
                samples: 200,
                terms: 3,
                rank: 2,
            },
            // Any c with c0 + c3 = 2 and c2 − c3 = 1 fits; the ridge picks a bounded one.
            check: |c| {
                assert!(
                    (c[0] + c[2] - 2.0).abs() < 1e-6 && (c[1] - c[2] - 1.0).abs() < 1e-6,
                    "{c:?}"
                )
            },
        },
        FlagCase {
            name: "a column that is zero on every sample",
            system: system_from(zero_first, |u| 3.0 * u[1]),
            monomials: vec![m([0, 1, 0, 0]), m([1, 0, 0, 0])],
            expected: SystemFlag::UnderSampled {
                samples: 50,
                terms: 2,
                rank: 1,
            },
            check: |c| assert!((c[0] - 3.0).abs() < 1e-6 && c[1] == 0.0, "{c:?}"),
        },
        FlagCase {
            name: "all weights zero",
            system: FitSystem::new(vec![[0.1; 4]; 4], vec![1.0; 4], vec![0.0; 4]).unwrap(),
            monomials: vec![Monomial::CONSTANT, m([1, 0, 0, 0])],
            expected: SystemFlag::Empty,
            check: |c| assert_eq!(c, &[0.0, 0.0]),
        },
        FlagCase {
            name: "no samples at all",
            system: FitSystem::new(Vec::new(), Vec::new(), Vec::new()).unwrap(),
            monomials: vec![Monomial::CONSTANT],
            expected: SystemFlag::Empty,
            check: |c| assert_eq!(c, &[0.0]),
        },
    ];
    for case in cases {
        check_flag_case(case);
    }
}

#[test]
fn zero_weight_samples_do_not_influence_the_fit() {
    let mut random = Random::new(23);
    let monomials = vec![Monomial::CONSTANT, m([1, 0, 0, 0]), m([0, 1, 1, 0])];
    let inputs: Vec<[f64; 4]> = (0..300).map(|_| random.pupil_point()).collect();
    let targets: Vec<f64> = inputs
        .iter()
        .map(|u| u[0] * (1.0 + u[2]) + 0.01 * random.normal())
        .collect();
    let weights: Vec<f64> = (0..300).map(|_| random.uniform(0.5, 1.5)).collect();
    let clean = FitSystem::new(inputs.clone(), targets.clone(), weights.clone()).unwrap();
    // Interleave outliers with w = 0.
    let (mut noisy_inputs, mut noisy_targets, mut noisy_weights) =
        (Vec::new(), Vec::new(), Vec::new());
    for r in 0..300 {
        noisy_inputs.push(inputs[r]);
        noisy_targets.push(targets[r]);
        noisy_weights.push(weights[r]);
        if r % 3 == 0 {
            noisy_inputs.push(random.cube_point());
            noisy_targets.push(1e6 * random.normal());
            noisy_weights.push(0.0);
        }
    }
    let noisy = FitSystem::new(noisy_inputs, noisy_targets, noisy_weights).unwrap();
    let config = GreedyConfig::default();
    let a = fit_coefficients(std::slice::from_ref(&clean), &monomials, &config).unwrap();
    let b = fit_coefficients(std::slice::from_ref(&noisy), &monomials, &config).unwrap();
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a.coefficients[0]), bits(&b.coefficients[0]));
    assert_eq!(a.omega.to_bits(), b.omega.to_bits());
    let greedy_clean = crate::solver::greedy_fit(&[clean], &config).unwrap();
    let greedy_noisy = crate::solver::greedy_fit(&[noisy], &config).unwrap();
    assert_eq!(greedy_clean, greedy_noisy);
    // A non-zero weight on the outliers does change the fit (the check can fail).
    let mut heavy = FitSystem::new(vec![[0.5; 4]], vec![1e6], vec![1.0]).unwrap();
    heavy.inputs.extend_from_slice(&inputs);
    heavy.targets.extend_from_slice(&targets);
    heavy.weights.extend_from_slice(&weights);
    let c = fit_coefficients(std::slice::from_ref(&heavy), &monomials, &config).unwrap();
    assert!((c.coefficients[0][0] - a.coefficients[0][0]).abs() > 1.0);
}

/// Extending a system's QR by one term agrees with factoring the larger set from scratch.
fn check_added_term(system: &FitSystem, set: &[Monomial], added: Monomial) {
    use crate::solver::prepared_system::PreparedSystem;
    use crate::solver::weighted_least_squares::{
        solve_system, solve_system_with_added_term, SolveSettings,
    };
    let settings = SolveSettings {
        condition_limit: 1e10,
        ridge_lambda: 1e-10,
    };
    let prepared = PreparedSystem::new(system, 5).unwrap();
    let mut set = set.to_vec();
    set.sort();
    let before = solve_system(&prepared, &set, settings);
    let mut larger = set.clone();
    larger.push(added);
    larger.sort();
    let index = larger.iter().position(|m| *m == added).unwrap();
    let extended =
        solve_system_with_added_term(&prepared, &before.scoring, &larger, index, settings);
    let scratch = solve_system(&prepared, &larger, settings);
    assert_eq!(
        std::mem::discriminant(&extended.flag),
        std::mem::discriminant(&scratch.flag),
        "{added}: {:?} vs {:?}",
        extended.flag,
        scratch.flag
    );
    assert_eq!(extended.flag.is_some(), scratch.flag.is_some());
    for (a, b) in extended.coefficients.iter().zip(&scratch.coefficients) {
        assert!(
            (a - b).abs() <= 1e-10 * b.abs().max(1.0),
            "{added}: {a} vs {b}"
        );
    }
    assert!(
        (extended.weighted_rss - scratch.weighted_rss).abs()
            <= 1e-10 * scratch.weighted_rss.max(1e-300)
    );
    if scratch.flag.is_none() {
        let difference = (extended.condition - scratch.condition).abs();
        assert!(
            difference <= 1e-8 * scratch.condition,
            "{added}: {} vs {}",
            extended.condition,
            scratch.condition
        );
    } else {
        // A rank-deficient condition number is rounding noise; both must exceed the limit.
        assert!(
            extended.condition > 1e10 && scratch.condition > 1e10,
            "{added}"
        );
    }
}

#[test]
fn extending_the_factorization_matches_refactoring() {
    let mut random = Random::new(24);
    let inputs: Vec<[f64; 4]> = (0..400).map(|_| random.pupil_point()).collect();
    let targets = inputs
        .iter()
        .map(|u| (2.0 * u[0]).sin() + u[1] * u[2])
        .collect();
    let weights = (0..400)
        .map(|r| {
            if r % 5 == 0 {
                0.0
            } else {
                random.uniform(0.5, 2.0)
            }
        })
        .collect();
    let system = FitSystem::new(inputs, targets, weights).unwrap();
    let set = [m([1, 0, 0, 0]), Monomial::CONSTANT, m([0, 1, 1, 0])];
    // In the middle, at the front and at the end of the sorted set.
    check_added_term(&system, &set, m([0, 0, 1, 0]));
    check_added_term(&system, &set, m([3, 0, 0, 0]));
    check_added_term(
        &system,
        &[m([1, 0, 0, 0]), m([0, 1, 1, 0])],
        Monomial::CONSTANT,
    );
    // 1 − r_p is dependent on 1 and r_p: both paths flag the system.
    check_added_term(
        &system,
        &[Monomial::CONSTANT, m([0, 0, 1, 0])],
        m([0, 0, 0, 1]),
    );
}
