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

/// A valid organism.toml with one sensory cell, id 0.
const ONE_SENSOR: &str = "[[sensor]]\nid = 0\nposition = [0.3, 0.0, 0.0]\n";

/// One bad-input case: the file contents, the expected exit code and a
/// piece of the single stderr line. Returns the stderr line.
fn check_failure(foods: &str, expected_code: i32, expected_message: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    std::fs::create_dir_all(&run).unwrap();
    std::fs::write(run.join("foods.csv"), foods).unwrap();
    std::fs::write(run.join("detections.csv"), "frame,sensor,item\n").unwrap();
    std::fs::write(run.join("organism.toml"), ONE_SENSOR).unwrap();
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
    stderr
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

/// Runs `args` in `dir` and returns (exit code, the single stderr line).
fn failure_of(args: &[&str], dir: &Path) -> (Option<i32>, String) {
    let out = barytrack(args, dir);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(
        stderr.lines().count(),
        1,
        "{args:?}: errors print once: {stderr}"
    );
    assert!(stderr.starts_with("barytrack: "), "{stderr}");
    (out.status.code(), stderr)
}

#[test]
fn every_command_that_takes_a_run_validates_the_whole_run_directory() {
    let dir = tempfile::tempdir().unwrap();
    let run = simulate(dir.path(), "run", &[]);
    let detections = std::fs::read_to_string(run.join("detections.csv")).unwrap();
    let organism = std::fs::read_to_string(run.join("organism.toml")).unwrap();
    let with_first_detection =
        |row: &str| detections.replacen("item\n", &format!("item\n{row}\n"), 1);
    let duplicate_ids = format!("{ONE_SENSOR}[[sensor]]\nid = 0\nposition = [0.0, 0.3, 0.0]\n");
    type Case<'a> = (&'a str, Option<String>, Option<String>, i32, &'a str);
    let cases: Vec<Case> = vec![
        (
            "unknown sensor",
            Some(with_first_detection("0,99,0")),
            None,
            3,
            "run/detections.csv:2: sensor = 99 is not in organism.toml",
        ),
        (
            "unknown item",
            Some(with_first_detection("0,0,99999")),
            None,
            3,
            "run/detections.csv:2: item = 99999 is not in foods.csv for frame 0",
        ),
        (
            "duplicate sensor ids",
            None,
            Some(duplicate_ids),
            3,
            "run/organism.toml:5: sensor id = 0 is used twice (first on line 2)",
        ),
        (
            "no detections.csv",
            Some(String::new()),
            None,
            1,
            "run/detections.csv",
        ),
        (
            "no organism.toml",
            None,
            Some(String::new()),
            1,
            "run/organism.toml",
        ),
    ];
    let mut commands: Vec<Vec<&str>> = vec![
        vec!["locate", "run", "--out", "t.csv"],
        vec!["plot", "run", "--out", "t.svg"],
        vec![
            "error",
            "run",
            "--truth",
            "run/truth",
            "--noise-levels",
            "0",
        ],
    ];
    if cfg!(feature = "view") {
        commands.push(vec!["view", "run", "--out", "t.rrd"]);
    }
    for (name, new_detections, new_organism, code, message) in &cases {
        for (file, contents) in [
            ("detections.csv", new_detections),
            ("organism.toml", new_organism),
        ] {
            match contents.as_deref() {
                Some("") => std::fs::remove_file(run.join(file)).unwrap(),
                Some(text) => std::fs::write(run.join(file), text).unwrap(),
                None => {}
            }
        }
        for command in &commands {
            let (actual, stderr) = failure_of(command, dir.path());
            assert_eq!(actual, Some(*code), "{name}, {command:?}: {stderr}");
            assert!(stderr.contains(message), "{name}, {command:?}: {stderr}");
        }
        std::fs::write(run.join("detections.csv"), &detections).unwrap();
        std::fs::write(run.join("organism.toml"), &organism).unwrap();
    }
    let out = barytrack(&["locate", "run", "--out", "t.csv"], dir.path());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn echoed_values_are_capped_and_an_error_part_way_keeps_the_frames_before_it() {
    let header = "frame,item,x,y,z\n";
    let good_frame = "0,1,1,0,0\n0,2,0,1,0\n0,3,0,0,1\n0,4,1,1,1\n";
    let huge = "a".repeat(1_000_000);
    let stderr = check_failure(
        &format!("{header}{good_frame}1,1,{huge},0,0\n"),
        3,
        &format!("run/foods.csv:6: x = `{}…` is not a number", "a".repeat(80)),
    );
    assert!(stderr.len() < 400, "{} bytes", stderr.len());
    let stderr = check_failure(
        &format!("{header}{good_frame}1,1,1,0,0,{huge}\n"),
        3,
        &format!(
            "run/foods.csv:6: expected 5 fields, found 6: `1,1,1,0,0,{}…`",
            "a".repeat(70)
        ),
    );
    assert!(stderr.len() < 400, "{} bytes", stderr.len());
    // The frame before the bad line's frame was tracked: it is kept beside
    // the untouched track, and the message says where. (Frame 1 is not: its
    // end is only known from the bad line.)
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    std::fs::create_dir_all(&run).unwrap();
    std::fs::write(
        run.join("foods.csv"),
        format!("{header}{good_frame}1,1,1,0,0\n1,2,0,1,0\n1,3,0,0,1\n1,4,1,1,1\n2,1,NaN,0,0\n"),
    )
    .unwrap();
    std::fs::write(run.join("detections.csv"), "frame,sensor,item\n").unwrap();
    std::fs::write(run.join("organism.toml"), ONE_SENSOR).unwrap();
    let (code, stderr) = failure_of(&["locate", "run", "--out", "track.csv"], dir.path());
    assert_eq!(code, Some(3), "{stderr}");
    assert!(
        stderr.contains("run/foods.csv:10: x = `NaN` is not a finite number; the 1 frame up to frame 0 is in track.partial.csv and track.partial.foods.csv"),
        "{stderr}"
    );
    assert!(!dir.path().join("track.csv").exists());
    let rows = read_track(&dir.path().join("track.partial.csv")).unwrap();
    assert_eq!(rows.len(), 1);
    assert_eq!(rows[0].status, "first");
    let foods = read_track_foods(&dir.path().join("track.partial.foods.csv")).unwrap();
    assert_eq!(foods.len(), 4);
}

/// Writes a conveyor run (long fast travel, one food turned over per frame)
/// as a run directory.
fn write_conveyor_run(run: &Path, frames: usize) {
    let conveyor = barytrack::simulate::conveyor::conveyor_run(frames, 8, 4.0, 5);
    let mut text = barytrack::io::foods::header_line();
    for frame in &conveyor.frames {
        for o in &frame.observations {
            barytrack::io::foods::format_row(&mut text, frame.frame, o.item, &o.local);
        }
    }
    std::fs::create_dir_all(run).unwrap();
    std::fs::write(run.join("foods.csv"), text).unwrap();
    std::fs::write(run.join("detections.csv"), "frame,sensor,item\n").unwrap();
    std::fs::write(run.join("organism.toml"), ONE_SENSOR).unwrap();
}

#[test]
fn the_paper_divergence_is_flagged_in_the_track_and_strict_mode_stops_at_it() {
    let dir = tempfile::tempdir().unwrap();
    write_conveyor_run(&dir.path().join("run"), 400);
    let out = barytrack(
        &["locate", "run", "--method", "paper", "--out", "paper.csv"],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows = read_track(&dir.path().join("paper.csv")).unwrap();
    assert_eq!(rows.len(), 400);
    let first = rows
        .iter()
        .position(|r| r.status == "inconsistent")
        .expect("diverging frames are flagged");
    assert!(rows[first].estimate.residual > 1e-3);
    assert!(rows[1..first]
        .iter()
        .all(|r| r.status == "ok" && r.estimate.residual < 1e-2));
    let header = std::fs::read_to_string(dir.path().join("paper.csv")).unwrap();
    assert!(header.starts_with("frame,x,y,z,qw,qx,qy,qz,condition,residual,references,status\n"));
    // The default method tracks the same run with every frame ok.
    let out = barytrack(&["locate", "run", "--out", "default.csv"], dir.path());
    assert!(out.status.success());
    let rows = read_track(&dir.path().join("default.csv")).unwrap();
    assert!(rows[1..].iter().all(|r| r.status == "ok"));
    assert!(String::from_utf8_lossy(&out.stdout).starts_with("rigid: 400 frames"));
    // --strict stops at the first flagged frame, naming it; the frames up to
    // it are kept beside the (untouched) track.
    std::fs::write(dir.path().join("strict.csv"), "previous contents").unwrap();
    let (code, stderr) = failure_of(
        &[
            "locate",
            "run",
            "--method",
            "paper",
            "--strict",
            "--out",
            "strict.csv",
        ],
        dir.path(),
    );
    assert_eq!(code, Some(4), "{stderr}");
    assert!(
        stderr.contains(&format!(": frame {first}: consistency residual ")),
        "{stderr}"
    );
    assert!(
        stderr.contains(&format!(
            "the {} frames up to frame {first} are in strict.partial.csv",
            first + 1
        )),
        "{stderr}"
    );
    assert_eq!(
        std::fs::read_to_string(dir.path().join("strict.csv")).unwrap(),
        "previous contents"
    );
    let partial = read_track(&dir.path().join("strict.partial.csv")).unwrap();
    assert_eq!(partial.len(), first + 1);
    assert_eq!(partial[first].status, "inconsistent");
}
