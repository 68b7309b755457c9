//! The `barytrack` binary end to end: files written, exact round trips,
//! determinism, error messages and exit codes.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use barytrack::io::track::{foods_path_for, read_track, read_track_foods};
use barytrack::io::truth::{read_truth_foods, TruthPoseReader};

fn barytrack(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_barytrack"))
        .args(args)
        .current_dir(cwd)
        .output()
        .unwrap()
}

fn simulate(dir: &Path, name: &str, extra: &[&str]) -> PathBuf {
    let mut args = vec!["simulate", "--out", name, "--frames", "1200"];
    args.extend_from_slice(extra);
    let out = barytrack(&args, dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    dir.join(name)
}

#[test]
fn located_tracks_written_to_csv_match_the_truth_for_every_method() {
    let dir = tempfile::tempdir().unwrap();
    let run = simulate(dir.path(), "run", &["--seed", "11"]);
    let truth_foods = read_truth_foods(&run.join("truth/foods.csv")).unwrap();
    for method in ["paper", "best4", "lstsq", "rigid"] {
        let track = dir.path().join(format!("track_{method}.csv"));
        let out = barytrack(
            &[
                "locate",
                "run",
                "--method",
                method,
                "--out",
                track.to_str().unwrap(),
            ],
            dir.path(),
        );
        assert!(
            out.status.success(),
            "{method}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let rows = read_track(&track).unwrap();
        assert_eq!(rows.len(), 1200);
        assert_eq!(rows[0].status, "first");
        let mut truth = TruthPoseReader::open(&run.join("truth/poses.csv")).unwrap();
        for row in &rows {
            let pose = truth.pose_of(row.estimate.frame).unwrap();
            let error = (row.estimate.pose.position - pose.position).norm();
            assert!(
                error < 1e-9,
                "{method} frame {}: {error}",
                row.estimate.frame
            );
            assert!(row.estimate.pose.rotation.angle_to(&pose.rotation) < 1e-9);
            assert!(row.status == "ok" || row.status == "first");
        }
        let foods = read_track_foods(&foods_path_for(&track)).unwrap();
        assert_eq!(foods.len(), truth_foods.len(), "{method}");
        for food in foods {
            assert!(
                (food.global - truth_foods[&food.item].global).norm() < 1e-9,
                "{method} item {}",
                food.item
            );
        }
    }
}

#[test]
fn same_seed_gives_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let a = simulate(dir.path(), "a", &["--seed", "3", "--noise", "0.001"]);
    let b = simulate(dir.path(), "b", &["--seed", "3", "--noise", "0.001"]);
    for file in [
        "foods.csv",
        "detections.csv",
        "organism.toml",
        "truth/poses.csv",
        "truth/foods.csv",
    ] {
        assert_eq!(
            std::fs::read(a.join(file)).unwrap(),
            std::fs::read(b.join(file)).unwrap(),
            "{file}"
        );
    }
    let c = simulate(dir.path(), "c", &["--seed", "4", "--noise", "0.001"]);
    assert_ne!(
        std::fs::read(a.join("foods.csv")).unwrap(),
        std::fs::read(c.join("foods.csv")).unwrap()
    );
    for name in ["t1.csv", "t2.csv"] {
        assert!(barytrack(
            &["locate", "a", "--method", "best4", "--out", name],
            dir.path()
        )
        .status
        .success());
    }
    assert_eq!(
        std::fs::read(dir.path().join("t1.csv")).unwrap(),
        std::fs::read(dir.path().join("t2.csv")).unwrap()
    );
}

/// One bad-input case: the file contents, the expected exit code and a
/// piece of the single stderr line.
fn check_failure(foods: &str, expected_code: i32, expected_message: &str) {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    std::fs::create_dir_all(&run).unwrap();
    std::fs::write(run.join("foods.csv"), foods).unwrap();
    std::fs::write(dir.path().join("track.csv"), "previous contents").unwrap();
    let out = barytrack(
        &["locate", "run", "--method", "paper", "--out", "track.csv"],
        dir.path(),
    );
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(expected_code), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "errors print once: {stderr}");
    assert!(stderr.starts_with("barytrack: "), "{stderr}");
    assert!(
        stderr.contains(expected_message),
        "expected `{expected_message}` in {stderr}"
    );
    assert_eq!(
        std::fs::read_to_string(dir.path().join("track.csv")).unwrap(),
        "previous contents",
        "nothing half-written"
    );
    assert!(!dir.path().join("track.csv.tmp").exists());
}

#[test]
fn bad_inputs_are_reported_with_file_line_and_value() {
    let header = "frame,item,x,y,z\n";
    let good_frame = "0,1,1,0,0\n0,2,0,1,0\n0,3,0,0,1\n0,4,1,1,1\n";
    check_failure(
        &format!("{header}{good_frame}1,1,NaN,0,0\n"),
        3,
        "run/foods.csv:6: x = `NaN` is not a finite number",
    );
    check_failure(
        &format!("{header}{good_frame}1,1,1,0,0\n1,1,1,0,0\n"),
        3,
        "run/foods.csv:7: item = 1 appears twice in frame 1 (first on line 6)",
    );
    check_failure(
        &format!("{header}{good_frame}1,1,1,0,0\n1,2,0,1,0\n1,3,0,0,1\n1,9,1,1,1\n"),
        3,
        "run/foods.csv:6: frame 1 has 3 known foods [1, 2, 3]; at least 4 foods located in earlier frames must be visible",
    );
    check_failure(
        "frame,item,x\n",
        3,
        "run/foods.csv:1: header is `frame,item,x`; expected `frame,item,x,y,z`",
    );
}

#[test]
fn usage_and_io_errors_have_their_exit_codes() {
    let dir = tempfile::tempdir().unwrap();
    let cases: &[(&[&str], i32, &str)] = &[
        (
            &["locate", "run", "--method", "fast", "--out", "t.csv"],
            2,
            "method `fast` is not one of paper, best4, lstsq, rigid",
        ),
        (&["frobnicate"], 2, "unrecognized subcommand"),
        (
            &["locate", "missing", "--method", "rigid", "--out", "t.csv"],
            1,
            "missing/foods.csv",
        ),
        (
            &["simulate", "--out", "x", "--foods", "3"],
            2,
            "--foods = 3: at least 5 foods per frame are needed",
        ),
        (
            &["plot", "missing", "--out", "picture.jpg"],
            2,
            "picture files must end in .png or .svg",
        ),
    ];
    for (args, code, message) in cases {
        let out = barytrack(args, dir.path());
        let stderr = String::from_utf8_lossy(&out.stderr).to_string();
        assert_eq!(out.status.code(), Some(*code), "{args:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(
            stderr.starts_with("barytrack: ") && stderr.contains(message),
            "{args:?}: {stderr}"
        );
    }
    let help = barytrack(&["--help"], dir.path());
    assert!(help.status.success() && String::from_utf8_lossy(&help.stdout).contains("simulate"));
}

#[test]
fn plot_and_error_commands_write_their_pictures() {
    let dir = tempfile::tempdir().unwrap();
    simulate(dir.path(), "run", &["--noise", "0.0001"]);
    for name in ["track.png", "track.svg"] {
        let out = barytrack(
            &["plot", "run", "--out", name, "--truth", "run/truth"],
            dir.path(),
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let png = std::fs::read(dir.path().join("track.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert!(png.len() > 10_000);
    let svg = std::fs::read_to_string(dir.path().join("track.svg")).unwrap();
    assert!(svg.contains("<polyline") && svg.contains("1200 frames"));
    let out = barytrack(
        &[
            "error",
            "run",
            "--truth",
            "run/truth",
            "--format",
            "png",
            "--noise-levels",
            "0,1e-5,1e-4",
        ],
        dir.path(),
    );
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains("RMS position error against noise level"),
        "{stdout}"
    );
    for name in [
        "error_per_frame.png",
        "error_vs_noise.png",
        "drift_per_switch.png",
        "noise_sweep.csv",
        "summary.txt",
    ] {
        assert!(dir.path().join("run/error").join(name).exists(), "{name}");
    }
}
