//! Fitting a chosen subset of a lens's ghosts into a table (for the sweeps, which refit the
//! brightest few ghosts many times), the same way `fit_lens` fits each ghost.

use anyhow::{anyhow, Context, Result};
use flarefit_lenses::Ghost;
use flarefit_schemas::coefficient_table::{CoefficientTable, GhostTable};
use flarefit_schemas::fit_config::FitConfig;

use crate::fitting::block_source::BlockSource;
use crate::fitting::fit_ghost;
use crate::fitting::lens_fit::table_header;
use crate::lens_argument::ResolvedLens;
use crate::training::GhostTracer;

/// Fits `ghosts` (each (a, b)) of `lens` with `config`, in the given order.
pub fn fit_ghost_subset(
    lens: &ResolvedLens,
    ghosts: &[[u16; 2]],
    config: &FitConfig,
) -> Result<CoefficientTable> {
    config
        .validate()
        .map_err(|p| anyhow!("sweep fit config: {} = {}: {}", p.field, p.value, p.problem))?;
    let header = table_header(&lens.file, lens.position.as_deref(), &lens.system, config);
    let zone_angles: Vec<f64> = header.zone_angles_deg.iter().map(|&a| a as f64).collect();
    let mut tables = Vec::with_capacity(ghosts.len());
    for &interfaces in ghosts {
        let ghost = Ghost {
            a: interfaces[0] as usize,
            b: interfaces[1] as usize,
        };
        let source = BlockSource::traced(
            GhostTracer::new(&lens.system, ghost, &config.wavelengths_nm),
            &zone_angles,
            config.grid,
            config.probe_grid,
        );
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
