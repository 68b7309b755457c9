//! Writes a simulated run directory: `foods.csv`, `detections.csv`,
//! `organism.toml` and `truth/{poses.csv,foods.csv,simulation.toml}`, each
//! atomically.

use std::io::Write;
use std::path::Path;

use crate::error::{BarytrackError, Result};
use crate::io::atomic_file::{write_atomically, AtomicFile};
use crate::io::detections::DETECTIONS_HEADER;
use crate::io::foods::FOODS_HEADER;
use crate::io::truth::{TruthFoodWriter, TruthPoseWriter, TRUTH_FOODS_FILE, TRUTH_POSES_FILE};
use crate::io::{RunPaths, TRUTH_DIRECTORY};
use crate::simulate::{SimulatedFrame, SimulationConfig, Simulator};

/// Counts of what a simulation wrote.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SimulationSummary {
    pub frames: u64,
    pub foods_total: u64,
    pub observations: u64,
    pub detections: u64,
}

/// Simulates and writes the run to `directory`, streaming frame by frame.
pub fn write_simulated_run(
    config: &SimulationConfig,
    directory: &Path,
) -> Result<SimulationSummary> {
    let mut simulator = Simulator::new(config.clone()).map_err(BarytrackError::Usage)?;
    let paths = RunPaths::in_directory(directory);
    let truth_directory = directory.join(TRUTH_DIRECTORY);
    let mut foods = AtomicFile::create(&paths.foods)?;
    foods.write_all(format!("{}\n", FOODS_HEADER.join(",")).as_bytes())?;
    let mut detections = AtomicFile::create(&paths.detections)?;
    detections.write_all(format!("{}\n", DETECTIONS_HEADER.join(",")).as_bytes())?;
    let mut truth_poses = TruthPoseWriter::create(&truth_directory.join(TRUTH_POSES_FILE))?;
    let mut truth_foods = TruthFoodWriter::create(&truth_directory.join(TRUTH_FOODS_FILE))?;
    let mut summary = SimulationSummary {
        frames: 0,
        foods_total: 0,
        observations: 0,
        detections: 0,
    };
    let mut frame = SimulatedFrame::default();
    while simulator.next_frame(&mut frame) {
        let number = frame.foods.frame;
        let foods_path = paths.foods.clone();
        let out = foods.writer();
        for o in &frame.foods.observations {
            writeln!(
                out,
                "{number},{},{},{},{}",
                o.item, o.local.x, o.local.y, o.local.z
            )
            .map_err(|e| BarytrackError::io(&foods_path, e))?;
        }
        let out = detections.writer();
        for d in &frame.detections {
            writeln!(out, "{number},{},{}", d.sensor, d.item)
                .map_err(|e| BarytrackError::io(&paths.detections, e))?;
        }
        truth_poses.write(
            number,
            frame
                .pose
                .as_ref()
                .expect("simulated frames carry their pose"),
        )?;
        for food in &frame.retired {
            truth_foods.write(food)?;
            summary.foods_total += 1;
        }
        summary.frames += 1;
        summary.observations += frame.foods.observations.len() as u64;
        summary.detections += frame.detections.len() as u64;
    }
    write_atomically(&paths.organism, simulator.organism().to_toml().as_bytes())?;
    write_atomically(
        &truth_directory.join("simulation.toml"),
        config.to_toml().as_bytes(),
    )?;
    foods.commit()?;
    detections.commit()?;
    truth_poses.commit()?;
    truth_foods.commit()?;
    Ok(summary)
}
