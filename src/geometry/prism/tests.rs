use glam::{DVec2, DVec3};

use super::{Closure, Prism};
use crate::geometry::crossing::{Crossing, ShapeParamError};
use crate::geometry::spline2d::SplineKind;
use crate::geometry::testkit::{Rng, Solid, all_crossings, check_solid};
use crate::geometry::{Aabb, Interval, Ray};

impl Solid for Prism {
    fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        Prism::crossings(self, ray, range, out);
    }
    fn inside(&self, p: DVec3) -> bool {
        Prism::inside(self, p)
    }
    fn bounds(&self) -> Option<Aabb> {
        Prism::bounds(self)
    }
    /// Distance to the frame: the square [-1, 1]^2 less the square [-0.5, 0.5]^2, for
    /// y in [0, 1].
    fn surface_error(&self, p: DVec3) -> f64 {
        let sq = |h: f64| {
            let q = DVec2::new(p.x.abs() - h, p.z.abs() - h);
            q.max(DVec2::ZERO).length() + q.max_element().min(0.0)
        };
        let ring = sq(1.0).max(-sq(0.5));
        let slab = (p.y - 0.5).abs() - 0.5;
        let q = DVec2::new(ring, slab);
        (q.max(DVec2::ZERO).length() + q.max_element().min(0.0)).abs()
    }
}

fn pts(p: &[(f64, f64)]) -> Vec<DVec2> {
    p.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
}

/// A square frame: two sub-polygons, the inner one a hole by the even-odd rule.
fn frame() -> Prism {
    let p = pts(&[
        (-1.0, -1.0),
        (1.0, -1.0),
        (1.0, 1.0),
        (-1.0, 1.0),
        (-1.0, -1.0),
        (-0.5, -0.5),
        (0.5, -0.5),
        (0.5, 0.5),
        (-0.5, 0.5),
        (-0.5, -0.5),
    ]);
    let (prism, closure) = Prism::new(SplineKind::Linear, false, 0.0, 1.0, &p).unwrap();
    assert_eq!(closure, Closure::Closed);
    prism
}

#[test]
fn a_ray_through_the_frame_crosses_four_walls() {
    let hits = all_crossings(&frame(), &Ray::new(DVec3::new(-3.0, 0.5, 0.0), DVec3::X));
    let ts: Vec<f64> = hits.iter().map(|c| c.t).collect();
    assert_eq!(ts.len(), 4, "{ts:?}");
    for (t, e) in ts.iter().zip([2.0, 2.5, 3.5, 4.0]) {
        assert!((t - e).abs() < 1e-12, "{ts:?}");
    }
    let n: Vec<DVec3> = hits.iter().map(|c| c.normal.normalize()).collect();
    assert!((n[0] - DVec3::NEG_X).length() < 1e-12 && (n[1] - DVec3::X).length() < 1e-12, "{n:?}");
}

#[test]
fn the_caps_are_the_outline_unless_open() {
    let down = Ray::new(DVec3::new(0.75, 3.0, 0.0), DVec3::NEG_Y);
    let hits = all_crossings(&frame(), &down);
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert_eq!((hits[0].t, hits[0].normal), (2.0, DVec3::Y));
    assert_eq!((hits[1].t, hits[1].normal), (3.0, DVec3::NEG_Y));
    // Through the hole: nothing.
    assert!(all_crossings(&frame(), &Ray::new(DVec3::new(0.0, 3.0, 0.0), DVec3::NEG_Y)).is_empty());
    let mut open = frame();
    open.open = true;
    assert!(all_crossings(&open, &down).is_empty());
}

#[test]
fn inside_is_even_odd() {
    let f = frame();
    assert!(f.inside(DVec3::new(0.75, 0.5, 0.0)));
    assert!(!f.inside(DVec3::new(0.0, 0.5, 0.0)));
    assert!(!f.inside(DVec3::new(0.75, 1.5, 0.0)));
    assert!(f.inside(DVec3::new(0.75, 0.0, 0.0)));
    assert!(!f.inside(DVec3::new(0.75, 1.0, 0.0)), "POV-Ray excludes the top");
}

#[test]
fn the_frame_passes_the_shared_checks() {
    let hits = check_solid(&frame(), &mut Rng::new(5), 400, 1e-9, &|_| false);
    assert!(hits > 200, "{hits}");
}

#[test]
fn a_conic_sweep_widens_with_height() {
    // The square [-1, 1]^2 scaled by y, from y = 1 to 2: at y = 1.5 it is 1.5 wide.
    let sq = pts(&[(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0)]);
    let (p, _) = Prism::new(SplineKind::Linear, true, 1.0, 2.0, &sq).unwrap();
    let hits = all_crossings(&p, &Ray::new(DVec3::new(-5.0, 1.5, 0.0), DVec3::X));
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert!((hits[0].t - 3.5).abs() < 1e-12 && (hits[1].t - 6.5).abs() < 1e-12, "{hits:?}");
    // The walls lean out: the outward normal points down as well as out.
    let n = hits[0].normal.normalize();
    assert!(n.x < 0.0 && n.y < 0.0, "{n:?}");
    assert!(p.inside(DVec3::new(1.4, 1.5, 0.0)) && !p.inside(DVec3::new(1.6, 1.5, 0.0)));
}

#[test]
fn an_unclosed_outline_is_closed_or_dropped() {
    let open = pts(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)]);
    let (p, closure) = Prism::new(SplineKind::Linear, false, 0.0, 1.0, &open).unwrap();
    assert_eq!(closure, Closure::AutoClosed);
    assert!(p.inside(DVec3::new(0.8, 0.5, 0.2)));
    let quad = pts(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.5, 0.5)]);
    let (p, closure) = Prism::new(SplineKind::Quadratic, false, 0.0, 1.0, &quad).unwrap();
    assert_eq!(closure, Closure::NotClosed);
    assert!(all_crossings(&p, &Ray::new(DVec3::new(-3.0, 0.5, 0.5), DVec3::X)).is_empty());
}

#[test]
fn parameters_are_checked() {
    assert_eq!(
        Prism::new(SplineKind::Cubic, false, 0.0, 1.0, &pts(&[(0.0, 0.0); 5])),
        Err(ShapeParamError::TooFewSplinePoints { kind: "cubic_spline", min: 6, found: 5 })
    );
    assert!(matches!(
        Prism::new(SplineKind::Bezier, false, 0.0, 1.0, &pts(&[(0.0, 0.0); 6])),
        Err(ShapeParamError::BezierPointCount { found: 6 })
    ));
}
