//! Items kept as text because a branch of a conditional opens a block that closes after
//! the conditional (`#if (A) merge { #else union { #end ... }`, as in `shapes.inc`).
//! POV-Ray reads tokens, so this is legal there; here the text is read once the
//! conditions are known.
//!
//! Reading such a region: the conditionals at its outer level are decided (with the
//! variables as they are when the region is reached), the branches not taken are
//! blanked out, keeping every byte where it was so that spans stay right, and the rest
//! is parsed and run. Nested loose regions come out of that reading as regions of their
//! own, and are read when they are reached. A `#macro` whose body is such a region keeps
//! the body as text and reads it at each call; a loop reads its body at each iteration.

use std::sync::Arc;

use super::expr::truthy;
use super::value::Value;
use super::{EvalResult, Evaluator, Sink, Stop, error};
use crate::diag::{Diagnostic, Span};
use crate::syntax::ast::{Expr, MacroDef};
use crate::syntax::deferred::{Directive, Head, directives};

/// Deferred regions read inside each other at most this deep.
const MAX_DEPTH: usize = 64;

impl Evaluator<'_> {
    /// Runs a region kept as text.
    pub(crate) fn run_deferred(&mut self, span: Span, sink: &mut dyn Sink) -> EvalResult<()> {
        let text = self.deferred_text(span);
        let dirs = self.directives_of(&text, span)?;
        match dirs.first().filter(|d| text[..d.start].trim().is_empty()).map(|d| &d.head) {
            Some(Head::Macro { .. }) => self.define_deferred_macro(&text, &dirs, span),
            Some(Head::For { .. } | Head::While(_)) => self.run_deferred_loop(&text, &dirs, span, sink),
            _ => self.run_resolved(&text, &dirs, span, sink),
        }
    }

    /// The text of a region: from the innermost fragment being read that holds it (its
    /// conditionals already decided), else from the file.
    fn deferred_text(&self, span: Span) -> Arc<str> {
        for (outer, text) in self.fragments.iter().rev() {
            if outer.file == span.file && outer.start <= span.start && span.end <= outer.end {
                let from = (span.start - outer.start) as usize;
                return text[from..from + span.len()].into();
            }
        }
        self.sources.text(span).into()
    }

    fn directives_of(&mut self, text: &str, span: Span) -> EvalResult<Vec<Directive>> {
        directives(text, span.file, span.start as usize, self.names).map_err(Stop::from)
    }

    /// Decides the conditionals at the outer level of `text`, then reads and runs it.
    fn run_resolved(&mut self, text: &str, dirs: &[Directive], span: Span, sink: &mut dyn Sink) -> EvalResult<()> {
        let resolved = self.resolve(text, dirs)?;
        self.run_fragment(resolved, span, sink)
    }

    /// Parses `text` (the region `span`, conditionals decided) and runs its items.
    fn run_fragment(&mut self, text: String, span: Span, sink: &mut dyn Sink) -> EvalResult<()> {
        if self.fragments.len() >= MAX_DEPTH {
            return error("blocks opened in conditional branches are nested too deeply", span, "too deep");
        }
        let text: Arc<str> = text.into();
        let items = crate::syntax::read_fragment(&text, span.file, span.start as usize, self.names)
            .map_err(|mut errors| Stop::from(errors.swap_remove(0)))?;
        self.fragments.push((span, text));
        let result = self.run(&items, sink);
        self.fragments.pop();
        result
    }

    /// `text` with the conditionals at its outer level decided: each one's directives
    /// and the branches not taken become blanks. A conditional whose branches are whole
    /// (their braces close inside them) stays in the text, to run in order after the
    /// items before it, since deciding it now would read variables the region has not
    /// set yet; unless no other conditional needs deciding, when all are decided (the
    /// region must change, or reading it would keep it as text again).
    fn resolve(&mut self, text: &str, dirs: &[Directive]) -> EvalResult<String> {
        let out = match self.decide_outer(text, dirs, true)? {
            Some(out) => out,
            None => self.decide_outer(text, dirs, false)?.unwrap_or_else(|| text.as_bytes().to_vec()),
        };
        // Only ASCII blanks replaced whole characters, so the text is still UTF-8.
        Ok(String::from_utf8(out).unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned()))
    }

    /// The text with the outer conditionals decided, keeping whole ones if `keep_whole`;
    /// `None` if none was decided.
    fn decide_outer(&mut self, text: &str, dirs: &[Directive], keep_whole: bool) -> EvalResult<Option<Vec<u8>>> {
        let mut out = text.as_bytes().to_vec();
        let mut decided = false;
        let keep = keep_whole.then_some(Reading::Whole);
        self.decide_range(text, dirs, (0, dirs.len()), keep, &mut out, &mut decided)?;
        Ok(decided.then_some(out))
    }

    /// Decides the conditionals of `dirs[range]` outside loops and macros (keeping those
    /// that read as `keep` says), and then those in each branch taken that cannot be read
    /// as loose regions.
    /// A conditional inside another is decided with the variables as they are when the
    /// region is reached, not when the scene gets to it; that is the price of reading
    /// text, and only conditionals that could not be read otherwise pay it:
    /// POV-Ray's token reading lets a branch open a parenthesis or a block that a branch
    /// of a later conditional closes (`#if (W) #write (F, ... #else list { #end`, then
    /// `#if (W) ... ) #else } #end`, as in `shapes.inc`), and such pairs only read as text
    /// once both are decided.
    fn decide_range(
        &mut self,
        text: &str,
        dirs: &[Directive],
        (from, to): (usize, usize),
        keep: Option<Reading>,
        out: &mut [u8],
        decided: &mut bool,
    ) -> EvalResult<()> {
        let (mut i, mut depth) = (from, 0usize);
        while i < to {
            match &dirs[i].head {
                Head::If(_) | Head::Ifdef { .. }
                    if depth == 0 && keep.is_some_and(|how| can_stay(text, dirs, i, how)) =>
                {
                    i = extent(dirs, i).map_or(i + 1, |(_, end)| end + 1);
                    continue;
                }
                Head::If(_) | Head::Ifdef { .. } if depth == 0 => {
                    let (taken, next) = self.decide(dirs, i, out)?;
                    *decided = true;
                    if let Some(body) = taken {
                        self.decide_range(text, dirs, body, Some(Reading::Loose), out, decided)?;
                    }
                    i = next;
                    continue;
                }
                h if h.opens() => depth += 1,
                Head::End => depth = depth.saturating_sub(1),
                _ => {}
            }
            i += 1;
        }
        Ok(())
    }

    /// Decides the conditional starting at `dirs[at]` and blanks all of it but the body
    /// of the branch taken. Returns the range of directives in that body (if a branch is
    /// taken) and the index of the directive after the `#end`.
    fn decide(&mut self, dirs: &[Directive], at: usize, out: &mut [u8]) -> EvalResult<(Option<(usize, usize)>, usize)> {
        let Some((branches, end)) = extent(dirs, at) else {
            let span = Span::new(self.fragments.last().map_or(crate::diag::FileId(0), |f| f.0.file), 0, 0);
            return error("this conditional has no `#end`", span, "unclosed");
        };
        let mut taken = None;
        for &b in &branches {
            let go = match &dirs[b].head {
                Head::If(c) | Head::Elseif(c) => truthy(self.eval_float(c)?),
                Head::Ifdef { negated, name, indices } => {
                    let defined = if indices.is_empty() {
                        self.scopes.get(name.sym).is_some()
                    } else {
                        self.element_defined(*name, &indices.iter().collect::<Vec<&Expr>>())?
                    };
                    defined != *negated
                }
                _ => true,
            };
            if go {
                taken = Some(b);
                break;
            }
        }
        // The branch taken runs from its head to the next branch head (or the #end).
        let body = taken.map(|b| (b, branches.iter().find(|&&x| x > b).copied().unwrap_or(end)));
        // Blank from the #if to the end of #end, except the body taken.
        let (keep_from, keep_to) = body.map_or((0, 0), |(b, next)| (dirs[b].end, dirs[next].start));
        for (k, byte) in out.iter_mut().enumerate().take(dirs[end].end).skip(dirs[at].start) {
            if !(keep_from..keep_to).contains(&k) && *byte != b'\n' && *byte != b'\r' {
                *byte = b' ';
            }
        }
        Ok((body.map(|(b, next)| (b + 1, next)), end + 1))
    }

    /// `#macro Name(params) ... #end` whose body is read at each call.
    fn define_deferred_macro(&mut self, text: &str, dirs: &[Directive], span: Span) -> EvalResult<()> {
        let (head, end) = (&dirs[0], matching_end(dirs, 0));
        let Head::Macro { name, params } = &head.head else { unreachable!("checked by the caller") };
        let body_start = head.end;
        let body_end = dirs[end].start;
        let body_span = Span::new(span.file, span.start as usize + body_start, span.start as usize + body_end);
        let body: Arc<str> = text[body_start..body_end].into();
        let def =
            MacroDef { name: *name, params: params.clone(), body: Vec::new(), deferred: Some((body_span, body)), span };
        self.scopes.declare(name.sym, Value::Macro(Arc::new(def)));
        Ok(())
    }

    /// Runs the body of a macro kept as text, in the macro's frame.
    pub(crate) fn run_deferred_body(&mut self, span: Span, body: &str, sink: &mut dyn Sink) -> EvalResult<()> {
        let dirs = self.directives_of(body, span)?;
        self.run_resolved(body, &dirs, span, sink)
    }

    /// `#while` or `#for` whose body is read at each iteration.
    fn run_deferred_loop(&mut self, text: &str, dirs: &[Directive], span: Span, sink: &mut dyn Sink) -> EvalResult<()> {
        let end = matching_end(dirs, 0);
        let (body_start, body_end) = (dirs[0].end, dirs[end].start);
        let body_span = Span::new(span.file, span.start as usize + body_start, span.start as usize + body_end);
        let body = &text[body_start..body_end];
        let body_dirs = self.directives_of(body, body_span)?;
        let head = &dirs[0].head;
        let mut iteration = |ev: &mut Evaluator<'_>| -> EvalResult<()> {
            ev.count_iteration(span)?;
            ev.run_resolved(body, &body_dirs, body_span, sink)
        };
        match head {
            Head::While(cond) => {
                while truthy(self.eval_float(cond)?) {
                    match iteration(self) {
                        Err(Stop::Break(_)) => return Ok(()),
                        other => other?,
                    }
                }
                Ok(())
            }
            Head::For { var, start, end, step } => {
                let (from, to) = (self.eval_float(start)?, self.eval_float(end)?);
                let step = match step {
                    Some(s) => self.eval_float(s)?,
                    None => 1.0,
                };
                if step == 0.0 || !(from.is_finite() && to.is_finite() && step.is_finite()) {
                    return Err(Diagnostic::error("rayscene::eval", "this `#for` cannot run", span)
                        .with_label("its start, end or step is not a usable number")
                        .into());
                }
                let mut i = from;
                while if step > 0.0 { i <= to + 1e-10 } else { i >= to - 1e-10 } {
                    self.scopes.local(var.sym, Value::Float(i));
                    match iteration(self) {
                        Err(Stop::Break(_)) => return Ok(()),
                        other => other?,
                    }
                    i = match self.scopes.get(var.sym) {
                        Some(Value::Float(v)) => *v + step,
                        _ => return error("the `#for` variable must stay a float", var.span, "changed by the loop"),
                    };
                }
                Ok(())
            }
            _ => unreachable!("checked by the caller"),
        }
    }
}

/// The index of the `#end` that closes `dirs[at]`.
fn matching_end(dirs: &[Directive], at: usize) -> usize {
    let mut depth = 0usize;
    for (j, d) in dirs.iter().enumerate().skip(at + 1) {
        match &d.head {
            h if h.opens() => depth += 1,
            Head::End if depth == 0 => return j,
            Head::End => depth -= 1,
            _ => {}
        }
    }
    dirs.len() - 1
}

/// The branch heads of the conditional starting at `dirs[at]` (its `#if` first) and the
/// index of its `#end`; `None` if nothing closes it.
fn extent(dirs: &[Directive], at: usize) -> Option<(Vec<usize>, usize)> {
    let mut branches = vec![at];
    let mut depth = 0usize;
    for (j, d) in dirs.iter().enumerate().skip(at + 1) {
        match &d.head {
            h if h.opens() => depth += 1,
            Head::End if depth == 0 => return Some((branches, j)),
            Head::End => depth -= 1,
            Head::Elseif(_) | Head::Else if depth == 0 => branches.push(j),
            _ => {}
        }
    }
    None
}

/// Whether the conditional at `dirs[at]` can stay in the text: each of its branches
/// reads as `how` says, and every conditional inside it can be read as a loose region.
fn can_stay(text: &str, dirs: &[Directive], at: usize, how: Reading) -> bool {
    let Some((_, end)) = extent(dirs, at) else { return false };
    each_branch(text, dirs, at, how)
        && (at + 1..end).all(|i| {
            !matches!(dirs[i].head, Head::If(_) | Head::Ifdef { .. }) || each_branch(text, dirs, i, Reading::Loose)
        })
}

/// What a branch's text must do with braces, parentheses and brackets.
#[derive(Clone, Copy, PartialEq)]
enum Reading {
    /// Close all it opens, and nothing opened before it.
    Whole,
    /// As `Whole`, except that it may leave braces open: the block it opens is closed
    /// after the conditional, which the parser reads as a loose region of its own. A
    /// branch that leaves a parenthesis open, or closes what it did not open, can only
    /// be read once its conditional is decided.
    Loose,
}

/// Whether every branch of the conditional at `dirs[at]` reads as `how` says.
fn each_branch(text: &str, dirs: &[Directive], at: usize, how: Reading) -> bool {
    let Some((branches, end)) = extent(dirs, at) else { return false };
    branches.iter().enumerate().all(|(k, &b)| {
        let next = branches.get(k + 1).copied().unwrap_or(end);
        match bracket_depths(&text.as_bytes()[dirs[b].end..dirs[next].start]) {
            Some([braces, parens, brackets]) => parens == 0 && brackets == 0 && (braces == 0 || how == Reading::Loose),
            None => false,
        }
    })
}

/// The braces, parentheses and brackets `src` leaves open, skipping strings and
/// comments; `None` if it closes one opened before it.
fn bracket_depths(src: &[u8]) -> Option<[i64; 3]> {
    let mut depth = [0i64; 3];
    let mut i = 0;
    while i < src.len() {
        match src[i] {
            b'"' => {
                i += 1;
                while i < src.len() && src[i] != b'"' {
                    i += if src[i] == b'\\' { 2 } else { 1 };
                }
            }
            b'/' if src.get(i + 1) == Some(&b'/') => {
                while i < src.len() && src[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if src.get(i + 1) == Some(&b'*') => {
                i += 2;
                while i + 1 < src.len() && !(src[i] == b'*' && src[i + 1] == b'/') {
                    i += 1;
                }
                i += 1;
            }
            c => {
                if let Some(k) = b"{([".iter().position(|&o| o == c) {
                    depth[k] += 1;
                } else if let Some(k) = b"})]".iter().position(|&o| o == c) {
                    depth[k] -= 1;
                    if depth[k] < 0 {
                        return None;
                    }
                }
            }
        }
        i += 1;
    }
    Some(depth)
}
