//! A grid of square tiles over the image, row-major, the last row and column cut at the
//! image edge.

use crate::tiled::tile_overlap::CentreBox;

/// Tiles of `tile_px` over a `width` × `height` image.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TileGrid {
    /// Side of a tile, pixels.
    pub tile_px: u32,
    /// Tiles per row.
    pub columns: u32,
    /// Tile rows.
    pub rows: u32,
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
}

impl TileGrid {
    /// The tiles of side `tile_px` over `width` × `height`.
    pub fn new(width: u32, height: u32, tile_px: u32) -> TileGrid {
        TileGrid {
            tile_px,
            columns: width.div_ceil(tile_px),
            rows: height.div_ceil(tile_px),
            width,
            height,
        }
    }

    /// Number of tiles.
    pub fn count(&self) -> usize {
        self.columns as usize * self.rows as usize
    }

    /// Pixels `[x0, x1, y0, y1]` (half-open) of tile (`column`, `row`).
    pub fn pixels(&self, column: u32, row: u32) -> [u32; 4] {
        let x0 = column * self.tile_px;
        let y0 = row * self.tile_px;
        [
            x0,
            (x0 + self.tile_px).min(self.width),
            y0,
            (y0 + self.tile_px).min(self.height),
        ]
    }

    /// The centre box of tile (`column`, `row`).
    pub fn centre_box(&self, column: u32, row: u32) -> CentreBox {
        let [x0, x1, y0, y1] = self.pixels(column, row);
        CentreBox::of_pixels(x0, x1, y0, y1)
    }

    /// The tile columns `[first, end)` and rows `[first, end)` that pixels
    /// `[x0, x1) × [y0, y1)` touch (empty when the pixel range is).
    pub fn tiles_of_pixels(&self, [x0, x1, y0, y1]: [u32; 4]) -> [u32; 4] {
        if x0 >= x1 || y0 >= y1 {
            return [0, 0, 0, 0];
        }
        [
            x0 / self.tile_px,
            (x1 - 1) / self.tile_px + 1,
            y0 / self.tile_px,
            (y1 - 1) / self.tile_px + 1,
        ]
    }
}
