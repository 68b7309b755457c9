//! Bytes per ghost: only coefficients grow with zones × wavelengths × terms, at 4 bytes each.

use super::test_tables::{ghost, header, reference_table};
use super::*;

fn ghost_bytes(table: &CoefficientTable) -> usize {
    table.ghosts[0].byte_size().unwrap()
}

#[test]
fn one_more_term_costs_one_f32_per_zone_and_wavelength_and_one_index() {
    let base = reference_table([5, 5, 5, 5, 4, 3, 2, 1, 1]);
    let longer = reference_table([5, 5, 5, 5, 5, 3, 2, 1, 1]);
    let zones_times_wavelengths = 241 * 3;
    assert_eq!(
        ghost_bytes(&longer) - ghost_bytes(&base),
        zones_times_wavelengths * 4 + 2
    );
}

#[test]
fn a_new_monomial_costs_its_four_exponents_once() {
    let base = reference_table([5, 4, 4, 4, 4, 4, 4, 4, 4]);
    let with_new_monomial = reference_table([6, 4, 4, 4, 4, 4, 4, 4, 4]);
    assert_eq!(
        ghost_bytes(&with_new_monomial) - ghost_bytes(&base),
        241 * 3 * 4 + 2 + 4
    );
}

#[test]
fn one_more_zone_costs_its_coefficients_and_forty_two_bytes() {
    let wavelengths = [450.0, 550.0, 650.0];
    let terms = [5; OUTPUT_COUNT];
    // Zone flags cycle with the zone index; zone 5 of 6 (index 5 % 5 = 0) is `Ok`, a 4-byte tag.
    let five_zones = header(5, &wavelengths);
    let six_zones = header(6, &wavelengths);
    let difference = ghost(&six_zones, [9, 3], terms).byte_size().unwrap()
        - ghost(&five_zones, [9, 3], terms).byte_size().unwrap();
    // Domain 4 × f32, 16-bit RMSE per output, flag, 16-bit condition and valid fraction.
    let per_zone_fields = 16 + OUTPUT_COUNT * 2 + 4 + 2 + 2;
    assert_eq!(difference, 3 * 5 * OUTPUT_COUNT * 4 + per_zone_fields);
}

#[test]
fn reference_defaults_bytes_per_ghost() {
    let coefficient_bytes = |terms: usize| 241 * 3 * terms * 4;
    for terms_per_output in [
        [5, 5, 5, 5, 5, 5, 5, 5, 5],
        [5, 5, 5, 5, 3, 3, 3, 3, 3],
        [4, 4, 4, 4, 4, 4, 4, 4, 4],
        [3, 3, 3, 3, 3, 3, 3, 3, 3],
    ] {
        let table = reference_table(terms_per_output);
        let terms: usize = terms_per_output.iter().sum();
        let bytes = ghost_bytes(&table);
        let overhead = bytes - coefficient_bytes(terms);
        eprintln!(
            "241 zones × 3 wavelengths, terms per output {terms_per_output:?}: {bytes} bytes per ghost \
             ({} coefficient bytes + {overhead} other), table file {} bytes",
            coefficient_bytes(terms),
            table.byte_size().unwrap()
        );
        // Everything but the coefficients: per zone its domain (16 bytes), one 16-bit RMSE
        // per output, 16-bit condition and valid fraction and a flag (at most 12 bytes), plus
        // a fixed part.
        let per_zone = 16 + 2 * OUTPUT_COUNT + 16;
        assert!(overhead <= 241 * per_zone + 200, "{overhead}");
    }
}
