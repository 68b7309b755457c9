//! Ray grids from a fitted table: the runtime's CPU evaluator (f32) at each ray of the
//! blended domain, exactly what a game's CPU path draws.

use anyhow::Result;
use flarefit_runtime::{evaluate_ray_grids, FlareTable, PreparedLight, RayGrid};

use super::ray_grid_source::RayGridSource;

/// A fitted table as a ray-grid source.
#[derive(Debug, Clone)]
pub struct FittedTableSource {
    table: FlareTable,
}

impl FittedTableSource {
    /// The source of `table`'s polynomials.
    pub fn new(table: FlareTable) -> FittedTableSource {
        FittedTableSource { table }
    }

    /// The table.
    pub fn table(&self) -> &FlareTable {
        &self.table
    }
}

impl RayGridSource for FittedTableSource {
    fn sensor_mm(&self) -> [f32; 2] {
        let header = self.table.header();
        [header.sensor_width_mm, header.sensor_height_mm]
    }

    fn wavelengths_nm(&self) -> Vec<f32> {
        self.table.header().wavelengths_nm.clone()
    }

    fn zone_table(&self) -> Option<&FlareTable> {
        Some(&self.table)
    }

    fn fitted_table(&self) -> Option<&FlareTable> {
        Some(&self.table)
    }

    fn ray_grid(&self, light: &PreparedLight, grid: usize) -> Result<RayGrid<f32>> {
        Ok(evaluate_ray_grids::<f32>(
            &self.table,
            std::slice::from_ref(light),
            grid,
        )?)
    }
}
