//! Four f64 lanes: the arithmetic the packet tracer needs, as a trait with two
//! implementations, [`PortableLanes`] (plain arrays, any target) and, on x86-64,
//! `Avx2Lanes` (one 256-bit register). Every operation is the IEEE operation of the scalar
//! tracer on each lane (no fused multiply-add, no reassociation, correctly rounded square
//! root), so both give the scalar tracer's results bit for bit.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// Four f64 lanes and their lane-wise comparisons.
pub(crate) trait Lanes:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// A lane-wise boolean.
    type Mask: Copy;

    /// Every lane `value`.
    fn splat(value: f64) -> Self;
    /// Lanes from the first four values of `values`.
    fn load(values: &[f64]) -> Self;
    /// Writes the lanes to the first four values of `values`.
    fn store(self, values: &mut [f64]);
    /// Correctly rounded square root.
    fn sqrt(self) -> Self;
    /// |x|.
    fn abs(self) -> Self;
    /// 1 or −1 by the sign bit (`f64::signum` on every non-NaN value).
    fn signum(self) -> Self;
    /// Applies `f` to each lane (scalar fallbacks, and the tests' libm cosine).
    fn map(self, f: impl Fn(f64) -> f64) -> Self;

    /// `self < other` (false when either is NaN).
    fn lt(self, other: Self) -> Self::Mask;
    /// `self > other` (false when either is NaN).
    fn gt(self, other: Self) -> Self::Mask;
    /// `self >= other` (false when either is NaN).
    fn ge(self, other: Self) -> Self::Mask;
    /// `self == other` (false when either is NaN).
    fn eq(self, other: Self) -> Self::Mask;
    /// `self != other` (true when either is NaN).
    fn ne(self, other: Self) -> Self::Mask;
    /// Neither infinite nor NaN.
    fn is_finite(self) -> Self::Mask;
    /// `if mask { if_true } else { if_false }` per lane.
    fn select(mask: Self::Mask, if_true: Self, if_false: Self) -> Self;

    /// Lane-wise and.
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// Lane-wise or.
    fn or(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// Lane-wise `a && !b`.
    fn and_not(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// Bit i set when lane i is true.
    fn bits(mask: Self::Mask) -> u32;
}

/// `f64::max` of the scalar tracer, for operands that are not NaN.
#[inline(always)]
pub(crate) fn lane_max<L: Lanes>(a: L, b: L) -> L {
    L::select(b.gt(a), b, a)
}

/// `f64::min` of the scalar tracer, for operands that are not NaN.
#[inline(always)]
pub(crate) fn lane_min<L: Lanes>(a: L, b: L) -> L {
    L::select(b.lt(a), b, a)
}

/// `f64::clamp(low, high)`: NaN stays NaN, as in the scalar tracer.
#[inline(always)]
pub(crate) fn lane_clamp<L: Lanes>(x: L, low: f64, high: f64) -> L {
    let low = L::splat(low);
    let high = L::splat(high);
    let x = L::select(x.lt(low), low, x);
    L::select(x.gt(high), high, x)
}

/// Four lanes as a plain array: the fallback on every target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PortableLanes([f64; 4]);

impl PortableLanes {
    #[inline(always)]
    fn zip(self, other: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        PortableLanes([
            f(self.0[0], other.0[0]),
            f(self.0[1], other.0[1]),
            f(self.0[2], other.0[2]),
            f(self.0[3], other.0[3]),
        ])
    }

    #[inline(always)]
    fn test(self, other: Self, f: impl Fn(f64, f64) -> bool) -> [bool; 4] {
        [
            f(self.0[0], other.0[0]),
            f(self.0[1], other.0[1]),
            f(self.0[2], other.0[2]),
            f(self.0[3], other.0[3]),
        ]
    }
}

impl Add for PortableLanes {
    type Output = Self;
    #[inline(always)]
    fn add(self, other: Self) -> Self {
        self.zip(other, |a, b| a + b)
    }
}

impl Sub for PortableLanes {
    type Output = Self;
    #[inline(always)]
    fn sub(self, other: Self) -> Self {
        self.zip(other, |a, b| a - b)
    }
}

impl Mul for PortableLanes {
    type Output = Self;
    #[inline(always)]
    fn mul(self, other: Self) -> Self {
        self.zip(other, |a, b| a * b)
    }
}

impl Div for PortableLanes {
    type Output = Self;
    #[inline(always)]
    fn div(self, other: Self) -> Self {
        self.zip(other, |a, b| a / b)
    }
}

impl Neg for PortableLanes {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.map(|a| -a)
    }
}

impl Lanes for PortableLanes {
    type Mask = [bool; 4];

    #[inline(always)]
    fn splat(value: f64) -> Self {
        PortableLanes([value; 4])
    }
    #[inline(always)]
    fn load(values: &[f64]) -> Self {
        PortableLanes([values[0], values[1], values[2], values[3]])
    }
    #[inline(always)]
    fn store(self, values: &mut [f64]) {
        values[..4].copy_from_slice(&self.0);
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(f64::sqrt)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        self.map(f64::abs)
    }
    #[inline(always)]
    fn signum(self) -> Self {
        self.map(|a| 1f64.copysign(a))
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        PortableLanes([f(self.0[0]), f(self.0[1]), f(self.0[2]), f(self.0[3])])
    }
    #[inline(always)]
    fn lt(self, other: Self) -> [bool; 4] {
        self.test(other, |a, b| a < b)
    }
    #[inline(always)]
    fn gt(self, other: Self) -> [bool; 4] {
        self.test(other, |a, b| a > b)
    }
    #[inline(always)]
    fn ge(self, other: Self) -> [bool; 4] {
        self.test(other, |a, b| a >= b)
    }
    #[inline(always)]
    fn eq(self, other: Self) -> [bool; 4] {
        self.test(other, |a, b| a == b)
    }
    #[inline(always)]
    fn ne(self, other: Self) -> [bool; 4] {
        self.test(other, |a, b| a != b)
    }
    #[inline(always)]
    fn is_finite(self) -> [bool; 4] {
        self.0.map(f64::is_finite)
    }
    #[inline(always)]
    fn select(mask: [bool; 4], if_true: Self, if_false: Self) -> Self {
        PortableLanes(std::array::from_fn(|i| {
            if mask[i] {
                if_true.0[i]
            } else {
                if_false.0[i]
            }
        }))
    }
    #[inline(always)]
    fn and(a: [bool; 4], b: [bool; 4]) -> [bool; 4] {
        std::array::from_fn(|i| a[i] & b[i])
    }
    #[inline(always)]
    fn or(a: [bool; 4], b: [bool; 4]) -> [bool; 4] {
        std::array::from_fn(|i| a[i] | b[i])
    }
    #[inline(always)]
    fn and_not(a: [bool; 4], b: [bool; 4]) -> [bool; 4] {
        std::array::from_fn(|i| a[i] & !b[i])
    }
    #[inline(always)]
    fn bits(mask: [bool; 4]) -> u32 {
        mask.iter()
            .enumerate()
            .map(|(i, &m)| u32::from(m) << i)
            .sum()
    }
}
