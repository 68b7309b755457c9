//! The one interface of where a frame's rays come from: a fitted table
//! ([`super::FittedTableSource`]) or the exact tracer ([`super::TracedSource`]). Both give
//! the same ray grid layout (the runtime's `RayGrid`, f32, sensor positions in mm, stop
//! positions normalized to the stop's semi-aperture, τ and ρ unitless), so every rasterizer
//! draws either.

use anyhow::Result;
use flarefit_runtime::{
    FlareTable, InterpolationMode, Light, LightDirection, PreparedLight, RayGrid,
};

/// A source of ray grids: ghosts, wavelengths, the sensor and, where a table gives them,
/// the zones lights are clamped to.
pub trait RayGridSource: Send + Sync {
    /// Sensor width and height, mm.
    fn sensor_mm(&self) -> [f32; 2];

    /// Wavelengths of the ray grids, nm, in slot order.
    fn wavelengths_nm(&self) -> Vec<f32>;

    /// The table that gives the zones (and the ghosts, wavelengths and blended domains),
    /// when there is one.
    fn zone_table(&self) -> Option<&FlareTable>;

    /// The table whose polynomials make the rays (what a GPU renderer uploads); `None` for
    /// the exact tracer, even over a table's domains.
    fn fitted_table(&self) -> Option<&FlareTable>;

    /// The ray grids of one prepared light, `grid` rays per side of each ghost and
    /// wavelength.
    fn ray_grid(&self, light: &PreparedLight, grid: usize) -> Result<RayGrid<f32>>;

    /// True when a table gives the zones (a clamp to them is then worth reporting).
    fn has_zones(&self) -> bool {
        self.zone_table().is_some()
    }

    /// Zone angles lights are clamped to, degrees: the table's, else a single zone at the
    /// light's own incidence `incidence_deg`.
    fn zone_angles_deg(&self, incidence_deg: f64) -> Vec<f32> {
        match self.zone_table() {
            Some(table) => table.header().zone_angles_deg.clone(),
            None => vec![incidence_deg as f32],
        }
    }

    /// The incidence range of a sweep, degrees: the table's zones, else 0 to `last_deg`
    /// (30° when not given).
    fn sweep_range_deg(&self, last_deg: Option<f64>) -> [f64; 2] {
        match self.zone_table() {
            Some(table) => table.header().zone_range_deg.map(|a| a as f64),
            None => [0.0, last_deg.unwrap_or(30.0)],
        }
    }

    /// Resolves `light` against the zones, blending them with `mode`.
    fn prepare(&self, light: &Light, mode: InterpolationMode) -> Result<PreparedLight> {
        let incidence_deg = match light.direction {
            LightDirection::Angles { incidence_deg, .. } => incidence_deg,
            direction => direction
                .angles()
                .map_or(0.0, |angles| angles.incidence_rad.to_degrees()),
        };
        Ok(PreparedLight::new(
            light,
            &self.zone_angles_deg(incidence_deg),
            mode,
        )?)
    }
}
