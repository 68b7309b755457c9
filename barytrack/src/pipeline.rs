//! Streaming drivers that connect readers, the tracker and writers.

use std::path::Path;

use crate::error::Result;
use crate::io::foods::{FoodFrame, FoodFrameReader};
use crate::io::track::TrackWriter;
use crate::io::RunPaths;
use crate::locate::{FrameEstimate, LocatedFood, Method, Tracker, TrackerSettings};

/// Counts reported by [`locate_run`].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct LocateSummary {
    pub frames: u64,
    pub foods_located: u64,
    pub degenerate_frames: u64,
    pub reference_switches: u64,
}

impl LocateSummary {
    pub fn add(&mut self, estimate: &FrameEstimate, located: usize) {
        self.frames += 1;
        self.foods_located += located as u64;
        self.degenerate_frames += estimate.degenerate as u64;
        self.reference_switches += estimate.reference_switch as u64;
    }
}

/// Runs `method` over `RUN/foods.csv`, calling `visit` for every frame with
/// its estimate and the foods located in it. Memory stays bounded.
pub fn for_each_estimate(
    run: &Path,
    method: Method,
    settings: TrackerSettings,
    mut visit: impl FnMut(&FoodFrame, &FrameEstimate, &[LocatedFood]) -> Result<()>,
) -> Result<LocateSummary> {
    let paths = RunPaths::in_directory(run);
    let mut reader = FoodFrameReader::open(&paths.foods)?;
    let mut tracker = Tracker::new(method, settings, &paths.foods);
    let mut frame = FoodFrame::default();
    let mut estimate = FrameEstimate::default();
    let mut located = Vec::new();
    let mut summary = LocateSummary::default();
    while reader.next_frame_into(&mut frame)? {
        located.clear();
        tracker.process(&frame, &mut estimate, &mut located)?;
        summary.add(&estimate, located.len());
        visit(&frame, &estimate, &located)?;
    }
    Ok(summary)
}

/// `barytrack locate`: streams the track of `run` to `track` (and its foods file).
pub fn locate_run(
    run: &Path,
    method: Method,
    settings: TrackerSettings,
    track: &Path,
) -> Result<LocateSummary> {
    let mut writer = TrackWriter::create(track)?;
    let summary = for_each_estimate(run, method, settings, |_, estimate, located| {
        writer.write_frame(estimate, located)
    })?;
    writer.commit()?;
    Ok(summary)
}

/// Locates in-memory frames (tests and analyses): all estimates and located foods.
pub fn locate_frames(
    frames: &[FoodFrame],
    method: Method,
    settings: TrackerSettings,
) -> Result<(Vec<FrameEstimate>, Vec<LocatedFood>), crate::error::InputError> {
    let mut tracker = Tracker::new(method, settings, Path::new("<memory>"));
    let mut estimates = Vec::with_capacity(frames.len());
    let mut located = Vec::new();
    for frame in frames {
        let mut estimate = FrameEstimate::default();
        tracker.process(frame, &mut estimate, &mut located)?;
        estimates.push(estimate);
    }
    Ok((estimates, located))
}
