//! The floating-point type of the CPU evaluator: `f32` (what the GPU computes) or `f64`
//! (the reference).

use std::ops::{Add, Mul, Sub};

/// The arithmetic the CPU evaluator needs, implemented for `f32` and `f64`.
pub trait EvalScalar:
    Copy + PartialOrd + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Send + Sync
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// The nearest value to `value`.
    fn from_f64(value: f64) -> Self;
    /// `value` converted exactly (f64) or unchanged (f32).
    fn from_f32(value: f32) -> Self;
    /// Widened to f64.
    fn to_f64(self) -> f64;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Whether the packet evaluator fuses its multiply-adds on CPUs with FMA: `f32` (what a
    /// game evaluates on the CPU) does; `f64`, the reference, keeps every rounding of the
    /// one-ray evaluator.
    const FUSES_ON_FMA_CPUS: bool;
    /// `self · factor + addend` rounded once (`mul_add`); only called by code compiled with
    /// FMA enabled, where it is one instruction.
    fn fused_multiply_add(self, factor: Self, addend: Self) -> Self;
}

impl EvalScalar for f32 {
    const ZERO: f32 = 0.0;
    const ONE: f32 = 1.0;
    fn from_f64(value: f64) -> f32 {
        value as f32
    }
    fn from_f32(value: f32) -> f32 {
        value
    }
    fn to_f64(self) -> f64 {
        self as f64
    }
    fn sqrt(self) -> f32 {
        f32::sqrt(self)
    }
    const FUSES_ON_FMA_CPUS: bool = true;
    #[inline(always)]
    fn fused_multiply_add(self, factor: f32, addend: f32) -> f32 {
        self.mul_add(factor, addend)
    }
}

impl EvalScalar for f64 {
    const ZERO: f64 = 0.0;
    const ONE: f64 = 1.0;
    fn from_f64(value: f64) -> f64 {
        value
    }
    fn from_f32(value: f32) -> f64 {
        value as f64
    }
    fn to_f64(self) -> f64 {
        self
    }
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    const FUSES_ON_FMA_CPUS: bool = false;
    #[inline(always)]
    fn fused_multiply_add(self, factor: f64, addend: f64) -> f64 {
        self.mul_add(factor, addend)
    }
}
