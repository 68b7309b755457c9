//! A static 3D picture of a track: the bounding box of the motion, the path
//! coloured from start (blue) to end (orange), optionally the true path, and
//! the located foods, in an oblique orthographic projection.

use crate::geometry::Vec3;
use crate::plot::canvas::{Anchor, Canvas, Color};

#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryPicture {
    pub title: String,
    pub path: Vec<Vec3>,
    pub truth_path: Option<Vec<Vec3>>,
    pub foods: Vec<Vec3>,
}

const WIDTH: u32 = 1000;
const HEIGHT: u32 = 800;
const AZIMUTH_DEGREES: f64 = -55.0;
const ELEVATION_DEGREES: f64 = 25.0;
/// Paths longer than this are thinned for drawing.
const MAX_DRAWN_POINTS: usize = 20_000;

/// Screen axes of the projection: right and up vectors in world coordinates.
fn view_axes() -> (Vec3, Vec3) {
    let (az, el) = (AZIMUTH_DEGREES.to_radians(), ELEVATION_DEGREES.to_radians());
    let right = Vec3::new(-az.sin(), az.cos(), 0.0);
    let toward_viewer = Vec3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin());
    let up = toward_viewer.cross(&right);
    (right, up)
}

fn thin(points: &[Vec3]) -> Vec<Vec3> {
    let step = points.len().div_ceil(MAX_DRAWN_POINTS).max(1);
    let mut out: Vec<Vec3> = points.iter().step_by(step).copied().collect();
    if let Some(last) = points.last() {
        if out.last() != Some(last) {
            out.push(*last);
        }
    }
    out
}

fn mix(a: Color, b: Color, t: f64) -> Color {
    let m = |x: u8, y: u8| (x as f64 + (y as f64 - x as f64) * t).round() as u8;
    Color::rgb(m(a.r, b.r), m(a.g, b.g), m(a.b, b.b))
}

impl TrajectoryPicture {
    /// Lower and upper corners of everything drawn.
    pub fn bounds(&self) -> (Vec3, Vec3) {
        let mut low = Vec3::repeat(f64::INFINITY);
        let mut high = Vec3::repeat(f64::NEG_INFINITY);
        let truth = self.truth_path.iter().flatten();
        for p in self.path.iter().chain(truth).chain(&self.foods) {
            low = low.inf(p);
            high = high.sup(p);
        }
        if !low.x.is_finite() {
            return (Vec3::zeros(), Vec3::repeat(1.0));
        }
        (low, high)
    }

    pub fn draw(&self) -> Canvas {
        let mut canvas = Canvas::new(WIDTH, HEIGHT);
        let (low, high) = self.bounds();
        let (right, up) = view_axes();
        let corners: Vec<Vec3> = (0..8)
            .map(|k| {
                Vec3::new(
                    if k & 1 == 0 { low.x } else { high.x },
                    if k & 2 == 0 { low.y } else { high.y },
                    if k & 4 == 0 { low.z } else { high.z },
                )
            })
            .collect();
        let raw = |p: &Vec3| (p.dot(&right), -p.dot(&up));
        let (mut min_u, mut max_u, mut min_v, mut max_v) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for c in &corners {
            let (u, v) = raw(c);
            min_u = min_u.min(u);
            max_u = max_u.max(u);
            min_v = min_v.min(v);
            max_v = max_v.max(v);
        }
        let margin = 80.0;
        let scale = ((WIDTH as f64 - 2.0 * margin) / (max_u - min_u).max(1e-12))
            .min((HEIGHT as f64 - 2.0 * margin - 40.0) / (max_v - min_v).max(1e-12));
        let offset_u = (WIDTH as f64 - scale * (max_u - min_u)) / 2.0;
        let offset_v = 40.0 + (HEIGHT as f64 - 40.0 - scale * (max_v - min_v)) / 2.0;
        let project = |p: &Vec3| {
            let (u, v) = raw(p);
            (
                offset_u + scale * (u - min_u),
                offset_v + scale * (v - min_v),
            )
        };
        for a in 0..8usize {
            for bit in [1usize, 2, 4] {
                let b = a | bit;
                if b != a {
                    canvas.line(project(&corners[a]), project(&corners[b]), Color::GREY, 1.0);
                }
            }
        }
        let labels = [
            (
                corners[0],
                corners[1],
                format!("X {:.3} .. {:.3}", low.x, high.x),
            ),
            (
                corners[0],
                corners[2],
                format!("Y {:.3} .. {:.3}", low.y, high.y),
            ),
            (
                corners[0],
                corners[4],
                format!("Z {:.3} .. {:.3}", low.z, high.z),
            ),
        ];
        let centre = project(&((low + high) / 2.0));
        for (a, b, text) in labels {
            let (p, q) = (project(&a), project(&b));
            let middle = ((p.0 + q.0) / 2.0, (p.1 + q.1) / 2.0);
            let away = (middle.0 - centre.0, middle.1 - centre.1);
            let length = (away.0 * away.0 + away.1 * away.1).sqrt().max(1e-9);
            let anchor = if away.0 < 0.0 {
                Anchor::End
            } else {
                Anchor::Start
            };
            let at = (
                middle.0 + 20.0 * away.0 / length,
                middle.1 + 20.0 * away.1 / length + 4.0,
            );
            canvas.text(at.0, at.1, text, 9.0, Color::rgb(90, 90, 90), anchor);
        }
        for food in &self.foods {
            canvas.circle(project(food), 2.5, Color::rgb(0, 158, 115).with_alpha(170));
        }
        if let Some(truth) = &self.truth_path {
            let points: Vec<(f64, f64)> = thin(truth).iter().map(project).collect();
            canvas.polyline(points, Color::rgb(120, 120, 120), 4.0);
        }
        let path = thin(&self.path);
        let chunks = 64usize;
        let per_chunk = path.len().div_ceil(chunks).max(1);
        let (start_color, end_color) = (Color::rgb(0, 114, 178), Color::rgb(213, 94, 0));
        let mut k = 0;
        while k + 1 < path.len() {
            let end = (k + per_chunk).min(path.len() - 1);
            let t = k as f64 / (path.len() - 1).max(1) as f64;
            let points: Vec<(f64, f64)> = path[k..=end].iter().map(project).collect();
            canvas.polyline(points, mix(start_color, end_color, t), 2.0);
            k = end;
        }
        if let (Some(first), Some(last)) = (self.path.first(), self.path.last()) {
            canvas.circle(project(first), 6.0, start_color);
            canvas.circle(project(last), 6.0, end_color);
        }
        canvas.text(
            WIDTH as f64 / 2.0,
            30.0,
            self.title.clone(),
            14.0,
            Color::BLACK,
            Anchor::Middle,
        );
        let legend = [
            (start_color, "START"),
            (end_color, "END"),
            (Color::rgb(0, 158, 115), "FOODS"),
            (Color::rgb(120, 120, 120), "TRUE PATH"),
        ];
        for (k, (color, name)) in legend.iter().enumerate() {
            if k == 3 && self.truth_path.is_none() {
                continue;
            }
            let y = HEIGHT as f64 - 30.0;
            let x = 30.0 + 150.0 * k as f64;
            canvas.circle((x, y - 4.0), 5.0, *color);
            canvas.text(x + 12.0, y, *name, 9.0, Color::BLACK, Anchor::Start);
        }
        canvas
    }
}
