use glam::{DVec2, DVec3};

use super::Lathe;
use crate::geometry::crossing::{Crossing, Param, ShapeParamError};
use crate::geometry::spline2d::SplineKind;
use crate::geometry::testkit::{Rng, Solid, all_crossings, check_solid};
use crate::geometry::{Aabb, Interval, Ray};

impl Solid for Lathe {
    fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        Lathe::crossings(self, ray, range, out);
    }
    fn inside(&self, p: DVec3) -> bool {
        Lathe::inside(self, p)
    }
    fn bounds(&self) -> Option<Aabb> {
        Lathe::bounds(self)
    }
    /// Distance to the washer's rectangular profile [1, 2] x [0, 1].
    fn surface_error(&self, p: DVec3) -> f64 {
        let q = DVec2::new(p.x.hypot(p.z) - 1.5, p.y - 0.5).abs() - DVec2::splat(0.5);
        let outside = q.max(DVec2::ZERO).length();
        (outside + q.max_element().min(0.0)).abs()
    }
}

fn pts(p: &[(f64, f64)]) -> Vec<DVec2> {
    p.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
}

/// A washer: the rectangle r in [1, 2], y in [0, 1], spun round.
fn washer() -> Lathe {
    Lathe::new(SplineKind::Linear, &pts(&[(1.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 1.0), (1.0, 0.0)])).unwrap()
}

#[test]
fn a_level_ray_crosses_the_washer_four_times() {
    let l = washer();
    let ray = Ray::new(DVec3::new(-5.0, 0.5, 0.0), DVec3::X);
    let hits = all_crossings(&l, &ray);
    let ts: Vec<f64> = hits.iter().map(|c| c.t).collect();
    assert_eq!(ts.len(), 4, "{ts:?}");
    for (t, e) in ts.iter().zip([3.0, 4.0, 6.0, 7.0]) {
        assert!((t - e).abs() < 1e-12, "{ts:?}");
    }
    // Outward: away from the ring's material, so towards the axis on the inner wall.
    let n: Vec<DVec3> = hits.iter().map(|c| c.normal.normalize()).collect();
    assert!((n[0] - DVec3::NEG_X).length() < 1e-12 && (n[1] - DVec3::X).length() < 1e-12, "{n:?}");
    assert!((n[2] - DVec3::NEG_X).length() < 1e-12 && (n[3] - DVec3::X).length() < 1e-12, "{n:?}");
}

#[test]
fn a_slanted_ray_through_the_top_and_the_bottom() {
    // From above the ring, down through the top face and out of the bottom.
    let l = washer();
    let ray = Ray::new(DVec3::new(1.5, 2.0, 0.0), DVec3::new(0.2, -1.0, 0.0));
    let hits = all_crossings(&l, &ray);
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert!((hits[0].t - 1.0).abs() < 1e-12 && (hits[0].normal.normalize() - DVec3::Y).length() < 1e-12);
    assert!((hits[1].t - 2.0).abs() < 1e-12 && (hits[1].normal.normalize() - DVec3::NEG_Y).length() < 1e-12);
}

#[test]
fn inside_follows_the_profile() {
    let l = washer();
    assert!(l.inside(DVec3::new(0.0, 0.5, 1.5)));
    assert!(l.inside(DVec3::new(-1.2, 0.9, 0.0)));
    assert!(!l.inside(DVec3::new(0.5, 0.5, 0.0)));
    assert!(!l.inside(DVec3::new(2.1, 0.5, 0.0)));
    assert!(!l.inside(DVec3::new(1.5, 1.1, 0.0)));
}

#[test]
fn the_washer_passes_the_shared_checks() {
    let hits = check_solid(&washer(), &mut Rng::new(7), 400, 1e-9, &|_| false);
    assert!(hits > 200, "{hits}");
}

#[test]
fn a_straight_cubic_spline_is_a_cylinder() {
    // Evenly spaced points on a line: the Catmull-Rom segment from (1, 0) to (1, 1) is
    // that line, so the surface is the unit cylinder between y = 0 and 1.
    let l = Lathe::new(SplineKind::Cubic, &pts(&[(1.0, -1.0), (1.0, 0.0), (1.0, 1.0), (1.0, 2.0)])).unwrap();
    let ray = Ray::new(DVec3::new(-3.0, 0.0, 0.0), DVec3::new(1.0, 0.2, 0.0));
    let ts: Vec<f64> = all_crossings(&l, &ray).iter().map(|c| c.t).collect();
    assert_eq!(ts.len(), 2, "{ts:?}");
    assert!((ts[0] - 2.0).abs() < 1e-9 && (ts[1] - 4.0).abs() < 1e-9, "{ts:?}");
}

#[test]
fn a_bezier_quarter_turn_meets_the_ray_on_its_curve() {
    // One Bezier segment; every hit lies on the curve it spins.
    let l = Lathe::new(SplineKind::Bezier, &pts(&[(0.0, 1.0), (0.55, 1.0), (1.0, 0.55), (1.0, 0.0)])).unwrap();
    let mut rng = Rng::new(3);
    let mut found = 0;
    for _ in 0..200 {
        let ray = rng.ray_at_box(&l.bounds().unwrap());
        for c in all_crossings(&l, &ray) {
            let p = ray.at(c.t);
            let (rho, y) = (p.x.hypot(p.z), p.y);
            // Distance from the curve, sampled finely.
            let seg = &l.segs[0];
            let best =
                (0..=4000).map(|i| seg.at(i as f64 / 4000.0).distance(DVec2::new(rho, y))).fold(f64::MAX, f64::min);
            assert!(best < 1e-3, "{best} at {p:?}");
            found += 1;
        }
    }
    assert!(found > 50, "{found}");
}

#[test]
fn parameters_are_checked() {
    let e = Lathe::new(SplineKind::Cubic, &pts(&[(1.0, 0.0), (1.0, 1.0), (1.0, 2.0)])).unwrap_err();
    assert_eq!(e, ShapeParamError::TooFewSplinePoints { kind: "cubic_spline", min: 4, found: 3 });
    assert!(matches!(
        Lathe::new(SplineKind::Bezier, &pts(&[(1.0, 0.0); 5])),
        Err(ShapeParamError::BezierPointCount { found: 5 })
    ));
    let e = Lathe::new(SplineKind::Linear, &pts(&[(1.0, 0.0), (-1.0, 1.0), (1.0, 2.0)])).unwrap_err();
    assert_eq!(e, ShapeParamError::Negative { param: Param::Point(1), value: -1.0 });
    // The steering end points of a cubic spline may have any radius.
    assert!(Lathe::new(SplineKind::Cubic, &pts(&[(-1.0, 0.0), (1.0, 1.0), (1.0, 2.0), (-1.0, 3.0)])).is_ok());
}
