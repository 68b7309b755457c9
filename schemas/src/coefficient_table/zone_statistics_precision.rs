//! How a ghost's per-zone fit statistics are stored: 16 bits each instead of an f32.
//!
//! - `rmse` and `zone_condition` as bfloat16 (`half_float`): f32's range with 8
//!   significant bits (rounding moves a value by at most 2⁻⁸ ≈ 0.4 % of it). IEEE half would not do: `tau`'s
//!   RMSE is typically 1e-8 (below half's normal range, 6.1e-5, where it keeps almost no
//!   digits) and condition numbers exceed half's largest value, 65504.
//! - `valid_fraction` (in [0, 1]) as IEEE half, rounded down: it moves by less than 2⁻¹¹,
//!   a share below a threshold (the fitter's 0.05 and 0.5) stays below it, one at or above
//!   a threshold that a half holds exactly (0.5, 1) stays so, and a positive share never
//!   becomes 0 (it is kept at least 2⁻²⁴), so "some rays were valid" survives.
//!
//! A table rounds these fields once when it is built ([`GhostTable::round_zone_statistics`]),
//! so a table equals itself after a save and load.

use super::ghost_table::GhostTable;
use super::half_float::{bf16_bits_of, f16_bits_of, f32_of_bf16_bits, f32_of_f16_bits};

/// The stored bits of an RMSE or a condition number.
pub fn statistic_bits(value: f32) -> u16 {
    bf16_bits_of(value)
}

/// The RMSE or condition number of stored bits `bits`.
pub fn statistic_of_bits(bits: u16) -> f32 {
    f32_of_bf16_bits(bits)
}

/// The stored bits of a valid fraction: the largest half not above a positive `fraction`
/// (at least the smallest positive half); the nearest half otherwise.
pub fn valid_fraction_bits(fraction: f32) -> u16 {
    let nearest = f16_bits_of(fraction);
    if fraction.is_nan() || fraction <= 0.0 {
        return nearest;
    }
    let below = if f32_of_f16_bits(nearest) > fraction {
        nearest - 1
    } else {
        nearest
    };
    below.max(1)
}

/// The valid fraction of stored bits `bits`.
pub fn valid_fraction_of_bits(bits: u16) -> f32 {
    f32_of_f16_bits(bits)
}

impl GhostTable {
    /// Rounds `rmse`, `zone_condition` and `valid_fraction` to the precision they are
    /// stored with; rounding again changes nothing.
    pub fn round_zone_statistics(&mut self) {
        for value in self.rmse.iter_mut().chain(self.zone_condition.iter_mut()) {
            *value = statistic_of_bits(statistic_bits(*value));
        }
        for fraction in &mut self.valid_fraction {
            *fraction = valid_fraction_of_bits(valid_fraction_bits(*fraction));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_keep_their_range_and_relative_precision() {
        for value in [9.25e-9f32, 1.9e-4, 8.27e-4, 1.7481722e9, 3.0e38, 0.0] {
            let stored = statistic_of_bits(statistic_bits(value));
            assert!(
                (stored as f64 - value as f64).abs() <= value as f64 * 2f64.powi(-8),
                "{value:e} stored as {stored:e}"
            );
            assert_eq!(statistic_of_bits(statistic_bits(stored)), stored);
        }
        assert!(statistic_of_bits(statistic_bits(f32::MAX)).is_finite());
        assert!(statistic_of_bits(statistic_bits(f32::NAN)).is_nan());
        assert_eq!(statistic_of_bits(statistic_bits(-1.0)), -1.0);
    }

    #[test]
    fn valid_fractions_stay_in_range_and_positive_ones_stay_positive() {
        for fraction in [0.0f32, 1e-9, 9.58e-3, 0.025, 0.5, 0.95, 0.9999, 1.0] {
            let stored = valid_fraction_of_bits(valid_fraction_bits(fraction));
            assert!(
                (0.0..=1.0).contains(&stored),
                "{fraction} stored as {stored}"
            );
            assert_eq!(stored > 0.0, fraction > 0.0, "{fraction}");
            assert!(
                stored <= fraction || fraction < 2f32.powi(-24),
                "{fraction}"
            );
            assert!(
                fraction - stored < 2f32.powi(-11),
                "{fraction} stored as {stored}"
            );
            assert_eq!(valid_fraction_of_bits(valid_fraction_bits(stored)), stored);
        }
        assert_eq!(valid_fraction_of_bits(valid_fraction_bits(1.5)), 1.5);
        // Just below the fitter's thresholds: still below them once stored.
        for threshold in [0.05f32, 0.5] {
            let below = f32::from_bits(threshold.to_bits() - 1);
            assert!(valid_fraction_of_bits(valid_fraction_bits(below)) < threshold);
            assert!(valid_fraction_of_bits(valid_fraction_bits(threshold)) <= threshold);
        }
        assert_eq!(valid_fraction_of_bits(valid_fraction_bits(0.5)), 0.5);
    }
}
