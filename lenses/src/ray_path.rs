//! The sequence of interfaces a ray meets: the plain path, a ghost path, or the plain path
//! backwards. Each event is one interface met while travelling forward (+z) or backward.

use crate::ghost_enumeration::Ghost;

/// Travel direction along the axis when an interface is met.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Travel {
    /// Toward the sensor (+z).
    Forward,
    /// Toward the object (−z).
    Backward,
}

/// What happens at an interface.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interaction {
    /// The ray refracts (transmits) through it.
    Refract,
    /// The ray reflects off it (a ghost bounce).
    Reflect,
}

/// One interface met along a path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PathEvent {
    /// Interface index, 0-based, counting the stop.
    pub interface: usize,
    /// Direction of travel as the ray arrives.
    pub travel: Travel,
    /// Refraction or reflection.
    pub interaction: Interaction,
}

/// Where a path ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathEnd {
    /// The sensor plane.
    Sensor,
    /// A plane z = const in front of the lens (for reversed paths), mm.
    ObjectPlane(f64),
}

/// A sequential path through a lens.
#[derive(Debug, Clone, PartialEq)]
pub struct RayPath {
    /// The interfaces in the order met.
    pub events: Vec<PathEvent>,
    /// Where the ray ends.
    pub end: PathEnd,
    /// The ghost this path belongs to, if any.
    pub ghost: Option<Ghost>,
}

fn refract(interface: usize, travel: Travel) -> PathEvent {
    PathEvent {
        interface,
        travel,
        interaction: Interaction::Refract,
    }
}

fn reflect(interface: usize, travel: Travel) -> PathEvent {
    PathEvent {
        interface,
        travel,
        interaction: Interaction::Reflect,
    }
}

impl RayPath {
    /// Front to back through `interface_count` interfaces to the sensor.
    pub fn plain(interface_count: usize) -> RayPath {
        RayPath {
            events: (0..interface_count)
                .map(|i| refract(i, Travel::Forward))
                .collect(),
            end: PathEnd::Sensor,
            ghost: None,
        }
    }

    /// Forward to `a`, reflect, back to `b`, reflect, forward to the sensor.
    pub fn ghost(interface_count: usize, ghost: Ghost) -> RayPath {
        let Ghost { a, b } = ghost;
        let mut events = Vec::with_capacity(interface_count + 2 * (a - b));
        events.extend((0..a).map(|i| refract(i, Travel::Forward)));
        events.push(reflect(a, Travel::Forward));
        events.extend((b + 1..a).rev().map(|i| refract(i, Travel::Backward)));
        events.push(reflect(b, Travel::Backward));
        events.extend((b + 1..interface_count).map(|i| refract(i, Travel::Forward)));
        RayPath {
            events,
            end: PathEnd::Sensor,
            ghost: Some(ghost),
        }
    }

    /// Back to front, from behind the last interface to the plane z = `object_plane_z_mm`.
    pub fn plain_reversed(interface_count: usize, object_plane_z_mm: f64) -> RayPath {
        RayPath {
            events: (0..interface_count)
                .rev()
                .map(|i| refract(i, Travel::Backward))
                .collect(),
            end: PathEnd::ObjectPlane(object_plane_z_mm),
            ghost: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ghost_path_visits_interfaces_in_order() {
        let path = RayPath::ghost(5, Ghost { a: 3, b: 1 });
        let order: Vec<usize> = path.events.iter().map(|e| e.interface).collect();
        assert_eq!(order, vec![0, 1, 2, 3, 2, 1, 2, 3, 4]);
        let reflections: Vec<usize> = path
            .events
            .iter()
            .filter(|e| e.interaction == Interaction::Reflect)
            .map(|e| e.interface)
            .collect();
        assert_eq!(reflections, vec![3, 1]);
        assert_eq!(path.events[4].travel, Travel::Backward);
        assert_eq!(path.events[6].travel, Travel::Forward);
    }
}
