//! The validity class of a traced ray (DESIGN.md, per-sample classes).
//!
//! - Interior: reached the sensor, and every aperture ratio (ρ and the stop radius) is below
//!   [`BOUNDARY_RATIO`].
//! - Boundary: reached the sensor with an aperture ratio in [`BOUNDARY_RATIO`], 1]: the
//!   edge of the ghost's valid region is where one of these ratios reaches 1.
//! - Exterior: clipped, but every ratio is at most [`EXTERIOR_RATIO`]: its unclipped outputs
//!   continue the valid region smoothly, so the fit uses them.
//! - Invalid: clipped beyond that, missed an interface, or totally reflected.

use flarefit_lenses::{RayStatus, RayTrace};
use flarefit_schemas::dataset::{InvalidReason, SampleClass};

/// Aperture ratio above which a valid ray counts as boundary.
pub const BOUNDARY_RATIO: f64 = 0.95;
/// Largest aperture ratio of a clipped ray that still counts as exterior.
pub const EXTERIOR_RATIO: f64 = 1.5;

/// The largest aperture ratio of a ray: max(ρ, stop radius).
pub fn aperture_ratio(stop_normalized: [f64; 2], relative_radius: f64) -> f64 {
    stop_normalized[0].hypot(stop_normalized[1]).max(relative_radius)
}

/// Classifies one traced ray.
pub fn classify_trace(trace: &RayTrace) -> SampleClass {
    let Some(outputs) = trace.outputs else {
        return match trace.unbounded_status {
            RayStatus::TotalInternalReflection { .. } => SampleClass::Invalid(InvalidReason::TotalInternalReflection),
            _ => SampleClass::Invalid(InvalidReason::Missed),
        };
    };
    let ratio = aperture_ratio(outputs.stop_normalized, outputs.relative_radius);
    match trace.status {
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
