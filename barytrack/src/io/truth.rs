//! Ground truth written by `barytrack simulate` into `RUN/truth/`.
//!
//! `poses.csv`: the organism's true pose per frame (body → global; the
//! quaternion has `qw ≥ 0`).
//! ```text
//! frame,x,y,z,qw,qx,qy,qz
//! ```
//! `foods.csv`: every food's true global position and the frames it existed.
//! ```text
//! item,x,y,z,first_frame,last_frame
//! ```

use std::collections::HashMap;
use std::io::Write;
use std::path::Path;

use nalgebra::{Quaternion, UnitQuaternion};

use crate::error::{BarytrackError, InputError, Result};
use crate::geometry::{Pose, Vec3};
use crate::io::atomic_file::AtomicFile;
use crate::io::csv_lines::{parse_finite, parse_unsigned, CsvLines};

pub const TRUTH_POSES_FILE: &str = "poses.csv";
pub const TRUTH_FOODS_FILE: &str = "foods.csv";
pub const TRUTH_POSES_HEADER: [&str; 8] = ["frame", "x", "y", "z", "qw", "qx", "qy", "qz"];
pub const TRUTH_FOODS_HEADER: [&str; 6] = ["item", "x", "y", "z", "first_frame", "last_frame"];

/// A food's true global position and lifetime.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TruthFood {
    pub item: u64,
    pub global: Vec3,
    pub first_frame: u64,
    pub last_frame: u64,
}

/// Writes one pose as `x,y,z,qw,qx,qy,qz` (no frame, no newline).
pub fn write_pose_fields(out: &mut impl Write, pose: &Pose) -> std::io::Result<()> {
    let mut q = *pose.rotation.quaternion();
    if q.w < 0.0 {
        q = -q;
    }
    write!(
        out,
        "{},{},{},{},{},{},{}",
        pose.position.x, pose.position.y, pose.position.z, q.w, q.i, q.j, q.k
    )
}

/// Streams `truth/poses.csv`.
pub struct TruthPoseWriter {
    file: AtomicFile,
}

impl TruthPoseWriter {
    pub fn create(path: &Path) -> Result<Self> {
        let mut file = AtomicFile::create(path)?;
        file.write_all(format!("{}\n", TRUTH_POSES_HEADER.join(",")).as_bytes())?;
        Ok(TruthPoseWriter { file })
    }

    pub fn write(&mut self, frame: u64, pose: &Pose) -> Result<()> {
        let target = self.file.target().to_path_buf();
        let out = self.file.writer();
        (|| -> std::io::Result<()> {
            write!(out, "{frame},")?;
            write_pose_fields(out, pose)?;
            out.write_all(b"\n")
        })()
        .map_err(|e| BarytrackError::io(&target, e))
    }

    pub fn commit(self) -> Result<()> {
        self.file.commit()
    }
}

/// Streams `truth/foods.csv`.
pub struct TruthFoodWriter {
    file: AtomicFile,
}

impl TruthFoodWriter {
    pub fn create(path: &Path) -> Result<Self> {
        let mut file = AtomicFile::create(path)?;
        file.write_all(format!("{}\n", TRUTH_FOODS_HEADER.join(",")).as_bytes())?;
        Ok(TruthFoodWriter { file })
    }

    pub fn write(&mut self, food: &TruthFood) -> Result<()> {
        let line = format!(
            "{},{},{},{},{},{}\n",
            food.item,
            food.global.x,
            food.global.y,
            food.global.z,
            food.first_frame,
            food.last_frame
        );
        self.file.write_all(line.as_bytes())
    }

    pub fn commit(self) -> Result<()> {
        self.file.commit()
    }
}

/// Parses `x,y,z,qw,qx,qy,qz` starting at `first` of a record.
pub fn parse_pose_fields(
    path: &Path,
    line: usize,
    record: &crate::io::csv_lines::CsvRecord<'_>,
    first: usize,
) -> Result<Pose, InputError> {
    let names = ["x", "y", "z", "qw", "qx", "qy", "qz"];
    let mut v = [0.0; 7];
    for (k, name) in names.iter().enumerate() {
        v[k] = parse_finite(path, line, name, record.field(first + k))?;
    }
    let q = Quaternion::new(v[3], v[4], v[5], v[6]);
    if q.norm() < 0.5 {
        return Err(InputError::new(
            path,
            line,
            format!(
                "quaternion ({}, {}, {}, {}) is not a rotation",
                v[3], v[4], v[5], v[6]
            ),
        ));
    }
    Ok(Pose {
        rotation: UnitQuaternion::from_quaternion(q),
        position: Vec3::new(v[0], v[1], v[2]),
    })
}

/// Streams `truth/poses.csv`.
pub struct TruthPoseReader {
    lines: CsvLines,
}

impl TruthPoseReader {
    pub fn open(path: &Path) -> Result<Self> {
        Ok(TruthPoseReader {
            lines: CsvLines::open(path, &TRUTH_POSES_HEADER)?,
        })
    }

    /// The next `(frame, pose, line)`, or `None` at the end.
    pub fn next_pose(&mut self) -> Result<Option<(u64, Pose, usize)>> {
        let path = self.lines.path().to_path_buf();
        let Some(record) = self.lines.next_record()? else {
            return Ok(None);
        };
        let line = record.line;
        let frame = parse_unsigned(&path, line, "frame", record.field(0))?;
        let pose = parse_pose_fields(&path, line, &record, 1)?;
        Ok(Some((frame, pose, line)))
    }

    /// The pose of `frame`, skipping earlier frames; an error if it is missing.
    pub fn pose_of(&mut self, frame: u64) -> Result<Pose> {
        loop {
            match self.next_pose()? {
                Some((f, pose, _)) if f == frame => return Ok(pose),
                Some((f, _, line)) if f > frame => {
                    return Err(InputError::new(
                        self.lines.path(),
                        line,
                        format!("no true pose for frame {frame} (next is frame {f})"),
                    )
                    .into())
                }
                Some(_) => continue,
                None => {
                    return Err(InputError::new(
                        self.lines.path(),
                        0,
                        format!("no true pose for frame {frame}"),
                    )
                    .into())
                }
            }
        }
    }
}

/// Reads `truth/foods.csv` into a map by item id.
pub fn read_truth_foods(path: &Path) -> Result<HashMap<u64, TruthFood>> {
    let mut lines = CsvLines::open(path, &TRUTH_FOODS_HEADER)?;
    let path = path.to_path_buf();
    let mut foods = HashMap::new();
    while let Some(record) = lines.next_record()? {
        let line = record.line;
        let item = parse_unsigned(&path, line, "item", record.field(0))?;
        let x = parse_finite(&path, line, "x", record.field(1))?;
        let y = parse_finite(&path, line, "y", record.field(2))?;
        let z = parse_finite(&path, line, "z", record.field(3))?;
        let first_frame = parse_unsigned(&path, line, "first_frame", record.field(4))?;
        let last_frame = parse_unsigned(&path, line, "last_frame", record.field(5))?;
        let food = TruthFood {
            item,
            global: Vec3::new(x, y, z),
            first_frame,
            last_frame,
        };
        if foods.insert(item, food).is_some() {
            return Err(
                InputError::new(&path, line, format!("item = {item} appears twice")).into(),
            );
        }
    }
    Ok(foods)
}
