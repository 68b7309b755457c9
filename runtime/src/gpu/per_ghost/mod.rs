//! The per-ghost GPU renderer ([`flare_renderer::GpuFlareRenderer`]): the buffers its
//! stages share (`frame_buffers.rs`), its batches of grids (`slot_batch.rs`), and one
//! object per stage, each named after its shader and mirrored by the CPU code it is tested
//! against: `domain_interpolation_stage.rs`, `grid_evaluation_stage.rs`,
//! `quad_setup_stage.rs`, `ghost_raster_stage.rs`; and its readback
//! (`per_ghost_readback.rs`).

mod domain_interpolation_stage;
pub mod flare_renderer;
mod frame_buffers;
mod ghost_raster_stage;
mod grid_evaluation_stage;
mod per_ghost_readback;
mod quad_setup_stage;
mod slot_batch;

/// Invocations per workgroup of every compute stage.
const WORKGROUP: u32 = 64;
/// Most workgroups per dispatch dimension.
const MAX_WORKGROUPS: u32 = 65_535;
