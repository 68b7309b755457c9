//! Validity agreement between the runtime's prediction and the exact tracer. The runtime
//! draws a ray when [`predicted_valid`] (the runtime's own rule: predicted ρ ≤ 1, stop
//! position inside the unit disk, τ > 0); the tracer's ray is valid when it reached the
//! sensor without a clip, miss or total internal reflection.

use serde::Serialize;

pub use flarefit_runtime::ghost_culling::predicted_valid;

/// Counts of the four (predicted, traced) combinations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct ValidityCounts {
    /// Predicted valid, traced valid.
    pub both_valid: usize,
    /// Predicted valid, the tracer clips (or misses, or reflects totally).
    pub predicted_valid_traced_clipped: usize,
    /// Predicted invalid, the tracer reaches the sensor.
    pub predicted_invalid_traced_valid: usize,
    /// Both invalid.
    pub both_invalid: usize,
}

impl ValidityCounts {
    /// Adds one ray.
    pub fn add(&mut self, predicted: bool, traced: bool) {
        match (predicted, traced) {
            (true, true) => self.both_valid += 1,
            (true, false) => self.predicted_valid_traced_clipped += 1,
            (false, true) => self.predicted_invalid_traced_valid += 1,
            (false, false) => self.both_invalid += 1,
        }
    }

    /// Adds every count of `other`.
    pub fn merge(&mut self, other: &ValidityCounts) {
        self.both_valid += other.both_valid;
        self.predicted_valid_traced_clipped += other.predicted_valid_traced_clipped;
        self.predicted_invalid_traced_valid += other.predicted_invalid_traced_valid;
        self.both_invalid += other.both_invalid;
    }

    /// Of the rays predicted valid, the fraction the tracer clips (0 when none).
    pub fn predicted_valid_traced_clipped_rate(&self) -> f64 {
        rate(
            self.predicted_valid_traced_clipped,
            self.both_valid + self.predicted_valid_traced_clipped,
        )
    }

    /// Of the rays predicted invalid, the fraction the tracer lets through (0 when none).
    pub fn predicted_invalid_traced_valid_rate(&self) -> f64 {
        rate(
            self.predicted_invalid_traced_valid,
            self.both_invalid + self.predicted_invalid_traced_valid,
        )
    }
}

fn rate(count: usize, total: usize) -> f64 {
    if total == 0 {
        0.0
    } else {
        count as f64 / total as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rates_are_conditional_on_the_prediction() {
        let mut counts = ValidityCounts::default();
        for _ in 0..6 {
            counts.add(true, true);
        }
        for _ in 0..2 {
            counts.add(true, false);
        }
        counts.add(false, true);
        for _ in 0..3 {
            counts.add(false, false);
        }
        assert_eq!(counts.predicted_valid_traced_clipped_rate(), 0.25);
        assert_eq!(counts.predicted_invalid_traced_valid_rate(), 0.25);
        assert!(predicted_valid(&[
            0.6, 0.8, 0.0, 0.0, 1e-4, 1.0, 0.3, 0.9, 0.0
        ]));
        assert!(!predicted_valid(&[
            0.6, 0.81, 0.0, 0.0, 1e-4, 0.5, 0.5, 0.5, 0.0
        ]));
        assert!(!predicted_valid(&[
            0.0, 0.0, 0.0, 0.0, 1e-4, 1.0001, 0.0, 0.0, 0.0
        ]));
        // Any squared rim ratio above 1 clips the ray; one fitted below 0 passes.
        assert!(predicted_valid(&[
            0.0, 0.0, 0.0, 0.0, 1e-4, -0.01, 0.2, 0.0, 0.0
        ]));
        assert!(!predicted_valid(&[
            0.0, 0.0, 0.0, 0.0, 1e-4, 0.2, 1.0001, 0.0, 0.0
        ]));
        assert!(!predicted_valid(&[
            0.0, 0.0, 0.0, 0.0, 1e-4, 0.2, 0.3, 1.2, 0.0
        ]));
        assert!(!predicted_valid(&[
            0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 0.0
        ]));
        assert_eq!(
            ValidityCounts::default().predicted_invalid_traced_valid_rate(),
            0.0
        );
    }
}
