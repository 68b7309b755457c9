//! The per-frame consistency check. Every frame has more visible known foods
//! than a method needs, so the foods an estimate does not rest on are an
//! independent check of it: their known global positions must agree with
//! where the frame's map puts them. A chain of locations that has drifted
//! (each food placed from foods that were themselves placed with error) shows
//! up as disagreement between foods located at different times, long before
//! the truth is available.

use crate::geometry::Vec3;
use crate::locate::{FrameMap, VisibleKnownFood};

/// Largest distance (length unit) between a visible known food's known
/// global position and `map`'s image of its local position, over the foods
/// not in `references`; over all of them when every one is a reference.
pub fn consistency_residual(
    map: &FrameMap,
    visible: &[VisibleKnownFood],
    references: &[u64],
) -> f64 {
    let largest_over = |include: &dyn Fn(&VisibleKnownFood) -> bool| {
        visible
            .iter()
            .filter(|v| include(v))
            .map(|v| (map.to_global(&v.local) - v.global).norm())
            .fold(
                0.0f64,
                |m, d| if d.is_nan() { f64::INFINITY } else { m.max(d) },
            )
    };
    if visible.iter().all(|v| references.contains(&v.item)) {
        largest_over(&|_| true)
    } else {
        largest_over(&|v| !references.contains(&v.item))
    }
}

/// RMS distance (length unit) of the visible known foods from their
/// centroid, in the body frame: the scale the residual is compared with.
pub fn local_spread(visible: &[VisibleKnownFood]) -> f64 {
    if visible.is_empty() {
        return 0.0;
    }
    let n = visible.len() as f64;
    let centroid = visible.iter().map(|v| v.local).sum::<Vec3>() / n;
    (visible
        .iter()
        .map(|v| (v.local - centroid).norm_squared())
        .sum::<f64>()
        / n)
        .sqrt()
}
