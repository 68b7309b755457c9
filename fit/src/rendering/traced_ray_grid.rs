//! The exact tracer's ray grids in the runtime's layout: for each ghost and wavelength, a
//! `grid`² lattice over the ghost's entrance-plane domain (mm), each ray traced by
//! `flarefit_lenses` and its outputs rotated by the light's azimuth into the sensor frame.

use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_runtime::ray_grid::grid_coordinate;
use flarefit_runtime::{PreparedLight, RayGrid, RayGridSlot, RaySample};
use flarefit_schemas::coefficient_table::SamplingDomain;
use rayon::prelude::*;

use crate::training::GhostTracer;

/// The exact tracer's ray grids of one light, `domains[g]` for ghost `g`, laid out like the
/// evaluator's: rays without outputs (missed, totally reflected) get NaN positions, which
/// cull their quads.
pub fn traced_ray_grid(
    tracers: &[GhostTracer],
    domains: &[SamplingDomain],
    light: &PreparedLight,
    grid: usize,
) -> RayGrid<f32> {
    let theta = light.angles.incidence_rad;
    let [cos, sin] = light.rotation();
    let rotate = |[x, y]: [f64; 2]| [(cos * x - sin * y) as f32, (sin * x + cos * y) as f32];
    let per_ghost: Vec<(Vec<RayGridSlot>, Vec<RaySample<f32>>)> = tracers
        .par_iter()
        .zip(domains)
        .enumerate()
        .map(|(ghost, (tracer, domain))| {
            let mut slots = Vec::new();
            let mut samples = Vec::with_capacity(tracer.paths.len() * grid * grid);
            for (wavelength, path) in tracer.paths.iter().enumerate() {
                slots.push(RayGridSlot {
                    light: 0,
                    ghost,
                    wavelength,
                    domain: *domain,
                });
                for row in 0..grid {
                    for column in 0..grid {
                        let [x, y] = domain
                            .denormalize(grid_coordinate(column, grid), grid_coordinate(row, grid));
                        let trace = path.trace(beam_ray(theta, tracer.entrance_z_mm, x, y));
                        samples.push(match trace.outputs {
                            Some(o) => RaySample {
                                sensor_mm: rotate(o.sensor_mm),
                                stop: rotate(o.stop_normalized),
                                tau: o.transmittance as f32,
                                rho: o.relative_radius() as f32,
                            },
                            None => RaySample {
                                sensor_mm: [f32::NAN; 2],
                                stop: [f32::NAN; 2],
                                tau: 0.0,
                                rho: f32::INFINITY,
                            },
                        });
                    }
                }
            }
            (slots, samples)
        })
        .collect();
    let mut result = RayGrid {
        grid_size: grid,
        slots: Vec::new(),
        samples: Vec::new(),
    };
    for (slots, samples) in per_ghost {
        result.slots.extend(slots);
        result.samples.extend(samples);
    }
    result
}
