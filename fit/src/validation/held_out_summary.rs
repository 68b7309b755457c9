//! The headline of a held-out validation: which ghosts carry 90 % of the traced energy, and
//! how much of the energy lies in ghosts that meet each of the product's targets (sensor
//! RMSE, p99 and max in pixels, validity disagreement on the sensor, τ relative RMSE), with
//! the error between zone centres against the error at zone centres.

use serde::Serialize;

use super::held_out_error::GhostHeldOutError;

/// The product's held-out targets (README "Targets"; pixels at 1920 px across).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HeldOutTargets {
    /// Sensor position RMSE, pixels.
    pub sensor_rmse_px: f64,
    /// Sensor position 99th percentile, pixels.
    pub sensor_p99_px: f64,
    /// Largest sensor position error, pixels.
    pub sensor_max_px: f64,
    /// Validity disagreement on the sensor (lost plus spurious flux), share of traced flux.
    pub validity_share: f64,
    /// τ RMSE relative to the ghost's peak τ.
    pub tau_relative_rmse: f64,
    /// Error between zone centres over the error at zone centres (sensor RMSE).
    pub between_over_centre: f64,
}

impl Default for HeldOutTargets {
    fn default() -> Self {
        HeldOutTargets {
            sensor_rmse_px: 0.1,
            sensor_p99_px: 0.5,
            sensor_max_px: 2.0,
            validity_share: 0.005,
            tau_relative_rmse: 0.01,
            between_over_centre: 2.0,
        }
    }
}

/// The share of the energy the headline is about.
pub const HEADLINE_ENERGY_SHARE: f64 = 0.9;

/// One ghost's held-out figures that the targets judge.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GhostTargetFigures {
    /// The ghost (a, b).
    pub ghost: (usize, usize),
    /// Its share of the lens's traced flux on the sensor over the held-out angles.
    pub energy_share: f64,
    /// Sensor RMSE between zone centres, pixels.
    pub sensor_rmse_px: f64,
    /// Sensor p99 between zone centres, pixels.
    pub sensor_p99_px: f64,
    /// Largest sensor error between zone centres, pixels.
    pub sensor_max_px: f64,
    /// Lost plus spurious flux on the sensor, share of the ghost's traced flux.
    pub validity_share: f64,
    /// τ RMSE over the ghost's peak τ.
    pub tau_relative_rmse: f64,
    /// Sensor RMSE at zone centres (off-grid pupil samples), pixels, when measured.
    pub centre_sensor_rmse_px: Option<f64>,
    /// Lost plus spurious flux on the sensor at zone centres, share of the ghost's traced
    /// flux there, when measured (reported beside `validity_share` to tell light the
    /// table's own zones misplace from light lost between them; not a target of its own).
    pub centre_validity_share: Option<f64>,
}

impl GhostTargetFigures {
    /// Between-centre RMSE over at-centre RMSE (1 when both are zero; infinite when only
    /// the centre error is zero).
    pub fn between_over_centre(&self) -> Option<f64> {
        let centre = self.centre_sensor_rmse_px?;
        Some(if centre > 0.0 {
            self.sensor_rmse_px / centre
        } else if self.sensor_rmse_px > 0.0 {
            f64::INFINITY
        } else {
            1.0
        })
    }
}

/// Energy shares meeting each target.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct EnergyMeetingTargets {
    /// Share of all traced energy in ghosts meeting the sensor RMSE target.
    pub sensor_rmse: f64,
    /// … the p99 target.
    pub sensor_p99: f64,
    /// … the max target.
    pub sensor_max: f64,
    /// … the validity target.
    pub validity: f64,
    /// … the τ target.
    pub tau: f64,
    /// … the between/centre target (ghosts without a centre measurement do not count).
    pub between_over_centre: f64,
    /// … every target at once.
    pub all: f64,
}

/// Worst figures over the ghosts carrying [`HEADLINE_ENERGY_SHARE`] of the energy.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct WorstOfBrightGhosts {
    /// Largest sensor RMSE, pixels.
    pub sensor_rmse_px: f64,
    /// Largest p99, pixels.
    pub sensor_p99_px: f64,
    /// Largest max, pixels.
    pub sensor_max_px: f64,
    /// Largest validity disagreement share.
    pub validity_share: f64,
    /// Largest τ relative RMSE.
    pub tau_relative_rmse: f64,
    /// Largest between/centre ratio.
    pub between_over_centre: f64,
    /// Largest validity disagreement share at zone centres (0 when none was measured).
    pub centre_validity_share: f64,
}

/// The headline of one table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HeldOutSummary {
    /// The targets judged against.
    pub targets: HeldOutTargets,
    /// Ghosts in the table.
    pub ghosts: usize,
    /// The brightest ghosts that together carry [`HEADLINE_ENERGY_SHARE`] of the energy.
    pub bright_ghosts: Vec<(usize, usize)>,
    /// Share of the energy in ghosts meeting each target.
    pub energy_meeting: EnergyMeetingTargets,
    /// Whether every bright ghost meets each target.
    pub bright_ghosts_meet_all: bool,
    /// The worst bright ghost per figure.
    pub worst_bright: WorstOfBrightGhosts,
    /// Energy-weighted median of the sensor RMSE, pixels.
    pub energy_weighted_median_rmse_px: f64,
    /// Per ghost, brightest first.
    pub per_ghost: Vec<GhostTargetFigures>,
}

/// Per-ghost figures from held-out errors between zone centres and, optionally, at them
/// (same ghosts, same order). Energy is the traced flux on the sensor.
pub fn ghost_target_figures(
    between: &[GhostHeldOutError],
    at_centres: Option<&[GhostHeldOutError]>,
) -> Vec<GhostTargetFigures> {
    let centre_of = |index: usize, ghost: (usize, usize)| {
        at_centres
            .and_then(|c| c.get(index))
            .filter(|c| c.ghost == ghost)
    };
    let total: f64 = between
        .iter()
        .map(|g| g.sensor_validity.traced_flux_mm2)
        .sum();
    let mut figures: Vec<GhostTargetFigures> = between
        .iter()
        .enumerate()
        .map(|(index, g)| GhostTargetFigures {
            ghost: g.ghost,
            energy_share: if total > 0.0 {
                g.sensor_validity.traced_flux_mm2 / total
            } else {
                0.0
            },
            sensor_rmse_px: g.sensor_px.rmse,
            sensor_p99_px: g.sensor_px.p99,
            sensor_max_px: g.sensor_px.max,
            validity_share: g.sensor_validity.disagreement_share(),
            tau_relative_rmse: g.tau_relative.rmse,
            centre_sensor_rmse_px: centre_of(index, g.ghost).map(|c| c.sensor_px.rmse),
            centre_validity_share: centre_of(index, g.ghost)
                .map(|c| c.sensor_validity.disagreement_share()),
        })
        .collect();
    figures.sort_by(|a, b| {
        b.energy_share
            .total_cmp(&a.energy_share)
            .then(a.ghost.cmp(&b.ghost))
    });
    figures
}

/// The headline over `figures` (brightest first, as [`ghost_target_figures`] returns).
pub fn summarize(figures: Vec<GhostTargetFigures>, targets: HeldOutTargets) -> HeldOutSummary {
    let mut bright = Vec::new();
    let mut carried = 0.0;
    for f in &figures {
        if carried >= HEADLINE_ENERGY_SHARE || f.energy_share <= 0.0 {
            break;
        }
        bright.push(*f);
        carried += f.energy_share;
    }
    let meets = |f: &GhostTargetFigures| -> [bool; 6] {
        [
            f.sensor_rmse_px <= targets.sensor_rmse_px,
            f.sensor_p99_px <= targets.sensor_p99_px,
            f.sensor_max_px <= targets.sensor_max_px,
            f.validity_share <= targets.validity_share,
            f.tau_relative_rmse <= targets.tau_relative_rmse,
            f.between_over_centre()
                .is_some_and(|r| r <= targets.between_over_centre),
        ]
    };
    let mut shares = [0.0; 7];
    for f in &figures {
        let m = meets(f);
        for (share, ok) in shares.iter_mut().zip(m) {
            if ok {
                *share += f.energy_share;
            }
        }
        if m[..5].iter().all(|&ok| ok) && (f.centre_sensor_rmse_px.is_none() || m[5]) {
            shares[6] += f.energy_share;
        }
    }
    let worst =
        |value: fn(&GhostTargetFigures) -> f64| bright.iter().map(value).fold(0.0, f64::max);
    let worst_bright = WorstOfBrightGhosts {
        sensor_rmse_px: worst(|f| f.sensor_rmse_px),
        sensor_p99_px: worst(|f| f.sensor_p99_px),
        sensor_max_px: worst(|f| f.sensor_max_px),
        validity_share: worst(|f| f.validity_share),
        tau_relative_rmse: worst(|f| f.tau_relative_rmse),
        between_over_centre: worst(|f| f.between_over_centre().unwrap_or(0.0)),
        centre_validity_share: worst(|f| f.centre_validity_share.unwrap_or(0.0)),
    };
    let bright_ghosts_meet_all = !bright.is_empty()
        && bright.iter().all(|f| {
            let m = meets(f);
            m[..5].iter().all(|&ok| ok) && (f.centre_sensor_rmse_px.is_none() || m[5])
        });
    let mut by_rmse: Vec<(f64, f64)> = figures
        .iter()
        .map(|f| (f.sensor_rmse_px, f.energy_share))
        .collect();
    by_rmse.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut cumulative = 0.0;
    let mut median = 0.0;
    for (rmse, share) in by_rmse {
        cumulative += share;
        median = rmse;
        if cumulative >= 0.5 {
            break;
        }
    }
    HeldOutSummary {
        targets,
        ghosts: figures.len(),
        bright_ghosts: bright.iter().map(|f| f.ghost).collect(),
        energy_meeting: EnergyMeetingTargets {
            sensor_rmse: shares[0],
            sensor_p99: shares[1],
            sensor_max: shares[2],
            validity: shares[3],
            tau: shares[4],
            between_over_centre: shares[5],
            all: shares[6],
        },
        bright_ghosts_meet_all,
        worst_bright,
        energy_weighted_median_rmse_px: median,
        per_ghost: figures,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::validation::held_out_error::SensorValidity;
    use crate::validation::output_error_statistics::OutputErrorStatistics;

    /// A centre validity that differs per ghost, to tell whose worst the summary takes.
    fn validity_at_centre(ghost: usize) -> f64 {
        0.001 * ghost as f64
    }

    fn figure(ghost: usize, energy: f64, rmse: f64, centre: f64) -> GhostTargetFigures {
        GhostTargetFigures {
            ghost: (ghost, 0),
            energy_share: energy,
            sensor_rmse_px: rmse,
            sensor_p99_px: 3.0 * rmse,
            sensor_max_px: 10.0 * rmse,
            validity_share: 0.001,
            tau_relative_rmse: 0.002,
            centre_sensor_rmse_px: Some(centre),
            centre_validity_share: Some(validity_at_centre(ghost)),
        }
    }

    #[test]
    fn bright_ghosts_carry_ninety_percent_and_shares_add_up() {
        let figures = vec![
            figure(1, 0.6, 0.05, 0.04),
            figure(2, 0.25, 0.2, 0.05),
            figure(3, 0.1, 0.01, 0.01),
            figure(4, 0.05, 5.0, 5.0),
        ];
        let s = summarize(figures, HeldOutTargets::default());
        assert_eq!(s.bright_ghosts, vec![(1, 0), (2, 0), (3, 0)]);
        // Ghost 2 misses RMSE (0.2 > 0.1), p99 (0.6 > 0.5) and between/centre (4 > 2).
        assert!((s.energy_meeting.sensor_rmse - 0.7).abs() < 1e-12);
        assert!((s.energy_meeting.sensor_max - 0.95).abs() < 1e-12);
        assert!((s.energy_meeting.between_over_centre - 0.75).abs() < 1e-12);
        assert!((s.energy_meeting.all - 0.7).abs() < 1e-12);
        assert!(!s.bright_ghosts_meet_all);
        assert!((s.worst_bright.sensor_rmse_px - 0.2).abs() < 1e-12);
        assert!((s.worst_bright.between_over_centre - 4.0).abs() < 1e-12);
        // Centre validity is the worst of the bright ghosts (3), not of ghost 4 beyond them.
        assert!((s.worst_bright.centre_validity_share - 0.003).abs() < 1e-15);
        // Energy-weighted median: sorted by RMSE 0.01 (0.1), 0.05 (0.6) → crosses 0.5 at 0.05.
        assert_eq!(s.energy_weighted_median_rmse_px, 0.05);
    }

    /// A held-out error of `ghost` with `rmse_px` and `lost` + `spurious` on the sensor.
    fn held_out(
        ghost: (usize, usize),
        rmse_px: f64,
        lost: f64,
        spurious: f64,
    ) -> GhostHeldOutError {
        let sensor_px = OutputErrorStatistics::of(&[rmse_px]);
        GhostHeldOutError {
            ghost,
            sensor_mm: sensor_px,
            sensor_px,
            aperture: Default::default(),
            tau_relative: Default::default(),
            rho: Default::default(),
            predicted_valid_traced_clipped: 0.0,
            predicted_invalid_traced_valid: 0.0,
            per_angle: Vec::new(),
            validity: Default::default(),
            sensor_validity: SensorValidity {
                traced_flux_mm2: 1.0,
                lost_share: lost,
                spurious_share: spurious,
                ..Default::default()
            },
            worst_ray: None,
            worst_validity_angle: None,
        }
    }

    #[test]
    fn centre_figures_come_from_the_same_ghost_at_the_centres() {
        let between = [
            held_out((3, 1), 0.4, 0.002, 0.001),
            held_out((5, 2), 0.1, 0.0, 0.0),
        ];
        let centres = [
            held_out((3, 1), 0.2, 0.0005, 0.0025),
            held_out((5, 2), 0.1, 0.0, 0.0),
        ];
        let figures = ghost_target_figures(&between, Some(&centres));
        let first = figures.iter().find(|f| f.ghost == (3, 1)).unwrap();
        assert!((first.validity_share - 0.003).abs() < 1e-15);
        assert!((first.centre_validity_share.unwrap() - 0.003).abs() < 1e-15);
        assert!((first.between_over_centre().unwrap() - 2.0).abs() < 1e-12);
        // A centre list of other ghosts (or none) gives no centre figures.
        let swapped = [centres[1].clone(), centres[0].clone()];
        let unmatched = ghost_target_figures(&between, Some(&swapped));
        assert!(unmatched.iter().all(|f| f.centre_validity_share.is_none()));
        assert!(ghost_target_figures(&between, None)
            .iter()
            .all(|f| f.centre_sensor_rmse_px.is_none() && f.centre_validity_share.is_none()));
    }
}
