//! PNG output of a canvas: an RGB float image with anti-aliased lines and
//! discs (coverage from the distance to the shape) and bitmap text.

use crate::plot::canvas::{Anchor, Canvas, Color, Shape};
use crate::plot::font;

struct Image {
    width: usize,
    height: usize,
    pixels: Vec<[f32; 3]>,
}

impl Image {
    fn blend(&mut self, x: i64, y: i64, color: Color, coverage: f64) {
        if x < 0
            || y < 0
            || x as usize >= self.width
            || y as usize >= self.height
            || coverage <= 0.0
        {
            return;
        }
        let alpha = (coverage.min(1.0) * color.a as f64 / 255.0) as f32;
        let pixel = &mut self.pixels[y as usize * self.width + x as usize];
        for (channel, value) in pixel.iter_mut().zip([color.r, color.g, color.b]) {
            *channel = *channel * (1.0 - alpha) + value as f32 / 255.0 * alpha;
        }
    }

    /// Pixels whose centres lie within the box, clipped to the image.
    fn span(&self, low: f64, high: f64, size: usize) -> std::ops::Range<i64> {
        let start = (low.floor() as i64).max(0);
        let end = (high.ceil() as i64 + 1).min(size as i64);
        start..end.max(start)
    }
}

fn distance_to_segment(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let length2 = dx * dx + dy * dy;
    let t = if length2 > 0.0 {
        (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / length2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((p.0 - a.0 - t * dx).powi(2) + (p.1 - a.1 - t * dy).powi(2)).sqrt()
}

fn draw_segment(image: &mut Image, a: (f64, f64), b: (f64, f64), color: Color, width: f64) {
    let half = width / 2.0 + 1.0;
    let xs = image.span(a.0.min(b.0) - half, a.0.max(b.0) + half, image.width);
    let ys = image.span(a.1.min(b.1) - half, a.1.max(b.1) + half, image.height);
    for y in ys {
        for x in xs.clone() {
            let d = distance_to_segment((x as f64 + 0.5, y as f64 + 0.5), a, b);
            image.blend(x, y, color, width / 2.0 + 0.5 - d);
        }
    }
}

fn draw_text(
    image: &mut Image,
    x: f64,
    y: f64,
    text: &str,
    size: f64,
    color: Color,
    anchor: Anchor,
) {
    let scale = font::scale_for(size) as i64;
    let width = font::text_width(text, size);
    let left = match anchor {
        Anchor::Start => x,
        Anchor::Middle => x - width / 2.0,
        Anchor::End => x - width,
    }
    .round() as i64;
    let top = y.round() as i64 - font::HEIGHT as i64 * scale;
    for (k, c) in text.chars().enumerate() {
        let glyph = font::glyph(c);
        let origin = left + k as i64 * font::ADVANCE as i64 * scale;
        for (row, bits) in glyph.iter().enumerate() {
            for column in 0..5 {
                if bits & (0b10000 >> column) != 0 {
                    for dy in 0..scale {
                        for dx in 0..scale {
                            image.blend(
                                origin + column * scale + dx,
                                top + row as i64 * scale + dy,
                                color,
                                1.0,
                            );
                        }
                    }
                }
            }
        }
    }
}

/// Rasterises `canvas` into 8-bit RGB rows.
pub fn rasterize(canvas: &Canvas) -> Vec<u8> {
    let background = [
        canvas.background.r,
        canvas.background.g,
        canvas.background.b,
    ]
    .map(|v| v as f32 / 255.0);
    let mut image = Image {
        width: canvas.width as usize,
        height: canvas.height as usize,
        pixels: vec![background; canvas.width as usize * canvas.height as usize],
    };
    for shape in &canvas.shapes {
        match shape {
            Shape::Polyline {
                points,
                color,
                width,
            } => {
                for pair in points.windows(2) {
                    draw_segment(&mut image, pair[0], pair[1], *color, *width);
                }
            }
            Shape::Circle {
                center,
                radius,
                fill,
            } => {
                let xs = image.span(
                    center.0 - radius - 1.0,
                    center.0 + radius + 1.0,
                    image.width,
                );
                let ys = image.span(
                    center.1 - radius - 1.0,
                    center.1 + radius + 1.0,
                    image.height,
                );
                for y in ys {
                    for x in xs.clone() {
                        let d = ((x as f64 + 0.5 - center.0).powi(2)
                            + (y as f64 + 0.5 - center.1).powi(2))
                        .sqrt()
                            - radius;
                        image.blend(x, y, *fill, 0.5 - d);
                    }
                }
            }
            Shape::Rect {
                x,
                y,
                width,
                height,
                fill,
                stroke,
            } => {
                if let Some(fill) = fill {
                    for py in image.span(*y, y + height - 1.0, image.height) {
                        for px in image.span(*x, x + width - 1.0, image.width) {
                            image.blend(px, py, *fill, 1.0);
                        }
                    }
                }
                if let Some(stroke) = stroke {
                    let corners = [
                        (*x, *y),
                        (x + width, *y),
                        (x + width, y + height),
                        (*x, y + height),
                        (*x, *y),
                    ];
                    for pair in corners.windows(2) {
                        draw_segment(&mut image, pair[0], pair[1], *stroke, 1.0);
                    }
                }
            }
            Shape::Text {
                x,
                y,
                text,
                size,
                color,
                anchor,
            } => draw_text(&mut image, *x, *y, text, *size, *color, *anchor),
        }
    }
    image
        .pixels
        .iter()
        .flat_map(|p| p.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8))
        .collect()
}

/// The PNG file bytes for `canvas`.
pub fn render_png(canvas: &Canvas) -> Result<Vec<u8>, png::EncodingError> {
    let rgb = rasterize(canvas);
    let mut bytes = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut bytes, canvas.width, canvas.height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header()?;
        writer.write_image_data(&rgb)?;
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_land_where_they_are_drawn() {
        let mut canvas = Canvas::new(40, 30);
        canvas.line((5.0, 10.0), (35.0, 10.0), Color::BLACK, 2.0);
        canvas.circle((20.0, 22.0), 4.0, Color::rgb(255, 0, 0));
        let rgb = rasterize(&canvas);
        let at = |x: usize, y: usize| &rgb[(y * 40 + x) * 3..(y * 40 + x) * 3 + 3];
        assert_eq!(at(20, 9), &[0, 0, 0], "on the line");
        assert_eq!(at(20, 14), &[255, 255, 255], "off the line");
        assert_eq!(at(20, 22), &[255, 0, 0], "inside the disc");
        assert_eq!(at(2, 2), &[255, 255, 255]);
        let png = render_png(&canvas).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let decoder = png::Decoder::new(std::io::Cursor::new(png));
        let reader = decoder.read_info().unwrap();
        assert_eq!((reader.info().width, reader.info().height), (40, 30));
    }

    #[test]
    fn text_is_drawn_with_the_bitmap_font() {
        let mut canvas = Canvas::new(60, 20);
        canvas.text(2.0, 16.0, "1", 7.0, Color::BLACK, Anchor::Start);
        let rgb = rasterize(&canvas);
        let dark = |x: usize, y: usize| rgb[(y * 60 + x) * 3] < 128;
        // Glyph '1' at scale 1: its stem is column 2, rows 9..16.
        assert!(dark(4, 10) && dark(4, 15));
        assert!(!dark(2, 10));
        assert_eq!(font::text_width("ab", 14.0), 22.0);
    }
}
