//! Tracing many rays through one path at once, in parallel with rayon. Results come back in
//! input order whatever the thread count. The `_packets` functions use the packet tracer
//! (SIMD lanes, the scalar tracer's results bit for bit); the others trace ray by ray.

use rayon::prelude::*;

use crate::collimated_beam::beam_ray;
use crate::packet::{trace_packets_with, PacketLanes};
use crate::ray_trace_result::RayTrace;
use crate::sequential_trace::{PreparedPath, Ray};

/// A regular grid of ray positions on the entrance plane, mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EntranceGrid {
    /// x of the first and last column, mm.
    pub x_range_mm: [f64; 2],
    /// y of the first and last row, mm.
    pub y_range_mm: [f64; 2],
    /// Samples per side (the grid is n × n).
    pub samples_per_side: usize,
}

impl EntranceGrid {
    /// A square grid centred on the axis with half-width `half_width_mm`.
    pub fn centred(half_width_mm: f64, samples_per_side: usize) -> Self {
        EntranceGrid {
            x_range_mm: [-half_width_mm, half_width_mm],
            y_range_mm: [-half_width_mm, half_width_mm],
            samples_per_side,
        }
    }

    /// The (x, y) of sample (column, row), mm.
    pub fn position_mm(&self, column: usize, row: usize) -> [f64; 2] {
        let n = self.samples_per_side.max(1);
        let step = |range: [f64; 2], i: usize| {
            if n == 1 {
                0.5 * (range[0] + range[1])
            } else {
                range[0] + (range[1] - range[0]) * i as f64 / (n - 1) as f64
            }
        };
        [step(self.x_range_mm, column), step(self.y_range_mm, row)]
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.samples_per_side * self.samples_per_side
    }

    /// True for an empty grid.
    pub fn is_empty(&self) -> bool {
        self.samples_per_side == 0
    }
}

/// Traces `rays` along `path`, in parallel, results in input order.
pub fn trace_rays(path: &PreparedPath, rays: &[Ray]) -> Vec<RayTrace> {
    rays.par_iter().map(|ray| path.trace(*ray)).collect()
}

/// Traces a collimated beam at `theta_rad` through every point of `grid` on the entrance
/// plane z = `entrance_z_mm`. Row-major: index = row × n + column (row along y).
pub fn trace_beam_grid(
    path: &PreparedPath,
    theta_rad: f64,
    entrance_z_mm: f64,
    grid: &EntranceGrid,
) -> Vec<RayTrace> {
    let n = grid.samples_per_side;
    (0..grid.len())
        .into_par_iter()
        .with_min_len(64)
        .map(|index| {
            let [x, y] = grid.position_mm(index % n, index / n);
            path.trace(beam_ray(theta_rad, entrance_z_mm, x, y))
        })
        .collect()
}

/// Rays per parallel task of the packet tracer: a few of its batches.
const PACKET_TASK_RAYS: usize = 1024;

/// Traces `rays` along `path` with the packet tracer on `lanes`, in parallel, results in
/// input order (equal to [`trace_rays`]).
pub fn trace_rays_packets(path: &PreparedPath, rays: &[Ray], lanes: PacketLanes) -> Vec<RayTrace> {
    rays.par_chunks(PACKET_TASK_RAYS)
        .flat_map_iter(|chunk| trace_packets_with(path, chunk, lanes))
        .collect()
}

/// [`trace_beam_grid`] with the packet tracer on `lanes` (the same results, in the same
/// order).
pub fn trace_beam_grid_packets(
    path: &PreparedPath,
    theta_rad: f64,
    entrance_z_mm: f64,
    grid: &EntranceGrid,
    lanes: PacketLanes,
) -> Vec<RayTrace> {
    let n = grid.samples_per_side;
    let indices: Vec<usize> = (0..grid.len()).collect();
    indices
        .par_chunks(PACKET_TASK_RAYS)
        .flat_map_iter(|chunk| {
            let rays: Vec<Ray> = chunk
                .iter()
                .map(|&index| {
                    let [x, y] = grid.position_mm(index % n, index / n);
                    beam_ray(theta_rad, entrance_z_mm, x, y)
                })
                .collect();
            trace_packets_with(path, &rays, lanes)
        })
        .collect()
}
