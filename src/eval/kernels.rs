//! The primitives whose canonical form carries data of its own (a torus's radii, a
//! polygon's points): built from their positional parameters, with the kernel's
//! parameter errors pointed at the parameter they are about.

use std::sync::Arc;

use glam::{DAffine3, DVec2, DVec3};

use super::params::Args;
use super::{EvalResult, Evaluator, Stop};
use crate::diag::{Diagnostic, Span};
use crate::geometry::Shape;
use crate::geometry::crossing::{Param, ShapeParamError};
use crate::geometry::spline2d::SplineKind;
use crate::geometry::{
    disc, lathe, ovus, poly, polygon, prism, quadric, smooth_triangle, sor, sphere_sweep, superellipsoid, torus,
    triangle,
};
use crate::scene::graph::Primitive;
use crate::syntax::keywords::Kw;

/// The keywords written before a swept shape's values: its spline kind and, for a
/// prism, its sweep, with where each was written.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct CurveOptions {
    pub spline: Option<(Kw, Span)>,
    pub conic: Option<Span>,
}

/// Whether `kw` is one of the keywords [`CurveOptions`] holds.
pub(crate) fn is_curve_option(kw: Kw) -> bool {
    matches!(
        kw,
        Kw::LinearSpline
            | Kw::QuadraticSpline
            | Kw::CubicSpline
            | Kw::BezierSpline
            | Kw::BSpline
            | Kw::CbSpline
            | Kw::LinearSweep
            | Kw::ConicSweep
    )
}

/// The shapes that take [`CurveOptions`].
pub(crate) fn takes_curve_options(kw: Kw) -> bool {
    matches!(kw, Kw::Lathe | Kw::Prism | Kw::SphereSweep)
}

/// The primitive of `kw` from its parameters, or `None` if `kw` is not one of these.
pub(crate) fn primitive(
    ev: &mut Evaluator<'_>,
    kw: Kw,
    a: &Args,
    opts: &CurveOptions,
) -> EvalResult<Option<Primitive>> {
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
        Kw::Lathe => {
            let kind =
                spline_kind(kw, opts, &[Kw::LinearSpline, Kw::QuadraticSpline, Kw::CubicSpline, Kw::BezierSpline])?;
            let with = format!(" with {}", kind.keyword());
            let points = counted_points(kw, a, 0, lathe::min_points(kind), &with, &minimums(lathe::min_points))?;
            local(Shape::Lathe(Arc::new(
                lathe::Lathe::new(kind, &points).map_err(|e| curve_error(kw, e, a, 1, lathe::min_points))?,
            )))
        }
        Kw::Sor => {
            let points = counted_points(kw, a, 0, sor::MIN_POINTS, "", SOR_HELP)?;
            local(Shape::Sor(Arc::new(
                sor::Sor::new(&points, false).map_err(|e| curve_error(kw, e, a, 1, |_| sor::MIN_POINTS))?,
            )))
        }
        Kw::Prism => local(Shape::Prism(Arc::new(prism_of(ev, a, opts)?))),
        Kw::SphereSweep => local(Shape::SphereSweep(Arc::new(sphere_sweep_of(a, opts)?))),
        _ => return Ok(None),
    };
    Ok(Some(prim))
}

/// The spline kind the options name, checked against those `kw` takes; linear by default.
fn spline_kind(kw: Kw, opts: &CurveOptions, allowed: &[Kw]) -> EvalResult<SplineKind> {
    let Some((skw, span)) = opts.spline else { return Ok(SplineKind::Linear) };
    if !allowed.contains(&skw) {
        let names: Vec<&str> = allowed.iter().map(|k| k.text()).collect();
        return Err(Diagnostic::error(
            "rayscene::parameters",
            format!("a {} cannot use `{}`", kw.text(), skw.text()),
            span,
        )
        .with_label("not a spline this shape takes")
        .with_help(format!("a {} takes {}", kw.text(), names.join(", ")))
        .into());
    }
    Ok(match skw {
        Kw::QuadraticSpline => SplineKind::Quadratic,
        Kw::CubicSpline | Kw::CbSpline => SplineKind::Cubic,
        Kw::BezierSpline => SplineKind::Bezier,
        _ => SplineKind::Linear,
    })
}

/// The fewest points per spline kind, for help lines.
fn minimums(min: impl Fn(SplineKind) -> usize) -> String {
    let kinds = [SplineKind::Linear, SplineKind::Quadratic, SplineKind::Cubic, SplineKind::Bezier];
    let parts: Vec<String> = kinds
        .iter()
        .map(|&k| match k {
            SplineKind::Bezier => format!("{} {} per segment", k.keyword(), min(k)),
            _ => format!("{} {}", k.keyword(), min(k)),
        })
        .collect();
    format!("the fewest points are: {}", parts.join(", "))
}

/// The 2D points after the count at `count_at`, checking that the count matches them and
/// that there are at least `min` (`kind` names the spline kind for the message, `help`
/// lists the minimums).
fn counted_points(kw: Kw, a: &Args, count_at: usize, min: usize, kind: &str, help: &str) -> EvalResult<Vec<DVec2>> {
    let n = a.float(count_at);
    let given = a.len() - count_at - 1;
    if n.fract() != 0.0 || n < 0.0 || n as usize != given {
        return Err(Diagnostic::error(
            "rayscene::parameters",
            format!("this {} says it has {n} points, but {given} follow", kw.text()),
            a.span(count_at),
        )
        .with_label("the number of points")
        .with_help(format!("the number before the points must be how many points follow; {help}"))
        .into());
    }
    if given < min {
        let at = if given == 0 { a.span(count_at) } else { a.span(count_at + 1).to(a.span(a.len() - 1)) };
        return Err(Diagnostic::error(
            "rayscene::parameters",
            format!("a {}{kind} needs at least {min} points, but it has {given}", kw.text()),
            at,
        )
        .with_label("too few points")
        .with_help(help.to_string())
        .into());
    }
    Ok((count_at + 1..a.len()).map(|i| a.vec3(i).truncate()).collect())
}

/// A kernel's error about a curve's points, located at the point it names; `first` is
/// the index of the first point among the block's values.
/// `prism { [sweep] [spline] h1, h2, N, points }`, warning where POV-Ray does about an
/// outline that does not close.
fn prism_of(ev: &mut Evaluator<'_>, a: &Args, opts: &CurveOptions) -> EvalResult<prism::Prism> {
    let kw = Kw::Prism;
    let kind = spline_kind(kw, opts, &[Kw::LinearSpline, Kw::QuadraticSpline, Kw::CubicSpline, Kw::BezierSpline])?;
    let with = format!(" with {}", kind.keyword());
    let points = counted_points(kw, a, 2, prism::min_points(kind), &with, &minimums(prism::min_points))?;
    let (p, closure) = prism::Prism::new(kind, opts.conic.is_some(), a.float(0), a.float(1), &points)
        .map_err(|e| curve_error(kw, e, a, 3, prism::min_points))?;
    let last = a.span(a.len() - 1);
    match closure {
        prism::Closure::Closed => {}
        prism::Closure::AutoClosed => ev.warn(
            Diagnostic::warning("rayscene::prism", "this prism's last outline is not closed", last)
                .with_label("the outline ends here")
                .with_help("repeat the outline's first point at its end; it was closed for you, as POV-Ray does"),
        ),
        prism::Closure::NotClosed => ev.warn(
            Diagnostic::warning("rayscene::prism", "this prism's outline is not closed, so it is not drawn", last)
                .with_label("the outline ends here")
                .with_help(
                    "end each sub-polygon at its first point (for quadratic and cubic splines, the point after the \
                     steering one), as POV-Ray requires; POV-Ray ignores such a prism too",
                ),
        ),
    }
    Ok(p)
}

/// `sphere_sweep { spline N, <c1>, r1, ... }`: the count must match the pairs given.
fn sphere_sweep_of(a: &Args, opts: &CurveOptions) -> EvalResult<sphere_sweep::SphereSweep> {
    use sphere_sweep::SweepKind;
    let kind = match opts.spline {
        None => SweepKind::Linear,
        Some((Kw::LinearSpline, _)) => SweepKind::Linear,
        Some((Kw::BSpline, _)) => SweepKind::BSpline,
        Some((Kw::CubicSpline | Kw::CbSpline, _)) => SweepKind::CatmullRom,
        Some((other, span)) => {
            return Err(Diagnostic::error(
                "rayscene::parameters",
                format!("a sphere_sweep cannot use `{}`", other.text()),
                span,
            )
            .with_label("not a spline this shape takes")
            .with_help("a sphere_sweep takes linear_spline, b_spline or cubic_spline (also written cb_spline)")
            .into());
        }
    };
    let help = "the fewest spheres are: linear_spline 2, b_spline 4, cubic_spline 4";
    let n = a.float(0);
    let given = a.len() - 1;
    if n.fract() != 0.0 || n < 0.0 || 2.0 * n != given as f64 {
        return Err(Diagnostic::error(
            "rayscene::parameters",
            format!("this sphere_sweep says it has {n} spheres, but {given} values follow"),
            a.span(0),
        )
        .with_label("the number of spheres")
        .with_help(format!("each sphere is a centre and a radius: N spheres take 2N values; {help}"))
        .into());
    }
    let mut spheres = Vec::with_capacity(given / 2);
    for i in 0..given / 2 {
        let r = a.vec3(2 + 2 * i);
        if r.x != r.y || r.y != r.z {
            return Err(Diagnostic::error(
                "rayscene::parameters",
                "expected a radius, found a vector",
                a.span(2 + 2 * i),
            )
            .with_label("a sphere's radius")
            .with_help(format!("write the spheres as <centre>, radius; {help}"))
            .into());
        }
        spheres.push((a.vec3(1 + 2 * i), r.x));
    }
    sphere_sweep::SphereSweep::new(kind, &spheres).map_err(|e| {
        let span = match e {
            ShapeParamError::TooFewSpheres { .. } => a.span(0).to(a.span(a.len() - 1)),
            _ => a.span(0),
        };
        Diagnostic::error("rayscene::degenerate", format!("this sphere_sweep: {e}"), span)
            .with_label("here")
            .with_help(help)
            .into()
    })
}

/// What the fewest points of a sor are.
const SOR_HELP: &str = "a sor needs at least 4 points: the first and the last only steer the slopes at the ends";

fn curve_error(kw: Kw, e: ShapeParamError, a: &Args, first: usize, min: fn(SplineKind) -> usize) -> Stop {
    let span = match &e {
        ShapeParamError::NotFinite { param: Param::Point(i) }
        | ShapeParamError::Negative { param: Param::Point(i), .. }
        | ShapeParamError::NotIncreasing { param: Param::Point(i) }
        | ShapeParamError::LevelSlope { param: Param::Point(i) } => a.span((first + i).min(a.len() - 1)),
        _ => a.span(first.min(a.len() - 1)).to(a.span(a.len() - 1)),
    };
    let usage = kw.info().params.map_or("", |p| p.usage);
    let help = match e {
        ShapeParamError::TooFewSplinePoints { .. } | ShapeParamError::BezierPointCount { .. } => {
            format!("{}; write it as {usage}", minimums(min))
        }
        _ => format!("write it as {usage}"),
    };
    Diagnostic::error("rayscene::degenerate", format!("this {}: {e}", kw.text()), span)
        .with_label("here")
        .with_help(help)
        .into()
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
