//! Where a fit's time goes: the per-phase breakdown `flarefit fit` and `flarefit bench fit`
//! print. Probe, selection, zone solves and write are wall seconds and add up to the fit's
//! time; tracing the training grids happens inside selection and zone solves, in parallel,
//! so it is given in thread-seconds (work summed over threads) beside them.

/// Seconds per phase of one lens fit.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FitPhases {
    /// Choosing the zone grid (`zones.refine`): probing every ghost's even zones and
    /// tracing each interval's midpoint error, wall s.
    pub zone_refinement_s: f64,
    /// Probing the sampling domains the zone refinement did not probe (all tracing), wall s.
    pub probe_s: f64,
    /// Choosing each output's monomials on the selection zones (their grids traced
    /// included), wall s.
    pub selection_s: f64,
    /// Fitting every zone's coefficients (their grids traced included), wall s.
    pub zone_solves_s: f64,
    /// Tracing the training grids (inside selection and zone solves), thread-seconds.
    pub grid_trace_thread_s: f64,
    /// Encoding and writing the table and its sidecar, wall s (0 where nothing is written).
    pub write_s: f64,
}

impl FitPhases {
    /// The sum of the wall phases, s.
    pub fn wall_s(&self) -> f64 {
        self.zone_refinement_s + self.probe_s + self.selection_s + self.zone_solves_s + self.write_s
    }

    /// One line: every phase with its share of the wall phases, and the tracing work as
    /// wall seconds on `threads` threads.
    pub fn summary(&self, threads: usize) -> String {
        let total = self.wall_s().max(f64::MIN_POSITIVE);
        let share = |s: f64| 100.0 * s / total;
        format!(
            "zone refinement {:.1} s ({:.0} %), probe {:.1} s ({:.0} %), selection {:.1} s ({:.0} %), zone solves {:.1} s ({:.0} %), \
             write {:.2} s; grid tracing inside selection and zones {:.1} thread-s (≈ {:.1} s on \
             {threads} threads)",
            self.zone_refinement_s,
            share(self.zone_refinement_s),
            self.probe_s,
            share(self.probe_s),
            self.selection_s,
            share(self.selection_s),
            self.zone_solves_s,
            share(self.zone_solves_s),
            self.write_s,
            self.grid_trace_thread_s,
            self.grid_trace_thread_s / threads.max(1) as f64
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_names_every_phase_and_the_wall_sum_adds_them() {
        let phases = FitPhases {
            zone_refinement_s: 2.0,
            probe_s: 1.0,
            selection_s: 2.0,
            zone_solves_s: 4.0,
            grid_trace_thread_s: 8.0,
            write_s: 1.0,
        };
        assert_eq!(phases.wall_s(), 10.0);
        let line = phases.summary(2);
        for part in [
            "zone refinement 2.0 s (20 %)",
            "probe 1.0 s (10 %)",
            "selection 2.0 s (20 %)",
            "zone solves 4.0 s (40 %)",
            "write 1.00 s",
            "8.0 thread-s (≈ 4.0 s on 2 threads)",
        ] {
            assert!(line.contains(part), "{part} missing from {line}");
        }
    }
}
