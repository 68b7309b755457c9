//! GPU against the CPU mirror, on synthetic tables. Skipped with a message when no wgpu
//! adapter exists, unless `FLAREFIT_REQUIRE_GPU=1`.
//!
//! Stated tolerances: every GPU output is within 2 × the a-priori f32 bound of
//! [`crate::precision_bound`] of the CPU f32 evaluator (each is within one bound of f64);
//! the GPU image (RGBA32F where blendable, else RGBA16F) is within 1% relative L1 of the
//! CPU rasterizer's image (edge pixels of the hardware's sub-pixel snapping); for a table full of caustics
//! (sub-pixel quads with clamped areas, which snapping can drop or add) the metric is the
//! share of lit pixels that differ by more than 1%, which must stay below 1%.

use super::{
    request_headless_gpu, GpuFlareRenderer, GpuFrameReadback, GpuRendererConfig, HeadlessGpu,
};
use crate::flare_table::FlareTable;
use crate::ghost_raster::rasterize_ray_grids;
use crate::grid_evaluation::evaluate_ray_grids;
use crate::hdr_image::HdrImage;
use crate::iris::Iris;
use crate::light::Light;
use crate::precision_bound::f32_error_bound;
use crate::render_settings::RenderSettings;
use crate::test_tables::{affine_outputs, ghost, header, random_ghost, table, Variation, DOMAIN};
use crate::zone_interpolation::InterpolationMode;

/// The headless GPU, or `None` after printing why the test skips.
pub(crate) fn gpu_or_skip() -> Option<HeadlessGpu> {
    let required = std::env::var("FLAREFIT_REQUIRE_GPU").is_ok_and(|v| v == "1");
    match pollster::block_on(request_headless_gpu()) {
        Ok(Some(gpu)) => Some(gpu),
        Ok(None) if !required => {
            eprintln!("skipping: no wgpu adapter");
            None
        }
        Ok(None) => panic!("FLAREFIT_REQUIRE_GPU=1 but wgpu found no adapter"),
        Err(error) => panic!("{error}"),
    }
}

fn random_table() -> FlareTable {
    let header = header(5, 0.0, 40.0, &[450.0, 550.0, 650.0]);
    let ghosts = (0..3)
        .map(|g| random_ghost(&header, [g + 3, g], 5 + g as usize, 31 + g as u64))
        .collect();
    table(header, ghosts)
}

#[test]
fn gpu_evaluation_matches_the_cpu_f32_evaluator() {
    let Some(gpu) = gpu_or_skip() else { return };
    eprintln!("adapter: {}", gpu.describe());
    let table = random_table();
    let lights = [
        Light::white(13.7, 25.0, 1.0),
        Light::white(55.0, -140.0, 2.0),
        Light::white(20.0, 0.0, 1.0),
    ];
    for mode in [InterpolationMode::Linear, InterpolationMode::CatmullRom] {
        let config = GpuRendererConfig {
            grid_size: 17,
            max_lights: 4,
            target_format: wgpu::TextureFormat::Rgba16Float,
            interpolation: mode,
            max_ray_buffer_bytes: None,
        };
        let mut renderer = GpuFlareRenderer::new(&gpu.device, &table, config).unwrap();
        let settings = RenderSettings::new(64, 48, [36.0, 24.0]);
        let prepared = renderer.prepare(&gpu.queue, &lights, &settings).unwrap();
        assert!(prepared[1].clamp.is_some(), "55° is outside 0–40°");
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        renderer.record_evaluation(&mut encoder).unwrap();
        gpu.queue.submit([encoder.finish()]);
        let gpu_rays = renderer.read_rays(&gpu.device, &gpu.queue).unwrap();
        let cpu = evaluate_ray_grids::<f32>(&table, &prepared, 17).unwrap();
        assert_eq!(gpu_rays.len(), cpu.samples.len());
        let mut worst = 0.0f64;
        for (slot_index, slot) in cpu.slots.iter().enumerate() {
            let bound = f32_error_bound(
                &table.ghosts()[slot.ghost],
                &table.structures()[slot.ghost],
                &prepared[slot.light].weights,
                slot.wavelength,
            );
            let n = cpu.rays_per_grid();
            for (g, c) in gpu_rays[slot_index * n..(slot_index + 1) * n]
                .iter()
                .zip(cpu.grid(slot_index))
            {
                let pairs = [
                    (g.stop[0], c.stop[0]),
                    (g.stop[1], c.stop[1]),
                    (g.sensor_mm[0], c.sensor_mm[0]),
                    (g.sensor_mm[1], c.sensor_mm[1]),
                    (g.tau, c.tau),
                    (g.rho, c.rho),
                ];
                for (output, (a, b)) in pairs.iter().enumerate() {
                    let ratio = (*a as f64 - *b as f64).abs() / (2.0 * bound[output]);
                    assert!(
                        ratio <= 1.0,
                        "{mode:?} slot {slot_index} output {output}: GPU {a} vs CPU {b}, bound {}",
                        2.0 * bound[output]
                    );
                    worst = worst.max(ratio);
                }
            }
        }
        eprintln!("{mode:?}: largest GPU − CPU f32 difference is {worst:.4} of 2 × the f32 bound");
    }
}

fn render_both(
    gpu: &HeadlessGpu,
    table: &FlareTable,
    lights: &[Light],
    grid: usize,
    settings: &RenderSettings,
) -> (HdrImage, HdrImage, crate::RasterStats, crate::RasterStats) {
    let config = GpuRendererConfig {
        grid_size: grid,
        max_lights: lights.len(),
        target_format: super::best_hdr_format(&gpu.device),
        interpolation: InterpolationMode::Linear,
        max_ray_buffer_bytes: None,
    };
    let mut renderer = GpuFlareRenderer::new(&gpu.device, table, config).unwrap();
    let prepared = renderer.prepare(&gpu.queue, lights, settings).unwrap();
    let target = super::create_hdr_target(
        &gpu.device,
        settings.width,
        settings.height,
        config.target_format,
    );
    let view = target.create_view(&Default::default());
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    renderer.record_evaluation(&mut encoder).unwrap();
    renderer
        .record_rasterization(&mut encoder, &view, true)
        .unwrap();
    gpu.queue.submit([encoder.finish()]);
    let gpu_image = super::read_texture(&gpu.device, &gpu.queue, &target).unwrap();
    let gpu_stats = renderer.read_stats(&gpu.device, &gpu.queue).unwrap();
    let rays = evaluate_ray_grids::<f32>(table, &prepared, grid).unwrap();
    let mut cpu_image = HdrImage::black(settings.width, settings.height);
    let cpu_stats = rasterize_ray_grids(
        &rays,
        &prepared,
        renderer.spectral_weights(),
        settings,
        &mut cpu_image,
    )
    .unwrap();
    (gpu_image, cpu_image, gpu_stats, cpu_stats)
}

#[test]
fn the_gpu_image_matches_the_cpu_mirror() {
    let Some(gpu) = gpu_or_skip() else { return };
    let header = header(3, 0.0, 20.0, &[470.0, 560.0, 640.0]);
    let variation = Variation {
        zone_slope: 0.1,
        wavelength_slope: 0.03,
        wobble: 0.0,
    };
    let mut curved = affine_outputs([4.0, 3.0], [2.0, -1.0], 1.1, 0.02, 0.0);
    curved[2].push(([1, 1, 0, 0], 0.6));
    curved[5] = vec![([0, 0, 1, 0], 0.8)];
    let ghosts = vec![
        ghost(&header, [4, 2], curved, variation, DOMAIN),
        ghost(
            &header,
            [6, 1],
            affine_outputs([-6.0, -5.0], [-3.0, 2.0], 0.8, 0.01, 0.3),
            variation,
            DOMAIN,
        ),
    ];
    let table = table(header, ghosts);
    let mut settings = RenderSettings::new(256, 144, [36.0, 24.0]);
    settings.iris = Iris::Polygon {
        blades: 6,
        rotation_deg: 15.0,
        roundness: 0.2,
    };
    let lights = [
        Light::white(7.5, 30.0, 1.0),
        Light {
            colour: [1.0, 0.5, 0.25],
            ..Light::white(15.0, -100.0, 0.5)
        },
    ];
    let (gpu_image, cpu_image, gpu_stats, cpu_stats) =
        render_both(&gpu, &table, &lights, 32, &settings);
    assert_eq!(gpu_stats, cpu_stats);
    let difference = gpu_image.relative_l1_difference(&cpu_image);
    eprintln!("GPU vs CPU image: relative L1 difference {difference:.2e}; stats {gpu_stats:?}");
    assert!(cpu_image.total_flux(1.0)[1] > 0.0);
    assert!(difference < 0.01, "{difference}");
}

#[test]
fn the_gpu_image_of_a_random_table_matches_the_cpu_mirror() {
    let Some(gpu) = gpu_or_skip() else { return };
    let table = random_table();
    let settings = RenderSettings::new(256, 144, [36.0, 24.0]);
    let (gpu_image, cpu_image, gpu_stats, cpu_stats) = render_both(
        &gpu,
        &table,
        &[Light::white(22.0, 10.0, 1.0)],
        24,
        &settings,
    );
    let full = gpu_image.relative_l1_difference(&cpu_image);
    let mismatched = gpu_image.mismatched_pixel_fraction(&cpu_image, 0.01);
    eprintln!("random table, GPU vs CPU image: relative L1 difference {full:.2e}, {:.3}% of lit pixels differ by more than 1%; GPU {gpu_stats:?}, CPU {cpu_stats:?}", 100.0 * mismatched);
    assert!(
        gpu_stats.degenerate > 0 && gpu_stats.folded > 0,
        "the random table has caustics"
    );
    assert_eq!(gpu_stats.quads, cpu_stats.quads);
    assert!(mismatched < 0.01, "{mismatched}");
}

#[test]
fn drawing_in_batches_gives_the_image_of_one_batch() {
    let Some(gpu) = gpu_or_skip() else { return };
    let table = random_table();
    let settings = RenderSettings::new(128, 72, [36.0, 24.0]);
    let lights = [Light::white(18.0, -35.0, 1.0)];
    let grid = 20;
    let render = |max_ray_buffer_bytes: Option<u64>| {
        let format = super::best_hdr_format(&gpu.device);
        let config = GpuRendererConfig {
            max_ray_buffer_bytes,
            ..GpuRendererConfig::new(grid, 1, format)
        };
        let mut renderer = GpuFlareRenderer::new(&gpu.device, &table, config).unwrap();
        renderer.prepare(&gpu.queue, &lights, &settings).unwrap();
        let target = super::create_hdr_target(&gpu.device, 128, 72, format);
        let view = target.create_view(&Default::default());
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        renderer.record_frame(&mut encoder, &view, true);
        gpu.queue.submit([encoder.finish()]);
        let image = super::read_texture(&gpu.device, &gpu.queue, &target).unwrap();
        let stats = renderer.read_stats(&gpu.device, &gpu.queue).unwrap();
        (image, stats, renderer)
    };
    let (whole, whole_stats, single) = render(None);
    let two_grids = 2 * (grid * grid) as u64 * 24;
    let (batched, batched_stats, several) = render(Some(two_grids));
    assert_eq!(single.batch_count(), 1);
    assert_eq!(several.batch_count(), 5, "9 grids, 2 per batch");
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    assert!(several.record_evaluation(&mut encoder).is_err());
    assert_eq!(batched_stats, whole_stats);
    assert!(whole.total_flux(1.0)[0] > 0.0);
    let difference = batched.relative_l1_difference(&whole);
    assert!(difference < 1e-6, "{difference}");
}
