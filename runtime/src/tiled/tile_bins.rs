//! Tile bins: for every tile, the indices of the quads that overlap it, ascending (the
//! order they are shaded in), stored as one offset table and one index buffer.

/// The quads of every tile of a [`crate::tiled::tile_grid::TileGrid`].
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct TileBins {
    /// `offsets[t]..offsets[t + 1]` are tile `t`'s entries of `quads`.
    pub offsets: Vec<u32>,
    /// Quad indices (into the frame's quads), ascending within each tile.
    pub quads: Vec<u32>,
}

impl TileBins {
    /// Bins from one ascending list per tile.
    pub fn from_lists(lists: Vec<Vec<u32>>) -> TileBins {
        let mut offsets = Vec::with_capacity(lists.len() + 1);
        let total: usize = lists.iter().map(Vec::len).sum();
        let mut quads = Vec::with_capacity(total);
        offsets.push(0);
        for list in lists {
            quads.extend(list);
            offsets.push(quads.len() as u32);
        }
        TileBins { offsets, quads }
    }

    /// The quads of tile `tile`.
    pub fn tile(&self, tile: usize) -> &[u32] {
        &self.quads[self.offsets[tile] as usize..self.offsets[tile + 1] as usize]
    }

    /// Number of tiles.
    pub fn tile_count(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }

    /// Total (tile, quad) entries.
    pub fn entries(&self) -> usize {
        self.quads.len()
    }
}

/// A bin buffer would hold more entries than its capacity: the caller splits the work.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BinOverflow {
    /// `coarse` or `fine`.
    pub stage: &'static str,
    /// Entries needed.
    pub needed: usize,
    /// Entries available.
    pub capacity: usize,
}
