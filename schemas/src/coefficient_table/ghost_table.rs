//! The fitted polynomials of one ghost: shared monomials, per-output term lists, and
//! coefficients for every zone, wavelength and output.

use std::collections::BTreeMap;

use super::coefficient_quantization::{is_on_grid, MAX_QUANTIZED_MAGNITUDE};
use super::outputs::{OUTPUT_COUNT, OUTPUT_NAMES};
use super::sampling_domain::SamplingDomain;
use super::table_header::TableHeader;
use super::validation_problem::{
    require, require_finite, require_finite_in, require_in_range, require_length, ValidationProblem,
};
use super::zone_flag::ZoneFlag;
use crate::codec::{self, CodecError};

/// Largest exponent of any input in a monomial (the format's bound; the fitter's default
/// limit is 5).
pub const MAX_MONOMIAL_EXPONENT: u8 = 15;

/// The entry of [`GhostTable::rim_interfaces`] of a dedicated rim output without a rim.
pub const NO_RIM_INTERFACE: u16 = u16::MAX;

/// Most distinct monomials per ghost (term indices are `u16`).
pub const MAX_MONOMIALS: usize = 1 << 16;

/// One ghost of a coefficient table.
///
/// Output `o` of zone `z` at wavelength `w` is
/// `Σ_t coefficients_of(z, w, o)[t] · v(monomials[output_terms[o][t]])`, where
/// `v([i, j, k, l]) = x_p^i · y_p^j · r_p^k · (1 − r_p)^l` and the inputs are normalized over
/// `domains[z]`.
///
/// It is serialized as its encoded form (`encoded_ghost_table`), which builds on this type;
/// this type knows nothing of the encoding.
#[derive(Debug, Clone, PartialEq)]
pub struct GhostTable {
    /// Reflecting interfaces `[a, b]`, `a > b`: 0-based indices into the lens file's
    /// interface list, the aperture stop counted. The ray reflects at `a`, then at `b`.
    pub interfaces: [u16; 2],
    /// Sampling domain on the entrance plane, one per zone.
    pub domains: Vec<SamplingDomain>,
    /// The ghost's distinct monomials, each stored once: exponents of
    /// `(x_p, y_p, r_p, 1 − r_p)`, each at most [`MAX_MONOMIAL_EXPONENT`]; every one is
    /// used by at least one output.
    pub monomials: Vec<[u8; 4]>,
    /// The interface (0-based, as `interfaces`) whose squared rim ratio each dedicated rim
    /// output (`rho_sq_1` … `rho_sq_3`) is, or [`NO_RIM_INTERFACE`] for an output without a
    /// rim (always 0); `rho_sq_rest` covers every other rim the path crosses. A tracer reproduces the fitted
    /// outputs with `lenses::RimGroups::with_dedicated`.
    pub rim_interfaces: [u16; crate::coefficient_table::DEDICATED_RIM_COUNT],
    /// For each of the 9 outputs (`x_a, y_a, x_s, y_s, tau`, the squared rim ratios), its
    /// terms: distinct indices into `monomials`, at least one. Term counts may differ
    /// between outputs.
    pub output_terms: Vec<Vec<u16>>,
    /// Coefficients, flattened in order `[zone][wavelength][output][term]`, where output
    /// `o` has `output_terms[o].len()` terms. Use [`GhostTable::coefficients_of`].
    pub coefficients: Vec<f32>,
    /// Quantization step of each output's coefficients, in output units (see
    /// `coefficient_quantization`): every coefficient of output `o` is an integer multiple
    /// of `coefficient_steps[o]`; 0 stores that output's coefficients losslessly.
    pub coefficient_steps: Vec<f32>,
    /// Weighted RMSE of the fit, `[zone][output]`, in output units: stop semi-apertures for
    /// `x_a, y_a`, mm for `x_s, y_s`, absolute for `tau` and `rho`; the largest over
    /// wavelengths.
    /// Stored as bfloat16 (8 significant bits, within 0.4 %); `from_parts` rounds it so.
    pub rmse: Vec<f32>,
    /// Fit outcome per zone.
    pub zone_flags: Vec<ZoneFlag>,
    /// Largest condition number among each zone's least-squares systems (≥ 0; 0 where no
    /// system was solved).
    /// Stored as bfloat16 (8 significant bits, within 0.4 %); `from_parts` rounds it so.
    pub zone_condition: Vec<f32>,
    /// Largest `tau` seen in the training data, unitless in [0, 1].
    pub peak_tau: f32,
    /// Brightness rank: transmitted intensity times sensor area, summed over the angle
    /// range; higher is brighter (≥ 0, comparable between ghosts of one table).
    pub energy_rank: f32,
    /// Share of valid rays in each zone's training grid, in [0, 1].
    /// Stored as an IEEE half rounded down (by less than 2⁻¹¹; a positive share stays
    /// positive);
    /// `from_parts` rounds it so.
    pub valid_fraction: Vec<f32>,
}

impl GhostTable {
    /// `ghost (a,b)`: how problems name this ghost.
    pub fn label(&self) -> String {
        format!("ghost ({},{})", self.interfaces[0], self.interfaces[1])
    }

    /// Number of zones (one domain per zone).
    pub fn zone_count(&self) -> usize {
        self.domains.len()
    }

    /// How many pairs of neighbouring zones (z, z + 1) sample the same domain: between
    /// their centres the runtime's f32 path blends their coefficients once per light
    /// instead of evaluating both zones at every ray (`runtime::normalization_groups`).
    pub fn neighbour_zones_sharing_a_domain(&self) -> usize {
        self.domains.windows(2).filter(|w| w[0] == w[1]).count()
    }

    /// Terms of all outputs together: the coefficients per zone and wavelength.
    pub fn total_terms(&self) -> usize {
        self.output_terms.iter().map(Vec::len).sum()
    }

    /// Number of wavelengths implied by the coefficient count (exact for a validated
    /// ghost; 0 when there are no zones or terms).
    pub fn wavelength_count(&self) -> usize {
        let per_wavelength = self.zone_count().saturating_mul(self.total_terms());
        if per_wavelength == 0 {
            return 0;
        }
        self.coefficients.len() / per_wavelength
    }

    /// Coefficients of `output` (storage index 0..9) in `zone` at `wavelength`, one per
    /// entry of `output_terms[output]`; `None` when an index is out of range.
    pub fn coefficients_of(&self, zone: usize, wavelength: usize, output: usize) -> Option<&[f32]> {
        if zone >= self.zone_count() || wavelength >= self.wavelength_count() {
            return None;
        }
        let terms = self.output_terms.get(output)?.len();
        let before: usize = self.output_terms[..output].iter().map(Vec::len).sum();
        let start = (zone * self.wavelength_count() + wavelength) * self.total_terms() + before;
        self.coefficients.get(start..start + terms)
    }

    /// Monomials of `output`'s terms, in term order; `None` for an output index ≥ 6 or a
    /// term index out of range.
    pub fn monomials_of(&self, output: usize) -> Option<Vec<[u8; 4]>> {
        self.output_terms
            .get(output)?
            .iter()
            .map(|&index| self.monomials.get(index as usize).copied())
            .collect()
    }

    /// Fit RMSE of `output` in `zone`.
    pub fn rmse_of(&self, zone: usize, output: usize) -> Option<f32> {
        if output >= OUTPUT_COUNT {
            return None;
        }
        self.rmse.get(zone * OUTPUT_COUNT + output).copied()
    }

    /// Bytes of this ghost's encoding inside a table payload.
    pub fn byte_size(&self) -> Result<usize, CodecError> {
        codec::encoded_size(self)
    }

    /// Checks every rule in the field documentation against `header`: lengths first, then
    /// monomials and terms, then values.
    pub fn validate(&self, header: &TableHeader) -> Result<(), ValidationProblem> {
        let label = self.label();
        require(
            self.interfaces[0] > self.interfaces[1],
            || format!("{label}.interfaces"),
            || {
                format!(
                    "first interface {} must be after the second {}",
                    self.interfaces[0], self.interfaces[1]
                )
            },
        )?;
        self.validate_lengths(header, &label)?;
        self.validate_monomials(&label)?;
        self.validate_output_terms(&label)?;
        require_length(
            self.coefficients.len(),
            header
                .zone_count()
                .saturating_mul(header.wavelength_count())
                .saturating_mul(self.total_terms()),
            || format!("{label}.coefficients"),
            || {
                format!(
                    "zones {} × wavelengths {} × terms of all outputs {}",
                    header.zone_count(),
                    header.wavelength_count(),
                    self.total_terms()
                )
            },
        )?;
        self.validate_values(header, &label)
    }

    fn validate_lengths(&self, header: &TableHeader, label: &str) -> Result<(), ValidationProblem> {
        let zones = header.zone_count();
        let per_zone: [(&str, usize); 4] = [
            ("domains", self.domains.len()),
            ("zone_flags", self.zone_flags.len()),
            ("zone_condition", self.zone_condition.len()),
            ("valid_fraction", self.valid_fraction.len()),
        ];
        for (name, found) in per_zone {
            require_length(
                found,
                zones,
                || format!("{label}.{name}"),
                || format!("one per zone ({zones} zones)"),
            )?;
        }
        require_length(
            self.rmse.len(),
            zones * OUTPUT_COUNT,
            || format!("{label}.rmse"),
            || format!("zones {zones} × outputs {OUTPUT_COUNT}"),
        )?;
        require_length(
            self.output_terms.len(),
            OUTPUT_COUNT,
            || format!("{label}.output_terms"),
            || format!("one list per output ({})", OUTPUT_NAMES.join(", ")),
        )
    }

    fn validate_monomials(&self, label: &str) -> Result<(), ValidationProblem> {
        require_in_range(
            (1..=MAX_MONOMIALS).contains(&self.monomials.len()),
            self.monomials.len(),
            || format!("1 to {MAX_MONOMIALS} monomials"),
            || format!("{label}.monomials (count)"),
        )?;
        let mut first_index_of = BTreeMap::new();
        for (index, exponents) in self.monomials.iter().enumerate() {
            for (input, exponent) in exponents.iter().enumerate() {
                require_in_range(
                    *exponent <= MAX_MONOMIAL_EXPONENT,
                    exponent,
                    || format!("0 to {MAX_MONOMIAL_EXPONENT}"),
                    || format!("{label}.monomials[{index}][{input}]"),
                )?;
            }
            let first_index = *first_index_of.entry(*exponents).or_insert(index);
            require(
                first_index == index,
                || format!("{label}.monomials[{index}]"),
                || format!("{exponents:?} repeats monomials[{first_index}]"),
            )?;
        }
        Ok(())
    }

    fn validate_output_terms(&self, label: &str) -> Result<(), ValidationProblem> {
        let mut used = vec![false; self.monomials.len()];
        for (output, terms) in self.output_terms.iter().enumerate() {
            let name = OUTPUT_NAMES[output];
            require(
                !terms.is_empty(),
                || format!("{label}.output_terms[{output}] ({name})"),
                || "has no terms; every output needs at least one".into(),
            )?;
            let mut first_position_of = BTreeMap::new();
            for (position, &index) in terms.iter().enumerate() {
                let field = || format!("{label}.output_terms[{output}][{position}] ({name})");
                require_in_range(
                    (index as usize) < self.monomials.len(),
                    index,
                    || format!("a monomial index below {}", self.monomials.len()),
                    field,
                )?;
                let first_position = *first_position_of.entry(index).or_insert(position);
                require(first_position == position, field, || {
                    format!("monomial {index} repeats term {first_position}")
                })?;
                used[index as usize] = true;
            }
        }
        let unused = used.iter().position(|was_used| !was_used);
        require(
            unused.is_none(),
            || format!("{label}.monomials[{}]", unused.unwrap_or(0)),
            || "is not used by any output".into(),
        )
    }

    fn validate_values(&self, header: &TableHeader, label: &str) -> Result<(), ValidationProblem> {
        let zones = header.zone_count();
        for (zone, domain) in self.domains.iter().enumerate() {
            domain.validate(&format!("{label}.domains[{zone}] (zone {zone})"))?;
        }
        self.validate_coefficients(header.wavelength_count(), label)?;
        for (index, value) in self.rmse.iter().enumerate() {
            require_finite_in(
                *value as f64,
                |value| value >= 0.0,
                ">= 0",
                || {
                    let (zone, output) = (index / OUTPUT_COUNT, index % OUTPUT_COUNT);
                    format!(
                        "{label}.rmse[{index}] (zone {zone}, output {})",
                        OUTPUT_NAMES[output]
                    )
                },
            )?;
        }
        for (zone, flag) in self.zone_flags.iter().enumerate() {
            flag.validate(zone, zones, &format!("{label}.zone_flags[{zone}]"))?;
        }
        for (zone, condition) in self.zone_condition.iter().enumerate() {
            require_finite_in(
                *condition as f64,
                |value| value >= 0.0,
                ">= 0",
                || format!("{label}.zone_condition[{zone}]"),
            )?;
        }
        for (zone, fraction) in self.valid_fraction.iter().enumerate() {
            require_finite_in(
                *fraction as f64,
                |value| (0.0..=1.0).contains(&value),
                "[0, 1]",
                || format!("{label}.valid_fraction[{zone}]"),
            )?;
        }
        require_finite_in(
            self.peak_tau as f64,
            |value| (0.0..=1.0).contains(&value),
            "[0, 1]",
            || format!("{label}.peak_tau"),
        )?;
        for (k, &interface) in self.rim_interfaces.iter().enumerate() {
            let repeated =
                interface != NO_RIM_INTERFACE && self.rim_interfaces[..k].contains(&interface);
            require(
                !repeated,
                || format!("{label}.rim_interfaces"),
                || format!("names interface {interface} twice; expected different interfaces"),
            )?;
        }
        require_finite_in(
            self.energy_rank as f64,
            |value| value >= 0.0,
            ">= 0",
            || format!("{label}.energy_rank"),
        )
    }

    fn validate_coefficients(
        &self,
        wavelengths: usize,
        label: &str,
    ) -> Result<(), ValidationProblem> {
        require_length(
            self.coefficient_steps.len(),
            OUTPUT_COUNT,
            || format!("{label}.coefficient_steps"),
            || "one step per output".into(),
        )?;
        for (output, step) in self.coefficient_steps.iter().enumerate() {
            require_finite_in(
                *step as f64,
                |value| value >= 0.0,
                ">= 0",
                || {
                    format!(
                        "{label}.coefficient_steps[{output}] ({})",
                        OUTPUT_NAMES[output]
                    )
                },
            )?;
        }
        let ranges = self.output_term_ranges();
        let total_terms = self.total_terms().max(1);
        for (index, coefficient) in self.coefficients.iter().enumerate() {
            let describe = || {
                format!(
                    "{label}.coefficients[{index}] ({})",
                    self.describe_coefficient(index, wavelengths)
                )
            };
            require_finite(*coefficient as f64, describe)?;
            let position = index % total_terms;
            let output = ranges
                .iter()
                .position(|range| range.contains(&position))
                .unwrap_or(0);
            let step = self.coefficient_steps[output];
            require(is_on_grid(*coefficient, step), describe, || {
                format!(
                    "{coefficient} is not an integer multiple (at most {MAX_QUANTIZED_MAGNITUDE}) \
                     of its output's quantization step {step}"
                )
            })?;
        }
        Ok(())
    }

    /// `zone z, wavelength w, output o, term t` of a flat coefficient index.
    fn describe_coefficient(&self, index: usize, wavelengths: usize) -> String {
        let total_terms = self.total_terms().max(1);
        let (system, mut term) = (index / total_terms, index % total_terms);
        let (zone, wavelength) = (system / wavelengths.max(1), system % wavelengths.max(1));
        let mut output = 0;
        while output + 1 < self.output_terms.len() && term >= self.output_terms[output].len() {
            term -= self.output_terms[output].len();
            output += 1;
        }
        let name = OUTPUT_NAMES.get(output).copied().unwrap_or("?");
        format!("zone {zone}, wavelength {wavelength}, output {name}, term {term}")
    }
}

#[cfg(test)]
mod tests {
    use crate::coefficient_table::test_tables::small_table;
    use crate::coefficient_table::SamplingDomain;

    #[test]
    fn neighbours_sharing_a_domain_are_counted_pair_by_pair() {
        let mut ghost = small_table().ghosts.remove(0);
        let [a, b] = [1.0f32, 2.0].map(|x| SamplingDomain {
            x_min_mm: -x,
            x_max_mm: x,
            y_min_mm: -x,
            y_max_mm: x,
        });
        ghost.domains = vec![a, a, b, b, b, a];
        assert_eq!(ghost.neighbour_zones_sharing_a_domain(), 3);
        ghost.domains = vec![a];
        assert_eq!(ghost.neighbour_zones_sharing_a_domain(), 0);
    }
}
