//! The coarse grid of the sampling-domain probe, traced with the packet tracer: which rays
//! of an n × n grid of a beam reach the sensor along one path. The packet tracer gives the
//! scalar tracer's results bit for bit, so the probe finds the same cells.

use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::{trace_packets, PreparedPath, Ray};

use super::sample_classification::{classify_trace, is_valid_class};

/// Validity of the rays of a beam at `theta_rad` entering the plane z = `entrance_z_mm` at
/// (`x_mm(column)`, `y_mm(row)`) for every row and column below `n`, row-major.
pub fn valid_probe_cells(
    path: &PreparedPath,
    theta_rad: f64,
    entrance_z_mm: f64,
    sensor_half_mm: [f64; 2],
    n: usize,
    x_mm: impl Fn(usize) -> f64,
    y_mm: impl Fn(usize) -> f64,
) -> Vec<bool> {
    let rays: Vec<Ray> = (0..n * n)
        .map(|index| beam_ray(theta_rad, entrance_z_mm, x_mm(index % n), y_mm(index / n)))
        .collect();
    trace_packets(path, &rays)
        .iter()
        .map(|trace| is_valid_class(classify_trace(trace, sensor_half_mm)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::training::GhostTracer;
    use flarefit_lenses::library::load_library_lens;
    use flarefit_lenses::{Ghost, OpticalSystem};

    /// Every cell equals the scalar tracer's verdict, on a grid where some rays are valid and
    /// some are not.
    #[test]
    fn cells_match_the_scalar_tracer() {
        let file = load_library_lens("heliar-tronnier").unwrap();
        let system = OpticalSystem::from_lens_file(&file, None).unwrap();
        let tracer = GhostTracer::new(&system, Ghost { a: 3, b: 2 }, &[550.0]);
        let half = tracer.front_semi_aperture_mm;
        let n = 31;
        let coordinate = |i: usize| -half + 2.0 * half * i as f64 / (n - 1) as f64;
        let theta = 14f64.to_radians();
        let path = &tracer.paths[0];
        let cells = valid_probe_cells(
            path,
            theta,
            tracer.entrance_z_mm,
            tracer.sensor_half_mm,
            n,
            coordinate,
            coordinate,
        );
        let mut valid = 0;
        for row in 0..n {
            for column in 0..n {
                let ray = beam_ray(
                    theta,
                    tracer.entrance_z_mm,
                    coordinate(column),
                    coordinate(row),
                );
                let expected =
                    is_valid_class(classify_trace(&path.trace(ray), tracer.sensor_half_mm));
                assert_eq!(
                    cells[row * n + column],
                    expected,
                    "row {row} column {column}"
                );
                valid += usize::from(expected);
            }
        }
        assert!(valid > 0 && valid < n * n, "{valid} of {} valid", n * n);
    }
}
