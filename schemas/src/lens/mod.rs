//! The lens prescription format: a TOML file, one per lens, that a person can write by hand.
//!
//! ```toml
//! format = "flarefit-lens"
//! format_version = 1
//! name = "brendel-tessar"
//!
//! [provenance]
//! source = "Brendel Tessar f/2.8, US 2,854,889"
//!
//! [sensor]
//! width_mm = 36.0
//! height_mm = 24.0
//!
//! [[interface]]
//! radius_mm = 42.97        # > 0: centre of curvature on the sensor side; 0: flat
//! thickness_mm = 9.8       # to the next vertex (last interface: to the sensor)
//! semi_aperture_mm = 19.2  # clear radius
//! n_d = 1.691              # medium after this interface; omitted = air
//! v_d = 54.8
//! ```
//!
//! Zoom lenses add `[zoom] positions = [...]` and give `thickness_mm = { short = .., long = .. }`.
//! See [`lens_file`] for every field.

pub mod glass_catalogue;
pub mod lens_file;
pub mod lens_reference;
pub mod lens_toml_writer;
pub mod lens_validation;
pub mod sag_crossing_check;

pub use lens_file::*;
pub use lens_reference::LensReference;
pub use lens_toml_writer::lens_file_to_toml;
pub use sag_crossing_check::{find_sag_crossings, SagCrossing};

use std::path::Path;

use crate::located_error::{DocumentKind, LocatedError};
use crate::validated_toml::{parse_validated_toml, read_toml_source};

/// What went wrong with a lens file: a [`LocatedError`] of kind [`DocumentKind::LensFile`].
pub type LensError = LocatedError;

/// Parses and validates a lens file held in `source`; `file` names it in errors.
pub fn parse_lens_file(source: &str, file: &str) -> Result<LensFile, LensError> {
    parse_validated_toml(source, lens_validation::validate_lens_file)
        .map_err(|problem| LocatedError::located(DocumentKind::LensFile, file, problem))
}

/// Reads, parses and validates the lens file at `path`.
pub fn load_lens_file(path: &Path) -> Result<LensFile, LensError> {
    let display = path.display().to_string();
    let source = read_toml_source(path)
        .map_err(|problem| LocatedError::located(DocumentKind::LensFile, &display, problem))?;
    parse_lens_file(&source, &display)
}

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_adversarial;
