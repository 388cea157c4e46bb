//! Expression evaluation: arithmetic with POV-Ray's promotion rules, comparisons,
//! component access and colour constructors.

use std::sync::Arc;

use glam::DVec3;

use super::value::{Value, Vector};
use super::{EvalResult, Evaluator, Stop, error};
use crate::colour::{grey, srgb_decode};
use crate::diag::{Diagnostic, Span};
use crate::scene::graph::Colour;
use crate::syntax::ast::{BinaryOp, Expr, ExprKind, UnaryOp};
use crate::syntax::keywords::{Channel, ColourModel, Constant, Member};

/// `a = b` holds when the floats differ by at most this (POV-Ray's tolerance); a
/// condition is true when its magnitude exceeds it.
pub const EQUALITY_TOLERANCE: f64 = 1e-10;

/// The longest list of numbers in one `< >`: `poly` of order 7 has 120 coefficients.
const MAX_COEFFICIENTS: usize = 120;

/// POV-Ray's `now`: days since 2000-01-01 00:00 UTC, as a float.
fn days_since_2000() -> f64 {
    const EPOCH_2000: u64 = 946_684_800;
    let secs = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0.0, |d| d.as_secs_f64());
    (secs - EPOCH_2000 as f64) / 86_400.0
}

pub fn truthy(v: f64) -> bool {
    v.abs() > EQUALITY_TOLERANCE
}

/// A binary operator on floats; comparisons and logic give 1 or 0.
fn apply(op: BinaryOp, x: f64, y: f64) -> f64 {
    let t = |c: bool| if c { 1.0 } else { 0.0 };
    match op {
        BinaryOp::Add => x + y,
        BinaryOp::Sub => x - y,
        BinaryOp::Mul => x * y,
        BinaryOp::Div => x / y,
        BinaryOp::Lt => t(x < y),
        BinaryOp::Le => t(x <= y),
        BinaryOp::Eq => t((x - y).abs() <= EQUALITY_TOLERANCE),
        BinaryOp::Ne => t((x - y).abs() > EQUALITY_TOLERANCE),
        BinaryOp::Ge => t(x >= y),
        BinaryOp::Gt => t(x > y),
        BinaryOp::And => t(truthy(x) && truthy(y)),
        BinaryOp::Or => t(truthy(x) || truthy(y)),
    }
}

impl Evaluator<'_> {
    pub(crate) fn eval(&mut self, e: &Expr) -> EvalResult<Value> {
        match &e.kind {
            ExprKind::Number(n) => Ok(Value::Float(*n)),
            ExprKind::Str(s) => {
                self.check_escapes(e.span);
                Ok(Value::Str(s.clone()))
            }
            ExprKind::Ident(sym) if !self.deprecated.is_empty() && self.deprecated.contains_key(sym) => {
                self.warn_deprecated(*sym, e.span);
                match self.scopes.get(*sym) {
                    Some(v) => Ok(v.clone()),
                    None => Err(self.undefined(*sym, e.span)),
                }
            }
            ExprKind::Ident(sym) => match self.scopes.get(*sym) {
                Some(Value::Poison) => match self.unavailable.get(sym) {
                    Some(d) => Err(d.used_at(e.span).into()),
                    None => Err(Stop::Poisoned),
                },
                Some(v) => Ok(v.clone()),
                None => Err(self.undefined(*sym, e.span)),
            },
            ExprKind::Const(c) => Ok(self.constant_value(*c)),
            ExprKind::Vector(items) => self.vector_literal(items, e.span),
            ExprKind::Unary(op, a) => {
                let v = self.eval(a)?;
                unary(*op, v, e.span)
            }
            ExprKind::Binary(op, a, b) => {
                let (va, vb) = (self.eval(a)?, self.eval(b)?);
                self.binary(*op, va, vb, a.span, b.span)
            }
            ExprKind::Ternary(c, a, b) => {
                if truthy(self.eval_float(c)?) {
                    self.eval(a)
                } else {
                    self.eval(b)
                }
            }
            ExprKind::Member(a, m) => {
                let v = self.eval(a)?;
                member(v, *m, a.span, e.span)
            }
            ExprKind::Call(f, args) => self.call_builtin(*f, args, e.span),
            ExprKind::MacroCall(name, args) => match self.scopes.get(name.sym) {
                Some(Value::Function(f)) => {
                    let f = f.clone();
                    self.call_function(&f, *name, args, e.span)
                }
                Some(Value::Spline(s)) => {
                    let s = s.clone();
                    self.call_spline(&s, args, e.span)
                }
                _ => self.macro_value(*name, args, e.span),
            },
            ExprKind::Colour(base, channels) => self.colour_expr(base.as_deref(), channels),
            ExprKind::ColourModel(model, v) => self.colour_model(*model, v),
            ExprKind::Block(b) => self.block_value(b),
            ExprKind::Index(base, index) => self.index(base, index, e.span),
            ExprKind::Array(lit) => self.array_literal(lit, e.span),
            ExprKind::IfValue(v) => {
                for (condition, value) in &v.branches {
                    if truthy(self.eval_float(condition)?) {
                        return self.eval(value);
                    }
                }
                match &v.otherwise {
                    Some(value) => self.eval(value),
                    None => Err(Diagnostic::error(
                        "rayscene::eval",
                        "this `#if` gives no value: its condition is false and it has no `#else`",
                        e.span,
                    )
                    .with_label("no value here")
                    .with_help("add `#else` with the value to use otherwise")
                    .into()),
                }
            }
            ExprKind::IncludeValue(name) => self.include_value(name, e.span),
            ExprKind::Function(def) => self.function_value(def, e.span),
        }
    }

    /// Warns about each unknown escape (`"\q"`, `"\x00"`) in the string literal at
    /// `span`: it stands for the character after the backslash, which is rarely what was
    /// meant.
    fn check_escapes(&mut self, span: Span) {
        let raw = self.sources.text(span);
        // The literal itself: a parenthesised string's span also holds the parentheses.
        let (Some(open), Some(close)) = (raw.find('"'), raw.rfind('"')) else { return };
        if !raw[open..close].contains('\\') {
            return;
        }
        let mut unknown = Vec::new();
        let mut chars = raw[..close].char_indices().skip_while(|&(i, _)| i <= open);
        while let Some((i, c)) = chars.next() {
            if c != '\\' {
                continue;
            }
            match chars.next() {
                Some((_, '"' | '\\' | 'n' | 't' | 'r' | 'a' | 'b' | 'f' | 'v')) | None => {}
                Some((j, other)) => unknown.push((i, j + other.len_utf8(), other)),
            }
        }
        for (start, end, c) in unknown {
            let at = Span::new(span.file, span.start as usize + start, span.start as usize + end);
            self.warn(
                Diagnostic::warning("rayscene::escape", format!("unknown escape `\\{c}` in a string"), at)
                    .with_label(format!("read as `{c}`"))
                    .with_help(
                        "the escapes are `\\\"` `\\\\` `\\n` `\\t` `\\r` `\\a` `\\b` `\\f` `\\v`; write `\\\\` for a backslash",
                    ),
            );
        }
    }

    pub(crate) fn constant_value(&self, c: Constant) -> Value {
        let o = self.options;
        match c {
            Constant::X => Value::Vector(Vector::new(&[1.0, 0.0, 0.0])),
            Constant::Y => Value::Vector(Vector::new(&[0.0, 1.0, 0.0])),
            Constant::Z => Value::Vector(Vector::new(&[0.0, 0.0, 1.0])),
            Constant::T => Value::Vector(Vector::new(&[0.0, 0.0, 0.0, 1.0])),
            Constant::U => Value::Vector(Vector::new(&[1.0, 0.0])),
            Constant::V => Value::Vector(Vector::new(&[0.0, 1.0])),
            Constant::Pi => Value::Float(std::f64::consts::PI),
            Constant::True | Constant::On | Constant::Yes => Value::Float(1.0),
            Constant::False | Constant::Off | Constant::No => Value::Float(0.0),
            Constant::ImageWidth => Value::Float(o.image.0.into()),
            Constant::ImageHeight => Value::Float(o.image.1.into()),
            Constant::Clock => Value::Float(o.clock.clock),
            Constant::InitialClock => Value::Float(o.clock.initial_clock),
            Constant::FinalClock => Value::Float(o.clock.final_clock),
            Constant::ClockDelta => Value::Float(o.clock.clock_delta),
            Constant::ClockOn => Value::Float(f64::from(u8::from(o.clock.clock_on))),
            Constant::FrameNumber => Value::Float(o.clock.frame_number as f64),
            Constant::InitialFrame => Value::Float(o.clock.initial_frame as f64),
            Constant::FinalFrame => Value::Float(o.clock.final_frame as f64),
            Constant::Version => Value::Float(self.version),
            Constant::Now => Value::Float(days_since_2000()),
            Constant::InputFileName => Value::Str(self.sources.get(crate::diag::FileId(0)).name.as_str().into()),
        }
    }

    fn vector_literal(&mut self, items: &[Expr], span: Span) -> EvalResult<Value> {
        if items.len() > 5 {
            if items.len() > MAX_COEFFICIENTS {
                return error(
                    format!("a list of numbers in `< >` has at most {MAX_COEFFICIENTS} entries"),
                    span,
                    "too many components",
                );
            }
            let mut list = Vec::with_capacity(items.len());
            for item in items {
                list.push(self.eval_float(item)?);
            }
            return Ok(Value::Coefficients(list.into()));
        }
        let mut v = [0.0; 5];
        for (slot, item) in v.iter_mut().zip(items) {
            *slot = self.eval_float(item)?;
        }
        if items.len() == 1 {
            // `<a>` is just a parenthesised float.
            return Ok(Value::Float(v[0]));
        }
        Ok(Value::Vector(Vector { len: items.len() as u8, v }))
    }

    pub(super) fn binary(&mut self, op: BinaryOp, a: Value, b: Value, sa: Span, sb: Span) -> EvalResult<Value> {
        if matches!(a, Value::Poison) || matches!(b, Value::Poison) {
            return Err(Stop::Poisoned);
        }
        if let (Value::Float(x), Value::Float(y)) = (&a, &b) {
            return Ok(Value::Float(self.float_op(op, *x, *y, sb)));
        }
        if !matches!(op, BinaryOp::Add | BinaryOp::Sub | BinaryOp::Mul | BinaryOp::Div) {
            let bad = if matches!(a, Value::Float(_)) { (&b, sb) } else { (&a, sa) };
            return error(
                format!("`{}` compares floats, found {}", op.text(), bad.0.type_name()),
                bad.1,
                "not a float",
            );
        }
        let (Some((va, na)), Some((vb, nb))) = (a.components(), b.components()) else {
            let bad = if a.is_numeric() { (&b, sb) } else { (&a, sa) };
            let mut d = Diagnostic::error(
                "rayscene::type",
                format!("`{}` needs floats, vectors or colours, found {}", op.text(), bad.0.type_name()),
                bad.1,
            )
            .with_label("cannot do arithmetic on this");
            if matches!(bad.0, Value::Str(_)) {
                d = d.with_help("join strings with `concat(A, B)`");
            }
            return Err(d.into());
        };
        let colour = matches!(a, Value::Colour(_)) || matches!(b, Value::Colour(_));
        // The shorter operand was padded with zeros (a float fills every component).
        let len = if colour { 5 } else { na.max(nb).max(2) };
        let mut out = [0.0; 5];
        for i in 0..len {
            out[i] = self.float_op(op, va[i], vb[i], sb);
        }
        if colour {
            return Ok(Value::Colour(out));
        }
        Ok(Value::Vector(Vector { len: len as u8, v: out }))
    }

    fn float_op(&mut self, op: BinaryOp, x: f64, y: f64, rhs: Span) -> f64 {
        if op == BinaryOp::Div && y == 0.0 {
            self.warn(
                Diagnostic::warning("rayscene::divide_by_zero", "division by zero", rhs)
                    .with_label("this is zero")
                    .with_help("the result is infinite (or not a number, for 0/0), as in POV-Ray"),
            );
        }
        apply(op, x, y)
    }

    /// `color [base] [channel value]...`.
    fn colour_expr(&mut self, base: Option<&Expr>, channels: &[(Channel, Expr)]) -> EvalResult<Value> {
        let mut c = [0.0; 5];
        if let Some(base) = base {
            let v = self.eval(base)?;
            if let (Value::Float(f), true) = (&v, channels.is_empty()) {
                self.warn(float_colour_warning(*f, base.span));
            }
            c = self.colour_of(&v, base.span)?.to_array();
        }
        for (channel, value) in channels {
            let i = match channel {
                Channel::Red => 0,
                Channel::Green => 1,
                Channel::Blue => 2,
                Channel::Filter => 3,
                Channel::Transmit => 4,
            };
            c[i] = self.eval_float(value)?;
        }
        Ok(Value::Colour(c))
    }

    /// `rgb v`, `rgbf v`, ...: how many channels the operand fills, and whether to decode
    /// it from sRGB.
    fn colour_model(&mut self, model: ColourModel, operand: &Expr) -> EvalResult<Value> {
        let (channels, srgb): (&[usize], bool) = match model {
            ColourModel::Rgb => (&[0, 1, 2], false),
            ColourModel::Rgbf => (&[0, 1, 2, 3], false),
            ColourModel::Rgbt => (&[0, 1, 2, 4], false),
            ColourModel::Rgbft => (&[0, 1, 2, 3, 4], false),
            ColourModel::Srgb => (&[0, 1, 2], true),
            ColourModel::Srgbf => (&[0, 1, 2, 3], true),
            ColourModel::Srgbt => (&[0, 1, 2, 4], true),
            ColourModel::Srgbft => (&[0, 1, 2, 3, 4], true),
        };
        let v = self.eval(operand)?;
        let (src, n) = match &v {
            Value::Float(f) => ([*f; 5], channels.len()),
            Value::Vector(vec) => (vec.v, vec.len as usize),
            Value::Colour(c) => {
                // A colour operand keeps its channels in place: `rgb Red` is Red's rgb.
                let mut out = [0.0; 5];
                for &ch in channels {
                    out[ch] = if srgb && ch < 3 { self.srgb_to_working(c[ch]) } else { c[ch] };
                }
                return Ok(Value::Colour(out));
            }
            Value::Poison => return Err(Stop::Poisoned),
            other => {
                return error(
                    format!("`{}` takes a float or a vector, found {}", model.text(), other.type_name()),
                    operand.span,
                    "not a colour value",
                );
            }
        };
        if n > channels.len() {
            let d = Diagnostic::error(
                "rayscene::type",
                format!("`{}` takes {} components, found {n}", model.text(), channels.len()),
                operand.span,
            )
            .with_label("too many components")
            .with_help("`rgbf` and `rgbt` take four, `rgbft` five");
            return Err(d.into());
        }
        let mut out = [0.0; 5];
        for (k, &ch) in channels.iter().enumerate() {
            let value = if k < n { src[k] } else { 0.0 };
            out[ch] = if srgb && ch < 3 { self.srgb_to_working(value) } else { value };
        }
        Ok(Value::Colour(out))
    }

    /// An sRGB-encoded channel in the scene's working gamma: linear light, raised to
    /// 1/assumed_gamma so that the output step (which raises to assumed_gamma and encodes
    /// to sRGB) gives back the sRGB value written.
    fn srgb_to_working(&self, v: f64) -> f64 {
        let linear = srgb_decode(v);
        let gamma = self.out.settings.assumed_gamma;
        if gamma == 1.0 { linear } else { linear.max(0.0).powf(1.0 / gamma) }
    }

    // ---------------------------------------------------------------------------------
    // Typed evaluation: the error names what was expected.
    // ---------------------------------------------------------------------------------

    pub(crate) fn eval_float(&mut self, e: &Expr) -> EvalResult<f64> {
        if let ExprKind::Number(n) = e.kind {
            return Ok(n);
        }
        if let Some(f) = self.fast_float(e) {
            return Ok(f);
        }
        let v = self.eval(e)?;
        expect_float(&v, e.span, format_args!("a float"))
    }

    /// A float expression evaluated without building intermediate values. `None` sends
    /// the expression down the general path: it is not plain float arithmetic, or it
    /// needs a diagnostic (a division by zero warns). Pure, so falling back is safe.
    pub(crate) fn fast_float(&self, e: &Expr) -> Option<f64> {
        match &e.kind {
            ExprKind::Number(n) => Some(*n),
            ExprKind::Ident(sym) if !self.deprecated.is_empty() && self.deprecated.contains_key(sym) => None,
            ExprKind::Ident(sym) => match self.scopes.get(*sym) {
                Some(Value::Float(f)) => Some(*f),
                _ => None,
            },
            ExprKind::Unary(UnaryOp::Neg, a) => Some(-self.fast_float(a)?),
            ExprKind::Binary(op, a, b) => {
                let (x, y) = (self.fast_float(a)?, self.fast_float(b)?);
                // A division by zero takes the general path, which warns.
                (*op != BinaryOp::Div || y != 0.0).then(|| apply(*op, x, y))
            }
            _ => None,
        }
    }

    /// A float for a named parameter of the scene ("a float radius"): anything else is
    /// "expected a float radius, found a vector", and it must be finite.
    pub(crate) fn eval_float_named(&mut self, e: &Expr, what: &str) -> EvalResult<f64> {
        let f = match self.fast_float(e) {
            Some(f) => f,
            None => {
                let v = self.eval(e)?;
                expect_float(&v, e.span, format_args!("a float {what}"))?
            }
        };
        finite(&[f], e.span)?;
        Ok(f)
    }

    /// A vector for a parameter of the scene: it must be finite.
    pub(crate) fn eval_vec3(&mut self, e: &Expr, what: &str) -> EvalResult<DVec3> {
        let v = self.eval(e)?;
        let p = expect_vec3(&v, e.span, format_args!("{what}"))?;
        finite(&p.to_array(), e.span)?;
        Ok(p)
    }

    /// A colour for the scene: it must be finite.
    pub(crate) fn eval_colour(&mut self, e: &Expr) -> EvalResult<Colour> {
        let v = self.eval(e)?;
        let c = self.colour_of(&v, e.span)?;
        finite(&c.to_array(), e.span)?;
        Ok(c)
    }

    pub(crate) fn colour_of(&self, v: &Value, span: Span) -> EvalResult<Colour> {
        match v {
            Value::Poison => Err(Stop::Poisoned),
            v => v.to_colour().ok_or_else(|| {
                Diagnostic::error("rayscene::type", format!("expected a colour, found {}", v.type_name()), span)
                    .with_label("not a colour")
                    .with_help("write a colour as `rgb <r, g, b>`")
                    .into()
            }),
        }
    }

    pub(crate) fn eval_string(&mut self, e: &Expr, what: &str) -> EvalResult<Arc<str>> {
        match self.eval(e)? {
            Value::Str(s) => Ok(s),
            Value::Poison => Err(Stop::Poisoned),
            other => error(format!("expected {what}, found {}", other.type_name()), e.span, "not a string"),
        }
    }
}

/// Infinite and not-a-number values are fine in intermediate arithmetic (as in
/// POV-Ray, `1/0` only warns), but nothing in a scene can be placed, sized or coloured
/// by one.
pub(crate) fn finite(values: &[f64], span: Span) -> EvalResult<()> {
    match values.iter().find(|v| !v.is_finite()) {
        None => Ok(()),
        Some(v) => {
            let what = if v.is_nan() { "not a number" } else { "infinite" };
            Err(Diagnostic::error("rayscene::not_finite", format!("this value is {what}"), span)
                .with_label(format!("{v}"))
                .with_help("a division by zero, or a number too large for a float, gives such a value")
                .into())
        }
    }
}

/// The warning for POV-Ray's `color 0.5` trap.
pub fn float_colour_warning(f: f64, span: Span) -> Diagnostic {
    Diagnostic::warning("rayscene::float_colour", format!("`color {f}` also sets filter and transmit to {f}"), span)
        .with_label("a bare float fills all five colour channels")
        .with_help(format!("write `rgb {f}` for an opaque grey; this colour lets light through"))
}

/// `what` names the expected value ("a float radius"); it is only formatted on error.
pub(crate) fn expect_float(v: &Value, span: Span, what: std::fmt::Arguments<'_>) -> EvalResult<f64> {
    match v {
        Value::Float(f) => Ok(*f),
        Value::Poison => Err(Stop::Poisoned),
        Value::Vector(_) | Value::Colour(_) => {
            Err(Diagnostic::error("rayscene::type", format!("expected {what}, found {}", v.type_name()), span)
                .with_label(format!("this is {}", v.type_name()))
                .with_help("take one component with `.x`, `.y` or `.z`, or use `vlength(V)`")
                .into())
        }
        _ => error(format!("expected {what}, found {}", v.type_name()), span, format!("this is {}", v.type_name())),
    }
}

/// A 3-vector: floats are promoted to all three components and 2-vectors padded, as in
/// POV-Ray; longer vectors and colours are refused.
pub(crate) fn expect_vec3(v: &Value, span: Span, what: std::fmt::Arguments<'_>) -> EvalResult<DVec3> {
    match v {
        Value::Float(f) => Ok(DVec3::splat(*f)),
        Value::Vector(vec) if vec.len <= 3 => Ok(vec.vec3()),
        Value::Poison => Err(Stop::Poisoned),
        _ => error(
            format!("expected a vector {what}, found {}", v.type_name()),
            span,
            format!("this is {}", v.type_name()),
        ),
    }
}

pub(super) fn unary(op: UnaryOp, v: Value, span: Span) -> EvalResult<Value> {
    let neg = |x: f64| -x;
    match (op, v) {
        (_, Value::Poison) => Err(Stop::Poisoned),
        (UnaryOp::Plus, v) if v.is_numeric() => Ok(v),
        (UnaryOp::Neg, Value::Float(f)) => Ok(Value::Float(-f)),
        (UnaryOp::Neg, Value::Vector(mut vec)) => {
            vec.v = vec.v.map(neg);
            Ok(Value::Vector(vec))
        }
        (UnaryOp::Neg, Value::Colour(c)) => Ok(Value::Colour(c.map(neg))),
        (UnaryOp::Not, Value::Float(f)) => Ok(Value::Float(if truthy(f) { 0.0 } else { 1.0 })),
        (op, v) => error(format!("`{}` cannot be applied to {}", op.text(), v.type_name()), span, "wrong operand type"),
    }
}

fn member(v: Value, m: Member, operand: Span, span: Span) -> EvalResult<Value> {
    let (c, n) = match &v {
        Value::Poison => return Err(Stop::Poisoned),
        v => match v.components() {
            Some(x) if !matches!(v, Value::Float(_)) => x,
            _ => {
                return error(
                    format!("`.{}` needs a vector or colour, found {}", m.text(), v.type_name()),
                    operand,
                    format!("this is {}", v.type_name()),
                );
            }
        },
    };
    if matches!(m, Member::Gray | Member::Grey) {
        return Ok(Value::Float(grey(DVec3::new(c[0], c[1], c[2]))));
    }
    let index = match m {
        Member::X | Member::U | Member::Red => 0,
        Member::Y | Member::V | Member::Green => 1,
        Member::Z | Member::Blue => 2,
        Member::T | Member::Filter => 3,
        Member::Transmit => 4,
        Member::Gray | Member::Grey => unreachable!("handled above"),
    };
    if index >= n {
        return error(
            format!("`.{}` reads component {} of a {n}-component vector", m.text(), index + 1),
            span,
            "no such component",
        );
    }
    Ok(Value::Float(c[index]))
}
