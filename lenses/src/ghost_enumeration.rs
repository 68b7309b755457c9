//! Which ghosts a lens has. A ghost is a pair (a, b), a > b, of reflecting interfaces: the
//! ray goes forward to a, reflects, travels back to b, reflects, and goes on to the sensor.
//! The aperture stop never reflects (DESIGN.md, "Ghosts").

use crate::optical_system::OpticalSystem;

/// A ghost: the two reflecting interfaces, 0-based lens-file indices counting the stop.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Ghost {
    /// The first reflection (the later interface), a > b.
    pub a: usize,
    /// The second reflection (the earlier interface).
    pub b: usize,
}

/// Which pairs to enumerate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum GhostRule {
    /// Both reflections on the same side of the aperture stop (the default; it gives the
    /// published counts 13/42/73/142/312 for the reference lenses).
    #[default]
    SameSideOfStop,
    /// Every pair of non-stop interfaces.
    AllPairs,
}

/// Every ghost of `system` under `rule`, ordered by (a, b).
pub fn enumerate_ghosts(system: &OpticalSystem, rule: GhostRule) -> Vec<Ghost> {
    let stop = system.stop_index;
    let reflecting: Vec<usize> = (0..system.interface_count())
        .filter(|&i| i != stop)
        .collect();
    let mut ghosts = Vec::new();
    for &a in &reflecting {
        for &b in reflecting.iter().filter(|&&b| b < a) {
            let same_side = (a < stop) == (b < stop);
            if rule == GhostRule::AllPairs || same_side {
                ghosts.push(Ghost { a, b });
            }
        }
    }
    ghosts
}
