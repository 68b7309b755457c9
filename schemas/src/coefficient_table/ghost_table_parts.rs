//! Building a [`GhostTable`] from nested, per-zone data as the fitter produces it.

use super::ghost_table::GhostTable;
use super::outputs::OUTPUT_COUNT;
use super::sampling_domain::SamplingDomain;
use super::table_header::TableHeader;
use super::validation_problem::{require_length, ValidationProblem};
use super::zone_flag::ZoneFlag;

/// The fields of a [`GhostTable`] with coefficients and RMSE nested by index instead of
/// flattened; see [`GhostTable`] for the meaning and units of each field.
#[derive(Debug, Clone, PartialEq)]
pub struct GhostTableParts {
    /// `[a, b]`, `a > b`.
    pub interfaces: [u16; 2],
    /// One per zone.
    pub domains: Vec<SamplingDomain>,
    /// Distinct monomials.
    pub monomials: Vec<[u8; 4]>,
    /// The dedicated rim outputs' interfaces (see [`GhostTable::rim_interfaces`]).
    pub rim_interfaces: [u16; crate::coefficient_table::DEDICATED_RIM_COUNT],
    /// Eight term lists, indices into `monomials`.
    pub output_terms: Vec<Vec<u16>>,
    /// `coefficients[zone][wavelength][output][term]`.
    pub coefficients: Vec<Vec<Vec<Vec<f32>>>>,
    /// Quantization step per output (output units, ≥ 0; 0 = lossless): `from_parts`
    /// rounds the coefficients onto these grids.
    pub coefficient_steps: [f32; OUTPUT_COUNT],
    /// `rmse[zone][output]`.
    pub rmse: Vec<[f32; OUTPUT_COUNT]>,
    /// One per zone.
    pub zone_flags: Vec<ZoneFlag>,
    /// One per zone.
    pub zone_condition: Vec<f32>,
    /// Largest `tau`.
    pub peak_tau: f32,
    /// Brightness rank.
    pub energy_rank: f32,
    /// One per zone.
    pub valid_fraction: Vec<f32>,
}

impl GhostTable {
    /// Flattens `parts` after checking that every nested length agrees with `header` and
    /// `parts.output_terms`, rounds the coefficients onto `parts.coefficient_steps` and the
    /// per-zone statistics to their stored precision
    /// ([`GhostTable::round_zone_statistics`]), then validates the result like a loaded
    /// ghost.
    pub fn from_parts(
        parts: GhostTableParts,
        header: &TableHeader,
    ) -> Result<GhostTable, ValidationProblem> {
        let label = format!("ghost ({},{})", parts.interfaces[0], parts.interfaces[1]);
        let coefficients =
            flatten_coefficients(&parts.coefficients, &parts.output_terms, header, &label)?;
        let mut ghost = GhostTable {
            interfaces: parts.interfaces,
            domains: parts.domains,
            monomials: parts.monomials,
            rim_interfaces: parts.rim_interfaces,
            output_terms: parts.output_terms,
            coefficients,
            coefficient_steps: vec![0.0; OUTPUT_COUNT],
            rmse: parts.rmse.iter().flatten().copied().collect(),
            zone_flags: parts.zone_flags,
            zone_condition: parts.zone_condition,
            peak_tau: parts.peak_tau,
            energy_rank: parts.energy_rank,
            valid_fraction: parts.valid_fraction,
        };
        ghost.requantize(&parts.coefficient_steps)?;
        ghost.round_zone_statistics();
        ghost.validate(header)?;
        Ok(ghost)
    }
}

/// `[zone][wavelength][output][term]` nested vectors in one flat vector, in that order.
fn flatten_coefficients(
    nested: &[Vec<Vec<Vec<f32>>>],
    output_terms: &[Vec<u16>],
    header: &TableHeader,
    label: &str,
) -> Result<Vec<f32>, ValidationProblem> {
    let zones = header.zone_count();
    let wavelengths = header.wavelength_count();
    require_length(
        output_terms.len(),
        OUTPUT_COUNT,
        || format!("{label}.output_terms"),
        || "one list per output".into(),
    )?;
    require_length(
        nested.len(),
        zones,
        || format!("{label}.coefficients"),
        || format!("one entry per zone ({zones} zones)"),
    )?;
    let total_terms: usize = output_terms.iter().map(Vec::len).sum();
    let mut flat = Vec::with_capacity(zones * wavelengths * total_terms);
    for (zone, per_wavelength) in nested.iter().enumerate() {
        require_length(
            per_wavelength.len(),
            wavelengths,
            || format!("{label}.coefficients[{zone}]"),
            || format!("one entry per wavelength ({wavelengths} wavelengths)"),
        )?;
        for (wavelength, per_output) in per_wavelength.iter().enumerate() {
            require_length(
                per_output.len(),
                OUTPUT_COUNT,
                || format!("{label}.coefficients[{zone}][{wavelength}]"),
                || "one entry per output".into(),
            )?;
            for (output, terms) in per_output.iter().enumerate() {
                require_length(
                    terms.len(),
                    output_terms[output].len(),
                    || format!("{label}.coefficients[{zone}][{wavelength}][{output}]"),
                    || format!("one per term of output {output} (output_terms[{output}])"),
                )?;
                flat.extend_from_slice(terms);
            }
        }
    }
    Ok(flat)
}
