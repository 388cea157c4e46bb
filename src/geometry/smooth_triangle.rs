//! `smooth_triangle { P1, N1, P2, N2, P3, N3 }`: the flat triangle P1 P2 P3 (hit with the
//! same watertight test as `triangle`) shaded with a normal interpolated from the corner
//! normals, as POV-Ray's `SmoothTriangle::Normal` does: each Ni is normalised, they are
//! blended with the hit's barycentric weights, and the blend is normalised again. Its
//! object space is the written space; it has no inside.
//!
//! Measured with POV-Ray 3.7: corner normals that all point to one side of the triangle
//! shade the same as their negations; normals that disagree in side (some towards the
//! viewer, some away) make POV-Ray render the whole triangle black. Here they simply
//! blend, passing through the geometric normal where the blend vanishes.

use glam::DVec3;

use super::crossing::{Crossing, Param, ShapeParamError, check_finite_vecs};
use super::triangle::{Triangle, check_corners, corner_bounds, intersect_triangle};
use super::{Aabb, Interval, Ray};

/// A smooth triangle; `normals` are unit length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SmoothTriangle {
    pub corners: [DVec3; 3],
    pub normals: [DVec3; 3],
}

impl SmoothTriangle {
    /// Refuses a degenerate triangle and corner normals that are zero or not finite
    /// (POV-Ray reports the zero normal as a degenerate triangle).
    pub fn new(
        p1: DVec3,
        n1: DVec3,
        p2: DVec3,
        n2: DVec3,
        p3: DVec3,
        n3: DVec3,
    ) -> Result<SmoothTriangle, ShapeParamError> {
        let corners = [p1, p2, p3];
        check_corners(&corners)?;
        check_finite_vecs(&[(Param::Normal(0), n1), (Param::Normal(1), n2), (Param::Normal(2), n3)])?;
        let mut normals = [n1, n2, n3];
        for (i, n) in normals.iter_mut().enumerate() {
            *n = n.try_normalize().ok_or(ShapeParamError::ZeroVector { param: Param::Normal(i) })?;
        }
        Ok(SmoothTriangle { corners, normals })
    }

    /// The crossing, if the ray meets the triangle within `range`, with the blended
    /// normal.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let [p0, p1, p2] = self.corners;
        if let Some(hit) = intersect_triangle(ray, p0, p1, p2).filter(|h| range.surrounds(h.t)) {
            out.push(Crossing { t: hit.t, normal: self.normal_at(hit.weights) });
        }
    }

    /// The unit normal for barycentric `weights` of the corners; the geometric normal
    /// where opposed corner normals cancel.
    pub fn normal_at(&self, weights: DVec3) -> DVec3 {
        let [n0, n1, n2] = self.normals;
        (n0 * weights.x + n1 * weights.y + n2 * weights.z)
            .try_normalize()
            .unwrap_or_else(|| self.flat().normal().normalize())
    }

    /// A smooth triangle has no inside.
    pub fn inside(&self, _p: DVec3) -> bool {
        false
    }

    /// The box around the corners (of zero thickness across a triangle square to an axis).
    pub fn bounds(&self) -> Option<Aabb> {
        Some(corner_bounds(&self.corners))
    }

    fn flat(&self) -> Triangle {
        Triangle { corners: self.corners }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri(n: [DVec3; 3]) -> SmoothTriangle {
        SmoothTriangle::new(DVec3::ZERO, n[0], DVec3::X, n[1], DVec3::Y, n[2]).unwrap()
    }

    #[test]
    fn normals_are_normalised_blended_and_renormalised() {
        let t = tri([DVec3::Z * 5.0, DVec3::new(1.0, 0.0, 1.0), DVec3::new(0.0, 3.0, 3.0)]);
        let s = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(t.normals[0], DVec3::Z);
        assert!((t.normal_at(DVec3::new(0.0, 1.0, 0.0)) - DVec3::new(s, 0.0, s)).length() < 1e-15);
        // The midpoint of the first edge: the normalised normals averaged, then
        // normalised (not the raw vectors averaged).
        let expected = (DVec3::Z + DVec3::new(s, 0.0, s)).normalize();
        assert!((t.normal_at(DVec3::new(0.5, 0.5, 0.0)) - expected).length() < 1e-15);
        // The geometric hit is the flat triangle's.
        let ray = Ray::new(DVec3::new(0.25, 0.25, -1.0), DVec3::Z);
        let mut out = vec![];
        t.crossings(&ray, Interval::RAY, &mut out);
        assert_eq!(out.len(), 1);
        assert_eq!(out[0].t, 1.0);
        assert!((out[0].normal.length() - 1.0).abs() < 1e-15);
        assert!(!t.inside(DVec3::new(0.25, 0.25, 0.0)));
    }

    #[test]
    fn cancelling_normals_fall_back_to_the_flat_normal() {
        let t = tri([DVec3::X, DVec3::NEG_X, DVec3::Z]);
        assert_eq!(t.normal_at(DVec3::new(0.5, 0.5, 0.0)), DVec3::Z);
    }

    #[test]
    fn parameters_are_checked() {
        let z = DVec3::Z;
        assert_eq!(
            SmoothTriangle::new(DVec3::ZERO, z, DVec3::X, DVec3::ZERO, DVec3::Y, z),
            Err(ShapeParamError::ZeroVector { param: Param::Normal(1) })
        );
        assert_eq!(
            SmoothTriangle::new(DVec3::ZERO, z, DVec3::X, z, DVec3::X * 3.0, z),
            Err(ShapeParamError::DegenerateTriangle)
        );
        assert_eq!(
            SmoothTriangle::new(DVec3::ZERO, z, DVec3::X, z, DVec3::Y, DVec3::splat(f64::INFINITY)),
            Err(ShapeParamError::NotFinite { param: Param::Normal(2) })
        );
        assert_eq!(
            ShapeParamError::ZeroVector { param: Param::Normal(1) }.to_string(),
            "normal 2 is the zero vector, so it gives no direction"
        );
    }
}
