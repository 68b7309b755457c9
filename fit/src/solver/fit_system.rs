//! One polynomial system θ (one incidence-angle zone × wavelength of one ghost output):
//! its samples' inputs, targets and weights.

use super::monomial::INPUT_COUNT;
use super::solver_error::FitSystemError;

/// The samples of one system θ.
///
/// `inputs[r]` = u(r) = (x_p, y_p, r_p, 1 − r_p), dimensionless, scaled to about [−1, 1];
/// `targets[r]` = y(r) in the output's own unit (e.g. mm for sensor positions);
/// `weights[r]` = w(r) ≥ 0. Samples with w = 0 take no part in the fit, and the sample
/// count |θ| of the objective counts only samples with w > 0.
#[derive(Clone, Debug, PartialEq)]
pub struct FitSystem {
    pub inputs: Vec<[f64; INPUT_COUNT]>,
    pub targets: Vec<f64>,
    pub weights: Vec<f64>,
}

impl FitSystem {
    /// A validated system.
    pub fn new(
        inputs: Vec<[f64; INPUT_COUNT]>,
        targets: Vec<f64>,
        weights: Vec<f64>,
    ) -> Result<FitSystem, FitSystemError> {
        let system = FitSystem {
            inputs,
            targets,
            weights,
        };
        system.validate()?;
        Ok(system)
    }

    /// A validated system with every weight 1.
    pub fn unweighted(
        inputs: Vec<[f64; INPUT_COUNT]>,
        targets: Vec<f64>,
    ) -> Result<FitSystem, FitSystemError> {
        let weights = vec![1.0; inputs.len()];
        FitSystem::new(inputs, targets, weights)
    }

    /// Number of samples, including those with w = 0.
    pub fn sample_count(&self) -> usize {
        self.inputs.len()
    }

    /// Number of samples with w > 0 (|θ| in the objective).
    pub fn effective_sample_count(&self) -> usize {
        self.weights.iter().filter(|&&w| w > 0.0).count()
    }

    /// Checks lengths, finiteness and the sign of the weights.
    pub fn validate(&self) -> Result<(), FitSystemError> {
        check_lengths(self.inputs.len(), &self.targets, &self.weights)?;
        for (sample, input) in self.inputs.iter().enumerate() {
            if let Some(j) = input.iter().position(|v| !v.is_finite()) {
                return Err(FitSystemError::NonFiniteInput {
                    sample,
                    input: j,
                    value: input[j],
                });
            }
        }
        check_targets_and_weights(&self.targets, &self.weights)
    }
}

/// One target and one weight for each of the `expected` samples.
pub(crate) fn check_lengths(
    expected: usize,
    targets: &[f64],
    weights: &[f64],
) -> Result<(), FitSystemError> {
    for (field, found) in [("targets", targets.len()), ("weights", weights.len())] {
        if found != expected {
            return Err(FitSystemError::LengthMismatch {
                field,
                expected,
                found,
            });
        }
    }
    Ok(())
}

/// The first non-finite target, then the first weight that is not finite and ≥ 0, as an
/// error naming its sample.
pub(crate) fn check_targets_and_weights(
    targets: &[f64],
    weights: &[f64],
) -> Result<(), FitSystemError> {
    if let Some(sample) = targets.iter().position(|v| !v.is_finite()) {
        return Err(FitSystemError::NonFiniteTarget {
            sample,
            value: targets[sample],
        });
    }
    if let Some(sample) = weights.iter().position(|&w| !(w.is_finite() && w >= 0.0)) {
        return Err(FitSystemError::InvalidWeight {
            sample,
            value: weights[sample],
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_invalid(
        inputs: Vec<[f64; 4]>,
        targets: Vec<f64>,
        weights: Vec<f64>,
        expected: FitSystemError,
    ) {
        let error = FitSystem::new(inputs, targets, weights).unwrap_err();
        // NaN never compares equal, so compare the rendered message as well as the variant.
        assert_eq!(error.to_string(), expected.to_string());
        assert_eq!(
            std::mem::discriminant(&error),
            std::mem::discriminant(&expected)
        );
    }

    #[test]
    fn validation_names_field_sample_and_value() {
        let ok = vec![[0.0; 4], [0.5; 4]];
        check_invalid(
            ok.clone(),
            vec![1.0],
            vec![1.0, 1.0],
            FitSystemError::LengthMismatch {
                field: "targets",
                expected: 2,
                found: 1,
            },
        );
        check_invalid(
            ok.clone(),
            vec![1.0, 2.0],
            vec![1.0, 1.0, 1.0],
            FitSystemError::LengthMismatch {
                field: "weights",
                expected: 2,
                found: 3,
            },
        );
        check_invalid(
            vec![[0.0; 4], [0.5, 0.5, f64::NAN, 0.5]],
            vec![1.0, 2.0],
            vec![1.0, 1.0],
            FitSystemError::NonFiniteInput {
                sample: 1,
                input: 2,
                value: f64::NAN,
            },
        );
        check_invalid(
            ok.clone(),
            vec![f64::INFINITY, 2.0],
            vec![1.0, 1.0],
            FitSystemError::NonFiniteTarget {
                sample: 0,
                value: f64::INFINITY,
            },
        );
        check_invalid(
            ok.clone(),
            vec![1.0, 2.0],
            vec![1.0, -0.5],
            FitSystemError::InvalidWeight {
                sample: 1,
                value: -0.5,
            },
        );
        check_invalid(
            ok,
            vec![1.0, 2.0],
            vec![f64::NAN, 1.0],
            FitSystemError::InvalidWeight {
                sample: 0,
                value: f64::NAN,
            },
        );
    }

    #[test]
    fn counts() {
        let system = FitSystem::new(vec![[0.0; 4]; 3], vec![0.0; 3], vec![1.0, 0.0, 2.0]).unwrap();
        assert_eq!(system.sample_count(), 3);
        assert_eq!(system.effective_sample_count(), 2);
        let unweighted = FitSystem::unweighted(vec![[0.0; 4]; 2], vec![1.0, 2.0]).unwrap();
        assert_eq!(unweighted.weights, vec![1.0, 1.0]);
    }
}
