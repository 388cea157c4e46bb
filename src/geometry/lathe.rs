//! `lathe { [spline] N, <r1, y1>, ..., <rN, yN> [sturm] }`: a 2D curve in (r, y) spun
//! about the y axis.
//!
//! The curve is made of [`Segment`]s (see [`super::spline2d`] for POV-Ray's rules per
//! spline kind). A ray `o + t d` meets segment `(r(s), y(s))` where
//! `y(s) = o.y + t d.y` and `|o.xz + t d.xz|^2 = r(s)^2`; eliminating t gives a polynomial
//! in s of twice the segment's degree (at most 6), solved for s in [0, 1] by the shared
//! root solver, t then following from the height. A ray (nearly) level with the xz plane
//! is solved the other way round: the heights where the curve is at the ray's level,
//! then the circle of that radius.
//!
//! POV-Ray's inside test: a point is inside when a half-line from it, outward and level,
//! crosses the curve an odd number of times (counting only within the curve's radial
//! and height bounds). A lathe has no caps: where the curve is not closed, the surface
//! is open.

use glam::{DVec2, DVec3};

use super::crossing::{Crossing, Param, ShapeParamError, check_finite, clip_to_box, sort_from};
use super::solve::{SmallRoots, roots_in};
use super::spline2d::{Segment, SplineKind, bounds_of, mul};
use super::{Aabb, Interval, Ray};

/// A lathe in its canonical place (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Lathe {
    pub kind: SplineKind,
    segs: Vec<Segment>,
    /// The curve's box in (r, y).
    min: DVec2,
    max: DVec2,
}

/// The fewest points each spline kind takes, for errors and help.
pub fn min_points(kind: SplineKind) -> usize {
    match kind {
        SplineKind::Linear => 2,
        SplineKind::Quadratic => 3,
        SplineKind::Cubic | SplineKind::Bezier => 4,
    }
}

impl Lathe {
    /// The lathe through `points` (r, y). POV-Ray's rules: enough points for the spline
    /// kind, a multiple of four for Bezier, and no negative radius except at the first
    /// and last points (which only steer the slope of a quadratic or cubic spline).
    pub fn new(kind: SplineKind, points: &[DVec2]) -> Result<Lathe, ShapeParamError> {
        let n = points.len();
        let min = min_points(kind);
        if n < min {
            return Err(ShapeParamError::TooFewSplinePoints { kind: kind.keyword(), min, found: n });
        }
        if kind == SplineKind::Bezier && !n.is_multiple_of(4) {
            return Err(ShapeParamError::BezierPointCount { found: n });
        }
        for (i, p) in points.iter().enumerate() {
            check_finite(&[(Param::Point(i), p.x), (Param::Point(i), p.y)])?;
            let steering = matches!(kind, SplineKind::Quadratic | SplineKind::Cubic) && (i == 0 || i == n - 1);
            if p.x < 0.0 && !steering {
                return Err(ShapeParamError::Negative { param: Param::Point(i), value: p.x });
            }
        }
        let p = points;
        let segs: Vec<Segment> = match kind {
            SplineKind::Linear => (0..n - 1).map(|i| Segment::linear(p[i], p[i + 1])).collect(),
            SplineKind::Quadratic => (0..n - 2).map(|i| Segment::quadratic(p[i], p[i + 1], p[i + 2])).collect(),
            SplineKind::Cubic => (0..n - 3).map(|i| Segment::cubic(p[i], p[i + 1], p[i + 2], p[i + 3])).collect(),
            SplineKind::Bezier => {
                (0..n / 4).map(|j| Segment::bezier(p[4 * j], p[4 * j + 1], p[4 * j + 2], p[4 * j + 3])).collect()
            }
        };
        let (min, max) = bounds_of(&segs);
        Ok(Lathe { kind, segs, min, max })
    }

    /// The box around the solid of revolution.
    pub fn bounds(&self) -> Option<Aabb> {
        Some(self.box_bounds())
    }

    fn box_bounds(&self) -> Aabb {
        let r = self.max.x.abs().max(self.min.x.abs());
        Aabb::new(DVec3::new(-r, self.min.y, -r), DVec3::new(r, self.max.y, r))
    }

    fn size(&self) -> f64 {
        (self.max - self.min).max_element().max(self.max.x.abs())
    }

    /// Every crossing within `range`, ascending, appended to `out`.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let start = out.len();
        let Some((t0, t1)) = clip_to_box(ray, &self.box_bounds(), range) else { return };
        // Work about the middle of the clipped span, so a far-away origin costs nothing.
        let mid = 0.5 * (t0 + t1);
        let o = ray.at(mid);
        let d = ray.dir;
        let dxz2 = d.x * d.x + d.z * d.z;
        let m = o.x * d.x + o.z * d.z;
        let oxz2 = o.x * o.x + o.z * o.z;
        // The ray's distance from the axis: segments entirely nearer the axis are missed.
        let axis_dist = if dxz2 > 0.0 { (o.x * d.z - o.z * d.x).abs() / dxz2.sqrt() } else { oxz2.sqrt() };
        let (ya, yb) = (o.y + (t0 - mid) * d.y, o.y + (t1 - mid) * d.y);
        let (ylo, yhi) = (ya.min(yb), ya.max(yb));
        let level = d.y.abs() <= 1e-10 * d.length();
        let mut roots = SmallRoots::new();
        let mut ts = SmallRoots::new();
        for (j, seg) in self.segs.iter().enumerate() {
            let pad = 1e-9 * self.size();
            if seg.max.x.abs().max(seg.min.x.abs()) + pad < axis_dist || seg.max.y + pad < ylo || seg.min.y - pad > yhi
            {
                continue;
            }
            if level {
                seg.solve_axis(1, o.y, &mut roots);
                for &s in roots.as_slice() {
                    let r = seg.at(s).x;
                    roots_in(&[dxz2, 2.0 * m, oxz2 - r * r], t0 - mid, t1 - mid, &mut ts);
                    for &u in ts.as_slice() {
                        self.push(out, range, mid + u, o + u * d, j, s);
                    }
                }
                continue;
            }
            // W(s) = y(s) - o.y and R(s) = r(s), lowest power first.
            let w = [seg.d.y - o.y, seg.c.y, seg.b.y, seg.a.y];
            let r = [seg.d.x, seg.c.x, seg.b.x, seg.a.x];
            let (ww, rr) = (mul(&w, &w), mul(&r, &r));
            let mut poly = [0.0; 7];
            for (k, c) in poly.iter_mut().enumerate() {
                let wk = if k < 4 { w[k] } else { 0.0 };
                *c = ww[k] * dxz2 + 2.0 * wk * d.y * m + d.y * d.y * (if k == 0 { oxz2 } else { 0.0 })
                    - d.y * d.y * rr[k];
            }
            let deg = 2 * self.kind.degree();
            let high_first: Vec<f64> = poly[..=deg].iter().rev().copied().collect();
            roots_in(&high_first, 0.0, 1.0, &mut roots);
            for &s in roots.as_slice() {
                let q = seg.at(s);
                let mut u = (q.y - o.y) / d.y;
                // For a ray nearer level than steep the height divides by a small d.y;
                // the circle of radius r(s) then gives t more precisely (the root
                // nearest the height's).
                if d.y * d.y < dxz2 {
                    roots_in(&[dxz2, 2.0 * m, oxz2 - q.x * q.x], f64::NEG_INFINITY, f64::INFINITY, &mut ts);
                    if let Some(&best) = ts.as_slice().iter().min_by(|a, b| (*a - u).abs().total_cmp(&(*b - u).abs())) {
                        u = best;
                    }
                }
                self.push(out, range, mid + u, o + u * d, j, s);
            }
        }
        sort_from(out, start);
    }

    fn push(&self, out: &mut Vec<Crossing>, range: Interval, t: f64, p: DVec3, seg: usize, s: f64) {
        if range.surrounds(t) {
            out.push(Crossing { t, normal: self.normal(p, seg, s) });
        }
    }

    /// The profile's normal spun round to `p`, turned to face out of the inside.
    fn normal(&self, p: DVec3, seg: usize, s: f64) -> DVec3 {
        let tan = self.segs[seg].tangent(s);
        let rho = p.x.hypot(p.z);
        let mut n2 = DVec2::new(tan.y, -tan.x);
        if n2 == DVec2::ZERO {
            n2 = DVec2::Y;
        }
        let probe = DVec2::new(rho, p.y) + 1e-7 * self.size() * n2.normalize();
        if self.inside_profile(probe.x.abs(), probe.y) {
            n2 = -n2;
        }
        if rho <= 1e-12 * self.size() {
            return DVec3::new(0.0, n2.y.signum(), 0.0);
        }
        DVec3::new(n2.x * p.x / rho, n2.y, n2.x * p.z / rho)
    }

    /// POV-Ray's surface coordinates of the point `p`: u about the y axis as on a
    /// sphere; v the curve's parameter there, each segment an equal share of 0..1.
    pub fn uv(&self, p: DVec3) -> DVec2 {
        let at = DVec2::new(p.x.hypot(p.z), p.y);
        let mut best = (f64::INFINITY, 0.0);
        let mut roots = SmallRoots::new();
        for (j, seg) in self.segs.iter().enumerate() {
            // The parameters at the point's height, or at its radius on a level piece.
            for axis in [1, 0] {
                seg.solve_axis(axis, at[axis], &mut roots);
                for &s in roots.as_slice() {
                    let miss = seg.at(s).distance_squared(at);
                    if miss < best.0 {
                        best = (miss, j as f64 + s);
                    }
                }
            }
        }
        DVec2::new(super::sphere::turn_about_y(p), (best.1 / self.segs.len() as f64).min(1.0))
    }

    /// POV-Ray's inside test (see the module docs).
    pub fn inside(&self, p: DVec3) -> bool {
        self.inside_profile(p.x.hypot(p.z), p.y)
    }

    fn inside_profile(&self, rho: f64, y: f64) -> bool {
        if y < self.min.y || y > self.max.y || rho < self.min.x || rho > self.max.x {
            return false;
        }
        let mut roots = SmallRoots::new();
        let mut count = 0;
        for seg in &self.segs {
            if y < seg.min.y - 1e-10 || y > seg.max.y + 1e-10 {
                continue;
            }
            seg.solve_axis(1, y, &mut roots);
            count += roots.as_slice().iter().filter(|&&s| seg.at(s).x >= rho).count();
        }
        count % 2 == 1
    }
}

#[cfg(test)]
mod tests;
