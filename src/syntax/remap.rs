//! Renumbering the names in a tree built with another [`Interner`](super::intern::Interner).
//!
//! A stretch of a file read on a worker thread is lowered with that thread's own names
//! table; before its items are used, every symbol in them is replaced by the symbol the
//! same name has in the scene's table. The matches below name every variant, so a new
//! kind of node cannot be forgotten here.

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
        self.symbol(&mut id.sym);
    }

    fn items(&self, items: &mut [Item]) {
        for item in items {
            self.item(item);
        }
    }

    fn item(&self, item: &mut Item) {
        match &mut item.kind {
            ItemKind::Declare(d) => {
                self.ident(&mut d.name);
                self.expr(&mut d.value);
            }
            ItemKind::Undef(id) => self.ident(id),
            ItemKind::Version(e) | ItemKind::Include(e) | ItemKind::Message(_, e) | ItemKind::Value(e) => self.expr(e),
            ItemKind::Transform(_, e) => self.expr(e),
            ItemKind::If(i) => {
                for (cond, body) in &mut i.branches {
                    self.expr(cond);
                    self.items(body);
                }
                if let Some(body) = &mut i.otherwise {
                    self.items(body);
                }
            }
            ItemKind::IfDef(i) => {
                self.ident(&mut i.name);
                self.items(&mut i.then);
                if let Some(body) = &mut i.otherwise {
                    self.items(body);
                }
            }
            ItemKind::While(w) => {
                self.expr(&mut w.cond);
                self.items(&mut w.body);
            }
            ItemKind::For(f) => {
                self.ident(&mut f.var);
                self.expr(&mut f.start);
                self.expr(&mut f.end);
                if let Some(step) = &mut f.step {
                    self.expr(step);
                }
                self.items(&mut f.body);
            }
            ItemKind::Switch(s) => {
                self.expr(&mut s.value);
                for clause in &mut s.clauses {
                    match &mut clause.test {
                        CaseTest::Case(e) => self.expr(e),
                        CaseTest::Range(a, b) => {
                            self.expr(a);
                            self.expr(b);
                        }
                    }
                    self.items(&mut clause.body);
                }
                if let Some(body) = &mut s.otherwise {
                    self.items(body);
                }
            }
            ItemKind::Break => {}
            ItemKind::Macro(def) => {
                let def = Arc::get_mut(def).expect("a freshly lowered macro has no other owner");
                self.ident(&mut def.name);
                for p in &mut def.params {
                    self.ident(p);
                }
                self.items(&mut def.body);
            }
            ItemKind::Block(b) => self.block(b),
            ItemKind::Checker(entries) => self.exprs(entries),
            ItemKind::Setting(s) => self.exprs(&mut s.args),
        }
    }

    fn block(&self, b: &mut Block) {
        self.exprs(&mut b.params);
        self.items(&mut b.items);
    }

    fn exprs(&self, exprs: &mut [Expr]) {
        for e in exprs {
            self.expr(e);
        }
    }

    fn expr(&self, e: &mut Expr) {
        match &mut e.kind {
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
        }
    }
}
