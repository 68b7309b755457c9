//! The tiled rasterizer (after Bodonyi & Kunkli, "Efficient tile-based rendering of lens
//! flare ghosts", Computers & Graphics 2023): every ghost and wavelength in one pass over
//! screen tiles instead of one draw per ghost. This is the CPU mirror (rayon) of the
//! stages, one file each:
//!
//! 1. [`primitives`]: the quad of every 2 × 2 neighbourhood of every ray grid, kept unless
//!    the baseline culls it;
//! 2. [`merge`]: 2 × 2 blocks of valid quads with straight sides (within γ) merged, level
//!    by level;
//! 3. [`coarse_binning`]: quads into coarse tiles (128 px) by the exact quad–tile test
//!    ([`tile_overlap`]);
//! 4. [`fine_binning`]: within each coarse tile, into fine tiles (8 px);
//! 5. [`shading`]: each pixel visits its fine tile's quads, tests containment, interpolates
//!    τ, ρ and the stop position with mean value coordinates ([`mean_value_coordinates`])
//!    or per triangle, and is written once.
//!
//! With merging off and [`QuadInterpolation::TrianglePair`] the image is the per-ghost
//! baseline's to the bit (same coverage rule, same per-pixel summation order); mean value
//! coordinates and merging change it by amounts the tests and `flarefit bench raster`
//! measure. Bin buffers have explicit capacities; an overflow splits the quads into
//! batches and is reported ([`TiledReport::overflows`]).

pub mod coarse_binning;
pub mod fine_binning;
pub mod mean_value_coordinates;
pub mod merge;
pub mod overflow_split;
pub mod primitives;
pub mod quad_coverage;
pub mod raster_method;
pub mod shading;
pub mod tile_bins;
pub mod tile_grid;
pub mod tile_overlap;
pub mod tiled_quad;
pub mod tiled_rasterizer;
pub mod tiled_settings;
pub mod work_counts;

#[cfg(test)]
pub(crate) mod tests_tiled;

pub use merge::MergeLevelStats;
pub use raster_method::{rasterize_with, RasterMethod, RasterOutcome};
pub use tiled_rasterizer::{rasterize_tiled, StageTimes, TiledReport};
pub use tiled_settings::{QuadInterpolation, TiledSettings};
pub use work_counts::{per_ghost_work, RasterWork};
