//! Renders one frame of a coefficient table headless, the way an engine would: its own
//! device and queue, its own encoder and HDR texture.
//!
//! `cargo run --release -p flarefit-runtime --example headless_frame -- TABLE.fft [ANGLE_DEG]
//! [AZIMUTH_DEG] [OUT.pfm]` prints the adapter, the quad counts and the image's flux, and
//! writes the linear image as a PFM (portable float map) when OUT is given.

use flarefit_runtime::gpu::{
    best_hdr_format, create_hdr_target, read_texture, request_headless_gpu, GpuFlareRenderer,
    GpuFrameReadback, GpuRendererConfig,
};
use flarefit_runtime::{FlareTable, HdrImage, InterpolationMode, Light, RenderSettings};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let arguments: Vec<String> = std::env::args().skip(1).collect();
    let Some(table_path) = arguments.first() else {
        eprintln!("usage: headless_frame TABLE.fft [ANGLE_DEG] [AZIMUTH_DEG] [OUT.pfm]");
        std::process::exit(2);
    };
    let angle: f64 = arguments.get(1).map_or(Ok(10.0), |a| a.parse())?;
    let azimuth: f64 = arguments.get(2).map_or(Ok(0.0), |a| a.parse())?;
    let table = FlareTable::load(table_path)?;
    let Some(gpu) = pollster::block_on(request_headless_gpu())? else {
        eprintln!("no wgpu adapter");
        std::process::exit(1);
    };
    println!("adapter: {}", gpu.describe());

    // What the engine owns: a device, a queue, an HDR texture.
    let (width, height) = (640, 360);
    let format = best_hdr_format(&gpu.device);
    let target = create_hdr_target(&gpu.device, width, height, format);
    let view = target.create_view(&Default::default());

    // Created once, with the engine's device.
    let config = GpuRendererConfig {
        grid_size: 48,
        max_lights: 1,
        target_format: format,
        interpolation: InterpolationMode::default(),
        max_ray_buffer_bytes: None,
    };
    let mut renderer = GpuFlareRenderer::new(&gpu.device, &table, config)?;

    // Per frame: prepare with the queue, record into the engine's encoder, submit.
    let settings = RenderSettings::new(
        width,
        height,
        [
            table.header().sensor_width_mm,
            table.header().sensor_height_mm,
        ],
    );
    let lights = renderer.prepare(&gpu.queue, &[Light::white(angle, azimuth, 1.0)], &settings)?;
    if let Some(clamp) = lights[0].clamp {
        println!(
            "angle {}° clamped to {}°",
            clamp.requested_deg, clamp.used_deg
        );
    }
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    renderer.record_frame(&mut encoder, &view, true);
    gpu.queue.submit([encoder.finish()]);

    let image = read_texture(&gpu.device, &gpu.queue, &target)?;
    let stats = renderer.read_stats(&gpu.device, &gpu.queue)?;
    println!("{stats:?}");
    println!(
        "flux (RGB): {:?}",
        image.total_flux(settings.mapping.pixel_area_mm2() as f64)
    );
    if let Some(out) = arguments.get(3) {
        write_pfm(&image, out)?;
        println!("wrote {out}");
    }
    Ok(())
}

/// Writes `image` as a little-endian colour PFM (rows bottom to top), atomically.
fn write_pfm(image: &HdrImage, path: &str) -> std::io::Result<()> {
    let mut bytes = format!("PF\n{} {}\n-1.0\n", image.width, image.height).into_bytes();
    for row in (0..image.height).rev() {
        for column in 0..image.width {
            for channel in &image.pixel(column, row)[..3] {
                bytes.extend_from_slice(&channel.to_le_bytes());
            }
        }
    }
    flarefit_schemas::atomic_write::write_atomically(path, &bytes)
}
