//! Per-system table of input powers u_j^e, e = 0..=max_exponent, computed once so that
//! every monomial column is a product of at most four stored rows.

use super::monomial::{Monomial, INPUT_COUNT};
use super::vector_kernels::avx2_available;

/// Powers of the four inputs of one system's samples.
///
/// Layout: `values[(variable * (max_exponent + 1) + exponent) * rows + row]`, so each
/// (variable, exponent) pair is one contiguous slice over the samples.
#[derive(Clone, Debug)]
pub(crate) struct PowerTable {
    rows: usize,
    max_exponent: u8,
    values: Vec<f64>,
}

impl PowerTable {
    /// Builds the table by the recurrence p_e = p_{e−1} · u, p_0 = 1.
    pub(crate) fn new(inputs: &[[f64; INPUT_COUNT]], max_exponent: u8) -> PowerTable {
        let rows = inputs.len();
        let per_variable = usize::from(max_exponent) + 1;
        let mut values = vec![0.0; rows * per_variable * INPUT_COUNT];
        for variable in 0..INPUT_COUNT {
            let base = variable * per_variable * rows;
            values[base..base + rows].fill(1.0);
            for exponent in 1..per_variable {
                let (previous, current) = values
                    [base + (exponent - 1) * rows..base + (exponent + 1) * rows]
                    .split_at_mut(rows);
                for ((p, c), input) in previous.iter().zip(current.iter_mut()).zip(inputs) {
                    *c = p * input[variable];
                }
            }
        }
        PowerTable {
            rows,
            max_exponent,
            values,
        }
    }

    /// u_variable^exponent over all samples.
    pub(crate) fn power(&self, variable: usize, exponent: u8) -> &[f64] {
        debug_assert!(exponent <= self.max_exponent);
        let start =
            (variable * (usize::from(self.max_exponent) + 1) + usize::from(exponent)) * self.rows;
        &self.values[start..start + self.rows]
    }

    /// Largest value stored, in magnitude (for overflow checks).
    pub(crate) fn max_abs(&self) -> f64 {
        self.values.iter().fold(0.0, |m: f64, v| m.max(v.abs()))
    }

    /// Writes the weighted column scale[r] · v(u(r)) into `out` (length rows), in one pass:
    /// scale · u_0^{l_0} · u_1^{l_1} · … multiplied left to right, skipping zero exponents.
    pub(crate) fn fill_scaled_column(&self, monomial: &Monomial, scale: &[f64], out: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if avx2_available() {
            // SAFETY: the CPU supports AVX2 (checked at run time).
            unsafe { self.fill_scaled_column_avx2(monomial, scale, out) };
            return;
        }
        self.fill_scaled_column_portable(monomial, scale, out);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    pub(crate) unsafe fn fill_scaled_column_avx2(
        &self,
        monomial: &Monomial,
        scale: &[f64],
        out: &mut [f64],
    ) {
        self.fill_scaled_column_portable(monomial, scale, out);
    }

    /// The stored power rows of the monomial's non-zero exponents, in input order, and
    /// their count.
    fn factors(&self, monomial: &Monomial) -> ([&[f64]; INPUT_COUNT], usize) {
        let mut factors: [&[f64]; INPUT_COUNT] = [&[]; INPUT_COUNT];
        let mut count = 0;
        for (variable, &exponent) in monomial.exponents.iter().enumerate() {
            if exponent > 0 {
                factors[count] = self.power(variable, exponent);
                count += 1;
            }
        }
        (factors, count)
    }

    /// Appends the weighted column scale[r] · v(u(r)) to `out`, with the same products as
    /// [`fill_scaled_column`](Self::fill_scaled_column) (bit-identical), without first
    /// zero-filling the storage.
    pub(crate) fn push_scaled_column(
        &self,
        monomial: &Monomial,
        scale: &[f64],
        out: &mut Vec<f64>,
    ) {
        let (factors, count) = self.factors(monomial);
        let scale = &scale[..self.rows];
        match count {
            0 => out.extend_from_slice(scale),
            1 => out.extend(scale.iter().zip(factors[0]).map(|(s, a)| s * a)),
            2 => out.extend(
                scale
                    .iter()
                    .zip(factors[0])
                    .zip(factors[1])
                    .map(|((s, a), b)| s * a * b),
            ),
            3 => out.extend(
                scale
                    .iter()
                    .zip(factors[0])
                    .zip(factors[1])
                    .zip(factors[2])
                    .map(|(((s, a), b), c)| s * a * b * c),
            ),
            _ => out.extend(
                scale
                    .iter()
                    .zip(factors[0])
                    .zip(factors[1])
                    .zip(factors[2])
                    .zip(factors[3])
                    .map(|((((s, a), b), c), d)| s * a * b * c * d),
            ),
        }
    }

    /// Largest |u_j^e| of each sample over every variable and exponent (for overflow
    /// checks of a subset of the samples: the largest over a subset is the largest of
    /// these over its rows, as [`max_abs`](Self::max_abs) of a table of those rows).
    pub(crate) fn row_max_abs(&self) -> Vec<f64> {
        let mut largest = vec![0.0; self.rows];
        for stored in self.values.chunks_exact(self.rows.max(1)) {
            for (m, v) in largest.iter_mut().zip(stored) {
                *m = f64::max(*m, v.abs());
            }
        }
        largest
    }

    /// Appends scale[i] · v(u(rows[i])) for every i: the column of a table of the samples
    /// `rows` only, bit-identical to [`push_scaled_column`](Self::push_scaled_column) on
    /// that table (the same products in the same order). Every row must be below the
    /// table's row count.
    pub(crate) fn push_scaled_column_of_rows(
        &self,
        monomial: &Monomial,
        scale: &[f64],
        rows: &[u32],
        out: &mut Vec<f64>,
    ) {
        let (factors, count) = self.factors(monomial);
        let scale = &scale[..rows.len()];
        let pairs = scale.iter().zip(rows).map(|(&s, &r)| (s, r as usize));
        match count {
            0 => out.extend_from_slice(scale),
            1 => out.extend(pairs.map(|(s, r)| s * factors[0][r])),
            2 => out.extend(pairs.map(|(s, r)| s * factors[0][r] * factors[1][r])),
            3 => out.extend(pairs.map(|(s, r)| s * factors[0][r] * factors[1][r] * factors[2][r])),
            _ => {
                out.extend(pairs.map(|(s, r)| {
                    s * factors[0][r] * factors[1][r] * factors[2][r] * factors[3][r]
                }))
            }
        }
    }

    /// Writes the column of the samples `rows` into `out` (length rows.len()), as
    /// [`push_scaled_column_of_rows`](Self::push_scaled_column_of_rows).
    pub(crate) fn fill_scaled_column_of_rows(
        &self,
        monomial: &Monomial,
        scale: &[f64],
        rows: &[u32],
        out: &mut [f64],
    ) {
        let mut column = Vec::with_capacity(rows.len());
        self.push_scaled_column_of_rows(monomial, scale, rows, &mut column);
        out.copy_from_slice(&column);
    }

    /// Σ_k c_k v_k(u(r)) at every sample r of `rows`, summed in term order from 0 with
    /// each monomial multiplied left to right: bit-identical to
    /// [`evaluate_polynomial`](super::monomial::evaluate_polynomial) at those samples.
    pub(crate) fn polynomial_at_rows(
        &self,
        monomials: &[Monomial],
        coefficients: &[f64],
        rows: &[u32],
    ) -> Vec<f64> {
        let mut sums = vec![0.0; rows.len()];
        for (monomial, &c) in monomials.iter().zip(coefficients) {
            let (factors, count) = self.factors(monomial);
            let terms = sums.iter_mut().zip(rows).map(|(sum, &r)| (sum, r as usize));
            match count {
                0 => terms.for_each(|(sum, _)| *sum += c * 1.0),
                1 => terms.for_each(|(sum, r)| *sum += c * factors[0][r]),
                2 => terms.for_each(|(sum, r)| *sum += c * (factors[0][r] * factors[1][r])),
                3 => terms.for_each(|(sum, r)| {
                    *sum += c * (factors[0][r] * factors[1][r] * factors[2][r])
                }),
                _ => terms.for_each(|(sum, r)| {
                    *sum += c * (factors[0][r] * factors[1][r] * factors[2][r] * factors[3][r])
                }),
            }
        }
        sums
    }

    #[inline(always)]
    pub(crate) fn fill_scaled_column_portable(
        &self,
        monomial: &Monomial,
        scale: &[f64],
        out: &mut [f64],
    ) {
        let (factors, count) = self.factors(monomial);
        let n = out.len();
        let scale = &scale[..n];
        match count {
            0 => out.copy_from_slice(scale),
            1 => {
                let a = &factors[0][..n];
                for i in 0..n {
                    out[i] = scale[i] * a[i];
                }
            }
            2 => {
                let (a, b) = (&factors[0][..n], &factors[1][..n]);
                for i in 0..n {
                    out[i] = scale[i] * a[i] * b[i];
                }
            }
            3 => {
                let (a, b, c) = (&factors[0][..n], &factors[1][..n], &factors[2][..n]);
                for i in 0..n {
                    out[i] = scale[i] * a[i] * b[i] * c[i];
                }
            }
            _ => {
                let (a, b, c, d) = (
                    &factors[0][..n],
                    &factors[1][..n],
                    &factors[2][..n],
                    &factors[3][..n],
                );
                for i in 0..n {
                    out[i] = scale[i] * a[i] * b[i] * c[i] * d[i];
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_matches_monomial_evaluation_bit_for_bit() {
        let inputs = [
            [0.3, -0.9, 0.5, 0.5],
            [-1.0, 0.25, 0.0, 1.0],
            [0.77, 0.1, 0.93, 0.07],
        ];
        let table = PowerTable::new(&inputs, 5);
        assert_eq!(table.rows, 3);
        let ones = [1.0; 3];
        let mut column = [0.0; 3];
        for exponents in [[0, 0, 0, 0], [1, 0, 0, 0], [5, 2, 0, 1], [0, 3, 4, 5]] {
            let monomial = Monomial::new(exponents);
            table.fill_scaled_column(&monomial, &ones, &mut column);
            for (row, input) in inputs.iter().enumerate() {
                assert_eq!(column[row].to_bits(), monomial.evaluate(input).to_bits());
                let powi: f64 = (0..4)
                    .map(|j| input[j].powi(i32::from(exponents[j])))
                    .product();
                assert!((column[row] - powi).abs() <= 1e-15, "{exponents:?}");
            }
        }
        let scale = [2.0, 3.0, 0.5];
        table.fill_scaled_column(&Monomial::new([1, 0, 0, 0]), &scale, &mut column);
        assert_eq!(column, [0.6, -3.0, 0.385]);
        for exponents in [
            [0, 0, 0, 0],
            [2, 0, 0, 0],
            [1, 3, 0, 0],
            [1, 1, 1, 0],
            [1, 2, 3, 4],
        ] {
            let monomial = Monomial::new(exponents);
            let mut pushed = vec![7.0];
            table.push_scaled_column(&monomial, &scale, &mut pushed);
            table.fill_scaled_column(&monomial, &scale, &mut column);
            let portable = {
                let mut c = [0.0; 3];
                table.fill_scaled_column_portable(&monomial, &scale, &mut c);
                c
            };
            assert_eq!(pushed[0], 7.0);
            assert_eq!(&pushed[1..], &column[..], "{exponents:?}");
            assert_eq!(portable, column, "{exponents:?}");
        }
        assert_eq!(table.power(2, 0), &[1.0, 1.0, 1.0]);
        assert_eq!(table.max_abs(), 1.0);
    }
}
