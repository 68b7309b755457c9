//! Systems over a block's shared power table against the same systems with their own
//! tables: the same coefficients, residuals, conditions, flags and errors, bit for bit.

use super::synthetic::{m, Random};
use crate::solver::{
    evaluate_polynomial, fit_coefficients, fit_coefficients_on_block, BlockPowers, BlockSystem,
    CoefficientFit, FitSystemError, GreedyConfig, Monomial, SolverError,
};

/// Every field of two fits as bits (NaN-safe, and -0 differs from 0).
fn fit_bits(fit: &CoefficientFit) -> (Vec<Vec<u64>>, Vec<u64>, u64, Vec<u64>, String) {
    (
        fit.coefficients
            .iter()
            .map(|c| c.iter().map(|x| x.to_bits()).collect())
            .collect(),
        fit.system_rmse.iter().map(|x| x.to_bits()).collect(),
        fit.omega.to_bits(),
        fit.condition_numbers.iter().map(|x| x.to_bits()).collect(),
        format!("{:?}", fit.flags),
    )
}

/// A block of `count` pupil-like points and three systems over different subsets of it,
/// with different targets and weights (as the outputs of one zone differ).
fn block_and_systems(count: usize) -> (Vec<[f64; 4]>, Vec<BlockSystem>) {
    let mut random = Random::new(77);
    let inputs: Vec<[f64; 4]> = (0..count).map(|_| random.pupil_point()).collect();
    let target = |output: usize, u: &[f64; 4]| match output {
        0 => 0.4 * u[0] + 0.1 * u[0] * u[2] * u[2],
        1 => 1.0 - u[1] * u[1] + 0.3 * u[3].powi(3),
        _ => (u[0] * u[1]).cos() * 0.01,
    };
    let systems = (0..3)
        .map(|output| {
            let rows: Vec<u32> = (0..count as u32)
                .filter(|r| (*r as usize + output) % (output + 3) < output + 2)
                .collect();
            let targets = rows
                .iter()
                .map(|&r| target(output, &inputs[r as usize]))
                .collect();
            let weights = rows.iter().map(|_| random.uniform(0.05, 2.0)).collect();
            BlockSystem {
                rows,
                targets,
                weights,
            }
        })
        .collect();
    (inputs, systems)
}

#[test]
fn shared_powers_fit_every_system_bit_for_bit_as_its_own_table() {
    let (inputs, systems) = block_and_systems(400);
    let config = GreedyConfig::default();
    let powers = BlockPowers::new(&inputs, config.max_exponent);
    assert_eq!(powers.rows(), 400);
    let sets = [
        vec![
            m([1, 0, 0, 0]),
            m([1, 0, 2, 0]),
            m([3, 0, 0, 0]),
            m([1, 1, 1, 1]),
        ],
        vec![
            Monomial::CONSTANT,
            m([0, 2, 0, 0]),
            m([0, 0, 0, 3]),
            m([0, 2, 1, 0]),
        ],
        vec![Monomial::CONSTANT, m([2, 2, 0, 0]), m([0, 0, 5, 0])],
        // Dependent columns: r_p and 1 − r_p with the constant, so the ridge path runs.
        vec![Monomial::CONSTANT, m([0, 0, 1, 0]), m([0, 0, 0, 1])],
    ];
    let mut coefficients_seen = Vec::new();
    for system in &systems {
        for (index, set) in sets.iter().enumerate() {
            let own = fit_coefficients(
                std::slice::from_ref(&system.to_fit_system(&inputs)),
                set,
                &config,
            )
            .unwrap();
            let shared = fit_coefficients_on_block(&powers, system, set, &config).unwrap();
            assert_eq!(fit_bits(&shared), fit_bits(&own), "{set:?}");
            assert_eq!(shared.flags[0].is_some(), index == 3, "{:?}", shared.flags);
            coefficients_seen.push(shared.coefficients[0].clone());
        }
    }
    // The systems differ, so a fit reading another system's rows would have shown.
    assert_ne!(coefficients_seen[0], coefficients_seen[4]);

    let rows = &systems[1].rows;
    let values = powers.polynomial_at_rows(&sets[0], &[0.5, -1.25, 3.0, 0.125], rows);
    for (value, &r) in values.iter().zip(rows) {
        let expected =
            evaluate_polynomial(&sets[0], &[0.5, -1.25, 3.0, 0.125], &inputs[r as usize]);
        assert_eq!(value.to_bits(), expected.to_bits());
    }
}

#[test]
fn shared_powers_report_the_errors_of_the_own_table_path() {
    let (mut inputs, systems) = block_and_systems(60);
    let config = GreedyConfig::default();
    let set = vec![Monomial::CONSTANT, m([1, 0, 0, 0])];
    let first_row = systems[0].rows[0] as usize;
    // A non-finite input on a row the system does not use is no error; on one it uses it is
    // the same error as with copied inputs.
    let unused_row = (0..60u32).find(|r| !systems[0].rows.contains(r)).unwrap() as usize;
    inputs[unused_row][1] = f64::NAN;
    let powers = BlockPowers::new(&inputs, config.max_exponent);
    assert!(fit_coefficients_on_block(&powers, &systems[0], &set, &config).is_ok());
    inputs[first_row][2] = f64::INFINITY;
    let powers = BlockPowers::new(&inputs, config.max_exponent);
    let expected = fit_coefficients(
        std::slice::from_ref(&systems[0].to_fit_system(&inputs)),
        &set,
        &config,
    )
    .unwrap_err();
    let found = fit_coefficients_on_block(&powers, &systems[0], &set, &config).unwrap_err();
    assert_eq!(found, expected);
    assert!(found.to_string().contains("input 2 is inf"), "{found}");

    let (inputs, mut systems) = block_and_systems(60);
    let powers = BlockPowers::new(&inputs, config.max_exponent);
    systems[1].targets[3] = f64::NAN;
    let expected = fit_coefficients(
        std::slice::from_ref(&systems[1].to_fit_system(&inputs)),
        &set,
        &config,
    )
    .unwrap_err();
    let found = fit_coefficients_on_block(&powers, &systems[1], &set, &config).unwrap_err();
    assert_eq!(found.to_string(), expected.to_string());
    assert!(
        found.to_string().contains("`targets`: sample 3 is NaN"),
        "{found}"
    );

    systems[2].rows[5] = 60;
    let found = fit_coefficients_on_block(&powers, &systems[2], &set, &config).unwrap_err();
    assert_eq!(
        found,
        SolverError::InvalidSystem {
            system: 0,
            error: FitSystemError::RowOutsideBlock {
                sample: 5,
                row: 60,
                block_rows: 60,
            },
        }
    );
    let other_exponent = GreedyConfig {
        max_exponent: 4,
        ..GreedyConfig::default()
    };
    let found = fit_coefficients_on_block(&powers, &systems[0], &set, &other_exponent);
    assert!(matches!(
        found,
        Err(SolverError::InvalidConfig {
            field: "max_exponent",
            ..
        })
    ));
}
