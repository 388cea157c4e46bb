use glam::DVec3;

use super::Superellipsoid;
use crate::geometry::crossing::{Crossing, Param, ShapeParamError};
use crate::geometry::testkit::{Rng, Solid, all_crossings, check_solid};
use crate::geometry::{Aabb, Interval, Ray};

impl Solid for Superellipsoid {
    fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        Superellipsoid::crossings(self, ray, range, out);
    }
    /// The exact level set: POV-Ray's 1e-10 tolerance is tested on its own.
    fn inside(&self, p: DVec3) -> bool {
        self.norm(p) < 1.0
    }
    fn bounds(&self) -> Option<Aabb> {
        Superellipsoid::bounds(self)
    }
    fn surface_error(&self, p: DVec3) -> f64 {
        (self.norm(p) - 1.0).abs()
    }
}

fn se(e: f64, n: f64) -> Superellipsoid {
    Superellipsoid::new(e, n).unwrap()
}

#[test]
fn e_and_n_of_one_is_the_unit_sphere() {
    let s = se(1.0, 1.0);
    let mut rng = Rng::new(3);
    for _ in 0..2000 {
        let ray = rng.ray_at_box(&s.bounds().unwrap());
        let hits: Vec<f64> = all_crossings(&s, &ray).iter().map(|c| c.t).collect();
        let (o, d) = (ray.origin, ray.dir);
        let (a, b, c) = (d.length_squared(), o.dot(d), o.length_squared() - 1.0);
        let disc = b * b - a * c;
        if disc > 1e-9 {
            let expected = [(-b - disc.sqrt()) / a, (-b + disc.sqrt()) / a];
            assert_eq!(hits.len(), 2, "{ray:?}");
            for (h, e) in hits.iter().zip(expected) {
                assert!((h - e).abs() < 1e-12 * e.abs().max(1.0), "{hits:?} {expected:?}");
            }
            let n = all_crossings(&s, &ray)[0].normal.normalize();
            assert!((n - ray.at(hits[0]).normalize()).length() < 1e-9);
        } else if disc < -1e-9 {
            assert!(hits.is_empty());
        }
    }
}

#[test]
fn the_formula_and_axes_are_the_manuals() {
    // <1, n> is a cylinder along z with rounded ends: x^2 + y^2 = 1 in the middle.
    let cyl = se(1.0, 0.1);
    assert!((cyl.norm(DVec3::new(0.6, 0.8, 0.3)) - 1.0).abs() < 1e-9);
    assert!(cyl.norm(DVec3::new(0.0, 0.0, 0.95)) < 1.0 && cyl.norm(DVec3::new(0.72, 0.72, 0.0)) > 1.0);
    // (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1 at a sample point.
    let s = se(0.5, 0.25);
    let p = DVec3::new(0.3, -0.2, 0.5);
    let f = (p.x.abs().powf(4.0) + p.y.abs().powf(4.0)).powf(2.0) + p.z.abs().powf(8.0);
    assert!((s.norm(p) - f.powf(0.125)).abs() < 1e-15);
}

#[test]
fn inside_has_pov_rays_tolerance_on_the_norm() {
    // Measured: for <1,1> 1 + 6e-11 is in and 1 + 2e-10 out along x; for <0.5,0.5>
    // 1 + 4e-11 in and 1 + 1e-10 out along z; for <2,2> 1 + 2e-11 in, 1 + 1e-10 out.
    assert!(se(1.0, 1.0).inside(DVec3::X * (1.0 + 6e-11)) && !se(1.0, 1.0).inside(DVec3::X * (1.0 + 2e-10)));
    assert!(se(0.5, 0.5).inside(DVec3::Z * (1.0 + 4e-11)) && !se(0.5, 0.5).inside(DVec3::Z * (1.0 + 1e-10)));
    assert!(se(2.0, 2.0).inside(DVec3::Z * (1.0 + 2e-11)) && !se(2.0, 2.0).inside(DVec3::Z * (1.0 + 1e-10)));
    assert!(!se(0.5, 0.25).inside(DVec3::new(0.9, 0.9, 0.0)));
}

#[test]
fn convex_superellipsoids_pass_the_solid_checks() {
    let mut rng = Rng::new(51);
    let mut hits = 0;
    for _ in 0..40 {
        let s = se(rng.range(0.05, 2.0), rng.range(0.05, 2.0));
        hits += check_solid(&s, &mut rng, 200, 1e-9, &|_| false);
    }
    for (e, n) in [(2.0, 2.0), (1e-3, 1e-3), (2.0, 0.01), (0.01, 2.0)] {
        hits += check_solid(&se(e, n), &mut rng, 400, 1e-9, &|_| false);
    }
    assert!(hits > 10_000, "only {hits} crossings");
}

#[test]
fn pinched_superellipsoids_pass_the_solid_checks() {
    let mut rng = Rng::new(52);
    let mut hits = 0;
    // Beyond 2 the shape is a star with cusps along the axes and planes; no normal
    // can be judged right at them.
    let cusp = |p: DVec3| p.abs().min_element() < 1e-4;
    for _ in 0..30 {
        let s = se(rng.range(0.2, 5.0), rng.range(2.05, 5.0));
        hits += check_solid(&s, &mut rng, 150, 1e-9, &cusp);
        let s = se(rng.range(2.05, 5.0), rng.range(0.2, 5.0));
        hits += check_solid(&s, &mut rng, 150, 1e-9, &cusp);
    }
    assert!(hits > 5_000, "only {hits} crossings");
}

#[test]
fn parameters_are_checked() {
    assert_eq!(
        Superellipsoid::new(0.0, 1.0),
        Err(ShapeParamError::NotPositive { param: Param::Named("e"), value: 0.0 })
    );
    assert!(matches!(Superellipsoid::new(1.0, -1.0), Err(ShapeParamError::NotPositive { .. })));
    assert_eq!(Superellipsoid::new(1.0, f64::NAN), Err(ShapeParamError::NotFinite { param: Param::Named("n") }));
}
