//! Which rim-ratio output each lens rim reports to.
//!
//! A ghost's rays are clipped where the ray height reaches a rim's clear semi-aperture at
//! any interface it crosses. The largest of those ratios, ρ, is a maximum over interfaces:
//! smooth where one rim decides and kinked where the deciding rim changes, and a polynomial
//! fitted to the kink crosses 1 where the tracer does not. The tracer therefore reports the
//! largest ratio per *group* of rims: the rims that decide most of a ghost's clipped edge get
//! a group each, the others share the last one, and the runtime takes the maximum of the
//! fitted group ratios, which keeps the kink between the dedicated rims exact.

/// Number of rim groups, and of the rim-ratio outputs of a traced ray.
pub const RIM_GROUP_COUNT: usize = 4;

/// Index of the group every rim without a dedicated group reports to.
pub const SHARED_RIM_GROUP: usize = RIM_GROUP_COUNT - 1;

/// The rim group of every interface of a system (the stop's entry is unused: the stop is
/// judged by (x_a, y_a)).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct RimGroups {
    group_of_interface: Vec<u8>,
}

impl RimGroups {
    /// Every rim in the shared group: ρ_rest is the old single ρ, the dedicated ratios are 0.
    pub fn shared(interface_count: usize) -> RimGroups {
        RimGroups {
            group_of_interface: vec![SHARED_RIM_GROUP as u8; interface_count],
        }
    }

    /// `dedicated[k]` (an interface index) reports to group k, every other rim to the shared
    /// group. At most `RIM_GROUP_COUNT − 1` dedicated rims are used; later ones, repeats and
    /// indices beyond the system are left in the shared group.
    pub fn with_dedicated(interface_count: usize, dedicated: &[usize]) -> RimGroups {
        let mut groups = RimGroups::shared(interface_count);
        let mut next = 0;
        for &interface in dedicated {
            if next == SHARED_RIM_GROUP {
                break;
            }
            match groups.group_of_interface.get_mut(interface) {
                Some(group) if *group == SHARED_RIM_GROUP as u8 => {
                    *group = next as u8;
                    next += 1;
                }
                _ => {}
            }
        }
        groups
    }

    /// The group of `interface`'s rim (the shared group for an index beyond the system).
    pub fn group_of(&self, interface: usize) -> usize {
        self.group_of_interface
            .get(interface)
            .map_or(SHARED_RIM_GROUP, |&g| g as usize)
    }

    /// The interface of each dedicated group, in group order (`None`: no rim in it).
    pub fn dedicated(&self) -> [Option<usize>; SHARED_RIM_GROUP] {
        let mut dedicated = [None; SHARED_RIM_GROUP];
        for (interface, &group) in self.group_of_interface.iter().enumerate() {
            if let Some(slot) = dedicated.get_mut(group as usize) {
                *slot = Some(interface);
            }
        }
        dedicated
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dedicated_rims_take_the_first_groups_and_the_rest_share_the_last() {
        let groups = RimGroups::with_dedicated(6, &[4, 4, 9, 1, 2, 3]);
        assert_eq!(groups.group_of(4), 0);
        assert_eq!(groups.group_of(1), 1);
        assert_eq!(groups.group_of(2), 2);
        for interface in [0, 3, 5, 9] {
            assert_eq!(groups.group_of(interface), SHARED_RIM_GROUP);
        }
        assert_eq!(groups.dedicated(), [Some(4), Some(1), Some(2)]);
        assert_eq!(RimGroups::shared(3).dedicated(), [None; SHARED_RIM_GROUP]);
        assert_eq!(
            RimGroups::with_dedicated(3, &[2]).dedicated(),
            [Some(2), None, None]
        );
    }
}
