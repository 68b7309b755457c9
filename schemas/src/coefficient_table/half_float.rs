//! 16-bit floats as `u16` bit patterns: IEEE 754 binary16 ("half": 1 sign, 5 exponent and
//! 10 fraction bits; largest finite 65504, smallest normal 2⁻¹⁴ ≈ 6.1e-5, smallest positive
//! 2⁻²⁴ ≈ 5.96e-8; a normal value rounds by at most 2⁻¹¹ ≈ 4.9e-4 of itself) and bfloat16
//! (the top half of an f32: 8 exponent and 7 fraction bits; f32's range, a value rounds by
//! at most 2⁻⁸ ≈ 3.9e-3 of itself).
//!
//! Conversions from f32 round to nearest, ties to even. Every 16-bit pattern but a NaN
//! converts to an f32 that converts back to the same pattern, so a value rounded once is
//! stored and read back bit for bit.

/// The binary16 pattern nearest to `value` (±infinity past 65520, NaN stays NaN).
pub fn f16_bits_of(value: f32) -> u16 {
    let bits = value.to_bits();
    let sign = ((bits >> 16) & 0x8000) as u16;
    let magnitude = bits & 0x7fff_ffff;
    if magnitude > 0x7f80_0000 {
        return sign | 0x7e00;
    }
    // 65520 = 0x477f_f000 is halfway between 65504 and 2¹⁶: ties go to the even 2¹⁶ = ∞.
    if magnitude >= 0x477f_f000 {
        return sign | 0x7c00;
    }
    // Below 2⁻¹⁴ (0x3880_0000) a half is subnormal: a multiple of 2⁻²⁴. Scaling by 2²⁴ is
    // exact in f32 and leaves at most 1024 units (1024 is the smallest normal, 0x0400).
    if magnitude < 0x3880_0000 {
        let units = (f32::from_bits(magnitude) * 16_777_216.0).round_ties_even();
        return sign | units as u16;
    }
    let rounded = magnitude + 0x0fff + ((magnitude >> 13) & 1);
    sign | ((rounded >> 13) - (112 << 10)) as u16
}

/// The f32 of binary16 pattern `bits` (exact).
pub fn f32_of_f16_bits(bits: u16) -> f32 {
    let sign = ((bits & 0x8000) as u32) << 16;
    let exponent = ((bits >> 10) & 0x1f) as u32;
    let fraction = (bits & 0x03ff) as u32;
    let magnitude = match exponent {
        0 => (fraction as f32 / 16_777_216.0).to_bits(),
        0x1f => 0x7f80_0000 | (fraction << 13),
        _ => ((exponent + 112) << 23) | (fraction << 13),
    };
    f32::from_bits(sign | magnitude)
}

/// The bfloat16 pattern nearest to `value`; a finite value never becomes infinite (it
/// saturates at ±3.3895e38), NaN stays NaN.
pub fn bf16_bits_of(value: f32) -> u16 {
    let bits = value.to_bits();
    if value.is_nan() {
        return ((bits >> 16) | 0x0040) as u16;
    }
    let rounded = ((bits as u64 + 0x7fff + ((bits as u64 >> 16) & 1)) >> 16) as u16;
    let infinite = rounded & 0x7fff == 0x7f80;
    if infinite && value.is_finite() {
        return rounded - 1;
    }
    rounded
}

/// The f32 of bfloat16 pattern `bits` (exact).
pub fn f32_of_bf16_bits(bits: u16) -> f32 {
    f32::from_bits((bits as u32) << 16)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// xorshift64*: a fixed sequence of pseudo-random numbers.
    fn sequence(mut state: u64) -> impl FnMut() -> u64 {
        move || {
            state ^= state >> 12;
            state ^= state << 25;
            state ^= state >> 27;
            state.wrapping_mul(0x2545_f491_4f6c_dd1d)
        }
    }

    #[test]
    fn every_half_pattern_but_nan_survives_the_f32_round_trip() {
        for bits in 0..=u16::MAX {
            let value = f32_of_f16_bits(bits);
            if value.is_nan() {
                assert!(f32_of_f16_bits(f16_bits_of(value)).is_nan(), "{bits:#06x}");
                continue;
            }
            assert_eq!(f16_bits_of(value), bits, "{bits:#06x} = {value:e}");
        }
    }

    #[test]
    fn every_bfloat_pattern_but_nan_survives_the_f32_round_trip() {
        for bits in 0..=u16::MAX {
            let value = f32_of_bf16_bits(bits);
            if value.is_nan() {
                assert!(
                    f32_of_bf16_bits(bf16_bits_of(value)).is_nan(),
                    "{bits:#06x}"
                );
                continue;
            }
            assert_eq!(bf16_bits_of(value), bits, "{bits:#06x} = {value:e}");
        }
    }

    /// Whether `stored` is a nearest 16-bit value to `value` among its two neighbours,
    /// with ties going to the even pattern.
    fn is_nearest(value: f32, stored: u16, to_f32: fn(u16) -> f32) -> bool {
        let distance = |bits: u16| (to_f32(bits) as f64 - value as f64).abs();
        let here = distance(stored);
        [stored.wrapping_sub(1), stored.wrapping_add(1)]
            .into_iter()
            .filter(|&neighbour| (neighbour ^ stored) & 0x8000 == 0 && !to_f32(neighbour).is_nan())
            .all(|neighbour| {
                let there = distance(neighbour);
                here < there || (here == there && stored & 1 == 0)
            })
    }

    #[test]
    fn conversions_round_to_nearest_with_ties_to_even() {
        let mut next = sequence(0x5eed_0f16);
        for _ in 0..200_000 {
            let value = f32::from_bits(next() as u32);
            if !value.is_finite() {
                continue;
            }
            if value.abs() < 65504.0 {
                assert!(
                    is_nearest(value, f16_bits_of(value), f32_of_f16_bits),
                    "{value:e}"
                );
            }
            if value.abs() < 3.38e38 {
                assert!(
                    is_nearest(value, bf16_bits_of(value), f32_of_bf16_bits),
                    "{value:e}"
                );
            }
        }
        // Ties: 1 + 2⁻¹¹ lies halfway between 1 and 1 + 2⁻¹⁰ and goes to the even 1.
        assert_eq!(f16_bits_of(1.0 + 2f32.powi(-11)), 0x3c00);
        assert_eq!(f16_bits_of(1.0 + 3.0 * 2f32.powi(-11)), 0x3c02);
        assert_eq!(f16_bits_of(2f32.powi(-25)), 0x0000);
        assert_eq!(f16_bits_of(2f32.powi(-25) * 1.5), 0x0001);
        assert_eq!(f16_bits_of(65519.0), 0x7bff);
        assert_eq!(f16_bits_of(65520.0), 0x7c00);
        assert_eq!(f16_bits_of(-0.0), 0x8000);
    }

    #[test]
    fn finite_values_never_become_infinite_bfloats() {
        assert_eq!(
            f32_of_bf16_bits(bf16_bits_of(f32::MAX)),
            f32_of_bf16_bits(0x7f7f)
        );
        assert_eq!(bf16_bits_of(f32::MIN), 0xff7f);
        assert_eq!(bf16_bits_of(f32::INFINITY), 0x7f80);
        assert_eq!(bf16_bits_of(1.0e9), 0x4e6e);
        assert!(f32_of_f16_bits(f16_bits_of(f32::NAN)).is_nan());
    }
}
