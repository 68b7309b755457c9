//! The flat table every foreign lens format boils down to: one row per interface with its
//! radius, thickness, index and Abbe number of the medium after it, clear semi-aperture and
//! whether it is the aperture stop. Importers build [`InterfaceSpec`]s from rows; exporters
//! read rows of a [`LensFile`] at one zoom position.
//!
//! Lengths are millimetres. An index of 1 is air; an Abbe number of 0 means "not given"
//! (no dispersion).

use flarefit_schemas::lens::glass_catalogue::{
    find_glass, sellmeier_index, WAVELENGTH_C_NM, WAVELENGTH_D_NM, WAVELENGTH_F_NM,
};
use flarefit_schemas::lens::{
    CoatingChoice, CoatingFilm, InterfaceSpec, LensFile, PerPosition, Provenance, SellmeierTerms,
    SensorSize, StatedFacts, LENS_FORMAT_NAME, LENS_FORMAT_VERSION,
};

use super::import_error::ImportError;

/// One interface as the foreign formats see it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InterfaceRow {
    /// Radius of curvature, mm (> 0: centre on the sensor side; 0: flat).
    pub radius_mm: f64,
    /// Axial distance to the next vertex (the sensor for the last row), mm.
    pub thickness_mm: f64,
    /// Refractive index at the d line of the medium after the interface; 1 = air.
    pub n_d: f64,
    /// Abbe number of that medium; 0 = not given (no dispersion).
    pub v_d: f64,
    /// Clear semi-aperture (radius), mm.
    pub semi_aperture_mm: f64,
    /// True for the aperture stop.
    pub stop: bool,
}

impl InterfaceRow {
    /// The lens-file interface of this row: air (index 1) is written as no `n_d`, and the
    /// Abbe number of air, or an Abbe number of 0, is dropped.
    pub fn to_interface_spec(&self) -> InterfaceSpec {
        let is_air = self.n_d == 1.0;
        InterfaceSpec {
            radius_mm: self.radius_mm,
            thickness_mm: PerPosition::Fixed(self.thickness_mm),
            semi_aperture_mm: self.semi_aperture_mm,
            n_d: (!is_air).then_some(self.n_d),
            v_d: (!is_air && self.v_d != 0.0).then_some(self.v_d),
            glass: None,
            sellmeier: None,
            stop: self.stop,
            coating: CoatingChoice::Unspecified,
        }
    }
}

/// Parses one number of a text format; `None` unless it is a finite number.
pub fn parse_finite_number(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok().filter(|v| v.is_finite())
}

/// A prime (non-zoom) lens file around `interfaces`, with the default coating and no stated
/// facts; importers fill in what their format knows.
pub fn prime_lens_file(name: &str, sensor: SensorSize, interfaces: Vec<InterfaceSpec>) -> LensFile {
    LensFile {
        format: LENS_FORMAT_NAME.to_string(),
        format_version: LENS_FORMAT_VERSION,
        name: name.to_string(),
        description: String::new(),
        provenance: Provenance::default(),
        stated: StatedFacts::default(),
        sensor,
        zoom: None,
        default_coating: CoatingFilm::default(),
        interfaces,
    }
}

/// The zoom position to export: the named one, or the default of a zoom; `None` for a prime.
pub fn export_position(
    lens: &LensFile,
    position: Option<&str>,
    format: &str,
) -> Result<Option<String>, ImportError> {
    let export_error = |problem: String| ImportError::Export {
        name: lens.name.clone(),
        format: format.to_string(),
        problem,
    };
    match (&lens.zoom, position) {
        (None, None) => Ok(None),
        (None, Some(p)) => Err(export_error(format!(
            "position `{p}` asked for, but the lens is not a zoom"
        ))),
        (Some(zoom), None) => Ok(Some(zoom.default.clone())),
        (Some(zoom), Some(p)) if zoom.positions.iter().any(|q| q == p) => Ok(Some(p.to_string())),
        (Some(zoom), Some(p)) => Err(export_error(format!(
            "unknown zoom position `{p}`; the positions are {:?}",
            zoom.positions
        ))),
    }
}

/// The rows of `lens` at `position` (see [`export_position`]). A catalogue glass or
/// Sellmeier medium is written as its n_d and V_d = (n_d − 1) / (n_F − n_C).
pub fn rows_of_lens(
    lens: &LensFile,
    position: Option<&str>,
    format: &str,
) -> Result<Vec<InterfaceRow>, ImportError> {
    let export_error = |problem: String| ImportError::Export {
        name: lens.name.clone(),
        format: format.to_string(),
        problem,
    };
    let mut rows = Vec::with_capacity(lens.interfaces.len());
    for (index, interface) in lens.interfaces.iter().enumerate() {
        let thickness_mm = interface.thickness_mm.at(position).ok_or_else(|| {
            export_error(format!(
                "interface[{index}] has no thickness at position {position:?}"
            ))
        })?;
        let (n_d, v_d) = medium_index_and_abbe(interface).ok_or_else(|| {
            export_error(format!(
                "interface[{index}]: unknown glass {:?}",
                interface.glass
            ))
        })?;
        rows.push(InterfaceRow {
            radius_mm: interface.radius_mm,
            thickness_mm,
            n_d,
            v_d,
            semi_aperture_mm: interface.semi_aperture_mm,
            stop: interface.stop,
        });
    }
    Ok(rows)
}

/// n_d and V_d of the medium after `interface` (1 and 0 for air); `None` for an unknown glass.
fn medium_index_and_abbe(interface: &InterfaceSpec) -> Option<(f64, f64)> {
    if let Some(n_d) = interface.n_d {
        return Some((n_d, interface.v_d.unwrap_or(0.0)));
    }
    if let Some(name) = &interface.glass {
        return find_glass(name).map(|glass| sellmeier_index_and_abbe(&glass.sellmeier));
    }
    if let Some(terms) = &interface.sellmeier {
        return Some(sellmeier_index_and_abbe(terms));
    }
    Some((1.0, 0.0))
}

/// n_d and V_d = (n_d − 1) / (n_F − n_C) of a Sellmeier medium.
fn sellmeier_index_and_abbe(terms: &SellmeierTerms) -> (f64, f64) {
    let n = |wavelength_nm| sellmeier_index(terms, wavelength_nm);
    let n_d = n(WAVELENGTH_D_NM);
    (n_d, (n_d - 1.0) / (n(WAVELENGTH_F_NM) - n(WAVELENGTH_C_NM)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(n_d: f64, v_d: f64) -> InterfaceRow {
        InterfaceRow {
            radius_mm: 10.0,
            thickness_mm: 2.0,
            n_d,
            v_d,
            semi_aperture_mm: 5.0,
            stop: false,
        }
    }

    #[test]
    fn air_and_missing_abbe_numbers_are_dropped() {
        let air = row(1.0, 89.3).to_interface_spec();
        assert_eq!((air.n_d, air.v_d), (None, None));
        let glass = row(1.5, 0.0).to_interface_spec();
        assert_eq!((glass.n_d, glass.v_d), (Some(1.5), None));
        let glass = row(1.5, 64.0).to_interface_spec();
        assert_eq!((glass.n_d, glass.v_d), (Some(1.5), Some(64.0)));
    }

    #[test]
    fn only_finite_numbers_parse() {
        assert_eq!(parse_finite_number(" -2.5 "), Some(-2.5));
        assert_eq!(parse_finite_number("1e3"), Some(1000.0));
        for bad in ["", "nan", "inf", "-inf", "1.2.3", "4x"] {
            assert_eq!(parse_finite_number(bad), None, "{bad}");
        }
    }

    #[test]
    fn catalogue_glass_is_exported_as_its_data_sheet_values() {
        let mut spec = row(1.0, 0.0).to_interface_spec();
        spec.glass = Some("N-BK7".into());
        let (n_d, v_d) = medium_index_and_abbe(&spec).unwrap();
        assert!(
            (n_d - 1.5168).abs() < 2e-5 && (v_d - 64.17).abs() < 0.1,
            "{n_d} {v_d}"
        );
        spec.glass = Some("UNOBTAINIUM".into());
        assert_eq!(medium_index_and_abbe(&spec), None);
    }
}
