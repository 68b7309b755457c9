//! The fixed order of polynomial inputs and outputs in every table and dataset.

/// Number of outputs per ray, in the order of [`Output::ALL`].
pub const OUTPUT_COUNT: usize = 9;

/// Number of rim-ratio outputs (`rho_sq_1` … `rho_sq_3`, `rho_sq_rest`, squared ratios of ray
/// height to clear semi-aperture): a ray is clipped by a lens rim when any of them exceeds 1,
/// so its relative radius ρ is the square root of their maximum.
pub const RIM_RATIO_COUNT: usize = 4;

/// Number of rim-ratio outputs with one rim each (all but `rho_sq_rest`).
pub const DEDICATED_RIM_COUNT: usize = RIM_RATIO_COUNT - 1;

/// Storage index of the first rim-ratio output; the others follow it.
pub const FIRST_RIM_RATIO_OUTPUT: usize = 5;

/// Output names in storage order: `x_a, y_a, x_s, y_s, tau, rho_sq_1, rho_sq_2, rho_sq_3,
/// rho_sq_rest`.
pub const OUTPUT_NAMES: [&str; OUTPUT_COUNT] = [
    "x_a",
    "y_a",
    "x_s",
    "y_s",
    "tau",
    "rho_sq_1",
    "rho_sq_2",
    "rho_sq_3",
    "rho_sq_rest",
];

/// ρ² of a ray from its outputs (in storage order): the largest of its squared rim ratios.
/// The maximum is taken at run time rather than fitted: ρ over the pupil is a kinked maximum
/// of smooth per-rim ratios, and a polynomial fitted to the kink crosses 1 where the tracer
/// does not. Squared, each rim's ratio is smooth even where the ray crosses that interface
/// on the axis, where the ratio itself has a cone.
pub fn largest_rim_ratio_squared<S: PartialOrd + Copy>(outputs: &[S; OUTPUT_COUNT]) -> S {
    let mut largest = outputs[FIRST_RIM_RATIO_OUTPUT];
    for &ratio in &outputs[FIRST_RIM_RATIO_OUTPUT + 1..] {
        // NaN stays NaN: a NaN first ratio never compares, and a later one replaces it.
        if ratio > largest || ratio != ratio {
            largest = ratio;
        }
    }
    largest
}

/// The relative radius ρ of a ray from its outputs: the square root of
/// [`largest_rim_ratio_squared`], 0 where a fitted square dips below 0, NaN where an output
/// is NaN.
pub fn relative_radius_of(outputs: &[f64; OUTPUT_COUNT]) -> f64 {
    let squared = largest_rim_ratio_squared(outputs);
    if squared < 0.0 {
        0.0
    } else {
        squared.sqrt()
    }
}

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
    /// `rho_sq_1`: largest squared ratio of ray height to clear semi-aperture over the
    /// ghost's first rim group, the lens rim that decides most of its clipped edge
    /// (unitless; > 1 means clipped). Which rims form each group is chosen per ghost when it
    /// is fitted.
    RimRatioFirst = 5,
    /// `rho_sq_2`: the same over the ghost's second rim group, the rim deciding most of the
    /// rest of its edge (unitless).
    RimRatioSecond = 6,
    /// `rho_sq_3`: the same over the ghost's third rim group (unitless).
    RimRatioThird = 7,
    /// `rho_sq_rest`: the same over every other rim the path crosses (unitless).
    RimRatioRest = 8,
}

impl Output {
    /// Every output in storage order.
    pub const ALL: [Output; OUTPUT_COUNT] = [
        Output::ApertureX,
        Output::ApertureY,
        Output::SensorX,
        Output::SensorY,
        Output::Transmittance,
        Output::RimRatioFirst,
        Output::RimRatioSecond,
        Output::RimRatioThird,
        Output::RimRatioRest,
    ];

    /// The rim-ratio outputs, in storage order.
    pub const RIM_RATIOS: [Output; RIM_RATIO_COUNT] = [
        Output::RimRatioFirst,
        Output::RimRatioSecond,
        Output::RimRatioThird,
        Output::RimRatioRest,
    ];

    /// Whether this output is a squared rim ratio (compared with 1 at run time, through
    /// [`largest_rim_ratio_squared`]).
    pub fn is_rim_ratio(self) -> bool {
        self.index() >= FIRST_RIM_RATIO_OUTPUT
    }

    /// Storage index, 0..9.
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
            Output::Transmittance
            | Output::RimRatioFirst
            | Output::RimRatioSecond
            | Output::RimRatioThird
            | Output::RimRatioRest => "unitless",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn storage_order_matches_the_names() {
        let names: Vec<&str> = Output::ALL.iter().map(|output| output.name()).collect();
        assert_eq!(
            names,
            [
                "x_a",
                "y_a",
                "x_s",
                "y_s",
                "tau",
                "rho_sq_1",
                "rho_sq_2",
                "rho_sq_3",
                "rho_sq_rest"
            ]
        );
        for (index, output) in Output::ALL.iter().enumerate() {
            assert_eq!(output.index(), index);
            assert_eq!(output.is_rim_ratio(), Output::RIM_RATIOS.contains(output));
        }
        assert_eq!(Output::RIM_RATIOS[0].index(), FIRST_RIM_RATIO_OUTPUT);
    }

    #[test]
    fn relative_radius_is_the_root_of_the_largest_squared_rim_ratio() {
        let outputs = |rims: [f64; RIM_RATIO_COUNT]| {
            let mut o = [0.5; OUTPUT_COUNT];
            o[FIRST_RIM_RATIO_OUTPUT..].copy_from_slice(&rims);
            o
        };
        assert_eq!(
            largest_rim_ratio_squared(&outputs([0.2, 1.69, 0.81, 0.0])),
            1.69
        );
        assert_eq!(relative_radius_of(&outputs([0.2, 1.69, 0.81, 0.0])), 1.3);
        assert_eq!(relative_radius_of(&outputs([1.21, 0.0, 0.0, 0.0])), 1.1);
        assert_eq!(relative_radius_of(&outputs([0.01, 0.04, 0.49, 0.0])), 0.7);
        assert_eq!(relative_radius_of(&outputs([-0.01, -0.02, -0.5, 0.0])), 0.0);
        assert!(relative_radius_of(&outputs([f64::NAN, 0.2, 0.7, 0.0])).is_nan());
        assert!(relative_radius_of(&outputs([0.2, f64::NAN, 0.7, 0.0])).is_nan());
    }
}
