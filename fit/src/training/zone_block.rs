//! Tracing the training block of one ghost, zone and wavelength: a grid of rays over the
//! zone's sampling domain, each with its normalized inputs, exact outputs and class.

use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::{Ghost, OpticalSystem, PreparedPath, RayPath};
use flarefit_schemas::coefficient_table::SamplingDomain;
use flarefit_schemas::dataset::{DatasetBlock, DatasetSample};

use super::sample_classification::classify_trace;

/// Everything needed to trace one ghost at every configured wavelength.
pub struct GhostTracer {
    /// The ghost.
    pub ghost: Ghost,
    /// Its path resolved at each wavelength, in the config's order.
    pub paths: Vec<PreparedPath>,
    /// The entrance plane, mm.
    pub entrance_z_mm: f64,
    /// Front clear semi-aperture, mm.
    pub front_semi_aperture_mm: f64,
    /// Half width and half height of the sensor, mm.
    pub sensor_half_mm: [f64; 2],
}

impl GhostTracer {
    /// Prepares `ghost` of `system` at `wavelengths_nm`.
    pub fn new(system: &OpticalSystem, ghost: Ghost, wavelengths_nm: &[f64]) -> GhostTracer {
        let path = RayPath::ghost(system.interface_count(), ghost);
        GhostTracer {
            ghost,
            paths: wavelengths_nm
                .iter()
                .map(|&w| PreparedPath::new(system, &path, w))
                .collect(),
            entrance_z_mm: system.entrance_plane_z_mm(),
            front_semi_aperture_mm: system.interfaces[0].semi_aperture_mm,
            sensor_half_mm: [
                0.5 * system.sensor_size_mm[0],
                0.5 * system.sensor_size_mm[1],
            ],
        }
    }
}

/// The entrance-plane position (mm) of grid sample (column, row) of an n × n grid that spans
/// `domain` edge to edge.
pub fn grid_position_mm(domain: &SamplingDomain, n: usize, column: usize, row: usize) -> [f64; 2] {
    let fraction = |i: usize| {
        if n <= 1 {
            0.5
        } else {
            i as f64 / (n - 1) as f64
        }
    };
    let x = domain.x_min_mm as f64
        + (domain.x_max_mm as f64 - domain.x_min_mm as f64) * fraction(column);
    let y =
        domain.y_min_mm as f64 + (domain.y_max_mm as f64 - domain.y_min_mm as f64) * fraction(row);
    [x, y]
}

/// Traces the n × n block of zone `zone` (beam at `theta_rad`) at wavelength `wavelength`.
/// Samples are row-major (row along y). Outputs of rays without outputs are NaN.
pub fn trace_zone_block(
    tracer: &GhostTracer,
    zone: usize,
    theta_rad: f64,
    wavelength: usize,
    domain: SamplingDomain,
    n: usize,
) -> DatasetBlock {
    let path = &tracer.paths[wavelength];
    let mut samples = Vec::with_capacity(n * n);
    for row in 0..n {
        for column in 0..n {
            let entrance_mm = grid_position_mm(&domain, n, column, row);
            let trace = path.trace(beam_ray(
                theta_rad,
                tracer.entrance_z_mm,
                entrance_mm[0],
                entrance_mm[1],
            ));
            let class = classify_trace(&trace, tracer.sensor_half_mm);
            let outputs = match trace.outputs {
                Some(o) if class.has_outputs() => [
                    o.stop_normalized[0],
                    o.stop_normalized[1],
                    o.sensor_mm[0],
                    o.sensor_mm[1],
                    o.transmittance,
                    o.relative_radius,
                ],
                _ => [f64::NAN; 6],
            };
            samples.push(DatasetSample {
                entrance_mm,
                inputs: domain.normalized_inputs(entrance_mm[0], entrance_mm[1]),
                outputs,
                class,
            });
        }
    }
    DatasetBlock {
        zone: zone as u16,
        wavelength: wavelength as u16,
        domain,
        grid: n as u16,
        samples,
    }
}
