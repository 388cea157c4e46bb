//! Lowering of expressions: precedence climbing over the grammar's flat operator
//! chains, operands with their prefixes and postfixes, colours, calls, functions and
//! arrays.

use pest::iterators::Pair;

use super::Rule;
use super::ast::*;
use super::keywords::{Builtin, Channel, ColourModel, Constant, Member};
use super::lower::{Lowerer, first};
use crate::diag::{Diagnostic, Span};

/// Nested expression lowering calls allowed; each level of source nesting (a
/// parenthesis, a vector, a colour keyword) costs about four.
const MAX_EXPR_DEPTH: usize = 4 * crate::syntax::MAX_NESTING;
/// Operands in one chain such as `a + b + c ...`; the tree is as deep as the chain.
pub const MAX_CHAIN: usize = 10_000;
/// Prefix operators, or `.x` accesses, applied to one operand.
const MAX_REPEAT: usize = crate::syntax::MAX_NESTING;

impl Lowerer<'_> {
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
                        .with_help("add a `\"` where the string ends"),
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
                let coloured = Expr { kind: ExprKind::ColourModel(model, Box::new(value)), span };
                let channels = self.colour_components(inner);
                if channels.is_empty() {
                    coloured
                } else {
                    Expr { kind: ExprKind::Colour(Some(Box::new(coloured)), channels), span }
                }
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
            Rule::block => match self.block(pair) {
                Some(b) => Expr { kind: ExprKind::Block(Box::new(b)), span },
                None => Expr { kind: ExprKind::Number(0.0), span },
            },
            Rule::function_expr => self.function_expr(pair, span),
            Rule::array_lit => self.array_lit(pair, span),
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
        // Counted as they come: reduction keeps `operands` short for a run of
        // same-precedence operators, but the tree still grows one level per term.
        let mut terms = 1usize;
        let mut over_limit = None;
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
                Rule::member => {
                    let member = Member::from_text(&p.as_str()[1..]).expect("member_name text is a Member");
                    operand.postfixes.push((Postfix::Member(member), self.span(&p)));
                }
                Rule::index => {
                    let span = self.span(&p);
                    let index = self.expr(first(p.into_inner()));
                    operand.postfixes.push((Postfix::Index(index), span));
                }
                Rule::infix_op | Rule::arith_op => {
                    terms += 1;
                    if terms == MAX_CHAIN + 1 {
                        over_limit = Some(self.span(&p));
                    }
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
        if let Some(at) = over_limit {
            let span = operands[0].span.to(operands[operands.len() - 1].span);
            self.errors.push(
                Diagnostic::error("rayscene::nesting", format!("an expression of more than {MAX_CHAIN} terms"), at)
                    .with_label(format!("term {} starts here", MAX_CHAIN + 1))
                    .with_help("split it up with `#declare`d parts"),
            );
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

    /// Builds one operand: postfixes (member accesses and indices) bind tighter than
    /// prefix operators, which apply right to left. Done iteratively, so that a long run
    /// of `- - - -` cannot deepen the Rust stack.
    fn finish_operand(&mut self, o: Operand) -> Expr {
        let mut e = o.primary.expect("grammar: an operand has a primary");
        if o.postfixes.len() > MAX_REPEAT || o.prefixes.len() > MAX_REPEAT {
            let first = o.prefixes.first().map_or(e.span, |(_, s)| *s);
            let last = o.postfixes.last().map_or(e.span, |(_, s)| *s);
            self.errors.push(too_deep(
                first.to(last),
                &format!("more than {MAX_REPEAT} signs, component accesses or indices in a row"),
            ));
            return e;
        }
        for (postfix, span) in o.postfixes {
            let span = e.span.to(span);
            let kind = match postfix {
                Postfix::Member(m) => ExprKind::Member(Box::new(e), m),
                Postfix::Index(i) => ExprKind::Index(Box::new(e), Box::new(i)),
            };
            e = Expr { kind, span };
        }
        for (op, span) in o.prefixes.into_iter().rev() {
            let span = span.to(e.span);
            e = Expr { kind: ExprKind::Unary(op, Box::new(e)), span };
        }
        e
    }

    /// `function [W, H] [(params)] { body }`.
    fn function_expr(&mut self, pair: Pair<'_, Rule>, span: Span) -> Expr {
        let mut def = FunctionDef { size: None, params: None, body: Expr { kind: ExprKind::Number(0.0), span } };
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::function_size => {
                    let mut inner = p.into_inner();
                    let w = self.expr(inner.next().expect("function_size: width"));
                    let h = self.expr(inner.next().expect("function_size: height"));
                    def.size = Some((w, h));
                }
                Rule::function_params => {
                    let mut params: Vec<Ident> = Vec::new();
                    for w in p.into_inner() {
                        let id = self.ident(w);
                        self.check_new_param(&params, &id);
                        params.push(id);
                    }
                    def.params = Some(params);
                }
                Rule::function_body => def.body = self.expr(first(p.into_inner())),
                _ => {}
            }
        }
        Expr { kind: ExprKind::Function(Box::new(def)), span }
    }

    /// `array[d1][d2]... [{ ... }]`.
    fn array_lit(&mut self, pair: Pair<'_, Rule>, span: Span) -> Expr {
        let mut dims = Vec::new();
        let mut init = None;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::array_dim => dims.push(p.into_inner().next().map(|e| self.expr(e))),
                Rule::array_init => init = Some(self.array_init(p)),
                _ => {}
            }
        }
        Expr { kind: ExprKind::Array(Box::new(ArrayLit { dims, init })), span }
    }

    fn array_init(&mut self, pair: Pair<'_, Rule>) -> ArrayInit {
        let span = self.span(&pair);
        if self.depth >= MAX_EXPR_DEPTH {
            return ArrayInit::List(Vec::new(), span);
        }
        self.depth += 1;
        let items = pair
            .into_inner()
            .map(|p| match p.as_rule() {
                Rule::array_init => self.array_init(p),
                _ => ArrayInit::Value(self.expr(p)),
            })
            .collect();
        self.depth -= 1;
        ArrayInit::List(items, span)
    }

    fn colour_expr(&mut self, pair: Pair<'_, Rule>) -> Expr {
        let span = self.span(&pair);
        let mut base = None;
        let mut channels = Vec::new();
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::colour_kw => {}
                Rule::colour_component => channels.extend(self.colour_components(std::iter::once(p))),
                _ => base = Some(Box::new(self.expr(p))),
            }
        }
        Expr { kind: ExprKind::Colour(base, channels), span }
    }

    /// `red 1 filter 0.5`: the channel settings of a colour, in order.
    fn colour_components<'i>(&mut self, pairs: impl Iterator<Item = Pair<'i, Rule>>) -> Vec<(Channel, Expr)> {
        pairs
            .map(|p| {
                let mut inner = p.into_inner();
                let ch = Channel::from_text(inner.next().expect("component: channel").as_str())
                    .expect("channel_kw text is a Channel");
                (ch, self.expr(inner.next().expect("component: value")))
            })
            .collect()
    }
}

/// The parts of one operand, as the grammar lists them.
#[derive(Default)]
struct Operand {
    prefixes: Vec<(UnaryOp, Span)>,
    primary: Option<Expr>,
    postfixes: Vec<(Postfix, Span)>,
}

enum Postfix {
    Member(Member),
    Index(Expr),
}

pub(super) fn too_deep(span: Span, what: &str) -> Diagnostic {
    Diagnostic::error("rayscene::nesting", what.to_string(), span)
        .with_label("too deep")
        .with_help("split it up with `#declare`d parts")
}

fn reduce(operands: &mut Vec<Expr>, pending: &mut Vec<BinaryOp>) {
    let op = pending.pop().expect("reduce: an operator");
    let rhs = operands.pop().expect("reduce: right operand");
    let lhs = operands.pop().expect("reduce: left operand");
    let span = lhs.span.to(rhs.span);
    operands.push(Expr { kind: ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)), span });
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
