//! Renumbering the names in a tree built with another [`Interner`](super::intern::Interner).
//!
//! A stretch of a file read on a worker thread is lowered with that thread's own names
//! table; before its items are used, every symbol in them is replaced by the symbol the
//! same name has in the scene's table. The matches below name every variant and the
//! patterns every field, so a new kind of node, or a new field, cannot be forgotten
//! here.

use std::sync::Arc;

use super::ast::*;
use super::intern::Symbol;

/// Replaces every symbol `s` in `items` by `to[s.index()]`.
pub fn remap_items(items: &mut [Item], to: &[Symbol]) {
    let remap = Remap { to };
    for item in items {
        remap.item(item);
    }
}

struct Remap<'a> {
    to: &'a [Symbol],
}

impl Remap<'_> {
    fn symbol(&self, s: &mut Symbol) {
        *s = self.to[s.index()];
    }

    fn ident(&self, id: &mut Ident) {
        let Ident { sym, span: _ } = id;
        self.symbol(sym);
    }

    fn items(&self, items: &mut [Item]) {
        for item in items {
            self.item(item);
        }
    }

    fn item(&self, item: &mut Item) {
        let Item { kind, span: _ } = item;
        match kind {
            ItemKind::Declare(d) => {
                let Declare { local: _, name, indices, value, semicolon: _, deprecated } = &mut **d;
                if let Some(d) = deprecated {
                    self.expr(&mut d.message);
                }
                self.ident(name);
                self.exprs(indices);
                self.expr(value);
            }
            ItemKind::Undef(id) => self.ident(id),
            ItemKind::Version(e) | ItemKind::Include(e) | ItemKind::Message(_, e) | ItemKind::Value(e) => self.expr(e),
            ItemKind::Transform(_, e) => self.expr(e),
            ItemKind::If(i) => {
                let If { branches, otherwise } = &mut **i;
                for (cond, body) in branches {
                    self.expr(cond);
                    self.items(body);
                }
                self.optional_items(otherwise);
            }
            ItemKind::IfDef(i) => {
                let IfDef { negated: _, name, indices, then, otherwise } = &mut **i;
                self.ident(name);
                self.exprs(indices);
                self.items(then);
                self.optional_items(otherwise);
            }
            ItemKind::While(w) => {
                let While { cond, body } = &mut **w;
                self.expr(cond);
                self.items(body);
            }
            ItemKind::For(f) => {
                let For { var, start, end, step, body } = &mut **f;
                self.ident(var);
                self.expr(start);
                self.expr(end);
                if let Some(step) = step {
                    self.expr(step);
                }
                self.items(body);
            }
            ItemKind::Switch(s) => {
                let Switch { value, clauses, otherwise } = &mut **s;
                self.expr(value);
                for SwitchClause { test, span: _, body } in clauses {
                    match test {
                        CaseTest::Case(e) => self.expr(e),
                        CaseTest::Range(a, b) => {
                            self.expr(a);
                            self.expr(b);
                        }
                    }
                    self.items(body);
                }
                self.optional_items(otherwise);
            }
            ItemKind::Break | ItemKind::ValueEnd => {}
            ItemKind::Macro(def) => {
                let def = Arc::get_mut(def).expect("a freshly lowered macro has no other owner");
                let MacroDef { name, params, body, deferred: _, span: _ } = def;
                self.ident(name);
                for p in params {
                    self.ident(p);
                }
                self.items(body);
            }
            ItemKind::Default(items) => self.items(items),
            ItemKind::Fopen(f) => {
                let Fopen { name, path, mode: _ } = &mut **f;
                self.ident(name);
                self.expr(path);
            }
            ItemKind::Fclose(name) => self.ident(name),
            ItemKind::Read(r) => {
                let Read { file, targets } = &mut **r;
                self.ident(file);
                for (name, indices) in targets {
                    self.ident(name);
                    self.exprs(indices);
                }
            }
            ItemKind::Write(w) => {
                let Write { file, values } = &mut **w;
                self.ident(file);
                for (_, e) in values {
                    self.expr(e);
                }
            }
            ItemKind::Block(b) => self.block(b),
            ItemKind::Deferred(_) => {}
            // Numbers only: no names.
            ItemKind::NumberList(_) => {}
            ItemKind::Setting(s) => {
                let Setting { kw: _, keyword_span: _, albedo: _, args } = s;
                self.exprs(args);
            }
            ItemKind::MapEntry(m) => {
                let MapEntry { key, items } = &mut **m;
                self.expr(key);
                self.items(items);
            }
        }
    }

    fn optional_items(&self, items: &mut Option<Vec<Item>>) {
        if let Some(items) = items {
            self.items(items);
        }
    }

    fn block(&self, b: &mut Block) {
        let Block { kw: _, keyword: _, items, span: _ } = b;
        self.items(items);
    }

    fn exprs(&self, exprs: &mut [Expr]) {
        for e in exprs {
            self.expr(e);
        }
    }

    fn expr(&self, e: &mut Expr) {
        let Expr { kind, span: _ } = e;
        match kind {
            ExprKind::Number(_) | ExprKind::Str(_) | ExprKind::Const(_) => {}
            ExprKind::Ident(s) => self.symbol(s),
            ExprKind::Vector(parts) | ExprKind::Call(_, parts) => self.exprs(parts),
            ExprKind::Unary(_, a) | ExprKind::Member(a, _) | ExprKind::ColourModel(_, a) => self.expr(a),
            ExprKind::Binary(_, a, b) => {
                self.expr(a);
                self.expr(b);
            }
            ExprKind::Ternary(c, a, b) => {
                self.expr(c);
                self.expr(a);
                self.expr(b);
            }
            ExprKind::MacroCall(name, args) => {
                self.ident(name);
                self.exprs(args);
            }
            ExprKind::Colour(base, channels) => {
                if let Some(base) = base {
                    self.expr(base);
                }
                for (_, value) in channels {
                    self.expr(value);
                }
            }
            ExprKind::Block(b) => self.block(b),
            ExprKind::Index(a, i) => {
                self.expr(a);
                self.expr(i);
            }
            ExprKind::Function(f) => {
                let FunctionDef { size, params, body } = &mut **f;
                if let Some((w, h)) = size {
                    self.expr(w);
                    self.expr(h);
                }
                for p in params.iter_mut().flatten() {
                    self.ident(p);
                }
                self.expr(body);
            }
            ExprKind::IfValue(v) => {
                for (c, value) in &mut v.branches {
                    self.expr(c);
                    self.expr(value);
                }
                if let Some(value) = &mut v.otherwise {
                    self.expr(value);
                }
            }
            ExprKind::IncludeValue(name) => self.expr(name),
            ExprKind::Array(a) => {
                let ArrayLit { dims, init } = &mut **a;
                for d in dims.iter_mut().flatten() {
                    self.expr(d);
                }
                if let Some(init) = init {
                    self.array_init(init);
                }
            }
        }
    }

    fn array_init(&self, init: &mut ArrayInit) {
        match init {
            ArrayInit::Value(e) => self.expr(e),
            ArrayInit::List(items, _) => {
                for i in items {
                    self.array_init(i);
                }
            }
        }
    }
}
