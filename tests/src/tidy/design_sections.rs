//! Citations of DESIGN.md's sections (`DESIGN.md, "Glass and coatings"`) and the headings
//! they must name, so that a renamed section cannot leave doc comments pointing nowhere.

use std::collections::BTreeSet;

use super::repository_files::RepositoryFile;

/// How a section is cited: this text, then the section's heading, then `"`.
pub const CITATION_PREFIX: &str = "DESIGN.md, \"";

/// One citation of a section.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SectionCitation {
    /// The citing file, relative to the root.
    pub file: String,
    /// Line number, from 1.
    pub line: usize,
    /// The section's heading as cited.
    pub section: String,
}

/// Every section citation in `files`.
pub fn section_citations(files: &[RepositoryFile]) -> Vec<SectionCitation> {
    let mut found = Vec::new();
    for file in files {
        for (line, text) in file.numbered_lines() {
            for (start, _) in text.match_indices(CITATION_PREFIX) {
                let rest = &text[start + CITATION_PREFIX.len()..];
                if let Some((section, _)) = rest.split_once('"') {
                    found.push(SectionCitation {
                        file: file.relative.clone(),
                        line,
                        section: section.to_string(),
                    });
                }
            }
        }
    }
    found
}

/// The headings (`#` to `######`) of a Markdown text, without their `#`s.
pub fn markdown_headings(markdown: &str) -> BTreeSet<String> {
    markdown
        .lines()
        .filter_map(|line| {
            let title = line.trim_start_matches('#');
            let level = line.len() - title.len();
            ((1..=6).contains(&level) && title.starts_with(' ')).then(|| title.trim().to_string())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn citations_and_headings_are_read() {
        let file = RepositoryFile {
            relative: "a.rs".into(),
            text: format!(
                "//! x\n//! ({CITATION_PREFIX}Ghosts\"), and {CITATION_PREFIX}Frames\".\n//! DESIGN.md alone"
            ),
        };
        let cited: Vec<(usize, String)> = section_citations(&[file])
            .into_iter()
            .map(|c| (c.line, c.section))
            .collect();
        assert_eq!(cited, [(2, "Ghosts".into()), (2, "Frames".into())]);
        let headings = markdown_headings("# Title\n## Ghosts\n#hashtag\n    ## not code\ntext");
        assert_eq!(
            headings,
            BTreeSet::from(["Title".to_string(), "Ghosts".to_string()])
        );
    }
}
