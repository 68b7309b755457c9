//! Parity restriction on the exponent of the first input x_p.
//!
//! The lens is symmetric about the y–z plane at azimuth 0, so sensor x is odd in x_p and
//! sensor y is even in x_p. r_p and 1 − r_p are even in x_p, so only the exponent of
//! u_0 = x_p decides a monomial's parity.

use super::monomial::Monomial;
use serde::{Deserialize, Serialize};

/// Required parity of the exponent of the first input u_0 = x_p.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Parity {
    /// Only monomials with an odd exponent of u_0 (the polynomial is odd in x_p).
    Odd,
    /// Only monomials with an even exponent of u_0 (the polynomial is even in x_p).
    Even,
}

impl Parity {
    /// Whether `monomial` has this parity in u_0.
    pub fn admits(self, monomial: &Monomial) -> bool {
        let odd = monomial.exponents[0] % 2 == 1;
        match self {
            Parity::Odd => odd,
            Parity::Even => !odd,
        }
    }
}

/// Whether `monomial` passes an optional parity restriction.
pub(crate) fn parity_admits(parity: Option<Parity>, monomial: &Monomial) -> bool {
    parity.is_none_or(|p| p.admits(monomial))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parity_looks_only_at_first_exponent() {
        let cases = [
            ([1, 0, 0, 0], Parity::Odd, true),
            ([3, 2, 1, 1], Parity::Odd, true),
            ([0, 1, 0, 0], Parity::Odd, false),
            ([2, 1, 1, 0], Parity::Odd, false),
            ([0, 1, 3, 0], Parity::Even, true),
            ([1, 0, 0, 0], Parity::Even, false),
        ];
        for (exponents, parity, expected) in cases {
            assert_eq!(
                parity.admits(&Monomial::new(exponents)),
                expected,
                "{exponents:?} {parity:?}"
            );
        }
        assert!(parity_admits(None, &Monomial::new([1, 0, 0, 0])));
    }
}
