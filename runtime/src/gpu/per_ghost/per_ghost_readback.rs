//! [`GpuFrameReadback`] for the per-ghost renderer: its ray and quad counter buffers read
//! back through the generic helpers of [`crate::gpu::readback`].

use crate::ghost_raster::RasterStats;
use crate::ray_grid::RaySample;
use crate::runtime_error::RuntimeError;

use super::flare_renderer::GpuFlareRenderer;
use crate::gpu::readback::{read_quad_counters, read_ray_samples, GpuFrameReadback};

impl GpuFrameReadback for GpuFlareRenderer {
    fn read_rays(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<Vec<RaySample<f32>>, RuntimeError> {
        read_ray_samples(device, queue, self.ray_buffer(), self.active_ray_bytes())
    }

    fn read_stats(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<RasterStats, RuntimeError> {
        read_quad_counters(device, queue, self.counter_buffer())
    }
}
