//! `foods.csv`: the food items seen from the organism, one row per food per frame.
//!
//! ```text
//! frame,item,x,y,z
//! 0,17,1.25,-0.5,3.0
//! ```
//! `frame` and `item` are non-negative integers, `x,y,z` the food's position in
//! the organism's body frame of that frame (finite numbers). Rows of one frame
//! are contiguous and frames increase. An item appears at most once per frame.

use std::collections::HashMap;
use std::path::Path;

use crate::error::{InputError, Result};
use crate::geometry::Vec3;
use crate::io::csv_lines::{parse_finite, parse_unsigned, CsvLines};

pub const FOODS_HEADER: [&str; 5] = ["frame", "item", "x", "y", "z"];

/// One food seen in one frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FoodObservation {
    pub item: u64,
    /// Position in the body frame of this frame.
    pub local: Vec3,
    /// Line in the source file (0 when the frame was made in memory).
    pub line: usize,
}

/// All foods seen in one frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FoodFrame {
    pub frame: u64,
    /// Line of the frame's first row (0 when made in memory).
    pub first_line: usize,
    pub observations: Vec<FoodObservation>,
}

/// Streams `foods.csv` frame by frame, validating as it goes.
pub struct FoodFrameReader {
    lines: CsvLines,
    pending: Option<(u64, FoodObservation)>,
    last_frame: Option<u64>,
    first_line_of_item: HashMap<u64, usize>,
    finished: bool,
}

impl FoodFrameReader {
    pub fn open(path: &Path) -> Result<Self> {
        Ok(Self::from_lines(CsvLines::open(path, &FOODS_HEADER)?))
    }

    pub fn from_lines(lines: CsvLines) -> Self {
        FoodFrameReader {
            lines,
            pending: None,
            last_frame: None,
            first_line_of_item: HashMap::new(),
            finished: false,
        }
    }

    pub fn path(&self) -> &Path {
        self.lines.path()
    }

    fn read_row(&mut self) -> Result<Option<(u64, FoodObservation)>> {
        let path = self.lines.path().to_path_buf();
        let Some(record) = self.lines.next_record()? else {
            return Ok(None);
        };
        let line = record.line;
        let frame = parse_unsigned(&path, line, "frame", record.field(0))?;
        let item = parse_unsigned(&path, line, "item", record.field(1))?;
        let x = parse_finite(&path, line, "x", record.field(2))?;
        let y = parse_finite(&path, line, "y", record.field(3))?;
        let z = parse_finite(&path, line, "z", record.field(4))?;
        Ok(Some((
            frame,
            FoodObservation {
                item,
                local: Vec3::new(x, y, z),
                line,
            },
        )))
    }

    /// Reads the next frame into `frame` (reusing its allocation). Returns
    /// `false` at the end of the file.
    pub fn next_frame_into(&mut self, frame: &mut FoodFrame) -> Result<bool> {
        frame.observations.clear();
        self.first_line_of_item.clear();
        if self.finished {
            return Ok(false);
        }
        let first = match self.pending.take() {
            Some(row) => row,
            None => match self.read_row()? {
                Some(row) => row,
                None => {
                    self.finished = true;
                    return Ok(false);
                }
            },
        };
        let (frame_number, observation) = first;
        if let Some(last) = self.last_frame {
            if frame_number <= last {
                return Err(InputError::new(
                    self.path(),
                    observation.line,
                    format!("frame = {frame_number} after frame {last}: frames must be contiguous and increasing"),
                )
                .into());
            }
        }
        self.last_frame = Some(frame_number);
        frame.frame = frame_number;
        frame.first_line = observation.line;
        self.push_checked(frame, observation)?;
        loop {
            match self.read_row()? {
                None => {
                    self.finished = true;
                    break;
                }
                Some((next_frame, next)) if next_frame == frame_number => {
                    self.push_checked(frame, next)?;
                }
                Some(row) => {
                    self.pending = Some(row);
                    break;
                }
            }
        }
        Ok(true)
    }

    fn push_checked(&mut self, frame: &mut FoodFrame, observation: FoodObservation) -> Result<()> {
        if let Some(previous) = self
            .first_line_of_item
            .insert(observation.item, observation.line)
        {
            return Err(InputError::new(
                self.path(),
                observation.line,
                format!(
                    "item = {} appears twice in frame {} (first on line {previous})",
                    observation.item, frame.frame
                ),
            )
            .into());
        }
        frame.observations.push(observation);
        Ok(())
    }
}

/// Writes the header of `foods.csv`.
pub fn header_line() -> String {
    format!("{}\n", FOODS_HEADER.join(","))
}

/// Formats one row of `foods.csv` (shortest round-trip float text).
pub fn format_row(out: &mut String, frame: u64, item: u64, local: &Vec3) {
    use std::fmt::Write;
    let _ = writeln!(out, "{frame},{item},{},{},{}", local.x, local.y, local.z);
}

/// Reads a whole `foods.csv` into memory (tests and small runs).
pub fn read_all_frames(path: &Path) -> Result<Vec<FoodFrame>> {
    let mut reader = FoodFrameReader::open(path)?;
    let mut frames = Vec::new();
    let mut frame = FoodFrame::default();
    while reader.next_frame_into(&mut frame)? {
        frames.push(frame.clone());
    }
    Ok(frames)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Writes `text` as foods.csv and returns the first error message, or "ok".
    fn check(text: &str) -> String {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("foods.csv");
        std::fs::write(&path, text).unwrap();
        match read_all_frames(&path) {
            Ok(frames) => format!("ok {}", frames.len()),
            Err(e) => e
                .to_string()
                .replace(&format!("{}", path.display()), "foods.csv"),
        }
    }

    #[test]
    fn food_file_validation_cases() {
        let header = "frame,item,x,y,z\n";
        let cases: &[(&str, &str)] = &[
            ("0,1,1,2,3\n0,2,1,2,3\n1,1,0,0,0\n", "ok 2"),
            ("# comment\n\n0,1,1,2,3\n", "ok 1"),
            (
                "0,1,1,2,3\n0,1,4,5,6\n",
                "foods.csv:3: item = 1 appears twice in frame 0 (first on line 2)",
            ),
            (
                "0,1,NaN,2,3\n",
                "foods.csv:2: x = `NaN` is not a finite number",
            ),
            (
                "0,1,1,inf,3\n",
                "foods.csv:2: y = `inf` is not a finite number",
            ),
            ("0,1,1,2,abc\n", "foods.csv:2: z = `abc` is not a number"),
            (
                "0,-1,1,2,3\n",
                "foods.csv:2: item = `-1` is not a non-negative integer",
            ),
            (
                "0,1,1,2\n",
                "foods.csv:2: expected 5 fields, found 4: `0,1,1,2`",
            ),
            (
                "1,1,1,2,3\n0,1,1,2,3\n",
                "foods.csv:3: frame = 0 after frame 1: frames must be contiguous and increasing",
            ),
            (
                "0,1,1,2,3\n1,1,1,2,3\n0,2,1,2,3\n",
                "foods.csv:4: frame = 0 after frame 1: frames must be contiguous and increasing",
            ),
        ];
        for (body, expected) in cases {
            assert_eq!(
                check(&format!("{header}{body}")),
                *expected,
                "input {body:?}"
            );
        }
        assert_eq!(
            check("frame,item,x,y\n"),
            "foods.csv:1: header is `frame,item,x,y`; expected `frame,item,x,y,z`"
        );
        assert_eq!(
            check(""),
            "foods.csv:0: file is empty; expected the header `frame,item,x,y,z`"
        );
    }
}
