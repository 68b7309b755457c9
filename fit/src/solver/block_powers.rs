//! The input powers of one block of samples (one zone × wavelength of a ghost), computed
//! once and shared by the systems of every output fitted on the block, and those systems
//! given as block rows instead of copies of their inputs.

#[cfg(test)]
use super::fit_system::FitSystem;
use super::monomial::{Monomial, INPUT_COUNT};
use super::power_table::PowerTable;
use super::solver_error::FitSystemError;
use std::sync::Arc;

/// The power table of every sample of a block, with what the systems' checks read.
#[derive(Clone, Debug)]
pub struct BlockPowers {
    table: Arc<PowerTable>,
    max_exponent: u8,
    /// Largest |u_j^e| of each sample over variables and exponents.
    row_max_abs: Vec<f64>,
    /// Per sample, its first non-finite input (index and value), if any.
    non_finite_inputs: Vec<Option<(usize, f64)>>,
    /// Whether any sample has a non-finite input (when none does, systems skip the scan).
    any_non_finite_input: bool,
}

impl BlockPowers {
    /// The powers u_j^e, e = 0..=max_exponent, of every sample's inputs (dimensionless).
    pub fn new(inputs: &[[f64; INPUT_COUNT]], max_exponent: u8) -> BlockPowers {
        let table = PowerTable::new(inputs, max_exponent);
        let row_max_abs = table.row_max_abs();
        let non_finite_inputs = inputs
            .iter()
            .map(|input| {
                input
                    .iter()
                    .position(|v| !v.is_finite())
                    .map(|j| (j, input[j]))
            })
            .collect::<Vec<_>>();
        let any_non_finite_input = non_finite_inputs.iter().any(Option::is_some);
        BlockPowers {
            table: Arc::new(table),
            max_exponent,
            row_max_abs,
            non_finite_inputs,
            any_non_finite_input,
        }
    }

    /// Number of samples of the block.
    pub fn rows(&self) -> usize {
        self.row_max_abs.len()
    }

    /// The largest exponent stored.
    pub fn max_exponent(&self) -> u8 {
        self.max_exponent
    }

    /// The shared table.
    pub(crate) fn table(&self) -> &Arc<PowerTable> {
        &self.table
    }

    /// Largest |u_j^e| over the samples `rows` (0 for none).
    pub(crate) fn max_abs_at(&self, rows: &[u32]) -> f64 {
        rows.iter()
            .fold(0.0, |m: f64, &r| m.max(self.row_max_abs[r as usize]))
    }

    /// Σ_k c_k v_k(u) at each of the samples `rows`, bit-identical to
    /// [`evaluate_polynomial`](super::evaluate_polynomial) at their inputs (output units).
    ///
    /// # Panics
    /// If a row is not below [`rows`](Self::rows) or an exponent exceeds the table's
    /// largest: the fitter builds both from the same block.
    pub(crate) fn polynomial_at_rows(
        &self,
        monomials: &[Monomial],
        coefficients: &[f64],
        rows: &[u32],
    ) -> Vec<f64> {
        self.table.polynomial_at_rows(monomials, coefficients, rows)
    }
}

/// One system θ over a block: the block rows of its samples, their targets y (output
/// units) and weights w ≥ 0, as [`FitSystem`](super::fit_system::FitSystem) with `inputs[i]` the block's inputs at
/// `rows[i]`.
#[derive(Clone, Debug, PartialEq)]
pub struct BlockSystem {
    /// The block rows (sample indices) of the system's samples.
    pub rows: Vec<u32>,
    /// The target output at each of them (output units).
    pub targets: Vec<f64>,
    /// The weight of each, ≥ 0.
    pub weights: Vec<f64>,
}

impl BlockSystem {
    /// The system with the inputs of its rows copied from `inputs` (the block's samples).
    ///
    /// # Panics
    /// If a row is not an index into `inputs`.
    #[cfg(test)]
    pub(crate) fn to_fit_system(&self, inputs: &[[f64; INPUT_COUNT]]) -> FitSystem {
        FitSystem {
            inputs: self.rows.iter().map(|&r| inputs[r as usize]).collect(),
            targets: self.targets.clone(),
            weights: self.weights.clone(),
        }
    }

    /// The checks of [`FitSystem::validate`](super::fit_system::FitSystem::validate) on the system with the block's inputs, with
    /// the same errors (samples numbered in the system), plus rows inside the block.
    pub fn validate(&self, block: &BlockPowers) -> Result<(), FitSystemError> {
        super::fit_system::check_lengths(self.rows.len(), &self.targets, &self.weights)?;
        let block_rows = block.rows();
        let all_inside = self.rows.iter().all(|&row| (row as usize) < block_rows);
        if !all_inside || block.any_non_finite_input {
            for (sample, &row) in self.rows.iter().enumerate() {
                match block.non_finite_inputs.get(row as usize) {
                    None => {
                        return Err(FitSystemError::RowOutsideBlock {
                            sample,
                            row: row as usize,
                            block_rows,
                        })
                    }
                    Some(Some((input, value))) => {
                        return Err(FitSystemError::NonFiniteInput {
                            sample,
                            input: *input,
                            value: *value,
                        })
                    }
                    Some(None) => {}
                }
            }
        }
        super::fit_system::check_targets_and_weights(&self.targets, &self.weights)
    }
}
