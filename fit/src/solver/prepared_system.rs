//! A validated system reduced to its samples with w > 0, with the power table, √w and
//! √w·y precomputed: everything the least-squares kernels read. The power table is the
//! system's own, or one shared by the systems of a block (the outputs of one zone and
//! wavelength) and read at the system's rows.

use super::block_powers::{BlockPowers, BlockSystem};
use super::fit_system::FitSystem;
use super::monomial::{Monomial, INPUT_COUNT};
use super::power_table::PowerTable;
use super::solver_error::FitSystemError;
use super::vector_kernels::squared_norm;
use std::sync::Arc;

/// Largest value allowed for norm bounds, leaving headroom for sums over a few columns.
const MAGNITUDE_LIMIT: f64 = f64::MAX / 1e12;

/// Whether a magnitude bound is finite and leaves headroom below f64::MAX.
fn within_limit(value: f64) -> bool {
    value.is_finite() && value <= MAGNITUDE_LIMIT
}

/// Where a prepared system's input powers come from.
#[derive(Clone, Debug)]
enum SystemPowers {
    /// A table of the system's kept samples, in order.
    Owned(PowerTable),
    /// A table of a whole block, read at the block rows of the kept samples, in order.
    Shared {
        table: Arc<PowerTable>,
        rows: Vec<u32>,
    },
}

/// The weighted least-squares data of one system (rows = samples with w > 0).
#[derive(Clone, Debug)]
pub(crate) struct PreparedSystem {
    powers: SystemPowers,
    sqrt_weights: Vec<f64>,
    weighted_targets: Vec<f64>,
}

impl PreparedSystem {
    /// Validates `system` and keeps its samples with w > 0.
    pub(crate) fn new(
        system: &FitSystem,
        max_exponent: u8,
    ) -> Result<PreparedSystem, FitSystemError> {
        system.validate()?;
        let kept: Vec<usize> = (0..system.sample_count())
            .filter(|&r| system.weights[r] > 0.0)
            .collect();
        let inputs: Vec<[f64; INPUT_COUNT]> = kept.iter().map(|&r| system.inputs[r]).collect();
        let sqrt_weights: Vec<f64> = kept.iter().map(|&r| system.weights[r].sqrt()).collect();
        let weighted_targets: Vec<f64> = kept
            .iter()
            .zip(&sqrt_weights)
            .map(|(&r, s)| s * system.targets[r])
            .collect();
        let powers = PowerTable::new(&inputs, max_exponent);
        let largest_power = powers.max_abs();
        PreparedSystem::checked(
            SystemPowers::Owned(powers),
            largest_power,
            sqrt_weights,
            weighted_targets,
        )
    }

    /// Validates `system` against `block` and keeps its samples with w > 0, reading the
    /// block's shared power table: the same data, bit for bit, and the same errors as
    /// [`new`](Self::new) on the system with the inputs of its rows.
    pub(crate) fn from_block(
        block: &BlockPowers,
        system: &BlockSystem,
    ) -> Result<PreparedSystem, FitSystemError> {
        system.validate(block)?;
        let (rows, sqrt_weights, weighted_targets) = if system.weights.iter().all(|&w| w > 0.0) {
            let sqrt_weights: Vec<f64> = system.weights.iter().map(|w| w.sqrt()).collect();
            let weighted_targets = sqrt_weights
                .iter()
                .zip(&system.targets)
                .map(|(s, y)| s * y)
                .collect();
            (system.rows.clone(), sqrt_weights, weighted_targets)
        } else {
            let kept: Vec<usize> = (0..system.rows.len())
                .filter(|&r| system.weights[r] > 0.0)
                .collect();
            let rows: Vec<u32> = kept.iter().map(|&r| system.rows[r]).collect();
            let sqrt_weights: Vec<f64> = kept.iter().map(|&r| system.weights[r].sqrt()).collect();
            let weighted_targets = kept
                .iter()
                .zip(&sqrt_weights)
                .map(|(&r, s)| s * system.targets[r])
                .collect();
            (rows, sqrt_weights, weighted_targets)
        };
        let largest_power = block.max_abs_at(&rows);
        let powers = SystemPowers::Shared {
            table: Arc::clone(block.table()),
            rows,
        };
        PreparedSystem::checked(powers, largest_power, sqrt_weights, weighted_targets)
    }

    /// The prepared system after the magnitude checks: `largest_power` is the largest
    /// |u_j^e| over its kept samples.
    fn checked(
        powers: SystemPowers,
        largest_power: f64,
        sqrt_weights: Vec<f64>,
        weighted_targets: Vec<f64>,
    ) -> Result<PreparedSystem, FitSystemError> {
        if !within_limit(largest_power) {
            return Err(FitSystemError::MagnitudeOverflow {
                quantity: "largest input power |u_j|^e",
                value: largest_power,
            });
        }
        // Every monomial is a product of at most four stored powers, so its weighted column
        // has squared norm at most Σ w · largest_power^8.
        let weight_sum = squared_norm(&sqrt_weights);
        let column_bound = weight_sum * largest_power.max(1.0).powi(8);
        if !within_limit(column_bound) {
            return Err(FitSystemError::MagnitudeOverflow {
                quantity: "bound on a weighted column's squared norm",
                value: column_bound,
            });
        }
        let target_energy = squared_norm(&weighted_targets);
        if !within_limit(target_energy) {
            return Err(FitSystemError::MagnitudeOverflow {
                quantity: "sum of w * y^2",
                value: target_energy,
            });
        }
        Ok(PreparedSystem {
            powers,
            sqrt_weights,
            weighted_targets,
        })
    }

    /// Number of samples with w > 0 (|θ|).
    pub(crate) fn rows(&self) -> usize {
        self.sqrt_weights.len()
    }

    /// √w · y.
    pub(crate) fn weighted_targets(&self) -> &[f64] {
        &self.weighted_targets
    }

    /// Appends the weighted design column √w · v(u) of `monomial` to `out`.
    pub(crate) fn push_weighted_column(&self, monomial: &Monomial, out: &mut Vec<f64>) {
        match &self.powers {
            SystemPowers::Owned(table) => {
                table.push_scaled_column(monomial, &self.sqrt_weights, out)
            }
            SystemPowers::Shared { table, rows } => {
                table.push_scaled_column_of_rows(monomial, &self.sqrt_weights, rows, out)
            }
        }
    }

    /// Writes the weighted design column √w · v(u) of `monomial` into `out`.
    pub(crate) fn fill_weighted_column(&self, monomial: &Monomial, out: &mut [f64]) {
        match &self.powers {
            SystemPowers::Owned(table) => {
                table.fill_scaled_column(monomial, &self.sqrt_weights, out)
            }
            SystemPowers::Shared { table, rows } => {
                table.fill_scaled_column_of_rows(monomial, &self.sqrt_weights, rows, out)
            }
        }
    }
}

/// Prepares every system in parallel; the error reported is the first in system order.
pub(crate) fn prepare_systems(
    systems: &[super::fit_system::FitSystem],
    max_exponent: u8,
) -> Result<Vec<PreparedSystem>, super::solver_error::SolverError> {
    use rayon::prelude::*;
    if systems.is_empty() {
        return Err(super::solver_error::SolverError::NoSystems);
    }
    let prepared: Vec<Result<PreparedSystem, FitSystemError>> = systems
        .par_iter()
        .map(|system| PreparedSystem::new(system, max_exponent))
        .collect();
    prepared
        .into_iter()
        .enumerate()
        .map(|(index, result)| {
            result.map_err(|error| super::solver_error::SolverError::InvalidSystem {
                system: index,
                error,
            })
        })
        .collect()
}
