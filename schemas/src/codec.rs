//! The one place where flarefit turns values into bytes and back.
//!
//! Three layers, used by every binary format (coefficient table, training dataset):
//!
//! 1. [`encode`] / [`decode`]: bincode 2.0.1 through serde with one explicit configuration,
//!    [`configuration`]: little endian, fixed-width integers (`u16` is 2 bytes, `u32` 4,
//!    `u64`/`usize` and every length prefix 8, enum variant tags are `u32`, `Option` and
//!    `bool` tags one byte). A test pins the exact bytes of a small struct so that the codec
//!    can be replaced without changing the format.
//! 2. [`frame`] / [`unframe`]: the container around a payload:
//!    `magic (8 bytes) | format version (u32 LE) | payload length (u64 LE) | payload |
//!    CRC-32 (u32 LE) of every byte before it`.
//! 3. [`content_hash`]: SHA-256, used to identify a lens prescription and a fit config.
//!
//! Decoding never trusts a length it has not checked against the bytes it holds: [`unframe`]
//! compares the header's payload length with the actual byte count before anything is
//! allocated, and [`decode`] runs bincode with a byte limit derived from the input length, so
//! a length prefix inside the payload cannot make it allocate more than that limit.

use bincode::config::{Configuration, Fixint, LittleEndian, NoLimit};
use serde::de::DeserializeOwned;
use serde::Serialize;
use sha2::{Digest, Sha256};

/// The bincode configuration of every flarefit format (see the module documentation).
pub type FormatConfiguration = Configuration<LittleEndian, Fixint, NoLimit>;

/// The bincode configuration of every flarefit format: little endian, fixed-width integers.
pub const fn configuration() -> FormatConfiguration {
    bincode::config::standard()
        .with_little_endian()
        .with_fixed_int_encoding()
}

/// Largest input [`decode`] accepts, in bytes (16 GiB; 1 GiB where `usize` is 32 bits).
pub const MAX_DECODE_BYTES: usize = match 1usize.checked_shl(34) {
    Some(bytes) => bytes,
    None => 1 << 30,
};

/// Smallest byte limit [`decode`] runs bincode with (1 KiB).
pub const MIN_DECODE_LIMIT: usize = 1 << 10;

/// Why a value could not be encoded or decoded.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CodecError {
    /// bincode refused to encode the value.
    #[error("cannot encode: {message}")]
    Encode {
        /// bincode's description.
        message: String,
    },
    /// The bytes are not a valid encoding of the expected type.
    #[error("cannot decode {bytes} bytes: {message}")]
    Decode {
        /// Length of the input.
        bytes: usize,
        /// bincode's description.
        message: String,
    },
    /// The input is longer than [`MAX_DECODE_BYTES`].
    #[error("input of {bytes} bytes is larger than the decode limit of {limit} bytes")]
    InputTooLarge {
        /// Length of the input.
        bytes: usize,
        /// [`MAX_DECODE_BYTES`].
        limit: usize,
    },
    /// The value ended before the input did.
    #[error("value ends after {used} of {bytes} bytes; {unused} bytes are left over", unused = bytes - used)]
    TrailingBytes {
        /// Bytes the value used.
        used: usize,
        /// Length of the input.
        bytes: usize,
    },
}

/// Encodes `value` with [`configuration`].
pub fn encode<T: Serialize>(value: &T) -> Result<Vec<u8>, CodecError> {
    bincode::serde::encode_to_vec(value, configuration()).map_err(|error| CodecError::Encode {
        message: error.to_string(),
    })
}

/// Number of bytes [`encode`] would produce for `value`, without building them.
pub fn encoded_size<T: Serialize>(value: &T) -> Result<usize, CodecError> {
    let mut size_writer = bincode::enc::write::SizeWriter::default();
    bincode::serde::encode_into_writer(value, &mut size_writer, configuration()).map_err(
        |error| CodecError::Encode {
            message: error.to_string(),
        },
    )?;
    Ok(size_writer.bytes_written)
}

/// Byte limit that [`decode`] gives bincode for an input of `input_bytes` bytes: the input
/// length rounded up to a power of two, at least [`MIN_DECODE_LIMIT`], so at most twice the
/// input (bincode takes the limit as a const generic, hence the power-of-two steps).
///
/// bincode counts every byte it reads against the limit and claims a string's whole length
/// before allocating it, so no length prefix can allocate more than this. Reads themselves
/// can never go past the input slice.
pub fn decode_limit_for(input_bytes: usize) -> usize {
    input_bytes
        .max(MIN_DECODE_LIMIT)
        .checked_next_power_of_two()
        .unwrap_or(usize::MAX)
}

/// Decodes a `T` that fills `bytes` exactly (left-over bytes are an error).
pub fn decode<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, CodecError> {
    if bytes.len() > MAX_DECODE_BYTES {
        return Err(CodecError::InputTooLarge {
            bytes: bytes.len(),
            limit: MAX_DECODE_BYTES,
        });
    }
    let limit = decode_limit_for(bytes.len());
    let decoded = decode_with_limit_tier::<T>(bytes, limit);
    let (value, used) = decoded.map_err(|error| CodecError::Decode {
        bytes: bytes.len(),
        message: match error {
            bincode::error::DecodeError::OtherString(message) => message,
            other => other.to_string(),
        },
    })?;
    if used != bytes.len() {
        return Err(CodecError::TrailingBytes {
            used,
            bytes: bytes.len(),
        });
    }
    Ok(value)
}

/// Runs bincode with the const limit equal to `limit`, one of the powers of two that
/// [`decode_limit_for`] returns between [`MIN_DECODE_LIMIT`] and [`MAX_DECODE_BYTES`].
fn decode_with_limit_tier<T: DeserializeOwned>(
    bytes: &[u8],
    limit: usize,
) -> Result<(T, usize), bincode::error::DecodeError> {
    macro_rules! with_tier {
        ($($exponent:literal)*) => {
            match limit.trailing_zeros() {
                $($exponent => bincode::serde::decode_from_slice(
                    bytes,
                    configuration().with_limit::<{ power_of_two_or_max($exponent) }>(),
                ),)*
                _ => Err(bincode::error::DecodeError::LimitExceeded),
            }
        };
    }
    with_tier!(10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34)
}

/// `2^exponent`, or `usize::MAX` where that does not fit (tiers past 1 GiB on 32 bits).
const fn power_of_two_or_max(exponent: u32) -> usize {
    match 1usize.checked_shl(exponent) {
        Some(value) => value,
        None => usize::MAX,
    }
}

/// SHA-256 of `bytes`: the content hash of a lens prescription or a fit config.
pub fn content_hash(bytes: &[u8]) -> [u8; 32] {
    Sha256::digest(bytes).into()
}

/// Lower-case hexadecimal spelling of a content hash (64 characters).
pub fn hash_to_hex(hash: &[u8; 32]) -> String {
    hash.iter().map(|byte| format!("{byte:02x}")).collect()
}

/// Parses the 64 hexadecimal characters written by [`hash_to_hex`] (either case).
pub fn hash_from_hex(text: &str) -> Option<[u8; 32]> {
    if text.len() != 64 || !text.is_ascii() {
        return None;
    }
    let mut hash = [0u8; 32];
    for (index, byte) in hash.iter_mut().enumerate() {
        *byte = u8::from_str_radix(&text[2 * index..2 * index + 2], 16).ok()?;
    }
    Some(hash)
}

/// Identity of one framed format: its magic bytes and the format version this build writes
/// and reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FrameKind {
    /// The first 8 bytes of every file of this format.
    pub magic: [u8; 8],
    /// The format version written after the magic.
    pub version: u32,
}

/// Bytes before the payload: magic (8), version (4), payload length (8).
pub const FRAME_HEADER_BYTES: usize = 20;

/// Bytes after the payload: CRC-32 (4).
pub const FRAME_TRAILER_BYTES: usize = 4;

/// Everything a frame adds around its payload.
pub const FRAME_OVERHEAD_BYTES: usize = FRAME_HEADER_BYTES + FRAME_TRAILER_BYTES;

/// Why framed bytes were rejected; checked in this order.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum FrameError {
    /// Fewer bytes than the fixed header and trailer.
    #[error("truncated: {bytes} bytes, shorter than the {minimum}-byte header and checksum")]
    TooShort {
        /// Bytes present.
        bytes: usize,
        /// [`FRAME_OVERHEAD_BYTES`].
        minimum: usize,
    },
    /// The first 8 bytes are not this format's magic.
    #[error("not a {expected_text} file: magic bytes are {found:?}, expected {expected:?}", expected_text = String::from_utf8_lossy(expected.split(|byte| *byte == 0).next().unwrap_or(&[])))]
    BadMagic {
        /// The magic bytes found.
        found: [u8; 8],
        /// The magic bytes of the format.
        expected: [u8; 8],
    },
    /// A version this build cannot read.
    #[error("format version {found} is not supported (this build reads version {supported})")]
    UnsupportedVersion {
        /// Version in the file.
        found: u32,
        /// Version this build reads.
        supported: u32,
    },
    /// The header claims a payload larger than the format allows.
    #[error("header says {claimed} payload bytes, more than the limit of {limit} bytes")]
    PayloadTooLarge {
        /// Payload length in the header.
        claimed: u64,
        /// Largest payload the reader accepts.
        limit: u64,
    },
    /// The file ends before the payload and checksum the header announces.
    #[error("truncated: header says {claimed} payload bytes ({needed} bytes with header and checksum), file has {bytes} bytes")]
    Truncated {
        /// Payload length in the header.
        claimed: u64,
        /// Total bytes the header implies.
        needed: u64,
        /// Bytes present.
        bytes: usize,
    },
    /// Bytes follow the checksum.
    #[error("header says {claimed} payload bytes ({needed} bytes with header and checksum), but the file has {bytes} bytes: data after the checksum")]
    TrailingBytes {
        /// Payload length in the header.
        claimed: u64,
        /// Total bytes the header implies.
        needed: u64,
        /// Bytes present.
        bytes: usize,
    },
    /// The CRC-32 does not match: the bytes were changed after writing.
    #[error("checksum mismatch: stored CRC-32 {stored:#010x}, computed {computed:#010x} (file corrupted)")]
    Checksum {
        /// CRC-32 in the file.
        stored: u32,
        /// CRC-32 of the bytes before it.
        computed: u32,
    },
}

/// Wraps `payload` in the frame of `kind`.
pub fn frame(kind: FrameKind, payload: &[u8]) -> Vec<u8> {
    let mut bytes = Vec::with_capacity(payload.len() + FRAME_OVERHEAD_BYTES);
    bytes.extend_from_slice(&kind.magic);
    bytes.extend_from_slice(&kind.version.to_le_bytes());
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(payload);
    let checksum = crc32fast::hash(&bytes);
    bytes.extend_from_slice(&checksum.to_le_bytes());
    bytes
}

/// Checks the frame of `kind` around `bytes` (magic, version, payload length against the
/// byte count and `max_payload_bytes`, CRC-32) and returns the payload, without copying.
pub fn unframe(kind: FrameKind, bytes: &[u8], max_payload_bytes: u64) -> Result<&[u8], FrameError> {
    if bytes.len() < FRAME_OVERHEAD_BYTES {
        return Err(FrameError::TooShort {
            bytes: bytes.len(),
            minimum: FRAME_OVERHEAD_BYTES,
        });
    }
    let magic: [u8; 8] = take_array(bytes, 0);
    if magic != kind.magic {
        return Err(FrameError::BadMagic {
            found: magic,
            expected: kind.magic,
        });
    }
    let version = u32::from_le_bytes(take_array(bytes, 8));
    if version != kind.version {
        return Err(FrameError::UnsupportedVersion {
            found: version,
            supported: kind.version,
        });
    }
    let claimed = u64::from_le_bytes(take_array(bytes, 12));
    if claimed > max_payload_bytes {
        return Err(FrameError::PayloadTooLarge {
            claimed,
            limit: max_payload_bytes,
        });
    }
    let needed = claimed.saturating_add(FRAME_OVERHEAD_BYTES as u64);
    let present = bytes.len() as u64;
    if needed > present {
        return Err(FrameError::Truncated {
            claimed,
            needed,
            bytes: bytes.len(),
        });
    }
    if needed < present {
        return Err(FrameError::TrailingBytes {
            claimed,
            needed,
            bytes: bytes.len(),
        });
    }
    let checksum_offset = bytes.len() - FRAME_TRAILER_BYTES;
    let stored = u32::from_le_bytes(take_array(bytes, checksum_offset));
    let computed = crc32fast::hash(&bytes[..checksum_offset]);
    if stored != computed {
        return Err(FrameError::Checksum { stored, computed });
    }
    Ok(&bytes[FRAME_HEADER_BYTES..checksum_offset])
}

/// Why [`read_file_at_most`] returned no bytes.
#[derive(Debug, thiserror::Error)]
pub enum BoundedReadError {
    /// Opening or reading failed.
    #[error("{0}")]
    Io(#[from] std::io::Error),
    /// The file is longer than the limit; nothing beyond the limit was read.
    #[error("file is {bytes} bytes, more than the {limit}-byte limit")]
    TooLarge {
        /// Size of the file (at least `limit + 1` when it grew while being read).
        bytes: u64,
        /// The limit.
        limit: u64,
    },
}

/// The bytes of the file at `path`, refusing (before reading) anything but a regular file
/// and a file longer than `limit` bytes, and never reading more than `limit + 1` bytes of a
/// file that grows meanwhile.
pub fn read_file_at_most(path: &std::path::Path, limit: u64) -> Result<Vec<u8>, BoundedReadError> {
    use std::io::Read;
    let (file, bytes) = open_regular_file(path)?;
    if bytes > limit {
        return Err(BoundedReadError::TooLarge { bytes, limit });
    }
    let mut contents = Vec::with_capacity(bytes as usize);
    file.take(limit + 1).read_to_end(&mut contents)?;
    if contents.len() as u64 > limit {
        return Err(BoundedReadError::TooLarge {
            bytes: contents.len() as u64,
            limit,
        });
    }
    Ok(contents)
}

/// Opens `path` for reading, refusing anything but a regular file before it is opened (a
/// named pipe would block the open itself), and returns it with its size in bytes.
fn open_regular_file(path: &std::path::Path) -> Result<(std::fs::File, u64), BoundedReadError> {
    let not_regular = || {
        BoundedReadError::Io(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            "not a regular file (a directory, pipe or device)",
        ))
    };
    if !std::fs::metadata(path)?.is_file() {
        return Err(not_regular());
    }
    let file = std::fs::File::open(path)?;
    let metadata = file.metadata()?;
    if !metadata.is_file() {
        return Err(not_regular());
    }
    Ok((file, metadata.len()))
}

/// The bytes of the framed file at `path` (see [`frame`]): its 20-byte header is read
/// first, and the payload length it claims is checked against `max_payload_bytes` and
/// against the file's real size before the payload is read, so a header claiming 1 GiB in a
/// small file costs 20 bytes of reading. The frame itself is checked by [`unframe`] later.
pub fn read_framed_file(
    path: &std::path::Path,
    kind: FrameKind,
    max_payload_bytes: u64,
) -> Result<Vec<u8>, FramedReadError> {
    use std::io::Read;
    let (file, bytes) = open_regular_file(path).map_err(FramedReadError::Read)?;
    let limit = max_payload_bytes.saturating_add(FRAME_OVERHEAD_BYTES as u64);
    if bytes > limit {
        return Err(FramedReadError::Read(BoundedReadError::TooLarge {
            bytes,
            limit,
        }));
    }
    let mut file = file.take(limit + 1);
    let mut header = vec![0u8; FRAME_HEADER_BYTES.min(bytes as usize)];
    file.read_exact(&mut header)
        .map_err(|error| FramedReadError::Read(error.into()))?;
    let same_format = header.len() == FRAME_HEADER_BYTES
        && header[..8] == kind.magic
        && u32::from_le_bytes(take_array(&header, 8)) == kind.version;
    if same_format {
        let claimed = u64::from_le_bytes(take_array(&header, 12));
        if claimed > max_payload_bytes {
            return Err(FramedReadError::Frame(FrameError::PayloadTooLarge {
                claimed,
                limit: max_payload_bytes,
            }));
        }
        let needed = claimed.saturating_add(FRAME_OVERHEAD_BYTES as u64);
        if needed > bytes {
            return Err(FramedReadError::Frame(FrameError::Truncated {
                claimed,
                needed,
                bytes: bytes as usize,
            }));
        }
    }
    let mut contents = Vec::with_capacity(bytes as usize);
    contents.extend_from_slice(&header);
    file.read_to_end(&mut contents)
        .map_err(|error| FramedReadError::Read(error.into()))?;
    if contents.len() as u64 > limit {
        return Err(FramedReadError::Read(BoundedReadError::TooLarge {
            bytes: contents.len() as u64,
            limit,
        }));
    }
    Ok(contents)
}

/// Why [`read_framed_file`] returned no bytes.
#[derive(Debug, thiserror::Error)]
pub enum FramedReadError {
    /// The file could not be opened or read, or is too large or not a regular file.
    #[error("{0}")]
    Read(BoundedReadError),
    /// The header's payload length disagrees with the limit or the file size.
    #[error("{0}")]
    Frame(FrameError),
}

/// The `N` bytes at `offset`; callers have checked that they exist.
fn take_array<const N: usize>(bytes: &[u8], offset: usize) -> [u8; N] {
    let mut array = [0u8; N];
    array.copy_from_slice(&bytes[offset..offset + N]);
    array
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    enum PinnedKind {
        First,
        Second(u16),
    }

    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    struct Pinned {
        small: u8,
        medium: u16,
        word: u32,
        signed: i64,
        real: f32,
        double: f64,
        flag: bool,
        name: String,
        list: Vec<u16>,
        maybe: Option<u8>,
        nothing: Option<u8>,
        pair: [u8; 2],
        kind: PinnedKind,
    }

    fn pinned_value() -> Pinned {
        Pinned {
            small: 0x01,
            medium: 0x0203,
            word: 0x0405_0607,
            signed: -2,
            real: 1.5,
            double: -0.25,
            flag: true,
            name: "ab".to_string(),
            list: vec![7, 0x0100],
            maybe: Some(9),
            nothing: None,
            pair: [0xaa, 0xbb],
            kind: PinnedKind::Second(5),
        }
    }

    #[rustfmt::skip]
    const PINNED_BYTES: &[u8] = &[
        0x01,                                           // small: u8
        0x03, 0x02,                                     // medium: u16 LE
        0x07, 0x06, 0x05, 0x04,                         // word: u32 LE
        0xfe, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, // signed: i64 -2, two's complement
        0x00, 0x00, 0xc0, 0x3f,                         // real: f32 1.5
        0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xd0, 0xbf, // double: f64 -0.25
        0x01,                                           // flag: true
        0x02, 0, 0, 0, 0, 0, 0, 0, b'a', b'b',          // name: u64 length + UTF-8
        0x02, 0, 0, 0, 0, 0, 0, 0, 0x07, 0x00, 0x00, 0x01, // list: u64 length + u16s
        0x01, 0x09,                                     // maybe: Some tag + value
        0x00,                                           // nothing: None tag
        0xaa, 0xbb,                                     // pair: no length prefix
        0x01, 0x00, 0x00, 0x00, 0x05, 0x00,             // kind: u32 variant 1 + u16
    ];

    #[test]
    fn encoding_of_a_small_struct_is_pinned_byte_for_byte() {
        assert_eq!(encode(&pinned_value()).unwrap(), PINNED_BYTES);
        assert_eq!(encoded_size(&pinned_value()).unwrap(), PINNED_BYTES.len());
        assert_eq!(decode::<Pinned>(PINNED_BYTES).unwrap(), pinned_value());
    }

    #[test]
    fn unit_variant_is_a_four_byte_tag() {
        assert_eq!(encode(&PinnedKind::First).unwrap(), [0, 0, 0, 0]);
    }

    #[test]
    fn decode_rejects_left_over_bytes() {
        let mut bytes = PINNED_BYTES.to_vec();
        bytes.push(0);
        assert_eq!(
            decode::<Pinned>(&bytes),
            Err(CodecError::TrailingBytes {
                used: PINNED_BYTES.len(),
                bytes: PINNED_BYTES.len() + 1
            })
        );
    }

    #[test]
    fn decode_rejects_every_truncation() {
        for length in 0..PINNED_BYTES.len() {
            let result = decode::<Pinned>(&PINNED_BYTES[..length]);
            assert!(
                matches!(result, Err(CodecError::Decode { .. })),
                "length {length}: {result:?}"
            );
        }
    }

    #[test]
    fn huge_string_length_prefix_is_refused_before_allocating() {
        let mut bytes = (1u64 << 40).to_le_bytes().to_vec();
        bytes.extend_from_slice(b"abc");
        let result = decode::<String>(&bytes);
        assert!(
            matches!(result, Err(CodecError::Decode { .. })),
            "{result:?}"
        );
        let mut bytes = u64::MAX.to_le_bytes().to_vec();
        bytes.extend_from_slice(b"abc");
        assert!(matches!(
            decode::<Vec<String>>(&bytes),
            Err(CodecError::Decode { .. })
        ));
    }

    #[test]
    fn string_length_just_under_the_limit_still_fails_cleanly() {
        let limit = decode_limit_for(16);
        let mut bytes = ((limit - 8) as u64).to_le_bytes().to_vec();
        bytes.extend_from_slice(b"abcdefgh");
        assert!(matches!(
            decode::<String>(&bytes),
            Err(CodecError::Decode { .. })
        ));
    }

    #[test]
    fn decode_limit_is_a_power_of_two_between_the_input_and_twice_it() {
        for length in [
            0usize,
            1,
            1023,
            1024,
            1025,
            4096,
            100_000,
            1 << 20,
            (1 << 30) + 1,
        ] {
            let limit = decode_limit_for(length);
            assert!(limit.is_power_of_two(), "{length}");
            assert!(limit >= length.max(MIN_DECODE_LIMIT), "{length}");
            assert!(limit <= 2 * length.max(MIN_DECODE_LIMIT), "{length}");
        }
        assert_eq!(decode_limit_for(MAX_DECODE_BYTES), MAX_DECODE_BYTES);
    }

    #[test]
    fn values_larger_than_a_limit_tier_decode() {
        let values: Vec<u32> = (0..100_000).collect();
        let bytes = encode(&values).unwrap();
        assert_eq!(bytes.len(), 8 + 400_000);
        assert_eq!(decode::<Vec<u32>>(&bytes).unwrap(), values);
        let text = "x".repeat(5000);
        assert_eq!(decode::<String>(&encode(&text).unwrap()).unwrap(), text);
    }

    #[test]
    fn content_hash_is_sha256() {
        assert_eq!(
            hash_to_hex(&content_hash(b"abc")),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
        assert_eq!(
            hash_to_hex(&content_hash(b"")),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"
        );
    }

    #[test]
    fn hash_hex_round_trips_and_rejects_bad_text() {
        let hash = content_hash(b"flarefit");
        assert_eq!(hash_from_hex(&hash_to_hex(&hash)), Some(hash));
        assert_eq!(
            hash_from_hex(&hash_to_hex(&hash).to_uppercase()),
            Some(hash)
        );
        for bad in [
            "",
            "00",
            &"g".repeat(64),
            &"0".repeat(63),
            &"0".repeat(65),
            &"é".repeat(32),
        ] {
            assert_eq!(hash_from_hex(bad), None, "{bad}");
        }
    }

    const TEST_KIND: FrameKind = FrameKind {
        magic: *b"TESTFMT\0",
        version: 3,
    };

    #[test]
    fn frame_layout_is_pinned() {
        let framed = frame(TEST_KIND, &[0xde, 0xad]);
        let mut expected = b"TESTFMT\0".to_vec();
        expected.extend_from_slice(&[3, 0, 0, 0]);
        expected.extend_from_slice(&[2, 0, 0, 0, 0, 0, 0, 0]);
        expected.extend_from_slice(&[0xde, 0xad]);
        let checksum = crc32fast::hash(&expected);
        expected.extend_from_slice(&checksum.to_le_bytes());
        assert_eq!(framed, expected);
        assert_eq!(unframe(TEST_KIND, &framed, 100), Ok(&[0xde, 0xad][..]));
    }

    #[test]
    fn crc32_is_the_ieee_polynomial() {
        assert_eq!(crc32fast::hash(b"123456789"), 0xcbf4_3926);
    }

    fn with_length_field(mut framed: Vec<u8>, claimed: u64) -> Vec<u8> {
        framed[12..20].copy_from_slice(&claimed.to_le_bytes());
        framed
    }

    #[test]
    fn unframe_reports_each_problem() {
        let framed = frame(TEST_KIND, b"payload");
        let mut flipped = framed.clone();
        flipped[FRAME_HEADER_BYTES + 2] ^= 0x10;
        let mut wrong_magic = framed.clone();
        wrong_magic[0] = b'X';
        let mut wrong_version = framed.clone();
        wrong_version[8] = 4;
        let mut longer = framed.clone();
        longer.push(0);
        let cases: Vec<(&str, Vec<u8>, FrameError)> = vec![
            (
                "empty",
                vec![],
                FrameError::TooShort {
                    bytes: 0,
                    minimum: 24,
                },
            ),
            (
                "short",
                framed[..23].to_vec(),
                FrameError::TooShort {
                    bytes: 23,
                    minimum: 24,
                },
            ),
            (
                "truncated",
                framed[..framed.len() - 1].to_vec(),
                FrameError::Truncated {
                    claimed: 7,
                    needed: 31,
                    bytes: 30,
                },
            ),
            (
                "trailing",
                longer,
                FrameError::TrailingBytes {
                    claimed: 7,
                    needed: 31,
                    bytes: 32,
                },
            ),
            (
                "huge length",
                with_length_field(framed.clone(), u64::MAX),
                FrameError::PayloadTooLarge {
                    claimed: u64::MAX,
                    limit: 100,
                },
            ),
            (
                "length over the file",
                with_length_field(framed.clone(), 50),
                FrameError::Truncated {
                    claimed: 50,
                    needed: 74,
                    bytes: 31,
                },
            ),
            (
                "magic",
                wrong_magic,
                FrameError::BadMagic {
                    found: *b"XESTFMT\0",
                    expected: *b"TESTFMT\0",
                },
            ),
            (
                "version",
                wrong_version,
                FrameError::UnsupportedVersion {
                    found: 4,
                    supported: 3,
                },
            ),
        ];
        for (label, bytes, expected) in cases {
            assert_eq!(unframe(TEST_KIND, &bytes, 100), Err(expected), "{label}");
        }
        assert!(matches!(
            unframe(TEST_KIND, &flipped, 100),
            Err(FrameError::Checksum { .. })
        ));
    }

    #[test]
    fn error_messages_name_the_problem() {
        let message = FrameError::Truncated {
            claimed: 1234,
            needed: 1258,
            bytes: 1000,
        }
        .to_string();
        assert_eq!(
            message,
            "truncated: header says 1234 payload bytes (1258 bytes with header and checksum), file has 1000 bytes"
        );
        let message = FrameError::BadMagic {
            found: *b"PNG\0\0\0\0\0",
            expected: *b"FLRFTBL\0",
        }
        .to_string();
        assert!(message.starts_with("not a FLRFTBL file"), "{message}");
    }
}
