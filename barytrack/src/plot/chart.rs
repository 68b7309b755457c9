//! Line charts with linear or logarithmic axes.

use crate::plot::canvas::{Anchor, Canvas, Color, SERIES_COLORS};

/// One named line.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    /// Draw a dot at each point as well as the line.
    pub markers: bool,
}

#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub log_x: bool,
    pub log_y: bool,
    pub series: Vec<Series>,
}

const WIDTH: u32 = 960;
const HEIGHT: u32 = 600;
const LEFT: f64 = 90.0;
const RIGHT: f64 = 170.0;
const TOP: f64 = 50.0;
const BOTTOM: f64 = 70.0;

/// A mapping from data values to pixels along one axis.
#[derive(Debug, Clone, Copy)]
struct Axis {
    low: f64,
    high: f64,
    log: bool,
    pixel_low: f64,
    pixel_high: f64,
}

impl Axis {
    fn value(&self, v: f64) -> f64 {
        if self.log {
            v.log10()
        } else {
            v
        }
    }

    fn pixel(&self, v: f64) -> f64 {
        let t = (self.value(v) - self.low) / (self.high - self.low);
        self.pixel_low + t * (self.pixel_high - self.pixel_low)
    }

    /// Tick values (data units) and their labels.
    fn ticks(&self) -> Vec<(f64, String)> {
        if self.log {
            let step = ((self.high - self.low) / 8.0).ceil().max(1.0) as i64;
            (self.low.ceil() as i64..=self.high.floor() as i64)
                .filter(|e| e.rem_euclid(step) == 0)
                .map(|e| (10f64.powi(e as i32), format!("1e{e}")))
                .collect()
        } else {
            let step = nice_step((self.high - self.low) / 6.0);
            let first = (self.low / step).ceil() as i64;
            let last = (self.high / step).floor() as i64;
            (first..=last)
                .map(|k| (k as f64 * step, format_tick(k as f64 * step, step)))
                .collect()
        }
    }
}

/// 1, 2 or 5 times a power of ten, at least `raw`.
pub fn nice_step(raw: f64) -> f64 {
    if !raw.is_finite() || raw <= 0.0 {
        return 1.0;
    }
    let power = 10f64.powf(raw.log10().floor());
    let fraction = raw / power;
    let nice = if fraction <= 1.0 {
        1.0
    } else if fraction <= 2.0 {
        2.0
    } else if fraction <= 5.0 {
        5.0
    } else {
        10.0
    };
    nice * power
}

fn format_tick(value: f64, step: f64) -> String {
    if value == 0.0 {
        return "0".into();
    }
    if step >= 1.0 && value.abs() < 1e7 {
        format!("{}", value.round())
    } else if value.abs() >= 1e-3 && value.abs() < 1e7 {
        let decimals = (-step.log10().floor()).max(0.0) as usize;
        format!("{value:.decimals$}")
    } else {
        format!("{value:.1e}")
    }
}

fn axis_range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        low = low.min(v);
        high = high.max(v);
    }
    if !low.is_finite() || !high.is_finite() {
        return (0.0, 1.0);
    }
    if log {
        let (low, high) = (low.floor(), high.ceil());
        if high > low {
            (low, high)
        } else {
            (low - 1.0, high + 1.0)
        }
    } else if high > low {
        let pad = 0.03 * (high - low);
        (low - pad, high + pad)
    } else {
        (low - 0.5 - low.abs() * 0.1, high + 0.5 + high.abs() * 0.1)
    }
}

/// Smallest positive value among the points' coordinate, for placing zeros
/// on a log axis.
fn smallest_positive(points: impl Iterator<Item = f64>) -> f64 {
    points
        .filter(|v| *v > 0.0 && v.is_finite())
        .fold(f64::INFINITY, f64::min)
}

impl LineChart {
    /// Values that cannot be shown on a log axis (zero or negative) are drawn
    /// at the smallest positive value of that axis; non-finite points are skipped.
    fn prepared_points(&self) -> Vec<Vec<(f64, f64)>> {
        let all = || self.series.iter().flat_map(|s| s.points.iter().copied());
        let floor_x = smallest_positive(all().map(|p| p.0));
        let floor_y = smallest_positive(all().map(|p| p.1));
        let fix = |v: f64, log: bool, floor: f64| {
            if log && v <= 0.0 {
                if floor.is_finite() {
                    floor
                } else {
                    1e-16
                }
            } else {
                v
            }
        };
        self.series
            .iter()
            .map(|s| {
                s.points
                    .iter()
                    .map(|&(x, y)| (fix(x, self.log_x, floor_x), fix(y, self.log_y, floor_y)))
                    .filter(|(x, y)| x.is_finite() && y.is_finite())
                    .collect()
            })
            .collect()
    }

    pub fn draw(&self) -> Canvas {
        let mut canvas = Canvas::new(WIDTH, HEIGHT);
        let points = self.prepared_points();
        let xs = points
            .iter()
            .flatten()
            .map(|p| if self.log_x { p.0.log10() } else { p.0 });
        let (x_low, x_high) = axis_range(xs, self.log_x);
        let ys = points
            .iter()
            .flatten()
            .map(|p| if self.log_y { p.1.log10() } else { p.1 });
        let (y_low, y_high) = axis_range(ys, self.log_y);
        let x_axis = Axis {
            low: x_low,
            high: x_high,
            log: self.log_x,
            pixel_low: LEFT,
            pixel_high: WIDTH as f64 - RIGHT,
        };
        let y_axis = Axis {
            low: y_low,
            high: y_high,
            log: self.log_y,
            pixel_low: HEIGHT as f64 - BOTTOM,
            pixel_high: TOP,
        };
        let (plot_left, plot_right) = (LEFT, WIDTH as f64 - RIGHT);
        let (plot_top, plot_bottom) = (TOP, HEIGHT as f64 - BOTTOM);
        for (value, label) in x_axis.ticks() {
            let x = x_axis.pixel(value);
            canvas.line((x, plot_top), (x, plot_bottom), Color::LIGHT_GREY, 1.0);
            canvas.text(
                x,
                plot_bottom + 20.0,
                label,
                10.0,
                Color::BLACK,
                Anchor::Middle,
            );
        }
        for (value, label) in y_axis.ticks() {
            let y = y_axis.pixel(value);
            canvas.line((plot_left, y), (plot_right, y), Color::LIGHT_GREY, 1.0);
            canvas.text(
                plot_left - 8.0,
                y + 5.0,
                label,
                10.0,
                Color::BLACK,
                Anchor::End,
            );
        }
        canvas.rect(
            plot_left,
            plot_top,
            plot_right - plot_left,
            plot_bottom - plot_top,
            None,
            Some(Color::BLACK),
        );
        for (k, (series, points)) in self.series.iter().zip(&points).enumerate() {
            let color = SERIES_COLORS[k % SERIES_COLORS.len()];
            let pixels: Vec<(f64, f64)> = points
                .iter()
                .map(|&(x, y)| (x_axis.pixel(x), y_axis.pixel(y)))
                .collect();
            if series.markers {
                for &p in &pixels {
                    canvas.circle(p, 3.5, color);
                }
            }
            canvas.polyline(pixels, color, 1.5);
            let legend_y = plot_top + 20.0 + 24.0 * k as f64;
            canvas.line(
                (plot_right + 15.0, legend_y - 5.0),
                (plot_right + 40.0, legend_y - 5.0),
                color,
                3.0,
            );
            canvas.text(
                plot_right + 48.0,
                legend_y,
                series.name.clone(),
                10.0,
                Color::BLACK,
                Anchor::Start,
            );
        }
        canvas.text(
            WIDTH as f64 / 2.0,
            30.0,
            self.title.clone(),
            14.0,
            Color::BLACK,
            Anchor::Middle,
        );
        canvas.text(
            (plot_left + plot_right) / 2.0,
            HEIGHT as f64 - 22.0,
            self.x_label.clone(),
            10.0,
            Color::BLACK,
            Anchor::Middle,
        );
        canvas.text(
            10.0,
            plot_top - 14.0,
            self.y_label.clone(),
            10.0,
            Color::BLACK,
            Anchor::Start,
        );
        canvas
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_steps_and_log_ticks() {
        let cases = [
            (0.13, 0.2),
            (3.0, 5.0),
            (7.0, 10.0),
            (1.0, 1.0),
            (0.0, 1.0),
            (240.0, 500.0),
        ];
        for (raw, expected) in cases {
            assert!(
                (nice_step(raw) - expected).abs() < 1e-12,
                "{raw} -> {}",
                nice_step(raw)
            );
        }
        let axis = Axis {
            low: -6.0,
            high: -2.0,
            log: true,
            pixel_low: 0.0,
            pixel_high: 100.0,
        };
        let labels: Vec<String> = axis.ticks().into_iter().map(|t| t.1).collect();
        assert_eq!(labels, ["1e-6", "1e-5", "1e-4", "1e-3", "1e-2"]);
        assert!((axis.pixel(1e-4) - 50.0).abs() < 1e-9);
    }

    #[test]
    fn zeros_on_a_log_axis_are_kept_finite() {
        let chart = LineChart {
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            log_x: false,
            log_y: true,
            series: vec![Series {
                name: "a".into(),
                points: vec![(0.0, 0.0), (1.0, 1e-3), (2.0, 1e-1)],
                markers: false,
            }],
        };
        let canvas = chart.draw();
        let line = canvas
            .shapes
            .iter()
            .find_map(|s| match s {
                crate::plot::canvas::Shape::Polyline { points, width, .. } if *width == 1.5 => {
                    Some(points.clone())
                }
                _ => None,
            })
            .unwrap();
        assert_eq!(line.len(), 3);
        assert!(line.iter().all(|p| p.0.is_finite() && p.1.is_finite()));
        assert_eq!(
            line[0].1, line[1].1,
            "zero drawn at the smallest positive value"
        );
    }
}
