//! The CPU evaluator, mirror of `shaders/grid_evaluation.wgsl`: the same semantics as the GPU compute passes, in `f32` (to check the
//! GPU) or `f64` (the reference): lay the G × G grid over each ghost's blended domain, and
//! at every grid ray and wavelength evaluate the zones of the blend at that entrance point
//! and blend their outputs ([`crate::zone_blend_evaluation`]); rotate positions by φ.
//! In `f32` on CPUs with AVX2 and FMA the default path evaluates each grid with
//! [`crate::fused_grid_evaluation`] (zones that share a domain blended as coefficients,
//! fused multiply-adds); elsewhere, and for `f64`, the packets of
//! [`crate::lane_batch_evaluation`].

use std::any::Any;

use crate::coefficient_interpolation::interpolate_domain;
use crate::flare_table::FlareTable;
use crate::fused_grid_evaluation::{
    evaluate_grid_fused, fused_evaluation_available, FusedGrid, FusedGridScratch,
};
use crate::lane_batch_evaluation::{evaluate_zone_blend_lanes_unfused, LaneScratch};
use crate::monomial_evaluation::EvaluationScratch;
use crate::monomial_products::MonomialProducts;
use crate::normalization_groups::{group_zones_by_normalization, NormalizationGroups};
use crate::prepared_light::PreparedLight;
use crate::ray_grid::{grid_coordinate, grid_coordinate_f32, RayGrid, RayGridSlot, RaySample};
use crate::runtime_error::RuntimeError;
use crate::scalar::EvalScalar;
use crate::zone_blend_evaluation::{evaluate_zone_blend, zone_terms, DomainPlacement};
use flarefit_schemas::coefficient_table::{largest_rim_ratio_squared, OUTPUT_COUNT};

/// Smallest and largest grid size G.
pub const GRID_SIZE_RANGE: std::ops::RangeInclusive<usize> = 2..=1024;

/// Checks a grid size against [`GRID_SIZE_RANGE`].
pub fn check_grid_size(grid_size: usize) -> Result<(), RuntimeError> {
    if GRID_SIZE_RANGE.contains(&grid_size) {
        Ok(())
    } else {
        Err(RuntimeError::setting(
            "grid_size",
            grid_size,
            format!(
                "must be {} to {}",
                GRID_SIZE_RANGE.start(),
                GRID_SIZE_RANGE.end()
            ),
        ))
    }
}

/// How the CPU evaluator walks a grid. [`RowEvaluation::UnfusedPackets`] and
/// [`RowEvaluation::OneRayAtATime`] give the same bits; [`RowEvaluation::Packets`] gives
/// them too, except in `f32` on CPUs with AVX2 and FMA, where it takes
/// [`crate::fused_grid_evaluation`] (other bits, within the same f32 bound of f64).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RowEvaluation {
    /// The fastest path the CPU has for `S`: [`evaluate_grid_fused`] in `f32` with AVX2 and
    /// FMA, else [`RowEvaluation::UnfusedPackets`].
    #[default]
    Packets,
    /// Packets without fused multiply-adds on any CPU
    /// ([`evaluate_zone_blend_lanes_unfused`]): the one-ray evaluator's bits.
    UnfusedPackets,
    /// One ray at a time ([`crate::zone_blend_evaluation::evaluate_zone_blend`]): the
    /// reference the packets are measured and tested against.
    OneRayAtATime,
}

/// Evaluates the ray grids of every light, ghost and wavelength of `table` in `S`.
pub fn evaluate_ray_grids<S: EvalScalar>(
    table: &FlareTable,
    lights: &[PreparedLight],
    grid_size: usize,
) -> Result<RayGrid<S>, RuntimeError> {
    evaluate_ray_grids_by(table, lights, grid_size, RowEvaluation::Packets)
}

/// [`evaluate_ray_grids`], walking each grid row as `method` says.
pub fn evaluate_ray_grids_by<S: EvalScalar>(
    table: &FlareTable,
    lights: &[PreparedLight],
    grid_size: usize,
    method: RowEvaluation,
) -> Result<RayGrid<S>, RuntimeError> {
    let mut grid = RayGrid {
        grid_size,
        slots: Vec::new(),
        samples: Vec::new(),
    };
    evaluate_ray_grids_into(table, lights, grid_size, method, &mut grid)?;
    Ok(grid)
}

/// [`evaluate_ray_grids_by`] into `grid`, replacing what it held and reusing its storage:
/// once it has grown to a frame's size, a frame loop allocates nothing (and touches no
/// fresh memory) for its samples. The same bits as a fresh grid. On an error `grid` is
/// left as it was.
pub fn evaluate_ray_grids_into<S: EvalScalar>(
    table: &FlareTable,
    lights: &[PreparedLight],
    grid_size: usize,
    method: RowEvaluation,
    grid: &mut RayGrid<S>,
) -> Result<(), RuntimeError> {
    check_grid_size(grid_size)?;
    let wavelengths = table.wavelength_count();
    let coordinates: Vec<S> = (0..grid_size)
        .map(|index| grid_coordinate_of::<S>(index, grid_size))
        .collect();
    grid.grid_size = grid_size;
    grid.slots.clear();
    grid.samples.clear();
    grid.samples
        .reserve(lights.len() * table.ghosts().len() * wavelengths * grid_size * grid_size);
    // The fused path: f32 on a CPU with AVX2 and FMA.
    let fused = method == RowEvaluation::Packets
        && (&grid.samples as &dyn Any).is::<Vec<RaySample<f32>>>()
        && fused_evaluation_available();
    let coordinates_f32: Vec<f32> = (0..grid_size)
        .map(|index| grid_coordinate_f32(index, grid_size))
        .collect();
    let mut groups = NormalizationGroups::default();
    let mut group_sums = Vec::new();
    let mut fused_scratch = FusedGridScratch::default();
    let mut terms = Vec::new();
    let mut scratch = LaneScratch::default();
    let mut one_ray_scratch = EvaluationScratch::default();
    let mut row_x = vec![S::ZERO; grid_size];
    let mut row_y = vec![S::ZERO; grid_size];
    let mut row_outputs = vec![[S::ZERO; OUTPUT_COUNT]; grid_size];
    for (light_index, light) in lights.iter().enumerate() {
        let [cos, sin] = light.rotation().map(S::from_f64);
        for (ghost_index, (ghost, structure)) in
            table.ghosts().iter().zip(table.structures()).enumerate()
        {
            let domain = interpolate_domain(ghost, &light.weights);
            let placement = DomainPlacement::<S>::of(&domain);
            let products = fused.then(|| MonomialProducts::of(structure));
            for wavelength in 0..wavelengths {
                grid.slots.push(RayGridSlot {
                    light: light_index,
                    ghost: ghost_index,
                    wavelength,
                    domain,
                });
                if let (Some(products), Some(samples)) = (
                    &products,
                    (&mut grid.samples as &mut dyn Any).downcast_mut::<Vec<RaySample<f32>>>(),
                ) {
                    group_zones_by_normalization(
                        ghost,
                        &light.weights,
                        wavelength,
                        &mut groups,
                        &mut group_sums,
                    );
                    let fused_grid = FusedGrid {
                        structure,
                        products,
                        groups: &groups,
                        placement: DomainPlacement::<f32>::of(&domain),
                        coordinates: &coordinates_f32,
                        rotation: light.rotation().map(|v| v as f32),
                    };
                    if evaluate_grid_fused(&fused_grid, samples, &mut fused_scratch) {
                        continue;
                    }
                }
                zone_terms(ghost, &light.weights, wavelength, &mut terms);
                // One grid row at a time, in packets of rays (`lane_batch_evaluation`).
                for &y_p in &coordinates {
                    for ((x, y), &x_p) in row_x.iter_mut().zip(&mut row_y).zip(&coordinates) {
                        [*x, *y] = placement.entrance_mm(x_p, y_p);
                    }
                    match method {
                        RowEvaluation::Packets | RowEvaluation::UnfusedPackets => {
                            evaluate_zone_blend_lanes_unfused(
                                structure,
                                &terms,
                                &row_x,
                                &row_y,
                                &mut row_outputs,
                                &mut scratch,
                            )
                        }
                        RowEvaluation::OneRayAtATime => {
                            for ((outputs, &x), &y) in
                                row_outputs.iter_mut().zip(&row_x).zip(&row_y)
                            {
                                *outputs = evaluate_zone_blend(
                                    structure,
                                    &terms,
                                    [x, y],
                                    &mut one_ray_scratch,
                                );
                            }
                        }
                    }
                    grid.samples.extend(
                        row_outputs
                            .iter()
                            .map(|&outputs| rotated_sample(outputs, cos, sin)),
                    );
                }
            }
        }
    }
    Ok(())
}

/// The grid coordinate in the precision of `S` (f32 computed as the GPU does).
fn grid_coordinate_of<S: EvalScalar>(index: usize, grid_size: usize) -> S {
    if std::mem::size_of::<S>() == std::mem::size_of::<f32>() {
        S::from_f32(grid_coordinate_f32(index, grid_size))
    } else {
        S::from_f64(grid_coordinate(index, grid_size))
    }
}

/// ρ from the outputs of one ray: √max(ρ²_k, 0), as `relative_radius_of` in f64 and
/// `grid_evaluation.wgsl` on the GPU.
fn relative_radius<S: EvalScalar>(outputs: &[S; OUTPUT_COUNT]) -> S {
    let squared = largest_rim_ratio_squared(outputs);
    if squared < S::ZERO {
        S::ZERO
    } else {
        squared.sqrt()
    }
}

/// The ray of outputs `[x_a, y_a, x_s, y_s, tau, rho_sq_1, rho_sq_2, rho_sq_rest]` with both
/// positions rotated by the azimuth (cos φ, sin φ) about the axis, and ρ the root of the
/// largest squared rim ratio (0 where a fitted square dips below 0; NaN stays NaN).
fn rotated_sample<S: EvalScalar>(outputs: [S; OUTPUT_COUNT], cos: S, sin: S) -> RaySample<S> {
    let rotate = |x: S, y: S| [cos * x - sin * y, sin * x + cos * y];
    RaySample {
        stop: rotate(outputs[0], outputs[1]),
        sensor_mm: rotate(outputs[2], outputs[3]),
        tau: outputs[4],
        rho: relative_radius(&outputs),
    }
}
