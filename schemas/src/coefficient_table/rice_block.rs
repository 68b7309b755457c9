//! Rice codes for blocks of zigzag residuals: the entropy code of `coefficient_stream`.
//!
//! A block is up to [`BLOCK_ZONES`] consecutive residuals of one series. It starts with a
//! [`PARAMETER_BITS`]-bit field: [`ZERO_BLOCK`] when every residual is 0 (nothing follows),
//! else the Rice parameter `k ≤` [`MAX_RICE_PARAMETER`]. Each residual `v` is then written
//! as its quotient `v >> k` in unary (that many one bits, then a zero bit) followed by its
//! `k` low bits; a quotient of [`ESCAPE_QUOTIENT`] or more is written instead as
//! `ESCAPE_QUOTIENT` one bits, 6 bits holding `n − 1`, and the `n` significant bits of `v`.
//!
//! The encoder picks the `k` of fewest bits (the smallest on a tie), so every block has one
//! encoding; the decoder refuses any other (a parameter that is not the encoder's choice, a
//! Rice block of zeros, an escape that was not needed or has leading zero bits), and so
//! whatever it accepts re-encodes to the same bits.

use super::bit_stream::{BitReader, BitWriter};

/// Residuals per block (the last block of a series may be shorter).
pub const BLOCK_ZONES: usize = 16;

/// Bits of a block's parameter field: the fewest bits any block takes.
pub const PARAMETER_BITS: u32 = 5;

/// Parameter field of a block whose residuals are all 0.
pub const ZERO_BLOCK: u64 = (1 << PARAMETER_BITS) - 1;

/// Largest Rice parameter; fields between it and [`ZERO_BLOCK`] are refused. Residuals of
/// smoothly varying coefficients stay far below 2²⁴, and the escape covers any larger (up to
/// the 2⁵⁴ of quantized integers `|q| ≤ 2⁵²`).
pub const MAX_RICE_PARAMETER: u32 = 24;

/// Unary quotients from this one up are escaped.
pub const ESCAPE_QUOTIENT: u64 = 16;

/// Bits of the escape's length field (`n − 1` for `n` in 1..=64).
const ESCAPE_LENGTH_BITS: u32 = 6;

/// Bits that residual `value` takes with parameter `k`.
fn residual_bits(value: u64, k: u32) -> u64 {
    let quotient = value >> k;
    if quotient < ESCAPE_QUOTIENT {
        quotient + 1 + k as u64
    } else {
        ESCAPE_QUOTIENT + ESCAPE_LENGTH_BITS as u64 + significant_bits(value) as u64
    }
}

/// Bits of `value` without leading zeros (0 for 0).
fn significant_bits(value: u64) -> u32 {
    u64::BITS - value.leading_zeros()
}

/// The parameter field the encoder writes for `residuals`.
fn parameter_of(residuals: &[u64]) -> u64 {
    if residuals.iter().all(|&value| value == 0) {
        return ZERO_BLOCK;
    }
    let mut best = (u64::MAX, 0);
    for k in 0..=MAX_RICE_PARAMETER {
        let bits: u64 = residuals.iter().map(|&value| residual_bits(value, k)).sum();
        if bits < best.0 {
            best = (bits, k);
        }
    }
    best.1 as u64
}

/// Writes one block of at most [`BLOCK_ZONES`] residuals.
pub fn write_block(writer: &mut BitWriter, residuals: &[u64]) {
    let parameter = parameter_of(residuals);
    writer.write_bits(parameter, PARAMETER_BITS);
    if parameter == ZERO_BLOCK {
        return;
    }
    let k = parameter as u32;
    for &value in residuals {
        let quotient = value >> k;
        if quotient < ESCAPE_QUOTIENT {
            writer.write_ones(quotient);
            writer.write_bit(false);
            writer.write_bits(value, k);
        } else {
            let length = significant_bits(value);
            writer.write_ones(ESCAPE_QUOTIENT);
            writer.write_bits(length as u64 - 1, ESCAPE_LENGTH_BITS);
            writer.write_bits(value, length);
        }
    }
}

/// Reads one block into `residuals` (its length is the block's), refusing what
/// [`write_block`] would not have written.
pub fn read_block(reader: &mut BitReader, residuals: &mut [u64]) -> Result<(), String> {
    let parameter = reader.read_bits(PARAMETER_BITS)?;
    if parameter == ZERO_BLOCK {
        residuals.fill(0);
        return Ok(());
    }
    if parameter > MAX_RICE_PARAMETER as u64 {
        return Err(format!(
            "Rice parameter {parameter} is above the largest, {MAX_RICE_PARAMETER}"
        ));
    }
    let k = parameter as u32;
    for slot in residuals.iter_mut() {
        let quotient = reader.read_ones(ESCAPE_QUOTIENT)?;
        *slot = if quotient < ESCAPE_QUOTIENT {
            (quotient << k) | reader.read_bits(k)?
        } else {
            read_escaped(reader, k)?
        };
    }
    let expected = parameter_of(residuals);
    if expected != parameter {
        return Err(format!(
            "block written with Rice parameter {parameter}, not the encoder's {}",
            describe_parameter(expected)
        ));
    }
    Ok(())
}

/// An escaped residual after its `ESCAPE_QUOTIENT` one bits, for parameter `k`.
fn read_escaped(reader: &mut BitReader, k: u32) -> Result<u64, String> {
    let length = reader.read_bits(ESCAPE_LENGTH_BITS)? as u32 + 1;
    let value = reader.read_bits(length)?;
    if significant_bits(value) != length {
        return Err(format!(
            "escaped residual {value} has leading zero bits in its {length}-bit field"
        ));
    }
    if value >> k < ESCAPE_QUOTIENT {
        return Err(format!(
            "residual {value} is escaped though its quotient fits parameter {k}"
        ));
    }
    Ok(value)
}

fn describe_parameter(parameter: u64) -> String {
    if parameter == ZERO_BLOCK {
        "zero-block code".into()
    } else {
        parameter.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trip(residuals: &[u64]) -> (Vec<u8>, Vec<u64>) {
        let mut writer = BitWriter::default();
        write_block(&mut writer, residuals);
        let bytes = writer.into_bytes();
        let mut reader = BitReader::new(&bytes);
        let mut decoded = vec![u64::MAX; residuals.len()];
        read_block(&mut reader, &mut decoded).unwrap();
        reader.finish().unwrap();
        (bytes, decoded)
    }

    #[test]
    fn blocks_round_trip_from_zeros_to_the_largest_residuals() {
        let cases: [&[u64]; 6] = [
            &[0; 16],
            &[0, 1, 0, 2, 0, 0, 3],
            &[5, 900, 17, 64, 1 << 20, 3, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8],
            &[u64::MAX, 0, 1, u64::MAX - 1],
            &[1 << 63, 1],
            &[7],
        ];
        for residuals in cases {
            assert_eq!(round_trip(residuals).1, residuals, "{residuals:?}");
        }
        assert_eq!(round_trip(&[0; 16]).0.len(), 1, "a zero block is 5 bits");
    }

    #[test]
    fn the_parameter_is_the_cheapest() {
        let residuals = [40, 37, 50, 33, 45, 41, 38, 36];
        let chosen = parameter_of(&residuals) as u32;
        let bits = |k| residuals.iter().map(|&v| residual_bits(v, k)).sum::<u64>();
        for k in 0..=MAX_RICE_PARAMETER {
            assert!(bits(chosen) <= bits(k), "k {chosen} loses to {k}");
        }
        assert_eq!(chosen, 5);
    }

    fn read(bytes: &[u8], length: usize) -> Result<Vec<u64>, String> {
        let mut reader = BitReader::new(bytes);
        let mut residuals = vec![0; length];
        read_block(&mut reader, &mut residuals)?;
        Ok(residuals)
    }

    #[test]
    fn non_canonical_blocks_are_refused() {
        let mut writer = BitWriter::default();
        writer.write_bits(27, PARAMETER_BITS);
        assert!(read(&writer.into_bytes(), 1)
            .unwrap_err()
            .contains("above the largest"));
        // Parameter 3 for the residual 1: the encoder would have chosen 0.
        let mut writer = BitWriter::default();
        writer.write_bits(3, PARAMETER_BITS);
        writer.write_bit(false);
        writer.write_bits(1, 3);
        assert!(read(&writer.into_bytes(), 1)
            .unwrap_err()
            .contains("not the encoder's 0"));
        // A Rice block of zeros instead of the zero-block code.
        let mut writer = BitWriter::default();
        writer.write_bits(0, PARAMETER_BITS);
        writer.write_bits(0, 2);
        assert!(read(&writer.into_bytes(), 2)
            .unwrap_err()
            .contains("zero-block code"));
        // An escape of a residual whose quotient fits.
        let mut writer = BitWriter::default();
        writer.write_bits(0, PARAMETER_BITS);
        writer.write_ones(ESCAPE_QUOTIENT);
        writer.write_bits(1, ESCAPE_LENGTH_BITS);
        writer.write_bits(3, 2);
        assert!(read(&writer.into_bytes(), 1)
            .unwrap_err()
            .contains("escaped though"));
        // An escape with a leading zero bit.
        let mut writer = BitWriter::default();
        writer.write_bits(0, PARAMETER_BITS);
        writer.write_ones(ESCAPE_QUOTIENT);
        writer.write_bits(40, ESCAPE_LENGTH_BITS);
        writer.write_bits(1 << 30, 41);
        assert!(read(&writer.into_bytes(), 1)
            .unwrap_err()
            .contains("leading zero"));
        assert!(read(&[0x00], 4).unwrap_err().contains("ends early"));
    }
}
