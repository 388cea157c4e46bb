//! `julia_fractal { <c> [quaternion|hypercomplex] [function] [max_iteration N]
//! [precision P] [slice <n>, d] }`.
//!
//! The 4D parameter comes first; the fractal's own settings may follow in any order,
//! mixed with object modifiers, which are applied in order. The shape is built when the
//! body ends.

use std::sync::Arc;

use glam::{DAffine3, DVec4};

use super::value::Value;
use super::{EvalResult, Evaluator, Sink, Stop, error};
use crate::diag::{Diagnostic, Span};
use crate::geometry::Shape;
use crate::geometry::crossing::{Param, ShapeParamError};
use crate::geometry::julia::{Algebra, Julia, JuliaFn, JuliaParams};
use crate::scene::graph::{ObjectKind, ObjectNode, Primitive};
use crate::syntax::ast::{Block, Expr, Item, ItemKind, Setting};
use crate::syntax::keywords::Kw;

const USAGE: &str =
    "write it as `julia_fractal { <-0.083, 0, -0.83, -0.025> quaternion sqr max_iteration 8 precision 15 }`";

impl Evaluator<'_> {
    /// `julia_fractal { }`.
    pub(crate) fn julia_object(&mut self, b: &Block) -> EvalResult<ObjectNode> {
        let mut body = JuliaBody {
            node: ObjectNode::new(
                ObjectKind::Primitive(Primitive { shape: Shape::Sphere, base: DAffine3::IDENTITY }),
                b.span,
            ),
            params: JuliaParams::default(),
            c: None,
            algebra: None,
            function: None,
            spans: Spans::default(),
        };
        self.run(&b.items, &mut body)?;
        if body.c.is_none() {
            return Err(Diagnostic::error("rayscene::parameters", "this julia_fractal has no 4D parameter", b.keyword)
                .with_label("`<a, b, c, d>` missing")
                .with_help(USAGE)
                .into());
        }
        let julia = Julia::new(body.params.clone()).map_err(|e| {
            let span = match e {
                ShapeParamError::SliceWithoutW | ShapeParamError::ZeroVector { .. } => body.spans.slice,
                ShapeParamError::QuaternionFunction => body.function.map(|(_, s)| s),
                ShapeParamError::NotFinite { param: Param::Named("precision") } => body.spans.precision,
                ShapeParamError::NotFinite { param: Param::Named("slice distance") }
                | ShapeParamError::NotFinite { param: Param::Named("slice normal") } => body.spans.slice,
                _ => body.c,
            };
            julia_error(&e, span.unwrap_or(b.keyword))
        })?;
        let mut node = body.node;
        node.kind = ObjectKind::Primitive(Primitive { shape: Shape::Julia(Arc::new(julia)), base: DAffine3::IDENTITY });
        Ok(node)
    }
}

/// The error for parameters the shape refused, with a label and help for each kind.
fn julia_error(e: &ShapeParamError, span: Span) -> Stop {
    let (label, help) = match e {
        ShapeParamError::QuaternionFunction => {
            ("not a quaternion function", "write `hypercomplex` to use this function, or use `sqr` or `cube`")
        }
        ShapeParamError::SliceWithoutW => (
            "fourth component 0",
            "give the slice normal a nonzero fourth component, as in the default `slice <0, 0, 0, 1>, 0`",
        ),
        ShapeParamError::ZeroVector { .. } => ("zero normal", "the default slice is `slice <0, 0, 0, 1>, 0`"),
        _ => ("here", USAGE),
    };
    Diagnostic::error("rayscene::parameters", format!("this julia_fractal: {e}"), span)
        .with_label(label)
        .with_help(help)
        .into()
}

/// Where the settings that can be wrong were written.
#[derive(Default)]
struct Spans {
    slice: Option<Span>,
    precision: Option<Span>,
}

struct JuliaBody {
    node: ObjectNode,
    params: JuliaParams,
    c: Option<Span>,
    algebra: Option<(Algebra, Span)>,
    function: Option<(JuliaFn, Span)>,
    spans: Spans,
}

/// The function a keyword names, for those without values.
fn function_of(kw: Kw) -> Option<JuliaFn> {
    Some(match kw {
        Kw::Sqr => JuliaFn::Sqr,
        Kw::Cube => JuliaFn::Cube,
        Kw::Exp => JuliaFn::Exp,
        Kw::Reciprocal => JuliaFn::Reciprocal,
        Kw::Sin => JuliaFn::Sin,
        Kw::Asin => JuliaFn::Asin,
        Kw::Sinh => JuliaFn::Sinh,
        Kw::Asinh => JuliaFn::Asinh,
        Kw::Cos => JuliaFn::Cos,
        Kw::Acos => JuliaFn::Acos,
        Kw::Cosh => JuliaFn::Cosh,
        Kw::Acosh => JuliaFn::Acosh,
        Kw::Tan => JuliaFn::Tan,
        Kw::Atan => JuliaFn::Atan,
        Kw::Tanh => JuliaFn::Tanh,
        Kw::Atanh => JuliaFn::Atanh,
        Kw::Ln => JuliaFn::Ln,
        _ => return None,
    })
}

impl Sink for JuliaBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match &item.kind {
            ItemKind::Value(e) if self.c.is_none() => {
                self.params.c = vector4(ev, e, "the julia parameter")?;
                self.c = Some(e.span);
                Ok(())
            }
            ItemKind::Setting(s) if matches!(s.kw, Kw::Quaternion | Kw::Hypercomplex) => {
                ev.no_args(s)?;
                let algebra = if s.kw == Kw::Quaternion { Algebra::Quaternion } else { Algebra::Hypercomplex };
                self.params.algebra = algebra;
                self.algebra = Some((algebra, s.keyword_span));
                Ok(())
            }
            ItemKind::Setting(s) if function_of(s.kw).is_some() => {
                ev.no_args(s)?;
                self.set_function(function_of(s.kw).expect("checked"), s.keyword_span);
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::Pwr => {
                let [x, y] = s.args.as_slice() else {
                    return error(
                        "`pwr` takes two numbers, the power's real and imaginary parts",
                        s.keyword_span,
                        "as `pwr(X, Y)`",
                    )
                    .map_err(|d| d.with_help("write `pwr(2, 0)` for the square"));
                };
                let (x, y) = (ev.eval_float(x)?, ev.eval_float(y)?);
                super::expr::finite(&[x, y], item.span)?;
                self.set_function(JuliaFn::Pwr(x, y), item.span);
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::MaxIteration => {
                let n = ev.setting_float(s)?;
                if n.is_nan() || n < 1.0 || n.fract() != 0.0 {
                    return error(
                        format!("`max_iteration` must be a whole number of 1 or more, found {n}"),
                        arg_span(s),
                        "not a count",
                    )
                    .map_err(|d| d.with_help("the default is 20; low values fuse the fractal into a smooth solid"));
                }
                self.params.max_iteration = n.min(1e6) as u32;
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::Precision => {
                self.params.precision = ev.setting_float(s)?;
                self.spans.precision = Some(arg_span(s));
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::Slice => self.slice(ev, s),
            _ => ev.object_modifier(&mut self.node, item),
        }
    }
}

impl JuliaBody {
    fn set_function(&mut self, f: JuliaFn, span: Span) {
        self.params.function = f;
        self.function = Some((f, span));
    }

    /// `slice <n>, d`.
    fn slice(&mut self, ev: &mut Evaluator<'_>, s: &Setting) -> EvalResult<()> {
        let [n, d] = s.args.as_slice() else {
            return error("`slice` takes a 4D normal and a distance", s.keyword_span, "as `slice <0, 0, 0, 1>, 0`")
                .map_err(|d| d.with_help("write `slice <n1, n2, n3, n4>, distance`"));
        };
        self.params.slice = vector4(ev, n, "the slice normal")?;
        self.params.distance = ev.eval_float(d)?;
        self.spans.slice = Some(n.span.to(d.span));
        Ok(())
    }
}

/// A 4D vector; shorter vectors are padded with zeros, as POV-Ray promotes them.
fn vector4(ev: &mut Evaluator<'_>, e: &Expr, what: &str) -> EvalResult<DVec4> {
    match ev.eval(e)? {
        Value::Vector(v) if v.len <= 4 => {
            let h = DVec4::new(v.v[0], v.v[1], v.v[2], v.v[3]);
            super::expr::finite(&h.to_array(), e.span)?;
            Ok(h)
        }
        Value::Poison => Err(Stop::Poisoned),
        other => {
            error(format!("{what} must be a 4D vector, found {}", other.type_name()), e.span, "not `<a, b, c, d>`")
                .map_err(|d| d.with_help(USAGE))
        }
    }
}

fn arg_span(s: &Setting) -> Span {
    s.args.first().map_or(s.keyword_span, |a| a.span)
}
