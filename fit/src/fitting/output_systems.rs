//! Turning training blocks into least-squares systems of one output: the samples with a
//! positive weight, their inputs, the target output and its weight.

use flarefit_schemas::dataset::DatasetBlock;
use flarefit_schemas::fit_config::ClassWeights;

use crate::solver::FitSystem;
use crate::training::block_weights;

/// The system of `output` from the samples `indices` of `block` (all when `None`), keeping
/// only samples with a positive weight.
pub fn output_system(
    block: &DatasetBlock,
    output: usize,
    weights: &ClassWeights,
    indices: Option<&[usize]>,
) -> FitSystem {
    let all_weights = block_weights(block, output, weights);
    let mut inputs = Vec::new();
    let mut targets = Vec::new();
    let mut kept_weights = Vec::new();
    let mut push = |i: usize| {
        let w = all_weights[i];
        let sample = &block.samples[i];
        if w > 0.0 && sample.outputs[output].is_finite() {
            inputs.push(sample.inputs);
            targets.push(sample.outputs[output]);
            kept_weights.push(w);
        }
    };
    match indices {
        Some(list) => list.iter().copied().for_each(&mut push),
        None => (0..block.samples.len()).for_each(&mut push),
    }
    FitSystem {
        inputs,
        targets,
        weights: kept_weights,
    }
}
