//! A block's samples as columns: each sample's class, each output over the samples and each
//! sample's relative radius ρ, gathered once so that the systems of a block's nine outputs
//! (weights, kept rows, targets) read short arrays instead of walking every sample record
//! once per output.

use flarefit_schemas::coefficient_table::{relative_radius_of, Output, OUTPUT_COUNT};
use flarefit_schemas::dataset::{DatasetBlock, SampleClass};

/// The columns of one block, in sample order.
#[derive(Debug, Clone, PartialEq)]
pub struct BlockColumns {
    /// The validity class of each sample.
    pub classes: Vec<SampleClass>,
    /// outputs[o][r]: output `o` of sample `r` (storage order and units of the outputs);
    /// empty for an output the columns were not gathered for ([`for_output`](Self::for_output)).
    pub outputs: [Vec<f64>; OUTPUT_COUNT],
    /// ρ of each sample from its traced rim ratios (`relative_radius_of`, unitless); empty
    /// when gathered for one output that is not a rim ratio.
    pub relative_radius: Vec<f64>,
}

impl BlockColumns {
    /// Every column of `block`.
    pub fn new(block: &DatasetBlock) -> BlockColumns {
        let n = block.samples.len();
        let mut outputs: [Vec<f64>; OUTPUT_COUNT] = std::array::from_fn(|_| Vec::with_capacity(n));
        let mut classes = Vec::with_capacity(n);
        let mut relative_radius = Vec::with_capacity(n);
        for sample in &block.samples {
            classes.push(sample.class);
            for (column, &value) in outputs.iter_mut().zip(&sample.outputs) {
                column.push(value);
            }
            relative_radius.push(relative_radius_of(&sample.outputs));
        }
        BlockColumns {
            classes,
            outputs,
            relative_radius,
        }
    }

    /// The columns of `block` that the weights and system of `output` read: the classes,
    /// that output and, for a rim ratio, ρ (a system of one output builds no more).
    pub fn for_output(block: &DatasetBlock, output: usize) -> BlockColumns {
        let mut outputs: [Vec<f64>; OUTPUT_COUNT] = std::array::from_fn(|_| Vec::new());
        outputs[output] = block.samples.iter().map(|s| s.outputs[output]).collect();
        let relative_radius = if Output::ALL[output].is_rim_ratio() {
            block
                .samples
                .iter()
                .map(|s| relative_radius_of(&s.outputs))
                .collect()
        } else {
            Vec::new()
        };
        BlockColumns {
            classes: block.samples.iter().map(|s| s.class).collect(),
            outputs,
            relative_radius,
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.classes.len()
    }

    /// Whether the block has no samples.
    pub fn is_empty(&self) -> bool {
        self.classes.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::training::unit_square_block::unit_square_block;
    use flarefit_schemas::dataset::{DatasetSample, InvalidReason};

    #[test]
    fn every_column_holds_its_samples_in_order() {
        let samples: Vec<DatasetSample> = (0..5)
            .map(|i| DatasetSample {
                entrance_mm: [i as f64, 0.0],
                inputs: [0.0, 0.0, 0.0, 1.0],
                outputs: std::array::from_fn(|o| (10 * o + i) as f64 * 0.01),
                class: if i == 3 {
                    SampleClass::Invalid(InvalidReason::Clipped)
                } else {
                    SampleClass::Interior
                },
            })
            .collect();
        let block = unit_square_block(0, samples.clone());
        let columns = BlockColumns::new(&block);
        assert_eq!(columns.len(), 5);
        for (r, sample) in samples.iter().enumerate() {
            assert_eq!(columns.classes[r], sample.class);
            for o in 0..OUTPUT_COUNT {
                assert_eq!(columns.outputs[o][r].to_bits(), sample.outputs[o].to_bits());
            }
            assert_eq!(
                columns.relative_radius[r],
                relative_radius_of(&sample.outputs)
            );
        }
    }
}
