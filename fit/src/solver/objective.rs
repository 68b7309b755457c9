//! The fitting objective of Bodonyi, Csoba & Kunkli (2025):
//! ω(θ) = Σ_r w(r) (ŷ(r) − y(r))² / |θ| per system and Ω(Θ) = Σ_θ ω(θ)² / |Θ|.
//!
//! |θ| counts the samples with w > 0 (samples with w = 0 take no part at all); an empty
//! system has ω = 0. Ω sums the systems sequentially in index order, so its value does not
//! depend on the thread count.

/// ω(θ) from the weighted residual sum of squares and the count of samples with w > 0.
pub(crate) fn system_omega(weighted_rss: f64, effective_samples: usize) -> f64 {
    if effective_samples == 0 {
        0.0
    } else {
        weighted_rss / effective_samples as f64
    }
}

/// Ω = Σ_θ ω(θ)² / |Θ|, summed in system order (0 for no systems).
pub(crate) fn total_omega(system_omegas: impl IntoIterator<Item = f64>) -> f64 {
    let mut sum = 0.0;
    let mut count = 0usize;
    for omega in system_omegas {
        sum += omega * omega;
        count += 1;
    }
    if count == 0 {
        0.0
    } else {
        sum / count as f64
    }
}

/// Weighted RMSE √ω(θ) of one system.
pub(crate) fn weighted_rmse(system_omega: f64) -> f64 {
    system_omega.sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn objective_values() {
        assert_eq!(system_omega(6.0, 3), 2.0);
        assert_eq!(system_omega(6.0, 0), 0.0);
        assert_eq!(total_omega([2.0, 4.0]), (4.0 + 16.0) / 2.0);
        assert_eq!(total_omega(std::iter::empty()), 0.0);
        assert_eq!(weighted_rmse(0.25), 0.5);
    }
}
