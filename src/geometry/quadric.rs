//! `quadric { <A, B, C>, <D, E, F>, <G, H, I>, J }`: the surface
//! A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0
//! (the letters as in the POV-Ray manual, confirmed with POV-Ray's `inside`: D
//! multiplies xy, not 2xy). Its inside is where the left side is <= 0 (POV-Ray counts
//! the surface in, measured to about 1e-16). The coefficients are the shape's data, so
//! its object space is the written space. Often unbounded; an ellipsoid has a box.

use glam::{DMat3, DVec3};

use super::crossing::{Crossing, Param, ShapeParamError, check_finite_vecs, clip_to_box, nearest_origin, sort_from};
use super::solve::{SmallRoots, roots_in};
use super::{Aabb, Interval, Ray};

/// A quadric surface (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quadric {
    /// A, B, C: the x^2, y^2, z^2 terms.
    pub square: DVec3,
    /// D, E, F: the xy, xz, yz terms.
    pub mixed: DVec3,
    /// G, H, I: the x, y, z terms.
    pub linear: DVec3,
    /// J.
    pub constant: f64,
}

impl Quadric {
    /// Every coefficient must be finite. All-zero quadrics are accepted: they have no
    /// surface, and everything is inside.
    pub fn new(abc: DVec3, def: DVec3, ghi: DVec3, j: f64) -> Result<Quadric, ShapeParamError> {
        check_finite_vecs(&[
            (Param::Named("<A, B, C>"), abc),
            (Param::Named("<D, E, F>"), def),
            (Param::Named("<G, H, I>"), ghi),
            (Param::Named("J"), DVec3::splat(j)),
        ])?;
        Ok(Quadric { square: abc, mixed: def, linear: ghi, constant: j })
    }

    /// The left side of the equation at `p`.
    pub fn value(&self, p: DVec3) -> f64 {
        let (s, m) = (self.square, self.mixed);
        p.x * (s.x * p.x + m.x * p.y + m.y * p.z)
            + p.y * (s.y * p.y + m.z * p.z)
            + s.z * p.z * p.z
            + self.linear.dot(p)
            + self.constant
    }

    /// The gradient at `p`: the outward normal on the surface.
    pub fn gradient(&self, p: DVec3) -> DVec3 {
        let (s, m) = (self.square, self.mixed);
        DVec3::new(
            2.0 * s.x * p.x + m.x * p.y + m.y * p.z,
            2.0 * s.y * p.y + m.x * p.x + m.z * p.z,
            2.0 * s.z * p.z + m.y * p.x + m.z * p.y,
        ) + self.linear
    }

    /// Every crossing within `range`, in ascending `t`, appended to `out`. A tangent
    /// ray touches twice at one `t`.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let start = out.len();
        let (bounded, Some((t0, t1))) = self.span(ray, range) else { return };
        if t0.partial_cmp(&t1) != Some(std::cmp::Ordering::Less) {
            return;
        }
        let mid = if bounded { 0.5 * (t0 + t1) } else { nearest_origin(ray).max(t0).min(t1) };
        let o = ray.at(mid);
        let d = ray.dir;
        let quadratic = self.value(d) - self.linear.dot(d) - self.constant;
        let mut roots = SmallRoots::new();
        roots_in(&[quadratic, self.gradient(o).dot(d), self.value(o)], t0 - mid, t1 - mid, &mut roots);
        for &s in roots.as_slice() {
            let t = mid + s;
            if range.surrounds(t) {
                out.push(Crossing { t, normal: self.gradient(o + s * d) });
            }
        }
        sort_from(out, start);
    }

    /// POV-Ray's inside: the value is <= 0.
    pub fn inside(&self, p: DVec3) -> bool {
        self.value(p) <= 0.0
    }

    /// The box around the inside when that is a (non-empty) ellipsoid, else `None`.
    pub fn bounds(&self) -> Option<Aabb> {
        let m = self.form();
        let (a, b) = (m.x_axis.x, m.y_axis.y);
        let positive_definite = a > 0.0 && a * b - m.y_axis.x * m.y_axis.x > 0.0 && m.determinant() > 0.0;
        if !positive_definite {
            return None;
        }
        // value(p) = (p - c)^T M (p - c) - k with centre c = -M^-1 g / 2.
        let inverse = m.inverse();
        let centre = -0.5 * (inverse * self.linear);
        let k = -self.value(centre);
        let k = k.max(0.0);
        let half = DVec3::new(inverse.x_axis.x, inverse.y_axis.y, inverse.z_axis.z).map(|d| (k * d).sqrt());
        Some(Aabb::new(centre - half, centre + half))
    }

    /// The symmetric matrix M of the quadratic part: value = p^T M p + g . p + J.
    fn form(&self) -> DMat3 {
        let (s, m) = (self.square, self.mixed * 0.5);
        DMat3::from_cols(DVec3::new(s.x, m.x, m.y), DVec3::new(m.x, s.y, m.z), DVec3::new(m.y, m.z, s.z))
    }

    /// The span of `range` worth solving in, clipped to the box when there is one (and
    /// whether it was).
    fn span(&self, ray: &Ray, range: Interval) -> (bool, Option<(f64, f64)>) {
        match self.bounds() {
            Some(b) => (true, clip_to_box(ray, &b, range)),
            None => (false, Some((range.min, range.max))),
        }
    }
}

#[cfg(test)]
mod tests;
