//! The runtime on a table fitted in-process (heliar-tronnier, 3 zones over 0–12°, two
//! wavelengths, 24² grid): the CPU f32 evaluator against f64, the GPU evaluator against CPU
//! f32, and the GPU image against the CPU mirror, on every ghost.
//!
//! Stated tolerances: f32 within the a-priori bound of `flarefit_runtime::precision_bound`
//! of f64 (measured errors printed in output units); GPU within 2 × that bound of CPU f32;
//! GPU image: under 1% of lit pixels differ by more than 1% from the CPU mirror's (plus
//! 2⁻¹¹ per overlapping layer on an RGBA16F target). Sensor positions of f32 and f64 agree
//! within 1 µm. GPU tests skip with a message when no adapter exists, unless FLAREFIT_REQUIRE_GPU=1.

use std::sync::OnceLock;

use flarefit::fitting::{fit_lens, FitProgress};
use flarefit::lens_argument::resolve_lens_argument;
use flarefit::rendering::RendererConfigBuilder;
use flarefit_runtime::ghost_raster::rasterize_ray_grids;
use flarefit_runtime::gpu::{
    read_texture, request_headless_gpu, GpuFlareRenderer, GpuFrameReadback, HeadlessGpu,
};
use flarefit_runtime::precision_bound::f32_error_bound;
use flarefit_runtime::{
    evaluate_ray_grids, prepare_lights, FlareTable, HdrImage, InterpolationMode, Iris, Light,
    RaySample, RenderSettings,
};
use flarefit_schemas::coefficient_table::{FIRST_RIM_RATIO_OUTPUT, OUTPUT_COUNT};
use flarefit_schemas::fit_config::{FitConfig, ZoneConfig, ZoneRefinementConfig};

fn fitted_table() -> &'static FlareTable {
    static TABLE: OnceLock<FlareTable> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut config = FitConfig::quick_preset();
        config.zones = ZoneConfig {
            min_deg: 0.0,
            max_deg: 12.0,
            count: 3,
            // The zone refinement is tested on its own; this fit keeps its even zones.
            refine: ZoneRefinementConfig {
                max_added_zones: 0,
                ..ZoneRefinementConfig::default()
            },
        };
        config.wavelengths_nm = vec![480.0, 620.0];
        config.grid = 24;
        config.probe_grid = 24;
        config.search.selection_zones = 3;
        config.search.selection_samples = 400;
        let lens = resolve_lens_argument("heliar-tronnier").unwrap();
        let (table, _) = fit_lens(
            &lens.file,
            lens.position.as_deref(),
            &lens.system,
            &config,
            None,
            &FitProgress::hidden(),
        )
        .unwrap();
        FlareTable::new(table).unwrap()
    })
}

fn gpu_or_skip() -> Option<HeadlessGpu> {
    let required = std::env::var("FLAREFIT_REQUIRE_GPU").is_ok_and(|v| v == "1");
    match pollster::block_on(request_headless_gpu()).unwrap() {
        Some(gpu) => Some(gpu),
        None if !required => {
            eprintln!("skipping: no wgpu adapter");
            None
        }
        None => panic!("FLAREFIT_REQUIRE_GPU=1 but wgpu found no adapter"),
    }
}

/// What a ray sample carries, compared: the first five outputs and ρ², the largest squared
/// rim ratio (ρ itself is its square root, which amplifies errors near 0).
const SAMPLE_NAMES: [&str; 6] = ["x_a", "y_a", "x_s", "y_s", "tau", "rho²"];

/// The bound of each quantity of a sample from the per-output bounds: ρ², a maximum of the
/// squared rim ratios, is off by at most the largest of their bounds, plus the f32 square
/// root's rounding (relative 2⁻²³ of ρ², at most 2⁻²³ since a drawn ρ² is near or below 1:
/// the bound adds 2⁻²² to be safe for ρ² up to 2).
fn sample_bounds(bound: &[f64; OUTPUT_COUNT]) -> [f64; 6] {
    let rims = bound[FIRST_RIM_RATIO_OUTPUT..]
        .iter()
        .fold(0.0f64, |a, &b| a.max(b));
    let rounding = 2f64.powi(-22);
    [
        bound[0],
        bound[1],
        bound[2],
        bound[3],
        bound[4],
        rims + rounding,
    ]
}

fn scientific(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| format!("{v:.2e}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The quantities a ray sample carries, in the order of [`SAMPLE_NAMES`].
fn outputs(ray: &RaySample<f32>) -> [f32; 6] {
    [
        ray.stop[0],
        ray.stop[1],
        ray.sensor_mm[0],
        ray.sensor_mm[1],
        ray.tau,
        ray.rho * ray.rho,
    ]
}

const LIGHTS: [(f64, f64); 3] = [(0.0, 0.0), (7.3, 40.0), (12.0, -75.0)];

fn lights() -> Vec<Light> {
    LIGHTS
        .iter()
        .map(|&(theta, phi)| Light::white(theta, phi, 1.0))
        .collect()
}

#[test]
fn cpu_f32_matches_f64_within_the_stated_bound_on_every_ghost() {
    let table = fitted_table();
    assert_eq!(table.ghosts().len(), 13);
    for mode in [InterpolationMode::Linear, InterpolationMode::CatmullRom] {
        let prepared = prepare_lights(&lights(), &table.header().zone_angles_deg, mode).unwrap();
        let grid32 = evaluate_ray_grids::<f32>(table, &prepared, 48).unwrap();
        let grid64 = evaluate_ray_grids::<f64>(table, &prepared, 48).unwrap();
        let mut largest = [0.0f64; 6];
        let mut worst_ratio = 0.0f64;
        for (slot_index, slot) in grid64.slots.iter().enumerate() {
            let bound = sample_bounds(&f32_error_bound(
                &table.ghosts()[slot.ghost],
                &table.structures()[slot.ghost],
                &prepared[slot.light].weights,
                slot.wavelength,
            ));
            for (a, b) in grid32.grid(slot_index).iter().zip(grid64.grid(slot_index)) {
                let exact = [
                    b.stop[0],
                    b.stop[1],
                    b.sensor_mm[0],
                    b.sensor_mm[1],
                    b.tau,
                    b.rho * b.rho,
                ];
                for (output, (x, y)) in outputs(a).iter().zip(exact).enumerate() {
                    let error = (*x as f64 - y).abs();
                    assert!(
                        error <= bound[output],
                        "{mode:?} ghost {:?} {}: {error} above {}",
                        table.ghosts()[slot.ghost].interfaces,
                        SAMPLE_NAMES[output],
                        bound[output]
                    );
                    largest[output] = largest[output].max(error);
                    worst_ratio = worst_ratio.max(error / bound[output]);
                }
            }
        }
        eprintln!("{mode:?}: largest |f32 − f64| per output {:?}: {}; at most {worst_ratio:.3} of the bound", SAMPLE_NAMES, scientific(&largest));
        assert!(
            largest[2] < 1e-3 && largest[3] < 1e-3,
            "sensor positions within 1 µm: {largest:?}"
        );
    }
}

#[test]
fn gpu_evaluation_matches_cpu_f32_on_every_ghost() {
    let Some(gpu) = gpu_or_skip() else { return };
    let table = fitted_table();
    let config = RendererConfigBuilder::new(32)
        .max_lights(3)
        .interpolation(InterpolationMode::CatmullRom)
        .for_format(wgpu_format(&gpu));
    let mut renderer = GpuFlareRenderer::new(&gpu.device, table, config).unwrap();
    let settings = RenderSettings::new(64, 36, [36.0, 24.0]);
    let prepared = renderer.prepare(&gpu.queue, &lights(), &settings).unwrap();
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    renderer.record_evaluation(&mut encoder).unwrap();
    gpu.queue.submit([encoder.finish()]);
    let gpu_rays = renderer.read_rays(&gpu.device, &gpu.queue).unwrap();
    let cpu = evaluate_ray_grids::<f32>(table, &prepared, 32).unwrap();
    let mut largest = [0.0f64; 6];
    let n = cpu.rays_per_grid();
    for (slot_index, slot) in cpu.slots.iter().enumerate() {
        let bound = sample_bounds(&f32_error_bound(
            &table.ghosts()[slot.ghost],
            &table.structures()[slot.ghost],
            &prepared[slot.light].weights,
            slot.wavelength,
        ));
        for (g, c) in gpu_rays[slot_index * n..(slot_index + 1) * n]
            .iter()
            .zip(cpu.grid(slot_index))
        {
            for (output, (x, y)) in outputs(g).iter().zip(outputs(c)).enumerate() {
                let difference = (*x as f64 - y as f64).abs();
                assert!(
                    difference <= 2.0 * bound[output],
                    "ghost {:?} {}: GPU {x} vs CPU {y}",
                    table.ghosts()[slot.ghost].interfaces,
                    SAMPLE_NAMES[output]
                );
                largest[output] = largest[output].max(difference);
            }
        }
    }
    eprintln!(
        "adapter {}: largest |GPU − CPU f32| per output {:?}: {}",
        gpu.describe(),
        SAMPLE_NAMES,
        scientific(&largest)
    );
}

/// Per-pixel relative tolerance: 1%, plus one RGBA16F rounding step (2⁻¹¹) per additive
/// layer where the target is RGBA16F.
fn pixel_tolerance(format: flarefit_runtime::wgpu::TextureFormat, layers: f32) -> f32 {
    match format {
        flarefit_runtime::wgpu::TextureFormat::Rgba16Float => 0.01 + layers / 2048.0,
        _ => 0.01,
    }
}

/// RGBA32F where the device can blend it (many overlapping ghosts summed in RGBA16F drift by
/// a few 2⁻¹¹ steps), else RGBA16F.
fn wgpu_format(gpu: &HeadlessGpu) -> flarefit_runtime::wgpu::TextureFormat {
    flarefit_runtime::gpu::best_hdr_format(&gpu.device)
}

#[test]
fn gpu_image_matches_the_cpu_mirror_on_a_fitted_table() {
    let Some(gpu) = gpu_or_skip() else { return };
    let table = fitted_table();
    let mut settings = RenderSettings::new(
        256,
        144,
        [
            table.header().sensor_width_mm,
            table.header().sensor_height_mm,
        ],
    );
    settings.iris = Iris::Polygon {
        blades: 7,
        rotation_deg: 10.0,
        roundness: 0.3,
    };
    let config = RendererConfigBuilder::new(32)
        .max_lights(3)
        .for_format(wgpu_format(&gpu));
    let mut renderer = GpuFlareRenderer::new(&gpu.device, table, config).unwrap();
    let prepared = renderer.prepare(&gpu.queue, &lights(), &settings).unwrap();
    let target = flarefit_runtime::gpu::create_hdr_target(
        &gpu.device,
        settings.width,
        settings.height,
        wgpu_format(&gpu),
    );
    let view = target.create_view(&Default::default());
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    renderer.record_evaluation(&mut encoder).unwrap();
    renderer
        .record_rasterization(&mut encoder, &view, true)
        .unwrap();
    gpu.queue.submit([encoder.finish()]);
    let gpu_image = read_texture(&gpu.device, &gpu.queue, &target).unwrap();
    let gpu_stats = renderer.read_stats(&gpu.device, &gpu.queue).unwrap();
    let rays = evaluate_ray_grids::<f32>(table, &prepared, 32).unwrap();
    let mut cpu_image = HdrImage::black(settings.width, settings.height);
    let cpu_stats = rasterize_ray_grids(
        &rays,
        &prepared,
        renderer.spectral_weights(),
        &settings,
        &mut cpu_image,
    )
    .unwrap();
    let layers = (prepared.len() * table.ghosts().len() * table.wavelength_count()) as f32;
    let tolerance = pixel_tolerance(wgpu_format(&gpu), layers);
    let mismatched = gpu_image.mismatched_pixel_fraction(&cpu_image, tolerance);
    let l1 = gpu_image.relative_l1_difference(&cpu_image);
    eprintln!("target format {:?}", wgpu_format(&gpu));
    eprintln!("fitted table: GPU vs CPU relative L1 {l1:.2e}, {:.3}% of lit pixels differ by more than {tolerance:.3}; GPU {gpu_stats:?}; CPU {cpu_stats:?}", 100.0 * mismatched);
    assert_eq!(gpu_stats.quads, cpu_stats.quads);
    assert!(cpu_image.total_flux(1.0)[1] > 0.0, "the frame has ghosts");
    assert!(mismatched < 0.01, "{mismatched}");
}
