//! An a-priori bound on the difference between the f32 and the f64 evaluator, per output.
//!
//! With u = 2⁻²⁴ (f32 unit roundoff), every input |x_j| ≤ √2 (x_p, y_p ∈ [−1, 1],
//! r_p ≤ √2, |1 − r_p| ≤ 1) and carries an error of at most 3u from its own computation, so
//! a monomial of total degree d is off by at most 4·d·u·(√2)^d (d input errors, d
//! products); a blended coefficient c by at most 4u·Σ_k |w_k c_k|; a sum of T terms adds
//! T·u of each term's magnitude. First order, and doubled for safety:
//! `|f32 − f64| ≤ 2u · Σ_t C_t · (√2)^{d_t} · (4 d_t + T + 5)`, `C_t = Σ_k |w_k|·|c_t(zone_k)|`.
//!
//! The bound holds for both f32 paths, the unfused packets (`lane_batch_evaluation.rs`)
//! and the fused grid evaluator (`fused_grid_evaluation.rs`): a fused multiply-add
//! (normalization, r_p², each term) rounds once where the unfused product and sum round
//! twice, so fusing only removes rounding errors the bound counts; skipping x⁰ = 1 factors
//! of a monomial removes exact products, and forming it from two-factor products in another
//! order keeps d − 1 roundings; the fused path's weights folded into the coefficients (the
//! zones of one normalization summed in f64, `normalization_groups.rs`) round each blended
//! coefficient once, within its 4u·Σ_k |w_k c_k|, and its groups' sums are added as the
//! output blend adds zones. The tests hold each path against f64 within it.

use flarefit_schemas::coefficient_table::{GhostTable, OUTPUT_COUNT};

use crate::flare_table::GhostStructure;
use crate::zone_interpolation::ZoneWeights;

/// f32 unit roundoff, 2⁻²⁴.
pub const F32_UNIT_ROUNDOFF: f64 = 1.0 / 16_777_216.0;

/// The bound of the module documentation for each output of `ghost` at `wavelength` under
/// `weights`, in output units, valid for every ray of the grid.
pub fn f32_error_bound(
    ghost: &GhostTable,
    structure: &GhostStructure,
    weights: &ZoneWeights,
    wavelength: usize,
) -> [f64; OUTPUT_COUNT] {
    let total_terms = ghost.total_terms();
    let wavelengths = ghost.wavelength_count();
    let mut magnitude = vec![0.0f64; total_terms];
    for (zone, weight) in weights.zones.iter().zip(weights.weights) {
        let start = (*zone as usize * wavelengths + wavelength) * total_terms;
        for (slot, c) in magnitude
            .iter_mut()
            .zip(&ghost.coefficients[start..start + total_terms])
        {
            *slot += weight.abs() * (*c as f64).abs();
        }
    }
    std::array::from_fn(|output| {
        let terms = structure.output_term_starts[output]..structure.output_term_starts[output + 1];
        let count = terms.len() as f64;
        terms
            .map(|term| {
                let degree: f64 = structure.monomials[structure.term_monomials[term] as usize]
                    .iter()
                    .map(|&e| e as f64)
                    .sum();
                magnitude[term] * 2f64.sqrt().powf(degree) * (4.0 * degree + count + 5.0)
            })
            .sum::<f64>()
            * 2.0
            * F32_UNIT_ROUNDOFF
    })
}
