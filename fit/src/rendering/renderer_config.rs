//! The one way flarefit configures the runtime's GPU renderer: a builder over
//! `GpuRendererConfig` with flarefit's defaults (one light, linear zone blend, ray buffers
//! up to the device limit, the best blendable HDR format of the device).

use flarefit_runtime::gpu::{best_hdr_format, GpuRendererConfig};
use flarefit_runtime::wgpu;
use flarefit_runtime::InterpolationMode;

/// Builds a [`GpuRendererConfig`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RendererConfigBuilder {
    grid_size: usize,
    max_lights: usize,
    interpolation: InterpolationMode,
    max_ray_buffer_bytes: Option<u64>,
}

impl RendererConfigBuilder {
    /// `grid_size` rays per side of every grid; one light, linear zone blend, ray buffers up
    /// to the device's storage binding limit.
    pub fn new(grid_size: usize) -> RendererConfigBuilder {
        RendererConfigBuilder {
            grid_size,
            max_lights: 1,
            interpolation: InterpolationMode::default(),
            max_ray_buffer_bytes: None,
        }
    }

    /// Buffers sized for up to `max_lights` lights per frame.
    pub fn max_lights(self, max_lights: usize) -> RendererConfigBuilder {
        RendererConfigBuilder { max_lights, ..self }
    }

    /// The zone blend of the coefficients.
    pub fn interpolation(self, interpolation: InterpolationMode) -> RendererConfigBuilder {
        RendererConfigBuilder {
            interpolation,
            ..self
        }
    }

    /// The largest ray buffer to allocate, bytes; larger frames are drawn in batches.
    pub fn max_ray_buffer_bytes(self, bytes: u64) -> RendererConfigBuilder {
        RendererConfigBuilder {
            max_ray_buffer_bytes: Some(bytes),
            ..self
        }
    }

    /// The config drawing into `target_format`.
    pub fn for_format(self, target_format: wgpu::TextureFormat) -> GpuRendererConfig {
        GpuRendererConfig {
            grid_size: self.grid_size,
            max_lights: self.max_lights,
            target_format,
            interpolation: self.interpolation,
            max_ray_buffer_bytes: self.max_ray_buffer_bytes,
        }
    }

    /// The config drawing into the best HDR format `device` can blend
    /// (`best_hdr_format`: RGBA32F where blendable, else RGBA16F).
    pub fn for_device(self, device: &wgpu::Device) -> GpuRendererConfig {
        self.for_format(best_hdr_format(device))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_are_one_light_linear_and_no_buffer_cap() {
        let config = RendererConfigBuilder::new(64).for_format(wgpu::TextureFormat::Rgba16Float);
        assert_eq!(
            config,
            GpuRendererConfig::new(64, 1, wgpu::TextureFormat::Rgba16Float)
        );
        let tuned = RendererConfigBuilder::new(32)
            .max_lights(3)
            .interpolation(InterpolationMode::Linear)
            .max_ray_buffer_bytes(1 << 20)
            .for_format(wgpu::TextureFormat::Rgba32Float);
        assert_eq!(tuned.grid_size, 32);
        assert_eq!(tuned.max_lights, 3);
        assert_eq!(tuned.interpolation, InterpolationMode::Linear);
        assert_eq!(tuned.max_ray_buffer_bytes, Some(1 << 20));
        assert_eq!(tuned.target_format, wgpu::TextureFormat::Rgba32Float);
    }
}
