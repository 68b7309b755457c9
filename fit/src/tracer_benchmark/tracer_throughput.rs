//! Rays per second of the exact tracer on a grid of collimated beams, for the scalar tracer
//! and the packet tracer, on a given number of threads.

use std::time::Instant;

use anyhow::{Context, Result};
use flarefit_lenses::{
    trace_beam_grid, trace_beam_grid_packets, EntranceGrid, PacketLanes, PreparedPath, RayTrace,
};

/// Which tracer to time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TracerKind {
    /// [`PreparedPath::trace`] ray by ray (the reference).
    Scalar,
    /// The packet tracer on the given lanes.
    Packets(PacketLanes),
}

impl TracerKind {
    /// A label for reports.
    pub fn label(self) -> String {
        match self {
            TracerKind::Scalar => "scalar".to_string(),
            TracerKind::Packets(lanes) => format!("packets ({})", lanes.name()),
        }
    }
}

/// The beams a measurement traces: one grid on the entrance plane, several angles.
#[derive(Debug, Clone)]
pub struct BeamGrids {
    /// The grid on the entrance plane.
    pub grid: EntranceGrid,
    /// The entrance plane, mm.
    pub entrance_z_mm: f64,
    /// Beam angles, rad.
    pub thetas_rad: Vec<f64>,
}

impl BeamGrids {
    /// Rays traced per measurement.
    pub fn ray_count(&self) -> usize {
        self.grid.len() * self.thetas_rad.len()
    }

    /// Traces every beam with `kind` on the current rayon pool, beams in order.
    pub fn trace(&self, path: &PreparedPath, kind: TracerKind) -> Vec<Vec<RayTrace>> {
        self.thetas_rad
            .iter()
            .map(|&theta| match kind {
                TracerKind::Scalar => trace_beam_grid(path, theta, self.entrance_z_mm, &self.grid),
                TracerKind::Packets(lanes) => {
                    trace_beam_grid_packets(path, theta, self.entrance_z_mm, &self.grid, lanes)
                }
            })
            .collect()
    }
}

/// Rays per second of tracing `beams` along `path` with `kind` on `threads` threads, best
/// of `repeats` runs (the machine may be shared: the best run is the least disturbed one).
pub fn rays_per_second(
    path: &PreparedPath,
    beams: &BeamGrids,
    kind: TracerKind,
    threads: usize,
    repeats: usize,
) -> Result<f64> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("thread pool")?;
    let mut best = f64::INFINITY;
    for _ in 0..repeats.max(1) {
        let start = Instant::now();
        let traced = pool.install(|| beams.trace(path, kind));
        best = best.min(start.elapsed().as_secs_f64());
        drop(traced);
    }
    Ok(beams.ray_count() as f64 / best)
}
