//! The vocabulary every stage shares: source files, spans and diagnostics.
//!
//! Low-level operations return span-less errors; the stage that knows where the
//! operation came from attaches the span. Only `main.rs` turns a [`Diagnostic`] into a
//! rendered report; the library just returns them.

use std::borrow::Cow;
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Reading and evaluation stop after this many errors; only the first few are shown
/// (`report::MAX_SHOWN_ERRORS`), the rest are counted.
pub const MAX_COUNTED_ERRORS: usize = 100;

/// Identifies one loaded source file in a [`SourceMap`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct FileId(pub u32);

/// A byte range in one source file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Span {
    pub file: FileId,
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(file: FileId, start: usize, end: usize) -> Span {
        Span { file, start: start as u32, end: end as u32 }
    }

    /// The smallest span covering both; `other` must be in the same file.
    pub fn to(self, other: Span) -> Span {
        Span { file: self.file, start: self.start.min(other.start), end: self.end.max(other.end) }
    }

    /// An empty span just after this one, where something missing should have been.
    pub fn after(self) -> Span {
        Span { file: self.file, start: self.end, end: self.end }
    }

    pub fn len(self) -> usize {
        (self.end - self.start) as usize
    }

    pub fn is_empty(self) -> bool {
        self.start == self.end
    }
}

/// One loaded scene or include file.
#[derive(Debug)]
pub struct SourceFile {
    /// The name shown in diagnostics: the path as the user or the `#include` wrote it.
    pub name: String,
    /// Where it was read from; `None` for the built-in include library.
    pub path: Option<PathBuf>,
    pub text: Arc<str>,
}

/// Every file read while loading a scene, so that spans can be resolved to text.
#[derive(Clone, Debug, Default)]
pub struct SourceMap {
    files: Vec<Arc<SourceFile>>,
}

impl SourceMap {
    pub fn add(&mut self, name: String, path: Option<PathBuf>, text: Arc<str>) -> FileId {
        let id = FileId(self.files.len() as u32);
        self.files.push(Arc::new(SourceFile { name, path, text }));
        id
    }

    pub fn get(&self, id: FileId) -> &Arc<SourceFile> {
        &self.files[id.0 as usize]
    }

    pub fn text(&self, span: Span) -> &str {
        &self.get(span.file).text[span.start as usize..span.end as usize]
    }

    /// The folder of the file, for resolving includes relative to it.
    pub fn dir_of(&self, id: FileId) -> Option<&Path> {
        self.get(id).path.as_deref().and_then(Path::parent)
    }

    /// Every file, in the order they were read.
    pub fn files(&self) -> impl Iterator<Item = &SourceFile> {
        self.files.iter().map(|f| &**f)
    }

    pub fn len(&self) -> usize {
        self.files.len()
    }

    pub fn is_empty(&self) -> bool {
        self.files.is_empty()
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    Error,
    Warning,
}

/// A secondary location shown with a diagnostic, such as the macro call an error
/// happened under.
#[derive(Clone, Debug, PartialEq)]
pub struct Note {
    pub span: Span,
    pub label: String,
}

/// A located problem: what is wrong, where, and how to fix it.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    pub severity: Severity,
    /// Stable identifier, e.g. `rayscene::parse`, shown as miette's code.
    pub code: &'static str,
    pub message: String,
    /// `None` for problems that have no place in a file (a missing scene file).
    pub span: Option<Span>,
    pub label: String,
    pub help: Option<String>,
    /// Secondary labels, innermost first ("while expanding macro `Ball` called here").
    pub notes: Vec<Note>,
}

impl Diagnostic {
    pub fn error(code: &'static str, message: impl Into<String>, span: Span) -> Diagnostic {
        Diagnostic {
            severity: Severity::Error,
            code,
            message: message.into(),
            span: Some(span),
            label: String::new(),
            help: None,
            notes: Vec::new(),
        }
    }

    pub fn warning(code: &'static str, message: impl Into<String>, span: Span) -> Diagnostic {
        Diagnostic { severity: Severity::Warning, ..Diagnostic::error(code, message, span) }
    }

    /// An error with no location in any file.
    pub fn global(code: &'static str, message: impl Into<String>) -> Diagnostic {
        Diagnostic { span: None, ..Diagnostic::error(code, message, Span::default()) }
    }

    pub fn with_label(mut self, label: impl Into<String>) -> Diagnostic {
        self.label = label.into();
        self
    }

    pub fn with_help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }

    /// Adds `help` unless there is one already.
    pub fn with_help_if_none(self, help: impl Into<String>) -> Diagnostic {
        if self.help.is_some() { self } else { self.with_help(help) }
    }

    pub fn with_note(mut self, span: Span, label: impl Into<String>) -> Diagnostic {
        self.notes.push(Note { span, label: label.into() });
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

/// Names longer than this many characters are cut short in messages.
pub const MAX_NAME_CHARS: usize = 64;

/// At most `max` characters of `s`, with `…` in place of the rest: for names and other
/// user text quoted in a message, which may be megabytes long.
pub fn shorten(s: &str, max: usize) -> Cow<'_, str> {
    match s.char_indices().nth(max) {
        None => Cow::Borrowed(s),
        Some((cut, _)) => Cow::Owned(format!("{}…", &s[..cut])),
    }
}

/// A name as a message quotes it: cut to [`MAX_NAME_CHARS`].
pub fn shown_name(name: &str) -> Cow<'_, str> {
    shorten(name, MAX_NAME_CHARS)
}

/// Finds the candidate closest to `word` by edit distance, for "did you mean" hints.
/// Candidates further than a third of the word's length are not offered.
pub fn did_you_mean<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    // Suggestions are for typing slips; a very long word has none worth the work.
    if word.len() > 64 {
        return None;
    }
    let limit = (word.chars().count().max(3)) / 3 + 1;
    let mut best: Option<(usize, &str)> = None;
    for cand in candidates {
        if cand == word || cand.len().abs_diff(word.len()) > limit {
            continue;
        }
        let d = edit_distance(&word.to_lowercase(), &cand.to_lowercase()).min(edit_distance(word, cand));
        // A case-only difference ("white" for "White") is always worth offering.
        let d = if word.eq_ignore_ascii_case(cand) { 0 } else { d };
        if d <= limit && best.is_none_or(|(bd, bc)| d < bd || (d == bd && cand < bc)) {
            best = Some((d, cand));
        }
    }
    best.map(|(_, c)| c)
}

/// Damerau-Levenshtein distance with adjacent transpositions ("pigmnet" -> "pigment" is 1).
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut prev2 = vec![0usize; b.len() + 1];
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0usize; b.len() + 1];
    for i in 1..=a.len() {
        cur[0] = i;
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            cur[j] = (prev[j] + 1).min(cur[j - 1] + 1).min(prev[j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                cur[j] = cur[j].min(prev2[j - 2] + 1);
            }
        }
        std::mem::swap(&mut prev2, &mut prev);
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggests_close_words() {
        let kws = ["sphere", "plane", "cylinder", "pigment"];
        assert_eq!(did_you_mean("sphear", kws), Some("sphere"));
        assert_eq!(did_you_mean("pigmnet", kws), Some("pigment"));
        assert_eq!(did_you_mean("cilinder", kws), Some("cylinder"));
        assert_eq!(did_you_mean("teapot", kws), None);
        assert_eq!(did_you_mean("Redish", ["Reddish", "Blue"]), Some("Reddish"));
    }

    #[test]
    fn long_text_is_cut_with_an_ellipsis() {
        assert_eq!(shorten("abcdef", 3), "abc…");
        assert_eq!(shorten("abc", 3), "abc");
        assert_eq!(shorten("ééééé", 2), "éé…");
        assert_eq!(shown_name(&"A".repeat(10_000_000)).chars().count(), MAX_NAME_CHARS + 1);
    }

    #[test]
    fn edit_distance_counts_transpositions() {
        assert_eq!(edit_distance("ab", "ba"), 1);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
    }
}
