//! A whole run directory read in step: `organism.toml` up front, then
//! `foods.csv` and `detections.csv` frame by frame. Every command that takes
//! a run reads it through this, so all three files are validated, with the
//! same located messages, whichever command reads them.

use std::path::Path;

use crate::error::Result;
use crate::io::detections::{Detection, DetectionReader};
use crate::io::foods::{FoodFrame, FoodFrameReader};
use crate::io::organism::Organism;
use crate::io::RunPaths;

/// Streams a run directory frame by frame.
pub struct RunReader {
    paths: RunPaths,
    organism: Organism,
    foods: FoodFrameReader,
    detections: DetectionReader,
}

impl RunReader {
    /// Opens `foods.csv` (checking its header), reads and validates
    /// `organism.toml`, and opens `detections.csv` (checking its header).
    pub fn open(run: &Path) -> Result<Self> {
        let paths = RunPaths::in_directory(run);
        let foods = FoodFrameReader::open(&paths.foods)?;
        let organism = Organism::read(&paths.organism)?;
        let detections = DetectionReader::open(&paths.detections)?;
        Ok(RunReader {
            paths,
            organism,
            foods,
            detections,
        })
    }

    pub fn paths(&self) -> &RunPaths {
        &self.paths
    }

    pub fn organism(&self) -> &Organism {
        &self.organism
    }

    /// Reads the next frame's foods into `frame` and its detections into
    /// `detections`, validating both. Returns `false` at the end, after
    /// checking that no detection is left over.
    pub fn next_frame_into(
        &mut self,
        frame: &mut FoodFrame,
        detections: &mut Vec<Detection>,
    ) -> Result<bool> {
        if !self.foods.next_frame_into(frame)? {
            detections.clear();
            self.detections.finish()?;
            return Ok(false);
        }
        self.detections
            .detections_for(frame, &self.organism, detections)?;
        Ok(true)
    }
}
