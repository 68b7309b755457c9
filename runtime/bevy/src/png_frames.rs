//! Headless frames to PNG, tone mapped by the runtime's `tone_mapping`, as `flarefit render`
//! maps its PNGs (the automatic exposure is taken over every frame together). Files are
//! written atomically.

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

pub use flarefit_runtime::tone_mapping::{automatic_exposure, tone_mapped_rgb};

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
    use flarefit_runtime::tone_mapping::srgb_encode;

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
