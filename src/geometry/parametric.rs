//! `parametric { function { x(u, v) }, function { y(u, v) }, function { z(u, v) }
//! <u1, v1>, <u2, v2> contained_by { ... } max_gradient accuracy precompute }`: the
//! surface traced by the point (x, y, z)(u, v) over a rectangle of (u, v).
//!
//! Found as POV-Ray finds it: the rectangle is split into quarters, and each piece is
//! bounded by a box around the point at its centre, widened by `max_gradient` times the
//! piece's half-extent in u plus in v (no coordinate can change faster than that). A
//! piece whose box the ray misses, or meets beyond the nearest hit so far, is dropped;
//! the nearest pieces are split first, down to boxes smaller than `accuracy`, where the
//! ray is taken to hit the surface. The normal is the cross product of the surface's
//! tangents in u and v. A parametric surface has no inside.

use std::sync::Arc;

use glam::DVec3;

use super::crossing::{Crossing, Param, ShapeParamError, check_finite};
use super::isosurface::Container;
use super::{Aabb, Interval, LocalHit, Ray};
use crate::function::Function;

/// What a parametric surface is made of, as written.
#[derive(Clone, Debug)]
pub struct ParametricParams {
    pub functions: [Arc<Function>; 3],
    pub uv_min: (f64, f64),
    pub uv_max: (f64, f64),
    pub container: Container,
    pub max_gradient: f64,
    pub accuracy: f64,
    /// POV-Ray's `precompute depth, x, y, z`: accepted; the bounds always come from
    /// `max_gradient`.
    pub precompute: Option<u32>,
}

#[derive(Debug)]
pub struct Parametric {
    pub p: ParametricParams,
}

impl PartialEq for Parametric {
    /// Functions have no equality: two surfaces are the same only if they are one.
    fn eq(&self, other: &Parametric) -> bool {
        std::ptr::eq(self, other)
    }
}

/// POV-Ray's defaults.
pub const DEFAULT_ACCURACY: f64 = 0.001;
pub const DEFAULT_MAX_GRADIENT: f64 = 1.0;

/// Splitting stops here whatever the accuracy.
const MAX_DEPTH: u32 = 40;

impl Parametric {
    pub fn new(p: ParametricParams) -> Result<Parametric, ShapeParamError> {
        check_finite(&[
            (Param::Named("accuracy"), p.accuracy),
            (Param::Named("max_gradient"), p.max_gradient),
            (Param::Named("u range"), p.uv_min.0),
            (Param::Named("u range"), p.uv_max.0),
            (Param::Named("v range"), p.uv_min.1),
            (Param::Named("v range"), p.uv_max.1),
        ])?;
        if p.accuracy <= 0.0 {
            return Err(ShapeParamError::NotPositive { param: Param::Named("accuracy"), value: p.accuracy });
        }
        if p.max_gradient <= 0.0 {
            return Err(ShapeParamError::NotPositive { param: Param::Named("max_gradient"), value: p.max_gradient });
        }
        Ok(Parametric { p })
    }

    fn point(&self, u: f64, v: f64) -> DVec3 {
        let [fx, fy, fz] = &self.p.functions;
        let args = [u, v, 0.0];
        let call = |f: &Function| f.eval(&args[..f.arity.min(3)]);
        DVec3::new(call(fx), call(fy), call(fz))
    }

    fn normal(&self, u: f64, v: f64, ray: &Ray) -> DVec3 {
        let hu = 1e-6 * (self.p.uv_max.0 - self.p.uv_min.0).abs().max(1e-6);
        let hv = 1e-6 * (self.p.uv_max.1 - self.p.uv_min.1).abs().max(1e-6);
        let du = (self.point(u + hu, v) - self.point(u - hu, v)) / (2.0 * hu);
        let dv = (self.point(u, v + hv) - self.point(u, v - hv)) / (2.0 * hv);
        let n = du.cross(dv);
        if n.is_finite() && n != DVec3::ZERO { n } else { -ray.dir }
    }

    pub fn bounds(&self) -> Option<Aabb> {
        Some(match self.p.container {
            Container::Box(b) => b,
            Container::Sphere { centre, radius } => Aabb::new(centre - radius, centre + radius),
        })
    }

    /// No inside: a parametric surface is a sheet.
    pub fn inside(&self, _p: DVec3) -> bool {
        false
    }

    pub fn first_hit(&self, ray: &Ray, range: Interval) -> Option<LocalHit> {
        let mut best: Option<(f64, f64, f64)> = None;
        let container = self.bounds()?;
        let (u0, v0) = self.p.uv_min;
        let (u1, v1) = self.p.uv_max;
        let mut s = Search { par: self, ray, range, container, limit: range.max, leaves: None };
        s.piece(u0.min(u1), u0.max(u1), v0.min(v1), v0.max(v1), 0, &mut best);
        best.map(|(t, u, v)| LocalHit { t, normal: self.normal(u, v, ray), uv: glam::DVec2::new(u, v) })
    }

    /// Every crossing: the pieces the ray meets at full depth, one crossing per group
    /// of touching pieces.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let Some(container) = self.bounds() else { return };
        let (u0, v0) = self.p.uv_min;
        let (u1, v1) = self.p.uv_max;
        let mut s = Search { par: self, ray, range, container, limit: range.max, leaves: Some(Vec::new()) };
        let mut best = None;
        s.piece(u0.min(u1), u0.max(u1), v0.min(v1), v0.max(v1), 0, &mut best);
        let mut leaves = s.leaves.unwrap_or_default();
        leaves.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        let len = ray.dir.length();
        let gap = 4.0 * self.p.accuracy / len.max(f64::MIN_POSITIVE);
        let mut last: Option<f64> = None;
        for (t, u, v) in leaves {
            if last.is_some_and(|l| t - l <= gap) {
                last = Some(t);
                continue;
            }
            last = Some(t);
            out.push(Crossing { t, normal: self.normal(u, v, ray) });
        }
    }
}

struct Search<'a> {
    par: &'a Parametric,
    ray: &'a Ray,
    range: Interval,
    container: Aabb,
    /// No hit beyond this matters (the nearest so far, when only that is wanted).
    limit: f64,
    /// Every leaf hit, when all are wanted.
    leaves: Option<Vec<(f64, f64, f64)>>,
}

impl Search<'_> {
    fn piece(&mut self, ua: f64, ub: f64, va: f64, vb: f64, depth: u32, best: &mut Option<(f64, f64, f64)>) {
        let Some(t) = self.enter(ua, ub, va, vb) else { return };
        let (hu, hv) = (0.5 * (ub - ua), 0.5 * (vb - va));
        let size = 2.0 * self.par.p.max_gradient * (hu + hv);
        if size <= self.par.p.accuracy || depth >= MAX_DEPTH {
            // A piece around the ray's origin is the surface the ray leaves.
            if !self.range.surrounds(t) {
                return;
            }
            self.record((t, ua + hu, va + hv), best);
            return;
        }
        let (um, vm) = (ua + hu, va + hv);
        let mut quarters = [(ua, um, va, vm), (um, ub, va, vm), (ua, um, vm, vb), (um, ub, vm, vb)]
            .map(|q| (self.enter(q.0, q.1, q.2, q.3).unwrap_or(f64::INFINITY), q));
        quarters.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        for (t, q) in quarters {
            if t.is_finite() && t < self.limit {
                self.piece(q.0, q.1, q.2, q.3, depth + 1, best);
            }
        }
    }

    fn record(&mut self, hit: (f64, f64, f64), best: &mut Option<(f64, f64, f64)>) {
        match &mut self.leaves {
            Some(l) => l.push(hit),
            None => {
                if best.is_none_or(|b| hit.0 < b.0) {
                    *best = Some(hit);
                    self.limit = hit.0;
                }
            }
        }
    }

    /// Where the ray enters the bounding box of the piece (clipped to the container and
    /// the range), if it does.
    fn enter(&self, ua: f64, ub: f64, va: f64, vb: f64) -> Option<f64> {
        let (hu, hv) = (0.5 * (ub - ua), 0.5 * (vb - va));
        let c = self.par.point(ua + hu, va + hv);
        let r = self.par.p.max_gradient * (hu + hv);
        let b = Aabb::new(c - r, c + r).intersect(self.container);
        if b.is_empty() || !c.is_finite() {
            return None;
        }
        let (mut t0, mut t1) = (self.range.min, self.range.max.min(self.limit));
        for axis in 0..3 {
            let (o, d) = (self.ray.origin[axis], self.ray.dir[axis]);
            if d == 0.0 {
                if o < b.min[axis] || o > b.max[axis] {
                    return None;
                }
                continue;
            }
            let (a, e) = ((b.min[axis] - o) / d, (b.max[axis] - o) / d);
            t0 = t0.max(a.min(e));
            t1 = t1.min(a.max(e));
        }
        (t0 <= t1).then_some(t0)
    }
}

#[cfg(test)]
mod tests;
