//! A deterministic text form of the AST, for `rayscene dump --ast` and parser snapshot
//! tests. One item per line, nested items indented, each item with its byte range;
//! expressions are printed fully parenthesised so that precedence is visible.

use std::fmt::Write;

use super::ast::*;
use super::intern::Interner;

pub fn print(ast: &Ast, names: &Interner) -> String {
    let mut p = Printer { out: String::new(), names, depth: 0 };
    p.items(&ast.items);
    p.out
}

struct Printer<'a> {
    out: String,
    names: &'a Interner,
    depth: usize,
}

impl Printer<'_> {
    fn line(&mut self, item: &Item, text: String) {
        let indent = "  ".repeat(self.depth);
        let _ = writeln!(self.out, "{indent}{text}  @{}..{}", item.span.start, item.span.end);
    }

    fn label(&mut self, text: &str) {
        let indent = "  ".repeat(self.depth);
        let _ = writeln!(self.out, "{indent}{text}");
    }

    fn nested(&mut self, items: &[Item]) {
        self.depth += 1;
        self.items(items);
        self.depth -= 1;
    }

    fn items(&mut self, items: &[Item]) {
        for item in items {
            self.item(item);
        }
    }

    fn item(&mut self, item: &Item) {
        match &item.kind {
            ItemKind::Declare(d) => {
                let kw = if d.local { "#local" } else { "#declare" };
                let semi = if d.semicolon.is_some() { ";" } else { " (no `;`)" };
                let value = self.expr(&d.value);
                let indices: String = d.indices.iter().map(|i| format!("[{}]", self.expr(i))).collect();
                let deprecated = d
                    .deprecated
                    .as_ref()
                    .map(|d| format!("deprecated {}{} ", if d.once { "once " } else { "" }, self.expr(&d.message)))
                    .unwrap_or_default();
                self.line(item, format!("{kw} {deprecated}{}{indices} = {value}{semi}", self.names.name(d.name.sym)));
                self.block_body(&d.value);
            }
            ItemKind::Undef(id) => self.line(item, format!("#undef {}", self.names.name(id.sym))),
            ItemKind::Version(e) => {
                let t = format!("#version {}", self.expr(e));
                self.line(item, t)
            }
            ItemKind::Include(e) => {
                let t = format!("#include {}", self.expr(e));
                self.line(item, t)
            }
            ItemKind::Message(kind, e) => {
                let t = format!("#{} {}", format!("{kind:?}").to_lowercase(), self.expr(e));
                self.line(item, t)
            }
            ItemKind::If(i) => self.if_item(item, i),
            ItemKind::IfDef(i) => {
                let kw = if i.negated { "#ifndef" } else { "#ifdef" };
                let indices: String = i.indices.iter().map(|e| format!("[{}]", self.expr(e))).collect();
                self.line(item, format!("{kw} ({}{indices})", self.names.name(i.name.sym)));
                self.nested(&i.then);
                if let Some(o) = &i.otherwise {
                    self.label("#else");
                    self.nested(o);
                }
            }
            ItemKind::While(w) => {
                let t = format!("#while {}", self.expr(&w.cond));
                self.line(item, t);
                self.nested(&w.body);
            }
            ItemKind::For(f) => {
                let step = f.step.as_ref().map(|s| format!(", {}", self.expr(s))).unwrap_or_default();
                let t = format!(
                    "#for ({}, {}, {}{step})",
                    self.names.name(f.var.sym),
                    self.expr(&f.start),
                    self.expr(&f.end)
                );
                self.line(item, t);
                self.nested(&f.body);
            }
            ItemKind::Switch(s) => self.switch_item(item, s),
            ItemKind::Break => self.line(item, "#break".into()),
            ItemKind::ValueEnd => self.line(item, ";".into()),
            ItemKind::Macro(m) => {
                let params: Vec<&str> = m.params.iter().map(|p| self.names.name(p.sym)).collect();
                self.line(item, format!("#macro {}({})", self.names.name(m.name.sym), params.join(", ")));
                self.nested(&m.body);
            }
            ItemKind::Default(items) => {
                self.line(item, "#default".into());
                self.nested(items);
            }
            ItemKind::Fopen(f) => {
                let t = format!("#fopen {} {} {:?}", self.names.name(f.name.sym), self.expr(&f.path), f.mode);
                self.line(item, t)
            }
            ItemKind::Fclose(id) => self.line(item, format!("#fclose {}", self.names.name(id.sym))),
            ItemKind::Read(r) => {
                let targets: Vec<String> = r
                    .targets
                    .iter()
                    .map(|(id, ix)| {
                        let ix: String = ix.iter().map(|e| format!("[{}]", self.expr(e))).collect();
                        format!("{}{ix}", self.names.name(id.sym))
                    })
                    .collect();
                self.line(item, format!("#read ({}, {})", self.names.name(r.file.sym), targets.join(", ")));
            }
            ItemKind::Write(w) => {
                let values: Vec<String> = w
                    .values
                    .iter()
                    .map(|(word, e)| word.map_or_else(|| self.expr(e), |t| format!("{} {}", t.text(), self.expr(e))))
                    .collect();
                let t = format!("#write ({}, {})", self.names.name(w.file.sym), values.join(", "));
                self.line(item, t)
            }
            ItemKind::Deferred(_) => self.line(item, "(kept as text until its conditions are known)".into()),
            ItemKind::NumberList(l) => self.line(item, format!("{} ({} numbers and vectors)", l.kw.text(), l.len)),
            ItemKind::Block(b) => {
                self.line(item, b.kw.text().to_string());
                self.nested(&b.items);
            }
            ItemKind::Transform(op, e) => {
                let t = format!("{} {}", op.text(), self.expr(e));
                self.line(item, t)
            }
            ItemKind::Setting(s) => {
                let args: Vec<String> = s.args.iter().map(|a| self.expr(a)).collect();
                let albedo = if s.albedo { " albedo" } else { "" };
                let sep = if args.is_empty() { "" } else { " " };
                self.line(item, format!("{}{albedo}{sep}{}", s.kw.text(), args.join(", ")));
                for a in &s.args {
                    self.depth += 1;
                    self.block_body(a);
                    self.depth -= 1;
                }
            }
            ItemKind::MapEntry(m) => {
                let t = format!("[{}]", self.expr(&m.key));
                self.line(item, t);
                self.nested(&m.items);
            }
            ItemKind::Value(e) => {
                let t = format!("value {}", self.expr(e));
                self.line(item, t);
                self.block_body(e);
            }
        }
    }

    fn if_item(&mut self, item: &Item, i: &If) {
        for (n, (cond, body)) in i.branches.iter().enumerate() {
            let kw = if n == 0 { "#if" } else { "#elseif" };
            let t = format!("{kw} {}", self.expr(cond));
            if n == 0 {
                self.line(item, t)
            } else {
                self.label(&t)
            }
            self.nested(body);
        }
        if let Some(o) = &i.otherwise {
            self.label("#else");
            self.nested(o);
        }
    }

    fn switch_item(&mut self, item: &Item, s: &Switch) {
        let t = format!("#switch {}", self.expr(&s.value));
        self.line(item, t);
        for c in &s.clauses {
            let head = match &c.test {
                CaseTest::Case(v) => format!("#case {}", self.expr(v)),
                CaseTest::Range(a, b) => format!("#range {}, {}", self.expr(a), self.expr(b)),
            };
            self.label(&head);
            self.nested(&c.body);
        }
        if let Some(o) = &s.otherwise {
            self.label("#else");
            self.nested(o);
        }
    }

    /// The items of a block used as a value, printed under the line that names it.
    fn block_body(&mut self, e: &Expr) {
        match &e.kind {
            ExprKind::Block(b) => self.nested(&b.items),
            ExprKind::Function(f) => self.block_body(&f.body),
            _ => {}
        }
    }

    fn expr(&self, e: &Expr) -> String {
        match &e.kind {
            ExprKind::Number(n) => format_number(*n),
            ExprKind::Str(s) => format!("{s:?}"),
            ExprKind::Ident(sym) => self.names.name(*sym).to_string(),
            ExprKind::Const(c) => c.text().to_string(),
            ExprKind::Vector(items) => format!("<{}>", self.list(items)),
            ExprKind::Unary(op, a) => format!("({}{})", op.text(), self.expr(a)),
            ExprKind::Binary(op, a, b) => format!("({} {} {})", self.expr(a), op.text(), self.expr(b)),
            ExprKind::Ternary(c, a, b) => format!("({} ? {} : {})", self.expr(c), self.expr(a), self.expr(b)),
            ExprKind::Member(a, m) => format!("{}.{}", self.expr(a), m.text()),
            ExprKind::Call(f, args) => format!("{}({})", f.text(), self.list(args)),
            ExprKind::MacroCall(name, args) => format!("{}({})", self.names.name(name.sym), self.list(args)),
            ExprKind::Colour(base, channels) => {
                let mut parts: Vec<String> = base.iter().map(|b| self.expr(b)).collect();
                parts.extend(channels.iter().map(|(c, v)| format!("{} {}", c.text(), self.expr(v))));
                format!("color({})", parts.join(" "))
            }
            ExprKind::ColourModel(m, v) => format!("{}({})", m.text(), self.expr(v)),
            ExprKind::Block(b) => format!("{{{}}}", b.kw.text()),
            ExprKind::Index(a, i) => format!("{}[{}]", self.expr(a), self.expr(i)),
            ExprKind::Function(f) => {
                let size =
                    f.size.as_ref().map(|(w, h)| format!(" {}, {}", self.expr(w), self.expr(h))).unwrap_or_default();
                let params = f
                    .params
                    .as_ref()
                    .map(|p| format!("({})", p.iter().map(|i| self.names.name(i.sym)).collect::<Vec<_>>().join(", ")))
                    .unwrap_or_default();
                format!("function{size}{params} {{ {} }}", self.expr(&f.body))
            }
            ExprKind::IfValue(v) => {
                let mut out = String::new();
                for (i, (c, value)) in v.branches.iter().enumerate() {
                    let word = if i == 0 { "#if" } else { "#elseif" };
                    out += &format!("{word} ({}) {} ", self.expr(c), self.expr(value));
                }
                if let Some(value) = &v.otherwise {
                    out += &format!("#else {} ", self.expr(value));
                }
                out + "#end"
            }
            ExprKind::IncludeValue(name) => format!("#include {}", self.expr(name)),
            ExprKind::Array(a) => {
                let dims: String = a
                    .dims
                    .iter()
                    .map(|d| format!("[{}]", d.as_ref().map(|e| self.expr(e)).unwrap_or_default()))
                    .collect();
                let init = a.init.as_ref().map(|i| format!(" {}", self.array_init(i))).unwrap_or_default();
                format!("array{dims}{init}")
            }
        }
    }

    fn array_init(&self, init: &ArrayInit) -> String {
        match init {
            ArrayInit::Value(e) => self.expr(e),
            ArrayInit::List(items, _) => {
                format!("{{{}}}", items.iter().map(|i| self.array_init(i)).collect::<Vec<_>>().join(", "))
            }
        }
    }

    fn list(&self, items: &[Expr]) -> String {
        items.iter().map(|e| self.expr(e)).collect::<Vec<_>>().join(", ")
    }
}

/// Shortest text that reads back as the same float.
pub fn format_number(n: f64) -> String {
    if n == n.trunc() && n.abs() < 1e15 { format!("{}", n as i64) } else { format!("{n}") }
}
