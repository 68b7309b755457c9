//! Coefficients as integer multiples of a per-output quantization step.
//!
//! A ghost stores, per output, a step `s ≥ 0`. With `s > 0` every coefficient `c` of that
//! output is `f32(q · s)` for an integer `q = round(c / s)` with `|q| ≤`
//! [`MAX_QUANTIZED_MAGNITUDE`]. The rounding error of one coefficient is at most `s / 2`
//! beyond the f32 rounding every stored coefficient has, and on the normalized domain
//! every monomial is bounded by [`monomial_bound`], so the output error that quantization
//! adds is at most `s / 2 · Σ_k monomial_bound(v_k)` ([`quantization_error_bound`]): the
//! step is chosen from the error a user accepts, in output units, not from a bit count.
//! `s = 0` keeps the f32 coefficients as they are (lossless).
//!
//! One step serves every zone of an output, and a few zones (a ghost's dim edges, where few
//! rays are valid) have coefficients thousands of times larger than the rest. Where f32 is
//! coarser than the step (`ulp(c) ≥ s`, from between 2²³ and 2²⁴ steps up), `c` is
//! already `f32(round(c / s) · s)`, so quantizing leaves it as f32 stored it, and the step
//! stays the one the error bound asked for. (Table format 4 capped `|q|` at 2²² and
//! enlarged the step of the whole output to cover its largest coefficient instead:
//! heliar-tronnier's (4,0), whose step came from a 0.39-valid zone, stored y_s with a
//! bound of 0.018 mm, 0.96 px, against the 7.5e-5 mm asked.)
//!
//! Where `ulp(c) < s`, `f32(q · s)` rounds back to `q` and so lies on its grid. Where
//! `ulp(c) ≥ s` several integers give the same f32, and the canonical one is
//! `round(c / s)`; a value next to a power of two can round into the finer binade below
//! it, so [`on_grid_value`] projects again until the value stays put (it settles within
//! two projections in every case the tests sweep) and reports a value that does not.
//!
//! Plain arithmetic on steps and integers: it knows no table type, so the encoder
//! (`coefficient_stream`) and the table (`ghost_table_quantization`) both build on it.

/// Largest `|q|`: up to 2⁵², `q` converts to f64 exactly, `f32(q · s)` is the product
/// rounded to f64 and then to f32 (the same two roundings wherever a coefficient is
/// quantized, encoded or decoded), and the residual of two such integers cannot overflow
/// an `i64`.
pub const MAX_QUANTIZED_MAGNITUDE: i64 = 1 << 52;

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

/// The grid value nearest `coefficient` on the grid of `step > 0`: `f32(q · s)` for
/// `q = round(c / s)`, projected again until it is on the grid; `None` if four projections
/// do not settle, or the integer exceeds [`MAX_QUANTIZED_MAGNITUDE`].
pub fn on_grid_value(coefficient: f32, step: f32) -> Option<f32> {
    let mut value = coefficient;
    for _ in 0..4 {
        let q = quantized_integer(value, step);
        if q.unsigned_abs() > MAX_QUANTIZED_MAGNITUDE as u64 {
            return None;
        }
        let projected = dequantized(q, step);
        if projected.to_bits() == value.to_bits() {
            return Some(value);
        }
        value = projected;
    }
    is_on_grid(value, step).then_some(value)
}

/// Whether `coefficient` lies exactly on the grid of `step` (always, for `step = 0`).
pub fn is_on_grid(coefficient: f32, step: f32) -> bool {
    if step == 0.0 {
        return true;
    }
    let q = quantized_integer(coefficient, step);
    q.unsigned_abs() <= MAX_QUANTIZED_MAGNITUDE as u64
        && dequantized(q, step).to_bits() == coefficient.to_bits()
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
        let finer_than_f32 = 1i64 << 22;
        for q in [-finer_than_f32, -12345, -1, 0, 1, 777, finer_than_f32] {
            let c = dequantized(q, step);
            assert_eq!(quantized_integer(c, step), q);
            assert!(is_on_grid(c, step));
        }
        assert!(!is_on_grid(1.0e-3 + 1.0e-9, 1.0e-3));
        // Integers past i64 saturate to i64::MIN / MAX, whose magnitude is past the limit
        // (i64::MIN has no i64 absolute value).
        for coefficient in [-1.0e19f32, 1.0e19, -f32::MAX, f32::MAX] {
            assert!(!is_on_grid(coefficient, 1.0), "{coefficient}");
            assert_eq!(on_grid_value(coefficient, 1.0), None, "{coefficient}");
        }
    }

    /// Every magnitude from far below the step to far above 2²³ steps, the values next to
    /// powers of two (where f32's spacing halves) included, for steps of several sizes.
    #[test]
    fn every_value_projected_onto_a_grid_stays_on_it_within_half_a_step() {
        let mut sequence = crate::test_sequence::Sequence(0x9e1d_57e9);
        let steps = [3.7e-6f32, 1.8e-4, 9.5e-4, 3.1e-2, 1.0, 0.7, 1.0e-9];
        let mut values = Vec::new();
        for &step in &steps {
            for exponent in -4..40 {
                let around = step as f64 * 2f64.powi(exponent);
                let centre = around as f32;
                for offset in -3i32..=3 {
                    let bits = (centre.to_bits() as i64 + offset as i64) as u32;
                    values.push((step, f32::from_bits(bits)));
                }
                let random = (sequence.next() % 1_000_000) as f64 / 1e6;
                values.push((step, (around * (1.0 + random)) as f32));
                values.push((step, -(around * (1.0 + random)) as f32));
            }
        }
        for (step, coefficient) in values {
            let projected = on_grid_value(coefficient, step)
                .unwrap_or_else(|| panic!("{coefficient} did not settle on step {step}"));
            assert!(
                is_on_grid(projected, step),
                "{coefficient} → {projected} on {step}"
            );
            let ulp = (f32::from_bits(coefficient.abs().to_bits() + 1) - coefficient.abs()) as f64;
            let moved = (projected as f64 - coefficient as f64).abs();
            assert!(
                moved <= 0.5 * step as f64 + ulp,
                "{coefficient} moved {moved} on step {step} (ulp {ulp})"
            );
            if coefficient.abs() as f64 >= step as f64 * 2f64.powi(24) {
                assert_eq!(
                    projected, coefficient,
                    "a value coarser than its step moved"
                );
            }
        }
    }

    #[test]
    fn a_step_too_fine_for_the_largest_coefficient_is_enlarged() {
        let step = step_covering(1e-20, 50.0);
        assert!(step > 1e-20);
        assert!(quantized_integer(50.0, step).abs() <= MAX_QUANTIZED_MAGNITUDE);
        assert_eq!(step_covering(0.0, 50.0), 0.0);
        assert_eq!(step_covering(1e-3, 1.0), 1e-3);
        // 2²² steps no longer enlarge it: the largest coefficient keeps its f32 value.
        assert_eq!(step_covering(1e-9, 50.0), 1e-9);
    }

    #[test]
    fn non_positive_bounds_mean_lossless() {
        assert_eq!(step_for_error_bound(0.0, &[[0, 0, 0, 0]]), 0.0);
        assert_eq!(step_for_error_bound(f64::NAN, &[[0, 0, 0, 0]]), 0.0);
        assert_eq!(step_for_error_bound(1e-3, &[]), 0.0);
    }
}
