//! Tests of the CPU rasterizer against analytic values: flux conservation, irradiance of an
//! affine ghost, rotation by φ, the ρ fade, a polygonal iris, and the caustic clamp.

use crate::flare_table::FlareTable;
use crate::ghost_raster::{rasterize_ray_grids, RasterStats};
use crate::grid_evaluation::evaluate_ray_grids;
use crate::hdr_image::HdrImage;
use crate::iris::Iris;
use crate::light::Light;
use crate::prepared_light::prepare_lights;
use crate::render_settings::RenderSettings;
use crate::spectral_weights::SpectralWeights;
use crate::test_tables::{affine_outputs, ghost, header, table, Term, CONSTANT, DOMAIN};
use crate::zone_interpolation::InterpolationMode;
use flarefit_schemas::coefficient_table::OUTPUT_COUNT;

const X: [u8; 4] = [1, 0, 0, 0];
const Y: [u8; 4] = [0, 1, 0, 0];
const ONE: [u8; 4] = [0, 0, 0, 0];
const DOMAIN_AREA_MM2: f64 = 320.0;

/// Renders `table` for one white light at (θ, φ) with `intensity` on a `width` × `height`
/// image of a `sensor_mm` sensor.
fn render(
    table: &FlareTable,
    light: Light,
    grid: usize,
    settings: &RenderSettings,
) -> (HdrImage, RasterStats) {
    let lights = prepare_lights(
        &[light],
        &table.header().zone_angles_deg,
        InterpolationMode::Linear,
    )
    .unwrap();
    let rays = evaluate_ray_grids::<f32>(table, &lights, grid).unwrap();
    let spectral = SpectralWeights::new(&table.header().wavelengths_nm);
    let mut image = HdrImage::black(settings.width, settings.height);
    let stats = rasterize_ray_grids(&rays, &lights, &spectral, settings, &mut image).unwrap();
    (image, stats)
}

fn one_ghost(wavelengths: &[f32], outputs: [Vec<Term>; OUTPUT_COUNT]) -> FlareTable {
    let header = header(3, 0.0, 20.0, wavelengths);
    let ghost = ghost(&header, [4, 2], outputs, CONSTANT, DOMAIN);
    table(header, vec![ghost])
}

fn settings() -> RenderSettings {
    RenderSettings::new(288, 192, [36.0, 24.0])
}

fn check_flux(
    outputs: [Vec<Term>; OUTPUT_COUNT],
    wavelengths: &[f32],
    theta_deg: f64,
    tolerance: f64,
) {
    let tau = 0.01;
    let intensity = 2.0;
    let table = one_ghost(wavelengths, outputs);
    let settings = settings();
    let (image, stats) = render(
        &table,
        Light::white(theta_deg, 0.0, intensity),
        24,
        &settings,
    );
    assert_eq!(
        stats.culled + stats.degenerate + stats.folded,
        0,
        "{stats:?}"
    );
    let expected = tau * intensity as f64 * theta_deg.to_radians().cos() * DOMAIN_AREA_MM2;
    let flux = image.total_flux(settings.mapping.pixel_area_mm2() as f64);
    for (channel, value) in flux.iter().enumerate() {
        let error = (value - expected).abs() / expected;
        eprintln!("flux channel {channel}: {value:.6} vs τ·flux {expected:.6}, relative error {error:.2e}");
        assert!(
            error < tolerance,
            "channel {channel}: {value} vs {expected}"
        );
    }
}

#[test]
fn an_affine_ghost_conserves_flux_to_float_precision() {
    check_flux(
        affine_outputs([5.0, 3.0], [0.0, 0.0], 0.5, 0.01, 0.3),
        &[550.0],
        10.0,
        1e-4,
    );
    check_flux(
        affine_outputs([-4.5, 2.5], [3.0, -2.0], 0.5, 0.01, 0.3),
        &[550.0],
        0.0,
        1e-4,
    );
}

fn curved_outputs() -> [Vec<Term>; OUTPUT_COUNT] {
    [
        vec![(X, 0.4)],
        vec![(Y, 0.4)],
        vec![(X, 4.0), ([1, 1, 0, 0], 0.6), (ONE, 2.0)],
        vec![(Y, 3.0), ([2, 0, 0, 0], 0.5), (ONE, -1.0)],
        vec![(ONE, 0.01)],
        vec![([0, 0, 1, 0], 0.2)],
        vec![(ONE, 0.0)],
        vec![(ONE, 0.0)],
        vec![(ONE, 0.0)],
    ]
}

#[test]
fn a_curved_ghost_conserves_flux_in_every_colour_channel() {
    check_flux(curved_outputs(), &[450.0, 550.0, 650.0], 20.0, 5e-3);
}

#[test]
fn an_affine_ghost_has_the_analytic_irradiance() {
    let table = one_ghost(
        &[550.0],
        affine_outputs([5.0, 3.0], [0.0, 0.0], 0.5, 0.01, 0.3),
    );
    let (image, _) = render(&table, Light::white(0.0, 0.0, 1.0), 16, &settings());
    let expected = 0.01 * DOMAIN_AREA_MM2 / (10.0 * 6.0);
    let centre = image.pixel(144, 96);
    for channel in 0..3 {
        assert!(
            (centre[channel] as f64 - expected).abs() < 1e-5 * expected,
            "{centre:?} vs {expected}"
        );
    }
    assert_eq!(
        image.pixel(144 + 41, 96),
        [0.0; 4],
        "outside the 80 px wide ghost"
    );
}

#[test]
fn rotating_the_light_by_90_degrees_rotates_the_image() {
    let header = header(3, 0.0, 20.0, &[480.0, 620.0]);
    let mut outputs = curved_outputs();
    outputs[0] = vec![(X, 1.1), (ONE, 0.3)];
    let ghost = ghost(&header, [4, 2], outputs, CONSTANT, DOMAIN);
    let table = table(header, vec![ghost]);
    let settings = RenderSettings::new(192, 192, [24.0, 24.0]);
    let (upright, _) = render(&table, Light::white(12.0, 0.0, 1.0), 32, &settings);
    let (turned, _) = render(&table, Light::white(12.0, 90.0, 1.0), 32, &settings);
    let mut rotated_back = HdrImage::black(192, 192);
    for row in 0..192u32 {
        for column in 0..192u32 {
            rotated_back.pixels[(row * 192 + column) as usize] = turned.pixel(row, 191 - column);
        }
    }
    let difference = rotated_back.relative_l1_difference(&upright);
    eprintln!("rotation by 90°: relative L1 difference {difference:.2e}");
    assert!(difference < 1e-3, "{difference}");
    assert!(upright.total_flux(1.0)[0] > 0.0);
}

#[test]
fn rays_fade_out_as_rho_reaches_one() {
    let mut outputs = affine_outputs([5.0, 3.0], [0.0, 0.0], 0.5, 0.01, 0.0);
    outputs[5] = vec![(ONE, 0.5), (X, 0.7)];
    let table = one_ghost(&[550.0], outputs);
    let (image, _) = render(&table, Light::white(0.0, 0.0, 1.0), 40, &settings());
    let column_of = |x_p: f32| (144.0 + 5.0 * x_p / 0.125) as u32;
    let full = 0.01 * DOMAIN_AREA_MM2 as f32 / 60.0;
    assert!((image.pixel(column_of(-0.5), 96)[0] - full).abs() < 1e-5 * full);
    assert_eq!(
        image.pixel(column_of(0.8), 96)[0],
        0.0,
        "ρ = 1.06 is clipped"
    );
    let fading = image.pixel(column_of(0.68), 96)[0];
    assert!(fading > 0.0 && fading < full, "ρ = 0.976 fades: {fading}");
}

#[test]
fn a_polygonal_iris_cuts_the_ghost_into_its_shape() {
    let outputs = affine_outputs([8.0, 8.0], [0.0, 0.0], 1.2, 0.01, 0.2);
    let table = one_ghost(&[550.0], outputs);
    let mut settings = settings();
    settings.iris = Iris::Polygon {
        blades: 6,
        rotation_deg: 0.0,
        roundness: 0.0,
    };
    let (image, _) = render(&table, Light::white(0.0, 0.0, 1.0), 48, &settings);
    let pixel_at_stop = |radius: f32, angle_deg: f32| {
        let (sin, cos) = angle_deg.to_radians().sin_cos();
        let [x_p, y_p] = [radius * cos / 1.2, radius * sin / 1.2];
        image.pixel(
            (144.0 + 8.0 * x_p / 0.125) as u32,
            (96.0 - 8.0 * y_p / 0.125) as u32,
        )[0]
    };
    let full = 0.01 * DOMAIN_AREA_MM2 as f32 / 256.0;
    for k in 0..6 {
        let vertex = 60.0 * k as f32;
        assert!(
            (pixel_at_stop(0.93, vertex) - full).abs() < 1e-3 * full,
            "towards vertex {vertex}°"
        );
        assert_eq!(
            pixel_at_stop(0.93, vertex + 30.0),
            0.0,
            "beyond edge {}°",
            vertex + 30.0
        );
    }
    settings.iris = Iris::Round;
    let (round, _) = render(&table, Light::white(0.0, 0.0, 1.0), 48, &settings);
    assert!(round.total_flux(1.0)[0] > image.total_flux(1.0)[0]);
}

#[test]
fn a_ghost_collapsing_to_a_point_is_clamped_and_counted() {
    let tau = 0.01;
    let table = one_ghost(
        &[550.0],
        affine_outputs([1e-4, 1e-4], [1.0, 1.0], 0.5, tau, 0.2),
    );
    let settings = settings();
    let (image, stats) = render(&table, Light::white(0.0, 0.0, 1.0), 16, &settings);
    assert_eq!(stats.degenerate, 15 * 15, "{stats:?}");
    let cell_flux = tau as f64 * DOMAIN_AREA_MM2 / 225.0;
    let ceiling = cell_flux / settings.min_quad_area_mm2() as f64;
    let brightest = image.pixels.iter().map(|p| p[0]).fold(0.0f32, f32::max) as f64;
    assert!(
        brightest <= ceiling * (1.0 + 1e-5),
        "{brightest} above the clamp {ceiling}"
    );
    let flux = image.total_flux(settings.mapping.pixel_area_mm2() as f64)[0];
    assert!(
        flux <= tau as f64 * DOMAIN_AREA_MM2 * (1.0 + 1e-5),
        "{flux}"
    );
}

#[test]
fn a_fold_through_the_grid_is_counted_and_bounded() {
    let outputs = [
        vec![(X, 0.3)],
        vec![(Y, 0.3)],
        vec![
            ([2, 0, 0, 0], 3.0),
            ([1, 1, 0, 0], 6.0),
            ([0, 2, 0, 0], 3.0),
            (ONE, -3.0),
        ],
        vec![(X, 3.0), (Y, -3.0)],
        vec![(ONE, 0.01)],
        vec![(ONE, 0.2)],
        vec![(ONE, 0.0)],
        vec![(ONE, 0.0)],
        vec![(ONE, 0.0)],
    ];
    let table = one_ghost(&[550.0], outputs);
    let settings = settings();
    let (image, stats) = render(&table, Light::white(0.0, 0.0, 1.0), 25, &settings);
    assert!(stats.folded > 0, "{stats:?}");
    let cell_flux = 0.01 * DOMAIN_AREA_MM2 / (24.0 * 24.0);
    let ceiling = 2.0 * 24.0 * cell_flux / settings.min_quad_area_mm2() as f64;
    assert!(image.pixels.iter().all(|p| (p[0] as f64) <= ceiling));
}

#[test]
fn white_light_through_a_neutral_ghost_is_white() {
    let table = one_ghost(
        &[450.0, 500.0, 550.0, 600.0, 650.0],
        affine_outputs([5.0, 3.0], [0.0, 0.0], 0.5, 0.01, 0.3),
    );
    let (image, _) = render(&table, Light::white(0.0, 0.0, 1.0), 16, &settings());
    let [r, g, b, _] = image.pixel(144, 96);
    assert!(
        (r - g).abs() < 3e-3 * g && (b - g).abs() < 3e-3 * g,
        "{r} {g} {b}"
    );
}

#[test]
fn a_ghost_outside_the_frame_draws_nothing_and_wrong_sizes_are_errors() {
    let table = one_ghost(
        &[550.0],
        affine_outputs([5.0, 3.0], [100.0, 0.0], 0.5, 0.01, 0.3),
    );
    let (image, stats) = render(&table, Light::white(0.0, 0.0, 1.0), 8, &settings());
    assert!(stats.drawn > 0);
    assert!(image.pixels.iter().all(|p| *p == [0.0; 4]));
    let lights = prepare_lights(
        &[Light::white(0.0, 0.0, 1.0)],
        &table.header().zone_angles_deg,
        InterpolationMode::Linear,
    )
    .unwrap();
    let rays = evaluate_ray_grids::<f32>(&table, &lights, 8).unwrap();
    let mut small = HdrImage::black(10, 10);
    let spectral = SpectralWeights::new(&[550.0]);
    assert!(rasterize_ray_grids(&rays, &lights, &spectral, &settings(), &mut small).is_err());
}
