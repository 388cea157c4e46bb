use std::sync::Arc;

use glam::DVec3;

use super::{Container, DEFAULT_ACCURACY, DEFAULT_MAX_GRADIENT, IsoParams, Isosurface};
use crate::function::{BinOp, Builder, F1, Function, Op};
use crate::geometry::crossing::{Crossing, Param, ShapeParamError};
use crate::geometry::testkit::{Rng, Solid, all_crossings, check_solid};
use crate::geometry::{Aabb, Interval, Ray};

impl Solid for Isosurface {
    fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        Isosurface::crossings(self, ray, range, out);
    }
    fn inside(&self, p: DVec3) -> bool {
        Isosurface::inside(self, p)
    }
    fn bounds(&self) -> Option<Aabb> {
        Isosurface::bounds(self)
    }
    /// The distance to the sphere of radius 0.5, or to the container's walls.
    fn surface_error(&self, p: DVec3) -> f64 {
        let sphere = (p.length() - 0.5).abs();
        let b = self.bounds().unwrap();
        let wall = (p - b.min).min(b.max - p).abs().min_element();
        sphere.min(wall) / self.scale()
    }
    fn margin(&self) -> f64 {
        1e-3
    }
}

/// sqrt(x^2 + y^2 + z^2) - r: a sphere of radius r.
fn sphere_fn(r: f64) -> Arc<Function> {
    let mut b = Builder::default();
    for i in 0..3 {
        b.push(Op::Arg(i));
        b.push(Op::Arg(i));
        b.push(Op::Bin(BinOp::Mul));
    }
    b.push(Op::Bin(BinOp::Add));
    b.push(Op::Bin(BinOp::Add));
    b.push(Op::F1(F1::Sqrt));
    b.push(Op::Const(r));
    b.push(Op::Bin(BinOp::Sub));
    Arc::new(b.finish(3))
}

/// x: the half-space x < threshold.
fn x_fn() -> Arc<Function> {
    let mut b = Builder::default();
    b.push(Op::Arg(0));
    Arc::new(b.finish(3))
}

fn iso(function: Arc<Function>, container: Container, threshold: f64, open: bool) -> Isosurface {
    Isosurface::new(IsoParams {
        function,
        container,
        threshold,
        accuracy: DEFAULT_ACCURACY,
        max_gradient: DEFAULT_MAX_GRADIENT,
        evaluate: None,
        open,
        max_trace: 1,
        all_intersections: false,
    })
    .unwrap()
}

fn unit_box() -> Container {
    Container::Box(Aabb::new(DVec3::splat(-1.0), DVec3::splat(1.0)))
}

#[test]
fn a_sphere_function_is_hit_at_its_radius() {
    let s = iso(sphere_fn(0.0), unit_box(), 0.5, false);
    let ray = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::new(2.0, 0.0, 0.0));
    let hits = all_crossings(&s, &ray);
    assert_eq!(hits.len(), 2, "{hits:?}");
    // Linear interpolation in the last interval is exact for a linear function along x.
    assert!((hits[0].t - 4.5 / 2.0).abs() < 1e-9, "{hits:?}");
    assert!((hits[1].t - 5.5 / 2.0).abs() < 1e-9, "{hits:?}");
    assert!((hits[0].normal.normalize() - DVec3::NEG_X).length() < 1e-6);
    assert!((hits[1].normal.normalize() - DVec3::X).length() < 1e-6);
    let first = s.first_hit(&ray, Interval::RAY).unwrap();
    assert_eq!(first.t, hits[0].t);
    assert!(s.inside(DVec3::new(0.49, 0.0, 0.0)) && !s.inside(DVec3::new(0.51, 0.0, 0.0)));
    assert!(s.monitor.found() > 0.9 && s.monitor.found() <= 1.0 + 1e-9, "{}", s.monitor.found());
}

#[test]
fn the_container_closes_the_surface_unless_open() {
    // Inside is x < 0.25; the box cuts it off at x = -1 and on the other walls.
    let closed = iso(x_fn(), unit_box(), 0.25, false);
    let ray = Ray::new(DVec3::new(-3.0, 0.0, 0.0), DVec3::X);
    let hits = all_crossings(&closed, &ray);
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert!((hits[0].t - 2.0).abs() < 1e-12 && hits[0].normal == DVec3::NEG_X);
    assert!((hits[1].t - 3.25).abs() < 1e-9);
    let open = iso(x_fn(), unit_box(), 0.25, true);
    let hits = all_crossings(&open, &ray);
    assert_eq!(hits.len(), 1, "{hits:?}");
}

#[test]
fn a_sphere_container_bounds_the_search() {
    let s = iso(x_fn(), Container::Sphere { centre: DVec3::ZERO, radius: 1.0 }, 0.0, false);
    let ray = Ray::new(DVec3::new(-0.5, 5.0, 0.0), DVec3::NEG_Y);
    let hits = all_crossings(&s, &ray);
    let wall = (1.0f64 - 0.25).sqrt();
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert!((hits[0].t - (5.0 - wall)).abs() < 1e-12 && (hits[1].t - (5.0 + wall)).abs() < 1e-12);
    assert!(hits[0].normal.y > 0.0 && hits[1].normal.y < 0.0);
}

#[test]
fn a_too_low_max_gradient_is_measured() {
    // sqrt(...) * 3 has gradient 3: more than the default 1.1.
    let mut b = Builder::default();
    b.push(Op::Arg(0));
    b.push(Op::Const(3.0));
    b.push(Op::Bin(BinOp::Mul));
    let s = iso(Arc::new(b.finish(3)), unit_box(), 0.0, false);
    let hits = all_crossings(&s, &Ray::new(DVec3::new(-5.0, 0.3, 0.0), DVec3::X));
    assert_eq!(hits.len(), 2);
    assert!((s.monitor.found() - 3.0).abs() < 1e-9, "{}", s.monitor.found());
}

#[test]
fn parameters_are_checked() {
    let bad = Isosurface::new(IsoParams { accuracy: 0.0, ..iso(x_fn(), unit_box(), 0.0, false).p }).unwrap_err();
    assert_eq!(bad, ShapeParamError::NotPositive { param: Param::Named("accuracy"), value: 0.0 });
    let bad = Isosurface::new(IsoParams { max_gradient: -1.0, ..iso(x_fn(), unit_box(), 0.0, false).p });
    assert!(matches!(bad, Err(ShapeParamError::NotPositive { .. })));
}

#[test]
fn random_rays_pass_the_solid_checks() {
    let s = iso(sphere_fn(0.0), unit_box(), 0.5, false);
    let mut rng = Rng::new(41);
    let hits = check_solid(&s, &mut rng, 2000, 1e-3, &|p| (p.length() - 0.5).abs() < 1e-3);
    assert!(hits > 500, "only {hits} crossings");
    // A sphere reaching out of its container is cut by the walls.
    let cut = iso(sphere_fn(0.0), Container::Box(Aabb::new(DVec3::splat(-0.4), DVec3::splat(0.4))), 0.5, false);
    let hits = check_solid(&cut, &mut rng, 2000, 1e-3, &|_| true);
    assert!(hits > 1000, "only {hits} crossings");
}
