//! Names that become file names (a lens `name`, a zoom position) and the output paths built
//! from them. A name is checked where it is read, and a path built from it cannot leave the
//! directory it is meant for, whatever the name holds.

use std::path::{Component, Path, PathBuf};

use crate::coefficient_table::TABLE_FILE_EXTENSION;
use crate::input_limits::MAX_NAME_CHARS;

/// `Err` with the rule `name` breaks, unless it can be used as (part of) one file name:
/// 1 to [`MAX_NAME_CHARS`] characters, no path separator (`/`, `\`), no `@` (it separates
/// a lens from its position), no control character, no leading or trailing whitespace, and
/// not starting with `.` (so neither `..` nor a hidden file).
pub fn check_name_for_file(name: &str) -> Result<(), String> {
    if name.is_empty() {
        return Err("must not be empty".to_string());
    }
    if name.chars().count() > MAX_NAME_CHARS {
        return Err(format!("is longer than {MAX_NAME_CHARS} characters"));
    }
    if name.contains(['/', '\\']) {
        return Err("must not contain `/` or `\\`: it becomes a file name".to_string());
    }
    if name.contains('@') {
        return Err("must not contain `@` (it separates a lens from its position)".to_string());
    }
    if name.chars().any(char::is_control) {
        return Err("must not contain control characters".to_string());
    }
    if name.trim() != name {
        return Err("must not start or end with whitespace".to_string());
    }
    if name.starts_with('.') {
        return Err("must not start with `.`: it becomes a file name".to_string());
    }
    Ok(())
}

/// The table file name of a lens at a position: `<name>.fft` or `<name>-<position>.fft`.
pub fn table_file_name(lens_name: &str, position: Option<&str>) -> String {
    match position {
        Some(position) => format!("{lens_name}-{position}.{TABLE_FILE_EXTENSION}"),
        None => format!("{lens_name}.{TABLE_FILE_EXTENSION}"),
    }
}

/// `directory/file_name`, or `Err` unless `file_name` is exactly one plain path component
/// (not empty, `.`, `..`, absolute or containing a separator), so the result is always
/// directly inside `directory`.
pub fn path_in_directory(directory: &Path, file_name: &str) -> Result<PathBuf, String> {
    let mut components = Path::new(file_name).components();
    let plain = matches!(
        (components.next(), components.next()),
        (Some(Component::Normal(_)), None)
    ) && !file_name.contains(['/', '\\']);
    if !plain {
        return Err(format!(
            "`{}` is not a plain file name; refusing to write outside `{}`",
            crate::error_text::echo_value(file_name),
            directory.display()
        ));
    }
    Ok(directory.join(file_name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_that_would_leave_a_directory_are_refused() {
        for bad in [
            "",
            "../../escaped-lens",
            "/etc/passwd",
            "a/b",
            "a\\b",
            "..",
            ".hidden",
            "zoom@long",
            "bell\u{7}",
            " padded",
        ] {
            assert!(check_name_for_file(bad).is_err(), "{bad:?}");
        }
        assert!(check_name_for_file(&"n".repeat(MAX_NAME_CHARS + 1)).is_err());
        for good in [
            "heliar-tronnier",
            "my-lens.v2",
            "Lens 1",
            "n".repeat(MAX_NAME_CHARS).as_str(),
        ] {
            assert_eq!(check_name_for_file(good), Ok(()), "{good:?}");
        }
    }

    #[test]
    fn paths_stay_inside_their_directory() {
        let directory = Path::new("a/b/out");
        assert_eq!(
            path_in_directory(directory, &table_file_name("canon-zoom", Some("long"))),
            Ok(PathBuf::from("a/b/out/canon-zoom-long.fft"))
        );
        for bad in ["../x.fft", "/abs.fft", "..", ".", "", "sub/x.fft"] {
            let error = path_in_directory(directory, bad).unwrap_err();
            assert!(
                error.contains("refusing to write outside"),
                "{bad:?}: {error}"
            );
        }
    }
}
