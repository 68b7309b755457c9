//! The sampling domain of a ghost and zone: the rectangle of the entrance plane whose rays
//! reach the sensor along that ghost (inside every aperture, and on the sensor within its
//! margin), at any of the fitted wavelengths.
//!
//! A coarse probe over the front clear aperture finds the valid region; each of its four
//! extremes is then refined by bisection along the probe lines that can hold it, and the
//! refined box is padded by a share of its own size and mirrored in x (the lens is
//! symmetric about the y–z plane at azimuth 0, so the domain is too, which keeps x outputs
//! odd in x_p).
//!
//! Why refine: each zone's polynomials live in that zone's normalized coordinates, and the
//! runtime blends the coefficients and the domains of neighbouring zones. A box snapped to
//! the probe grid jumps by whole probe steps as θ changes (heliar's (4,0) ghost: its height
//! halved between two zones 0.25° apart), and a blend of two zones whose normalizations
//! differ that much is a function neither zone fitted (167 px off halfway between them).
//! The refined extremes follow the valid region's edges, which move continuously with θ, so
//! neighbouring domains differ by about what the ghost itself moves.

use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::PreparedPath;
use flarefit_schemas::coefficient_table::SamplingDomain;

use super::probe_grid::valid_probe_cells;
use super::sample_classification::{classify_trace, is_valid_class};

/// Bisection steps per refined edge: the edge is known to a probe step / 2¹⁴.
const BISECTION_STEPS: usize = 14;

/// Padding on every side of the refined box, as a share of the box's size along that axis:
/// room for the valid region at angles between zone centres (whose edges bow away from the
/// straight blend of the two zones' edges), and for the smooth exterior samples that hold
/// the polynomial's shape just past the edge.
pub const DOMAIN_PADDING_SHARE: f64 = 0.04;

/// The smallest half size of a domain along either axis, as a share of the front
/// semi-aperture (a sliver of a ghost still gets a rectangle that normalizes sanely).
const MIN_HALF_SIZE_SHARE: f64 = 1e-3;

/// Probe lines whose extreme valid sample lies within this many probe steps of the
/// region's extreme are refined (the true extreme lies within one step of the probe's).
const CANDIDATE_LINES_WITHIN_STEPS: usize = 1;

/// What the probe found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProbedDomain {
    /// The rectangle to sample.
    pub domain: SamplingDomain,
    /// Probe rays that reached the sensor (at the middle wavelength), over all probe rays.
    pub valid_probe_fraction: f64,
}

/// Validity of rays of one beam on the entrance plane, at any of a ghost's wavelengths.
struct BeamValidity<'a> {
    paths: &'a [PreparedPath],
    theta_rad: f64,
    entrance_z_mm: f64,
    sensor_half_mm: [f64; 2],
}

impl BeamValidity<'_> {
    /// The ray entering at (`x`, `y`) mm reaches the sensor along `path`.
    fn valid_on(&self, path: &PreparedPath, x: f64, y: f64) -> bool {
        is_valid_class(classify_trace(
            &path.trace(beam_ray(self.theta_rad, self.entrance_z_mm, x, y)),
            self.sensor_half_mm,
        ))
    }

    /// The ray entering at (`x`, `y`) mm reaches the sensor at some wavelength.
    fn valid_any(&self, x: f64, y: f64) -> bool {
        self.paths.iter().any(|path| self.valid_on(path, x, y))
    }

    /// The farthest valid point of the line through the valid point `start` in direction
    /// `direction` (a unit axis vector), within `limit` (the coordinate along the axis where
    /// the front aperture ends): walks outward a probe step at a time until a ray fails,
    /// then bisects between the last valid and the first invalid point. Returns the
    /// coordinate along the axis.
    fn farthest_valid(
        &self,
        start: [f64; 2],
        axis: usize,
        sign: f64,
        step: f64,
        limit: f64,
    ) -> f64 {
        let point = |t: f64| {
            let mut p = start;
            p[axis] = t;
            p
        };
        let beyond = |t: f64| sign * (t - limit) >= 0.0;
        let mut valid = start[axis];
        let mut invalid = None;
        for _ in 0..=CANDIDATE_LINES_WITHIN_STEPS + 1 {
            let next = valid + sign * step;
            if beyond(next) {
                let edge = point(limit);
                if self.valid_any(edge[0], edge[1]) {
                    return limit;
                }
                invalid = Some(limit);
                break;
            }
            let p = point(next);
            if self.valid_any(p[0], p[1]) {
                valid = next;
            } else {
                invalid = Some(next);
                break;
            }
        }
        let Some(mut invalid) = invalid else {
            return valid;
        };
        for _ in 0..BISECTION_STEPS {
            let middle = 0.5 * (valid + invalid);
            let p = point(middle);
            if self.valid_any(p[0], p[1]) {
                valid = middle;
            } else {
                invalid = middle;
            }
        }
        valid
    }
}

/// Probes `probe_grid` × `probe_grid` rays of a beam at `theta_rad` on the entrance plane
/// through the middle path of `paths`, over x ∈ [−half, half] and y ∈ [−half − m, half]
/// (half = front semi-aperture; m = `front_depth_mm` · tan θ, since a ray tilted towards +y
/// entering below the aperture climbs into it before it meets a deep first surface), or over
/// `window` (a neighbouring zone's domain, grown, when the full probe's spacing is too
/// coarse to catch a sliver of a ghost), refines the valid region's extremes against every path of `paths`
/// (one per wavelength), and pads the box by [`DOMAIN_PADDING_SHARE`].
pub fn probe_sampling_domain(
    paths: &[PreparedPath],
    theta_rad: f64,
    entrance_z_mm: f64,
    front_semi_aperture_mm: f64,
    front_depth_mm: f64,
    sensor_half_mm: [f64; 2],
    probe_grid: usize,
    window: Option<SamplingDomain>,
) -> ProbedDomain {
    let n = probe_grid.max(2);
    let half = front_semi_aperture_mm;
    let bottom = -half - front_depth_mm * theta_rad.tan().max(0.0);
    // The coarse probe covers the window (symmetric in x) inside the reachable rectangle;
    // refinement may leave the window, never the reachable rectangle.
    let (probe_x, probe_y0, probe_y1) = match window {
        Some(w) => {
            let x = (w.x_max_mm as f64)
                .abs()
                .max((w.x_min_mm as f64).abs())
                .min(half);
            let y0 = (w.y_min_mm as f64).clamp(bottom, half);
            let y1 = (w.y_max_mm as f64).clamp(bottom, half);
            if x > 0.0 && y1 > y0 {
                (x, y0, y1)
            } else {
                (half, bottom, half)
            }
        }
        None => (half, bottom, half),
    };
    let step = 2.0 * probe_x / (n - 1) as f64;
    let y_step = (probe_y1 - probe_y0) / (n - 1) as f64;
    let coordinate = |i: usize| -probe_x + step * i as f64;
    let y_coordinate = |i: usize| probe_y0 + y_step * i as f64;
    let full_aperture = SamplingDomain {
        x_min_mm: -half as f32,
        x_max_mm: half as f32,
        y_min_mm: bottom as f32,
        y_max_mm: half as f32,
    };
    let Some(middle) = paths.get(paths.len() / 2) else {
        return ProbedDomain {
            domain: full_aperture,
            valid_probe_fraction: 0.0,
        };
    };
    let beam = BeamValidity {
        paths,
        theta_rad,
        entrance_z_mm,
        sensor_half_mm,
    };
    let valid_cells = valid_probe_cells(
        middle,
        theta_rad,
        entrance_z_mm,
        sensor_half_mm,
        n,
        coordinate,
        y_coordinate,
    );
    let valid = valid_cells.iter().filter(|&&v| v).count();
    if valid == 0 {
        return ProbedDomain {
            domain: full_aperture,
            valid_probe_fraction: 0.0,
        };
    }
    let is_valid = |row: usize, column: usize| valid_cells[row * n + column];
    // The lowest and highest valid row of every column, and the outermost valid column of
    // every row (x ≥ 0 side and x ≤ 0 side alike: |x| is what bounds a symmetric box).
    let column_rows: Vec<Option<(usize, usize)>> = (0..n)
        .map(|column| {
            let rows: Vec<usize> = (0..n).filter(|&row| is_valid(row, column)).collect();
            Some((*rows.first()?, *rows.last()?))
        })
        .collect();
    let centre = (n - 1) as f64 / 2.0;
    let row_reach: Vec<Option<usize>> = (0..n)
        .map(|row| {
            (0..n)
                .filter(|&column| is_valid(row, column))
                .max_by(|&a, &b| {
                    (a as f64 - centre)
                        .abs()
                        .total_cmp(&(b as f64 - centre).abs())
                })
        })
        .collect();
    let lowest_row = column_rows.iter().flatten().map(|r| r.0).min().unwrap_or(0);
    let highest_row = column_rows
        .iter()
        .flatten()
        .map(|r| r.1)
        .max()
        .unwrap_or(n - 1);
    let widest = row_reach
        .iter()
        .flatten()
        .map(|&c| (c as f64 - centre).abs())
        .fold(0.0, f64::max);
    let near = CANDIDATE_LINES_WITHIN_STEPS;
    let mut y_low = f64::INFINITY;
    let mut y_high = f64::NEG_INFINITY;
    for (column, rows) in column_rows.iter().enumerate() {
        let Some((low, high)) = *rows else { continue };
        let x = coordinate(column);
        if low <= lowest_row + near {
            let start = [x, y_coordinate(low)];
            y_low = y_low.min(beam.farthest_valid(start, 1, -1.0, y_step, bottom));
        }
        if high + near >= highest_row {
            let start = [x, y_coordinate(high)];
            y_high = y_high.max(beam.farthest_valid(start, 1, 1.0, y_step, half));
        }
    }
    let mut x_extent: f64 = 0.0;
    for (row, reach) in row_reach.iter().enumerate() {
        let Some(column) = *reach else { continue };
        if (column as f64 - centre).abs() + near as f64 >= widest {
            let x = coordinate(column);
            let sign = if x < 0.0 { -1.0 } else { 1.0 };
            let edge = beam.farthest_valid([x, y_coordinate(row)], 0, sign, step, sign * half);
            x_extent = x_extent.max(edge.abs());
        }
    }
    let minimum_half = MIN_HALF_SIZE_SHARE * half;
    let x_pad = DOMAIN_PADDING_SHARE * 2.0 * x_extent;
    let x = (x_extent + x_pad).max(minimum_half).min(half);
    let y_pad = DOMAIN_PADDING_SHARE * (y_high - y_low);
    let (mut y0, mut y1) = ((y_low - y_pad).max(bottom), (y_high + y_pad).min(half));
    if y1 - y0 < 2.0 * minimum_half {
        let middle_y = 0.5 * (y0 + y1);
        y0 = (middle_y - minimum_half).max(bottom);
        y1 = (y0 + 2.0 * minimum_half).min(half);
    }
    ProbedDomain {
        domain: SamplingDomain {
            x_min_mm: -x as f32,
            x_max_mm: x as f32,
            y_min_mm: y0 as f32,
            y_max_mm: y1 as f32,
        },
        valid_probe_fraction: valid as f64 / (n * n) as f64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::training::GhostTracer;
    use flarefit_lenses::library::load_library_lens;
    use flarefit_lenses::{Ghost, OpticalSystem};

    fn heliar_paths(ghost: Ghost) -> (Vec<PreparedPath>, f64, f64, f64, [f64; 2]) {
        let file = load_library_lens("heliar-tronnier").expect("library lens");
        let system = OpticalSystem::from_lens_file(&file, None).expect("system");
        let tracer = GhostTracer::new(&system, ghost, &[475.0, 550.0, 650.0]);
        (
            tracer.paths,
            tracer.entrance_z_mm,
            tracer.front_semi_aperture_mm,
            tracer.front_surface_depth_mm,
            tracer.sensor_half_mm,
        )
    }

    /// The domain's bounds follow the ghost's region continuously: between two angles 0.01°
    /// apart they move by far less than a probe step (they used to jump by whole steps).
    #[test]
    fn domain_bounds_move_continuously_with_the_angle() {
        let (paths, z, half, depth, sensor) = heliar_paths(Ghost { a: 4, b: 0 });
        let probe = 48;
        let step = 2.0 * half / (probe - 1) as f64;
        let mut previous: Option<SamplingDomain> = None;
        let mut largest_move: f64 = 0.0;
        for i in 0..=20 {
            let theta = (38.5 + 0.0125 * i as f64).to_radians();
            let d =
                probe_sampling_domain(&paths, theta, z, half, depth, sensor, probe, None).domain;
            if let Some(p) = previous {
                for (a, b) in [
                    (p.x_max_mm, d.x_max_mm),
                    (p.y_min_mm, d.y_min_mm),
                    (p.y_max_mm, d.y_max_mm),
                ] {
                    largest_move = largest_move.max((a - b).abs() as f64);
                }
            }
            previous = Some(d);
        }
        assert!(
            largest_move < 0.25 * step,
            "a bound moved {largest_move} mm between angles 0.0125° apart (probe step {step} mm)"
        );
    }

    /// Every ray that reaches the sensor at any wavelength lies inside the domain: a dense
    /// check grid over the front aperture finds none outside.
    #[test]
    fn the_domain_holds_every_valid_ray() {
        let (paths, z, half, depth, sensor) = heliar_paths(Ghost { a: 3, b: 0 });
        for angle in [0.0, 7.3, 21.1, 38.6] {
            let theta = f64::to_radians(angle);
            let d = probe_sampling_domain(&paths, theta, z, half, depth, sensor, 32, None).domain;
            let beam = BeamValidity {
                paths: &paths,
                theta_rad: theta,
                entrance_z_mm: z,
                sensor_half_mm: sensor,
            };
            // The check grid reaches well below the aperture: tilted rays can enter there.
            let n = 151;
            for row in 0..n {
                for column in 0..n {
                    let x = -half + 2.0 * half * column as f64 / (n - 1) as f64;
                    let y = -1.5 * half + 2.5 * half * row as f64 / (n - 1) as f64;
                    if beam.valid_any(x, y) {
                        let inside = x >= d.x_min_mm as f64 - 1e-6
                            && x <= d.x_max_mm as f64 + 1e-6
                            && y >= d.y_min_mm as f64 - 1e-6
                            && y <= d.y_max_mm as f64 + 1e-6;
                        assert!(inside, "valid ray ({x}, {y}) at {angle}° outside {d:?}");
                    }
                }
            }
        }
    }
}
