//! Turning training blocks into least-squares systems of one output: the samples with a
//! positive weight, their inputs, the target output and its weight.

use flarefit_schemas::dataset::DatasetBlock;
use flarefit_schemas::fit_config::ClassWeights;

use crate::solver::{BlockSystem, FitSystem, INPUT_COUNT};
use crate::training::block_weights;

/// The system of `output` from the samples `indices` of `block` (all when `None`), keeping
/// only samples with a positive weight.
pub fn output_system(
    block: &DatasetBlock,
    output: usize,
    weights: &ClassWeights,
    indices: Option<&[usize]>,
) -> FitSystem {
    let kept = kept_samples(block, output, weights, indices);
    FitSystem {
        inputs: kept
            .rows
            .iter()
            .map(|&r| block.samples[r as usize].inputs)
            .collect(),
        targets: kept.targets,
        weights: kept.weights,
    }
}

/// The system of `output` over every sample of `block`, as block rows: the samples
/// [`output_system`] keeps with `indices = None`, in the same order.
pub fn output_block_system(
    block: &DatasetBlock,
    output: usize,
    weights: &ClassWeights,
) -> BlockSystem {
    kept_samples(block, output, weights, None)
}

/// The inputs of every sample of `block`, in sample order (dimensionless).
pub fn block_inputs(block: &DatasetBlock) -> Vec<[f64; INPUT_COUNT]> {
    block.samples.iter().map(|s| s.inputs).collect()
}

/// The samples of `indices` (all when `None`) with a positive weight for `output` and a
/// finite target, as block rows with their targets and weights.
fn kept_samples(
    block: &DatasetBlock,
    output: usize,
    weights: &ClassWeights,
    indices: Option<&[usize]>,
) -> BlockSystem {
    let all_weights = block_weights(block, output, weights);
    let mut rows = Vec::new();
    let mut targets = Vec::new();
    let mut kept_weights = Vec::new();
    let mut push = |i: usize| {
        let w = all_weights[i];
        let sample = &block.samples[i];
        if w > 0.0 && sample.outputs[output].is_finite() {
            rows.push(i as u32);
            targets.push(sample.outputs[output]);
            kept_weights.push(w);
        }
    };
    match indices {
        Some(list) => list.iter().copied().for_each(&mut push),
        None => (0..block.samples.len()).for_each(&mut push),
    }
    BlockSystem {
        rows,
        targets,
        weights: kept_weights,
    }
}
