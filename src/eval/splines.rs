//! `spline { [type] t1, V1, t2, V2, ... }`, evaluated as `S(t)`.
//!
//! The four kinds, as POV-Ray 3.7 computes them (measured against its output):
//! - `linear_spline` (the default): straight lines between the points;
//! - `quadratic_spline`: on each interval, the parabola through the interval's ends and
//!   the point before it (the first interval uses the first three points);
//! - `cubic_spline`: Hermite cubics whose tangent at a point is the mean of the slopes
//!   of the two chords meeting there; only valid between the second and the
//!   next-to-last point, since the end points serve as tangents;
//! - `natural_spline`: the natural cubic spline through all points (zero curvature at
//!   both ends).
//!
//! Outside the valid range the value of the nearest valid point is returned. Points
//! are kept in order of their parameter; a point with the same parameter as an earlier
//! one replaces it. The result has as many components as the longest vector given.

use std::rc::Rc;

use super::value::{Value, Vector};
use super::{EvalResult, Evaluator, Sink, error};
use crate::diag::Span;
use crate::syntax::ast::{Block, Expr, Item, ItemKind};
use crate::syntax::keywords::Kw;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SplineKind {
    Linear,
    Quadratic,
    Cubic,
    Natural,
}

impl SplineKind {
    fn from_kw(kw: Kw) -> Option<SplineKind> {
        Some(match kw {
            Kw::LinearSpline => SplineKind::Linear,
            Kw::QuadraticSpline => SplineKind::Quadratic,
            Kw::CubicSpline => SplineKind::Cubic,
            Kw::NaturalSpline => SplineKind::Natural,
            _ => return None,
        })
    }

    /// The fewest points the kind can interpolate.
    fn min_points(self) -> usize {
        match self {
            SplineKind::Linear => 2,
            SplineKind::Quadratic | SplineKind::Natural => 3,
            SplineKind::Cubic => 4,
        }
    }

    fn name(self) -> &'static str {
        match self {
            SplineKind::Linear => "linear_spline",
            SplineKind::Quadratic => "quadratic_spline",
            SplineKind::Cubic => "cubic_spline",
            SplineKind::Natural => "natural_spline",
        }
    }
}

#[derive(Clone, Debug)]
pub struct Spline {
    pub kind: SplineKind,
    /// Parameter and value, sorted by parameter.
    pub points: Vec<(f64, [f64; 5])>,
    /// Components of the result (2 to 5).
    pub len: u8,
    /// Second derivatives at the points, for a natural spline.
    curvature: Vec<[f64; 5]>,
}

impl Spline {
    /// The value at `t`.
    pub fn at(&self, t: f64) -> Vector {
        let v = match self.kind {
            SplineKind::Linear => self.linear(t),
            SplineKind::Quadratic => self.quadratic(t),
            SplineKind::Cubic => self.cubic(t),
            SplineKind::Natural => self.natural(t),
        };
        Vector { len: self.len, v }
    }

    /// The index i of the interval [t_i, t_i+1] holding `t`, within `lo..=hi` intervals.
    fn interval(&self, t: f64, lo: usize, hi: usize) -> usize {
        let p = &self.points;
        let mut i = lo;
        while i < hi && t > p[i + 1].0 {
            i += 1;
        }
        i
    }

    fn linear(&self, t: f64) -> [f64; 5] {
        let p = &self.points;
        let (first, last) = (p[0], p[p.len() - 1]);
        if t <= first.0 {
            return first.1;
        }
        if t >= last.0 {
            return last.1;
        }
        let i = self.interval(t, 0, p.len() - 2);
        let (a, b) = (p[i], p[i + 1]);
        let u = (t - a.0) / (b.0 - a.0);
        std::array::from_fn(|k| a.1[k] + u * (b.1[k] - a.1[k]))
    }

    fn quadratic(&self, t: f64) -> [f64; 5] {
        let p = &self.points;
        let (first, last) = (p[0], p[p.len() - 1]);
        if t <= first.0 {
            return first.1;
        }
        if t >= last.0 {
            return last.1;
        }
        let i = self.interval(t, 0, p.len() - 2);
        // The parabola through the point before the interval and its two ends.
        let j = i.max(1) - 1;
        let (a, b, c) = (p[j], p[j + 1], p[j + 2]);
        let la = (t - b.0) * (t - c.0) / ((a.0 - b.0) * (a.0 - c.0));
        let lb = (t - a.0) * (t - c.0) / ((b.0 - a.0) * (b.0 - c.0));
        let lc = (t - a.0) * (t - b.0) / ((c.0 - a.0) * (c.0 - b.0));
        std::array::from_fn(|k| la * a.1[k] + lb * b.1[k] + lc * c.1[k])
    }

    fn cubic(&self, t: f64) -> [f64; 5] {
        let p = &self.points;
        let n = p.len();
        let (first, last) = (p[1], p[n - 2]);
        if t <= first.0 {
            return first.1;
        }
        if t >= last.0 {
            return last.1;
        }
        let i = self.interval(t, 1, n - 3);
        let (p0, p1, p2, p3) = (p[i - 1], p[i], p[i + 1], p[i + 2]);
        let h = p2.0 - p1.0;
        let u = (t - p1.0) / h;
        let (h00, h10, h01, h11) = (
            2.0 * u * u * u - 3.0 * u * u + 1.0,
            u * u * u - 2.0 * u * u + u,
            -2.0 * u * u * u + 3.0 * u * u,
            u * u * u - u * u,
        );
        std::array::from_fn(|k| {
            let slope = |a: (f64, [f64; 5]), b: (f64, [f64; 5])| (b.1[k] - a.1[k]) / (b.0 - a.0);
            let m1 = 0.5 * (slope(p0, p1) + slope(p1, p2));
            let m2 = 0.5 * (slope(p1, p2) + slope(p2, p3));
            h00 * p1.1[k] + h10 * h * m1 + h01 * p2.1[k] + h11 * h * m2
        })
    }

    fn natural(&self, t: f64) -> [f64; 5] {
        let p = &self.points;
        let (first, last) = (p[0], p[p.len() - 1]);
        if t <= first.0 {
            return first.1;
        }
        if t >= last.0 {
            return last.1;
        }
        let i = self.interval(t, 0, p.len() - 2);
        let (a, b) = (p[i], p[i + 1]);
        let (ma, mb) = (self.curvature[i], self.curvature[i + 1]);
        let h = b.0 - a.0;
        let (da, db) = (b.0 - t, t - a.0);
        std::array::from_fn(|k| {
            ma[k] * da * da * da / (6.0 * h)
                + mb[k] * db * db * db / (6.0 * h)
                + (a.1[k] / h - ma[k] * h / 6.0) * da
                + (b.1[k] / h - mb[k] * h / 6.0) * db
        })
    }

    /// Second derivatives of the natural cubic spline (zero at both ends), by the
    /// tridiagonal (Thomas) solve, one component at a time.
    #[allow(clippy::needless_range_loop)]
    fn natural_curvature(points: &[(f64, [f64; 5])]) -> Vec<[f64; 5]> {
        let n = points.len();
        let mut m = vec![[0.0; 5]; n];
        if n < 3 {
            return m;
        }
        let h: Vec<f64> = points.windows(2).map(|w| w[1].0 - w[0].0).collect();
        for k in 0..5 {
            // Rows 1..n-1 of h[i-1] M[i-1] + 2(h[i-1]+h[i]) M[i] + h[i] M[i+1] = r[i].
            let mut diag = vec![0.0; n];
            let mut rhs = vec![0.0; n];
            for i in 1..n - 1 {
                let y = |j: usize| points[j].1[k];
                diag[i] = 2.0 * (h[i - 1] + h[i]);
                rhs[i] = 6.0 * ((y(i + 1) - y(i)) / h[i] - (y(i) - y(i - 1)) / h[i - 1]);
            }
            for i in 2..n - 1 {
                let f = h[i - 1] / diag[i - 1];
                diag[i] -= f * h[i - 1];
                rhs[i] -= f * rhs[i - 1];
            }
            for i in (1..n - 1).rev() {
                let next = if i + 1 < n - 1 { m[i + 1][k] } else { 0.0 };
                m[i][k] = (rhs[i] - h[i] * next) / diag[i];
            }
        }
        m
    }
}

impl Evaluator<'_> {
    /// `spline { ... }`.
    pub(crate) fn spline(&mut self, b: &Block) -> EvalResult<Value> {
        let mut body = SplineBody { kind: None, base: None, points: Vec::new(), pending: None, len: 0 };
        self.run(&b.items, &mut body)?;
        if let Some((_, span)) = body.pending {
            return error("this parameter has no point after it", span, "a value must follow")
                .map_err(|e| e.with_help("a spline lists parameters and points in pairs: `0, <1, 2, 3>, ...`"));
        }
        let base = body.base.take();
        let kind = body.kind.or(base.as_ref().map(|s| s.kind)).unwrap_or(SplineKind::Linear);
        let mut points = base.as_ref().map_or_else(Vec::new, |s| s.points.clone());
        let mut len = base.as_ref().map_or(0, |s| s.len);
        for (t, v, n) in body.points {
            len = len.max(n);
            match points.iter_mut().find(|(pt, _)| *pt == t) {
                Some(existing) => existing.1 = v,
                None => points.push((t, v)),
            }
        }
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        if points.len() < kind.min_points() {
            return error(
                format!("a {} needs at least {} points, this one has {}", kind.name(), kind.min_points(), points.len()),
                b.keyword,
                "too few points",
            );
        }
        let curvature = if kind == SplineKind::Natural { Spline::natural_curvature(&points) } else { Vec::new() };
        Ok(Value::Spline(Rc::new(Spline { kind, points, len: len.max(2), curvature })))
    }

    /// `S(t)`.
    pub(crate) fn call_spline(&mut self, s: &Spline, args: &[Expr], span: Span) -> EvalResult<Value> {
        let [t] = args else {
            return error(format!("a spline takes one parameter, found {}", args.len()), span, "expected `S(t)`");
        };
        let t = self.eval_float(t)?;
        let v = s.at(t);
        super::expr::finite(v.components(), span)?;
        Ok(Value::Vector(v))
    }
}

/// The items of a spline block: its kind, optionally a spline to start from, then
/// parameter and point pairs.
struct SplineBody {
    kind: Option<SplineKind>,
    base: Option<Rc<Spline>>,
    /// Parameter, value, and the value's component count.
    points: Vec<(f64, [f64; 5], u8)>,
    /// A parameter waiting for its point.
    pending: Option<(f64, Span)>,
    len: u8,
}

impl Sink for SplineBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match &item.kind {
            ItemKind::Setting(s) if SplineKind::from_kw(s.kw).is_some() => {
                ev.no_args(s)?;
                self.kind = SplineKind::from_kw(s.kw);
                Ok(())
            }
            ItemKind::Value(e) => {
                let v = ev.eval(e)?;
                if let (Value::Spline(s), true, None) = (&v, self.points.is_empty(), &self.pending) {
                    self.base = Some(s.clone());
                    return Ok(());
                }
                match self.pending.take() {
                    None => {
                        let t = super::expr::expect_float(&v, e.span, format_args!("a float parameter"))?;
                        self.pending = Some((t, e.span));
                    }
                    Some((t, _)) => {
                        let (c, n) = v.components().filter(|(_, n)| *n > 1).ok_or_else(|| {
                            crate::diag::Diagnostic::error(
                                "rayscene::type",
                                format!("expected a vector point, found {}", v.type_name()),
                                e.span,
                            )
                            .with_label("not a vector")
                        })?;
                        super::expr::finite(&c[..n], e.span)?;
                        self.len = self.len.max(n as u8);
                        self.points.push((t, c, n as u8));
                    }
                }
                Ok(())
            }
            _ => super::context::misplaced(item, &super::context::describe(item), "a spline"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The values POV-Ray 3.7 prints for the six points 0:0, 1:1, 2.5:4, 3:2, 5:7, 6:3.
    fn spline(kind: SplineKind) -> Spline {
        let pts = [(0.0, 0.0), (1.0, 1.0), (2.5, 4.0), (3.0, 2.0), (5.0, 7.0), (6.0, 3.0)];
        let points: Vec<(f64, [f64; 5])> = pts.iter().map(|&(t, v)| (t, [v, 0.0, 0.0, 0.0, 0.0])).collect();
        let curvature = if kind == SplineKind::Natural { Spline::natural_curvature(&points) } else { Vec::new() };
        Spline { kind, points, len: 3, curvature }
    }

    #[track_caller]
    fn check(kind: SplineKind, expected: &[(f64, f64)]) {
        let s = spline(kind);
        for &(t, want) in expected {
            let got = s.at(t).v[0];
            assert!((got - want).abs() < 1e-5, "{kind:?} at {t}: {got} vs POV-Ray's {want}");
        }
    }

    #[test]
    fn splines_match_pov_ray() {
        check(SplineKind::Linear, &[(-0.5, 0.0), (0.25, 0.25), (1.75, 2.5), (3.25, 2.625), (6.5, 3.0)]);
        check(SplineKind::Quadratic, &[(0.25, 0.175), (1.5, 1.8), (2.75, 3.1875), (4.0, 1.9), (5.5, 5.54167)]);
        check(
            SplineKind::Cubic,
            &[(0.5, 1.0), (1.25, 1.51736), (2.0, 3.61111), (3.25, 2.0918), (4.75, 6.9082), (6.0, 7.0)],
        );
        check(SplineKind::Natural, &[(0.25, 0.0561502), (1.5, 2.7043), (2.75, 2.98585), (4.5, 6.05128), (5.75, 4.429)]);
    }
}
