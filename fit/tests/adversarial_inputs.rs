//! The `flarefit` command against hostile inputs (issue 13): names that would write outside
//! the requested place, inputs beyond the documented limits, non-regular files, outputs over
//! inputs, a table and its sidecar as one unit, command-line values that must be refused,
//! and error text that stays one short, escaped line.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use flarefit_lenses::library::library_lens_source;
use flarefit_schemas::atomic_write::write_atomically;

fn flarefit(directory: &Path, arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flarefit"))
        .args(arguments)
        .current_dir(directory)
        .output()
        .expect("run flarefit")
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// The error line of a failed run: exactly one line, starting `flarefit: `, no raw control
/// characters.
fn single_error_line(output: &Output, status: i32) -> String {
    assert_eq!(output.status.code(), Some(status), "{}", stderr(output));
    let text = stderr(output);
    let lines: Vec<&str> = text
        .lines()
        .filter(|l| !l.starts_with("flarefit: warning"))
        .collect();
    assert_eq!(lines.len(), 1, "{text}");
    assert!(lines[0].starts_with("flarefit: "), "{text}");
    assert!(!lines[0].chars().any(char::is_control), "{text:?}");
    lines[0].to_string()
}

/// The brendel-tessar lens file with `from` replaced by `to` (first occurrence).
fn tessar_with(from: &str, to: &str) -> String {
    let source = library_lens_source("brendel-tessar").unwrap();
    assert!(source.contains(from), "test bug: `{from}`");
    source.replacen(from, to, 1)
}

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

fn write(path: &Path, text: &str) -> PathBuf {
    write_atomically(path, text.as_bytes()).unwrap();
    path.to_path_buf()
}

#[test]
fn a_lens_name_with_a_path_writes_nothing_outside_the_out_dir() {
    let directory = tempfile::tempdir().unwrap();
    let lens = write(
        &directory.path().join("escaping.toml"),
        &tessar_with("name = \"brendel-tessar\"", "name = \"../../escaped-lens\""),
    );
    std::fs::create_dir_all(directory.path().join("a/b")).unwrap();
    let config = write(&directory.path().join("fit.toml"), TINY_CONFIG);
    let output = flarefit(
        directory.path(),
        &[
            "batch",
            lens.to_str().unwrap(),
            "--out-dir",
            "a/b/out",
            "--config",
            config.to_str().unwrap(),
            "-q",
        ],
    );
    assert_eq!(output.status.code(), Some(1));
    let text = stderr(&output);
    assert!(
        text.contains("line 6: name = \"../../escaped-lens\""),
        "{text}"
    );
    assert!(!directory.path().join("a/escaped-lens.fft").exists());
    assert!(!directory.path().join("escaped-lens.fft").exists());
    for name in ["/tmp/absolute-lens-13", "../up"] {
        let lens = write(
            &directory.path().join("named.toml"),
            &tessar_with("name = \"brendel-tessar\"", &format!("name = {name:?}")),
        );
        let work = directory.path().join("a/b");
        let line = single_error_line(&flarefit(&work, &["fit", lens.to_str().unwrap(), "-q"]), 1);
        assert!(line.contains("name = "), "{line}");
    }
    assert!(!Path::new("/tmp/absolute-lens-13.fft").exists());
    assert!(!directory.path().join("a/up.fft").exists());
}

#[test]
fn batch_resume_rewrites_a_missing_or_stale_sidecar_and_removes_orphans() {
    let directory = tempfile::tempdir().unwrap();
    let config = write(&directory.path().join("fit.toml"), TINY_CONFIG);
    let out = directory.path().join("out");
    let run = || {
        flarefit(
            directory.path(),
            &[
                "batch",
                "heliar-tronnier",
                "--out-dir",
                "out",
                "--config",
                config.to_str().unwrap(),
            ],
        )
    };
    let first = run();
    assert!(first.status.success(), "{}", stderr(&first));
    let table = out.join("heliar-tronnier.fft");
    let sidecar = out.join("heliar-tronnier.fft.json");
    let expected = std::fs::read_to_string(&sidecar).unwrap();
    let table_bytes = std::fs::read(&table).unwrap();
    // As if killed between the two writes, with a temporary left by the killed process.
    std::fs::remove_file(&sidecar).unwrap();
    let orphan = out.join(".heliar-tronnier.fft.json.tmp-4294967294-0");
    write_atomically(&orphan, b"{ half").unwrap();
    let second = run();
    assert!(second.status.success(), "{}", stderr(&second));
    assert!(
        stdout(&second).contains("was missing; rewritten from the table"),
        "{}",
        stdout(&second)
    );
    assert_eq!(std::fs::read_to_string(&sidecar).unwrap(), expected);
    assert_eq!(
        std::fs::read(&table).unwrap(),
        table_bytes,
        "the table is not refitted"
    );
    #[cfg(target_os = "linux")]
    assert!(!orphan.exists(), "the orphaned temporary is removed");
    // A stale sidecar (another table's, or damaged).
    write_atomically(&sidecar, b"{}\n").unwrap();
    let third = run();
    assert!(
        stdout(&third).contains("was stale; rewritten from the table"),
        "{}",
        stdout(&third)
    );
    assert_eq!(std::fs::read_to_string(&sidecar).unwrap(), expected);
    let fourth = run();
    assert!(
        stdout(&fourth).contains("up to date, skipped"),
        "{}",
        stdout(&fourth)
    );
    assert!(
        !stdout(&fourth).contains("rewritten"),
        "{}",
        stdout(&fourth)
    );
}

#[test]
fn outputs_over_inputs_are_refused() {
    let directory = tempfile::tempdir().unwrap();
    let source = library_lens_source("brendel-tessar").unwrap();
    let lens = write(&directory.path().join("LENS.toml"), source);
    let line = single_error_line(
        &flarefit(
            directory.path(),
            &["fit", "LENS.toml", "--out", "LENS.toml", "-q"],
        ),
        1,
    );
    assert!(line.contains("refusing to overwrite an input"), "{line}");
    assert_eq!(std::fs::read_to_string(&lens).unwrap(), source);
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(&lens, directory.path().join("link.fft")).unwrap();
        let line = single_error_line(
            &flarefit(
                directory.path(),
                &["fit", "LENS.toml", "--out", "link.fft", "-q"],
            ),
            1,
        );
        assert!(line.contains("refusing to overwrite an input"), "{line}");
        assert_eq!(std::fs::read_to_string(&lens).unwrap(), source);
    }
    write(&directory.path().join("in.fft"), "not a table");
    write(&directory.path().join("scene.toml"), "not a scene");
    for arguments in [
        [
            "export",
            "in.fft",
            "--scene",
            "scene.toml",
            "--out",
            "in.fft",
        ],
        [
            "export",
            "in.fft",
            "--scene",
            "scene.toml",
            "--out",
            "./scene.toml",
        ],
        [
            "export",
            "in.fft",
            "--scene",
            "scene.toml",
            "--report",
            "in.fft",
        ],
    ] {
        let mut arguments = arguments.to_vec();
        if !arguments.contains(&"--out") {
            arguments.extend(["--out", "asset.fft"]);
        }
        let line = single_error_line(&flarefit(directory.path(), &arguments), 1);
        assert!(
            line.contains("refusing to overwrite an input"),
            "{arguments:?}: {line}"
        );
    }
    assert_eq!(
        std::fs::read_to_string(directory.path().join("in.fft")).unwrap(),
        "not a table"
    );
}

#[test]
fn lenses_beyond_the_limits_are_refused_quickly_with_a_clear_error() {
    let directory = tempfile::tempdir().unwrap();
    let with_interfaces = |count: usize| {
        let mut source = library_lens_source("brendel-tessar").unwrap().to_string();
        for _ in 0..count {
            source.push_str(
                "\n[[interface]]\nradius_mm = 0.0\nthickness_mm = 1.0\nsemi_aperture_mm = 9.0\n",
            );
        }
        source
    };
    write(
        &directory.path().join("huge.toml"),
        &with_interfaces(50_000),
    );
    let started = std::time::Instant::now();
    let line = single_error_line(
        &flarefit(directory.path(), &["lens", "info", "huge.toml"]),
        1,
    );
    assert!(line.contains("more than the 1048576-byte limit"), "{line}");
    write(&directory.path().join("many.toml"), &with_interfaces(5_000));
    let line = single_error_line(
        &flarefit(directory.path(), &["lens", "info", "many.toml"]),
        1,
    );
    assert!(line.contains("a lens has at most 128 interfaces"), "{line}");
    assert!(started.elapsed().as_secs() < 60);
    for (from, to, value) in [
        ("thickness_mm = 9.8", "thickness_mm = 1e308", "1e308"),
        ("width_mm = 36.0", "width_mm = 1e-300", "1e-300"),
    ] {
        write(
            &directory.path().join("extreme.toml"),
            &tessar_with(from, to),
        );
        let line = single_error_line(
            &flarefit(directory.path(), &["fit", "extreme.toml", "-q"]),
            1,
        );
        assert!(line.contains("lens file `extreme.toml`, line"), "{line}");
        assert!(line.contains(&format!(" = {value}: ")), "{line}");
    }
}

#[test]
fn a_fit_with_more_ghosts_than_the_limit_is_refused_before_tracing() {
    let directory = tempfile::tempdir().unwrap();
    let mut source = library_lens_source("brendel-tessar").unwrap().to_string();
    for index in 0..110 {
        let glass = if index % 2 == 0 { "n_d = 1.5\n" } else { "" };
        source.push_str(&format!(
            "\n[[interface]]\nradius_mm = 0.0\nthickness_mm = 1.0\nsemi_aperture_mm = 30.0\n{glass}"
        ));
    }
    write(&directory.path().join("many-ghosts.toml"), &source);
    let started = std::time::Instant::now();
    let line = single_error_line(
        &flarefit(directory.path(), &["fit", "many-ghosts.toml", "-q"]),
        1,
    );
    assert!(
        line.contains("more than the 2000 one fit may trace"),
        "{line}"
    );
    assert!(started.elapsed().as_secs() < 30);
    assert!(!directory.path().join("brendel-tessar.fft").exists());
}

#[test]
fn a_dataset_larger_than_the_limit_is_refused_before_tracing() {
    let directory = tempfile::tempdir().unwrap();
    let arguments = [
        "dataset",
        "heliar-tronnier",
        "--out",
        "d",
        "--zones",
        "10000",
        "--grid",
        "512",
        "--wavelengths",
        "450,550",
    ];
    let line = single_error_line(&flarefit(directory.path(), &arguments), 1);
    assert!(
        line.contains("more than the 33554432 a dataset may hold"),
        "{line}"
    );
    assert!(!directory.path().join("d").exists());
}

#[test]
fn non_regular_files_and_lying_headers_are_refused() {
    let directory = tempfile::tempdir().unwrap();
    let line = single_error_line(&flarefit(directory.path(), &["table", "info", "."]), 1);
    assert!(line.contains("not a regular file"), "{line}");
    #[cfg(unix)]
    if Command::new("mkfifo")
        .arg(directory.path().join("pipe.fft"))
        .status()
        .is_ok_and(|s| s.success())
    {
        let line = single_error_line(
            &flarefit(directory.path(), &["table", "info", "pipe.fft"]),
            1,
        );
        assert!(line.contains("not a regular file"), "{line}");
    }
    let mut header = b"FLRFTBL\0".to_vec();
    header.extend_from_slice(
        &flarefit_schemas::coefficient_table::TABLE_FRAME
            .version
            .to_le_bytes(),
    );
    header.extend_from_slice(&(1u64 << 30).to_le_bytes());
    header.extend_from_slice(&[0u8; 100]);
    write_atomically(directory.path().join("claims.fft"), &header).unwrap();
    let line = single_error_line(
        &flarefit(directory.path(), &["table", "info", "claims.fft"]),
        1,
    );
    assert!(
        line.contains("truncated: header says 1073741824 payload bytes"),
        "{line}"
    );
    let line = single_error_line(
        &flarefit(
            directory.path(),
            &["render", "missing.fft", "--angle", "1", "--out", "x.png"],
        ),
        1,
    );
    assert_eq!(line.matches("table `missing.fft`").count(), 1, "{line}");
}

#[test]
fn bad_command_line_values_are_command_line_errors() {
    let directory = tempfile::tempdir().unwrap();
    let line = single_error_line(
        &flarefit(
            directory.path(),
            &["fit", "heliar-tronnier", "--wavelengths", "550,550", "-q"],
        ),
        2,
    );
    assert!(line.contains("--wavelengths"), "{line}");
    assert!(!line.contains("header."), "{line}");
    let output = flarefit(
        directory.path(),
        &["fit", "heliar-tronnier", "--grid", "2", "-q"],
    );
    assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
    assert!(stderr(&output).contains("--grid"), "{}", stderr(&output));
    for (flag, value) in [
        ("--exposure", "nan"),
        ("--exposure", "0"),
        ("--exposure", "inf"),
        ("--exposure", "1e308"),
        ("--exposure", "-1"),
        ("--sheet-count", "0"),
        ("--sheet-count", "1000000"),
        ("--angle", "nan"),
    ] {
        let output = flarefit(
            directory.path(),
            &[
                "render",
                "--traced",
                "heliar-tronnier",
                "--angle",
                "1",
                flag,
                value,
                "--out",
                "x.png",
            ],
        );
        assert_eq!(
            output.status.code(),
            Some(2),
            "{flag} {value}: {}",
            stderr(&output)
        );
        assert!(!directory.path().join("x.png").exists());
    }
}

#[test]
fn an_untabled_trace_reports_no_clamp() {
    let directory = tempfile::tempdir().unwrap();
    let output = flarefit(
        directory.path(),
        &[
            "render",
            "--traced",
            "heliar-tronnier",
            "--angle",
            "12.3",
            "--resolution",
            "64x36",
            "--grid",
            "8",
            "--out",
            "t.png",
        ],
    );
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(!stderr(&output).contains("clamped"), "{}", stderr(&output));
    assert!(directory.path().join("t.png").is_file());
}

#[test]
fn crossing_surfaces_are_warned_about_with_the_interface_and_rim_gap() {
    let directory = tempfile::tempdir().unwrap();
    let source = library_lens_source("brendel-tessar").unwrap();
    let first_thickness = source
        .lines()
        .find(|line| line.starts_with("thickness_mm"))
        .unwrap();
    write(
        &directory.path().join("thin.toml"),
        &source.replacen(first_thickness, "thickness_mm = 0.5", 1),
    );
    let output = flarefit(directory.path(), &["lens", "info", "thin.toml"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stderr(&output);
    assert!(text.contains("flarefit: warning: lens `thin.toml`: interface[0] and interface[1] cross inside the clear aperture"), "{text}");
    assert!(text.contains("at the rim"), "{text}");
    let output = flarefit(directory.path(), &["lens", "info", "brendel-tessar"]);
    assert!(output.status.success());
    assert!(!stderr(&output).contains("warning"), "{}", stderr(&output));
    let output = flarefit(directory.path(), &["lens", "info", "nikon-28-75"]);
    assert!(
        output.status.success(),
        "library lenses with crossings still load"
    );
    assert!(
        stderr(&output).contains("interface[3] and interface[4] cross"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn error_text_is_escaped_cut_and_short() {
    let directory = tempfile::tempdir().unwrap();
    write(
        &directory.path().join("evil.toml"),
        &tessar_with(
            "name = \"brendel-tessar\"",
            "name = \"evil\\u001b[2J/name\"",
        ),
    );
    let line = single_error_line(
        &flarefit(directory.path(), &["lens", "info", "evil.toml"]),
        1,
    );
    assert!(line.contains("\\u{1b}[2J"), "{line}");
    let output = flarefit(
        directory.path(),
        &["batch", "evil.toml", "--out-dir", "out", "-q"],
    );
    assert_eq!(output.status.code(), Some(1));
    assert!(!stderr(&output).contains('\u{1b}'), "{:?}", stderr(&output));
    assert!(
        stderr(&output).contains("\\u{1b}[2J"),
        "{}",
        stderr(&output)
    );
    let long = "n".repeat(500_000);
    write(
        &directory.path().join("long.toml"),
        &tessar_with("name = \"brendel-tessar\"", &format!("name = \"{long}\"")),
    );
    let line = single_error_line(
        &flarefit(directory.path(), &["lens", "info", "long.toml"]),
        1,
    );
    assert!(
        line.chars().count() < 400,
        "{} characters",
        line.chars().count()
    );
    assert!(line.contains('…'), "{line}");
    write(
        &directory.path().join("broken.toml"),
        "[interface\nradius_mm = 1.0\n",
    );
    single_error_line(
        &flarefit(directory.path(), &["lens", "info", "broken.toml"]),
        1,
    );
    write(
        &directory.path().join("deep.toml"),
        &format!("x = {}{}\n", "[".repeat(300), "]".repeat(300)),
    );
    single_error_line(
        &flarefit(directory.path(), &["lens", "info", "deep.toml"]),
        1,
    );
}

#[cfg(unix)]
#[test]
fn a_write_past_the_file_size_limit_prints_an_error_instead_of_dying_by_signal() {
    let directory = tempfile::tempdir().unwrap();
    let binary = env!("CARGO_BIN_EXE_flarefit");
    let output = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -f 1 && exec '{binary}' lens draw heliar-tronnier --out lens.svg"
        ))
        .current_dir(directory.path())
        .output()
        .unwrap();
    let line = single_error_line(&output, 1);
    assert!(line.contains("lens.svg"), "{line}");
    let left: Vec<_> = std::fs::read_dir(directory.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert!(left.is_empty(), "{left:?}");
}
