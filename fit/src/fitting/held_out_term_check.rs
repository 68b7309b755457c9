//! Whether a larger monomial set of one output also fits better off its training rays.
//!
//! The greedy search adds a term whenever it lowers the training error, and beyond some
//! size a sensor-position set starts to buy that with large, cancelling coefficients
//! (condition numbers of 10⁸ and more) that swing between and beyond the training rays,
//! where a game evaluates the polynomial too. The check fits each set on half of every
//! selection block's grid, the cells of one colour of a checkerboard (row + column even),
//! exactly as a zone fit would (same weights, same solver settings), and measures it on
//! the valid rays of the other colour: every such ray lies between fitted ones, and near a
//! lit edge beyond the last of them, as a held-out pupil position does. Columns are
//! coloured from the nearer side edge, so that a ray and its mirror image (the grid of a
//! symmetric domain is traced on one half and mirrored) are never on different colours.
//!
//! A larger set is kept only when its error there is lower in RMS and no higher at the
//! worst ray than the smaller set's.

use anyhow::{Context, Result};
use flarefit_schemas::dataset::DatasetBlock;
use flarefit_schemas::fit_config::ClassWeights;

use super::output_systems::output_system;
use crate::solver::{evaluate_polynomial, fit_coefficients, GreedyConfig, Monomial};
use crate::training::sample_classification::is_valid_class;

/// The error of one output's set on the held-out half of the selection blocks, in the
/// output's units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckerboardError {
    /// Root mean square over the held-out valid rays.
    pub rms: f64,
    /// Largest absolute error of any held-out valid ray.
    pub max: f64,
    /// Held-out valid rays measured.
    pub rays: usize,
}

impl CheckerboardError {
    /// Whether `self` (the larger set's error) is strictly lower in RMS than `smaller`'s
    /// and no higher at the worst ray. With no ray measured nothing shows the larger set
    /// is better, so it is not.
    pub fn holds_up_against(&self, smaller: &CheckerboardError) -> bool {
        self.rays > 0 && self.rms < smaller.rms && self.max <= smaller.max
    }
}

/// Whether grid sample `index` of an `n × n` row-major block is on the fitted colour.
///
/// Columns are counted from the nearer side edge: a block's column `c` is the mirror
/// image of column `n − 1 − c` (`trace_zone_block` traces one half of a symmetric domain),
/// and with an even `n` a plain `row + column` colouring would put every held-out ray's
/// mirror image in the fitted half, where a polynomial of the mirror's parity already
/// fits it. Mirror pairs keep one colour.
fn on_fitted_colour(index: usize, n: usize) -> bool {
    let n = n.max(1);
    let (row, column) = (index / n, index % n);
    (row + column.min(n - 1 - column)).is_multiple_of(2)
}

/// The error of `monomials` for `output` on the held-out colour of every block, each block
/// fitted on its fitted colour with `weights` and the solver settings of `solver`. Blocks
/// whose fitted colour has fewer than `fewest_rows` rows are left out, so that two sets
/// compared with the same `fewest_rows` are measured on the same rays.
pub fn checkerboard_error(
    blocks: &[DatasetBlock],
    output: usize,
    monomials: &[Monomial],
    weights: &ClassWeights,
    solver: &GreedyConfig,
    fewest_rows: usize,
) -> Result<CheckerboardError> {
    let mut squared_sum = 0.0;
    let mut max: f64 = 0.0;
    let mut rays = 0usize;
    for block in blocks {
        let n = block.grid as usize;
        let fitted: Vec<usize> = (0..block.samples.len())
            .filter(|&i| on_fitted_colour(i, n))
            .collect();
        let system = output_system(block, output, weights, Some(&fitted));
        if system.targets.len() < fewest_rows.max(monomials.len()) {
            continue;
        }
        let fit = fit_coefficients(std::slice::from_ref(&system), monomials, solver).with_context(
            || {
                format!(
                    "held-out check of zone {}, wavelength {}",
                    block.zone, block.wavelength
                )
            },
        )?;
        let coefficients = &fit.coefficients[0];
        for (index, sample) in block.samples.iter().enumerate() {
            let target = sample.outputs[output];
            if on_fitted_colour(index, n) || !is_valid_class(sample.class) || !target.is_finite() {
                continue;
            }
            let error =
                (evaluate_polynomial(monomials, coefficients, &sample.inputs) - target).abs();
            squared_sum += error * error;
            max = max.max(error);
            rays += 1;
        }
    }
    Ok(CheckerboardError {
        rms: if rays > 0 {
            (squared_sum / rays as f64).sqrt()
        } else {
            0.0
        },
        max,
        rays,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::training::unit_square_block::unit_square_block;
    use crate::validation::held_out_sampling::SplitMix64;
    use flarefit_schemas::dataset::{DatasetSample, SampleClass};

    const SENSOR_Y: usize = 3;

    /// An n × n block over [−1, 1]² whose y_s is `truth(x, y)` plus `noise` times a
    /// deterministic pseudo-random number in [−1, 1]; every ray interior.
    fn block(n: usize, truth: impl Fn(f64, f64) -> f64, noise: f64, seed: u64) -> DatasetBlock {
        let mut random = SplitMix64::new(seed);
        let samples = (0..n * n)
            .map(|index| {
                let (row, column) = (index / n, index % n);
                let x = -1.0 + 2.0 * column as f64 / (n - 1) as f64;
                let y = -1.0 + 2.0 * row as f64 / (n - 1) as f64;
                let r = x.hypot(y);
                let mut outputs = [0.0; 9];
                outputs[SENSOR_Y] = truth(x, y) + noise * (2.0 * random.next_unit() - 1.0);
                DatasetSample {
                    entrance_mm: [x, y],
                    inputs: [x, y, r, 1.0 - r],
                    outputs,
                    class: SampleClass::Interior,
                }
            })
            .collect();
        unit_square_block(n, samples)
    }

    fn monomials(exponents: &[[u8; 4]]) -> Vec<Monomial> {
        exponents.iter().map(|&e| Monomial::new(e)).collect()
    }

    /// Every monomial in x and y of total degree ≤ `degree`.
    fn all_up_to(degree: u8) -> Vec<Monomial> {
        let mut set = Vec::new();
        for i in 0..=degree {
            for j in 0..=degree - i {
                set.push(Monomial::new([i, j, 0, 0]));
            }
        }
        set.sort();
        set
    }

    fn error(blocks: &[DatasetBlock], set: &[Monomial]) -> CheckerboardError {
        checkerboard_error(
            blocks,
            SENSOR_Y,
            set,
            &ClassWeights::default(),
            &GreedyConfig {
                max_exponent: 12,
                ..GreedyConfig::default()
            },
            0,
        )
        .unwrap()
    }

    #[test]
    fn half_of_the_grid_is_fitted_in_a_checkerboard() {
        let fitted: Vec<bool> = (0..9).map(|i| on_fitted_colour(i, 3)).collect();
        assert_eq!(
            fitted,
            [true, false, true, false, true, false, true, false, true]
        );
    }

    /// The truth needs its quartic term: the set with it is far better on the held-out
    /// half, and is kept.
    #[test]
    fn a_larger_set_that_the_truth_needs_holds_up() {
        let truth = |x: f64, y: f64| 0.3 + 2.0 * y - 0.5 * x * x + 0.8 * y * y * y * y;
        let blocks = [block(24, truth, 0.0, 1), block(17, truth, 0.0, 2)];
        let smaller = monomials(&[[0, 0, 0, 0], [0, 1, 0, 0], [2, 0, 0, 0], [0, 2, 0, 0]]);
        let larger = all_up_to(4);
        let (small, large) = (error(&blocks, &smaller), error(&blocks, &larger));
        assert!(small.rms > 1e-2, "{small:?}");
        assert!(large.rms < 1e-9, "{large:?}");
        assert_eq!(small.rays, large.rays);
        assert_eq!(large.rays, 24 * 24 / 2 + 17 * 17 / 2);
        assert!(large.holds_up_against(&small));
        assert!(!small.holds_up_against(&large));
    }

    /// The truth is quadratic and the data noisy: every term past it fits the noise of the
    /// fitted half and misses the other half by more, so the larger set is refused.
    #[test]
    fn a_larger_set_that_fits_noise_is_refused() {
        let truth = |x: f64, y: f64| 0.3 + 2.0 * y - 0.5 * x * x;
        let blocks = [block(12, truth, 1e-3, 3)];
        let smaller = monomials(&[[0, 0, 0, 0], [0, 1, 0, 0], [2, 0, 0, 0]]);
        let larger = all_up_to(9);
        let (small, large) = (error(&blocks, &smaller), error(&blocks, &larger));
        assert!(small.rms < 1e-3, "{small:?}");
        assert!(large.rms > small.rms, "{large:?} against {small:?}");
        assert!(!large.holds_up_against(&small));
    }

    /// Mirror pairs (columns c and n − 1 − c) share a colour on even and odd grids, and
    /// neighbours within one half alternate.
    #[test]
    fn a_ray_and_its_mirror_image_share_a_colour() {
        for n in [2, 3, 8, 11, 48, 80] {
            for row in 0..n {
                for column in 0..n {
                    let mirror = n - 1 - column;
                    assert_eq!(
                        on_fitted_colour(row * n + column, n),
                        on_fitted_colour(row * n + mirror, n),
                        "n {n}, row {row}, column {column}"
                    );
                    if column + 1 < n.div_ceil(2) {
                        assert_ne!(
                            on_fitted_colour(row * n + column, n),
                            on_fitted_colour(row * n + column + 1, n)
                        );
                    }
                }
            }
        }
    }

    /// A block traced on one half of a symmetric domain and mirrored (as `trace_zone_block`
    /// builds it), even grid, noise mirrored with it, and sets even in x as the fitter's
    /// parity makes them: had the held-out half held the fitted rays' mirror images, the
    /// larger set would look better there, as it is on its own rays.
    #[test]
    fn a_noise_fitting_set_is_refused_on_a_mirrored_even_grid() {
        let n = 12;
        let noise: Vec<f64> = {
            let mut random = SplitMix64::new(7);
            (0..n * n).map(|_| 2.0 * random.next_unit() - 1.0).collect()
        };
        let mut mirrored = block(n, |x, y| 0.3 + 2.0 * y - 0.5 * x * x, 0.0, 0);
        for (index, sample) in mirrored.samples.iter_mut().enumerate() {
            let (row, column) = (index / n, index % n);
            sample.outputs[SENSOR_Y] += 1e-3 * noise[row * n + column.min(n - 1 - column)];
        }
        let smaller = monomials(&[[0, 0, 0, 0], [0, 1, 0, 0], [2, 0, 0, 0]]);
        let larger: Vec<Monomial> = all_up_to(8)
            .into_iter()
            .filter(|m| m.exponents[0] % 2 == 0)
            .collect();
        let blocks = [mirrored];
        let (small, large) = (error(&blocks, &smaller), error(&blocks, &larger));
        assert!(large.rms > small.rms, "{large:?} against {small:?}");
        assert!(!large.holds_up_against(&small));
    }

    #[test]
    fn no_measured_ray_keeps_the_smaller_set() {
        let none = CheckerboardError {
            rms: 0.0,
            max: 0.0,
            rays: 0,
        };
        let some = CheckerboardError {
            rms: 1.0,
            max: 2.0,
            rays: 10,
        };
        assert!(!none.holds_up_against(&some));
        let lower_rms_higher_max = CheckerboardError {
            rms: 0.5,
            max: 2.5,
            rays: 10,
        };
        assert!(!lower_rms_higher_max.holds_up_against(&some));
    }
}
