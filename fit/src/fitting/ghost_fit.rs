//! Fitting one ghost: choose each output's monomials on the selection zones, fit every zone,
//! repair zones without data from their neighbours, and assemble the ghost's table.

use super::flagged_zone_counts::FlaggedZoneCounts;
use anyhow::{Context, Result};
use flarefit_schemas::coefficient_table::{
    step_for_error_bound, GhostTableParts, OUTPUT_COUNT, OUTPUT_NAMES,
};
use flarefit_schemas::coefficient_table::{Output, ZoneFlag};
use flarefit_schemas::dataset::DatasetBlock;
use flarefit_schemas::fit_config::FitConfig;
use rayon::prelude::*;

use super::block_source::BlockSource;
use super::deterministic_subsample::{derived_seed, subsample_indices};
use super::held_out_term_check::checkerboard_error;
use super::output_systems::output_system;
use super::zone_fit::{fit_zone, fit_zone_continuation, ZoneFit, CONTINUATION_REACH};
use crate::solver::{greedy_fit, GreedyConfig, Monomial, Parity, SystemFlag};

/// Below this share of valid rays a zone is flagged (the "at least half").
const FEW_VALID_FRACTION: f64 = 0.5;

/// Below this share of valid rays a zone's own fit is not kept: a sliver of a ghost (a few
/// dozen rays in one corner of the domain) gives a polynomial that is right on those rays
/// and arbitrary elsewhere in the domain, where neighbouring angles light the sensor. Such a
/// zone is treated like one without data (nearest fitted zone's geometry, τ = 0,
/// `UsedNeighbour`). Measured on itoh-zoom@mid: a 2 %-valid zone of ghost (18,11)
/// (condition 1.1e5) put rays 10⁵ px away at the neighbouring held-out angle.
pub const MIN_FITTED_VALID_FRACTION: f64 = 0.05;

/// Storage index of τ among the outputs.
const TAU_OUTPUT: usize = 4;

/// Share of each output's stop error that storing its coefficients on a quantization grid
/// may add, at worst, anywhere on the domain (see the schemas' `coefficient_quantization`):
/// 1/20, so the 1e-3 mm sensor stop error allows 5e-5 mm (0.002 px at 1920 px).
pub const QUANTIZATION_SHARE_OF_STOP_ERROR: f64 = 0.05;

/// What fitting one ghost gave.
#[derive(Debug, Clone)]
pub struct GhostFitReport {
    /// Terms per output.
    pub terms: [usize; OUTPUT_COUNT],
    /// Median over zones of the sensor RMSE (the larger of x and y), mm.
    pub median_sensor_rmse_mm: f64,
    /// Largest sensor RMSE of any zone with valid rays, mm.
    pub worst_sensor_rmse_mm: f64,
    /// The zones by flag (`flagged()`: flagged for any reason).
    pub flagged_by_cause: FlaggedZoneCounts,
    /// Sensor-position outputs whose search went past
    /// `search.sensor_terms_before_held_out_check` terms, by what the held-out check kept.
    pub larger_sensor_sets: LargerSetChecks,
    /// Wall time of choosing the monomials (tracing the selection blocks included), s.
    pub selection_seconds: f64,
    /// Wall time of fitting every zone after the selection (tracing included), s.
    pub zone_seconds: f64,
}

/// The solver settings of each output: the search config with that output's stop error
/// and, when symmetry is on, x outputs odd in x_p and the others even. The τ stop error is
/// relative to the ghost's peak τ (`peak_tau`).
pub fn solver_configs(config: &FitConfig, peak_tau: f64) -> Vec<GreedyConfig> {
    (0..OUTPUT_COUNT)
        .map(|output| GreedyConfig {
            max_terms: config.search.max_terms_of(output),
            max_exponent: config.search.max_exponent,
            stop_rmse: if output == 4 {
                config.search.stop_rmse_of(output) * peak_tau
            } else {
                config.search.stop_rmse_of(output)
            },
            accept_margin: config.search.accept_margin,
            parity_in_first_input: config.search.use_symmetry.then(|| {
                if OUTPUT_NAMES[output].starts_with('x') {
                    Parity::Odd
                } else {
                    Parity::Even
                }
            }),
            ..GreedyConfig::default()
        })
        .collect()
}

/// Sensor-position outputs whose search went past the terms kept unchecked, by what the
/// held-out check (`held_out_term_check`) decided.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct LargerSetChecks {
    /// Outputs that kept the larger set (lower held-out error).
    pub kept: usize,
    /// Outputs that kept the smaller set (the larger one did worse off its training rays).
    pub refused: usize,
}

impl LargerSetChecks {
    /// The counts of `self` and `other` added.
    pub fn plus(self, other: LargerSetChecks) -> LargerSetChecks {
        LargerSetChecks {
            kept: self.kept + other.kept,
            refused: self.refused + other.refused,
        }
    }
}

/// Evenly spread zone indices used to choose the monomials (first and last included).
///
/// Spread by index, not by angle: refined zones crowd where the bright ghosts change
/// fastest, which is where their terms are hardest to choose. Spreading the selection
/// evenly in angle instead took heliar-tronnier's (4,0) (its refined zones 1/32° apart over
/// 28°–39°) from 0.206 to 0.421 px held-out RMSE at the reference preset.
pub fn selection_zones(zone_count: usize, wanted: usize) -> Vec<usize> {
    let wanted = wanted.clamp(1, zone_count.max(1));
    if wanted == 1 || zone_count <= 1 {
        return vec![zone_count / 2];
    }
    let mut zones: Vec<usize> = (0..wanted)
        .map(|i| (i * (zone_count - 1) + (wanted - 1) / 2) / (wanted - 1))
        .collect();
    zones.dedup();
    zones
}

/// The monomial sets of a ghost's outputs, with what choosing them gave.
struct ChosenMonomials {
    /// Per output, its monomials.
    sets: Vec<Vec<Monomial>>,
    /// What the held-out check of the sensor outputs decided.
    larger_sensor_sets: LargerSetChecks,
    /// Per output, the solver settings used (they depend on the selection blocks' peak τ).
    solver: Vec<GreedyConfig>,
    /// The selection blocks, every wavelength of each selection zone: the zone fits read
    /// them instead of tracing them again.
    blocks: Vec<DatasetBlock>,
}

/// Chooses the monomial set of every output on the selection zones.
fn choose_monomials(
    source: &BlockSource<'_>,
    ghost_key: u64,
    config: &FitConfig,
) -> Result<ChosenMonomials> {
    let with_data: Vec<usize> = (0..source.zone_count())
        .filter(|&zone| source.zone_may_have_data(zone))
        .collect();
    let zones = if with_data.is_empty() {
        selection_zones(source.zone_count(), config.search.selection_zones)
    } else {
        // A long lens sees a ghost only over a few degrees: spread the selection over the
        // zones that have data, not over the whole angle range.
        selection_zones(with_data.len(), config.search.selection_zones)
            .into_iter()
            .map(|index| with_data[index])
            .collect()
    };
    let wavelengths = config.wavelengths_nm.len();
    let pairs: Vec<(usize, usize)> = zones
        .iter()
        .flat_map(|&z| (0..wavelengths).map(move |w| (z, w)))
        .collect();
    let blocks = pairs
        .par_iter()
        .map(|&(zone, wavelength)| source.block(zone, wavelength).map(|b| b.into_owned()))
        .collect::<Result<Vec<_>>>()?;
    let peak_tau = blocks
        .iter()
        .flat_map(|b| b.samples.iter())
        .filter(|s| crate::training::sample_classification::is_valid_class(s.class))
        .map(|s| s.outputs[4])
        .fold(0.0, f64::max);
    let solver = solver_configs(config, peak_tau);
    // The outputs' searches are independent: run side by side, each is the same search
    // (and gives the same set) as alone, and the cores stay busy between the rounds of one.
    // Collected in output order, so that the error reported is the first output's.
    let chosen = (0..OUTPUT_COUNT)
        .into_par_iter()
        .map(|output| {
            choose_output_monomials(&blocks, &pairs, output, ghost_key, config, &solver[output])
        })
        .collect::<Vec<Result<_>>>()
        .into_iter()
        .collect::<Result<Vec<_>>>()?;
    let larger_sensor_sets = chosen
        .iter()
        .fold(LargerSetChecks::default(), |sum, (_, check)| {
            sum.plus(*check)
        });
    Ok(ChosenMonomials {
        sets: chosen.into_iter().map(|(set, _)| set).collect(),
        larger_sensor_sets,
        solver,
        blocks,
    })
}

/// The monomial set of one output, chosen on the selection `blocks` (one per (zone,
/// wavelength) of `pairs`) from each block's fixed subsample, and what the held-out check
/// decided. A sensor output is first searched with at most
/// `search.sensor_terms_before_held_out_check` terms; only when that search uses all of
/// them is it searched again with `solver.max_terms`, and the larger set is kept only where
/// [`holds_up_against`](super::held_out_term_check::CheckerboardError::holds_up_against)
/// the smaller one.
fn choose_output_monomials(
    blocks: &[DatasetBlock],
    pairs: &[(usize, usize)],
    output: usize,
    ghost_key: u64,
    config: &FitConfig,
    solver: &GreedyConfig,
) -> Result<(Vec<Monomial>, LargerSetChecks)> {
    let systems: Vec<_> = blocks
        .iter()
        .zip(pairs)
        .map(|(block, &(zone, wavelength))| {
            let seed = derived_seed(config.seed, &[ghost_key, zone as u64, wavelength as u64]);
            let indices =
                subsample_indices(block.samples.len(), config.search.selection_samples, seed);
            output_system(block, output, &config.weights, Some(&indices))
        })
        .filter(|system| !system.targets.is_empty())
        .collect();
    if systems.is_empty() {
        // No data anywhere: a single admissible term whose coefficients come out zero.
        let exponents = if solver.parity_in_first_input == Some(Parity::Odd) {
            [1, 0, 0, 0]
        } else {
            [0, 0, 0, 0]
        };
        return Ok((vec![Monomial::new(exponents)], LargerSetChecks::default()));
    }
    let search = |solver: &GreedyConfig| {
        greedy_fit(&systems, solver)
            .map(|fit| fit.monomials)
            .with_context(|| format!("choosing the terms of {}", OUTPUT_NAMES[output]))
    };
    let unchecked = config.search.sensor_terms_before_held_out_check;
    let is_sensor = matches!(
        Output::ALL.get(output),
        Some(Output::SensorX | Output::SensorY)
    );
    if !is_sensor || unchecked >= solver.max_terms {
        return Ok((search(solver)?, LargerSetChecks::default()));
    }
    let smaller = search(&GreedyConfig {
        max_terms: unchecked,
        ..solver.clone()
    })?;
    if smaller.len() < unchecked {
        return Ok((smaller, LargerSetChecks::default()));
    }
    // A fresh search, not one going on from `smaller` (`greedy_fit_from`): measured on
    // heliar-tronnier's (4,0), going on from the 20 terms gave 0.143 / 0.521 / 1.316 px held
    // out against 0.138 / 0.495 / 1.074, and double-gauss's searches did not grow at all.
    let larger = search(solver)?;
    if larger.len() <= smaller.len() {
        return Ok((smaller, LargerSetChecks::default()));
    }
    let error_of = |set: &[Monomial]| {
        checkerboard_error(blocks, output, set, &config.weights, solver, larger.len())
            .with_context(|| format!("checking the terms of {}", OUTPUT_NAMES[output]))
    };
    if error_of(&larger)?.holds_up_against(&error_of(&smaller)?) {
        Ok((
            larger,
            LargerSetChecks {
                kept: 1,
                refused: 0,
            },
        ))
    } else {
        Ok((
            smaller,
            LargerSetChecks {
                kept: 0,
                refused: 1,
            },
        ))
    }
}

/// The ghost's distinct monomials, sorted, and each output's indices into them.
fn merge_monomial_sets(sets: &[Vec<Monomial>]) -> (Vec<[u8; 4]>, Vec<Vec<u16>>) {
    let mut all: Vec<[u8; 4]> = sets.iter().flatten().map(|m| m.exponents).collect();
    all.sort_unstable();
    all.dedup();
    let terms = sets
        .iter()
        .map(|set| {
            set.iter()
                .map(|m| all.binary_search(&m.exponents).unwrap_or(0) as u16)
                .collect()
        })
        .collect();
    (all, terms)
}

/// The flag of a zone from its fit.
fn zone_flag(fit: &ZoneFit, ridge_lambda: f64) -> ZoneFlag {
    if fit.valid_fraction < FEW_VALID_FRACTION {
        return ZoneFlag::FewValidSamples {
            valid_fraction: fit.valid_fraction as f32,
        };
    }
    if fit.flags.iter().any(|f| {
        matches!(
            f,
            SystemFlag::IllConditioned { .. } | SystemFlag::UnderSampled { .. }
        )
    }) {
        return ZoneFlag::Regularized {
            lambda: ridge_lambda as f32,
        };
    }
    ZoneFlag::Ok
}

/// Fits one ghost: its table parts and a summary. Its interfaces seed its subsamples.
pub fn fit_ghost(
    source: &BlockSource<'_>,
    interfaces: [u16; 2],
    config: &FitConfig,
    on_zone: &(dyn Fn() + Sync),
) -> Result<(GhostTableParts, GhostFitReport)> {
    let ghost_key = ((interfaces[0] as u64) << 16) | interfaces[1] as u64;
    let selection_start = std::time::Instant::now();
    let ChosenMonomials {
        sets,
        larger_sensor_sets,
        solver,
        blocks: selection_blocks,
    } = choose_monomials(source, ghost_key, config)?;
    let selection_seconds = selection_start.elapsed().as_secs_f64();
    let zones_start = std::time::Instant::now();
    let zone_count = source.zone_count();
    let mut fits = (0..zone_count)
        .into_par_iter()
        .map(|zone| {
            let fit = fit_zone(source, &selection_blocks, zone, &sets, config, &solver);
            on_zone();
            fit
        })
        .collect::<Result<Vec<ZoneFit>>>()?;
    let mut flags: Vec<ZoneFlag> = fits
        .iter()
        .map(|f| zone_flag(f, solver[0].ridge_lambda))
        .collect();
    // Zones without enough valid rays take the geometry (coefficients and domain) of the
    // nearest zone with some, and τ = 0: the ghost does not reach the sensor there, so a runtime blending towards
    // such a zone fades the ghost out instead of drawing the neighbour's ghost.
    let with_data: Vec<usize> = (0..zone_count)
        .filter(|&z| fits[z].valid_fraction >= MIN_FITTED_VALID_FRACTION)
        .collect();
    // Whose domain each zone's polynomials live on (its own unless copied).
    let mut domain_of: Vec<usize> = (0..zone_count).collect();
    let mut continued_zones: Vec<usize> = Vec::new();
    if !with_data.is_empty() {
        for zone in 0..zone_count {
            if fits[zone].valid_fraction >= MIN_FITTED_VALID_FRACTION {
                continue;
            }
            let nearest = *with_data
                .iter()
                .min_by_key(|&&z| (z as i64 - zone as i64).abs())
                .unwrap_or(&zone);
            fits[zone].coefficients = fits[nearest].coefficients.clone();
            for per_output in &mut fits[zone].coefficients {
                per_output[TAU_OUTPUT].iter_mut().for_each(|c| *c = 0.0);
            }
            flags[zone] = ZoneFlag::UsedNeighbour {
                zone: nearest as u16,
            };
            domain_of[zone] = nearest;
        }
        // A zone next to a lit one is blended with it: give it the ghost's continued rays
        // over its own block (traced over the lit zone's domain when its probe found
        // nothing, see `BlockSource::traced`), τ included; its ρ and stop outputs then clip
        // them where the tracer does, instead of dimming the whole ghost. While a continued
        // zone still lights the sensor at some wavelength, the next zone out is continued
        // too (up to `CONTINUATION_REACH` zones): blending towards a zone with τ = 0 would
        // halve the light of the rays still lit halfway, and freeze their geometry.
        let lit_zones: Vec<bool> = fits
            .iter()
            .map(|f| f.valid_fraction >= MIN_FITTED_VALID_FRACTION)
            .collect();
        let lit = |z: usize| lit_zones[z];
        let mut frontier: Vec<(usize, isize)> = (0..zone_count)
            .filter(|&zone| !lit(zone))
            .filter_map(|zone| match flags[zone] {
                ZoneFlag::UsedNeighbour { zone: nearest }
                    if (nearest as usize).abs_diff(zone) == 1 =>
                {
                    Some((zone, zone as isize - nearest as isize))
                }
                _ => None,
            })
            .collect();
        for _ in 0..CONTINUATION_REACH {
            if frontier.is_empty() {
                break;
            }
            let continuations = frontier
                .par_iter()
                .map(|&(zone, _)| fit_zone_continuation(source, zone, &sets, config, &solver))
                .collect::<Result<Vec<_>>>()?;
            let mut next: Vec<(usize, isize)> = Vec::new();
            for (&(zone, outward), continuation) in frontier.iter().zip(continuations) {
                let Some(continuation) = continuation else {
                    continue;
                };
                fits[zone].coefficients = continuation.coefficients;
                continued_zones.push(zone);
                domain_of[zone] = zone;
                let further = zone as isize + outward;
                if !continuation.lights_the_sensor || further < 0 {
                    continue;
                }
                let further = further as usize;
                let free = further < zone_count
                    && !lit(further)
                    && !continued_zones.contains(&further)
                    && !frontier.iter().any(|&(z, _)| z == further)
                    && !next.iter().any(|&(z, _)| z == further);
                if free {
                    next.push((further, outward));
                }
            }
            frontier = next;
        }
        // Zones further out take the outermost continued geometry on their lit side with
        // τ = 0: between them and that zone the ghost stays where its rays go, and dark.
        for zone in 0..zone_count {
            let ZoneFlag::UsedNeighbour { zone: nearest } = flags[zone] else {
                continue;
            };
            let nearest = nearest as usize;
            if continued_zones.contains(&zone) || nearest.abs_diff(zone) < 2 {
                continue;
            }
            let towards_lit: Vec<usize> = if zone > nearest {
                (nearest + 1..zone).rev().collect()
            } else {
                (zone + 1..nearest).collect()
            };
            if let Some(&continued_zone) = towards_lit.iter().find(|z| continued_zones.contains(z))
            {
                fits[zone].coefficients = fits[continued_zone].coefficients.clone();
                for per_output in &mut fits[zone].coefficients {
                    per_output[TAU_OUTPUT].iter_mut().for_each(|c| *c = 0.0);
                }
                domain_of[zone] = continued_zone;
            }
        }
    }
    let mut flagged_by_cause = FlaggedZoneCounts::of(&flags);
    flagged_by_cause.continued = continued_zones.len();
    let (monomials, output_terms) = merge_monomial_sets(&sets);
    let coefficient_steps: [f32; OUTPUT_COUNT] = std::array::from_fn(|output| {
        let exponents: Vec<[u8; 4]> = output_terms[output]
            .iter()
            .map(|&index| monomials[index as usize])
            .collect();
        step_for_error_bound(
            solver[output].stop_rmse * QUANTIZATION_SHARE_OF_STOP_ERROR,
            &exponents,
        )
    });
    let mut sensor_rmse: Vec<f64> = fits
        .iter()
        .filter(|f| f.valid_fraction >= MIN_FITTED_VALID_FRACTION)
        .map(|f| f.rmse[2].max(f.rmse[3]))
        .collect();
    sensor_rmse.sort_by(f64::total_cmp);
    let median = sensor_rmse
        .get(sensor_rmse.len() / 2)
        .copied()
        .unwrap_or(0.0);
    let worst = sensor_rmse.last().copied().unwrap_or(0.0);
    // Copied coefficients are polynomials over the zone they came from: the zone takes that
    // domain too, or blending towards it would evaluate them elsewhere.
    let domains = (0..zone_count)
        .map(|z| source.domain(domain_of[z]))
        .collect::<Result<Vec<_>>>()?;
    let parts = GhostTableParts {
        interfaces,
        rim_interfaces: source.rim_interfaces(),
        domains,
        monomials,
        output_terms,
        coefficients: fits
            .iter()
            .map(|f| {
                f.coefficients
                    .iter()
                    .map(|w| {
                        w.iter()
                            .map(|o| o.iter().map(|&c| c as f32).collect())
                            .collect()
                    })
                    .collect()
            })
            .collect(),
        coefficient_steps,
        rmse: fits.iter().map(|f| f.rmse.map(|r| r as f32)).collect(),
        zone_flags: flags,
        zone_condition: fits
            .iter()
            .map(|f| f.condition.min(f32::MAX as f64) as f32)
            .collect(),
        peak_tau: fits.iter().map(|f| f.peak_tau).fold(0.0, f64::max) as f32,
        energy_rank: fits.iter().map(|f| f.flux_mm2).fold(0.0, f64::max) as f32,
        valid_fraction: fits.iter().map(|f| f.valid_fraction as f32).collect(),
    };
    let report = GhostFitReport {
        terms: std::array::from_fn(|o| sets[o].len()),
        median_sensor_rmse_mm: median,
        worst_sensor_rmse_mm: worst,
        flagged_by_cause,
        larger_sensor_sets,
        selection_seconds,
        zone_seconds: zones_start.elapsed().as_secs_f64(),
    };
    Ok((parts, report))
}

#[cfg(test)]
mod tests {
    use super::*;
    use flarefit_schemas::coefficient_table::Output;

    #[test]
    fn sensor_and_rest_rim_outputs_take_their_own_term_budgets() {
        let mut config = FitConfig::default();
        config.search.max_terms = 3;
        config.search.max_sensor_terms = 7;
        config.search.max_rest_rim_terms = 5;
        for (output, solver) in solver_configs(&config, 1.0).iter().enumerate() {
            let budget = match Output::ALL[output] {
                Output::SensorX | Output::SensorY => 7,
                Output::RimRatioRest => 5,
                _ => 3,
            };
            assert_eq!(solver.max_terms, budget, "{}", OUTPUT_NAMES[output]);
        }
    }

    /// Even with no monomial shared between outputs, a ghost fitted at a preset's budgets
    /// fits the GPU kernel's monomial array (the upload refuses a ghost with more).
    #[test]
    fn preset_term_budgets_fit_the_gpu_monomial_array() {
        for config in [FitConfig::default(), FitConfig::quick_preset()] {
            let most: usize = (0..OUTPUT_COUNT)
                .map(|output| config.search.max_terms_of(output))
                .sum();
            assert!(
                most <= flarefit_runtime::gpu::MAX_GPU_MONOMIALS,
                "{most} monomials"
            );
        }
    }
}
