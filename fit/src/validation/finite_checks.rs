//! Counting non-finite values (NaN, ±∞) in what the stress suite must keep finite: tables,
//! predicted ray grids and images. (The exact tracer's grids mark rays without outputs with
//! NaN positions on purpose, so they are checked through the tracer's own outputs instead.)

use flarefit_lenses::RayTrace;
use flarefit_runtime::{HdrImage, RayGrid};
use flarefit_schemas::coefficient_table::CoefficientTable;

/// Non-finite numbers anywhere in `table`'s ghosts.
pub fn table_non_finite(table: &CoefficientTable) -> usize {
    let bad = |v: &f32| !v.is_finite();
    table
        .ghosts
        .iter()
        .map(|g| {
            g.coefficients.iter().filter(|v| bad(v)).count()
                + g.rmse.iter().filter(|v| bad(v)).count()
                + g.valid_fraction.iter().filter(|v| bad(v)).count()
                + g.domains
                    .iter()
                    .flat_map(|d| [d.x_min_mm, d.x_max_mm, d.y_min_mm, d.y_max_mm])
                    .filter(|v| bad(v))
                    .count()
                + usize::from(bad(&g.peak_tau))
                + usize::from(bad(&g.energy_rank))
        })
        .sum()
}

/// Non-finite numbers in a predicted ray grid.
pub fn grid_non_finite<S: Copy + Into<f64>>(grid: &RayGrid<S>) -> usize {
    grid.samples
        .iter()
        .map(|s| {
            [
                s.sensor_mm[0],
                s.sensor_mm[1],
                s.stop[0],
                s.stop[1],
                s.tau,
                s.rho,
            ]
            .into_iter()
            .filter(|v| !(*v).into().is_finite())
            .count()
        })
        .sum()
}

/// Non-finite channels in an image.
pub fn image_non_finite(image: &HdrImage) -> usize {
    image
        .pixels
        .iter()
        .flat_map(|p| p.iter())
        .filter(|v| !v.is_finite())
        .count()
}

/// Non-finite numbers in a traced ray's outputs (a ray without outputs has none).
pub fn trace_non_finite(trace: &RayTrace) -> usize {
    trace.outputs.map_or(0, |o| {
        [
            o.stop_normalized[0],
            o.stop_normalized[1],
            o.sensor_mm[0],
            o.sensor_mm[1],
            o.transmittance,
            o.relative_radius(),
        ]
        .into_iter()
        .filter(|v| !v.is_finite())
        .count()
    })
}
