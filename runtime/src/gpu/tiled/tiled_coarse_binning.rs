//! The GPU pass of the tiled rasterizer's stage 3 (`shaders/tiled_coarse_binning.wgsl`):
//! quads into coarse tiles by the exact quad–tile test, through the three binning passes
//! and a host sort per tile
//! ([`super::tiled_binning_passes`]), into a bin buffer of explicit capacity. Mirrors
//! [`crate::tiled::coarse_binning::bin_coarse`]: the same bins, lists ascending.

use std::ops::Range;

use crate::runtime_error::RuntimeError;
use crate::tiled::tile_bins::{BinOverflow, TileBins};
use crate::tiled::tile_grid::TileGrid;
use crate::tiled::tiled_quad::TiledQuad;

use super::tiled_binning_passes::{BinningInput, BinningPasses};
use crate::gpu::shader_sources;

/// The uniform of the coarse stage (mirrors `Binning` in the shader).
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub(crate) struct CoarseUniform {
    pub(crate) quad_start: u32,
    pub(crate) quad_count: u32,
    pub(crate) capacity: u32,
    pub(crate) tile_count: u32,
    pub(crate) columns: u32,
    pub(crate) rows: u32,
    pub(crate) tile_px: u32,
    pub(crate) width: u32,
    pub(crate) height: u32,
    pub(crate) padding: [u32; 3],
}

/// The compiled coarse binning passes.
pub struct GpuTiledCoarseBinning {
    passes: BinningPasses,
}

impl GpuTiledCoarseBinning {
    /// Compiles the passes on `device`.
    pub fn new(device: &wgpu::Device) -> GpuTiledCoarseBinning {
        GpuTiledCoarseBinning {
            passes: BinningPasses::new(
                device,
                "flarefit tiled coarse binning",
                shader_sources::TILED_COARSE_BINNING,
                0,
            ),
        }
    }

    /// The coarse bins of quads `range` of `quads` (indices into `quads`), or the overflow
    /// of `capacity` entries, with the pass time, milliseconds.
    pub fn bin(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        quads: &[TiledQuad],
        range: Range<usize>,
        coarse: &TileGrid,
        capacity: usize,
    ) -> Result<Result<(TileBins, f64), BinOverflow>, RuntimeError> {
        if range.start > range.end || range.end > quads.len() || quads.len() > u32::MAX as usize {
            return Err(RuntimeError::setting(
                "range",
                format!("{range:?}"),
                format!("must lie within the {} quads", quads.len()),
            ));
        }
        let uniform = CoarseUniform {
            quad_start: range.start as u32,
            quad_count: range.len() as u32,
            capacity: capacity.min(u32::MAX as usize - 1) as u32,
            tile_count: coarse.count() as u32,
            columns: coarse.columns,
            rows: coarse.rows,
            tile_px: coarse.tile_px,
            width: coarse.width,
            height: coarse.height,
            padding: [0; 3],
        };
        self.passes.run(
            device,
            queue,
            &BinningInput {
                stage: "coarse",
                uniform: bytemuck::bytes_of(&uniform),
                quads: bytemuck::cast_slice(quads),
                extra: &[],
                invocations: range.len() as u64,
                tile_count: coarse.count(),
                capacity,
            },
        )
    }
}
