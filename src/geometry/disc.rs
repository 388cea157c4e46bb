//! `disc { C, N, r [, h] }`: a flat annulus through C, perpendicular to N, with outer
//! radius r and hole radius h (default 0).
//!
//! Canonical form: the disc of radius 1 in the plane y = 0, normal +y, with a hole of
//! radius `hole_ratio` = h / r; [`disc_frame`] maps it onto C, N and r. Its inside is,
//! as in POV-Ray, the whole half-space y < 0 below its plane (the side opposite N), so
//! its crossings do not bound its inside: in CSG it acts as a plane there.

use glam::{DAffine3, DMat3, DVec3};

use super::crossing::{Crossing, Param, ShapeParamError, check_finite, check_finite_vecs};
use super::{Aabb, Interval, Ray};

/// A canonical disc (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disc {
    /// The hole's radius over the outer radius, in [0, 1).
    pub hole_ratio: f64,
}

impl Disc {
    /// Checks the written parameters: finite, N not zero, r > 0, 0 <= h < r. (POV-Ray
    /// squares both radii, so it draws a negative one as positive, and draws nothing
    /// when h >= r; both are errors here.)
    pub fn new(centre: DVec3, normal: DVec3, radius: f64, hole_radius: f64) -> Result<Disc, ShapeParamError> {
        check_finite_vecs(&[(Param::Named("centre"), centre), (Param::Named("normal"), normal)])?;
        check_finite(&[(Param::Named("radius"), radius), (Param::Named("hole radius"), hole_radius)])?;
        if normal.length_squared() == 0.0 {
            return Err(ShapeParamError::ZeroVector { param: Param::Named("normal") });
        }
        if radius <= 0.0 {
            return Err(ShapeParamError::NotPositive { param: Param::Named("radius"), value: radius });
        }
        if hole_radius < 0.0 {
            return Err(ShapeParamError::Negative { param: Param::Named("hole radius"), value: hole_radius });
        }
        if hole_radius >= radius {
            return Err(ShapeParamError::HoleTooLarge { hole: hole_radius, radius });
        }
        Ok(Disc { hole_ratio: hole_radius / radius })
    }

    /// The crossing with the annulus (edges included), if it is within `range`.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        if let Some(t) = self.hit(ray).filter(|&t| range.surrounds(t)) {
            out.push(Crossing { t, normal: DVec3::Y });
        }
    }

    /// The distance to the plane y = 0 if the ray meets it within the annulus.
    pub fn hit(&self, ray: &Ray) -> Option<f64> {
        if ray.dir.y == 0.0 {
            return None;
        }
        let t = -ray.origin.y / ray.dir.y;
        let p = ray.at(t);
        let r2 = p.x * p.x + p.z * p.z;
        (self.hole_ratio * self.hole_ratio <= r2 && r2 <= 1.0).then_some(t)
    }

    /// POV-Ray's inside: strictly below the plane, however far from the disc.
    pub fn inside(&self, p: DVec3) -> bool {
        p.y < 0.0
    }

    /// The unit square around the disc, flat in y.
    pub fn bounds(&self) -> Option<Aabb> {
        Some(Aabb::new(DVec3::new(-1.0, 0.0, -1.0), DVec3::new(1.0, 0.0, 1.0)))
    }
}

/// The matrix taking the canonical disc to `disc { centre, normal, radius }`: x and z
/// scaled by the radius onto two directions in the disc's plane, y onto the unit
/// normal, with a positive determinant, so the canonical +y normal comes out along
/// `normal` through the inverse transpose. A zero or non-finite normal (which
/// [`Disc::new`] refuses) is taken as +y.
pub fn disc_frame(centre: DVec3, normal: DVec3, radius: f64) -> DAffine3 {
    let n = normal.try_normalize().unwrap_or(DVec3::Y);
    let u = n.any_orthonormal_vector();
    let w = u.cross(n);
    DAffine3 { matrix3: DMat3::from_cols(u * radius, n, w * radius), translation: centre }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::testkit::Rng;

    #[test]
    fn the_annulus_is_hit_and_the_hole_is_not() {
        let d = Disc::new(DVec3::ZERO, DVec3::Y, 1.0, 0.5).unwrap();
        let down = |x: f64| Ray::new(DVec3::new(x, 2.0, 0.0), DVec3::new(0.0, -4.0, 0.0));
        assert_eq!(d.hit(&down(0.75)), Some(0.5));
        assert_eq!(d.hit(&down(1.0)), Some(0.5));
        assert_eq!(d.hit(&down(0.5)), Some(0.5));
        assert_eq!(d.hit(&down(0.25)), None);
        assert_eq!(d.hit(&down(1.01)), None);
        assert_eq!(d.hit(&Ray::new(DVec3::new(0.75, 0.0, 0.0), DVec3::X)), None);
        let mut out = vec![];
        d.crossings(&down(0.75), Interval::new(0.5, 1.0), &mut out);
        assert!(out.is_empty(), "the range is strict");
    }

    #[test]
    fn inside_is_the_half_space_below() {
        let d = Disc::new(DVec3::ZERO, DVec3::Y, 1.0, 0.0).unwrap();
        assert!(d.inside(DVec3::new(50.0, -1e-9, 3.0)));
        assert!(!d.inside(DVec3::ZERO));
        assert!(!d.inside(DVec3::new(0.0, 1e-9, 0.0)));
    }

    #[test]
    fn the_frame_puts_the_disc_where_it_was_written() {
        let mut rng = Rng::new(4);
        for _ in 0..200 {
            let centre = DVec3::new(rng.range(-5.0, 5.0), rng.range(-5.0, 5.0), rng.range(-5.0, 5.0));
            let normal = rng.direction() * rng.range(0.1, 10.0);
            let radius = rng.range(0.1, 3.0);
            let frame = disc_frame(centre, normal, radius);
            assert!(frame.matrix3.determinant() > 0.0);
            // The canonical rim lands on the written rim, in the written plane.
            let rim = frame.transform_point3(DVec3::new(0.6, 0.0, 0.8));
            assert!(((rim - centre).length() - radius).abs() < 1e-12);
            assert!((rim - centre).dot(normal).abs() < 1e-12 * normal.length());
            // The canonical normal maps to the written one through the inverse transpose.
            let n = frame.matrix3.inverse().transpose() * DVec3::Y;
            assert!((n.normalize() - normal.normalize()).length() < 1e-12);
            // The inside is opposite the normal.
            let below = frame.inverse().transform_point3(centre - normal.normalize() * 0.1);
            assert!(Disc::new(centre, normal, radius, 0.0).unwrap().inside(below));
        }
    }

    #[test]
    fn world_rays_hit_the_written_disc() {
        let mut rng = Rng::new(9);
        for _ in 0..500 {
            let (centre, normal) = (DVec3::new(1.0, 2.0, -3.0), rng.direction());
            let (radius, hole) = (rng.range(0.5, 2.0), rng.range(0.0, 0.4));
            let disc = Disc::new(centre, normal, radius, hole).unwrap();
            let object_from_world = disc_frame(centre, normal, radius).inverse();
            let world = Ray::new(centre + rng.direction() * 10.0, rng.direction());
            let local = world.transformed(&object_from_world);
            let written = {
                let t = (centre - world.origin).dot(normal) / world.dir.dot(normal);
                let r = (world.at(t) - centre).length();
                (hole <= r && r <= radius).then_some(t)
            };
            match (disc.hit(&local), written) {
                (Some(a), Some(b)) => assert!((a - b).abs() < 1e-9 * b.abs().max(1.0)),
                (None, None) => {}
                (a, b) => {
                    // Only a ray through the very rim may disagree.
                    let t = a.or(b).unwrap();
                    let r = (world.at(t) - centre).length();
                    assert!((r - radius).abs() < 1e-9 || (r - hole).abs() < 1e-9, "{a:?} {b:?}");
                }
            }
        }
    }

    #[test]
    fn parameters_are_checked() {
        let n = DVec3::Y;
        assert_eq!(
            Disc::new(DVec3::ZERO, DVec3::ZERO, 1.0, 0.0),
            Err(ShapeParamError::ZeroVector { param: Param::Named("normal") })
        );
        assert!(matches!(Disc::new(DVec3::ZERO, n, -1.0, 0.0), Err(ShapeParamError::NotPositive { .. })));
        assert!(matches!(Disc::new(DVec3::ZERO, n, 1.0, -0.5), Err(ShapeParamError::Negative { .. })));
        assert_eq!(Disc::new(DVec3::ZERO, n, 1.0, 2.0), Err(ShapeParamError::HoleTooLarge { hole: 2.0, radius: 1.0 }));
        assert_eq!(
            Disc::new(DVec3::new(f64::NAN, 0.0, 0.0), n, 1.0, 0.0),
            Err(ShapeParamError::NotFinite { param: Param::Named("centre") })
        );
        assert!(disc_frame(DVec3::ZERO, DVec3::ZERO, 1.0).is_finite());
    }
}
