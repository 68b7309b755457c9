//! Stage 2, merging: a 2 × 2 block of quads of level k − 1 becomes one quad of level k when
//! all four may merge (level 0: regular quads of four valid rays; above: merged quads) and
//! the two edges along each of the block's four sides point the same way within γ (on the
//! sensor), and the merged quad is itself regular. Level k quads span 2ᵏ × 2ᵏ cells: their
//! corners are rays of the grid, their gain is 1 / their own sensor area and their flux is
//! that of 4ᵏ cells, so merging conserves flux where the grid is affine.

use rayon::prelude::*;

use crate::ghost_raster::slot_flux_rgb;
use crate::prepared_light::PreparedLight;
use crate::quad_setup::QuadKind;
use crate::ray_grid::{RayGrid, RaySample};
use crate::render_settings::RenderSettings;
use crate::spectral_weights::SpectralWeights;
use crate::tiled::primitives::{corner_gain, quad_corners, SlotPrimitives};
use crate::tiled::tiled_quad::TiledQuad;

/// Counts of one merge level over the frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct MergeLevelStats {
    /// The level (1: 2 × 2 cells).
    pub level: u32,
    /// Quads before this level.
    pub quads_before: u64,
    /// 2 × 2 blocks merged into one.
    pub merged_blocks: u64,
    /// Quads after this level (`quads_before − 3 · merged_blocks`).
    pub quads_after: u64,
}

/// Whether the edges `first` and `second` (vectors, mm) point the same way within the
/// angle whose cosine is `cos_gamma`.
pub fn edges_agree(first: [f32; 2], second: [f32; 2], cos_gamma: f32) -> bool {
    let dot = first[0] * second[0] + first[1] * second[1];
    let lengths = (first[0] * first[0] + first[1] * first[1]).sqrt()
        * (second[0] * second[0] + second[1] * second[1]).sqrt();
    lengths > 0.0 && dot >= cos_gamma * lengths
}

/// Whether the 2 × 2 block of children of size `s` cells with corner v0 at ray
/// (`row`, `column`) has straight sides within `cos_gamma`.
fn block_sides_agree(
    rays: &[RaySample<f32>],
    grid_size: usize,
    row: usize,
    column: usize,
    s: usize,
    cos_gamma: f32,
) -> bool {
    let p = |r: usize, c: usize| rays[(row + r) * grid_size + column + c].sensor_mm;
    let edge = |from: [f32; 2], to: [f32; 2]| [to[0] - from[0], to[1] - from[1]];
    let sides = [
        [(0, 0), (0, s), (0, 2 * s)],
        [(0, 2 * s), (s, 2 * s), (2 * s, 2 * s)],
        [(2 * s, 0), (2 * s, s), (2 * s, 2 * s)],
        [(0, 0), (s, 0), (2 * s, 0)],
    ];
    sides.iter().all(|[a, b, c]| {
        let (a, b, c) = (p(a.0, a.1), p(b.0, b.1), p(c.0, c.1));
        edges_agree(edge(a, b), edge(b, c), cos_gamma)
    })
}

/// The merged levels of one grid: `levels[k − 1][block]` is true when block (row-major
/// over the level's blocks per side) merged at level k.
fn merge_slot(
    rays: &[RaySample<f32>],
    grid_size: usize,
    primitives: &SlotPrimitives,
    merge_levels: u32,
    cos_gamma: f32,
    min_area_mm2: f32,
) -> Vec<(usize, Vec<bool>)> {
    let mut levels = Vec::new();
    let mut below_side = primitives.cells;
    let mut below: Vec<bool> = primitives.mergeable.clone();
    for level in 1..=merge_levels {
        let side = below_side / 2;
        if side == 0 {
            break;
        }
        let s = 1usize << (level - 1);
        let mut merged = vec![false; side * side];
        for i in 0..side {
            for j in 0..side {
                let children = [
                    (2 * i) * below_side + 2 * j,
                    (2 * i) * below_side + 2 * j + 1,
                    (2 * i + 1) * below_side + 2 * j,
                    (2 * i + 1) * below_side + 2 * j + 1,
                ];
                if !children.iter().all(|&c| below[c]) {
                    continue;
                }
                let (row, column) = (2 * i * s, 2 * j * s);
                if !block_sides_agree(rays, grid_size, row, column, s, cos_gamma) {
                    continue;
                }
                let quad = quad_corners(rays, grid_size, row, column, 2 * s);
                merged[i * side + j] = corner_gain(quad, min_area_mm2).kind == QuadKind::Regular;
            }
        }
        levels.push((side, merged.clone()));
        below = merged;
        below_side = side;
    }
    levels
}

/// Stage 2: merges every grid's quads (in parallel over grids) and emits the frame's
/// quads, grid by grid, ordered by the grid row then column of their corner v0 (with no
/// merging, the baseline's drawing order), with the statistics of each level.
pub fn merge_and_emit(
    grid: &RayGrid<f32>,
    lights: &[PreparedLight],
    spectral: &SpectralWeights,
    settings: &RenderSettings,
    primitives: &[SlotPrimitives],
    merge_levels: u32,
    merge_angle_deg: f32,
) -> (Vec<TiledQuad>, Vec<MergeLevelStats>) {
    let n = grid.grid_size;
    let cos_gamma = merge_angle_deg.to_radians().cos();
    let min_area = settings.min_quad_area_mm2();
    let per_slot: Vec<(Vec<TiledQuad>, Vec<u64>)> = primitives
        .par_iter()
        .enumerate()
        .map(|(slot, prims)| {
            let rays = grid.grid(slot);
            let levels = merge_slot(rays, n, prims, merge_levels, cos_gamma, min_area);
            let cells = prims.cells;
            let mut top_level = vec![0u32; cells * cells];
            let mut merged_counts = Vec::with_capacity(levels.len());
            for (k, (side, merged)) in levels.iter().enumerate() {
                let level = k as u32 + 1;
                let span = 1usize << level;
                merged_counts.push(merged.iter().filter(|&&m| m).count() as u64);
                for i in 0..*side {
                    for j in 0..*side {
                        if !merged[i * side + j] {
                            continue;
                        }
                        for r in i * span..(i + 1) * span {
                            for c in j * span..(j + 1) * span {
                                top_level[r * cells + c] = level;
                            }
                        }
                    }
                }
            }
            let flux = slot_flux_rgb(&grid.slots[slot], n, lights, spectral);
            let mut quads = Vec::new();
            for row in 0..cells {
                for column in 0..cells {
                    let level = top_level[row * cells + column];
                    let span = 1usize << level;
                    if row % span != 0 || column % span != 0 {
                        continue;
                    }
                    let corners = quad_corners(rays, n, row, column, span);
                    let gain = if level == 0 {
                        prims.gains[row * cells + column]
                    } else {
                        corner_gain(corners, min_area)
                    };
                    if gain.kind == QuadKind::Culled {
                        continue;
                    }
                    let cells_in_quad = (span * span) as f32;
                    quads.push(TiledQuad::new(
                        corners,
                        settings,
                        slot as u32,
                        level,
                        [row as u32, column as u32],
                        flux.map(|f| f * cells_in_quad),
                        gain.gain,
                        gain.kind,
                    ));
                }
            }
            (quads, merged_counts)
        })
        .collect();
    let kept: u64 = primitives.iter().map(|p| p.kept() as u64).sum();
    let mut stats = Vec::new();
    let mut before = kept;
    for level in 1..=merge_levels {
        let merged: u64 = per_slot
            .iter()
            .map(|(_, counts)| counts.get(level as usize - 1).copied().unwrap_or(0))
            .sum();
        let after = before - 3 * merged;
        stats.push(MergeLevelStats {
            level,
            quads_before: before,
            merged_blocks: merged,
            quads_after: after,
        });
        before = after;
    }
    let quads = per_slot.into_iter().flat_map(|(quads, _)| quads).collect();
    (quads, stats)
}
