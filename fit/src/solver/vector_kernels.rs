//! Small dense vector kernels with a fixed summation order (four interleaved partial sums,
//! then a fixed combination), so results do not depend on threads and the loops vectorize.
//!
//! The hot loops that call these kernels are compiled twice on x86-64: for the baseline
//! (SSE2) and with AVX2 enabled, chosen at run time. Both perform the same IEEE operations
//! in the same order (no fused multiply-add, no reassociation), so they give bit-identical
//! results; only the vector width differs.

/// Whether the AVX2 versions of the hot loops may run on this machine.
#[inline]
pub(crate) fn avx2_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Σ_i a_i · b_i over the common length, in a fixed order.
#[inline(always)]
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut partial = [0.0f64; 4];
    let a_chunks = a.chunks_exact(4);
    let b_chunks = b.chunks_exact(4);
    let a_rest = a_chunks.remainder();
    let b_rest = b_chunks.remainder();
    for (x, y) in a_chunks.zip(b_chunks) {
        partial[0] += x[0] * y[0];
        partial[1] += x[1] * y[1];
        partial[2] += x[2] * y[2];
        partial[3] += x[3] * y[3];
    }
    let mut rest = 0.0;
    for (x, y) in a_rest.iter().zip(b_rest) {
        rest += x * y;
    }
    ((partial[0] + partial[1]) + (partial[2] + partial[3])) + rest
}

/// Σ_i a_i², in the same fixed order as [`dot`].
#[inline(always)]
pub(crate) fn squared_norm(a: &[f64]) -> f64 {
    dot(a, a)
}

/// (a·b, a·a) in one pass, each summed exactly as [`dot`] sums it (bit-identical).
#[inline(always)]
pub(crate) fn dot_and_squared_norm(a: &[f64], b: &[f64]) -> (f64, f64) {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut cross = [0.0f64; 4];
    let mut square = [0.0f64; 4];
    let a_chunks = a.chunks_exact(4);
    let b_chunks = b.chunks_exact(4);
    let a_rest = a_chunks.remainder();
    let b_rest = b_chunks.remainder();
    for (x, y) in a_chunks.zip(b_chunks) {
        for lane in 0..4 {
            cross[lane] += x[lane] * y[lane];
            square[lane] += x[lane] * x[lane];
        }
    }
    let (mut cross_rest, mut square_rest) = (0.0, 0.0);
    for (x, y) in a_rest.iter().zip(b_rest) {
        cross_rest += x * y;
        square_rest += x * x;
    }
    (
        ((cross[0] + cross[1]) + (cross[2] + cross[3])) + cross_rest,
        ((square[0] + square[1]) + (square[2] + square[3])) + square_rest,
    )
}

/// y ← y + alpha · x over the common length.
#[inline(always)]
pub(crate) fn axpy(alpha: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += alpha * xi;
    }
}

/// One step of a four-lane partial sum: sums[l] += x[l] · y[l].
#[inline(always)]
fn accumulate_lanes(sums: &mut [f64; 4], x: &[f64], y: &[f64]) {
    sums[0] += x[0] * y[0];
    sums[1] += x[1] * y[1];
    sums[2] += x[2] * y[2];
    sums[3] += x[3] * y[3];
}

/// The dot products of `v` with four vectors of its length, each summed exactly as
/// [`dot`] sums it (bit-identical results), in one pass over `v`.
#[inline]
pub(crate) fn dot_four(v: &[f64], y: [&[f64]; 4]) -> [f64; 4] {
    let n = v.len();
    let y = y.map(|column| &column[..n]);
    #[cfg(target_arch = "x86_64")]
    if avx2_available() {
        // SAFETY: the CPU supports AVX2 (checked at run time), and every y[c] has length n.
        return unsafe { dot_four_avx2(v, y) };
    }
    dot_four_portable(v, y)
}

/// [`dot_four`] with 256-bit vectors: lane l of accumulator c sums x[4i + l] · y_c[4i + l]
/// over i by separate multiply and add, exactly as the portable version does.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn dot_four_avx2(v: &[f64], y: [&[f64]; 4]) -> [f64; 4] {
    use std::arch::x86_64::{
        _mm256_add_pd, _mm256_loadu_pd, _mm256_mul_pd, _mm256_setzero_pd, _mm256_storeu_pd,
    };
    let n = v.len();
    let mut accumulators = [_mm256_setzero_pd(); 4];
    for chunk in 0..n / 4 {
        let offset = 4 * chunk;
        let x = _mm256_loadu_pd(v.as_ptr().add(offset));
        for (accumulator, column) in accumulators.iter_mut().zip(&y) {
            let a = _mm256_loadu_pd(column.as_ptr().add(offset));
            *accumulator = _mm256_add_pd(*accumulator, _mm256_mul_pd(x, a));
        }
    }
    let mut sums = [[0.0f64; 4]; 4];
    for (sum, accumulator) in sums.iter_mut().zip(accumulators) {
        _mm256_storeu_pd(sum.as_mut_ptr(), accumulator);
    }
    finish_four(v, y, sums)
}

/// Adds the remainder beyond the last full chunk and combines the lanes, as [`dot`] does.
#[inline(always)]
fn finish_four(v: &[f64], y: [&[f64]; 4], sums: [[f64; 4]; 4]) -> [f64; 4] {
    let n = v.len();
    let start = n - n % 4;
    std::array::from_fn(|c| {
        let mut rest = 0.0;
        for (x, value) in v[start..].iter().zip(&y[c][start..]) {
            rest += x * value;
        }
        ((sums[c][0] + sums[c][1]) + (sums[c][2] + sums[c][3])) + rest
    })
}

#[inline(always)]
fn dot_four_portable(v: &[f64], y: [&[f64]; 4]) -> [f64; 4] {
    let [y0, y1, y2, y3] = y;
    let (mut s0, mut s1, mut s2, mut s3) = ([0.0f64; 4], [0.0f64; 4], [0.0f64; 4], [0.0f64; 4]);
    let chunks = v
        .chunks_exact(4)
        .zip(y0.chunks_exact(4))
        .zip(y1.chunks_exact(4))
        .zip(y2.chunks_exact(4))
        .zip(y3.chunks_exact(4));
    for ((((x, a), b), c), d) in chunks {
        accumulate_lanes(&mut s0, x, a);
        accumulate_lanes(&mut s1, x, b);
        accumulate_lanes(&mut s2, x, c);
        accumulate_lanes(&mut s3, x, d);
    }
    finish_four(v, y, [s0, s1, s2, s3])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dot_matches_exact_sums() {
        for n in 0..11 {
            let a: Vec<f64> = (0..n).map(|i| (i + 1) as f64).collect();
            let b: Vec<f64> = (0..n).map(|i| (2 * i) as f64 - 3.0).collect();
            let expected: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
            assert_eq!(dot(&a, &b), expected, "n = {n}");
            assert_eq!(squared_norm(&a), a.iter().map(|x| x * x).sum::<f64>());
            let fused = dot_and_squared_norm(&a, &b);
            assert_eq!(
                (fused.0.to_bits(), fused.1.to_bits()),
                (dot(&a, &b).to_bits(), squared_norm(&a).to_bits())
            );
        }
        let v: Vec<f64> = (0..13).map(|i| (i as f64 * 0.7).sin()).collect();
        let columns: Vec<Vec<f64>> = (0..4)
            .map(|c| (0..13).map(|i| ((i * (c + 2)) as f64).cos()).collect())
            .collect();
        let four = dot_four(&v, [&columns[0], &columns[1], &columns[2], &columns[3]]);
        let portable = dot_four_portable(&v, [&columns[0], &columns[1], &columns[2], &columns[3]]);
        for c in 0..4 {
            assert_eq!(four[c].to_bits(), dot(&v, &columns[c]).to_bits());
            assert_eq!(portable[c].to_bits(), four[c].to_bits());
        }
        let mut y = vec![1.0, 2.0, 3.0];
        axpy(-2.0, &[1.0, 0.5, 0.25], &mut y);
        assert_eq!(y, vec![-1.0, 1.0, 2.5]);
    }
}
