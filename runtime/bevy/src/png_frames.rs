//! Headless frames to PNG, tone mapped as `flarefit render` maps its PNGs:
//! `1 − exp(−exposure · v)` per channel, sRGB encoded, 8 bits; the automatic exposure maps
//! the 99th percentile of the lit pixels' luminance (over every frame together) to 1. Files
//! are written atomically.

use std::io::Cursor;
use std::path::{Path, PathBuf};

use flarefit_runtime::HdrImage;
use flarefit_schemas::atomic_write::write_atomically;

/// Why a PNG was not written.
#[derive(Debug, thiserror::Error)]
pub enum PngFrameError {
    /// Encoding failed.
    #[error("encoding `{path}`: {reason}")]
    Encode {
        /// The file.
        path: PathBuf,
        /// The encoder's error.
        reason: String,
    },
    /// Writing failed.
    #[error("writing `{path}`: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
}

/// Rec. 709 luminance of linear RGB.
fn luminance(pixel: &[f32; 4]) -> f32 {
    0.2126 * pixel[0] + 0.7152 * pixel[1] + 0.0722 * pixel[2]
}

/// The exposure mapping the 99th percentile of lit pixels' luminance over all `frames` to
/// 1 (1 when nothing is lit).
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
fn srgb_encode(linear: f32) -> f32 {
    if linear <= 0.0031308 {
        12.92 * linear
    } else {
        1.055 * linear.powf(1.0 / 2.4) - 0.055
    }
}

/// The tone-mapped 8-bit sRGB RGB bytes of `frame`, row-major.
pub fn tone_mapped_rgb(frame: &HdrImage, exposure: f32) -> Vec<u8> {
    let mut rgb = Vec::with_capacity(frame.pixels.len() * 3);
    for pixel in &frame.pixels {
        for channel in &pixel[..3] {
            let mapped = 1.0 - (-exposure * channel.max(0.0)).exp();
            rgb.push((srgb_encode(mapped.clamp(0.0, 1.0)) * 255.0).round() as u8);
        }
    }
    rgb
}

/// Writes `frames` as `folder/frame-0000.png`, `frame-0001.png`, ... with one exposure
/// (`exposure`, else [`automatic_exposure`]); returns the paths.
pub fn write_png_frames(
    frames: &[HdrImage],
    folder: &Path,
    exposure: Option<f32>,
) -> Result<Vec<PathBuf>, PngFrameError> {
    let exposure = exposure.unwrap_or_else(|| automatic_exposure(frames));
    let mut paths = Vec::with_capacity(frames.len());
    for (index, frame) in frames.iter().enumerate() {
        let path = folder.join(format!("frame-{index:04}.png"));
        let encode_error = |reason: String| PngFrameError::Encode {
            path: path.clone(),
            reason,
        };
        let buffer =
            image::RgbImage::from_raw(frame.width, frame.height, tone_mapped_rgb(frame, exposure))
                .ok_or_else(|| encode_error("pixel count does not match the size".into()))?;
        let mut bytes = Vec::new();
        buffer
            .write_to(&mut Cursor::new(&mut bytes), image::ImageFormat::Png)
            .map_err(|error| encode_error(error.to_string()))?;
        write_atomically(&path, &bytes).map_err(|source| PngFrameError::Write {
            path: path.clone(),
            source,
        })?;
        paths.push(path);
    }
    Ok(paths)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exposure_spans_every_frame_and_the_mapping_matches_flarefit_render() {
        let mut dim = HdrImage::black(10, 10);
        let mut bright = HdrImage::black(10, 10);
        for (i, pixel) in dim.pixels.iter_mut().enumerate() {
            *pixel = [i as f32; 4];
        }
        for (i, pixel) in bright.pixels.iter_mut().enumerate() {
            *pixel = [100.0 + i as f32; 4];
        }
        // 199 lit pixels over both frames, luminance 1..=199: the 99th percentile is the
        // value at index round(198 · 0.99) = 196, which is 197.
        let exposure = automatic_exposure(&[dim.clone(), bright]);
        assert!((exposure - 1.0 / 197.0).abs() < 1e-9, "{exposure}");
        assert_eq!(automatic_exposure(&[HdrImage::black(2, 2)]), 1.0);
        let rgb = tone_mapped_rgb(&dim, 1.0);
        let expected = (srgb_encode(1.0 - (-3.0f32).exp()) * 255.0).round() as u8;
        assert_eq!(rgb[9], expected);
        assert_eq!(rgb[0], 0);
    }

    #[test]
    fn frames_are_written_and_read_back_as_pngs() {
        let folder = tempfile::tempdir().unwrap();
        let mut frame = HdrImage::black(4, 3);
        frame.pixels[5] = [1.0, 0.5, 0.25, 0.0];
        let paths = write_png_frames(&[frame.clone(), frame], folder.path(), Some(2.0)).unwrap();
        assert_eq!(paths.len(), 2);
        let read = image::open(&paths[1]).unwrap().to_rgb8();
        assert_eq!(read.dimensions(), (4, 3));
        let expected = (srgb_encode(1.0 - (-1.0f32).exp()) * 255.0).round() as u8;
        assert_eq!(read.get_pixel(1, 1)[1], expected);
        assert!(write_png_frames(
            &[HdrImage::black(1, 1)],
            &folder.path().join("missing/x"),
            None
        )
        .is_err());
    }
}
