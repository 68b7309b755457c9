//! How a lens is named on the command line: a path or a library name, with `@position` for
//! a zoom position (`canon-zoom@long`, `my/lens.toml@wide`).

/// A lens named by the user, split into its file or library part and its zoom position.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LensReference {
    /// A path to a lens file, or a library name.
    pub name_or_path: String,
    /// The zoom position after `@`, if any.
    pub position: Option<String>,
}

impl LensReference {
    /// Splits `text` at its last `@`. An empty position (`lens@`) is an error.
    pub fn parse(text: &str) -> Result<Self, String> {
        let text = text.trim();
        if text.is_empty() {
            return Err("an empty lens name".to_string());
        }
        match text.rsplit_once('@') {
            Some((name, position)) => {
                if name.is_empty() {
                    return Err(format!("`{text}`: no lens name before `@`"));
                }
                if position.is_empty() || position.contains(['/', '\\']) {
                    return Err(format!("`{text}`: no zoom position after `@`"));
                }
                Ok(LensReference {
                    name_or_path: name.to_string(),
                    position: Some(position.to_string()),
                })
            }
            None => Ok(LensReference {
                name_or_path: text.to_string(),
                position: None,
            }),
        }
    }

    /// True when the name looks like a path rather than a library name.
    pub fn is_path(&self) -> bool {
        self.name_or_path.contains(['/', '\\']) || self.name_or_path.ends_with(".toml")
    }
}

impl std::fmt::Display for LensReference {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.position {
            Some(p) => write!(f, "{}@{p}", self.name_or_path),
            None => write!(f, "{}", self.name_or_path),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_name_and_position() {
        let r = LensReference::parse("canon-zoom@long").unwrap();
        assert_eq!(r.name_or_path, "canon-zoom");
        assert_eq!(r.position.as_deref(), Some("long"));
        assert!(!r.is_path());
        let r = LensReference::parse("dir/x.toml").unwrap();
        assert_eq!(r.position, None);
        assert!(r.is_path());
        assert!(LensReference::parse("x@").is_err());
        assert!(LensReference::parse("@long").is_err());
        assert!(LensReference::parse("").is_err());
    }
}
