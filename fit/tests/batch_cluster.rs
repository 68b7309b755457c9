//! `flarefit batch` on a cluster, on one machine: shard processes running at once against
//! one output directory (from `--shard`, Slurm's and Kubernetes' variables) give the bytes
//! of one unsharded batch; a killed shard resumes; ghost-range parts merge into the bytes
//! of an unsharded fit; `batch status` tells done, missing and failed items; bad shard
//! values are refused with the variable and value. Every fit uses a 2-zone, one-wavelength,
//! 8² config, so the whole file runs in seconds.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};

use flarefit_schemas::atomic_write::write_atomically;

/// A fit config small enough for a test: 2 zones, one wavelength, 8² grid.
const TINY_CONFIG: &str = r#"format = "flarefit-fit-config"
format_version = 1
wavelengths_nm = [550.0]
grid = 8
probe_grid = 8

[zones]
min_deg = 0.0
max_deg = 2.0
count = 2

[search]
max_terms = 2
selection_zones = 1
selection_samples = 16
"#;

/// The lenses of the library batch: 13, 9, 42 ghosts and a zoom of 3 positions × 73.
const LENSES: &[&str] = &[
    "heliar-tronnier",
    "brendel-tessar",
    "double-gauss-angenieux",
    "itoh-zoom",
];

/// `flarefit` in `directory`, with no scheduler variables from the test's environment.
fn command(directory: &Path, arguments: &[&str]) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_flarefit"));
    command.args(arguments).current_dir(directory);
    for name in [
        "SLURM_ARRAY_TASK_ID",
        "SLURM_ARRAY_TASK_COUNT",
        "SLURM_ARRAY_TASK_MIN",
        "JOB_COMPLETION_INDEX",
    ] {
        command.env_remove(name);
    }
    command
}

fn run(directory: &Path, arguments: &[&str]) -> Output {
    command(directory, arguments)
        .output()
        .expect("run flarefit")
}

fn spawn(directory: &Path, arguments: &[&str], environment: &[(&str, &str)]) -> Child {
    let mut command = command(directory, arguments);
    command.envs(environment.iter().copied());
    command
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn flarefit")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

fn succeeded(output: &Output) -> String {
    assert!(
        output.status.success(),
        "{}\n{}",
        text(&output.stdout),
        text(&output.stderr)
    );
    text(&output.stdout)
}

/// A test folder holding the tiny config; returns it and the config's path.
fn workspace() -> (tempfile::TempDir, String) {
    let directory = tempfile::tempdir().unwrap();
    let config = directory.path().join("fit.toml");
    write_atomically(&config, TINY_CONFIG.as_bytes()).unwrap();
    let config = config.to_str().unwrap().to_string();
    (directory, config)
}

/// `batch LENSES --out-dir OUT --config CONFIG` followed by `extra`.
fn batch_arguments<'a>(
    lenses: &[&'a str],
    out: &'a str,
    config: &'a str,
    extra: &[&'a str],
) -> Vec<&'a str> {
    let mut arguments = vec!["batch"];
    arguments.extend_from_slice(lenses);
    arguments.extend_from_slice(&["--out-dir", out, "--config", config]);
    arguments.extend_from_slice(extra);
    arguments
}

/// Every file under `root` (relative path → bytes).
fn tree(root: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(root: &Path, folder: &Path, files: &mut BTreeMap<String, Vec<u8>>) {
        for entry in std::fs::read_dir(folder).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(root, &path, files);
            } else {
                let relative = path.strip_prefix(root).unwrap().display().to_string();
                files.insert(relative, std::fs::read(&path).unwrap());
            }
        }
    }
    let mut files = BTreeMap::new();
    walk(root, root, &mut files);
    files
}

fn assert_same_trees(expected: &Path, found: &Path) {
    let (expected, found) = (tree(expected), tree(found));
    let names = |t: &BTreeMap<String, Vec<u8>>| t.keys().cloned().collect::<Vec<_>>();
    assert_eq!(names(&found), names(&expected));
    for (name, bytes) in &expected {
        assert!(found[name] == *bytes, "{name} differs");
    }
}

/// The unsharded batch of `lenses` into `DIR/name`.
fn unsharded(directory: &Path, config: &str, lenses: &[&str], name: &str) -> PathBuf {
    succeeded(&run(directory, &batch_arguments(lenses, name, config, &[])));
    directory.join(name)
}

#[test]
fn shard_processes_at_once_give_the_bytes_of_one_unsharded_batch() {
    let (directory, config) = workspace();
    let whole = unsharded(directory.path(), &config, LENSES, "whole");
    assert_eq!(
        tree(&whole).len(),
        1 + 2 * 6,
        "manifest, 6 tables and sidecars"
    );
    let flag = batch_arguments(LENSES, "sharded", &config, &["--shard", "0/3"]);
    let kubernetes = batch_arguments(LENSES, "sharded", &config, &["--shards", "3"]);
    let slurm = batch_arguments(LENSES, "sharded", &config, &[]);
    let children = [
        spawn(directory.path(), &flag, &[]),
        spawn(
            directory.path(),
            &slurm,
            &[
                ("SLURM_ARRAY_TASK_ID", "2"),
                ("SLURM_ARRAY_TASK_MIN", "1"),
                ("SLURM_ARRAY_TASK_COUNT", "3"),
            ],
        ),
        spawn(
            directory.path(),
            &kubernetes,
            &[("JOB_COMPLETION_INDEX", "2")],
        ),
    ];
    for child in children {
        succeeded(&child.wait_with_output().unwrap());
    }
    assert_same_trees(&whole, &directory.path().join("sharded"));
    let status = succeeded(&run(
        directory.path(),
        &["batch", "status", "sharded", "--shards", "3"],
    ));
    assert!(
        status.contains("status: 6 items: 6 done, 0 missing, 0 failed"),
        "{status}"
    );
    for shard in 0..3 {
        assert!(status.contains(&format!("[shard {shard}]")), "{status}");
    }
}

#[test]
fn a_killed_shard_resumes_cleanly() {
    let (directory, config) = workspace();
    let whole = unsharded(directory.path(), &config, LENSES, "whole");
    let out = directory.path().join("resumed");
    let shard_zero = batch_arguments(LENSES, "resumed", &config, &["--shard", "0/2"]);
    let shard_one = batch_arguments(LENSES, "resumed", &config, &["--shard", "1/2"]);
    let mut killed = spawn(directory.path(), &shard_zero, &[]);
    std::thread::sleep(std::time::Duration::from_millis(150));
    killed.kill().unwrap();
    killed.wait().unwrap();
    succeeded(&run(directory.path(), &shard_one));
    // However far the killed shard got (its items are itoh-zoom@short and @long): as if it
    // died writing the @long table, leaving its temporary and no table.
    for name in ["itoh-zoom-long.fft", "itoh-zoom-long.fft.json"] {
        let path = out.join(name);
        if path.exists() {
            std::fs::remove_file(path).unwrap();
        }
    }
    let orphan = out.join(".itoh-zoom-long.fft.tmp-4294967294-0");
    write_atomically(&orphan, b"half a table").unwrap();
    // Killed while rewriting files a rerun finds finished: the manifest, a sidecar.
    let finished_orphans = [
        out.join(".batch-manifest.json.tmp-4294967294-1"),
        out.join(".itoh-zoom-short.fft.json.tmp-4294967294-2"),
    ];
    for path in &finished_orphans {
        write_atomically(path, b"{ half").unwrap();
    }
    let status = succeeded(&run(
        directory.path(),
        &["batch", "status", "resumed", "--shards", "2"],
    ));
    assert!(
        status.contains("missing  itoh-zoom-long [shard 0]: no table"),
        "{status}"
    );
    assert!(
        status.contains("done     heliar-tronnier [shard 1]"),
        "{status}"
    );
    let rerun = succeeded(&run(directory.path(), &shard_zero));
    assert!(!rerun.contains(": 0 fitted"), "{rerun}");
    #[cfg(target_os = "linux")]
    for path in finished_orphans.iter().chain([&orphan]) {
        assert!(
            !path.exists(),
            "the killed write's temporary {path:?} is removed"
        );
    }
    assert_same_trees(&whole, &out);
    // A rerun of the finished shard fits nothing.
    let again = succeeded(&run(directory.path(), &shard_one));
    assert!(
        again.contains("(shard 1/2, 4 items of 6): 0 fitted, 4 up to date, 0 failed"),
        "{again}"
    );
}

#[test]
fn ghost_range_shards_merge_into_the_bytes_of_an_unsharded_fit() {
    let (directory, config) = workspace();
    let lens = ["double-gauss-angenieux"];
    succeeded(&run(
        directory.path(),
        &[
            "fit", lens[0], "--config", &config, "--out", "fit.fft", "-q",
        ],
    ));
    let fitted = std::fs::read(directory.path().join("fit.fft")).unwrap();
    let chunked = |shard: &'static str| {
        batch_arguments(
            &lens,
            "ranges",
            &config,
            &["--ghost-chunk", "10", "--shard", shard],
        )
    };
    // Shard 1 alone: its parts are written, nothing is merged yet.
    succeeded(&run(directory.path(), &chunked("1/2")));
    let out = directory.path().join("ranges");
    let table = out.join("double-gauss-angenieux.fft");
    assert!(!table.exists());
    let merge = run(directory.path(), &["batch", "merge", "ranges"]);
    assert_eq!(merge.status.code(), Some(1));
    assert!(
        text(&merge.stderr).contains("double-gauss-angenieux.ghosts-0-8"),
        "{}",
        text(&merge.stderr)
    );
    // Shard 0 finishes the last parts and merges.
    succeeded(&run(directory.path(), &chunked("0/2")));
    assert_eq!(std::fs::read(&table).unwrap(), fitted);
    let parts = tree(&out.join("parts"));
    assert_eq!(parts.len(), 5, "{:?}", parts.keys());
    // The merge step on its own gives the same bytes and sidecar.
    let sidecar = std::fs::read(out.join("double-gauss-angenieux.fft.json")).unwrap();
    std::fs::remove_file(&table).unwrap();
    let status = succeeded(&run(directory.path(), &["batch", "status", "ranges"]));
    assert!(
        status.contains("merge    double-gauss-angenieux.fft"),
        "{status}"
    );
    assert!(status.contains("5 done, 0 missing"), "{status}");
    let merged = succeeded(&run(directory.path(), &["batch", "merge", "ranges"]));
    assert!(
        merged.contains("merged 5 ghost ranges (42 ghosts)"),
        "{merged}"
    );
    assert_eq!(std::fs::read(&table).unwrap(), fitted);
    assert_eq!(
        std::fs::read(out.join("double-gauss-angenieux.fft.json")).unwrap(),
        sidecar
    );
    // The same lens unsharded, by batch, is the same table too.
    let whole = unsharded(directory.path(), &config, &lens, "whole");
    assert_eq!(
        std::fs::read(whole.join("double-gauss-angenieux.fft")).unwrap(),
        fitted
    );
}

#[test]
fn status_names_failed_items_with_the_reason_from_their_log() {
    let (directory, config) = workspace();
    let output = run(
        directory.path(),
        &batch_arguments(&["heliar-tronnier", "no-such-lens"], "out", &config, &[]),
    );
    assert_eq!(output.status.code(), Some(1), "{}", text(&output.stderr));
    let log = directory
        .path()
        .join("out/logs/unresolved-no-such-lens.log");
    let logged = std::fs::read_to_string(&log).unwrap();
    assert!(logged.contains("lens: no-such-lens\n"), "{logged}");
    assert!(logged.contains("shard: 0/1\n"), "{logged}");
    assert!(
        logged.contains("error: ") && logged.contains("no-such-lens"),
        "{logged}"
    );
    let status = succeeded(&run(directory.path(), &["batch", "status", "out"]));
    assert!(status.contains("done     heliar-tronnier"), "{status}");
    assert!(
        status.contains("failed   unresolved-no-such-lens: lens not resolved"),
        "{status}"
    );
    assert!(
        status.contains("2 items: 1 done, 0 missing, 1 failed"),
        "{status}"
    );
    let json = succeeded(&run(
        directory.path(),
        &["batch", "status", "out", "--json"],
    ));
    let value: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(value["counts"]["failed"], 1);
    assert_eq!(value["items"][1]["state"], "failed");
    // A failure at fit time is logged too, and the log goes once the item succeeds.
    let table = directory.path().join("out/heliar-tronnier.fft");
    std::fs::remove_file(&table).unwrap();
    std::fs::create_dir(&table).unwrap();
    let output = run(
        directory.path(),
        &batch_arguments(&["heliar-tronnier"], "out", &config, &[]),
    );
    assert_eq!(output.status.code(), Some(1));
    let status = succeeded(&run(directory.path(), &["batch", "status", "out"]));
    assert!(status.contains("failed   heliar-tronnier: "), "{status}");
    assert!(status.contains("logs/heliar-tronnier.log"), "{status}");
    std::fs::remove_dir(&table).unwrap();
    succeeded(&run(
        directory.path(),
        &batch_arguments(&["heliar-tronnier"], "out", &config, &[]),
    ));
    assert!(!directory
        .path()
        .join("out/logs/heliar-tronnier.log")
        .exists());
}

#[test]
fn bad_shard_values_are_refused_naming_the_variable_and_value() {
    let (directory, config) = workspace();
    /// Extra arguments, the environment, and what the one error line must contain.
    type Case<'a> = (&'a [&'a str], &'a [(&'a str, &'a str)], &'a str);
    let cases: [Case; 4] = [
        (&["--shard", "3/3"], &[], "--shard `3/3`"),
        (
            &[],
            &[("JOB_COMPLETION_INDEX", "1")],
            "JOB_COMPLETION_INDEX=1",
        ),
        (
            &[],
            &[
                ("SLURM_ARRAY_TASK_ID", "four"),
                ("SLURM_ARRAY_TASK_COUNT", "8"),
            ],
            "SLURM_ARRAY_TASK_ID=`four` is not a whole number",
        ),
        (
            &["--shard", "0/4"],
            &[
                ("SLURM_ARRAY_TASK_ID", "1"),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
            ],
            "--shard 0/4 disagrees",
        ),
    ];
    for (extra, environment, expected) in cases {
        let arguments = batch_arguments(&["heliar-tronnier"], "out", &config, extra);
        let output = spawn(directory.path(), &arguments, environment)
            .wait_with_output()
            .unwrap();
        assert_eq!(output.status.code(), Some(2), "{}", text(&output.stderr));
        let stderr = text(&output.stderr);
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(
            stderr.starts_with("flarefit: ") && stderr.contains(expected),
            "{stderr}"
        );
        assert!(!directory.path().join("out").exists(), "nothing is written");
    }
}
