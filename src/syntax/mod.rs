//! Stage 1: scene text to a spanned AST.
//!
//! A structural scan ([`balance`]) runs first and reports unbalanced braces and
//! directives where they start. The pest grammar (grammar/*.pest) then parses one
//! top-level item at a time ([`ItemReader`]); after a syntax error it resumes at the
//! next top-level item, so a run reports several independent mistakes.

pub mod ast;
mod balance;
mod errors;
pub mod intern;
pub mod keywords;
mod lower;
pub mod printer;

use pest::Parser as _;

pub use balance::MAX_NESTING;
pub use lower::{unescape, unsupported};

use crate::diag::{Diagnostic, FileId};
use ast::{Ast, Item};
use intern::Interner;

#[derive(pest_derive::Parser)]
#[grammar = "../grammar/lexical.pest"]
#[grammar = "../grammar/expr.pest"]
#[grammar = "../grammar/scene.pest"]
struct SceneParser;

/// At most this many syntax errors are reported for one file.
const MAX_ERRORS: usize = 10;

/// Parses one file. On failure returns every error found (at least one).
pub fn parse(text: &str, file: FileId, interner: &mut Interner) -> Result<Ast, Vec<Diagnostic>> {
    let mut reader = ItemReader::new(text, file)?;
    let mut items = Vec::new();
    while let Some(item) = reader.next_item(interner) {
        items.push(item);
    }
    reader.finish().map(|()| Ast { items })
}

/// Reads a file's top-level items one at a time, so that a caller can evaluate each one
/// and drop it before the next is parsed: a large flat scene never holds its whole tree.
///
/// After a syntax error the reader resumes at the next top-level item, so a run
/// reports several independent mistakes; [`ItemReader::has_errors`] tells a caller
/// that what it has read no longer forms a valid scene.
pub struct ItemReader<'t> {
    text: &'t str,
    file: FileId,
    structure: balance::Structure,
    /// Where the next item is parsed from; past the end when the reader is done.
    pos: usize,
    errors: Vec<Diagnostic>,
}

impl<'t> ItemReader<'t> {
    /// Runs the structural scan, which reports unbalanced braces and directives.
    pub fn new(text: &'t str, file: FileId) -> Result<ItemReader<'t>, Vec<Diagnostic>> {
        let structure = balance::check(text, file)?;
        Ok(ItemReader { text, file, structure, pos: 0, errors: Vec::new() })
    }

    /// The next top-level item, or `None` at the end of the file (or after too many
    /// errors). Items that fail to parse or lower are recorded as errors and skipped.
    pub fn next_item(&mut self, interner: &mut Interner) -> Option<Item> {
        while self.pos <= self.text.len() && self.errors.len() < MAX_ERRORS {
            let pos = self.pos;
            match SceneParser::parse(Rule::scene_step, &self.text[pos..]) {
                Ok(mut pairs) => {
                    let step = pairs.next().expect("scene_step matched");
                    let Some(pair) = step.into_inner().find(|p| p.as_rule() != Rule::EOI) else { break };
                    self.pos = pos + pair.as_span().end();
                    let mut lowerer =
                        lower::Lowerer { file: self.file, offset: pos, interner, errors: &mut self.errors, depth: 0 };
                    if let Some(item) = lowerer.item(pair) {
                        return Some(item);
                    }
                }
                Err(err) => {
                    let diag = errors::parse_error(&err, self.text, pos, self.file);
                    let at = diag.span.map_or(pos, |s| s.start as usize);
                    self.errors.push(diag);
                    match self.structure.resume_after(at) {
                        Some(next) => self.pos = next,
                        None => break,
                    }
                }
            }
        }
        self.pos = self.text.len() + 1;
        None
    }

    /// Whether a syntax error has been found so far.
    pub fn has_errors(&self) -> bool {
        !self.errors.is_empty()
    }

    /// The syntax errors, if any.
    pub fn finish(self) -> Result<(), Vec<Diagnostic>> {
        if self.errors.is_empty() { Ok(()) } else { Err(self.errors) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fully matches `rule` against `text`.
    fn matches(rule: Rule, text: &str) -> bool {
        SceneParser::parse(rule, text).is_ok_and(|mut p| p.next().is_some_and(|p| p.as_str() == text))
    }

    /// The grammar's keyword table and `keywords::all_keywords` must agree, or a name
    /// could spell a keyword, or a keyword be taken for a name.
    #[test]
    fn grammar_keywords_match_the_enums() {
        let all = keywords::all_keywords();
        for k in &all {
            assert!(matches(Rule::keyword, k), "the grammar does not know `{k}`");
            assert!(!matches(Rule::ident, k), "`{k}` is accepted as a name");
            assert!(matches(Rule::ident, &format!("{k}x")), "`{k}x` is refused as a name");
        }
        // Nothing else is a keyword: no prefix or extension of one.
        for k in &all {
            for end in 1..k.len() {
                let prefix = &k[..end];
                assert!(all.contains(&prefix) || !matches(Rule::keyword, prefix), "`{prefix}` is a keyword");
            }
            for tail in ["s", "_", "2", "a"] {
                let longer = format!("{k}{tail}");
                assert!(all.contains(&longer.as_str()) || !matches(Rule::keyword, &longer), "`{longer}` is a keyword");
            }
        }
    }
}
