//! `flarefit dataset LENS --out DIR`: writes the training data, one file per ghost plus a
//! manifest, for inspection and for `flarefit fit --dataset DIR`.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::Args;
use flarefit_lenses::{enumerate_ghosts, GhostRule};
use flarefit_schemas::dataset::{DatasetManifest, GhostDataset};
use flarefit_schemas::fit_config::FitConfig;
use rayon::prelude::*;

use super::fit_command::check_ghost_count;
use super::fit_command::FitOptions;
use crate::fitting::block_source::BlockSource;
use crate::fitting::lens_fit::table_header;
use crate::fitting::zone_refinement::{complete_probes, refine_zone_grid};
use crate::fitting::FitProgress;
use crate::lens_argument::{resolve_lens_argument, ResolvedLens};
use crate::training::{GhostTracer, TrainingTracer};
use flarefit_schemas::input_limits::MAX_DATASET_SAMPLES_PER_GHOST;

/// Arguments of `flarefit dataset`.
#[derive(Debug, Args)]
pub struct DatasetArguments {
    /// A lens file path or library name, `@position` for a zoom.
    pub lens: String,
    /// The directory to write (created if missing).
    #[arg(long)]
    pub out: PathBuf,
    /// Config and overrides (as for `fit`).
    #[command(flatten)]
    pub options: FitOptions,
}

/// Traces and writes the dataset, ghost by ghost.
pub fn run(arguments: &DatasetArguments) -> Result<()> {
    let resolved = resolve_lens_argument(&arguments.lens)?;
    let config = arguments.options.resolve(true)?;
    check_ghost_count(&resolved, &config)?;
    let samples = ((config.zones.count + config.zones.refine.max_added_zones) as u128)
        * (config.wavelengths_nm.len() as u128)
        * (config.grid as u128)
        * (config.grid as u128);
    if samples > MAX_DATASET_SAMPLES_PER_GHOST as u128 {
        bail!(
            "zones × wavelengths × grid² = {samples} samples per ghost, more than the {MAX_DATASET_SAMPLES_PER_GHOST} a dataset may hold"
        );
    }
    let progress = arguments.options.progress(&resolved.system.name);
    let manifest = write_dataset(&resolved, &config, &arguments.out, &progress)?;
    if !arguments.options.quiet {
        println!(
            "wrote {} ghost files and {}",
            manifest.ghosts.len(),
            DatasetManifest::path_in(&arguments.out).display()
        );
    }
    Ok(())
}

/// Traces every ghost of `resolved` with `config` and writes one file per ghost plus the
/// manifest into `directory`; one ghost's data is in memory at a time.
pub fn write_dataset(
    resolved: &ResolvedLens,
    config: &FitConfig,
    directory: &Path,
    progress: &FitProgress,
) -> Result<DatasetManifest> {
    let system = &resolved.system;
    let rule = if config.all_pairs {
        GhostRule::AllPairs
    } else {
        GhostRule::SameSideOfStop
    };
    let ghosts = enumerate_ghosts(system, rule);
    let grid = refine_zone_grid(system, &ghosts, config, TrainingTracer::fastest());
    let header = table_header(
        &resolved.file,
        resolved.position.as_deref(),
        system,
        config,
        &grid.angles_deg,
    );
    std::fs::create_dir_all(directory)
        .with_context(|| format!("creating {}", directory.display()))?;
    let mut manifest = DatasetManifest::new(
        header.lens_name.clone(),
        header.lens_hash,
        header.fit_config_toml.clone(),
        header.generator.clone(),
        header.wavelengths_nm.clone(),
        header.zone_angles_deg.clone(),
    );
    progress.ghosts.set_length(ghosts.len() as u64);
    let zone_angles: Vec<f64> = header.zone_angles_deg.iter().map(|&a| a as f64).collect();
    for (index, ghost) in ghosts.into_iter().enumerate() {
        let tracer = GhostTracer::new(system, ghost, &config.wavelengths_nm);
        let none = vec![None; zone_angles.len()];
        let made = grid.probes.get(index).unwrap_or(&none);
        let probes = complete_probes(&tracer, &zone_angles, made, config.probe_grid);
        let source =
            BlockSource::from_probes(tracer, &zone_angles, probes, config.grid, config.probe_grid);
        let pairs: Vec<(usize, usize)> = (0..zone_angles.len())
            .flat_map(|z| (0..config.wavelengths_nm.len()).map(move |w| (z, w)))
            .collect();
        let blocks = pairs
            .par_iter()
            .map(|&(z, w)| source.block(z, w).map(|b| b.into_owned()))
            .collect::<Result<Vec<_>>>()?;
        let dataset = GhostDataset {
            lens_name: header.lens_name.clone(),
            lens_hash: header.lens_hash,
            interfaces: [ghost.a as u16, ghost.b as u16],
            rim_interfaces: source.rim_interfaces(),
            wavelengths_nm: header.wavelengths_nm.clone(),
            zone_angles_deg: header.zone_angles_deg.clone(),
            blocks,
        };
        manifest.write_ghost(directory, &dataset)?;
        progress.ghosts.inc(1);
    }
    progress.ghosts.finish_and_clear();
    manifest.save(directory)?;
    Ok(manifest)
}
