//! Image-level comparison: the same light rendered from the table (the runtime's CPU
//! evaluator in f32 and its rasterizer) and from the exact tracer over the table's blended
//! domains through the same rasterizer (`flarefit render --traced`'s code path), compared
//! pixel by pixel on the linear RGB irradiance.

use anyhow::Result;
use flarefit_runtime::{
    FlareTable, HdrImage, InterpolationMode, Light, RasterMethod, RenderSettings,
};
use serde::Serialize;

use crate::lens_argument::ResolvedLens;
use crate::rendering::{render_on_cpu, FittedTableSource, RayGridSource, TracedSource};

/// How different a polynomial image is from the traced one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ImageDifference {
    /// Σ|p − t| / Σ|t| over every pixel and RGB channel.
    pub relative_l1: f64,
    /// sqrt(Σ(p − t)²) / sqrt(Σt²).
    pub relative_l2: f64,
    /// (Σp − Σt) / Σt: the relative difference of total energy (signed).
    pub relative_energy: f64,
    /// 10 log10(peak² / MSE), peak the largest traced channel value; `None` when the images
    /// are identical or the traced image is black.
    pub psnr_db: Option<f64>,
    /// Σt over RGB, the traced image's total (per pixel units).
    pub traced_total: f64,
    /// Σp over RGB.
    pub polynomial_total: f64,
    /// Pixels with a non-finite channel in either image (must be 0).
    pub non_finite_pixels: usize,
}

/// Compares `polynomial` with the reference `traced` (same size).
pub fn compare_images(polynomial: &HdrImage, traced: &HdrImage) -> ImageDifference {
    let (mut l1, mut l2, mut reference_l1, mut reference_l2) = (0.0f64, 0.0, 0.0, 0.0);
    let (mut total_p, mut total_t, mut peak) = (0.0f64, 0.0f64, 0.0f64);
    let mut non_finite = 0;
    for (p, t) in polynomial.pixels.iter().zip(&traced.pixels) {
        if p[..3].iter().chain(&t[..3]).any(|v| !v.is_finite()) {
            non_finite += 1;
            continue;
        }
        for channel in 0..3 {
            let (p, t) = (p[channel] as f64, t[channel] as f64);
            let difference = p - t;
            l1 += difference.abs();
            l2 += difference * difference;
            reference_l1 += t.abs();
            reference_l2 += t * t;
            total_p += p;
            total_t += t;
            peak = peak.max(t.abs());
        }
    }
    let ratio = |a: f64, b: f64| if b > 0.0 { a / b } else { a };
    let mean_square = l2 / (3 * polynomial.pixels.len().max(1)) as f64;
    ImageDifference {
        relative_l1: ratio(l1, reference_l1),
        relative_l2: ratio(l2.sqrt(), reference_l2.sqrt()),
        relative_energy: ratio(total_p - total_t, total_t),
        psnr_db: (mean_square > 0.0 && peak > 0.0)
            .then(|| 10.0 * (peak * peak / mean_square).log10()),
        traced_total: total_t,
        polynomial_total: total_p,
        non_finite_pixels: non_finite,
    }
}

/// One light rendered both ways.
pub struct RenderedPair {
    /// Incidence angle, degrees (azimuth 0).
    pub angle_deg: f64,
    /// From the table.
    pub polynomial: HdrImage,
    /// From the exact tracer.
    pub traced: HdrImage,
    /// Their difference.
    pub difference: ImageDifference,
}

/// Renders a white light of unit intensity at each of `angles_deg` (azimuth 0) from `table`
/// (zones blended with `mode`) and from `lens`'s exact tracer over the table's ghosts,
/// wavelengths and blended domains, `grid` rays per side, at `resolution`, and compares them.
pub fn render_and_compare(
    lens: &ResolvedLens,
    table: &FlareTable,
    angles_deg: &[f64],
    mode: InterpolationMode,
    resolution: [u32; 2],
    grid: usize,
) -> Result<Vec<RenderedPair>> {
    let polynomial_source = FittedTableSource::new(table.clone());
    let traced_source = TracedSource::new(
        ResolvedLens {
            file: lens.file.clone(),
            position: lens.position.clone(),
            system: lens.system.clone(),
        },
        Some(table.clone()),
    )?;
    let settings = RenderSettings::new(resolution[0], resolution[1], polynomial_source.sensor_mm());
    settings.validate()?;
    angles_deg
        .iter()
        .map(|&angle_deg| {
            let light = Light::white(angle_deg, 0.0, 1.0);
            let per_ghost = RasterMethod::PerGhost;
            let polynomial = render_on_cpu(
                &polynomial_source,
                &light,
                mode,
                grid,
                &settings,
                &per_ghost,
            )?
            .image;
            let traced =
                render_on_cpu(&traced_source, &light, mode, grid, &settings, &per_ghost)?.image;
            let difference = compare_images(&polynomial, &traced);
            Ok(RenderedPair {
                angle_deg,
                polynomial,
                traced,
                difference,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(values: &[f32]) -> HdrImage {
        let mut image = HdrImage::black(values.len() as u32, 1);
        for (pixel, &v) in image.pixels.iter_mut().zip(values) {
            *pixel = [v, v, v, 0.0];
        }
        image
    }

    #[test]
    fn differences_match_hand_computed_values() {
        let traced = image(&[1.0, 3.0, 0.0, 0.0]);
        let polynomial = image(&[2.0, 3.0, 0.0, 1.0]);
        let d = compare_images(&polynomial, &traced);
        assert!((d.relative_l1 - 2.0 / 4.0).abs() < 1e-12);
        assert!((d.relative_l2 - (2.0f64 / 10.0).sqrt()).abs() < 1e-12);
        assert!((d.relative_energy - 0.5).abs() < 1e-12);
        let psnr = d.psnr_db.unwrap();
        assert!(
            (psnr - 10.0 * (9.0f64 / 0.5).log10()).abs() < 1e-9,
            "{psnr}"
        );
        let same = compare_images(&traced, &traced);
        assert_eq!(same.relative_l1, 0.0);
        assert_eq!(same.psnr_db, None);
        assert_eq!(
            compare_images(&image(&[f32::NAN, 0.0]), &image(&[0.0, 0.0])).non_finite_pixels,
            1
        );
    }
}
