//! Parsers of command-line values shared by the commands (`value_parser`s and the
//! `--iris` syntax). Each refuses what it cannot use with the value echoed.

use anyhow::{anyhow, Result};
use flarefit_runtime::{InterpolationMode, Iris};
use flarefit_schemas::error_text::echo_value;
use flarefit_schemas::input_limits::MAX_SHEET_FRAMES;

/// The zone blend of a command's `--linear` switch: linear with it, the default cubic
/// without.
pub fn interpolation_mode(linear: bool) -> InterpolationMode {
    if linear {
        InterpolationMode::Linear
    } else {
        InterpolationMode::default()
    }
}

/// Parses `1920x1080`.
pub fn parse_resolution(text: &str) -> Result<[u32; 2], String> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{text}`: expected WIDTHxHEIGHT, like 1920x1080"))?;
    let parse = |part: &str| {
        part.trim()
            .parse::<u32>()
            .ok()
            .filter(|v| (1..=16384).contains(v))
            .ok_or_else(|| format!("`{text}`: sizes must be 1 to 16384 pixels"))
    };
    Ok([parse(w)?, parse(h)?])
}

/// Parses a finite number (`nan` and `inf` are refused).
pub fn parse_finite(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(value) if value.is_finite() => Ok(value),
        _ => Err(format!("`{}`: expected a finite number", echo_value(text))),
    }
}

/// Parses `--exposure`: a finite f32 greater than 0.
pub fn parse_exposure(text: &str) -> Result<f32, String> {
    match text.trim().parse::<f32>() {
        Ok(value) if value.is_finite() && value > 0.0 => Ok(value),
        _ => Err(format!(
            "`{}`: the exposure must be a finite number greater than 0",
            echo_value(text)
        )),
    }
}

/// Parses `--intensity`: a finite f32 of at least 0.
pub fn parse_intensity(text: &str) -> Result<f32, String> {
    match text.trim().parse::<f32>() {
        Ok(value) if value.is_finite() && value >= 0.0 => Ok(value),
        _ => Err(format!(
            "`{}`: the intensity must be a finite number ≥ 0",
            echo_value(text)
        )),
    }
}

/// Parses `--sheet-count`: 1 to [`MAX_SHEET_FRAMES`] frames.
pub fn parse_sheet_count(text: &str) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(count) if (1..=MAX_SHEET_FRAMES).contains(&count) => Ok(count),
        _ => Err(format!(
            "`{}`: a sheet has 1 to {MAX_SHEET_FRAMES} frames",
            echo_value(text)
        )),
    }
}

/// Parses the `--iris` value.
pub fn parse_iris(text: &str) -> Result<Iris> {
    if text.eq_ignore_ascii_case("round") {
        return Ok(Iris::Round);
    }
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let number = |i: usize, default: f32| -> Result<f32> {
        parts.get(i).map_or(Ok(default), |p| {
            p.parse::<f32>()
                .map_err(|_| anyhow!("--iris `{text}`: `{p}` is not a number"))
        })
    };
    let blades: u32 = parts[0].parse().map_err(|_| {
        anyhow!("--iris `{text}`: expected `round` or BLADES[,ROTATION_DEG[,ROUNDNESS]]")
    })?;
    Ok(Iris::Polygon {
        blades,
        rotation_deg: number(1, 0.0)?,
        roundness: number(2, 0.0)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resolutions_and_irises_parse_or_explain() {
        assert_eq!(parse_resolution("1920x1080"), Ok([1920, 1080]));
        assert_eq!(parse_resolution("256X144"), Ok([256, 144]));
        assert!(parse_resolution("1920")
            .unwrap_err()
            .contains("WIDTHxHEIGHT"));
        assert!(parse_resolution("0x10").is_err());
        assert_eq!(parse_iris("round").unwrap(), Iris::Round);
        assert_eq!(
            parse_iris("7,12.5,0.25").unwrap(),
            Iris::Polygon {
                blades: 7,
                rotation_deg: 12.5,
                roundness: 0.25
            }
        );
        assert!(parse_iris("seven").is_err());
    }
}
