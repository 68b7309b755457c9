//! Stage 4, fine binning: within each coarse tile, each of its quads goes to the fine
//! tiles of that coarse tile it overlaps (the same exact test). A fine tile lies in exactly
//! one coarse tile, so its list stays ascending.

use rayon::prelude::*;

use crate::tiled::coarse_binning::overlapped_tiles;
use crate::tiled::tile_bins::{BinOverflow, TileBins};
use crate::tiled::tile_grid::TileGrid;
use crate::tiled::tiled_quad::TiledQuad;

/// Stage 4: the fine bins from the coarse bins, or an overflow of `capacity`.
pub fn bin_fine(
    quads: &[TiledQuad],
    coarse_bins: &TileBins,
    coarse: &TileGrid,
    fine: &TileGrid,
    capacity: usize,
) -> Result<TileBins, BinOverflow> {
    let ratio = coarse.tile_px / fine.tile_px;
    let per_coarse: Vec<Vec<(u32, u32)>> = (0..coarse.count())
        .into_par_iter()
        .map(|tile| {
            let (column, row) = (tile as u32 % coarse.columns, tile as u32 / coarse.columns);
            let within = [
                column * ratio,
                ((column + 1) * ratio).min(fine.columns),
                row * ratio,
                ((row + 1) * ratio).min(fine.rows),
            ];
            let mut entries = Vec::new();
            for &quad in coarse_bins.tile(tile) {
                for fine_tile in overlapped_tiles(&quads[quad as usize], fine, within) {
                    entries.push((fine_tile, quad));
                }
            }
            entries
        })
        .collect();
    let needed: usize = per_coarse.iter().map(Vec::len).sum();
    if needed > capacity {
        return Err(BinOverflow {
            stage: "fine",
            needed,
            capacity,
        });
    }
    let mut lists = vec![Vec::new(); fine.count()];
    for entries in per_coarse {
        for (fine_tile, quad) in entries {
            lists[fine_tile as usize].push(quad);
        }
    }
    Ok(TileBins::from_lists(lists))
}
