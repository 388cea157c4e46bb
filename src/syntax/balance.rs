//! A structural scan that runs before the grammar.
//!
//! It checks that braces, parentheses, comments, strings and directive blocks
//! (`#if ... #end`) are balanced, and reports a mismatch where it starts: an unclosed
//! `{` at the brace that was opened, a stray `}` where it stands. A PEG parser would
//! instead fail wherever it finally gives up, often far away. The scan also records
//! where the parser may safely resume after an error, so that one run can report
//! several mistakes.

use crate::diag::{Diagnostic, FileId, Span};

/// Deeper nesting than this is refused before parsing, so that no input can exhaust the
/// parser's stack.
pub const MAX_NESTING: usize = 200;

/// What the scan learned about a file that is structurally sound.
#[derive(Debug, Default)]
pub struct Structure {
    /// Byte offsets at nesting depth 0 where a top-level item may start, ascending.
    pub resume_points: Vec<usize>,
    /// Top-level items (start, end) in which a branch of `#if`, `#ifdef` or `#ifndef`
    /// opens a block that is closed after the `#end`, as in
    /// `#if (A) merge { #else union { #end ... }`. POV-Ray reads tokens, so this is
    /// legal; the grammar reads whole items, so these are kept as text and read once
    /// their conditions are known.
    pub loose_regions: Vec<(usize, usize)>,
}

impl Structure {
    /// The first resume point strictly after `pos`.
    pub fn resume_after(&self, pos: usize) -> Option<usize> {
        let i = self.resume_points.partition_point(|&p| p <= pos);
        self.resume_points.get(i).copied()
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Opener {
    Brace,
    Paren,
    Bracket,
    /// `#if`, `#ifdef`, `#ifndef`, `#while`, `#for`, `#switch` or `#macro`.
    Directive(&'static str),
}

impl Opener {
    fn describe(self) -> String {
        match self {
            Opener::Brace => "`{`".into(),
            Opener::Paren => "`(`".into(),
            Opener::Bracket => "`[`".into(),
            Opener::Directive(d) => format!("`#{d}`"),
        }
    }

    fn closer(self) -> &'static str {
        match self {
            Opener::Brace => "}",
            Opener::Paren => ")",
            Opener::Bracket => "]",
            Opener::Directive(_) => "#end",
        }
    }
}

struct Scanner<'a> {
    src: &'a [u8],
    file: FileId,
    /// Added to every span: the text may be a fragment of a file.
    offset: usize,
    pos: usize,
    stack: Vec<(Opener, Span)>,
    errors: Vec<Diagnostic>,
    structure: Structure,
    /// The open conditionals, with how their branches leave the braces.
    conditionals: Vec<Conditional>,
    /// Where the current top-level item started, and whether it holds a loose
    /// conditional.
    top_start: usize,
    top_loose: bool,
}

/// An open `#if`, `#ifdef` or `#ifndef`.
struct Conditional {
    /// Its place on the stack.
    depth: usize,
    /// How many braces each branch so far left open (they must agree).
    opens: Option<usize>,
    /// The braces the first branch left open, put back after `#end`.
    lifted: Vec<(Opener, Span)>,
}

/// Scans `text`; returns its structure, or every structural error found.
pub fn check(text: &str, file: FileId) -> Result<Structure, Vec<Diagnostic>> {
    check_at(text, file, 0)
}

/// [`check`] for a fragment of a file that starts at byte `offset`; positions in the
/// result are relative to the fragment, spans in errors to the file.
pub fn check_at(text: &str, file: FileId, offset: usize) -> Result<Structure, Vec<Diagnostic>> {
    let mut s = Scanner {
        src: text.as_bytes(),
        file,
        offset,
        pos: 0,
        stack: Vec::new(),
        errors: Vec::new(),
        structure: Structure::default(),
        conditionals: Vec::new(),
        top_start: 0,
        top_loose: false,
    };
    s.run();
    if s.errors.is_empty() { Ok(s.structure) } else { Err(s.errors) }
}

impl Scanner<'_> {
    fn span(&self, start: usize, end: usize) -> Span {
        Span::new(self.file, start + self.offset, end + self.offset)
    }

    fn peek(&self, ahead: usize) -> u8 {
        self.src.get(self.pos + ahead).copied().unwrap_or(0)
    }

    fn run(&mut self) {
        let mut line_start = true;
        while self.pos < self.src.len() && self.errors.len() < 8 {
            let c = self.src[self.pos];
            if c == b'\n' {
                line_start = true;
                self.pos += 1;
                continue;
            }
            if c.is_ascii_whitespace() {
                self.pos += 1;
                continue;
            }
            if line_start && self.stack.is_empty() {
                self.structure.resume_points.push(self.pos);
            }
            line_start = false;
            match c {
                b'/' if self.peek(1) == b'/' => self.skip_line_comment(),
                b'/' if self.peek(1) == b'*' => self.skip_block_comment(),
                b'"' => self.skip_string(),
                b'{' => self.open(Opener::Brace, 1),
                b'(' => self.open(Opener::Paren, 1),
                b'[' => self.open(Opener::Bracket, 1),
                b'}' => self.close(Opener::Brace, 1),
                b')' => self.close(Opener::Paren, 1),
                b']' => self.close(Opener::Bracket, 1),
                b'#' => self.directive(),
                _ => self.pos += 1,
            }
        }
        if let (true, Some(&(opener, span))) = (self.errors.is_empty(), self.stack.last()) {
            self.errors.push(unclosed(opener, span, None));
        }
    }

    fn skip_line_comment(&mut self) {
        while self.pos < self.src.len() && self.src[self.pos] != b'\n' {
            self.pos += 1;
        }
    }

    fn skip_block_comment(&mut self) {
        let start = self.pos;
        if let Some(end) = block_comment_end(self.src, start) {
            self.pos = end;
            return;
        }
        self.pos = self.src.len();
        self.errors.push(
            Diagnostic::error(
                "rayscene::unterminated_comment",
                "unterminated block comment",
                self.span(start, start + 2),
            )
            .with_label("this comment is never closed")
            .with_help("close it with `*/`; block comments nest, so every `/*` inside needs its own `*/`"),
        );
    }

    fn skip_string(&mut self) {
        let start = self.pos;
        self.pos += 1;
        while self.pos < self.src.len() {
            match self.src[self.pos] {
                b'\\' => self.pos += 2,
                b'"' => {
                    self.pos += 1;
                    return;
                }
                _ => self.pos += 1,
            }
        }
        // Strings may span lines, so this one runs to the end of the file; point at its
        // first line.
        let line_end = self.src[start..].iter().position(|&b| b == b'\n').map_or(self.src.len(), |n| start + n);
        let end = line_end.min(self.src.len());
        self.errors.push(
            Diagnostic::error("rayscene::unterminated_string", "unterminated string", self.span(start, end))
                .with_label("this string has no closing quote")
                .with_help(
                    "add a `\"` where the string ends; strings may span lines, so it runs to the end of the file",
                ),
        );
    }

    fn open(&mut self, opener: Opener, len: usize) {
        let span = self.span(self.pos, self.pos + len);
        self.pos += len;
        self.push(opener, span);
    }

    fn push(&mut self, opener: Opener, span: Span) {
        if self.stack.len() >= MAX_NESTING {
            self.errors.push(
                Diagnostic::error("rayscene::nesting", format!("nesting deeper than {MAX_NESTING} levels"), span)
                    .with_label("too deep")
                    .with_help("flatten the scene, for example with a #declare for the inner part"),
            );
            // Whatever follows would only report this nesting again, differently.
            self.pos = self.src.len();
            self.stack.clear();
            return;
        }
        if self.stack.is_empty() {
            self.top_start = self.structure.resume_points.last().copied().unwrap_or(0);
            self.top_loose = false;
        }
        self.stack.push((opener, span));
    }

    /// The stack is empty again: the top-level item ends here.
    fn top_level_ends(&mut self) {
        if self.top_loose {
            // The `;` ending a `#declare` belongs to the region.
            let mut end = self.pos;
            while end < self.src.len() && (self.src[end] == b' ' || self.src[end] == b'\t') {
                end += 1;
            }
            if self.src.get(end) == Some(&b';') {
                self.pos = end + 1;
            }
            self.structure.loose_regions.push((self.top_start, self.pos));
            self.top_loose = false;
        }
        self.structure.resume_points.push(self.pos);
    }

    fn close(&mut self, closer: Opener, len: usize) {
        let span = self.span(self.pos, self.pos + len);
        self.pos += len;
        match self.stack.last().copied() {
            Some((top, _))
                if top == closer || matches!((top, closer), (Opener::Directive(_), Opener::Directive(_))) =>
            {
                self.stack.pop();
                if self.stack.is_empty() {
                    self.top_level_ends();
                }
            }
            Some((top, top_span)) => {
                self.fail(unclosed(top, top_span, Some((closer, span))));
            }
            None => {
                self.fail(stray(closer, span));
            }
        }
    }

    fn directive(&mut self) {
        let start = self.pos;
        let mut p = self.pos + 1;
        while p < self.src.len() && (self.src[p] == b' ' || self.src[p] == b'\t') {
            p += 1;
        }
        let word_start = p;
        while p < self.src.len() && (self.src[p].is_ascii_alphanumeric() || self.src[p] == b'_') {
            p += 1;
        }
        let word = std::str::from_utf8(&self.src[word_start..p]).unwrap_or("");
        let span = self.span(start, p);
        self.pos = p.max(start + 1);
        // A conditional inside parentheses or brackets (`(#if (M) a #else b #end)`, as in
        // `math.inc`) splits an expression, which only reads once the branch is chosen:
        // the item holding it is kept as text.
        let inside_expression = self.stack.iter().any(|(o, _)| matches!(o, Opener::Paren | Opener::Bracket));
        if inside_expression && matches!(word, "if" | "ifdef" | "ifndef" | "else" | "elseif" | "end" | "switch") {
            self.top_loose = true;
        }
        match word {
            "if" => self.open_directive("if", span),
            "ifdef" => self.open_directive("ifdef", span),
            "ifndef" => self.open_directive("ifndef", span),
            "while" => self.open_directive("while", span),
            "for" => self.open_directive("for", span),
            "switch" => self.open_directive("switch", span),
            "macro" => self.open_directive("macro", span),
            "end" => self.close_directive(span),
            "else" => self.continue_directive(word, &["if", "ifdef", "ifndef", "switch"], span),
            "elseif" => self.continue_directive(word, &["if"], span),
            "case" | "range" => self.continue_directive(word, &["switch"], span),
            _ => {}
        }
    }

    /// Reports a structural mistake, unless it lies inside a macro: POV-Ray reads a
    /// macro's body as tokens when it is called, so a body that only balances token by
    /// token (`#write (F, ...` continued in later branches) is legal until the macro is
    /// called. Such a macro is kept as text and read at the call. Returns true if the
    /// mistake was absorbed that way.
    fn fail(&mut self, d: Diagnostic) -> bool {
        let Some(m) = self.stack.iter().rposition(|(o, _)| *o == Opener::Directive("macro")) else {
            self.errors.push(d);
            return false;
        };
        let start = self.stack[m].1.start as usize - self.offset;
        // A macro that never ends is the mistake itself, whatever its body holds.
        let Some(end) = directive_block_end(self.src, start) else {
            // Everything after is in the macro, so there is nothing more to check.
            self.errors.push(d);
            self.stack.truncate(m);
            self.pos = self.src.len();
            return false;
        };
        self.pos = end;
        self.stack.truncate(m);
        self.conditionals.retain(|c| c.depth < m);
        if self.stack.is_empty() {
            self.top_loose = true;
            self.top_level_ends();
        } else {
            self.top_loose = true;
        }
        true
    }

    fn open_directive(&mut self, name: &'static str, span: Span) {
        self.push(Opener::Directive(name), span);
        if matches!(name, "if" | "ifdef" | "ifndef") {
            self.conditionals.push(Conditional { depth: self.stack.len() - 1, opens: None, lifted: Vec::new() });
        }
    }

    /// A branch of the innermost conditional ends here (at `#else`, `#elseif` or
    /// `#end`): braces its branch opened are lifted off the stack, to be put back after
    /// `#end`. Returns false (after reporting why) if the branch cannot end here.
    fn end_branch(&mut self, span: Span) -> bool {
        let Some(c) = self.conditionals.last_mut() else { return true };
        if c.depth >= self.stack.len() || !matches!(self.stack[c.depth].0, Opener::Directive(_)) {
            return true;
        }
        let above = &self.stack[c.depth + 1..];
        if above.iter().any(|(o, _)| *o != Opener::Brace) {
            return true;
        }
        let opens = above.len();
        match c.opens {
            Some(n) if n != opens => {
                let d = Diagnostic::error(
                    "rayscene::unbalanced_branches",
                    "the branches of this conditional open different numbers of `{`",
                    self.stack[c.depth].1,
                )
                .with_label(format!("one branch leaves {n} open, another {opens}"))
                .with_note(span, "this branch ends here")
                .with_help("every branch must open (or leave open) the same blocks");
                if self.fail(d) {
                    return false;
                }
                // The rest of the file would only report this again, differently.
                self.pos = self.src.len();
                self.stack.clear();
                return false;
            }
            _ => c.opens = Some(opens),
        }
        let lifted = self.stack.split_off(c.depth + 1);
        if c.lifted.is_empty() {
            c.lifted = lifted;
        }
        if opens > 0 {
            self.top_loose = true;
        }
        true
    }

    fn close_directive(&mut self, span: Span) {
        let is_conditional = self.conditionals.last().is_some_and(|c| {
            c.depth < self.stack.len() && self.stack[c.depth + 1..].iter().all(|(o, _)| *o == Opener::Brace)
        });
        if is_conditional && !self.end_branch(span) {
            return;
        }
        match self.stack.last().copied() {
            Some((Opener::Directive(_), _)) => {
                self.stack.pop();
                if self.conditionals.last().is_some_and(|c| c.depth == self.stack.len()) {
                    let c = self.conditionals.pop().expect("checked above");
                    self.stack.extend(c.lifted);
                }
                if self.stack.is_empty() {
                    self.top_level_ends();
                }
            }
            Some((top, top_span)) => {
                self.fail(unclosed(top, top_span, Some((Opener::Directive("end"), span))));
            }
            None => self.errors.push(
                Diagnostic::error("rayscene::unmatched_directive", "`#end` without an open directive", span)
                    .with_label("nothing to end here")
                    .with_help("`#end` closes `#if`, `#ifdef`, `#ifndef`, `#while`, `#for`, `#switch` or `#macro`; remove this one"),
            ),
        }
    }

    fn continue_directive(&mut self, word: &str, allowed: &[&str], span: Span) {
        if matches!(word, "else" | "elseif") && !self.end_branch(span) {
            return;
        }
        let inside = self.stack.iter().rev().find_map(|(o, s)| match o {
            Opener::Directive(d) => Some((*d, *s)),
            _ => None,
        });
        let top_is_directive = matches!(self.stack.last(), Some((Opener::Directive(_), _)));
        match inside {
            Some((d, _)) if top_is_directive && allowed.contains(&d) => {}
            Some((_, _)) if !top_is_directive => {
                let (top, top_span) = *self.stack.last().unwrap(); // non-empty: `inside` found an entry
                self.fail(unclosed(top, top_span, Some((Opener::Directive("else"), span))));
            }
            _ => {
                let list = allowed.iter().map(|a| format!("`#{a}`")).collect::<Vec<_>>().join(" or ");
                self.errors.push(
                    Diagnostic::error("rayscene::unmatched_directive", format!("`#{word}` outside {list}"), span)
                        .with_label(format!("no {list} is open here"))
                        .with_help(format!("`#{word}` must come between {list} and its `#end`")),
                );
            }
        }
    }
}

/// Just past the `#end` that closes the directive block starting at `start`, counting
/// directives only (braces and parentheses may not balance in a macro's body); strings
/// and comments are skipped. `None` if there is none.
fn directive_block_end(src: &[u8], start: usize) -> Option<usize> {
    let mut depth = 0usize;
    let mut p = start;
    while p < src.len() {
        match src[p] {
            b'/' if src.get(p + 1) == Some(&b'/') => {
                while p < src.len() && src[p] != b'\n' {
                    p += 1;
                }
            }
            b'/' if src.get(p + 1) == Some(&b'*') => p = block_comment_end(src, p).unwrap_or(src.len()),
            b'"' => {
                p += 1;
                while p < src.len() && src[p] != b'"' {
                    p += if src[p] == b'\\' { 2 } else { 1 };
                }
                p += 1;
            }
            b'#' => {
                let mut q = p + 1;
                while q < src.len() && (src[q] == b' ' || src[q] == b'\t') {
                    q += 1;
                }
                let w0 = q;
                while q < src.len() && (src[q].is_ascii_alphanumeric() || src[q] == b'_') {
                    q += 1;
                }
                match &src[w0..q] {
                    b"if" | b"ifdef" | b"ifndef" | b"while" | b"for" | b"switch" | b"macro" => depth += 1,
                    b"end" => {
                        depth = depth.saturating_sub(1);
                        if depth == 0 {
                            return Some(q);
                        }
                    }
                    _ => {}
                }
                p = q.max(p + 1);
            }
            _ => p += 1,
        }
    }
    None
}

/// Just past the block comment that starts at `start`, or `None` if it is never closed.
/// Block comments nest: `/* a /* b */ c */` is one comment.
pub(super) fn block_comment_end(src: &[u8], start: usize) -> Option<usize> {
    let mut depth = 0usize;
    let mut i = start;
    while i + 1 < src.len() {
        match &src[i..i + 2] {
            b"/*" => {
                depth += 1;
                i += 2;
            }
            b"*/" => {
                depth -= 1;
                i += 2;
                if depth == 0 {
                    return Some(i);
                }
            }
            _ => i += 1,
        }
    }
    None
}

fn unclosed(opener: Opener, span: Span, found: Option<(Opener, Span)>) -> Diagnostic {
    let what = opener.describe();
    let mut d = Diagnostic::error("rayscene::unclosed", format!("unclosed {what}"), span)
        .with_label(format!("this {what} is never closed"))
        .with_help(format!("add a matching `{}`", opener.closer()));
    if let Some((closer, at)) = found {
        let text = match closer {
            Opener::Directive(w) => format!("`#{w}`"),
            c => format!("`{}`", c.closer()),
        };
        d = d.with_note(at, format!("{text} found here first"));
    }
    d
}

fn stray(closer: Opener, span: Span) -> Diagnostic {
    let text = closer.closer();
    Diagnostic::error("rayscene::stray_closer", format!("unexpected `{text}`"), span)
        .with_label(format!("no matching opener for this `{text}`"))
        .with_help("remove it, or add the opening bracket that it should close")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn errors(text: &str) -> Vec<String> {
        match check(text, FileId(0)) {
            Ok(_) => vec![],
            Err(e) => e.into_iter().map(|d| format!("{}@{}", d.message, d.span.unwrap().start)).collect(),
        }
    }

    #[test]
    fn balanced_input_passes() {
        assert!(errors("sphere { 0, 1 /* } */ pigment { rgb \"}\" } } // }").is_empty());
        assert!(errors("#if (1) box { 0, 1 } #else #end /* a /* b */ } */").is_empty());
    }

    #[test]
    fn reports_where_the_mismatch_starts() {
        assert_eq!(errors("union {\n sphere { 0, 1 }\n"), ["unclosed `{`@6"]);
        assert_eq!(errors("sphere { 0, 1 } }"), ["unexpected `}`@16"]);
        assert_eq!(errors("#end"), ["`#end` without an open directive@0"]);
        assert_eq!(
            errors("#if (1) sphere { #else box { } #end }"),
            ["the branches of this conditional open different numbers of `{`@0"]
        );
        assert_eq!(errors("a /* b"), ["unterminated block comment@2"]);
        assert_eq!(errors("\"abc\n"), ["unterminated string@0"]);
        assert_eq!(errors("#else"), ["`#else` outside `#if` or `#ifdef` or `#ifndef` or `#switch`@0"]);
    }

    #[test]
    fn resume_points_are_at_depth_zero() {
        let s = check("a {\n b\n}\nc\n", FileId(0)).unwrap();
        assert_eq!(s.resume_points, vec![0, 8, 9]);
        assert_eq!(s.resume_after(3), Some(8));
    }

    /// A block opened in every branch of a conditional and closed after its `#end` is
    /// legal, as in POV-Ray; the top-level item holding it is recorded.
    #[test]
    fn blocks_opened_in_conditional_branches_are_loose_regions() {
        let text = "sphere { 0, 1 }\n#if (A) merge {\n#else union {\n#end sphere { 0, 1 } }\nbox { 0, 1 }\n";
        let s = check(text, FileId(0)).unwrap();
        let end = text.find("}\nbox").unwrap() + 1;
        assert_eq!(s.loose_regions, vec![(16, end)]);
        let in_macro = "#macro M(U)\n  #if (U) merge { #else union { #end\n    sphere { 0, 1 }\n  }\n#end\n";
        let s = check(in_macro, FileId(0)).unwrap();
        assert_eq!(s.loose_regions, vec![(0, in_macro.len() - 1)]);
        // A single branch may leave a block open too.
        assert!(errors("#if (1) sphere { #end 0, 1 }").is_empty());
        // A macro body that only balances token by token is kept whole.
        let tokens = "#macro W(F)\n #if (F) #write (X, \"a\",\n #else mesh2 { a {\n #end\n#end\nbox { 0, 1 }\n";
        let s = check(tokens, FileId(0)).unwrap();
        assert_eq!(s.loose_regions, vec![(0, tokens.find("\nbox").unwrap())]);
        assert_eq!(check("#if (1) box { 0, 1 } #end", FileId(0)).unwrap().loose_regions, vec![]);
        // A conditional inside an expression.
        let split = "#macro I(M)\n (#if (M) 1 #else 2 #end)\n#end\nbox { 0, 1 }\n";
        let s = check(split, FileId(0)).unwrap();
        assert_eq!(s.loose_regions, vec![(0, split.find("\nbox").unwrap())]);
    }

    #[test]
    fn refuses_absurd_nesting() {
        let deep = "(".repeat(MAX_NESTING + 1);
        assert!(errors(&deep)[0].starts_with("nesting deeper"));
    }
}
