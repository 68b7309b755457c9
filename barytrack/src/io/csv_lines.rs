//! A streaming reader of simple comma-separated files (no quoting: every
//! field is a number) that keeps line numbers for error messages. Blank lines
//! and lines starting with `#` are skipped. The first non-comment line must be
//! the expected header.

use std::fs::File;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};

use crate::error::{echo, BarytrackError, InputError, Result};

/// One data line: its 1-based number and its fields.
pub struct CsvRecord<'a> {
    pub line: usize,
    text: &'a str,
    ranges: &'a [(usize, usize)],
}

impl<'a> CsvRecord<'a> {
    pub fn len(&self) -> usize {
        self.ranges.len()
    }

    pub fn is_empty(&self) -> bool {
        self.ranges.is_empty()
    }

    /// The trimmed text of field `index` (0-based).
    pub fn field(&self, index: usize) -> &'a str {
        let (start, end) = self.ranges[index];
        self.text[start..end].trim()
    }
}

/// Line-by-line reader with a reused buffer.
pub struct CsvLines {
    path: PathBuf,
    reader: Box<dyn BufRead + Send>,
    line_number: usize,
    buffer: String,
    ranges: Vec<(usize, usize)>,
    expected_fields: usize,
}

impl CsvLines {
    /// Opens `path` and checks that its header is exactly `header` (comma-separated names).
    pub fn open(path: &Path, header: &[&str]) -> Result<Self> {
        let file = File::open(path).map_err(|e| BarytrackError::io(path, e))?;
        Self::from_reader(
            path,
            Box::new(BufReader::with_capacity(1 << 16, file)),
            header,
        )
    }

    /// Reads from any buffered source; `path` is only used in messages.
    pub fn from_reader(
        path: &Path,
        reader: Box<dyn BufRead + Send>,
        header: &[&str],
    ) -> Result<Self> {
        let mut lines = CsvLines {
            path: path.to_path_buf(),
            reader,
            line_number: 0,
            buffer: String::new(),
            ranges: Vec::new(),
            expected_fields: header.len(),
        };
        let expected = header.join(",");
        if !lines.advance()? {
            return Err(InputError::new(
                path,
                0,
                format!("file is empty; expected the header `{expected}`"),
            )
            .into());
        }
        let found = lines.current_text().trim().to_string();
        if found != expected {
            return Err(InputError::new(
                path,
                lines.line_number,
                format!("header is `{}`; expected `{expected}`", echo(&found)),
            )
            .into());
        }
        Ok(lines)
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    fn current_text(&self) -> &str {
        self.buffer.trim_end_matches(['\n', '\r'])
    }

    /// Reads the next non-blank, non-comment line into the buffer.
    fn advance(&mut self) -> Result<bool> {
        loop {
            self.buffer.clear();
            let read = self
                .reader
                .read_line(&mut self.buffer)
                .map_err(|e| BarytrackError::io(&self.path, e))?;
            if read == 0 {
                return Ok(false);
            }
            self.line_number += 1;
            let text = self.current_text().trim();
            if !text.is_empty() && !text.starts_with('#') {
                return Ok(true);
            }
        }
    }

    /// The next data record, checked to have the header's number of fields.
    pub fn next_record(&mut self) -> Result<Option<CsvRecord<'_>>> {
        if !self.advance()? {
            return Ok(None);
        }
        let line = self.line_number;
        let text = self.buffer.trim_end_matches(['\n', '\r']);
        self.ranges.clear();
        let mut start = 0;
        for (index, byte) in text.bytes().enumerate() {
            if byte == b',' {
                self.ranges.push((start, index));
                start = index + 1;
            }
        }
        self.ranges.push((start, text.len()));
        if self.ranges.len() != self.expected_fields {
            return Err(InputError::new(
                &self.path,
                line,
                format!(
                    "expected {} fields, found {}: `{}`",
                    self.expected_fields,
                    self.ranges.len(),
                    echo(text)
                ),
            )
            .into());
        }
        Ok(Some(CsvRecord {
            line,
            text,
            ranges: &self.ranges,
        }))
    }
}

/// Parses a non-negative integer field, naming the column on failure.
pub fn parse_unsigned(
    path: &Path,
    line: usize,
    column: &str,
    text: &str,
) -> Result<u64, InputError> {
    text.parse::<u64>().map_err(|_| {
        InputError::new(
            path,
            line,
            format!("{column} = `{}` is not a non-negative integer", echo(text)),
        )
    })
}

/// Parses a finite floating-point field; NaN and infinities are rejected.
pub fn parse_finite(path: &Path, line: usize, column: &str, text: &str) -> Result<f64, InputError> {
    let value = text.parse::<f64>().map_err(|_| {
        InputError::new(
            path,
            line,
            format!("{column} = `{}` is not a number", echo(text)),
        )
    })?;
    if !value.is_finite() {
        return Err(InputError::new(
            path,
            line,
            format!("{column} = `{}` is not a finite number", echo(text)),
        ));
    }
    Ok(value)
}
