//! A small SVG chart writer for the validation plots: axes with ticks, optional log y,
//! polylines, labelled markers and vertical reference lines. Coordinates are data units.

use std::fmt::Write;

/// One series of a chart.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Points (x, y), data units; non-finite points (and y ≤ 0 on a log axis) are skipped.
    pub points: Vec<(f64, f64)>,
    /// Join the points with a line.
    pub line: bool,
    /// Draw a marker at each point.
    pub markers: bool,
    /// Text next to each marker (empty for none), same length as `points` or empty.
    pub labels: Vec<String>,
}

/// A chart.
#[derive(Debug, Clone, Default)]
pub struct Chart {
    /// Title above the plot.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// The series.
    pub series: Vec<Series>,
    /// Vertical dashed lines (x, label).
    pub vertical_lines: Vec<(f64, String)>,
}

const WIDTH: f64 = 760.0;
const HEIGHT: f64 = 460.0;
const LEFT: f64 = 80.0;
const RIGHT: f64 = 200.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 60.0;
const COLOURS: [&str; 10] = [
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf",
];

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Maps data values to a [0, 1] fraction of an axis.
struct Axis {
    low: f64,
    high: f64,
    log: bool,
}

impl Axis {
    fn new(values: impl Iterator<Item = f64>, log: bool) -> Axis {
        let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
            let v = if log { v.log10() } else { v };
            low = low.min(v);
            high = high.max(v);
        }
        if !low.is_finite() {
            (low, high) = (0.0, 1.0);
        }
        if high - low < 1e-12 {
            let pad = if log { 0.5 } else { low.abs().max(1.0) * 0.1 };
            (low, high) = (low - pad, high + pad);
        }
        if log {
            (low, high) = (low.floor(), high.ceil());
        } else {
            let pad = 0.05 * (high - low);
            (low, high) = (low - pad, high + pad);
        }
        Axis { low, high, log }
    }

    fn fraction(&self, v: f64) -> Option<f64> {
        if !v.is_finite() || (self.log && v <= 0.0) {
            return None;
        }
        let v = if self.log { v.log10() } else { v };
        Some((v - self.low) / (self.high - self.low))
    }

    fn ticks(&self) -> Vec<(f64, String)> {
        if self.log {
            return (self.low as i32..=self.high as i32)
                .map(|e| (10f64.powi(e), format!("1e{e}")))
                .collect();
        }
        let step = nice_step((self.high - self.low) / 6.0);
        let first = (self.low / step).ceil() as i64;
        let last = (self.high / step).floor() as i64;
        (first..=last)
            .map(|i| {
                let v = i as f64 * step;
                (v, format!("{}", (v * 1e6).round() / 1e6))
            })
            .collect()
    }
}

fn nice_step(raw: f64) -> f64 {
    let magnitude = 10f64.powf(raw.log10().floor());
    let fraction = raw / magnitude;
    magnitude
        * if fraction < 1.5 {
            1.0
        } else if fraction < 3.5 {
            2.0
        } else if fraction < 7.5 {
            5.0
        } else {
            10.0
        }
}

impl Chart {
    /// The SVG document.
    pub fn to_svg(&self) -> String {
        let points = || self.series.iter().flat_map(|s| s.points.iter());
        let x_axis = Axis::new(
            points()
                .map(|p| p.0)
                .chain(self.vertical_lines.iter().map(|l| l.0)),
            self.log_x,
        );
        let y_axis = Axis::new(points().map(|p| p.1), self.log_y);
        let plot_w = WIDTH - LEFT - RIGHT;
        let plot_h = HEIGHT - TOP - BOTTOM;
        let px = |x: f64| x_axis.fraction(x).map(|f| LEFT + f * plot_w);
        let py = |y: f64| y_axis.fraction(y).map(|f| TOP + (1.0 - f) * plot_h);
        let mut svg = String::new();
        let _ = writeln!(
            svg,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" font-family="sans-serif" font-size="12">"#
        );
        let _ = writeln!(svg, r#"<rect width="100%" height="100%" fill="white"/>"#);
        let _ = writeln!(
            svg,
            r#"<text x="{}" y="22" font-size="15" text-anchor="middle">{}</text>"#,
            LEFT + plot_w / 2.0,
            escape(&self.title)
        );
        let _ = writeln!(
            svg,
            r#"<rect x="{LEFT}" y="{TOP}" width="{plot_w}" height="{plot_h}" fill="none" stroke="black"/>"#
        );
        for (value, label) in x_axis.ticks() {
            if let Some(x) = px(value) {
                let _ = writeln!(
                    svg,
                    r##"<line x1="{x:.1}" y1="{TOP}" x2="{x:.1}" y2="{:.1}" stroke="#ddd"/><text x="{x:.1}" y="{:.1}" text-anchor="middle">{label}</text>"##,
                    TOP + plot_h,
                    TOP + plot_h + 16.0
                );
            }
        }
        for (value, label) in y_axis.ticks() {
            if let Some(y) = py(value) {
                let _ = writeln!(
                    svg,
                    r##"<line x1="{LEFT}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#ddd"/><text x="{:.1}" y="{:.1}" text-anchor="end">{label}</text>"##,
                    LEFT + plot_w,
                    LEFT - 6.0,
                    y + 4.0
                );
            }
        }
        let _ = writeln!(
            svg,
            r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
            LEFT + plot_w / 2.0,
            HEIGHT - 18.0,
            escape(&self.x_label)
        );
        let _ = writeln!(
            svg,
            r#"<text x="18" y="{}" text-anchor="middle" transform="rotate(-90 18 {})">{}</text>"#,
            TOP + plot_h / 2.0,
            TOP + plot_h / 2.0,
            escape(&self.y_label)
        );
        for (x, label) in &self.vertical_lines {
            if let Some(x) = px(*x) {
                let _ = writeln!(
                    svg,
                    r#"<line x1="{x:.1}" y1="{TOP}" x2="{x:.1}" y2="{:.1}" stroke="black" stroke-dasharray="6 4"/><text x="{:.1}" y="{:.1}">{}</text>"#,
                    TOP + plot_h,
                    x + 4.0,
                    TOP + 14.0,
                    escape(label)
                );
            }
        }
        for (index, series) in self.series.iter().enumerate() {
            let colour = COLOURS[index % COLOURS.len()];
            let mapped: Vec<(usize, f64, f64)> = series
                .points
                .iter()
                .enumerate()
                .filter_map(|(i, &(x, y))| Some((i, px(x)?, py(y)?)))
                .collect();
            if series.line && mapped.len() > 1 {
                let path: Vec<String> = mapped
                    .iter()
                    .map(|(_, x, y)| format!("{x:.1},{y:.1}"))
                    .collect();
                let _ = writeln!(
                    svg,
                    r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="1.5"/>"#,
                    path.join(" ")
                );
            }
            for (i, x, y) in &mapped {
                if series.markers {
                    let _ = writeln!(
                        svg,
                        r#"<circle cx="{x:.1}" cy="{y:.1}" r="3.5" fill="{colour}"/>"#
                    );
                }
                if let Some(label) = series.labels.get(*i).filter(|l| !l.is_empty()) {
                    let _ = writeln!(
                        svg,
                        r#"<text x="{:.1}" y="{:.1}" font-size="10" fill="{colour}">{}</text>"#,
                        x + 5.0,
                        y - 5.0,
                        escape(label)
                    );
                }
            }
            let legend_y = TOP + 14.0 + 16.0 * index as f64;
            let _ = writeln!(
                svg,
                r#"<rect x="{:.1}" y="{:.1}" width="12" height="4" fill="{colour}"/><text x="{:.1}" y="{:.1}">{}</text>"#,
                LEFT + plot_w + 12.0,
                legend_y - 4.0,
                LEFT + plot_w + 30.0,
                legend_y,
                escape(&series.name)
            );
        }
        svg.push_str("</svg>\n");
        svg
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn charts_place_points_inside_the_plot_and_skip_bad_ones() {
        let chart = Chart {
            title: "a < b".into(),
            log_y: true,
            series: vec![Series {
                name: "ghost".into(),
                points: vec![(0.0, 1.0), (1.0, 10.0), (2.0, 0.0), (3.0, f64::NAN)],
                line: true,
                markers: true,
                labels: vec![],
            }],
            ..Chart::default()
        };
        let svg = chart.to_svg();
        assert!(svg.starts_with("<svg") && svg.ends_with("</svg>\n"));
        assert!(svg.contains("a &lt; b"));
        assert_eq!(svg.matches("<circle").count(), 2);
        assert!(!svg.contains("NaN") && !svg.contains("inf"));
    }
}
