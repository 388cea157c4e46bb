//! `torus { R, r [sturm] }`: the torus around the +y axis, centred at the origin, lying
//! in the XZ plane, with major radius R (from the centre of the hole to the middle of the
//! tube) and minor radius r (the tube's radius).
//!
//! Canonical form, with rho = sqrt(x^2 + z^2): the tube (rho - R)^2 + y^2 = r^2, found as
//! the roots of the quartic (x^2 + y^2 + z^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + z^2). When
//! r > R (a spindle torus) the quartic also holds the inner "lemon" (rho + R)^2 + y^2 =
//! r^2, which lies inside the solid; POV-Ray's quartic shows it through transparent
//! tori, but it is no boundary of POV-Ray's inside, so it is dropped here.

use glam::{DVec2, DVec3};

use super::crossing::{Crossing, Param, ShapeParamError, check_finite, clip_to_box, sort_from};
use super::solve::{SmallRoots, roots_in};
use super::{Aabb, Interval, Ray};

/// A torus in its canonical place (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Torus {
    pub major: f64,
    pub minor: f64,
    /// POV-Ray's `sturm` picks its Sturm solver over a closed-form quartic. Ours always
    /// isolates roots with a Sturm sequence, so the flag changes nothing; it is kept so
    /// the scene still says what was written.
    pub sturm: bool,
}

impl Torus {
    /// POV-Ray's torus surface coordinates of the point `p`: u once round the major
    /// circle (clockwise seen from +y, from -x), v once round the tube, both 0..1.
    pub fn uv(&self, p: DVec3) -> DVec2 {
        use std::f64::consts::{PI, TAU};
        let u = 1.0 - (p.z.atan2(p.x) + PI) / TAU;
        let v = (p.y.atan2(p.x.hypot(p.z) - self.major) + PI) / TAU;
        DVec2::new(u, v)
    }

    /// Both radii must be finite and not negative (POV-Ray silently draws nothing for a
    /// negative radius). A zero minor radius is a torus with no surface.
    pub fn new(major: f64, minor: f64, sturm: bool) -> Result<Torus, ShapeParamError> {
        check_finite(&[(Param::Named("major radius"), major), (Param::Named("minor radius"), minor)])?;
        for (name, value) in [("major radius", major), ("minor radius", minor)] {
            if value < 0.0 {
                return Err(ShapeParamError::Negative { param: Param::Named(name), value });
            }
        }
        Ok(Torus { major, minor, sturm })
    }

    /// Every crossing of the tube within `range`, in ascending `t`, appended to `out`.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let start = out.len();
        if self.minor == 0.0 {
            return;
        }
        let Some((t0, t1)) = clip_to_box(ray, &self.box_bounds(), range) else { return };
        // Solve about the middle of the clipped span, where the ray is near the torus:
        // the coefficients then lose nothing to a far-away origin.
        let mid = 0.5 * (t0 + t1);
        let origin = ray.at(mid);
        let mut roots = SmallRoots::new();
        roots_in(&self.quartic(origin, ray.dir), t0 - mid, t1 - mid, &mut roots);
        for &s in roots.as_slice() {
            let (t, p) = (mid + s, origin + s * ray.dir);
            if range.surrounds(t) && self.on_tube(p) {
                out.push(Crossing { t, normal: self.normal(p) });
            }
        }
        sort_from(out, start);
    }

    /// POV-Ray's inside: `y^2 + (rho - R)^2 <= r^2`, the surface included.
    pub fn inside(&self, p: DVec3) -> bool {
        let rho = p.x.hypot(p.z);
        p.y * p.y + (rho - self.major).powi(2) <= self.minor * self.minor
    }

    /// ±(R + r) in x and z, ±r in y.
    pub fn bounds(&self) -> Option<Aabb> {
        Some(self.box_bounds())
    }

    fn box_bounds(&self) -> Aabb {
        let w = self.major + self.minor;
        Aabb::new(DVec3::new(-w, -self.minor, -w), DVec3::new(w, self.minor, w))
    }

    /// The quartic in s along `origin + s dir`, highest power first (a sphere's
    /// quadratic when R = 0, where the quartic would be its square).
    fn quartic(&self, o: DVec3, d: DVec3) -> [f64; 5] {
        let (rr, r2) = (self.major * self.major, self.minor * self.minor);
        let alpha = d.length_squared();
        let beta = 2.0 * o.dot(d);
        let gamma = o.length_squared() + rr - r2;
        if rr == 0.0 {
            return [0.0, 0.0, alpha, beta, gamma];
        }
        let a_xz = d.x * d.x + d.z * d.z;
        let b_xz = 2.0 * (o.x * d.x + o.z * d.z);
        let c_xz = o.x * o.x + o.z * o.z;
        [
            alpha * alpha,
            2.0 * alpha * beta,
            beta * beta + 2.0 * alpha * gamma - 4.0 * rr * a_xz,
            2.0 * beta * gamma - 4.0 * rr * b_xz,
            gamma * gamma - 4.0 * rr * c_xz,
        ]
    }

    /// Whether a root of the quartic is on the tube rather than on a spindle torus's
    /// inner lemon: on the tube |p|^2 + R^2 - r^2 = 2 R rho >= 0, on the lemon -2 R rho.
    /// With R = 0 the two are one sphere, solved as such.
    fn on_tube(&self, p: DVec3) -> bool {
        let (rr, r2) = (self.major * self.major, self.minor * self.minor);
        self.minor <= self.major || rr == 0.0 || p.length_squared() + rr - r2 >= 0.0
    }

    /// From the nearest point of the tube's centre circle to `p`; straight up or down
    /// at a spindle torus's tips on the axis, where that point is not unique.
    fn normal(&self, p: DVec3) -> DVec3 {
        let rho = p.x.hypot(p.z);
        if rho == 0.0 {
            return DVec3::new(0.0, if p.y < 0.0 { -1.0 } else { 1.0 }, 0.0);
        }
        let k = self.major / rho;
        DVec3::new(p.x - k * p.x, p.y, p.z - k * p.z)
    }
}

#[cfg(test)]
mod tests;
