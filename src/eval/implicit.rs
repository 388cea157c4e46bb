//! The implicit shapes, whose bodies hold more than positional values: `blob` with its
//! components, and `isosurface` with its function and container.
//!
//! Their own items (components, `threshold`, `function { }`, `contained_by { }`, ...)
//! may be written anywhere in the body; every other item is an object modifier, applied
//! in order. The shape is built when the body ends.

use std::rc::Rc;
use std::sync::Arc;

use glam::{DAffine3, DVec3};

use super::context::{describe, misplaced};
use super::texture_frame::rebase_texture;
use super::value::Value;
use super::{EvalResult, Evaluator, Sink, Stop, error};
use crate::diag::{Diagnostic, Span};
use crate::geometry::crossing::{Param, ShapeParamError};
use crate::geometry::isosurface::{self, Container, GradientMonitor, IsoParams, Isosurface};
use crate::geometry::parametric::{self, Parametric, ParametricParams};
use crate::geometry::{Aabb, Shape, blob};
use crate::scene::graph::{ObjectKind, ObjectNode, Primitive, Texture};
use crate::syntax::ast::{Block, Item, ItemKind, Setting};
use crate::syntax::keywords::Kw;

/// An isosurface whose measured gradient is to be compared with its `max_gradient`
/// once the render is done.
#[derive(Clone, Debug)]
pub struct GradientCheck {
    pub monitor: Arc<GradientMonitor>,
    pub max_gradient: f64,
    /// The `max_gradient` setting, or the isosurface's keyword when it has none.
    pub span: Span,
}

impl GradientCheck {
    /// POV-Ray's warning after a render, if the surface was steeper than promised.
    pub fn warning(&self) -> Option<Diagnostic> {
        let found = self.monitor.found();
        (found > self.max_gradient).then(|| {
            Diagnostic::warning(
                "rayscene::max_gradient",
                format!(
                    "the steepest gradient found on this isosurface was {found:.3}, but its max_gradient is {:.3}",
                    self.max_gradient
                ),
                self.span,
            )
            .with_label("max_gradient too low")
            .with_help(format!("the surface may have holes; set max_gradient to {found:.3} or more"))
        })
    }
}

/// The warnings of all checks, one per place, with the steepest gradient found there.
pub fn gradient_warnings(checks: &[GradientCheck]) -> Vec<Diagnostic> {
    let mut worst: Vec<GradientCheck> = Vec::new();
    for c in checks {
        match worst.iter_mut().find(|w| w.span == c.span) {
            Some(w) if c.monitor.found() > w.monitor.found() => *w = c.clone(),
            Some(_) => {}
            None => worst.push(c.clone()),
        }
    }
    worst.iter().filter_map(GradientCheck::warning).collect()
}

impl Evaluator<'_> {
    /// `blob { }` or `isosurface { }`.
    pub(crate) fn implicit_object(&mut self, b: &Block) -> EvalResult<ObjectNode> {
        let mut body = ImplicitBody {
            kw: b.kw,
            // The shape is put in when the body ends; modifiers before then only need a
            // solid to apply to.
            node: ObjectNode::new(
                ObjectKind::Primitive(Primitive { shape: Shape::Sphere, base: DAffine3::IDENTITY }),
                b.span,
            ),
            threshold: None,
            components: Vec::new(),
            part_textures: Vec::new(),
            sturm: false,
            iso: IsoBody::default(),
            functions: Vec::new(),
            uv: Vec::new(),
            precompute: None,
        };
        self.run(&b.items, &mut body)?;
        let shape = match b.kw {
            Kw::Blob => self.finish_blob(&body, b)?,
            Kw::Parametric => self.finish_parametric(&body, b)?,
            _ => self.finish_isosurface(&body, b)?,
        };
        if body.node.inverse && !shape.is_solid() {
            return error(
                format!("`inverse` has no effect on a {}, which has no inside", shape.name()),
                b.keyword,
                "this surface is never inside anything",
            )
            .map_err(|e| e.with_help("only solid shapes can be inverted; remove `inverse`"));
        }
        let mut node = body.node;
        node.kind = ObjectKind::Primitive(Primitive { shape, base: DAffine3::IDENTITY });
        if body.part_textures.iter().any(Option::is_some) {
            node.extra.get_or_insert_with(Default::default).part_textures = body.part_textures;
        }
        Ok(node)
    }

    fn finish_blob(&mut self, body: &ImplicitBody, b: &Block) -> EvalResult<Shape> {
        if body.components.is_empty() {
            return Err(Diagnostic::error("rayscene::degenerate", "this blob has no components", b.keyword)
                .with_label("empty blob")
                .with_help("add components: `sphere { <centre>, radius, strength }` or `cylinder { <a>, <b>, radius, strength }`")
                .into());
        }
        let (threshold, span) = body.threshold.unwrap_or((1.0, b.keyword));
        let comps = body.components.iter().map(|(c, _)| c.clone()).collect();
        let blob = blob::Blob::new(threshold, comps, body.sturm).map_err(|e| param_error(Kw::Blob, &e, span))?;
        Ok(Shape::Blob(Arc::new(blob)))
    }

    fn finish_isosurface(&mut self, body: &ImplicitBody, b: &Block) -> EvalResult<Shape> {
        let iso = &body.iso;
        let Some((function, _)) = iso.function.clone() else {
            return Err(Diagnostic::error("rayscene::parameters", "this isosurface has no function", b.keyword)
                .with_label("no `function { }`")
                .with_help("write e.g. `isosurface { function { x*x + y*y + z*z - 1 } }`")
                .into());
        };
        let get = |v: Option<(f64, Span)>, default: f64| v.map_or(default, |(f, _)| f);
        let params = IsoParams {
            function,
            container: iso.container.unwrap_or(Container::Box(Aabb::new(DVec3::splat(-1.0), DVec3::splat(1.0)))),
            threshold: get(iso.threshold, 0.0),
            accuracy: get(iso.accuracy, isosurface::DEFAULT_ACCURACY),
            max_gradient: get(iso.max_gradient, isosurface::DEFAULT_MAX_GRADIENT),
            evaluate: iso.evaluate.map(|(e, _)| e),
            open: iso.open,
            max_trace: iso.max_trace,
            all_intersections: iso.all_intersections,
        };
        let span_of = |p: &ShapeParamError| {
            let named = match p {
                ShapeParamError::NotFinite { param } | ShapeParamError::NotPositive { param, .. } => Some(*param),
                _ => None,
            };
            let s = match named {
                Some(Param::Named("accuracy")) => iso.accuracy.map(|(_, s)| s),
                Some(Param::Named("max_gradient")) => iso.max_gradient.map(|(_, s)| s),
                Some(Param::Named("threshold")) => iso.threshold.map(|(_, s)| s),
                Some(Param::Named("evaluate")) => iso.evaluate.map(|(_, s)| s),
                Some(Param::Named("container radius")) => iso.container_span,
                _ => None,
            };
            s.unwrap_or(b.keyword)
        };
        let max_gradient = params.max_gradient;
        let shape = Isosurface::new(params).map_err(|e| param_error(Kw::Isosurface, &e, span_of(&e)))?;
        if iso.evaluate.is_none() {
            self.out.gradient_checks.push(GradientCheck {
                monitor: shape.monitor.clone(),
                max_gradient,
                span: iso.max_gradient.map_or(b.keyword, |(_, s)| s),
            });
        }
        Ok(Shape::Isosurface(Arc::new(shape)))
    }

    fn finish_parametric(&mut self, body: &ImplicitBody, b: &Block) -> EvalResult<Shape> {
        let usage = "write it as `parametric { function { x(u, v) }, function { y(u, v) }, function { z(u, v) } <u1, v1>, <u2, v2> }`";
        let iso = &body.iso;
        let [fx, fy, fz] = match body.functions.as_slice() {
            [a, b, c] => [a.0.clone(), b.0.clone(), c.0.clone()],
            other => {
                let at = other.last().map_or(b.keyword, |(_, s)| s.after());
                return Err(Diagnostic::error(
                    "rayscene::parameters",
                    format!("a parametric needs three functions, for x, y and z; found {}", other.len()),
                    at,
                )
                .with_label("expected a function here")
                .with_help(usage)
                .into());
            }
        };
        let [(uv_min, _), (uv_max, _)] = match body.uv.as_slice() {
            [a, c] => [*a, *c],
            other => {
                let at = other
                    .last()
                    .map_or(body.functions.last().map_or(b.keyword, |(_, s)| s.after()), |(_, s)| s.after());
                return Err(Diagnostic::error(
                    "rayscene::parameters",
                    format!("a parametric needs the two corners of its (u, v) range; found {}", other.len()),
                    at,
                )
                .with_label("expected `<u, v>` here")
                .with_help(usage)
                .into());
            }
        };
        let get = |v: Option<(f64, Span)>, default: f64| v.map_or(default, |(f, _)| f);
        let params = ParametricParams {
            functions: [fx, fy, fz],
            uv_min,
            uv_max,
            container: iso.container.unwrap_or(Container::Box(Aabb::new(DVec3::splat(-1.0), DVec3::splat(1.0)))),
            max_gradient: get(iso.max_gradient, parametric::DEFAULT_MAX_GRADIENT),
            accuracy: get(iso.accuracy, parametric::DEFAULT_ACCURACY),
            precompute: body.precompute,
        };
        let shape = Parametric::new(params).map_err(|e| {
            let span = match e {
                ShapeParamError::NotPositive { param: Param::Named("accuracy"), .. } => iso.accuracy.map(|(_, s)| s),
                ShapeParamError::NotPositive { param: Param::Named("max_gradient"), .. } => {
                    iso.max_gradient.map(|(_, s)| s)
                }
                _ => None,
            };
            param_error(Kw::Parametric, &e, span.unwrap_or(b.keyword))
        })?;
        Ok(Shape::Parametric(Arc::new(shape)))
    }

    /// `sphere { <c>, r, [strength] s }` or `cylinder { <a>, <b>, r, [strength] s }` in a
    /// blob, with its own transforms.
    fn blob_component(&mut self, b: &Block) -> EvalResult<(blob::Component, Option<Rc<Texture>>)> {
        let looks = ObjectNode::new(
            ObjectKind::Primitive(Primitive { shape: Shape::Sphere, base: DAffine3::IDENTITY }),
            b.span,
        );
        let mut c = ComponentBody { values: Vec::new(), strength: None, transform: DAffine3::IDENTITY, looks };
        self.run(&b.items, &mut c)?;
        let texture = c.texture();
        let n = if b.kw == Kw::Sphere { 2 } else { 3 };
        let usage = if b.kw == Kw::Sphere {
            "`sphere { <centre>, radius, strength }`"
        } else {
            "`cylinder { <base>, <cap>, radius, strength }`"
        };
        let mut values = c.values;
        let strength = match (c.strength, values.len()) {
            (Some(s), _) => Some(s),
            (None, k) if k == n + 1 => values.pop(),
            _ => None,
        };
        let Some((strength, strength_span)) = strength else {
            let at = values.last().map_or(b.keyword, |(_, s)| s.after());
            return Err(Diagnostic::error(
                "rayscene::parameters",
                format!("this blob {} has no strength", b.kw.text()),
                at,
            )
            .with_label("the strength goes here")
            .with_help(format!("write it as {usage}"))
            .into());
        };
        if values.len() != n {
            let at = values.get(n).map_or(b.keyword, |(_, s)| *s);
            return Err(Diagnostic::error(
                "rayscene::parameters",
                format!("a blob {} takes {} values before its strength, found {}", b.kw.text(), n, values.len()),
                at,
            )
            .with_label("wrong number of values")
            .with_help(format!("write it as {usage}"))
            .into());
        }
        let args = self.positional(b.kw, &values, b.keyword)?;
        let strength = {
            let v = super::expr::expect_float(&strength, strength_span, format_args!("a float strength"))?;
            super::expr::finite(&[v], strength_span)?;
            v
        };
        let (field, radius, radius_span) = if b.kw == Kw::Sphere {
            (blob::Field::Sphere { centre: args.vec3(0) }, args.float(1), args.span(1))
        } else {
            (blob::Field::Cylinder { a: args.vec3(0), b: args.vec3(1) }, args.float(2), args.span(2))
        };
        let component = blob::Component::new(field, radius, strength, c.transform).map_err(|e| {
            let span = match e {
                ShapeParamError::ZeroVector { .. } => args.span(0).to(args.span(1)),
                ShapeParamError::NotPositive { .. } => radius_span,
                _ => args.span(0).to(strength_span),
            };
            param_error(Kw::Blob, &e, span)
        })?;
        Ok((component, texture))
    }

    /// `component strength, radius, <centre>`: POV-Ray's older form of a blob's
    /// `sphere { <centre>, radius, strength }`.
    fn old_blob_component(&mut self, s: &Setting) -> EvalResult<blob::Component> {
        let [strength, radius, centre] = &s.args[..] else {
            return error("`component` takes a strength, a radius and a centre", s.keyword_span, "three values")
                .map_err(|e| e.with_help("write it as `component 1.0, 0.5, <0, 1, 0>`"));
        };
        let (strength_span, radius_span) = (strength.span, radius.span);
        let strength = self.eval_float_named(strength, "strength")?;
        let radius = self.eval_float_named(radius, "radius")?;
        let centre = self.eval_vec3(centre, "a vector centre")?;
        blob::Component::new(blob::Field::Sphere { centre }, radius, strength, DAffine3::IDENTITY).map_err(|e| {
            let span = if matches!(e, ShapeParamError::NotPositive { .. }) { radius_span } else { strength_span };
            param_error(Kw::Blob, &e, span)
        })
    }

    /// `contained_by { box { a, b } }` or `contained_by { sphere { c, r } }`.
    fn container(&mut self, b: &Block) -> EvalResult<(Container, Span)> {
        let shapes: Vec<&Block> = b
            .items
            .iter()
            .filter_map(|i| match &i.kind {
                ItemKind::Block(inner) => Some(inner),
                _ => None,
            })
            .collect();
        let inner = match (shapes.as_slice(), b.items.len()) {
            ([one], 1) if matches!(one.kw, Kw::Box | Kw::Sphere) => *one,
            _ => {
                return error("`contained_by` takes one box or sphere", b.span, "expected `box { }` or `sphere { }`")
                    .map_err(|e| e.with_help("write `contained_by { box { <-1, -1, -1>, <1, 1, 1> } }`"));
            }
        };
        let mut values = Vec::new();
        for item in &inner.items {
            match &item.kind {
                ItemKind::Value(e) => values.push((self.eval(e)?, e.span)),
                _ => return misplaced(item, &describe(item), "a container"),
            }
        }
        let args = self.positional(inner.kw, &values, inner.keyword.after())?;
        Ok(if inner.kw == Kw::Box {
            let (a, c) = (args.vec3(0), args.vec3(1));
            let bx = Aabb::new(a.min(c), a.max(c));
            if (bx.max - bx.min).min_element() <= 0.0 {
                return error("this container box has no thickness", inner.span, "flat box")
                    .map_err(|e| e.with_help("a box needs two corners that differ in x, y and z"));
            }
            (Container::Box(bx), inner.span)
        } else {
            (Container::Sphere { centre: args.vec3(0), radius: args.float(1) }, args.span(1))
        })
    }
}

/// What an isosurface body has said so far.
#[derive(Default)]
struct IsoBody {
    function: Option<(Arc<crate::function::Function>, Span)>,
    container: Option<Container>,
    container_span: Option<Span>,
    threshold: Option<(f64, Span)>,
    accuracy: Option<(f64, Span)>,
    max_gradient: Option<(f64, Span)>,
    evaluate: Option<([f64; 3], Span)>,
    open: bool,
    max_trace: u32,
    all_intersections: bool,
}

struct ImplicitBody {
    kw: Kw,
    node: ObjectNode,
    threshold: Option<(f64, Span)>,
    components: Vec<(blob::Component, Span)>,
    /// Each component's own texture, in order.
    part_textures: Vec<Option<Rc<Texture>>>,
    sturm: bool,
    iso: IsoBody,
    /// A parametric's functions, its (u, v) corners and `precompute` depth.
    functions: Vec<(Arc<crate::function::Function>, Span)>,
    uv: Vec<((f64, f64), Span)>,
    precompute: Option<u32>,
}

impl Sink for ImplicitBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match (&item.kind, self.kw) {
            (ItemKind::Block(b), Kw::Blob) if matches!(b.kw, Kw::Sphere | Kw::Cylinder) => {
                let (c, texture) = ev.blob_component(b)?;
                self.components.push((c, b.span));
                self.part_textures.push(texture);
                Ok(())
            }
            (ItemKind::Setting(s), Kw::Blob) if s.kw == Kw::Component => {
                let c = ev.old_blob_component(s)?;
                self.components.push((c, item.span));
                self.part_textures.push(None);
                Ok(())
            }
            (ItemKind::Setting(s), Kw::Blob) if s.kw == Kw::Threshold => {
                self.threshold = Some((ev.setting_float(s)?, arg_span(s)));
                Ok(())
            }
            // POV-Ray's bounding hierarchy for the components: ours needs no switch.
            (ItemKind::Setting(s), Kw::Blob) if s.kw == Kw::Hierarchy => ev.flag(s).map(|_| ()),
            (ItemKind::Setting(s), Kw::Blob) if s.kw == Kw::Sturm => {
                self.sturm = ev.flag(s)?;
                Ok(())
            }
            (ItemKind::Value(e), Kw::Isosurface) => match ev.eval(e)? {
                Value::Function(f) => {
                    if f.arity != 3 {
                        return error(
                            format!(
                                "an isosurface's function takes x, y and z, but this one takes {} parameter{}",
                                f.arity,
                                if f.arity == 1 { "" } else { "s" }
                            ),
                            e.span,
                            "wrong number of parameters",
                        )
                        .map_err(|d| d.with_help("write `function { f(x, y, z) }`, or name three parameters"));
                    }
                    self.iso.function = Some((f, e.span));
                    Ok(())
                }
                Value::Poison => Err(Stop::Poisoned),
                other => error(
                    format!("an isosurface needs a function, found {}", other.type_name()),
                    e.span,
                    "not a function",
                )
                .map_err(|d| d.with_help("write `function { x*x + y*y + z*z - 1 }`")),
            },
            (ItemKind::Block(b), Kw::Isosurface) if b.kw == Kw::ContainedBy => {
                let (c, span) = ev.container(b)?;
                self.iso.container = Some(c);
                self.iso.container_span = Some(span);
                Ok(())
            }
            (ItemKind::Setting(s), Kw::Isosurface) if iso_setting(s.kw) => self.iso_setting(ev, s),
            (ItemKind::Value(e), Kw::Parametric) => self.parametric_value(ev, e),
            (ItemKind::Block(b), Kw::Parametric) if b.kw == Kw::ContainedBy => {
                let (c, span) = ev.container(b)?;
                self.iso.container = Some(c);
                self.iso.container_span = Some(span);
                Ok(())
            }
            (ItemKind::Setting(s), Kw::Parametric) if matches!(s.kw, Kw::Accuracy | Kw::MaxGradient) => {
                self.iso_setting(ev, s)
            }
            (ItemKind::Setting(s), Kw::Parametric) if s.kw == Kw::Precompute => {
                let depth = match s.args.first() {
                    Some(e) => ev.eval_float(e)?,
                    None => return error("`precompute` needs a depth", s.keyword_span.after(), "depth missing"),
                };
                if !(0.0..=20.0).contains(&depth) || depth.fract() != 0.0 {
                    return error(
                        format!("`precompute`'s depth must be a whole number from 0 to 20, found {depth}"),
                        s.args[0].span,
                        "not a depth",
                    );
                }
                for a in &s.args[1..] {
                    ev.eval(a)?;
                }
                self.precompute = Some(depth as u32);
                Ok(())
            }
            _ => ev.object_modifier(&mut self.node, item),
        }
    }
}

fn iso_setting(kw: Kw) -> bool {
    matches!(
        kw,
        Kw::Threshold | Kw::Accuracy | Kw::MaxGradient | Kw::Evaluate | Kw::Open | Kw::MaxTrace | Kw::AllIntersections
    )
}

fn arg_span(s: &Setting) -> Span {
    s.args.first().map_or(s.keyword_span, |a| a.span)
}

impl ImplicitBody {
    /// A parametric's functions, then its two (u, v) corners.
    fn parametric_value(&mut self, ev: &mut Evaluator<'_>, e: &crate::syntax::ast::Expr) -> EvalResult<()> {
        match ev.eval(e)? {
            Value::Function(f) if self.uv.is_empty() && self.functions.len() < 3 => {
                if !(f.arity == 2 || f.arity == 3) {
                    return error(
                        format!(
                            "a parametric's function takes u and v, but this one takes {} parameter{}",
                            f.arity,
                            if f.arity == 1 { "" } else { "s" }
                        ),
                        e.span,
                        "wrong number of parameters",
                    )
                    .map_err(|d| d.with_help("write `function { u * v }`, or `function(u, v) { ... }`"));
                }
                self.functions.push((f, e.span));
                Ok(())
            }
            Value::Vector(v) if self.functions.len() == 3 && self.uv.len() < 2 && v.len <= 2 => {
                let p = v.vec3();
                super::expr::finite(&[p.x, p.y], e.span)?;
                self.uv.push(((p.x, p.y), e.span));
                Ok(())
            }
            Value::Poison => Err(Stop::Poisoned),
            Value::Vector(_) if self.functions.len() < 3 => error(
                format!(
                    "a parametric needs three functions, for x, y and z, before its (u, v) corners; found {}",
                    self.functions.len()
                ),
                e.span,
                "a corner before the third function",
            )
            .map_err(|d| d.with_help("write `parametric { function { x(u, v) }, function { y(u, v) }, function { z(u, v) } <u1, v1>, <u2, v2> }`")),
            other => {
                let expected = if self.functions.len() < 3 { "a function" } else { "a `<u, v>` corner" };
                error(format!("expected {expected} here, found {}", other.type_name()), e.span, "unexpected value")
                    .map_err(|d| {
                        d.with_help("write `parametric { function { x(u, v) }, function { y(u, v) }, function { z(u, v) } <u1, v1>, <u2, v2> }`")
                    })
            }
        }
    }

    fn iso_setting(&mut self, ev: &mut Evaluator<'_>, s: &Setting) -> EvalResult<()> {
        let iso = &mut self.iso;
        match s.kw {
            Kw::Threshold => iso.threshold = Some((ev.setting_float(s)?, arg_span(s))),
            Kw::Accuracy => iso.accuracy = Some((ev.setting_float(s)?, arg_span(s))),
            Kw::MaxGradient => iso.max_gradient = Some((ev.setting_float(s)?, arg_span(s))),
            Kw::Evaluate => {
                let mut e = [0.0; 3];
                for (slot, arg) in e.iter_mut().zip(&s.args) {
                    *slot = ev.eval_float(arg)?;
                }
                let span = s
                    .args
                    .first()
                    .map_or(s.keyword_span, |a| a.span)
                    .to(s.args.last().map_or(s.keyword_span, |a| a.span));
                iso.evaluate = Some((e, span));
            }
            Kw::Open => iso.open = ev.flag(s)?,
            Kw::MaxTrace => {
                let n = ev.setting_float(s)?;
                if n < 1.0 || n.fract() != 0.0 {
                    return error(
                        format!("`max_trace` must be a whole number of 1 or more, found {n}"),
                        arg_span(s),
                        "not a count",
                    );
                }
                iso.max_trace = n.min(f64::from(u32::MAX)) as u32;
            }
            _ => {
                ev.no_args(s)?;
                iso.all_intersections = true;
            }
        }
        Ok(())
    }
}

/// The body of one blob component: its values, strength and transforms.
struct ComponentBody {
    values: Vec<(Value, Span)>,
    strength: Option<(Value, Span)>,
    transform: DAffine3,
    /// Holds the component's own texture, attached as an object's is, so that only the
    /// transforms written after it move it.
    looks: ObjectNode,
}

impl ComponentBody {
    /// The component's own texture, if it has one, in the blob's frame.
    fn texture(&self) -> Option<Rc<Texture>> {
        let att = self.looks.texture.as_ref()?;
        let mut t = (*att.texture).clone();
        rebase_texture(&mut t, self.looks.transform, &att.local_from_texture);
        Some(Rc::new(t))
    }
}

impl Sink for ComponentBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        if let Some(m) = ev.transform_item(item)? {
            self.transform = m * self.transform;
            ev.transform_object(&mut self.looks, m);
            return Ok(());
        }
        match &item.kind {
            ItemKind::Value(e) if self.strength.is_none() => {
                let v = ev.eval(e)?;
                self.values.push((v, e.span));
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::Strength => {
                let e = ev.one_arg(s)?;
                let v = ev.eval(e)?;
                self.strength = Some((v, e.span));
                Ok(())
            }
            ItemKind::Block(b) if matches!(b.kw, Kw::Texture | Kw::Pigment | Kw::Finish | Kw::Normal) => {
                ev.object_modifier(&mut self.looks, item)
            }
            _ => misplaced(item, &describe(item), "a blob component"),
        }
    }
}

fn param_error(kw: Kw, e: &ShapeParamError, span: Span) -> Stop {
    let usage = match kw {
        Kw::Blob => "`blob { threshold T sphere { <c>, r, strength } ... }`",
        Kw::Parametric => "`parametric { function { }, function { }, function { } <u1, v1>, <u2, v2> }`",
        _ => "`isosurface { function { ... } contained_by { box { <a>, <b> } } }`",
    };
    Diagnostic::error("rayscene::degenerate", format!("this {}: {e}", kw.text()), span)
        .with_label("here")
        .with_help(format!("write it as {usage}"))
        .into()
}
