//! Error statistics of one output over a set of held-out rays: RMSE, 99th percentile and
//! maximum of the absolute error, in the output's units.

use serde::Serialize;

/// RMSE, p99 and max of absolute errors, and how many samples they cover. All zero (with
/// `samples = 0`) when there were no samples.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct OutputErrorStatistics {
    /// Root mean square of the errors.
    pub rmse: f64,
    /// 99th percentile (nearest rank) of the absolute errors.
    pub p99: f64,
    /// Largest absolute error.
    pub max: f64,
    /// Number of errors.
    pub samples: usize,
}

impl OutputErrorStatistics {
    /// The statistics of `errors` (absolute values are taken; non-finite errors count as
    /// infinite, so that they show as `max = inf` instead of vanishing).
    pub fn of(errors: &[f64]) -> OutputErrorStatistics {
        if errors.is_empty() {
            return OutputErrorStatistics::default();
        }
        let mut sorted: Vec<f64> = errors
            .iter()
            .map(|e| {
                if e.is_finite() {
                    e.abs()
                } else {
                    f64::INFINITY
                }
            })
            .collect();
        sorted.sort_by(f64::total_cmp);
        let sum_of_squares: f64 = sorted.iter().map(|e| e * e).sum();
        let rank = ((0.99 * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
        OutputErrorStatistics {
            rmse: (sum_of_squares / sorted.len() as f64).sqrt(),
            p99: sorted[rank - 1],
            max: sorted[sorted.len() - 1],
            samples: sorted.len(),
        }
    }

    /// The same statistics with every error scaled by `factor` (unit change).
    pub fn scaled(&self, factor: f64) -> OutputErrorStatistics {
        OutputErrorStatistics {
            rmse: self.rmse * factor,
            p99: self.p99 * factor,
            max: self.max * factor,
            samples: self.samples,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_match_hand_computed_values() {
        let errors: Vec<f64> = (1..=100).map(|i| -(i as f64)).collect();
        let s = OutputErrorStatistics::of(&errors);
        assert_eq!(s.samples, 100);
        assert_eq!(s.max, 100.0);
        assert_eq!(s.p99, 99.0);
        let mean_square = (1..=100).map(|i| (i * i) as f64).sum::<f64>() / 100.0;
        assert!((s.rmse - mean_square.sqrt()).abs() < 1e-12);
        assert_eq!(s.scaled(0.5).max, 50.0);
        assert_eq!(OutputErrorStatistics::of(&[]).samples, 0);
        assert_eq!(
            OutputErrorStatistics::of(&[1.0, f64::NAN]).max,
            f64::INFINITY
        );
    }
}
