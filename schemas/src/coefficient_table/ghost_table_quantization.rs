//! Quantizing a ghost's coefficients onto per-output grids (`GhostTable::requantize`) and
//! the output error that bounds (see `coefficient_quantization` for the arithmetic).

use super::coefficient_quantization::{on_grid_value, quantization_error_bound, step_covering};
use super::ghost_table::GhostTable;
use super::outputs::OUTPUT_COUNT;
use super::validation_problem::{require_in_range, require_length, ValidationProblem};

impl GhostTable {
    /// Rounds every coefficient of output `o` to the grid of `steps[o]` and stores the
    /// steps used. A step of 0 leaves its output's coefficients unchanged. Coarser steps
    /// make the encoded table smaller and add at most
    /// [`GhostTable::quantization_error_bound`] to each output. A coefficient too large for
    /// the step to matter keeps its f32 value (see `coefficient_quantization`), so one zone's
    /// large coefficients never coarsen the others'; the step is enlarged only past 2⁵²
    /// steps per coefficient, and an output whose coefficients would not settle on a grid
    /// (never seen) is stored losslessly.
    pub fn requantize(&mut self, steps: &[f32]) -> Result<(), ValidationProblem> {
        let label = self.label();
        require_length(
            steps.len(),
            OUTPUT_COUNT,
            || format!("{label}.coefficient_steps"),
            || "one step per output".into(),
        )?;
        for (output, &step) in steps.iter().enumerate() {
            require_in_range(
                step.is_finite() && step >= 0.0,
                step,
                || "a finite step ≥ 0".into(),
                || format!("{label}.coefficient_steps[{output}]"),
            )?;
        }
        let total_terms = self.total_terms();
        let term_ranges = self.output_term_ranges();
        let mut used_steps = vec![0.0f32; OUTPUT_COUNT];
        for (output, range) in term_ranges.iter().enumerate() {
            let max_abs = self
                .coefficients
                .chunks(total_terms.max(1))
                .flat_map(|system| system[range.clone()].iter())
                .fold(0.0f32, |largest, c| largest.max(c.abs()));
            let step = step_covering(steps[output], max_abs);
            if step == 0.0 {
                continue;
            }
            let projected: Option<Vec<f32>> = self
                .coefficients
                .chunks(total_terms.max(1))
                .flat_map(|system| system[range.clone()].iter())
                .map(|&coefficient| on_grid_value(coefficient, step))
                .collect();
            let Some(projected) = projected else {
                continue;
            };
            let mut values = projected.into_iter();
            for system in self.coefficients.chunks_mut(total_terms.max(1)) {
                for (coefficient, value) in system[range.clone()].iter_mut().zip(&mut values) {
                    *coefficient = value;
                }
            }
            used_steps[output] = step;
        }
        self.coefficient_steps = used_steps;
        Ok(())
    }

    /// Largest change of output `output` anywhere on the domain that quantization with the
    /// stored step may have caused (output units; 0 for a lossless output).
    pub fn quantization_error_bound(&self, output: usize) -> f64 {
        match (
            self.coefficient_steps.get(output),
            self.monomials_of(output),
        ) {
            (Some(&step), Some(monomials)) => quantization_error_bound(step, &monomials),
            _ => 0.0,
        }
    }

    /// Positions of each output's terms inside one `[output][term]` system.
    pub(crate) fn output_term_ranges(&self) -> Vec<std::ops::Range<usize>> {
        let mut start = 0;
        self.output_terms
            .iter()
            .map(|terms| {
                let range = start..start + terms.len();
                start = range.end;
                range
            })
            .collect()
    }
}
