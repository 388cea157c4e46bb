//! `isosurface { function { f(x, y, z) } contained_by { box | sphere } ... }`: the
//! surface where a user function equals the threshold, inside where it is below.
//!
//! The roots are found as POV-Ray finds them: the part of the ray inside the container
//! is cut in halves, and a half is dropped when the function cannot reach the
//! threshold in it, given that it changes by at most `max_gradient` per unit of
//! distance; halving stops at `accuracy`, and the crossing is placed in the last
//! interval by linear interpolation. Only a sign change counts as a crossing, so the
//! crossings before a point always agree with the inside test. The container's own
//! surface closes the shape where the function is inside at it, unless `open`.
//!
//! The steepest slope met between samples is kept, so that a render can say when
//! `max_gradient` was too low (the surface may then have holes), as POV-Ray does.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use glam::DVec3;

use super::crossing::{Crossing, Param, ShapeParamError, check_finite};
use super::{Aabb, Interval, LocalHit, Ray, solve_quadratic};
use crate::function::Function;

/// The shape that bounds the search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Container {
    Box(Aabb),
    Sphere { centre: DVec3, radius: f64 },
}

impl Container {
    fn contains(&self, p: DVec3) -> bool {
        match *self {
            Container::Box(b) => p.cmpge(b.min).all() && p.cmple(b.max).all(),
            Container::Sphere { centre, radius } => p.distance_squared(centre) <= radius * radius,
        }
    }

    fn bounds(&self) -> Aabb {
        match *self {
            Container::Box(b) => b,
            Container::Sphere { centre, radius } => Aabb::new(centre - radius, centre + radius),
        }
    }

    /// Where the line enters and leaves the container, with the outward normals there.
    fn span(&self, ray: &Ray) -> Option<((f64, DVec3), (f64, DVec3))> {
        match *self {
            Container::Box(b) => {
                let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
                let (mut n0, mut n1) = (DVec3::ZERO, DVec3::ZERO);
                for axis in 0..3 {
                    let (o, d) = (ray.origin[axis], ray.dir[axis]);
                    if d == 0.0 {
                        if o < b.min[axis] || o > b.max[axis] {
                            return None;
                        }
                        continue;
                    }
                    let (mut a, mut c) = ((b.min[axis] - o) / d, (b.max[axis] - o) / d);
                    let mut na = DVec3::ZERO;
                    na[axis] = -1.0;
                    let mut nc = -na;
                    if a > c {
                        std::mem::swap(&mut a, &mut c);
                        std::mem::swap(&mut na, &mut nc);
                    }
                    if a > t0 {
                        (t0, n0) = (a, na);
                    }
                    if c < t1 {
                        (t1, n1) = (c, nc);
                    }
                }
                (t0 <= t1 && t0.is_finite() && t1.is_finite()).then_some(((t0, n0), (t1, n1)))
            }
            Container::Sphere { centre, radius } => {
                let w = ray.origin - centre;
                let (t0, t1) =
                    solve_quadratic(ray.dir.length_squared(), w.dot(ray.dir), w.length_squared() - radius * radius)?;
                Some(((t0, ray.at(t0) - centre), (t1, ray.at(t1) - centre)))
            }
        }
    }
}

/// The steepest slope found while tracing, shared by the render threads.
#[derive(Debug, Default)]
pub struct GradientMonitor {
    /// The bits of a non-negative f64, whose order they keep.
    found: AtomicU64,
}

impl GradientMonitor {
    fn record(&self, slope: f64) {
        if slope.is_finite() && slope > 0.0 {
            self.found.fetch_max(slope.to_bits(), Ordering::Relaxed);
        }
    }

    /// The steepest slope found so far.
    pub fn found(&self) -> f64 {
        f64::from_bits(self.found.load(Ordering::Relaxed))
    }
}

/// What an isosurface is made of, as written.
#[derive(Clone, Debug)]
pub struct IsoParams {
    pub function: Arc<Function>,
    pub container: Container,
    pub threshold: f64,
    pub accuracy: f64,
    pub max_gradient: f64,
    /// POV-Ray's `evaluate P0, P1, P2`: the gradient bound adapts, from P0 up.
    pub evaluate: Option<[f64; 3]>,
    pub open: bool,
    /// Accepted for POV-Ray's `max_trace` and `all_intersections`: every crossing is
    /// always found (a CSG parent needs them all), so these change nothing.
    pub max_trace: u32,
    pub all_intersections: bool,
}

/// An isosurface in its own space (see the module docs).
#[derive(Debug)]
pub struct Isosurface {
    pub p: IsoParams,
    pub monitor: Arc<GradientMonitor>,
}

impl PartialEq for Isosurface {
    /// Two isosurfaces are the same only if they are one: functions have no equality.
    fn eq(&self, other: &Isosurface) -> bool {
        std::ptr::eq(self, other)
    }
}

/// POV-Ray's defaults.
pub const DEFAULT_ACCURACY: f64 = 0.001;
pub const DEFAULT_MAX_GRADIENT: f64 = 1.1;

/// Halving depth limit, whatever the accuracy: 2^-60 of the span.
const MAX_DEPTH: u32 = 60;

impl Isosurface {
    pub fn new(p: IsoParams) -> Result<Isosurface, ShapeParamError> {
        check_finite(&[
            (Param::Named("threshold"), p.threshold),
            (Param::Named("accuracy"), p.accuracy),
            (Param::Named("max_gradient"), p.max_gradient),
        ])?;
        if p.accuracy <= 0.0 {
            return Err(ShapeParamError::NotPositive { param: Param::Named("accuracy"), value: p.accuracy });
        }
        if p.max_gradient <= 0.0 {
            return Err(ShapeParamError::NotPositive { param: Param::Named("max_gradient"), value: p.max_gradient });
        }
        if let Some(e) = p.evaluate {
            check_finite(&[(Param::Named("evaluate"), e[0]), (Param::Named("evaluate"), e[1])])?;
            if e[0] <= 0.0 {
                return Err(ShapeParamError::NotPositive { param: Param::Named("evaluate"), value: e[0] });
            }
        }
        match p.container {
            Container::Sphere { radius, .. } if radius <= 0.0 => {
                return Err(ShapeParamError::NotPositive { param: Param::Named("container radius"), value: radius });
            }
            _ => {}
        }
        Ok(Isosurface { p, monitor: Arc::new(GradientMonitor::default()) })
    }

    pub fn name(&self) -> &'static str {
        "isosurface"
    }

    /// The function minus the threshold at `p`.
    fn value(&self, p: DVec3) -> f64 {
        self.p.function.eval(&[p.x, p.y, p.z]) - self.p.threshold
    }

    /// The function's gradient at `p` by central differences: the outward normal.
    fn gradient(&self, p: DVec3) -> DVec3 {
        let b = self.p.container.bounds();
        let h = 1e-6 * (b.max - b.min).max_element().max(1e-3);
        let d = |e: DVec3| self.value(p + h * e) - self.value(p - h * e);
        DVec3::new(d(DVec3::X), d(DVec3::Y), d(DVec3::Z)) / (2.0 * h)
    }

    fn normal_at(&self, p: DVec3, ray: &Ray) -> DVec3 {
        let g = self.gradient(p);
        if g.is_finite() && g != DVec3::ZERO { g } else { -ray.dir }
    }

    /// POV-Ray's inside: within the container and below the threshold.
    pub fn inside(&self, p: DVec3) -> bool {
        self.p.container.contains(p) && self.value(p) < 0.0
    }

    pub fn bounds(&self) -> Option<Aabb> {
        Some(self.p.container.bounds())
    }

    /// The nearest crossing only: the search stops at the first root.
    pub fn first_hit(&self, ray: &Ray, range: Interval) -> Option<LocalHit> {
        let mut first = None;
        self.search(ray, range, &mut |c| {
            first = Some(LocalHit::new(c.t, c.normal));
            false
        });
        first
    }

    /// Every crossing within `range`, ascending, appended to `out`.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        self.search(ray, range, &mut |c| {
            out.push(c);
            true
        });
    }

    /// Calls `found` with each crossing in ascending order, while it returns true.
    fn search(&self, ray: &Ray, range: Interval, found: &mut dyn FnMut(Crossing) -> bool) {
        let len = ray.dir.length();
        if !(len > 0.0 && len.is_finite()) {
            return;
        }
        let Some(((c0, n0), (c1, n1))) = self.p.container.span(ray) else { return };
        let (t0, t1) = (c0.max(range.min), c1.min(range.max));
        if t0 >= t1 || t0.is_nan() || t1.is_nan() {
            return;
        }
        let f0 = self.value(ray.at(t0));
        let f1 = self.value(ray.at(t1));
        // Entering through the container's wall where the function is inside.
        if !self.p.open && c0 > range.min && f0 < 0.0 && !found(Crossing { t: c0, normal: n0 }) {
            return;
        }
        let mut s = Search {
            iso: self,
            ray,
            len,
            gradient: self.p.evaluate.map_or(self.p.max_gradient, |e| e[0]),
            steepest: 0.0,
            found,
            stopped: false,
            range,
        };
        s.interval(t0, f0, t1, f1, 0);
        let stopped = s.stopped;
        self.monitor.record(s.steepest);
        if stopped {
            return;
        }
        if !self.p.open && c1 < range.max && f1 < 0.0 {
            found(Crossing { t: c1, normal: n1 });
        }
    }
}

/// One ray's root search.
struct Search<'a> {
    iso: &'a Isosurface,
    ray: &'a Ray,
    /// Object-space length of a unit of `t`.
    len: f64,
    /// The slope bound in use.
    gradient: f64,
    steepest: f64,
    found: &'a mut dyn FnMut(Crossing) -> bool,
    stopped: bool,
    range: Interval,
}

impl Search<'_> {
    fn interval(&mut self, ta: f64, fa: f64, tb: f64, fb: f64, depth: u32) {
        if self.stopped {
            return;
        }
        let dist = (tb - ta) * self.len;
        let slope = (fb - fa).abs() / dist;
        if slope > self.steepest {
            self.steepest = slope;
        }
        if let Some([_, factor, _]) = self.iso.p.evaluate
            && slope > self.gradient
        {
            self.gradient = slope * factor.max(1.0);
        }
        let crosses = (fa < 0.0) != (fb < 0.0);
        if !crosses && fa.abs() + fb.abs() > self.gradient * dist {
            return;
        }
        if dist <= self.iso.p.accuracy || depth >= MAX_DEPTH {
            if crosses {
                let t = ta + (tb - ta) * (fa / (fa - fb));
                let t = if t.is_finite() { t.clamp(ta, tb) } else { 0.5 * (ta + tb) };
                if !(self.range.surrounds(t)) {
                    return;
                }
                let normal = self.iso.normal_at(self.ray.at(t), self.ray);
                if !(self.found)(Crossing { t, normal }) {
                    self.stopped = true;
                }
            }
            return;
        }
        let tm = 0.5 * (ta + tb);
        let fm = self.iso.value(self.ray.at(tm));
        self.interval(ta, fa, tm, fm, depth + 1);
        self.interval(tm, fm, tb, fb, depth + 1);
    }
}

#[cfg(test)]
mod tests;
