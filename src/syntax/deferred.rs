//! The directives of a text kept for later (see [`super::balance::Structure::loose_regions`]):
//! where each one is, and its head read as an AST (`#if (A)`, `#macro M(X)`,
//! `#for (I, 0, 9)`), so that the evaluator can pick the branches of conditionals and
//! run loops and macros over text whose blocks only balance once that is done.

use pest::Parser as _;

use super::ast::{Expr, Ident};
use super::balance::block_comment_end;
use super::intern::Interner;
use super::lower::{Lowerer, first};
use super::{Rule, SceneParser, errors};
use crate::diag::{Diagnostic, FileId};

/// A directive's head.
#[derive(Debug)]
pub enum Head {
    If(Expr),
    Elseif(Expr),
    Ifdef {
        negated: bool,
        name: Ident,
        indices: Vec<Expr>,
    },
    Else,
    End,
    Macro {
        name: Ident,
        params: Vec<Ident>,
    },
    For {
        var: Ident,
        start: Expr,
        end: Expr,
        step: Option<Expr>,
    },
    While(Expr),
    /// `#switch`, which needs an `#end` like the others.
    Switch,
    /// Any other directive: it neither opens nor closes anything.
    Other,
}

impl Head {
    /// Whether the directive opens a block that `#end` closes.
    pub fn opens(&self) -> bool {
        matches!(
            self,
            Head::If(_) | Head::Ifdef { .. } | Head::Macro { .. } | Head::For { .. } | Head::While(_) | Head::Switch
        )
    }
}

/// One directive of the text: where it starts and ends (relative to the text), and its
/// head.
#[derive(Debug)]
pub struct Directive {
    pub start: usize,
    pub end: usize,
    pub head: Head,
}

/// Every directive in `text` (a fragment at byte `base` of `file`), in order; strings
/// and comments are skipped.
pub fn directives(text: &str, file: FileId, base: usize, names: &mut Interner) -> Result<Vec<Directive>, Diagnostic> {
    let src = text.as_bytes();
    let mut out = Vec::new();
    let mut pos = 0;
    while pos < src.len() {
        match src[pos] {
            b'/' if src.get(pos + 1) == Some(&b'/') => {
                while pos < src.len() && src[pos] != b'\n' && src[pos] != b'\r' {
                    pos += 1;
                }
            }
            b'/' if src.get(pos + 1) == Some(&b'*') => pos = block_comment_end(src, pos).unwrap_or(src.len()),
            b'"' => pos = string_end(src, pos),
            b'#' => {
                let d = directive_at(text, pos, file, base, names)?;
                pos = d.end.max(pos + 1);
                out.push(d);
            }
            _ => pos += 1,
        }
    }
    Ok(out)
}

fn string_end(src: &[u8], start: usize) -> usize {
    let mut p = start + 1;
    while p < src.len() {
        match src[p] {
            b'\\' => p += 2,
            b'"' => return p + 1,
            _ => p += 1,
        }
    }
    src.len()
}

fn directive_at(
    text: &str,
    pos: usize,
    file: FileId,
    base: usize,
    names: &mut Interner,
) -> Result<Directive, Diagnostic> {
    let rest = &text[pos + 1..];
    let word_start = rest.len() - rest.trim_start_matches([' ', '\t']).len();
    let word: String = rest[word_start..].chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
    let plain_end = pos + 1 + word_start + word.len();
    let rule = match word.as_str() {
        "if" => Rule::if_head,
        "elseif" => Rule::elseif_head,
        "ifdef" | "ifndef" => Rule::ifdef_head,
        "macro" => Rule::macro_head,
        "for" => Rule::for_head,
        "while" => Rule::while_head,
        other => {
            let head = match other {
                "else" => Head::Else,
                "end" => Head::End,
                "switch" => Head::Switch,
                _ => Head::Other,
            };
            return Ok(Directive { start: pos, end: plain_end, head });
        }
    };
    let pair = match SceneParser::parse(rule, &text[pos..]) {
        Ok(mut pairs) => pairs.next().expect("a head rule matched"),
        Err(err) => {
            let mut d = errors::parse_error(&err, text, pos, file);
            if let Some(s) = &mut d.span {
                s.start += base as u32;
                s.end += base as u32;
            }
            return Err(d);
        }
    };
    let end = pos + pair.as_span().end();
    let mut errors = Vec::new();
    let mut l = Lowerer { file, offset: base + pos, interner: names, errors: &mut errors, depth: 0 };
    let head = lower_head(&mut l, rule, pair);
    if let Some(e) = errors.into_iter().next() {
        return Err(e);
    }
    Ok(Directive { start: pos, end, head })
}

fn lower_head(l: &mut Lowerer<'_>, rule: Rule, pair: pest::iterators::Pair<'_, Rule>) -> Head {
    let mut inner = pair.into_inner();
    let kw = inner.next().expect("a head starts with its keyword");
    match rule {
        Rule::if_head => Head::If(l.expr(first(inner.next().expect("if: condition").into_inner()))),
        Rule::elseif_head => Head::Elseif(l.expr(first(inner.next().expect("elseif: condition").into_inner()))),
        Rule::ifdef_head => {
            let negated = kw.as_rule() == Rule::kw_ifndef;
            let name = l.ident(inner.next().expect("ifdef: name"));
            let indices = inner.map(|p| l.expr(first(p.into_inner()))).collect();
            Head::Ifdef { negated, name, indices }
        }
        Rule::macro_head => {
            let name = l.ident(inner.next().expect("macro: name"));
            let params = inner.flat_map(|p| p.into_inner()).map(|i| l.ident(i)).collect();
            Head::Macro { name, params }
        }
        Rule::for_head => {
            let var = l.ident(inner.next().expect("for: variable"));
            let start = l.expr(first(inner.next().expect("for: start").into_inner()));
            let end = l.expr(first(inner.next().expect("for: end").into_inner()));
            let step = inner.next().map(|p| l.expr(first(p.into_inner())));
            Head::For { var, start, end, step }
        }
        _ => Head::While(l.expr(first(inner.next().expect("while: condition").into_inner()))),
    }
}
