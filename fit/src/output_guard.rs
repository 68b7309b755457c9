//! Refusing an output path that is one of a command's inputs (`fit LENS.toml --out
//! LENS.toml`, `export in.fft --out in.fft`): the two are compared after resolving
//! symbolic links, and as the same file on disk (device and inode) for hard links.

use std::path::{Path, PathBuf};

use anyhow::{bail, Result};
use flarefit_schemas::lens::LensReference;

/// `Err` when `output` (the `--out`-like `flag`) names the same file as one of `inputs`
/// (each with a label for the error), after resolving links. An output that does not exist
/// yet is compared through its resolved directory.
pub fn refuse_output_over_inputs(
    flag: &str,
    output: &Path,
    inputs: &[(&str, &Path)],
) -> Result<()> {
    let resolved_output = resolved(output);
    for (label, input) in inputs {
        let same = match (&resolved_output, resolved(input)) {
            (Some(a), Some(b)) => a == &b || same_file_on_disk(a, &b),
            _ => false,
        };
        if same {
            bail!(
                "{flag} `{}` is the {label} `{}`: refusing to overwrite an input",
                output.display(),
                input.display()
            );
        }
    }
    Ok(())
}

/// The absolute path with every link resolved: the file itself when it exists, else its
/// resolved directory joined with its file name.
fn resolved(path: &Path) -> Option<PathBuf> {
    if let Ok(path) = std::fs::canonicalize(path) {
        return Some(path);
    }
    let name = path.file_name()?;
    let directory = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    };
    Some(std::fs::canonicalize(directory).ok()?.join(name))
}

/// True when both paths exist and are the same file (hard links included).
fn same_file_on_disk(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        match (std::fs::metadata(a), std::fs::metadata(b)) {
            (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    {
        let _ = (a, b);
        false
    }
}

/// The files a fit reads: the lens file (when `lens` names a path) and the config file.
pub fn fit_inputs<'a>(lens: &'a str, config: Option<&'a Path>) -> Vec<(&'static str, &'a Path)> {
    let mut inputs = Vec::new();
    let text = lens.trim();
    let path_part = text.rsplit_once('@').map_or(text, |(name, _)| name);
    let is_path = LensReference::parse(lens).is_ok_and(|reference| reference.is_path());
    if is_path || Path::new(path_part).is_file() {
        inputs.push(("lens file", Path::new(path_part)));
    }
    if let Some(config) = config {
        inputs.push(("fit config", config));
    }
    inputs
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_file_by_any_name_is_refused() {
        let directory = tempfile::tempdir().unwrap();
        let input = directory.path().join("lens.toml");
        flarefit_schemas::atomic_write::write_atomically(&input, b"x").unwrap();
        let dotted = directory.path().join(".").join("lens.toml");
        let error = refuse_output_over_inputs("--out", &dotted, &[("lens file", &input)])
            .unwrap_err()
            .to_string();
        assert!(error.contains("refusing to overwrite an input"), "{error}");
        #[cfg(unix)]
        {
            let link = directory.path().join("link.fft");
            std::os::unix::fs::symlink(&input, &link).unwrap();
            assert!(refuse_output_over_inputs("--out", &link, &[("lens file", &input)]).is_err());
            let hard = directory.path().join("hard.fft");
            std::fs::hard_link(&input, &hard).unwrap();
            assert!(refuse_output_over_inputs("--out", &hard, &[("lens file", &input)]).is_err());
        }
        let other = directory.path().join("table.fft");
        assert!(refuse_output_over_inputs("--out", &other, &[("lens file", &input)]).is_ok());
    }
}
