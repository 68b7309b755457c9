//! The fitted coefficient table: for every ghost of a lens, sparse polynomials in the
//! normalized entrance-plane position that predict the per-ray outputs, one coefficient
//! set per angle zone and wavelength.
//!
//! File layout: `b"FLRFTBL\0" | format version u32 (4) | payload length u64 | payload |
//! CRC-32 u32` of everything before it, all little endian; the payload is the bincode
//! encoding (see [`crate::codec`]) of [`CoefficientTable`].
//!
//! Loading checks, in order and before trusting anything: the file size, magic, version,
//! payload length against the real byte count, CRC, bincode decoding under a byte limit
//! derived from the payload length, then every semantic rule (array lengths against zones ×
//! wavelengths × outputs × terms, exponent bounds, term indices, finite values, sorted and
//! evenly spaced zone angles). Every failure is a [`TableError`] naming the file and the
//! field; no input bytes make it panic.
//!
//! Size: the only array sized zones × wavelengths × terms is the coefficients. They are
//! stored as integers times a per-output quantization step chosen from an error bound
//! (`coefficient_quantization`), predicted linearly across zones and Rice-coded in blocks of
//! 16 zones (`coefficient_stream`, `rice_block`): about half a byte each on the reference
//! tables instead of 4. Per zone a ghost stores a domain (4 × f32), a flag, and 16-bit
//! statistics (`zone_statistics_precision`): one RMSE per output, a condition number and a
//! valid fraction (42 bytes with an `Ok` flag).

mod bit_stream;
mod coefficient_quantization;
mod coefficient_stream;
mod coefficient_table_file;
mod encoded_ghost_table;
mod ghost_table;
mod ghost_table_parts;
mod ghost_table_quantization;
mod half_float;
mod outputs;
mod rice_block;
mod sampling_domain;
mod table_error;
mod table_header;
mod table_summary;
mod table_with_sidecar;
mod validation_problem;
mod zone_flag;
mod zone_statistics_precision;

#[cfg(test)]
pub(crate) mod test_tables;
#[cfg(test)]
mod tests_adversarial;
#[cfg(test)]
mod tests_corruption;
#[cfg(test)]
mod tests_round_trip;
#[cfg(test)]
mod tests_size;

pub use coefficient_quantization::{
    monomial_bound, quantization_error_bound, step_for_error_bound, MAX_QUANTIZED_MAGNITUDE,
};
pub use coefficient_table_file::{
    CoefficientTable, IN_MEMORY_TABLE_NAME, MAX_TABLE_PAYLOAD_BYTES, TABLE_FILE_EXTENSION,
    TABLE_FRAME,
};
pub use ghost_table::{GhostTable, MAX_MONOMIALS, MAX_MONOMIAL_EXPONENT, NO_RIM_INTERFACE};
pub use ghost_table_parts::GhostTableParts;
pub use outputs::{
    largest_rim_ratio_squared, relative_radius_of, Output, DEDICATED_RIM_COUNT,
    FIRST_RIM_RATIO_OUTPUT, INPUT_NAMES, OUTPUT_COUNT, OUTPUT_NAMES, RIM_RATIO_COUNT,
};
pub use sampling_domain::SamplingDomain;
pub use table_error::TableError;
pub use table_header::{
    uniform_zone_angles_deg, TableHeader, MAX_WAVELENGTHS, MAX_ZONES, MAX_ZONE_ANGLE_DEG,
    MAX_ZONE_GAP_HALVINGS, ZONE_ANGLE_TOLERANCE,
};
pub use table_summary::sidecar_path;
pub use table_with_sidecar::SidecarState;
pub use validation_problem::ValidationProblem;
pub use zone_flag::ZoneFlag;

pub(crate) use table_header::{validate_wavelengths, validate_zone_angles};
pub(crate) use validation_problem::{require, require_finite, require_in_range, require_length};
