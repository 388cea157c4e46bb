use glam::DVec3;

use super::Quadric;
use crate::geometry::crossing::{Crossing, Param, ShapeParamError};
use crate::geometry::testkit::{Rng, Solid, all_crossings, check_solid};
use crate::geometry::{Aabb, Interval, Ray};

impl Solid for Quadric {
    fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        Quadric::crossings(self, ray, range, out);
    }
    fn inside(&self, p: DVec3) -> bool {
        Quadric::inside(self, p)
    }
    fn bounds(&self) -> Option<Aabb> {
        Quadric::bounds(self)
    }
    /// The value over the size of its terms: a relative distance from the surface.
    fn surface_error(&self, p: DVec3) -> f64 {
        let (s, m, l) = (self.square.abs(), self.mixed.abs(), self.linear.abs());
        let a = p.abs();
        let terms = s.dot(a * a) + m.x * a.x * a.y + m.y * a.x * a.z + m.z * a.y * a.z + l.dot(a) + self.constant.abs();
        self.value(p).abs() / terms.max(1e-300)
    }
    fn test_box(&self) -> Aabb {
        Aabb::new(DVec3::splat(-2.0), DVec3::splat(2.0))
    }
}

fn q(abc: [f64; 3], def: [f64; 3], ghi: [f64; 3], j: f64) -> Quadric {
    Quadric::new(abc.into(), def.into(), ghi.into(), j).unwrap()
}

#[test]
fn the_letters_multiply_the_manuals_terms() {
    // Checked against POV-Ray's inside(): <0,0,0>,<1,0,0>,... is xy, so (1,1) is
    // outside and (1,-1) inside.
    let xy = q([0.0; 3], [1.0, 0.0, 0.0], [0.0; 3], 0.0);
    assert!(!xy.inside(DVec3::new(1.0, 1.0, 0.0)) && xy.inside(DVec3::new(1.0, -1.0, 0.0)));
    let all = q([1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0], 10.0);
    let p = DVec3::new(0.5, -1.5, 2.0);
    let expected = 0.25 + 2.0 * 2.25 + 3.0 * 4.0 + 4.0 * -0.75 + 5.0 * 1.0 + 6.0 * -3.0 + 3.5 - 12.0 + 18.0 + 10.0;
    assert!((all.value(p) - expected).abs() < 1e-12);
}

#[test]
fn a_unit_sphere_quadric() {
    let s = q([1.0; 3], [0.0; 3], [0.0; 3], -1.0);
    let hits = all_crossings(&s, &Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::new(0.0, 0.0, 2.0)));
    assert_eq!(hits.iter().map(|c| c.t).collect::<Vec<_>>(), vec![2.0, 3.0]);
    assert_eq!(hits[0].normal, DVec3::new(0.0, 0.0, -2.0));
    assert!(s.inside(DVec3::X), "the surface is inside");
    assert!(!s.inside(DVec3::X * (1.0 + 1e-15)));
    let b = s.bounds().unwrap();
    assert!((b.min + DVec3::ONE).length() < 1e-15 && (b.max - DVec3::ONE).length() < 1e-15);
}

#[test]
fn only_ellipsoids_are_bounded() {
    let e = q([1.0, 4.0, 0.25], [0.5, 0.0, 0.0], [1.0, 0.0, 0.0], -2.0);
    let b = e.bounds().unwrap();
    // The box touches the surface: each face has a point of the ellipsoid on it.
    for axis in 0..3 {
        let mut rng = Rng::new(axis as u64);
        let best = (0..20_000)
            .map(|_| {
                let p = rng.in_box(&b);
                if e.inside(p) { p[axis] } else { f64::NEG_INFINITY }
            })
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(best <= b.max[axis] && best > b.max[axis] - 0.1 * (b.max[axis] - b.min[axis]), "{axis}: {best}");
    }
    assert!(q([1.0, -1.0, 1.0], [0.0; 3], [0.0; 3], -0.1).bounds().is_none(), "hyperboloid");
    assert!(q([1.0, 1.0, 0.0], [0.0; 3], [0.0; 3], -1.0).bounds().is_none(), "cylinder");
    assert!(q([-1.0, -1.0, -1.0], [0.0; 3], [0.0; 3], 1.0).bounds().is_none(), "inside out");
}

#[test]
fn tangent_rays_touch_twice() {
    let s = q([1.0; 3], [0.0; 3], [0.0; 3], -1.0);
    let hits = all_crossings(&s, &Ray::new(DVec3::new(-3.0, 1.0, 0.0), DVec3::X));
    assert_eq!(hits.iter().map(|c| c.t).collect::<Vec<_>>(), vec![3.0, 3.0]);
    // A ray along a ruling of a cylinder lies in the surface: no crossings.
    let c = q([1.0, 0.0, 1.0], [0.0; 3], [0.0; 3], -1.0);
    assert!(all_crossings(&c, &Ray::new(DVec3::new(1.0, -3.0, 0.0), DVec3::Y)).is_empty());
    // Parallel to a cone's generator: one crossing (the quadratic drops to linear).
    let cone = q([1.0, -1.0, 1.0], [0.0; 3], [0.0; 3], 0.0);
    assert_eq!(all_crossings(&cone, &Ray::new(DVec3::new(0.5, -3.0, 0.0), DVec3::new(1.0, 1.0, 0.0))).len(), 1);
}

#[test]
fn random_quadrics_pass_the_solid_checks() {
    let mut rng = Rng::new(41);
    let mut hits = 0;
    for _ in 0..200 {
        let mut coeff = || rng.range(-1.0, 1.0);
        let quadric = q([coeff(), coeff(), coeff()], [coeff(), coeff(), coeff()], [coeff(), coeff(), coeff()], coeff());
        hits += check_solid(&quadric, &mut rng, 100, 1e-12, &|_| false);
    }
    assert!(hits > 5_000, "only {hits} crossings");
}

#[test]
fn parameters_are_checked() {
    let nan = Quadric::new(DVec3::ONE, DVec3::new(0.0, f64::NAN, 0.0), DVec3::ZERO, 1.0);
    assert_eq!(nan, Err(ShapeParamError::NotFinite { param: Param::Named("<D, E, F>") }));
    assert!(Quadric::new(DVec3::ONE, DVec3::ZERO, DVec3::ZERO, f64::INFINITY).is_err());
    let empty = q([0.0; 3], [0.0; 3], [0.0; 3], 0.0);
    assert!(all_crossings(&empty, &Ray::new(DVec3::ZERO, DVec3::X)).is_empty());
    assert!(empty.inside(DVec3::X));
}
