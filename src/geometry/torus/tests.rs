use glam::DVec3;

use super::Torus;
use crate::geometry::crossing::{Crossing, Param, ShapeParamError};
use crate::geometry::testkit::{Rng, Solid, all_crossings, check_solid};
use crate::geometry::{Aabb, Interval, Ray};

impl Solid for Torus {
    fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        Torus::crossings(self, ray, range, out);
    }
    fn inside(&self, p: DVec3) -> bool {
        Torus::inside(self, p)
    }
    fn bounds(&self) -> Option<Aabb> {
        Torus::bounds(self)
    }
    /// Distance to the tube surface over the torus's size.
    fn surface_error(&self, p: DVec3) -> f64 {
        let rho = p.x.hypot(p.z);
        ((rho - self.major).hypot(p.y) - self.minor).abs() / (self.major + self.minor)
    }
}

fn torus(major: f64, minor: f64) -> Torus {
    Torus::new(major, minor, false).unwrap()
}

#[test]
fn a_ray_through_the_hole_crosses_four_times() {
    let t = torus(1.0, 0.25);
    let ray = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::new(2.0, 0.0, 0.0));
    let hits: Vec<f64> = all_crossings(&t, &ray).iter().map(|c| c.t).collect();
    let expected = [3.75 / 2.0, 4.25 / 2.0, 5.75 / 2.0, 6.25 / 2.0];
    assert_eq!(hits.len(), 4, "{hits:?}");
    for (h, e) in hits.iter().zip(expected) {
        assert!((h - e).abs() < 1e-14, "{hits:?}");
    }
    let normals: Vec<DVec3> = all_crossings(&t, &ray).iter().map(|c| c.normal.normalize()).collect();
    assert!((normals[0] - DVec3::NEG_X).length() < 1e-12 && (normals[1] - DVec3::X).length() < 1e-12);
}

#[test]
fn the_range_is_strict_and_only_appends() {
    let t = torus(1.0, 0.25);
    let ray = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
    let mut out = Vec::new();
    t.crossings(&ray, Interval::new(3.75, 5.75), &mut out);
    let ts: Vec<f64> = out.iter().map(|c| c.t).collect();
    assert_eq!(ts.len(), 1);
    assert!((ts[0] - 4.25).abs() < 1e-13);
}

#[test]
fn grazing_the_top_is_a_touch_or_nothing() {
    // Along y = r the ray touches the tube's top circle twice.
    let t = torus(1.0, 0.25);
    let ray = Ray::new(DVec3::new(-5.0, 0.25, 0.0), DVec3::X);
    let hits = all_crossings(&t, &ray);
    assert!(hits.len().is_multiple_of(2), "{hits:?}");
    for c in &hits {
        assert!((c.t - 4.0).abs() < 1e-6 || (c.t - 6.0).abs() < 1e-6, "{hits:?}");
    }
}

#[test]
fn inside_includes_the_surface() {
    let t = torus(1.0, 0.25);
    assert!(t.inside(DVec3::new(1.25, 0.0, 0.0)));
    assert!(t.inside(DVec3::new(0.0, 0.0, -1.0)));
    assert!(!t.inside(DVec3::new(1.25 + 1e-9, 0.0, 0.0)));
    assert!(!t.inside(DVec3::ZERO));
}

#[test]
fn parameters_are_checked() {
    let err = Torus::new(-1.0, 0.25, false).unwrap_err();
    assert_eq!(err, ShapeParamError::Negative { param: Param::Named("major radius"), value: -1.0 });
    assert_eq!(err.to_string(), "major radius is -1, but it must not be negative");
    assert!(matches!(Torus::new(1.0, -0.5, true), Err(ShapeParamError::Negative { .. })));
    let nan = Torus::new(1.0, f64::NAN, false).unwrap_err();
    assert_eq!(nan, ShapeParamError::NotFinite { param: Param::Named("minor radius") });
    assert!(Torus::new(f64::INFINITY, 1.0, false).is_err());
    // No surface, no crossings, no panic.
    let flat = torus(1.0, 0.0);
    assert!(all_crossings(&flat, &Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X)).is_empty());
}

#[test]
fn random_tori_pass_the_solid_checks() {
    let mut rng = Rng::new(21);
    let mut hits = 0;
    for _ in 0..60 {
        let major = rng.range(0.2, 3.0);
        let t = torus(major, major * rng.range(0.05, 0.95));
        hits += check_solid(&t, &mut rng, 200, 1e-9, &|_| false);
    }
    assert!(hits > 10_000, "only {hits} crossings");
}

#[test]
fn spindle_and_sphere_like_tori_pass_the_solid_checks() {
    let mut rng = Rng::new(22);
    let mut hits = 0;
    for (major, minor) in [(0.5, 1.0), (0.1, 1.0), (1.0, 1.0), (0.0, 1.0), (1e-3, 1.0)] {
        // The tips of a spindle torus on the axis are cusps with no outward normal.
        let cusp = move |p: DVec3| p.x.hypot(p.z) < 1e-3;
        hits += check_solid(&torus(major, minor), &mut rng, 2000, 1e-9, &cusp);
    }
    assert!(hits > 10_000, "only {hits} crossings");
}

#[test]
fn far_rays_keep_their_precision() {
    // A camera 1e5 torus sizes away still puts hits on the surface.
    let t = torus(1.0, 0.3);
    let mut rng = Rng::new(5);
    for _ in 0..500 {
        let target = DVec3::new(rng.range(-1.3, 1.3), rng.range(-0.3, 0.3), rng.range(-1.3, 1.3));
        let origin = rng.direction() * 1e5;
        let ray = Ray::new(origin, (target - origin) * 1e-5);
        for c in all_crossings(&t, &ray) {
            assert!(t.surface_error(ray.at(c.t)) < 1e-9, "{:?}", ray.at(c.t));
        }
    }
}
