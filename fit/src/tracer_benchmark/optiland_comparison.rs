//! The exact tracer against optiland on the same lens, rays and path: the path is unfolded
//! into a sequential system (a ghost's two bounces become mirrors, the surfaces it crosses
//! backwards appear again with negative spacings), written as JSON to a temporary directory
//! with the script `scripts/optiland_trace.py`, which builds the optiland model, traces the
//! same beam grids and reports its time and the sensor positions of a sample of rays.
//! Ideal materials at the one wavelength traced and no clear apertures: the comparison is of
//! unbounded rays, which is what flarefit's outputs describe.

use std::path::Path;
use std::process::Command;

use anyhow::{bail, Context, Result};
use flarefit_lenses::ray_path::{Interaction, Travel};
use flarefit_lenses::{OpticalSystem, RayPath, RayTrace};
use flarefit_schemas::atomic_write::write_atomically;
use serde::{Deserialize, Serialize};

use super::tracer_throughput::BeamGrids;

/// The script, compiled in so that the bench runs from any directory.
const OPTILAND_SCRIPT: &str = include_str!("../../../scripts/optiland_trace.py");

/// Largest disagreement of the two tracers' sensor positions, µm, that the bench accepts.
/// Both trace exact spheres in f64; what remains is rounding (measured: see README).
pub const SENSOR_TOLERANCE_UM: f64 = 0.01;

/// What to say when optiland is missing.
pub const INSTALL_HINT: &str =
    "optiland is not importable from python3; install it with `pip install optiland`";

/// One surface of the unfolded path.
#[derive(Debug, Clone, Serialize)]
pub struct UnfoldedSurface {
    /// Vertex z in the lens frame, mm.
    pub vertex_z_mm: f64,
    /// Radius, mm (0 = flat).
    pub radius_mm: f64,
    /// Refractive index of the medium after the surface along the path.
    pub index_after: f64,
    /// A ghost bounce.
    pub mirror: bool,
}

/// The grid of the request, as the script rebuilds it.
#[derive(Debug, Clone, Serialize)]
struct RequestGrid {
    half_width_mm: f64,
    samples_per_side: usize,
}

/// The JSON the script reads.
#[derive(Debug, Clone, Serialize)]
struct OptilandRequest {
    surfaces: Vec<UnfoldedSurface>,
    sensor_z_mm: f64,
    stop_surface: usize,
    wavelength_nm: f64,
    entrance_z_mm: f64,
    thetas_rad: Vec<f64>,
    grid: RequestGrid,
    repeats: usize,
    sample_indices: Vec<usize>,
}

/// The JSON the script prints.
#[derive(Debug, Clone, Deserialize)]
struct OptilandReply {
    seconds: f64,
    rays: usize,
    sensor_mm: Vec<Vec<Option<[f64; 2]>>>,
}

/// What the comparison measured.
#[derive(Debug, Clone, PartialEq)]
pub struct OptilandComparison {
    /// optiland's rays per second (best of its repeats, numpy in one process).
    pub rays_per_second: f64,
    /// Sample rays both tracers delivered to the sensor plane.
    pub compared_rays: usize,
    /// Sample rays flarefit delivered to the sensor plane (unbounded) and optiland lost.
    pub only_flarefit: usize,
    /// Sample rays optiland delivered and flarefit did not (a miss or TIR).
    pub only_optiland: usize,
    /// Largest sensor-position difference over the compared rays, µm.
    pub max_difference_um: f64,
}

/// Whether `python3 -c "import optiland"` succeeds.
pub fn optiland_available() -> bool {
    Command::new("python3")
        .args(["-c", "import optiland"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

/// `path` of `system` at `wavelength_nm` as a list of sequential surfaces, and the position
/// of the first stop crossing in it.
pub fn unfold_path(
    system: &OpticalSystem,
    path: &RayPath,
    wavelength_nm: f64,
) -> (Vec<UnfoldedSurface>, usize) {
    let indices = system.indices_at(wavelength_nm);
    let before = |i: usize| if i == 0 { 1.0 } else { indices[i - 1] };
    let mut stop = 0;
    let mut found_stop = false;
    let surfaces = path
        .events
        .iter()
        .enumerate()
        .map(|(position, event)| {
            let interface = &system.interfaces[event.interface];
            if interface.is_stop && !found_stop {
                stop = position;
                found_stop = true;
            }
            let index_after = match (event.interaction, event.travel) {
                (Interaction::Reflect, Travel::Forward) => before(event.interface),
                (Interaction::Reflect, Travel::Backward) => indices[event.interface],
                (Interaction::Refract, Travel::Forward) => indices[event.interface],
                (Interaction::Refract, Travel::Backward) => before(event.interface),
            };
            UnfoldedSurface {
                vertex_z_mm: interface.vertex_z_mm,
                radius_mm: interface.radius_mm,
                index_after,
                mirror: event.interaction == Interaction::Reflect,
            }
        })
        .collect();
    (surfaces, stop)
}

/// Runs optiland on `beams` along `path` (through a script in a temporary directory) and
/// compares its sensor positions with `ours` (our traces of the same beams, beam by beam) on
/// every `sample_step`-th ray.
#[allow(clippy::too_many_arguments)]
pub fn compare_with_optiland(
    system: &OpticalSystem,
    path: &RayPath,
    wavelength_nm: f64,
    beams: &BeamGrids,
    ours: &[Vec<RayTrace>],
    sample_step: usize,
    repeats: usize,
) -> Result<OptilandComparison> {
    let (surfaces, stop_surface) = unfold_path(system, path, wavelength_nm);
    let sample_indices: Vec<usize> = (0..beams.grid.len()).step_by(sample_step.max(1)).collect();
    let request = OptilandRequest {
        surfaces,
        sensor_z_mm: system.sensor_z_mm,
        stop_surface,
        wavelength_nm,
        entrance_z_mm: beams.entrance_z_mm,
        thetas_rad: beams.thetas_rad.clone(),
        grid: RequestGrid {
            half_width_mm: beams.grid.x_range_mm[1],
            samples_per_side: beams.grid.samples_per_side,
        },
        repeats,
        sample_indices: sample_indices.clone(),
    };
    let directory = tempfile::tempdir().context("temporary directory for optiland")?;
    let script = directory.path().join("optiland_trace.py");
    let request_path = directory.path().join("request.json");
    write_atomically(&script, OPTILAND_SCRIPT.as_bytes())
        .with_context(|| format!("writing {}", script.display()))?;
    write_atomically(&request_path, &serde_json::to_vec(&request)?)
        .with_context(|| format!("writing {}", request_path.display()))?;
    let reply = run_script(&script, &request_path)?;
    if reply.sensor_mm.len() != ours.len() || reply.rays != beams.ray_count() {
        bail!(
            "optiland traced {} rays in {} beams, expected {} in {}",
            reply.rays,
            reply.sensor_mm.len(),
            beams.ray_count(),
            ours.len()
        );
    }
    let mut compared = 0;
    let mut only_flarefit = 0;
    let mut only_optiland = 0;
    let mut max_difference_mm: f64 = 0.0;
    for (their_beam, our_beam) in reply.sensor_mm.iter().zip(ours) {
        for (theirs, &index) in their_beam.iter().zip(&sample_indices) {
            let our_sensor = our_beam[index].outputs.map(|o| o.sensor_mm);
            match (our_sensor, theirs) {
                (Some(a), Some(b)) => {
                    compared += 1;
                    let difference = (a[0] - b[0]).hypot(a[1] - b[1]);
                    max_difference_mm = max_difference_mm.max(difference);
                }
                (Some(_), None) => only_flarefit += 1,
                (None, Some(_)) => only_optiland += 1,
                (None, None) => {}
            }
        }
    }
    Ok(OptilandComparison {
        rays_per_second: reply.rays as f64 / reply.seconds,
        compared_rays: compared,
        only_flarefit,
        only_optiland,
        max_difference_um: max_difference_mm * 1000.0,
    })
}

/// Runs `python3 SCRIPT REQUEST` and parses its one line of JSON.
fn run_script(script: &Path, request: &Path) -> Result<OptilandReply> {
    let output = Command::new("python3")
        .arg(script)
        .arg(request)
        .output()
        .context("running python3")?;
    if !output.status.success() {
        let stderr = String::from_utf8_lossy(&output.stderr);
        let last = stderr.lines().last().unwrap_or("").trim().to_string();
        bail!("optiland script failed ({}): {last}", output.status);
    }
    serde_json::from_slice(&output.stdout).context("reading the optiland script's JSON")
}
