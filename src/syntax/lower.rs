//! Lowering: pest pairs to the spanned AST, one function per grammar rule.
//!
//! The grammar guarantees the shape of every pair, so the `expect` calls here document
//! grammar invariants rather than handle user input. Mistakes the grammar deliberately
//! matches (`1.2.3`, `sphear { }`, `phnog 1`, `#fopen`) become diagnostics here.

use std::sync::Arc;

use pest::iterators::{Pair, Pairs};

use super::Rule;
use super::ast::*;
use super::intern::Interner;
use super::keywords::{
    self, BlockKind, Builtin, Channel, ColourModel, Constant, DIRECTIVES, Member, SettingKw, TransformOp,
    UNSUPPORTED_POV_DIRECTIVES, UNSUPPORTED_POV_WORDS,
};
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

/// Nested expression lowering calls allowed; each level of source nesting (a
/// parenthesis, a vector, a colour keyword) costs about four.
const MAX_EXPR_DEPTH: usize = 4 * crate::syntax::MAX_NESTING;
/// Operands in one chain such as `a + b + c ...`; the tree is as deep as the chain.
const MAX_CHAIN: usize = 10_000;
/// Prefix operators, or `.x` accesses, applied to one operand.
const MAX_REPEAT: usize = crate::syntax::MAX_NESTING;

impl Lowerer<'_> {
    /// The pair's span without the trailing blanks pest keeps after optional parts.
    fn span(&self, pair: &Pair<'_, Rule>) -> Span {
        let s = pair.as_span();
        let trimmed = s.as_str().trim_end().len();
        Span::new(self.file, s.start() + self.offset, s.start() + trimmed + self.offset)
    }

    fn ident(&mut self, pair: Pair<'_, Rule>) -> Ident {
        Ident { sym: self.interner.intern(pair.as_str()), span: self.span(&pair) }
    }

    /// Lowers the item pairs among `pairs`, skipping keyword and punctuation pairs.
    fn items(&mut self, pairs: Pairs<'_, Rule>) -> Vec<Item> {
        let mut items: Vec<Item> = pairs.filter_map(|p| self.item(p)).collect();
        items.shrink_to_fit();
        items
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
            Rule::transform_op => self.transform_op(pair),
            Rule::checker => ItemKind::Checker(self.checker(pair)),
            Rule::setting => ItemKind::Setting(self.setting(pair)),
            Rule::value_item => ItemKind::Value(self.expr(first(pair.into_inner()))),
            Rule::unknown_block => return self.unknown_block(pair),
            Rule::ident_arg => return self.unknown_word(pair),
            Rule::unknown_directive => return self.unknown_directive(pair),
            rule if block_kind(rule).is_some() => ItemKind::Block(self.block(pair)),
            _ => return None,
        };
        Some(Item { kind, span })
    }

    // ---------------------------------------------------------------------------------
    // Directives
    // ---------------------------------------------------------------------------------

    fn declare(&mut self, pair: Pair<'_, Rule>) -> Declare {
        let mut inner = pair.into_inner();
        let local = first_rule(&mut inner) == Rule::kw_local;
        let name = self.ident(inner.next().expect("declare: ident"));
        let rvalue = inner.next().expect("declare: rvalue");
        let value = self.expr(first(rvalue.into_inner()));
        let semicolon = inner.next().map(|p| self.span(&p));
        Declare { local, name, value, semicolon }
    }

    fn message(&mut self, pair: Pair<'_, Rule>) -> ItemKind {
        let mut inner = pair.into_inner();
        let kind = match first_rule(&mut inner) {
            Rule::kw_debug => MessageKind::Debug,
            Rule::kw_warning => MessageKind::Warning,
            _ => MessageKind::Error,
        };
        ItemKind::Message(kind, self.expr(inner.next().expect("message: text")))
    }

    fn if_dir(&mut self, pair: Pair<'_, Rule>) -> If {
        let mut inner = pair.into_inner();
        inner.next(); // kw_if
        let cond = self.expr(first(inner.next().expect("if: condition").into_inner()));
        let mut branches = vec![(cond, Vec::new())];
        let mut otherwise = None;
        for p in inner {
            match p.as_rule() {
                Rule::elseif_clause => {
                    let mut clause = p.into_inner();
                    clause.next(); // kw_elseif
                    let c = self.expr(first(clause.next().expect("elseif: condition").into_inner()));
                    branches.push((c, self.items(clause)));
                }
                Rule::else_clause => otherwise = Some(self.items(p.into_inner())),
                // Items before the first `#elseif` belong to the `#if` branch.
                _ => {
                    if let Some(item) = self.item(p) {
                        branches[0].1.push(item);
                    }
                }
            }
        }
        If { branches, otherwise }
    }

    fn ifdef_dir(&mut self, pair: Pair<'_, Rule>) -> IfDef {
        let mut inner = pair.into_inner();
        let negated = first_rule(&mut inner) == Rule::kw_ifndef;
        let name = self.ident(inner.next().expect("ifdef: ident"));
        let mut then = Vec::new();
        let mut otherwise = None;
        for p in inner {
            match p.as_rule() {
                Rule::else_clause => otherwise = Some(self.items(p.into_inner())),
                _ => then.extend(self.item(p)),
            }
        }
        IfDef { negated, name, then, otherwise }
    }

    fn while_dir(&mut self, pair: Pair<'_, Rule>) -> ItemKind {
        let mut inner = pair.into_inner();
        inner.next(); // kw_while
        let cond = self.expr(first(inner.next().expect("while: condition").into_inner()));
        ItemKind::While(Box::new(While { cond, body: self.items(inner) }))
    }

    fn for_dir(&mut self, pair: Pair<'_, Rule>) -> For {
        let mut inner = pair.into_inner();
        inner.next(); // kw_for
        let var = self.ident(inner.next().expect("for: ident"));
        let start = self.expr(first(inner.next().expect("for: start").into_inner()));
        let end = self.expr(first(inner.next().expect("for: end").into_inner()));
        let mut step = None;
        let mut body = Vec::new();
        for p in inner {
            match p.as_rule() {
                Rule::for_step => step = Some(self.expr(first(p.into_inner()))),
                _ => body.extend(self.item(p)),
            }
        }
        For { var, start, end, step, body }
    }

    fn switch_dir(&mut self, pair: Pair<'_, Rule>) -> Switch {
        let mut inner = pair.into_inner();
        inner.next(); // kw_switch
        let value = self.expr(inner.next().expect("switch: value"));
        let mut clauses = Vec::new();
        let mut otherwise = None;
        for p in inner {
            match p.as_rule() {
                Rule::switch_clause => clauses.push(self.switch_clause(p)),
                Rule::else_clause => otherwise = Some(self.items(p.into_inner())),
                _ => {}
            }
        }
        Switch { value, clauses, otherwise }
    }

    fn switch_clause(&mut self, pair: Pair<'_, Rule>) -> SwitchClause {
        let mut inner = pair.into_inner();
        let head = inner.next().expect("switch_clause: head");
        let span = self.span(&head);
        let mut values = head.into_inner().skip(1);
        let a = self.expr(values.next().expect("case: value"));
        let test = match values.next() {
            Some(b) => CaseTest::Range(a, self.expr(b)),
            None => CaseTest::Case(a),
        };
        SwitchClause { test, span, body: self.items(inner) }
    }

    fn macro_dir(&mut self, pair: Pair<'_, Rule>, span: Span) -> MacroDef {
        let mut inner = pair.into_inner();
        inner.next(); // kw_macro
        let name = self.ident(inner.next().expect("macro: name"));
        let mut params = Vec::new();
        let mut body = Vec::new();
        for p in inner {
            match p.as_rule() {
                Rule::macro_params => {
                    for id in p.into_inner().map(|i| self.ident(i)).collect::<Vec<_>>() {
                        if let Some(first) = params.iter().find(|q: &&Ident| q.sym == id.sym) {
                            let name = self.interner.name(id.sym).to_string();
                            self.errors.push(
                                Diagnostic::error(
                                    "rayscene::syntax",
                                    format!("the parameter `{name}` is named twice"),
                                    id.span,
                                )
                                .with_label("named again here")
                                .with_note(first.span, "first named here"),
                            );
                        }
                        params.push(id);
                    }
                }
                _ => body.extend(self.item(p)),
            }
        }
        MacroDef { name, params, body, span }
    }

    // ---------------------------------------------------------------------------------
    // Blocks and modifiers
    // ---------------------------------------------------------------------------------

    fn block(&mut self, pair: Pair<'_, Rule>) -> Block {
        let span = self.span(&pair);
        let kind = block_kind(pair.as_rule()).expect("block: a block rule");
        let mut inner = pair.into_inner();
        let keyword = self.span(&inner.next().expect("block: keyword"));
        let mut params = Vec::new();
        let mut items = Vec::new();
        for p in inner {
            match p.as_rule() {
                Rule::centre
                | Rule::radius
                | Rule::corner
                | Rule::base_point
                | Rule::cap_point
                | Rule::base_radius
                | Rule::cap_radius
                | Rule::plane_normal
                | Rule::plane_offset
                | Rule::light_location
                | Rule::light_colour
                | Rule::reflection_value => params.push(self.expr(first(p.into_inner()))),
                // `transform Name`
                Rule::ident => params.push(self.ident_expr(p)),
                _ => items.extend(self.item(p)),
            }
        }
        // The tree lives until the scene is evaluated: spare capacity in every block of
        // a large flat file would add up to several times the tree itself.
        params.shrink_to_fit();
        items.shrink_to_fit();
        Block { kind, keyword, params, items, span }
    }

    fn transform_op(&mut self, pair: Pair<'_, Rule>) -> ItemKind {
        let mut inner = pair.into_inner();
        let kw = inner.next().expect("transform_op: keyword");
        let op = TransformOp::from_text(kw.as_str()).expect("transform_kw text is a TransformOp");
        ItemKind::Transform(op, self.expr(inner.next().expect("transform_op: value")))
    }

    fn checker(&mut self, pair: Pair<'_, Rule>) -> Vec<Expr> {
        pair.into_inner()
            .filter(|p| p.as_rule() == Rule::checker_entry)
            .map(|p| self.expr(first(p.into_inner())))
            .collect()
    }

    fn setting(&mut self, pair: Pair<'_, Rule>) -> Setting {
        let mut inner = pair.into_inner();
        let kw = inner.next().expect("setting: keyword");
        let keyword = SettingKw::from_text(kw.as_str()).expect("setting_kw text is a SettingKw");
        let keyword_span = self.span(&kw);
        let mut albedo = false;
        let mut args = Vec::new();
        for p in inner {
            match p.as_rule() {
                Rule::albedo => albedo = true,
                _ => args.push(self.expr(p)),
            }
        }
        Setting { keyword, keyword_span, albedo, args }
    }

    // ---------------------------------------------------------------------------------
    // Expressions
    // ---------------------------------------------------------------------------------

    /// Lowers any expression-level pair: full_expr, sum_expr or a primary.
    pub fn expr(&mut self, pair: Pair<'_, Rule>) -> Expr {
        let span = self.span(&pair);
        if self.depth >= MAX_EXPR_DEPTH {
            if self.depth == MAX_EXPR_DEPTH {
                self.errors.push(too_deep(span, "this expression is nested too deeply"));
            }
            return Expr { kind: ExprKind::Number(0.0), span };
        }
        self.depth += 1;
        let e = self.expr_inner(pair, span);
        self.depth -= 1;
        e
    }

    fn expr_inner(&mut self, pair: Pair<'_, Rule>, span: Span) -> Expr {
        match pair.as_rule() {
            Rule::full_expr | Rule::sum_expr => self.operator_chain(pair),
            Rule::number => {
                let n = parse_number(pair.as_str());
                if n.is_infinite() {
                    self.errors.push(
                        Diagnostic::error(
                            "rayscene::number",
                            format!("the number `{}` is too large", pair.as_str()),
                            span,
                        )
                        .with_label("beyond the largest float, about 1.8e308"),
                    );
                }
                Expr { kind: ExprKind::Number(n), span }
            }
            Rule::bad_number => {
                self.errors.push(
                    Diagnostic::error("rayscene::number", format!("malformed number `{}`", pair.as_str()), span)
                        .with_label("a number has at most one decimal point")
                        .with_help("separate the values with a comma, or remove the extra `.`"),
                );
                Expr { kind: ExprKind::Number(0.0), span }
            }
            Rule::string => Expr { kind: ExprKind::Str(unescape(first(pair.into_inner()).as_str()).into()), span },
            Rule::unterminated_string => {
                self.errors.push(
                    Diagnostic::error("rayscene::unterminated_string", "unterminated string", span)
                        .with_label("this string has no closing quote")
                        .with_help("add a `\"` before the end of the line"),
                );
                Expr { kind: ExprKind::Str("".into()), span }
            }
            Rule::vector_lit => {
                Expr { kind: ExprKind::Vector(pair.into_inner().map(|p| self.expr(p)).collect()), span }
            }
            Rule::paren_expr => {
                let inner = self.expr(first(pair.into_inner()));
                Expr { span, ..inner }
            }
            Rule::colour_expr => self.colour_expr(pair),
            Rule::colour_ctor => {
                let mut inner = pair.into_inner();
                let model = ColourModel::from_text(inner.next().expect("colour_ctor: model").as_str())
                    .expect("colour_model text is a ColourModel");
                let value = self.expr(inner.next().expect("colour_ctor: value"));
                Expr { kind: ExprKind::ColourModel(model, Box::new(value)), span }
            }
            Rule::func_call => {
                let mut inner = pair.into_inner();
                let f = Builtin::from_text(inner.next().expect("func_call: name").as_str())
                    .expect("func_name text is a Builtin");
                Expr { kind: ExprKind::Call(f, inner.map(|p| self.expr(p)).collect()), span }
            }
            Rule::macro_call => {
                let mut inner = pair.into_inner();
                let name = self.ident(inner.next().expect("macro_call: name"));
                match inner.next() {
                    Some(args) => {
                        let args = args.into_inner().map(|p| self.expr(p)).collect();
                        Expr { kind: ExprKind::MacroCall(name, args), span }
                    }
                    None => Expr { kind: ExprKind::Ident(name.sym), span: name.span },
                }
            }
            Rule::constant => {
                let c = Constant::from_text(pair.as_str()).expect("constant text is a Constant");
                Expr { kind: ExprKind::Const(c), span }
            }
            Rule::ident => self.ident_expr(pair),
            rule if block_kind(rule).is_some() => Expr { kind: ExprKind::Block(Box::new(self.block(pair))), span },
            rule => unreachable!("not an expression rule: {rule:?}"),
        }
    }

    fn ident_expr(&mut self, pair: Pair<'_, Rule>) -> Expr {
        let id = self.ident(pair);
        Expr { kind: ExprKind::Ident(id.sym), span: id.span }
    }

    /// `a op b op c ...` to a tree, by precedence climbing (shunting-yard); all binary
    /// operators are left-associative. A trailing `? :` takes the whole chain as its
    /// condition.
    fn operator_chain(&mut self, pair: Pair<'_, Rule>) -> Expr {
        let mut operands: Vec<Expr> = Vec::new();
        let mut pending: Vec<BinaryOp> = Vec::new();
        let mut ternary = None;
        let mut operand = Operand::default();
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::prefix_op => {
                    let op = match p.as_str() {
                        "-" => UnaryOp::Neg,
                        "+" => UnaryOp::Plus,
                        _ => UnaryOp::Not,
                    };
                    operand.prefixes.push((op, self.span(&p)));
                }
                Rule::member => operand.members.push((p.as_str()[1..].to_string(), self.span(&p))),
                Rule::infix_op | Rule::arith_op => {
                    operands.push(self.finish_operand(std::mem::take(&mut operand)));
                    let op = BinaryOp::from_text(p.as_str()).expect("operator text is a BinaryOp");
                    while pending.last().is_some_and(|top| top.precedence() >= op.precedence()) {
                        reduce(&mut operands, &mut pending);
                    }
                    pending.push(op);
                }
                Rule::ternary_tail => {
                    let mut inner = p.into_inner();
                    let a = self.expr(inner.next().expect("ternary: then"));
                    let b = self.expr(inner.next().expect("ternary: else"));
                    ternary = Some((a, b));
                }
                _ => operand.primary = Some(self.expr(p)),
            }
        }
        operands.push(self.finish_operand(operand));
        if operands.len() > MAX_CHAIN {
            let span = operands[0].span.to(operands[operands.len() - 1].span);
            self.errors.push(too_deep(span, &format!("an expression of more than {MAX_CHAIN} terms")));
            return Expr { kind: ExprKind::Number(0.0), span };
        }
        while !pending.is_empty() {
            reduce(&mut operands, &mut pending);
        }
        let cond = operands.pop().expect("operator chain: at least one operand");
        match ternary {
            None => cond,
            Some((a, b)) => {
                let span = cond.span.to(b.span);
                Expr { kind: ExprKind::Ternary(Box::new(cond), Box::new(a), Box::new(b)), span }
            }
        }
    }

    /// Builds one operand: member accesses bind tighter than prefix operators, which
    /// apply right to left. Done iteratively, so that a long run of `- - - -` cannot
    /// deepen the Rust stack.
    fn finish_operand(&mut self, o: Operand) -> Expr {
        let mut e = o.primary.expect("grammar: an operand has a primary");
        if o.members.len() > MAX_REPEAT || o.prefixes.len() > MAX_REPEAT {
            let first = o.prefixes.first().map_or(e.span, |(_, s)| *s);
            let last = o.members.last().map_or(e.span, |(_, s)| *s);
            self.errors.push(too_deep(
                first.to(last),
                &format!("more than {MAX_REPEAT} signs or component accesses in a row"),
            ));
            return e;
        }
        for (name, span) in o.members {
            let member = Member::from_text(&name).expect("member_name text is a Member");
            let span = e.span.to(span);
            e = Expr { kind: ExprKind::Member(Box::new(e), member), span };
        }
        for (op, span) in o.prefixes.into_iter().rev() {
            let span = span.to(e.span);
            e = Expr { kind: ExprKind::Unary(op, Box::new(e)), span };
        }
        e
    }

    fn colour_expr(&mut self, pair: Pair<'_, Rule>) -> Expr {
        let span = self.span(&pair);
        let mut base = None;
        let mut channels = Vec::new();
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::colour_kw => {}
                Rule::colour_component => {
                    let mut inner = p.into_inner();
                    let ch = Channel::from_text(inner.next().expect("component: channel").as_str())
                        .expect("channel_kw text is a Channel");
                    channels.push((ch, self.expr(inner.next().expect("component: value"))));
                }
                _ => base = Some(Box::new(self.expr(p))),
            }
        }
        Expr { kind: ExprKind::Colour(base, channels), span }
    }

    // ---------------------------------------------------------------------------------
    // Error catchers
    // ---------------------------------------------------------------------------------

    fn unknown_block(&mut self, pair: Pair<'_, Rule>) -> Option<Item> {
        let word = first(pair.into_inner());
        let span = self.span(&word);
        let text = word.as_str();
        let d = if let Some(d) = unsupported(text, span) {
            d
        } else if keywords::all_keywords().contains(&text) {
            Diagnostic::error("rayscene::syntax", format!("`{text}` does not open a block"), span)
                .with_label("not followed by `{ ... }`")
                .with_help(format!("write `{text}` followed by its value, without braces"))
        } else {
            let d = Diagnostic::error("rayscene::unknown_keyword", format!("unknown block `{text}`"), span)
                .with_label("not a keyword");
            match did_you_mean(text, BlockKind::ALL.iter().map(|k| k.text())) {
                Some(s) => d.with_help(format!("did you mean `{s}`?")),
                None => d.with_help(
                    "objects are sphere, plane, box, cylinder, cone, union and object; \
                     a declared object is placed with `object { Name }`",
                ),
            }
        };
        self.errors.push(d);
        None
    }

    fn unknown_word(&mut self, pair: Pair<'_, Rule>) -> Option<Item> {
        let word = first(pair.into_inner());
        let span = self.span(&word);
        let text = word.as_str();
        let d = if let Some(d) = unsupported(text, span) {
            d
        } else if let Some(s) = did_you_mean(text, keywords::all_keywords()) {
            Diagnostic::error("rayscene::unknown_keyword", format!("unknown keyword `{text}`"), span)
                .with_label("not a keyword")
                .with_help(format!("did you mean `{s}`?"))
        } else {
            Diagnostic::error("rayscene::syntax", format!("unexpected value after `{text}`"), span)
                .with_label("a name followed by a value")
                .with_help("only keywords take values here, as in `phong 0.5`")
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
        let d = if UNSUPPORTED_POV_DIRECTIVES.contains(&word) {
            Diagnostic::error("rayscene::unsupported", format!("`#{word}` is not supported by rayscene"), span)
                .with_label("a POV-Ray directive rayscene does not implement")
        } else {
            let d = Diagnostic::error("rayscene::unknown_directive", format!("unknown directive `#{word}`"), span)
                .with_label("not a directive");
            match did_you_mean(word, DIRECTIVES.iter().copied()) {
                Some(s) => d.with_help(format!("did you mean `#{s}`?")),
                None => d,
            }
        };
        self.errors.push(d);
        None
    }
}

/// The diagnostic for a POV-Ray word that rayscene deliberately does not implement.
pub fn unsupported(word: &str, span: Span) -> Option<Diagnostic> {
    UNSUPPORTED_POV_WORDS.contains(&word).then(|| {
        Diagnostic::error("rayscene::unsupported", format!("`{word}` is not supported by rayscene"), span)
            .with_label("a POV-Ray feature outside rayscene's language")
            .with_help("the supported language is described in docs/language.md")
    })
}

/// The parts of one operand, as the grammar lists them.
#[derive(Default)]
struct Operand {
    prefixes: Vec<(UnaryOp, Span)>,
    primary: Option<Expr>,
    members: Vec<(String, Span)>,
}

fn too_deep(span: Span, what: &str) -> Diagnostic {
    Diagnostic::error("rayscene::nesting", what.to_string(), span)
        .with_label("too deep")
        .with_help("split it up with `#declare`d parts")
}

fn block_kind(rule: Rule) -> Option<BlockKind> {
    Some(match rule {
        Rule::sphere => BlockKind::Sphere,
        Rule::box_block => BlockKind::Box,
        Rule::cylinder => BlockKind::Cylinder,
        Rule::cone => BlockKind::Cone,
        Rule::plane => BlockKind::Plane,
        Rule::union => BlockKind::Union,
        Rule::object => BlockKind::Object,
        Rule::light_source => BlockKind::LightSource,
        Rule::camera => BlockKind::Camera,
        Rule::background => BlockKind::Background,
        Rule::global_settings => BlockKind::GlobalSettings,
        Rule::pigment => BlockKind::Pigment,
        Rule::finish => BlockKind::Finish,
        Rule::texture => BlockKind::Texture,
        Rule::interior => BlockKind::Interior,
        Rule::transform_block => BlockKind::Transform,
        Rule::reflection_block => BlockKind::Reflection,
        _ => return None,
    })
}

fn reduce(operands: &mut Vec<Expr>, pending: &mut Vec<BinaryOp>) {
    let op = pending.pop().expect("reduce: an operator");
    let rhs = operands.pop().expect("reduce: right operand");
    let lhs = operands.pop().expect("reduce: left operand");
    let span = lhs.span.to(rhs.span);
    operands.push(Expr { kind: ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)), span });
}

fn first<'i>(mut pairs: impl Iterator<Item = Pair<'i, Rule>>) -> Pair<'i, Rule> {
    pairs.next().expect("grammar guarantees an inner pair")
}

fn first_rule(pairs: &mut Pairs<'_, Rule>) -> Rule {
    pairs.next().expect("grammar guarantees a leading keyword").as_rule()
}

/// The grammar only admits digit strings that Rust's float parser accepts; `1.` and `.5`
/// included.
fn parse_number(text: &str) -> f64 {
    text.parse().expect("number rule admits only valid floats")
}

/// POV-Ray's escapes: `\"` `\\` `\n` `\t` `\r` `\a` `\b` `\f` `\v` `\'`. An unknown escape
/// keeps the character after the backslash.
pub fn unescape(raw: &str) -> String {
    let mut out = String::with_capacity(raw.len());
    let mut chars = raw.chars();
    while let Some(c) = chars.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        match chars.next() {
            Some('n') => out.push('\n'),
            Some('t') => out.push('\t'),
            Some('r') => out.push('\r'),
            Some('a') => out.push('\u{7}'),
            Some('b') => out.push('\u{8}'),
            Some('f') => out.push('\u{c}'),
            Some('v') => out.push('\u{b}'),
            Some(other) => out.push(other),
            None => out.push('\\'),
        }
    }
    out
}
