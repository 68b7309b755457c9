//! One monomial v(u) = Π_j u_j^{l_j} of the four polynomial inputs
//! u = (x_p, y_p, r_p, 1 − r_p) (dimensionless, scaled to about [−1, 1]).

use serde::{Deserialize, Serialize};
use std::cmp::Ordering;
use std::fmt;

/// Number of polynomial inputs: (x_p, y_p, r_p, 1 − r_p).
pub const INPUT_COUNT: usize = 4;

/// A monomial Π_j u_j^(l_j) of the four inputs, l = `exponents`.
///
/// Monomials are ordered graded-lexicographically: first by total degree, then by the
/// exponent array compared lexicographically. The solver keeps every monomial set sorted
/// in this order, so a set has one canonical column order whatever path produced it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Monomial {
    /// Exponent of each input, in the order (x_p, y_p, r_p, 1 − r_p).
    pub exponents: [u8; INPUT_COUNT],
}

impl Monomial {
    /// The constant monomial 1.
    pub const CONSTANT: Monomial = Monomial {
        exponents: [0; INPUT_COUNT],
    };

    /// The monomial with the given exponents.
    pub const fn new(exponents: [u8; INPUT_COUNT]) -> Monomial {
        Monomial { exponents }
    }

    /// The pure power u_variable^exponent.
    pub fn pure_power(variable: usize, exponent: u8) -> Monomial {
        let mut exponents = [0; INPUT_COUNT];
        exponents[variable] = exponent;
        Monomial { exponents }
    }

    /// Total degree Σ_j l_j.
    pub fn degree(&self) -> u32 {
        self.exponents.iter().map(|&e| u32::from(e)).sum()
    }

    /// Largest single exponent.
    pub fn max_exponent(&self) -> u8 {
        self.exponents.iter().copied().max().unwrap_or(0)
    }

    /// The variable of a pure power u_j^e with e ≥ 1, or None for the constant and for
    /// mixed monomials.
    pub fn pure_power_variable(&self) -> Option<usize> {
        let mut found = None;
        for (variable, &exponent) in self.exponents.iter().enumerate() {
            if exponent > 0 {
                if found.is_some() {
                    return None;
                }
                found = Some(variable);
            }
        }
        found
    }

    /// The monomial with `delta` added to each exponent, or None when an exponent would
    /// leave 0..=max_exponent.
    pub fn offset(&self, delta: [i8; INPUT_COUNT], max_exponent: u8) -> Option<Monomial> {
        let mut exponents = [0u8; INPUT_COUNT];
        for j in 0..INPUT_COUNT {
            let value = i16::from(self.exponents[j]) + i16::from(delta[j]);
            if value < 0 || value > i16::from(max_exponent) {
                return None;
            }
            exponents[j] = value as u8;
        }
        Some(Monomial { exponents })
    }

    /// Value at one input point, by repeated multiplication (the same products as the
    /// solver's power tables, so the two agree bit for bit).
    pub fn evaluate(&self, inputs: &[f64; INPUT_COUNT]) -> f64 {
        let mut value = 1.0;
        for (j, &exponent) in self.exponents.iter().enumerate() {
            value *= repeated_power(inputs[j], exponent);
        }
        value
    }
}

/// u^e by e − 1 multiplications (u^0 = 1), matching the power table recurrence
/// p_e = p_{e−1} · u.
pub(crate) fn repeated_power(value: f64, exponent: u8) -> f64 {
    let mut power = 1.0;
    for _ in 0..exponent {
        power *= value;
    }
    power
}

impl Ord for Monomial {
    fn cmp(&self, other: &Self) -> Ordering {
        self.degree()
            .cmp(&other.degree())
            .then_with(|| self.exponents.cmp(&other.exponents))
    }
}

impl PartialOrd for Monomial {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl fmt::Display for Monomial {
    /// Writes e.g. `1`, `u0`, `u0^3*u2`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.degree() == 0 {
            return write!(f, "1");
        }
        let mut first = true;
        for (variable, &exponent) in self.exponents.iter().enumerate() {
            if exponent == 0 {
                continue;
            }
            if !first {
                write!(f, "*")?;
            }
            first = false;
            if exponent == 1 {
                write!(f, "u{variable}")?;
            } else {
                write!(f, "u{variable}^{exponent}")?;
            }
        }
        Ok(())
    }
}

/// Value of the polynomial Σ_k c_k v_k(u) at one input point, summed in term order.
pub fn evaluate_polynomial(
    monomials: &[Monomial],
    coefficients: &[f64],
    inputs: &[f64; INPUT_COUNT],
) -> f64 {
    monomials
        .iter()
        .zip(coefficients)
        .map(|(monomial, coefficient)| coefficient * monomial.evaluate(inputs))
        .fold(0.0, |sum, term| sum + term)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_order(smaller: [u8; 4], larger: [u8; 4]) {
        assert!(
            Monomial::new(smaller) < Monomial::new(larger),
            "{smaller:?} should sort before {larger:?}"
        );
    }

    #[test]
    fn graded_lexicographic_order() {
        check_order([0, 0, 0, 0], [0, 0, 0, 1]);
        check_order([0, 0, 0, 1], [1, 0, 0, 0]);
        check_order([5, 0, 0, 0], [0, 0, 0, 6]);
        check_order([0, 1, 1, 0], [0, 2, 0, 0]);
        check_order([1, 0, 0, 1], [1, 0, 1, 0]);
    }

    fn check_display(exponents: [u8; 4], expected: &str) {
        assert_eq!(Monomial::new(exponents).to_string(), expected);
    }

    #[test]
    fn display() {
        check_display([0, 0, 0, 0], "1");
        check_display([1, 0, 0, 0], "u0");
        check_display([3, 0, 1, 0], "u0^3*u2");
        check_display([0, 2, 0, 5], "u1^2*u3^5");
    }

    #[test]
    fn offset_respects_bounds() {
        let m = Monomial::new([1, 0, 5, 2]);
        assert_eq!(m.offset([1, 0, 0, 0], 5), Some(Monomial::new([2, 0, 5, 2])));
        assert_eq!(m.offset([0, -1, 0, 0], 5), None);
        assert_eq!(m.offset([0, 0, 1, 0], 5), None);
        assert_eq!(m.offset([-1, 0, -5, -2], 5), Some(Monomial::CONSTANT));
    }

    #[test]
    fn pure_power_variable() {
        assert_eq!(Monomial::CONSTANT.pure_power_variable(), None);
        assert_eq!(Monomial::new([0, 0, 3, 0]).pure_power_variable(), Some(2));
        assert_eq!(Monomial::new([1, 0, 3, 0]).pure_power_variable(), None);
    }

    #[test]
    fn evaluation_matches_powi() {
        let u = [0.7, -0.3, 0.9, 0.1];
        let m = Monomial::new([3, 1, 0, 4]);
        let expected = 0.7f64.powi(3) * -0.3 * 0.1f64.powi(4);
        let value = m.evaluate(&u);
        assert!(
            (value - expected).abs() <= 1e-15 * expected.abs(),
            "{value} vs {expected}"
        );
        let poly = evaluate_polynomial(&[Monomial::CONSTANT, m], &[2.0, 3.0], &u);
        assert!((poly - (2.0 + 3.0 * expected)).abs() < 1e-15);
    }
}
