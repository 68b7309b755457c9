//! What one traced ray reports: its status and its outputs (DESIGN.md, "Per-ray outputs").

use crate::vector3::Vector3;

/// How a ray's trip ended. Interface indices are 0-based in lens-file order, counting the
/// stop; `interface == interface_count` means the sensor (or object) plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RayStatus {
    /// Reached the end plane inside every clear aperture.
    ReachedSensor,
    /// Missed interface `interface` (no intersection on its vertex cap).
    Missed {
        /// The interface missed.
        interface: usize,
    },
    /// Total internal reflection where the path needs a refraction.
    TotalInternalReflection {
        /// The interface.
        interface: usize,
    },
    /// Landed outside the clear semi-aperture (or the stop) of `interface`.
    Clipped {
        /// The first interface that clips the ray.
        interface: usize,
    },
}

impl RayStatus {
    /// A short word for reports: `sensor`, `missed`, `tir`, `clipped`.
    pub fn kind_name(&self) -> &'static str {
        match self {
            RayStatus::ReachedSensor => "sensor",
            RayStatus::Missed { .. } => "missed",
            RayStatus::TotalInternalReflection { .. } => "tir",
            RayStatus::Clipped { .. } => "clipped",
        }
    }

    /// The interface the status names, if any.
    pub fn interface(&self) -> Option<usize> {
        match self {
            RayStatus::ReachedSensor => None,
            RayStatus::Missed { interface }
            | RayStatus::TotalInternalReflection { interface }
            | RayStatus::Clipped { interface } => Some(*interface),
        }
    }
}

/// The per-ray outputs of DESIGN.md, for the ray as traced with unbounded apertures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayOutputs {
    /// (x_a, y_a): where the ray first crosses the stop, divided by its semi-aperture.
    pub stop_normalized: [f64; 2],
    /// (x_s, y_s): where it meets the end plane (the sensor), mm.
    pub sensor_mm: [f64; 2],
    /// τ: product of the transmittances of every refraction and the reflectances of the
    /// two ghost bounces.
    pub transmittance: f64,
    /// The largest squared ratio of ray height to clear semi-aperture per rim group of the
    /// path (see [`crate::RimGroups`]; 0 for a group without rims), over the non-stop
    /// interfaces met. The stop is judged by (x_a, y_a).
    pub rim_ratios_squared: [f64; crate::RIM_GROUP_COUNT],
    /// The point on the end plane, mm.
    pub end_point: Vector3,
    /// The unit direction on arrival at the end plane.
    pub end_direction: Vector3,
}

impl RayOutputs {
    /// ρ: the largest ratio of ray height to clear semi-aperture over the non-stop
    /// interfaces met (ρ > 1: clipped by a lens rim), the root of the largest group's
    /// squared ratio.
    pub fn relative_radius(&self) -> f64 {
        self.rim_ratios_squared
            .iter()
            .fold(0.0f64, |a, &b| a.max(b))
            .sqrt()
    }
}

/// The result of tracing one ray.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayTrace {
    /// What the physical ray did: the first clip, miss or TIR along the path, or success.
    pub status: RayStatus,
    /// What the ray does if every semi-aperture were unbounded: `ReachedSensor`, or the miss
    /// or TIR that ends it.
    pub unbounded_status: RayStatus,
    /// The outputs of the unbounded ray; `None` when it missed or was totally reflected.
    /// For a clipped ray these are what it would have done, so that fits stay smooth.
    pub outputs: Option<RayOutputs>,
}

impl RayTrace {
    /// The outputs when the physical ray reached the sensor.
    pub fn valid_outputs(&self) -> Option<&RayOutputs> {
        match self.status {
            RayStatus::ReachedSensor => self.outputs.as_ref(),
            _ => None,
        }
    }
}
