//! How values from input files appear in error messages: on one line, with control
//! characters escaped, long numbers in short form and long values cut, so that a hostile
//! file can neither drive the terminal nor flood it.

/// Most characters of an echoed value before it is cut (and "…" appended).
pub const MAX_ECHOED_CHARS: usize = 80;

/// Most characters of an echoed explanation (a rule's text, a parser's message).
pub const MAX_EXPLANATION_CHARS: usize = 400;

/// `text` as an error message shows a value: a number written with more than 21 characters
/// (longer than any 64-bit integer) in its shortest form (`1e308`, not 309 digits), control characters escaped (`\u{1b}`),
/// and cut to [`MAX_ECHOED_CHARS`] characters plus "…".
pub fn echo_value(text: &str) -> String {
    cut(
        &escape_control_characters(&short_number(text)),
        MAX_ECHOED_CHARS,
    )
}

/// `text` as one line of an error message: line breaks become "; ", other control
/// characters are escaped, and it is cut to [`MAX_EXPLANATION_CHARS`] characters plus "…".
pub fn echo_explanation(text: &str) -> String {
    let joined: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|line| !line.is_empty())
        .collect();
    cut(
        &escape_control_characters(&joined.join("; ")),
        MAX_EXPLANATION_CHARS,
    )
}

/// A file name as an error message shows it: control characters escaped, cut to
/// [`MAX_EXPLANATION_CHARS`] characters plus "…" (paths are often longer than a value).
pub fn echo_path(text: &str) -> String {
    cut(&escape_control_characters(text), MAX_EXPLANATION_CHARS)
}

/// Every control character of `text` (line breaks and escape sequences included) written
/// as a Rust escape, so that printing the text never moves the cursor or recolours it.
pub fn escape_control_characters(text: &str) -> String {
    if !text.chars().any(char::is_control) {
        return text.to_string();
    }
    text.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// The first `max_chars` characters of `text`, with "…" when anything was left out.
pub fn cut(text: &str, max_chars: usize) -> String {
    match text.char_indices().nth(max_chars) {
        Some((end, _)) => format!("{}…", &text[..end]),
        None => text.to_string(),
    }
}

/// A long decimal number in its shortest scientific form; anything else unchanged.
fn short_number(text: &str) -> String {
    const SHORT_ENOUGH: usize = 21;
    if text.len() <= SHORT_ENOUGH {
        return text.to_string();
    }
    let trimmed = text.trim();
    let looks_numeric = trimmed
        .chars()
        .all(|c| c.is_ascii_digit() || matches!(c, '-' | '+' | '.' | 'e' | 'E'));
    match trimmed.parse::<f64>() {
        Ok(value) if looks_numeric && value.is_finite() => {
            let short = format!("{value:e}");
            if short.len() < trimmed.len() {
                short
            } else {
                trimmed.to_string()
            }
        }
        _ => text.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_are_escaped() {
        assert_eq!(echo_value("a\u{1b}[31mb"), "a\\u{1b}[31mb");
        assert_eq!(echo_value("tab\there"), "tab\\there");
        assert_eq!(echo_value("plain-name"), "plain-name");
    }

    #[test]
    fn long_values_are_cut_at_80_characters() {
        let long = "x".repeat(30_000_000);
        let echoed = echo_value(&long);
        assert_eq!(echoed.chars().count(), MAX_ECHOED_CHARS + 1);
        assert!(echoed.ends_with('…'));
        let exact = "y".repeat(MAX_ECHOED_CHARS);
        assert_eq!(echo_value(&exact), exact);
    }

    #[test]
    fn long_numbers_take_their_short_form() {
        assert_eq!(echo_value(&1e308f64.to_string()), "1e308");
        assert_eq!(echo_value(&1e-300f64.to_string()), "1e-300");
        assert_eq!(echo_value(&(-2.5e200f64).to_string()), "-2.5e200");
        assert_eq!(echo_value("0.5"), "0.5");
        assert_eq!(echo_value("12345"), "12345");
        assert_eq!(echo_value(&u64::MAX.to_string()), "18446744073709551615");
        assert_eq!(echo_value(&i64::MIN.to_string()), "-9223372036854775808");
    }

    #[test]
    fn explanations_take_one_line() {
        assert_eq!(
            echo_explanation("invalid table header\nexpected `.`, `]`\n"),
            "invalid table header; expected `.`, `]`"
        );
        assert!(!echo_explanation("a\r\nb\u{7}").contains(['\n', '\r', '\u{7}']));
    }
}
