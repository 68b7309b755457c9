//! The GPU pass of the tiled rasterizer's stage 4 (`shaders/tiled_fine_binning.wgsl`):
//! every (coarse tile, quad) entry into the fine tiles of that coarse tile by the exact
//! quad–tile test, through the three binning passes and a host sort per tile
//! ([`super::tiled_binning_passes`]), into
//! a bin buffer of explicit capacity. Mirrors [`crate::tiled::fine_binning::bin_fine`]:
//! the same bins, lists ascending.

use crate::runtime_error::RuntimeError;
use crate::tiled::tile_bins::{BinOverflow, TileBins};
use crate::tiled::tile_grid::TileGrid;
use crate::tiled::tiled_quad::TiledQuad;

use super::tiled_binning_passes::{BinningInput, BinningPasses};
use crate::gpu::shader_sources;

/// The uniform of the fine stage (mirrors `FineBinning` in the shader).
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub(crate) struct FineUniform {
    pub(crate) entry_count: u32,
    pub(crate) capacity: u32,
    pub(crate) tile_count: u32,
    pub(crate) columns: u32,
    pub(crate) rows: u32,
    pub(crate) tile_px: u32,
    pub(crate) width: u32,
    pub(crate) height: u32,
    pub(crate) coarse_columns: u32,
    pub(crate) coarse_tile_count: u32,
    pub(crate) ratio: u32,
    pub(crate) padding: u32,
}

/// The compiled fine binning passes.
pub struct GpuTiledFineBinning {
    passes: BinningPasses,
}

impl GpuTiledFineBinning {
    /// Compiles the passes on `device`.
    pub fn new(device: &wgpu::Device) -> GpuTiledFineBinning {
        GpuTiledFineBinning {
            passes: BinningPasses::new(
                device,
                "flarefit tiled fine binning",
                shader_sources::TILED_FINE_BINNING,
                2,
            ),
        }
    }

    /// The fine bins of `coarse_bins` (tiles of `coarse`, quad indices into `quads`) over
    /// the tiles of `fine`, or the overflow of `capacity` entries, with the pass time,
    /// milliseconds.
    #[allow(clippy::too_many_arguments)]
    pub fn bin(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        quads: &[TiledQuad],
        coarse_bins: &TileBins,
        coarse: &TileGrid,
        fine: &TileGrid,
        capacity: usize,
    ) -> Result<Result<(TileBins, f64), BinOverflow>, RuntimeError> {
        if coarse_bins.tile_count() != coarse.count()
            || coarse_bins.offsets.first() != Some(&0)
            || coarse_bins.offsets.windows(2).any(|w| w[0] > w[1])
            || coarse_bins.offsets.last().copied() != Some(coarse_bins.quads.len() as u32)
        {
            return Err(RuntimeError::setting(
                "coarse_bins",
                coarse_bins.tile_count(),
                format!(
                    "must hold the {} coarse tiles, offsets ascending from 0 to its entries",
                    coarse.count()
                ),
            ));
        }
        if !coarse.tile_px.is_multiple_of(fine.tile_px)
            || coarse.width != fine.width
            || coarse.height != fine.height
        {
            return Err(RuntimeError::setting(
                "tiled.coarse_tile_px",
                coarse.tile_px,
                format!(
                    "must be a multiple of fine_tile_px = {} over the same image",
                    fine.tile_px
                ),
            ));
        }
        if let Some(&bad) = coarse_bins
            .quads
            .iter()
            .find(|&&q| q as usize >= quads.len())
        {
            return Err(RuntimeError::setting(
                "coarse_bins.quads",
                bad,
                format!("must index the {} quads", quads.len()),
            ));
        }
        let uniform = FineUniform {
            entry_count: coarse_bins.entries() as u32,
            capacity: capacity.min(u32::MAX as usize - 1) as u32,
            tile_count: fine.count() as u32,
            columns: fine.columns,
            rows: fine.rows,
            tile_px: fine.tile_px,
            width: fine.width,
            height: fine.height,
            coarse_columns: coarse.columns,
            coarse_tile_count: coarse.count() as u32,
            ratio: coarse.tile_px / fine.tile_px,
            padding: 0,
        };
        self.passes.run(
            device,
            queue,
            &BinningInput {
                stage: "fine",
                uniform: bytemuck::bytes_of(&uniform),
                quads: bytemuck::cast_slice(quads),
                extra: &[
                    bytemuck::cast_slice(&coarse_bins.offsets),
                    bytemuck::cast_slice(&coarse_bins.quads),
                ],
                invocations: coarse_bins.entries() as u64,
                tile_count: fine.count(),
                capacity,
            },
        )
    }
}
