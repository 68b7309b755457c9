//! Linear HDR irradiance to a displayable 8-bit sRGB picture: `1 − exp(−exposure · v)` per
//! channel, then the sRGB transfer function. The automatic exposure maps the 99th
//! percentile of lit pixels' Rec. 709 luminance to 1.

use std::io::Cursor;

use anyhow::{anyhow, Result};
use flarefit_runtime::HdrImage;

/// Rec. 709 luminance of linear RGB.
fn luminance(pixel: &[f32; 4]) -> f32 {
    0.2126 * pixel[0] + 0.7152 * pixel[1] + 0.0722 * pixel[2]
}

/// The exposure that maps the 99th percentile of lit pixels' luminance to 1 (1 for a
/// black image).
pub fn automatic_exposure(image: &HdrImage) -> f32 {
    let mut lit: Vec<f32> = image
        .pixels
        .iter()
        .map(luminance)
        .filter(|&l| l > 0.0 && l.is_finite())
        .collect();
    if lit.is_empty() {
        return 1.0;
    }
    let index = ((lit.len() - 1) as f64 * 0.99).round() as usize;
    let (_, percentile, _) = lit.select_nth_unstable_by(index, f32::total_cmp);
    1.0 / *percentile
}

/// sRGB transfer function of a linear value in [0, 1].
pub fn srgb_encode(linear: f32) -> f32 {
    if linear <= 0.0031308 {
        12.92 * linear
    } else {
        1.055 * linear.powf(1.0 / 2.4) - 0.055
    }
}

/// The tone-mapped 8-bit sRGB PNG of `image` at linear `exposure`.
pub fn png_bytes(image: &HdrImage, exposure: f32) -> Result<Vec<u8>> {
    let mut rgb = Vec::with_capacity(image.pixels.len() * 3);
    for pixel in &image.pixels {
        for channel in &pixel[..3] {
            let mapped = 1.0 - (-exposure * channel.max(0.0)).exp();
            rgb.push((srgb_encode(mapped.clamp(0.0, 1.0)) * 255.0).round() as u8);
        }
    }
    let buffer = image::RgbImage::from_raw(image.width, image.height, rgb)
        .ok_or_else(|| anyhow!("image buffer size"))?;
    let mut bytes = Vec::new();
    buffer.write_to(&mut Cursor::new(&mut bytes), image::ImageFormat::Png)?;
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn png_is_tone_mapped() {
        let mut image = HdrImage::black(8, 4);
        for (i, pixel) in image.pixels.iter_mut().enumerate() {
            *pixel = [i as f32 * 0.1, 0.5, 2.0, 0.0];
        }
        let png = image::load_from_memory(&png_bytes(&image, 1.0).unwrap())
            .unwrap()
            .to_rgb8();
        assert_eq!(png.dimensions(), (8, 4));
        let expected = (srgb_encode(1.0 - (-0.5f32).exp()) * 255.0).round() as u8;
        assert_eq!(png.get_pixel(3, 1)[1], expected);
        assert_eq!(png.get_pixel(0, 0)[0], 0);
    }

    #[test]
    fn automatic_exposure_maps_the_99th_percentile_to_one() {
        let mut image = HdrImage::black(10, 10);
        for (i, pixel) in image.pixels.iter_mut().enumerate().skip(50) {
            let value = i as f32;
            *pixel = [value, value, value, 0.0];
        }
        let exposure = automatic_exposure(&image);
        assert!((exposure - 1.0 / 99.0).abs() < 1e-6, "{exposure}");
        assert_eq!(automatic_exposure(&HdrImage::black(2, 2)), 1.0);
    }
}
