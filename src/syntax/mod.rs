//! Stage 1: scene text to a spanned AST.
//!
//! A structural scan ([`balance`]) runs first and reports unbalanced braces and
//! directives where they start. The pest grammar (grammar/*.pest) then parses one
//! top-level item at a time ([`read_items`]), on several threads for a large file;
//! after a syntax error it resumes at the next top-level item, so a run reports several
//! independent mistakes.

pub mod ast;
mod balance;
pub mod deferred;
mod errors;
mod fast;
pub mod intern;
pub mod keywords;
mod lower;
pub use lower::read_number_list;
mod lower_directive;
pub(crate) mod lower_expr;
pub mod printer;
mod reader;
mod remap;

pub use balance::MAX_NESTING;
pub use lower::{is_unsupported, unsupported};
pub use lower_expr::unescape;
pub use reader::{Items, ReadPlan, read_fragment, read_items};

use crate::diag::{Diagnostic, FileId};
use ast::Ast;
use intern::Interner;

#[derive(pest_derive::Parser)]
#[grammar = "../grammar/lexical.pest"]
#[grammar = "../grammar/expr.pest"]
#[grammar = "../grammar/scene.pest"]
struct SceneParser;

/// Stack for a thread that parses: pest recurses once per level of nesting, and some
/// nesting (`rgb rgb rgb ...`) has no brackets for the structural scan to bound.
pub const PARSE_STACK: usize = 1 << 30;

/// Most bytes the parser holds per unit of its work while it reads one top-level item
/// (its token queue, then the item's tree). Measured on the worst case found, a long
/// `1+1+...` chain: 143 million units and 696 MB for 2 million terms, 4.9 bytes each;
/// a mesh2 or an array needs half of that or less.
pub const PARSE_BYTES_PER_STEP: u64 = 8;

/// Bounds the parser's work on one top-level item by the memory budget, so that an
/// item too large to hold is refused with an error at its start instead of exhausting
/// memory. The bound is process-wide: the command line sets it once, before it reads.
pub fn limit_parse_work(memory_budget: u64) {
    let steps = usize::try_from(memory_budget / PARSE_BYTES_PER_STEP).unwrap_or(usize::MAX);
    pest::set_call_limit(std::num::NonZeroUsize::new(steps.max(1 << 20)));
}

/// What pest reports when [`limit_parse_work`]'s bound stops a parse.
const PARSE_WORK_EXCEEDED: &str = "call limit reached";

/// Reading a file stops after this many syntax errors.
const MAX_ERRORS: usize = crate::diag::MAX_COUNTED_ERRORS;

/// Parses one file. On failure returns every error found (at least one).
pub fn parse(text: &str, file: FileId, interner: &mut Interner, plan: ReadPlan) -> Result<Ast, Vec<Diagnostic>> {
    let (ast, errors) = read_items(text, file, plan, |reader| {
        let mut items = Vec::new();
        while let Some(item) = reader.next_item(interner) {
            items.push(item);
        }
        Ast { items }
    })?;
    if errors.is_empty() { Ok(ast) } else { Err(errors) }
}

#[cfg(test)]
mod tests {
    use pest::Parser as _;

    use super::*;

    /// Fully matches `rule` against `text`.
    fn matches(rule: Rule, text: &str) -> bool {
        SceneParser::parse(rule, text).is_ok_and(|mut p| p.next().is_some_and(|p| p.as_str() == text))
    }

    /// The `keyword_text` rule for grammar/lexical.pest, generated from the table:
    /// alternatives grouped by first letter, longest first within a group.
    fn keyword_rule_text() -> String {
        let mut groups: std::collections::BTreeMap<char, Vec<&str>> = Default::default();
        for k in keywords::all_keywords() {
            groups.entry(k.chars().next().unwrap_or('_')).or_default().push(&k[1..]);
        }
        let lines: Vec<String> = groups
            .into_iter()
            .map(|(c, mut rest)| {
                rest.sort_by(|a, b| b.len().cmp(&a.len()).then(a.cmp(b)));
                let alts: Vec<String> = rest.iter().map(|r| format!("\"{r}\"")).collect();
                format!("\"{c}\" ~ ({})", alts.join(" | "))
            })
            .collect();
        format!("keyword_text = _{{\n      {}\n}}", lines.join("\n    | "))
    }

    /// The grammar's keyword table and `keywords::all_keywords` must agree, or a name
    /// could spell a keyword, or a keyword be taken for a name.
    #[test]
    fn grammar_keywords_match_the_enums() {
        let all = keywords::all_keywords();
        let fix = || format!("replace the rule in grammar/lexical.pest with:\n{}", keyword_rule_text());
        for k in &all {
            assert!(matches(Rule::keyword, k), "the grammar does not know `{k}`; {}", fix());
            assert!(!matches(Rule::ident, k), "`{k}` is accepted as a name");
            assert!(matches(Rule::ident, &format!("{k}x")), "`{k}x` is refused as a name");
        }
        // Nothing else is a keyword: no prefix or extension of one.
        for k in &all {
            for end in 1..k.len() {
                let prefix = &k[..end];
                assert!(all.contains(&prefix) || !matches(Rule::keyword, prefix), "`{prefix}` is a keyword; {}", fix());
            }
            for tail in ["s", "_", "2", "a"] {
                let longer = format!("{k}{tail}");
                assert!(all.contains(&longer.as_str()) || !matches(Rule::keyword, &longer), "`{longer}` is a keyword");
            }
        }
    }

    /// Each expression word list of grammar/expr.pest names exactly its enum's words.
    #[test]
    fn expression_word_rules_match_the_enums() {
        use keywords::{Builtin, Channel, ColourModel, Constant, Kw, Member};
        let check = |rule: Rule, words: Vec<&str>, what: &str| {
            for w in &words {
                assert!(matches(rule, w), "{what}: the grammar does not know `{w}`");
            }
            for k in keywords::all_keywords() {
                assert!(words.contains(&k) || !matches(rule, k), "{what}: `{k}` is in the grammar, not in the enum");
            }
        };
        check(Rule::func_name, Builtin::ALL.iter().map(|b| b.text()).collect(), "func_name");
        check(Rule::constant, Constant::ALL.iter().map(|c| c.text()).collect(), "constant");
        check(Rule::colour_model, ColourModel::ALL.iter().map(|c| c.text()).collect(), "colour_model");
        check(Rule::channel_kw, Channel::ALL.iter().map(|c| c.text()).collect(), "channel_kw");
        for m in Member::ALL {
            assert!(matches(Rule::member, &format!(".{}", m.text())), "member `{}`", m.text());
        }
        // Every directive word of the table has its `#word` rule, and no other `#word`
        // is taken for a known directive.
        for w in keywords::directives() {
            assert!(!matches(Rule::unknown_directive, &format!("#{w}")), "`#{w}` is not a known directive");
        }
        for k in Kw::ALL.iter().filter(|k| !k.info().directive) {
            let text = format!("#{}", k.text());
            assert!(matches(Rule::unknown_directive, &text), "`{text}` is taken for a directive");
        }
    }
}
