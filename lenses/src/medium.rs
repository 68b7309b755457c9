//! Optical media: the dispersion law that gives a refractive index at a wavelength.

use flarefit_schemas::lens::glass_catalogue::{cauchy_coefficients, find_glass, sellmeier_index};
use flarefit_schemas::lens::{InterfaceSpec, SellmeierTerms};

/// The medium after an interface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Medium {
    /// n(λ) = a + b/λ², λ in nm (air is a = 1, b = 0).
    Cauchy {
        /// Constant term.
        a: f64,
        /// λ² term, nm².
        b: f64,
    },
    /// A Sellmeier glass.
    Sellmeier(SellmeierTerms),
}

impl Medium {
    /// Air, n = 1 at every wavelength.
    pub const AIR: Medium = Medium::Cauchy { a: 1.0, b: 0.0 };

    /// The medium after `interface` as its lens file gives it. An unknown glass name has
    /// been rejected by validation; here it falls back to air.
    pub fn of_interface(interface: &InterfaceSpec) -> Medium {
        if let Some(n_d) = interface.n_d {
            let (a, b) = cauchy_coefficients(n_d, interface.v_d.unwrap_or(0.0));
            return Medium::Cauchy { a, b };
        }
        if let Some(terms) = interface.sellmeier {
            return Medium::Sellmeier(terms);
        }
        if let Some(glass) = interface.glass.as_deref().and_then(find_glass) {
            return Medium::Sellmeier(glass.sellmeier);
        }
        Medium::AIR
    }

    /// Refractive index at `wavelength_nm`.
    pub fn index_at(&self, wavelength_nm: f64) -> f64 {
        match self {
            Medium::Cauchy { a, b } => a + b / (wavelength_nm * wavelength_nm),
            Medium::Sellmeier(terms) => sellmeier_index(terms, wavelength_nm),
        }
    }

    /// True for air (index exactly 1 and no dispersion).
    pub fn is_air(&self) -> bool {
        matches!(self, Medium::Cauchy { a, b } if *a == 1.0 && *b == 0.0)
    }
}
