//! `superellipsoid { <e, n> }`: Barr's superquadric ellipsoid as the POV-Ray manual
//! gives it, (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1, inside the box [-1, 1]^3;
//! e = n = 1 is the unit sphere, small values approach the cube, `<1, n>` is a rounded
//! cylinder along z.
//!
//! Canonical form: the level set q(p) = 1 of q = ((|x|^(2/e) + |y|^(2/e))^(e/n) +
//! |z|^(2/n))^(n/2), which scales with p (q(s p) = s q(p)), so it grows about linearly
//! along a ray and never overflows. POV-Ray's inside is q < 1 + 1e-10 (measured with
//! `inside()` for n = 0.5, 1 and 2: the tolerance is on this q, not on the formula).
//!
//! POV-Ray finds the surface numerically too; this matches its surface, not its method.
//! For e, n <= 2 the shape is convex and q is a norm, convex along a ray: Newton steps
//! from either end of the ray's span in the box creep up on the first and last root
//! without overshooting. Otherwise the span is cut where the ray crosses a coordinate
//! plane (where q has cusps) and halved with rigorous bounds on q and its slope until
//! each root is alone in its part (see `interval_roots`).

use glam::DVec3;

use super::crossing::{Crossing, Param, ShapeParamError, check_finite, clip_to_box, sort_from};
use super::solve::convex_newton;
use super::{Aabb, Interval, Ray};

/// POV-Ray's inside tolerance on q.
const INSIDE_TOLERANCE: f64 = 1e-10;

/// How often a part of a non-convex span may be halved: 2^-32 of the span is below
/// any distance that matters.
const MAX_DEPTH: u32 = 32;

/// From this depth on (parts of 2^-16 of the span) a sign change is taken as one root
/// without proving it alone: three roots that close would change nothing visible, and
/// the parity stays right.
const TRUSTED_DEPTH: u32 = 16;

/// The most parts one ray may examine; beyond, parts are judged by their end signs. A
/// ray skimming a flat stretch of surface would otherwise split without end.
const BUDGET: u32 = 1024;

/// A superellipsoid (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Superellipsoid {
    /// The east-west exponent (the xy cross-sections).
    pub e: f64,
    /// The north-south exponent (along z).
    pub n: f64,
}

impl Superellipsoid {
    /// Both exponents must be finite and greater than zero, as the manual asks (POV-Ray
    /// itself does not check).
    pub fn new(e: f64, n: f64) -> Result<Superellipsoid, ShapeParamError> {
        check_finite(&[(Param::Named("e"), e), (Param::Named("n"), n)])?;
        for (name, value) in [("e", e), ("n", n)] {
            if value <= 0.0 {
                return Err(ShapeParamError::NotPositive { param: Param::Named(name), value });
            }
        }
        Ok(Superellipsoid { e, n })
    }

    /// Every crossing within `range`, in ascending `t`, appended to `out`.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let start = out.len();
        let Some((t0, t1)) = clip_to_box(ray, &self.box_bounds(), range) else { return };
        let mut roots = Roots::default();
        if self.e <= 2.0 && self.n <= 2.0 {
            self.convex_roots(ray, t0, t1, &mut roots);
        } else {
            self.interval_roots(ray, t0, t1, &mut roots);
        }
        for &t in &roots.t[..roots.len] {
            if range.surrounds(t) {
                out.push(Crossing { t, normal: self.norm_and_gradient(ray.at(t)).1 });
            }
        }
        sort_from(out, start);
    }

    /// POV-Ray's inside: q < 1 + 1e-10.
    pub fn inside(&self, p: DVec3) -> bool {
        self.norm(p) < 1.0 + INSIDE_TOLERANCE
    }

    /// The box [-1, 1]^3.
    pub fn bounds(&self) -> Option<Aabb> {
        Some(self.box_bounds())
    }

    fn box_bounds(&self) -> Aabb {
        Aabb::new(DVec3::splat(-1.0), DVec3::ONE)
    }

    /// q(p): 1 on the surface, scaling with p (the value of [`Self::norm_and_gradient`]
    /// without the gradient's extra powers).
    pub fn norm(&self, p: DVec3) -> f64 {
        let m = p.abs().max_element();
        if m == 0.0 || !m.is_finite() {
            return m;
        }
        let a = p.abs() / m;
        let m_xy = a.x.max(a.y);
        let outer = if m_xy > 0.0 {
            let (ux, uy) = (a.x / m_xy, a.y / m_xy);
            let rp = ux.powf(2.0 / self.e) + uy.powf(2.0 / self.e);
            m_xy.powf(2.0 / self.n) * rp.powf(self.e / self.n)
        } else {
            0.0
        };
        (outer + a.z.powf(2.0 / self.n)).powf(0.5 * self.n) * m
    }

    /// q and its gradient (the outward normal). Computed on p scaled to a largest
    /// component of one, and with x and y scaled again by the larger of them inside the
    /// xy term, so that no power under- or overflows into a 0 * inf; the gradient of q
    /// does not change with scale. Where a coordinate is zero its partial derivative is
    /// taken as zero: the true one is zero for exponents 2/e, 2/n > 1 and undefined (a
    /// cusp) below.
    pub fn norm_and_gradient(&self, p: DVec3) -> (f64, DVec3) {
        let m = p.abs().max_element();
        if m == 0.0 || !m.is_finite() {
            return (m, DVec3::ZERO);
        }
        let a = p.abs() / m;
        let (xy_exp, z_exp, ratio) = (2.0 / self.e, 2.0 / self.n, self.e / self.n);
        // (|x|^(2/e) + |y|^(2/e))^(e/n) = m_xy^(2/n) (u_x^(2/e) + u_y^(2/e))^(e/n).
        let m_xy = a.x.max(a.y);
        let u = if m_xy > 0.0 { DVec3::new(a.x, a.y, 0.0) / m_xy } else { DVec3::ZERO };
        let (xp, yp) = (u.x.powf(xy_exp), u.y.powf(xy_exp));
        let rp = xp + yp;
        let outer = if m_xy > 0.0 { m_xy.powf(z_exp) * rp.powf(ratio) } else { 0.0 };
        let z = a.z.powf(z_exp);
        // s >= 1: the largest component is one.
        let s = outer + z;
        let q = s.powf(0.5 * self.n);
        let common = q / s;
        let xy_factor = if m_xy > 0.0 { common * rp.powf(ratio - 1.0) * m_xy.powf(z_exp - 1.0) } else { 0.0 };
        let partial = |power: f64, base: f64, factor: f64| if base > 0.0 { factor * power / base } else { 0.0 };
        let g = DVec3::new(
            partial(xp, u.x, xy_factor) * p.x.signum(),
            partial(yp, u.y, xy_factor) * p.y.signum(),
            partial(z, a.z, common) * p.z.signum(),
        );
        (q * m, g)
    }

    /// g(t) = q - 1 along the ray, and its slope.
    fn along(&self, ray: &Ray, t: f64) -> (f64, f64) {
        let (q, grad) = self.norm_and_gradient(ray.at(t));
        (q - 1.0, grad.dot(ray.dir))
    }

    /// Convex shape: the first root by Newton from `t0` forwards, the last from `t1`
    /// backwards; a convex g never lets those steps pass a root. Where rounding stalls
    /// Newton (a ray along a flat face), a sign change is bracketed instead, and a
    /// first root without a last one is a touch: the parity stays right.
    fn convex_roots(&self, ray: &Ray, t0: f64, t1: f64, roots: &mut Roots) {
        let (g0, g1) = (self.norm(ray.at(t0)) - 1.0, self.norm(ray.at(t1)) - 1.0);
        match (g0 < 0.0, g1 < 0.0) {
            (true, true) => {}
            (true, false) => roots.push(self.newton(ray, t1, t0).unwrap_or_else(|| self.bracketed(ray, t0, t1, g0))),
            (false, true) => roots.push(self.newton(ray, t0, t1).unwrap_or_else(|| self.bracketed(ray, t0, t1, g0))),
            (false, false) => {
                if let Some(first) = self.newton(ray, t0, t1) {
                    roots.push(first);
                    roots.push(self.newton(ray, t1, t0).unwrap_or(first));
                }
            }
        }
    }

    /// Newton's method on the convex g = q - 1 from `from` towards `towards`.
    fn newton(&self, ray: &Ray, from: f64, towards: f64) -> Option<f64> {
        convex_newton(|t| self.along(ray, t), from, towards, 4.0 * f64::EPSILON)
    }

    /// Non-convex shape: the span is cut where the ray crosses a coordinate plane, so
    /// each piece lies in one octant, where q grows with every |coordinate| and each
    /// |coordinate| is linear in t. That gives cheap, rigorous bounds on q and on its
    /// slope over any part of a piece; parts are halved until q's bounds exclude 1 (no
    /// root) or its slope's bounds exclude 0 (one root at most, bracketed if g changes
    /// sign). Every part ends up judged by the signs at its ends, so the parity of the
    /// roots found is always that of the sign change across the span.
    fn interval_roots(&self, ray: &Ray, t0: f64, t1: f64, roots: &mut Roots) {
        let mut cuts = [t0, t1, t1, t1, t1];
        let mut len = 1;
        for axis in 0..3 {
            if ray.dir[axis] != 0.0 {
                let t = -ray.origin[axis] / ray.dir[axis];
                if t > t0 && t < t1 {
                    cuts[len] = t;
                    len += 1;
                }
            }
        }
        cuts[len] = t1;
        cuts[..=len].sort_unstable_by(f64::total_cmp);
        let mut budget = BUDGET;
        for piece in cuts[..=len].windows(2) {
            let octant = Octant::new(ray, 0.5 * (piece[0] + piece[1]));
            self.subdivide(ray, &octant, piece[0], piece[1], &mut budget, roots);
        }
    }

    /// Depth-first halving of one octant piece [a, b], spending from `budget`.
    fn subdivide(&self, ray: &Ray, octant: &Octant, a: f64, b: f64, budget: &mut u32, roots: &mut Roots) {
        let g = |t: f64| self.norm(ray.at(t)) - 1.0;
        let mut stack = [(a, b, g(a), g(b), 0u32); MAX_DEPTH as usize + 2];
        let mut len = 1;
        while len > 0 {
            len -= 1;
            let (a, b, ga, gb, depth) = stack[len];
            let change = (ga < 0.0) != (gb < 0.0);
            let settled = depth >= MAX_DEPTH || *budget == 0 || (change && depth >= TRUSTED_DEPTH);
            *budget = budget.saturating_sub(1);
            let (lo, hi) = (octant.corner(ray, a, b, false), octant.corner(ray, a, b, true));
            if !settled && (self.norm(lo) > 1.0 || self.norm(hi) < 1.0) {
                continue;
            }
            let (slope_lo, slope_hi) = if settled { (0.0, 0.0) } else { self.slope_range(octant, lo, hi) };
            if settled || slope_lo > 0.0 || slope_hi < 0.0 {
                if change {
                    roots.push(self.bracketed(ray, a, b, ga));
                }
                continue;
            }
            let m = 0.5 * (a + b);
            let gm = g(m);
            // Mean value form: g stays within g(m) +- max|g'| (b - a) / 2 on [a, b]. It is
            // second-order tight, where the corner bounds are only first-order: that is
            // what stops a ray grazing the surface from splitting without end.
            if gm.abs() > slope_lo.abs().max(slope_hi.abs()) * 0.5 * (b - a) {
                continue;
            }
            stack[len] = (m, b, gm, gb, depth + 1);
            stack[len + 1] = (a, m, ga, gm, depth + 1);
            len += 2;
        }
    }

    /// Bounds on g' over the ray's points whose |coordinates| lie in the box [lo, hi]:
    /// each partial derivative of q is a product of powers of S, r and one coordinate,
    /// each monotone in every coordinate, so its range comes from the box's corners.
    fn slope_range(&self, octant: &Octant, lo: DVec3, hi: DVec3) -> (f64, f64) {
        let (xy, z_exp) = (2.0 / self.e, 2.0 / self.n);
        let r = |p: DVec3| p.x.powf(xy) + p.y.powf(xy);
        let s = |p: DVec3| r(p).powf(self.e / self.n) + p.z.powf(z_exp);
        let f1 = power_range(s(lo), s(hi), 0.5 * self.n - 1.0);
        let f2 = power_range(r(lo), r(hi), self.e / self.n - 1.0);
        let partials = [
            product(product(f1, f2), power_range(lo.x, hi.x, xy - 1.0)),
            product(product(f1, f2), power_range(lo.y, hi.y, xy - 1.0)),
            product(f1, power_range(lo.z, hi.z, z_exp - 1.0)),
        ];
        let (mut low, mut high) = (0.0, 0.0);
        for (axis, (w_lo, w_hi)) in partials.into_iter().enumerate() {
            let rate = octant.rates[axis];
            if rate != 0.0 {
                let (a, b) = (rate * w_lo, rate * w_hi);
                low += a.min(b);
                high += a.max(b);
            }
        }
        (low, high)
    }

    /// The root of g in (a, b), where g(a) has the sign of `ga` and g(b) the other:
    /// regula falsi with the Illinois fix, falling back to bisection.
    fn bracketed(&self, ray: &Ray, mut a: f64, mut b: f64, mut ga: f64) -> f64 {
        let mut gb = self.norm(ray.at(b)) - 1.0;
        let mut side = 0;
        for i in 0..200 {
            let secant = (a * gb - b * ga) / (gb - ga);
            let t = if i % 4 == 3 || !(secant > a.min(b) && secant < a.max(b)) { 0.5 * (a + b) } else { secant };
            let g = self.norm(ray.at(t)) - 1.0;
            // q carries a few roundings: below them its sign is noise.
            if g.abs() <= 8.0 * f64::EPSILON || (b - a).abs() <= 4.0 * f64::EPSILON * t.abs() {
                return t;
            }
            if (g < 0.0) == (ga < 0.0) {
                (a, ga) = (t, g);
                if side == -1 {
                    gb *= 0.5;
                }
                side = -1;
            } else {
                (b, gb) = (t, g);
                if side == 1 {
                    ga *= 0.5;
                }
                side = 1;
            }
        }
        0.5 * (a + b)
    }
}

/// The octant a piece of the ray lies in: |coordinate| = sign * (o + t d), with rate
/// sign * d along the ray.
struct Octant {
    signs: DVec3,
    rates: DVec3,
}

impl Octant {
    fn new(ray: &Ray, t: f64) -> Octant {
        let signs = ray.at(t).map(|v| if v < 0.0 { -1.0 } else { 1.0 });
        Octant { signs, rates: signs * ray.dir }
    }

    /// The smallest (or largest) |coordinates| over the ray's points in [a, b].
    fn corner(&self, ray: &Ray, a: f64, b: f64, largest: bool) -> DVec3 {
        let (pa, pb) = ((ray.at(a) * self.signs).max(DVec3::ZERO), (ray.at(b) * self.signs).max(DVec3::ZERO));
        if largest { pa.max(pb) } else { pa.min(pb) }
    }
}

/// The range of h^p for h in [lo, hi] (h >= 0).
fn power_range(lo: f64, hi: f64, p: f64) -> (f64, f64) {
    let (a, b) = (lo.powf(p), hi.powf(p));
    if p >= 0.0 { (a, b) } else { (b, a) }
}

/// The range of a product of two non-negative ranges (an infinite bound stays one).
fn product(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let mul = |x: f64, y: f64| if x == 0.0 || y == 0.0 { 0.0 } else { x * y };
    (mul(a.0, b.0), if a.1 == 0.0 || b.1 == 0.0 { 0.0 } else { a.1 * b.1 })
}

/// Root distances found along one ray; a line crosses a superellipsoid at most a few
/// times per octant, so 16 is plenty (more are dropped).
#[derive(Default)]
struct Roots {
    t: [f64; 16],
    len: usize,
}

impl Roots {
    fn push(&mut self, t: f64) {
        if self.len < self.t.len() {
            self.t[self.len] = t;
            self.len += 1;
        }
    }
}

#[cfg(test)]
mod tests;
