//! One traced ray of the training data.

use serde::{Deserialize, Serialize};

/// Why a ray gives no usable ghost contribution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum InvalidReason {
    /// Landed outside a clear semi-aperture (ρ > 1) or outside the iris; its outputs are
    /// those of the same path traced without clipping.
    Clipped,
    /// Missed a spherical interface; outputs are undefined.
    Missed,
    /// Total internal reflection where the path needs a refraction; outputs are undefined.
    TotalInternalReflection,
}

/// Validity class of a ray, as the fitter's weights `w_r` use them (DESIGN.md, "Sample classes").
/// The fit crate decides how rays are classified; this format stores the class.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum SampleClass {
    /// A valid ray away from the edge of the ghost's valid region.
    Interior,
    /// A valid ray next to the edge of the valid region.
    Boundary,
    /// A ray that reaches the sensor outside the valid region.
    Exterior,
    /// A ray with no valid ghost contribution.
    Invalid(InvalidReason),
}

impl SampleClass {
    /// Whether the six outputs hold numbers: every class but `Invalid(Missed)` and
    /// `Invalid(TotalInternalReflection)` (whose outputs writers set to NaN and readers
    /// must ignore).
    pub fn has_outputs(self) -> bool {
        !matches!(
            self,
            SampleClass::Invalid(InvalidReason::Missed | InvalidReason::TotalInternalReflection)
        )
    }
}

/// One ray of a block's grid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DatasetSample {
    /// Where the ray crosses the entrance plane, mm, lens frame `[x, y]`.
    pub entrance_mm: [f64; 2],
    /// Polynomial inputs `[x_p, y_p, r_p, 1 − r_p]`: `entrance_mm` normalized over the
    /// block's domain (`SamplingDomain::normalized_inputs`).
    pub inputs: [f64; 4],
    /// Exact outputs in the order of [`crate::coefficient_table::OUTPUT_NAMES`]:
    /// `[x_a, y_a, x_s, y_s, tau, rho_sq_1, rho_sq_2, rho_sq_rest]` (stop semi-apertures, mm,
    /// mm, unitless, squared ratios × 3); for clipped rays the unclipped outputs.
    pub outputs: [f64; crate::coefficient_table::OUTPUT_COUNT],
    /// Validity class.
    pub class: SampleClass,
}
