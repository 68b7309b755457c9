//! The peak energy of each ghost over a scene's angle range: predicted from the table
//! itself (the runtime's per-zone estimate, [`flarefit_runtime::GhostEnergyTable`]), and,
//! when the lens is given, traced exactly on the same grid to confirm.
//!
//! Unit of both: τ · mm² of entrance plane, the mean over the kept wavelengths, the largest
//! over the zones whose centres lie in the range (and the blended ends of the range).

use flarefit_lenses::{Ghost, OpticalSystem};
use flarefit_runtime::{FlareTable, GhostEnergyTable};
use flarefit_schemas::coefficient_table::CoefficientTable;
use rayon::prelude::*;

use crate::training::sample_classification::is_valid_class;
use crate::training::{trace_zone_block, GhostTracer};

/// Peak energy of every ghost of `table` over `range_deg`, from the table, on an
/// `samples_per_axis`² grid per zone and wavelength, with the iris open to `iris_radius`
/// stop semi-apertures.
pub fn table_peak_energies(
    table: &CoefficientTable,
    range_deg: [f64; 2],
    samples_per_axis: usize,
    iris_radius: f64,
) -> anyhow::Result<Vec<f64>> {
    let flare = FlareTable::new(table.clone())?;
    let energy = GhostEnergyTable::estimate_with_iris(&flare, samples_per_axis, iris_radius)?;
    Ok((0..table.ghosts.len())
        .map(|ghost| energy.peak_energy_in(ghost, range_deg))
        .collect())
}

/// Zones of `table` whose centres lie in `range_deg`; the nearest zone when none does.
pub fn zones_in_range(table: &CoefficientTable, range_deg: [f64; 2]) -> Vec<usize> {
    let angles = &table.header.zone_angles_deg;
    let inside: Vec<usize> = (0..angles.len())
        .filter(|&z| (range_deg[0]..=range_deg[1]).contains(&(angles[z] as f64)))
        .collect();
    if !inside.is_empty() {
        return inside;
    }
    let middle = 0.5 * (range_deg[0] + range_deg[1]);
    (0..angles.len())
        .min_by(|&a, &b| {
            (angles[a] as f64 - middle)
                .abs()
                .total_cmp(&(angles[b] as f64 - middle).abs())
        })
        .into_iter()
        .collect()
}

/// Peak energy of every ghost over `range_deg` from the exact tracer of `system`: at each
/// zone centre in the range, the domain area times the mean over a `samples_per_axis`²
/// grid spanning the ghost's sampling domain of τ on valid rays and 0 elsewhere (the
/// fitter's `flux_mm2` up to its grid's (G / (G − 1))² factor), the mean over the
/// table's wavelengths. Rays crossing the stop beyond `iris_radius` stop semi-apertures
/// count as blocked by the iris.
pub fn traced_peak_energies(
    system: &OpticalSystem,
    table: &CoefficientTable,
    range_deg: [f64; 2],
    samples_per_axis: usize,
    iris_radius: f64,
) -> Vec<f64> {
    let zones = zones_in_range(table, range_deg);
    let wavelengths: Vec<f64> = table
        .header
        .wavelengths_nm
        .iter()
        .map(|&w| w as f64)
        .collect();
    let n = samples_per_axis.max(2);
    table
        .ghosts
        .par_iter()
        .map(|ghost| {
            let [a, b] = ghost.interfaces.map(|i| i as usize);
            let tracer = GhostTracer::new(system, Ghost { a, b }, &wavelengths);
            zones
                .iter()
                .map(|&zone| {
                    let domain = ghost.domains[zone];
                    let theta = (table.header.zone_angles_deg[zone] as f64).to_radians();
                    let area = (domain.x_max_mm - domain.x_min_mm) as f64
                        * (domain.y_max_mm - domain.y_min_mm) as f64;
                    let total: f64 = (0..wavelengths.len())
                        .map(|wavelength| {
                            let block =
                                trace_zone_block(&tracer, zone, theta, wavelength, domain, n);
                            let valid_tau: f64 = block
                                .samples
                                .iter()
                                .filter(|s| {
                                    is_valid_class(s.class)
                                        && s.outputs[0].hypot(s.outputs[1]) <= iris_radius
                                })
                                .map(|s| s.outputs[4])
                                .sum();
                            area * valid_tau / block.samples.len().max(1) as f64
                        })
                        .sum();
                    total / wavelengths.len().max(1) as f64
                })
                .fold(0.0, f64::max)
        })
        .collect()
}
