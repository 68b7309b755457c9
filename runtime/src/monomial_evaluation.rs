//! Evaluating the six outputs of one ray from a ghost's blended coefficients: the powers of
//! each input are computed once, each distinct monomial once from them, and every output's
//! terms reuse the monomial values. The GPU kernel (`shaders/grid_evaluation.wgsl`) does
//! the same operations in the same order.

use flarefit_schemas::coefficient_table::{MAX_MONOMIAL_EXPONENT, OUTPUT_COUNT};

use crate::flare_table::GhostStructure;
use crate::scalar::EvalScalar;

/// Powers kept per input: exponents 0 to the format's largest, 15.
const POWER_SLOTS: usize = MAX_MONOMIAL_EXPONENT as usize + 1;

/// Reusable per-ray storage: input powers and monomial values.
#[derive(Debug, Clone)]
pub struct EvaluationScratch<S> {
    powers: [[S; POWER_SLOTS]; 4],
    monomial_values: Vec<S>,
}

impl<S: EvalScalar> Default for EvaluationScratch<S> {
    fn default() -> Self {
        EvaluationScratch {
            powers: [[S::ONE; POWER_SLOTS]; 4],
            monomial_values: Vec::new(),
        }
    }
}

/// Polynomial inputs `(x_p, y_p, r_p, 1 − r_p)` of the normalized position (`x_p`, `y_p`).
pub fn polynomial_inputs<S: EvalScalar>(x_p: S, y_p: S) -> [S; 4] {
    let r_p = (x_p * x_p + y_p * y_p).sqrt();
    [x_p, y_p, r_p, S::ONE - r_p]
}

/// The outputs `x_a, y_a, x_s, y_s, tau, rho` at `inputs`, with `coefficients` in storage
/// order (one zone's, see `zone_blend_evaluation::zone_terms`).
pub fn evaluate_outputs<S: EvalScalar>(
    structure: &GhostStructure,
    coefficients: &[S],
    inputs: [S; 4],
    scratch: &mut EvaluationScratch<S>,
) -> [S; OUTPUT_COUNT] {
    for (input, powers) in scratch.powers.iter_mut().enumerate() {
        powers[0] = S::ONE;
        for exponent in 1..=structure.max_exponents[input] as usize {
            powers[exponent] = powers[exponent - 1] * inputs[input];
        }
    }
    let [p0, p1, p2, p3] = &scratch.powers;
    scratch.monomial_values.clear();
    scratch.monomial_values.extend(
        structure
            .monomials
            .iter()
            .map(|&[i, j, k, l]| p0[i as usize] * p1[j as usize] * p2[k as usize] * p3[l as usize]),
    );
    let mut outputs = [S::ZERO; OUTPUT_COUNT];
    for (output, value) in outputs.iter_mut().enumerate() {
        let terms = structure.output_term_starts[output]..structure.output_term_starts[output + 1];
        for term in terms {
            let monomial = structure.term_monomials[term] as usize;
            *value = *value + coefficients[term] * scratch.monomial_values[monomial];
        }
    }
    outputs
}
