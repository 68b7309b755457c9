//! Locating a field of a TOML file by its path, so that validation errors can name the line.
//!
//! Validation runs on plain serde types; when a rule fails, the error carries the field's
//! path (`interface[3].semi_aperture_mm`) and this module turns it into a 1-based line and
//! column of the source text.

use toml_edit::{ImDocument, Item};

/// One step of a path into a TOML document: a table key or an array index.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PathSegment {
    /// A key of a table or inline table.
    Key(String),
    /// An index into an array or an array of tables.
    Index(usize),
}

/// A 1-based line and column in a source text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LineColumn {
    /// 1-based line number.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
}

/// Parses a dotted field path such as `interface[3].thickness_mm.long` into segments.
pub fn parse_field_path(path: &str) -> Vec<PathSegment> {
    let mut segments = Vec::new();
    for part in path.split('.') {
        let mut rest = part;
        if let Some(open) = rest.find('[') {
            let key = &rest[..open];
            if !key.is_empty() {
                segments.push(PathSegment::Key(key.to_string()));
            }
            rest = &rest[open..];
            while let Some(stripped) = rest.strip_prefix('[') {
                let Some(close) = stripped.find(']') else {
                    break;
                };
                if let Ok(index) = stripped[..close].parse::<usize>() {
                    segments.push(PathSegment::Index(index));
                }
                rest = &stripped[close + 1..];
            }
        } else if !rest.is_empty() {
            segments.push(PathSegment::Key(rest.to_string()));
        }
    }
    segments
}

/// Converts a byte offset into a 1-based line and column of `source`.
pub fn line_column_of_offset(source: &str, offset: usize) -> LineColumn {
    let offset = offset.min(source.len());
    let before = &source.as_bytes()[..offset];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let line_start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |p| p + 1);
    let column = source
        .get(line_start..offset)
        .map_or(1, |s| s.chars().count() + 1);
    LineColumn { line, column }
}

/// Finds the line of the deepest existing item along `path` in the TOML `source`.
///
/// Returns `None` when the source does not parse or no item along the path has a span
/// (a field that was defaulted because it is absent points at its parent instead).
pub fn locate_field(source: &str, path: &str) -> Option<LineColumn> {
    let document = ImDocument::parse(source).ok()?;
    let mut item: &Item = document.as_item();
    let mut best_span = None;
    for segment in parse_field_path(path) {
        let next = match &segment {
            PathSegment::Key(key) => item.get(key.as_str()),
            PathSegment::Index(index) => item.get(*index),
        };
        match next {
            Some(found) => {
                item = found;
                if let Some(span) = found.span() {
                    best_span = Some(span);
                }
            }
            None => break,
        }
    }
    best_span.map(|span| line_column_of_offset(source, span.start))
}

#[cfg(test)]
mod tests {
    use super::*;

    const SOURCE: &str = "name = \"x\"\n\n[[interface]]\nradius_mm = 1.0\n\n[[interface]]\nradius_mm = 2.0\nthickness_mm = { short = 1.0, long = 2.0 }\n";

    fn check(path: &str, expected_line: usize) {
        let found = locate_field(SOURCE, path).map(|l| l.line);
        assert_eq!(found, Some(expected_line), "path {path}");
    }

    #[test]
    fn locates_fields_by_path() {
        check("name", 1);
        check("interface[0].radius_mm", 4);
        check("interface[1].radius_mm", 7);
        check("interface[1].thickness_mm", 8);
        check("interface[1].thickness_mm.long", 8);
    }

    #[test]
    fn parses_paths() {
        assert_eq!(
            parse_field_path("interface[3].thickness_mm.long"),
            vec![
                PathSegment::Key("interface".into()),
                PathSegment::Index(3),
                PathSegment::Key("thickness_mm".into()),
                PathSegment::Key("long".into()),
            ]
        );
    }

    #[test]
    fn offsets_become_lines_and_columns() {
        assert_eq!(
            line_column_of_offset("ab\ncd", 4),
            LineColumn { line: 2, column: 2 }
        );
        assert_eq!(
            line_column_of_offset("ab\ncd", 0),
            LineColumn { line: 1, column: 1 }
        );
    }
}
