//! The sampling domain of a ghost and zone: the rectangle of the entrance plane whose rays
//! reach the sensor along that ghost (inside every aperture, and on the sensor within its
//! margin). Probe densely over the front clear aperture, bound the
//! valid rays, pad by one probe step, and mirror in x (the lens is symmetric about the y–z
//! plane at azimuth 0, so the domain is too, which keeps x outputs odd in x_p).

use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::PreparedPath;
use flarefit_schemas::coefficient_table::SamplingDomain;

use super::sample_classification::{classify_trace, is_valid_class};

/// What the probe found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProbedDomain {
    /// The rectangle to sample.
    pub domain: SamplingDomain,
    /// Probe rays that reached the sensor, over all probe rays.
    pub valid_probe_fraction: f64,
}

/// Probes `probe_grid` × `probe_grid` rays of a beam at `theta_rad` over the square
/// [−half, half]² (half = front semi-aperture) on the entrance plane, through every path of
/// `paths` (one per wavelength), and bounds the rays valid on any of them.
pub fn probe_sampling_domain(
    paths: &[PreparedPath],
    theta_rad: f64,
    entrance_z_mm: f64,
    front_semi_aperture_mm: f64,
    sensor_half_mm: [f64; 2],
    probe_grid: usize,
) -> ProbedDomain {
    let n = probe_grid.max(2);
    let half = front_semi_aperture_mm;
    let step = 2.0 * half / (n - 1) as f64;
    let coordinate = |i: usize| -half + step * i as f64;
    let (mut x_extent, mut y_low, mut y_high) = (0.0f64, f64::INFINITY, f64::NEG_INFINITY);
    let mut valid = 0usize;
    for row in 0..n {
        for column in 0..n {
            let (x, y) = (coordinate(column), coordinate(row));
            let reaches = paths.iter().any(|path| {
                is_valid_class(classify_trace(
                    &path.trace(beam_ray(theta_rad, entrance_z_mm, x, y)),
                    sensor_half_mm,
                ))
            });
            if reaches {
                valid += 1;
                x_extent = x_extent.max(x.abs());
                y_low = y_low.min(y);
                y_high = y_high.max(y);
            }
        }
    }
    let domain = if valid == 0 {
        SamplingDomain {
            x_min_mm: -half as f32,
            x_max_mm: half as f32,
            y_min_mm: -half as f32,
            y_max_mm: half as f32,
        }
    } else {
        let x = (x_extent + step).min(half);
        let (y0, y1) = ((y_low - step).max(-half), (y_high + step).min(half));
        SamplingDomain {
            x_min_mm: -x as f32,
            x_max_mm: x as f32,
            y_min_mm: y0 as f32,
            y_max_mm: y1 as f32,
        }
    };
    ProbedDomain {
        domain,
        valid_probe_fraction: valid as f64 / (n * n) as f64,
    }
}
