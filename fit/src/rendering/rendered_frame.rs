//! What rendering one frame gives back, on the CPU or the GPU: the image, the quad
//! statistics, the light as the zones resolved it and, from the tiled rasterizer, its
//! report.

use flarefit_runtime::ghost_raster::RasterStats;
use flarefit_runtime::tiled::TiledReport;
use flarefit_runtime::{HdrImage, PreparedLight};

/// One frame rendered.
pub struct RenderedFrame {
    /// The image, linear irradiance per pixel.
    pub image: HdrImage,
    /// What happened to the quads.
    pub stats: RasterStats,
    /// The light as used (zone weights, clamp).
    pub light: PreparedLight,
    /// The tiled rasterizer's report, when it drew the frame.
    pub tiled: Option<TiledReport>,
}
