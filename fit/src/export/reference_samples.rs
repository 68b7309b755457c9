//! What an exported ghost is held against: for every kept zone and wavelength, rays on a
//! grid over the ghost's sampling domain with their reference outputs, from the exact
//! tracer (`--lens`) or from the full table's own polynomials (without a lens).
//!
//! Two grids: the fit grid spans the domain edge to edge (n × n, normalized
//! `x_p = −1 + 2i/(n − 1)`), and the held-out grid takes the (n − 1) × (n − 1) cell
//! centres between them, so that no held-out ray is a fitted one.

use flarefit_lenses::{Ghost, OpticalSystem};
use flarefit_runtime::monomial_evaluation::{
    evaluate_outputs, polynomial_inputs, EvaluationScratch,
};
use flarefit_runtime::GhostStructure;
use flarefit_schemas::coefficient_table::{GhostTable, TableHeader, OUTPUT_COUNT};
use flarefit_schemas::dataset::{DatasetBlock, DatasetSample, SampleClass};

use crate::training::rim_group_selection::rim_groups_of;
use crate::training::zone_block::traced_sample;
use crate::training::GhostTracer;

/// Where reference outputs come from.
#[derive(Clone, Copy)]
pub enum Reference<'a> {
    /// The exact tracer of the lens.
    Tracer(&'a OpticalSystem),
    /// The full table's polynomials (rays predicted valid count as interior, the others as
    /// exterior).
    FullTable,
}

impl Reference<'_> {
    /// How the report names the check.
    pub fn name(&self) -> &'static str {
        match self {
            Reference::Tracer(_) => "exact tracer",
            Reference::FullTable => "full table",
        }
    }
}

/// Which grid of a zone.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GridKind {
    /// n × n, edge to edge.
    Fit,
    /// (n − 1) × (n − 1) cell centres.
    HeldOut,
}

/// Normalized positions of a grid of `n` rays per side (edge to edge) or of its cell
/// centres, row-major.
pub fn grid_positions(n: usize, kind: GridKind) -> Vec<[f64; 2]> {
    let n = n.max(2);
    let step = 2.0 / (n - 1) as f64;
    let coordinates: Vec<f64> = match kind {
        GridKind::Fit => (0..n).map(|i| -1.0 + step * i as f64).collect(),
        GridKind::HeldOut => (0..n - 1).map(|i| -1.0 + step * (i as f64 + 0.5)).collect(),
    };
    coordinates
        .iter()
        .flat_map(|&y| coordinates.iter().map(move |&x| [x, y]))
        .collect()
}

/// The reference blocks of `ghost` (of a table with `header`), `[zone][wavelength]`
/// flattened zone-major, on the grid `kind` of `n` rays per side.
pub fn reference_blocks(
    reference: Reference<'_>,
    ghost: &GhostTable,
    header: &TableHeader,
    n: usize,
    kind: GridKind,
) -> Vec<DatasetBlock> {
    let positions = grid_positions(n, kind);
    let wavelengths = header.wavelength_count();
    let mut blocks = Vec::with_capacity(header.zone_count() * wavelengths);
    match reference {
        Reference::Tracer(system) => {
            let [a, b] = ghost.interfaces.map(|i| i as usize);
            let nm: Vec<f64> = header.wavelengths_nm.iter().map(|&w| w as f64).collect();
            let tracer = GhostTracer::new(system, Ghost { a, b }, &nm).with_rim_groups(
                rim_groups_of(system.interface_count(), ghost.rim_interfaces),
            );
            for zone in 0..header.zone_count() {
                let theta = (header.zone_angles_deg[zone] as f64).to_radians();
                let domain = ghost.domains[zone];
                for wavelength in 0..tracer.paths.len() {
                    let samples = positions
                        .iter()
                        .map(|&[x_p, y_p]| {
                            let mut sample = traced_sample(
                                &tracer,
                                theta,
                                wavelength,
                                &domain,
                                domain.denormalize(x_p, y_p),
                            );
                            sample.inputs = polynomial_inputs(x_p, y_p);
                            sample
                        })
                        .collect();
                    blocks.push(block(zone, wavelength, domain, &positions, samples));
                }
            }
        }
        Reference::FullTable => {
            let structure = GhostStructure::of(ghost);
            let mut scratch = EvaluationScratch::<f64>::default();
            for zone in 0..header.zone_count() {
                let domain = ghost.domains[zone];
                for wavelength in 0..wavelengths {
                    let coefficients = system_coefficients(ghost, zone, wavelength);
                    let samples = positions
                        .iter()
                        .map(|&[x_p, y_p]| {
                            let inputs = polynomial_inputs(x_p, y_p);
                            let outputs =
                                evaluate_outputs(&structure, &coefficients, inputs, &mut scratch);
                            DatasetSample {
                                entrance_mm: domain.denormalize(x_p, y_p),
                                inputs,
                                outputs,
                                class: if predicted_valid(&outputs) {
                                    SampleClass::Interior
                                } else {
                                    SampleClass::Exterior
                                },
                            }
                        })
                        .collect();
                    blocks.push(block(zone, wavelength, domain, &positions, samples));
                }
            }
        }
    }
    blocks
}

fn block(
    zone: usize,
    wavelength: usize,
    domain: flarefit_schemas::coefficient_table::SamplingDomain,
    positions: &[[f64; 2]],
    samples: Vec<DatasetSample>,
) -> DatasetBlock {
    DatasetBlock {
        zone: zone as u16,
        wavelength: wavelength as u16,
        domain,
        grid: (positions.len() as f64).sqrt().round() as u16,
        samples,
    }
}

/// The coefficients of one zone and wavelength of `ghost`, outputs concatenated, in f64.
pub fn system_coefficients(ghost: &GhostTable, zone: usize, wavelength: usize) -> Vec<f64> {
    let total = ghost.total_terms();
    let start = (zone * ghost.wavelength_count() + wavelength) * total;
    ghost.coefficients[start..start + total]
        .iter()
        .map(|&c| c as f64)
        .collect()
}

/// Whether predicted outputs describe a drawn ray (the runtime's rule: stop inside the
/// unit disk, the largest rim ratio ρ ≤ 1, τ > 0).
pub fn predicted_valid(outputs: &[f64; OUTPUT_COUNT]) -> bool {
    flarefit_runtime::ghost_culling::predicted_valid(outputs)
}
