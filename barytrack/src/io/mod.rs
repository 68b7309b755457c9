//! On-disk formats: the run directory's CSV files, the organism TOML, the
//! track and truth outputs, and atomic file writing.
//!
//! A run directory holds `foods.csv`, `detections.csv` and `organism.toml`
//! (the formats are documented in the crate README and on each reader).

pub mod atomic_file;
pub mod csv_lines;
pub mod detections;
pub mod foods;
pub mod organism;
pub mod run_reader;
pub mod track;
pub mod truth;

use std::path::{Path, PathBuf};

/// File name of the food observations inside a run directory.
pub const FOODS_FILE: &str = "foods.csv";
/// File name of the sensor detections inside a run directory.
pub const DETECTIONS_FILE: &str = "detections.csv";
/// File name of the organism description inside a run directory.
pub const ORGANISM_FILE: &str = "organism.toml";
/// Sub-directory of a simulated run that holds the ground truth.
pub const TRUTH_DIRECTORY: &str = "truth";

/// Paths of the files that make up one run directory.
#[derive(Debug, Clone)]
pub struct RunPaths {
    pub foods: PathBuf,
    pub detections: PathBuf,
    pub organism: PathBuf,
}

impl RunPaths {
    pub fn in_directory(directory: &Path) -> Self {
        RunPaths {
            foods: directory.join(FOODS_FILE),
            detections: directory.join(DETECTIONS_FILE),
            organism: directory.join(ORGANISM_FILE),
        }
    }
}
