//! The byte stream that stores a ghost's coefficients on disk.
//!
//! Coefficients are written series by series: for each wavelength, output and term, the
//! values of all zones in order. Coefficients vary smoothly with the incidence angle, so
//! each quantized integer `q_z` is predicted linearly from the two zones before it
//! (`2 q_{z−1} − q_{z−2}`; `q_{z−1}` for the second zone, 0 for the first) and only the
//! residual is written, zigzag-mapped to an unsigned integer and LEB128-encoded (7 bits per
//! byte, high bit = more bytes follow). Outputs with step 0 (lossless) write each f32
//! coefficient as its 4 little-endian bytes instead, with no prediction.
//!
//! The decoder is the exact inverse. It refuses, with a message, a stream that ends early,
//! has bytes left over, encodes an integer longer than 10 bytes or overflows i64; the
//! caller bounds the value count by the stream length (every value takes at least one
//! byte) before allocating.

use super::coefficient_quantization::{dequantized, quantized_integer};

/// How the flat `[zone][wavelength][output][term]` coefficient array is laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CoefficientLayout {
    /// Zones (the series length).
    pub zones: usize,
    /// Wavelengths.
    pub wavelengths: usize,
    /// Terms of all outputs together (one system's length).
    pub total_terms: usize,
}

impl CoefficientLayout {
    /// Number of coefficients.
    pub fn count(&self) -> usize {
        self.zones
            .saturating_mul(self.wavelengths)
            .saturating_mul(self.total_terms)
    }

    /// Flat index of series `(wavelength, position)` at `zone`, where `position` counts
    /// the terms of all outputs.
    fn index(&self, zone: usize, wavelength: usize, position: usize) -> usize {
        (zone * self.wavelengths + wavelength) * self.total_terms + position
    }
}

/// Encodes `coefficients` (laid out by `layout`) with `step_of_position[p]`, the step of
/// the output that term position `p` belongs to. Every coefficient of a positive step must
/// already lie on its grid (see `requantize`); otherwise it is stored rounded.
pub fn encode_coefficient_stream(
    coefficients: &[f32],
    layout: CoefficientLayout,
    step_of_position: &[f32],
) -> Vec<u8> {
    let mut bytes = Vec::with_capacity(coefficients.len() * 2);
    for wavelength in 0..layout.wavelengths {
        for (position, &step) in step_of_position.iter().enumerate() {
            let mut history = [0i64; 2];
            for zone in 0..layout.zones {
                let value = coefficients[layout.index(zone, wavelength, position)];
                if step == 0.0 {
                    bytes.extend_from_slice(&value.to_le_bytes());
                    continue;
                }
                let q = quantized_integer(value, step);
                let residual = q.wrapping_sub(prediction(zone, history));
                write_varint(&mut bytes, zigzag(residual));
                history = [history[1], q];
            }
        }
    }
    bytes
}

/// Decodes a stream written by [`encode_coefficient_stream`] for the same layout and steps.
pub fn decode_coefficient_stream(
    bytes: &[u8],
    layout: CoefficientLayout,
    step_of_position: &[f32],
) -> Result<Vec<f32>, String> {
    if step_of_position.len() != layout.total_terms {
        return Err(format!(
            "{} term steps for {} terms",
            step_of_position.len(),
            layout.total_terms
        ));
    }
    if layout.count() > bytes.len() {
        return Err(format!(
            "{} coefficients cannot fit in a stream of {} bytes",
            layout.count(),
            bytes.len()
        ));
    }
    let mut coefficients = vec![0.0f32; layout.count()];
    let mut cursor = 0usize;
    for wavelength in 0..layout.wavelengths {
        for (position, &step) in step_of_position.iter().enumerate() {
            let mut history = [0i64; 2];
            for zone in 0..layout.zones {
                let slot = &mut coefficients[layout.index(zone, wavelength, position)];
                if step == 0.0 {
                    let raw = bytes
                        .get(cursor..cursor + 4)
                        .ok_or_else(|| "coefficient stream ends early".to_string())?;
                    *slot = f32::from_le_bytes([raw[0], raw[1], raw[2], raw[3]]);
                    cursor += 4;
                    continue;
                }
                let value = unzigzag(read_varint(bytes, &mut cursor)?);
                let q = prediction(zone, history)
                    .checked_add(value)
                    .ok_or_else(|| "coefficient integer overflows".to_string())?;
                *slot = dequantized(q, step);
                history = [history[1], q];
            }
        }
    }
    if cursor != bytes.len() {
        return Err(format!(
            "{} bytes left over after the coefficients",
            bytes.len() - cursor
        ));
    }
    Ok(coefficients)
}

/// Linear prediction of zone `zone` from the two integers before it (`history[1]` is the
/// previous zone's).
fn prediction(zone: usize, history: [i64; 2]) -> i64 {
    match zone {
        0 => 0,
        1 => history[1],
        _ => history[1].saturating_mul(2).saturating_sub(history[0]),
    }
}

fn zigzag(value: i64) -> u64 {
    ((value << 1) ^ (value >> 63)) as u64
}

fn unzigzag(value: u64) -> i64 {
    ((value >> 1) as i64) ^ -((value & 1) as i64)
}

fn write_varint(bytes: &mut Vec<u8>, mut value: u64) {
    while value >= 0x80 {
        bytes.push((value as u8) | 0x80);
        value >>= 7;
    }
    bytes.push(value as u8);
}

fn read_varint(bytes: &[u8], cursor: &mut usize) -> Result<u64, String> {
    let mut value = 0u64;
    for shift in (0..70).step_by(7) {
        let byte = *bytes
            .get(*cursor)
            .ok_or_else(|| "coefficient stream ends early".to_string())?;
        *cursor += 1;
        if shift == 63 && byte > 1 {
            return Err("coefficient integer longer than 64 bits".into());
        }
        value |= ((byte & 0x7f) as u64) << shift;
        if byte & 0x80 == 0 {
            return Ok(value);
        }
    }
    Err("coefficient integer longer than 10 bytes".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layout() -> CoefficientLayout {
        CoefficientLayout {
            zones: 61,
            wavelengths: 2,
            total_terms: 3,
        }
    }

    fn smooth_coefficients(steps: &[f32]) -> Vec<f32> {
        let layout = layout();
        let mut values = vec![0.0; layout.count()];
        for zone in 0..layout.zones {
            for wavelength in 0..layout.wavelengths {
                for (position, &step) in steps.iter().enumerate() {
                    let exact =
                        3.0 * (zone as f32 * 0.01 + position as f32).sin() - wavelength as f32;
                    values[layout.index(zone, wavelength, position)] = if step == 0.0 {
                        exact
                    } else {
                        dequantized(quantized_integer(exact, step), step)
                    };
                }
            }
        }
        values
    }

    #[test]
    fn streams_round_trip_bit_for_bit_with_lossless_and_quantized_outputs() {
        let steps = [1e-5, 0.0, 2.5e-3];
        let values = smooth_coefficients(&steps);
        let bytes = encode_coefficient_stream(&values, layout(), &steps);
        let decoded = decode_coefficient_stream(&bytes, layout(), &steps).unwrap();
        let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&decoded), bits(&values));
    }

    #[test]
    fn smooth_series_take_fewer_bytes_than_f32() {
        let steps = [1e-5, 1e-5, 1e-5];
        let bytes = encode_coefficient_stream(&smooth_coefficients(&steps), layout(), &steps);
        assert!(
            bytes.len() * 2 <= layout().count() * 4,
            "{} bytes",
            bytes.len()
        );
    }

    #[test]
    fn broken_streams_are_errors() {
        let steps = [1e-5, 0.0, 2.5e-3];
        let bytes = encode_coefficient_stream(&smooth_coefficients(&steps), layout(), &steps);
        let short = decode_coefficient_stream(&bytes[..bytes.len() - 1], layout(), &steps);
        assert!(short.is_err());
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(decode_coefficient_stream(&longer, layout(), &steps)
            .unwrap_err()
            .contains("left over"));
        let endless = vec![0xffu8; layout().count() + 20];
        assert!(decode_coefficient_stream(&endless, layout(), &steps).is_err());
        assert!(decode_coefficient_stream(&bytes, layout(), &steps[..2]).is_err());
        let huge = CoefficientLayout {
            zones: 1 << 40,
            wavelengths: 1,
            total_terms: 3,
        };
        assert!(decode_coefficient_stream(&bytes, huge, &steps)
            .unwrap_err()
            .contains("cannot fit"));
    }

    #[test]
    fn zigzag_is_a_bijection_at_the_extremes() {
        for value in [i64::MIN, -1, 0, 1, i64::MAX] {
            assert_eq!(unzigzag(zigzag(value)), value);
            let mut bytes = Vec::new();
            write_varint(&mut bytes, zigzag(value));
            let mut cursor = 0;
            assert_eq!(read_varint(&bytes, &mut cursor).unwrap(), zigzag(value));
            assert_eq!(cursor, bytes.len());
        }
    }
}
