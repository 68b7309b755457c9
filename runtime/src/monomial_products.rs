//! A ghost's monomials as a list of products of two values, for the fused evaluator
//! ([`crate::fused_grid_evaluation`]): one multiplication per monomial of two or more
//! factors, and none for a monomial that is one power (or 1).
//!
//! The values of one ray are numbered: first the powers, `input · POWER_SLOTS + exponent`
//! (exponent 0 is 1), then each product in list order. A monomial x^i y^j r^k (1 − r)^l is
//! the product of its non-zero powers left to right, inputs in order, as
//! [`crate::monomial_evaluation`] forms it; the partial products it needs on the way are
//! products of the list too, shared by every monomial that starts with them. Every term
//! names the value of its monomial.

use std::collections::HashMap;

use flarefit_schemas::coefficient_table::MAX_MONOMIAL_EXPONENT;

use crate::flare_table::GhostStructure;

/// Power values kept per input: exponents 0 to the format's largest.
pub const POWER_SLOTS: usize = MAX_MONOMIAL_EXPONENT as usize + 1;

/// Values before the first product: every power of the four inputs.
pub const POWER_VALUES: usize = 4 * POWER_SLOTS;

/// The products and term values of one ghost.
#[derive(Debug, Clone, PartialEq)]
pub struct MonomialProducts {
    /// Largest exponent of each input: the powers computed per ray.
    pub max_exponents: [u8; 4],
    /// Product `p` is value `POWER_VALUES + p` = value `factors[p][0]` × value
    /// `factors[p][1]`; both are smaller than `POWER_VALUES + p`.
    pub products: Vec<[u32; 2]>,
    /// The value of each term's monomial, in storage order.
    pub term_values: Vec<u32>,
}

impl MonomialProducts {
    /// The products of `structure`'s monomials.
    pub fn of(structure: &GhostStructure) -> MonomialProducts {
        let mut products: Vec<[u32; 2]> = Vec::new();
        let mut known: HashMap<[u32; 2], u32> = HashMap::new();
        let monomial_values: Vec<u32> = structure
            .monomials
            .iter()
            .map(|exponents| {
                let mut factors = exponents
                    .iter()
                    .enumerate()
                    .filter(|(_, &exponent)| exponent > 0)
                    .map(|(input, &exponent)| (input * POWER_SLOTS + exponent as usize) as u32);
                let Some(first) = factors.next() else {
                    return 0;
                };
                factors.fold(first, |partial, factor| {
                    *known.entry([partial, factor]).or_insert_with(|| {
                        products.push([partial, factor]);
                        (POWER_VALUES + products.len() - 1) as u32
                    })
                })
            })
            .collect();
        let term_values = structure
            .term_monomials
            .iter()
            .map(|&m| monomial_values.get(m as usize).copied().unwrap_or(0))
            .collect();
        MonomialProducts {
            max_exponents: structure.max_exponents,
            products,
            term_values,
        }
    }

    /// Values per ray: the powers and the products.
    pub fn value_count(&self) -> usize {
        POWER_VALUES + self.products.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_tables::ghost_table_with_moving_domains;

    /// Every term's value, computed from the products in f64 with the powers of some
    /// inputs, is its monomial's value, and each product uses values before it.
    #[test]
    fn the_products_give_every_terms_monomial() {
        let ghost = ghost_table_with_moving_domains();
        let structure = GhostStructure::of(&ghost);
        let products = MonomialProducts::of(&structure);
        let inputs = [0.3f64, -0.7, 0.76, 0.24];
        let mut values = vec![0.0f64; products.value_count()];
        for (input, &x) in inputs.iter().enumerate() {
            for exponent in 0..POWER_SLOTS {
                values[input * POWER_SLOTS + exponent] = x.powi(exponent as i32);
            }
        }
        for (p, [a, b]) in products.products.iter().enumerate() {
            assert!((*a as usize) < POWER_VALUES + p && (*b as usize) < POWER_VALUES + p);
            values[POWER_VALUES + p] = values[*a as usize] * values[*b as usize];
        }
        assert_eq!(products.term_values.len(), structure.total_terms());
        for (term, &value) in products.term_values.iter().enumerate() {
            let exponents = structure.monomials[structure.term_monomials[term] as usize];
            let expected: f64 = (0..4)
                .map(|j| inputs[j].powi(exponents[j] as i32))
                .product();
            assert!(
                (values[value as usize] - expected).abs() <= 1e-12,
                "term {term}: {exponents:?}"
            );
        }
        let multiplied = structure
            .monomials
            .iter()
            .filter(|m| m.iter().filter(|&&e| e > 0).count() >= 2)
            .count();
        assert!(products.products.len() >= multiplied);
    }
}
