//! Choosing sets of four reference foods and measuring their conditioning.

use crate::barycentric::reference_condition;
use crate::locate::VisibleKnownFood;

/// Most candidates a full search looks at; more are thinned by
/// [`spread_candidates`] (C(12, 4) = 495 sets).
pub const MAX_SEARCH_CANDIDATES: usize = 12;

/// Calls `visit` on each `k`-combination of `0..n` in lexicographic order
/// until it returns `true`; returns whether it did.
pub fn for_each_combination(n: usize, k: usize, mut visit: impl FnMut(&[usize]) -> bool) -> bool {
    if k > n {
        return false;
    }
    let mut indices: Vec<usize> = (0..k).collect();
    loop {
        if visit(&indices) {
            return true;
        }
        // The rightmost index that can still move right.
        let mut i = k;
        while i > 0 && indices[i - 1] == n - k + i - 1 {
            i -= 1;
        }
        if i == 0 {
            return false;
        }
        indices[i - 1] += 1;
        for j in i..k {
            indices[j] = indices[j - 1] + 1;
        }
    }
}

/// Condition number of the barycentric system of four visible foods.
pub fn set_condition(visible: &[VisibleKnownFood], set: &[usize; 4]) -> f64 {
    reference_condition(&set.map(|i| visible[i].local))
}

/// The best-conditioned set of four that contains all of `required` and is
/// completed from `pool` (ties go to the earlier set in lexicographic order).
pub fn best_completion(
    visible: &[VisibleKnownFood],
    required: &[usize],
    pool: &[usize],
) -> Option<([usize; 4], f64)> {
    let missing = 4usize.checked_sub(required.len())?;
    let mut best: Option<([usize; 4], f64)> = None;
    for_each_combination(pool.len(), missing, |chosen| {
        let mut set = [0usize; 4];
        set[..required.len()].copy_from_slice(required);
        for (slot, &c) in chosen.iter().enumerate() {
            set[required.len() + slot] = pool[c];
        }
        let condition = set_condition(visible, &set);
        if best.is_none_or(|(_, c)| condition < c) {
            best = Some((set, condition));
        }
        false
    });
    best
}

/// The best-conditioned set of four from `pool`.
pub fn best_conditioned(visible: &[VisibleKnownFood], pool: &[usize]) -> Option<([usize; 4], f64)> {
    best_completion(visible, &[], pool)
}

/// At most `limit` indices of `pool`, well spread in space (farthest-point
/// sampling starting from the food farthest from the pool's centroid). The
/// result keeps `pool`'s order, so the choice is deterministic.
pub fn spread_candidates(visible: &[VisibleKnownFood], pool: &[usize], limit: usize) -> Vec<usize> {
    if pool.len() <= limit {
        return pool.to_vec();
    }
    let centroid = pool
        .iter()
        .map(|&i| visible[i].local)
        .sum::<crate::geometry::Vec3>()
        / pool.len() as f64;
    let mut chosen = vec![false; pool.len()];
    let mut distance: Vec<f64> = pool
        .iter()
        .map(|&i| (visible[i].local - centroid).norm())
        .collect();
    for _ in 0..limit {
        let (next, _) = distance
            .iter()
            .enumerate()
            .filter(|(k, _)| !chosen[*k])
            .fold((usize::MAX, f64::NEG_INFINITY), |best, (k, &d)| {
                if d > best.1 {
                    (k, d)
                } else {
                    best
                }
            });
        chosen[next] = true;
        for (k, &i) in pool.iter().enumerate() {
            let d = (visible[i].local - visible[pool[next]].local).norm();
            if d < distance[k] || k == next {
                distance[k] = if k == next { 0.0 } else { d };
            }
        }
    }
    pool.iter()
        .zip(&chosen)
        .filter(|(_, &c)| c)
        .map(|(&i, _)| i)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn combinations_are_complete_and_lexicographic() {
        for (n, k, count) in [
            (4usize, 4usize, 1usize),
            (5, 2, 10),
            (6, 3, 20),
            (12, 4, 495),
            (3, 4, 0),
            (5, 0, 1),
        ] {
            let mut seen: Vec<Vec<usize>> = Vec::new();
            for_each_combination(n, k, |c| {
                seen.push(c.to_vec());
                false
            });
            assert_eq!(seen.len(), count, "n={n} k={k}");
            assert!(seen.windows(2).all(|w| w[0] < w[1]), "n={n} k={k}");
            assert!(seen
                .iter()
                .all(|c| c.windows(2).all(|p| p[0] < p[1]) && c.iter().all(|&i| i < n)));
        }
    }
}
