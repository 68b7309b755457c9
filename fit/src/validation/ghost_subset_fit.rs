//! Fitting a chosen subset of a lens's ghosts into a table (for the sweeps, which refit the
//! brightest few ghosts many times), the same way `fit_lens` fits each ghost; the zone grid
//! is refined for the subset alone.

use anyhow::{anyhow, Context, Result};
use flarefit_lenses::Ghost;
use flarefit_schemas::coefficient_table::{CoefficientTable, GhostTable};
use flarefit_schemas::fit_config::FitConfig;

use crate::fitting::block_source::BlockSource;
use crate::fitting::fit_ghost;
use crate::fitting::lens_fit::table_header;
use crate::fitting::zone_refinement::{complete_probes, refine_zone_grid};
use crate::lens_argument::ResolvedLens;
use crate::training::{GhostTracer, TrainingTracer};

/// Fits `ghosts` (each (a, b)) of `lens` with `config`, in the given order.
pub fn fit_ghost_subset(
    lens: &ResolvedLens,
    ghosts: &[[u16; 2]],
    config: &FitConfig,
) -> Result<CoefficientTable> {
    config
        .validate()
        .map_err(|p| anyhow!("sweep fit config: {} = {}: {}", p.field, p.value, p.problem))?;
    let subset: Vec<Ghost> = ghosts
        .iter()
        .map(|interfaces| Ghost {
            a: interfaces[0] as usize,
            b: interfaces[1] as usize,
        })
        .collect();
    let grid = refine_zone_grid(&lens.system, &subset, config, TrainingTracer::fastest());
    let header = table_header(
        &lens.file,
        lens.position.as_deref(),
        &lens.system,
        config,
        &grid.angles_deg,
    );
    let zone_angles = grid.angles_deg.clone();
    let mut tables = Vec::with_capacity(ghosts.len());
    for (index, (&interfaces, &ghost)) in ghosts.iter().zip(&subset).enumerate() {
        let tracer = GhostTracer::new(&lens.system, ghost, &config.wavelengths_nm);
        let none = vec![None; zone_angles.len()];
        let made = grid.probes.get(index).unwrap_or(&none);
        let probes = complete_probes(&tracer, &zone_angles, made, config.probe_grid);
        let source =
            BlockSource::from_probes(tracer, &zone_angles, probes, config.grid, config.probe_grid);
        let (parts, _) = fit_ghost(&source, interfaces, config, &|| {})
            .with_context(|| format!("{} ghost ({},{})", lens.system.name, ghost.a, ghost.b))?;
        tables.push(
            GhostTable::from_parts(parts, &header)
                .map_err(|p| anyhow!("ghost ({},{}): {p}", ghost.a, ghost.b))?,
        );
    }
    let table = CoefficientTable {
        header,
        ghosts: tables,
    };
    table.validate(&lens.system.name)?;
    Ok(table)
}
