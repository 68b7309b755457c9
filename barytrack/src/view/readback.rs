//! Reading a recording back (tests and checks), with Rerun's own decoder.

use std::path::Path;

use rerun::external::re_entity_db::{LogSource, StoreBundle};
use rerun::external::re_log_types::TimeInt;
use rerun::StoreKind;

use crate::error::{BarytrackError, Result};

/// What a recording holds.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RecordingSummary {
    /// Every entity path with data, sorted.
    pub entity_paths: Vec<String>,
    /// Distinct times with data on the `frame` timeline.
    pub frames: u64,
    pub first_frame: Option<i64>,
    pub last_frame: Option<i64>,
}

/// Decodes the `.rrd` at `path` and summarises its (single) recording.
pub fn read_recording_summary(path: &Path) -> Result<RecordingSummary> {
    let file = std::fs::File::open(path).map_err(|e| BarytrackError::io(path, e))?;
    let bundle = StoreBundle::from_rrd(
        std::io::BufReader::new(file),
        &LogSource::File {
            path: path.to_path_buf(),
        },
    )
    .map_err(|e| {
        BarytrackError::Runtime(format!(
            "{}: cannot decode the recording: {e}",
            path.display()
        ))
    })?;
    let db = bundle
        .entity_dbs()
        .find(|db| db.store_kind() == StoreKind::Recording)
        .ok_or_else(|| {
            BarytrackError::Runtime(format!("{}: no recording inside", path.display()))
        })?;
    let entity_paths = db.sorted_entity_paths().map(|p| p.to_string()).collect();
    let timeline = rerun::TimelineName::from_static_str("frame");
    let mut frames = 0u64;
    let (mut first_frame, mut last_frame) = (None, None);
    let mut cursor = TimeInt::MIN;
    while let Some(time) = db.next_time_on_timeline(&timeline, cursor) {
        frames += 1;
        first_frame.get_or_insert(time.as_i64());
        last_frame = Some(time.as_i64());
        cursor = time;
    }
    Ok(RecordingSummary {
        entity_paths,
        frames,
        first_frame,
        last_frame,
    })
}
