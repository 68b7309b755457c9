//! Ray grids from the exact tracer: every ghost of a lens traced at each ray of a grid over
//! a table's blended domains (the table's ghosts and wavelengths), or, without a table, over
//! the front clear aperture (the lens's ghosts under the same-side-of-stop rule at the
//! default fit wavelengths). `flarefit render --traced` and the image checks draw these
//! through the same rasterizer as the polynomials.

use anyhow::{bail, Result};
use flarefit_lenses::{enumerate_ghosts, Ghost, GhostRule};
use flarefit_runtime::coefficient_interpolation::interpolate_domain;
use flarefit_runtime::{FlareTable, PreparedLight, RayGrid};
use flarefit_schemas::coefficient_table::SamplingDomain;
use flarefit_schemas::fit_config::FitConfig;

use super::ray_grid_source::RayGridSource;
use super::traced_ray_grid::traced_ray_grid;
use crate::lens_argument::ResolvedLens;
use crate::training::GhostTracer;

/// The exact tracer of one lens as a ray-grid source.
pub struct TracedSource {
    lens: Box<ResolvedLens>,
    tracers: Vec<GhostTracer>,
    wavelengths_nm: Vec<f32>,
    table: Option<FlareTable>,
}

impl TracedSource {
    /// The exact tracer of `lens`, with the ghosts, wavelengths and domains of `table` when
    /// given. Refused when the table names a ghost the lens cannot have.
    pub fn new(lens: ResolvedLens, table: Option<FlareTable>) -> Result<TracedSource> {
        let (ghosts, wavelengths_nm): (Vec<Ghost>, Vec<f32>) = match &table {
            Some(table) => (
                table
                    .ghosts()
                    .iter()
                    .map(|g| Ghost {
                        a: g.interfaces[0] as usize,
                        b: g.interfaces[1] as usize,
                    })
                    .collect(),
                table.header().wavelengths_nm.clone(),
            ),
            None => (
                enumerate_ghosts(&lens.system, GhostRule::SameSideOfStop),
                FitConfig::default()
                    .wavelengths_nm
                    .iter()
                    .map(|&w| w as f32)
                    .collect(),
            ),
        };
        if let Some(ghost) = ghosts.iter().find(|g| g.a >= lens.system.interface_count()) {
            bail!(
                "the table's ghost ({},{}) is not a ghost of lens `{}`",
                ghost.a,
                ghost.b,
                lens.system.name
            );
        }
        let wavelengths: Vec<f64> = wavelengths_nm.iter().map(|&w| w as f64).collect();
        let tracers = ghosts
            .into_iter()
            .map(|ghost| GhostTracer::new(&lens.system, ghost, &wavelengths))
            .collect();
        Ok(TracedSource {
            lens: Box::new(lens),
            tracers,
            wavelengths_nm,
            table,
        })
    }

    /// The traced lens.
    pub fn lens(&self) -> &ResolvedLens {
        &self.lens
    }

    /// The entrance-plane domain of each ghost for `light`, mm: the table's blended domains,
    /// else the square around the front clear aperture.
    fn domains(&self, light: &PreparedLight) -> Vec<SamplingDomain> {
        match &self.table {
            Some(table) => table
                .ghosts()
                .iter()
                .map(|g| interpolate_domain(g, &light.weights))
                .collect(),
            None => {
                let front = self.lens.system.interfaces[0].semi_aperture_mm as f32;
                let aperture = SamplingDomain {
                    x_min_mm: -front,
                    x_max_mm: front,
                    y_min_mm: -front,
                    y_max_mm: front,
                };
                vec![aperture; self.tracers.len()]
            }
        }
    }
}

impl RayGridSource for TracedSource {
    fn sensor_mm(&self) -> [f32; 2] {
        self.lens.system.sensor_size_mm.map(|v| v as f32)
    }

    fn wavelengths_nm(&self) -> Vec<f32> {
        self.wavelengths_nm.clone()
    }

    fn zone_table(&self) -> Option<&FlareTable> {
        self.table.as_ref()
    }

    fn fitted_table(&self) -> Option<&FlareTable> {
        None
    }

    fn ray_grid(&self, light: &PreparedLight, grid: usize) -> Result<RayGrid<f32>> {
        flarefit_runtime::grid_evaluation::check_grid_size(grid)?;
        Ok(traced_ray_grid(
            &self.tracers,
            &self.domains(light),
            light,
            grid,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lens_argument::resolve_lens_argument;
    use flarefit_runtime::{InterpolationMode, Light};

    #[test]
    fn without_a_table_the_tracer_has_no_zones_and_traces_every_ghost_over_the_aperture() {
        let lens = resolve_lens_argument("heliar-tronnier").unwrap();
        let ghosts = enumerate_ghosts(&lens.system, GhostRule::SameSideOfStop).len();
        let sensor = lens.system.sensor_size_mm.map(|v| v as f32);
        let source = TracedSource::new(lens, None).unwrap();
        assert!(!source.has_zones());
        assert!(source.fitted_table().is_none());
        assert_eq!(source.sensor_mm(), sensor);
        assert_eq!(source.zone_angles_deg(12.5), [12.5]);
        assert_eq!(source.sweep_range_deg(None), [0.0, 30.0]);
        assert_eq!(source.sweep_range_deg(Some(20.0)), [0.0, 20.0]);
        let wavelengths = FitConfig::default().wavelengths_nm.len();
        assert_eq!(source.wavelengths_nm().len(), wavelengths);
        let light = source
            .prepare(&Light::white(12.5, 0.0, 1.0), InterpolationMode::Linear)
            .unwrap();
        assert!(light.clamp.is_none());
        let rays = source.ray_grid(&light, 4).unwrap();
        assert_eq!(rays.slots.len(), ghosts * wavelengths);
        assert_eq!(rays.samples.len(), ghosts * wavelengths * 16);
        assert!(rays.samples.iter().any(|s| s.tau > 0.0));
        assert!(source.ray_grid(&light, 0).is_err());
    }
}
