//! The GPU path (wgpu, WGSL): the table uploaded once, then per frame four passes recorded
//! into the engine's command encoder, one shader file per stage under `runtime/shaders/`:
//!
//! 1. `coefficient_interpolation.wgsl`: blend each ghost's coefficients (and domain)
//!    between zones for every light;
//! 2. `grid_evaluation.wgsl`: evaluate every G × G ray grid, rotated by φ;
//! 3. `quad_setup.wgsl`: the flux-conserving gain of every quad, with counts of degenerate,
//!    folded and culled quads;
//! 4. `ghost_raster.wgsl`: draw every quad additively into the engine's HDR texture.
//!
//! Same semantics as [`crate::cpu_evaluator`] and [`crate::cpu_rasterizer`]. No window, no
//! event loop: the engine owns the device, the queue, the encoder and the texture. Grids
//! that do not fit one storage binding (the device limit, or
//! [`GpuRendererConfig::max_ray_buffer_bytes`]) are evaluated and drawn batch by batch by
//! [`GpuFlareRenderer::record_frame`]; a dispatch never exceeds 65,535 workgroups per
//! dimension (checked when the renderer is built).

mod flare_renderer;
mod gpu_layout;
mod gpu_table;
mod hdr_target;
mod headless;
mod readback;
pub mod shader_sources;

#[cfg(test)]
mod tests_gpu;

pub use flare_renderer::{GpuFlareRenderer, GpuRendererConfig};
pub use gpu_table::MAX_GPU_MONOMIALS;
pub use hdr_target::{best_hdr_format, create_hdr_target};
pub use headless::{request_headless_gpu, HeadlessGpu};
pub use readback::{read_buffer, read_texture, GpuFrameReadback};
