use glam::{DVec2, DVec3};

use super::Sor;
use crate::geometry::crossing::{Crossing, Param, ShapeParamError};
use crate::geometry::testkit::{Rng, Solid, all_crossings, check_solid};
use crate::geometry::{Aabb, Interval, Ray};

impl Solid for Sor {
    fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        Sor::crossings(self, ray, range, out);
    }
    fn inside(&self, p: DVec3) -> bool {
        Sor::inside(self, p)
    }
    fn bounds(&self) -> Option<Aabb> {
        Sor::bounds(self)
    }
    /// Distance to the closed unit cylinder between y = 0 and 1.
    fn surface_error(&self, p: DVec3) -> f64 {
        let q = DVec2::new(p.x.hypot(p.z) - 1.0, (p.y - 0.5).abs() - 0.5);
        (q.max(DVec2::ZERO).length() + q.max_element().min(0.0)).abs()
    }
}

fn pts(p: &[(f64, f64)]) -> Vec<DVec2> {
    p.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
}

/// Constant radius 1 between the second and third points: the unit cylinder, y in [0, 1].
fn cylinder(open: bool) -> Sor {
    Sor::new(&pts(&[(1.0, -1.0), (1.0, 0.0), (1.0, 1.0), (1.0, 2.0)]), open).unwrap()
}

#[test]
fn a_level_ray_crosses_the_side_twice() {
    let s = cylinder(false);
    let hits = all_crossings(&s, &Ray::new(DVec3::new(-5.0, 0.5, 0.0), DVec3::X));
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert!((hits[0].t - 4.0).abs() < 1e-12 && (hits[1].t - 6.0).abs() < 1e-12, "{hits:?}");
    assert!((hits[0].normal.normalize() - DVec3::NEG_X).length() < 1e-12);
    assert!((hits[1].normal.normalize() - DVec3::X).length() < 1e-12);
}

#[test]
fn the_caps_close_it_unless_open() {
    let ray = Ray::new(DVec3::new(0.5, 5.0, 0.0), DVec3::NEG_Y);
    let hits = all_crossings(&cylinder(false), &ray);
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert_eq!((hits[0].t, hits[0].normal), (4.0, DVec3::Y));
    assert_eq!((hits[1].t, hits[1].normal), (5.0, DVec3::NEG_Y));
    assert!(all_crossings(&cylinder(true), &ray).is_empty());
}

#[test]
fn a_slanted_ray_meets_the_cubic_where_expected() {
    // A cone: radius 2y between y = 1 and 2, from points on the line r = 2y.
    let s = Sor::new(&pts(&[(1.0, 0.5), (2.0, 1.0), (4.0, 2.0), (5.0, 2.5)]), true).unwrap();
    // r^2 interpolated through (1, 4) and (2, 16) with slopes 8y: exactly 4y^2.
    let ray = Ray::new(DVec3::new(-10.0, 1.5, 0.0), DVec3::X);
    let hits = all_crossings(&s, &ray);
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert!((hits[0].t - 7.0).abs() < 1e-12 && (hits[1].t - 13.0).abs() < 1e-12, "{hits:?}");
    // The outward normal leans down, away from the widening cone.
    let n = hits[0].normal.normalize();
    assert!(n.x < 0.0 && n.y < 0.0, "{n:?}");
}

#[test]
fn inside_follows_the_radius() {
    let s = cylinder(false);
    assert!(s.inside(DVec3::new(0.0, 0.5, 0.9)));
    assert!(!s.inside(DVec3::new(0.0, 0.5, 1.1)));
    assert!(!s.inside(DVec3::new(0.0, 1.1, 0.0)));
    assert!(!s.inside(DVec3::new(0.0, -0.1, 0.0)));
}

#[test]
fn the_closed_cylinder_passes_the_shared_checks() {
    let hits = check_solid(&cylinder(false), &mut Rng::new(11), 400, 1e-9, &|_| false);
    assert!(hits > 200, "{hits}");
}

#[test]
fn parameters_are_checked() {
    assert_eq!(
        Sor::new(&pts(&[(1.0, 0.0), (1.0, 1.0), (1.0, 2.0)]), false),
        Err(ShapeParamError::TooFewSplinePoints { kind: "sor", min: 4, found: 3 })
    );
    assert_eq!(
        Sor::new(&pts(&[(1.0, 0.0), (1.0, 1.0), (1.0, 1.0), (1.0, 2.0)]), false),
        Err(ShapeParamError::NotIncreasing { param: Param::Point(2) })
    );
    assert_eq!(
        Sor::new(&pts(&[(1.0, 0.0), (-1.0, 1.0), (1.0, 2.0), (1.0, 3.0)]), false),
        Err(ShapeParamError::Negative { param: Param::Point(1), value: -1.0 })
    );
    // The steering ends may be level with their neighbours.
    assert!(Sor::new(&pts(&[(0.0, 0.0), (0.4, 0.0), (0.3, 0.6), (0.45, 1.1), (0.35, 1.3)]), false).is_ok());
}
