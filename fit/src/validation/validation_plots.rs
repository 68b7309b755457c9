//! The plots of `flarefit validate`: sensor error against held-out angle per ghost, error
//! against run time with the Pareto front, and the traced and polynomial images side by
//! side.

use flarefit_runtime::HdrImage;

use super::image_comparison::RenderedPair;
use super::svg_chart::{Chart, Series};
use super::validation_report::ValidationReport;

/// Sensor p99 error (px) against held-out angle, one line per ghost (the brightest 10),
/// with the zone centres as dashed lines when there are few of them.
pub fn error_against_angle_svg(report: &ValidationReport) -> String {
    let series = report
        .ghosts
        .iter()
        .take(10)
        .map(|g| Series {
            name: format!("({},{})", g.error.ghost.0, g.error.ghost.1),
            points: g
                .error
                .per_angle
                .iter()
                .filter(|(_, s)| s.samples > 0)
                .map(|(a, s)| (*a, s.p99))
                .collect(),
            line: true,
            markers: true,
            labels: Vec::new(),
        })
        .collect();
    let vertical_lines = if report.zone_angles_deg.len() <= 12 {
        report
            .zone_angles_deg
            .iter()
            .map(|&a| (a, String::new()))
            .collect()
    } else {
        Vec::new()
    };
    Chart {
        title: format!(
            "{}: held-out sensor error (p99) per ghost, {}×{} px",
            report.lens, report.resolution[0], report.resolution[1]
        ),
        x_label: "incidence angle, degrees (dashed: zone centres)".into(),
        y_label: "sensor error p99, pixels".into(),
        log_y: true,
        log_x: false,
        series,
        vertical_lines,
    }
    .to_svg()
}

/// Sensor RMSE (px) against CPU f32 ns/ray of every sweep point, the Pareto front joined,
/// the exact tracer's ns/ray as a dashed line.
pub fn error_against_run_time_svg(report: &ValidationReport) -> String {
    let label = |p: &super::term_zone_sweep::SweepPoint| match p.kind {
        super::term_zone_sweep::SweepKind::Terms => format!("≤{} terms", p.max_terms),
        super::term_zone_sweep::SweepKind::Zones => format!("{} zones", p.zone_count),
    };
    let all = Series {
        name: "refits".into(),
        points: report
            .sweeps
            .iter()
            .map(|p| (p.timing.cpu_f32_ns, p.sensor_px_rmse))
            .collect(),
        line: false,
        markers: true,
        labels: report.sweeps.iter().map(label).collect(),
    };
    let mut front: Vec<(f64, f64)> = report
        .sweeps
        .iter()
        .filter(|p| p.on_pareto_front)
        .map(|p| (p.timing.cpu_f32_ns, p.sensor_px_rmse))
        .collect();
    front.sort_by(|a, b| a.0.total_cmp(&b.0));
    let tracer = report
        .sweeps
        .iter()
        .map(|p| p.timing.tracer_ns)
        .sum::<f64>()
        / report.sweeps.len().max(1) as f64;
    Chart {
        title: format!(
            "{}: error against run time (CPU f32, 1 thread)",
            report.lens
        ),
        x_label: "polynomial evaluation, ns per ray".into(),
        y_label: "held-out sensor RMSE, pixels".into(),
        log_y: true,
        log_x: true,
        series: vec![
            all,
            Series {
                name: "Pareto front".into(),
                points: front,
                line: true,
                markers: false,
                labels: Vec::new(),
            },
        ],
        vertical_lines: vec![(tracer, format!("exact tracer {tracer:.0} ns/ray"))],
    }
    .to_svg()
}

/// One row per angle: traced | polynomial | 4 × |difference|, linear values (tone map with
/// one exposure for the whole picture).
pub fn side_by_side(pairs: &[RenderedPair]) -> HdrImage {
    let Some(first) = pairs.first() else {
        return HdrImage::black(1, 1);
    };
    let (w, h) = (first.traced.width, first.traced.height);
    let gap = 4;
    let mut sheet = HdrImage::black(3 * w + 2 * gap, pairs.len() as u32 * (h + gap) - gap);
    for (row, pair) in pairs.iter().enumerate() {
        let y0 = row as u32 * (h + gap);
        for y in 0..h {
            for x in 0..w {
                let t = pair.traced.pixel(x, y);
                let p = pair.polynomial.pixel(x, y);
                let d: [f32; 4] = std::array::from_fn(|c| 4.0 * (p[c] - t[c]).abs());
                for (panel, value) in [t, p, d].into_iter().enumerate() {
                    let column = panel as u32 * (w + gap) + x;
                    sheet.pixels[((y0 + y) * sheet.width + column) as usize] = value;
                }
            }
        }
    }
    sheet
}
