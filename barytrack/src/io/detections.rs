//! `detections.csv`: which sensory cell detects which food in which frame.
//!
//! ```text
//! frame,sensor,item
//! 0,2,17
//! ```
//! Rows are grouped by increasing frame. `sensor` must be an id from
//! `organism.toml` and `item` a food listed in `foods.csv` for that frame; a
//! `(sensor, item)` pair appears at most once per frame.

use std::collections::HashSet;
use std::path::Path;

use crate::error::{InputError, Result};
use crate::io::csv_lines::{parse_unsigned, CsvLines};
use crate::io::foods::FoodFrame;
use crate::io::organism::Organism;

pub const DETECTIONS_HEADER: [&str; 3] = ["frame", "sensor", "item"];

/// One detection of a food by a sensory cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Detection {
    pub sensor: u32,
    pub item: u64,
    pub line: usize,
}

/// Streams `detections.csv` in step with the food frames.
pub struct DetectionReader {
    lines: CsvLines,
    pending: Option<(u64, Detection)>,
    finished: bool,
    last_frame: Option<u64>,
    pairs: HashSet<(u32, u64)>,
    items: HashSet<u64>,
}

impl DetectionReader {
    pub fn open(path: &Path) -> Result<Self> {
        Ok(DetectionReader {
            lines: CsvLines::open(path, &DETECTIONS_HEADER)?,
            pending: None,
            finished: false,
            last_frame: None,
            pairs: HashSet::new(),
            items: HashSet::new(),
        })
    }

    fn read_row(&mut self) -> Result<Option<(u64, Detection)>> {
        let path = self.lines.path().to_path_buf();
        let Some(record) = self.lines.next_record()? else {
            return Ok(None);
        };
        let line = record.line;
        let frame = parse_unsigned(&path, line, "frame", record.field(0))?;
        let sensor = parse_unsigned(&path, line, "sensor", record.field(1))?;
        let sensor = u32::try_from(sensor)
            .map_err(|_| InputError::new(&path, line, format!("sensor = {sensor} is too large")))?;
        let item = parse_unsigned(&path, line, "item", record.field(2))?;
        if let Some(last) = self.last_frame {
            if frame < last {
                return Err(InputError::new(
                    &path,
                    line,
                    format!("frame = {frame} after frame {last}: frames must increase"),
                )
                .into());
            }
        }
        self.last_frame = Some(frame);
        Ok(Some((frame, Detection { sensor, item, line })))
    }

    fn peek(&mut self) -> Result<Option<(u64, Detection)>> {
        if self.pending.is_none() && !self.finished {
            self.pending = self.read_row()?;
            self.finished = self.pending.is_none();
        }
        Ok(self.pending)
    }

    /// Collects the detections of `frame` into `out`, checking each against the
    /// organism and the frame's foods.
    pub fn detections_for(
        &mut self,
        frame: &FoodFrame,
        organism: &Organism,
        out: &mut Vec<Detection>,
    ) -> Result<()> {
        out.clear();
        self.pairs.clear();
        self.items.clear();
        self.items.extend(frame.observations.iter().map(|o| o.item));
        while let Some((row_frame, detection)) = self.peek()? {
            if row_frame < frame.frame {
                return Err(self
                    .error(
                        detection.line,
                        format!("frame = {row_frame} has no foods in foods.csv"),
                    )
                    .into());
            }
            if row_frame > frame.frame {
                break;
            }
            self.pending = None;
            if organism.sensor(detection.sensor).is_none() {
                return Err(self
                    .error(
                        detection.line,
                        format!("sensor = {} is not in organism.toml", detection.sensor),
                    )
                    .into());
            }
            if !self.items.contains(&detection.item) {
                return Err(self
                    .error(
                        detection.line,
                        format!(
                            "item = {} is not in foods.csv for frame {row_frame}",
                            detection.item
                        ),
                    )
                    .into());
            }
            if !self.pairs.insert((detection.sensor, detection.item)) {
                return Err(self
                    .error(
                        detection.line,
                        format!(
                            "sensor {} detects item {} twice in frame {row_frame}",
                            detection.sensor, detection.item
                        ),
                    )
                    .into());
            }
            out.push(detection);
        }
        Ok(())
    }

    /// Checks that no detections are left after the last food frame.
    pub fn finish(&mut self) -> Result<()> {
        if let Some((row_frame, detection)) = self.peek()? {
            return Err(self
                .error(
                    detection.line,
                    format!("frame = {row_frame} has no foods in foods.csv"),
                )
                .into());
        }
        Ok(())
    }

    fn error(&self, line: usize, message: String) -> InputError {
        InputError::new(self.lines.path(), line, message)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Vec3;
    use crate::io::foods::FoodObservation;
    use crate::io::organism::SensoryCell;

    fn check(body: &str) -> String {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("detections.csv");
        std::fs::write(&path, format!("frame,sensor,item\n{body}")).unwrap();
        let organism = Organism {
            body_radius: 0.3,
            sensors: vec![SensoryCell {
                id: 1,
                position: Vec3::x(),
                direction: Vec3::x(),
                range: None,
                half_angle: 1.0,
            }],
        };
        let frames: Vec<FoodFrame> = [0u64, 2]
            .iter()
            .map(|&f| FoodFrame {
                frame: f,
                first_line: 0,
                observations: vec![FoodObservation {
                    item: 5,
                    local: Vec3::x(),
                    line: 0,
                }],
            })
            .collect();
        let run = || -> Result<usize> {
            let mut reader = DetectionReader::open(&path)?;
            let mut out = Vec::new();
            let mut total = 0;
            for frame in &frames {
                reader.detections_for(frame, &organism, &mut out)?;
                total += out.len();
            }
            reader.finish()?;
            Ok(total)
        };
        match run() {
            Ok(n) => format!("ok {n}"),
            Err(e) => e
                .to_string()
                .replace(&format!("{}", path.display()), "detections.csv"),
        }
    }

    #[test]
    fn detection_validation_cases() {
        let cases: &[(&str, &str)] = &[
            ("0,1,5\n2,1,5\n", "ok 2"),
            ("", "ok 0"),
            (
                "0,7,5\n",
                "detections.csv:2: sensor = 7 is not in organism.toml",
            ),
            (
                "0,1,6\n",
                "detections.csv:2: item = 6 is not in foods.csv for frame 0",
            ),
            (
                "0,1,5\n0,1,5\n",
                "detections.csv:3: sensor 1 detects item 5 twice in frame 0",
            ),
            (
                "1,1,5\n",
                "detections.csv:2: frame = 1 has no foods in foods.csv",
            ),
            (
                "3,1,5\n",
                "detections.csv:2: frame = 3 has no foods in foods.csv",
            ),
            (
                "2,1,5\n0,1,5\n",
                "detections.csv:3: frame = 0 after frame 2: frames must increase",
            ),
        ];
        for (body, expected) in cases {
            assert_eq!(check(body), *expected, "input {body:?}");
        }
    }
}
