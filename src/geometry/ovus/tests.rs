use glam::DVec3;

use super::{Lemon, Ovus};
use crate::geometry::crossing::{Crossing, Param, ShapeParamError};
use crate::geometry::testkit::{Rng, Solid, all_crossings, check_solid};
use crate::geometry::{Aabb, Interval, Ray};

impl Solid for Ovus {
    fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        Ovus::crossings(self, ray, range, out);
    }
    fn inside(&self, p: DVec3) -> bool {
        Ovus::inside(self, p)
    }
    fn bounds(&self) -> Option<Aabb> {
        Ovus::bounds(self)
    }
    /// The distance to the part of the surface at p's height, over the size.
    fn surface_error(&self, p: DVec3) -> f64 {
        let size = self.bottom_radius + self.top_radius;
        let sphere = |c: DVec3, r: f64| ((p - c).length() - r).abs() / size;
        let top = DVec3::new(0.0, self.bottom_radius, 0.0);
        match self.lemon {
            None => sphere(top, self.top_radius),
            Some(l) if p.y < l.bottom_y => sphere(DVec3::ZERO, self.bottom_radius),
            Some(l) if p.y > l.top_y => sphere(top, self.top_radius),
            Some(l) => (((p.x.hypot(p.z) + l.offset).hypot(p.y - l.centre_y)) - l.radius).abs() / size,
        }
    }
}

fn ovus(rb: f64, rt: f64) -> Ovus {
    Ovus::new(rb, rt).unwrap()
}

#[test]
fn the_lemon_touches_both_spheres() {
    let mut rng = Rng::new(60);
    for _ in 0..1000 {
        let rb = rng.range(0.1, 3.0);
        let o = ovus(rb, rb * rng.range(0.0, 1.99));
        let Lemon { radius, offset, centre_y, bottom_y, top_y } = o.lemon.unwrap();
        assert!((radius - 2.0 * rb.max(o.top_radius)).abs() < 1e-15 * radius);
        // Internal tangency: centre distances are c - Rb and c - Rt.
        assert!((offset.hypot(centre_y) - (radius - rb)).abs() < 1e-12 * radius);
        assert!((offset.hypot(centre_y - rb) - (radius - o.top_radius)).abs() < 1e-12 * radius);
        assert!(bottom_y <= top_y + 1e-12 && bottom_y >= -rb - 1e-12 && top_y <= rb + o.top_radius + 1e-12);
        // At the joints the band meets the spheres: the same radius at the same height.
        let band_rho = |y: f64| (radius * radius - (y - centre_y).powi(2)).max(0.0).sqrt() - offset;
        assert!((band_rho(bottom_y) - (rb * rb - bottom_y * bottom_y).max(0.0).sqrt()).abs() < 1e-9 * rb);
        let top_rho = (o.top_radius.powi(2) - (top_y - rb).powi(2)).max(0.0).sqrt();
        assert!((band_rho(top_y) - top_rho).abs() < 1e-9 * rb);
    }
}

#[test]
fn pov_rays_inside_is_strict() {
    // Measured with inside() on ovus { 1, 0.5 }.
    let o = ovus(1.0, 0.5);
    assert!(o.inside(DVec3::ZERO));
    assert!(!o.inside(DVec3::new(0.0, -1.0, 0.0)) && o.inside(DVec3::new(0.0, -1.0 + 1e-9, 0.0)));
    assert!(!o.inside(DVec3::new(0.0, 1.5, 0.0)) && o.inside(DVec3::new(0.0, 1.5 - 1e-9, 0.0)));
    assert!(!o.inside(DVec3::X) && o.inside(DVec3::X * (1.0 - 1e-9)));
}

#[test]
fn a_vertical_ray_meets_the_poles() {
    let o = ovus(1.0, 0.5);
    let hits = all_crossings(&o, &Ray::new(DVec3::new(0.0, -5.0, 0.0), DVec3::Y * 2.0));
    let ts: Vec<f64> = hits.iter().map(|c| c.t).collect();
    assert_eq!(ts.len(), 2, "{ts:?}");
    assert!((ts[0] - 2.0).abs() < 1e-15 && (ts[1] - 3.25).abs() < 1e-15, "{ts:?}");
}

#[test]
fn a_top_sphere_twice_the_bottom_is_a_sphere() {
    let o = ovus(1.0, 2.5);
    assert!(o.is_sphere());
    let hits = all_crossings(&o, &Ray::new(DVec3::new(0.0, 1.0, -5.0), DVec3::Z));
    assert_eq!(hits.iter().map(|c| c.t).collect::<Vec<_>>(), vec![2.5, 7.5]);
    assert_eq!(o.bounds(), Some(Aabb::new(DVec3::new(-2.5, -1.5, -2.5), DVec3::new(2.5, 3.5, 2.5))));
    // No top sphere: the band shrinks to nothing and the bottom sphere is all there is.
    let ball = ovus(1.0, 0.0);
    let hits = all_crossings(&ball, &Ray::new(DVec3::new(0.3, 0.2, -5.0), DVec3::Z));
    let expected = (1.0f64 - 0.09 - 0.04).sqrt();
    assert!(hits.len() == 2 && (hits[0].t - (5.0 - expected)).abs() < 1e-12, "{hits:?}");
}

#[test]
fn random_ovuses_pass_the_solid_checks() {
    let mut rng = Rng::new(61);
    let mut hits = 0;
    for _ in 0..50 {
        let rb = rng.range(0.2, 2.0);
        let o = ovus(rb, rb * rng.range(0.0, 2.5));
        hits += check_solid(&o, &mut rng, 200, 1e-9, &|_| false);
    }
    for (rb, rt) in [(1.0, 0.5), (1.0, 1.0), (1.0, 1.999), (1.0, 1e-6), (1.0, 0.0), (0.0, 1.0)] {
        hits += check_solid(&ovus(rb, rt), &mut rng, 500, 1e-9, &|_| false);
    }
    assert!(hits > 10_000, "only {hits} crossings");
}

#[test]
fn rays_through_the_joints_keep_their_parity() {
    // Rays aimed exactly at points of the joint circles, from all around.
    let o = ovus(1.0, 0.6);
    let l = o.lemon.unwrap();
    let mut rng = Rng::new(62);
    for y in [l.bottom_y, l.top_y] {
        let rho = (l.radius * l.radius - (y - l.centre_y).powi(2)).sqrt() - l.offset;
        for _ in 0..2000 {
            let angle = rng.range(0.0, std::f64::consts::TAU);
            let target = DVec3::new(rho * angle.cos(), y, rho * angle.sin());
            let origin = rng.direction() * 6.0;
            let ray = Ray::new(origin, target - origin);
            crate::geometry::testkit::check_parity(&o, &ray, 1e-9);
            crate::geometry::testkit::check_on_surface(&o, &ray, 1e-9);
        }
    }
}

#[test]
fn parameters_are_checked() {
    assert_eq!(
        Ovus::new(-1.0, 1.0),
        Err(ShapeParamError::Negative { param: Param::Named("bottom radius"), value: -1.0 })
    );
    assert!(matches!(Ovus::new(1.0, -0.5), Err(ShapeParamError::Negative { .. })));
    assert_eq!(Ovus::new(f64::NAN, 1.0), Err(ShapeParamError::NotFinite { param: Param::Named("bottom radius") }));
    let empty = ovus(0.0, 0.0);
    assert!(all_crossings(&empty, &Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z)).is_empty());
}
