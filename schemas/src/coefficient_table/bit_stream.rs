//! Bits packed into bytes, least significant bit first: bit `i` of the stream is bit
//! `i % 8` of byte `i / 8`. The writer pads the last byte with zero bits; the reader
//! never reads past its slice and reports where a stream ends early.

/// Appends bits to a byte vector.
#[derive(Debug, Default)]
pub struct BitWriter {
    bytes: Vec<u8>,
    /// Bits written so far.
    bit_count: u64,
}

impl BitWriter {
    /// An empty stream with room for `bytes` bytes.
    pub fn with_capacity(bytes: usize) -> BitWriter {
        BitWriter {
            bytes: Vec::with_capacity(bytes),
            bit_count: 0,
        }
    }

    /// Appends the `count` (≤ 64) low bits of `value`, lowest first.
    pub fn write_bits(&mut self, value: u64, count: u32) {
        debug_assert!(count <= 64);
        for bit in 0..count {
            self.write_bit((value >> bit) & 1 == 1);
        }
    }

    /// Appends one bit.
    pub fn write_bit(&mut self, set: bool) {
        let offset = (self.bit_count % 8) as u32;
        if offset == 0 {
            self.bytes.push(0);
        }
        if set {
            if let Some(last) = self.bytes.last_mut() {
                *last |= 1 << offset;
            }
        }
        self.bit_count += 1;
    }

    /// Appends `count` one bits.
    pub fn write_ones(&mut self, count: u64) {
        for _ in 0..count {
            self.write_bit(true);
        }
    }

    /// The bytes, the last one padded with zero bits.
    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }
}

/// Reads bits from a byte slice in the order [`BitWriter`] wrote them.
#[derive(Debug)]
pub struct BitReader<'a> {
    bytes: &'a [u8],
    /// Bits read so far.
    position: u64,
}

impl<'a> BitReader<'a> {
    /// A reader at the first bit of `bytes`.
    pub fn new(bytes: &'a [u8]) -> BitReader<'a> {
        BitReader { bytes, position: 0 }
    }

    /// The next bit; an error at the end of the bytes.
    pub fn read_bit(&mut self) -> Result<bool, String> {
        let byte = usize::try_from(self.position / 8)
            .ok()
            .and_then(|index| self.bytes.get(index))
            .ok_or_else(|| "coefficient stream ends early".to_string())?;
        let bit = (byte >> (self.position % 8)) & 1 == 1;
        self.position += 1;
        Ok(bit)
    }

    /// The next `count` (≤ 64) bits as an integer, the first read lowest.
    pub fn read_bits(&mut self, count: u32) -> Result<u64, String> {
        let mut value = 0u64;
        for bit in 0..count.min(64) {
            if self.read_bit()? {
                value |= 1 << bit;
            }
        }
        Ok(value)
    }

    /// Counts one bits up to the first zero bit, which is consumed, or up to `limit` ones,
    /// where it stops without reading further.
    pub fn read_ones(&mut self, limit: u64) -> Result<u64, String> {
        let mut ones = 0;
        while ones < limit && self.read_bit()? {
            ones += 1;
        }
        Ok(ones)
    }

    /// Checks that the stream ends here: nothing after the current byte, and the rest of
    /// it zero padding.
    pub fn finish(self) -> Result<(), String> {
        let used_bytes = self.position.div_ceil(8);
        let total = self.bytes.len() as u64;
        if used_bytes < total {
            return Err(format!(
                "{} bytes left over after the coefficients",
                total - used_bytes
            ));
        }
        let offset = self.position % 8;
        if offset != 0 {
            let last = self.bytes[self.bytes.len() - 1];
            if last >> offset != 0 {
                return Err(format!(
                    "padding bits after the coefficients are not zero (last byte {last:#04x})"
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bits_come_back_in_the_order_written_least_significant_first() {
        let mut writer = BitWriter::default();
        writer.write_bits(0b101, 3);
        writer.write_ones(6);
        writer.write_bit(false);
        writer.write_bits(u64::MAX, 64);
        writer.write_bits(0, 0);
        let bytes = writer.into_bytes();
        assert_eq!(bytes.len(), (3 + 6 + 1 + 64usize).div_ceil(8));
        assert_eq!(bytes[0], 0b1111_1101);
        let mut reader = BitReader::new(&bytes);
        assert_eq!(reader.read_bits(3).unwrap(), 0b101);
        assert_eq!(reader.read_ones(100).unwrap(), 6);
        assert_eq!(reader.read_bits(64).unwrap(), u64::MAX);
        reader.finish().unwrap();
    }

    #[test]
    fn reading_past_the_end_or_stopping_early_is_refused() {
        let mut reader = BitReader::new(&[0xff]);
        assert_eq!(reader.read_ones(5).unwrap(), 5);
        assert!(reader.read_bits(4).unwrap_err().contains("ends early"));
        let mut reader = BitReader::new(&[0x01, 0x00]);
        reader.read_bit().unwrap();
        assert!(reader.finish().unwrap_err().contains("1 bytes left over"));
        let mut reader = BitReader::new(&[0x81]);
        reader.read_bit().unwrap();
        assert!(reader.finish().unwrap_err().contains("padding"));
        assert!(BitReader::new(&[]).read_bit().is_err());
        BitReader::new(&[]).finish().unwrap();
    }
}
