//! Lowering of directives: `#declare`, messages, file input and output, the
//! conditionals, loops, `#switch` and `#macro`.

use pest::iterators::Pair;

use super::Rule;
use super::ast::*;
use super::keywords::Builtin;
use super::lower::{Lowerer, absorb, first, first_rule};
use crate::diag::{Diagnostic, Span};

impl Lowerer<'_> {
    pub(super) fn declare(&mut self, pair: Pair<'_, Rule>) -> Declare {
        let mut inner = pair.into_inner();
        let local = first_rule(&mut inner) == Rule::kw_local;
        let mut next = inner.next().expect("declare: ident");
        let mut deprecated = None;
        if next.as_rule() == Rule::deprecation {
            let mut parts = next.into_inner().skip(1).peekable();
            let once = parts.next_if(|p| p.as_rule() == Rule::deprecation_once).is_some();
            let message = self.expr(parts.next().expect("deprecation: message"));
            deprecated = Some(Box::new(Deprecation { message, once }));
            next = inner.next().expect("declare: ident");
        }
        let name = self.ident(next);
        let mut indices = Vec::new();
        let mut value = None;
        let mut semicolon = None;
        for p in inner {
            match p.as_rule() {
                Rule::index => indices.push(self.expr(first(p.into_inner()))),
                Rule::rvalue => {
                    let (v, branch_semicolon) = self.rvalue(p);
                    value = Some(v);
                    semicolon = semicolon.or(branch_semicolon);
                }
                _ => semicolon = Some(self.span(&p)),
            }
        }
        let value = value.expect("declare: rvalue");
        Declare { local, name, indices, value, semicolon, deprecated }
    }

    /// A `#declare`'s value, with the `;` that ended a branch of a conditional value,
    /// which ends the declaration as well.
    fn rvalue(&mut self, pair: Pair<'_, Rule>) -> (Expr, Option<Span>) {
        let inner = first(pair.into_inner());
        let span = self.span(&inner);
        let mut semicolon = None;
        let kind = match inner.as_rule() {
            Rule::value_if => self.value_if(inner, &mut semicolon),
            Rule::value_ifdef => self.value_ifdef(inner, &mut semicolon),
            Rule::value_include => ExprKind::IncludeValue(Box::new(self.expr(first(inner.into_inner().skip(1))))),
            _ => return (self.expr(inner), None),
        };
        (Expr { kind, span }, semicolon)
    }

    fn value_branch(&mut self, pair: Pair<'_, Rule>, semicolon: &mut Option<Span>) -> Expr {
        let mut inner = pair.into_inner();
        let (value, inner_semicolon) = self.rvalue(inner.next().expect("value_branch: rvalue"));
        let own = inner.next().map(|p| self.span(&p));
        *semicolon = semicolon.or(own).or(inner_semicolon);
        value
    }

    fn value_if(&mut self, pair: Pair<'_, Rule>, semicolon: &mut Option<Span>) -> ExprKind {
        let mut branches = Vec::new();
        let mut otherwise = None;
        let mut condition = None;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::condition => condition = Some(self.expr(first(p.into_inner()))),
                Rule::value_branch => {
                    let value = self.value_branch(p, semicolon);
                    branches.push((condition.take().expect("value_if: condition"), value));
                }
                Rule::value_elseif => {
                    let mut inner = p.into_inner().skip(1);
                    let c = self.expr(first(inner.next().expect("value_elseif: condition").into_inner()));
                    let value = self.value_branch(inner.next().expect("value_elseif: value"), semicolon);
                    branches.push((c, value));
                }
                Rule::value_else => {
                    otherwise = Some(self.value_branch(first(p.into_inner().skip(1)), semicolon));
                }
                _ => {}
            }
        }
        ExprKind::IfValue(Box::new(IfValue { branches, otherwise }))
    }

    /// `#ifdef (N) a #else b #end` as a value: the condition is `defined(N)`.
    fn value_ifdef(&mut self, pair: Pair<'_, Rule>, semicolon: &mut Option<Span>) -> ExprKind {
        let mut inner = pair.into_inner();
        let negated = first_rule(&mut inner) == Rule::kw_ifndef;
        let name = self.ident(inner.next().expect("value_ifdef: ident"));
        let mut tested = Expr { kind: ExprKind::Ident(name.sym), span: name.span };
        let mut value = None;
        let mut otherwise = None;
        for p in inner {
            match p.as_rule() {
                Rule::index => {
                    let i = self.expr(first(p.into_inner()));
                    let span = tested.span.to(i.span);
                    tested = Expr { kind: ExprKind::Index(Box::new(tested), Box::new(i)), span };
                }
                Rule::value_branch => value = Some(self.value_branch(p, semicolon)),
                Rule::value_else => otherwise = Some(self.value_branch(first(p.into_inner().skip(1)), semicolon)),
                _ => {}
            }
        }
        let span = tested.span;
        let mut condition = Expr { kind: ExprKind::Call(Builtin::Defined, vec![tested]), span };
        if negated {
            condition = Expr { kind: ExprKind::Unary(UnaryOp::Not, Box::new(condition)), span };
        }
        let value = value.expect("value_ifdef: value");
        ExprKind::IfValue(Box::new(IfValue { branches: vec![(condition, value)], otherwise }))
    }

    pub(super) fn message(&mut self, pair: Pair<'_, Rule>) -> ItemKind {
        let mut inner = pair.into_inner();
        let kind = match first_rule(&mut inner) {
            Rule::kw_warning => MessageKind::Warning,
            Rule::kw_error => MessageKind::Error,
            // `#render` and `#statistics` write to POV-Ray's other text streams.
            _ => MessageKind::Debug,
        };
        ItemKind::Message(kind, self.expr(inner.next().expect("message: text")))
    }

    pub(super) fn fopen(&mut self, pair: Pair<'_, Rule>) -> Option<ItemKind> {
        let mut inner = pair.into_inner().skip(1);
        let name = self.ident(inner.next().expect("fopen: name"));
        let path = self.expr(inner.next().expect("fopen: path"));
        let mode_pair = inner.next().expect("fopen: mode");
        let mode = match mode_pair.as_str() {
            "read" => FileMode::Read,
            "write" => FileMode::Write,
            "append" => FileMode::Append,
            other => {
                let span = self.span(&mode_pair);
                self.errors.push(
                    Diagnostic::error("rayscene::syntax", format!("`{other}` is not a file mode"), span)
                        .with_label("expected `read`, `write` or `append`"),
                );
                return None;
            }
        };
        Some(ItemKind::Fopen(Box::new(Fopen { name, path, mode })))
    }

    pub(super) fn read_dir(&mut self, pair: Pair<'_, Rule>) -> Read {
        let mut inner = pair.into_inner().skip(1);
        let file = self.ident(inner.next().expect("read: file"));
        let mut targets = Vec::new();
        for t in inner {
            let mut parts = t.into_inner();
            let name = self.ident(parts.next().expect("read_target: name"));
            let indices = parts.map(|p| self.expr(first(p.into_inner()))).collect();
            targets.push((name, indices));
        }
        Read { file, targets }
    }

    pub(super) fn write_dir(&mut self, pair: Pair<'_, Rule>) -> Write {
        let mut inner = pair.into_inner().skip(1);
        let file = self.ident(inner.next().expect("write: file"));
        let values = inner
            .map(|item| {
                let mut parts = item.into_inner().peekable();
                let word =
                    parts.next_if(|p| p.as_rule() == Rule::word_type).and_then(|p| WordType::from_text(p.as_str()));
                (word, self.expr(parts.next().expect("write_item: value")))
            })
            .collect();
        Write { file, values }
    }

    pub(super) fn if_dir(&mut self, pair: Pair<'_, Rule>) -> If {
        let mut inner = pair.into_inner();
        inner.next(); // kw_if
        let cond = self.expr(first(inner.next().expect("if: condition").into_inner()));
        let mut branches = vec![(cond, Vec::new())];
        let mut otherwise = None;
        let mut body = Vec::new();
        for p in inner {
            match p.as_rule() {
                Rule::elseif_clause => {
                    let mut clause = p.into_inner();
                    clause.next(); // kw_elseif
                    let c = self.expr(first(clause.next().expect("elseif: condition").into_inner()));
                    branches.push((c, self.items(clause)));
                }
                Rule::else_clause => otherwise = Some(self.items(p.into_inner())),
                Rule::kw_end => {}
                // Items before the first `#elseif` belong to the `#if` branch.
                _ => body.push(p),
            }
        }
        branches[0].1 = self.items_of(body);
        If { branches, otherwise }
    }

    /// Lowers a list of item pairs collected from a pair with other children too.
    pub(super) fn items_of(&mut self, pairs: Vec<Pair<'_, Rule>>) -> Vec<Item> {
        let mut items: Vec<Item> = Vec::new();
        for p in pairs {
            let Some(item) = self.item(p) else { continue };
            if let Some(item) = absorb(items.last_mut(), item) {
                self.push_item(&mut items, item);
            }
        }
        items.shrink_to_fit();
        items
    }

    pub(super) fn ifdef_dir(&mut self, pair: Pair<'_, Rule>) -> IfDef {
        let mut inner = pair.into_inner();
        let negated = first_rule(&mut inner) == Rule::kw_ifndef;
        let name = self.ident(inner.next().expect("ifdef: ident"));
        let mut indices = Vec::new();
        let mut body = Vec::new();
        let mut otherwise = None;
        for p in inner {
            match p.as_rule() {
                Rule::index => indices.push(self.expr(first(p.into_inner()))),
                Rule::else_clause => otherwise = Some(self.items(p.into_inner())),
                Rule::kw_end => {}
                _ => body.push(p),
            }
        }
        let then = self.items_of(body);
        IfDef { negated, name, indices, then, otherwise }
    }

    pub(super) fn while_dir(&mut self, pair: Pair<'_, Rule>) -> ItemKind {
        let mut inner = pair.into_inner();
        inner.next(); // kw_while
        let cond = self.expr(first(inner.next().expect("while: condition").into_inner()));
        ItemKind::While(Box::new(While { cond, body: self.items(inner) }))
    }

    pub(super) fn for_dir(&mut self, pair: Pair<'_, Rule>) -> For {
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
                _ => body.push(p),
            }
        }
        let body = self.items_of(body);
        For { var, start, end, step, body }
    }

    pub(super) fn switch_dir(&mut self, pair: Pair<'_, Rule>) -> Switch {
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

    pub(super) fn switch_clause(&mut self, pair: Pair<'_, Rule>) -> SwitchClause {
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

    pub(super) fn macro_dir(&mut self, pair: Pair<'_, Rule>, span: Span) -> MacroDef {
        let mut inner = pair.into_inner();
        inner.next(); // kw_macro
        let name = self.ident(inner.next().expect("macro: name"));
        let mut params = Vec::new();
        let mut body = Vec::new();
        for p in inner {
            match p.as_rule() {
                Rule::macro_params => {
                    for id in p.into_inner().map(|i| self.ident(i)).collect::<Vec<_>>() {
                        self.check_new_param(&params, &id);
                        params.push(id);
                    }
                }
                Rule::kw_end => {}
                _ => body.push(p),
            }
        }
        let body = self.items_of(body);
        MacroDef { name, params, body, deferred: None, span }
    }

    pub(super) fn check_new_param(&mut self, params: &[Ident], id: &Ident) {
        if let Some(first) = params.iter().find(|q| q.sym == id.sym) {
            let name = self.interner.name(id.sym).to_string();
            self.errors.push(
                Diagnostic::error("rayscene::syntax", format!("the parameter `{name}` is named twice"), id.span)
                    .with_label("named again here")
                    .with_note(first.span, "first named here"),
            );
        }
    }
}
