//! The settings of the tiled rasterizer: merge levels and angle γ, tile sizes, the
//! interpolation inside a quad, and the explicit capacity of the bin buffers.

use crate::runtime_error::RuntimeError;

/// How a pixel inside a quad interpolates τ, ρ and the stop position (x_a, y_a).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QuadInterpolation {
    /// Linearly inside each of the quad's two triangles (v0, v1, v2) and (v0, v2, v3), as
    /// the per-ghost baseline does: the tiled image is then the baseline's to the bit.
    TrianglePair,
    /// Mean value coordinates of the quadrilateral (Floater 2003; the generalized
    /// barycentric coordinates of the tiled paper, after Loop & DeRose 1989), smooth across
    /// the diagonal. Folded quads (self-intersecting, or their triangles' orientations
    /// differ) fall back to [`QuadInterpolation::TrianglePair`].
    MeanValue,
}

/// Settings of [`crate::tiled::rasterize_tiled`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TiledSettings {
    /// Merge levels (0: no merging; level k merges 2 × 2 blocks of level k − 1), ≤ 6.
    pub merge_levels: u32,
    /// γ: the largest angle between the two edges along each side of a 2 × 2 block that
    /// still merges, degrees, in [0, 45].
    pub merge_angle_deg: f32,
    /// Side of a coarse tile, pixels (a multiple of `fine_tile_px`, ≤ 1024).
    pub coarse_tile_px: u32,
    /// Side of a fine tile, pixels (1 to 64).
    pub fine_tile_px: u32,
    /// Interpolation inside a quad.
    pub interpolation: QuadInterpolation,
    /// Capacity of the coarse bin buffer, (tile, quad) entries. More entries split the
    /// frame's quads into batches drawn one after the other.
    pub max_coarse_entries: usize,
    /// Capacity of the fine bin buffer, (tile, quad) entries (same rule).
    pub max_fine_entries: usize,
}

impl Default for TiledSettings {
    /// 128 px coarse and 8 px fine tiles, no merging (γ = 1° when levels are set), mean
    /// value coordinates, 2²² coarse and 2²⁴ fine entries (16 MB and 64 MB of u32 indices).
    /// Merging is opt-in: a merged quad's straight side meets its unmerged neighbours'
    /// bent sides in T-junctions, which leave sub-pixel cracks and overlaps (seams one pixel
    /// wide) of up to the merged side's length × sin γ.
    fn default() -> TiledSettings {
        TiledSettings {
            merge_levels: 0,
            merge_angle_deg: 1.0,
            coarse_tile_px: 128,
            fine_tile_px: 8,
            interpolation: QuadInterpolation::MeanValue,
            max_coarse_entries: 1 << 22,
            max_fine_entries: 1 << 24,
        }
    }
}

impl TiledSettings {
    /// The defaults with `levels` merge levels at γ = `gamma_deg`.
    pub fn merging(levels: u32, gamma_deg: f32) -> TiledSettings {
        TiledSettings {
            merge_levels: levels,
            merge_angle_deg: gamma_deg,
            ..TiledSettings::default()
        }
    }

    /// Checks every field against an image of `width` × `height` pixels: a single quad's
    /// entries must always fit the buffers, so that splitting always makes progress.
    pub fn validate(&self, width: u32, height: u32) -> Result<(), RuntimeError> {
        if self.merge_levels > 6 {
            return Err(RuntimeError::setting(
                "tiled.merge_levels",
                self.merge_levels,
                "must be 0 to 6",
            ));
        }
        if !(0.0..=45.0).contains(&self.merge_angle_deg) {
            return Err(RuntimeError::setting(
                "tiled.merge_angle_deg",
                self.merge_angle_deg,
                "must be 0 to 45 degrees",
            ));
        }
        if !(1..=64).contains(&self.fine_tile_px) {
            return Err(RuntimeError::setting(
                "tiled.fine_tile_px",
                self.fine_tile_px,
                "must be 1 to 64 pixels",
            ));
        }
        if self.coarse_tile_px > 1024
            || self.coarse_tile_px < self.fine_tile_px
            || self.coarse_tile_px % self.fine_tile_px != 0
        {
            return Err(RuntimeError::setting(
                "tiled.coarse_tile_px",
                self.coarse_tile_px,
                format!(
                    "must be a multiple of fine_tile_px = {} and at most 1024",
                    self.fine_tile_px
                ),
            ));
        }
        let coarse_tiles = tile_count(width, height, self.coarse_tile_px);
        let fine_tiles = tile_count(width, height, self.fine_tile_px);
        if self.max_coarse_entries < coarse_tiles {
            return Err(RuntimeError::setting(
                "tiled.max_coarse_entries",
                self.max_coarse_entries,
                format!("must hold one quad over every coarse tile ({coarse_tiles})"),
            ));
        }
        if self.max_fine_entries < fine_tiles {
            return Err(RuntimeError::setting(
                "tiled.max_fine_entries",
                self.max_fine_entries,
                format!("must hold one quad over every fine tile ({fine_tiles})"),
            ));
        }
        Ok(())
    }
}

/// Tiles of side `tile_px` covering a `width` × `height` image.
pub fn tile_count(width: u32, height: u32, tile_px: u32) -> usize {
    width.div_ceil(tile_px) as usize * height.div_ceil(tile_px) as usize
}
