//! Text from a scene on its way to a terminal: control characters made visible, and
//! very long text cut short.
//!
//! A scene's strings, names and file contents can hold anything, including escape
//! sequences that would move the cursor or recolour the terminal. Everything shown from
//! them goes through [`printable`] first.

use std::borrow::Cow;

/// What a character is written as: itself, or an escape a reader can see.
pub(crate) enum Shown {
    Char(char),
    Escape(String),
}

/// Control characters (other than tab), C1 controls, and the characters that reorder
/// text (bidirectional overrides and isolates) are shown as escapes: `\x1b`, `\u{202e}`.
pub(crate) fn shown(c: char) -> Shown {
    match c {
        '\t' => Shown::Char(c),
        '\0'..='\x1f' | '\x7f' => Shown::Escape(format!("\\x{:02x}", c as u32)),
        '\u{80}'..='\u{9f}' | '\u{200e}' | '\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}' => {
            Shown::Escape(format!("\\u{{{:x}}}", c as u32))
        }
        _ => Shown::Char(c),
    }
}

/// `s` with every character that could act on a terminal written as an escape. Line
/// breaks are kept when `keep_newlines` (a `#debug` text or a message over several
/// lines), and escaped otherwise.
pub fn printable(s: &str, keep_newlines: bool) -> Cow<'_, str> {
    let keep = |c: char| (keep_newlines && c == '\n') || matches!(shown(c), Shown::Char(_));
    if s.chars().all(keep) {
        return Cow::Borrowed(s);
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        match shown(c) {
            _ if keep(c) => out.push(c),
            Shown::Char(c) => out.push(c),
            Shown::Escape(e) => out.push_str(&e),
        }
    }
    Cow::Owned(out)
}

pub use crate::diag::shorten;

/// Text from a diagnostic, made safe and cut to `max` characters.
pub(crate) fn clean(s: &str, max: usize) -> String {
    printable(&shorten(s, max), true).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_reach_the_terminal_only_as_text() {
        assert_eq!(printable("plain\ttext", false), "plain\ttext");
        assert_eq!(printable("\x1b[31mred", false), "\\x1b[31mred");
        assert_eq!(printable("a\nb\rc", true), "a\nb\\x0dc");
        assert_eq!(printable("a\nb", false), "a\\x0ab");
        assert_eq!(printable("\u{202e}abc\u{9b}", false), "\\u{202e}abc\\u{9b}");
        assert_eq!(printable("\0\x7f", false), "\\x00\\x7f");
    }
}
