//! The weight w(r) of every sample of a block, per output (DESIGN.md, "Fitting"):
//! w(r) = w_class if y_min ≤ y(r) ≤ y_max, else `outside_range`, where [y_min, y_max] is the
//! range of the output over the block's valid rays. Rays without outputs weigh 0.

use flarefit_schemas::dataset::{DatasetBlock, SampleClass};
use flarefit_schemas::fit_config::ClassWeights;

use super::sample_classification::is_valid_class;

/// The class weight w_r of `class`.
pub fn class_weight(weights: &ClassWeights, class: SampleClass) -> f64 {
    match class {
        SampleClass::Interior => weights.interior,
        SampleClass::Boundary => weights.boundary,
        SampleClass::Exterior => weights.exterior,
        SampleClass::Invalid(_) => 0.0,
    }
}

/// Weights of every sample of `block` for output `output`.
pub fn block_weights(block: &DatasetBlock, output: usize, weights: &ClassWeights) -> Vec<f64> {
    let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
    for sample in block.samples.iter().filter(|s| is_valid_class(s.class)) {
        low = low.min(sample.outputs[output]);
        high = high.max(sample.outputs[output]);
    }
    block
        .samples
        .iter()
        .map(|sample| {
            let w = class_weight(weights, sample.class);
            if w == 0.0 {
                return 0.0;
            }
            if is_valid_class(sample.class) || (low..=high).contains(&sample.outputs[output]) {
                w
            } else {
                weights.outside_range.min(w)
            }
        })
        .collect()
}
