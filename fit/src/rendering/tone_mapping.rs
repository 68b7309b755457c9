//! Linear HDR irradiance to a displayable 8-bit sRGB PNG, through the runtime's
//! `tone_mapping` (the mapping the Bevy integration's headless frames use too).

use std::io::Cursor;

use anyhow::{anyhow, Result};
use flarefit_runtime::{tone_mapping, HdrImage};

/// The exposure that maps the 99th percentile of `image`'s lit pixels' luminance to 1 (1 for
/// a black image).
pub fn automatic_exposure(image: &HdrImage) -> f32 {
    tone_mapping::automatic_exposure(std::slice::from_ref(image))
}

/// The tone-mapped 8-bit sRGB PNG of `image` at linear `exposure`.
pub fn png_bytes(image: &HdrImage, exposure: f32) -> Result<Vec<u8>> {
    let rgb = tone_mapping::tone_mapped_rgb(image, exposure);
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
        let expected = (tone_mapping::srgb_encode(1.0 - (-0.5f32).exp()) * 255.0).round() as u8;
        assert_eq!(png.get_pixel(3, 1)[1], expected);
        assert_eq!(png.get_pixel(0, 0)[0], 0);
    }
}
