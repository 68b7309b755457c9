//! The tiled rasterizer against the per-ghost baseline over the exact tracer's ray grids
//! (over each lens's front clear aperture), for every shipped lens (zooms at their default
//! position) at three light angles, on small grids and images (CPU mirror of both).
//!
//! Metrics: relative L1 over the colour channels (`HdrImage::relative_l1_difference`) and
//! the energy difference (largest relative difference of the per-channel totals).
//! Stated tolerances, per frame:
//! - merging off, per-triangle interpolation: the images are identical to the bit (same
//!   quads, same coverage rule, same per-pixel summation order);
//! - merging on (2 levels, γ = 1°), per-triangle interpolation (the error merging alone
//!   adds): relative L1 ≤ 4 % and energy within 4 %;
//! - mean value coordinates, merging off: the model differs from the baseline's two linear
//!   triangles inside quads whose attributes are not affine (large quads crossing the ρ and
//!   iris fades). Tolerance: in every frame, the relative L1 between mean value and
//!   per-triangle shading on the 24² grid is below the baseline's own grid error there
//!   (the relative L1 between the baseline on a 12² and on the 24² grid): the choice of
//!   interpolation changes the image less than halving the grid does.
//!
//! The measured values are printed (`--nocapture`).

use flarefit::lens_argument::resolve_lens_argument;
use flarefit::rendering::{RayGridSource, TracedSource};
use flarefit_lenses::library::library_names;
use flarefit_runtime::tiled::QuadInterpolation;
use flarefit_runtime::{
    rasterize_ray_grids, rasterize_tiled, HdrImage, InterpolationMode, Light, PreparedLight,
    RenderSettings, SpectralWeights, TiledSettings,
};

const ANGLES_DEG: [f64; 3] = [0.0, 9.0, 22.0];
const COARSE_GRID: usize = 12;
const GRID: usize = 24;
const MERGE_TOLERANCE: f64 = 0.04;

fn energy_difference(image: &HdrImage, reference: &HdrImage) -> f64 {
    let a = image.total_flux(1.0);
    let b = reference.total_flux(1.0);
    (0..3)
        .map(|c| (a[c] - b[c]).abs() / b[c].abs().max(1e-30))
        .fold(0.0, f64::max)
}

/// The baseline image and the tiled images of each of `variants` on a `grid` grid.
fn render(
    source: &TracedSource,
    light: &PreparedLight,
    grid: usize,
    settings: &RenderSettings,
    variants: &[TiledSettings],
) -> (HdrImage, Vec<HdrImage>) {
    let spectral = SpectralWeights::new(&source.wavelengths_nm());
    let lights = std::slice::from_ref(light);
    let rays = source.ray_grid(light, grid).unwrap();
    let mut reference = HdrImage::black(settings.width, settings.height);
    let stats = rasterize_ray_grids(&rays, lights, &spectral, settings, &mut reference).unwrap();
    let images = variants
        .iter()
        .map(|tiled| {
            let mut image = HdrImage::black(settings.width, settings.height);
            let report =
                rasterize_tiled(&rays, lights, &spectral, settings, tiled, &mut image).unwrap();
            assert_eq!(report.quad_stats, stats);
            for level in &report.merge_levels {
                assert_eq!(
                    level.quads_after,
                    level.quads_before - 3 * level.merged_blocks
                );
            }
            image
        })
        .collect();
    (reference, images)
}

#[test]
fn the_tiled_image_matches_the_per_ghost_image_for_every_shipped_lens() {
    let exact = TiledSettings {
        merge_levels: 0,
        interpolation: QuadInterpolation::TrianglePair,
        ..TiledSettings::default()
    };
    let merged = TiledSettings {
        interpolation: QuadInterpolation::TrianglePair,
        ..TiledSettings::merging(2, 1.0)
    };
    let mean_value = TiledSettings {
        merge_levels: 0,
        interpolation: QuadInterpolation::MeanValue,
        ..TiledSettings::default()
    };
    let (mut grid_error_sum, mut model_sum, mut worst_merged) = (0.0f64, 0.0f64, 0.0f64);
    let names = library_names();
    assert!(names.len() >= 14, "{names:?}");
    for name in names {
        let lens = resolve_lens_argument(name).unwrap();
        let source = TracedSource::new(lens, None).unwrap();
        let settings = RenderSettings::new(160, 108, source.sensor_mm());
        for angle in ANGLES_DEG {
            let light = source
                .prepare(&Light::white(angle, 20.0, 1.0), InterpolationMode::Linear)
                .unwrap();
            let (reference, images) = render(
                &source,
                &light,
                GRID,
                &settings,
                &[exact, merged, mean_value],
            );
            assert!(
                images[0] == reference,
                "{name} at {angle}°: the per-triangle tiled image differs from per-ghost"
            );
            if reference.total_flux(1.0)[1] == 0.0 {
                eprintln!("{name:<24} {angle:>4}°: no light on the image");
                continue;
            }
            let merged_l1 = images[1].relative_l1_difference(&reference);
            let merged_energy = energy_difference(&images[1], &reference);
            worst_merged = worst_merged.max(merged_l1).max(merged_energy);
            let fine_l1 = images[2].relative_l1_difference(&reference);
            let (coarse_reference, _) = render(&source, &light, COARSE_GRID, &settings, &[]);
            let grid_error = coarse_reference.relative_l1_difference(&reference);
            grid_error_sum += grid_error;
            model_sum += fine_l1;
            eprintln!(
                "{name:<24} {angle:>4}°: merged L1 {merged_l1:.2e} energy {merged_energy:.2e}; mean value L1 {fine_l1:.2e} energy {:.2e}; baseline grid error {grid_error:.2e}",
                energy_difference(&images[2], &reference)
            );
            assert!(
                fine_l1 < grid_error,
                "{name} at {angle}°: mean value differs by {fine_l1}, more than the grid error {grid_error}"
            );
            assert!(
                merged_l1 <= MERGE_TOLERANCE && merged_energy <= MERGE_TOLERANCE,
                "{name} at {angle}°: merging changed the image by L1 {merged_l1}, energy {merged_energy}"
            );
        }
    }
    eprintln!(
        "worst merging error {worst_merged:.2e}; summed relative L1 of mean value vs per-triangle {model_sum:.3}, of the baseline's grid error {grid_error_sum:.3}"
    );
}
