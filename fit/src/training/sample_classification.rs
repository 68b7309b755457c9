//! The validity class of a traced ray (DESIGN.md, "Sample classes").
//!
//! - Interior: reached the sensor, and every aperture ratio (ρ and the stop radius) is below
//!   [`BOUNDARY_RATIO`].
//! - Boundary: reached the sensor with an aperture ratio in [`BOUNDARY_RATIO`], 1]: the
//!   edge of the ghost's valid region is where one of these ratios reaches 1.
//! - Exterior: clipped, but every ratio is at most [`EXTERIOR_RATIO`]: its unclipped outputs
//!   continue the valid region smoothly, so the fit uses them. A ray that passes every
//!   aperture but lands outside the sensor (beyond [`FITTED_SENSOR_MARGIN`]) is exterior too: it
//!   lights nothing, so it must not spend the polynomial's terms.
//! - Invalid: clipped beyond that, missed an interface, or totally reflected.

use flarefit_lenses::{RayStatus, RayTrace};
use flarefit_schemas::dataset::{InvalidReason, SampleClass};

/// Aperture ratio above which a valid ray counts as boundary.
pub const BOUNDARY_RATIO: f64 = 0.95;
/// Largest aperture ratio of a clipped ray that still counts as exterior.
pub const EXTERIOR_RATIO: f64 = 1.5;
/// Rays landing within this factor of the sensor's half width and half height still count
/// as on the sensor (quads straddling the edge need their outer corners).
pub const SENSOR_MARGIN: f64 = 1.1;
/// Rays landing within this factor of the sensor's half size count as valid for fitting:
/// a ghost that leaves the sensor as the light turns crosses [`SENSOR_MARGIN`] between two
/// zone centres, and the polynomials of both zones must hold there, so the fit keeps full
/// weight a little further out (itoh-zoom@mid and heliar-tronnier lost rays by hundreds of
/// pixels right at the 1.1 margin when the fit ended there).
pub const FITTED_SENSOR_MARGIN: f64 = 1.3;

/// Whether a point on the sensor plane (mm) lies within [`SENSOR_MARGIN`] of the sensor.
pub fn lands_on_sensor(sensor_mm: [f64; 2], sensor_half_mm: [f64; 2]) -> bool {
    sensor_mm[0].abs() <= SENSOR_MARGIN * sensor_half_mm[0]
        && sensor_mm[1].abs() <= SENSOR_MARGIN * sensor_half_mm[1]
}

/// The largest aperture ratio of a ray: max(ρ, stop radius).
pub fn aperture_ratio(stop_normalized: [f64; 2], relative_radius: f64) -> f64 {
    stop_normalized[0]
        .hypot(stop_normalized[1])
        .max(relative_radius)
}

/// Classifies one traced ray; `sensor_half_mm` is the sensor's half width and half height.
pub fn classify_trace(trace: &RayTrace, sensor_half_mm: [f64; 2]) -> SampleClass {
    let Some(outputs) = trace.outputs else {
        return match trace.unbounded_status {
            RayStatus::TotalInternalReflection { .. } => {
                SampleClass::Invalid(InvalidReason::TotalInternalReflection)
            }
            _ => SampleClass::Invalid(InvalidReason::Missed),
        };
    };
    let ratio = aperture_ratio(outputs.stop_normalized, outputs.relative_radius());
    let on_sensor = outputs.sensor_mm[0].abs() <= FITTED_SENSOR_MARGIN * sensor_half_mm[0]
        && outputs.sensor_mm[1].abs() <= FITTED_SENSOR_MARGIN * sensor_half_mm[1];
    match trace.status {
        RayStatus::ReachedSensor if !on_sensor => SampleClass::Exterior,
        RayStatus::ReachedSensor if ratio < BOUNDARY_RATIO => SampleClass::Interior,
        RayStatus::ReachedSensor => SampleClass::Boundary,
        _ if ratio <= EXTERIOR_RATIO && outputs.transmittance.is_finite() => SampleClass::Exterior,
        _ => SampleClass::Invalid(InvalidReason::Clipped),
    }
}

/// True for the classes that count as valid (the ray lights the sensor).
pub fn is_valid_class(class: SampleClass) -> bool {
    matches!(class, SampleClass::Interior | SampleClass::Boundary)
}
