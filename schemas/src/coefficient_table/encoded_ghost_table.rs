//! The on-disk form of a [`GhostTable`] (table format 5): the same fields, with the
//! coefficients replaced by their count and the predictive Rice-coded stream of
//! `coefficient_stream`, and the per-zone statistics (`rmse`, `zone_condition`,
//! `valid_fraction`) as 16-bit floats (`zone_statistics_precision`).
//! A [`GhostTable`] is serialized by converting it into this struct and deserialized by
//! converting back (what serde's `into` and `try_from` attributes would do), so the
//! bincode payload holds this struct; encoding depends on the table, never the reverse.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::coefficient_stream::{
    decode_coefficient_stream, encode_coefficient_stream, CoefficientLayout,
};
use super::ghost_table::GhostTable;
use super::outputs::OUTPUT_COUNT;
use super::sampling_domain::SamplingDomain;
use super::zone_flag::ZoneFlag;
use super::zone_statistics_precision::{
    statistic_bits, statistic_of_bits, valid_fraction_bits, valid_fraction_of_bits,
};

/// A ghost as stored; see [`GhostTable`] for every field but the coefficient ones.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct EncodedGhostTable {
    interfaces: [u16; 2],
    domains: Vec<SamplingDomain>,
    monomials: Vec<[u8; 4]>,
    rim_interfaces: [u16; crate::coefficient_table::DEDICATED_RIM_COUNT],
    output_terms: Vec<Vec<u16>>,
    coefficient_steps: Vec<f32>,
    /// Number of coefficients (zones × wavelengths × terms of all outputs).
    coefficient_count: u64,
    /// The coefficients, series by series, as predicted residuals.
    coefficient_stream: Vec<u8>,
    /// bfloat16 bits of each RMSE.
    rmse: Vec<u16>,
    zone_flags: Vec<ZoneFlag>,
    /// bfloat16 bits of each zone's condition number.
    zone_condition: Vec<u16>,
    peak_tau: f32,
    energy_rank: f32,
    /// IEEE half bits of each zone's valid fraction.
    valid_fraction: Vec<u16>,
}

fn to_bits(values: &[f32], bits_of: fn(f32) -> u16) -> Vec<u16> {
    values.iter().map(|&value| bits_of(value)).collect()
}

fn from_bits(bits: &[u16], value_of: fn(u16) -> f32) -> Vec<f32> {
    bits.iter().map(|&bits| value_of(bits)).collect()
}

/// The step of every term position of one `[output][term]` system; `None` when the term
/// lists and steps do not describe six outputs.
fn step_of_each_position(output_terms: &[Vec<u16>], steps: &[f32]) -> Option<Vec<f32>> {
    if output_terms.len() != OUTPUT_COUNT || steps.len() != OUTPUT_COUNT {
        return None;
    }
    Some(
        output_terms
            .iter()
            .zip(steps)
            .flat_map(|(terms, &step)| std::iter::repeat_n(step, terms.len()))
            .collect(),
    )
}

/// Zones, wavelengths and terms of `count` coefficients; `None` where they do not divide.
fn layout_of(zones: usize, total_terms: usize, count: u64) -> Option<CoefficientLayout> {
    let per_wavelength = zones.checked_mul(total_terms)? as u64;
    if per_wavelength == 0 {
        return (count == 0).then_some(CoefficientLayout {
            zones,
            wavelengths: 0,
            total_terms,
        });
    }
    if !count.is_multiple_of(per_wavelength) {
        return None;
    }
    Some(CoefficientLayout {
        zones,
        wavelengths: usize::try_from(count / per_wavelength).ok()?,
        total_terms,
    })
}

impl From<GhostTable> for EncodedGhostTable {
    fn from(ghost: GhostTable) -> EncodedGhostTable {
        let total_terms = ghost.total_terms();
        let layout = layout_of(
            ghost.domains.len(),
            total_terms,
            ghost.coefficients.len() as u64,
        );
        let steps = step_of_each_position(&ghost.output_terms, &ghost.coefficient_steps);
        let coefficient_stream = match (layout, steps) {
            (Some(layout), Some(steps)) => {
                encode_coefficient_stream(&ghost.coefficients, layout, &steps)
            }
            // A ghost that fails validation is never written (save and to_bytes validate
            // first); size estimates of such a ghost count 4 bytes per coefficient.
            _ => vec![0; ghost.coefficients.len() * 4],
        };
        EncodedGhostTable {
            interfaces: ghost.interfaces,
            domains: ghost.domains,
            monomials: ghost.monomials,
            rim_interfaces: ghost.rim_interfaces,
            output_terms: ghost.output_terms,
            coefficient_steps: ghost.coefficient_steps,
            coefficient_count: ghost.coefficients.len() as u64,
            coefficient_stream,
            rmse: to_bits(&ghost.rmse, statistic_bits),
            zone_flags: ghost.zone_flags,
            zone_condition: to_bits(&ghost.zone_condition, statistic_bits),
            peak_tau: ghost.peak_tau,
            energy_rank: ghost.energy_rank,
            valid_fraction: to_bits(&ghost.valid_fraction, valid_fraction_bits),
        }
    }
}

impl TryFrom<EncodedGhostTable> for GhostTable {
    type Error = String;

    fn try_from(encoded: EncodedGhostTable) -> Result<GhostTable, String> {
        let label = format!(
            "ghost ({},{})",
            encoded.interfaces[0], encoded.interfaces[1]
        );
        let steps = step_of_each_position(&encoded.output_terms, &encoded.coefficient_steps)
            .ok_or_else(|| {
                format!(
                    "{label}: {} term lists and {} coefficient steps, expected {OUTPUT_COUNT} each",
                    encoded.output_terms.len(),
                    encoded.coefficient_steps.len()
                )
            })?;
        let layout = layout_of(
            encoded.domains.len(),
            steps.len(),
            encoded.coefficient_count,
        )
        .ok_or_else(|| {
            format!(
                "{label}.coefficient_count {} is not a multiple of zones {} × terms {}",
                encoded.coefficient_count,
                encoded.domains.len(),
                steps.len()
            )
        })?;
        let coefficients = decode_coefficient_stream(&encoded.coefficient_stream, layout, &steps)
            .map_err(|problem| format!("{label}.coefficient_stream: {problem}"))?;
        Ok(GhostTable {
            interfaces: encoded.interfaces,
            domains: encoded.domains,
            monomials: encoded.monomials,
            rim_interfaces: encoded.rim_interfaces,
            output_terms: encoded.output_terms,
            coefficients,
            coefficient_steps: encoded.coefficient_steps,
            rmse: from_bits(&encoded.rmse, statistic_of_bits),
            zone_flags: encoded.zone_flags,
            zone_condition: from_bits(&encoded.zone_condition, statistic_of_bits),
            peak_tau: encoded.peak_tau,
            energy_rank: encoded.energy_rank,
            valid_fraction: from_bits(&encoded.valid_fraction, valid_fraction_of_bits),
        })
    }
}

impl Serialize for GhostTable {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        EncodedGhostTable::from(self.clone()).serialize(serializer)
    }
}

impl<'de> Deserialize<'de> for GhostTable {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<GhostTable, D::Error> {
        let encoded = EncodedGhostTable::deserialize(deserializer)?;
        GhostTable::try_from(encoded).map_err(serde::de::Error::custom)
    }
}
