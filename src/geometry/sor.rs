//! `sor { N, <r1, y1>, ..., <rN, yN> [open] [sturm] }`: a surface of revolution about the
//! y axis whose squared radius is a cubic in the height.
//!
//! POV-Ray's construction (from its manual): segment i runs from point i+1 to point
//! i+2 (so N points make N - 3 segments, the first and last points only steering);
//! on it r^2 = f(y) is the cubic that takes the squared radii of its two points and the
//! slopes of r^2 given by the neighbours, d(r^2)/dy = 2 r_i (r_(i+1) - r_(i-1)) /
//! (y_(i+1) - y_(i-1)). The heights of the interpolated points must increase. Here f is
//! kept per segment in the local parameter u = (y - y_lo) / (y_hi - y_lo), which is the
//! same cubic, better conditioned.
//!
//! A ray `o + t d` meets a segment where f(u(t)) = |o.xz + t d.xz|^2: a cubic in t,
//! solved by the shared root solver between the heights of the segment. Unless `open`,
//! discs close the bottom (at the second point's height) and the top (at the last but
//! one point's), as in POV-Ray (which skips a disc of squared radius below 1e-4).
//! Inside: between those heights and within r^2 <= f(y) of the segment holding y.

use glam::{DVec2, DVec3};

use super::crossing::{Crossing, Param, ShapeParamError, check_finite, clip_to_box, sort_from};
use super::solve::{SmallRoots, roots_in};
use super::{Aabb, Interval, Ray};

/// POV-Ray draws no cap disc whose squared radius is at most this.
const MIN_CAP: f64 = 1e-4;

/// One segment: r^2 = ((a u + b) u + c) u + d for u in [0, 1] over heights [lo, hi].
#[derive(Clone, Copy, Debug, PartialEq)]
struct Piece {
    k: [f64; 4],
    lo: f64,
    hi: f64,
}

impl Piece {
    fn f(&self, u: f64) -> f64 {
        let [a, b, c, d] = self.k;
        ((a * u + b) * u + c) * u + d
    }

    fn df(&self, u: f64) -> f64 {
        let [a, b, c, _] = self.k;
        (3.0 * a * u + 2.0 * b) * u + c
    }

    fn u(&self, y: f64) -> f64 {
        (y - self.lo) / (self.hi - self.lo)
    }
}

/// A surface of revolution in its canonical place (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Sor {
    pieces: Vec<Piece>,
    pub open: bool,
    radius: f64,
    base_r2: f64,
    cap_r2: f64,
}

/// The fewest points a sor takes.
pub const MIN_POINTS: usize = 4;

impl Sor {
    /// POV-Ray's rules: at least four points, no negative radius, and increasing heights
    /// from the second point to the last but one (the steering ends may be level with
    /// their neighbours, but not with the point two along).
    pub fn new(points: &[glam::DVec2], open: bool) -> Result<Sor, ShapeParamError> {
        let n = points.len();
        if n < MIN_POINTS {
            return Err(ShapeParamError::TooFewSplinePoints { kind: "sor", min: MIN_POINTS, found: n });
        }
        for (i, p) in points.iter().enumerate() {
            check_finite(&[(Param::Point(i), p.x), (Param::Point(i), p.y)])?;
            if p.x < 0.0 {
                return Err(ShapeParamError::Negative { param: Param::Point(i), value: p.x });
            }
            if i > 1 && i < n - 1 && p.y <= points[i - 1].y {
                return Err(ShapeParamError::NotIncreasing { param: Param::Point(i) });
            }
        }
        let mut pieces = Vec::with_capacity(n - 3);
        for i in 0..n - 3 {
            let [p0, p1, p2, p3] = [points[i], points[i + 1], points[i + 2], points[i + 3]];
            for (j, (a, b)) in [(p0, p2), (p1, p3)].into_iter().enumerate() {
                if (b.y - a.y).abs() < 1e-10 {
                    return Err(ShapeParamError::LevelSlope { param: Param::Point(i + 2 + j) });
                }
            }
            let h = p2.y - p1.y;
            let (k0, k1) = (p1.x * p1.x, p2.x * p2.x);
            let m0 = 2.0 * p1.x * (p2.x - p0.x) / (p2.y - p0.y) * h;
            let m1 = 2.0 * p2.x * (p3.x - p1.x) / (p3.y - p1.y) * h;
            let k = [2.0 * k0 + m0 - 2.0 * k1 + m1, -3.0 * k0 - 2.0 * m0 + 3.0 * k1 - m1, m0, k0];
            pieces.push(Piece { k, lo: p1.y, hi: p2.y });
        }
        let mut max_r2: f64 = 0.0;
        let mut roots = SmallRoots::new();
        for p in &pieces {
            max_r2 = max_r2.max(p.f(0.0)).max(p.f(1.0));
            let [a, b, c, _] = p.k;
            roots_in(&[3.0 * a, 2.0 * b, c], 0.0, 1.0, &mut roots);
            for &u in roots.as_slice() {
                max_r2 = max_r2.max(p.f(u));
            }
        }
        let base_r2 = pieces[0].f(0.0).max(0.0);
        let cap_r2 = pieces[pieces.len() - 1].f(1.0).max(0.0);
        Ok(Sor { pieces, open, radius: max_r2.sqrt(), base_r2, cap_r2 })
    }

    /// POV-Ray's surface coordinates of the point `p` with outward `normal`: u about the
    /// y axis as on a sphere; v along the curve, each segment an equal share of 0..1 by
    /// height, and on the discs -1..0 (base, centre to rim) and 2..1 (cap).
    pub fn uv(&self, p: DVec3, normal: DVec3) -> DVec2 {
        let u = super::sphere::turn_about_y(p);
        let rho = p.x.hypot(p.z);
        let on_disc = !self.open && normal.x == 0.0 && normal.z == 0.0;
        let v = if on_disc && normal.y < 0.0 && self.base_r2 > 0.0 {
            rho / self.base_r2.sqrt() - 1.0
        } else if on_disc && normal.y > 0.0 && self.cap_r2 > 0.0 {
            2.0 - rho / self.cap_r2.sqrt()
        } else {
            let n = self.pieces.len();
            let i = self.pieces.iter().position(|s| p.y <= s.hi).unwrap_or(n - 1);
            (self.pieces[i].u(p.y) + i as f64) / n as f64
        };
        DVec2::new(u, v)
    }

    fn height1(&self) -> f64 {
        self.pieces[0].lo
    }

    fn height2(&self) -> f64 {
        self.pieces[self.pieces.len() - 1].hi
    }

    pub fn bounds(&self) -> Option<Aabb> {
        Some(self.box_bounds())
    }

    fn box_bounds(&self) -> Aabb {
        let r = self.radius;
        Aabb::new(DVec3::new(-r, self.height1(), -r), DVec3::new(r, self.height2(), r))
    }

    /// Every crossing within `range`, ascending, appended to `out`.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let start = out.len();
        let Some((t0, t1)) = clip_to_box(ray, &self.box_bounds(), range) else { return };
        let mid = 0.5 * (t0 + t1);
        let o = ray.at(mid);
        let d = ray.dir;
        if !self.open && d.y.abs() > 1e-10 * d.length() {
            for (h, r2, ny) in [(self.height1(), self.base_r2, -1.0), (self.height2(), self.cap_r2, 1.0)] {
                if r2 <= MIN_CAP {
                    continue;
                }
                let u = (h - o.y) / d.y;
                let p = o + u * d;
                if p.x * p.x + p.z * p.z <= r2 && range.surrounds(mid + u) {
                    out.push(Crossing { t: mid + u, normal: DVec3::new(0.0, ny, 0.0) });
                }
            }
        }
        let dxz2 = d.x * d.x + d.z * d.z;
        let m = o.x * d.x + o.z * d.z;
        let oxz2 = o.x * o.x + o.z * o.z;
        let mut roots = SmallRoots::new();
        for piece in &self.pieces {
            let h = piece.hi - piece.lo;
            let (u0, du) = (piece.u(o.y), d.y / h);
            let (mut lo, mut hi) = (t0 - mid, t1 - mid);
            if du != 0.0 {
                let (a, b) = (-u0 / du, (1.0 - u0) / du);
                lo = lo.max(a.min(b));
                hi = hi.min(a.max(b));
            } else if !(0.0..=1.0).contains(&u0) {
                continue;
            }
            if lo > hi {
                continue;
            }
            let [a, b, _, _] = piece.k;
            let poly = [
                a * du * du * du,
                (3.0 * a * u0 + b) * du * du - dxz2,
                piece.df(u0) * du - 2.0 * m,
                piece.f(u0) - oxz2,
            ];
            roots_in(&poly, lo, hi, &mut roots);
            for &s in roots.as_slice() {
                let t = mid + s;
                if range.surrounds(t) {
                    let p = o + s * d;
                    let slope = piece.df(piece.u(p.y)) / h;
                    out.push(Crossing { t, normal: DVec3::new(p.x, -0.5 * slope, p.z) });
                }
            }
        }
        sort_from(out, start);
    }

    /// POV-Ray's inside test (see the module docs).
    pub fn inside(&self, p: DVec3) -> bool {
        if p.y < self.height1() || p.y > self.height2() {
            return false;
        }
        let r2 = p.x * p.x + p.z * p.z;
        if r2 > self.radius * self.radius {
            return false;
        }
        match self.pieces.iter().find(|q| p.y >= q.lo && p.y <= q.hi) {
            Some(q) => r2 <= q.f(q.u(p.y)),
            None => false,
        }
    }
}

#[cfg(test)]
mod tests;
