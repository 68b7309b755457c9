//! Linear HDR irradiance to displayable 8-bit sRGB: `1 − exp(−exposure · v)` per channel,
//! then the sRGB transfer function. The automatic exposure maps the 99th percentile of lit
//! pixels' Rec. 709 luminance to 1. `flarefit render`'s PNGs and the Bevy integration's
//! headless frames both map through this module.

use crate::hdr_image::HdrImage;

/// Rec. 709 luminance of linear RGB.
pub fn luminance(pixel: &[f32; 4]) -> f32 {
    0.2126 * pixel[0] + 0.7152 * pixel[1] + 0.0722 * pixel[2]
}

/// The exposure that maps the 99th percentile of lit pixels' luminance over all `frames`
/// to 1 (1 when nothing is lit).
pub fn automatic_exposure(frames: &[HdrImage]) -> f32 {
    let mut lit: Vec<f32> = frames
        .iter()
        .flat_map(|frame| frame.pixels.iter().map(luminance))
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

/// The tone-mapped 8-bit sRGB bytes of `image` at linear `exposure`, RGB, row-major.
pub fn tone_mapped_rgb(image: &HdrImage, exposure: f32) -> Vec<u8> {
    let mut rgb = Vec::with_capacity(image.pixels.len() * 3);
    for pixel in &image.pixels {
        for channel in &pixel[..3] {
            let mapped = 1.0 - (-exposure * channel.max(0.0)).exp();
            rgb.push((srgb_encode(mapped.clamp(0.0, 1.0)) * 255.0).round() as u8);
        }
    }
    rgb
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn channels_are_tone_mapped_and_srgb_encoded() {
        let mut image = HdrImage::black(8, 4);
        for (i, pixel) in image.pixels.iter_mut().enumerate() {
            *pixel = [i as f32 * 0.1, 0.5, 2.0, 0.0];
        }
        let rgb = tone_mapped_rgb(&image, 1.0);
        assert_eq!(rgb.len(), 8 * 4 * 3);
        let expected = (srgb_encode(1.0 - (-0.5f32).exp()) * 255.0).round() as u8;
        assert_eq!(rgb[(8 + 3) * 3 + 1], expected);
        assert_eq!(rgb[0], 0);
        assert!((srgb_encode(1.0) - 1.0).abs() < 1e-6);
        assert!((srgb_encode(0.001) - 0.01292).abs() < 1e-7);
    }

    #[test]
    fn automatic_exposure_maps_the_99th_percentile_to_one() {
        let mut image = HdrImage::black(10, 10);
        for (i, pixel) in image.pixels.iter_mut().enumerate().skip(50) {
            let value = i as f32;
            *pixel = [value, value, value, 0.0];
        }
        let exposure = automatic_exposure(std::slice::from_ref(&image));
        assert!((exposure - 1.0 / 99.0).abs() < 1e-6, "{exposure}");
        assert_eq!(automatic_exposure(&[HdrImage::black(2, 2)]), 1.0);
        // Over two frames the percentile is taken over both together.
        let both = automatic_exposure(&[image.clone(), HdrImage::black(10, 10)]);
        assert_eq!(both, exposure);
    }
}
