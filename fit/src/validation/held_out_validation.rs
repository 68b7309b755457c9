//! One table's held-out validation as `flarefit validate` reports it: errors at angles
//! between zone centres (midpoints plus seeded random angles) and at a spread of zone
//! centres (with the same off-grid pupil jitter), and the headline over both.

use anyhow::Result;
use flarefit_lenses::OpticalSystem;
use flarefit_schemas::coefficient_table::CoefficientTable;
use serde::Serialize;

use flarefit_runtime::InterpolationMode;

use super::held_out_error::{measure_held_out_error_with, GhostHeldOutError, HeldOutOptions};
use super::held_out_sampling::held_out_angles_deg;
use super::held_out_summary::{ghost_target_figures, summarize, HeldOutSummary, HeldOutTargets};

/// What to measure.
#[derive(Debug, Clone, PartialEq)]
pub struct HeldOutValidationOptions {
    /// Random angles between zone centres besides the midpoints.
    pub random_angles: usize,
    /// Zone centres measured for the between/centre ratio (spread evenly; 0: none).
    pub centre_angles: usize,
    /// Held-out pupil samples per axis.
    pub pupil_samples_per_axis: usize,
    /// Seed of angles and jitter.
    pub seed: u64,
    /// Image size over the sensor for pixel errors.
    pub resolution: [u32; 2],
    /// The runtime's zone blend to validate.
    pub mode: InterpolationMode,
}

/// The result: per-ghost errors (table order) and the headline.
#[derive(Debug, Clone, Serialize)]
pub struct HeldOutValidation {
    /// The angles between zone centres, degrees.
    pub between_angles_deg: Vec<f64>,
    /// The zone centres measured, degrees.
    pub centre_angles_deg: Vec<f64>,
    /// Errors between zone centres, per ghost in table order.
    pub between: Vec<GhostHeldOutError>,
    /// Errors at zone centres, per ghost in table order (empty when not measured).
    pub at_centres: Vec<GhostHeldOutError>,
    /// The headline.
    pub summary: HeldOutSummary,
}

impl HeldOutValidation {
    /// The options of the between-centre measurement.
    pub fn between_options(&self, options: &HeldOutValidationOptions) -> HeldOutOptions {
        HeldOutOptions {
            angles_deg: self.between_angles_deg.clone(),
            pupil_samples_per_axis: options.pupil_samples_per_axis,
            seed: options.seed,
            resolution: options.resolution,
        }
    }
}

/// `count` values spread evenly over `values`, first and last included (all when fewer).
pub fn spread(values: &[f64], count: usize) -> Vec<f64> {
    if values.len() <= count {
        return values.to_vec();
    }
    if count == 0 {
        return Vec::new();
    }
    if count == 1 {
        return vec![values[values.len() / 2]];
    }
    (0..count)
        .map(|i| values[i * (values.len() - 1) / (count - 1)])
        .collect()
}

/// Measures `table` against the tracer of `system`.
pub fn validate_held_out(
    system: &OpticalSystem,
    table: &CoefficientTable,
    options: &HeldOutValidationOptions,
) -> Result<HeldOutValidation> {
    let between_angles_deg = held_out_angles_deg(
        &table.header.zone_angles_deg,
        options.random_angles,
        options.seed,
    );
    let centres: Vec<f64> = table
        .header
        .zone_angles_deg
        .iter()
        .map(|&a| a as f64)
        .collect();
    let centre_angles_deg = if centres.len() < 2 {
        Vec::new()
    } else {
        spread(&centres, options.centre_angles)
    };
    let between = measure_held_out_error_with(
        system,
        table,
        &HeldOutOptions {
            angles_deg: between_angles_deg.clone(),
            pupil_samples_per_axis: options.pupil_samples_per_axis,
            seed: options.seed,
            resolution: options.resolution,
        },
        options.mode,
    )?;
    let at_centres = if centre_angles_deg.is_empty() {
        Vec::new()
    } else {
        measure_held_out_error_with(
            system,
            table,
            &HeldOutOptions {
                angles_deg: centre_angles_deg.clone(),
                pupil_samples_per_axis: options.pupil_samples_per_axis,
                seed: options.seed ^ 0xC3A7_2E5D,
                resolution: options.resolution,
            },
            options.mode,
        )?
    };
    let figures = ghost_target_figures(
        &between,
        (!at_centres.is_empty()).then_some(at_centres.as_slice()),
    );
    Ok(HeldOutValidation {
        between_angles_deg,
        centre_angles_deg,
        between,
        at_centres,
        summary: summarize(figures, HeldOutTargets::default()),
    })
}
