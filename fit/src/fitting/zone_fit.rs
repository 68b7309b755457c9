//! Coefficients of one zone: every wavelength and output of the zone, fitted by weighted
//! least squares on the ghost's fixed monomial sets, with the zone's diagnostics. The
//! outputs of one wavelength share its block's input powers (`BlockPowers`), computed once.

use anyhow::Result;
use flarefit_schemas::coefficient_table::{Output, OUTPUT_COUNT};
use flarefit_schemas::dataset::DatasetBlock;
use flarefit_schemas::fit_config::{ClassWeights, FitConfig};

use super::block_source::BlockSource;
use super::output_systems::{block_inputs, output_block_system_of_columns};
use super::rim_crossing_reweighting::{fit_towards_the_rim, valid_tau};
use crate::solver::{
    evaluate_polynomial, fit_coefficients_on_block, BlockPowers, GreedyConfig, Monomial,
    SystemFlag, INPUT_COUNT,
};
use crate::training::sample_classification::is_valid_class;
use crate::training::BlockColumns;

/// The fit of one zone.
#[derive(Debug, Clone, PartialEq)]
pub struct ZoneFit {
    /// coefficients[wavelength][output][term].
    pub coefficients: Vec<Vec<Vec<f64>>>,
    /// RMSE over the valid rays, per output, the largest over wavelengths (output units).
    pub rmse: [f64; OUTPUT_COUNT],
    /// Valid rays over all rays, mean over wavelengths.
    pub valid_fraction: f64,
    /// Largest condition number of the zone's systems.
    pub condition: f64,
    /// Solver flags raised in the zone.
    pub flags: Vec<SystemFlag>,
    /// Transmitted ghost flux Σ τ · cell area over valid rays, mm², mean over wavelengths.
    pub flux_mm2: f64,
    /// Largest τ of a valid ray.
    pub peak_tau: f64,
}

/// RMSE of the polynomial of `output` over the valid samples of `block`.
pub fn valid_rmse(
    block: &DatasetBlock,
    output: usize,
    monomials: &[Monomial],
    coefficients: &[f64],
) -> f64 {
    let (mut sum, mut count) = (0.0, 0usize);
    for sample in block.samples.iter().filter(|s| is_valid_class(s.class)) {
        let error =
            evaluate_polynomial(monomials, coefficients, &sample.inputs) - sample.outputs[output];
        sum += error * error;
        count += 1;
    }
    if count == 0 {
        0.0
    } else {
        (sum / count as f64).sqrt()
    }
}

/// RMSE of a polynomial over the samples `valid_rows` of a block (its valid samples, in
/// order) against `traced` (the output's column of the block), evaluated on the block's
/// shared powers: bit-identical to [`valid_rmse`].
fn valid_rmse_on_powers(
    traced: &[f64],
    powers: &BlockPowers,
    valid_rows: &[u32],
    monomials: &[Monomial],
    coefficients: &[f64],
) -> f64 {
    let predictions = powers.polynomial_at_rows(monomials, coefficients, valid_rows);
    let mut sum = 0.0;
    for (prediction, &row) in predictions.iter().zip(valid_rows) {
        let error = prediction - traced[row as usize];
        sum += error * error;
    }
    if valid_rows.is_empty() {
        0.0
    } else {
        (sum / valid_rows.len() as f64).sqrt()
    }
}

/// The input powers of `block` for each distinct `max_exponent` of the outputs' solver
/// settings (all outputs share one in practice), built on first use.
struct SharedPowers {
    inputs: Vec<[f64; INPUT_COUNT]>,
    built: Vec<BlockPowers>,
}

impl SharedPowers {
    fn new(block: &DatasetBlock) -> SharedPowers {
        SharedPowers {
            inputs: block_inputs(block),
            built: Vec::new(),
        }
    }

    /// The powers up to `max_exponent`.
    fn get(&mut self, max_exponent: u8) -> &BlockPowers {
        let index = match self
            .built
            .iter()
            .position(|p| p.max_exponent() == max_exponent)
        {
            Some(index) => index,
            None => {
                self.built
                    .push(BlockPowers::new(&self.inputs, max_exponent));
                self.built.len() - 1
            }
        };
        &self.built[index]
    }
}

/// Fits zone `zone` of `source` with the monomial set of each output. Its blocks are taken
/// from `traced` (blocks of `source` traced before: the ghost's selection blocks) where they
/// are there, and traced or read from `source` otherwise: the same blocks either way.
pub fn fit_zone(
    source: &BlockSource<'_>,
    traced: &[DatasetBlock],
    zone: usize,
    sets: &[Vec<Monomial>],
    config: &FitConfig,
    solver: &[GreedyConfig],
) -> Result<ZoneFit> {
    let wavelengths = config.wavelengths_nm.len();
    let mut fit = ZoneFit {
        coefficients: Vec::with_capacity(wavelengths),
        rmse: [0.0; OUTPUT_COUNT],
        valid_fraction: 0.0,
        condition: 1.0,
        flags: Vec::new(),
        flux_mm2: 0.0,
        peak_tau: 0.0,
    };
    if !source.zone_may_have_data(zone) {
        fit.coefficients = vec![sets.iter().map(|set| vec![0.0; set.len()]).collect(); wavelengths];
        return Ok(fit);
    }
    for wavelength in 0..wavelengths {
        let block = match traced
            .iter()
            .find(|b| b.zone as usize == zone && b.wavelength as usize == wavelength)
        {
            Some(block) => std::borrow::Cow::Borrowed(block),
            None => source.block(zone, wavelength)?,
        };
        let n = block.grid as f64;
        let d = &block.domain;
        let cell_area = (d.x_max_mm - d.x_min_mm) as f64 * (d.y_max_mm - d.y_min_mm) as f64
            / ((n - 1.0).max(1.0)).powi(2);
        let valid: Vec<_> = block
            .samples
            .iter()
            .filter(|s| is_valid_class(s.class))
            .collect();
        fit.valid_fraction +=
            valid.len() as f64 / block.samples.len().max(1) as f64 / wavelengths as f64;
        fit.flux_mm2 +=
            valid.iter().map(|s| s.outputs[4]).sum::<f64>() * cell_area / wavelengths as f64;
        fit.peak_tau = valid
            .iter()
            .map(|s| s.outputs[4])
            .fold(fit.peak_tau, f64::max);
        // A wavelength with (almost) no valid rays in a kept zone (dispersion moves a
        // sliver of a ghost off the sensor at one end of the spectrum) has nothing to fit
        // under the class weights, which would leave its coefficients zero: the runtime
        // then blends towards rays at the lens axis (itoh-zoom@mid (16,12) at 475 nm, half
        // its sensor position halfway into such a zone). It gets the continuation of its
        // rays instead, every sample with outputs weighted alike.
        let continuation = valid.len() < MIN_VALID_SAMPLES_PER_WAVELENGTH;
        let weights = if continuation {
            &CONTINUATION_WEIGHTS
        } else {
            &config.weights
        };
        let valid_rows: Vec<u32> = (0..block.samples.len())
            .filter(|&r| is_valid_class(block.samples[r].class))
            .map(|r| r as u32)
            .collect();
        let mut powers = SharedPowers::new(&block);
        let columns = BlockColumns::new(&block);
        let block_valid_tau = valid_tau(&block);
        let mut per_output = Vec::with_capacity(OUTPUT_COUNT);
        for (output, set) in sets.iter().enumerate() {
            let system = output_block_system_of_columns(&columns, output, weights);
            let powers_of_output = powers.get(solver[output].max_exponent);
            // A continuation's rays are all off the sensor: no rim of it decides what is drawn.
            let result = if Output::ALL[output].is_rim_ratio() && !continuation {
                fit_towards_the_rim(
                    &config.rim_refit,
                    powers_of_output,
                    &block,
                    &system,
                    set,
                    &solver[output],
                    block_valid_tau,
                )?
            } else {
                fit_coefficients_on_block(powers_of_output, &system, set, &solver[output])?
            };
            let coefficients = result
                .coefficients
                .first()
                .cloned()
                .unwrap_or_else(|| vec![0.0; set.len()]);
            let rmse = valid_rmse_on_powers(
                &columns.outputs[output],
                powers_of_output,
                &valid_rows,
                set,
                &coefficients,
            );
            fit.rmse[output] = fit.rmse[output].max(rmse);
            fit.condition = result
                .condition_numbers
                .iter()
                .copied()
                .filter(|c| c.is_finite())
                .fold(fit.condition, f64::max);
            fit.flags.extend(result.flags.into_iter().flatten());
            per_output.push(coefficients);
        }
        fit.coefficients.push(per_output);
    }
    Ok(fit)
}

/// Below this many valid rays a wavelength of a kept zone is fitted as a continuation.
const MIN_VALID_SAMPLES_PER_WAVELENGTH: usize = 32;

/// Every sample that has outputs weighs the same in a continuation fit: none of them
/// reaches the sensor, and the unclipped outputs are the geometry to continue.
const CONTINUATION_WEIGHTS: ClassWeights = ClassWeights {
    interior: 1.0,
    boundary: 1.0,
    exterior: 1.0,
    outside_range: 1.0,
};

/// How many zones past a lit edge of a ghost may hold its continuation: the first zone
/// out always does, and each further one while the zone before it still lights the sensor
/// at some wavelength. Dispersion moves the angle where a ghost leaves the sensor by more
/// than one zone where the zones are refined (canon-zoom@long's (15,12): dark at 550 nm
/// from 4.75°, lit at 475 nm past 4.78°, zones 0.0625° apart there).
pub const CONTINUATION_REACH: usize = 4;

/// The continuation of a ghost into one zone it has left.
#[derive(Debug, Clone, PartialEq)]
pub struct ZoneContinuation {
    /// coefficients[wavelength][output][term].
    pub coefficients: Vec<Vec<Vec<f64>>>,
    /// Some ray of the zone's blocks reaches the sensor (at any wavelength): the ghost has
    /// not left the sensor entirely at this zone's angle.
    pub lights_the_sensor: bool,
}

/// The continuation of a ghost into `zone`, where (almost) none of its rays reach the
/// sensor: every output fitted on the unclipped outputs of the zone's block (traced over
/// the nearest lit zone's domain when the zone's own probe found nothing). The runtime
/// blends a lit zone towards this one as the light turns; the ghost's rays then go where
/// they really go and are clipped by the blended ρ and stop outputs, instead of staying
/// frozen at the lit zone's geometry (heliar-tronnier's (4,2): 85 px halfway into its first
/// empty zone) and dimming. `None` when too few rays have outputs.
pub fn fit_zone_continuation(
    source: &BlockSource<'_>,
    zone: usize,
    sets: &[Vec<Monomial>],
    config: &FitConfig,
    solver: &[GreedyConfig],
) -> Result<Option<ZoneContinuation>> {
    let mut per_wavelength = Vec::with_capacity(config.wavelengths_nm.len());
    let mut lights_the_sensor = false;
    for wavelength in 0..config.wavelengths_nm.len() {
        let block = source.block(zone, wavelength)?;
        lights_the_sensor |= block.samples.iter().any(|s| is_valid_class(s.class));
        let mut powers = SharedPowers::new(&block);
        let columns = BlockColumns::new(&block);
        let mut per_output = Vec::with_capacity(OUTPUT_COUNT);
        for (output, set) in sets.iter().enumerate() {
            let system = output_block_system_of_columns(&columns, output, &CONTINUATION_WEIGHTS);
            if system.rows.len() < 4 * set.len().max(1) {
                return Ok(None);
            }
            let result = fit_coefficients_on_block(
                powers.get(solver[output].max_exponent),
                &system,
                set,
                &solver[output],
            )?;
            let Some(coefficients) = result.coefficients.into_iter().next() else {
                return Ok(None);
            };
            if coefficients.iter().any(|c| !c.is_finite()) {
                return Ok(None);
            }
            per_output.push(coefficients);
        }
        per_wavelength.push(per_output);
    }
    Ok(Some(ZoneContinuation {
        coefficients: per_wavelength,
        lights_the_sensor,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fitting::output_systems::{output_block_system, output_system};
    use crate::fitting::rim_crossing_reweighting::{misclassified_tau, refit_towards_the_rim};
    use crate::solver::{fit_coefficients, fit_coefficients_on_block_with_factor};
    use crate::training::unit_square_block::unit_square_block;
    use flarefit_schemas::dataset::{DatasetSample, GhostDataset, InvalidReason, SampleClass};
    use flarefit_schemas::fit_config::RimRefitConfig;

    /// A 16² block whose outputs keep different rows: classes vary over the grid, the rim
    /// ratios cross their band, and x_s is NaN on some exterior rays.
    fn mixed_block() -> DatasetBlock {
        mixed_block_of_grid(16)
    }

    /// A dataset of `block` alone (zone 0 at 5°, 550 nm) and the reference config at that
    /// one wavelength.
    fn single_block_dataset(block: &DatasetBlock) -> (GhostDataset, FitConfig) {
        let dataset = GhostDataset {
            lens_name: "synthetic".into(),
            lens_hash: [0; 32],
            interfaces: [3, 1],
            rim_interfaces: [1, 2, 4],
            wavelengths_nm: vec![550.0],
            zone_angles_deg: vec![5.0],
            blocks: vec![block.clone()],
        };
        let config = FitConfig {
            wavelengths_nm: vec![550.0],
            ..FitConfig::default()
        };
        (dataset, config)
    }

    /// [`mixed_block`] on `grid`² samples over the same square.
    fn mixed_block_of_grid(grid: usize) -> DatasetBlock {
        let half = (grid - 1) as f64 / 2.0;
        let samples = (0..grid * grid)
            .map(|index| {
                let x = (index % grid) as f64 / half - 1.0;
                let y = (index / grid) as f64 / half - 1.0;
                let r = x.hypot(y);
                let class = match index % 11 {
                    _ if r > 1.3 => SampleClass::Invalid(InvalidReason::Clipped),
                    _ if r > 1.1 => SampleClass::Exterior,
                    0 | 5 => SampleClass::Boundary,
                    _ => SampleClass::Interior,
                };
                let x_s = if class == SampleClass::Exterior && index % 3 == 0 {
                    f64::NAN
                } else {
                    0.9 * x + 0.05 * x * r * r
                };
                let outputs = [
                    0.3 * x,
                    0.3 * y - 0.01 * y * y,
                    x_s,
                    0.9 * y + 0.04 * y * r,
                    (1.0 - 0.2 * r * r).max(0.0),
                    0.8 * r * r,
                    (0.6 * r + 0.1 * x).powi(2),
                    0.5 + 0.4 * y,
                    0.7 * (x * x + 0.5 * y * y),
                ];
                DatasetSample {
                    entrance_mm: [x, y],
                    inputs: [x, y, r, 1.0 - r],
                    outputs,
                    class,
                }
            })
            .collect();
        unit_square_block(grid, samples)
    }

    /// Blocks handed in as already traced (the ghost's selection blocks) give the zone fit
    /// that tracing them again gives, bit for bit.
    #[test]
    fn blocks_traced_before_give_the_same_zone_fit() {
        use crate::training::GhostTracer;
        use flarefit_lenses::library::load_library_lens;
        use flarefit_lenses::{Ghost, OpticalSystem};
        let file = load_library_lens("heliar-tronnier").expect("library lens");
        let system = OpticalSystem::from_lens_file(&file, None).expect("system");
        let config = FitConfig {
            grid: 16,
            probe_grid: 16,
            ..FitConfig::quick_preset()
        };
        let tracer = GhostTracer::new(&system, Ghost { a: 3, b: 0 }, &config.wavelengths_nm);
        let source = BlockSource::traced(tracer, &[10.0, 10.5], config.grid, config.probe_grid);
        let solver = vec![GreedyConfig::default(); OUTPUT_COUNT];
        let sets: Vec<Vec<Monomial>> = (0..OUTPUT_COUNT)
            .map(|_| vec![Monomial::CONSTANT, Monomial::new([0, 1, 0, 0])])
            .collect();
        // Zone 1's blocks traced before, and one of zone 0's (never to be taken for zone 1).
        let mut traced: Vec<DatasetBlock> = [(0, 1), (1, 0), (1, 2), (1, 1)]
            .iter()
            .map(|&(zone, wavelength)| source.block(zone, wavelength).unwrap().into_owned())
            .collect();
        let fresh = fit_zone(&source, &[], 1, &sets, &config, &solver).unwrap();
        let reused = fit_zone(&source, &traced, 1, &sets, &config, &solver).unwrap();
        assert!(fresh.valid_fraction > 0.5, "{}", fresh.valid_fraction);
        assert_eq!(reused, fresh);
        // The handed-in blocks are what is fitted: a moved sensor position in zone 1's
        // 550 nm block moves that wavelength's fit, and nothing else.
        for sample in &mut traced[3].samples {
            sample.outputs[2] += 1.0;
        }
        let moved = fit_zone(&source, &traced, 1, &sets, &config, &solver).unwrap();
        assert_ne!(moved.coefficients[1][2], fresh.coefficients[1][2]);
        assert_eq!(moved.coefficients[0], fresh.coefficients[0]);
        assert_eq!(moved.coefficients[2], fresh.coefficients[2]);
    }

    #[test]
    fn shared_block_powers_fit_each_output_on_its_own_rows() {
        let block = mixed_block();
        let (dataset, config) = single_block_dataset(&block);
        let source = BlockSource::Stored(&dataset);
        let solver = vec![GreedyConfig::default(); OUTPUT_COUNT];
        let sets: Vec<Vec<Monomial>> = (0..OUTPUT_COUNT)
            .map(|output| {
                let mut set = vec![Monomial::CONSTANT, Monomial::new([1, 0, 0, 0])];
                set.push(Monomial::new([0, 1 + (output % 3) as u8, 0, 0]));
                set.push(Monomial::new([0, 0, 2, (output % 2) as u8]));
                set
            })
            .collect();
        let fit = fit_zone(&source, &[], 0, &sets, &config, &solver).unwrap();
        let mut kept_counts = Vec::new();
        for (output, set) in sets.iter().enumerate() {
            let system = output_system(&block, output, &config.weights, None);
            kept_counts.push(system.targets.len());
            let own =
                fit_coefficients(std::slice::from_ref(&system), set, &solver[output]).unwrap();
            let found = &fit.coefficients[0][output];
            if Output::ALL[output].is_rim_ratio() {
                // A rim ratio may be refitted with its misclassified rays weighed more; what
                // it keeps never puts more light on the wrong side of its rim.
                let block_system = output_block_system(&block, output, &config.weights);
                let wrong = |coefficients: &[f64]| {
                    let predictions: Vec<f64> = system
                        .inputs
                        .iter()
                        .map(|input| evaluate_polynomial(set, coefficients, input))
                        .collect();
                    misclassified_tau(&block, &block_system, &predictions)
                };
                let (kept, first) = (wrong(found), wrong(&own.coefficients[0]));
                assert!(kept <= first, "output {output}: {kept} > {first}");
            } else {
                let expected: Vec<u64> = own.coefficients[0].iter().map(|c| c.to_bits()).collect();
                let found: Vec<u64> = found.iter().map(|c| c.to_bits()).collect();
                assert_eq!(found, expected, "output {output}");
                let rmse = valid_rmse(&block, output, set, &own.coefficients[0]);
                assert_eq!(
                    fit.rmse[output].to_bits(),
                    rmse.to_bits(),
                    "output {output}"
                );
            }
        }
        kept_counts.sort();
        kept_counts.dedup();
        assert!(
            kept_counts.len() >= 3,
            "outputs keep the same rows: {kept_counts:?}"
        );
    }

    /// A 32² block whose squared rim ratio ρ² = 0.3 + 0.7 r⁸ (crossing 1 at r = 1) the set
    /// a + b r² + c x + d y cannot follow.
    fn rim_ratio_its_terms_cannot_follow() -> (DatasetBlock, Vec<Monomial>) {
        let mut block = mixed_block_of_grid(32);
        for sample in &mut block.samples {
            let r = sample.inputs[2];
            sample.outputs[5] = 0.3 + 0.7 * r.powi(8);
        }
        let set = vec![
            Monomial::CONSTANT,
            Monomial::new([0, 0, 2, 0]),
            Monomial::new([1, 0, 0, 0]),
            Monomial::new([0, 1, 0, 0]),
        ];
        (block, set)
    }

    /// The rim ratio of [`rim_ratio_its_terms_cannot_follow`] puts light on the wrong side
    /// of its rim after one solve; the refit moves the crossing back and puts less τ there.
    #[test]
    fn a_rim_ratio_its_terms_cannot_follow_is_refitted_towards_its_rim() {
        let (block, set) = rim_ratio_its_terms_cannot_follow();
        let (dataset, config) = single_block_dataset(&block);
        let source = BlockSource::Stored(&dataset);
        let solver = vec![GreedyConfig::default(); OUTPUT_COUNT];
        let sets = vec![set.clone(); OUTPUT_COUNT];
        let fit = fit_zone(&source, &[], 0, &sets, &config, &solver).unwrap();
        let system = output_block_system(&block, 5, &config.weights);
        let fitted = output_system(&block, 5, &config.weights, None);
        let wrong = |coefficients: &[f64]| {
            let predictions: Vec<f64> = fitted
                .inputs
                .iter()
                .map(|input| evaluate_polynomial(&set, coefficients, input))
                .collect();
            misclassified_tau(&block, &system, &predictions)
        };
        let once = fit_coefficients(std::slice::from_ref(&fitted), &set, &solver[5]).unwrap();
        let first = wrong(&once.coefficients[0]);
        let kept = wrong(&fit.coefficients[0][5]);
        assert!(
            first > 0.0,
            "the plain fit already puts every ray on its side"
        );
        assert!(kept < first, "refit {kept} ≥ first solve {first}");
        // No passes: the plain solve, bit for bit.
        let plain_config = FitConfig {
            rim_refit: RimRefitConfig {
                passes: 0,
                ..RimRefitConfig::default()
            },
            ..config.clone()
        };
        let plain = fit_zone(&source, &[], 0, &sets, &plain_config, &solver).unwrap();
        assert_eq!(plain.coefficients[0][5], once.coefficients[0]);
    }

    /// The refits that update the first solve's triangular factor give the refits solved
    /// from scratch (no factor), to rounding: the same coefficients, RMSE and condition.
    #[test]
    fn refits_from_the_factor_equal_refits_from_scratch() {
        let (block, set) = rim_ratio_its_terms_cannot_follow();
        let config = FitConfig::default();
        let solver = GreedyConfig::default();
        let powers = BlockPowers::new(&block_inputs(&block), solver.max_exponent);
        let system = output_block_system(&block, 5, &config.weights);
        let refit = |with_factor: bool| {
            let (first, factor) =
                fit_coefficients_on_block_with_factor(&powers, &system, &set, &solver).unwrap();
            assert!(factor.is_some());
            let refit = RimRefitConfig {
                passes: 2,
                ..RimRefitConfig::default()
            };
            let factor = factor.filter(|_| with_factor);
            let tau = valid_tau(&block);
            refit_towards_the_rim(
                &refit, &powers, &block, &system, &set, &solver, first, factor, tau,
            )
            .unwrap()
        };
        let (updated, scratch) = (refit(true), refit(false));
        let plain = fit_coefficients_on_block(&powers, &system, &set, &solver).unwrap();
        assert_ne!(
            scratch.coefficients, plain.coefficients,
            "no refit was kept"
        );
        for (a, b) in updated.coefficients[0].iter().zip(&scratch.coefficients[0]) {
            assert!((a - b).abs() <= 1e-9 * b.abs().max(1e-3), "{a} against {b}");
        }
        let rmse = (updated.system_rmse[0], scratch.system_rmse[0]);
        assert!((rmse.0 - rmse.1).abs() <= 1e-9 * rmse.1, "{rmse:?}");
        let condition = (updated.condition_numbers[0], scratch.condition_numbers[0]);
        assert!(
            (condition.0 - condition.1).abs() <= 1e-8 * condition.1,
            "{condition:?}"
        );
    }
}
