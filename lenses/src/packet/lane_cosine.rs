//! cos x for the thin film's Airy phase δ (radians), four lanes at a time, and its scalar
//! twin: the same IEEE operations in the same order, so both give the same bits and the
//! scalar and packet tracers stay bit for bit equal (`fresnel` calls the scalar twin).
//!
//! Method (Muller, "Elementary Functions: Algorithms and Implementation", 3rd ed. 2016,
//! chapter "Range reduction", after Cody & Waite, "Software Manual for the Elementary
//! Functions", 1980):
//! - Cody–Waite reduction x = k π/2 + r + rr with π/2 split in a 33-bit head and a 53-bit
//!   tail (fdlibm's `__ieee754_rem_pio2` medium case, `pio2_1` and `pio2_1t`): k π/2₁ is
//!   exact for k < 2²⁰ and x − k π/2₁ is exact (Sterbenz); rr keeps the rounding error of
//!   the second subtraction. Where the remainder cancels by more than about 30 bits
//!   (|r| < k 2⁻³⁰, within k 2⁻³⁰ of a multiple of π/2: about k in 10⁹ inputs) the lane
//!   takes libm's `cos`; elsewhere r + rr is within 2⁻⁵⁶ |r| of the true remainder.
//! - The fdlibm/musl kernels `__cos(r, rr)` and `__sin(r, rr)` (Sun Microsystems 1993,
//!   minimax polynomials of degree 14 and 13 on [−π/4, π/4], both under 1 ulp), picked by
//!   k mod 4. No fused multiply-add, so the result does not depend on the CPU.
//!
//! Range. The phase is δ = 4π n_c d cos θ_c / λ with the quarter-wave film d = λ₀ / (4 n_c),
//! so 0 ≤ δ ≤ π λ₀ / λ (cos θ_c ∈ [0, 1]). Lens validation keeps λ₀ ≤ 5000 nm, so δ stays
//! below [`REDUCED_RANGE`] = 10⁵ rad for every wavelength above 0.16 nm (visible light at
//! λ₀ = 550 nm: δ ≤ 4.6). The reduction holds there (k ≤ 63 662 < 2²⁰); any other input
//! (beyond the range, ±∞, NaN) takes libm's `cos` per lane, so no input is ever wrong.
//!
//! Accuracy, held by the tests below against libm over the range: at most
//! 2 ulp from libm's `cos` (measured: 1 ulp, on 3 % of 1.6 million inputs; the rest equal).

use super::lanes::Lanes;
use std::ops::{Add, Mul, Neg, Sub};

/// |x| below which the reduction holds, rad; larger inputs take libm's `cos`.
pub(crate) const REDUCED_RANGE: f64 = 1e5;

/// 2/π rounded (fdlibm `invpio2`).
const TWO_OVER_PI: f64 = f64::from_bits(0x3FE4_5F30_6DC9_C883);
/// The first 33 bits of π/2 (fdlibm `pio2_1`).
const HALF_PI_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
/// π/2 − `HALF_PI_1` rounded (fdlibm `pio2_1t`).
const HALF_PI_1_TAIL: f64 = f64::from_bits(0x3DD0_B461_1A62_6331);
/// Lanes whose remainder is below k · this (cancellation of more than about 30 bits) take
/// libm's `cos`: above it the reduction's error is under 2⁻⁵⁶ of r.
const CANCELLATION_LIMIT: f64 = 1.0 / (1u64 << 30) as f64;
/// 1.5 · 2⁵²: adding and subtracting it rounds |v| < 2⁵¹ to the nearest integer (ties even).
const ROUNDING_SHIFTER: f64 = 6_755_399_441_055_744.0;

/// fdlibm's cosine kernel coefficients `C1`..`C6` (4.16666666666666019037e-2, …), by their
/// bits.
const COS_COEFFICIENTS: [f64; 6] = [
    f64::from_bits(0x3FA5_5555_5555_554C),
    f64::from_bits(0xBF56_C16C_16C1_5177),
    f64::from_bits(0x3EFA_01A0_19CB_1590),
    f64::from_bits(0xBE92_7E4F_809C_52AD),
    f64::from_bits(0x3E21_EE9E_BDB4_B1C4),
    f64::from_bits(0xBDA8_FAE9_BE88_38D4),
];

/// fdlibm's sine kernel coefficients `S1`..`S6` (−1.66666666666666324348e-1, …), by their
/// bits.
const SIN_COEFFICIENTS: [f64; 6] = [
    f64::from_bits(0xBFC5_5555_5555_5549),
    f64::from_bits(0x3F81_1111_1110_F8A6),
    f64::from_bits(0xBF2A_01A0_19C1_61D5),
    f64::from_bits(0x3EC7_1DE3_57B1_FE7D),
    f64::from_bits(0xBE5A_E5E6_8A2B_9CEB),
    f64::from_bits(0x3DE5_D93A_5ACF_D57C),
];

/// The arithmetic the method needs, shared by f64 and the lanes so that both run the same
/// operations.
trait PhaseArithmetic:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    fn constant(value: f64) -> Self;
}

impl PhaseArithmetic for f64 {
    #[inline(always)]
    fn constant(value: f64) -> f64 {
        value
    }
}

impl<L: Lanes> PhaseArithmetic for L {
    #[inline(always)]
    fn constant(value: f64) -> L {
        L::splat(value)
    }
}

/// Nearest integer of |v| < 2⁵¹ (ties to even), exactly.
#[inline(always)]
fn round_to_integer<T: PhaseArithmetic>(v: T) -> T {
    (v + T::constant(ROUNDING_SHIFTER)) - T::constant(ROUNDING_SHIFTER)
}

/// For 0 ≤ x < [`REDUCED_RANGE`]: (k mod 4, r, rr, k) with x = k π/2 + r + rr.
#[inline(always)]
fn reduce<T: PhaseArithmetic>(x: T) -> (T, T, T, T) {
    let k = round_to_integer(x * T::constant(TWO_OVER_PI));
    let a = x - k * T::constant(HALF_PI_1);
    let w = k * T::constant(HALF_PI_1_TAIL);
    let r = a - w;
    let rr = (a - r) - w;
    // k = 4 ⌊k/4⌋ + q, and ⌊k/4⌋ is the nearest integer of k/4 − 3/8 (exact for k ≥ 0).
    let quarter = round_to_integer(k * T::constant(0.25) - T::constant(0.375));
    (k - T::constant(4.0) * quarter, r, rr, k)
}

/// cos(r + rr) for |r| ≤ π/4 (musl's `__cos`).
#[inline(always)]
fn cos_kernel<T: PhaseArithmetic>(x: T, y: T) -> T {
    let [c1, c2, c3, c4, c5, c6] = COS_COEFFICIENTS.map(T::constant);
    let z = x * x;
    let w = z * z;
    let r = z * (c1 + z * (c2 + z * c3)) + w * w * (c4 + z * (c5 + z * c6));
    let hz = T::constant(0.5) * z;
    let w = T::constant(1.0) - hz;
    w + (((T::constant(1.0) - w) - hz) + (z * r - x * y))
}

/// sin(r + rr) for |r| ≤ π/4 (musl's `__sin` with a tail).
#[inline(always)]
fn sin_kernel<T: PhaseArithmetic>(x: T, y: T) -> T {
    let [s1, s2, s3, s4, s5, s6] = SIN_COEFFICIENTS.map(T::constant);
    let z = x * x;
    let w = z * z;
    let r = s2 + z * (s3 + z * s4) + z * w * (s5 + z * s6);
    let v = z * x;
    x - ((z * (T::constant(0.5) * y - v * r) - y) - v * s1)
}

/// cos x, one value: the lanes' [`lane_cosine`] bit for bit.
pub(crate) fn scalar_cosine(x: f64) -> f64 {
    let magnitude = x.abs();
    if magnitude.is_nan() || magnitude >= REDUCED_RANGE {
        return x.cos();
    }
    let (quadrant, r, rr, k) = reduce(magnitude);
    if r.abs() < k * CANCELLATION_LIMIT {
        return x.cos();
    }
    if quadrant == 0.0 {
        cos_kernel(r, rr)
    } else if quadrant == 1.0 {
        -sin_kernel(r, rr)
    } else if quadrant == 2.0 {
        -cos_kernel(r, rr)
    } else {
        sin_kernel(r, rr)
    }
}

/// cos x on every lane: [`scalar_cosine`] of each lane, bit for bit.
#[inline(always)]
pub(crate) fn lane_cosine<L: Lanes>(x: L) -> L {
    let magnitude = x.abs();
    let (quadrant, r, rr, k) = reduce(magnitude);
    let in_range = L::and_not(
        magnitude.lt(L::splat(REDUCED_RANGE)),
        r.abs().lt(k * L::splat(CANCELLATION_LIMIT)),
    );
    let cosine = cos_kernel(r, rr);
    let sine = sin_kernel(r, rr);
    let odd = L::or(quadrant.eq(L::splat(1.0)), quadrant.eq(L::splat(3.0)));
    let negative = L::or(quadrant.eq(L::splat(1.0)), quadrant.eq(L::splat(2.0)));
    let value = L::select(odd, sine, cosine);
    let value = L::select(negative, -value, value);
    if L::bits(in_range) == (1 << super::ray_columns::LANES) - 1 {
        return value;
    }
    let mut values = [0.0; super::ray_columns::LANES];
    let mut inputs = [0.0; super::ray_columns::LANES];
    value.store(&mut values);
    x.store(&mut inputs);
    let in_range_bits = L::bits(in_range);
    for lane in 0..super::ray_columns::LANES {
        if in_range_bits & (1 << lane) == 0 {
            values[lane] = inputs[lane].cos();
        }
    }
    L::load(&values)
}

/// How the packet kernel evaluates the film's cos δ on its lanes.
pub(crate) trait PhaseCosine {
    /// cos x on every lane.
    fn cos<L: Lanes>(x: L) -> L;
}

/// [`lane_cosine`]: what the tracers use.
pub(crate) struct PolynomialPhaseCosine;

impl PhaseCosine for PolynomialPhaseCosine {
    #[inline(always)]
    fn cos<L: Lanes>(x: L) -> L {
        lane_cosine(x)
    }
}

/// libm's `cos` per lane: the tracer before the polynomial, which the tests hold it against.
#[cfg(test)]
pub(crate) struct LibmPhaseCosine;

#[cfg(test)]
impl PhaseCosine for LibmPhaseCosine {
    fn cos<L: Lanes>(x: L) -> L {
        x.map(f64::cos)
    }
}

#[cfg(test)]
mod tests {
    use super::super::lanes::PortableLanes;
    use super::*;

    /// The tested bound on the distance from libm's `cos`, in ulp of the result.
    const ULP_BOUND_AGAINST_LIBM: u64 = 2;

    /// Distance in ulp between two finite values of the same sign (or both near zero).
    fn ulp_distance(a: f64, b: f64) -> u64 {
        let ordered = |v: f64| {
            let bits = v.to_bits() as i64;
            if bits < 0 {
                i64::MIN - bits
            } else {
                bits
            }
        };
        ordered(a).abs_diff(ordered(b))
    }

    /// A deterministic stream of uniform values in [0, 1) (SplitMix64).
    fn uniform(seed: &mut u64) -> f64 {
        *seed = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = *seed;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// The inputs the tests hold: uniform over the coating's visible-light phases [0, 2π],
    /// over [0, 200] (λ₀ / λ up to 60) and log-uniform up to the range, plus the doubles
    /// nearest to k π/2 (where the reduction cancels most) and their neighbours.
    fn test_inputs() -> Vec<f64> {
        let mut seed = 15;
        let mut inputs = Vec::new();
        for _ in 0..400_000 {
            inputs.push(2.0 * std::f64::consts::PI * uniform(&mut seed));
        }
        for _ in 0..200_000 {
            inputs.push(200.0 * uniform(&mut seed));
        }
        for _ in 0..200_000 {
            inputs.push(REDUCED_RANGE.powf(uniform(&mut seed)) - 1.0 + 1e-300);
        }
        for k in 0..2000u32 {
            let centre = f64::from(k) * std::f64::consts::FRAC_PI_2;
            let mut v = centre;
            for _ in 0..4 {
                inputs.push(v);
                v = f64::from_bits(v.to_bits() + 1);
            }
            let mut v = centre;
            for _ in 0..4 {
                v = f64::from_bits(v.to_bits().saturating_sub(1));
                inputs.push(v);
            }
        }
        inputs.extend([0.0, -0.0, 1e-300, 0.3, 0.78125, std::f64::consts::FRAC_PI_4]);
        inputs
    }

    #[test]
    fn cosine_is_within_the_ulp_bound_of_libm_over_the_range() {
        let mut worst = (0u64, 0.0f64);
        let mut differing = 0usize;
        let inputs = test_inputs();
        for &x in &inputs {
            for v in [x, -x] {
                let ours = scalar_cosine(v);
                let libm = v.cos();
                let distance = if (ours - libm).abs() <= f64::MIN_POSITIVE {
                    0
                } else {
                    ulp_distance(ours, libm)
                };
                differing += usize::from(distance != 0);
                if distance > worst.0 {
                    worst = (distance, v);
                }
            }
        }
        println!(
            "worst {} ulp from libm at x = {:e}; {differing} of {} values differ",
            worst.0,
            worst.1,
            2 * inputs.len()
        );
        assert!(
            worst.0 <= ULP_BOUND_AGAINST_LIBM,
            "{} ulp from libm at x = {:e}",
            worst.0,
            worst.1
        );
        // The polynomial is not libm: some values must differ, or the test measures nothing.
        assert!(differing > 0);
        assert!(inputs.len() > 800_000);
    }

    #[test]
    fn lanes_equal_the_scalar_cosine_bit_for_bit_in_and_out_of_range() {
        let mut inputs = test_inputs();
        inputs.extend([
            REDUCED_RANGE,
            -REDUCED_RANGE,
            2.5e5,
            1e22,
            f64::MAX,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ]);
        while !inputs.len().is_multiple_of(4) {
            inputs.push(1.0);
        }
        let check = |lanes: &mut dyn FnMut(&[f64]) -> [f64; 4]| {
            for group in inputs.chunks(4) {
                let values = lanes(group);
                for (x, v) in group.iter().zip(values) {
                    assert_eq!(
                        v.to_bits(),
                        scalar_cosine(*x).to_bits(),
                        "x = {x:e}: lanes {v:e}, scalar {:e}",
                        scalar_cosine(*x)
                    );
                }
            }
        };
        check(&mut |group| {
            let mut out = [0.0; 4];
            lane_cosine(PortableLanes::load(group)).store(&mut out);
            out
        });
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: AVX2 was detected just above.
            check(&mut |group| unsafe { avx2_cosine(group) });
        }
    }

    /// [`lane_cosine`] on AVX2 lanes.
    ///
    /// # Safety
    /// The CPU must support AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn avx2_cosine(group: &[f64]) -> [f64; 4] {
        use super::super::avx2_lanes::Avx2Lanes;
        let mut out = [0.0; 4];
        lane_cosine(Avx2Lanes::load(group)).store(&mut out);
        out
    }

    #[test]
    fn inputs_beyond_the_range_or_cancelling_are_libm_itself() {
        for x in [REDUCED_RANGE, 1.5e5, -3e7, 1e300, f64::INFINITY, f64::NAN] {
            assert_eq!(scalar_cosine(x).to_bits(), x.cos().to_bits(), "x = {x:e}");
        }
        // The doubles nearest the zeros of cos cancel in the reduction and take libm too.
        for k in [1.0, 3.0, 5.0, 1001.0] {
            let x = k * std::f64::consts::FRAC_PI_2;
            assert_eq!(scalar_cosine(x).to_bits(), x.cos().to_bits(), "x = {x:e}");
        }
        assert_eq!(scalar_cosine(0.0), 1.0);
        assert_eq!(scalar_cosine(-0.0), 1.0);
    }
}
