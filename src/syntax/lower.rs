//! Lowering: pest pairs to the spanned AST, one function per grammar rule. Items and
//! blocks are here; directives are in `lower_directive`, expressions in `lower_expr`.
//!
//! The grammar guarantees the shape of every pair, so the `expect` calls here document
//! grammar invariants rather than handle user input. Mistakes the grammar deliberately
//! matches (`1.2.3`, `sphear { }`, `phnog 1`, `#fopen`) become diagnostics here, and so
//! do keywords used as what the keyword table says they are not (`phong { }`).
//!
//! Settings get the number of values the keyword table allows: the grammar reads the
//! values after a keyword greedily, so the extra ones are handed on as items of their
//! own (`cubic_spline 0, <1, 2>` is a setting without values, then two values), and a
//! keyword that takes values written without commas takes the ones that follow it
//! (`checker Red Blue`).

use std::sync::Arc;

use pest::iterators::{Pair, Pairs};

use super::Rule;
use super::ast::*;
use super::intern::Interner;
use super::keywords::{self, Kw, TransformOp};
use crate::diag::{Diagnostic, FileId, Span, did_you_mean};

pub(super) struct Lowerer<'a> {
    pub file: FileId,
    /// Added to pest's offsets: items are parsed one at a time from a suffix of the file.
    pub offset: usize,
    pub interner: &'a mut Interner,
    pub errors: &'a mut Vec<Diagnostic>,
    /// Nested `expr` calls, so that no input can build a tree deep enough to exhaust
    /// the stack of whatever walks it later.
    pub depth: usize,
}

impl Lowerer<'_> {
    /// The pair's span without the trailing blanks pest keeps after optional parts.
    pub(super) fn span(&self, pair: &Pair<'_, Rule>) -> Span {
        let s = pair.as_span();
        let trimmed = s.as_str().trim_end().len();
        Span::new(self.file, s.start() + self.offset, s.start() + trimmed + self.offset)
    }

    pub(super) fn ident(&mut self, pair: Pair<'_, Rule>) -> Ident {
        Ident { sym: self.interner.intern(pair.as_str()), span: self.span(&pair) }
    }

    /// Lowers the item pairs among `pairs`, skipping keyword and punctuation pairs, and
    /// gives each setting its values.
    pub(super) fn items<'i>(&mut self, pairs: impl Iterator<Item = Pair<'i, Rule>>) -> Vec<Item> {
        let mut items: Vec<Item> = Vec::new();
        for p in pairs {
            let Some(item) = self.item(p) else { continue };
            let item = match absorb(items.last_mut(), item) {
                None => continue,
                Some(item) => item,
            };
            self.push_item(&mut items, item);
        }
        items.shrink_to_fit();
        items
    }

    /// Appends `item`, splitting off the values a setting does not take.
    pub(super) fn push_item(&mut self, items: &mut Vec<Item>, mut item: Item) {
        let ItemKind::Setting(s) = &mut item.kind else {
            items.push(item);
            return;
        };
        let arity = s.kw.info().setting;
        let max = arity.map_or(0, |a| a.max) as usize;
        // A block is a value only of a setting that takes blocks, and only a block that
        // can be an entry (`checker pigment { }`); after any other setting (`open
        // pigment { }`), and a modifier block after any (`checker warp { }`), it is an
        // item of its own.
        let takes_blocks = arity.is_some_and(|a| a.blocks);
        let first_block = s.args.iter().position(|a| match &a.kind {
            ExprKind::Block(b) => !(takes_blocks && is_entry_block(b.kw)),
            _ => false,
        });
        let keep = first_block.map_or(max, |b| b.min(max));
        let extra: Vec<Expr> = if s.args.len() > keep { s.args.split_off(keep) } else { Vec::new() };
        item.span = s.args.last().map_or(s.keyword_span, |last| s.keyword_span.to(last.span));
        items.push(self.transform_or_setting(item));
        items.extend(extra.into_iter().map(value_as_item));
    }

    /// `translate v` and friends become transform items.
    fn transform_or_setting(&mut self, item: Item) -> Item {
        let ItemKind::Setting(s) = &item.kind else { return item };
        let Some(op) = TransformOp::from_text(s.kw.text()) else { return item };
        let ItemKind::Setting(s) = item.kind else { unreachable!("checked above") };
        let Some(arg) = s.args.into_iter().next() else {
            self.errors.push(
                Diagnostic::error("rayscene::syntax", format!("`{}` needs a value", op.text()), s.keyword_span)
                    .with_label("value missing after this")
                    .with_help(format!("write e.g. `{} <1, 0, 0>`", op.text())),
            );
            return Item {
                kind: ItemKind::Value(Expr { kind: ExprKind::Number(0.0), span: item.span }),
                span: item.span,
            };
        };
        Item { kind: ItemKind::Transform(op, arg), span: item.span }
    }

    /// Lowers one item; `None` for pairs that are not items, or items that were errors.
    pub fn item(&mut self, pair: Pair<'_, Rule>) -> Option<Item> {
        let span = self.span(&pair);
        let kind = match pair.as_rule() {
            Rule::declare => ItemKind::Declare(Box::new(self.declare(pair))),
            Rule::undef => ItemKind::Undef(self.ident(first(pair.into_inner().skip(1)))),
            Rule::version => ItemKind::Version(self.expr(first(pair.into_inner().skip(1)))),
            Rule::include => ItemKind::Include(self.expr(first(pair.into_inner().skip(1)))),
            Rule::message => self.message(pair),
            Rule::if_dir => ItemKind::If(Box::new(self.if_dir(pair))),
            Rule::ifdef_dir => ItemKind::IfDef(Box::new(self.ifdef_dir(pair))),
            Rule::while_dir => self.while_dir(pair),
            Rule::for_dir => ItemKind::For(Box::new(self.for_dir(pair))),
            Rule::switch_dir => ItemKind::Switch(Box::new(self.switch_dir(pair))),
            Rule::break_dir => ItemKind::Break,
            Rule::macro_dir => ItemKind::Macro(Arc::new(self.macro_dir(pair, span))),
            Rule::default_dir => ItemKind::Default(self.items(pair.into_inner())),
            Rule::fopen_dir => self.fopen(pair)?,
            Rule::fclose_dir => ItemKind::Fclose(self.ident(first(pair.into_inner().skip(1)))),
            Rule::read_dir => ItemKind::Read(Box::new(self.read_dir(pair))),
            Rule::write_dir => ItemKind::Write(Box::new(self.write_dir(pair))),
            Rule::map_entry => ItemKind::MapEntry(Box::new(self.map_entry(pair))),
            // POV-Ray still reads the old `default { }`, without the `#`, as `#default`.
            Rule::block if pair.as_str().starts_with("default") && block_keyword(&pair) == "default" => {
                ItemKind::Default(self.items(pair.into_inner().skip(1)))
            }
            Rule::block => ItemKind::Block(self.block(pair)?),
            Rule::number_list => ItemKind::NumberList(Box::new(self.number_list(pair))),
            Rule::setting => ItemKind::Setting(self.setting(pair)?),
            Rule::pwr_setting => ItemKind::Setting(self.pwr_setting(pair)),
            Rule::value_item => ItemKind::Value(self.expr(first(pair.into_inner()))),
            Rule::value_end => ItemKind::ValueEnd,
            Rule::unknown_block => return self.unknown_block(pair),
            Rule::unknown_directive => return self.unknown_directive(pair),
            _ => return None,
        };
        Some(Item { kind, span })
    }

    // ---------------------------------------------------------------------------------
    // Blocks, settings and map entries
    // ---------------------------------------------------------------------------------

    /// `keyword { items }`; `None` (and an error) when the keyword opens no block.
    pub(super) fn block(&mut self, pair: Pair<'_, Rule>) -> Option<Block> {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let kw_pair = inner.next().expect("block: keyword");
        let keyword = self.span(&kw_pair);
        let kw = Kw::from_text(kw_pair.as_str()).expect("block_kw text is a keyword");
        if !kw.opens_block() {
            self.errors.push(not_a_block(kw, keyword));
            return None;
        }
        let items = self.items(inner);
        Some(Block { kw, keyword, items, span })
    }

    /// A list the grammar matched as plain numbers: read here by hand.
    fn number_list(&mut self, pair: Pair<'_, Rule>) -> NumberList {
        let mut inner = pair.into_inner();
        let kw_pair = inner.next().expect("number_list: keyword");
        let keyword = self.span(&kw_pair);
        let kw = Kw::from_text(kw_pair.as_str()).expect("list_kw text is a keyword");
        let body = inner.next().expect("number_list: body");
        // The grammar matched the body, so the fast path's matcher of the same rule does
        // too, up to the `}` that follows it (the reader's tests hold the two to that); it
        // counts the entries on the way. The count only labels the list in tree dumps.
        let at = body.as_span();
        let matched = super::fast::list_body(&at.get_input().as_bytes()[at.start()..]);
        debug_assert!(matched.is_some(), "the grammar's list_body and the fast path's disagree");
        let len = matched.map_or(0, |(_, n)| n);
        NumberList { kw, keyword, body: self.span(&body), len }
    }

    fn setting(&mut self, pair: Pair<'_, Rule>) -> Option<Setting> {
        let mut inner = pair.into_inner();
        let kw_pair = inner.next().expect("setting: keyword");
        let keyword_span = self.span(&kw_pair);
        let kw = Kw::from_text(kw_pair.as_str()).expect("keyword text is a keyword");
        let info = kw.info();
        if info.setting.is_none() {
            self.errors.push(not_a_setting(kw, keyword_span));
            return None;
        }
        let mut albedo = false;
        let mut args = Vec::new();
        for p in inner {
            match p.as_rule() {
                Rule::albedo => albedo = true,
                _ => args.push(self.expr(p)),
            }
        }
        Some(Setting { kw, keyword_span, albedo, args })
    }

    /// `pwr(X, Y)`: the setting `pwr` with its two values.
    fn pwr_setting(&mut self, pair: Pair<'_, Rule>) -> Setting {
        let span = self.span(&pair);
        let keyword_span = Span { end: span.start + 3, ..span };
        let args = pair.into_inner().map(|p| self.expr(p)).collect();
        Setting { kw: Kw::Pwr, keyword_span, albedo: false, args }
    }

    fn map_entry(&mut self, pair: Pair<'_, Rule>) -> MapEntry {
        // Just inside the `[`, for a weight left out.
        let whole = self.span(&pair);
        let start = Span { start: whole.start + 1, end: whole.start + 1, ..whole };
        let mut inner = pair.into_inner().peekable();
        let key = match inner.peek() {
            Some(p) if p.as_rule() == Rule::map_key => {
                let key = inner.next().expect("peeked").into_inner().next().expect("map_key: expression");
                Some(self.expr(key))
            }
            _ => None,
        };
        let mut items = self.items(inner);
        // An entry without its value, as POV-Ray takes in an `average` map, weighs 1:
        // `[gradient x, 0.5]`, or one starting with what cannot be a weight,
        // `[function { ... } color_map { ... }]` or `[rgb 1]`.
        let weightless =
            |k: &Expr| matches!(k.kind, ExprKind::Function(_) | ExprKind::Colour(..) | ExprKind::ColourModel(..));
        let one = |at: Span| Expr { kind: ExprKind::Number(1.0), span: Span { end: at.start, ..at } };
        match key {
            Some(key) if weightless(&key) => {
                let span = key.span;
                items.insert(0, Item { kind: ItemKind::Value(key), span });
                MapEntry { key: one(span), items }
            }
            Some(key) => MapEntry { key, items },
            None => MapEntry { key: one(start), items },
        }
    }

    // ---------------------------------------------------------------------------------
    // Error catchers
    // ---------------------------------------------------------------------------------

    fn unknown_block(&mut self, pair: Pair<'_, Rule>) -> Option<Item> {
        let word = first(pair.into_inner());
        let span = self.span(&word);
        let text = word.as_str();
        let d = Diagnostic::error("rayscene::unknown_keyword", format!("unknown block `{text}`"), span)
            .with_label("not a keyword");
        let blocks = Kw::ALL.iter().filter(|k| k.opens_block()).map(|k| k.text());
        let d = match did_you_mean(text, blocks) {
            Some(s) => d.with_help(format!("did you mean `{s}`?")),
            None => d.with_help(
                "objects are sphere, plane, box, cylinder, cone, torus, union, difference, and so on; \
                 a declared object is placed with `object { Name }`",
            ),
        };
        self.errors.push(d);
        None
    }

    fn unknown_directive(&mut self, pair: Pair<'_, Rule>) -> Option<Item> {
        let span = self.span(&pair);
        let text = pair.as_str().trim_start_matches('#').trim_start();
        let word = text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).next().unwrap_or(text);
        // The span covers `#word`, not the rest of the line the rule swallowed.
        let prefix = pair.as_str().len() - text.len();
        let span = Span { end: span.start + (prefix + word.len()) as u32, ..span };
        let d = Diagnostic::error("rayscene::unknown_directive", format!("unknown directive `#{word}`"), span)
            .with_label("not a directive");
        let d = match did_you_mean(word, keywords::directives()) {
            Some(s) => d.with_help(format!("did you mean `#{s}`?")),
            None => d,
        };
        self.errors.push(d);
        None
    }
}

/// Gives `item` to the setting before it when that setting takes values written after
/// it (`checker Red Blue`); returns the item if it stays an item of its own.
pub(super) fn absorb(prev: Option<&mut Item>, item: Item) -> Option<Item> {
    let Some(Item { kind: ItemKind::Setting(s), span }) = prev else { return Some(item) };
    let Some(arity) = s.kw.info().setting.filter(|a| a.absorbs) else { return Some(item) };
    if s.args.len() >= arity.max as usize {
        return Some(item);
    }
    let arg = match item.kind {
        ItemKind::Value(e) => e,
        ItemKind::Block(b) if arity.blocks && is_entry_block(b.kw) => {
            let span = b.span;
            Expr { kind: ExprKind::Block(Box::new(b)), span }
        }
        kind => return Some(Item { kind, ..item }),
    };
    *span = span.to(arg.span);
    s.args.push(arg);
    None
}

/// Whether a block of this kind can be an entry of a block pattern.
fn is_entry_block(kw: Kw) -> bool {
    matches!(kw, Kw::Pigment | Kw::Normal | Kw::Texture)
}

/// A value split off a setting, as an item of its own.
fn value_as_item(e: Expr) -> Item {
    let span = e.span;
    match e.kind {
        ExprKind::Block(b) => Item { kind: ItemKind::Block(*b), span },
        kind => Item { kind: ItemKind::Value(Expr { kind, span }), span },
    }
}

/// The keyword a block starts with.
fn block_keyword<'i>(pair: &Pair<'i, Rule>) -> &'i str {
    pair.clone().into_inner().next().map_or("", |k| k.as_str())
}

/// "`phong` does not open a block", saying what the word is instead.
fn not_a_block(kw: Kw, span: Span) -> Diagnostic {
    let text = kw.text();
    let info = kw.info();
    if info.unsupported {
        return unsupported(text, span);
    }
    let d = Diagnostic::error("rayscene::syntax", format!("`{text}` does not open a block"), span)
        .with_label("not followed by `{ ... }`");
    if info.directive {
        d.with_help(format!("`{text}` is a directive: write `#{text}`"))
    } else {
        d.with_help(format!("write `{text}` followed by its value, without braces"))
    }
}

/// The error for a keyword written without `{` that only opens blocks, or for an
/// expression word that is not followed by what it needs.
fn not_a_setting(kw: Kw, span: Span) -> Diagnostic {
    let text = kw.text();
    let info = kw.info();
    if info.unsupported {
        return unsupported(text, span);
    }
    if info.directive {
        return Diagnostic::error("rayscene::syntax", format!("`{text}` is a directive"), span)
            .with_label("`#` missing")
            .with_help(format!("write `#{text}`"));
    }
    if info.block.is_some() {
        return Diagnostic::error("rayscene::syntax", format!("`{text}` needs a body in braces"), span)
            .with_label("`{` expected after this")
            .with_help(format!("write `{text} {{ ... }}`"));
    }
    Diagnostic::error("rayscene::syntax", format!("`{text}` is not complete here"), span)
        .with_label("a value must follow")
        .with_help(format!("`{text}` starts a value; see docs/language.md for how it is written"))
}

/// The diagnostic for a POV-Ray word that rayscene deliberately does not implement.
pub fn unsupported(word: &str, span: Span) -> Diagnostic {
    Diagnostic::error("rayscene::unsupported", format!("`{word}` is not supported by rayscene"), span)
        .with_label("a POV-Ray feature outside rayscene's language")
        .with_help("the supported language is described in docs/language.md")
}

/// Whether `word` is a POV-Ray word that rayscene does not implement.
pub fn is_unsupported(word: &str) -> bool {
    Kw::from_text(word).is_some_and(|k| k.info().unsupported)
}

pub(super) fn first<'i>(mut pairs: impl Iterator<Item = Pair<'i, Rule>>) -> Pair<'i, Rule> {
    pairs.next().expect("grammar guarantees an inner pair")
}

pub(super) fn first_rule(pairs: &mut Pairs<'_, Rule>) -> Rule {
    pairs.next().expect("grammar guarantees a leading keyword").as_rule()
}

/// The entries of `list`, whose body is `text` (the file's text at `list.body`), read in
/// one pass.
pub fn read_number_list(list: &NumberList, text: &str) -> Vec<ListElem> {
    let base = list.body.start;
    let b = text.as_bytes();
    let mut out = Vec::with_capacity(list.len as usize);
    let mut i = 0;
    let skip = |i: &mut usize| {
        while *i < b.len() && matches!(b[*i], b' ' | b'\t' | b'\r' | b'\n' | b',') {
            *i += 1;
        }
    };
    let number = |i: &mut usize| -> f64 {
        let start = *i;
        while *i < b.len() && matches!(b[*i], b'0'..=b'9' | b'.' | b'e' | b'E' | b'+' | b'-') {
            *i += 1;
        }
        // The grammar matched the text as a number, which Rust reads the same way.
        text[start..*i].parse().unwrap_or(f64::NAN)
    };
    loop {
        skip(&mut i);
        if i >= b.len() {
            break;
        }
        let start = i;
        let mut e = ListElem { v: [0.0; 3], len: 0, start: 0, end: 0 };
        if b[i] == b'<' {
            i += 1;
            while e.len < 3 {
                skip(&mut i);
                if b[i] == b'>' {
                    break;
                }
                e.v[e.len as usize] = number(&mut i);
                e.len += 1;
            }
            skip(&mut i);
            i += 1; // The `>`.
        } else {
            e.v[0] = number(&mut i);
        }
        e.start = base + start as u32;
        e.end = base + i as u32;
        out.push(e);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::{ReadPlan, parse};

    /// The body of the one mesh2 in `text`.
    fn mesh2_items(text: &str) -> Vec<Item> {
        let mut names = Interner::default();
        let ast = parse(text, FileId(0), &mut names, ReadPlan::SEQUENTIAL).expect("parses");
        let mut items = ast.items;
        match items.pop().map(|i| i.kind) {
            Some(ItemKind::Block(b)) => b.items,
            other => panic!("not a block: {other:?}"),
        }
    }

    #[test]
    fn plain_number_lists_are_read_by_hand() {
        let text = "mesh2 { vertex_vectors { 2, <1, -2.5, 3e2> <.5,+4,5.> } uv_vectors { 1, <0.25, 1> } }";
        let items = mesh2_items(text);
        let ItemKind::NumberList(l) = &items[0].kind else { panic!("{:?}", items[0].kind) };
        assert_eq!(l.kw, Kw::VertexVectors);
        assert_eq!(l.len, 3);
        let body = |l: &NumberList| &text[l.body.start as usize..l.body.end as usize];
        let e = read_number_list(l, body(l));
        assert_eq!(e.len(), 3);
        assert_eq!((e[0].len, e[0].v[0]), (0, 2.0));
        assert_eq!((e[1].len, e[1].v), (3, [1.0, -2.5, 300.0]));
        assert_eq!((e[2].len, e[2].v), (3, [0.5, 4.0, 5.0]));
        assert_eq!(&text[e[1].start as usize..e[1].end as usize], "<1, -2.5, 3e2>");
        assert_eq!(&text[e[2].start as usize..e[2].end as usize], "<.5,+4,5.>");
        let ItemKind::NumberList(uv) = &items[1].kind else { panic!("{:?}", items[1].kind) };
        let e = read_number_list(uv, body(uv));
        assert_eq!((uv.len, e[1].len, e[1].v), (2, 2, [0.25, 1.0, 0.0]));
    }

    /// Names, expressions, comments and bare numbers without commas fall back to the
    /// ordinary block, so that they mean what they mean anywhere else.
    #[test]
    fn anything_else_is_an_ordinary_block() {
        for body in ["2, <1,2,3>, V", "1, <1,2,3>*2", "1, <1,2,3> /* c */", "2, 1 -2", "1, <1,2,3,4>", "1, <1 2 3>"] {
            let items = mesh2_items(&format!("mesh2 {{ face_indices {{ {body} }} }}"));
            assert!(matches!(&items[0].kind, ItemKind::Block(b) if b.kw == Kw::FaceIndices), "{body}");
        }
    }
}
