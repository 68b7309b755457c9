//! The fixed order of polynomial inputs and outputs in every table and dataset.

/// Number of outputs per ray, in the order of [`Output::ALL`].
pub const OUTPUT_COUNT: usize = 6;

/// Output names in storage order: `x_a, y_a, x_s, y_s, tau, rho`.
pub const OUTPUT_NAMES: [&str; OUTPUT_COUNT] = ["x_a", "y_a", "x_s", "y_s", "tau", "rho"];

/// Polynomial input names in exponent order: `x_p, y_p, r_p, 1 − r_p` (see
/// [`super::SamplingDomain::normalized_inputs`]).
pub const INPUT_NAMES: [&str; 4] = ["x_p", "y_p", "r_p", "one_minus_r_p"];

/// One predicted per-ray quantity; the discriminant is its storage index.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Output {
    /// `x_a`: x where the ray crosses the aperture stop, divided by the stop's
    /// semi-aperture (unitless; the round iris is the unit disk).
    ApertureX = 0,
    /// `y_a`: y at the aperture stop over the stop's semi-aperture (unitless).
    ApertureY = 1,
    /// `x_s`: x on the sensor plane, mm.
    SensorX = 2,
    /// `y_s`: y on the sensor plane, mm.
    SensorY = 3,
    /// `tau`: transmitted fraction (product of Fresnel transmittances and the two
    /// reflectances), unitless in [0, 1].
    Transmittance = 4,
    /// `rho`: largest ratio of ray height to clear semi-aperture over the interfaces the
    /// path crosses (unitless; > 1 means clipped).
    RelativeRadius = 5,
}

impl Output {
    /// Every output in storage order.
    pub const ALL: [Output; OUTPUT_COUNT] = [
        Output::ApertureX,
        Output::ApertureY,
        Output::SensorX,
        Output::SensorY,
        Output::Transmittance,
        Output::RelativeRadius,
    ];

    /// Storage index, 0..6.
    pub fn index(self) -> usize {
        self as usize
    }

    /// Short name as in [`OUTPUT_NAMES`].
    pub fn name(self) -> &'static str {
        OUTPUT_NAMES[self.index()]
    }

    /// Units of the output and of its fit RMSE.
    pub fn units(self) -> &'static str {
        match self {
            Output::ApertureX | Output::ApertureY => "stop semi-apertures",
            Output::SensorX | Output::SensorY => "mm",
            Output::Transmittance | Output::RelativeRadius => "unitless",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn storage_order_matches_the_names() {
        let names: Vec<&str> = Output::ALL.iter().map(|output| output.name()).collect();
        assert_eq!(names, ["x_a", "y_a", "x_s", "y_s", "tau", "rho"]);
        for (index, output) in Output::ALL.iter().enumerate() {
            assert_eq!(output.index(), index);
        }
    }
}
