//! Tests of the CPU tiled rasterizer: against the per-ghost baseline (bit-exact with
//! merging off and per-triangle interpolation; bounded with mean value coordinates and
//! merging), binning completeness against brute force, merging and overflow splitting.

use crate::flare_table::FlareTable;
use crate::ghost_raster::rasterize_ray_grids;
use crate::grid_evaluation::evaluate_ray_grids;
use crate::hdr_image::HdrImage;
use crate::iris::Iris;
use crate::light::Light;
use crate::prepared_light::{prepare_lights, PreparedLight};
use crate::ray_grid::RayGrid;
use crate::render_settings::RenderSettings;
use crate::spectral_weights::SpectralWeights;
use crate::test_tables::{affine_outputs, ghost, header, table, Term, Variation, CONSTANT, DOMAIN};
use crate::tiled::coarse_binning::bin_coarse;
use crate::tiled::fine_binning::bin_fine;
use crate::tiled::quad_coverage::{CoverageTriangle, TRIANGLES};
use crate::tiled::tile_grid::TileGrid;
use crate::tiled::tiled_rasterizer::{build_tiled_quads, rasterize_tiled, TiledReport};
use crate::tiled::tiled_settings::{QuadInterpolation, TiledSettings};
use crate::tiled::work_counts::per_ghost_work;
use crate::zone_interpolation::InterpolationMode;
use flarefit_schemas::coefficient_table::OUTPUT_COUNT;

const X: [u8; 4] = [1, 0, 0, 0];
const Y: [u8; 4] = [0, 1, 0, 0];
const ONE: [u8; 4] = [0, 0, 0, 0];

/// Three curved ghosts at three wavelengths: one partly clipped (ρ crosses 1), one with a
/// fold, one affine.
pub(crate) fn three_ghosts() -> FlareTable {
    let header = header(3, 0.0, 20.0, &[450.0, 550.0, 650.0]);
    let curved: [Vec<Term>; OUTPUT_COUNT] = [
        vec![(X, 0.9)],
        vec![(Y, 0.9)],
        vec![(X, 4.0), ([1, 1, 0, 0], 0.6), (ONE, 2.0)],
        vec![(Y, 3.0), ([2, 0, 0, 0], 0.5), (ONE, -1.0)],
        vec![(ONE, 0.01), ([2, 0, 0, 0], 0.004)],
        vec![([0, 0, 1, 0], 1.1)],
        vec![(ONE, 0.0)],
        vec![(ONE, 0.0)],
        vec![(ONE, 0.0)],
    ];
    let folded: [Vec<Term>; OUTPUT_COUNT] = [
        vec![(X, 0.3)],
        vec![(Y, 0.3)],
        vec![
            ([2, 0, 0, 0], 3.0),
            ([1, 1, 0, 0], -6.0),
            ([0, 2, 0, 0], 3.0),
            (X, 0.7),
            (ONE, -3.0),
        ],
        vec![(X, 3.0), (Y, 3.0)],
        vec![(ONE, 0.02)],
        vec![(ONE, 0.2)],
        vec![(ONE, 0.0)],
        vec![(ONE, 0.0)],
        vec![(ONE, 0.0)],
    ];
    let variation = Variation {
        zone_slope: 0.05,
        wavelength_slope: 0.02,
        wobble: 0.0,
    };
    let ghosts = vec![
        ghost(&header, [4, 2], curved, variation, DOMAIN),
        ghost(&header, [5, 2], folded, CONSTANT, DOMAIN),
        ghost(
            &header,
            [5, 3],
            affine_outputs([-6.0, 4.0], [3.0, 1.0], 1.0, 0.005, 0.3),
            CONSTANT,
            DOMAIN,
        ),
    ];
    table(header, ghosts)
}

pub(crate) fn frame(
    table: &FlareTable,
    grid: usize,
) -> (RayGrid<f32>, Vec<PreparedLight>, SpectralWeights) {
    let lights = prepare_lights(
        &[Light::white(8.0, 25.0, 1.0)],
        &table.header().zone_angles_deg,
        InterpolationMode::Linear,
    )
    .unwrap();
    let rays = evaluate_ray_grids::<f32>(table, &lights, grid).unwrap();
    let spectral = SpectralWeights::new(&table.header().wavelengths_nm);
    (rays, lights, spectral)
}

pub(crate) fn settings() -> RenderSettings {
    let mut settings = RenderSettings::new(300, 200, [36.0, 24.0]);
    settings.iris = Iris::Polygon {
        blades: 7,
        rotation_deg: 10.0,
        roundness: 0.2,
    };
    settings
}

fn baseline(rays: &RayGrid<f32>, lights: &[PreparedLight], spectral: &SpectralWeights) -> HdrImage {
    let settings = settings();
    let mut image = HdrImage::black(settings.width, settings.height);
    rasterize_ray_grids(rays, lights, spectral, &settings, &mut image).unwrap();
    image
}

fn tiled(
    rays: &RayGrid<f32>,
    lights: &[PreparedLight],
    spectral: &SpectralWeights,
    tiled: &TiledSettings,
) -> (HdrImage, TiledReport) {
    let settings = settings();
    let mut image = HdrImage::black(settings.width, settings.height);
    let report = rasterize_tiled(rays, lights, spectral, &settings, tiled, &mut image).unwrap();
    (image, report)
}

fn max_difference(a: &HdrImage, b: &HdrImage) -> f32 {
    a.pixels
        .iter()
        .zip(&b.pixels)
        .flat_map(|(p, q)| (0..3).map(move |c| (p[c] - q[c]).abs()))
        .fold(0.0, f32::max)
}

fn per_triangle_without_merging() -> TiledSettings {
    TiledSettings {
        merge_levels: 0,
        interpolation: QuadInterpolation::TrianglePair,
        coarse_tile_px: 64,
        ..TiledSettings::default()
    }
}

#[test]
fn without_merging_and_per_triangle_the_image_is_the_baselines_to_the_bit() {
    let table = three_ghosts();
    let (rays, lights, spectral) = frame(&table, 20);
    let reference = baseline(&rays, &lights, &spectral);
    let (image, report) = tiled(&rays, &lights, &spectral, &per_triangle_without_merging());
    assert!(
        report.quad_stats.folded > 0 && report.quad_stats.culled > 0,
        "{report:?}"
    );
    assert_eq!(report.quads, report.quad_stats.drawn);
    assert_eq!(report.batches, 1);
    assert!(reference.total_flux(1.0)[1] > 0.0);
    assert_eq!(max_difference(&image, &reference), 0.0);
    assert_eq!(image, reference);
}

#[test]
fn overflowing_bins_split_the_work_and_keep_the_image() {
    let table = three_ghosts();
    let (rays, lights, spectral) = frame(&table, 20);
    let reference = baseline(&rays, &lights, &spectral);
    let fine_tiles = TileGrid::new(300, 200, 8).count();
    let small = TiledSettings {
        max_fine_entries: fine_tiles,
        max_coarse_entries: 40,
        ..per_triangle_without_merging()
    };
    let (image, report) = tiled(&rays, &lights, &spectral, &small);
    assert!(report.batches > 1, "{report:?}");
    assert!(!report.overflows.is_empty());
    assert!(report.overflows.iter().all(|o| o.needed > o.capacity));
    assert_eq!(image, reference);
}

#[test]
fn every_covered_pixel_finds_its_quad_in_its_fine_tile_and_coarse_bins_are_exact() {
    let table = three_ghosts();
    let (rays, lights, spectral) = frame(&table, 16);
    let settings = settings();
    let tiled_settings = per_triangle_without_merging();
    let mut report = TiledReport::default();
    let quads = build_tiled_quads(
        &rays,
        &lights,
        &spectral,
        &settings,
        &tiled_settings,
        &mut report,
    );
    let coarse = TileGrid::new(300, 200, 64);
    let fine = TileGrid::new(300, 200, 8);
    let coarse_bins = bin_coarse(&quads, 0..quads.len(), &coarse, usize::MAX).unwrap();
    let fine_bins = bin_fine(&quads, &coarse_bins, &coarse, &fine, usize::MAX).unwrap();
    let (mut covered, mut bbox_only) = (0usize, 0usize);
    for (index, quad) in quads.iter().enumerate() {
        let mut covers_tile = vec![false; fine.count()];
        for t in TRIANGLES {
            let Some(triangle) = CoverageTriangle::new(&quad.corners_px, t) else {
                continue;
            };
            for y in 0..200u32 {
                for x in 0..300u32 {
                    if triangle.weights([x as f64 + 0.5, y as f64 + 0.5]).is_some() {
                        covered += 1;
                        let tile = (y / 8 * fine.columns + x / 8) as usize;
                        covers_tile[tile] = true;
                        assert!(
                            fine_bins.tile(tile).contains(&(index as u32)),
                            "quad {index} covers pixel ({x}, {y}) but is not in its fine tile"
                        );
                    }
                }
            }
        }
        let [px0, px1, py0, py1] = quad.pixel_bounds(300, 200);
        let [c0, c1, r0, r1] = fine.tiles_of_pixels([px0, px1, py0, py1]);
        for row in r0..r1 {
            for column in c0..c1 {
                let tile = (row * fine.columns + column) as usize;
                if !covers_tile[tile] && !fine_bins.tile(tile).contains(&(index as u32)) {
                    bbox_only += 1;
                }
            }
        }
    }
    assert!(covered > 1000, "{covered}");
    assert!(
        bbox_only > 0,
        "the exact test rejects tiles that the bounding box holds"
    );
    for tile in 0..fine_bins.tile_count() {
        assert!(fine_bins.tile(tile).windows(2).all(|w| w[0] < w[1]));
    }
    let per_coarse: usize = (0..coarse.count()).map(|t| coarse_bins.tile(t).len()).sum();
    assert_eq!(per_coarse, coarse_bins.entries());
}

#[test]
fn mean_value_coordinates_change_the_image_by_a_bounded_amount() {
    let table = three_ghosts();
    let (rays, lights, spectral) = frame(&table, 20);
    let reference = baseline(&rays, &lights, &spectral);
    let mean_value = TiledSettings {
        interpolation: QuadInterpolation::MeanValue,
        ..per_triangle_without_merging()
    };
    let (image, _) = tiled(&rays, &lights, &spectral, &mean_value);
    let l1 = image.relative_l1_difference(&reference);
    let area = settings().mapping.pixel_area_mm2() as f64;
    let flux = image.total_flux(area);
    let reference_flux = reference.total_flux(area);
    let energy: f64 = (0..3)
        .map(|c| (flux[c] - reference_flux[c]).abs() / reference_flux[c])
        .fold(0.0, f64::max);
    eprintln!("mean value vs per-triangle: relative L1 {l1:.2e}, energy {energy:.2e}");
    assert!(l1 > 0.0, "the interpolation differs inside curved quads");
    assert!(l1 < 0.02, "{l1}");
    assert!(energy < 0.005, "{energy}");
}

#[test]
fn an_affine_ghost_merges_completely_and_keeps_its_flux() {
    let header = header(3, 0.0, 20.0, &[550.0]);
    let ghost = ghost(
        &header,
        [4, 2],
        affine_outputs([5.0, 3.0], [0.0, 0.0], 0.5, 0.01, 0.3),
        CONSTANT,
        DOMAIN,
    );
    let table = table(header, vec![ghost]);
    let (rays, lights, spectral) = frame(&table, 17);
    let reference = baseline(&rays, &lights, &spectral);
    let merged = TiledSettings {
        merge_levels: 3,
        interpolation: QuadInterpolation::MeanValue,
        ..TiledSettings::default()
    };
    let (image, report) = tiled(&rays, &lights, &spectral, &merged);
    let levels = &report.merge_levels;
    assert_eq!(levels.len(), 3);
    assert_eq!(levels[0].quads_before, 256);
    assert_eq!(
        levels.iter().map(|l| l.merged_blocks).collect::<Vec<_>>(),
        [64, 16, 4]
    );
    assert_eq!(levels[2].quads_after, 4);
    assert_eq!(report.quads, 4);
    let l1 = image.relative_l1_difference(&reference);
    eprintln!("affine ghost merged 3 levels: relative L1 {l1:.2e}");
    assert!(l1 < 1e-5, "{l1}");
}

#[test]
fn merging_a_curved_ghost_is_bounded_and_grows_with_gamma() {
    let table = three_ghosts();
    let (rays, lights, spectral) = frame(&table, 33);
    let reference = baseline(&rays, &lights, &spectral);
    let mut previous_quads = u64::MAX;
    let mut errors = Vec::new();
    for gamma in [0.5f32, 2.0, 8.0] {
        let merged = TiledSettings {
            merge_levels: 2,
            merge_angle_deg: gamma,
            ..TiledSettings::default()
        };
        let (image, report) = tiled(&rays, &lights, &spectral, &merged);
        for level in &report.merge_levels {
            assert_eq!(
                level.quads_after,
                level.quads_before - 3 * level.merged_blocks
            );
        }
        assert!(report.quads <= previous_quads);
        previous_quads = report.quads;
        let l1 = image.relative_l1_difference(&reference);
        eprintln!("γ = {gamma}°: {} quads, relative L1 {l1:.2e}", report.quads);
        errors.push(l1);
    }
    assert!(
        previous_quads < rays.slots.len() as u64 * 32 * 32,
        "something merged"
    );
    assert!(errors[0] < 1e-3, "{errors:?}");
    assert!(errors.windows(2).all(|w| w[0] <= w[1]), "{errors:?}");
    assert!(errors.iter().all(|&e| e < 0.05), "{errors:?}");
}

/// The tiled path writes each pixel once, where the per-ghost baseline blends once per
/// covering triangle, so it writes fewer pixels on any frame. It tests fewer pixels only
/// when its quads are large against the 8 px fine tiles: a baseline triangle tests its whole
/// bounding box (about its quad's area), a tiled quad every pixel of each fine tile it
/// overlaps. Measured on these three ghosts: at 300 × 200 with 24² grids (quads smaller than
/// a tile) 523,648 quad–pixel tests against 109,601 triangle–pixel tests; at 1200 × 800 with
/// 12² grids 1,352,960 against 1,800,043.
#[test]
fn the_tiled_path_writes_fewer_pixels_than_per_ghost_and_tests_fewer_on_large_quads() {
    let table = three_ghosts();
    let (rays, lights, spectral) = frame(&table, 24);
    let (_, report) = tiled(&rays, &lights, &spectral, &TiledSettings::default());
    let work = per_ghost_work(&rays, &settings());
    eprintln!(
        "300 × 200, 24²: per-ghost {work:?}, tiled {:?}",
        report.shading
    );
    assert!(report.shading.pixel_writes > 0);
    assert!(report.shading.pixel_writes <= 300 * 200);
    assert!(report.shading.pixel_writes < work.pixel_writes);

    let (rays, lights, spectral) = frame(&table, 12);
    let mut large = RenderSettings::new(1200, 800, [36.0, 24.0]);
    large.iris = settings().iris;
    let mut image = HdrImage::black(large.width, large.height);
    let report = rasterize_tiled(
        &rays,
        &lights,
        &spectral,
        &large,
        &TiledSettings::default(),
        &mut image,
    )
    .unwrap();
    let work = per_ghost_work(&rays, &large);
    eprintln!(
        "1200 × 800, 12²: per-ghost {work:?}, tiled {:?}",
        report.shading
    );
    assert!(report.shading.pixel_writes < work.pixel_writes);
    assert!(
        report.shading.quad_pixel_tests < work.quad_pixel_tests,
        "tiled {} quad–pixel tests, per-ghost {} triangle–pixel tests",
        report.shading.quad_pixel_tests,
        work.quad_pixel_tests
    );
}

#[test]
fn bad_tiled_settings_are_errors_naming_the_field() {
    let check = |settings: TiledSettings, field: &str| {
        let error = settings.validate(300, 200).unwrap_err().to_string();
        assert!(error.contains(field), "{error}");
    };
    let defaults = TiledSettings::default();
    check(
        TiledSettings {
            merge_levels: 9,
            ..defaults
        },
        "merge_levels",
    );
    check(
        TiledSettings {
            merge_angle_deg: f32::NAN,
            ..defaults
        },
        "merge_angle_deg",
    );
    check(
        TiledSettings {
            coarse_tile_px: 100,
            ..defaults
        },
        "coarse_tile_px",
    );
    check(
        TiledSettings {
            fine_tile_px: 0,
            ..defaults
        },
        "fine_tile_px",
    );
    check(
        TiledSettings {
            max_fine_entries: 10,
            ..defaults
        },
        "max_fine_entries",
    );
    assert!(defaults.validate(1920, 1080).is_ok());
    let table = three_ghosts();
    let (mut rays, lights, spectral) = frame(&table, 8);
    rays.samples.pop();
    let mut image = HdrImage::black(300, 200);
    let error = rasterize_tiled(
        &rays,
        &lights,
        &spectral,
        &settings(),
        &defaults,
        &mut image,
    )
    .unwrap_err()
    .to_string();
    assert!(error.contains("ray_grid"), "{error}");
}
