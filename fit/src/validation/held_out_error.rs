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
use flarefit_runtime::coefficient_interpolation::interpolate_domain;
use flarefit_runtime::monomial_evaluation::EvaluationScratch;
use flarefit_runtime::zone_blend_evaluation::{evaluate_zone_blend, zone_terms, ZoneTerm};
use flarefit_runtime::{GhostStructure, InterpolationMode, Light, PreparedLight, SensorMapping};
use flarefit_schemas::coefficient_table::{relative_radius_of, CoefficientTable, GhostTable};
use rayon::prelude::*;
use serde::Serialize;

use super::held_out_sampling::{jittered_pupil_samples, ring_pupil_samples, sample_seed};
pub use super::output_error_statistics::OutputErrorStatistics;
use super::validity_agreement::{predicted_valid, ValidityCounts};
use crate::training::sample_classification::{lands_on_sensor, SENSOR_MARGIN};
use crate::training::GhostTracer;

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
    /// Validity on the sensor, as shares of the ghost's traced τ: light lost (traced on the
    /// sensor, not drawn, inside the domain or outside it) and light added (drawn where the
    /// tracer clips).
    pub sensor_validity: SensorValidity,
    /// The held-out ray with the largest sensor error, to reproduce with `flarefit trace`.
    pub worst_ray: Option<WorstRay>,
    /// The held-out angle with the most validity disagreement on the sensor (lost plus
    /// spurious flux), `None` when no angle has any.
    pub worst_validity_angle: Option<WorstValidityAngle>,
}

/// Where a ghost's validity disagreement on the sensor concentrates: the held-out angle
/// whose lost plus spurious flux is largest.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WorstValidityAngle {
    /// Incidence angle, degrees.
    pub angle_deg: f64,
    /// Lost plus spurious flux at this angle, share of the ghost's traced flux over every
    /// held-out angle (so it is the part of the ghost's validity figure this angle brings).
    pub share_of_ghost: f64,
    /// The same as a share of the traced flux at this angle alone (0 when nothing is
    /// traced there: light drawn where the ghost has none).
    pub share_of_angle: f64,
}

/// Validity counted where it shows: on the sensor, weighted by τ.
///
/// Held-out rays cover the blended domain and a ring around it
/// ([`DOMAIN_RING_SCALE`] times its size); a ray in the ring is never drawn, so light the
/// tracer delivers there counts as lost. Each ray weighs τ × its cell's entrance-plane
/// area (mm²), so the shares are shares of flux.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct SensorValidity {
    /// Traced flux on the sensor (within its margin), Σ τ · area over angles and
    /// wavelengths, mm², divided by the number of (angle, wavelength) pairs: the mean flux
    /// per light of unit irradiance.
    pub traced_flux_mm2: f64,
    /// Share of the traced flux the runtime does not draw.
    pub lost_share: f64,
    /// Of that share, the part outside the blended domain (the runtime's ray grid never
    /// reaches it).
    pub lost_outside_domain_share: f64,
    /// Drawn flux (predicted τ) landing on the sensor where the tracer clips, as a share of
    /// the traced flux.
    pub spurious_share: f64,
    /// The lost share inside the domain, by the predicted output that hid the ray.
    pub lost_by_cause: ValidityCauses,
    /// The spurious share, by what the tracer did to the ray.
    pub spurious_by_cause: ValidityCauses,
}

/// A validity disagreement split by cause, as shares of the ghost's traced flux on the
/// sensor. For lost light the cause is the predicted output that hid a traced ray (checked
/// in this order: stop, rims, τ); for spurious light it is where the tracer stopped the ray.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct ValidityCauses {
    /// The aperture stop: predicted outside the unit disk (lost), or clipped there (spurious).
    pub stop: f64,
    /// A rim other than the stop: predicted ρ > 1 (lost), or clipped there (spurious).
    pub rims: f64,
    /// Lost: predicted τ ≤ 0 (a zone the ghost does not reach). Spurious: the traced ray
    /// missed an interface or was totally reflected, which no output predicts.
    pub other: f64,
}

impl SensorValidity {
    /// Lost plus spurious: the validity disagreement on the sensor.
    pub fn disagreement_share(&self) -> f64 {
        self.lost_share + self.spurious_share
    }
}

/// One held-out ray, as `flarefit trace` takes it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WorstRay {
    /// Incidence angle, degrees.
    pub angle_deg: f64,
    /// Wavelength, nm.
    pub wavelength_nm: f64,
    /// Ray origin on the entrance plane (x, y, z), mm, lens frame.
    pub origin_mm: [f64; 3],
    /// Beam direction (0, sin θ, cos θ).
    pub direction: [f64; 3],
    /// Sensor position error, pixels.
    pub sensor_error_px: f64,
    /// Predicted sensor position, mm.
    pub predicted_sensor_mm: [f64; 2],
    /// Traced sensor position, mm.
    pub traced_sensor_mm: [f64; 2],
}

impl WorstRay {
    /// The `flarefit trace` command line that reproduces this ray on `lens` for `ghost`.
    pub fn trace_command(&self, lens: &str, ghost: (usize, usize)) -> String {
        let [x, y, z] = self.origin_mm;
        let [dx, dy, dz] = self.direction;
        format!(
            "flarefit trace {lens} --ghost {},{} --wavelength {} --origin {x:.6},{y:.6},{z:.6} --direction {dx:.9},{dy:.9},{dz:.9}",
            ghost.0, ghost.1, self.wavelength_nm
        )
    }
}

/// The ring of held-out rays around the blended domain reaches this multiple of the
/// domain's half size (normalized coordinates in [−1.25, 1.25]²).
pub const DOMAIN_RING_SCALE: f64 = 1.25;

/// Measures every ghost of `table` against the exact tracer of `system`, with the runtime's
/// default zone blend (the cubic).
pub fn measure_held_out_error(
    system: &OpticalSystem,
    table: &CoefficientTable,
    options: &HeldOutOptions,
) -> Result<Vec<GhostHeldOutError>> {
    measure_held_out_error_with(system, table, options, InterpolationMode::default())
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
    let mut terms: Vec<ZoneTerm<f64>> = Vec::new();
    let mut scratch = EvaluationScratch::<f64>::default();
    let mut all: Vec<RayErrors> = Vec::new();
    let mut validity = ValidityCounts::default();
    let mut per_angle = Vec::with_capacity(lights.len());
    let mut traced_peak_tau: f64 = 0.0;
    let mut flux = FluxTally::default();
    let mut worst_ray: Option<WorstRay> = None;
    // Per angle: (angle, traced flux, lost + spurious flux), from the tally's growth.
    let mut per_angle_flux: Vec<(f64, f64, f64)> = Vec::with_capacity(lights.len());
    let n = options.pupil_samples_per_axis;
    for (angle_index, (light, &angle_deg)) in lights.iter().zip(&options.angles_deg).enumerate() {
        let (traced_before, disagreement_before) = (flux.traced, flux.disagreement());
        let theta = angle_deg.to_radians();
        let domain = interpolate_domain(ghost, &light.weights);
        let half_area_mm2 = 0.25
            * (domain.x_max_mm - domain.x_min_mm) as f64
            * (domain.y_max_mm - domain.y_min_mm) as f64;
        let mut angle_sensor_px = Vec::new();
        for (wavelength, path) in tracer.paths.iter().enumerate() {
            zone_terms(ghost, &light.weights, wavelength, &mut terms);
            let seed = sample_seed(
                options.seed,
                &[a as u64, b as u64, angle_index as u64, wavelength as u64],
            );
            let inside = jittered_pupil_samples(n, seed);
            let ring = ring_pupil_samples(n, DOMAIN_RING_SCALE, seed ^ 0x5249_4E47);
            let inside_area = half_area_mm2 * (2.0 / n as f64).powi(2);
            let ring_area =
                half_area_mm2 * (2.0 * DOMAIN_RING_SCALE / ring.per_axis as f64).powi(2);
            for [x_p, y_p] in ring.samples {
                let [x_mm, y_mm] = domain.denormalize(x_p, y_p);
                let trace = path.trace(beam_ray(theta, tracer.entrance_z_mm, x_mm, y_mm));
                if let Some(outputs) = trace.outputs {
                    if trace.status == RayStatus::ReachedSensor
                        && lands_on_sensor(outputs.sensor_mm, tracer.sensor_half_mm)
                    {
                        flux.traced += outputs.transmittance * ring_area;
                        flux.lost_outside += outputs.transmittance * ring_area;
                    }
                }
            }
            for [x_p, y_p] in inside {
                let [x_mm, y_mm] = domain.denormalize(x_p, y_p);
                let predicted = evaluate_zone_blend(&structure, &terms, [x_mm, y_mm], &mut scratch);
                let trace = path.trace(beam_ray(theta, tracer.entrance_z_mm, x_mm, y_mm));
                let traced_valid = trace.status == RayStatus::ReachedSensor;
                let drawn = predicted_valid(&predicted);
                validity.add(drawn, traced_valid);
                let predicted_on_sensor = predicted[2].abs()
                    <= SENSOR_MARGIN * tracer.sensor_half_mm[0]
                    && predicted[3].abs() <= SENSOR_MARGIN * tracer.sensor_half_mm[1];
                if drawn && !traced_valid && predicted_on_sensor && predicted[4].is_finite() {
                    let drawn_flux = predicted[4].max(0.0) * inside_area;
                    flux.spurious += drawn_flux;
                    let cause = match trace.status {
                        RayStatus::Clipped { interface } if interface == system.stop_index => {
                            &mut flux.spurious_by_cause.stop
                        }
                        RayStatus::Clipped { .. } => &mut flux.spurious_by_cause.rims,
                        _ => &mut flux.spurious_by_cause.other,
                    };
                    *cause += drawn_flux;
                }
                let Some(outputs) = trace.outputs else {
                    continue;
                };
                let on_sensor =
                    traced_valid && lands_on_sensor(outputs.sensor_mm, tracer.sensor_half_mm);
                if on_sensor {
                    flux.traced += outputs.transmittance * inside_area;
                    if !drawn {
                        let lost_flux = outputs.transmittance * inside_area;
                        flux.lost_inside += lost_flux;
                        let cause = if predicted[0].hypot(predicted[1]) > 1.0 {
                            &mut flux.lost_by_cause.stop
                        } else if relative_radius_of(&predicted) > 1.0 {
                            &mut flux.lost_by_cause.rims
                        } else {
                            &mut flux.lost_by_cause.other
                        };
                        *cause += lost_flux;
                    }
                }
                // Output errors are over the rays the runtime draws and the tracer lights;
                // a ray only one of them counts is a validity disagreement, reported above.
                if !drawn || !on_sensor {
                    continue;
                }
                traced_peak_tau = traced_peak_tau.max(outputs.transmittance);
                let errors = RayErrors {
                    sensor_mm: (predicted[2] - outputs.sensor_mm[0])
                        .hypot(predicted[3] - outputs.sensor_mm[1]),
                    aperture: (predicted[0] - outputs.stop_normalized[0])
                        .hypot(predicted[1] - outputs.stop_normalized[1]),
                    tau: (predicted[4] - outputs.transmittance).abs(),
                    rho: (relative_radius_of(&predicted) - outputs.relative_radius()).abs(),
                };
                let error_px = errors.sensor_mm / mm_per_pixel;
                if worst_ray.is_none_or(|w| !(error_px <= w.sensor_error_px)) {
                    worst_ray = Some(WorstRay {
                        angle_deg,
                        wavelength_nm: wavelengths[wavelength],
                        origin_mm: [x_mm, y_mm, tracer.entrance_z_mm],
                        direction: [0.0, theta.sin(), theta.cos()],
                        sensor_error_px: error_px,
                        predicted_sensor_mm: [predicted[2], predicted[3]],
                        traced_sensor_mm: outputs.sensor_mm,
                    });
                }
                angle_sensor_px.push(error_px);
                all.push(errors);
            }
        }
        per_angle.push((angle_deg, OutputErrorStatistics::of(&angle_sensor_px)));
        per_angle_flux.push((
            angle_deg,
            flux.traced - traced_before,
            flux.disagreement() - disagreement_before,
        ));
    }
    let pairs = (lights.len() * tracer.paths.len()).max(1) as f64;
    let share = |value: f64| {
        if flux.traced > 0.0 {
            value / flux.traced
        } else {
            0.0
        }
    };
    let sensor_validity = SensorValidity {
        traced_flux_mm2: flux.traced / pairs,
        lost_share: share(flux.lost_inside + flux.lost_outside),
        lost_outside_domain_share: share(flux.lost_outside),
        spurious_share: share(flux.spurious),
        lost_by_cause: flux.lost_by_cause.scaled(share(1.0)),
        spurious_by_cause: flux.spurious_by_cause.scaled(share(1.0)),
    };
    let worst_validity_angle = per_angle_flux
        .iter()
        .filter(|(_, _, disagreement)| *disagreement > 0.0)
        .fold(None::<&(f64, f64, f64)>, |worst, item| match worst {
            Some(w) if w.2 >= item.2 => Some(w),
            _ => Some(item),
        })
        .map(|&(angle_deg, traced, disagreement)| WorstValidityAngle {
            angle_deg,
            share_of_ghost: share(disagreement),
            share_of_angle: if traced > 0.0 {
                disagreement / traced
            } else {
                0.0
            },
        });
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
        sensor_validity,
        worst_ray,
        worst_validity_angle,
    }
}

/// Flux sums of one ghost (Σ τ · entrance area, mm²).
#[derive(Default)]
struct FluxTally {
    traced: f64,
    lost_inside: f64,
    lost_outside: f64,
    spurious: f64,
    lost_by_cause: ValidityCauses,
    spurious_by_cause: ValidityCauses,
}

impl FluxTally {
    /// Lost (inside the domain and outside it) plus spurious flux so far.
    fn disagreement(&self) -> f64 {
        self.lost_inside + self.lost_outside + self.spurious
    }
}

impl ValidityCauses {
    fn scaled(self, factor: f64) -> ValidityCauses {
        ValidityCauses {
            stop: self.stop * factor,
            rims: self.rims * factor,
            other: self.other * factor,
        }
    }
}
