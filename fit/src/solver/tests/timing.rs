//! Timing of a representative fit: 300 systems × 3000 samples to 8 terms. Ignored by
//! default (speed is measured, never asserted); run with
//! `cargo test --release -p flarefit solver::tests::timing -- --ignored --nocapture`.

use super::synthetic::smooth_systems;
use crate::solver::{greedy_fit, GreedyConfig, StopReason};
use std::time::Instant;

#[test]
#[ignore]
fn time_300_systems_of_3000_samples_to_8_terms() {
    let systems = smooth_systems(41, 300, 3000);
    let config = GreedyConfig {
        stop_rmse: 0.0,
        ..GreedyConfig::default()
    };
    let start = Instant::now();
    let fit = greedy_fit(&systems, &config).unwrap();
    let elapsed = start.elapsed();
    let terms: Vec<String> = fit.monomials.iter().map(|m| m.to_string()).collect();
    println!(
        "greedy_fit 300 systems x 3000 samples: {:.2} s on {} threads, {} terms [{}], {} moves, {} rounds, \
         omega {:.3e}, max rmse {:.3e}, stop {:?}",
        elapsed.as_secs_f64(),
        rayon::current_num_threads(),
        fit.monomials.len(),
        terms.join(", "),
        fit.moves.len(),
        fit.iterations,
        fit.omega,
        fit.system_rmse.iter().fold(0.0f64, |a, &b| a.max(b)),
        fit.stop_reason
    );
    assert_eq!(fit.monomials.len(), 8);
    assert_eq!(fit.stop_reason, StopReason::TermBudgetReached);
    assert!(fit.omega_history.windows(2).all(|w| w[1] <= w[0]));
}
