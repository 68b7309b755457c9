//! The weight w(r) of every sample of a block, per output (DESIGN.md, "Fitting"):
//! w(r) = w_class if y_min ≤ y(r) ≤ y_max, else `outside_range`, where [y_min, y_max] is the
//! range of the output over the block's valid rays. Rays without outputs weigh 0.

use flarefit_schemas::coefficient_table::Output;
use flarefit_schemas::dataset::{DatasetBlock, SampleClass};
use flarefit_schemas::fit_config::ClassWeights;

use super::block_columns::BlockColumns;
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
    block_weights_of_columns(&BlockColumns::for_output(block, output), output, weights)
}

/// [`block_weights`] of the block whose columns are `columns` (gathered for every output,
/// or for `output`).
pub fn block_weights_of_columns(
    columns: &BlockColumns,
    output: usize,
    weights: &ClassWeights,
) -> Vec<f64> {
    let values = &columns.outputs[output];
    let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
    for (&class, &value) in columns.classes.iter().zip(values) {
        if is_valid_class(class) {
            low = low.min(value);
            high = high.max(value);
        }
    }
    let rim_ratio = Output::ALL[output].is_rim_ratio();
    columns
        .classes
        .iter()
        .zip(values)
        .enumerate()
        .map(|(r, (&class, &value))| {
            let w = class_weight(weights, class);
            if w == 0.0 {
                return 0.0;
            }
            if rim_ratio {
                return rim_ratio_weight(columns.relative_radius[r], value, w, weights);
            }
            if is_valid_class(class) || (low..=high).contains(&value) {
                w
            } else {
                weights.outside_range.min(w)
            }
        })
        .collect()
}

/// Half-width of the band around 1 where a rim ratio decides what the runtime draws.
pub const RELATIVE_RADIUS_BAND: f64 = 0.15;

/// Share of the class weight kept by rays whose ρ lies below the band.
pub const RELATIVE_RADIUS_INTERIOR_SHARE: f64 = 0.1;

/// The weight of a sample of a squared rim-ratio output whose value is `squared_ratio`, for
/// a ray of relative radius `relative_radius` (ρ, the largest of its rim ratios). The
/// runtime only compares ρ with 1: a ray clipped beyond the band by any rim is not drawn
/// whatever this ratio is, so it weighs 0, and otherwise the ratio's own value (the root
/// of the output) weighs it as in [`relative_radius_weight`].
fn rim_ratio_weight(
    relative_radius: f64,
    squared_ratio: f64,
    class_weight: f64,
    weights: &ClassWeights,
) -> f64 {
    if relative_radius > 1.0 + RELATIVE_RADIUS_BAND {
        return 0.0;
    }
    relative_radius_weight(squared_ratio.max(0.0).sqrt(), class_weight, weights)
}

/// The weight of a rim ratio `rho`. The runtime only compares it with 1, so the fit spends
/// its terms on the band |ρ − 1| ≤ [`RELATIVE_RADIUS_BAND`]: rays in it weigh as boundary
/// rays whichever side of 1 they lie (clipped rays included, so that the fit crosses 1
/// where the tracer does), rays further inside keep a share of their class weight, enough
/// to hold the ratio below 1 there, and clipped rays beyond the band weigh 0.
fn relative_radius_weight(rho: f64, class_weight: f64, weights: &ClassWeights) -> f64 {
    if (rho - 1.0).abs() <= RELATIVE_RADIUS_BAND {
        weights.boundary
    } else if rho < 1.0 {
        class_weight * RELATIVE_RADIUS_INTERIOR_SHARE
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::training::unit_square_block::unit_square_block;
    use flarefit_schemas::dataset::{DatasetSample, InvalidReason};

    fn block_of(samples: &[(SampleClass, f64)]) -> DatasetBlock {
        unit_square_block(
            0,
            samples
                .iter()
                .map(|&(class, rho)| DatasetSample {
                    entrance_mm: [0.0, 0.0],
                    inputs: [0.0, 0.0, 0.0, 1.0],
                    class,
                    outputs: [0.0, 0.0, 0.0, 0.0, 0.5, rho * rho, 0.09, 0.01, 0.04],
                })
                .collect(),
        )
    }

    #[test]
    fn rim_ratios_are_weighted_by_their_band_around_one_and_other_outputs_by_class() {
        let weights = ClassWeights::default();
        let block = block_of(&[
            (SampleClass::Interior, 0.5),
            (SampleClass::Interior, 0.9),
            (SampleClass::Boundary, 0.97),
            (SampleClass::Exterior, 1.1),
            (SampleClass::Exterior, 1.4),
            (SampleClass::Invalid(InvalidReason::Missed), 1.05),
        ]);
        let rho = block_weights(&block, Output::RimRatioFirst.index(), &weights);
        assert_eq!(
            rho,
            vec![
                RELATIVE_RADIUS_INTERIOR_SHARE * weights.interior,
                weights.boundary,
                weights.boundary,
                weights.boundary,
                0.0,
                0.0
            ]
        );
        // The third rim ratio is 0.2 (its square 0.04) on every ray: below the band it keeps the interior share
        // of the class weight, unless the first rim clips the ray beyond the band.
        let rest = block_weights(&block, Output::RimRatioRest.index(), &weights);
        assert_eq!(
            rest,
            vec![
                RELATIVE_RADIUS_INTERIOR_SHARE * weights.interior,
                RELATIVE_RADIUS_INTERIOR_SHARE * weights.interior,
                RELATIVE_RADIUS_INTERIOR_SHARE * weights.boundary,
                RELATIVE_RADIUS_INTERIOR_SHARE * weights.exterior,
                0.0,
                0.0
            ]
        );
        // τ is 0.5 on every ray, inside the valid range: exterior rays keep their class weight.
        let tau = block_weights(&block, Output::Transmittance.index(), &weights);
        assert_eq!(
            tau,
            vec![1.0, 1.0, 1.0, weights.exterior, weights.exterior, 0.0]
        );
    }
}
