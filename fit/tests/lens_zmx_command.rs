//! `flarefit lens export --format zmx` and `flarefit lens import` of `.zmx` files (issue
//! 16): a library lens written for OpticStudio and read back has the same EFL, the UTF-16
//! test file imports, and a surface type we cannot trace is refused on one error line.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use flarefit_schemas::atomic_write::write_atomically;

fn flarefit(directory: &Path, arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flarefit"))
        .args(arguments)
        .current_dir(directory)
        .output()
        .expect("run flarefit")
}

fn succeeded(output: &Output) -> String {
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// The EFL that `flarefit lens info LENS --json` reports, mm.
fn reported_efl_mm(directory: &Path, lens: &str) -> f64 {
    let text = succeeded(&flarefit(directory, &["lens", "info", lens, "--json"]));
    let report: serde_json::Value = serde_json::from_str(&text).unwrap();
    report["efl_mm"].as_f64().unwrap()
}

fn test_file(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../lenses/testdata/zmx")
        .join(name)
}

#[test]
fn library_lens_round_trips_through_a_zmx_file() {
    let directory = tempfile::tempdir().unwrap();
    let dir = directory.path();
    for (lens, position) in [("brendel-tessar", None), ("canon-zoom", Some("long"))] {
        let named = match position {
            Some(p) => format!("{lens}@{p}"),
            None => lens.to_string(),
        };
        let zmx = format!("{lens}.zmx");
        succeeded(&flarefit(
            dir,
            &["lens", "export", &named, "--format", "zmx", "--out", &zmx],
        ));
        let written = std::fs::read_to_string(dir.join(&zmx)).unwrap();
        assert!(written.starts_with("VERS "), "{written}");
        let toml = format!("{lens}.toml");
        succeeded(&flarefit(
            dir,
            &["lens", "import", &zmx, "--format", "zmx", "--out", &toml],
        ));
        // canon-zoom has short, mid, long: `long` is configuration 3, the current one.
        let again = match position {
            Some(_) => format!("./{toml}@config3"),
            None => format!("./{toml}"),
        };
        let (efl, efl_again) = (reported_efl_mm(dir, &named), reported_efl_mm(dir, &again));
        assert!(
            (efl - efl_again).abs() <= 1e-12 * efl.abs(),
            "{named}: {efl} vs {efl_again}"
        );
        // The .zmx file also works directly as a lens argument.
        let direct = reported_efl_mm(dir, &format!("./{zmx}"));
        assert!(
            (direct - efl).abs() <= 1e-12 * efl.abs(),
            "{direct} vs {efl}"
        );
    }
}

#[test]
fn utf16_file_imports_with_auto_detection() {
    let directory = tempfile::tempdir().unwrap();
    let file = test_file("double-gauss-angenieux.zmx");
    let text = succeeded(&flarefit(
        directory.path(),
        &["lens", "import", file.to_str().unwrap()],
    ));
    assert!(text.contains("name = \"double-gauss-angenieux\""), "{text}");
    assert!(text.contains("Zemax OpticStudio sequential .zmx"), "{text}");
    let library = reported_efl_mm(directory.path(), "double-gauss-angenieux");
    let imported = reported_efl_mm(directory.path(), file.to_str().unwrap());
    assert!(
        (library - imported).abs() <= 1e-12 * library,
        "{library} vs {imported}"
    );
}

#[test]
fn an_aspheric_surface_is_refused_on_one_line() {
    let directory = tempfile::tempdir().unwrap();
    let dir = directory.path();
    let source = std::fs::read_to_string(test_file("brendel-tessar.zmx")).unwrap();
    let surface_5 = source.find("SURF 5\n").unwrap();
    let type_at = surface_5 + source[surface_5..].find("TYPE STANDARD").unwrap();
    // The text before `TYPE` ends inside its line (the indent), so it counts that line.
    let line = source[..type_at].lines().count();
    let edited = format!(
        "{}TYPE EVENASPH{}",
        &source[..type_at],
        &source[type_at + "TYPE STANDARD".len()..]
    );
    write_atomically(dir.join("asphere.zmx"), edited.as_bytes()).unwrap();
    let output = flarefit(dir, &["lens", "import", "asphere.zmx", "--out", "a.toml"]);
    assert_eq!(output.status.code(), Some(1));
    let error = String::from_utf8_lossy(&output.stderr).into_owned();
    assert_eq!(
        error,
        format!(
            "flarefit: `asphere.zmx`, line {line}: TYPE = `EVENASPH`: surface 5 is of type EVENASPH; only STANDARD (spherical or flat) surfaces are imported\n"
        )
    );
    assert!(!dir.join("a.toml").exists());
}

#[test]
fn export_refuses_to_overwrite_its_input() {
    let directory = tempfile::tempdir().unwrap();
    let dir = directory.path();
    write_atomically(
        dir.join("t.zmx"),
        &std::fs::read(test_file("brendel-tessar.zmx")).unwrap(),
    )
    .unwrap();
    let before = std::fs::read(dir.join("t.zmx")).unwrap();
    let output = flarefit(
        dir,
        &[
            "lens", "export", "./t.zmx", "--format", "zmx", "--out", "t.zmx",
        ],
    );
    assert_eq!(output.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&output.stderr).contains("refusing to overwrite an input"),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert_eq!(std::fs::read(dir.join("t.zmx")).unwrap(), before);
}
