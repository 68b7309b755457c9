//! Householder QR factorization A = Q R of a tall matrix that grows one column at a time,
//! together with Qᵀ b for one right-hand side (Golub & Van Loan, "Matrix Computations",
//! 4th ed., §5.1–5.2: Householder vectors stored LAPACK-style with v₀ = 1).
//!
//! Appending a column applies the existing reflectors to it (O(n·k)) and builds one new
//! reflector; nothing already factored is touched. Columns whose part orthogonal to the
//! current span is negligible are refused as dependent, so R stays safely invertible.

use super::vector_kernels::{avx2_available, axpy, dot, dot_four, squared_norm};

/// Result of offering a column to [`IncrementalQr::append`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum AppendOutcome {
    /// The column was factored as the next column of R.
    Appended,
    /// The column lies (numerically) in the span of the columns already factored, or no
    /// rows are left; it was not factored.
    Dependent,
}

/// Incremental Householder QR of an n × k matrix (k ≤ capacity) and Qᵀ b.
#[derive(Clone, Debug)]
pub(crate) struct IncrementalQr {
    rows: usize,
    capacity: usize,
    rank: usize,
    /// Column i (length n, one per factored column) holds the Householder vector v_i in
    /// rows i..n (v_i[i] = 1) and zeros above.
    reflectors: Vec<f64>,
    /// τ_i of H_i = I − τ_i v_i v_iᵀ.
    taus: Vec<f64>,
    /// Upper triangular R, column-major with leading dimension `capacity`.
    r: Vec<f64>,
    /// Qᵀ b.
    transformed_rhs: Vec<f64>,
}

impl IncrementalQr {
    /// An empty factorization of a matrix with `rhs.len()` rows, room for `capacity`
    /// columns, and right-hand side `rhs`.
    pub(crate) fn new(rhs: &[f64], capacity: usize) -> IncrementalQr {
        let rows = rhs.len();
        IncrementalQr {
            rows,
            capacity,
            rank: 0,
            reflectors: Vec::with_capacity(rows * capacity),
            taus: vec![0.0; capacity],
            r: vec![0.0; capacity * capacity],
            transformed_rhs: rhs.to_vec(),
        }
    }

    /// A copy with room for `capacity` columns (at least the current rank).
    pub(crate) fn with_capacity(&self, capacity: usize) -> IncrementalQr {
        let capacity = capacity.max(self.rank);
        let mut reflectors = Vec::with_capacity(self.rows * capacity);
        reflectors.extend_from_slice(&self.reflectors);
        let mut taus = vec![0.0; capacity];
        taus[..self.rank].copy_from_slice(&self.taus[..self.rank]);
        let mut r = vec![0.0; capacity * capacity];
        for column in 0..self.rank {
            r[column * capacity..column * capacity + column + 1].copy_from_slice(
                &self.r[column * self.capacity..column * self.capacity + column + 1],
            );
        }
        IncrementalQr {
            rows: self.rows,
            capacity,
            rank: self.rank,
            reflectors,
            taus,
            r,
            transformed_rhs: self.transformed_rhs.clone(),
        }
    }

    /// Number of rows n.
    pub(crate) fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns factored so far.
    pub(crate) fn rank(&self) -> usize {
        self.rank
    }

    /// R[row, column] (zero below the diagonal).
    pub(crate) fn r(&self, row: usize, column: usize) -> f64 {
        if row > column {
            0.0
        } else {
            self.r[column * self.capacity + row]
        }
    }

    /// Qᵀ b (the first `rank` entries pair with R; the rest is the residual in Q's basis).
    pub(crate) fn transformed_rhs(&self) -> &[f64] {
        &self.transformed_rhs
    }

    /// ‖b − A x‖² at the least-squares solution x: the squared norm of the trailing
    /// n − k entries of Qᵀ b.
    pub(crate) fn residual_sum_of_squares(&self) -> f64 {
        squared_norm(&self.transformed_rhs[self.rank..])
    }

    fn reflector(&self, index: usize) -> &[f64] {
        &self.reflectors[index * self.rows + index..(index + 1) * self.rows]
    }

    /// column ← Qᵀ column (applies H_0, …, H_{k−1} in order), O(n·k).
    pub(crate) fn apply_transpose(&self, column: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if avx2_available() {
            // SAFETY: the CPU supports AVX2 (checked at run time).
            unsafe { self.apply_transpose_avx2(column) };
            return;
        }
        self.apply_transpose_portable(column);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    pub(crate) unsafe fn apply_transpose_avx2(&self, column: &mut [f64]) {
        self.apply_transpose_portable(column);
    }

    #[inline(always)]
    pub(crate) fn apply_transpose_portable(&self, column: &mut [f64]) {
        debug_assert_eq!(column.len(), self.rows);
        for index in 0..self.rank {
            apply_reflector(
                self.reflector(index),
                self.taus[index],
                &mut column[index..],
            );
        }
    }

    /// Appends column i of Q (i < rank) to `out`: H_0 ⋯ H_i e_i. H_j e_i = e_i for j > i
    /// (v_j vanishes above row j), and H_i e_i = e_i − τ_i v_i is written directly.
    pub(crate) fn push_basis_column(&self, i: usize, out: &mut Vec<f64>) {
        let start = out.len();
        let tau = self.taus[i];
        let v = self.reflector(i);
        out.resize(start + i, 0.0);
        out.push(1.0 - tau);
        out.extend(v[1..].iter().map(|x| -tau * x));
        let column = &mut out[start..];
        #[cfg(target_arch = "x86_64")]
        if avx2_available() {
            // SAFETY: the CPU supports AVX2 (checked at run time).
            unsafe { self.apply_first_avx2(i, column) };
            return;
        }
        self.apply_first_portable(i, column);
    }

    /// column ← Q column (applies H_{k−1}, …, H_0 in order), O(n·k).
    pub(crate) fn apply(&self, column: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if avx2_available() {
            // SAFETY: the CPU supports AVX2 (checked at run time).
            unsafe { self.apply_avx2(column) };
            return;
        }
        self.apply_portable(column);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn apply_avx2(&self, column: &mut [f64]) {
        self.apply_first_portable(self.rank, column);
    }

    #[inline(always)]
    fn apply_portable(&self, column: &mut [f64]) {
        self.apply_first_portable(self.rank, column);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn apply_first_avx2(&self, count: usize, column: &mut [f64]) {
        self.apply_first_portable(count, column);
    }

    /// column ← H_0 ⋯ H_{count−1} column.
    #[inline(always)]
    fn apply_first_portable(&self, count: usize, column: &mut [f64]) {
        debug_assert_eq!(column.len(), self.rows);
        for index in (0..count).rev() {
            apply_reflector(
                self.reflector(index),
                self.taus[index],
                &mut column[index..],
            );
        }
    }

    /// Offers `column` (length n; overwritten with Qᵀ column) as the next column.
    ///
    /// It is refused as dependent when its part orthogonal to the current span has norm
    /// ≤ `relative_tolerance` · ‖column‖ (tolerance 0 refuses only exact dependence).
    pub(crate) fn append(&mut self, column: &mut [f64], relative_tolerance: f64) -> AppendOutcome {
        #[cfg(target_arch = "x86_64")]
        if avx2_available() {
            // SAFETY: the CPU supports AVX2 (checked at run time).
            return unsafe { self.append_avx2(column, relative_tolerance) };
        }
        self.append_portable(column, relative_tolerance)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn append_avx2(&mut self, column: &mut [f64], relative_tolerance: f64) -> AppendOutcome {
        self.append_portable(column, relative_tolerance)
    }

    #[inline(always)]
    fn append_portable(&mut self, column: &mut [f64], relative_tolerance: f64) -> AppendOutcome {
        let norm_squared = squared_norm(column);
        self.apply_transpose_portable(column);
        self.append_transformed(column, norm_squared, relative_tolerance)
    }

    /// Offers the `count` `columns` (each of length n, one after another; overwritten) in order,
    /// exactly as one [`append`](Self::append) per column would: the same outcomes and the
    /// same factorization, bit for bit. Each reflector is applied to the later columns
    /// as soon as it exists, to four columns per pass over it (their dot products summed
    /// as `dot` sums them), instead of column by column.
    pub(crate) fn append_columns(
        &mut self,
        columns: &mut [f64],
        count: usize,
        relative_tolerance: f64,
    ) -> Vec<AppendOutcome> {
        #[cfg(target_arch = "x86_64")]
        if avx2_available() {
            // SAFETY: the CPU supports AVX2 (checked at run time).
            return unsafe { self.append_columns_avx2(columns, count, relative_tolerance) };
        }
        self.append_columns_portable(columns, count, relative_tolerance)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn append_columns_avx2(
        &mut self,
        columns: &mut [f64],
        count: usize,
        relative_tolerance: f64,
    ) -> Vec<AppendOutcome> {
        self.append_columns_portable(columns, count, relative_tolerance)
    }

    #[inline(always)]
    fn append_columns_portable(
        &mut self,
        columns: &mut [f64],
        count: usize,
        relative_tolerance: f64,
    ) -> Vec<AppendOutcome> {
        let rows = self.rows;
        debug_assert_eq!(columns.len(), count * rows);
        if rows == 0 {
            // Without rows every column is refused.
            return vec![AppendOutcome::Dependent; count];
        }
        let mut views: Vec<&mut [f64]> = columns.chunks_exact_mut(rows).collect();
        let norms: Vec<f64> = views.iter().map(|c| squared_norm(c)).collect();
        for index in 0..self.rank {
            apply_reflector_to_columns(self.reflector(index), self.taus[index], index, &mut views);
        }
        let mut outcomes = Vec::with_capacity(views.len());
        for c in 0..views.len() {
            let (done, later) = views.split_at_mut(c + 1);
            let outcome = self.append_transformed(done[c], norms[c], relative_tolerance);
            if outcome == AppendOutcome::Appended {
                let index = self.rank - 1;
                apply_reflector_to_columns(self.reflector(index), self.taus[index], index, later);
            }
            outcomes.push(outcome);
        }
        outcomes
    }

    /// Like [`append`](Self::append) for a column already multiplied by Qᵀ, whose
    /// original squared norm is `original_norm_squared`.
    #[inline(always)]
    pub(crate) fn append_transformed(
        &mut self,
        transformed: &[f64],
        original_norm_squared: f64,
        relative_tolerance: f64,
    ) -> AppendOutcome {
        let k = self.rank;
        if k >= self.capacity || k >= self.rows {
            return AppendOutcome::Dependent;
        }
        let tail = &transformed[k..];
        let alpha = tail[0];
        let below_squared = squared_norm(&tail[1..]);
        let tail_squared = alpha * alpha + below_squared;
        if tail_squared == 0.0
            || tail_squared <= relative_tolerance * relative_tolerance * original_norm_squared
        {
            return AppendOutcome::Dependent;
        }
        let norm = tail_squared.sqrt();
        let offset = k * self.rows;
        debug_assert_eq!(self.reflectors.len(), offset);
        self.reflectors.resize(offset + k, 0.0);
        self.reflectors.push(1.0);
        let (beta, tau) = if below_squared == 0.0 {
            self.reflectors.resize(offset + self.rows, 0.0);
            (alpha, 0.0)
        } else {
            let beta = if alpha >= 0.0 { -norm } else { norm };
            let scale = 1.0 / (alpha - beta);
            self.reflectors.extend(tail[1..].iter().map(|t| t * scale));
            (beta, (beta - alpha) / beta)
        };
        self.taus[k] = tau;
        let column_start = k * self.capacity;
        self.r[column_start..column_start + k].copy_from_slice(&transformed[..k]);
        self.r[column_start + k] = beta;
        let (reflectors, rhs) = (
            &self.reflectors[offset + k..offset + self.rows],
            &mut self.transformed_rhs[k..],
        );
        apply_reflector(reflectors, tau, rhs);
        self.rank += 1;
        AppendOutcome::Appended
    }

    /// The least-squares coefficients of the factored columns: back substitution
    /// R x = (Qᵀ b)[0..k].
    pub(crate) fn solve(&self) -> Vec<f64> {
        let k = self.rank;
        let mut x = self.transformed_rhs[..k].to_vec();
        for row in (0..k).rev() {
            let mut value = x[row];
            for (column, solved) in x.iter().enumerate().skip(row + 1) {
                value -= self.r(row, column) * solved;
            }
            x[row] = value / self.r(row, row);
        }
        x
    }
}

/// [`apply_reflector`] of reflector `v` (of index `index`: rows index..n) to every column
/// in `columns`, four at a time: bit-identical to applying it to each column in turn.
#[inline(always)]
fn apply_reflector_to_columns(v: &[f64], tau: f64, index: usize, columns: &mut [&mut [f64]]) {
    if tau == 0.0 {
        return;
    }
    let mut groups = columns.chunks_exact_mut(4);
    for group in &mut groups {
        let dots = dot_four(
            v,
            [
                &group[0][index..],
                &group[1][index..],
                &group[2][index..],
                &group[3][index..],
            ],
        );
        for (column, d) in group.iter_mut().zip(dots) {
            axpy(-(tau * d), v, &mut column[index..]);
        }
    }
    for column in groups.into_remainder() {
        apply_reflector(v, tau, &mut column[index..]);
    }
}

/// y ← (I − τ v vᵀ) y for a reflector v and a vector y of the same length.
#[inline(always)]
pub(crate) fn apply_reflector(v: &[f64], tau: f64, y: &mut [f64]) {
    if tau == 0.0 {
        return;
    }
    let s = tau * dot(v, y);
    axpy(-s, v, y);
}
