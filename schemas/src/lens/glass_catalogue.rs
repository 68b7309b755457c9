//! Named optical glasses and the dispersion laws of DESIGN.md.
//!
//! Wavelengths are nanometres at this interface; Sellmeier terms use micrometres inside.
//! Sellmeier coefficients are the manufacturers' published values (SCHOTT optical glass
//! data sheets; Malitson 1965 for fused silica).

use super::lens_file::SellmeierTerms;

/// Helium d line, nm: the wavelength of n_d.
pub const WAVELENGTH_D_NM: f64 = 587.56;
/// Hydrogen F line, nm.
pub const WAVELENGTH_F_NM: f64 = 486.13;
/// Hydrogen C line, nm.
pub const WAVELENGTH_C_NM: f64 = 656.27;

/// A catalogue glass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CatalogueGlass {
    /// Name as written in lens files (matched case-insensitively).
    pub name: &'static str,
    /// Sellmeier terms.
    pub sellmeier: SellmeierTerms,
}

/// The glasses a lens file may name with `glass = "..."`.
pub const GLASS_CATALOGUE: &[CatalogueGlass] = &[
    CatalogueGlass {
        name: "N-BK7",
        sellmeier: SellmeierTerms {
            b: [1.03961212, 0.231792344, 1.01046945],
            c_um2: [0.00600069867, 0.0200179144, 103.560653],
        },
    },
    CatalogueGlass {
        name: "N-SF11",
        sellmeier: SellmeierTerms {
            b: [1.73759695, 0.313747346, 1.89878101],
            c_um2: [0.013188707, 0.0623068142, 155.23629],
        },
    },
    CatalogueGlass {
        name: "F2",
        sellmeier: SellmeierTerms {
            b: [1.34533359, 0.209073176, 0.937357162],
            c_um2: [0.00997743871, 0.0470450767, 111.886764],
        },
    },
    CatalogueGlass {
        name: "FUSED-SILICA",
        sellmeier: SellmeierTerms {
            b: [0.6961663, 0.4079426, 0.8974794],
            c_um2: [0.004679148, 0.013512063, 97.934003],
        },
    },
];

/// Looks a glass up by name, ignoring case.
pub fn find_glass(name: &str) -> Option<&'static CatalogueGlass> {
    GLASS_CATALOGUE
        .iter()
        .find(|g| g.name.eq_ignore_ascii_case(name.trim()))
}

/// The names of every catalogue glass, for error messages.
pub fn glass_names() -> Vec<&'static str> {
    GLASS_CATALOGUE.iter().map(|g| g.name).collect()
}

/// Refractive index from Sellmeier terms at `wavelength_nm`.
pub fn sellmeier_index(terms: &SellmeierTerms, wavelength_nm: f64) -> f64 {
    let lambda_um = wavelength_nm * 1e-3;
    let lambda2 = lambda_um * lambda_um;
    let mut n2 = 1.0;
    for (b, c) in terms.b.iter().zip(terms.c_um2.iter()) {
        n2 += b * lambda2 / (lambda2 - c);
    }
    n2.max(0.0).sqrt()
}

/// The Cauchy law n(λ) = A + B/λ² fitted to n_d and V_d (DESIGN.md). `v_d = 0` means no
/// dispersion. Returns (A, B) with B in nm².
pub fn cauchy_coefficients(n_d: f64, v_d: f64) -> (f64, f64) {
    if v_d == 0.0 {
        return (n_d, 0.0);
    }
    let inverse_square = |l: f64| 1.0 / (l * l);
    let b = (n_d - 1.0) / v_d / (inverse_square(WAVELENGTH_F_NM) - inverse_square(WAVELENGTH_C_NM));
    let a = n_d - b * inverse_square(WAVELENGTH_D_NM);
    (a, b)
}

/// Refractive index from the Cauchy law of n_d and V_d at `wavelength_nm`.
pub fn cauchy_index(n_d: f64, v_d: f64, wavelength_nm: f64) -> f64 {
    let (a, b) = cauchy_coefficients(n_d, v_d);
    a + b / (wavelength_nm * wavelength_nm)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_catalogue(name: &str, expected_n_d: f64, expected_v_d: f64) {
        let glass = find_glass(name).expect("catalogue glass");
        let n = |l| sellmeier_index(&glass.sellmeier, l);
        let n_d = n(WAVELENGTH_D_NM);
        let v_d = (n_d - 1.0) / (n(WAVELENGTH_F_NM) - n(WAVELENGTH_C_NM));
        assert!((n_d - expected_n_d).abs() < 2e-5, "{name}: n_d {n_d}");
        assert!((v_d - expected_v_d).abs() < 0.1, "{name}: v_d {v_d}");
    }

    #[test]
    fn catalogue_matches_data_sheet_n_d_and_v_d() {
        check_catalogue("N-BK7", 1.51680, 64.17);
        check_catalogue("n-sf11", 1.78472, 25.68);
        check_catalogue("F2", 1.62004, 36.37);
        check_catalogue("fused-silica", 1.45846, 67.82);
    }

    #[test]
    fn cauchy_reproduces_n_d_and_v_d() {
        let (n_d, v_d) = (1.652, 58.57);
        let n = |l| cauchy_index(n_d, v_d, l);
        assert!((n(WAVELENGTH_D_NM) - n_d).abs() < 1e-12);
        let v = (n(WAVELENGTH_D_NM) - 1.0) / (n(WAVELENGTH_F_NM) - n(WAVELENGTH_C_NM));
        assert!((v - v_d).abs() < 1e-9);
        assert_eq!(cauchy_index(1.5, 0.0, 400.0), 1.5);
    }

    #[test]
    fn unknown_glass_is_not_found() {
        assert!(find_glass("UNOBTAINIUM").is_none());
    }
}
