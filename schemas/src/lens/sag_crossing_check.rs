//! Consecutive surfaces that cross inside their common clear aperture. Validation only
//! refuses a negative axial gap; a strongly curved surface can still pass through its
//! neighbour before the rim (the edge thickness goes negative). Such lenses still trace
//! (each ray meets the surfaces in path order) and three library lenses have such
//! crossings (fisheye-nikon10-5, nikon-28-75, wideangle-usp4310222), so this is a warning
//! that the commands print, not a rule.

use std::fmt;

use super::lens_file::LensFile;

/// Heights sampled from the axis to the rim of the smaller clear aperture.
const SAMPLED_HEIGHTS: usize = 65;

/// Two consecutive interfaces whose surfaces cross before the rim, at one zoom position.
#[derive(Debug, Clone, PartialEq)]
pub struct SagCrossing {
    /// The front interface (the back one is `front + 1`), 0-based in file order.
    pub front: usize,
    /// The zoom position (`None` for a prime lens).
    pub position: Option<String>,
    /// The most negative gap along z between the surfaces inside the smaller clear
    /// semi-aperture, mm (back surface minus front surface).
    pub min_gap_mm: f64,
    /// The height from the axis where that gap is reached, mm.
    pub at_height_mm: f64,
    /// The gap at the rim of the smaller clear semi-aperture, mm.
    pub rim_gap_mm: f64,
}

impl fmt::Display for SagCrossing {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "interface[{}] and interface[{}] cross inside the clear aperture",
            self.front,
            self.front + 1
        )?;
        if let Some(position) = &self.position {
            write!(f, " at zoom position `{position}`")?;
        }
        write!(
            f,
            ": gap {:.3} mm at {:.3} mm from the axis, {:.3} mm at the rim",
            self.min_gap_mm, self.at_height_mm, self.rim_gap_mm
        )
    }
}

/// Sag of a spherical surface of radius `radius_mm` (0 = flat) at height `height_mm`, mm,
/// positive toward the sensor.
fn sag_mm(radius_mm: f64, height_mm: f64) -> f64 {
    if radius_mm == 0.0 {
        return 0.0;
    }
    let under_root = (radius_mm * radius_mm - height_mm * height_mm).max(0.0);
    radius_mm - radius_mm.signum() * under_root.sqrt()
}

/// Every pair of consecutive interfaces of a validated `lens` whose surfaces cross before
/// the rim of the smaller clear aperture, at every zoom position.
pub fn find_sag_crossings(lens: &LensFile) -> Vec<SagCrossing> {
    let positions: Vec<Option<&str>> = match lens.position_names() {
        names if names.is_empty() => vec![None],
        names => names.into_iter().map(Some).collect(),
    };
    let mut crossings = Vec::new();
    for position in positions {
        for (front, pair) in lens.interfaces.windows(2).enumerate() {
            let (a, b) = (&pair[0], &pair[1]);
            let Some(thickness) = a.thickness_mm.at(position) else {
                continue;
            };
            let reach = a.semi_aperture_mm.min(b.semi_aperture_mm);
            let gap =
                |height: f64| thickness + sag_mm(b.radius_mm, height) - sag_mm(a.radius_mm, height);
            let (mut min_gap_mm, mut at_height_mm) = (f64::INFINITY, 0.0);
            for sample in 0..SAMPLED_HEIGHTS {
                let height = reach * sample as f64 / (SAMPLED_HEIGHTS - 1) as f64;
                let value = gap(height);
                if value < min_gap_mm {
                    (min_gap_mm, at_height_mm) = (value, height);
                }
            }
            if min_gap_mm < 0.0 {
                crossings.push(SagCrossing {
                    front,
                    position: position.map(str::to_string),
                    min_gap_mm,
                    at_height_mm,
                    rim_gap_mm: gap(reach),
                });
            }
        }
    }
    crossings
}
