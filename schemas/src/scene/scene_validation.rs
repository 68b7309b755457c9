//! The rules a scene file must satisfy. Every rule returns the first violation it finds,
//! naming the field path and the value; [`super::parse_scene_file`] adds the line.

use super::scene_file::{
    ColourMode, IrisShape, SceneFile, SCENE_FORMAT_NAME, SCENE_FORMAT_VERSION,
};
use crate::rule_violation::RuleViolation;
use crate::validated_toml::{require_finite, require_positive};

/// Largest output resolution per axis, pixels.
pub const MAX_RESOLUTION: u32 = 65_536;
/// Largest incidence angle a scene may reach, degrees (exclusive), as for table zones.
pub const MAX_SCENE_ANGLE_DEG: f64 = 90.0;
/// Allowed blade counts of a polygonal iris.
pub const BLADE_RANGE: std::ops::RangeInclusive<u32> = 3..=32;
/// Allowed wavelengths, nm (exclusive bounds).
pub const WAVELENGTH_RANGE_NM: [f64; 2] = [300.0, 1000.0];

/// Checks every rule; returns the first violation.
pub fn validate_scene_file(scene: &SceneFile) -> Result<(), RuleViolation> {
    validate_header(scene)?;
    validate_camera(scene)?;
    validate_angles(scene)?;
    validate_iris(scene)?;
    validate_colour(scene)?;
    validate_budget(scene)?;
    validate_threshold(scene)
}

fn validate_header(scene: &SceneFile) -> Result<(), RuleViolation> {
    if scene.format != SCENE_FORMAT_NAME {
        return Err(RuleViolation::new(
            "format",
            format!("{:?}", scene.format),
            format!("must be \"{SCENE_FORMAT_NAME}\""),
        ));
    }
    if scene.format_version != SCENE_FORMAT_VERSION {
        return Err(RuleViolation::new(
            "format_version",
            scene.format_version,
            format!("this flarefit reads scene format version {SCENE_FORMAT_VERSION}"),
        ));
    }
    if scene.name.trim().is_empty() {
        return Err(RuleViolation::new("name", "\"\"", "must not be empty"));
    }
    Ok(())
}

fn validate_camera(scene: &SceneFile) -> Result<(), RuleViolation> {
    require_positive("camera.sensor_width_mm", scene.camera.sensor_width_mm)?;
    require_positive("camera.sensor_height_mm", scene.camera.sensor_height_mm)?;
    for (axis, pixels) in scene.camera.resolution.iter().enumerate() {
        if !(1..=MAX_RESOLUTION).contains(pixels) {
            return Err(RuleViolation::new(
                format!("camera.resolution[{axis}]"),
                pixels,
                format!("must be 1 to {MAX_RESOLUTION} pixels"),
            ));
        }
    }
    Ok(())
}

fn validate_angles(scene: &SceneFile) -> Result<(), RuleViolation> {
    let angles = &scene.angles;
    match (angles.field_of_view_deg, angles.range_deg) {
        (Some(_), Some(range)) => {
            return Err(RuleViolation::new(
                "angles.range_deg",
                format!("{range:?}"),
                "give either field_of_view_deg (with margin_deg) or range_deg, not both",
            ))
        }
        (None, None) => {
            return Err(RuleViolation::new(
                "angles",
                "{}",
                "needs field_of_view_deg (with margin_deg) or range_deg",
            ))
        }
        (Some(fov), None) => {
            require_positive("angles.field_of_view_deg", fov)?;
            if fov >= 180.0 {
                return Err(RuleViolation::new(
                    "angles.field_of_view_deg",
                    fov,
                    "must be below 180 degrees",
                ));
            }
            if let Some(margin) = angles.margin_deg {
                require_finite("angles.margin_deg", margin)?;
                if margin < 0.0 {
                    return Err(RuleViolation::new(
                        "angles.margin_deg",
                        margin,
                        "must be ≥ 0",
                    ));
                }
            }
        }
        (None, Some(range)) => {
            if let Some(margin) = angles.margin_deg {
                return Err(RuleViolation::new(
                    "angles.margin_deg",
                    margin,
                    "only goes with field_of_view_deg; widen range_deg instead",
                ));
            }
            for (index, bound) in range.iter().enumerate() {
                let field = format!("angles.range_deg[{index}]");
                require_finite(&field, *bound)?;
                if !(0.0..MAX_SCENE_ANGLE_DEG).contains(bound) {
                    return Err(RuleViolation::new(
                        field,
                        bound,
                        "must be in [0, 90) degrees",
                    ));
                }
            }
            if range[0] > range[1] {
                return Err(RuleViolation::new(
                    "angles.range_deg",
                    format!("{range:?}"),
                    "the first angle must not be above the second",
                ));
            }
        }
    }
    let last = scene.angle_range_deg()[1];
    if last >= MAX_SCENE_ANGLE_DEG {
        return Err(RuleViolation::new(
            "angles.margin_deg",
            angles.margin_deg.unwrap_or(0.0),
            format!(
                "half the field of view plus the margin is {last} degrees; it must stay below 90"
            ),
        ));
    }
    Ok(())
}

fn validate_iris(scene: &SceneFile) -> Result<(), RuleViolation> {
    let iris = &scene.iris;
    match (iris.shape, iris.blades) {
        (IrisShape::Polygon, None) => {
            return Err(RuleViolation::new(
                "iris.shape",
                "\"polygon\"",
                "a polygonal iris needs `blades`",
            ))
        }
        (IrisShape::Polygon, Some(blades)) if !BLADE_RANGE.contains(&blades) => {
            return Err(RuleViolation::new(
                "iris.blades",
                blades,
                format!("must be {} to {}", BLADE_RANGE.start(), BLADE_RANGE.end()),
            ))
        }
        (IrisShape::Round, Some(blades)) => {
            return Err(RuleViolation::new(
                "iris.blades",
                blades,
                "only a polygonal iris has blades",
            ))
        }
        _ => {}
    }
    for (index, f_number) in iris.f_number_range.iter().enumerate() {
        require_positive(&format!("iris.f_number_range[{index}]"), *f_number)?;
    }
    if iris.f_number_range[0] > iris.f_number_range[1] {
        return Err(RuleViolation::new(
            "iris.f_number_range",
            format!("{:?}", iris.f_number_range),
            "the first f-number must not be above the second",
        ));
    }
    Ok(())
}

fn validate_colour(scene: &SceneFile) -> Result<(), RuleViolation> {
    let colour = &scene.colour;
    match (colour.mode, &colour.wavelengths_nm) {
        (ColourMode::Wavelengths, None) => Err(RuleViolation::new(
            "colour.mode",
            "\"wavelengths\"",
            "needs the list `wavelengths_nm`",
        )),
        (ColourMode::Wavelengths, Some(list)) => {
            if list.is_empty() {
                return Err(RuleViolation::new(
                    "colour.wavelengths_nm",
                    "[]",
                    "needs at least one wavelength",
                ));
            }
            for (index, wavelength) in list.iter().enumerate() {
                let field = format!("colour.wavelengths_nm[{index}]");
                require_finite(&field, *wavelength)?;
                let [low, high] = WAVELENGTH_RANGE_NM;
                if *wavelength <= low || *wavelength >= high {
                    return Err(RuleViolation::new(
                        field,
                        wavelength,
                        format!("must be between {low} and {high} nm"),
                    ));
                }
                if list[..index].contains(wavelength) {
                    return Err(RuleViolation::new(
                        field,
                        wavelength,
                        "repeats an earlier wavelength",
                    ));
                }
            }
            Ok(())
        }
        (_, Some(list)) => Err(RuleViolation::new(
            "colour.wavelengths_nm",
            format!("{list:?}"),
            "only goes with mode = \"wavelengths\"",
        )),
        (_, None) => Ok(()),
    }
}

fn validate_budget(scene: &SceneFile) -> Result<(), RuleViolation> {
    require_positive("budget.sensor_px", scene.budget.sensor_px)?;
    require_positive("budget.tau_relative", scene.budget.tau_relative)?;
    if scene.budget.tau_relative > 1.0 {
        return Err(RuleViolation::new(
            "budget.tau_relative",
            scene.budget.tau_relative,
            "must be at most 1 (it is relative to the ghost's peak τ)",
        ));
    }
    Ok(())
}

fn validate_threshold(scene: &SceneFile) -> Result<(), RuleViolation> {
    let threshold = &scene.threshold;
    match (threshold.relative, threshold.absolute) {
        (Some(_), Some(absolute)) => {
            return Err(RuleViolation::new(
                "threshold.absolute",
                absolute,
                "give either relative or absolute, not both",
            ))
        }
        (None, None) => {
            return Err(RuleViolation::new(
                "threshold",
                "{}",
                "needs `relative` (share of the brightest ghost) or `absolute`",
            ))
        }
        (Some(relative), None) => {
            require_finite("threshold.relative", relative)?;
            if !(0.0..1.0).contains(&relative) {
                return Err(RuleViolation::new(
                    "threshold.relative",
                    relative,
                    "must be in [0, 1)",
                ));
            }
        }
        (None, Some(absolute)) => {
            require_finite("threshold.absolute", absolute)?;
            if absolute < 0.0 {
                return Err(RuleViolation::new(
                    "threshold.absolute",
                    absolute,
                    "must be ≥ 0",
                ));
            }
        }
    }
    if threshold.max_ghosts == Some(0) {
        return Err(RuleViolation::new(
            "threshold.max_ghosts",
            0,
            "must be at least 1",
        ));
    }
    Ok(())
}
