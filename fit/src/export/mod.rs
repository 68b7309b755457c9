//! Scene-driven export (`flarefit export`): a coefficient table cut down to what one scene
//! can show. In order: zones outside the scene's light angles (one neighbour kept each
//! side) and wavelengths its colour mode does not use are dropped ([`zone_selection`]);
//! the dimmest ghosts are dropped while their summed peak energy over the scene's angles
//! stays below its threshold ([`ghost_energy`], [`ghost_selection`]; traced exactly with
//! the lens); each output's terms are cut to the fewest that meet the error budget
//! ([`term_cutting`], against [`reference_samples`]: the tracer, or the full table); the
//! coefficients are stored at the coarsest quantization step the budget allows
//! ([`precision_reduction`]); and the asset is then held against the budget on the scene's
//! angles ([`budget_validation`]). A ghost whose cut misses the budget ships uncut; a
//! budget even the full table misses is an error. [`export_report`] records it all.

pub mod budget_validation;
pub mod export_report;
pub mod ghost_energy;
pub mod ghost_selection;
pub mod precision_reduction;
pub mod reference_samples;
pub mod term_cutting;
pub mod zone_selection;

use anyhow::{bail, Result};
use flarefit_lenses::{paraxial_properties, OpticalSystem};
use flarefit_schemas::coefficient_table::{CoefficientTable, GhostTable, OUTPUT_COUNT};
use flarefit_schemas::fit_config::RimRefitConfig;
use flarefit_schemas::scene::SceneFile;
use rayon::prelude::*;

use budget_validation::{
    measure_against_full_table, measure_against_tracer, validation_angles_deg, GhostBudgetError,
};
use export_report::{ExportReport, GhostExportEntry, RimRefitUsed, TableCounts};
use ghost_energy::{table_peak_energies, traced_peak_energies};
use ghost_selection::select_ghosts;
use reference_samples::{reference_blocks, GridKind, Reference};
use term_cutting::{cut_output, rebuild_ghost, CutTolerance, FitBlocks};
use zone_selection::{kept_zone_range, restrict_table};

/// Share of each output's budget that cutting terms may use (the rest is left to zone
/// interpolation and quantization).
pub const CUT_SHARE: f64 = 0.7;
/// Share of each output's budget that quantization may add at worst anywhere on the domain.
pub const QUANTIZATION_SHARE: f64 = 0.2;
/// τ that cutting each squared rim ratio may add on the wrong side of 1, as a share of the
/// ghost's held-out valid τ: the four ratios together stay within 0.4 %, under the
/// product's 0.5 % validity target (the scene's budget has no validity term).
pub const CUT_MISCLASSIFIED_SHARE: f64 = 1e-3;
/// Largest difference between the scene's and the table's sensor, mm.
pub const SENSOR_TOLERANCE_MM: f64 = 0.01;

/// Sampling settings of an export.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExportOptions {
    /// Rays per side of the reference fit grid per zone and wavelength (the held-out grid
    /// has one fewer).
    pub reference_samples_per_axis: usize,
    /// Jittered rays per side per ghost, angle and wavelength of the budget check.
    pub validation_samples_per_axis: usize,
    /// Rays per side of the energy estimates.
    pub energy_samples_per_axis: usize,
    /// Seed of the budget check's jitter.
    pub seed: u64,
}

impl Default for ExportOptions {
    fn default() -> Self {
        ExportOptions {
            reference_samples_per_axis: 16,
            validation_samples_per_axis: 12,
            energy_samples_per_axis: 16,
            seed: 1,
        }
    }
}

/// Per-output budget base of `ghost`, output units: aperture in stop radii takes the relative
/// τ budget, each squared rim ratio twice it (δ(ρ²) = 2 δρ at the rim) (both scale intensity at the iris and the rims), the sensor outputs
/// share the sensor budget (each 1/√2 of it, so that the position error stays within it),
/// τ the relative budget times the ghost's peak τ.
fn output_budgets(scene: &SceneFile, ghost: &GhostTable) -> [f64; OUTPUT_COUNT] {
    let tau = scene.budget.tau_relative;
    let sensor = scene.sensor_budget_mm() / std::f64::consts::SQRT_2;
    [
        tau / std::f64::consts::SQRT_2,
        tau / std::f64::consts::SQRT_2,
        sensor,
        sensor,
        tau * ghost.peak_tau as f64,
        2.0 * tau,
        2.0 * tau,
        2.0 * tau,
        2.0 * tau,
    ]
}

/// How far the scene's widest aperture opens the stop, in stop semi-apertures: the lens's
/// paraxial f-number at full aperture over the scene's smallest f-number (at most 1), and
/// whether the lens gave it; without the lens the full stop is assumed.
fn iris_open_fraction(system: Option<&OpticalSystem>, scene: &SceneFile) -> (f64, bool) {
    let Some(system) = system else {
        return (1.0, false);
    };
    let lens_f_number = paraxial_properties(system, 587.56).f_number;
    if !(lens_f_number.is_finite() && lens_f_number > 0.0) {
        return (1.0, false);
    }
    (
        (lens_f_number / scene.iris.f_number_range[0]).min(1.0),
        true,
    )
}

/// `ghost (a,b) sensor X px (budget Y), τ Z (budget W)` for errors.
fn describe_misses(errors: &[&GhostBudgetError], scene: &SceneFile) -> String {
    errors
        .iter()
        .take(5)
        .map(|e| {
            format!(
                "ghost ({},{}): sensor RMSE {:.4} px (budget {}), τ RMSE {:.5} of peak (budget {})",
                e.ghost[0],
                e.ghost[1],
                e.sensor_px_rmse,
                scene.budget.sensor_px,
                e.tau_relative_rmse,
                scene.budget.tau_relative
            )
        })
        .collect::<Vec<_>>()
        .join("; ")
}

/// Measures `asset` against the tracer or against `full`.
fn measure(
    system: Option<&OpticalSystem>,
    full: &CoefficientTable,
    asset: &CoefficientTable,
    scene: &SceneFile,
    options: &ExportOptions,
) -> Result<Vec<GhostBudgetError>> {
    match system {
        Some(system) => measure_against_tracer(
            system,
            asset,
            scene,
            options.validation_samples_per_axis,
            options.seed,
        ),
        None => measure_against_full_table(
            full,
            asset,
            scene,
            options.validation_samples_per_axis,
            options.seed,
        ),
    }
}

/// Cuts and quantizes one ghost of `table` (its zones and wavelengths already the
/// scene's): the cut ghost at the table's precision, and the same quantized.
fn export_ghost(
    reference: Reference<'_>,
    table: &CoefficientTable,
    ghost: &GhostTable,
    scene: &SceneFile,
    options: &ExportOptions,
    rim_refit: &RimRefitConfig,
) -> Result<(GhostTable, GhostTable)> {
    let n = options.reference_samples_per_axis;
    let fit_blocks = reference_blocks(reference, ghost, &table.header, n, GridKind::Fit);
    let fit_blocks = FitBlocks::new(&fit_blocks);
    let held_out = reference_blocks(reference, ghost, &table.header, n, GridKind::HeldOut);
    let budgets = output_budgets(scene, ghost);
    let cuts = (0..OUTPUT_COUNT)
        .map(|output| {
            cut_output(
                ghost,
                output,
                &fit_blocks,
                &held_out,
                CutTolerance {
                    rmse: CUT_SHARE * budgets[output],
                    added_misclassified_share: CUT_MISCLASSIFIED_SHARE,
                },
                rim_refit,
            )
        })
        .collect::<Result<Vec<_>>>()?;
    let any_cut = cuts
        .iter()
        .zip(&ghost.output_terms)
        .any(|(cut, terms)| cut.monomials.len() < terms.len());
    let cut = if any_cut {
        rebuild_ghost(ghost, &cuts, &held_out)
    } else {
        ghost.clone()
    };
    let mut quantized = cut.clone();
    precision_reduction::reduce_precision(
        &mut quantized,
        &budgets.map(|budget| QUANTIZATION_SHARE * budget),
    )?;
    Ok((cut, quantized))
}

/// Exports `table` for `scene`; `system` is the exact lens when given. Returns the asset
/// and the report; `on_ghost` ticks once per shipped ghost cut.
pub fn export_asset(
    table: &CoefficientTable,
    scene: &SceneFile,
    system: Option<&OpticalSystem>,
    options: &ExportOptions,
    on_ghost: &(dyn Fn() + Sync),
) -> Result<(CoefficientTable, ExportReport)> {
    let header = &table.header;
    for (field, scene_mm, table_mm) in [
        (
            "camera.sensor_width_mm",
            scene.camera.sensor_width_mm,
            header.sensor_width_mm,
        ),
        (
            "camera.sensor_height_mm",
            scene.camera.sensor_height_mm,
            header.sensor_height_mm,
        ),
    ] {
        if (scene_mm - table_mm as f64).abs() > SENSOR_TOLERANCE_MM {
            bail!(
                "scene {field} = {scene_mm} mm, but the table was fitted for a {} × {} mm sensor",
                header.sensor_width_mm,
                header.sensor_height_mm
            );
        }
    }
    let range = scene.angle_range_deg();
    let zones = kept_zone_range(&header.zone_angles_deg, range)?;
    let wavelengths = scene.kept_wavelengths(&header.wavelengths_nm).map_err(|missing| {
        anyhow::anyhow!(
            "scene colour.wavelengths_nm asks for {missing} nm, but the table's wavelengths are {:?} nm",
            header.wavelengths_nm
        )
    })?;
    let restricted = restrict_table(table, zones, &wavelengths)?;

    let (iris_open_fraction, iris_from_lens) = iris_open_fraction(system, scene);
    let table_energies = table_peak_energies(
        &restricted,
        range,
        options.energy_samples_per_axis,
        iris_open_fraction,
    )?;
    let traced_energies = system.map(|system| {
        traced_peak_energies(
            system,
            &restricted,
            range,
            options.energy_samples_per_axis,
            iris_open_fraction,
        )
    });
    let threshold = &scene.threshold;
    let cap = threshold.max_ghosts.map(|cap| cap as usize);
    let decide =
        |energies: &[f64]| select_ghosts(energies, threshold.relative, threshold.absolute, cap);
    let selection = decide(traced_energies.as_deref().unwrap_or(&table_energies));
    let table_estimate_agrees = traced_energies
        .as_ref()
        .map(|_| decide(&table_energies).dropped == selection.dropped);
    let full = CoefficientTable {
        header: restricted.header.clone(),
        ghosts: restricted
            .ghosts
            .iter()
            .zip(&selection.dropped)
            .filter(|(_, dropped)| dropped.is_none())
            .map(|(ghost, _)| ghost.clone())
            .collect(),
    };

    if let Some(system) = system {
        let errors = measure_against_tracer(
            system,
            &full,
            scene,
            options.validation_samples_per_axis,
            options.seed,
        )?;
        let misses: Vec<&GhostBudgetError> = errors.iter().filter(|e| !e.within(scene)).collect();
        if !misses.is_empty() {
            bail!(
                "impossible budget: even with every term the table misses it for {} of {} ghosts on the scene's angles (against the exact tracer): {}",
                misses.len(),
                errors.len(),
                describe_misses(&misses, scene)
            );
        }
    }

    let reference = match system {
        Some(system) => Reference::Tracer(system),
        None => Reference::FullTable,
    };
    let rim_refit = RimRefitUsed::of_table(table);
    let (cut_ghosts, mut ghosts): (Vec<GhostTable>, Vec<GhostTable>) = full
        .ghosts
        .par_iter()
        .map(|ghost| {
            let exported = export_ghost(reference, &full, ghost, scene, options, &rim_refit.config);
            on_ghost();
            exported
        })
        .collect::<Result<Vec<_>>>()?
        .into_iter()
        .unzip();
    let unquantized_bytes = CoefficientTable {
        header: full.header.clone(),
        ghosts: cut_ghosts,
    }
    .byte_size()?;
    let mut asset = CoefficientTable {
        header: full.header.clone(),
        ghosts: ghosts.clone(),
    };
    asset.validate("exported asset")?;
    let mut errors = measure(system, &full, &asset, scene, options)?;
    let mut shipped_uncut = vec![false; ghosts.len()];
    if errors.iter().any(|e| !e.within(scene)) {
        for (index, error) in errors.iter().enumerate() {
            if !error.within(scene) {
                ghosts[index] = full.ghosts[index].clone();
                shipped_uncut[index] = true;
            }
        }
        asset.ghosts = ghosts;
        errors = measure(system, &full, &asset, scene, options)?;
    }
    let misses: Vec<&GhostBudgetError> = errors.iter().filter(|e| !e.within(scene)).collect();
    if !misses.is_empty() {
        bail!(
            "the exported asset misses the budget for {} ghosts on the scene's angles (against the {}): {}",
            misses.len(),
            reference.name(),
            describe_misses(&misses, scene)
        );
    }

    let mut shipped = asset.ghosts.iter().zip(errors.iter().zip(&shipped_uncut));
    let mut entries = Vec::with_capacity(restricted.ghosts.len());
    for (index, ghost) in restricted.ghosts.iter().enumerate() {
        let dropped = selection.dropped[index];
        let terms_before = ghost.output_terms.iter().map(Vec::len).collect();
        let (terms_after, coefficient_steps, uncut, error) = match dropped {
            Some(_) => (Vec::new(), Vec::new(), false, None),
            None => {
                let (exported, (error, &uncut)) = shipped
                    .next()
                    .ok_or_else(|| anyhow::anyhow!("internal: fewer shipped ghosts than kept"))?;
                (
                    exported.output_terms.iter().map(Vec::len).collect(),
                    exported.coefficient_steps.clone(),
                    uncut,
                    Some(*error),
                )
            }
        };
        entries.push(GhostExportEntry {
            ghost: ghost.interfaces,
            table_energy: table_energies[index],
            traced_energy: traced_energies.as_ref().map(|e| e[index]),
            dropped,
            terms_before,
            terms_after,
            coefficient_steps,
            shipped_uncut: uncut,
            error,
        });
    }
    let kept_zone = zones.0..=zones.1;
    let report = ExportReport {
        scene: scene.name.clone(),
        lens: match &header.lens_position {
            Some(position) => format!("{}@{position}", header.lens_name),
            None => header.lens_name.clone(),
        },
        check: reference.name().to_string(),
        energy_confirmed_by_tracer: traced_energies.is_some(),
        table_estimate_agrees,
        angle_range_deg: range,
        iris_open_fraction,
        iris_from_lens,
        validation_angles_deg: validation_angles_deg(range),
        kept_zone_angles_deg: asset.header.zone_angles_deg.clone(),
        dropped_zone_angles_deg: header
            .zone_angles_deg
            .iter()
            .enumerate()
            .filter(|(zone, _)| !kept_zone.contains(zone))
            .map(|(_, &angle)| angle)
            .collect(),
        kept_wavelengths_nm: asset.header.wavelengths_nm.clone(),
        dropped_wavelengths_nm: header
            .wavelengths_nm
            .iter()
            .enumerate()
            .filter(|(index, _)| !wavelengths.contains(index))
            .map(|(_, &w)| w)
            .collect(),
        threshold_energy: selection.threshold_energy,
        brightest_energy: selection.brightest_energy,
        dropped_energy: selection.dropped_below_threshold_energy,
        budget_sensor_px: scene.budget.sensor_px,
        budget_tau_relative: scene.budget.tau_relative,
        worst_sensor_px_rmse: errors.iter().map(|e| e.sensor_px_rmse).fold(0.0, f64::max),
        worst_tau_relative_rmse: errors
            .iter()
            .map(|e| e.tau_relative_rmse)
            .fold(0.0, f64::max),
        before: TableCounts::of(table)?,
        after_cutting_bytes: unquantized_bytes,
        after: TableCounts::of(&asset)?,
        ghosts: entries,
        rim_refit,
    };
    Ok((asset, report))
}
