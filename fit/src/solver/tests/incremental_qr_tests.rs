//! The incremental Householder QR against nalgebra's from-scratch QR and SVD solutions.

use super::synthetic::Random;
use crate::solver::incremental_qr::{AppendOutcome, IncrementalQr};
use nalgebra::{DMatrix, DVector};

/// A rows × columns matrix with entries of very different column scales, and a rhs.
fn random_problem(seed: u64, rows: usize, columns: usize) -> (DMatrix<f64>, DVector<f64>) {
    let mut random = Random::new(seed);
    let matrix = DMatrix::from_fn(rows, columns, |_, j| {
        random.uniform(-1.0, 1.0) * 10f64.powi((j % 3) as i32 - 1)
    });
    let rhs = DVector::from_fn(rows, |_, _| random.normal());
    (matrix, rhs)
}

fn max_abs(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(0.0, |m, v| m.max(v.abs()))
}

/// Appends columns one at a time; after each, the solution and residual must match an SVD
/// solve of the leading columns, and R must match a from-scratch QR up to row signs.
fn check_incremental_against_scratch(seed: u64, rows: usize, columns: usize) {
    let (matrix, rhs) = random_problem(seed, rows, columns);
    let mut qr = IncrementalQr::new(rhs.as_slice(), columns);
    for k in 1..=columns {
        let mut column: Vec<f64> = matrix.column(k - 1).iter().copied().collect();
        assert_eq!(qr.append(&mut column, 0.0), AppendOutcome::Appended);
        assert_eq!(qr.rank(), k);

        let leading = matrix.columns(0, k).into_owned();
        let svd = leading.clone().svd(true, true);
        let reference = svd.solve(&rhs, 0.0).unwrap();
        let solution = qr.solve();
        let scale = max_abs(reference.iter().copied());
        for (x, r) in solution.iter().zip(reference.iter()) {
            assert!(
                (x - r).abs() <= 1e-12 * scale,
                "seed {seed} k {k}: {x} vs {r}"
            );
        }
        let residual = &rhs - &leading * &reference;
        let rss = residual.norm_squared();
        assert!(
            (qr.residual_sum_of_squares() - rss).abs() <= 1e-12 * rss + 1e-24 * rhs.norm_squared(),
            "seed {seed} k {k}: rss {} vs {rss}",
            qr.residual_sum_of_squares()
        );

        let scratch_r = leading.clone().qr().r();
        for i in 0..k {
            let sign = (qr.r(i, i) / scratch_r[(i, i)]).signum();
            for j in 0..k {
                let column_norm = leading.column(j).norm();
                let difference = (qr.r(i, j) - sign * scratch_r[(i, j)]).abs();
                assert!(
                    difference <= 1e-12 * column_norm,
                    "seed {seed} k {k}: R[{i},{j}]"
                );
            }
        }
    }
}

#[test]
fn incremental_qr_matches_from_scratch_qr_and_svd() {
    for (seed, rows, columns) in [(1, 40, 5), (2, 200, 8), (3, 9, 9), (4, 1000, 12)] {
        check_incremental_against_scratch(seed, rows, columns);
    }
}

#[test]
fn apply_transpose_is_orthogonal_and_reproduces_r() {
    let (matrix, rhs) = random_problem(7, 50, 4);
    let mut qr = IncrementalQr::new(rhs.as_slice(), 4);
    for j in 0..4 {
        let mut column: Vec<f64> = matrix.column(j).iter().copied().collect();
        qr.append(&mut column, 0.0);
    }
    // Qᵀ of an original column is that column of R, with zeros below.
    for j in 0..4 {
        let mut column: Vec<f64> = matrix.column(j).iter().copied().collect();
        let norm = column.iter().map(|v| v * v).sum::<f64>().sqrt();
        qr.apply_transpose(&mut column);
        for (i, value) in column.iter().enumerate() {
            let expected = if i < 4 { qr.r(i, j) } else { 0.0 };
            assert!(
                (value - expected).abs() <= 1e-13 * norm,
                "column {j} row {i}"
            );
        }
        let transformed_norm = column.iter().map(|v| v * v).sum::<f64>().sqrt();
        assert!((transformed_norm - norm).abs() <= 1e-13 * norm);
    }
    let rhs_norm = rhs.norm_squared();
    let transformed = qr.transformed_rhs().iter().map(|v| v * v).sum::<f64>();
    assert!((transformed - rhs_norm).abs() <= 1e-13 * rhs_norm);
}

#[test]
fn dependent_columns_are_refused() {
    let (matrix, rhs) = random_problem(9, 30, 2);
    let mut qr = IncrementalQr::new(rhs.as_slice(), 4);
    for j in 0..2 {
        let mut column: Vec<f64> = matrix.column(j).iter().copied().collect();
        assert_eq!(qr.append(&mut column, 1e-10), AppendOutcome::Appended);
    }
    // A combination of the first two columns, with a perturbation far below the tolerance.
    let mut combination: Vec<f64> = (0..30)
        .map(|i| 2.0 * matrix[(i, 0)] - 3.0 * matrix[(i, 1)] + 1e-14 * (i as f64).sin())
        .collect();
    assert_eq!(qr.append(&mut combination, 1e-10), AppendOutcome::Dependent);
    let mut zero = vec![0.0; 30];
    assert_eq!(qr.append(&mut zero, 0.0), AppendOutcome::Dependent);
    assert_eq!(qr.rank(), 2);
    // With a perturbation well above the tolerance it is accepted.
    let mut perturbed: Vec<f64> = (0..30)
        .map(|i| 2.0 * matrix[(i, 0)] - 3.0 * matrix[(i, 1)] + 1e-6 * (i as f64).sin())
        .collect();
    assert_eq!(qr.append(&mut perturbed, 1e-10), AppendOutcome::Appended);
    // No rows left: a 2-row problem takes at most two columns.
    let mut small = IncrementalQr::new(&[1.0, 2.0], 3);
    for column in [[1.0, 0.0], [1.0, 1.0], [0.3, -0.2]] {
        let mut c = column.to_vec();
        let expected = if small.rank() < 2 {
            AppendOutcome::Appended
        } else {
            AppendOutcome::Dependent
        };
        assert_eq!(small.append(&mut c, 0.0), expected);
    }
    assert_eq!(small.residual_sum_of_squares(), 0.0);
}

#[test]
fn explicit_basis_is_orthonormal_and_reproduces_the_matrix() {
    let (matrix, rhs) = random_problem(10, 60, 5);
    let mut qr = IncrementalQr::new(rhs.as_slice(), 5);
    for j in 0..5 {
        let mut column: Vec<f64> = matrix.column(j).iter().copied().collect();
        qr.append(&mut column, 0.0);
    }
    let basis: Vec<Vec<f64>> = (0..5)
        .map(|i| {
            let mut q = vec![3.0];
            qr.push_basis_column(i, &mut q);
            assert_eq!((q.len(), q[0]), (61, 3.0));
            q.split_off(1)
        })
        .collect();
    for i in 0..5 {
        for j in 0..5 {
            let inner: f64 = basis[i].iter().zip(&basis[j]).map(|(a, b)| a * b).sum();
            let expected = if i == j { 1.0 } else { 0.0 };
            assert!((inner - expected).abs() < 1e-14, "q{i}·q{j} = {inner}");
        }
    }
    // A = Q_k R, and Q (Qᵀ b) = b.
    for j in 0..5 {
        let norm = matrix.column(j).norm();
        for row in 0..60 {
            let value: f64 = (0..=j).map(|i| basis[i][row] * qr.r(i, j)).sum();
            assert!((value - matrix[(row, j)]).abs() <= 1e-14 * norm);
        }
    }
    let mut back = qr.transformed_rhs().to_vec();
    qr.apply(&mut back);
    for (b, r) in back.iter().zip(rhs.iter()) {
        assert!((b - r).abs() <= 1e-14 * rhs.norm());
    }
}

#[test]
fn vectorized_and_portable_reflector_application_agree_bit_for_bit() {
    let (matrix, rhs) = random_problem(11, 203, 6);
    let mut qr = IncrementalQr::new(rhs.as_slice(), 6);
    for j in 0..6 {
        let mut column: Vec<f64> = matrix.column(j).iter().copied().collect();
        qr.append(&mut column, 0.0);
    }
    let probe: Vec<f64> = (0..203).map(|i| (i as f64 * 0.37).sin()).collect();
    let mut dispatched = probe.clone();
    let mut portable = probe.clone();
    qr.apply_transpose(&mut dispatched);
    qr.apply_transpose_portable(&mut portable);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&dispatched), bits(&portable));
}

/// Every bit of a factorization that later solves read.
fn factorization_bits(qr: &IncrementalQr, columns: usize) -> Vec<u64> {
    let mut bits: Vec<u64> = qr.transformed_rhs().iter().map(|x| x.to_bits()).collect();
    for j in 0..columns {
        for i in 0..columns {
            bits.push(qr.r(i, j).to_bits());
        }
    }
    let mut basis = Vec::new();
    for i in 0..qr.rank() {
        qr.push_basis_column(i, &mut basis);
    }
    bits.extend(basis.iter().map(|x| x.to_bits()));
    bits.extend(qr.solve().iter().map(|x| x.to_bits()));
    bits
}

#[test]
fn appending_columns_together_matches_appending_them_one_by_one_bit_for_bit() {
    for (seed, rows, columns, already) in [(5, 61, 9, 0), (6, 40, 7, 2), (7, 9, 13, 1)] {
        let (matrix, rhs) = random_problem(seed, rows, columns);
        let mut data: Vec<f64> = matrix.iter().copied().collect();
        // Column 3 repeats column 1 (refused as dependent); column 5 nearly does.
        for r in 0..rows {
            data[3 * rows + r] = data[rows + r];
            data[5 * rows + r] = data[2 * rows + r] * (1.0 + 1e-13);
        }
        let tolerance = 1e-10;
        let mut one_by_one = IncrementalQr::new(rhs.as_slice(), columns);
        let mut together = IncrementalQr::new(rhs.as_slice(), columns);
        for k in 0..already {
            let mut column = data[k * rows..(k + 1) * rows].to_vec();
            one_by_one.append(&mut column, tolerance);
            let mut column = data[k * rows..(k + 1) * rows].to_vec();
            together.append(&mut column, tolerance);
        }
        let expected: Vec<AppendOutcome> = (already..columns)
            .map(|k| {
                let mut column = data[k * rows..(k + 1) * rows].to_vec();
                one_by_one.append(&mut column, tolerance)
            })
            .collect();
        let mut rest = data[already * rows..].to_vec();
        let outcomes = together.append_columns(&mut rest, columns - already, tolerance);
        assert_eq!(outcomes, expected, "seed {seed}");
        assert!(expected.contains(&AppendOutcome::Dependent), "seed {seed}");
        assert_eq!(together.rank(), one_by_one.rank());
        assert_eq!(
            factorization_bits(&together, columns),
            factorization_bits(&one_by_one, columns),
            "seed {seed}"
        );
    }
    let mut empty = IncrementalQr::new(&[], 3);
    assert_eq!(
        empty.append_columns(&mut [], 3, 0.0),
        vec![AppendOutcome::Dependent; 3]
    );
}
