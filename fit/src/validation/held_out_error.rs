//! Held-out error of a coefficient table against the exact tracer, per ghost and output.
//!
//! Predictions come from what a game runs: the runtime's zone weights
//! ([`flarefit_runtime::PreparedLight`]), its coefficient and domain blending
//! ([`flarefit_runtime::coefficient_interpolation`]) and its evaluator
//! ([`flarefit_runtime::monomial_evaluation::evaluate_outputs`], in f64), at azimuth 0 so
//! that predicted and traced positions share the lens frame. The truth is the exact tracer
//! at the requested angle (a light past the table's range is clamped by the runtime, not by
//! the truth). Held-out pupil samples are jittered inside the cells of an n × n partition
//! of the blended domain (never on the training grid).
//!
//! Which rays count: output errors are taken over rays the runtime draws
//! (`predicted_valid`) and the tracer delivers to the sensor (status `ReachedSensor`,
//! landing within 1.1 × the sensor's half size: the fitter's interior and boundary
//! classes). A ray only one side counts is a validity disagreement: validity agreement is
//! taken over every held-out ray, and reports both kinds.

use anyhow::{bail, Result};
use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::{Ghost, OpticalSystem, RayStatus};
use flarefit_runtime::coefficient_interpolation::{interpolate_coefficients, interpolate_domain};
use flarefit_runtime::monomial_evaluation::{
    evaluate_outputs, polynomial_inputs, EvaluationScratch,
};
use flarefit_runtime::{GhostStructure, InterpolationMode, Light, PreparedLight, SensorMapping};
use flarefit_schemas::coefficient_table::{CoefficientTable, GhostTable};
use rayon::prelude::*;
use serde::Serialize;

use super::held_out_sampling::{jittered_pupil_samples, sample_seed};
pub use super::output_error_statistics::OutputErrorStatistics;
use super::validity_agreement::{predicted_valid, ValidityCounts};
use crate::training::sample_classification::is_valid_class;
use crate::training::{classify_trace, GhostTracer};

/// What to hold out and at which image size to express pixel errors.
#[derive(Debug, Clone, PartialEq)]
pub struct HeldOutOptions {
    /// Incidence angles to test, degrees (held out: not zone centres; see
    /// [`super::held_out_sampling::held_out_angles_deg`]).
    pub angles_deg: Vec<f64>,
    /// Held-out pupil grid per ghost, angle and wavelength: n × n jittered samples.
    pub pupil_samples_per_axis: usize,
    /// Seed of the jitter.
    pub seed: u64,
    /// Image size (width, height) in pixels over the sensor, for pixel errors.
    pub resolution: [u32; 2],
}

/// The held-out error of one ghost.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GhostHeldOutError {
    /// The ghost's reflecting interfaces (a, b).
    pub ghost: (usize, usize),
    /// Euclidean sensor position error, mm.
    pub sensor_mm: OutputErrorStatistics,
    /// The same in pixels at `resolution` over the sensor (square pixels, sensor cropped).
    pub sensor_px: OutputErrorStatistics,
    /// Euclidean (x_a, y_a) error, stop-normalized units.
    pub aperture: OutputErrorStatistics,
    /// |τ̂ − τ| / peak τ of the ghost (the table's peak τ; the traced peak if the table has none).
    pub tau_relative: OutputErrorStatistics,
    /// |ρ̂ − ρ|.
    pub rho: OutputErrorStatistics,
    /// Of the held-out rays the runtime would draw, the fraction the tracer clips.
    pub predicted_valid_traced_clipped: f64,
    /// Of the held-out rays the runtime would not draw, the fraction the tracer delivers.
    pub predicted_invalid_traced_valid: f64,
    /// Sensor error in pixels per tested angle (degrees, as requested).
    pub per_angle: Vec<(f64, OutputErrorStatistics)>,
    /// The raw validity counts behind the two rates.
    pub validity: ValidityCounts,
}

/// Measures every ghost of `table` against the exact tracer of `system`, with linear zone
/// blending (the runtime's default).
pub fn measure_held_out_error(
    system: &OpticalSystem,
    table: &CoefficientTable,
    options: &HeldOutOptions,
) -> Result<Vec<GhostHeldOutError>> {
    measure_held_out_error_with(system, table, options, InterpolationMode::Linear)
}

/// [`measure_held_out_error`] with a chosen zone blend.
pub fn measure_held_out_error_with(
    system: &OpticalSystem,
    table: &CoefficientTable,
    options: &HeldOutOptions,
    mode: InterpolationMode,
) -> Result<Vec<GhostHeldOutError>> {
    check_options(options)?;
    for ghost in &table.ghosts {
        let [a, b] = ghost.interfaces.map(|i| i as usize);
        if a >= system.interface_count() || b >= a {
            bail!(
                "table ghost ({a},{b}) is not a ghost of lens `{}` ({} interfaces)",
                system.name,
                system.interface_count()
            );
        }
    }
    let header = &table.header;
    let lights = options
        .angles_deg
        .iter()
        .map(|&angle| {
            PreparedLight::new(
                &Light::white(angle, 0.0, 1.0),
                &header.zone_angles_deg,
                mode,
            )
            .map_err(anyhow::Error::from)
        })
        .collect::<Result<Vec<_>>>()?;
    let mm_per_pixel = SensorMapping::cover(
        [header.sensor_width_mm, header.sensor_height_mm],
        options.resolution[0],
        options.resolution[1],
    )
    .mm_per_pixel as f64;
    let wavelengths: Vec<f64> = header.wavelengths_nm.iter().map(|&w| w as f64).collect();
    Ok(table
        .ghosts
        .par_iter()
        .map(|ghost| measure_ghost(system, ghost, &wavelengths, &lights, options, mm_per_pixel))
        .collect())
}

fn check_options(options: &HeldOutOptions) -> Result<()> {
    if options.angles_deg.is_empty() {
        bail!("held-out options: angles_deg is empty; give at least one angle");
    }
    if let Some(angle) = options
        .angles_deg
        .iter()
        .find(|a| !a.is_finite() || a.abs() >= 90.0)
    {
        bail!("held-out options: angles_deg contains {angle}: angles must be finite and below 90°");
    }
    if !(1..=1024).contains(&options.pupil_samples_per_axis) {
        bail!(
            "held-out options: pupil_samples_per_axis = {}: must be 1 to 1024",
            options.pupil_samples_per_axis
        );
    }
    if options.resolution.contains(&0) {
        bail!(
            "held-out options: resolution = {}x{}: sizes must be at least 1 pixel",
            options.resolution[0],
            options.resolution[1]
        );
    }
    Ok(())
}

/// Errors of one ray (Euclidean sensor mm, aperture, τ absolute, ρ).
struct RayErrors {
    sensor_mm: f64,
    aperture: f64,
    tau: f64,
    rho: f64,
}

fn measure_ghost(
    system: &OpticalSystem,
    ghost: &GhostTable,
    wavelengths: &[f64],
    lights: &[PreparedLight],
    options: &HeldOutOptions,
    mm_per_pixel: f64,
) -> GhostHeldOutError {
    let [a, b] = ghost.interfaces.map(|i| i as usize);
    let tracer = GhostTracer::new(system, Ghost { a, b }, wavelengths);
    let structure = GhostStructure::of(ghost);
    let mut coefficients: Vec<f64> = Vec::new();
    let mut scratch = EvaluationScratch::<f64>::default();
    let mut all: Vec<RayErrors> = Vec::new();
    let mut validity = ValidityCounts::default();
    let mut per_angle = Vec::with_capacity(lights.len());
    let mut traced_peak_tau: f64 = 0.0;
    for (angle_index, (light, &angle_deg)) in lights.iter().zip(&options.angles_deg).enumerate() {
        let theta = angle_deg.to_radians();
        let domain = interpolate_domain(ghost, &light.weights);
        let mut angle_sensor_px = Vec::new();
        for (wavelength, path) in tracer.paths.iter().enumerate() {
            interpolate_coefficients(ghost, &light.weights, wavelength, &mut coefficients);
            let seed = sample_seed(
                options.seed,
                &[a as u64, b as u64, angle_index as u64, wavelength as u64],
            );
            for [x_p, y_p] in jittered_pupil_samples(options.pupil_samples_per_axis, seed) {
                let predicted = evaluate_outputs(
                    &structure,
                    &coefficients,
                    polynomial_inputs(x_p, y_p),
                    &mut scratch,
                );
                let [x_mm, y_mm] = domain.denormalize(x_p, y_p);
                let trace = path.trace(beam_ray(theta, tracer.entrance_z_mm, x_mm, y_mm));
                let traced_valid = trace.status == RayStatus::ReachedSensor;
                let drawn = predicted_valid(&predicted);
                validity.add(drawn, traced_valid);
                let Some(outputs) = trace.outputs else {
                    continue;
                };
                // Output errors are over the rays the runtime draws and the tracer lights;
                // a ray only one of them counts is a validity disagreement, reported above.
                if !drawn || !is_valid_class(classify_trace(&trace, tracer.sensor_half_mm)) {
                    continue;
                }
                traced_peak_tau = traced_peak_tau.max(outputs.transmittance);
                let errors = RayErrors {
                    sensor_mm: (predicted[2] - outputs.sensor_mm[0])
                        .hypot(predicted[3] - outputs.sensor_mm[1]),
                    aperture: (predicted[0] - outputs.stop_normalized[0])
                        .hypot(predicted[1] - outputs.stop_normalized[1]),
                    tau: (predicted[4] - outputs.transmittance).abs(),
                    rho: (predicted[5] - outputs.relative_radius).abs(),
                };
                angle_sensor_px.push(errors.sensor_mm / mm_per_pixel);
                all.push(errors);
            }
        }
        per_angle.push((angle_deg, OutputErrorStatistics::of(&angle_sensor_px)));
    }
    let peak_tau = if ghost.peak_tau.is_finite() && ghost.peak_tau > 0.0 {
        ghost.peak_tau as f64
    } else {
        traced_peak_tau
    };
    let collect = |f: &dyn Fn(&RayErrors) -> f64| -> OutputErrorStatistics {
        OutputErrorStatistics::of(&all.iter().map(f).collect::<Vec<f64>>())
    };
    let sensor_mm = collect(&|e| e.sensor_mm);
    GhostHeldOutError {
        ghost: (a, b),
        sensor_mm,
        sensor_px: sensor_mm.scaled(1.0 / mm_per_pixel),
        aperture: collect(&|e| e.aperture),
        tau_relative: if peak_tau > 0.0 {
            collect(&|e| e.tau / peak_tau)
        } else {
            collect(&|e| e.tau)
        },
        rho: collect(&|e| e.rho),
        predicted_valid_traced_clipped: validity.predicted_valid_traced_clipped_rate(),
        predicted_invalid_traced_valid: validity.predicted_invalid_traced_valid_rate(),
        per_angle,
        validity,
    }
}
