//! Fast prediction of every candidate move's residual for one system, from the current
//! set's Householder QR (no refactorization).
//!
//! For the current factorization A = Q R (k factored columns), z = Qᵀ b and residual
//! ρ = ‖z[k..]‖², with explicit orthonormal basis Q_k (the first k columns of Q) and
//! residual vector e = b − Q_k z[..k]:
//! - adding a column a: orthogonalize it against Q_k, h = Q_kᵀ a, t = a − Q_k h, and
//!   project the residual: the residual drops by (t·e)² / ‖t‖², O(n·k). Since e ⟂ Q_k,
//!   t·e = a·e and ‖t‖² = ‖a‖² − ‖h‖²; when that difference has cancelled to below
//!   `EXACT_PATH_RATIO` of ‖a‖² (a nearly dependent column), the column is instead run
//!   through the Householder reflectors, t = (Qᵀ a)[k..], which stays accurate;
//! - dropping factored column p: delete column p of R, restore triangular form with Givens
//!   rotations G on rows p..k (Golub & Van Loan, "Matrix Computations", 4th ed., §6.5.2);
//!   the residual grows by (G z)[k−1]², O(k²) and independent of n;
//! - replacing column p by a: rotate h by the same G; the freed direction (G h)[k−1]
//!   joins t, giving the same projection formula, O(k) per pair.
//!
//! A column whose part orthogonal to the span is below `1 / condition_limit` of its norm
//! counts as dependent and predicts no gain: such a column would make the system
//! ill-conditioned, and its score would be rounding noise.

use super::incremental_qr::{AppendOutcome, IncrementalQr};
use super::monomial::Monomial;
use super::prepared_system::PreparedSystem;
use super::vector_kernels::{avx2_available, dot_and_squared_norm, dot_four, squared_norm};
use std::sync::OnceLock;

/// Below this ‖a‖² − ‖h‖² relative to ‖a‖², the orthogonal part is recomputed through the
/// reflectors (the subtraction would have lost more than about 8 of 16 digits).
pub(crate) const EXACT_PATH_RATIO: f64 = 1e-5;

/// Candidate columns scored together (one pass over each basis vector per block).
const CANDIDATE_BLOCK: usize = 4;

/// The QR of one system's current monomial columns, built for scoring.
#[derive(Clone, Debug)]
pub(crate) struct ScoringState {
    qr: IncrementalQr,
    /// Per term of the set: its column index in the QR, or None when it was refused as
    /// dependent.
    positions: Vec<Option<usize>>,
    relative_tolerance: f64,
    /// Formed on first use: only the states of accepted sets are ever scored.
    basis: OnceLock<OrthonormalBasis>,
}

/// The explicit orthonormal basis of a factored set and its residual vector.
#[derive(Clone, Debug)]
struct OrthonormalBasis {
    /// Q_k, n × k column-major.
    columns: Vec<f64>,
    /// e = b − Q_k (Qᵀ b)[..k], the weighted residual vector of the unregularized fit.
    residual: Vec<f64>,
}

impl OrthonormalBasis {
    /// Q_k = H_0 ⋯ H_{k−1} [I; 0] and e = Q [0; (Qᵀ b)[k..]].
    fn new(qr: &IncrementalQr) -> OrthonormalBasis {
        let rows = qr.rows();
        let rank = qr.rank();
        let mut columns = Vec::with_capacity(rows * rank);
        for i in 0..rank {
            qr.push_basis_column(i, &mut columns);
        }
        let mut residual = qr.transformed_rhs().to_vec();
        residual[..rank].fill(0.0);
        qr.apply(&mut residual);
        OrthonormalBasis { columns, residual }
    }
}

impl ScoringState {
    /// Factors the weighted `columns` (`terms` columns of length `rhs.len()`, one after
    /// another) in order, against the weighted targets `rhs`; columns dependent on earlier
    /// ones (relative to 1 / condition_limit) are left out of the QR.
    pub(crate) fn from_columns(
        rhs: &[f64],
        columns: &[f64],
        terms: usize,
        condition_limit: f64,
    ) -> ScoringState {
        let rows = rhs.len();
        let relative_tolerance = 1.0 / condition_limit;
        let mut qr = IncrementalQr::new(rhs, terms);
        let mut work = columns[..terms * rows].to_vec();
        let mut rank = 0;
        let positions = qr
            .append_columns(&mut work, terms, relative_tolerance)
            .into_iter()
            .map(|outcome| {
                let position = rank;
                rank += usize::from(outcome == AppendOutcome::Appended);
                (outcome == AppendOutcome::Appended).then_some(position)
            })
            .collect();
        ScoringState {
            qr,
            positions,
            relative_tolerance,
            basis: OnceLock::new(),
        }
    }

    /// Builds the weighted columns of `monomials` for `system` and factors them.
    #[cfg(test)]
    pub(crate) fn new(
        system: &PreparedSystem,
        monomials: &[Monomial],
        condition_limit: f64,
    ) -> ScoringState {
        let rows = system.rows();
        let mut columns = vec![0.0; rows * monomials.len()];
        for (k, monomial) in monomials.iter().enumerate() {
            system.fill_weighted_column(monomial, &mut columns[k * rows..(k + 1) * rows]);
        }
        ScoringState::from_columns(
            system.weighted_targets(),
            &columns,
            monomials.len(),
            condition_limit,
        )
    }

    /// This state with the weighted `column` of a new term appended to the QR (one new
    /// reflector, O(n·k)); the term is at `term_index` of the new set, later terms shift.
    pub(crate) fn with_appended_term(&self, column: &[f64], term_index: usize) -> ScoringState {
        let mut qr = self.qr.with_capacity(self.positions.len() + 1);
        let mut scratch = column.to_vec();
        let position = qr.rank();
        let appended = qr.append(&mut scratch, self.relative_tolerance) == AppendOutcome::Appended;
        let mut positions = self.positions.clone();
        positions.insert(term_index, appended.then_some(position));
        ScoringState {
            qr,
            positions,
            relative_tolerance: self.relative_tolerance,
            basis: OnceLock::new(),
        }
    }

    /// The unregularized least-squares coefficient of each term, in set order (0 for a term
    /// refused as dependent).
    pub(crate) fn term_coefficients(&self) -> Vec<f64> {
        let solution = self.qr.solve();
        self.positions
            .iter()
            .map(|position| position.map_or(0.0, |p| solution[p]))
            .collect()
    }

    /// The QR of the factored columns.
    pub(crate) fn qr(&self) -> &IncrementalQr {
        &self.qr
    }

    /// Whether every column was factored (none refused as dependent).
    pub(crate) fn is_complete(&self) -> bool {
        self.positions.iter().all(Option::is_some)
    }

    /// Whether every column was factored and column i of R is term i of the set (a state
    /// extended by [`with_appended_term`](Self::with_appended_term) holds the new term last).
    pub(crate) fn is_in_set_order(&self) -> bool {
        self.positions
            .iter()
            .enumerate()
            .all(|(term, &position)| position == Some(term))
    }

    /// Residual ‖√w (V c − y)‖² of the unregularized fit of the factored columns.
    #[cfg(test)]
    pub(crate) fn residual_sum_of_squares(&self) -> f64 {
        self.qr.residual_sum_of_squares()
    }
}

/// Predicted (unregularized) weighted residual sums of squares of one system.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct SystemScores {
    /// Residual of the current set.
    pub(crate) current: f64,
    /// Per term: residual after dropping it.
    pub(crate) drop: Vec<f64>,
    /// Per pool candidate: residual after adding it.
    pub(crate) add: Vec<f64>,
    /// Per (term, pool candidate), term-major: residual after replacing the term by the
    /// candidate.
    pub(crate) replace: Vec<f64>,
}

/// Givens rotation (c, s, ρ) that maps (a, b) to (ρ, 0) by [c s; −s c].
fn givens(a: f64, b: f64) -> (f64, f64, f64) {
    let rho = a.hypot(b);
    if rho == 0.0 {
        (1.0, 0.0, 0.0)
    } else {
        (a / rho, b / rho, rho)
    }
}

/// The rotations that retriangularize R after deleting each factored column.
struct ColumnDeletions {
    rank: usize,
    /// rotations[p * rank + i] = (c, s) acting on rows (i, i+1), for i in p..rank−1.
    rotations: Vec<(f64, f64)>,
    /// (G z)[rank−1] after deleting column p.
    freed_rhs: Vec<f64>,
}

impl ColumnDeletions {
    fn new(qr: &IncrementalQr) -> ColumnDeletions {
        let k = qr.rank();
        let z = &qr.transformed_rhs()[..k];
        let mut rotations = vec![(1.0, 0.0); k * k];
        let mut freed_rhs = vec![0.0; k];
        // Work copy of R with column p deleted: k rows × (k − 1) columns, column-major.
        let mut work = vec![0.0; k * k];
        let mut rhs = vec![0.0; k];
        for p in 0..k {
            for column in 0..k - 1 {
                let source = if column < p { column } else { column + 1 };
                for row in 0..k {
                    work[column * k + row] = qr.r(row, source);
                }
            }
            rhs.copy_from_slice(z);
            for i in p..k - 1 {
                let (c, s, rho) = givens(work[i * k + i], work[i * k + i + 1]);
                work[i * k + i] = rho;
                work[i * k + i + 1] = 0.0;
                for column in i + 1..k - 1 {
                    let x = work[column * k + i];
                    let y = work[column * k + i + 1];
                    work[column * k + i] = c * x + s * y;
                    work[column * k + i + 1] = -s * x + c * y;
                }
                let (x, y) = (rhs[i], rhs[i + 1]);
                rhs[i] = c * x + s * y;
                rhs[i + 1] = -s * x + c * y;
                rotations[p * k + i] = (c, s);
            }
            freed_rhs[p] = rhs[k - 1];
        }
        ColumnDeletions {
            rank: k,
            rotations,
            freed_rhs,
        }
    }

    /// (G_p h)[rank−1] for the head h = Q_kᵀ a of a candidate column.
    fn freed_component(&self, p: usize, head: &[f64]) -> f64 {
        let k = self.rank;
        let mut carry = head[p];
        for i in p..k - 1 {
            let (c, s) = self.rotations[p * k + i];
            carry = -s * carry + c * head[i + 1];
        }
        carry
    }
}

/// Residual reduction (t·z)² / ‖t‖² from a column with orthogonal part t, or 0 when
/// ‖t‖² ≤ tolerance² · ‖a‖² (dependent column).
fn projection_gain(tz: f64, tt: f64, column_norm_squared: f64, relative_tolerance: f64) -> f64 {
    if tt <= 0.0 || tt <= relative_tolerance * relative_tolerance * column_norm_squared {
        0.0
    } else {
        tz * tz / tt
    }
}

/// Predicts the residual of one system after each drop, add and replacement.
///
/// `pool` holds candidate monomials not in the set; `scratch` is reused (resized here).
pub(crate) fn score_system(
    system: &PreparedSystem,
    state: &ScoringState,
    pool: &[Monomial],
    scratch: &mut Vec<f64>,
) -> SystemScores {
    #[cfg(target_arch = "x86_64")]
    if avx2_available() {
        // SAFETY: the CPU supports AVX2 (checked at run time).
        return unsafe { score_system_avx2(system, state, pool, scratch) };
    }
    score_system_portable(system, state, pool, scratch)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn score_system_avx2(
    system: &PreparedSystem,
    state: &ScoringState,
    pool: &[Monomial],
    scratch: &mut Vec<f64>,
) -> SystemScores {
    score_system_portable(system, state, pool, scratch)
}

#[inline(always)]
fn score_system_portable(
    system: &PreparedSystem,
    state: &ScoringState,
    pool: &[Monomial],
    scratch: &mut Vec<f64>,
) -> SystemScores {
    let qr = &state.qr;
    let k = qr.rank();
    let rows = qr.rows();
    let terms = state.positions.len();
    let current = qr.residual_sum_of_squares();
    let z_tail = &qr.transformed_rhs()[k..];
    let tolerance = state.relative_tolerance;
    let deletions = ColumnDeletions::new(qr);

    let drop = state
        .positions
        .iter()
        .map(|position| match *position {
            Some(p) => current + deletions.freed_rhs[p] * deletions.freed_rhs[p],
            None => current,
        })
        .collect();

    let mut add = Vec::with_capacity(pool.len());
    let mut replace = vec![0.0; terms * pool.len()];
    // Scratch: CANDIDATE_BLOCK columns, then one column for the exact path.
    scratch.resize((CANDIDATE_BLOCK + 1) * rows, 0.0);
    let (block, exact_column) = scratch.split_at_mut(CANDIDATE_BLOCK * rows);
    let mut heads = vec![0.0; CANDIDATE_BLOCK * k];
    for block_start in (0..pool.len()).step_by(CANDIDATE_BLOCK) {
        let count = (pool.len() - block_start).min(CANDIDATE_BLOCK);
        let basis = state.basis.get_or_init(|| OrthonormalBasis::new(qr));
        let mut norms_squared = [0.0; CANDIDATE_BLOCK];
        for slot in 0..CANDIDATE_BLOCK {
            let column = &mut block[slot * rows..(slot + 1) * rows];
            if slot < count {
                system.fill_weighted_column(&pool[block_start + slot], column);
                norms_squared[slot] = squared_norm(column);
            } else {
                column.fill(0.0);
            }
        }
        let columns: [&[f64]; CANDIDATE_BLOCK] =
            std::array::from_fn(|slot| &block[slot * rows..(slot + 1) * rows]);
        let residual_dots = dot_four(&basis.residual, columns);
        for (i, q) in basis.columns.chunks_exact(rows.max(1)).enumerate().take(k) {
            let dots = dot_four(q, columns);
            for slot in 0..CANDIDATE_BLOCK {
                heads[slot * k + i] = dots[slot];
            }
        }
        for slot in 0..count {
            let candidate = block_start + slot;
            let norm_squared = norms_squared[slot];
            let head = &mut heads[slot * k..(slot + 1) * k];
            let orthogonal_squared = norm_squared - squared_norm(head);
            let (tz, tt) = if orthogonal_squared > EXACT_PATH_RATIO * norm_squared {
                (residual_dots[slot], orthogonal_squared)
            } else {
                exact_column.copy_from_slice(columns[slot]);
                qr.apply_transpose(exact_column);
                head.copy_from_slice(&exact_column[..k]);
                dot_and_squared_norm(&exact_column[k..], z_tail)
            };
            let add_gain = projection_gain(tz, tt, norm_squared, tolerance);
            add.push((current - add_gain).max(0.0));
            for (term, position) in state.positions.iter().enumerate() {
                let predicted = match *position {
                    None => current - add_gain,
                    Some(p) => {
                        let freed = deletions.freed_component(p, head);
                        let freed_rhs = deletions.freed_rhs[p];
                        let gain = projection_gain(
                            freed * freed_rhs + tz,
                            freed * freed + tt,
                            norm_squared,
                            tolerance,
                        );
                        current + freed_rhs * freed_rhs - gain
                    }
                };
                replace[term * pool.len() + candidate] = predicted.max(0.0);
            }
        }
    }
    SystemScores {
        current,
        drop,
        add,
        replace,
    }
}
