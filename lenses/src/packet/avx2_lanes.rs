//! [`Lanes`] on one 256-bit AVX register (x86-64).
//!
//! Safety: every method calls AVX intrinsics. The type is used only inside
//! `packet_kernel::trace_batch_avx2`, which is compiled with AVX2 enabled and called only
//! after `is_x86_feature_detected!("avx2")` returned true, so the instructions exist.

use std::arch::x86_64::{
    __m256d, _mm256_add_pd, _mm256_and_pd, _mm256_andnot_pd, _mm256_blendv_pd, _mm256_cmp_pd,
    _mm256_div_pd, _mm256_loadu_pd, _mm256_movemask_pd, _mm256_mul_pd, _mm256_or_pd,
    _mm256_set1_pd, _mm256_sqrt_pd, _mm256_storeu_pd, _mm256_sub_pd, _mm256_xor_pd, _CMP_EQ_OQ,
    _CMP_GE_OQ, _CMP_GT_OQ, _CMP_LT_OQ, _CMP_NEQ_UQ,
};
use std::ops::{Add, Div, Mul, Neg, Sub};

use super::lanes::Lanes;

/// Four f64 lanes in an AVX register.
#[derive(Clone, Copy)]
pub(crate) struct Avx2Lanes(__m256d);

/// The sign bit of every lane.
#[inline(always)]
fn sign_bits() -> __m256d {
    // SAFETY: AVX is available (module documentation).
    unsafe { _mm256_set1_pd(-0.0) }
}

impl Add for Avx2Lanes {
    type Output = Self;
    #[inline(always)]
    fn add(self, other: Self) -> Self {
        // SAFETY: AVX is available (module documentation).
        Avx2Lanes(unsafe { _mm256_add_pd(self.0, other.0) })
    }
}

impl Sub for Avx2Lanes {
    type Output = Self;
    #[inline(always)]
    fn sub(self, other: Self) -> Self {
        // SAFETY: AVX is available (module documentation).
        Avx2Lanes(unsafe { _mm256_sub_pd(self.0, other.0) })
    }
}

impl Mul for Avx2Lanes {
    type Output = Self;
    #[inline(always)]
    fn mul(self, other: Self) -> Self {
        // SAFETY: AVX is available (module documentation).
        Avx2Lanes(unsafe { _mm256_mul_pd(self.0, other.0) })
    }
}

impl Div for Avx2Lanes {
    type Output = Self;
    #[inline(always)]
    fn div(self, other: Self) -> Self {
        // SAFETY: AVX is available (module documentation).
        Avx2Lanes(unsafe { _mm256_div_pd(self.0, other.0) })
    }
}

impl Neg for Avx2Lanes {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        // SAFETY: AVX is available (module documentation). Flipping the sign bit is what
        // scalar negation does.
        Avx2Lanes(unsafe { _mm256_xor_pd(self.0, sign_bits()) })
    }
}

impl Lanes for Avx2Lanes {
    type Mask = __m256d;

    #[inline(always)]
    fn splat(value: f64) -> Self {
        // SAFETY: AVX is available (module documentation).
        Avx2Lanes(unsafe { _mm256_set1_pd(value) })
    }
    #[inline(always)]
    fn load(values: &[f64]) -> Self {
        assert!(values.len() >= 4);
        // SAFETY: AVX is available; four values are readable (asserted).
        Avx2Lanes(unsafe { _mm256_loadu_pd(values.as_ptr()) })
    }
    #[inline(always)]
    fn store(self, values: &mut [f64]) {
        assert!(values.len() >= 4);
        // SAFETY: AVX is available; four values are writable (asserted).
        unsafe { _mm256_storeu_pd(values.as_mut_ptr(), self.0) }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        // SAFETY: AVX is available (module documentation).
        Avx2Lanes(unsafe { _mm256_sqrt_pd(self.0) })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        // SAFETY: AVX is available (module documentation).
        Avx2Lanes(unsafe { _mm256_andnot_pd(sign_bits(), self.0) })
    }
    #[inline(always)]
    fn signum(self) -> Self {
        // SAFETY: AVX is available (module documentation).
        Avx2Lanes(unsafe { _mm256_or_pd(_mm256_and_pd(self.0, sign_bits()), _mm256_set1_pd(1.0)) })
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        let mut values = [0.0; 4];
        self.store(&mut values);
        Self::load(&values.map(f))
    }
    #[inline(always)]
    fn lt(self, other: Self) -> __m256d {
        // SAFETY: AVX is available (module documentation).
        unsafe { _mm256_cmp_pd::<_CMP_LT_OQ>(self.0, other.0) }
    }
    #[inline(always)]
    fn gt(self, other: Self) -> __m256d {
        // SAFETY: AVX is available (module documentation).
        unsafe { _mm256_cmp_pd::<_CMP_GT_OQ>(self.0, other.0) }
    }
    #[inline(always)]
    fn ge(self, other: Self) -> __m256d {
        // SAFETY: AVX is available (module documentation).
        unsafe { _mm256_cmp_pd::<_CMP_GE_OQ>(self.0, other.0) }
    }
    #[inline(always)]
    fn eq(self, other: Self) -> __m256d {
        // SAFETY: AVX is available (module documentation).
        unsafe { _mm256_cmp_pd::<_CMP_EQ_OQ>(self.0, other.0) }
    }
    #[inline(always)]
    fn ne(self, other: Self) -> __m256d {
        // SAFETY: AVX is available (module documentation).
        unsafe { _mm256_cmp_pd::<_CMP_NEQ_UQ>(self.0, other.0) }
    }
    #[inline(always)]
    fn is_finite(self) -> __m256d {
        self.abs().lt(Self::splat(f64::INFINITY))
    }
    #[inline(always)]
    fn select(mask: __m256d, if_true: Self, if_false: Self) -> Self {
        // SAFETY: AVX is available (module documentation).
        Avx2Lanes(unsafe { _mm256_blendv_pd(if_false.0, if_true.0, mask) })
    }
    #[inline(always)]
    fn and(a: __m256d, b: __m256d) -> __m256d {
        // SAFETY: AVX is available (module documentation).
        unsafe { _mm256_and_pd(a, b) }
    }
    #[inline(always)]
    fn or(a: __m256d, b: __m256d) -> __m256d {
        // SAFETY: AVX is available (module documentation).
        unsafe { _mm256_or_pd(a, b) }
    }
    #[inline(always)]
    fn and_not(a: __m256d, b: __m256d) -> __m256d {
        // SAFETY: AVX is available (module documentation).
        unsafe { _mm256_andnot_pd(b, a) }
    }
    #[inline(always)]
    fn bits(mask: __m256d) -> u32 {
        // SAFETY: AVX is available (module documentation).
        unsafe { _mm256_movemask_pd(mask) as u32 }
    }
}
