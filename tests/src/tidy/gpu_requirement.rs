//! A GPU test may skip only where no GPU is required. Tests ask wgpu for an adapter through
//! a helper that skips with a message, or panics when `FLAREFIT_REQUIRE_GPU=1`; CI sets it,
//! so a skipped GPU test fails CI instead of passing silently.

use super::repository_files::RepositoryFile;

/// The runtime call that asks wgpu for an adapter.
pub const ADAPTER_REQUEST: &str = "request_headless_gpu(";

/// The variable that turns a skip into a failure.
pub const REQUIRE_GPU_VARIABLE: &str = "FLAREFIT_REQUIRE_GPU";

/// True when `file` is test code: under a `tests/` folder or named `tests*.rs`.
fn is_test_file(file: &RepositoryFile) -> bool {
    let name = file.relative.rsplit('/').next().unwrap_or("");
    file.relative.starts_with("tests/")
        || file.relative.contains("/tests/")
        || name.starts_with("tests")
}

/// The test files (or `#[cfg(test)]` parts of other files) of `files` that ask for an
/// adapter but never read [`REQUIRE_GPU_VARIABLE`], as `file:line`.
pub fn adapter_requests_ignoring_the_requirement(files: &[RepositoryFile]) -> Vec<String> {
    let mut found = Vec::new();
    for file in files.iter().filter(|f| f.relative.ends_with(".rs")) {
        let test_start = if is_test_file(file) {
            Some(1)
        } else {
            file.numbered_lines()
                .find(|(_, text)| text.trim() == "#[cfg(test)]")
                .map(|(line, _)| line)
        };
        let Some(test_start) = test_start else {
            continue;
        };
        let test_code: Vec<(usize, &str)> = file
            .numbered_lines()
            .filter(|&(line, _)| line >= test_start)
            .collect();
        let honours = test_code
            .iter()
            .any(|(_, text)| text.contains(REQUIRE_GPU_VARIABLE));
        for (line, text) in &test_code {
            if text.contains(ADAPTER_REQUEST) && !honours {
                found.push(format!("{}:{line}", file.relative));
            }
        }
    }
    found
}

/// True when the CI script requires a GPU for the whole run: an `export` of the variable
/// set to 1 at the start of a line (not inside a branch).
pub fn ci_requires_gpu(ci_script: &str) -> bool {
    ci_script
        .lines()
        .any(|line| line.trim_end() == format!("export {REQUIRE_GPU_VARIABLE}=1"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(relative: &str, text: String) -> RepositoryFile {
        RepositoryFile {
            relative: relative.into(),
            text,
        }
    }

    #[test]
    fn adapter_requests_in_tests_must_honour_the_requirement() {
        let request = format!("let gpu = {ADAPTER_REQUEST}).await;");
        let files = [
            file("fit/tests/silent.rs", request.clone()),
            file(
                "runtime/src/gpu/tests_gpu.rs",
                format!("{request}\nvar(\"{REQUIRE_GPU_VARIABLE}\")"),
            ),
            file("fit/src/commands/bench.rs", request.clone()),
            file(
                "runtime/src/light.rs",
                format!("fn a() {{}}\n#[cfg(test)]\nmod tests {{\n{request}\n}}"),
            ),
        ];
        assert_eq!(
            adapter_requests_ignoring_the_requirement(&files),
            ["fit/tests/silent.rs:1", "runtime/src/light.rs:4"]
        );
    }

    #[test]
    fn the_ci_script_must_require_the_gpu_unconditionally() {
        let always = format!("set -e\nexport {REQUIRE_GPU_VARIABLE}=1\ncargo test\n");
        let branch = format!("if apt-get install x; then\n  export {REQUIRE_GPU_VARIABLE}=1\nfi\n");
        assert!(ci_requires_gpu(&always));
        assert!(!ci_requires_gpu(&branch));
    }
}
