//! The picture files a frame is written as, chosen by the file's extension: PNG (tone
//! mapped, see [`super::tone_mapping`]) or EXR (linear f32 RGB irradiance). Written
//! atomically through `flarefit_schemas::atomic_write`.

use std::io::Cursor;
use std::path::Path;

use anyhow::{anyhow, bail, Context, Result};
use flarefit_runtime::HdrImage;
use flarefit_schemas::atomic_write::write_atomically;

use super::tone_mapping::{automatic_exposure, png_bytes};

/// The image formats a frame is written as.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputKind {
    /// Tone-mapped 8-bit sRGB.
    Png,
    /// Linear f32 RGB.
    Exr,
}

/// The format named by the extension of `path` (`.png` or `.exr`, any case).
pub fn output_kind(path: &Path) -> Result<OutputKind> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("png") => Ok(OutputKind::Png),
        Some("exr") => Ok(OutputKind::Exr),
        _ => bail!(
            "--out `{}`: the file name must end in .png or .exr",
            path.display()
        ),
    }
}

/// Writes `image` as PNG (at `exposure`, else the automatic one) or EXR by the extension
/// of `path`, atomically.
pub fn write_image(image: &HdrImage, path: &Path, exposure: Option<f32>) -> Result<()> {
    let bytes = match output_kind(path)? {
        OutputKind::Png => png_bytes(image, exposure.unwrap_or_else(|| automatic_exposure(image)))?,
        OutputKind::Exr => exr_bytes(image)?,
    };
    write_atomically(path, &bytes).with_context(|| format!("writing `{}`", path.display()))
}

/// The linear RGB EXR (f32 channels) of `image`.
pub fn exr_bytes(image: &HdrImage) -> Result<Vec<u8>> {
    use exr::prelude::{Image, SpecificChannels, Vec2, WritableImage};
    let channels = SpecificChannels::rgb(|Vec2(x, y): Vec2<usize>| {
        let p = image.pixels[y * image.width as usize + x];
        (p[0], p[1], p[2])
    });
    let mut bytes = Vec::new();
    Image::from_channels((image.width as usize, image.height as usize), channels)
        .write()
        .to_buffered(Cursor::new(&mut bytes))
        .map_err(|e| anyhow!("encoding EXR: {e}"))?;
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exr_keeps_linear_values_and_other_extensions_are_refused() {
        let mut image = HdrImage::black(8, 4);
        for (i, pixel) in image.pixels.iter_mut().enumerate() {
            *pixel = [i as f32 * 0.1, 0.5, 2.0, 0.0];
        }
        let directory = tempfile::tempdir().unwrap();
        let path = directory.path().join("frame.exr");
        write_image(&image, &path, None).unwrap();
        let read = exr::prelude::read_first_rgba_layer_from_file(
            &path,
            |size, _| vec![[0.0f32; 3]; size.width() * size.height()],
            |pixels: &mut Vec<[f32; 3]>, position, (r, g, b, _): (f32, f32, f32, f32)| {
                pixels[position.y() * 8 + position.x()] = [r, g, b]
            },
        )
        .unwrap();
        let pixels = read.layer_data.channel_data.pixels;
        assert_eq!(pixels[9], [9.0f32 * 0.1, 0.5, 2.0]);
        assert!(write_image(&image, &directory.path().join("frame.jpg"), None).is_err());
        assert_eq!(output_kind(Path::new("a.PNG")).unwrap(), OutputKind::Png);
    }
}
