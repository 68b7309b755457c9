//! SVG output of a canvas.

use std::fmt::Write;

use crate::plot::canvas::{Anchor, Canvas, Color, Shape};

fn paint(c: Color) -> String {
    if c.a == 255 {
        format!("rgb({},{},{})", c.r, c.g, c.b)
    } else {
        format!("rgba({},{},{},{:.3})", c.r, c.g, c.b, c.a as f64 / 255.0)
    }
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The SVG document for `canvas`.
pub fn render(canvas: &Canvas) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}">"#,
        w = canvas.width,
        h = canvas.height
    );
    let _ = writeln!(
        out,
        r#"<rect width="100%" height="100%" fill="{}"/>"#,
        paint(canvas.background)
    );
    for shape in &canvas.shapes {
        match shape {
            Shape::Polyline {
                points,
                color,
                width,
            } => {
                let _ = write!(
                    out,
                    r#"<polyline fill="none" stroke="{}" stroke-width="{width:.2}" stroke-linejoin="round" points=""#,
                    paint(*color)
                );
                for (x, y) in points {
                    let _ = write!(out, "{x:.2},{y:.2} ");
                }
                out.push_str("\"/>\n");
            }
            Shape::Circle {
                center,
                radius,
                fill,
            } => {
                let _ = writeln!(
                    out,
                    r#"<circle cx="{:.2}" cy="{:.2}" r="{radius:.2}" fill="{}"/>"#,
                    center.0,
                    center.1,
                    paint(*fill)
                );
            }
            Shape::Rect {
                x,
                y,
                width,
                height,
                fill,
                stroke,
            } => {
                let fill = fill.map(paint).unwrap_or_else(|| "none".into());
                let stroke = stroke.map(paint).unwrap_or_else(|| "none".into());
                let _ = writeln!(
                    out,
                    r#"<rect x="{x:.2}" y="{y:.2}" width="{width:.2}" height="{height:.2}" fill="{fill}" stroke="{stroke}"/>"#
                );
            }
            Shape::Text {
                x,
                y,
                text,
                size,
                color,
                anchor,
            } => {
                let anchor = match anchor {
                    Anchor::Start => "start",
                    Anchor::Middle => "middle",
                    Anchor::End => "end",
                };
                let _ = writeln!(
                    out,
                    r#"<text x="{x:.2}" y="{y:.2}" font-family="sans-serif" font-size="{:.1}" fill="{}" text-anchor="{anchor}">{}</text>"#,
                    size * 1.4,
                    paint(*color),
                    escape(text)
                );
            }
        }
    }
    out.push_str("</svg>\n");
    out
}
