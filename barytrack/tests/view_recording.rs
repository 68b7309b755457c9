//! The Rerun recording written by `barytrack view` is read back with Rerun's
//! own decoder: its entity paths and frame count are as expected.
#![cfg(feature = "view")]

use std::process::Command;

use barytrack::view::read_recording_summary;

#[test]
fn recording_reads_back_with_the_expected_entities_and_frames() {
    let dir = tempfile::tempdir().unwrap();
    let run = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_barytrack"))
            .args(args)
            .current_dir(dir.path())
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    run(&[
        "simulate",
        "--out",
        "run",
        "--frames",
        "150",
        "--sensors",
        "4",
    ]);
    run(&["view", "run", "--out", "run.rrd"]);
    let summary = read_recording_summary(&dir.path().join("run.rrd")).unwrap();
    assert_eq!(summary.frames, 150);
    assert_eq!(
        (summary.first_frame, summary.last_frame),
        (Some(0), Some(149))
    );
    let mut expected: Vec<String> = [
        "/world",
        "/world/bounds",
        "/world/detections",
        "/world/foods",
        "/world/halos",
        "/world/organism",
        "/world/organism/body",
        "/world/organism/cells",
        "/world/path",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    expected.extend((0..4).map(|k| format!("/world/organism/sensor_{k}")));
    for path in &expected {
        assert!(
            summary.entity_paths.contains(path),
            "missing {path} in {:?}",
            summary.entity_paths
        );
    }
    assert!(!dir.path().join("run.rrd.tmp").exists());

    run(&["view", "run", "--out", "every10.rrd", "--every", "10"]);
    let thinned = read_recording_summary(&dir.path().join("every10.rrd")).unwrap();
    assert_eq!(thinned.frames, 15);
    assert_eq!(thinned.last_frame, Some(140));
}
