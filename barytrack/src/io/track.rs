//! The output of `barytrack locate`.
//!
//! `TRACK.csv`, one row per frame (pose body → global, `qw ≥ 0`):
//! ```text
//! frame,x,y,z,qw,qx,qy,qz,condition,residual,references,status
//! 12,0.61,0.02,-0.1,0.99,0.0,0.1,0.0,3.2,2.1e-15,4;9;11;15,ok
//! ```
//! `residual` is the consistency residual (length unit, see
//! [`crate::locate::consistency`]). `references` lists the item ids the
//! estimate rests on, separated by `;`. `status` is `first` (the first frame,
//! which defines the global frame), `ok`, `degenerate-fallback` (the method's
//! set was degenerate; the rigid fit over all visible known foods placed the
//! organism and the new foods), `inconsistent` (the residual is above
//! `--max-residual` times the foods' spread), or `degenerate` (no acceptable
//! set, not even for the rigid fit: the pose is a finite best effort, and no
//! food was located in that frame).
//!
//! `TRACK.foods.csv` (the track's path with its extension replaced by
//! `foods.csv`), one row per food when it is first located:
//! ```text
//! item,frame,x,y,z,condition
//! ```

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::{BarytrackError, InputError, Result};
use crate::io::atomic_file::AtomicFile;
use crate::io::csv_lines::{parse_finite, parse_unsigned, CsvLines};
use crate::io::truth::{parse_pose_fields, write_pose_fields};
use crate::locate::{FrameEstimate, LocatedFood};

pub const TRACK_HEADER: [&str; 12] = [
    "frame",
    "x",
    "y",
    "z",
    "qw",
    "qx",
    "qy",
    "qz",
    "condition",
    "residual",
    "references",
    "status",
];
pub const TRACK_FOODS_HEADER: [&str; 6] = ["item", "frame", "x", "y", "z", "condition"];

/// The foods file that goes with a track file: `dir/name.csv` → `dir/name.foods.csv`.
pub fn foods_path_for(track: &Path) -> PathBuf {
    track.with_extension("foods.csv")
}

/// The status words, most serious last.
pub const STATUS_FIRST: &str = "first";
pub const STATUS_OK: &str = "ok";
pub const STATUS_FALLBACK: &str = "degenerate-fallback";
pub const STATUS_INCONSISTENT: &str = "inconsistent";
pub const STATUS_DEGENERATE: &str = "degenerate";

/// The status word of an estimate: `degenerate` before `inconsistent`
/// before `degenerate-fallback` (an inconsistent fallback frame reads
/// `inconsistent`).
pub fn status_of(estimate: &FrameEstimate) -> &'static str {
    if estimate.first_frame {
        STATUS_FIRST
    } else if estimate.degenerate {
        STATUS_DEGENERATE
    } else if estimate.inconsistent {
        STATUS_INCONSISTENT
    } else if estimate.fallback {
        STATUS_FALLBACK
    } else {
        STATUS_OK
    }
}

/// Streams a track and its foods, committing both at the end.
pub struct TrackWriter {
    poses: AtomicFile,
    foods: AtomicFile,
}

impl TrackWriter {
    pub fn create(track: &Path) -> Result<Self> {
        let mut poses = AtomicFile::create(track)?;
        poses.write_all(format!("{}\n", TRACK_HEADER.join(",")).as_bytes())?;
        let mut foods = AtomicFile::create(&foods_path_for(track))?;
        foods.write_all(format!("{}\n", TRACK_FOODS_HEADER.join(",")).as_bytes())?;
        Ok(TrackWriter { poses, foods })
    }

    pub fn write_frame(&mut self, estimate: &FrameEstimate, located: &[LocatedFood]) -> Result<()> {
        let target = self.poses.target().to_path_buf();
        let out = self.poses.writer();
        (|| -> std::io::Result<()> {
            write!(out, "{},", estimate.frame)?;
            write_pose_fields(out, &estimate.pose)?;
            write!(out, ",{},{},", estimate.condition, estimate.residual)?;
            for (k, item) in estimate.references.iter().enumerate() {
                if k > 0 {
                    out.write_all(b";")?;
                }
                write!(out, "{item}")?;
            }
            writeln!(out, ",{}", status_of(estimate))
        })()
        .map_err(|e| BarytrackError::io(&target, e))?;
        let target = self.foods.target().to_path_buf();
        let out = self.foods.writer();
        for food in located {
            writeln!(
                out,
                "{},{},{},{},{},{}",
                food.item, food.frame, food.global.x, food.global.y, food.global.z, food.condition
            )
            .map_err(|e| BarytrackError::io(&target, e))?;
        }
        Ok(())
    }

    pub fn commit(self) -> Result<()> {
        self.poses.commit()?;
        self.foods.commit()
    }

    /// Commits what was written to the track `destination` (and its foods
    /// file) instead, leaving the target track untouched.
    pub fn commit_as(self, destination: &Path) -> Result<()> {
        self.poses.commit_as(destination)?;
        self.foods.commit_as(&foods_path_for(destination))
    }
}

/// One row of a track file as read back.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackRow {
    pub estimate: FrameEstimate,
    pub status: String,
}

/// Reads a whole track file (for tests and small tracks).
pub fn read_track(path: &Path) -> Result<Vec<TrackRow>> {
    let mut lines = CsvLines::open(path, &TRACK_HEADER)?;
    let path = path.to_path_buf();
    let mut rows = Vec::new();
    while let Some(record) = lines.next_record()? {
        let line = record.line;
        let frame = parse_unsigned(&path, line, "frame", record.field(0))?;
        let pose = parse_pose_fields(&path, line, &record, 1)?;
        let condition = record
            .field(8)
            .parse::<f64>()
            .map_err(|_| InputError::new(&path, line, "condition is not a number"))?;
        let residual = record
            .field(9)
            .parse::<f64>()
            .map_err(|_| InputError::new(&path, line, "residual is not a number"))?;
        let references = record
            .field(10)
            .split(';')
            .filter(|s| !s.is_empty())
            .map(|s| parse_unsigned(&path, line, "references", s))
            .collect::<Result<Vec<u64>, InputError>>()?;
        let status = record.field(11).to_string();
        rows.push(TrackRow {
            estimate: FrameEstimate {
                frame,
                pose,
                condition,
                references,
                degenerate: status == STATUS_DEGENERATE,
                fallback: status == STATUS_FALLBACK,
                residual,
                inconsistent: status == STATUS_INCONSISTENT,
                first_frame: status == STATUS_FIRST,
                reference_switch: false,
            },
            status,
        });
    }
    Ok(rows)
}

/// Reads a whole track foods file.
pub fn read_track_foods(path: &Path) -> Result<Vec<LocatedFood>> {
    let mut lines = CsvLines::open(path, &TRACK_FOODS_HEADER)?;
    let path = path.to_path_buf();
    let mut foods = Vec::new();
    while let Some(record) = lines.next_record()? {
        let line = record.line;
        let item = parse_unsigned(&path, line, "item", record.field(0))?;
        let frame = parse_unsigned(&path, line, "frame", record.field(1))?;
        let x = parse_finite(&path, line, "x", record.field(2))?;
        let y = parse_finite(&path, line, "y", record.field(3))?;
        let z = parse_finite(&path, line, "z", record.field(4))?;
        let condition = parse_finite(&path, line, "condition", record.field(5))?;
        foods.push(LocatedFood {
            item,
            frame,
            global: crate::geometry::Vec3::new(x, y, z),
            condition,
        });
    }
    Ok(foods)
}
