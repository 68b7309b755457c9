//! Zone refinement (fit config `zones.refine`): zone centres added between the evenly
//! spaced ones where linear interpolation in θ between two neighbouring centres misses the
//! tracer.
//!
//! Between two zone centres the runtime blends the two zones' outputs linearly in θ at the
//! same entrance point. However exact each zone's polynomials are, that blend is only as
//! good as the ghost is straight in θ over the interval. Where a ghost's rays fan out fast
//! as the light moves (heliar-tronnier's (4,0) leaving the sensor near 39°: y_s −7.30,
//! −15.81, −30.42 mm at 38.75°, 39.0°, 39.25° for one entrance point), the blend is tens
//! of pixels off halfway. Halving an interval divides that error by about four (it is
//! the interval's second difference / 8).
//!
//! The measure, per ghost and interval [a, b]: an n × n grid of entrance points over the
//! bounding box of the lit zones' probed domains (one end may be dark: where the ghost
//! leaves the sensor), traced at a, at b and at the midpoint m at the middle wavelength;
//! over the rays valid at m whose unclipped paths reach the sensor plane at a and b, the
//! RMS of |s(m) − (s(a) + s(b)) / 2| on the sensor, in pixels at 1920 px across the sensor
//! width.
//! It is what the tracer itself says, independent of any fit. Only the brightest ghosts
//! (those carrying `energy_share` of the light these rays bring to the sensor, measured on
//! every fourth interval) may ask for a zone. Greedily, the interval with the largest error over those ghosts is halved (its
//! two halves measured again) until every interval is within `tolerance_px`, the budget
//! `max_added_zones` is spent, or the worst intervals are `max_depth` halvings deep.
//!
//! The zone grid is shared by every ghost of the table (one zone list, one zone lookup per
//! light at run time), so a zone one ghost asks for costs every ghost its bytes.

use std::time::Instant;

use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::{Ghost, OpticalSystem, Ray};
use flarefit_schemas::coefficient_table::SamplingDomain;
use flarefit_schemas::fit_config::FitConfig;
use rayon::prelude::*;

use super::block_source::{probe_zone, probe_zones};
use crate::training::sample_classification::{classify_trace, is_valid_class};
use crate::training::sampling_domain_probe::ProbedDomain;
use crate::training::{GhostTracer, TrainingTracer};

/// Pixels across the sensor width that the tolerance is measured in (the product's
/// targets: 1920 px across).
pub const REFINEMENT_IMAGE_WIDTH_PX: f64 = 1920.0;

/// Every how many even intervals each ghost is measured to rank the ghosts by light (the
/// bright ones are then measured on every interval).
const ENERGY_STRIDE: usize = 4;

/// Fewest rays valid at an interval's three angles for its error to count.
const MIN_RAYS_PER_INTERVAL: usize = 4;

/// One added zone centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AddedZone {
    /// The new centre, degrees.
    pub angle_deg: f64,
    /// The interval it halved, degrees.
    pub interval_deg: [f64; 2],
    /// That interval's midpoint error before the halving, px (the largest over the
    /// bright ghosts).
    pub error_px: f64,
    /// The ghost with that error.
    pub ghost: [u16; 2],
}

/// The zone grid of a fit: the evenly spaced centres plus the added ones.
#[derive(Debug, Clone, PartialEq)]
pub struct RefinedZoneGrid {
    /// Every zone centre, degrees, increasing, each exactly an f32 (what the table stores).
    pub angles_deg: Vec<f64>,
    /// Per ghost (in the order given), the full-aperture probe of each zone of
    /// `angles_deg` where the refinement made one (the same probe the fit makes), else
    /// `None`.
    pub probes: Vec<Vec<Option<ProbedDomain>>>,
    /// The added centres, in the order they were added.
    pub added: Vec<AddedZone>,
    /// The largest midpoint error left over the bright ghosts, px, and its interval
    /// (degrees) and ghost; `None` when nothing was measured.
    pub worst_left: Option<(f64, [f64; 2], [u16; 2])>,
    /// Why the refinement stopped.
    pub stop: RefinementStop,
    /// Ghosts that could ask for a zone.
    pub bright_ghosts: usize,
    /// Wall seconds spent (probing the even zones included).
    pub seconds: f64,
}

/// Why the refinement stopped adding zones.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RefinementStop {
    /// Refinement is off (`max_added_zones` = 0) or there is a single zone.
    Off,
    /// Every interval is within the tolerance, or as deep as `max_depth` allows.
    WithinToleranceOrDepth,
    /// The budget of added zones is spent.
    Budget,
}

/// `angles_deg` rounded to what the table stores (f32), so that the fit traces each zone at
/// the angle the runtime puts it.
fn stored_angles(angles_deg: Vec<f64>) -> Vec<f64> {
    angles_deg.into_iter().map(|a| a as f32 as f64).collect()
}

impl RefinedZoneGrid {
    /// The evenly spaced centres of `config` (as the table stores them), with no probes.
    pub fn even(config: &FitConfig, ghost_count: usize) -> RefinedZoneGrid {
        let angles_deg = stored_angles(config.zones.centres_deg());
        RefinedZoneGrid {
            probes: vec![vec![None; angles_deg.len()]; ghost_count],
            angles_deg,
            added: Vec::new(),
            worst_left: None,
            stop: RefinementStop::Off,
            bright_ghosts: 0,
            seconds: 0.0,
        }
    }

    /// One line for the fit report: what was added, why the refinement stopped, and the
    /// worst interval left.
    pub fn summary(&self) -> String {
        if self.stop == RefinementStop::Off {
            return "zone refinement off".to_string();
        }
        let even = self.angles_deg.len() - self.added.len();
        let mut line = format!(
            "zone refinement: {} zones added to the {even} even ones ({:.1} s, {} bright ghosts measured)",
            self.added.len(),
            self.seconds,
            self.bright_ghosts
        );
        if let Some(first) = self.added.first() {
            line.push_str(&format!(
                "; the first halved [{:.4}°, {:.4}°] at {:.2} px ({},{})",
                first.interval_deg[0],
                first.interval_deg[1],
                first.error_px,
                first.ghost[0],
                first.ghost[1]
            ));
        }
        line.push_str(match self.stop {
            RefinementStop::Budget => "; stopped: budget of added zones spent",
            _ => "; stopped: every interval within tolerance or at the depth limit",
        });
        if let Some((error, interval, ghost)) = self.worst_left {
            line.push_str(&format!(
                "; worst interval left [{:.4}°, {:.4}°] {:.2} px ({},{})",
                interval[0], interval[1], error, ghost[0], ghost[1]
            ));
        }
        line
    }
}

/// What one ghost's rays say about one interval.
#[derive(Debug, Clone, Copy, PartialEq)]
struct IntervalMeasure {
    /// RMS midpoint error, px.
    error_px: f64,
    /// Light these rays bring to the sensor at the interval's ends (τ · area · cos θ,
    /// mm², averaged over the two ends).
    energy: f64,
}

/// An interval of the grid being refined.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Interval {
    lower_deg: f64,
    upper_deg: f64,
    depth: u32,
    /// Largest error over the bright ghosts, px, and that ghost's index.
    worst: Option<(f64, usize)>,
}

/// Everything the measure needs, shared by every interval.
struct Measurer<'a> {
    tracers: &'a [GhostTracer],
    rays_per_side: usize,
    px_per_mm: f64,
}

impl Measurer<'_> {
    /// The midpoint measure of ghost `ghost` over [a, b], given the two zones' probes;
    /// `None` when the ghost is lit at neither end or too few rays count.
    ///
    /// A ray counts where the tracer puts it on the sensor at the midpoint and its unclipped
    /// path reaches the sensor plane at both ends: between the two zones the runtime draws
    /// it at the blend of the two zones' positions, the zone past the ghost's edge included
    /// (that zone holds the continuation of the ghost's rays, `fit_zone_continuation`). So
    /// the interval where a ghost leaves the sensor, where its rays fan out fastest, is
    /// measured too. Rays are spread over the lit ends' domains.
    fn measure(
        &self,
        ghost: usize,
        lower_deg: f64,
        upper_deg: f64,
        lower: &ProbedDomain,
        upper: &ProbedDomain,
    ) -> Option<IntervalMeasure> {
        let domain = match (
            lower.valid_probe_fraction > 0.0,
            upper.valid_probe_fraction > 0.0,
        ) {
            (true, true) => bounding_box(&lower.domain, &upper.domain),
            (true, false) => lower.domain,
            (false, true) => upper.domain,
            (false, false) => return None,
        };
        let tracer = &self.tracers[ghost];
        let path = tracer.paths.get(tracer.paths.len() / 2)?;
        let n = self.rays_per_side;
        let width = domain.x_max_mm as f64 - domain.x_min_mm as f64;
        let height = domain.y_max_mm as f64 - domain.y_min_mm as f64;
        let entrances: Vec<[f64; 2]> = (0..n * n)
            .map(|index| {
                let (column, row) = (index % n, index / n);
                [
                    domain.x_min_mm as f64 + width * (column as f64 + 0.5) / n as f64,
                    domain.y_min_mm as f64 + height * (row as f64 + 0.5) / n as f64,
                ]
            })
            .collect();
        let cell_area_mm2 = width * height / (n * n) as f64;
        let middle_deg = 0.5 * (lower_deg + upper_deg);
        let traced_at = |angle_deg: f64| {
            let theta = angle_deg.to_radians();
            let rays: Vec<Ray> = entrances
                .iter()
                .map(|&[x, y]| beam_ray(theta, tracer.entrance_z_mm, x, y))
                .collect();
            tracer
                .tracer
                .trace(path, &rays)
                .iter()
                .map(|trace| {
                    let outputs = trace.outputs?;
                    let valid = is_valid_class(classify_trace(trace, tracer.sensor_half_mm));
                    Some((outputs.sensor_mm, valid.then_some(outputs.transmittance)))
                })
                .collect::<Vec<_>>()
        };
        let at_lower = traced_at(lower_deg);
        let at_middle = traced_at(middle_deg);
        let at_upper = traced_at(upper_deg);
        let mut sum_sq_px = 0.0;
        let mut counted = 0usize;
        let mut energy = 0.0;
        for ((a, m), b) in at_lower.iter().zip(&at_middle).zip(&at_upper) {
            if let Some((_, Some(tau))) = a {
                energy += 0.5 * tau * lower_deg.to_radians().cos() * cell_area_mm2;
            }
            if let Some((_, Some(tau))) = b {
                energy += 0.5 * tau * upper_deg.to_radians().cos() * cell_area_mm2;
            }
            let (Some((a, _)), Some((m, Some(_))), Some((b, _))) = (a, m, b) else {
                continue;
            };
            let dx = m[0] - 0.5 * (a[0] + b[0]);
            let dy = m[1] - 0.5 * (a[1] + b[1]);
            let error_px = dx.hypot(dy) * self.px_per_mm;
            if error_px.is_finite() {
                sum_sq_px += error_px * error_px;
                counted += 1;
            }
        }
        (counted >= MIN_RAYS_PER_INTERVAL).then(|| IntervalMeasure {
            error_px: (sum_sq_px / counted as f64).sqrt(),
            energy,
        })
    }
}

/// The smallest rectangle holding both.
fn bounding_box(a: &SamplingDomain, b: &SamplingDomain) -> SamplingDomain {
    SamplingDomain {
        x_min_mm: a.x_min_mm.min(b.x_min_mm),
        x_max_mm: a.x_max_mm.max(b.x_max_mm),
        y_min_mm: a.y_min_mm.min(b.y_min_mm),
        y_max_mm: a.y_max_mm.max(b.y_max_mm),
    }
}

/// The indices of the brightest ghosts carrying `share` of `energies`' sum (at least one
/// when any is lit), brightest first; ties keep the ghost order.
fn brightest_ghosts(energies: &[f64], share: f64) -> Vec<usize> {
    let total: f64 = energies.iter().sum();
    if !(total > 0.0) {
        return Vec::new();
    }
    let mut order: Vec<usize> = (0..energies.len()).collect();
    order.sort_by(|&a, &b| energies[b].total_cmp(&energies[a]).then(a.cmp(&b)));
    let mut kept = Vec::new();
    let mut carried = 0.0;
    for ghost in order {
        if carried >= share * total || energies[ghost] <= 0.0 {
            break;
        }
        carried += energies[ghost];
        kept.push(ghost);
    }
    kept
}

/// The zone grid of a fit of `ghosts` of `system` with `config`: the evenly spaced
/// centres, refined as the module doc says. `ghosts` are every ghost the table will hold
/// (a table fitted in ranges refines over all of them, so that every range gets the same
/// grid). Deterministic: the same inputs give the same grid on any thread count.
pub fn refine_zone_grid(
    system: &OpticalSystem,
    ghosts: &[Ghost],
    config: &FitConfig,
    tracer: TrainingTracer,
) -> RefinedZoneGrid {
    let start = Instant::now();
    let settings = &config.zones.refine;
    let even = stored_angles(config.zones.centres_deg());
    if settings.max_added_zones == 0 || even.len() < 2 || ghosts.is_empty() {
        return RefinedZoneGrid::even(config, ghosts.len());
    }
    let tracers: Vec<GhostTracer> = ghosts
        .iter()
        .map(|&ghost| GhostTracer::with_tracer(system, ghost, &config.wavelengths_nm, tracer))
        .collect();
    let even_probes: Vec<Vec<ProbedDomain>> = tracers
        .iter()
        .map(|tracer| probe_zones(tracer, &even, config.probe_grid))
        .collect();
    let measurer = Measurer {
        tracers: &tracers,
        rays_per_side: settings.rays_per_side,
        px_per_mm: REFINEMENT_IMAGE_WIDTH_PX / system.sensor_size_mm[0],
    };
    let intervals_per_ghost = even.len() - 1;
    let measure_even = |pairs: &[(usize, usize)]| -> Vec<Option<IntervalMeasure>> {
        pairs
            .par_iter()
            .map(|&(ghost, interval)| {
                let probes = &even_probes[ghost];
                measurer.measure(
                    ghost,
                    even[interval],
                    even[interval + 1],
                    &probes[interval],
                    &probes[interval + 1],
                )
            })
            .collect()
    };
    // Every ghost over every ENERGY_STRIDE-th even interval: the light these rays bring to
    // the sensor ranks the ghosts, and only the bright ones are measured everywhere.
    let sampled: Vec<(usize, usize)> = (0..ghosts.len())
        .flat_map(|ghost| {
            (0..intervals_per_ghost)
                .step_by(ENERGY_STRIDE)
                .map(move |interval| (ghost, interval))
        })
        .collect();
    let mut energies = vec![0.0; ghosts.len()];
    let mut even_measures: Vec<Option<IntervalMeasure>> =
        vec![None; ghosts.len() * intervals_per_ghost];
    for (&(ghost, interval), measure) in sampled.iter().zip(measure_even(&sampled)) {
        if let Some(measure) = measure {
            energies[ghost] += measure.energy;
        }
        even_measures[ghost * intervals_per_ghost + interval] = measure;
    }
    let bright = brightest_ghosts(&energies, settings.energy_share);
    let remaining: Vec<(usize, usize)> = bright
        .iter()
        .flat_map(|&ghost| {
            (0..intervals_per_ghost)
                .filter(|interval| interval % ENERGY_STRIDE != 0)
                .map(move |interval| (ghost, interval))
        })
        .collect();
    for (&(ghost, interval), measure) in remaining.iter().zip(measure_even(&remaining)) {
        even_measures[ghost * intervals_per_ghost + interval] = measure;
    }
    let mut intervals: Vec<Interval> = (0..intervals_per_ghost)
        .map(|interval| Interval {
            lower_deg: even[interval],
            upper_deg: even[interval + 1],
            depth: 0,
            worst: bright
                .iter()
                .filter_map(|&ghost| {
                    even_measures[ghost * intervals_per_ghost + interval]
                        .map(|m| (m.error_px, ghost))
                })
                .fold(None, worse),
        })
        .collect();
    // Probes by angle (the bits of the f64 angle), per ghost: the even zones' now, the
    // added zones' as they are made.
    let mut probes_by_angle: Vec<Vec<(u64, ProbedDomain)>> = even_probes
        .iter()
        .map(|probes| {
            even.iter()
                .map(|a| a.to_bits())
                .zip(probes.iter().copied())
                .collect()
        })
        .collect();
    let probe_at = |probes: &[(u64, ProbedDomain)], angle: f64| {
        probes
            .iter()
            .find(|(bits, _)| *bits == angle.to_bits())
            .map(|(_, probe)| *probe)
    };
    let mut added = Vec::new();
    let stop = loop {
        let candidate = intervals
            .iter()
            .enumerate()
            .filter(|(_, interval)| interval.depth < settings.max_depth)
            .filter_map(|(index, interval)| interval.worst.map(|w| (index, w)))
            .filter(|(_, (error, _))| *error > settings.tolerance_px)
            .fold(None::<(usize, (f64, usize))>, |best, item| match best {
                Some(b) if b.1 .0 >= item.1 .0 => Some(b),
                _ => Some(item),
            });
        let Some((index, (error_px, worst_ghost))) = candidate else {
            break RefinementStop::WithinToleranceOrDepth;
        };
        if added.len() >= settings.max_added_zones {
            break RefinementStop::Budget;
        }
        let interval = intervals[index];
        let middle = 0.5 * (interval.lower_deg + interval.upper_deg) as f32 as f64;
        let middle_probes: Vec<ProbedDomain> = bright
            .par_iter()
            .map(|&ghost| {
                probe_zone(
                    &tracers[ghost],
                    middle.to_radians(),
                    config.probe_grid,
                    None,
                )
            })
            .collect();
        for (&ghost, probe) in bright.iter().zip(&middle_probes) {
            probes_by_angle[ghost].push((middle.to_bits(), *probe));
        }
        let halves = [(interval.lower_deg, middle), (middle, interval.upper_deg)];
        let measures: Vec<Option<(f64, usize)>> = halves
            .iter()
            .map(|&(lower, upper)| {
                bright
                    .par_iter()
                    .map(|&ghost| {
                        let probes = &probes_by_angle[ghost];
                        let (Some(a), Some(b)) = (probe_at(probes, lower), probe_at(probes, upper))
                        else {
                            return None;
                        };
                        measurer
                            .measure(ghost, lower, upper, &a, &b)
                            .map(|m| (m.error_px, ghost))
                    })
                    .collect::<Vec<_>>()
                    .into_iter()
                    .fold(None, |best, item| item.map_or(best, |i| worse(best, i)))
            })
            .collect();
        intervals.splice(
            index..=index,
            halves
                .iter()
                .zip(&measures)
                .map(|(&(lower, upper), &worst)| Interval {
                    lower_deg: lower,
                    upper_deg: upper,
                    depth: interval.depth + 1,
                    worst,
                }),
        );
        added.push(AddedZone {
            angle_deg: middle,
            interval_deg: [interval.lower_deg, interval.upper_deg],
            error_px,
            ghost: [ghosts[worst_ghost].a as u16, ghosts[worst_ghost].b as u16],
        });
    };
    let mut angles_deg: Vec<f64> = intervals.iter().map(|i| i.lower_deg).collect();
    angles_deg.push(
        intervals
            .last()
            .map_or(even[even.len() - 1], |i| i.upper_deg),
    );
    let probes = probes_by_angle
        .iter()
        .map(|probes| angles_deg.iter().map(|&a| probe_at(probes, a)).collect())
        .collect();
    let worst_left = intervals
        .iter()
        .filter_map(|i| {
            i.worst.map(|(error, ghost)| {
                (
                    error,
                    [i.lower_deg, i.upper_deg],
                    [ghosts[ghost].a as u16, ghosts[ghost].b as u16],
                )
            })
        })
        .fold(
            None,
            |best: Option<(f64, [f64; 2], [u16; 2])>, item| match best {
                Some(b) if b.0 >= item.0 => Some(b),
                _ => Some(item),
            },
        );
    RefinedZoneGrid {
        angles_deg,
        probes,
        added,
        worst_left,
        stop,
        bright_ghosts: bright.len(),
        seconds: start.elapsed().as_secs_f64(),
    }
}

/// The larger error of the two (the first on a tie).
fn worse(best: Option<(f64, usize)>, item: (f64, usize)) -> Option<(f64, usize)> {
    match best {
        Some(b) if b.0 >= item.0 => Some(b),
        _ => Some(item),
    }
}

/// `probes` (one per zone of `zone_angles_deg`, `None` where none was made) with the
/// missing ones probed now over the front aperture, in parallel over zones: the probes
/// [`super::block_source::BlockSource::from_probes`] takes.
pub fn complete_probes(
    tracer: &GhostTracer,
    zone_angles_deg: &[f64],
    probes: &[Option<ProbedDomain>],
    probe_grid: usize,
) -> Vec<ProbedDomain> {
    zone_angles_deg
        .par_iter()
        .zip(probes)
        .map(|(&angle, probe)| {
            probe.unwrap_or_else(|| probe_zone(tracer, angle.to_radians(), probe_grid, None))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fitting::lens_fit::fitted_ghosts;
    use flarefit_lenses::library::load_library_lens;

    fn heliar() -> OpticalSystem {
        let file = load_library_lens("heliar-tronnier").unwrap();
        OpticalSystem::from_lens_file(&file, None).unwrap()
    }

    /// A config over `[min_deg, max_deg]` with `count` even zones, refinement budget
    /// `max_added`.
    fn config(min_deg: f64, max_deg: f64, count: usize, max_added: usize) -> FitConfig {
        let mut config = FitConfig::quick_preset();
        config.zones.min_deg = min_deg;
        config.zones.max_deg = max_deg;
        config.zones.count = count;
        config.zones.refine.max_added_zones = max_added;
        config.wavelengths_nm = vec![550.0];
        config
    }

    #[test]
    fn brightest_ghosts_carry_the_share_and_keep_order_on_ties() {
        assert_eq!(brightest_ghosts(&[1.0, 5.0, 3.0, 1.0], 0.6), vec![1, 2]);
        assert_eq!(brightest_ghosts(&[2.0, 2.0], 0.5), vec![0]);
        assert_eq!(brightest_ghosts(&[0.0, 0.0], 0.9), Vec::<usize>::new());
        assert_eq!(brightest_ghosts(&[1.0, 0.0, 1.0], 1.0), vec![0, 2]);
    }

    /// Heliar's (4,0) fans out as it leaves the sensor near 39°: the refinement halves the
    /// intervals there, and the measure falls about fourfold per halving (a smooth
    /// function's midpoint error is its second difference / 8). Independent truth: the
    /// tracer at the three angles, by hand.
    #[test]
    fn refinement_halves_where_a_ghost_fans_out_and_the_error_falls() {
        let system = heliar();
        let ghost = Ghost { a: 4, b: 0 };
        let settings = config(38.0, 40.0, 9, 6);
        let grid = refine_zone_grid(&system, &[ghost], &settings, TrainingTracer::fastest());
        assert!(!grid.added.is_empty(), "{}", grid.summary());
        assert_eq!(grid.angles_deg.len(), 9 + grid.added.len());
        assert!(grid.angles_deg.windows(2).all(|w| w[0] < w[1]));
        let first = grid.added[0];
        assert!(
            (38.5..=39.5).contains(&first.angle_deg),
            "first zone added at {}°: {}",
            first.angle_deg,
            grid.summary()
        );
        assert!(first.error_px > settings.zones.refine.tolerance_px);
        // Every even centre is kept, and every added one halves an interval of the grid.
        for even in settings.zones.centres_deg() {
            assert!(grid.angles_deg.contains(&even));
        }
        for zone in &grid.added {
            assert_eq!(
                zone.angle_deg,
                (0.5 * (zone.interval_deg[0] + zone.interval_deg[1])) as f32 as f64
            );
        }
        // Halving the interval the first zone split lowers its largest error.
        let halves_worst = grid
            .added
            .iter()
            .filter(|z| {
                z.interval_deg[0] >= first.interval_deg[0]
                    && z.interval_deg[1] <= first.interval_deg[1]
            })
            .skip(1)
            .map(|z| z.error_px)
            .fold(0.0, f64::max);
        assert!(
            halves_worst < first.error_px,
            "halves {halves_worst} px against {} px",
            first.error_px
        );
        // The probes the refinement made are the probes the fit would make.
        let tracer = GhostTracer::new(&system, ghost, &settings.wavelengths_nm);
        let fresh = probe_zones(&tracer, &grid.angles_deg, settings.probe_grid);
        for (made, fresh) in grid.probes[0].iter().zip(&fresh) {
            if let Some(made) = made {
                assert_eq!(made, fresh);
            }
        }
        let completed = complete_probes(
            &tracer,
            &grid.angles_deg,
            &grid.probes[0],
            settings.probe_grid,
        );
        assert_eq!(completed, fresh);
    }

    /// The measure against the tracer by hand: one interval, one ghost.
    #[test]
    fn the_interval_measure_is_the_traced_midpoint_error() {
        let system = heliar();
        let ghost = Ghost { a: 4, b: 0 };
        let tracer = GhostTracer::new(&system, ghost, &[550.0]);
        let [a, b] = [38.75, 39.0];
        let probes = probe_zones(&tracer, &[a, b], 32);
        let tracers = [tracer];
        let measurer = Measurer {
            tracers: &tracers,
            rays_per_side: 6,
            px_per_mm: REFINEMENT_IMAGE_WIDTH_PX / system.sensor_size_mm[0],
        };
        let measure = measurer.measure(0, a, b, &probes[0], &probes[1]).unwrap();
        let tracer = &tracers[0];
        let domain = bounding_box(&probes[0].domain, &probes[1].domain);
        let mut sum = 0.0;
        let mut count = 0;
        for row in 0..6 {
            for column in 0..6 {
                let x = domain.x_min_mm as f64
                    + (domain.x_max_mm - domain.x_min_mm) as f64 * (column as f64 + 0.5) / 6.0;
                let y = domain.y_min_mm as f64
                    + (domain.y_max_mm - domain.y_min_mm) as f64 * (row as f64 + 0.5) / 6.0;
                let at = |angle: f64| {
                    let trace = tracer.paths[0].trace(beam_ray(
                        angle.to_radians(),
                        tracer.entrance_z_mm,
                        x,
                        y,
                    ));
                    let valid = is_valid_class(classify_trace(&trace, tracer.sensor_half_mm));
                    (trace.outputs.map(|o| o.sensor_mm), valid)
                };
                // Valid at the midpoint, unclipped positions at both ends.
                let (middle, valid_in_middle) = at(0.5 * (a + b));
                if let (Some(p), Some(q), true, Some(r)) =
                    (at(a).0, middle, valid_in_middle, at(b).0)
                {
                    let error = (q[0] - 0.5 * (p[0] + r[0])).hypot(q[1] - 0.5 * (p[1] + r[1]));
                    sum += (error * measurer.px_per_mm).powi(2);
                    count += 1;
                }
            }
        }
        assert!(count >= MIN_RAYS_PER_INTERVAL);
        let by_hand = (sum / count as f64).sqrt();
        assert!(
            (measure.error_px - by_hand).abs() <= 1e-9 * by_hand.max(1.0),
            "{} against {by_hand}",
            measure.error_px
        );
        assert!(measure.energy > 0.0);
    }

    /// Off by default where the budget is 0, with one zone, and deterministic on any thread
    /// count.
    #[test]
    fn refinement_is_off_without_a_budget_and_deterministic() {
        let system = heliar();
        let ghosts = fitted_ghosts(&system, &config(0.0, 40.0, 9, 0));
        let off = refine_zone_grid(
            &system,
            &ghosts[..3],
            &config(36.0, 40.0, 5, 0),
            TrainingTracer::fastest(),
        );
        assert_eq!(off.stop, RefinementStop::Off);
        assert_eq!(off.angles_deg, vec![36.0, 37.0, 38.0, 39.0, 40.0]);
        let settings = config(36.0, 40.0, 5, 3);
        let run = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| {
                    refine_zone_grid(&system, &ghosts, &settings, TrainingTracer::fastest())
                })
        };
        let one = run(1);
        let two = run(2);
        assert_eq!(one.angles_deg, two.angles_deg);
        assert_eq!(one.added, two.added);
        assert_eq!(one.probes, two.probes);
    }
}
