//! The ray-grid source a command names: a TABLE file, or `--traced LENS` (over the table's
//! ghosts, wavelengths and domains when a table is also given).

use std::path::Path;

use anyhow::{bail, Result};
use flarefit_runtime::FlareTable;

use super::fitted_table_source::FittedTableSource;
use super::ray_grid_source::RayGridSource;
use super::traced_source::TracedSource;
use crate::lens_argument::resolve_lens_argument;

/// The source of `table` (a coefficient table file) or of the exact tracer of `traced` (a
/// library name or lens path, `@position` allowed).
pub fn source_from_arguments(
    table: Option<&Path>,
    traced: Option<&str>,
) -> Result<Box<dyn RayGridSource>> {
    let table = table.map(FlareTable::load).transpose()?;
    match (traced, table) {
        (None, None) => bail!("give a TABLE, or --traced LENS"),
        (None, Some(table)) => Ok(Box::new(FittedTableSource::new(table))),
        (Some(lens), table) => Ok(Box::new(TracedSource::new(
            resolve_lens_argument(lens)?,
            table,
        )?)),
    }
}
