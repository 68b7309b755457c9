//! The estimated cost of a work item, the weight the partition balances: ghosts fitted ×
//! angle zones. Each ghost costs the same selection search and one coefficient fit per
//! zone (wavelengths and grid are the same for every item of a batch), so this ranks items
//! as their fit times do; it is not a time in seconds.

/// Estimated cost of fitting `ghosts` ghosts over `zones` zones (ghost-zones, unitless).
pub fn estimated_cost(ghosts: usize, zones: usize) -> u64 {
    (ghosts as u64).saturating_mul(zones as u64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cost_grows_with_ghosts_and_zones() {
        assert_eq!(estimated_cost(312, 241), 75_192);
        assert_eq!(estimated_cost(13, 2), 26);
        assert_eq!(estimated_cost(0, 81), 0);
        assert!(estimated_cost(73, 81) > estimated_cost(42, 81));
    }
}
