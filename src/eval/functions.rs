//! Compiling `function { ... }` to the stack code of [`crate::function`], and calling
//! functions from the scene language.
//!
//! The function language is the expression language over floats: the parameters (`x`,
//! `y`, `z` unless named; `u` and `v` stand for `x` and `y`), numbers, declared floats
//! (their value when the function is declared), the maths built-ins, `select`, `sum`
//! and `prod`, and calls of other functions. `function { internal(N) }` names one of
//! the built-in functions of `functions.inc`.

use std::collections::HashMap;
use std::sync::Arc;

use super::value::Value;
use super::{EvalResult, Evaluator, error};
use crate::diag::Span;
use crate::function::{BinOp, Builder, F1, F2, Function, GREY, Op, Returns, internal};
use crate::scene::build::{StandalonePigment, over_budget, standalone_pattern};
use crate::scene::graph::Pigment;
use crate::syntax::ast::{BinaryOp, Expr, ExprKind, FunctionDef, Ident, UnaryOp};
use crate::syntax::intern::Symbol;
use crate::syntax::keywords::Kw;
use crate::syntax::keywords::{Builtin, Constant, Member};

/// Arguments a function may take.
const MAX_PARAMS: usize = 32;

/// Nested function-language expressions, bounded like the interpreter's.
const MAX_DEPTH: usize = 256;

impl Evaluator<'_> {
    /// `function [(params)] { body }` as a value.
    pub(crate) fn function_value(&mut self, def: &FunctionDef, span: Span) -> EvalResult<Value> {
        if let ExprKind::Call(Builtin::Internal, args) = &def.body.kind {
            return self.internal_function(args, span);
        }
        if let ExprKind::Block(b) = &def.body.kind {
            return self.native_function(b, span);
        }
        let params = match &def.params {
            Some(p) => p.clone(),
            None => Vec::new(),
        };
        if params.len() > MAX_PARAMS {
            return error(format!("a function takes at most {MAX_PARAMS} parameters"), span, "too many");
        }
        let arity = if def.params.is_some() { params.len() } else { 3 };
        let mut c =
            Compiler { params, named: def.params.is_some(), b: Builder::default(), locals: HashMap::new(), depth: 0 };
        c.expr(self, &def.body)?;
        let f = c.b.finish(arity);
        if f.stack_depth() > crate::function::MAX_STACK {
            return error(
                format!("this function holds more than {} values at once", crate::function::MAX_STACK),
                span,
                "too large to evaluate",
            )
            .map_err(|e| e.with_help("split it into smaller functions"));
        }
        Ok(Value::Function(Arc::new(f)))
    }

    /// `function { internal(N) }`: the arguments are the internal function's own.
    fn internal_function(&mut self, args: &[Expr], span: Span) -> EvalResult<Value> {
        let [id] = args else {
            return error("`internal` takes the number of a built-in function", span, "expected `internal(N)`");
        };
        let n = self.eval_float(id)?;
        let Some(arity) = (n >= 0.0 && n <= f64::from(u16::MAX)).then(|| internal::arity(n as u16)).flatten() else {
            let known =
                (n >= 0.0 && n.fract() == 0.0 && n <= f64::from(u16::MAX)).then(|| internal::name(n as u16)).flatten();
            let what = match known {
                Some(name) => {
                    format!("`internal({n})` (`{name}` of functions.inc) is not one of rayscene's built-in functions")
                }
                None => format!("`internal({n})` is not one of rayscene's built-in functions"),
            };
            return Err(crate::diag::Diagnostic::error(super::UNAVAILABLE_FUNCTION, what, id.span)
                .with_label("no such built-in function")
                .with_help(format!(
                    "rayscene has {}; write the function out with `function {{ ... }}`",
                    internal::AVAILABLE
                ))
                .into());
        };
        let mut b = Builder::default();
        for i in 0..arity {
            b.push(Op::Arg(i as u8));
        }
        b.push(Op::Internal(n as u16, arity as u8));
        Ok(Value::Function(Arc::new(b.finish(arity))))
    }

    /// `function { pigment { ... } }`: the pigment's colour at (x, y, z);
    /// `function { pattern { ... } }`: the pattern's value there, from 0 to 1; and
    /// `function { spline { ... } }`: the spline's vector at t.
    fn native_function(&mut self, b: &crate::syntax::ast::Block, _span: Span) -> EvalResult<Value> {
        let (arity, returns) = match b.kw {
            Kw::Pigment => (3, Returns::Colour),
            Kw::Spline => (1, Returns::Vector(0)),
            _ => (3, Returns::Float),
        };
        let mut returns = returns;
        let native: crate::function::Native = match b.kw {
            Kw::Spline => {
                let Value::Spline(s) = self.spline(b)? else {
                    return error("this `spline` gives no spline", b.span, "not a spline");
                };
                let s: super::splines::Spline = (*s).clone();
                returns = Returns::Vector(s.len);
                Arc::new(move |p| s.at(p.x).v)
            }
            Kw::Pigment => {
                let pigment = self.pigment(b, Pigment::default())?;
                let flat = StandalonePigment::new(&pigment, &self.memory).map_err(|e| over_budget(e, b.span))?;
                Arc::new(move |p| flat.at(p))
            }
            Kw::Pattern => {
                let Some((spec, list)) = standalone_pattern(&self.pigment(b, Pigment::default())?) else {
                    return error("this `pattern` has no pattern", b.span, "no pattern")
                        .map_err(|e| e.with_help("name one, as in `function { pattern { bozo scale 0.5 } }`"));
                };
                // A list pattern's value is the index it picks, as in POV-Ray.
                Arc::new(move |p| {
                    let v = if list { spec.block(p) as f64 } else { spec.evaluate(p) };
                    [v, 0.0, 0.0, 0.0, 0.0]
                })
            }
            _ => {
                return error(
                    format!("a function of a `{}` is not one POV-Ray has", b.kw.text()),
                    b.keyword,
                    "expected `pigment`, `pattern` or `spline`",
                )
                .map_err(|e| e.with_help("write `function { pigment { ... } }`, or of a `pattern` or a `spline`"));
            }
        };
        Ok(Value::Function(Arc::new(Function::native(native, arity, returns))))
    }

    /// `F(a, b, ...)` in the scene language: a float, or a colour for a pigment function.
    pub(crate) fn call_function(&mut self, f: &Function, name: Ident, args: &[Expr], span: Span) -> EvalResult<Value> {
        if args.len() != f.arity {
            return error(
                format!(
                    "function `{}` takes {} argument{}, found {}",
                    self.name(name.sym),
                    f.arity,
                    plural(f.arity),
                    args.len()
                ),
                span,
                "wrong number of arguments",
            );
        }
        let mut values = Vec::with_capacity(args.len());
        for a in args {
            values.push(self.eval_float(a)?);
        }
        Ok(match (f.returns, f.eval_channels(&values)) {
            (Returns::Colour, Some(c)) => Value::Colour(c),
            (Returns::Vector(n), Some(c)) => Value::Vector(super::value::Vector::new(&c[..n as usize])),
            _ => Value::Float(f.eval(&values)),
        })
    }
}

/// One function being compiled.
struct Compiler {
    params: Vec<Ident>,
    /// The parameters were named; otherwise they are x, y, z.
    named: bool,
    b: Builder,
    /// The running variables of enclosing `sum`/`prod`, and their slots.
    locals: HashMap<Symbol, u8>,
    depth: usize,
}

impl Compiler {
    fn expr(&mut self, ev: &mut Evaluator<'_>, e: &Expr) -> EvalResult<()> {
        if self.depth >= MAX_DEPTH {
            return error("this function is nested too deeply", e.span, "too deep");
        }
        self.depth += 1;
        let r = self.expr_inner(ev, e);
        self.depth -= 1;
        r
    }

    fn expr_inner(&mut self, ev: &mut Evaluator<'_>, e: &Expr) -> EvalResult<()> {
        match &e.kind {
            ExprKind::Number(n) => {
                self.b.push(Op::Const(*n));
            }
            ExprKind::Const(c) => self.constant(ev, *c, e.span)?,
            ExprKind::Ident(sym) => self.ident(ev, *sym, e.span)?,
            ExprKind::Unary(op, a) => {
                self.expr(ev, a)?;
                match op {
                    UnaryOp::Neg => {
                        self.b.push(Op::Neg);
                    }
                    UnaryOp::Not => {
                        self.b.push(Op::Not);
                    }
                    UnaryOp::Plus => {}
                }
            }
            ExprKind::Binary(op, a, b) => {
                self.expr(ev, a)?;
                self.expr(ev, b)?;
                self.b.push(Op::Bin(bin_op(*op)));
            }
            ExprKind::Ternary(c, a, b) => self.ternary(ev, c, a, b)?,
            ExprKind::Call(f, args) => self.builtin(ev, *f, args, e.span)?,
            ExprKind::MacroCall(name, args) => self.call(ev, *name, args, None, e.span)?,
            ExprKind::Member(inner, m) => match &inner.kind {
                ExprKind::MacroCall(name, args) => self.call(ev, *name, args, Some(*m), e.span)?,
                _ => {
                    return error(
                        "a function computes floats: `.` applies to a pigment function's result only",
                        e.span,
                        "not a float",
                    );
                }
            },
            _ => return error("a function computes floats, and this is not one", e.span, "not allowed in a function"),
        }
        Ok(())
    }

    fn param(&self, name: &str, ev: &Evaluator<'_>) -> Option<u8> {
        self.params.iter().position(|p| ev.name(p.sym) == name).map(|i| i as u8)
    }

    fn constant(&mut self, ev: &mut Evaluator<'_>, c: Constant, span: Span) -> EvalResult<()> {
        let axis = match c {
            Constant::X | Constant::U => Some(("x", "u", 0)),
            Constant::Y | Constant::V => Some(("y", "v", 1)),
            Constant::Z => Some(("z", "z", 2)),
            _ => None,
        };
        if let Some((name, alias, index)) = axis {
            let slot = if self.named { self.param(name, ev).or_else(|| self.param(alias, ev)) } else { Some(index) };
            return match slot {
                Some(i) => {
                    self.b.push(Op::Arg(i));
                    Ok(())
                }
                None => error(format!("this function has no parameter `{}`", c.text()), span, "not a parameter"),
            };
        }
        match ev.constant_value(c) {
            Value::Float(f) => {
                self.b.push(Op::Const(f));
                Ok(())
            }
            other => error(
                format!("`{}` is {} and cannot be used in a function", c.text(), other.type_name()),
                span,
                "not a float",
            ),
        }
    }

    fn ident(&mut self, ev: &mut Evaluator<'_>, sym: Symbol, span: Span) -> EvalResult<()> {
        if let Some(&slot) = self.locals.get(&sym) {
            self.b.push(Op::Local(slot));
            return Ok(());
        }
        if let Some(i) = self.params.iter().position(|p| p.sym == sym) {
            self.b.push(Op::Arg(i as u8));
            return Ok(());
        }
        match ev.eval(&Expr { kind: ExprKind::Ident(sym), span })? {
            Value::Float(f) => {
                self.b.push(Op::Const(f));
                Ok(())
            }
            Value::Function(_) => error(format!("call `{}` with its arguments", ev.name(sym)), span, "a function"),
            other => error(
                format!("`{}` is {}; a function can only use floats", ev.name(sym), other.type_name()),
                span,
                "not a float",
            ),
        }
    }

    fn ternary(&mut self, ev: &mut Evaluator<'_>, c: &Expr, a: &Expr, b: &Expr) -> EvalResult<()> {
        self.expr(ev, c)?;
        let jz = self.b.push(Op::JumpIfZero(0));
        let depth = self.b.depth();
        self.expr(ev, a)?;
        let j = self.b.push(Op::Jump(0));
        let else_at = self.b.here();
        self.b.set_depth(depth);
        self.expr(ev, b)?;
        let end = self.b.here();
        self.b.patch(jz, else_at);
        self.b.patch(j, end);
        Ok(())
    }

    fn args(&mut self, ev: &mut Evaluator<'_>, args: &[Expr]) -> EvalResult<()> {
        for a in args {
            self.expr(ev, a)?;
        }
        Ok(())
    }

    fn builtin(&mut self, ev: &mut Evaluator<'_>, f: Builtin, args: &[Expr], span: Span) -> EvalResult<()> {
        let count = |n: usize| -> EvalResult<()> {
            if args.len() == n {
                Ok(())
            } else {
                error(
                    format!("`{}` takes {n} argument{}, found {}", f.text(), plural(n), args.len()),
                    span,
                    "wrong number of arguments",
                )
            }
        };
        if let Some(op) = f1_of(f) {
            count(1)?;
            self.args(ev, args)?;
            self.b.push(Op::F1(op));
            return Ok(());
        }
        if let Some(op) = f2_of(f) {
            count(2)?;
            self.args(ev, args)?;
            self.b.push(Op::F2(op));
            return Ok(());
        }
        match f {
            Builtin::Min | Builtin::Max if !args.is_empty() && args.len() <= 255 => {
                self.args(ev, args)?;
                let n = args.len() as u8;
                self.b.push(if f == Builtin::Min { Op::Min(n) } else { Op::Max(n) });
            }
            Builtin::Select if args.len() == 3 || args.len() == 4 => {
                self.args(ev, args)?;
                self.b.push(if args.len() == 3 { Op::Select3 } else { Op::Select4 });
            }
            Builtin::Sum | Builtin::Prod => self.sum(ev, f, args, span)?,
            _ => {
                return error(
                    format!("`{}` cannot be used in a function", f.text()),
                    span,
                    "not a function-language built-in",
                )
                .map_err(|e| {
                    e.with_help("a function takes floats and the maths built-ins: sin, sqrt, pow, select, min, ...")
                });
            }
        }
        Ok(())
    }

    /// `sum(I, a, b, expr)` and `prod(I, a, b, expr)`: expr for I from a to b.
    fn sum(&mut self, ev: &mut Evaluator<'_>, f: Builtin, args: &[Expr], span: Span) -> EvalResult<()> {
        let [var, from, to, body] = args else {
            return error(
                format!("`{}` takes a name, a start, an end and an expression", f.text()),
                span,
                "expected 4 arguments",
            );
        };
        let ExprKind::Ident(sym) = var.kind else {
            return error("the running variable must be a name", var.span, "not a name");
        };
        let (i, acc) = (self.b.local(), self.b.local());
        self.expr(ev, from)?;
        self.b.push(Op::SetLocal(i));
        self.b.push(Op::Const(if f == Builtin::Sum { 0.0 } else { 1.0 }));
        self.b.push(Op::SetLocal(acc));
        let top = self.b.here();
        self.b.push(Op::Local(i));
        self.expr(ev, to)?;
        self.b.push(Op::Bin(BinOp::Le));
        let exit = self.b.push(Op::JumpIfZero(0));
        self.b.push(Op::Local(acc));
        let shadowed = self.locals.insert(sym, i);
        self.expr(ev, body)?;
        match shadowed {
            Some(s) => self.locals.insert(sym, s),
            None => self.locals.remove(&sym),
        };
        self.b.push(Op::Bin(if f == Builtin::Sum { BinOp::Add } else { BinOp::Mul }));
        self.b.push(Op::SetLocal(acc));
        self.b.push(Op::Local(i));
        self.b.push(Op::Const(1.0));
        self.b.push(Op::Bin(BinOp::Add));
        self.b.push(Op::SetLocal(i));
        self.b.push(Op::Jump(top));
        let end = self.b.here();
        self.b.patch(exit, end);
        self.b.push(Op::Local(acc));
        Ok(())
    }

    /// A call of a declared function, or (with `member`) of a pigment function whose
    /// colour channel is taken.
    fn call(
        &mut self,
        ev: &mut Evaluator<'_>,
        name: Ident,
        args: &[Expr],
        member: Option<Member>,
        span: Span,
    ) -> EvalResult<()> {
        let f = match ev.eval(&Expr { kind: ExprKind::Ident(name.sym), span: name.span })? {
            Value::Function(f) => f,
            other => {
                return error(
                    format!("`{}` is {}; a function can only call functions", ev.name(name.sym), other.type_name()),
                    name.span,
                    "not a function",
                );
            }
        };
        if args.len() != f.arity {
            return error(
                format!(
                    "function `{}` takes {} argument{}, found {}",
                    ev.name(name.sym),
                    f.arity,
                    plural(f.arity),
                    args.len()
                ),
                span,
                "wrong number of arguments",
            );
        }
        if let Some(m) = member {
            let Some(native) = f.channel_native().cloned() else {
                return error(
                    format!(
                        "`.{}` takes a channel of a pigment or spline function's result, and `{}` is neither",
                        m.text(),
                        ev.name(name.sym)
                    ),
                    span,
                    "neither a pigment nor a spline function",
                );
            };
            self.args(ev, args)?;
            // A native reads a point: the coordinates a spline function lacks are 0.
            for _ in f.arity..3 {
                self.b.push(Op::Const(0.0));
            }
            let i = self.b.native(native);
            self.b.push(Op::Native(i, channel(m)));
            return Ok(());
        }
        self.args(ev, args)?;
        let i = self.b.callee(f);
        self.b.push(Op::Call(i));
        Ok(())
    }
}

/// The colour channel `.m` takes, for [`Op::Native`].
fn channel(m: Member) -> u8 {
    match m {
        Member::X | Member::U | Member::Red => 0,
        Member::Y | Member::V | Member::Green => 1,
        Member::Z | Member::Blue => 2,
        Member::Filter => 3,
        Member::T | Member::Transmit => 4,
        Member::Gray | Member::Grey => GREY,
    }
}

fn bin_op(op: BinaryOp) -> BinOp {
    match op {
        BinaryOp::Add => BinOp::Add,
        BinaryOp::Sub => BinOp::Sub,
        BinaryOp::Mul => BinOp::Mul,
        BinaryOp::Div => BinOp::Div,
        BinaryOp::Lt => BinOp::Lt,
        BinaryOp::Le => BinOp::Le,
        BinaryOp::Eq => BinOp::Eq,
        BinaryOp::Ne => BinOp::Ne,
        BinaryOp::Ge => BinOp::Ge,
        BinaryOp::Gt => BinOp::Gt,
        BinaryOp::And => BinOp::And,
        BinaryOp::Or => BinOp::Or,
    }
}

fn f1_of(f: Builtin) -> Option<F1> {
    Some(match f {
        Builtin::Abs => F1::Abs,
        Builtin::Sin => F1::Sin,
        Builtin::Cos => F1::Cos,
        Builtin::Tan => F1::Tan,
        Builtin::Asin => F1::Asin,
        Builtin::Acos => F1::Acos,
        Builtin::Atan => F1::Atan,
        Builtin::Sinh => F1::Sinh,
        Builtin::Cosh => F1::Cosh,
        Builtin::Tanh => F1::Tanh,
        Builtin::Asinh => F1::Asinh,
        Builtin::Acosh => F1::Acosh,
        Builtin::Atanh => F1::Atanh,
        Builtin::Sqrt => F1::Sqrt,
        Builtin::Exp => F1::Exp,
        Builtin::Ln => F1::Ln,
        Builtin::Log => F1::Log,
        Builtin::Floor => F1::Floor,
        Builtin::Ceil => F1::Ceil,
        Builtin::Int => F1::Int,
        Builtin::Radians => F1::Radians,
        Builtin::Degrees => F1::Degrees,
        _ => return None,
    })
}

fn f2_of(f: Builtin) -> Option<F2> {
    Some(match f {
        Builtin::Pow => F2::Pow,
        Builtin::Atan2 => F2::Atan2,
        Builtin::Mod => F2::Mod,
        Builtin::Div => F2::Div,
        Builtin::BitwiseAnd => F2::BitwiseAnd,
        Builtin::BitwiseOr => F2::BitwiseOr,
        Builtin::BitwiseXor => F2::BitwiseXor,
        _ => return None,
    })
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}
