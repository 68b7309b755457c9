//! Turning training blocks into least-squares systems of one output: the samples with a
//! positive weight, their inputs, the target output and its weight.

use flarefit_schemas::dataset::DatasetBlock;
use flarefit_schemas::fit_config::ClassWeights;

use crate::solver::{BlockSystem, FitSystem, INPUT_COUNT};
use crate::training::{block_weights_of_columns, BlockColumns};

/// The system of `output` from the samples `indices` of `block` (all when `None`), keeping
/// only samples with a positive weight.
pub fn output_system(
    block: &DatasetBlock,
    output: usize,
    weights: &ClassWeights,
    indices: Option<&[usize]>,
) -> FitSystem {
    let kept = kept_samples(
        &BlockColumns::for_output(block, output),
        output,
        weights,
        indices,
    );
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
    output_block_system_of_columns(&BlockColumns::for_output(block, output), output, weights)
}

/// [`output_block_system`] of the block whose columns are `columns` (built once for all
/// of a block's outputs).
pub fn output_block_system_of_columns(
    columns: &BlockColumns,
    output: usize,
    weights: &ClassWeights,
) -> BlockSystem {
    kept_samples(columns, output, weights, None)
}

/// The inputs of every sample of `block`, in sample order (dimensionless).
pub fn block_inputs(block: &DatasetBlock) -> Vec<[f64; INPUT_COUNT]> {
    block.samples.iter().map(|s| s.inputs).collect()
}

/// The samples of `indices` (all when `None`) of the block of `columns` with a positive
/// weight for `output` and a finite target, as block rows with their targets and weights.
fn kept_samples(
    columns: &BlockColumns,
    output: usize,
    weights: &ClassWeights,
    indices: Option<&[usize]>,
) -> BlockSystem {
    let all_weights = block_weights_of_columns(columns, output, weights);
    let values = &columns.outputs[output];
    let capacity = indices.map_or(columns.len(), <[usize]>::len);
    let mut rows = Vec::with_capacity(capacity);
    let mut targets = Vec::with_capacity(capacity);
    let mut kept_weights = Vec::with_capacity(capacity);
    let mut push = |i: usize, w: f64, target: f64| {
        if w > 0.0 && target.is_finite() {
            rows.push(i as u32);
            targets.push(target);
            kept_weights.push(w);
        }
    };
    match indices {
        Some(list) => list
            .iter()
            .for_each(|&i| push(i, all_weights[i], values[i])),
        None => all_weights
            .iter()
            .zip(values)
            .enumerate()
            .for_each(|(i, (&w, &target))| push(i, w, target)),
    }
    BlockSystem {
        rows,
        targets,
        weights: kept_weights,
    }
}
