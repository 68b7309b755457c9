//! Static pictures for reports: line charts (error analysis) and a 3D
//! trajectory view. Drawings are built as a [`canvas::Canvas`] of simple
//! shapes in pixel coordinates, then written as SVG (text as `<text>`) or PNG
//! (own anti-aliased rasteriser with a built-in 5×7 bitmap font), so no system
//! fonts or graphics libraries are needed. The format follows the output
//! file's extension.

pub mod canvas;
pub mod chart;
pub mod font;
pub mod raster;
pub mod svg;
pub mod trajectory;

use std::path::Path;

use crate::error::{BarytrackError, Result};
use crate::io::atomic_file::write_atomically;

/// Picture formats, chosen by file extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImageFormat {
    Svg,
    Png,
}

impl ImageFormat {
    pub fn from_path(path: &Path) -> Result<Self> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase())
        {
            Some(e) if e == "svg" => Ok(ImageFormat::Svg),
            Some(e) if e == "png" => Ok(ImageFormat::Png),
            _ => Err(BarytrackError::Usage(format!(
                "{}: picture files must end in .png or .svg",
                path.display()
            ))),
        }
    }

    pub fn extension(self) -> &'static str {
        match self {
            ImageFormat::Svg => "svg",
            ImageFormat::Png => "png",
        }
    }
}

/// Writes `canvas` to `path` (atomically) in the format of its extension.
pub fn save_canvas(canvas: &canvas::Canvas, path: &Path) -> Result<()> {
    let bytes = match ImageFormat::from_path(path)? {
        ImageFormat::Svg => svg::render(canvas).into_bytes(),
        ImageFormat::Png => raster::render_png(canvas)
            .map_err(|e| BarytrackError::Runtime(format!("{}: {e}", path.display())))?,
    };
    write_atomically(path, &bytes)
}
