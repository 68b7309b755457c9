//! Fitting a whole lens: every ghost in turn (streamed: one ghost's data in memory at a
//! time), into one coefficient table.

use std::ops::Range;
use std::path::Path;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use flarefit_lenses::{enumerate_ghosts, paraxial_properties, Ghost, GhostRule, OpticalSystem};
use flarefit_schemas::codec::content_hash;
use flarefit_schemas::coefficient_table::{
    CoefficientTable, GhostTable, TableHeader, OUTPUT_COUNT,
};
use flarefit_schemas::dataset::DatasetManifest;
use flarefit_schemas::fit_config::FitConfig;
use flarefit_schemas::lens::{lens_file_to_toml, LensFile};
use indicatif::ProgressBar;

use super::block_source::BlockSource;
use super::fit_phases::FitPhases;
use super::ghost_fit::{fit_ghost, GhostFitReport};
use super::zone_refinement::{complete_probes, refine_zone_grid, RefinedZoneGrid};
use crate::training::{GhostTracer, TrainingTracer};

/// Progress bars of a lens fit (hidden ones when quiet).
pub struct FitProgress {
    /// One tick per ghost.
    pub ghosts: ProgressBar,
    /// One tick per zone of the current ghost.
    pub zones: ProgressBar,
}

impl FitProgress {
    /// Bars that draw nothing.
    pub fn hidden() -> FitProgress {
        FitProgress {
            ghosts: ProgressBar::hidden(),
            zones: ProgressBar::hidden(),
        }
    }
}

/// Summary of a lens fit.
#[derive(Debug, Clone)]
pub struct LensFitReport {
    /// Per-ghost reports, in table order.
    pub ghosts: Vec<([u16; 2], GhostFitReport)>,
    /// Wall time, seconds.
    pub seconds: f64,
    /// Where the time went.
    pub phases: FitPhases,
    /// The zone grid's refinement (`None` when the training data came from a dataset,
    /// whose zone angles were chosen when it was written).
    pub zone_refinement: Option<RefinedZoneGrid>,
}

impl LensFitReport {
    /// Median over ghosts of each ghost's median sensor RMSE, mm.
    pub fn median_sensor_rmse_mm(&self) -> f64 {
        let mut values: Vec<f64> = self
            .ghosts
            .iter()
            .map(|(_, g)| g.median_sensor_rmse_mm)
            .collect();
        values.sort_by(f64::total_cmp);
        values.get(values.len() / 2).copied().unwrap_or(0.0)
    }

    /// Mean terms per output over ghosts.
    pub fn mean_terms(&self) -> [f64; OUTPUT_COUNT] {
        let n = self.ghosts.len().max(1) as f64;
        std::array::from_fn(|o| {
            self.ghosts
                .iter()
                .map(|(_, g)| g.terms[o] as f64)
                .sum::<f64>()
                / n
        })
    }
}

/// The content hash that identifies a lens at a position: SHA-256 of its canonical TOML
/// followed by `@position`.
pub fn lens_content_hash(lens: &LensFile, position: Option<&str>) -> [u8; 32] {
    let mut text = lens_file_to_toml(lens, &[]);
    if let Some(p) = position {
        text.push('@');
        text.push_str(p);
    }
    content_hash(text.as_bytes())
}

/// The table header of `system` fitted with `config` over the zone centres
/// `zone_angles_deg` (degrees: `config`'s even centres, refined by
/// [`refine_zone_grid`] or not).
pub fn table_header(
    lens: &LensFile,
    position: Option<&str>,
    system: &OpticalSystem,
    config: &FitConfig,
    zone_angles_deg: &[f64],
) -> TableHeader {
    let config_toml = config.to_toml_string();
    let zone_spacing_deg = config.zones.spacing_deg() as f32;
    let zone_angles_deg: Vec<f32> = zone_angles_deg.iter().map(|&a| a as f32).collect();
    let zone_angles_deg = if zone_angles_deg.is_empty() {
        vec![config.zones.min_deg as f32]
    } else {
        zone_angles_deg
    };
    TableHeader {
        lens_name: lens.name.clone(),
        lens_position: position.map(str::to_string),
        lens_hash: lens_content_hash(lens, position),
        fit_config_hash: content_hash(config_toml.as_bytes()),
        fit_config_toml: config_toml,
        wavelengths_nm: config.wavelengths_nm.iter().map(|&w| w as f32).collect(),
        zone_range_deg: [
            zone_angles_deg[0],
            *zone_angles_deg.last().unwrap_or(&zone_angles_deg[0]),
        ],
        zone_angles_deg,
        zone_spacing_deg,
        sensor_width_mm: system.sensor_size_mm[0] as f32,
        sensor_height_mm: system.sensor_size_mm[1] as f32,
        entrance_plane_z_mm: system.entrance_plane_z_mm() as f32,
        stop_semi_aperture_mm: system.interfaces[system.stop_index].semi_aperture_mm as f32,
        efl_mm: paraxial_properties(system, 587.56).efl_mm as f32,
        output_count: OUTPUT_COUNT as u8,
        generator: format!("flarefit {}", env!("CARGO_PKG_VERSION")),
    }
}

/// The ghosts a fit of `system` with `config` traces, in table order.
pub fn fitted_ghosts(system: &OpticalSystem, config: &FitConfig) -> Vec<Ghost> {
    let rule = if config.all_pairs {
        GhostRule::AllPairs
    } else {
        GhostRule::SameSideOfStop
    };
    enumerate_ghosts(system, rule)
}

/// Fits every ghost of `system` (or reads the training data from `dataset_dir`).
pub fn fit_lens(
    lens: &LensFile,
    position: Option<&str>,
    system: &OpticalSystem,
    config: &FitConfig,
    dataset_dir: Option<&Path>,
    progress: &FitProgress,
) -> Result<(CoefficientTable, LensFitReport)> {
    fit_lens_with_tracer(
        lens,
        position,
        system,
        config,
        dataset_dir,
        progress,
        TrainingTracer::fastest(),
    )
}

/// [`fit_lens`] tracing the training grids with `tracer` (the table is the same with any:
/// `flarefit bench fit` times the scalar reference beside the packet tracer).
pub fn fit_lens_with_tracer(
    lens: &LensFile,
    position: Option<&str>,
    system: &OpticalSystem,
    config: &FitConfig,
    dataset_dir: Option<&Path>,
    progress: &FitProgress,
    tracer: TrainingTracer,
) -> Result<(CoefficientTable, LensFitReport)> {
    let ghost_count = fitted_ghosts(system, config).len();
    fit_lens_ghost_range(
        lens,
        position,
        system,
        config,
        dataset_dir,
        0..ghost_count,
        progress,
        tracer,
    )
}

/// Fits the ghosts `ghost_range` of [`fitted_ghosts`] (indices into that list, half open)
/// into a table holding only them, with the header of the whole lens, tracing the training
/// grids with `tracer`. Each ghost's fit depends on that ghost alone, so the tables of
/// consecutive ranges, their ghosts concatenated in order, equal the table of the whole lens.
#[allow(clippy::too_many_arguments)]
pub fn fit_lens_ghost_range(
    lens: &LensFile,
    position: Option<&str>,
    system: &OpticalSystem,
    config: &FitConfig,
    dataset_dir: Option<&Path>,
    ghost_range: Range<usize>,
    progress: &FitProgress,
    tracer: TrainingTracer,
) -> Result<(CoefficientTable, LensFitReport)> {
    let start = Instant::now();
    let mut phases = FitPhases::default();
    let all_ghosts = fitted_ghosts(system, config);
    let ghosts = match all_ghosts.get(ghost_range.clone()) {
        Some(ghosts) if !ghosts.is_empty() => ghosts.to_vec(),
        _ => bail!(
            "{}: ghosts {}..{} is not a non-empty range of its {} ghosts",
            system.name,
            ghost_range.start,
            ghost_range.end,
            all_ghosts.len()
        ),
    };
    let manifest = match dataset_dir {
        Some(dir) => Some(DatasetManifest::load(dir)?),
        None => None,
    };
    let refinement_start = Instant::now();
    let grid = match &manifest {
        Some(manifest) => RefinedZoneGrid {
            angles_deg: manifest.zone_angles_deg.iter().map(|&a| a as f64).collect(),
            ..RefinedZoneGrid::even(config, 0)
        },
        None => refine_zone_grid(system, &all_ghosts, config, tracer),
    };
    phases.zone_refinement_s = refinement_start.elapsed().as_secs_f64();
    let header = table_header(lens, position, system, config, &grid.angles_deg);
    let zone_angles = grid.angles_deg.clone();
    progress.ghosts.set_length(ghosts.len() as u64);
    let mut tables = Vec::with_capacity(ghosts.len());
    let mut reports = Vec::with_capacity(ghosts.len());
    for (offset, ghost) in ghosts.into_iter().enumerate() {
        let interfaces = [ghost.a as u16, ghost.b as u16];
        progress
            .ghosts
            .set_message(format!("ghost ({},{})", ghost.a, ghost.b));
        progress.zones.reset();
        progress.zones.set_length(zone_angles.len() as u64);
        let stored;
        let probe_start = Instant::now();
        let source = match (&manifest, dataset_dir) {
            (Some(manifest), Some(dir)) => {
                stored = manifest.load_ghost(dir, interfaces)?;
                BlockSource::Stored(&stored)
            }
            _ => {
                let ghost_tracer =
                    GhostTracer::with_tracer(system, ghost, &config.wavelengths_nm, tracer);
                let none = vec![None; zone_angles.len()];
                let made = grid.probes.get(ghost_range.start + offset).unwrap_or(&none);
                let probes = complete_probes(&ghost_tracer, &zone_angles, made, config.probe_grid);
                BlockSource::from_probes(
                    ghost_tracer,
                    &zone_angles,
                    probes,
                    config.grid,
                    config.probe_grid,
                )
            }
        };
        phases.probe_s += probe_start.elapsed().as_secs_f64();
        let tick = || progress.zones.inc(1);
        let (parts, report) = fit_ghost(&source, interfaces, config, &tick)
            .with_context(|| format!("{} ghost ({},{})", system.name, ghost.a, ghost.b))?;
        phases.selection_s += report.selection_seconds;
        phases.zone_solves_s += report.zone_seconds;
        if let BlockSource::Traced { tracer, .. } = &source {
            phases.grid_trace_thread_s += tracer.trace_clock.seconds();
        }
        let table = GhostTable::from_parts(parts, &header)
            .map_err(|p| anyhow::anyhow!("ghost ({},{}): {p}", ghost.a, ghost.b))?;
        tables.push(table);
        reports.push((interfaces, report));
        progress.ghosts.inc(1);
    }
    progress.zones.finish_and_clear();
    progress.ghosts.finish_and_clear();
    let table = CoefficientTable {
        header,
        ghosts: tables,
    };
    table.validate(&system.name)?;
    Ok((
        table,
        LensFitReport {
            ghosts: reports,
            seconds: start.elapsed().as_secs_f64(),
            phases,
            zone_refinement: manifest.is_none().then(|| RefinedZoneGrid {
                probes: Vec::new(),
                ..grid
            }),
        },
    ))
}
