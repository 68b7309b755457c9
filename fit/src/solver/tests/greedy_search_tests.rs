//! The greedy search end to end.

use super::synthetic::{m, polynomial_systems, smooth_systems, Random};
use crate::solver::{
    greedy_fit, greedy_fit_from, FitSystem, FitSystemError, GreedyConfig, GreedyFit, Monomial,
    MoveKind, Parity, SolverError, StopReason,
};

fn sorted(mut set: Vec<Monomial>) -> Vec<Monomial> {
    set.sort();
    set
}

fn describe(fit: &GreedyFit) -> String {
    let terms: Vec<String> = fit.monomials.iter().map(|m| m.to_string()).collect();
    format!(
        "terms [{}], moves {:?}, stop {:?}",
        terms.join(", "),
        fit.moves,
        fit.stop_reason
    )
}

/// A sparse polynomial to recover: its terms and a per-system coefficient rule.
struct RecoveryCase {
    name: &'static str,
    terms: Vec<Monomial>,
    config: GreedyConfig,
}

fn check_recovery(case: RecoveryCase) {
    let systems_count = 5;
    let coefficient = |system: usize, term: usize| {
        let base = [1.0, -0.8, 0.6, 1.2, -0.5][term % 5];
        base * (1.0 + 0.3 * system as f64) + 0.1 * term as f64
    };
    let systems = polynomial_systems(31, &case.terms, coefficient, systems_count, 400, 0.0);
    let fit = greedy_fit(&systems, &case.config).unwrap();
    assert_eq!(
        fit.monomials,
        sorted(case.terms.clone()),
        "{}: {}",
        case.name,
        describe(&fit)
    );
    assert_eq!(fit.stop_reason, StopReason::Converged, "{}", case.name);
    for system in 0..systems_count {
        for (k, monomial) in fit.monomials.iter().enumerate() {
            let term = case.terms.iter().position(|t| t == monomial).unwrap();
            let expected = coefficient(system, term);
            let found = fit.coefficients[system][k];
            assert!(
                (found - expected).abs() <= 1e-10,
                "{}: system {system} {monomial}: {found} vs {expected}",
                case.name
            );
        }
        assert!(fit.system_rmse[system] <= 1e-12, "{}", case.name);
        assert_eq!(fit.flags[system], None);
    }
}

#[test]
fn recovers_known_sparse_polynomials_exactly() {
    let exact = GreedyConfig {
        stop_rmse: 1e-12,
        ..GreedyConfig::default()
    };
    let cases = vec![
        RecoveryCase {
            name: "a chain of odd terms in u0, a proxy term pruned",
            terms: vec![
                m([1, 0, 0, 0]),
                m([1, 1, 0, 0]),
                m([1, 2, 0, 0]),
                m([1, 2, 0, 1]),
            ],
            config: GreedyConfig {
                prune_when_converged: true,
                ..exact.clone()
            },
        },
        RecoveryCase {
            name: "pure powers up to 4 with the constant",
            terms: vec![
                Monomial::CONSTANT,
                m([0, 0, 1, 0]),
                m([0, 0, 2, 0]),
                m([0, 0, 3, 0]),
                m([0, 0, 4, 0]),
            ],
            config: exact.clone(),
        },
        RecoveryCase {
            name: "mixed terms with exponents up to 4, extras pruned",
            terms: vec![
                m([0, 1, 0, 0]),
                m([0, 1, 0, 2]),
                m([2, 1, 0, 0]),
                m([4, 1, 0, 0]),
                m([1, 0, 1, 0]),
            ],
            config: GreedyConfig {
                prune_when_converged: true,
                ..exact.clone()
            },
        },
        RecoveryCase {
            name: "three terms, a direct path",
            terms: vec![m([0, 0, 0, 1]), m([0, 1, 0, 1]), m([0, 1, 1, 1])],
            config: exact.clone(),
        },
        RecoveryCase {
            name: "a term two steps from the rest, found at reach 2, extras pruned",
            terms: vec![
                m([1, 0, 0, 0]),
                m([1, 1, 0, 0]),
                m([0, 0, 4, 0]),
                m([1, 0, 0, 2]),
            ],
            config: GreedyConfig {
                prune_when_converged: true,
                ..exact.clone()
            },
        },
    ];
    let failures: Vec<String> = cases
        .into_iter()
        .filter_map(|case| {
            let name = case.name;
            std::panic::catch_unwind(|| check_recovery(case))
                .err()
                .map(|_| name.to_string())
        })
        .collect();
    assert!(failures.is_empty(), "failed cases: {failures:?}");
}

#[test]
fn omega_never_increases_and_each_expansion_clears_the_margin() {
    let terms = [
        m([1, 0, 0, 0]),
        m([1, 1, 0, 0]),
        m([0, 0, 2, 1]),
        m([2, 1, 1, 0]),
        m([0, 3, 0, 0]),
        m([1, 0, 3, 1]),
    ];
    let systems = polynomial_systems(
        32,
        &terms,
        |s, k| 1.0 / (1.0 + k as f64) + 0.05 * s as f64,
        8,
        600,
        0.02,
    );
    let config = GreedyConfig {
        stop_rmse: 0.0,
        max_terms: 6,
        ..GreedyConfig::default()
    };
    let fit = greedy_fit(&systems, &config).unwrap();
    assert!(fit.moves.len() >= 5, "{}", describe(&fit));
    assert_eq!(fit.omega_history.len(), fit.moves.len() + 1);
    for (i, pair) in fit.omega_history.windows(2).enumerate() {
        assert!(pair[1] <= pair[0], "move {i} raised omega: {pair:?}");
        let kind = fit.moves[i].kind;
        if !matches!(kind, MoveKind::DropTerm { .. }) {
            assert!(
                pair[1] <= (1.0 - config.accept_margin) * pair[0],
                "move {i} {kind:?} below margin"
            );
        }
        assert_eq!(fit.moves[i].omega, pair[1]);
    }
    assert_eq!(*fit.omega_history.last().unwrap(), fit.omega);
    assert_eq!(fit.stop_reason, StopReason::TermBudgetReached);
    // The result is the fixed-set fit of the final monomials (up to rounding: an added
    // term extends the QR instead of refactoring it, so the column order may differ).
    let refit = crate::solver::fit_coefficients(&systems, &fit.monomials, &config).unwrap();
    for (a, b) in refit
        .coefficients
        .iter()
        .flatten()
        .zip(fit.coefficients.iter().flatten())
    {
        assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
    }
    assert!((refit.omega - fit.omega).abs() <= 1e-12 * fit.omega);
    // With the noise at 0.02, the weighted RMSE cannot beat the noise by much.
    assert!(
        fit.system_rmse.iter().all(|&r| r > 0.015 && r < 0.1),
        "{:?}",
        fit.system_rmse
    );
}

/// A search from a given start set, and the first move and final set it must reach.
struct ReductionCase {
    name: &'static str,
    truth: Vec<Monomial>,
    noise: f64,
    start: Vec<Monomial>,
    config: GreedyConfig,
    first_move: MoveKind,
    final_set: Vec<Monomial>,
}

fn check_reduction(case: ReductionCase) {
    let systems = polynomial_systems(
        33,
        &case.truth,
        |s, k| [1.0, -0.7, 0.4][k] * (1.0 + 0.2 * s as f64),
        4,
        500,
        case.noise,
    );
    let fit = greedy_fit_from(&systems, &case.start, &case.config).unwrap();
    assert_eq!(
        fit.moves.first().map(|m| m.kind),
        Some(case.first_move),
        "{}: {}",
        case.name,
        describe(&fit)
    );
    assert_eq!(
        fit.monomials,
        sorted(case.final_set),
        "{}: {}",
        case.name,
        describe(&fit)
    );
}

#[test]
fn reductions_remove_redundant_terms() {
    let useless = m([0, 0, 0, 2]);
    let start = vec![m([1, 0, 0, 0]), m([0, 1, 1, 0]), useless];
    let truth = vec![m([1, 0, 0, 0]), m([0, 1, 1, 0])];
    let cases = vec![
        ReductionCase {
            name: "pruned after convergence on exact data",
            truth: truth.clone(),
            noise: 0.0,
            start: start.clone(),
            config: GreedyConfig {
                stop_rmse: 1e-12,
                prune_when_converged: true,
                ..GreedyConfig::default()
            },
            first_move: MoveKind::PruneTerm { removed: useless },
            final_set: truth.clone(),
        },
        ReductionCase {
            name: "dropped within the drop tolerance on noisy data",
            truth: truth.clone(),
            noise: 0.01,
            start: start.clone(),
            config: GreedyConfig {
                stop_rmse: 0.0,
                accept_margin: 0.05,
                drop_tolerance: 0.02,
                ..GreedyConfig::default()
            },
            first_move: MoveKind::DropTerm { removed: useless },
            final_set: truth.clone(),
        },
        ReductionCase {
            name: "replaced at the term budget by the missing term",
            truth: vec![m([1, 0, 0, 0]), m([0, 1, 1, 0]), m([1, 0, 0, 1])],
            noise: 0.01,
            start: start.clone(),
            config: GreedyConfig {
                stop_rmse: 0.0,
                max_terms: 3,
                ..GreedyConfig::default()
            },
            first_move: MoveKind::ReplaceTerm {
                removed: useless,
                added: m([1, 0, 0, 1]),
            },
            final_set: vec![m([1, 0, 0, 0]), m([0, 1, 1, 0]), m([1, 0, 0, 1])],
        },
        ReductionCase {
            name: "an exponent lowered in place",
            truth: vec![m([1, 0, 0, 0]), m([0, 1, 0, 0])],
            noise: 0.01,
            start: vec![m([1, 0, 0, 0]), m([0, 2, 0, 0])],
            config: GreedyConfig {
                stop_rmse: 0.0,
                max_terms: 2,
                ..GreedyConfig::default()
            },
            first_move: MoveKind::LowerExponent {
                term: m([0, 2, 0, 0]),
                variable: 1,
                result: m([0, 1, 0, 0]),
            },
            final_set: vec![m([1, 0, 0, 0]), m([0, 1, 0, 0])],
        },
    ];
    for case in cases {
        check_reduction(case);
    }
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

fn assert_bitwise_equal(a: &GreedyFit, b: &GreedyFit) {
    assert_eq!(a.monomials, b.monomials);
    assert_eq!(a.moves.len(), b.moves.len());
    for (x, y) in a.moves.iter().zip(&b.moves) {
        assert_eq!(
            (x.kind, x.terms, x.omega.to_bits()),
            (y.kind, y.terms, y.omega.to_bits())
        );
    }
    for (x, y) in a.coefficients.iter().zip(&b.coefficients) {
        assert_eq!(bits(x), bits(y));
    }
    assert_eq!(bits(&a.system_rmse), bits(&b.system_rmse));
    assert_eq!(bits(&a.omega_history), bits(&b.omega_history));
    assert_eq!(bits(&a.condition_numbers), bits(&b.condition_numbers));
    assert_eq!(a.omega.to_bits(), b.omega.to_bits());
    assert_eq!(a.flags, b.flags);
    assert_eq!((a.stop_reason, a.iterations), (b.stop_reason, b.iterations));
}

#[test]
fn results_are_bit_identical_across_thread_counts() {
    let mut systems = smooth_systems(34, 37, 700);
    let mut random = Random::new(35);
    for system in &mut systems {
        for target in &mut system.targets {
            *target += 1e-3 * random.normal();
        }
    }
    // A few degenerate systems take part too.
    systems.push(
        FitSystem::new(
            vec![[0.1, 0.2, 0.3, 0.7]; 3],
            vec![1.0, 2.0, 3.0],
            vec![1.0, 0.0, 0.0],
        )
        .unwrap(),
    );
    systems.push(FitSystem::new(vec![[0.5; 4]; 2], vec![1.0; 2], vec![0.0; 2]).unwrap());
    let config = GreedyConfig {
        stop_rmse: 0.0,
        ..GreedyConfig::default()
    };
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| greedy_fit(&systems, &config).unwrap())
    };
    let single = run(1);
    let double = run(2);
    let many = run(5);
    assert!(single.moves.len() >= 7, "{}", describe(&single));
    assert_bitwise_equal(&single, &double);
    assert_bitwise_equal(&single, &many);
    assert!(matches!(
        single.flags[37],
        Some(crate::solver::SystemFlag::UnderSampled { samples: 1, .. })
    ));
    assert_eq!(single.flags[38], Some(crate::solver::SystemFlag::Empty));
    assert!(single.coefficients.iter().flatten().all(|c| c.is_finite()));
}

#[test]
fn parity_restriction_keeps_every_term_odd_or_even_in_u0() {
    let systems = smooth_systems(36, 12, 800);
    let odd = GreedyConfig {
        stop_rmse: 0.0,
        max_terms: 6,
        parity_in_first_input: Some(Parity::Odd),
        ..GreedyConfig::default()
    };
    let even = GreedyConfig {
        parity_in_first_input: Some(Parity::Even),
        ..odd.clone()
    };
    let odd_fit = greedy_fit(&systems, &odd).unwrap();
    let even_fit = greedy_fit(&systems, &even).unwrap();
    assert_eq!(odd_fit.monomials.len(), 6, "{}", describe(&odd_fit));
    assert!(
        odd_fit.monomials.iter().all(|m| m.exponents[0] % 2 == 1),
        "{}",
        describe(&odd_fit)
    );
    assert!(
        even_fit.monomials.iter().all(|m| m.exponents[0] % 2 == 0),
        "{}",
        describe(&even_fit)
    );
    // The targets are odd in x_p: even monomials cannot represent them.
    assert!(
        even_fit.omega > 1e4 * odd_fit.omega,
        "{} vs {}",
        even_fit.omega,
        odd_fit.omega
    );
    let no_start = GreedyConfig {
        start_max_degree: 0,
        ..odd.clone()
    };
    assert!(matches!(
        greedy_fit(&systems, &no_start),
        Err(SolverError::NoAdmissibleStart { .. })
    ));
}

#[test]
fn stop_reasons() {
    let constant = polynomial_systems(37, &[Monomial::CONSTANT], |_, _| 2.5, 3, 100, 0.0);
    let fit = greedy_fit(&constant, &GreedyConfig::default()).unwrap();
    assert_eq!(
        (fit.stop_reason, fit.monomials.clone(), fit.moves.len()),
        (StopReason::Converged, vec![Monomial::CONSTANT], 0)
    );

    let smooth = smooth_systems(38, 6, 500);
    let budget = GreedyConfig {
        stop_rmse: 0.0,
        max_terms: 3,
        ..GreedyConfig::default()
    };
    let fit = greedy_fit(&smooth, &budget).unwrap();
    assert_eq!(
        (fit.stop_reason, fit.monomials.len()),
        (StopReason::TermBudgetReached, 3)
    );

    let limited = GreedyConfig {
        max_iterations: 1,
        ..budget.clone()
    };
    let fit = greedy_fit(&smooth, &limited).unwrap();
    assert_eq!(
        (fit.stop_reason, fit.iterations, fit.moves.len()),
        (StopReason::IterationLimit, 1, 1)
    );

    let two_terms_and_noise = polynomial_systems(
        39,
        &[m([1, 0, 0, 0]), m([0, 1, 0, 0])],
        |_, k| 1.0 + k as f64,
        3,
        3000,
        0.05,
    );
    // Fitting noise gains about (best of ~40 χ²₁ draws) / n per term; a 2% margin refuses it.
    let strict = GreedyConfig {
        stop_rmse: 0.0,
        accept_margin: 0.02,
        ..GreedyConfig::default()
    };
    let fit = greedy_fit(&two_terms_and_noise, &strict).unwrap();
    assert_eq!(
        fit.stop_reason,
        StopReason::NoImprovingMove,
        "{}",
        describe(&fit)
    );
    assert_eq!(fit.monomials, vec![m([0, 1, 0, 0]), m([1, 0, 0, 0])]);
}

#[test]
fn bad_input_is_an_error_naming_the_system() {
    let config = GreedyConfig::default();
    assert_eq!(greedy_fit(&[], &config), Err(SolverError::NoSystems));
    let mut systems = smooth_systems(40, 3, 50);
    systems[2].targets[7] = f64::NAN;
    match greedy_fit(&systems, &config) {
        Err(SolverError::InvalidSystem {
            system: 2,
            error: FitSystemError::NonFiniteTarget { sample: 7, .. },
        }) => {}
        other => panic!("unexpected {other:?}"),
    }
    systems[2].targets[7] = 0.0;
    systems[1].weights.pop();
    assert!(matches!(
        greedy_fit(&systems, &config),
        Err(SolverError::InvalidSystem {
            system: 1,
            error: FitSystemError::LengthMismatch {
                field: "weights",
                ..
            }
        })
    ));
    systems[1].weights.push(1.0);
    systems[0].inputs[3] = [1e80, 0.0, 0.0, 1.0];
    assert!(matches!(
        greedy_fit(&systems, &config),
        Err(SolverError::InvalidSystem {
            system: 0,
            error: FitSystemError::MagnitudeOverflow { .. }
        })
    ));
    systems[0].inputs[3] = [0.5; 4];
    let bad_config = GreedyConfig {
        ridge_lambda: -1.0,
        ..config.clone()
    };
    assert!(matches!(
        greedy_fit(&systems, &bad_config),
        Err(SolverError::InvalidConfig {
            field: "ridge_lambda",
            ..
        })
    ));
    let invalid_starts: [&[Monomial]; 4] = [
        &[],
        &[m([1, 0, 0, 0]), m([1, 0, 0, 0])],
        &[m([6, 0, 0, 0])],
        &[Monomial::CONSTANT, m([1, 0, 0, 0]), m([0, 1, 0, 0])],
    ];
    let small = GreedyConfig {
        max_terms: 2,
        ..config.clone()
    };
    for start in invalid_starts {
        assert!(
            matches!(
                greedy_fit_from(&systems, start, &small),
                Err(SolverError::InvalidMonomialSet { .. })
            ),
            "{start:?}"
        );
    }
    let odd = GreedyConfig {
        parity_in_first_input: Some(Parity::Odd),
        ..config.clone()
    };
    assert!(matches!(
        greedy_fit_from(&systems, &[Monomial::CONSTANT], &odd),
        Err(SolverError::InvalidMonomialSet { .. })
    ));
    assert!(greedy_fit(&systems, &config).is_ok());
}
