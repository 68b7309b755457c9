//! The GPU path (wgpu, WGSL): the table uploaded once, then per frame four passes recorded
//! into the engine's command encoder, one shader file per stage under `runtime/shaders/`:
//!
//! 1. `domain_interpolation.wgsl`: blend each ghost's sampling domain between zones for
//!    every light (what the rasterizers read; coefficients are not blended);
//! 2. `grid_evaluation.wgsl`: evaluate every G × G ray grid, each zone of the blend in its
//!    own normalization, outputs blended, rotated by φ;
//! 3. `quad_setup.wgsl`: the flux-conserving gain of every quad, with counts of degenerate,
//!    folded and culled quads;
//! 4. `ghost_raster.wgsl`: draw every quad additively into the engine's HDR texture.
//!
//! The tiled rasterizer's shading stage runs here too ([`GpuTiledShading`],
//! `tiled_shading.wgsl`) over quads and bins from the CPU stages of [`crate::tiled`], and so
//! do its stages 1 to 4 ([`GpuTiledPrimitives`], [`GpuTiledMerge`] (stages 1 and 2 fused),
//! [`GpuTiledCoarseBinning`], [`GpuTiledFineBinning`]), each tested against its CPU mirror,
//! chained into one GPU frame by [`GpuTiledRasterizer`].
//!
//! Folders: `per_ghost/` holds [`GpuFlareRenderer`] and its four stages, one object per
//! stage over the buffers they share; `tiled/` holds the tiled rasterizer's GPU passes,
//! staged ([`GpuTiledRasterizer`], each stage read back) and resident ([`GpuTiledFrame`],
//! every stage in the engine's encoder after the per-ghost evaluation: one submission, no
//! mapping). Beside them: the generic GPU building blocks (`compute_stage.rs`,
//! `gpu_exclusive_scan.rs`, `gpu_radix_sort.rs`), the generic readback, the struct layouts
//! the shaders share (`gpu_layout.rs`), the table upload (`gpu_table.rs`), and the
//! submission and mapping counter ([`gpu_traffic`]).
//!
//! Same semantics as [`crate::grid_evaluation`] and [`crate::ghost_raster`]. No window, no
//! event loop: the engine owns the device, the queue, the encoder and the texture. Grids
//! that do not fit one storage binding (the device limit, or
//! [`GpuRendererConfig::max_ray_buffer_bytes`]) are evaluated and drawn batch by batch by
//! [`GpuFlareRenderer::record_frame`]; a dispatch never exceeds 65,535 workgroups per
//! dimension (checked when the renderer is built).

mod compute_stage;
pub mod frame_comparison;
pub mod frame_timing;
mod gpu_exclusive_scan;
mod gpu_layout;
mod gpu_radix_sort;
mod gpu_table;
pub mod gpu_traffic;
mod hdr_target;
mod headless;
mod per_ghost;
mod readback;
pub mod shader_sources;
mod tiled;

#[cfg(test)]
mod tests_gpu;
#[cfg(test)]
mod tests_gpu_layouts;

pub use frame_comparison::{compare_gpu_frames, FrameComparison};
pub use frame_timing::{time_frames, FrameClock, FrameTiming};
pub use gpu_table::MAX_GPU_MONOMIALS;
pub use gpu_traffic::GpuTraffic;
pub use hdr_target::{best_hdr_format, create_hdr_target};
pub use headless::{request_headless_gpu, HeadlessGpu};
pub use per_ghost::flare_renderer::{GpuFlareRenderer, GpuRendererConfig};
pub use readback::{
    read_buffer, read_quad_counters, read_ray_samples, read_texture, GpuFrameReadback,
};
pub use tiled::tiled_coarse_binning::GpuTiledCoarseBinning;
pub use tiled::tiled_fine_binning::GpuTiledFineBinning;
pub use tiled::tiled_frame::{GpuTiledFrame, TiledFrameStages};
pub use tiled::tiled_frame_sizing::sized_tiled_frame;
pub use tiled::tiled_gpu_rasterizer::GpuTiledRasterizer;
pub use tiled::tiled_merge::{GpuMergedQuads, GpuTiledMerge};
pub use tiled::tiled_primitives::{primitive_capacity, GpuPrimitives, GpuTiledPrimitives};
pub use tiled::tiled_shading::GpuTiledShading;
