//! Streaming drivers that connect readers, the tracker and writers.

use std::path::{Path, PathBuf};

use crate::error::{BarytrackError, Result};
use crate::io::detections::Detection;
use crate::io::foods::FoodFrame;
use crate::io::run_reader::RunReader;
use crate::io::track::{foods_path_for, TrackWriter};
use crate::locate::{FrameEstimate, LocatedFood, Method, Tracker, TrackerSettings};

/// Counts reported by [`locate_run`].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LocateSummary {
    pub frames: u64,
    pub foods_located: u64,
    pub degenerate_frames: u64,
    /// Frames solved by the rigid fallback (status `degenerate-fallback`).
    pub fallback_frames: u64,
    /// Frames whose consistency residual was over the limit.
    pub inconsistent_frames: u64,
    pub reference_switches: u64,
    /// Largest consistency residual of the run (length unit).
    pub max_residual: f64,
}

impl LocateSummary {
    pub fn add(&mut self, estimate: &FrameEstimate, located: usize) {
        self.frames += 1;
        self.foods_located += located as u64;
        self.degenerate_frames += estimate.degenerate as u64;
        self.fallback_frames += estimate.fallback as u64;
        self.inconsistent_frames += estimate.inconsistent as u64;
        self.reference_switches += estimate.reference_switch as u64;
        self.max_residual = self.max_residual.max(estimate.residual);
    }
}

/// Runs `method` over the run directory `run` (validating `organism.toml`,
/// `foods.csv` and `detections.csv`), calling `visit` for every frame with
/// its estimate, the foods located in it and its detections. Memory stays
/// bounded. `summary` holds the counts of the frames visited so far, also
/// when an error stops the run.
pub fn for_each_estimate(
    run: &Path,
    method: Method,
    settings: TrackerSettings,
    summary: &mut LocateSummary,
    mut visit: impl FnMut(&FoodFrame, &FrameEstimate, &[LocatedFood], &[Detection]) -> Result<()>,
) -> Result<()> {
    let mut reader = RunReader::open(run)?;
    let mut tracker = Tracker::new(method, settings, &reader.paths().foods);
    let mut frame = FoodFrame::default();
    let mut detections = Vec::new();
    let mut estimate = FrameEstimate::default();
    let mut located = Vec::new();
    while reader.next_frame_into(&mut frame, &mut detections)? {
        located.clear();
        tracker.process(&frame, &mut estimate, &mut located)?;
        summary.add(&estimate, located.len());
        visit(&frame, &estimate, &located, &detections)?;
    }
    Ok(())
}

/// Where `locate` keeps the frames it tracked when an error stops it:
/// `dir/name.csv` → `dir/name.partial.csv` (its foods in `name.partial.foods.csv`).
pub fn partial_track_path(track: &Path) -> PathBuf {
    track.with_extension("partial.csv")
}

/// `barytrack locate`: streams the track of `run` to `track` (and its foods
/// file). With `strict`, the first `inconsistent` frame stops the run (exit
/// code 4). When an error stops the run after some frames were tracked,
/// those frames are committed to [`partial_track_path`] (the previous
/// `track` is left untouched) and the error says so.
pub fn locate_run(
    run: &Path,
    method: Method,
    settings: TrackerSettings,
    track: &Path,
    strict: bool,
) -> Result<LocateSummary> {
    let mut writer = TrackWriter::create(track)?;
    let mut summary = LocateSummary::default();
    let mut last_frame = None;
    let result = for_each_estimate(
        run,
        method,
        settings,
        &mut summary,
        |frame, estimate, located, _| {
            writer.write_frame(estimate, located)?;
            last_frame = Some(frame.frame);
            if strict && estimate.inconsistent {
                return Err(BarytrackError::Inconsistent(format!(
                    "{}:{}: frame {}: consistency residual {:e} is above --max-residual {:e} times the foods' spread (--strict)",
                    frame_source(run).display(),
                    frame.first_line,
                    frame.frame,
                    estimate.residual,
                    settings.max_residual
                )));
            }
            Ok(())
        },
    );
    match (result, last_frame) {
        (Ok(()), _) => {
            writer.commit()?;
            Ok(summary)
        }
        (Err(error), Some(last)) if error.stops_a_stream() => {
            let partial = partial_track_path(track);
            writer.commit_as(&partial)?;
            let (frames, verb) = match summary.frames {
                1 => ("the 1 frame".to_string(), "is"),
                n => (format!("the {n} frames"), "are"),
            };
            Err(error.with_note(&format!(
                "{frames} up to frame {last} {verb} in {} and {}",
                partial.display(),
                foods_path_for(&partial).display()
            )))
        }
        (Err(error), _) => Err(error),
    }
}

fn frame_source(run: &Path) -> PathBuf {
    crate::io::RunPaths::in_directory(run).foods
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
