//! Storing an exported ghost's coefficients at reduced precision: per output, the coarsest
//! quantization step whose worst-case effect anywhere on the domain
//! ([`flarefit_schemas::coefficient_table::quantization_error_bound`]) stays within a share
//! of that output's tolerance; the table's encoding then stores the coefficients as small
//! integers times the step, and shrinks by itself.

use anyhow::Result;
use flarefit_schemas::coefficient_table::{step_for_error_bound, GhostTable, OUTPUT_COUNT};

/// Rounds every output of `ghost` onto the coarsest step that moves it by at most
/// `error_bounds[output]` (output units) anywhere on the domain, never finer than the step
/// it already has (a finer grid would only move coefficients); returns the steps used.
pub fn reduce_precision(
    ghost: &mut GhostTable,
    error_bounds: &[f64; OUTPUT_COUNT],
) -> Result<Vec<f32>> {
    let steps: Vec<f32> = (0..OUTPUT_COUNT)
        .map(|output| {
            let monomials = ghost.monomials_of(output).unwrap_or_default();
            let existing = ghost.coefficient_steps.get(output).copied().unwrap_or(0.0);
            step_for_error_bound(error_bounds[output], &monomials).max(existing)
        })
        .collect();
    ghost.requantize(&steps).map_err(|problem| {
        anyhow::anyhow!("reducing the precision of {}: {problem}", ghost.label())
    })?;
    Ok(ghost.coefficient_steps.clone())
}
