//! `flarefit bench trace [LENS]`: rays per second of the exact tracer for the plain path and
//! the longest ghost path, on one thread and on all cores, measured side by side.

use std::time::Instant;

use anyhow::{Context, Result};
use flarefit_lenses::{
    enumerate_ghosts, trace_beam_grid, EntranceGrid, GhostRule, PreparedPath, RayPath,
};

use crate::lens_argument::resolve_lens_argument;

/// Rays per second of tracing `rays` rays of an on-axis and a 10° beam through `path`.
fn measure(
    path: &PreparedPath,
    half_width: f64,
    entrance_z: f64,
    rays: usize,
    threads: usize,
) -> Result<(f64, usize)> {
    let side = (rays as f64).sqrt().ceil() as usize;
    let grid = EntranceGrid::centred(half_width, side);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("thread pool")?;
    let start = Instant::now();
    let valid = pool.install(|| {
        let mut valid = 0;
        for theta in [0.0f64, 10.0f64.to_radians()] {
            let traces = trace_beam_grid(path, theta, entrance_z, &grid);
            valid += traces.iter().filter(|t| t.outputs.is_some()).count();
        }
        valid
    });
    let seconds = start.elapsed().as_secs_f64();
    Ok((2.0 * grid.len() as f64 / seconds, valid))
}

/// Runs the benchmark and prints the figures.
pub fn run(lens: &str, rays: usize) -> Result<()> {
    let resolved = resolve_lens_argument(lens)?;
    let system = &resolved.system;
    let count = system.interface_count();
    let longest = enumerate_ghosts(system, GhostRule::SameSideOfStop)
        .into_iter()
        .max_by_key(|g| (g.a - g.b, g.a))
        .context("the lens has no ghosts")?;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let half_width = system.interfaces[0].semi_aperture_mm;
    let entrance_z = system.entrance_plane_z_mm();
    println!(
        "exact tracer on {} ({count} interfaces), {rays} rays per measurement, f64",
        system.name
    );
    println!(
        "{:<28} {:>8} {:>16} {:>16} {:>8}",
        "path",
        "events",
        "1 thread rays/s",
        format!("{cores} threads rays/s"),
        "speedup"
    );
    let plain = RayPath::plain(count);
    let ghost = RayPath::ghost(count, longest);
    for (label, path) in [
        ("plain".to_string(), plain),
        (
            format!("ghost ({}, {}) longest", longest.a, longest.b),
            ghost,
        ),
    ] {
        let prepared = PreparedPath::new(system, &path, 550.0);
        // Warm up caches and the pool once before timing.
        measure(&prepared, half_width, entrance_z, rays / 10 + 1, 1)?;
        let (single, _) = measure(&prepared, half_width, entrance_z, rays, 1)?;
        let (all, valid) = measure(&prepared, half_width, entrance_z, rays, cores)?;
        println!(
            "{label:<28} {:>8} {:>16.0} {:>16.0} {:>7.2}x   ({valid} rays with outputs)",
            path.events.len(),
            single,
            all,
            all / single
        );
    }
    Ok(())
}
