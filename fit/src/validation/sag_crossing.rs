//! Surfaces whose sags cross inside their common clear aperture: lens validation only
//! checks the axial gap, so a strongly curved surface can pass through its neighbour
//! before the rim. This check flags such pairs (in the validation module, not in schemas,
//! because such lenses still trace: each ray meets the surfaces in path order).

use flarefit_lenses::OpticalSystem;
use serde::Serialize;

/// Two consecutive interfaces whose surfaces cross before the rim.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SagCrossing {
    /// The front interface (the back one is `front + 1`).
    pub front: usize,
    /// The most negative gap z_back(h) − z_front(h) inside the smaller clear aperture, mm.
    pub min_gap_mm: f64,
    /// The height where that happens, mm.
    pub at_height_mm: f64,
}

/// Every consecutive pair of interfaces of `system` (the stop counts as a flat surface)
/// whose gap along z becomes negative at some height up to the smaller of their clear
/// semi-apertures, sampled at `samples` heights.
pub fn find_sag_crossings(system: &OpticalSystem, samples: usize) -> Vec<SagCrossing> {
    let samples = samples.max(2);
    let mut crossings = Vec::new();
    for front in 0..system.interface_count().saturating_sub(1) {
        let (a, b) = (&system.interfaces[front], &system.interfaces[front + 1]);
        let reach = a.semi_aperture_mm.min(b.semi_aperture_mm);
        let mut worst = (f64::INFINITY, 0.0);
        for i in 0..samples {
            let h = reach * i as f64 / (samples - 1) as f64;
            let gap = (b.vertex_z_mm + system.sag_mm(front + 1, h))
                - (a.vertex_z_mm + system.sag_mm(front, h));
            if gap < worst.0 {
                worst = (gap, h);
            }
        }
        if worst.0 < 0.0 {
            crossings.push(SagCrossing {
                front,
                min_gap_mm: worst.0,
                at_height_mm: worst.1,
            });
        }
    }
    crossings
}
