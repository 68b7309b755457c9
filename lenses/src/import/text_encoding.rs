//! Decoding the bytes of a lens file into text. Zemax OpticStudio writes UTF-16
//! little-endian with a byte-order mark by default; other tools write ASCII or UTF-8. The
//! byte-order mark decides: `FF FE` is UTF-16 LE, `FE FF` UTF-16 BE, `EF BB BF` UTF-8; bytes
//! without one are read as UTF-8 (ASCII included).

use super::import_error::ImportError;

/// The text of `bytes`, decoded by its byte-order mark (which is dropped); `file` names the
/// file in errors. Fails for invalid UTF-8, an odd UTF-16 length or an unpaired surrogate.
pub fn decode_lens_text(bytes: &[u8], file: &str) -> Result<String, ImportError> {
    let decode_error = |message: String| ImportError::Read {
        file: file.to_string(),
        message,
    };
    if let Some(rest) = bytes.strip_prefix(&[0xFF, 0xFE]) {
        return decode_utf16(rest, u16::from_le_bytes).map_err(decode_error);
    }
    if let Some(rest) = bytes.strip_prefix(&[0xFE, 0xFF]) {
        return decode_utf16(rest, u16::from_be_bytes).map_err(decode_error);
    }
    let rest = bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]).unwrap_or(bytes);
    String::from_utf8(rest.to_vec()).map_err(|error| {
        decode_error(format!(
            "not UTF-8 text (and no UTF-16 byte-order mark): invalid byte at offset {}",
            error.utf8_error().valid_up_to() + (bytes.len() - rest.len())
        ))
    })
}

/// UTF-16 code units read by `unit_of` from pairs of bytes.
fn decode_utf16(bytes: &[u8], unit_of: fn([u8; 2]) -> u16) -> Result<String, String> {
    if !bytes.len().is_multiple_of(2) {
        return Err(format!(
            "UTF-16 text (byte-order mark found) of an odd length, {} bytes after the mark",
            bytes.len()
        ));
    }
    let units = bytes
        .chunks_exact(2)
        .map(|pair| unit_of([pair[0], pair[1]]));
    char::decode_utf16(units)
        .enumerate()
        .map(|(index, decoded)| {
            decoded.map_err(|error| {
                format!(
                    "UTF-16 text with an unpaired surrogate {:#06x} at code unit {index}",
                    error.unpaired_surrogate()
                )
            })
        })
        .collect()
}

/// `text` as UTF-16 little-endian with a byte-order mark, as OpticStudio writes it.
pub fn encode_utf16_le_with_mark(text: &str) -> Vec<u8> {
    let mut bytes = vec![0xFF, 0xFE];
    for unit in text.encode_utf16() {
        bytes.extend_from_slice(&unit.to_le_bytes());
    }
    bytes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn byte_order_marks_decide_the_encoding() {
        let text = "SURF 1\n  COMM Ø 25 mm\n";
        assert_eq!(
            decode_lens_text(&encode_utf16_le_with_mark(text), "a.zmx").unwrap(),
            text
        );
        let mut big_endian = vec![0xFE, 0xFF];
        for unit in text.encode_utf16() {
            big_endian.extend_from_slice(&unit.to_be_bytes());
        }
        assert_eq!(decode_lens_text(&big_endian, "a.zmx").unwrap(), text);
        let mut utf8 = vec![0xEF, 0xBB, 0xBF];
        utf8.extend_from_slice(text.as_bytes());
        assert_eq!(decode_lens_text(&utf8, "a.zmx").unwrap(), text);
        assert_eq!(decode_lens_text(b"SURF 0\n", "a.zmx").unwrap(), "SURF 0\n");
    }

    #[test]
    fn broken_text_is_refused_with_the_file_named() {
        let error = decode_lens_text(&[b'S', 0xFF, b'x'], "bad.zmx").unwrap_err();
        assert_eq!(
            error.to_string(),
            "cannot read `bad.zmx`: not UTF-8 text (and no UTF-16 byte-order mark): invalid byte at offset 1"
        );
        let error = decode_lens_text(&[0xFF, 0xFE, b'S'], "odd.zmx").unwrap_err();
        assert!(error.to_string().contains("odd length, 1 bytes"), "{error}");
        let error = decode_lens_text(&[0xFF, 0xFE, 0x00, 0xD8, b'S', 0], "s.zmx").unwrap_err();
        assert!(
            error
                .to_string()
                .contains("unpaired surrogate 0xd800 at code unit 0"),
            "{error}"
        );
    }
}
