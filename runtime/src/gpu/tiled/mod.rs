//! The tiled rasterizer's GPU passes. Staged ([`tiled_gpu_rasterizer`]): stage 1
//! (`tiled_primitives.rs`, or with merging stages 1 and 2 fused, `tiled_merge.rs`), stages
//! 3 and 4 (`tiled_coarse_binning.rs`, `tiled_fine_binning.rs` over
//! `tiled_binning_passes.rs`), stage 5 (`tiled_shading.rs`), each reading its result back
//! to be tested against its CPU mirror in [`crate::tiled`]. Resident
//! ([`tiled_frame`]): every stage recorded into the engine's encoder, handing over on the
//! GPU; [`tiled_frame_sizing`] sizes its bin buffers offline. `tiled_dispatch.rs` holds
//! what the staged passes share.

pub mod tiled_binning_passes;
pub mod tiled_coarse_binning;
pub mod tiled_dispatch;
pub mod tiled_fine_binning;
pub mod tiled_frame;
pub mod tiled_frame_sizing;
pub mod tiled_gpu_rasterizer;
pub mod tiled_merge;
pub mod tiled_primitives;
pub mod tiled_shading;

#[cfg(test)]
mod tests_gpu_tiled;
#[cfg(test)]
mod tests_gpu_tiled_frame;
