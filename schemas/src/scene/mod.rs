//! The scene file: what one game scene can show, so that `flarefit export` can leave out
//! everything else. A TOML file written by hand:
//!
//! ```toml
//! format = "flarefit-scene"
//! format_version = 1
//! name = "third-person-35mm"
//!
//! [camera]
//! sensor_width_mm = 36.0       # the sensor the lens was fitted for, mm
//! sensor_height_mm = 24.0
//! resolution = [1920, 1080]    # output image, pixels (square pixels, sensor cropped)
//!
//! [angles]
//! field_of_view_deg = 63.4     # full diagonal field of view of the image, degrees
//! margin_deg = 8.0             # lights this far outside the frame still flare
//! # or, instead of both: range_deg = [0.0, 30.0]
//!
//! [iris]
//! shape = "polygon"            # "round" or "polygon"
//! blades = 6                   # polygon only
//! f_number_range = [2.8, 11.0]
//!
//! [colour]
//! mode = "spectral"            # every table wavelength; "mono": the one nearest 550 nm;
//!                              # "wavelengths": the list `wavelengths_nm`
//!
//! [budget]
//! sensor_px = 0.5              # RMS sensor-position error, pixels of `resolution`
//! tau_relative = 0.02          # RMS τ error over the ghost's peak τ
//!
//! [threshold]
//! relative = 0.002             # dropped ghosts together below this share of the brightest
//! # or: absolute = 1e-4        # in the table's energy unit (τ · mm² of entrance plane)
//! max_ghosts = 40              # optional cap
//! ```
//!
//! Errors name the file, the line, the field and the value ([`SceneError`]).

pub mod scene_file;
pub mod scene_validation;

pub use scene_file::*;

use std::path::Path;

use crate::located_error::{DocumentKind, LocatedError};
use crate::validated_toml::{parse_validated_toml, read_toml_source};

/// What went wrong with a scene file: a [`LocatedError`] of kind [`DocumentKind::SceneFile`].
pub type SceneError = LocatedError;

/// Parses and validates a scene file held in `source`; `file` names it in errors.
pub fn parse_scene_file(source: &str, file: &str) -> Result<SceneFile, SceneError> {
    parse_validated_toml(source, scene_validation::validate_scene_file)
        .map_err(|problem| LocatedError::located(DocumentKind::SceneFile, file, problem))
}

/// Reads, parses and validates the scene file at `path`.
pub fn load_scene_file(path: &Path) -> Result<SceneFile, SceneError> {
    let display = path.display().to_string();
    let source = read_toml_source(path)
        .map_err(|problem| LocatedError::located(DocumentKind::SceneFile, &display, problem))?;
    parse_scene_file(&source, &display)
}

#[cfg(test)]
mod tests;
