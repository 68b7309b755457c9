//! The headless Bevy frame against `flarefit render`'s image of the same table, light and
//! resolution. The table is fitted in-process (heliar-tronnier, 3 zones over 0–12°, two
//! wavelengths, 24² grid: a few seconds), saved as an `.fft` asset and loaded through
//! Bevy's asset server; the reference is `flarefit render`'s default (CPU) path,
//! `flarefit::rendering::render_on_cpu` over the same table (per-ghost rasterizer, linear
//! zone blend, round iris, 64² grids), the library function `flarefit render` calls.
//!
//! Why the two may differ at all, though both run the runtime's one renderer design:
//! - Bevy's HDR target is `Rgba16Float`: the ghosts' quads blend additively in f16 (11
//!   significant bits, rounding at each overlapping layer), where the reference sums in
//!   f32.
//! - The Bevy frame is evaluated and rasterized on the GPU: polynomials in the GPU's f32
//!   (fused or reordered operations), and hardware coverage of quad edges (pixel-centre
//!   rule) against the CPU mirror's.
//! - The light's direction comes from f32 Bevy transforms (an angle error of about
//!   1e-7 rad).
//! - Not tone mapping: the Bevy camera has tone mapping and dithering off and its output
//!   pass copies the f16 main texture into the f16 target, so both images are linear
//!   irradiance per pixel; the light is bright enough (intensity 4096) for the flare to lie
//!   in f16's normal range (above 6.1e-5), not its coarse subnormals.
//!
//! Stated tolerance, for every frame: relative L1 (Σ|bevy − reference| / Σ reference over
//! the RGB channels) ≤ [`RELATIVE_L1_BOUND`], and energy (Σ bevy / Σ reference) within
//! 1 ± [`ENERGY_BOUND`]. Skips with a message when wgpu finds no adapter, unless
//! FLAREFIT_REQUIRE_GPU=1.

use bevy_transform::components::Transform;
use flarefit::fitting::{fit_lens, FitProgress};
use flarefit::lens_argument::resolve_lens_argument;
use flarefit::rendering::{render_on_cpu, FittedTableSource};
use flarefit_bevy::{render_headless_frames, FlareLight, HeadlessFlareScene};
use flarefit_runtime::gpu::request_headless_gpu;
use flarefit_runtime::{
    FlareTable, HdrImage, InterpolationMode, Light, RasterMethod, RenderSettings,
};
use flarefit_schemas::coefficient_table::CoefficientTable;
use flarefit_schemas::fit_config::{FitConfig, ZoneConfig, ZoneRefinementConfig};

/// Largest relative L1 difference of a Bevy frame from the reference.
const RELATIVE_L1_BOUND: f64 = 0.02;
/// Largest relative difference of a Bevy frame's energy from the reference's.
const ENERGY_BOUND: f64 = 0.01;

/// Target size, pixels.
const WIDTH: u32 = 320;
const HEIGHT: u32 = 180;
/// Rays per side of each ghost's grid (`flarefit render --grid`'s default).
const GRID: usize = 64;
/// Irradiance of the light normal to its beam, per mm².
const INTENSITY: f32 = 4096.0;
/// (incidence, azimuth) of each frame's light, degrees: between zone centres, off the axes.
const FRAME_LIGHTS: [(f64, f64); 2] = [(7.3, 40.0), (3.0, -75.0)];

fn adapter_or_skip() -> bool {
    let required = std::env::var("FLAREFIT_REQUIRE_GPU").is_ok_and(|v| v == "1");
    match pollster::block_on(request_headless_gpu()).unwrap() {
        Some(_) => true,
        None if !required => {
            eprintln!("skipping: no wgpu adapter");
            false
        }
        None => panic!("FLAREFIT_REQUIRE_GPU=1 but wgpu found no adapter"),
    }
}

/// heliar-tronnier fitted small: 3 zones over 0–12°, 480 and 620 nm, 24² grids.
fn small_fitted_table() -> CoefficientTable {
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
    table
}

/// A light of [`INTENSITY`] at incidence θ and azimuth φ (degrees) for a camera at the
/// origin looking along −z: the entity sits 1000 units toward the light. The beam travels
/// along (−sin φ sin θ, cos φ sin θ, cos θ) in the lens frame (the runtime's convention);
/// the light is opposite.
fn bevy_light(incidence_deg: f64, azimuth_deg: f64) -> (FlareLight, Transform) {
    let (theta, phi) = (incidence_deg.to_radians(), azimuth_deg.to_radians());
    let toward = [
        phi.sin() * theta.sin(),
        -phi.cos() * theta.sin(),
        -theta.cos(),
    ];
    let [x, y, z] = toward.map(|c| (1000.0 * c) as f32);
    (FlareLight::white(INTENSITY), Transform::from_xyz(x, y, z))
}

/// Σ over RGB of every pixel.
fn energy(image: &HdrImage) -> f64 {
    image
        .pixels
        .iter()
        .flat_map(|p| &p[..3])
        .map(|&v| f64::from(v))
        .sum()
}

/// Σ|a − b| over RGB, over Σ b.
fn relative_l1(a: &HdrImage, b: &HdrImage) -> f64 {
    let difference: f64 = a
        .pixels
        .iter()
        .zip(&b.pixels)
        .flat_map(|(p, q)| (0..3).map(move |c| (f64::from(p[c]) - f64::from(q[c])).abs()))
        .sum();
    difference / energy(b)
}

#[test]
fn the_headless_bevy_frame_matches_flarefit_render_of_the_same_table_and_light() {
    if !adapter_or_skip() {
        return;
    }
    let table = small_fitted_table();
    let folder = tempfile::tempdir().unwrap();
    table.save(folder.path().join("heliar-small.fft")).unwrap();
    let table = FlareTable::new(table).unwrap();
    let sensor = [
        table.header().sensor_width_mm,
        table.header().sensor_height_mm,
    ];
    let source = FittedTableSource::new(table);

    let scene = HeadlessFlareScene {
        asset_folder: folder.path().to_path_buf(),
        table: "heliar-small.fft".into(),
        width: WIDTH,
        height: HEIGHT,
        camera: Transform::IDENTITY,
        grid_size: GRID,
        max_lights: 1,
        frames: FRAME_LIGHTS
            .iter()
            .map(|&(theta, phi)| vec![bevy_light(theta, phi)])
            .collect(),
    };
    let frames = render_headless_frames(&scene).unwrap();
    assert_eq!(frames.len(), FRAME_LIGHTS.len());

    let settings = RenderSettings::new(WIDTH, HEIGHT, sensor);
    for (frame, &(theta, phi)) in frames.iter().zip(&FRAME_LIGHTS) {
        let light = Light::white(theta, phi, INTENSITY);
        let reference = render_on_cpu(
            &source,
            &light,
            InterpolationMode::Linear,
            GRID,
            &settings,
            &RasterMethod::PerGhost,
        )
        .unwrap()
        .image;
        assert_eq!((frame.width, frame.height), (WIDTH, HEIGHT));
        let reference_energy = energy(&reference);
        assert!(
            reference_energy > 0.0,
            "θ = {theta}°: the reference is black"
        );
        let l1 = relative_l1(frame, &reference);
        let energy_ratio = energy(frame) / reference_energy;
        println!("θ = {theta}°, φ = {phi}°: relative L1 {l1:.5}, energy ratio {energy_ratio:.6}");
        assert!(
            l1 <= RELATIVE_L1_BOUND,
            "θ = {theta}°, φ = {phi}°: relative L1 {l1} > {RELATIVE_L1_BOUND}"
        );
        assert!(
            (energy_ratio - 1.0).abs() <= ENERGY_BOUND,
            "θ = {theta}°, φ = {phi}°: energy ratio {energy_ratio} outside 1 ± {ENERGY_BOUND}"
        );
    }
}
