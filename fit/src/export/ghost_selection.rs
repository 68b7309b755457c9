//! Which ghosts an asset ships: the dimmest ghosts are dropped while their summed peak
//! energy stays below the scene's threshold (so the light they would have added together,
//! at any angle of the scene, is below it), then the scene's cap keeps the brightest.

use serde::Serialize;

/// Why a ghost was left out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DropReason {
    /// Below the threshold, together with every dimmer dropped ghost.
    BelowThreshold,
    /// Beyond the scene's `max_ghosts`.
    OverGhostCap,
}

/// The decision for every ghost, in table order: `None` keeps it.
#[derive(Debug, Clone, PartialEq)]
pub struct GhostSelection {
    /// Per ghost, why it was dropped.
    pub dropped: Vec<Option<DropReason>>,
    /// The threshold in energy units (the scene's absolute level, or its share of the
    /// brightest ghost).
    pub threshold_energy: f64,
    /// The brightest ghost's peak energy.
    pub brightest_energy: f64,
    /// Summed peak energy of the ghosts dropped below the threshold.
    pub dropped_below_threshold_energy: f64,
}

/// Chooses the ghosts to drop from their peak `energies`: a relative threshold is a share
/// of the brightest; `max_ghosts` then keeps only that many of the brightest. Ties go to
/// the earlier ghost.
pub fn select_ghosts(
    energies: &[f64],
    relative: Option<f64>,
    absolute: Option<f64>,
    max_ghosts: Option<usize>,
) -> GhostSelection {
    let brightest = energies.iter().copied().fold(0.0, f64::max);
    let threshold_energy = match (relative, absolute) {
        (Some(share), _) => share * brightest,
        (None, Some(level)) => level,
        (None, None) => 0.0,
    };
    // Dimmest first; among equals the later ghost goes first.
    let mut order: Vec<usize> = (0..energies.len()).collect();
    order.sort_by(|&a, &b| energies[a].total_cmp(&energies[b]).then(b.cmp(&a)));
    let mut dropped = vec![None; energies.len()];
    let mut summed = 0.0;
    let mut kept_count = energies.len();
    for &ghost in &order {
        if summed + energies[ghost] < threshold_energy && kept_count > 1 {
            summed += energies[ghost];
            dropped[ghost] = Some(DropReason::BelowThreshold);
            kept_count -= 1;
        } else {
            break;
        }
    }
    if let Some(cap) = max_ghosts {
        for &ghost in &order {
            if kept_count <= cap.max(1) {
                break;
            }
            if dropped[ghost].is_none() {
                dropped[ghost] = Some(DropReason::OverGhostCap);
                kept_count -= 1;
            }
        }
    }
    GhostSelection {
        dropped,
        threshold_energy,
        brightest_energy: brightest,
        dropped_below_threshold_energy: summed,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dims_are_dropped_while_their_sum_stays_below_the_threshold() {
        let energies = [10.0, 0.02, 0.05, 3.0, 0.04];
        // 1 % of 10 = 0.1: 0.02 + 0.04 = 0.06 fits, adding 0.05 gives 0.11 and does not.
        let selection = select_ghosts(&energies, Some(0.01), None, None);
        let below = Some(DropReason::BelowThreshold);
        assert_eq!(selection.dropped, vec![None, below, None, None, below]);
        assert!((selection.dropped_below_threshold_energy - 0.06).abs() < 1e-12);
        assert!(selection.dropped_below_threshold_energy < selection.threshold_energy);
        let capped = select_ghosts(&energies, None, Some(0.0), Some(2));
        let cap = Some(DropReason::OverGhostCap);
        assert_eq!(capped.dropped, vec![None, cap, cap, None, cap]);
        assert_eq!(capped.dropped_below_threshold_energy, 0.0);
    }

    #[test]
    fn the_brightest_ghost_is_always_kept() {
        let selection = select_ghosts(&[1.0, 1.0], None, Some(100.0), None);
        assert_eq!(selection.dropped.iter().filter(|d| d.is_none()).count(), 1);
        assert_eq!(selection.dropped[0], None);
    }
}
