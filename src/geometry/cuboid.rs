//! `box { A, B }`: the axis-aligned box between its two corners, intersected with the
//! slab method. Inside is closed: the surface is inside.
//!
//! The corners stay in the shape rather than becoming a scale and a translation of a
//! canonical cube: a hit then lies on its face as exactly as POV-Ray's, which matters
//! where a pattern's boundary falls on a face (`box { 0, 1 }` under `gradient x`), since
//! a face speckles when hit points round to either side of the boundary.

use glam::{DVec2, DVec3};

use super::{Aabb, Crossing, Interval, LocalHit, Ray};

/// The box between `lo` and `hi`, lower in every axis.
#[derive(Clone, Debug, PartialEq)]
pub struct Cuboid {
    pub lo: DVec3,
    pub hi: DVec3,
}

impl Cuboid {
    pub fn bounds(&self) -> Option<Aabb> {
        Some(Aabb::new(self.lo, self.hi))
    }

    pub fn intersect(&self, ray: &Ray, range: Interval) -> Option<LocalHit> {
        let s = self.slabs(ray)?;
        if range.surrounds(s.near) {
            Some(LocalHit::new(s.near, s.near_normal))
        } else if range.surrounds(s.far) {
            Some(LocalHit::new(s.far, s.far_normal))
        } else {
            None
        }
    }

    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        if let Some(s) = self.slabs(ray) {
            for (t, normal) in [(s.near, s.near_normal), (s.far, s.far_normal)] {
                if range.surrounds(t) {
                    out.push(Crossing { t, normal });
                }
            }
        }
    }

    pub fn inside(&self, p: DVec3) -> bool {
        p.cmpge(self.lo).all() && p.cmple(self.hi).all()
    }

    fn slabs(&self, ray: &Ray) -> Option<Slabs> {
        let mut s =
            Slabs { near: f64::NEG_INFINITY, far: f64::INFINITY, near_normal: DVec3::ZERO, far_normal: DVec3::ZERO };
        for axis in 0..3 {
            let (o, d) = (ray.origin[axis], ray.dir[axis]);
            if d == 0.0 {
                if !(self.lo[axis]..=self.hi[axis]).contains(&o) {
                    return None;
                }
                continue;
            }
            let (mut t0, mut t1) = ((self.lo[axis] - o) / d, (self.hi[axis] - o) / d);
            // The face the ray enters through faces against its direction.
            let mut n = DVec3::ZERO;
            n[axis] = -d.signum();
            if t0 > t1 {
                std::mem::swap(&mut t0, &mut t1);
            }
            if t0 > s.near {
                s.near = t0;
                s.near_normal = n;
            }
            if t1 < s.far {
                s.far = t1;
                s.far_normal = -n;
            }
            if s.near > s.far {
                return None;
            }
        }
        Some(s)
    }

    /// POV-Ray's box surface coordinates of a point `p` on the face with outward `normal`:
    /// the six faces laid out as an unfolded cube in the unit square, columns of a quarter
    /// and rows of a third, each face seen unmirrored from outside.
    pub fn uv(&self, p: DVec3, normal: DVec3) -> DVec2 {
        // The low corner moves to 0, the high one to 1.
        let q = (p - self.lo) / (self.hi - self.lo);
        let (third, quarter) = (1.0 / 3.0, 0.25);
        let a = normal.abs();
        let (u, v) = if a.x >= a.y && a.x >= a.z {
            if normal.x < 0.0 {
                (q.z * quarter, third + q.y * third)
            } else {
                (0.75 - q.z * quarter, third + q.y * third)
            }
        } else if a.y >= a.z {
            if normal.y < 0.0 {
                (quarter + q.x * quarter, q.z * third)
            } else {
                (quarter + q.x * quarter, 1.0 - q.z * third)
            }
        } else if normal.z < 0.0 {
            (1.0 - q.x * quarter, third + q.y * third)
        } else {
            (quarter + q.x * quarter, third + q.y * third)
        };
        DVec2::new(u, v)
    }
}

struct Slabs {
    near: f64,
    far: f64,
    near_normal: DVec3,
    far_normal: DVec3,
}
