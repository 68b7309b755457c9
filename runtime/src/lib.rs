//! flarefit-runtime: what a game links to draw lens-flare ghosts from a fitted coefficient
//! table. It never links the tracer.
//!
//! - [`FlareTable`] loads a table through the schemas crate's validated loader.
//! - [`PreparedLight`] resolves a [`Light`] against the table: incidence clamped to the
//!   fitted zones (reported, never extrapolated), zone weights ([`InterpolationMode`]).
//! - [`evaluate_ray_grids`] is the CPU evaluator (f32 or f64): each blended zone evaluated
//!   at the same entrance point and the outputs blended, packets of rays in SIMD lanes
//!   (f32 with fused multiply-adds on CPUs with FMA), a G × G [`RayGrid`] per light, ghost
//!   and wavelength, positions rotated by φ.
//! - [`rasterize_ray_grids`] is the CPU rasterizer: every 2 × 2 neighbourhood of a grid is
//!   a quad drawn additively with flux-conserving irradiance, faded by ρ and the iris, in
//!   colour through CIE matching.
//! - [`ghost_culling`] predicts each ghost's energy per zone from the table
//!   ([`GhostEnergyTable`]) and culls a frame to the top N ghosts at the lights' angles or
//!   to those above a threshold ([`cull_ghosts`], [`culled_table`]).
//! - [`gpu`] holds the same stages as WGSL passes: [`gpu::GpuFlareRenderer`] is created
//!   with the engine's `wgpu::Device`, takes the frame's lights through the engine's
//!   `Queue`, records into the engine's `CommandEncoder` and draws additively into the
//!   engine's HDR texture view (no window, no event loop).
//! - [`tiled`] is the tiled rasterizer (every ghost in one pass over screen tiles);
//!   [`rasterize_with`] switches between it and the per-ghost baseline ([`RasterMethod`]).

pub mod cie_colour;
pub mod coefficient_interpolation;
pub mod flare_table;
pub mod fused_grid_evaluation;
pub mod ghost_culling;
pub mod ghost_raster;
pub mod gpu;
pub mod grid_evaluation;
pub mod hdr_image;
pub mod iris;
pub mod lane_batch_evaluation;
pub mod light;
pub mod monomial_evaluation;
pub mod monomial_products;
pub mod normalization_groups;
pub mod precision_bound;
pub mod prepared_light;
pub mod quad_setup;
pub mod ray_grid;
pub mod render_settings;
pub mod runtime_error;
pub mod scalar;
pub mod spectral_weights;
pub mod tiled;
pub mod tone_mapping;
pub mod zone_blend_evaluation;
pub mod zone_interpolation;

#[cfg(test)]
mod test_tables;
#[cfg(test)]
mod tests_evaluator;
#[cfg(test)]
mod tests_rasterizer;

/// The wgpu this crate is built against, for engines and tests to name its types.
pub use wgpu;

/// The table types of the schemas crate that the runtime's API hands out
/// ([`FlareTable::header`], [`FlareTable::ghosts`], [`RayGridSlot::domain`]), so that a game
/// names them without depending on `flarefit-schemas`.
pub use flarefit_schemas::coefficient_table::{
    CoefficientTable, GhostTable, SamplingDomain, TableHeader,
};

pub use flare_table::{FlareTable, GhostStructure};
pub use ghost_culling::{cull_ghosts, culled_table, CullRule, GhostEnergyTable};
/// The former name of [`ghost_raster`]: the CPU mirror now carries its GPU stage's name
/// (`shaders/ghost_raster.wgsl`); kept so that engine code naming it still builds.
pub use ghost_raster as cpu_rasterizer;
pub use ghost_raster::{rasterize_ray_grids, RasterStats};
/// The former name of [`grid_evaluation`]: the CPU mirror now carries its GPU stage's name
/// (`shaders/grid_evaluation.wgsl`); kept so that engine code naming it still builds.
pub use grid_evaluation as cpu_evaluator;
pub use grid_evaluation::{
    evaluate_ray_grids, evaluate_ray_grids_by, evaluate_ray_grids_into, RowEvaluation,
    GRID_SIZE_RANGE,
};
pub use hdr_image::HdrImage;
pub use iris::Iris;
pub use light::{Light, LightAngles, LightDirection};
pub use prepared_light::{prepare_lights, PreparedLight, ZoneAngles};
/// The former name of [`quad_setup`] (mirror of `shaders/quad_setup.wgsl`), kept likewise.
pub use quad_setup as quad_intensity;
pub use ray_grid::{RayGrid, RayGridSlot, RaySample};
pub use render_settings::{RenderSettings, SensorMapping};
pub use runtime_error::RuntimeError;
pub use scalar::EvalScalar;
pub use spectral_weights::SpectralWeights;
pub use tiled::{rasterize_tiled, rasterize_with, RasterMethod, RasterOutcome, TiledSettings};
pub use zone_interpolation::{AngleClamp, InterpolationMode, ZoneWeights};
