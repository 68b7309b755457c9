//! How many (ghost, zone) fits were flagged, by cause, for the fit report.

use flarefit_schemas::coefficient_table::ZoneFlag;

/// Flagged zones by cause, summed over ghosts (one count per ghost and zone).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct FlaggedZoneCounts {
    /// Fitted normally.
    pub ok: usize,
    /// Fitted from few valid rays (a ghost entering or leaving the sensor or the rims).
    pub few_valid_samples: usize,
    /// A least-squares system was ill conditioned.
    pub ill_conditioned: usize,
    /// No valid rays: coefficients copied from a neighbouring zone (the ghost's continuation,
    /// or τ = 0 further out).
    pub used_neighbour: usize,
    /// Of `used_neighbour`, the zones holding the ghost's continuation (fitted on its
    /// unclipped rays past a lit edge); the others are dark copies.
    pub continued: usize,
    /// Fitted with Tikhonov regularization.
    pub regularized: usize,
}

impl FlaggedZoneCounts {
    /// The counts of `flags`, one per zone.
    pub fn of(flags: &[ZoneFlag]) -> FlaggedZoneCounts {
        let mut counts = FlaggedZoneCounts::default();
        for flag in flags {
            match flag {
                ZoneFlag::Ok => counts.ok += 1,
                ZoneFlag::FewValidSamples { .. } => counts.few_valid_samples += 1,
                ZoneFlag::IllConditioned { .. } => counts.ill_conditioned += 1,
                ZoneFlag::UsedNeighbour { .. } => counts.used_neighbour += 1,
                ZoneFlag::Regularized { .. } => counts.regularized += 1,
            }
        }
        counts
    }

    /// The sum of two counts.
    pub fn plus(self, other: FlaggedZoneCounts) -> FlaggedZoneCounts {
        FlaggedZoneCounts {
            ok: self.ok + other.ok,
            few_valid_samples: self.few_valid_samples + other.few_valid_samples,
            ill_conditioned: self.ill_conditioned + other.ill_conditioned,
            used_neighbour: self.used_neighbour + other.used_neighbour,
            continued: self.continued + other.continued,
            regularized: self.regularized + other.regularized,
        }
    }

    /// Zones with any flag but `Ok`.
    pub fn flagged(&self) -> usize {
        self.few_valid_samples + self.ill_conditioned + self.used_neighbour + self.regularized
    }

    /// One line for the fit report: what was flagged out of how many ghost-zones, by cause.
    pub fn describe(&self) -> String {
        let total = self.ok + self.flagged();
        format!(
            "{} of {total} ghost-zones flagged: {} with no valid rays ({} holding the ghost's continuation past a lit edge, {} dark copies of a neighbour beyond it), {} fitted from few valid rays, {} ill conditioned, {} regularized",
            self.flagged(),
            self.used_neighbour,
            self.continued,
            self.used_neighbour.saturating_sub(self.continued),
            self.few_valid_samples,
            self.ill_conditioned,
            self.regularized
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_split_by_cause_and_add_up() {
        let flags = [
            ZoneFlag::Ok,
            ZoneFlag::UsedNeighbour { zone: 0 },
            ZoneFlag::UsedNeighbour { zone: 1 },
            ZoneFlag::FewValidSamples {
                valid_fraction: 0.01,
            },
            ZoneFlag::Regularized { lambda: 1e-6 },
            ZoneFlag::IllConditioned { condition: 1e9 },
            ZoneFlag::Ok,
        ];
        let mut counts = FlaggedZoneCounts::of(&flags);
        assert_eq!(counts.continued, 0);
        counts.continued = 1;
        assert_eq!(counts.ok, 2);
        assert_eq!(counts.used_neighbour, 2);
        assert_eq!(counts.flagged(), 5);
        let doubled = counts.plus(counts);
        assert_eq!(doubled.flagged(), 10);
        assert_eq!(doubled.continued, 2);
        assert_eq!(doubled.ok + doubled.flagged(), 2 * flags.len());
        let line = counts.describe();
        assert!(
            line.starts_with("5 of 7 ghost-zones flagged: 2 with no valid rays"),
            "{line}"
        );
        assert!(
            line.contains("(1 holding the ghost's continuation past a lit edge, 1 dark copies"),
            "{line}"
        );
        assert!(
            line.contains("1 fitted from few valid rays, 1 ill conditioned, 1 regularized"),
            "{line}"
        );
    }
}
