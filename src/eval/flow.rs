//! Declarations and control flow: `#declare`/`#local`, `#if`, `#ifdef`, `#while`,
//! `#for`, `#switch`, macros and the message directives.
//!
//! Runaway scenes end with a located error: every loop iteration counts against a
//! limit, a `#while` whose condition reads only variables its body never writes is
//! stopped after one iteration, and macro calls nest only so deep.

use std::rc::Rc;
use std::sync::Arc;

use super::context::ValueSink;
use super::expr::truthy;
use super::scope::Location;
use super::value::Value;
use super::{DeprecatedName, EvalResult, Evaluator, Sink, Stop, UNAVAILABLE_FUNCTION, Unavailable, error};
use crate::diag::{Diagnostic, Note, Span};
use crate::syntax::ast::{
    ArrayInit, BinaryOp, Block, CaseTest, Declare, Expr, ExprKind, For, Ident, If, IfDef, Item, ItemKind, MacroDef,
    MessageKind, Switch, UnaryOp, While,
};
use crate::syntax::intern::Symbol;
use crate::syntax::keywords::Builtin;

/// At most this many "while expanding macro" notes are attached to one error.
const MAX_TRACE: usize = 6;

/// Why a `#while` loop was found unable to end.
#[derive(Clone, Copy)]
enum Endless {
    /// An iteration, condition included, changed nothing that outlives it.
    NothingChanges,
    /// A straight-line body left every variable of the condition alone.
    ConditionUnchanged,
}

/// The code of the diagnostic `#error` raises; it stops the whole scene.
pub(crate) const ERROR_DIRECTIVE: &str = "rayscene::error_directive";

impl Evaluator<'_> {
    /// Records or clears the deprecation of a whole name just declared.
    fn mark_deprecated(&mut self, d: &Declare) -> EvalResult<()> {
        if !d.indices.is_empty() {
            return Ok(());
        }
        match &d.deprecated {
            Some(dep) => {
                let message = self.eval_string(&dep.message, "a deprecation message")?.to_string();
                let once = dep.once.then_some(false);
                self.deprecated.insert(d.name.sym, DeprecatedName { message, declared: d.name.span, once });
            }
            None if !self.deprecated.is_empty() => {
                self.deprecated.remove(&d.name.sym);
            }
            None => {}
        }
        Ok(())
    }

    /// The warning for a use of a deprecated name at `span`.
    pub(crate) fn warn_deprecated(&mut self, sym: Symbol, span: Span) {
        let Some(dep) = self.deprecated.get_mut(&sym) else { return };
        if dep.once == Some(true) {
            return;
        }
        if let Some(warned) = &mut dep.once {
            *warned = true;
        }
        let d = Diagnostic::warning("rayscene::deprecated", dep.message.clone(), span)
            .with_label("a deprecated name")
            .with_note(dep.declared, "declared deprecated here");
        self.warn(d);
    }

    pub(crate) fn declare(&mut self, d: &Declare) -> EvalResult<()> {
        // Float arithmetic (`#declare I = I + 1;`) skips building intermediate values.
        let value = match self.fast_float(&d.value).map(Value::Float).map_or_else(|| self.eval(&d.value), Ok) {
            Ok(v) => v,
            Err(e) => {
                // Later uses of the name stay silent instead of reporting it as unknown.
                if d.indices.is_empty() {
                    let _ = self.assign(d, Value::Poison);
                }
                // A function rayscene lacks is an error where it is used, not where a
                // library such as functions.inc declares it among many others.
                if let Stop::Error(diag) = &e
                    && diag.code == UNAVAILABLE_FUNCTION
                    && d.indices.is_empty()
                    && matches!(d.value.kind, ExprKind::Function(_))
                {
                    self.unavailable
                        .insert(d.name.sym, Unavailable { diagnostic: (**diag).clone(), declared: d.name.span });
                    return Ok(());
                }
                return Err(e);
            }
        };
        let needs_semicolon = matches!(value, Value::Float(_) | Value::Vector(_) | Value::Colour(_));
        if matches!(value, Value::Texture(_)) && d.indices.is_empty() {
            self.texture_declared = Some((d.name.sym, d.local));
        }
        self.assign(d, value)?;
        self.mark_deprecated(d)?;
        // As POV-Ray reads tokens, a macro whose value ends with `;` ends the declaration.
        let ended_by_macro = matches!(d.value.kind, ExprKind::MacroCall(..)) && self.macro_value_ended;
        if needs_semicolon && d.semicolon.is_none() && !ended_by_macro {
            let name = self.name(d.name.sym).to_string();
            return Err(Diagnostic::error(
                "rayscene::semicolon",
                format!("missing `;` after the value of `{name}`"),
                d.value.span.after(),
            )
            .with_label("add `;` here")
            .with_help("a `#declare` or `#local` of a float, vector or colour must end with `;`")
            .into());
        }
        Ok(())
    }

    /// `#declare T = texture { A } texture { B }`: the texture block right after a
    /// declared texture is a layer on top of it, as in POV-Ray.
    pub(crate) fn layer_declared_texture(&mut self, b: &Block) -> EvalResult<()> {
        let Some((sym, local)) = self.texture_declared else { return Ok(()) };
        let mut top = self.texture(b)?;
        if let Some(Value::Texture(below)) = self.scopes.get(sym) {
            top.under = Some(below.clone());
        }
        let value = Value::Texture(Rc::new(top));
        if local {
            self.scopes.local(sym, value);
        } else {
            self.scopes.declare(sym, value);
        }
        self.texture_declared = Some((sym, local));
        Ok(())
    }

    fn assign(&mut self, d: &Declare, value: Value) -> EvalResult<()> {
        if !d.indices.is_empty() {
            return self.assign_element(d.name, &d.indices, value);
        }
        if d.local {
            self.scopes.local(d.name.sym, value);
        } else {
            self.scopes.declare(d.name.sym, value);
        }
        Ok(())
    }

    pub(crate) fn run_if(&mut self, i: &If, sink: &mut dyn Sink) -> EvalResult<()> {
        for (cond, body) in &i.branches {
            if truthy(self.eval_float(cond)?) {
                return self.run(body, sink);
            }
        }
        match &i.otherwise {
            Some(body) => self.run(body, sink),
            None => Ok(()),
        }
    }

    pub(crate) fn run_ifdef(&mut self, i: &IfDef, sink: &mut dyn Sink) -> EvalResult<()> {
        let defined = if i.indices.is_empty() {
            self.scopes.get(i.name.sym).is_some()
        } else {
            self.element_defined(i.name, &i.indices.iter().collect::<Vec<_>>())?
        };
        if defined != i.negated {
            self.run(&i.then, sink)
        } else {
            match &i.otherwise {
                Some(body) => self.run(body, sink),
                None => Ok(()),
            }
        }
    }

    /// Two checks end a `#while` that can never finish, after its first fruitless
    /// iteration instead of at the iteration limit:
    /// - an iteration that changed nothing outliving it would repeat forever, since
    ///   evaluation is deterministic;
    /// - in a straight-line body (no nested control flow, macro call, `#include`,
    ///   `#break` or `#error`), which writes the same variables every time, an
    ///   iteration that left every variable of the condition unchanged leaves the
    ///   condition true forever.
    pub(crate) fn run_while(&mut self, w: &While, span: Span, sink: &mut dyn Sink) -> EvalResult<()> {
        let watched = watch_list(&w.cond, &w.body);
        loop {
            // The watch covers the condition too: a condition with side effects (`rand`,
            // a macro) changes state by itself.
            let watch = self.scopes.start_watch();
            let before = self.scopes.tick();
            let go = self.eval_float(&w.cond).map(truthy);
            if !go.as_ref().is_ok_and(|g| *g) {
                self.scopes.end_watch(watch);
                return go.map(|_| ());
            }
            self.count_iteration(span)?;
            let result = self.run(&w.body, sink);
            let changed_state = self.scopes.end_watch(watch);
            match result {
                Err(Stop::Break(_)) => return Ok(()),
                other => other?,
            }
            if !changed_state {
                let reads = watched.as_deref().unwrap_or(&[]);
                return Err(self.endless_while(w, reads.first().copied(), Endless::NothingChanges));
            }
            if let Some(syms) = watched.as_ref().filter(|s| !self.scopes.written_since(s, before)) {
                return Err(self.endless_while(w, syms.first().copied(), Endless::ConditionUnchanged));
            }
        }
    }

    fn endless_while(&self, w: &While, reads: Option<Symbol>, why: Endless) -> Stop {
        let d = Diagnostic::error("rayscene::endless_loop", "this `#while` loop never ends", w.cond.span);
        let reason = match why {
            Endless::NothingChanges => "the loop body changes nothing",
            Endless::ConditionUnchanged => "the loop body never changes it",
        };
        let d = match (reads, why) {
            (Some(s), _) => {
                let name = self.name(s);
                d.with_label(format!("the condition reads `{name}`, and {reason}"))
                    .with_help(format!("change `{name}` inside the loop, e.g. `#declare {name} = {name} + 1;`"))
            }
            (None, Endless::ConditionUnchanged) => d.with_label("this condition is always true"),
            (None, Endless::NothingChanges) => d.with_label(format!("this condition stays true: {reason}")),
        };
        d.with_help_if_none("add a `#break`, or make the condition test a variable the loop changes").into()
    }

    pub(crate) fn run_for(&mut self, f: &For, span: Span, sink: &mut dyn Sink) -> EvalResult<()> {
        let start = self.eval_float(&f.start)?;
        super::expr::finite(&[start], f.start.span)?;
        let end = self.eval_float(&f.end)?;
        super::expr::finite(&[end], f.end.span)?;
        let step = match &f.step {
            Some(s) => {
                let v = self.eval_float(s)?;
                super::expr::finite(&[v], s.span)?;
                if v == 0.0 {
                    return error("a `#for` step of 0 never reaches the end", s.span, "the step is zero")
                        .map_err(|e| e.with_help("use a positive step to count up, a negative one to count down"));
                }
                v
            }
            None => 1.0,
        };
        let var = f.var.sym;
        self.scopes.local(var, Value::Float(start));
        loop {
            let i = self.loop_variable(f)?;
            // The end is inclusive, with POV-Ray's 1e-10 slack.
            let done = if step > 0.0 { i > end + 1e-10 } else { i < end - 1e-10 };
            if done {
                return Ok(());
            }
            self.count_iteration(span)?;
            match self.run(&f.body, sink) {
                Err(Stop::Break(_)) => return Ok(()),
                other => other?,
            }
            let i = self.loop_variable(f)?;
            self.scopes.local(var, Value::Float(i + step));
        }
    }

    fn loop_variable(&self, f: &For) -> EvalResult<f64> {
        match self.scopes.get(f.var.sym) {
            Some(Value::Float(i)) => Ok(*i),
            _ => error(
                format!("the `#for` variable `{}` must stay a defined float", self.name(f.var.sym)),
                f.var.span,
                "changed by the loop body",
            ),
        }
    }

    pub(crate) fn count_iteration(&mut self, span: Span) -> EvalResult<()> {
        self.loop_iterations += 1;
        let max = self.options.limits.max_loop_iterations;
        if self.loop_iterations > max {
            return Err(Diagnostic::error("rayscene::loop_limit", format!("more than {max} loop iterations"), span)
                .with_label("this loop is still running")
                .with_help("check the loop's condition, or raise the limit with `--max-loop-iterations`")
                .into());
        }
        Ok(())
    }

    /// Cases fall through until `#break`, into `#else` too, as in POV-Ray.
    pub(crate) fn run_switch(&mut self, s: &Switch, sink: &mut dyn Sink) -> EvalResult<()> {
        let v = self.eval_float(&s.value)?;
        let mut matched = false;
        for clause in &s.clauses {
            if !matched {
                matched = match &clause.test {
                    CaseTest::Case(c) => (v - self.eval_float(c)?).abs() < 1e-10,
                    CaseTest::Range(lo, hi) => (self.eval_float(lo)?..=self.eval_float(hi)?).contains(&v),
                };
            }
            if matched {
                match self.run(&clause.body, sink) {
                    Err(Stop::Break(_)) => return Ok(()),
                    other => other?,
                }
            }
        }
        match &s.otherwise {
            Some(body) => match self.run(body, sink) {
                Err(Stop::Break(_)) => Ok(()),
                other => other,
            },
            None => Ok(()),
        }
    }

    /// Calls a macro in item position: its body runs in the caller's context, so a
    /// macro can emit objects, modifiers or finish settings wherever it is called.
    pub(crate) fn call_macro(&mut self, name: Ident, args: &[Expr], span: Span, sink: &mut dyn Sink) -> EvalResult<()> {
        let def = self.lookup_macro(name)?;
        // One argument short, with an object followed by a signed value and no comma
        // between them (`Align(Centre(T) -y, P)`): POV-Ray reads tokens, so the object
        // ends its argument and the sign starts the next. Tried only in that case.
        let split = args.len() + 1 == def.params.len() && args.iter().any(signed_tail);
        let count = if split { def.params.len() } else { args.len() };
        self.check_macro_call(&def, name, count, span)?;
        let bound = self.bind_arguments(&def, args, split)?;
        if bound.len() != def.params.len() {
            return Err(self.arity_error(&def, name, args.len(), span));
        }
        self.scopes.push_frame();
        for (sym, slot) in bound {
            self.scopes.bind(sym, slot);
        }
        self.macro_depth += 1;
        let result = match &def.deferred {
            Some((span, text)) => self.run_deferred_body(*span, text, sink),
            None => self.run(&def.body, sink),
        };
        self.macro_depth -= 1;
        self.scopes.pop_frame();
        match result {
            // `#break` in a macro body returns from the macro.
            Ok(()) | Err(Stop::Break(_)) => Ok(()),
            Err(Stop::Error(mut d)) => {
                let label = format!("while expanding macro `{}` called here", self.name(name.sym));
                push_trace(&mut d.notes, span, label);
                Err(Stop::Error(d))
            }
            Err(Stop::Poisoned) => Err(Stop::Poisoned),
        }
    }

    fn lookup_macro(&self, name: Ident) -> EvalResult<Arc<MacroDef>> {
        match self.scopes.get(name.sym) {
            Some(Value::Macro(m)) => Ok(m.clone()),
            Some(Value::Poison) => match self.unavailable.get(&name.sym) {
                Some(u) => Err(u.used_at(name.span).into()),
                None => Err(Stop::Poisoned),
            },
            Some(other) => error(
                format!("`{}` is {}, not a macro", self.name(name.sym), other.type_name()),
                name.span,
                "called here",
            ),
            None => Err(self.undefined(name.sym, name.span)),
        }
    }

    fn arity_error(&self, def: &MacroDef, name: Ident, arg_count: usize, span: Span) -> Stop {
        let n = def.params.len();
        Diagnostic::error(
            "rayscene::arity",
            format!(
                "macro `{}` takes {n} argument{}, found {arg_count}",
                self.name(name.sym),
                if n == 1 { "" } else { "s" },
            ),
            span,
        )
        .with_label("called here")
        .with_note(def.name.span, "defined here")
        .into()
    }

    /// The argument count, and the limits on calls in total and on nesting; counts the call.
    fn check_macro_call(&mut self, def: &MacroDef, name: Ident, arg_count: usize, span: Span) -> EvalResult<()> {
        if arg_count != def.params.len() {
            return Err(self.arity_error(def, name, arg_count, span));
        }
        self.macro_calls += 1;
        let calls = self.options.limits.max_macro_calls;
        if self.macro_calls > calls {
            return Err(Diagnostic::error("rayscene::macro_limit", format!("more than {calls} macro calls"), span)
                .with_label("this call is one too many")
                .with_help("a macro that calls itself twice doubles its work at every level; raise the limit with `--max-macro-calls`")
                .into());
        }
        let max = self.options.limits.max_macro_depth;
        if self.macro_depth >= max {
            return Err(Diagnostic::error(
                "rayscene::recursion",
                format!("macro calls nested more than {max} deep"),
                span,
            )
            .with_label(format!("`{}` is called here again", self.name(name.sym)))
            .with_help("a recursive macro needs a condition that stops it, e.g. `#if (N > 0) ... #end`")
            .into());
        }
        Ok(())
    }

    /// Arguments are evaluated in the caller's scope. A bare identifier is passed by
    /// reference (its location), anything else by value.
    /// With `split`, the first argument `A - v` or `A + v` whose A is an object is
    /// passed as two arguments, A and `-v` (or `v`).
    fn bind_arguments(
        &mut self,
        def: &MacroDef,
        args: &[Expr],
        mut split: bool,
    ) -> EvalResult<Vec<(Symbol, Result<Value, Location>)>> {
        let mut bound = Vec::with_capacity(def.params.len());
        let mut params = def.params.iter();
        for arg in args {
            let Some(param) = params.next() else { break };
            if split && let ExprKind::Binary(op @ (BinaryOp::Sub | BinaryOp::Add), a, b) = &arg.kind {
                let left = self.eval(a)?;
                let right = self.eval(b)?;
                if matches!(left, Value::Object(_))
                    && let Some(next) = params.next()
                {
                    let right =
                        if *op == BinaryOp::Sub { super::expr::unary(UnaryOp::Neg, right, b.span)? } else { right };
                    bound.push((param.sym, Ok(left)));
                    bound.push((next.sym, Ok(right)));
                    split = false;
                    continue;
                }
                bound.push((param.sym, Ok(self.binary(*op, left, right, a.span, b.span)?)));
                continue;
            }
            let slot = match arg.kind {
                ExprKind::Ident(sym) => match self.scopes.find(sym) {
                    Some(loc) => Err(loc),
                    None => return Err(self.undefined(sym, arg.span)),
                },
                _ => Ok(self.eval(arg)?),
            };
            bound.push((param.sym, slot));
        }
        Ok(bound)
    }
}

/// `A - v` or `A + v` with A a name or a macro call, which could be an object.
fn signed_tail(arg: &Expr) -> bool {
    matches!(&arg.kind, ExprKind::Binary(BinaryOp::Sub | BinaryOp::Add, a, _)
        if matches!(a.kind, ExprKind::Ident(_) | ExprKind::MacroCall(..)))
}

impl Evaluator<'_> {
    /// Calls a macro in expression position; its body must produce exactly one value.
    pub(crate) fn macro_value(&mut self, name: Ident, args: &[Expr], span: Span) -> EvalResult<Value> {
        let mut sink = ValueSink::default();
        self.call_macro(name, args, span, &mut sink)?;
        self.macro_value_ended = sink.ended;
        match sink.value {
            Some(v) => Ok(v),
            None => error(format!("macro `{}` produces no value", self.name(name.sym)), span, "used as a value here")
                .map_err(|e| e.with_help("end the macro body with the value, e.g. `#macro Sq(A) (A*A) #end`")),
        }
    }

    pub(crate) fn message(&mut self, kind: MessageKind, e: &Expr, span: Span) -> EvalResult<()> {
        let text = self.eval_string(e, "a message string")?;
        // A diagnostic always says something, even when the scene's message is empty.
        let text = match kind {
            MessageKind::Warning if text.is_empty() => "(`#warning` with an empty message)".into(),
            MessageKind::Error if text.is_empty() => "(`#error` with an empty message)".into(),
            _ => text,
        };
        match kind {
            MessageKind::Debug => self.debug(&text),
            MessageKind::Warning => self.warn(
                Diagnostic::warning("rayscene::warning_directive", text.to_string(), span).with_label("#warning"),
            ),
            MessageKind::Error => {
                return Err(Diagnostic::error(ERROR_DIRECTIVE, text.to_string(), span)
                    .with_label("the scene stopped here with `#error`")
                    .into());
            }
        }
        Ok(())
    }
}

/// Adds a call-site note, folding a repeat of the same call (recursion) into a count.
fn push_trace(notes: &mut Vec<Note>, span: Span, label: String) {
    if let Some(last) = notes.last_mut().filter(|n| n.span == span && n.label.starts_with(&label)) {
        let count =
            last.label[label.len()..].trim_start_matches(" (").split(' ').next().and_then(|n| n.parse::<u32>().ok());
        last.label = format!("{label} ({} times)", count.unwrap_or(1) + 1);
    } else if notes.len() < MAX_TRACE {
        notes.push(Note { span, label });
    }
}

/// `#debug` output is kept up to this size; a loop printing forever must not exhaust
/// memory.
const MAX_DEBUG_OUTPUT: usize = 1 << 20;

impl Evaluator<'_> {
    fn debug(&mut self, text: &str) {
        let out = &mut self.out.debug;
        if out.len() >= MAX_DEBUG_OUTPUT {
            return;
        }
        if out.len() + text.len() > MAX_DEBUG_OUTPUT {
            let cut = (0..=MAX_DEBUG_OUTPUT - out.len()).rev().find(|&i| text.is_char_boundary(i)).unwrap_or(0);
            out.push_str(&text[..cut]);
            out.push_str("\n[#debug output truncated at 1 MiB]\n");
        } else {
            out.push_str(text);
        }
    }
}

/// The variables a `#while` condition reads, when the loop can only end through them
/// and every iteration does the same writes: a condition without its own state (no
/// macro, no `rand`) and a straight-line body (no `#if`, `#switch`, nested loop, macro
/// call, `#include`, `#break` or `#error`). Then an iteration that leaves those
/// variables alone leaves them alone for ever. `None` otherwise.
fn watch_list(cond: &Expr, body: &[Item]) -> Option<Vec<Symbol>> {
    let mut syms = Vec::new();
    if !collect_idents(cond, &mut syms) || !body.iter().all(straight_line) {
        return None;
    }
    Some(syms)
}

fn collect_idents(e: &Expr, out: &mut Vec<Symbol>) -> bool {
    let all = |items: &[Expr], out: &mut Vec<Symbol>| items.iter().all(|x| collect_idents(x, out));
    match &e.kind {
        ExprKind::Ident(s) => {
            out.push(*s);
            true
        }
        ExprKind::Number(_) | ExprKind::Str(_) | ExprKind::Const(_) => true,
        ExprKind::Vector(items) => all(items, out),
        ExprKind::Unary(_, a) | ExprKind::Member(a, _) | ExprKind::ColourModel(_, a) => collect_idents(a, out),
        ExprKind::Binary(_, a, b) => collect_idents(a, out) && collect_idents(b, out),
        ExprKind::Ternary(a, b, c) => collect_idents(a, out) && collect_idents(b, out) && collect_idents(c, out),
        ExprKind::Call(Builtin::Rand | Builtin::Seed, _) => false,
        ExprKind::Call(_, args) => all(args, out),
        ExprKind::Colour(base, channels) => {
            base.as_deref().is_none_or(|b| collect_idents(b, out))
                && channels.iter().all(|(_, v)| collect_idents(v, out))
        }
        ExprKind::Index(a, i) => collect_idents(a, out) && collect_idents(i, out),
        ExprKind::IfValue(v) => {
            v.branches.iter().all(|(c, value)| collect_idents(c, out) && collect_idents(value, out))
                && v.otherwise.as_ref().is_none_or(|value| collect_idents(value, out))
        }
        ExprKind::MacroCall(..)
        | ExprKind::Block(_)
        | ExprKind::Function(_)
        | ExprKind::Array(_)
        | ExprKind::IncludeValue(_) => false,
    }
}

/// Whether `item` does the same thing every time it runs, as far as which variables it
/// writes: declarations and objects whose values call no macro.
fn straight_line(item: &Item) -> bool {
    match &item.kind {
        ItemKind::Declare(d) => !calls_macro(&d.value),
        ItemKind::Undef(_) | ItemKind::Version(_) => true,
        ItemKind::Message(kind, e) => *kind != MessageKind::Error && !calls_macro(e),
        ItemKind::Value(e) => !calls_macro(e),
        ItemKind::Block(b) => b.items.iter().all(straight_line),
        ItemKind::Setting(s) => !s.args.iter().any(calls_macro),
        ItemKind::Transform(_, e) => !calls_macro(e),
        ItemKind::MapEntry(m) => !calls_macro(&m.key) && m.items.iter().all(straight_line),
        _ => false,
    }
}

fn calls_macro(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::MacroCall(..) => true,
        ExprKind::Number(_) | ExprKind::Str(_) | ExprKind::Ident(_) | ExprKind::Const(_) => false,
        ExprKind::Vector(items) | ExprKind::Call(_, items) => items.iter().any(calls_macro),
        ExprKind::Unary(_, a) | ExprKind::Member(a, _) | ExprKind::ColourModel(_, a) => calls_macro(a),
        ExprKind::Binary(_, a, b) => calls_macro(a) || calls_macro(b),
        ExprKind::Ternary(a, b, c) => calls_macro(a) || calls_macro(b) || calls_macro(c),
        ExprKind::Colour(base, channels) => {
            base.as_deref().is_some_and(calls_macro) || channels.iter().any(|(_, v)| calls_macro(v))
        }
        ExprKind::Block(b) => !b.items.iter().all(straight_line),
        ExprKind::Index(a, i) => calls_macro(a) || calls_macro(i),
        // A function's body runs later, when it is called.
        ExprKind::Function(_) => false,
        ExprKind::IfValue(v) => {
            v.branches.iter().any(|(c, value)| calls_macro(c) || calls_macro(value))
                || v.otherwise.as_ref().is_some_and(calls_macro)
        }
        // The file may do anything.
        ExprKind::IncludeValue(_) => true,
        ExprKind::Array(a) => {
            a.dims.iter().flatten().any(calls_macro) || a.init.as_ref().is_some_and(array_calls_macro)
        }
    }
}

fn array_calls_macro(init: &ArrayInit) -> bool {
    match init {
        ArrayInit::Value(e) => calls_macro(e),
        ArrayInit::List(items, _) => items.iter().any(array_calls_macro),
    }
}
