//! The one overflow splitter of the tiled rasterizer, shared by the CPU mirror
//! ([`crate::tiled::rasterize_tiled`]) and the staged GPU path
//! (`gpu::GpuTiledRasterizer`): a batch of quads whose bins would overflow their buffers is
//! halved, and the halves drawn in order, until every batch fits. Batches are contiguous
//! and drawn in ascending order, so every pixel still sums its quads in ascending order.

use std::ops::Range;

use crate::runtime_error::RuntimeError;
use crate::tiled::tile_bins::BinOverflow;

/// Draws quads `range` through `draw_batch`, which draws a batch or returns the overflow
/// that stopped it (before drawing anything); returns every overflow met, in order. A
/// batch of one quad that overflows is an error: its bins can never fit.
pub fn draw_splitting_on_overflow(
    range: Range<usize>,
    draw_batch: &mut dyn FnMut(Range<usize>) -> Result<Option<BinOverflow>, RuntimeError>,
) -> Result<Vec<BinOverflow>, RuntimeError> {
    let mut overflows = Vec::new();
    split_into(range, draw_batch, &mut overflows)?;
    Ok(overflows)
}

fn split_into(
    range: Range<usize>,
    draw_batch: &mut dyn FnMut(Range<usize>) -> Result<Option<BinOverflow>, RuntimeError>,
    overflows: &mut Vec<BinOverflow>,
) -> Result<(), RuntimeError> {
    let Some(overflow) = draw_batch(range.clone())? else {
        return Ok(());
    };
    overflows.push(overflow);
    if range.len() < 2 {
        return Err(RuntimeError::GpuCapacity {
            what: format!("{} bin entries of one quad", overflow.stage),
            value: overflow.needed as u64,
            limit: overflow.capacity as u64,
        });
    }
    let middle = range.start + range.len() / 2;
    split_into(range.start..middle, draw_batch, overflows)?;
    split_into(middle..range.end, draw_batch, overflows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batches_halve_until_they_fit_and_are_drawn_in_order() {
        let mut drawn = Vec::new();
        let overflows = draw_splitting_on_overflow(0..10, &mut |range| {
            if range.len() > 3 {
                return Ok(Some(BinOverflow {
                    stage: "fine",
                    needed: range.len(),
                    capacity: 3,
                }));
            }
            drawn.push(range);
            Ok(None)
        })
        .unwrap();
        assert_eq!(drawn, vec![0..2, 2..5, 5..7, 7..10]);
        assert_eq!(
            overflows.iter().map(|o| o.needed).collect::<Vec<_>>(),
            vec![10, 5, 5]
        );
        let single = draw_splitting_on_overflow(0..1, &mut |_| {
            Ok(Some(BinOverflow {
                stage: "coarse",
                needed: 9,
                capacity: 3,
            }))
        });
        assert!(single.is_err());
    }
}
