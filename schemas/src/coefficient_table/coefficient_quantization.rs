//! Coefficients as integer multiples of a per-output quantization step.
//!
//! A ghost stores, per output, a step `s ≥ 0`. With `s > 0` every coefficient `c` of that
//! output is `f32(q · s)` for an integer `q` with `|q| ≤` [`MAX_QUANTIZED_MAGNITUDE`]. The
//! rounding error of one coefficient is at most `s / 2`, and on the normalized domain
//! every monomial is bounded by [`monomial_bound`], so the output error that quantization
//! adds is at most `s / 2 · Σ_k monomial_bound(v_k)` ([`quantization_error_bound`]): the
//! step is chosen from the error a user accepts, in output units, not from a bit count.
//! `s = 0` keeps the f32 coefficients as they are (lossless).
//!
//! Plain arithmetic on steps and integers: it knows no table type, so the encoder
//! (`coefficient_stream`) and the table (`ghost_table_quantization`) both build on it.

/// Largest `|q|`: below 2²³, `f32(q · s) / s` rounds back to `q` exactly, so a quantized
/// coefficient survives the f32 round trip of encoding and decoding.
pub const MAX_QUANTIZED_MAGNITUDE: i64 = 1 << 22;

/// Largest `|v|` of monomial `x_p^i y_p^j r_p^k (1 − r_p)^l` on the normalized domain,
/// where `|x_p|, |y_p| ≤ 1`, `0 ≤ r_p ≤ √2` and so `|1 − r_p| ≤ 1`: `√2^k`.
pub fn monomial_bound(exponents: [u8; 4]) -> f64 {
    std::f64::consts::SQRT_2.powi(exponents[2] as i32)
}

/// The step for one output whose terms have `monomials`, such that quantizing its
/// coefficients moves the output by at most `error_bound` (output units) anywhere on the
/// domain; 0 (lossless) when `error_bound` is not positive and finite.
pub fn step_for_error_bound(error_bound: f64, monomials: &[[u8; 4]]) -> f32 {
    let bound_sum: f64 = monomials.iter().map(|&m| monomial_bound(m)).sum();
    if !(error_bound.is_finite() && error_bound > 0.0 && bound_sum > 0.0) {
        return 0.0;
    }
    let step = (2.0 * error_bound / bound_sum) as f32;
    if step.is_finite() && step > 0.0 {
        step
    } else {
        0.0
    }
}

/// The largest output error that quantizing with `step` can add, for terms `monomials`.
pub fn quantization_error_bound(step: f32, monomials: &[[u8; 4]]) -> f64 {
    0.5 * step as f64 * monomials.iter().map(|&m| monomial_bound(m)).sum::<f64>()
}

/// `step`, enlarged where needed so that `max_abs / step ≤ MAX_QUANTIZED_MAGNITUDE`; 0
/// stays 0.
pub fn step_covering(step: f32, max_abs: f32) -> f32 {
    if step <= 0.0 || !step.is_finite() {
        return 0.0;
    }
    let smallest = (max_abs as f64 / MAX_QUANTIZED_MAGNITUDE as f64) as f32;
    let mut covering = step.max(smallest);
    while (max_abs as f64 / covering as f64).round() > MAX_QUANTIZED_MAGNITUDE as f64 {
        covering = f32::from_bits(covering.to_bits() + 1);
    }
    covering
}

/// The integer of `coefficient` on the grid of `step > 0`.
pub fn quantized_integer(coefficient: f32, step: f32) -> i64 {
    (coefficient as f64 / step as f64).round() as i64
}

/// The coefficient of integer `q` on the grid of `step > 0`.
pub fn dequantized(q: i64, step: f32) -> f32 {
    (q as f64 * step as f64) as f32
}

/// Whether `coefficient` lies exactly on the grid of `step` (always, for `step = 0`).
pub fn is_on_grid(coefficient: f32, step: f32) -> bool {
    if step == 0.0 {
        return true;
    }
    let q = quantized_integer(coefficient, step);
    q.abs() <= MAX_QUANTIZED_MAGNITUDE && dequantized(q, step).to_bits() == coefficient.to_bits()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_step_meets_its_error_bound_at_the_worst_corner() {
        let monomials = [[0, 0, 0, 0], [1, 0, 2, 0], [0, 3, 0, 1], [0, 0, 5, 0]];
        let bound = 1e-4;
        let step = step_for_error_bound(bound, &monomials);
        assert!(step > 0.0);
        let reached = quantization_error_bound(step, &monomials);
        assert!(reached <= bound * (1.0 + 1e-6), "{reached} > {bound}");
        assert!(reached >= bound * 0.999, "step wastes precision: {reached}");
        // At x = y = 1, r = √2 (a corner), 1 − r = 1 − √2: |v| of [0,0,5,0] is √2⁵.
        assert!((monomial_bound([0, 0, 5, 0]) - 2f64.sqrt().powi(5)).abs() < 1e-12);
    }

    #[test]
    fn quantized_values_survive_the_f32_round_trip() {
        let step = 3.7e-6f32;
        for q in [
            -MAX_QUANTIZED_MAGNITUDE,
            -12345,
            -1,
            0,
            1,
            777,
            MAX_QUANTIZED_MAGNITUDE,
        ] {
            let c = dequantized(q, step);
            assert_eq!(quantized_integer(c, step), q);
            assert!(is_on_grid(c, step));
        }
        assert!(!is_on_grid(1.0e-3 + 1.0e-9, 1.0e-3));
    }

    #[test]
    fn a_step_too_fine_for_the_largest_coefficient_is_enlarged() {
        let step = step_covering(1e-9, 50.0);
        assert!(step > 1e-9);
        assert!(quantized_integer(50.0, step).abs() <= MAX_QUANTIZED_MAGNITUDE);
        assert_eq!(step_covering(0.0, 50.0), 0.0);
        assert_eq!(step_covering(1e-3, 1.0), 1e-3);
    }

    #[test]
    fn non_positive_bounds_mean_lossless() {
        assert_eq!(step_for_error_bound(0.0, &[[0, 0, 0, 0]]), 0.0);
        assert_eq!(step_for_error_bound(f64::NAN, &[[0, 0, 0, 0]]), 0.0);
        assert_eq!(step_for_error_bound(1e-3, &[]), 0.0);
    }
}
