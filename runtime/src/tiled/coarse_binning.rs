//! Stage 3, coarse binning: every quad goes to each coarse tile it overlaps by the exact
//! quad–tile test ([`crate::tiled::tile_overlap`]), not only by its bounding box.

use std::ops::Range;

use rayon::prelude::*;

use crate::tiled::tile_bins::{BinOverflow, TileBins};
use crate::tiled::tile_grid::TileGrid;
use crate::tiled::tile_overlap::quad_meets_box;
use crate::tiled::tiled_quad::TiledQuad;

/// The tiles of `tiles` that `quad` overlaps, ascending.
pub fn overlapped_tiles(quad: &TiledQuad, tiles: &TileGrid, within: [u32; 4]) -> Vec<u32> {
    let [px0, px1, py0, py1] = quad.pixel_bounds(tiles.width, tiles.height);
    let [c0, c1, r0, r1] = tiles.tiles_of_pixels([px0, px1, py0, py1]);
    let mut result = Vec::new();
    for row in r0.max(within[2])..r1.min(within[3]) {
        for column in c0.max(within[0])..c1.min(within[1]) {
            if quad_meets_box(quad, &tiles.centre_box(column, row)) {
                result.push(row * tiles.columns + column);
            }
        }
    }
    result
}

/// Stage 3 for quads `range` of `quads`: the coarse bins, or an overflow of `capacity`.
pub fn bin_coarse(
    quads: &[TiledQuad],
    range: Range<usize>,
    coarse: &TileGrid,
    capacity: usize,
) -> Result<TileBins, BinOverflow> {
    let everywhere = [0, coarse.columns, 0, coarse.rows];
    let per_quad: Vec<Vec<u32>> = quads[range.clone()]
        .par_iter()
        .map(|quad| overlapped_tiles(quad, coarse, everywhere))
        .collect();
    let needed: usize = per_quad.iter().map(Vec::len).sum();
    if needed > capacity {
        return Err(BinOverflow {
            stage: "coarse",
            needed,
            capacity,
        });
    }
    let mut lists = vec![Vec::new(); coarse.count()];
    for (offset, tiles) in per_quad.iter().enumerate() {
        for &tile in tiles {
            lists[tile as usize].push((range.start + offset) as u32);
        }
    }
    Ok(TileBins::from_lists(lists))
}
