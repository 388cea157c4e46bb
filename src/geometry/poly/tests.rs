use glam::DVec3;

use super::Poly;
use crate::geometry::crossing::{Crossing, Param, ShapeParamError};
use crate::geometry::testkit::{Rng, Solid, all_crossings, check_solid};
use crate::geometry::torus::Torus;
use crate::geometry::{Aabb, Interval, Ray};

impl Solid for Poly {
    fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        Poly::crossings(self, ray, range, out);
    }
    /// The exact sign: POV-Ray's 1e-4 tolerance (tested on its own) would make a shell
    /// outside the surface count as inside and hide what these checks look for.
    fn inside(&self, p: DVec3) -> bool {
        self.value(p) < 0.0
    }
    fn bounds(&self) -> Option<Aabb> {
        Poly::bounds(self)
    }
    /// The value over the size of its terms.
    fn surface_error(&self, p: DVec3) -> f64 {
        let a = p.abs();
        let terms: f64 = Poly::terms(self.order)
            .zip(&self.coeffs)
            .map(|((i, j, k), c)| c.abs() * a.x.powi(i as i32) * a.y.powi(j as i32) * a.z.powi(k as i32))
            .sum();
        self.value(p).abs() / terms.max(1e-300)
    }
    fn test_box(&self) -> Aabb {
        Aabb::new(DVec3::splat(-1.5), DVec3::splat(1.5))
    }
}

/// The coefficients for the given (x, y, z powers, value) terms, like `polynomial {}`.
fn from_terms(order: usize, terms: &[((usize, usize, usize), f64)]) -> Vec<f64> {
    Poly::terms(order).map(|t| terms.iter().find(|(p, _)| *p == t).map_or(0.0, |(_, c)| *c)).collect()
}

#[test]
fn the_term_order_is_the_manuals() {
    let two: Vec<_> = Poly::terms(2).collect();
    assert_eq!(
        two,
        [(2, 0, 0), (1, 1, 0), (1, 0, 1), (1, 0, 0), (0, 2, 0), (0, 1, 1), (0, 1, 0), (0, 0, 2), (0, 0, 1), (0, 0, 0)]
    );
    // A few entries of the manual's table for higher orders (A numbered from 1).
    let nth = |order: usize, a: usize| Poly::terms(order).nth(a - 1).unwrap();
    assert_eq!(nth(3, 11), (0, 3, 0));
    assert_eq!(nth(4, 21), (0, 4, 0));
    assert_eq!(nth(5, 21), (1, 4, 0));
    assert_eq!(nth(7, 41), (2, 3, 0));
    assert_eq!(nth(7, 81), (1, 0, 3));
    assert_eq!(nth(6, 84), (0, 0, 0));
    assert_eq!(nth(7, 120), (0, 0, 0));
    for order in 2..=7 {
        assert_eq!(Poly::terms(order).count(), Poly::term_count(order));
    }
    assert_eq!([Poly::term_count(3), Poly::term_count(4), Poly::term_count(7)], [20, 35, 120]);
}

#[test]
fn the_manuals_torus_polynomial_is_a_torus() {
    // "Torus having major radius sqrt(40), minor radius sqrt(12)" from the manual's
    // `polynomial` example.
    let c = from_terms(
        4,
        &[
            ((4, 0, 0), 1.0),
            ((2, 2, 0), 2.0),
            ((2, 0, 2), 2.0),
            ((2, 0, 0), -104.0),
            ((0, 4, 0), 1.0),
            ((0, 2, 2), 2.0),
            ((0, 2, 0), 56.0),
            ((0, 0, 4), 1.0),
            ((0, 0, 2), -104.0),
            ((0, 0, 0), 784.0),
        ],
    );
    let poly = Poly::quartic(&c, true).unwrap();
    let torus = Torus::new(40f64.sqrt(), 12f64.sqrt(), false).unwrap();
    let mut rng = Rng::new(2);
    for _ in 0..2000 {
        let ray = rng.ray_at_box(&torus.bounds().unwrap());
        let a: Vec<f64> = all_crossings(&poly, &ray).iter().map(|c| c.t).collect();
        let mut b = Vec::new();
        torus.crossings(&ray, Interval::new(f64::NEG_INFINITY, f64::INFINITY), &mut b);
        assert_eq!(a.len(), b.len(), "{ray:?}");
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y.t).abs() < 1e-9 * y.t.abs().max(1.0), "{a:?} vs {b:?}");
        }
    }
}

#[test]
fn value_gradient_and_expansion_agree() {
    let mut rng = Rng::new(17);
    for order in 2..=7 {
        let c: Vec<f64> = (0..Poly::term_count(order)).map(|_| rng.range(-1.0, 1.0)).collect();
        let poly = Poly::new(order, &c, false).unwrap();
        for _ in 0..20 {
            let (o, d) = (rng.direction() * 0.7, rng.direction() * rng.range(0.5, 2.0));
            let along = poly.along(o, d);
            for t in [-1.0, -0.3, 0.0, 0.4, 1.1] {
                let direct = poly.value(o + t * d);
                let expanded: f64 = along.iter().rev().fold(0.0, |acc, c| acc * t + c);
                assert!((direct - expanded).abs() < 1e-12 * (1.0 + direct.abs()), "order {order}");
            }
            let p = o;
            let h = 1e-6;
            let numeric = DVec3::new(
                poly.value(p + DVec3::X * h) - poly.value(p - DVec3::X * h),
                poly.value(p + DVec3::Y * h) - poly.value(p - DVec3::Y * h),
                poly.value(p + DVec3::Z * h) - poly.value(p - DVec3::Z * h),
            ) / (2.0 * h);
            assert!((numeric - poly.gradient(p)).length() < 1e-6 * (1.0 + numeric.length()), "order {order}");
        }
    }
}

#[test]
fn random_polys_of_every_order_pass_the_solid_checks() {
    let mut rng = Rng::new(43);
    let mut hits = 0;
    for order in 2..=7 {
        for _ in 0..12 {
            // Random coefficients of size one, on a surface that crosses the test box.
            let mut c: Vec<f64> = (0..Poly::term_count(order)).map(|_| rng.range(-1.0, 1.0)).collect();
            let last = c.len() - 1;
            c[last] = -0.5;
            let poly = Poly::new(order, &c, false).unwrap();
            hits += check_solid(&poly, &mut rng, 150, 1e-9, &|_| false);
        }
    }
    assert!(hits > 5_000, "only {hits} crossings");
}

#[test]
fn inside_uses_pov_rays_tolerance() {
    // poly { 2, <1,0,0,0,1,0,0,1,0,-1> } is the unit sphere; POV-Ray counts points with
    // value below 1e-4 as inside (measured: 9e-5 in, 1.1e-4 out).
    let sphere = Poly::new(2, &[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, -1.0], false).unwrap();
    assert!(sphere.inside(DVec3::X * (1.0f64 + 9e-5).sqrt()));
    assert!(!sphere.inside(DVec3::X * (1.0f64 + 1.1e-4).sqrt()));
    let hits = all_crossings(&sphere, &Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z));
    assert_eq!(hits.iter().map(|c| c.t).collect::<Vec<_>>(), vec![2.0, 4.0]);
}

#[test]
fn a_cubic_ray_parallel_to_an_asymptote_drops_a_degree() {
    // x^3 - y = 0 is a cylinder over a cubic curve; a ray along y meets it once.
    let c = from_terms(3, &[((3, 0, 0), 1.0), ((0, 1, 0), -1.0)]);
    let cubic = Poly::cubic(&c, false).unwrap();
    let hits = all_crossings(&cubic, &Ray::new(DVec3::new(0.5, -3.0, 0.0), DVec3::Y));
    assert_eq!(hits.len(), 1);
    assert!((hits[0].t - 3.125).abs() < 1e-14);
}

#[test]
fn parameters_are_checked() {
    assert_eq!(Poly::new(8, &[0.0; 165], false), Err(ShapeParamError::PolyOrder { order: 8, max: 7 }));
    assert_eq!(Poly::new(1, &[0.0; 4], false), Err(ShapeParamError::PolyOrder { order: 1, max: 7 }));
    assert_eq!(
        Poly::cubic(&[1.0; 19], false),
        Err(ShapeParamError::CoefficientCount { order: 3, expected: 20, found: 19 })
    );
    let mut c = vec![0.0; 35];
    c[7] = f64::NAN;
    assert_eq!(Poly::quartic(&c, false), Err(ShapeParamError::NotFinite { param: Param::Coefficient(7) }));
    assert_eq!(
        ShapeParamError::CoefficientCount { order: 3, expected: 20, found: 19 }.to_string(),
        "a poly of order 3 has 20 coefficients, but 19 were given"
    );
    let zero = Poly::new(5, &[0.0; 56], false).unwrap();
    assert!(all_crossings(&zero, &Ray::new(DVec3::ZERO, DVec3::X)).is_empty());
}
