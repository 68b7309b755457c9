//! The bit stream that stores a ghost's coefficients on disk (table format 5).
//!
//! Coefficients are written series by series: for each wavelength, output and term, the
//! values of all zones in order. Coefficients vary smoothly with the incidence angle, so
//! each quantized integer `q_z` is predicted linearly from the two zones before it
//! (`2 q_{z−1} − q_{z−2}`; `q_{z−1}` for the second zone, 0 for the first) and only the
//! residual is written, zigzag-mapped to an unsigned integer and Rice-coded in blocks of 16
//! zones, each block with its own parameter and a 5-bit code for a block of zeros
//! (`rice_block`). Outputs with step 0 (lossless) write each f32 coefficient as its 32 bits
//! instead, with no prediction. Bits are packed least significant first (`bit_stream`) and
//! the last byte is padded with zero bits.
//!
//! The decoder is the exact inverse. It refuses, with a message, a stream that ends early,
//! has bytes left over or nonzero padding, overflows i64, holds an integer other than the
//! one its value is stored as, has a Rice parameter above the
//! largest, or encodes any block other than as the encoder would. Before allocating it
//! bounds the value count by the stream length: every block of up to 16 quantized values
//! takes at least 5 bits and every lossless value 32, so a stream of `n` bytes holds at most
//! `25.6 n` coefficients (about 100 bytes of f32 per stream byte).

use super::bit_stream::{BitReader, BitWriter};
use super::coefficient_quantization::{dequantized, quantized_integer, MAX_QUANTIZED_MAGNITUDE};
use super::rice_block::{read_block, write_block, BLOCK_ZONES, PARAMETER_BITS};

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

    /// The fewest bits a stream of this layout takes with `step_of_position` (saturating).
    fn minimum_bits(&self, step_of_position: &[f32]) -> u64 {
        let lossless = step_of_position.iter().filter(|&&step| step == 0.0).count() as u64;
        let quantized = step_of_position.len() as u64 - lossless;
        let zones = self.zones as u64;
        let per_wavelength = lossless
            .saturating_mul(zones.saturating_mul(32))
            .saturating_add(
                quantized
                    .saturating_mul(zones.div_ceil(BLOCK_ZONES as u64) * PARAMETER_BITS as u64),
            );
        per_wavelength.saturating_mul(self.wavelengths as u64)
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
    let mut writer = BitWriter::with_capacity(coefficients.len());
    let mut residuals = Vec::with_capacity(layout.zones);
    for wavelength in 0..layout.wavelengths {
        for (position, &step) in step_of_position.iter().enumerate() {
            let series = (0..layout.zones)
                .map(|zone| coefficients[layout.index(zone, wavelength, position)]);
            if step == 0.0 {
                for value in series {
                    writer.write_bits(value.to_bits() as u64, 32);
                }
                continue;
            }
            residuals.clear();
            let mut history = [0i64; 2];
            for (zone, value) in series.enumerate() {
                let q = quantized_integer(value, step);
                residuals.push(zigzag(q.wrapping_sub(prediction(zone, history))));
                history = [history[1], q];
            }
            for block in residuals.chunks(BLOCK_ZONES) {
                write_block(&mut writer, block);
            }
        }
    }
    writer.into_bytes()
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
    let minimum_bits = layout.minimum_bits(step_of_position);
    if minimum_bits > (bytes.len() as u64).saturating_mul(8) {
        return Err(format!(
            "{} coefficients cannot fit in a stream of {} bytes (they take at least {} bytes)",
            layout.count(),
            bytes.len(),
            minimum_bits.div_ceil(8)
        ));
    }
    let mut coefficients = vec![0.0f32; layout.count()];
    let mut reader = BitReader::new(bytes);
    // Only a quantized series needs residuals, and then the bound above caps the zones.
    let has_quantized_series =
        layout.wavelengths > 0 && step_of_position.iter().any(|&step| step != 0.0);
    let mut residuals = vec![
        0u64;
        if has_quantized_series {
            layout.zones
        } else {
            0
        }
    ];
    for wavelength in 0..layout.wavelengths {
        for (position, &step) in step_of_position.iter().enumerate() {
            if step == 0.0 {
                for zone in 0..layout.zones {
                    let bits = reader.read_bits(32)? as u32;
                    coefficients[layout.index(zone, wavelength, position)] = f32::from_bits(bits);
                }
                continue;
            }
            for block in residuals.chunks_mut(BLOCK_ZONES) {
                read_block(&mut reader, block)?;
            }
            let mut history = [0i64; 2];
            for (zone, &residual) in residuals.iter().enumerate() {
                let q = prediction(zone, history)
                    .checked_add(unzigzag(residual))
                    .ok_or_else(|| "coefficient integer overflows".to_string())?;
                if q.unsigned_abs() > MAX_QUANTIZED_MAGNITUDE as u64 {
                    return Err(format!(
                        "zone {zone}, wavelength {wavelength}, term {position}: integer {q} \
                         is past ±{MAX_QUANTIZED_MAGNITUDE}"
                    ));
                }
                let value = dequantized(q, step);
                // Where f32 is coarser than the step several integers give one value; only
                // the one the encoder writes, round(value / step), is accepted.
                if quantized_integer(value, step) != q {
                    return Err(format!(
                        "zone {zone}, wavelength {wavelength}, term {position}: integer {q} \
                         is not the one its value {value} is stored as"
                    ));
                }
                coefficients[layout.index(zone, wavelength, position)] = value;
                history = [history[1], q];
            }
        }
    }
    reader.finish()?;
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

#[cfg(test)]
mod tests {
    use super::super::coefficient_quantization::is_on_grid;
    use super::super::rice_block::ZERO_BLOCK;
    use super::*;
    use crate::test_sequence::Sequence;

    fn layout() -> CoefficientLayout {
        CoefficientLayout {
            zones: 61,
            wavelengths: 2,
            total_terms: 3,
        }
    }

    /// Coefficients of `layout` from `integer(zone, wavelength, position)`, on the grid of
    /// each position's step (lossless positions take the integer times 1e-3 as it is).
    fn coefficients_from(
        layout: CoefficientLayout,
        steps: &[f32],
        integer: impl Fn(usize, usize, usize) -> i64,
    ) -> Vec<f32> {
        let mut values = vec![0.0; layout.count()];
        for zone in 0..layout.zones {
            for wavelength in 0..layout.wavelengths {
                for (position, &step) in steps.iter().enumerate() {
                    let q = integer(zone, wavelength, position);
                    values[layout.index(zone, wavelength, position)] = if step == 0.0 {
                        q as f32 * 1e-3
                    } else {
                        dequantized(q, step)
                    };
                }
            }
        }
        values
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

    fn bits(values: &[f32]) -> Vec<u32> {
        values.iter().map(|x| x.to_bits()).collect()
    }

    /// Encodes, decodes, and checks the values come back bit for bit; the stream.
    fn assert_round_trip(values: &[f32], layout: CoefficientLayout, steps: &[f32]) -> Vec<u8> {
        let bytes = encode_coefficient_stream(values, layout, steps);
        let decoded = decode_coefficient_stream(&bytes, layout, steps).unwrap();
        assert_eq!(bits(&decoded), bits(values), "{layout:?} {steps:?}");
        assert_eq!(encode_coefficient_stream(values, layout, steps), bytes);
        bytes
    }

    #[test]
    fn streams_round_trip_bit_for_bit_with_lossless_and_quantized_outputs() {
        let steps = [1e-5, 0.0, 2.5e-3];
        assert_round_trip(&smooth_coefficients(&steps), layout(), &steps);
        let lossless = [0.0; 3];
        let mut values = smooth_coefficients(&lossless);
        values[7] = -0.0;
        values[8] = f32::MAX;
        values[9] = f32::from_bits(1);
        assert_round_trip(&values, layout(), &lossless);
    }

    #[test]
    fn random_and_extreme_series_round_trip_for_every_block_boundary() {
        let mut sequence = Sequence(0x0bad_5eed);
        let m = MAX_QUANTIZED_MAGNITUDE;
        for zones in [0, 1, 2, 15, 16, 17, 32, 61, 253] {
            let layout = CoefficientLayout {
                zones,
                wavelengths: 2,
                total_terms: 6,
            };
            let steps = [1e-5, 3.0e-4, 0.0, 1.0, 7.5e-6, 2.0];
            let random: Vec<i64> = (0..layout.count())
                .map(|_| (sequence.next() % (2 * m as u64 + 1)) as i64 - m)
                .collect();
            let values = coefficients_from(layout, &steps, |zone, wavelength, position| {
                match position {
                    // ±2⁵² alternating: residuals of 4 · 2⁵², escaped.
                    0 => {
                        if zone % 2 == 0 {
                            m
                        } else {
                            -m
                        }
                    }
                    // Long runs of zeros, then a jump: a ghost that fades out.
                    1 => {
                        if zone < zones / 2 {
                            0
                        } else {
                            (zone * zone) as i64 - m / 2
                        }
                    }
                    3 => random[layout.index(zone, wavelength, position)],
                    4 => (1000.0 * (zone as f64 * 0.05).sin()) as i64,
                    _ => zone as i64 * 3 - 50,
                }
            });
            assert_round_trip(&values, layout, &steps);
        }
    }

    fn stream_of_residuals(residuals: &[u64]) -> Vec<u8> {
        let mut writer = BitWriter::default();
        for block in residuals.chunks(BLOCK_ZONES) {
            write_block(&mut writer, block);
        }
        writer.into_bytes()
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

    /// Bytes of the format-4 draft's stream: every zigzag residual as LEB128.
    fn leb128_bytes(values: &[f32], layout: CoefficientLayout, steps: &[f32]) -> usize {
        let mut total = 0;
        for wavelength in 0..layout.wavelengths {
            for (position, &step) in steps.iter().enumerate() {
                let mut history = [0i64; 2];
                for zone in 0..layout.zones {
                    let q =
                        quantized_integer(values[layout.index(zone, wavelength, position)], step);
                    let residual = zigzag(q - prediction(zone, history));
                    total += (u64::BITS - residual.leading_zeros()).max(1).div_ceil(7) as usize;
                    history = [history[1], q];
                }
            }
        }
        total
    }

    #[test]
    fn a_realistic_series_takes_far_fewer_bytes_than_leb128() {
        // 253 zones like the reference preset; each term a smooth function of the angle at a
        // fine step, with measurement-like wiggle, and dark beyond 50° (coefficients 0).
        let layout = CoefficientLayout {
            zones: 253,
            wavelengths: 3,
            total_terms: 40,
        };
        let steps = vec![2.0e-6; 40];
        let values = coefficients_from(layout, &steps, |zone, wavelength, position| {
            let angle = zone as f64 * 0.24;
            if angle > 50.0 {
                return 0;
            }
            let scale = 2.0e4 / (1 + position) as f64;
            let smooth = scale * (angle * 0.05 + position as f64 + 0.1 * wavelength as f64).sin();
            let wiggle = ((zone * 7919 + position * 104_729) % 23) as f64 - 11.0;
            (smooth + wiggle * (1 + position % 4) as f64) as i64
        });
        let bytes = assert_round_trip(&values, layout, &steps);
        let leb128 = leb128_bytes(&values, layout, &steps);
        eprintln!(
            "{} coefficients: {} bytes Rice-coded, {leb128} bytes as LEB128",
            layout.count(),
            bytes.len()
        );
        assert!(bytes.len() * 4 < leb128 * 3, "{} vs {leb128}", bytes.len());
    }

    #[test]
    fn broken_streams_are_errors() {
        let steps = [1e-5, 0.0, 2.5e-3];
        let bytes = encode_coefficient_stream(&smooth_coefficients(&steps), layout(), &steps);
        let short = decode_coefficient_stream(&bytes[..bytes.len() - 1], layout(), &steps);
        assert!(short.unwrap_err().contains("ends early"));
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
        let many_wavelengths = CoefficientLayout {
            zones: 16,
            wavelengths: usize::MAX,
            total_terms: 3,
        };
        assert!(
            decode_coefficient_stream(&bytes, many_wavelengths, &[1.0; 3])
                .unwrap_err()
                .contains("cannot fit")
        );
    }

    #[test]
    fn padding_parameters_and_overflow_are_checked() {
        let one = CoefficientLayout {
            zones: 2,
            wavelengths: 1,
            total_terms: 1,
        };
        let mut writer = BitWriter::default();
        writer.write_bits(ZERO_BLOCK, PARAMETER_BITS);
        writer.write_bits(0b100, 3);
        let padded = writer.into_bytes();
        assert!(decode_coefficient_stream(&padded, one, &[1.0])
            .unwrap_err()
            .contains("padding"));
        assert_eq!(
            decode_coefficient_stream(&[0x1f], one, &[1.0]).unwrap(),
            [0.0, 0.0]
        );
        assert!(decode_coefficient_stream(&[0x1e], one, &[1.0])
            .unwrap_err()
            .contains("Rice parameter 30"));
        let past = stream_of_residuals(&[zigzag(i64::MAX), zigzag(1)]);
        assert!(decode_coefficient_stream(&past, one, &[1.0])
            .unwrap_err()
            .contains("is past"));
        let m = MAX_QUANTIZED_MAGNITUDE;
        let overflowing = stream_of_residuals(&[zigzag(m), zigzag(i64::MAX)]);
        assert!(decode_coefficient_stream(&overflowing, one, &[1.0])
            .unwrap_err()
            .contains("overflows"));
        let below = stream_of_residuals(&[zigzag(-m), zigzag(i64::MIN)]);
        assert!(decode_coefficient_stream(&below, one, &[1.0])
            .unwrap_err()
            .contains("overflows"));
    }

    fn on_grid(values: &[f32], steps: &[f32]) -> bool {
        values
            .iter()
            .enumerate()
            .all(|(index, &value)| is_on_grid(value, steps[index % steps.len()]))
    }

    #[test]
    fn every_flipped_bit_is_refused_or_decodes_to_what_re_encodes_the_same() {
        let steps = [1e-5, 1e-4, 2.5e-3];
        let values = smooth_coefficients(&steps);
        let bytes = encode_coefficient_stream(&values, layout(), &steps);
        let mut refused = 0;
        for bit in 0..bytes.len() * 8 {
            let mut mutated = bytes.clone();
            mutated[bit / 8] ^= 1 << (bit % 8);
            match decode_coefficient_stream(&mutated, layout(), &steps) {
                // Off-grid values (a flip to an integer beyond 2⁵²) fail table validation.
                Ok(decoded) if on_grid(&decoded, &steps) => assert_eq!(
                    encode_coefficient_stream(&decoded, layout(), &steps),
                    mutated,
                    "bit {bit}"
                ),
                Ok(_) => {}
                Err(_) => refused += 1,
            }
        }
        eprintln!("{refused} of {} flipped bits refused", bytes.len() * 8);
        assert!(
            refused * 5 > bytes.len() * 8 * 2,
            "{refused} of {} bits refused",
            bytes.len() * 8
        );
    }

    #[test]
    fn zigzag_is_a_bijection_at_the_extremes() {
        for value in [i64::MIN, -1, 0, 1, i64::MAX] {
            assert_eq!(unzigzag(zigzag(value)), value);
        }
        assert_eq!(zigzag(-1), 1);
        assert_eq!(zigzag(1), 2);
        assert_eq!(zigzag(i64::MIN), u64::MAX);
    }
}
