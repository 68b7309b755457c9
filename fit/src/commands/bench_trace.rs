//! `flarefit bench trace [LENS] [--against optiland]`: rays per second of the exact tracer
//! for the plain path and the longest ghost path, ray by ray (scalar) against the packet
//! tracer (SIMD lanes), on one thread and on all cores, measured side by side; with
//! `--against optiland`, optiland on the same rays and path in the same run, with the two
//! tracers' sensor positions checked against each other.

use anyhow::{bail, Context, Result};
use clap::ValueEnum;
use flarefit_lenses::{
    enumerate_ghosts, EntranceGrid, GhostRule, PacketLanes, PreparedPath, RayPath,
};

use crate::lens_argument::resolve_lens_argument;
use crate::tracer_benchmark::optiland_comparison::{
    compare_with_optiland, optiland_available, INSTALL_HINT, SENSOR_TOLERANCE_UM,
};
use crate::tracer_benchmark::tracer_throughput::{rays_per_second, BeamGrids, TracerKind};

/// Another tracer to compare with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OtherTracer {
    /// optiland (Python, numpy), through `scripts/optiland_trace.py`.
    Optiland,
}

/// The wavelength every measurement traces at, nm.
const WAVELENGTH_NM: f64 = 550.0;

/// Timed runs per figure; the best is reported.
const REPEATS: usize = 3;

/// Every this many rays of a beam is a sample of the optiland position check.
const SAMPLE_STEP: usize = 37;

/// Runs the benchmark and prints the figures.
pub fn run(lens: &str, rays: usize, against: Option<OtherTracer>) -> Result<()> {
    let resolved = resolve_lens_argument(lens)?;
    let system = &resolved.system;
    let count = system.interface_count();
    let longest = enumerate_ghosts(system, GhostRule::SameSideOfStop)
        .into_iter()
        .max_by_key(|g| (g.a - g.b, g.a))
        .context("the lens has no ghosts")?;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let thetas_rad = vec![0.0, 10f64.to_radians()];
    let side = ((rays as f64 / thetas_rad.len() as f64).sqrt().ceil() as usize).max(2);
    let beams = BeamGrids {
        grid: EntranceGrid::centred(system.interfaces[0].semi_aperture_mm, side),
        entrance_z_mm: system.entrance_plane_z_mm(),
        thetas_rad,
    };
    let with_optiland = match against {
        Some(OtherTracer::Optiland) if optiland_available() => true,
        Some(OtherTracer::Optiland) => {
            println!("{INSTALL_HINT}; measuring flarefit alone");
            false
        }
        None => false,
    };
    let lanes = PacketLanes::detected();
    println!(
        "exact tracer on {} ({count} interfaces), {} rays per measurement ({side}² grid, 0° and \
         10° beams, {WAVELENGTH_NM} nm), f64, best of {REPEATS}; packet lanes: {}",
        system.name,
        beams.ray_count(),
        lanes.name()
    );
    println!(
        "{:<24} {:>6} {:<18} {:>14} {:>14} {:>9} {:>11} {:>11}",
        "path",
        "events",
        "tracer",
        "1 thread /s",
        format!("{cores} threads /s"),
        "threads",
        "vs scalar1",
        "vs scalarN"
    );
    let mut kinds = vec![
        TracerKind::Scalar,
        TracerKind::Packets(PacketLanes::Portable),
    ];
    if lanes != PacketLanes::Portable {
        kinds.push(TracerKind::Packets(lanes));
    }
    let plain = RayPath::plain(count);
    let ghost = RayPath::ghost(count, longest);
    for (label, path) in [
        ("plain".to_string(), plain),
        (
            format!("ghost ({}, {}) longest", longest.a, longest.b),
            ghost,
        ),
    ] {
        let prepared = PreparedPath::new(system, &path, WAVELENGTH_NM);
        // Warm up caches and the pool once before timing.
        rays_per_second(&prepared, &beams, TracerKind::Scalar, cores, 1)?;
        let mut scalar = (0.0, 0.0);
        let mut fastest = (0.0f64, 0.0f64);
        for kind in &kinds {
            let single = rays_per_second(&prepared, &beams, *kind, 1, REPEATS)?;
            let all = rays_per_second(&prepared, &beams, *kind, cores, REPEATS)?;
            if *kind == TracerKind::Scalar {
                scalar = (single, all);
            }
            fastest = (fastest.0.max(single), fastest.1.max(all));
            println!(
                "{label:<24} {:>6} {:<18} {:>14.0} {:>14.0} {:>8.2}x {:>10.2}x {:>10.2}x",
                path.events.len(),
                kind.label(),
                single,
                all,
                all / single,
                single / scalar.0,
                all / scalar.1
            );
        }
        if with_optiland {
            let ours = beams.trace(&prepared, TracerKind::Scalar);
            let comparison = compare_with_optiland(
                system,
                &path,
                WAVELENGTH_NM,
                &beams,
                &ours,
                SAMPLE_STEP,
                REPEATS,
            )?;
            println!(
                "{label:<24} {:>6} {:<18} {:>14.0} {:>14} {:>9} {:>10.1}x {:>10.1}x   \
                 (flarefit's fastest / optiland)",
                path.events.len(),
                "optiland",
                comparison.rays_per_second,
                "",
                "",
                fastest.0 / comparison.rays_per_second,
                fastest.1 / comparison.rays_per_second,
            );
            println!(
                "{label:<24} sensor positions, flarefit against optiland: max {:.2e} µm over {} \
                 sample rays delivered by both (by flarefit only: {}, by optiland only: {}), \
                 tolerance {SENSOR_TOLERANCE_UM} µm",
                comparison.max_difference_um,
                comparison.compared_rays,
                comparison.only_flarefit,
                comparison.only_optiland
            );
            if comparison.compared_rays == 0
                || comparison.max_difference_um > SENSOR_TOLERANCE_UM
                || !comparison.max_difference_um.is_finite()
            {
                bail!(
                    "{label}: flarefit and optiland disagree: max sensor difference {} µm over {} \
                     rays (tolerance {SENSOR_TOLERANCE_UM} µm)",
                    comparison.max_difference_um,
                    comparison.compared_rays
                );
            }
        }
    }
    Ok(())
}
