//! The rays of one ghost at one zone and wavelength.

use serde::{Deserialize, Serialize};

use super::dataset_sample::DatasetSample;
use crate::coefficient_table::{
    require, require_finite, require_in_range, require_length, SamplingDomain, ValidationProblem,
};

/// Largest difference allowed between stored inputs and inputs recomputed from
/// `entrance_mm` and the domain (both f64).
pub const INPUT_TOLERANCE: f64 = 1e-9;

/// The grid of rays traced for one zone and wavelength of a ghost.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DatasetBlock {
    /// Zone index into `GhostDataset::zone_angles_deg`.
    pub zone: u16,
    /// Wavelength index into `GhostDataset::wavelengths_nm`.
    pub wavelength: u16,
    /// Sampled rectangle of the entrance plane; inputs are normalized over it.
    pub domain: SamplingDomain,
    /// Samples per side of the grid.
    pub grid: u16,
    /// `grid × grid` rays in row-major order: index `row × grid + column`, x growing with
    /// the column, y with the row.
    pub samples: Vec<DatasetSample>,
}

impl DatasetBlock {
    /// Checks the domain, the sample count, and every sample: finite position, inputs
    /// equal to the normalized position, finite outputs where the class has outputs.
    pub fn validate(&self, label: &str) -> Result<(), ValidationProblem> {
        self.domain.validate(&format!("{label}.domain"))?;
        require_in_range(
            self.grid >= 1,
            self.grid,
            || "at least 1".into(),
            || format!("{label}.grid"),
        )?;
        let grid = self.grid as usize;
        require_length(
            self.samples.len(),
            grid * grid,
            || format!("{label}.samples"),
            || format!("grid {grid} × grid {grid}"),
        )?;
        for (index, sample) in self.samples.iter().enumerate() {
            validate_sample(sample, &self.domain, &format!("{label}.samples[{index}]"))?;
        }
        Ok(())
    }
}

fn validate_sample(
    sample: &DatasetSample,
    domain: &SamplingDomain,
    label: &str,
) -> Result<(), ValidationProblem> {
    for (axis, value) in sample.entrance_mm.iter().enumerate() {
        require_finite(*value, || format!("{label}.entrance_mm[{axis}]"))?;
    }
    let expected = domain.normalized_inputs(sample.entrance_mm[0], sample.entrance_mm[1]);
    for (input, (value, expected)) in sample.inputs.iter().zip(expected).enumerate() {
        require_finite(*value, || format!("{label}.inputs[{input}]"))?;
        require(
            (value - expected).abs() <= INPUT_TOLERANCE * expected.abs().max(1.0),
            || format!("{label}.inputs[{input}]"),
            || {
                format!("is {value}, but entrance_mm normalized over the block's domain gives {expected}")
            },
        )?;
    }
    if sample.class.has_outputs() {
        for (output, value) in sample.outputs.iter().enumerate() {
            require_finite(*value, || format!("{label}.outputs[{output}]"))?;
        }
    }
    Ok(())
}
