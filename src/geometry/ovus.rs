//! `ovus { Rb, Rt }`: POV-Ray 3.7's egg. A bottom sphere of radius Rb at the origin and a
//! top sphere of radius Rt centred on top of it, at (0, Rb, 0), joined by a band of a
//! "lemon" (the inner surface of a spindle torus) tangent to both spheres.
//!
//! Canonical form, in the profile plane (rho = sqrt(x^2 + z^2), y): the lemon is the arc
//! of a circle of radius c = 2 max(Rb, Rt) whose centre (-a, y0) lies on the far side of
//! the axis, placed so that it touches both spheres from outside them:
//! a^2 + y0^2 = (c - Rb)^2 and a^2 + (y0 - Rb)^2 = (c - Rt)^2. It touches the bottom
//! sphere at height yb = -Rb y0 / |(a, y0)| and the top one at yt = Rb + Rt (Rb - y0) /
//! |(a, y0 - Rb)|. The surface is the bottom sphere below yb, the lemon between, and the
//! top sphere above yt. The manual states the construction but not c; c = 2 max(Rb, Rt)
//! was measured from POV-Ray silhouettes at 600x900 (ovus {1, 0.5}, {0.5, 0.8} and
//! {1, 0.2}: every row's edge within half a pixel, while c 2.5% off misses by 1.5 to 2.6
//! pixels). When Rt >= 2 Rb the top sphere swallows the bottom one and POV-Ray
//! substitutes it, with a warning; so does this kernel.
//!
//! POV-Ray's inside is strict: the surface is outside.

use glam::DVec3;

use super::crossing::{Crossing, Param, ShapeParamError, check_finite, sort_from};
use super::solve::{SmallRoots, convex_newton, roots_in};
use super::{Aabb, Interval, Ray};

/// An ovus (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ovus {
    pub bottom_radius: f64,
    pub top_radius: f64,
    /// The joining band; `None` when the top sphere swallows the bottom one.
    pub lemon: Option<Lemon>,
}

/// The band joining an ovus's spheres: the revolved arc (rho + offset)^2 + (y -
/// centre_y)^2 = radius^2 for y in [bottom_y, top_y].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lemon {
    pub radius: f64,
    pub offset: f64,
    pub centre_y: f64,
    pub bottom_y: f64,
    pub top_y: f64,
}

/// Which surface a stretch of the ray meets.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Part {
    Bottom,
    Band,
    Top,
}

impl Ovus {
    /// Both radii must be finite and not negative (POV-Ray: "Both Ovus radii must be
    /// positive", which it also says of a negative one only).
    pub fn new(bottom_radius: f64, top_radius: f64) -> Result<Ovus, ShapeParamError> {
        let params = [("bottom radius", bottom_radius), ("top radius", top_radius)];
        check_finite(&params.map(|(name, v)| (Param::Named(name), v)))?;
        if let Some(&(name, value)) = params.iter().find(|(_, v)| *v < 0.0) {
            return Err(ShapeParamError::Negative { param: Param::Named(name), value });
        }
        let lemon = (top_radius < 2.0 * bottom_radius).then(|| Lemon::new(bottom_radius, top_radius));
        Ok(Ovus { bottom_radius, top_radius, lemon })
    }

    /// Whether this ovus is just its top sphere (POV-Ray warns: "Ovus second radius
    /// should be less than twice first radius").
    pub fn is_sphere(&self) -> bool {
        self.lemon.is_none()
    }

    /// Every crossing within `range`, in ascending `t`, appended to `out`. The ray is
    /// cut where it crosses the planes y = yb and y = yt, and each stretch takes the
    /// roots of its own surface. A ray through a joint circle finds it on both surfaces
    /// or on neither (by rounding), so the cuts are candidates too; candidates closer
    /// than rounding are merged, and only those where POV-Ray's inside test differs on
    /// either side are kept. The crossings therefore always agree with the inside test.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let start = out.len();
        let Some(lemon) = self.lemon else {
            self.sphere_crossings(Part::Top, ray, range, range, out);
            sort_from(out, start);
            return;
        };
        let (cuts, len) = lemon.cuts(ray, range);
        for w in cuts[..len].windows(2) {
            let (u, v) = (w[0], w[1]);
            // Each stretch is [u, v): a root exactly at a cut belongs to the next one.
            let stretch = Interval::new(u, v);
            match lemon.part_of(ray.at(middle(u, v)).y) {
                Part::Band => lemon.crossings(ray, stretch, range, out),
                part => self.sphere_crossings(part, ray, stretch, range, out),
            }
        }
        for &cut in &cuts[1..len - 1] {
            out.push(Crossing { t: cut, normal: lemon.normal(ray.at(cut)) });
        }
        sort_from(out, start);
        self.keep_boundary_crossings(ray, range, out, start);
    }

    /// Merges candidates (from `start` on) closer than rounding, then keeps those with
    /// the inside test different just before and just after them.
    fn keep_boundary_crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>, start: usize) {
        let tolerance = 1e-9 * (self.bottom_radius + self.top_radius) / ray.dir.length();
        let mut kept = start;
        for i in start..out.len() {
            if kept > start && out[i].t - out[kept - 1].t <= tolerance {
                continue;
            }
            out[kept] = out[i];
            kept += 1;
        }
        out.truncate(kept);
        let inside_at = |t: f64| self.inside(ray.at(t));
        let mut before = inside_at(middle(range.min, out.get(start).map_or(range.max, |c| c.t)));
        let mut kept = start;
        for i in start..out.len() {
            let next = out.get(i + 1).map_or(range.max, |c| c.t);
            let after = inside_at(middle(out[i].t, next));
            if after != before {
                out[kept] = out[i];
                kept += 1;
            }
            before = after;
        }
        out.truncate(kept);
    }

    /// POV-Ray's inside, strict.
    pub fn inside(&self, p: DVec3) -> bool {
        match self.lemon {
            None => self.inside_part(Part::Top, p),
            Some(lemon) => self.inside_part(lemon.part_of(p.y), p),
        }
    }

    /// The box from the bottom pole to the top pole, as wide as the widest circle.
    pub fn bounds(&self) -> Option<Aabb> {
        let (rb, rt) = (self.bottom_radius, self.top_radius);
        let (low, high, width) = match self.lemon {
            None => (rb - rt, rb + rt, rt),
            Some(l) => {
                let band_widest = if (l.bottom_y..=l.top_y).contains(&l.centre_y) { l.radius - l.offset } else { 0.0 };
                (-rb, rb + rt, rb.max(rt).max(band_widest))
            }
        };
        Some(Aabb::new(DVec3::new(-width, low, -width), DVec3::new(width, high, width)))
    }

    fn sphere_of(&self, part: Part) -> (DVec3, f64) {
        match part {
            Part::Top => (DVec3::new(0.0, self.bottom_radius, 0.0), self.top_radius),
            _ => (DVec3::ZERO, self.bottom_radius),
        }
    }

    fn inside_part(&self, part: Part, p: DVec3) -> bool {
        match (part, self.lemon) {
            (Part::Band, Some(lemon)) => lemon.value(p).0 < 0.0,
            _ => {
                let (centre, radius) = self.sphere_of(part);
                (p - centre).length_squared() < radius * radius
            }
        }
    }

    /// The crossings with the sphere of `part` in the stretch [u, v) and the range.
    fn sphere_crossings(&self, part: Part, ray: &Ray, stretch: Interval, range: Interval, out: &mut Vec<Crossing>) {
        let (centre, radius) = self.sphere_of(part);
        if radius == 0.0 {
            return;
        }
        let o = ray.origin - centre;
        let d = ray.dir;
        let mut roots = SmallRoots::new();
        let quadratic = [d.length_squared(), 2.0 * o.dot(d), o.length_squared() - radius * radius];
        roots_in(&quadratic, stretch.min, stretch.max, &mut roots);
        for &t in roots.as_slice() {
            if in_stretch(t, stretch, range) {
                out.push(Crossing { t, normal: ray.at(t) - centre });
            }
        }
    }
}

impl Lemon {
    fn new(rb: f64, rt: f64) -> Lemon {
        let c = 2.0 * rb.max(rt);
        let centre_y = (rb * rb + (c - rb).powi(2) - (c - rt).powi(2)) / (2.0 * rb);
        let offset = ((c - rb).powi(2) - centre_y * centre_y).max(0.0).sqrt();
        let to_bottom = offset.hypot(centre_y);
        let to_top = offset.hypot(centre_y - rb);
        let bottom_y = if to_bottom > 0.0 { -rb * centre_y / to_bottom } else { -rb };
        let top_y = if to_top > 0.0 { rb + rt * (rb - centre_y) / to_top } else { rb + rt };
        Lemon { radius: c, offset, centre_y, bottom_y, top_y }
    }

    fn part_of(&self, y: f64) -> Part {
        if y < self.bottom_y {
            Part::Bottom
        } else if y > self.top_y {
            Part::Top
        } else {
            Part::Band
        }
    }

    /// The range's ends and, between them, where the ray crosses the two joint planes,
    /// ascending, with how many there are.
    fn cuts(&self, ray: &Ray, range: Interval) -> ([f64; 4], usize) {
        let mut ts = [range.min, range.max, range.max, range.max];
        let mut len = 2;
        if ray.dir.y != 0.0 {
            for y in [self.bottom_y, self.top_y] {
                let t = (y - ray.origin.y) / ray.dir.y;
                if range.surrounds(t) {
                    ts[len] = t;
                    len += 1;
                }
            }
        }
        ts[..len].sort_unstable_by(f64::total_cmp);
        (ts, len)
    }

    /// G = (rho + a)^2 + (y - y0)^2 - c^2 (negative inside) and its gradient. On the
    /// axis, where rho has a kink, the radial part of the gradient is taken as zero.
    fn value(&self, p: DVec3) -> (f64, DVec3) {
        let rho = p.x.hypot(p.z);
        let w = p.y - self.centre_y;
        let g = (rho + self.offset).powi(2) + w * w - self.radius * self.radius;
        let radial = if rho > 0.0 { 2.0 * (rho + self.offset) / rho } else { 0.0 };
        (g, DVec3::new(radial * p.x, 2.0 * w, radial * p.z))
    }

    fn normal(&self, p: DVec3) -> DVec3 {
        self.value(p).1
    }

    /// The lemon's crossings inside `stretch` (and `range`). G is convex along any line
    /// (the square of the convex rho + a, plus a square), so Newton steps from both ends
    /// of the ray's span in the lemon's bounding sphere find its first and last zero.
    fn crossings(&self, ray: &Ray, stretch: Interval, range: Interval, out: &mut Vec<Crossing>) {
        let centre = DVec3::new(0.0, self.centre_y, 0.0);
        let o = ray.origin - centre;
        let mut span = SmallRoots::new();
        let d = ray.dir;
        let c2 = self.radius * self.radius;
        roots_in(
            &[d.length_squared(), 2.0 * o.dot(d), o.length_squared() - c2],
            f64::NEG_INFINITY,
            f64::INFINITY,
            &mut span,
        );
        let [s0, s1] = match span.as_slice() {
            &[a, b] if a < b => [a, b],
            _ => return,
        };
        let g = |t: f64| {
            let (value, grad) = self.value(ray.at(t));
            (value, grad.dot(d))
        };
        let noise = 8.0 * f64::EPSILON * c2;
        let Some(first) = convex_newton(g, s0, s1, noise) else { return };
        let last = convex_newton(g, s1, s0, noise).unwrap_or(first);
        for t in [first, last] {
            if in_stretch(t, stretch, range) {
                out.push(Crossing { t, normal: self.normal(ray.at(t)) });
            }
        }
    }
}

/// In the half-open stretch [u, v) and strictly inside the range.
fn in_stretch(t: f64, stretch: Interval, range: Interval) -> bool {
    stretch.min <= t && t < stretch.max && range.surrounds(t)
}

/// A point inside the stretch (u, v), which may be unbounded.
fn middle(u: f64, v: f64) -> f64 {
    match (u.is_finite(), v.is_finite()) {
        (true, true) => 0.5 * (u + v),
        (true, false) => u + 1.0,
        (false, true) => v - 1.0,
        (false, false) => 0.0,
    }
}

#[cfg(test)]
mod tests;
