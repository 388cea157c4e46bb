//! The primitives whose canonical form carries data of its own (a torus's radii, a
//! polygon's points): built from their positional parameters, with the kernel's
//! parameter errors pointed at the parameter they are about.

use std::sync::Arc;

use glam::{DAffine3, DVec3};

use super::params::Args;
use super::{EvalResult, Evaluator, Stop};
use crate::diag::{Diagnostic, Span};
use crate::geometry::Shape;
use crate::geometry::crossing::{Param, ShapeParamError};
use crate::geometry::{disc, ovus, poly, polygon, quadric, smooth_triangle, superellipsoid, torus, triangle};
use crate::scene::graph::Primitive;
use crate::syntax::keywords::Kw;

/// The primitive of `kw` from its parameters, or `None` if `kw` is not one of these.
pub(crate) fn primitive(ev: &mut Evaluator<'_>, kw: Kw, a: &Args) -> EvalResult<Option<Primitive>> {
    let at = |e: ShapeParamError| located(kw, e, a);
    let local = |shape: Shape| Primitive { shape, base: DAffine3::IDENTITY };
    let prim = match kw {
        Kw::Torus => local(Shape::Torus(Arc::new(torus::Torus::new(a.float(0), a.float(1), false).map_err(at)?))),
        Kw::Disc => {
            let hole = if a.has(3) { a.float(3) } else { 0.0 };
            let d = disc::Disc::new(a.vec3(0), a.vec3(1), a.float(2), hole).map_err(at)?;
            Primitive { shape: Shape::Disc(d), base: disc::disc_frame(a.vec3(0), a.vec3(1), a.float(2)) }
        }
        Kw::Triangle => {
            let t = triangle::Triangle::new(a.vec3(0), a.vec3(1), a.vec3(2)).map_err(at)?;
            local(Shape::Triangle(Arc::new(t)))
        }
        Kw::SmoothTriangle => {
            let (p, n) = (|i: usize| a.vec3(2 * i), |i: usize| a.vec3(2 * i + 1));
            let t = smooth_triangle::SmoothTriangle::new(p(0), n(0), p(1), n(1), p(2), n(2)).map_err(at)?;
            local(Shape::SmoothTriangle(Arc::new(t)))
        }
        Kw::Polygon => local(Shape::Polygon(Arc::new(polygon_of(ev, a)?))),
        Kw::Quadric => {
            let q = quadric::Quadric::new(a.vec3(0), a.vec3(1), a.vec3(2), a.float(3)).map_err(at)?;
            local(Shape::Quadric(Arc::new(q)))
        }
        Kw::Cubic => local(Shape::Poly(Arc::new(poly::Poly::cubic(a.coefficients(0), false).map_err(at)?))),
        Kw::Quartic => local(Shape::Poly(Arc::new(poly::Poly::quartic(a.coefficients(0), false).map_err(at)?))),
        Kw::Poly => {
            let order = a.float(0);
            if order.fract() != 0.0 || !(2.0..=7.0).contains(&order) {
                return Err(param_error(
                    kw,
                    &ShapeParamError::PolyOrder { order: order.max(0.0) as usize, max: poly::MAX_ORDER },
                    a.span(0),
                ));
            }
            local(Shape::Poly(Arc::new(poly::Poly::new(order as usize, a.coefficients(1), false).map_err(at)?)))
        }
        Kw::Superellipsoid => {
            let en = a.vec3(0);
            local(Shape::Superellipsoid(Arc::new(superellipsoid::Superellipsoid::new(en.x, en.y).map_err(at)?)))
        }
        Kw::Ovus => {
            let o = ovus::Ovus::new(a.float(0), a.float(1)).map_err(at)?;
            if o.is_sphere() {
                ev.warn(
                    Diagnostic::warning("rayscene::ovus", "this ovus is a sphere", a.span(0).to(a.span(1)))
                        .with_label("the top radius is at least twice the bottom one")
                        .with_help("the top sphere then holds the bottom one, so only it is drawn, as in POV-Ray"),
                );
            }
            local(Shape::Ovus(Arc::new(o)))
        }
        _ => return Ok(None),
    };
    Ok(Some(prim))
}

/// `polygon { N, P1, ..., PN }`: the count must match the points given.
fn polygon_of(ev: &mut Evaluator<'_>, a: &Args) -> EvalResult<polygon::Polygon> {
    let n = a.float(0);
    let given = a.len() - 1;
    if n.fract() != 0.0 || n < 0.0 || n as usize != given {
        return Err(Diagnostic::error(
            "rayscene::parameters",
            format!("this polygon says it has {n} points, but {given} follow"),
            a.span(0),
        )
        .with_label("the number of points")
        .with_help("the first value of a polygon is the number of points after it")
        .into());
    }
    let points: Vec<DVec3> = (1..a.len()).map(|i| a.vec3(i)).collect();
    let p = polygon::Polygon::new(&points).map_err(|e| located(Kw::Polygon, e, a))?;
    if p.auto_closed {
        ev.warn(
            Diagnostic::warning("rayscene::polygon", "this polygon's last outline is not closed", a.span(a.len() - 1))
                .with_label("the outline ends here")
                .with_help("repeat the outline's first point at its end; it was closed for you, as POV-Ray does"),
        );
    }
    Ok(p)
}

/// The parameter an error is about: its position among the block's values.
fn param_index(kw: Kw, p: Param, a: &Args) -> usize {
    let names = kw.info().params.map_or(&[][..], |s| s.list);
    let i = match p {
        Param::Named(name) => names.iter().position(|q| q.name == name).unwrap_or(0),
        Param::Point(i) => match kw {
            Kw::SmoothTriangle => 2 * i,
            Kw::Polygon => 1 + i,
            _ => i,
        },
        Param::Normal(i) => 2 * i + 1,
        Param::Coefficient(_) => names.iter().position(|q| q.name == "coefficients").unwrap_or(0),
    };
    i.min(a.len().saturating_sub(1))
}

fn located(kw: Kw, e: ShapeParamError, a: &Args) -> Stop {
    let span = match &e {
        ShapeParamError::NotFinite { param }
        | ShapeParamError::Negative { param, .. }
        | ShapeParamError::NotPositive { param, .. }
        | ShapeParamError::ZeroVector { param }
        | ShapeParamError::PointOffPlane { param, .. } => a.span(param_index(kw, *param, a)),
        ShapeParamError::HoleTooLarge { .. } => a.span(a.len() - 1),
        _ => a.span(0).to(a.span(a.len() - 1)),
    };
    param_error(kw, &e, span)
}

fn param_error(kw: Kw, e: &ShapeParamError, span: Span) -> Stop {
    let usage = kw.info().params.map_or("", |p| p.usage);
    Diagnostic::error("rayscene::degenerate", format!("this {}: {e}", kw.text()), span)
        .with_label("here")
        .with_help(format!("write it as {usage}"))
        .into()
}
