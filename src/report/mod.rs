//! Turning [`Diagnostic`]s into miette reports with their source text.
//!
//! A report shows an [`excerpt::Excerpt`] of its file, never the whole file, so that
//! what one report prints is bounded whatever the file holds. A note in the same file
//! as the diagnostic becomes a secondary label; a note in another file (the macro call
//! site when the macro lives in an include file, say) becomes a related report with an
//! excerpt of that file. Messages, labels and file names are cut to a readable length
//! and their control characters shown as escapes ([`text::printable`]).

mod excerpt;
mod text;

use std::fmt;

use miette::{LabeledSpan, SourceSpan};

pub use text::{printable, shorten};

use crate::diag::{Diagnostic, Note, Severity, SourceMap, Span};
use excerpt::{Excerpt, Range};

/// Longest message or help text shown, in characters.
const MAX_MESSAGE_CHARS: usize = 1000;

/// Longest label or file name shown, in characters.
const MAX_LABEL_CHARS: usize = 200;

/// A diagnostic with its source attached, ready for any miette handler.
#[derive(Debug)]
pub struct Report {
    severity: Severity,
    code: &'static str,
    message: String,
    help: Option<String>,
    source: Option<Excerpt>,
    labels: Vec<LabeledSpan>,
    related: Vec<Report>,
}

impl Report {
    pub fn new(d: &Diagnostic, sources: &SourceMap) -> Report {
        let mut report = Report {
            severity: d.severity,
            code: d.code,
            message: text::clean(&d.message, MAX_MESSAGE_CHARS),
            help: d.help.as_deref().map(|h| text::clean(h, MAX_MESSAGE_CHARS)),
            source: None,
            labels: Vec::new(),
            related: Vec::new(),
        };
        let Some(span) = d.span.filter(|s| known(sources, *s)) else { return report };
        let mut here = vec![(span, d.label.as_str())];
        for Note { span: at, label } in &d.notes {
            if at.file == span.file {
                here.push((*at, label.as_str()));
            } else if known(sources, *at) {
                report.related.push(Report::note(d, sources, *at, label));
            }
        }
        report.attach(sources, span, &here);
        report
    }

    /// A note in another file, as a report of its own pointing there.
    fn note(d: &Diagnostic, sources: &SourceMap, at: Span, label: &str) -> Report {
        let mut report = Report {
            severity: d.severity,
            code: d.code,
            message: text::clean(label, MAX_MESSAGE_CHARS),
            help: None,
            source: None,
            labels: Vec::new(),
            related: Vec::new(),
        };
        report.attach(sources, at, &[(at, "here")]);
        report
    }

    /// Shows `labels` (the first one primary), all in the file of `span`.
    fn attach(&mut self, sources: &SourceMap, span: Span, labels: &[(Span, &str)]) {
        let file = sources.get(span.file);
        let ranges: Vec<Range> =
            labels.iter().map(|(s, _)| Range { start: s.start as usize, end: s.end as usize }).collect();
        let name = text::clean(&file.name, MAX_LABEL_CHARS);
        let (excerpt, spans) = Excerpt::new(name, &file.text, &ranges);
        self.labels =
            spans.into_iter().zip(labels).enumerate().map(|(i, (at, (_, label)))| labeled(i == 0, label, at)).collect();
        self.source = Some(excerpt);
    }
}

fn labeled(primary: bool, label: &str, at: SourceSpan) -> LabeledSpan {
    let text = Some(label).filter(|l| !l.is_empty()).map(|l| text::clean(l, MAX_LABEL_CHARS));
    if primary { LabeledSpan::new_primary_with_span(text, at) } else { LabeledSpan::new_with_span(text, at) }
}

/// Whether `span` points into a file of `sources`.
fn known(sources: &SourceMap, span: Span) -> bool {
    (span.file.0 as usize) < sources.len()
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Report {}

impl miette::Diagnostic for Report {
    fn code<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        Some(Box::new(self.code))
    }

    fn severity(&self) -> Option<miette::Severity> {
        Some(match self.severity {
            Severity::Error => miette::Severity::Error,
            Severity::Warning => miette::Severity::Warning,
        })
    }

    fn help<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        self.help.as_ref().map(|h| Box::new(h) as Box<dyn fmt::Display>)
    }

    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        self.source.as_ref().map(|s| s as &dyn miette::SourceCode)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = LabeledSpan> + '_>> {
        if self.labels.is_empty() { None } else { Some(Box::new(self.labels.iter().cloned())) }
    }

    fn related<'a>(&'a self) -> Option<Box<dyn Iterator<Item = &'a dyn miette::Diagnostic> + 'a>> {
        if self.related.is_empty() {
            None
        } else {
            Some(Box::new(self.related.iter().map(|r| r as &dyn miette::Diagnostic)))
        }
    }
}

/// At most this many errors are shown for one run; the rest are counted.
pub const MAX_SHOWN_ERRORS: usize = 10;

/// The diagnostics to show (every warning, the first [`MAX_SHOWN_ERRORS`] errors) and
/// the line that says how many errors were left out, if any.
pub fn selection(diagnostics: &[Diagnostic]) -> (Vec<&Diagnostic>, Option<String>) {
    let mut errors = 0;
    let shown: Vec<&Diagnostic> = diagnostics
        .iter()
        .filter(|d| {
            errors += usize::from(d.is_error());
            !d.is_error() || errors <= MAX_SHOWN_ERRORS
        })
        .collect();
    let hidden = errors.saturating_sub(MAX_SHOWN_ERRORS);
    let more = (hidden > 0).then(|| {
        let stopped = if errors >= crate::diag::MAX_COUNTED_ERRORS { "; checking stopped there" } else { "" };
        format!("... and {hidden} more error{}{stopped}\n", if hidden == 1 { "" } else { "s" })
    });
    (shown, more)
}

/// Renders one diagnostic with `handler`. Should the renderer fail or panic (it is a
/// dependency, and the text comes from the user), the message alone is returned.
#[cfg(feature = "cli")]
pub fn render(handler: &miette::GraphicalReportHandler, d: &Diagnostic, sources: &SourceMap) -> String {
    let report = Report::new(d, sources);
    let rendered = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let mut out = String::new();
        handler.render_report(&mut out, &report).map(|()| out)
    }));
    match rendered {
        Ok(Ok(out)) => out,
        _ => format!("{}: {}\n", if d.is_error() { "error" } else { "warning" }, report.message),
    }
}

/// Renders diagnostics as plain text at a fixed width: no colour, no terminal
/// detection, so the output is the same everywhere (snapshot tests rely on it). Shows
/// what [`selection`] picks.
#[cfg(feature = "cli")]
pub fn render_plain(diagnostics: &[Diagnostic], sources: &SourceMap, width: usize) -> String {
    use miette::{GraphicalReportHandler, GraphicalTheme};
    let handler =
        GraphicalReportHandler::new_themed(GraphicalTheme::unicode_nocolor()).with_width(width).with_links(false);
    let (shown, more) = selection(diagnostics);
    let mut out: String = shown.into_iter().map(|d| render(&handler, d, sources)).collect();
    out.extend(more);
    out
}

#[cfg(all(test, feature = "cli"))]
mod tests {
    use super::*;
    use crate::diag::FileId;

    fn sources(text: &str) -> SourceMap {
        let mut s = SourceMap::default();
        s.add("f.scn".into(), None, text.into());
        s
    }

    /// Spans are clamped to the file: a report never panics on one past its end, across
    /// files, or inside a character.
    #[test]
    fn any_span_renders() {
        let s = sources("é\r\nsphere { 0, 1 }\n");
        for (start, end, file) in [(1000, 2000, 0), (1, 2, 0), (5, 3, 0), (0, 0, 7), (0, 25, 0)] {
            let d = Diagnostic::error("rayscene::test", "message", Span { file: FileId(file), start, end })
                .with_label("label")
                .with_note(Span { file: FileId(0), start: end, end: start }, "note");
            let out = render_plain(&[d], &s, 80);
            assert!(out.contains("message"), "{out}");
        }
    }

    #[test]
    fn only_ten_errors_are_shown_and_the_rest_counted() {
        let s = sources("sphere { 0, 1 }\n");
        let errors: Vec<Diagnostic> = (0..13)
            .map(|i| Diagnostic::error("rayscene::test", format!("error {i}"), Span::new(FileId(0), 0, 1)))
            .collect();
        let out = render_plain(&errors, &s, 80);
        assert!(out.contains("error 9") && !out.contains("error 10"), "{out}");
        assert!(out.ends_with("... and 3 more errors\n"), "{out}");
    }
}
