//! A quick on-axis brightness estimate of a ghost, used to rank ghosts for people
//! (`flarefit lens ghosts`). It traces an on-axis beam over the entrance pupil.
//!
//! Estimate = mean τ of the rays that reach the sensor × (their entrance area ÷ the area
//! of their spot on the sensor): the mean irradiance of the ghost relative to the beam's
//! irradiance. The spot area is floored at (1e-3 × sensor diagonal)² so a ghost focused on
//! the sensor stays finite.

use crate::batch_trace::{trace_beam_grid, EntranceGrid};
use crate::ghost_enumeration::Ghost;
use crate::optical_system::OpticalSystem;
use crate::paraxial::paraxial_properties;
use crate::ray_path::RayPath;
use crate::ray_trace_result::RayStatus;
use crate::sequential_trace::PreparedPath;

/// The brightness estimate of one ghost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GhostIntensity {
    /// The ghost.
    pub ghost: Ghost,
    /// Relative irradiance on the sensor (1 = the unobstructed beam).
    pub relative_irradiance: f64,
    /// Mean τ of the rays that reach the sensor.
    pub mean_transmittance: f64,
    /// Fraction of the pupil's rays that reach the sensor.
    pub valid_fraction: f64,
    /// RMS radius of the spot on the sensor, mm.
    pub spot_rms_radius_mm: f64,
}

/// Estimates the on-axis brightness of `ghost` at `wavelength_nm` with an n × n ray grid
/// over the entrance pupil.
pub fn estimate_ghost_intensity(
    system: &OpticalSystem,
    ghost: Ghost,
    wavelength_nm: f64,
    samples_per_side: usize,
) -> GhostIntensity {
    let pupil = paraxial_properties(system, wavelength_nm).entrance_pupil_radius_mm;
    let radius = if pupil.is_finite() && pupil > 0.0 {
        pupil.min(system.interfaces[0].semi_aperture_mm)
    } else {
        system.interfaces[0].semi_aperture_mm
    };
    let grid = EntranceGrid::centred(radius, samples_per_side.max(2));
    let path = PreparedPath::new(
        system,
        &RayPath::ghost(system.interface_count(), ghost),
        wavelength_nm,
    );
    let entrance_z = system.entrance_plane_z_mm();
    let traces = trace_beam_grid(&path, 0.0, entrance_z, &grid);
    let n = grid.samples_per_side;
    let cell = (2.0 * radius / (n - 1) as f64).powi(2);
    let (mut count, mut in_pupil, mut tau_sum) = (0usize, 0usize, 0.0);
    let (mut sx, mut sy, mut sxx) = (0.0, 0.0, 0.0);
    for (index, trace) in traces.iter().enumerate() {
        let [x, y] = grid.position_mm(index % n, index / n);
        if x * x + y * y > radius * radius {
            continue;
        }
        in_pupil += 1;
        if trace.status != RayStatus::ReachedSensor {
            continue;
        }
        let Some(out) = trace.outputs else { continue };
        count += 1;
        tau_sum += out.transmittance;
        sx += out.sensor_mm[0];
        sy += out.sensor_mm[1];
        sxx += out.sensor_mm[0].powi(2) + out.sensor_mm[1].powi(2);
    }
    if count == 0 {
        return GhostIntensity {
            ghost,
            relative_irradiance: 0.0,
            mean_transmittance: 0.0,
            valid_fraction: 0.0,
            spot_rms_radius_mm: 0.0,
        };
    }
    let c = count as f64;
    let spot_rms = ((sxx / c) - (sx / c).powi(2) - (sy / c).powi(2))
        .max(0.0)
        .sqrt();
    let diagonal = system.sensor_size_mm[0].hypot(system.sensor_size_mm[1]);
    let floor = 1e-3 * diagonal;
    // A uniform disc of radius a has RMS radius a/√2.
    let spot_area = std::f64::consts::PI * 2.0 * spot_rms.max(floor).powi(2);
    let mean_tau = tau_sum / c;
    GhostIntensity {
        ghost,
        relative_irradiance: mean_tau * c * cell / spot_area,
        mean_transmittance: mean_tau,
        valid_fraction: c / in_pupil.max(1) as f64,
        spot_rms_radius_mm: spot_rms,
    }
}
