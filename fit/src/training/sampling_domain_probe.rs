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
use flarefit_lenses::{trace_packets, PreparedPath, Ray};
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

/// One edge search: the line through the valid point `start` along `axis` (0: x, 1: y)
/// towards `sign`, walked in steps of `step` mm up to `limit` (the coordinate along the axis
/// where the front aperture ends).
#[derive(Debug, Clone, Copy, PartialEq)]
struct EdgeLine {
    start: [f64; 2],
    axis: usize,
    sign: f64,
    step: f64,
    limit: f64,
}

impl EdgeLine {
    /// The point of the line at coordinate `t` along its axis.
    fn point(&self, t: f64) -> [f64; 2] {
        let mut p = self.start;
        p[self.axis] = t;
        p
    }

    /// `t` lies at or past the aperture's end.
    fn beyond(&self, t: f64) -> bool {
        self.sign * (t - self.limit) >= 0.0
    }
}

/// Where one edge search stands: walking outward a probe step at a time, bisecting between
/// the last valid and the first invalid coordinate, or done.
#[derive(Debug, Clone, Copy, PartialEq)]
enum EdgeSearch {
    Walking {
        valid: f64,
        walked: usize,
    },
    Bisecting {
        valid: f64,
        invalid: f64,
        halvings: usize,
    },
    Found(f64),
}

impl EdgeSearch {
    /// Finishes a search with no step left (the walk's last step still valid, or every
    /// halving done).
    fn settled(self) -> EdgeSearch {
        match self {
            EdgeSearch::Walking { valid, walked } if walked > CANDIDATE_LINES_WITHIN_STEPS + 1 => {
                EdgeSearch::Found(valid)
            }
            EdgeSearch::Bisecting {
                valid, halvings, ..
            } if halvings >= BISECTION_STEPS => EdgeSearch::Found(valid),
            other => other,
        }
    }

    /// The coordinate whose validity the search asks next, `None` once found.
    fn query(self, line: &EdgeLine) -> Option<f64> {
        match self {
            EdgeSearch::Walking { valid, .. } => {
                let next = valid + line.sign * line.step;
                Some(if line.beyond(next) { line.limit } else { next })
            }
            EdgeSearch::Bisecting { valid, invalid, .. } => Some(0.5 * (valid + invalid)),
            EdgeSearch::Found(_) => None,
        }
    }

    /// The search after learning that its query `t` is valid or not.
    fn answered(self, line: &EdgeLine, t: f64, is_valid: bool) -> EdgeSearch {
        match self {
            EdgeSearch::Walking { valid, walked } => {
                let reached_limit = line.beyond(valid + line.sign * line.step);
                match (reached_limit, is_valid) {
                    (true, true) => EdgeSearch::Found(line.limit),
                    (false, true) => EdgeSearch::Walking {
                        valid: t,
                        walked: walked + 1,
                    },
                    (_, false) => EdgeSearch::Bisecting {
                        valid,
                        invalid: t,
                        halvings: 0,
                    },
                }
            }
            EdgeSearch::Bisecting {
                valid,
                invalid,
                halvings,
            } => {
                if is_valid {
                    EdgeSearch::Bisecting {
                        valid: t,
                        invalid,
                        halvings: halvings + 1,
                    }
                } else {
                    EdgeSearch::Bisecting {
                        valid,
                        invalid: t,
                        halvings: halvings + 1,
                    }
                }
            }
            found @ EdgeSearch::Found(_) => found,
        }
    }
}

impl BeamValidity<'_> {
    /// The ray entering at (`x`, `y`) mm reaches the sensor along `path`.
    #[cfg(test)]
    fn valid_on(&self, path: &PreparedPath, x: f64, y: f64) -> bool {
        is_valid_class(classify_trace(
            &path.trace(beam_ray(self.theta_rad, self.entrance_z_mm, x, y)),
            self.sensor_half_mm,
        ))
    }

    /// The ray entering at (`x`, `y`) mm reaches the sensor at some wavelength.
    #[cfg(test)]
    fn valid_any(&self, x: f64, y: f64) -> bool {
        self.paths.iter().any(|path| self.valid_on(path, x, y))
    }

    /// [`BeamValidity::valid_any`] of every point of `points`, traced as packets path by
    /// path (a point valid on one path is not traced on the next): the same verdicts, the
    /// packet tracer giving the scalar tracer's results bit for bit.
    fn valid_any_of(&self, points: &[[f64; 2]]) -> Vec<bool> {
        let mut valid = vec![false; points.len()];
        for path in self.paths {
            let pending: Vec<usize> = (0..points.len()).filter(|&i| !valid[i]).collect();
            if pending.is_empty() {
                break;
            }
            let rays: Vec<Ray> = pending
                .iter()
                .map(|&i| {
                    beam_ray(
                        self.theta_rad,
                        self.entrance_z_mm,
                        points[i][0],
                        points[i][1],
                    )
                })
                .collect();
            for (&i, trace) in pending.iter().zip(trace_packets(path, &rays)) {
                valid[i] = is_valid_class(classify_trace(&trace, self.sensor_half_mm));
            }
        }
        valid
    }

    /// The farthest valid point of each line of `lines` (as the coordinate along its
    /// axis): walks outward a probe step at a time until a ray fails, then bisects between
    /// the last valid and the first invalid point. The lines are searched in lockstep, one
    /// packet of rays per step.
    fn farthest_valid_of(&self, lines: &[EdgeLine]) -> Vec<f64> {
        let mut searches: Vec<EdgeSearch> = lines
            .iter()
            .map(|line| EdgeSearch::Walking {
                valid: line.start[line.axis],
                walked: 0,
            })
            .collect();
        loop {
            let mut asked: Vec<(usize, f64)> = Vec::new();
            for (index, (search, line)) in searches.iter_mut().zip(lines).enumerate() {
                *search = search.settled();
                if let Some(t) = search.query(line) {
                    asked.push((index, t));
                }
            }
            if asked.is_empty() {
                break;
            }
            let points: Vec<[f64; 2]> = asked
                .iter()
                .map(|&(index, t)| lines[index].point(t))
                .collect();
            for (&(index, t), is_valid) in asked.iter().zip(self.valid_any_of(&points)) {
                searches[index] = searches[index].answered(&lines[index], t, is_valid);
            }
        }
        searches
            .iter()
            .map(|search| match *search {
                EdgeSearch::Found(t) => t,
                EdgeSearch::Walking { valid, .. } | EdgeSearch::Bisecting { valid, .. } => valid,
            })
            .collect()
    }

    /// The scalar reference of [`BeamValidity::farthest_valid_of`] for one line, one ray at
    /// a time.
    #[cfg(test)]
    fn farthest_valid(&self, line: &EdgeLine) -> f64 {
        let mut valid = line.start[line.axis];
        let mut invalid = None;
        for _ in 0..=CANDIDATE_LINES_WITHIN_STEPS + 1 {
            let next = valid + line.sign * line.step;
            if line.beyond(next) {
                let edge = line.point(line.limit);
                if self.valid_any(edge[0], edge[1]) {
                    return line.limit;
                }
                invalid = Some(line.limit);
                break;
            }
            let p = line.point(next);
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
            let p = line.point(middle);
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
    // Every probe line that can hold an extreme: lowest and highest valid rows of the
    // columns near the region's bottom and top, outermost valid columns of the rows near
    // its widest reach; all refined together.
    #[derive(Clone, Copy, PartialEq)]
    enum Extreme {
        Low,
        High,
        Wide,
    }
    let mut lines: Vec<(Extreme, EdgeLine)> = Vec::new();
    for (column, rows) in column_rows.iter().enumerate() {
        let Some((low, high)) = *rows else { continue };
        let x = coordinate(column);
        if low <= lowest_row + near {
            lines.push((
                Extreme::Low,
                EdgeLine {
                    start: [x, y_coordinate(low)],
                    axis: 1,
                    sign: -1.0,
                    step: y_step,
                    limit: bottom,
                },
            ));
        }
        if high + near >= highest_row {
            lines.push((
                Extreme::High,
                EdgeLine {
                    start: [x, y_coordinate(high)],
                    axis: 1,
                    sign: 1.0,
                    step: y_step,
                    limit: half,
                },
            ));
        }
    }
    for (row, reach) in row_reach.iter().enumerate() {
        let Some(column) = *reach else { continue };
        if (column as f64 - centre).abs() + near as f64 >= widest {
            let x = coordinate(column);
            let sign = if x < 0.0 { -1.0 } else { 1.0 };
            lines.push((
                Extreme::Wide,
                EdgeLine {
                    start: [x, y_coordinate(row)],
                    axis: 0,
                    sign,
                    step,
                    limit: sign * half,
                },
            ));
        }
    }
    let edge_lines: Vec<EdgeLine> = lines.iter().map(|&(_, line)| line).collect();
    let edges = beam.farthest_valid_of(&edge_lines);
    let mut y_low = f64::INFINITY;
    let mut y_high = f64::NEG_INFINITY;
    let mut x_extent: f64 = 0.0;
    for (&(extreme, _), &edge) in lines.iter().zip(&edges) {
        match extreme {
            Extreme::Low => y_low = y_low.min(edge),
            Extreme::High => y_high = y_high.max(edge),
            Extreme::Wide => x_extent = x_extent.max(edge.abs()),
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

    /// The lockstep packet search finds, on every line, the same edge as the scalar search
    /// one ray at a time, bit for bit: lines walked out of the aperture, lines bisected
    /// inside it, and lines that stay valid for the whole walk.
    #[test]
    fn lockstep_edge_search_equals_the_scalar_one() {
        let (paths, z, half, _, sensor) = heliar_paths(Ghost { a: 4, b: 0 });
        let step = 2.0 * half / 47.0;
        let mut bisected = 0;
        for angle in [0.0, 21.1, 38.6] {
            let beam = BeamValidity {
                paths: &paths,
                theta_rad: f64::to_radians(angle),
                entrance_z_mm: z,
                sensor_half_mm: sensor,
            };
            let mut lines = Vec::new();
            for i in 0..9 {
                for j in 0..9 {
                    let start = [-half + half * i as f64 / 4.0, -half + half * j as f64 / 4.0];
                    if !beam.valid_any(start[0], start[1]) {
                        continue;
                    }
                    for (axis, sign) in [(0, 1.0), (0, -1.0), (1, 1.0), (1, -1.0)] {
                        lines.push(EdgeLine {
                            start,
                            axis,
                            sign,
                            step,
                            limit: sign * half,
                        });
                    }
                }
            }
            assert!(!lines.is_empty(), "no valid start at {angle}°");
            let lockstep = beam.farthest_valid_of(&lines);
            for (line, &edge) in lines.iter().zip(&lockstep) {
                let scalar = beam.farthest_valid(line);
                assert_eq!(edge.to_bits(), scalar.to_bits(), "{line:?} at {angle}°");
                let walked = (edge - line.start[line.axis]).abs();
                if edge != line.limit && walked > 0.0 && walked < 3.0 * step {
                    bisected += 1;
                }
            }
        }
        assert!(bisected > 0, "no line was bisected");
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
