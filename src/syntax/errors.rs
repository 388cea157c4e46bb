//! Turns pest's "expected one of these rules" into a sentence a scene author can act on.
//!
//! Every grammar rule has a phrase ([`rule_phrase`]; the match is exhaustive, so a new
//! rule cannot be forgotten). The diagnostic names what was expected and what was
//! found, and adds a hint for the common slips: a keyword used as a name, a misspelt
//! keyword, a missing comma or brace.

use pest::error::{ErrorVariant, InputLocation};

use super::Rule;
use super::keywords;
use crate::diag::{Diagnostic, FileId, Span, did_you_mean, shown_name};

/// Builds the diagnostic for a pest failure in `text` (the suffix of the file starting
/// at `offset`).
pub(super) fn parse_error(err: &pest::error::Error<Rule>, full_text: &str, offset: usize, file: FileId) -> Diagnostic {
    let pos = offset
        + match err.location {
            InputLocation::Pos(p) => p,
            InputLocation::Span((s, _)) => s,
        };
    if is_work_exceeded(err) {
        return too_large_to_read(full_text, offset, file);
    }
    let found = Found::at(full_text, pos);
    let span = Span::new(file, pos, pos + found.len);
    if let Some(d) = unparenthesised_condition(full_text, pos, span, &found) {
        return d;
    }
    let expected = match &err.variant {
        ErrorVariant::ParsingError { positives, .. } => phrases(positives),
        ErrorVariant::CustomError { message } => vec![message.clone()],
    };
    let expected_text = join_alternatives(&expected);
    let mut d =
        Diagnostic::error("rayscene::syntax", format!("expected {expected_text}, found {}", found.describe), span)
            .with_label(format!("expected {expected_text}"));
    let doubled_comma = found.text == "," && full_text[..pos].trim_end().ends_with(',');
    let help = if doubled_comma {
        Some("two commas in a row: remove one, or put the missing value between them".into())
    } else {
        hint(err, &found)
    };
    if let Some(help) = help {
        d = d.with_help(help);
    }
    d
}

/// `#if J > 1`: POV-Ray's conditions are parenthesised, and the condition ends at the
/// `)`; the help puts the rest of the line in parentheses.
fn unparenthesised_condition(full_text: &str, pos: usize, span: Span, found: &Found<'_>) -> Option<Diagnostic> {
    let before = full_text[..pos].trim_end();
    let directive = ["#if", "#elseif", "#while"].into_iter().find(|d| {
        before.ends_with(d) && !before[..before.len() - d.len()].ends_with(|c: char| c.is_ascii_alphanumeric())
    })?;
    if found.text == "(" {
        return None;
    }
    let line = full_text[pos..].lines().next().unwrap_or("").trim_end();
    let example = if line.is_empty() { format!("{directive} (Condition)") } else { format!("{directive} ({line})") };
    Some(
        Diagnostic::error("rayscene::syntax", format!("expected `(`, found {}", found.describe), span)
            .with_label(format!("the condition of `{directive}` goes in parentheses"))
            .with_help(format!("write `{example}`; the condition ends at its `)`, as in POV-Ray")),
    )
}

/// Whether pest stopped because the item needed more work than `limit_parse_work`
/// allows, rather than at a mistake.
pub(super) fn is_work_exceeded(err: &pest::error::Error<Rule>) -> bool {
    matches!(&err.variant, ErrorVariant::CustomError { message } if message == super::PARSE_WORK_EXCEEDED)
}

/// The item at `offset` needs more memory to read than the budget allows; the
/// diagnostic points at its first word.
fn too_large_to_read(full_text: &str, offset: usize, file: FileId) -> Diagnostic {
    let found = Found::at(full_text, offset);
    Diagnostic::error(
        "rayscene::memory",
        "this item is too large to read within the memory budget",
        Span::new(file, offset, offset + found.len),
    )
    .with_label("reading this item would need more memory than `--max-memory` allows")
    .with_help("raise the budget with `--max-memory`, or split the item into smaller pieces, such as an array filled by a loop")
}

/// What stands at the error position, described for a message.
struct Found<'a> {
    text: &'a str,
    describe: String,
    len: usize,
}

impl<'a> Found<'a> {
    fn at(full: &'a str, pos: usize) -> Found<'a> {
        let rest = &full[pos.min(full.len())..];
        let Some(c) = rest.chars().next() else {
            return Found { text: "", describe: "the end of the file".into(), len: 0 };
        };
        if c.is_ascii_alphabetic() || c == '_' {
            let len = rest.find(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '_')).unwrap_or(rest.len());
            let w = &rest[..len];
            let kind = if keywords::all_keywords().contains(&w) { "keyword" } else { "name" };
            return Found { text: w, describe: format!("{kind} `{}`", shown_name(w)), len };
        }
        if c.is_ascii_digit() {
            let len = rest.find(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '.')).unwrap_or(rest.len());
            return Found { text: &rest[..len], describe: format!("number `{}`", shown_name(&rest[..len])), len };
        }
        if c == '#' {
            let len =
                1 + rest[1..].find(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '_')).unwrap_or(rest.len() - 1);
            return Found { text: &rest[..len], describe: format!("`{}`", shown_name(&rest[..len])), len };
        }
        let len = c.len_utf8();
        Found { text: &rest[..len], describe: format!("`{}`", &rest[..len]), len }
    }
}

fn phrases(rules: &[Rule]) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    // `deprecated` before a declared name is rare enough not to be worth mentioning
    // where a name is expected.
    let quiet = |r: &Rule| matches!(r, Rule::kw_deprecated | Rule::deprecation) && rules.contains(&Rule::ident);
    for r in rules.iter().filter(|r| !quiet(r)) {
        let p = rule_phrase(*r).to_string();
        if !out.contains(&p) {
            out.push(p);
        }
    }
    if out.is_empty() {
        out.push("something else".into());
    }
    out
}

fn join_alternatives(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

fn hint(err: &pest::error::Error<Rule>, found: &Found<'_>) -> Option<String> {
    let ErrorVariant::ParsingError { positives, .. } = &err.variant else { return None };
    let wants_name = positives.contains(&Rule::ident);
    let all = keywords::all_keywords();
    if wants_name && all.contains(&found.text) {
        return Some(format!("`{}` is a reserved keyword and cannot be used as a name; pick another", found.text));
    }
    if found.text == ";" {
        return Some("`;` only ends a `#declare`, `#local` or `#version`".into());
    }
    let is_word = found.text.starts_with(|c: char| c.is_ascii_alphabetic()) && !all.contains(&found.text);
    is_word.then(|| did_you_mean(found.text, all.iter().copied())).flatten().map(|s| format!("did you mean `{s}`?"))
}

/// The human phrase for a rule, as in "expected a vector `<x, y, z>`".
pub(super) fn rule_phrase(rule: Rule) -> &'static str {
    match rule {
        Rule::EOI => "the end of the file",
        Rule::WHITESPACE | Rule::lone_hash | Rule::COMMENT | Rule::block_rest | Rule::block_comment => "a comment",
        Rule::ident_start | Rule::ident_char | Rule::ident => "a name",
        Rule::word | Rule::keyword | Rule::keyword_text | Rule::block_kw => "a keyword",
        Rule::number | Rule::number_core | Rule::exponent | Rule::bad_number => "a number",
        Rule::string | Rule::string_inner | Rule::unterminated_string => "a string",
        Rule::full_expr | Rule::sum_expr | Rule::operand | Rule::primary | Rule::paren_expr | Rule::map_key => {
            "a value"
        }
        Rule::ternary_tail => "`?`",
        Rule::infix_op | Rule::arith_op => "an operator",
        Rule::prefix_op => "`-`",
        Rule::member | Rule::member_name => "a component such as `.x` or `.red`",
        Rule::index => "an index `[i]`",
        Rule::vector_lit => "a vector `<x, y, z>`",
        Rule::colour_expr | Rule::colour_kw => "a colour",
        Rule::colour_component | Rule::channel_kw => "a colour channel (`red`, `green`, `blue`, `filter`, `transmit`)",
        Rule::colour_ctor | Rule::colour_model => "`rgb`",
        Rule::func_call | Rule::func_name => "a function call",
        Rule::function_expr | Rule::kw_function => "`function`",
        Rule::function_size => "a height field resolution",
        Rule::function_params => "parameter names",
        Rule::function_body => "a function body",
        Rule::array_lit | Rule::kw_array => "`array`",
        Rule::array_dim => "an array size `[n]`",
        Rule::array_init | Rule::array_elem => "array elements",
        Rule::macro_call | Rule::call_args | Rule::macro_arg => "a macro call",
        Rule::constant => "a constant",
        Rule::scene | Rule::item => "an object, modifier or directive",
        Rule::value_item | Rule::value_start => "a value",
        Rule::block => "a block",
        Rule::number_list
        | Rule::list_kw
        | Rule::list_body
        | Rule::list_sep
        | Rule::list_elem
        | Rule::list_vec
        | Rule::list_num
        | Rule::list_ws => "a list of numbers",
        Rule::setting | Rule::setting_arg => "a keyword",
        Rule::pwr_setting => "`pwr(X, Y)`",
        Rule::map_entry => "a map entry `[value ...]`",
        Rule::albedo => "`albedo`",
        Rule::unknown_block | Rule::block_soup => "a block",
        Rule::directive | Rule::unknown_directive | Rule::hash | Rule::directive_word => "a directive",
        Rule::declare | Rule::kw_declare => "`#declare`",
        Rule::kw_local => "`#local`",
        Rule::deprecation | Rule::kw_deprecated | Rule::deprecation_once => "`deprecated`",
        Rule::rvalue | Rule::value_branch => "a value or a block",
        Rule::value_if | Rule::value_ifdef => "a conditional value",
        Rule::value_elseif => "`#elseif`",
        Rule::value_else => "`#else`",
        Rule::value_include => "`#include`",
        Rule::semicolon | Rule::value_end => "`;`",
        Rule::undef | Rule::kw_undef => "`#undef`",
        Rule::version | Rule::kw_version => "`#version`",
        Rule::include | Rule::kw_include => "`#include`",
        Rule::message | Rule::kw_debug | Rule::kw_warning | Rule::kw_error | Rule::kw_render | Rule::kw_statistics => {
            "a message directive"
        }
        Rule::default_dir | Rule::kw_default => "`#default`",
        Rule::fopen_dir | Rule::kw_fopen => "`#fopen`",
        Rule::fclose_dir | Rule::kw_fclose => "`#fclose`",
        Rule::read_dir | Rule::kw_read | Rule::read_target => "`#read`",
        Rule::write_dir | Rule::kw_write | Rule::write_item => "`#write`",
        Rule::word_type => "a binary word type such as `uint8`",
        Rule::if_dir | Rule::kw_if => "`#if`",
        Rule::condition => "a condition",
        Rule::elseif_clause | Rule::kw_elseif => "`#elseif`",
        Rule::else_clause | Rule::kw_else => "`#else`",
        Rule::kw_end => "`#end`",
        Rule::ifdef_dir | Rule::kw_ifdef | Rule::kw_ifndef => "`#ifdef`",
        Rule::while_dir | Rule::kw_while => "`#while`",
        Rule::for_dir | Rule::kw_for => "`#for`",
        Rule::for_start => "the loop's start value",
        Rule::for_end => "the loop's end value",
        Rule::for_step => "the loop's step",
        Rule::switch_dir | Rule::kw_switch => "`#switch`",
        Rule::switch_clause | Rule::case_head | Rule::kw_case => "`#case`",
        Rule::range_head | Rule::kw_range => "`#range`",
        Rule::break_dir | Rule::kw_break => "`#break`",
        Rule::macro_dir | Rule::kw_macro => "`#macro`",
        Rule::macro_params => "parameter names",
        Rule::scene_step => "an object, modifier or directive",
        Rule::if_head | Rule::elseif_head | Rule::ifdef_head | Rule::while_head => "a condition",
        Rule::macro_head => "`#macro`",
        Rule::for_head => "`#for`",
    }
}
