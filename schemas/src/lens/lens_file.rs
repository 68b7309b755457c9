//! The lens prescription file: serde types that mirror the TOML a person writes.
//!
//! Lengths are millimetres, wavelengths nanometres. Interfaces are listed front (object
//! side) to back; `radius_mm > 0` puts the centre of curvature on the sensor side, 0 is flat;
//! `thickness_mm` is the axial distance from this vertex to the next one (for the last
//! interface: to the sensor plane). The medium fields (`n_d`/`v_d`, `glass` or `sellmeier`)
//! describe the medium *after* the interface; none of them means air.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// The value of the `format` key of every lens file.
pub const LENS_FORMAT_NAME: &str = "flarefit-lens";
/// The lens file format version this crate reads and writes.
pub const LENS_FORMAT_VERSION: u32 = 1;

/// A whole lens prescription file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LensFile {
    /// Always [`LENS_FORMAT_NAME`].
    pub format: String,
    /// Always [`LENS_FORMAT_VERSION`] for files this crate writes.
    pub format_version: u32,
    /// Library name of the lens, e.g. `canon-zoom`.
    pub name: String,
    /// One line for people.
    #[serde(default)]
    pub description: String,
    /// Where the numbers come from.
    pub provenance: Provenance,
    /// Facts stated by the source (not computed).
    #[serde(default)]
    pub stated: StatedFacts,
    /// The sensor (film) the lens was designed for.
    pub sensor: SensorSize,
    /// Named zoom positions, when the lens is a zoom.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub zoom: Option<ZoomPositions>,
    /// The anti-reflection coating of air–glass interfaces that do not name their own.
    #[serde(default)]
    pub default_coating: CoatingFilm,
    /// The interfaces, front to back, the aperture stop among them.
    #[serde(rename = "interface")]
    pub interfaces: Vec<InterfaceSpec>,
}

/// Where a prescription comes from.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Provenance {
    /// The patent or book the prescription is taken from.
    pub source: String,
    /// How the file was made (converted from which file, by which tool).
    #[serde(default)]
    pub converted_from: String,
    /// Licence and attribution that must travel with the file.
    #[serde(default)]
    pub attribution: String,
    /// Anything else worth knowing (known errors of the source, scaling).
    #[serde(default)]
    pub notes: String,
}

/// Facts stated by the source. They are reported next to computed values, never trusted.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StatedFacts {
    /// Stated effective focal length, mm (one value, or per zoom position).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub focal_length_mm: Option<PerPosition>,
    /// Stated f-number.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub f_number: Option<f64>,
    /// Stated full field of view, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub field_of_view_deg: Option<f64>,
}

/// Sensor (film) size, mm.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorSize {
    /// Width along x, mm.
    pub width_mm: f64,
    /// Height along y, mm.
    pub height_mm: f64,
}

impl Default for SensorSize {
    /// Full-frame 36 × 24 mm.
    fn default() -> Self {
        SensorSize {
            width_mm: 36.0,
            height_mm: 24.0,
        }
    }
}

/// The named positions of a zoom lens.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ZoomPositions {
    /// Position names in order, e.g. `["short", "mid", "long"]`.
    pub positions: Vec<String>,
    /// The position used when none is named.
    pub default: String,
}

/// A number given once, or once per zoom position.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum PerPosition {
    /// The same value at every position.
    Fixed(f64),
    /// One value per zoom position name.
    ByPosition(BTreeMap<String, f64>),
}

impl PerPosition {
    /// The value at `position` (`None` for a fixed value means any position).
    pub fn at(&self, position: Option<&str>) -> Option<f64> {
        match self {
            PerPosition::Fixed(value) => Some(*value),
            PerPosition::ByPosition(values) => position.and_then(|p| values.get(p).copied()),
        }
    }

    /// Every number held, with the position name it belongs to (`None` when fixed).
    pub fn values(&self) -> Vec<(Option<&str>, f64)> {
        match self {
            PerPosition::Fixed(value) => vec![(None, *value)],
            PerPosition::ByPosition(values) => {
                values.iter().map(|(k, v)| (Some(k.as_str()), *v)).collect()
            }
        }
    }
}

/// A single-film anti-reflection coating: index `index` and thickness
/// `wavelength_nm / (4 index)` (quarter wave at the design wavelength).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoatingFilm {
    /// Design wavelength λ₀, nm.
    pub wavelength_nm: f64,
    /// Refractive index of the film.
    pub index: f64,
}

impl Default for CoatingFilm {
    /// MgF₂, n = 1.38, quarter wave at 550 nm (DESIGN.md, "Glass and coatings").
    fn default() -> Self {
        CoatingFilm {
            wavelength_nm: 550.0,
            index: 1.38,
        }
    }
}

/// The coating of one interface.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(untagged)]
pub enum CoatingChoice {
    /// `"default"`: the lens's default coating on air–glass interfaces, none on glass–glass.
    /// `"none"`: uncoated Fresnel.
    Keyword(CoatingKeyword),
    /// An explicit film.
    Film(CoatingFilm),
    /// Absent: same as `"default"`.
    #[default]
    #[serde(skip)]
    Unspecified,
}

/// The words a coating can be given as.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CoatingKeyword {
    /// The lens default on air–glass interfaces, uncoated on glass–glass.
    Default,
    /// Uncoated.
    None,
}

/// Sellmeier coefficients: n² = 1 + Σ Bᵢ λ² / (λ² − Cᵢ), λ in micrometres, Cᵢ in µm².
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SellmeierTerms {
    /// B₁..B₃ (dimensionless).
    #[serde(deserialize_with = "crate::fixed_array::exactly")]
    pub b: [f64; 3],
    /// C₁..C₃, µm².
    #[serde(deserialize_with = "crate::fixed_array::exactly")]
    pub c_um2: [f64; 3],
}

/// One interface (refracting surface or the aperture stop).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InterfaceSpec {
    /// Radius of curvature, mm; > 0 centre on the sensor side, 0 flat.
    pub radius_mm: f64,
    /// Axial distance to the next vertex (the sensor plane for the last interface), mm.
    pub thickness_mm: PerPosition,
    /// Clear semi-aperture (radius), mm.
    pub semi_aperture_mm: f64,
    /// Refractive index at 587.56 nm of the medium after the interface.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n_d: Option<f64>,
    /// Abbe number of the medium after the interface; 0 = no dispersion.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v_d: Option<f64>,
    /// A named glass of the catalogue instead of `n_d`/`v_d`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub glass: Option<String>,
    /// Sellmeier terms instead of `n_d`/`v_d`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sellmeier: Option<SellmeierTerms>,
    /// True for the aperture stop (exactly one interface). It may be curved.
    #[serde(default, skip_serializing_if = "is_false")]
    pub stop: bool,
    /// The anti-reflection coating.
    #[serde(default, skip_serializing_if = "is_unspecified")]
    pub coating: CoatingChoice,
}

fn is_false(value: &bool) -> bool {
    !*value
}

fn is_unspecified(value: &CoatingChoice) -> bool {
    matches!(value, CoatingChoice::Unspecified)
}

impl LensFile {
    /// The zoom position names, or an empty list for a prime lens.
    pub fn position_names(&self) -> Vec<&str> {
        self.zoom
            .as_ref()
            .map(|z| z.positions.iter().map(String::as_str).collect())
            .unwrap_or_default()
    }

    /// Index of the aperture stop, if exactly one interface is marked as the stop.
    pub fn stop_index(&self) -> Option<usize> {
        let mut stops = self.interfaces.iter().enumerate().filter(|(_, i)| i.stop);
        let first = stops.next()?.0;
        stops.next().is_none().then_some(first)
    }
}
