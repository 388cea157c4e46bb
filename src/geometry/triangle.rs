//! `triangle { P1, P2, P3 }`: a flat triangle with the written corners. The corners are
//! the shape's data, so its object space is the space it was written in; it has no
//! inside (`inverse` changes nothing).
//!
//! The ray test is watertight (Woop, Benthin and Wald, "Watertight Ray/Triangle
//! Intersection", JCGT 2013): the corners are moved into a frame where the ray runs
//! along +z from the origin, and the three 2D edge functions decide the hit. A corner's
//! coordinates in that frame depend only on the corner and the ray, so triangles that
//! share an edge compute the same edge function for it, and a ray can't slip between
//! them. An edge function that comes out exactly zero is recomputed to within a
//! rounding of exact, so its sign is right (the paper's double-precision fallback).
//! [`WatertightRay`] does the per-ray set-up once, for meshes.

use glam::DVec3;

use super::crossing::{Crossing, Param, ShapeParamError, check_finite_vecs};
use super::solve::diff_of_products;
use super::{Aabb, Interval, Ray};

/// Where a ray meets a triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleHit {
    pub t: f64,
    /// The barycentric weights of the three corners at the hit, summing to one.
    pub weights: DVec3,
}

/// A ray set up for the watertight test: the axis it runs most along becomes z, and
/// the shear that makes it run exactly along z.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WatertightRay {
    origin: DVec3,
    axes: [usize; 3],
    shear: DVec3,
}

impl WatertightRay {
    /// `None` for a ray with no direction.
    pub fn new(ray: &Ray) -> Option<WatertightRay> {
        let d = ray.dir;
        let kz = d.abs().max_position();
        if !d.is_finite() || d[kz] == 0.0 {
            return None;
        }
        let (mut kx, mut ky) = ((kz + 1) % 3, (kz + 2) % 3);
        // Swapping keeps the winding when the ray runs along -z.
        if d[kz] < 0.0 {
            std::mem::swap(&mut kx, &mut ky);
        }
        let shear = DVec3::new(d[kx] / d[kz], d[ky] / d[kz], 1.0 / d[kz]);
        Some(WatertightRay { origin: ray.origin, axes: [kx, ky, kz], shear })
    }

    /// The hit with the triangle `p0 p1 p2`, seen from either side, at any `t` (the
    /// caller checks its range). Edges and corners are hits.
    pub fn hit(&self, p0: DVec3, p1: DVec3, p2: DVec3) -> Option<TriangleHit> {
        let [a, b, c] = [p0, p1, p2].map(|p| self.project(p));
        let u = edge_function(c, b);
        let v = edge_function(a, c);
        let w = edge_function(b, a);
        if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
            return None;
        }
        let det = u + v + w;
        if det == 0.0 {
            return None;
        }
        let t = (u * a.z + v * b.z + w * c.z) / det;
        Some(TriangleHit { t, weights: DVec3::new(u, v, w) / det })
    }

    /// The corner in the ray's frame: x and y sheared onto the plane across the ray, z
    /// scaled to the ray parameter.
    fn project(&self, p: DVec3) -> DVec3 {
        let [kx, ky, kz] = self.axes;
        let q = p - self.origin;
        DVec3::new(q[kx] - self.shear.x * q[kz], q[ky] - self.shear.y * q[kz], self.shear.z * q[kz])
    }
}

/// `p.x q.y - p.y q.x`. Plain arithmetic is exactly antisymmetric (swapping p and q
/// negates it bit for bit), so triangles sharing an edge agree on its sign; only an
/// exact zero, where rounding may have hidden the sign, is recomputed nearly exactly.
fn edge_function(p: DVec3, q: DVec3) -> f64 {
    let plain = p.x * q.y - p.y * q.x;
    if plain != 0.0 { plain } else { diff_of_products(p.x, q.y, p.y, q.x) }
}

/// The watertight hit of one ray with one triangle, at any `t`; for a single triangle
/// (meshes should build the [`WatertightRay`] once per ray).
pub fn intersect_triangle(ray: &Ray, p0: DVec3, p1: DVec3, p2: DVec3) -> Option<TriangleHit> {
    WatertightRay::new(ray)?.hit(p0, p1, p2)
}

/// A flat triangle (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Triangle {
    pub corners: [DVec3; 3],
}

impl Triangle {
    /// Refuses non-finite corners and a degenerate triangle (corners on one line, or
    /// coinciding). POV-Ray only warns ("Degenerate triangle. Please remove.") and
    /// drops it; a `.pov` reader can do the same on this error.
    pub fn new(p1: DVec3, p2: DVec3, p3: DVec3) -> Result<Triangle, ShapeParamError> {
        let corners = [p1, p2, p3];
        check_corners(&corners)?;
        Ok(Triangle { corners })
    }

    /// The crossing, if the ray meets the triangle within `range`.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let [p0, p1, p2] = self.corners;
        if let Some(hit) = intersect_triangle(ray, p0, p1, p2).filter(|h| range.surrounds(h.t)) {
            out.push(Crossing { t: hit.t, normal: self.normal() });
        }
    }

    /// A triangle has no inside.
    pub fn inside(&self, _p: DVec3) -> bool {
        false
    }

    /// The box around the corners (of zero thickness across a triangle square to an axis).
    pub fn bounds(&self) -> Option<Aabb> {
        Some(corner_bounds(&self.corners))
    }

    /// (P2 - P1) x (P3 - P1): the same side for every hit.
    pub fn normal(&self) -> DVec3 {
        let [p0, p1, p2] = self.corners;
        (p1 - p0).cross(p2 - p0)
    }
}

/// Finite corners spanning a real triangle: twice its area must exceed the rounding of
/// the cross product that measures it (a few units of the last place of the longest
/// edge squared).
pub(crate) fn check_corners(corners: &[DVec3; 3]) -> Result<(), ShapeParamError> {
    check_finite_vecs(&[(Param::Point(0), corners[0]), (Param::Point(1), corners[1]), (Param::Point(2), corners[2])])?;
    let [p0, p1, p2] = *corners;
    let longest = (p1 - p0).length_squared().max((p2 - p1).length_squared()).max((p0 - p2).length_squared());
    let area2 = (p1 - p0).cross(p2 - p0).length();
    if !area2.is_finite() || area2 <= 16.0 * f64::EPSILON * longest {
        return Err(ShapeParamError::DegenerateTriangle);
    }
    Ok(())
}

pub(crate) fn corner_bounds(corners: &[DVec3]) -> Aabb {
    corners.iter().fold(Aabb::EMPTY, |b, &p| b.union(Aabb::new(p, p)))
}

#[cfg(test)]
mod tests;
