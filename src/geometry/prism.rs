//! `prism { [linear_sweep | conic_sweep] [spline] h1, h2, N, <x1, z1>, ..., <xN, zN>
//! [open] [sturm] }`: a 2D outline in the xz plane swept along y.
//!
//! The outline is made of [`Segment`]s with POV-Ray's rules per spline kind (see
//! [`super::spline2d`]) and is made of sub-polygons: in POV-Ray's manual a point equal to
//! the first point of the current sub-polygon closes it (for quadratic and cubic splines
//! the first point is the one after the steering point), and the points after it start
//! another. The inside of the outline is even-odd: a half-line from a point in +x
//! crosses it an odd number of times. An unclosed linear prism is closed with a warning
//! ([`Closure::AutoClosed`]); an unclosed prism of any other spline draws nothing, also
//! with a warning, as POV-Ray does.
//!
//! A linear sweep is the outline between y = h1 and h2; a conic sweep scales the
//! outline by y (a cone from the origin through the outline at y = 1), between h1 and
//! h2. Unless `open`, the outline closes the ends. A side crossing is where the ray's
//! shadow on the plane meets the curve: a polynomial of the segment's degree in the
//! curve parameter, solved by the shared root solver.

use glam::{DVec2, DVec3};

use super::crossing::{Crossing, Param, ShapeParamError, check_finite, clip_to_box, sort_from};
use super::solve::{SmallRoots, roots_in};
use super::spline2d::{Segment, SplineKind, bounds_of};
use super::{Aabb, Interval, Ray};

/// POV-Ray's tolerance for "the same point" in an outline.
const SAME_POINT: f64 = 1e-10;

/// Whether the outline was closed as written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Closure {
    Closed,
    /// A linear outline whose last sub-polygon was closed for it.
    AutoClosed,
    /// An outline of another spline kind that does not close: nothing is drawn.
    NotClosed,
}

/// A run of segments that closes on itself, with its box.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Contour {
    start: usize,
    end: usize,
    min: DVec2,
    max: DVec2,
}

/// A prism in its canonical place (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Prism {
    pub kind: SplineKind,
    pub conic: bool,
    pub open: bool,
    h1: f64,
    h2: f64,
    segs: Vec<Segment>,
    contours: Vec<Contour>,
    /// The outline's box.
    min: DVec2,
    max: DVec2,
}

/// The fewest points each spline kind takes.
pub fn min_points(kind: SplineKind) -> usize {
    match kind {
        SplineKind::Linear => 3,
        SplineKind::Quadratic => 5,
        SplineKind::Cubic => 6,
        SplineKind::Bezier => 4,
    }
}

fn same(a: DVec2, b: DVec2) -> bool {
    (a.x - b.x).abs() < SAME_POINT && (a.y - b.y).abs() < SAME_POINT
}

impl Prism {
    /// The prism of `points` (x, z) between heights `h1` and `h2` (either order).
    pub fn new(
        kind: SplineKind,
        conic: bool,
        h1: f64,
        h2: f64,
        points: &[DVec2],
    ) -> Result<(Prism, Closure), ShapeParamError> {
        check_finite(&[(Param::Named("height 1"), h1), (Param::Named("height 2"), h2)])?;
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
        }
        let (h1, h2) = (h1.min(h2), h1.max(h2));
        let mut pts = points.to_vec();
        let closure = close(kind, &mut pts);
        let mut prism = Prism {
            kind,
            conic,
            open: false,
            h1,
            h2,
            segs: Vec::new(),
            contours: Vec::new(),
            min: DVec2::ZERO,
            max: DVec2::ZERO,
        };
        if closure != Closure::NotClosed {
            prism.build(&pts)?;
        }
        Ok((prism, closure))
    }

    /// A linear prism from closed polygons (each listed without repeating its first
    /// point), for `text`.
    pub fn from_polygons(polygons: &[Vec<DVec2>], h1: f64, h2: f64) -> Prism {
        let mut prism = Prism {
            kind: SplineKind::Linear,
            conic: false,
            open: false,
            h1,
            h2,
            segs: Vec::new(),
            contours: Vec::new(),
            min: DVec2::ZERO,
            max: DVec2::ZERO,
        };
        for poly in polygons.iter().filter(|p| p.len() >= 3) {
            let start = prism.segs.len();
            for (i, &p) in poly.iter().enumerate() {
                prism.segs.push(Segment::linear(p, poly[(i + 1) % poly.len()]));
            }
            prism.end_contour(start);
        }
        prism.finish_bounds();
        prism
    }

    /// POV-Ray's segment construction, sub-polygon by sub-polygon.
    fn build(&mut self, p: &[DVec2]) -> Result<(), ShapeParamError> {
        let n = p.len();
        let too_few =
            ShapeParamError::TooFewSplinePoints { kind: self.kind.keyword(), min: min_points(self.kind), found: n };
        let mut first = match self.kind {
            SplineKind::Linear | SplineKind::Bezier => p[0],
            _ => p[1],
        };
        let mut start = 0;
        let mut i = 0;
        while i + 1 < n {
            let need = match self.kind {
                SplineKind::Linear => i + 1,
                SplineKind::Quadratic => i + 2,
                _ => i + 3,
            };
            if need >= n {
                return Err(too_few);
            }
            let seg = match self.kind {
                SplineKind::Linear => Segment::linear(p[i], p[i + 1]),
                SplineKind::Quadratic => Segment::quadratic(p[i], p[i + 1], p[i + 2]),
                SplineKind::Cubic => Segment::cubic(p[i], p[i + 1], p[i + 2], p[i + 3]),
                SplineKind::Bezier => Segment::bezier(p[i], p[i + 1], p[i + 2], p[i + 3]),
            };
            self.segs.push(seg);
            let (closes, skip, next_first) = match self.kind {
                SplineKind::Linear => (same(p[i + 1], first), 1, 2),
                SplineKind::Quadratic => (same(p[i + 2], first), 2, 4),
                SplineKind::Cubic => (same(p[i + 2], first), 3, 5),
                SplineKind::Bezier => (same(p[i + 3], first), 3, 4),
            };
            if closes {
                if let Some(&f) = p.get(i + next_first) {
                    first = f;
                }
                self.end_contour(start);
                start = self.segs.len();
            }
            i += (if self.kind == SplineKind::Bezier || closes { skip } else { 0 }) + 1;
        }
        if start < self.segs.len() {
            self.end_contour(start);
        }
        self.finish_bounds();
        Ok(())
    }

    fn end_contour(&mut self, start: usize) {
        let (min, max) = bounds_of(&self.segs[start..]);
        self.contours.push(Contour { start, end: self.segs.len(), min, max });
    }

    fn finish_bounds(&mut self) {
        let (min, max) = bounds_of(&self.segs);
        (self.min, self.max) = if self.segs.is_empty() { (DVec2::ZERO, DVec2::ZERO) } else { (min, max) };
    }

    /// The box around the swept solid.
    pub fn bounds(&self) -> Option<Aabb> {
        Some(self.box_bounds())
    }

    fn box_bounds(&self) -> Aabb {
        if !self.conic {
            return Aabb::new(DVec3::new(self.min.x, self.h1, self.min.y), DVec3::new(self.max.x, self.h2, self.max.y));
        }
        let xs = [self.min.x * self.h1, self.min.x * self.h2, self.max.x * self.h1, self.max.x * self.h2];
        let zs = [self.min.y * self.h1, self.min.y * self.h2, self.max.y * self.h1, self.max.y * self.h2];
        let lo = |v: [f64; 4]| v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = |v: [f64; 4]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Aabb::new(DVec3::new(lo(xs), self.h1, lo(zs)), DVec3::new(hi(xs), self.h2, hi(zs)))
    }

    fn size(&self) -> f64 {
        let b = self.box_bounds();
        (b.max - b.min).max_element().max(1e-300)
    }

    /// Every crossing within `range`, ascending, appended to `out`.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        if self.segs.is_empty() {
            return;
        }
        let start = out.len();
        let Some((t0, t1)) = clip_to_box(ray, &self.box_bounds(), range) else { return };
        let (o, d) = (ray.origin, ray.dir);
        if !self.open && d.y != 0.0 {
            for (h, ny) in [(self.h1, -1.0), (self.h2, 1.0)] {
                let t = (h - o.y) / d.y;
                if !range.surrounds(t) {
                    continue;
                }
                let p = o + t * d;
                let (u, v) = if self.conic {
                    if h.abs() <= 1e-10 {
                        continue;
                    }
                    (p.x / h, p.z / h)
                } else {
                    (p.x, p.z)
                };
                if self.in_curve(u, v) {
                    out.push(Crossing { t, normal: DVec3::new(0.0, ny, 0.0) });
                }
            }
        }
        if d.x != 0.0 || d.z != 0.0 {
            self.side_crossings(ray, range, (t0, t1), out);
        }
        sort_from(out, start);
    }

    fn side_crossings(&self, ray: &Ray, range: Interval, (t0, t1): (f64, f64), out: &mut Vec<Crossing>) {
        // Work about the middle of the clipped span.
        let mid = 0.5 * (t0 + t1);
        let (o, d) = (ray.at(mid), ray.dir);
        let (k1, k2, k3) = (o.z * d.y - o.y * d.z, o.y * d.x - o.x * d.y, o.x * d.z - o.z * d.x);
        let mut roots = SmallRoots::new();
        for c in &self.contours {
            for seg in &self.segs[c.start..c.end] {
                let poly = if self.conic {
                    [
                        seg.a.x * k1 + seg.a.y * k2,
                        seg.b.x * k1 + seg.b.y * k2,
                        seg.c.x * k1 + seg.c.y * k2,
                        seg.d.x * k1 + seg.d.y * k2 + k3,
                    ]
                } else {
                    let (px, pz) = (seg.poly(0), seg.poly(1));
                    [
                        px[0] * d.z - pz[0] * d.x,
                        px[1] * d.z - pz[1] * d.x,
                        px[2] * d.z - pz[2] * d.x,
                        (px[3] - o.x) * d.z - (pz[3] - o.z) * d.x,
                    ]
                };
                roots_in(&poly, 0.0, 1.0, &mut roots);
                for &s in roots.as_slice() {
                    let q = seg.at(s);
                    let u = if self.conic {
                        let (hx, hz) = (d.x - q.x * d.y, d.z - q.y * d.y);
                        if hx.abs() >= hz.abs() { (q.x * o.y - o.x) / hx } else { (q.y * o.y - o.z) / hz }
                    } else if d.x.abs() >= d.z.abs() {
                        (q.x - o.x) / d.x
                    } else {
                        (q.y - o.z) / d.z
                    };
                    let (t, p) = (mid + u, o + u * d);
                    if !u.is_finite() || !range.surrounds(t) || p.y < self.h1 || p.y > self.h2 {
                        continue;
                    }
                    out.push(Crossing { t, normal: self.side_normal(p, seg.tangent(s)) });
                }
            }
        }
    }

    /// The outline's normal at a side crossing, turned to face out of the inside.
    fn side_normal(&self, p: DVec3, tan: DVec2) -> DVec3 {
        let mut n = DVec3::new(tan.y, 0.0, -tan.x);
        if n == DVec3::ZERO {
            n = DVec3::X;
        }
        let h = 1e-7 * self.size();
        if self.conic {
            if p.y.abs() > 1e-10 {
                n.y = -(p.x * n.x + p.z * n.z) / p.y;
            }
            if self.inside_any_height(p + h * n.normalize()) {
                n = -n;
            }
        } else {
            let q = DVec2::new(p.x, p.z) + h * DVec2::new(n.x, n.z).normalize();
            if self.in_curve(q.x, q.y) {
                n = -n;
            }
        }
        n
    }

    /// POV-Ray's inside test: between the heights (the top excluded) and inside the
    /// outline, scaled by the height for a conic sweep.
    pub fn inside(&self, p: DVec3) -> bool {
        p.y >= self.h1 && p.y < self.h2 && self.inside_any_height(p)
    }

    fn inside_any_height(&self, p: DVec3) -> bool {
        if self.conic {
            if p.y.abs() <= 1e-10 {
                return false;
            }
            return self.in_curve(p.x / p.y, p.z / p.y);
        }
        self.in_curve(p.x, p.z)
    }

    /// Whether (u, v) is inside the outline: an odd number of crossings of the half-line
    /// towards +u. A sub-polygon whose box misses the half-line adds an even number.
    fn in_curve(&self, u: f64, v: f64) -> bool {
        if u < self.min.x || u > self.max.x || v < self.min.y || v > self.max.y {
            return false;
        }
        let mut roots = SmallRoots::new();
        let mut count = 0;
        for c in &self.contours {
            if v < c.min.y || v > c.max.y || u > c.max.x {
                continue;
            }
            for seg in &self.segs[c.start..c.end] {
                if v < seg.min.y || v > seg.max.y || u > seg.max.x {
                    continue;
                }
                seg.solve_axis(1, v, &mut roots);
                count += roots.as_slice().iter().filter(|&&s| seg.at(s).x >= u).count();
            }
        }
        count % 2 == 1
    }
}

/// POV-Ray's closing rule (see the module docs): appends the first point of an
/// unclosed linear outline's last sub-polygon.
fn close(kind: SplineKind, pts: &mut Vec<DVec2>) -> Closure {
    let n = pts.len();
    if kind == SplineKind::Bezier {
        let closed = (0..n).step_by(4).all(|i| same(pts[i], pts[(i + n - 1) % n]));
        return if closed { Closure::Closed } else { Closure::NotClosed };
    }
    let (mut i, mut first) = if kind == SplineKind::Linear { (1, pts[0]) } else { (2, pts[1]) };
    let skip = match kind {
        SplineKind::Linear => 1,
        SplineKind::Quadratic => 2,
        _ => 3,
    };
    let mut closed = false;
    while i < n {
        closed = false;
        if same(first, pts[i]) {
            i += skip;
            if i < n {
                first = pts[i];
            }
            closed = true;
        }
        i += 1;
    }
    match (closed, kind) {
        (true, _) => Closure::Closed,
        (false, SplineKind::Linear) => {
            pts.push(first);
            Closure::AutoClosed
        }
        (false, _) => Closure::NotClosed,
    }
}

#[cfg(test)]
mod tests;
