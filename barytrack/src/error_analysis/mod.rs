//! The error analysis of Bodonyi & Kunkli (VCIBA 2020), for all four methods
//! side by side (`barytrack error`): error against ground truth per frame,
//! drift across reference switches, and error against noise level.

pub mod accumulator;
pub mod noise_sweep;
pub mod report;
pub mod run_errors;

pub use accumulator::{ErrorAccumulator, MethodErrors};
pub use noise_sweep::{sweep_noise, NoiseSweepCell};
pub use run_errors::{analyse_run_errors, RunErrors};

use crate::locate::TrackerSettings;

/// The noise levels swept by default (standard deviation per coordinate, in
/// the run's length unit; foods are 2 to 10 units away in simulated runs).
pub const DEFAULT_NOISE_LEVELS: [f64; 6] = [0.0, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2];

/// Settings of an analysis.
#[derive(Debug, Clone)]
pub struct ErrorAnalysisOptions {
    pub settings: TrackerSettings,
    pub noise_levels: Vec<f64>,
    /// Seed of the noise added in the sweep.
    pub noise_seed: u64,
}

impl Default for ErrorAnalysisOptions {
    fn default() -> Self {
        ErrorAnalysisOptions {
            settings: TrackerSettings::default(),
            noise_levels: DEFAULT_NOISE_LEVELS.to_vec(),
            noise_seed: 7,
        }
    }
}

#[cfg(test)]
mod tests;
