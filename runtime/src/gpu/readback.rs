//! Copying GPU results back to the CPU (blocking; for tests, offline renders and debug
//! switches, never inside a frame): buffers, ray grids, counters, and the HDR target as an
//! [`HdrImage`]. Generic over buffers: no renderer is named here
//! (`per_ghost_readback.rs` implements [`GpuFrameReadback`] for the per-ghost renderer).

use crate::ghost_raster::RasterStats;
use crate::hdr_image::HdrImage;
use crate::ray_grid::RaySample;
use crate::runtime_error::RuntimeError;

use super::gpu_traffic;

/// The bytes `offset..offset + size` of `buffer` (which needs `COPY_SRC`).
pub fn read_buffer(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    buffer: &wgpu::Buffer,
    offset: u64,
    size: u64,
) -> Result<Vec<u8>, RuntimeError> {
    let staging = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("flarefit readback"),
        size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("flarefit readback"),
    });
    encoder.copy_buffer_to_buffer(buffer, offset, &staging, 0, size);
    gpu_traffic::submit(queue, [encoder.finish()]);
    map_and_copy(device, &staging)
}

fn map_and_copy(device: &wgpu::Device, staging: &wgpu::Buffer) -> Result<Vec<u8>, RuntimeError> {
    let (sender, receiver) = std::sync::mpsc::channel();
    gpu_traffic::map_for_reading(staging.slice(..), move |result| {
        let _ = sender.send(result);
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|error| RuntimeError::Gpu(format!("poll: {error}")))?;
    receiver
        .recv()
        .map_err(|_| RuntimeError::Gpu("map_async callback never ran".into()))?
        .map_err(|error| RuntimeError::Gpu(format!("map_async: {error}")))?;
    let bytes = staging
        .slice(..)
        .get_mapped_range()
        .map_err(|error| RuntimeError::Gpu(format!("get_mapped_range: {error}")))?
        .to_vec();
    staging.unmap();
    Ok(bytes)
}

/// What a frame left on the GPU, read back.
pub trait GpuFrameReadback {
    /// The rays of the last prepared lights, in [`crate::RayGrid`] order (with several
    /// batches, the last batch's grids only).
    fn read_rays(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<Vec<RaySample<f32>>, RuntimeError>;
    /// The quad counts of the last evaluation.
    fn read_stats(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<RasterStats, RuntimeError>;
}

/// The rays (`Ray { sensor_mm: vec2, stop: vec2, tau, rho }`, 24 bytes each) in the first
/// `bytes` of `buffer`.
pub fn read_ray_samples(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    buffer: &wgpu::Buffer,
    bytes: u64,
) -> Result<Vec<RaySample<f32>>, RuntimeError> {
    if bytes == 0 {
        return Ok(Vec::new());
    }
    let floats: Vec<f32> =
        bytemuck::pod_collect_to_vec(&read_buffer(device, queue, buffer, 0, bytes)?);
    Ok(floats
        .chunks_exact(6)
        .map(|r| RaySample {
            sensor_mm: [r[0], r[1]],
            stop: [r[2], r[3]],
            tau: r[4],
            rho: r[5],
        })
        .collect())
}

/// The five quad counters (quads, drawn, degenerate, folded, culled) at the start of
/// `buffer`.
pub fn read_quad_counters(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    buffer: &wgpu::Buffer,
) -> Result<RasterStats, RuntimeError> {
    let words: Vec<u32> = bytemuck::pod_collect_to_vec(&read_buffer(device, queue, buffer, 0, 20)?);
    Ok(RasterStats {
        quads: words[0] as u64,
        drawn: words[1] as u64,
        degenerate: words[2] as u64,
        folded: words[3] as u64,
        culled: words[4] as u64,
    })
}

/// The RGBA texture `texture` (`Rgba16Float` or `Rgba32Float`, usage `COPY_SRC`) as an
/// image.
pub fn read_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
) -> Result<HdrImage, RuntimeError> {
    let (width, height) = (texture.width(), texture.height());
    let texel_bytes = match texture.format() {
        wgpu::TextureFormat::Rgba16Float => 8u32,
        wgpu::TextureFormat::Rgba32Float => 16u32,
        other => {
            return Err(RuntimeError::setting(
                "texture.format",
                format!("{other:?}"),
                "read back supports Rgba16Float and Rgba32Float",
            ))
        }
    };
    let row_bytes = (width * texel_bytes).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
        * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let staging = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("flarefit texture readback"),
        size: row_bytes as u64 * height as u64,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("flarefit texture readback"),
    });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &staging,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row_bytes),
                rows_per_image: Some(height),
            },
        },
        wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
    );
    gpu_traffic::submit(queue, [encoder.finish()]);
    let bytes = map_and_copy(device, &staging)?;
    let mut image = HdrImage::black(width, height);
    for row in 0..height as usize {
        for column in 0..width as usize {
            let start = row * row_bytes as usize + column * texel_bytes as usize;
            let texel = &bytes[start..start + texel_bytes as usize];
            image.pixels[row * width as usize + column] =
                std::array::from_fn(|c| match texel_bytes {
                    8 => f16_to_f32(u16::from_le_bytes([texel[2 * c], texel[2 * c + 1]])),
                    _ => f32::from_le_bytes([
                        texel[4 * c],
                        texel[4 * c + 1],
                        texel[4 * c + 2],
                        texel[4 * c + 3],
                    ]),
                });
        }
    }
    Ok(image)
}

/// IEEE 754 binary16 bits to f32.
pub fn f16_to_f32(bits: u16) -> f32 {
    let sign = if bits & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exponent = ((bits >> 10) & 0x1f) as i32;
    let mantissa = (bits & 0x3ff) as f32;
    match exponent {
        0 => sign * mantissa * 2f32.powi(-24),
        31 if mantissa == 0.0 => sign * f32::INFINITY,
        31 => f32::NAN,
        _ => sign * (1.0 + mantissa / 1024.0) * 2f32.powi(exponent - 15),
    }
}

#[cfg(test)]
mod tests {
    use super::f16_to_f32;

    #[test]
    fn half_floats_decode() {
        assert_eq!(f16_to_f32(0x3c00), 1.0);
        assert_eq!(f16_to_f32(0xc000), -2.0);
        assert_eq!(f16_to_f32(0x7bff), 65504.0);
        assert_eq!(f16_to_f32(0x0001), 2f32.powi(-24));
        assert_eq!(f16_to_f32(0x3555), 0.333_251_95);
        assert!(f16_to_f32(0x7c00).is_infinite() && f16_to_f32(0x7e00).is_nan());
    }
}
