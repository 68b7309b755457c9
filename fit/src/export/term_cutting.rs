//! Cutting a ghost's terms to the fewest that meet a tolerance per output, by backward
//! elimination: drop the term whose removal raises the held-out error least, refit the
//! remaining terms by weighted least squares on the reference fit grid (the exact tracer
//! with `--lens`: a refit; the full table's predictions without: a validated truncation),
//! and stop before the held-out error would exceed the tolerance. Outputs whose terms all
//! stay keep the table's coefficients untouched. A squared rim ratio's refit is followed by
//! the fit's rim-crossing reweighting ([`refit_towards_the_rim`]) with the table's
//! `[rim_refit]` settings, as the fitter solved it, so that a cut ratio keeps its crossing
//! of 1 where the reference has it; and a rim ratio's term goes only while the τ the ratio
//! puts on the wrong side of 1 on the held-out grid stays within
//! [`CutTolerance::added_misclassified_share`] of what the full table's puts there.

use anyhow::Result;
use flarefit_schemas::coefficient_table::{GhostTable, Output, OUTPUT_COUNT};
use flarefit_schemas::dataset::DatasetBlock;
use flarefit_schemas::fit_config::{ClassWeights, RimRefitConfig};

use crate::fitting::output_systems::{block_inputs, output_block_system};
use crate::fitting::rim_crossing_reweighting::{fit_towards_the_rim, on_the_wrong_side, valid_tau};
use crate::solver::{
    evaluate_polynomial, fit_coefficients_on_block, BlockPowers, GreedyConfig, Monomial,
    MAX_SUPPORTED_EXPONENT,
};
use crate::training::sample_classification::is_valid_class;

/// The reference fit blocks a ghost's outputs are refitted on, with each block's power
/// table built once for every output and candidate set.
pub struct FitBlocks<'a> {
    /// The blocks, zone-major then wavelength, as
    /// [`reference_blocks`](super::reference_samples::reference_blocks) gives them.
    pub blocks: &'a [DatasetBlock],
    /// The power table of each block, up to [`MAX_SUPPORTED_EXPONENT`].
    powers: Vec<BlockPowers>,
    /// Σ τ over each block's valid rays (the rim refit's floor is a share of it).
    valid_tau: Vec<f64>,
}

impl<'a> FitBlocks<'a> {
    /// `blocks` with their power tables and valid τ.
    pub fn new(blocks: &'a [DatasetBlock]) -> FitBlocks<'a> {
        FitBlocks {
            blocks,
            powers: blocks
                .iter()
                .map(|block| BlockPowers::new(&block_inputs(block), MAX_SUPPORTED_EXPONENT))
                .collect(),
            valid_tau: blocks.iter().map(valid_tau).collect(),
        }
    }
}

/// How far a cut output may drift from the full table on the held-out grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CutTolerance {
    /// Largest held-out RMSE against the reference, output units.
    pub rmse: f64,
    /// For a squared rim ratio: the most τ it may put on the wrong side of 1 beyond what
    /// the full table's ratio puts there, as a share of the held-out valid τ
    /// ([`misclassified_share`]). Other outputs ignore it.
    pub added_misclassified_share: f64,
}

/// One output after cutting.
#[derive(Debug, Clone, PartialEq)]
pub struct CutOutput {
    /// The kept monomials, in the table's term order.
    pub monomials: Vec<[u8; 4]>,
    /// Coefficients per reference block (zone-major, then wavelength), one per monomial.
    pub coefficients: Vec<Vec<f64>>,
    /// Held-out RMSE against the reference over every block's valid rays, output units.
    pub held_out_rmse: f64,
    /// The same with every term of the table.
    pub full_rmse: f64,
    /// For a squared rim ratio, [`misclassified_share`] of the cut on the held-out blocks
    /// (0 for other outputs).
    pub held_out_misclassified_share: f64,
    /// The same with every term of the table.
    pub full_misclassified_share: f64,
}

/// For output `output` (a squared rim ratio) of `blocks` predicted by `monomials` with
/// `coefficients[block]`: Σ τ over the samples whose prediction lies on the other side of 1
/// from the reference's value, over Σ τ of the valid samples (0 when none is valid).
/// Samples clipped by another output count too, so the share bounds what this output
/// alone changes from above.
pub fn misclassified_share(
    blocks: &[DatasetBlock],
    output: usize,
    monomials: &[Monomial],
    coefficients: &[Vec<f64>],
) -> f64 {
    let tau = Output::Transmittance.index();
    let (mut wrong, mut valid) = (0.0, 0.0);
    for (block, coefficients) in blocks.iter().zip(coefficients) {
        for sample in &block.samples {
            let weight = sample.outputs[tau].max(0.0);
            if !weight.is_finite() {
                continue;
            }
            if is_valid_class(sample.class) {
                valid += weight;
            }
            let reference = sample.outputs[output];
            if reference.is_finite()
                && on_the_wrong_side(
                    evaluate_polynomial(monomials, coefficients, &sample.inputs),
                    reference,
                )
            {
                wrong += weight;
            }
        }
    }
    if valid > 0.0 {
        wrong / valid
    } else {
        0.0
    }
}

/// Pooled RMSE over the valid rays of `blocks` of `output` predicted by `monomials` with
/// `coefficients[block]`.
pub fn pooled_rmse(
    blocks: &[DatasetBlock],
    output: usize,
    monomials: &[Monomial],
    coefficients: &[Vec<f64>],
) -> f64 {
    let (mut sum, mut count) = (0.0, 0usize);
    for (block, coefficients) in blocks.iter().zip(coefficients) {
        for sample in block.samples.iter().filter(|s| is_valid_class(s.class)) {
            let error = evaluate_polynomial(monomials, coefficients, &sample.inputs)
                - sample.outputs[output];
            sum += error * error;
            count += 1;
        }
    }
    if count == 0 {
        0.0
    } else {
        (sum / count as f64).sqrt()
    }
}

/// The table's coefficients of `output` of `ghost` for `kept` term positions, per block.
fn table_coefficients(ghost: &GhostTable, output: usize, kept: &[usize]) -> Vec<Vec<f64>> {
    let zones = ghost.zone_count();
    let wavelengths = ghost.wavelength_count();
    (0..zones * wavelengths)
        .map(|system| {
            let (zone, wavelength) = (system / wavelengths, system % wavelengths);
            let all = ghost
                .coefficients_of(zone, wavelength, output)
                .unwrap_or_default();
            kept.iter()
                .map(|&t| all.get(t).copied().unwrap_or(0.0) as f64)
                .collect()
        })
        .collect()
}

/// Least-squares coefficients of `monomials` per fit block (a squared rim ratio then
/// refitted towards its rim with `rim_refit`); blocks with fewer weighted samples than
/// terms keep the table's coefficients of those terms (`fallback`).
fn refit(
    fit_blocks: &FitBlocks<'_>,
    output: usize,
    monomials: &[Monomial],
    fallback: &[Vec<f64>],
    rim_refit: &RimRefitConfig,
) -> Result<Vec<Vec<f64>>> {
    let config = GreedyConfig {
        max_exponent: MAX_SUPPORTED_EXPONENT,
        ..GreedyConfig::default()
    };
    let weights = ClassWeights::default();
    let rim_ratio = Output::ALL[output].is_rim_ratio();
    fit_blocks
        .blocks
        .iter()
        .zip(&fit_blocks.powers)
        .zip(&fit_blocks.valid_tau)
        .zip(fallback)
        .map(|(((block, powers), &valid_tau), fallback)| {
            // The samples with a positive weight: as many as the system has rows.
            let system = output_block_system(block, output, &weights);
            if system.rows.len() < monomials.len() {
                return Ok(fallback.clone());
            }
            let fit = if rim_ratio {
                fit_towards_the_rim(
                    rim_refit, powers, block, &system, monomials, &config, valid_tau,
                )?
            } else {
                fit_coefficients_on_block(powers, &system, monomials, &config)?
            };
            Ok(fit
                .coefficients
                .into_iter()
                .next()
                .unwrap_or_else(|| fallback.clone()))
        })
        .collect()
}

/// Cuts output `output` of `ghost` (whose zones and wavelengths match the blocks) to the
/// fewest terms within `tolerance` on the held-out blocks; `rim_refit` is how a squared
/// rim ratio's refit is reweighted towards its rim (the table's fit config).
pub fn cut_output(
    ghost: &GhostTable,
    output: usize,
    fit_blocks: &FitBlocks<'_>,
    held_out_blocks: &[DatasetBlock],
    tolerance: CutTolerance,
    rim_refit: &RimRefitConfig,
) -> Result<CutOutput> {
    let rim_ratio = Output::ALL[output].is_rim_ratio();
    let wrong_side_share = |monomials: &[Monomial], coefficients: &[Vec<f64>]| {
        if rim_ratio {
            misclassified_share(held_out_blocks, output, monomials, coefficients)
        } else {
            0.0
        }
    };
    let all_monomials = ghost.monomials_of(output).unwrap_or_default();
    let mut kept: Vec<usize> = (0..all_monomials.len()).collect();
    let as_monomials = |kept: &[usize]| -> Vec<Monomial> {
        kept.iter()
            .map(|&t| Monomial::new(all_monomials[t]))
            .collect()
    };
    let mut coefficients = table_coefficients(ghost, output, &kept);
    let full_rmse = pooled_rmse(held_out_blocks, output, &as_monomials(&kept), &coefficients);
    let full_misclassified_share = wrong_side_share(&as_monomials(&kept), &coefficients);
    let allowed_share = full_misclassified_share + tolerance.added_misclassified_share;
    let mut held_out_rmse = full_rmse;
    let mut held_out_misclassified_share = full_misclassified_share;
    while kept.len() > 1 {
        // The candidate with the least held-out error of those within both tolerances.
        let mut best: Option<(f64, f64, Vec<usize>, Vec<Vec<f64>>)> = None;
        for removed in 0..kept.len() {
            let candidate: Vec<usize> = kept
                .iter()
                .enumerate()
                .filter(|&(i, _)| i != removed)
                .map(|(_, &t)| t)
                .collect();
            let monomials = as_monomials(&candidate);
            let fallback = table_coefficients(ghost, output, &candidate);
            let refitted = refit(fit_blocks, output, &monomials, &fallback, rim_refit)?;
            let error = pooled_rmse(held_out_blocks, output, &monomials, &refitted);
            if !(error <= tolerance.rmse)
                || best
                    .as_ref()
                    .is_some_and(|(best_error, ..)| error >= *best_error)
            {
                continue;
            }
            let share = wrong_side_share(&monomials, &refitted);
            if share <= allowed_share {
                best = Some((error, share, candidate, refitted));
            }
        }
        match best {
            Some((error, share, candidate, refitted)) => {
                kept = candidate;
                coefficients = refitted;
                held_out_rmse = error;
                held_out_misclassified_share = share;
            }
            None => break,
        }
    }
    Ok(CutOutput {
        monomials: kept.iter().map(|&t| all_monomials[t]).collect(),
        coefficients,
        held_out_rmse,
        full_rmse,
        held_out_misclassified_share,
        full_misclassified_share,
    })
}

/// `ghost` with every output replaced by its cut: distinct monomials sorted, term lists
/// rebuilt, coefficients stored exactly (steps 0), `rmse[zone][output]` the largest
/// held-out RMSE over the zone's wavelengths.
pub fn rebuild_ghost(
    ghost: &GhostTable,
    cuts: &[CutOutput],
    held_out_blocks: &[DatasetBlock],
) -> GhostTable {
    let mut monomials: Vec<[u8; 4]> = cuts
        .iter()
        .flat_map(|c| c.monomials.iter().copied())
        .collect();
    monomials.sort_unstable();
    monomials.dedup();
    let output_terms: Vec<Vec<u16>> = cuts
        .iter()
        .map(|cut| {
            cut.monomials
                .iter()
                .map(|m| monomials.binary_search(m).unwrap_or(0) as u16)
                .collect()
        })
        .collect();
    let systems = ghost.zone_count() * ghost.wavelength_count();
    let mut coefficients = Vec::new();
    for system in 0..systems {
        for cut in cuts {
            coefficients.extend(cut.coefficients[system].iter().map(|&c| c as f32));
        }
    }
    let wavelengths = ghost.wavelength_count().max(1);
    let mut rmse = vec![0.0f32; ghost.zone_count() * OUTPUT_COUNT];
    for (output, cut) in cuts.iter().enumerate() {
        let set: Vec<Monomial> = cut.monomials.iter().map(|&m| Monomial::new(m)).collect();
        for (system, block) in held_out_blocks.iter().enumerate() {
            let zone = system / wavelengths;
            let error = pooled_rmse(
                std::slice::from_ref(block),
                output,
                &set,
                std::slice::from_ref(&cut.coefficients[system]),
            ) as f32;
            let slot = &mut rmse[zone * OUTPUT_COUNT + output];
            *slot = slot.max(error);
        }
    }
    GhostTable {
        monomials,
        output_terms,
        coefficients,
        coefficient_steps: vec![0.0; OUTPUT_COUNT],
        rmse,
        ..ghost.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::export::reference_samples::{reference_blocks, GridKind, Reference};
    use flarefit_schemas::codec::content_hash;
    use flarefit_schemas::coefficient_table::{
        uniform_zone_angles_deg, GhostTableParts, SamplingDomain, TableHeader, ZoneFlag,
        DEDICATED_RIM_COUNT, NO_RIM_INTERFACE,
    };

    const X: [u8; 4] = [1, 0, 0, 0];
    const Y: [u8; 4] = [0, 1, 0, 0];
    const X3: [u8; 4] = [3, 0, 0, 0];
    const Y2: [u8; 4] = [0, 2, 0, 0];
    const ONE: [u8; 4] = [0, 0, 0, 0];
    const X2: [u8; 4] = [2, 0, 0, 0];
    const X4: [u8; 4] = [4, 0, 0, 0];
    const Y4: [u8; 4] = [0, 4, 0, 0];

    /// An RMSE tolerance, and the export's allowance for rim ratios.
    fn rmse_within(rmse: f64) -> CutTolerance {
        CutTolerance {
            rmse,
            added_misclassified_share: crate::export::CUT_MISCLASSIFIED_SHARE,
        }
    }

    fn header() -> TableHeader {
        let (zone_angles_deg, zone_spacing_deg) = uniform_zone_angles_deg(0.0, 10.0, 3);
        TableHeader {
            lens_name: "synthetic".into(),
            lens_position: None,
            lens_hash: content_hash(b"lens"),
            fit_config_hash: content_hash(b"config"),
            fit_config_toml: "config".into(),
            wavelengths_nm: vec![550.0],
            zone_range_deg: [0.0, 10.0],
            zone_angles_deg,
            zone_spacing_deg,
            sensor_width_mm: 36.0,
            sensor_height_mm: 24.0,
            entrance_plane_z_mm: 0.0,
            stop_semi_aperture_mm: 5.0,
            efl_mm: 50.0,
            output_count: OUTPUT_COUNT as u8,
            generator: "test".into(),
        }
    }

    /// x_s = 10 x_p + 1e-6 x_p³ (a negligible term), y_s = 8 y_p + 0.3 y_p² (a needed one).
    fn ghost(header: &TableHeader) -> GhostTable {
        ghost_with_rim(header, 0.5, &[])
    }

    /// [`ghost`] with `rho_sq_1` = `constant` + Σ c m(x_p, y_p) over `extra` (monomial m,
    /// coefficient c; monomials the ghost does not have yet).
    fn ghost_with_rim(header: &TableHeader, constant: f32, extra: &[([u8; 4], f32)]) -> GhostTable {
        let mut monomials = vec![ONE, Y, Y2, X, X3];
        let mut rim_terms = vec![0];
        let mut rim = vec![constant];
        for &(monomial, c) in extra {
            rim_terms.push(monomials.len() as u16);
            monomials.push(monomial);
            rim.push(c);
        }
        let output_terms = vec![
            vec![3],
            vec![1],
            vec![3, 4],
            vec![1, 2],
            vec![0],
            rim_terms,
            vec![0],
            vec![0],
            vec![0],
        ];
        let per_output = vec![
            vec![0.5],
            vec![0.5],
            vec![10.0, 1e-6],
            vec![8.0, 0.3],
            vec![0.01],
            rim,
            vec![0.25],
            vec![0.0],
            vec![0.0],
        ];
        let domain = SamplingDomain {
            x_min_mm: -4.0,
            x_max_mm: 4.0,
            y_min_mm: -3.0,
            y_max_mm: 3.0,
        };
        let parts = GhostTableParts {
            interfaces: [3, 1],
            rim_interfaces: [NO_RIM_INTERFACE; DEDICATED_RIM_COUNT],
            domains: vec![domain; 3],
            monomials,
            output_terms,
            coefficients: vec![vec![per_output]; 3],
            coefficient_steps: [0.0; OUTPUT_COUNT],
            rmse: vec![[0.0; OUTPUT_COUNT]; 3],
            zone_flags: vec![ZoneFlag::Ok; 3],
            zone_condition: vec![1.0; 3],
            peak_tau: 0.01,
            energy_rank: 1.0,
            valid_fraction: vec![1.0; 3],
        };
        GhostTable::from_parts(parts, header).unwrap()
    }

    #[test]
    fn negligible_terms_go_and_needed_ones_stay() {
        let header = header();
        let ghost = ghost(&header);
        let fit = reference_blocks(Reference::FullTable, &ghost, &header, 10, GridKind::Fit);
        let fit = FitBlocks::new(&fit);
        let held = reference_blocks(Reference::FullTable, &ghost, &header, 10, GridKind::HeldOut);
        let rim = RimRefitConfig::default();
        let x_s = cut_output(&ghost, 2, &fit, &held, rmse_within(1e-4), &rim).unwrap();
        assert_eq!(x_s.monomials, vec![X]);
        // Dropping 1e-6 x_p³ and refitting x_p leaves at most ~1e-6 mm.
        assert!(
            x_s.held_out_rmse > 0.0 && x_s.held_out_rmse < 1e-6,
            "{x_s:?}"
        );
        assert!(x_s.full_rmse < 1e-9);
        let strict = cut_output(&ghost, 2, &fit, &held, rmse_within(1e-12), &rim).unwrap();
        assert_eq!(strict.monomials, vec![X, X3]);
        let y_s = cut_output(&ghost, 3, &fit, &held, rmse_within(1e-4), &rim).unwrap();
        assert_eq!(y_s.monomials, vec![Y, Y2]);

        let cuts: Vec<CutOutput> = (0..OUTPUT_COUNT)
            .map(|o| cut_output(&ghost, o, &fit, &held, rmse_within(1e-4), &rim).unwrap())
            .collect();
        let rebuilt = rebuild_ghost(&ghost, &cuts, &held);
        rebuilt.validate(&header).unwrap();
        assert_eq!(rebuilt.monomials, vec![ONE, Y, Y2, X]);
        assert_eq!(rebuilt.total_terms(), ghost.total_terms() - 1);
        let x_coefficient = rebuilt.coefficients_of(1, 0, 2).unwrap()[0];
        assert!((x_coefficient - 10.0).abs() < 1e-5, "{x_coefficient}");
    }

    /// The ghost whose rho_sq_1 is 0.3 + 1.4 (x_p⁴ + y_p⁴), and its full-table reference
    /// blocks on the `kind` grid of 24 rays per side.
    fn quartic_rim(kind: GridKind) -> (GhostTable, Vec<DatasetBlock>) {
        let header = header();
        let ghost = ghost_with_rim(&header, 0.3, &[(X4, 1.4), (Y4, 1.4)]);
        let blocks = reference_blocks(Reference::FullTable, &ghost, &header, 24, kind);
        (ghost, blocks)
    }

    /// rho_sq_1 = 0.3 + 1.4 (x_p⁴ + y_p⁴) crosses 1 on the curve x_p⁴ + y_p⁴ = 1/2; cut to
    /// 1, x_p² and y_p⁴, whose crossing can only approximate it in x_p, least squares alone
    /// puts part of the grid's rays on the wrong side of 1, and the reweighting towards the
    /// rim puts less τ there, while every other output's refit stays plain least squares,
    /// bit for bit.
    #[test]
    fn a_cut_rim_ratio_is_refitted_towards_its_rim() {
        let (_, blocks) = quartic_rim(GridKind::Fit);
        let fit = FitBlocks::new(&blocks);
        let plain = RimRefitConfig {
            passes: 0,
            ..RimRefitConfig::default()
        };
        let towards = RimRefitConfig::default();
        let cut = [Monomial::new(ONE), Monomial::new(X2), Monomial::new(Y4)];
        let fallback = vec![vec![0.0; 3]; blocks.len()];
        let wrong_side = |config: &RimRefitConfig| -> f64 {
            let coefficients = refit(&fit, 5, &cut, &fallback, config).unwrap();
            let weights = ClassWeights::default();
            blocks
                .iter()
                .zip(&fit.powers)
                .zip(&coefficients)
                .map(|((block, powers), c)| {
                    let system = output_block_system(block, 5, &weights);
                    let predictions = powers.polynomial_at_rows(&cut, c, &system.rows);
                    crate::fitting::rim_crossing_reweighting::misclassified_tau(
                        block,
                        &system,
                        &predictions,
                    )
                })
                .sum()
        };
        let (before, after) = (wrong_side(&plain), wrong_side(&towards));
        assert!(before > 0.0, "the cut must misplace the crossing: {before}");
        assert!(after < before, "reweighted {after} against plain {before}");
        let x_s = [Monomial::new(X)];
        let x_fallback = vec![vec![0.0]; blocks.len()];
        assert_eq!(
            refit(&fit, 2, &x_s, &x_fallback, &plain).unwrap(),
            refit(&fit, 2, &x_s, &x_fallback, &towards).unwrap()
        );
    }

    /// The same quartic rim ratio as above: with a loose RMSE tolerance and no validity
    /// allowance, cutting keeps every term (dropping any puts τ on the wrong side of 1,
    /// which the full table does not); with an unbounded allowance the same tolerance cuts
    /// terms and the cut misplaces light.
    #[test]
    fn a_rim_ratio_keeps_the_terms_its_crossing_needs() {
        let (ghost, blocks) = quartic_rim(GridKind::Fit);
        let fit = FitBlocks::new(&blocks);
        let (_, held) = quartic_rim(GridKind::HeldOut);
        let rim = RimRefitConfig::default();
        let cut = |added_misclassified_share: f64| {
            let tolerance = CutTolerance {
                rmse: 1.0,
                added_misclassified_share,
            };
            cut_output(&ghost, 5, &fit, &held, tolerance, &rim).unwrap()
        };
        let strict = cut(0.0);
        assert_eq!(strict.full_misclassified_share, 0.0, "{strict:?}");
        assert_eq!(strict.monomials, vec![ONE, X4, Y4], "{strict:?}");
        let loose = cut(f64::INFINITY);
        assert!(loose.monomials.len() < 3, "{loose:?}");
        assert!(loose.held_out_misclassified_share > 0.0, "{loose:?}");
    }
}
