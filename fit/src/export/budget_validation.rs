//! Holding an exported asset against the scene's budget on the scene's own light angles
//! (held out: spread over the range, not zone centres): with the lens, the validation
//! command's measurement against the exact tracer
//! ([`crate::validation::measure_held_out_error`]); without it, the asset against the full
//! table it came from, through the runtime's zone blending and evaluator, on jittered
//! pupil samples over the rays the full table draws.

use anyhow::Result;
use flarefit_lenses::OpticalSystem;
use flarefit_runtime::coefficient_interpolation::interpolate_domain;
use flarefit_runtime::monomial_evaluation::EvaluationScratch;
use flarefit_runtime::zone_blend_evaluation::{evaluate_zone_blend, zone_terms};
use flarefit_runtime::{GhostStructure, InterpolationMode, Light, PreparedLight};
use flarefit_schemas::coefficient_table::{CoefficientTable, GhostTable};
use flarefit_schemas::scene::SceneFile;
use serde::Serialize;

use super::reference_samples::predicted_valid;
use crate::validation::held_out_sampling::{jittered_pupil_samples, sample_seed};
use crate::validation::{measure_held_out_error, HeldOutOptions};

/// Number of light angles the check spreads over the scene's range.
pub const VALIDATION_ANGLE_COUNT: usize = 9;

/// The measured error of one exported ghost.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GhostBudgetError {
    /// Reflecting interfaces.
    pub ghost: [u16; 2],
    /// RMS Euclidean sensor-position error, pixels of the scene's resolution.
    pub sensor_px_rmse: f64,
    /// Largest sensor-position error, pixels.
    pub sensor_px_max: f64,
    /// RMS τ error over the ghost's peak τ.
    pub tau_relative_rmse: f64,
    /// Rays the statistics are over.
    pub samples: usize,
}

impl GhostBudgetError {
    /// Whether both RMS errors are within the scene's budget.
    pub fn within(&self, scene: &SceneFile) -> bool {
        self.sensor_px_rmse <= scene.budget.sensor_px
            && self.tau_relative_rmse <= scene.budget.tau_relative
    }
}

/// The check's light angles: `VALIDATION_ANGLE_COUNT` cell centres of the scene's range.
pub fn validation_angles_deg(range_deg: [f64; 2]) -> Vec<f64> {
    let width = range_deg[1] - range_deg[0];
    if width <= 0.0 {
        return vec![range_deg[0]];
    }
    (0..VALIDATION_ANGLE_COUNT)
        .map(|k| range_deg[0] + width * (k as f64 + 0.5) / VALIDATION_ANGLE_COUNT as f64)
        .collect()
}

/// Every ghost of `asset` against the exact tracer of `system` on the scene's angles.
pub fn measure_against_tracer(
    system: &OpticalSystem,
    asset: &CoefficientTable,
    scene: &SceneFile,
    pupil_samples_per_axis: usize,
    seed: u64,
) -> Result<Vec<GhostBudgetError>> {
    let options = HeldOutOptions {
        angles_deg: validation_angles_deg(scene.angle_range_deg()),
        pupil_samples_per_axis,
        seed,
        resolution: scene.camera.resolution,
    };
    let measured = measure_held_out_error(system, asset, &options)?;
    Ok(asset
        .ghosts
        .iter()
        .zip(measured)
        .map(|(ghost, error)| GhostBudgetError {
            ghost: ghost.interfaces,
            sensor_px_rmse: error.sensor_px.rmse,
            sensor_px_max: error.sensor_px.max,
            tau_relative_rmse: error.tau_relative.rmse,
            samples: error.sensor_px.samples,
        })
        .collect())
}

/// Every ghost of `asset` against the same ghost of `full` (same zones and wavelengths)
/// on the scene's angles.
pub fn measure_against_full_table(
    full: &CoefficientTable,
    asset: &CoefficientTable,
    scene: &SceneFile,
    pupil_samples_per_axis: usize,
    seed: u64,
) -> Result<Vec<GhostBudgetError>> {
    let angles = validation_angles_deg(scene.angle_range_deg());
    let lights = angles
        .iter()
        .map(|&angle| {
            PreparedLight::new(
                &Light::white(angle, 0.0, 1.0),
                &asset.header.zone_angles_deg,
                InterpolationMode::default(),
            )
        })
        .collect::<Result<Vec<_>, _>>()?;
    let pixel_mm = scene.pixel_size_mm();
    asset
        .ghosts
        .iter()
        .map(|ghost| {
            let reference = full
                .ghost(ghost.interfaces[0], ghost.interfaces[1])
                .ok_or_else(|| anyhow::anyhow!("{} is not in the full table", ghost.label()))?;
            Ok(compare_ghost(
                reference,
                ghost,
                &lights,
                asset.header.wavelength_count(),
                pupil_samples_per_axis,
                seed,
                pixel_mm,
            ))
        })
        .collect()
}

fn compare_ghost(
    reference: &GhostTable,
    ghost: &GhostTable,
    lights: &[PreparedLight],
    wavelengths: usize,
    pupil_samples_per_axis: usize,
    seed: u64,
    pixel_mm: f64,
) -> GhostBudgetError {
    let (reference_structure, structure) =
        (GhostStructure::of(reference), GhostStructure::of(ghost));
    let (mut reference_terms, mut terms) = (Vec::new(), Vec::new());
    let mut scratch = EvaluationScratch::<f64>::default();
    let (mut sensor_sum, mut sensor_max, mut tau_sum, mut count) = (0.0, 0.0f64, 0.0, 0usize);
    let peak_tau = (reference.peak_tau as f64).max(f64::MIN_POSITIVE);
    let [a, b] = ghost.interfaces.map(|i| i as u64);
    for (angle_index, light) in lights.iter().enumerate() {
        let domain = interpolate_domain(reference, &light.weights);
        for wavelength in 0..wavelengths {
            zone_terms(reference, &light.weights, wavelength, &mut reference_terms);
            zone_terms(ghost, &light.weights, wavelength, &mut terms);
            let samples_seed = sample_seed(seed, &[a, b, angle_index as u64, wavelength as u64]);
            for [x_p, y_p] in jittered_pupil_samples(pupil_samples_per_axis, samples_seed) {
                let entrance_mm = domain.denormalize(x_p, y_p);
                let truth = evaluate_zone_blend(
                    &reference_structure,
                    &reference_terms,
                    entrance_mm,
                    &mut scratch,
                );
                if !predicted_valid(&truth) {
                    continue;
                }
                let found = evaluate_zone_blend(&structure, &terms, entrance_mm, &mut scratch);
                let sensor_px = (found[2] - truth[2]).hypot(found[3] - truth[3]) / pixel_mm;
                sensor_sum += sensor_px * sensor_px;
                sensor_max = sensor_max.max(sensor_px);
                tau_sum += ((found[4] - truth[4]) / peak_tau).powi(2);
                count += 1;
            }
        }
    }
    let rms = |sum: f64| {
        if count == 0 {
            0.0
        } else {
            (sum / count as f64).sqrt()
        }
    };
    GhostBudgetError {
        ghost: ghost.interfaces,
        sensor_px_rmse: rms(sensor_sum),
        sensor_px_max: sensor_max,
        tau_relative_rmse: rms(tau_sum),
        samples: count,
    }
}
