use glam::{DVec3, DVec4};

use super::{Algebra, Cx, Julia, JuliaFn, JuliaParams, apply, join, slope, split};
use crate::geometry::crossing::ShapeParamError;
use crate::geometry::testkit::{Rng, Solid, all_crossings, check_solid};
use crate::geometry::{Aabb, Crossing, Interval, Ray};

/// A julia fractal whose set is a ball: with `c = 0` the orbit of `h` is `h^(2^k)`.
/// Quaternions escape beyond radius `1 + |c| = 1`, so their set is the unit ball for
/// any `max_iteration`; hypercomplex numbers escape beyond radius 4 (`|h|^2 > 16`),
/// tested for `max_iteration - 1` steps, so theirs is `|h| <= 16^(1 / 2^(k + 1))` with
/// `k` those steps.
struct Ball(Julia, f64);

impl Solid for Ball {
    fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        self.0.crossings(ray, range, out);
    }
    fn inside(&self, p: DVec3) -> bool {
        self.0.inside(p)
    }
    fn bounds(&self) -> Option<Aabb> {
        self.0.bounds()
    }
    fn surface_error(&self, p: DVec3) -> f64 {
        (p.length() - self.1).abs()
    }
}

fn julia(c: DVec4, algebra: Algebra, function: JuliaFn, max_iteration: u32) -> Julia {
    Julia::new(JuliaParams { c, algebra, function, max_iteration, ..JuliaParams::default() }).unwrap()
}

fn ball(algebra: Algebra) -> Ball {
    let m = 4;
    let radius = match algebra {
        Algebra::Quaternion => 1.0,
        Algebra::Hypercomplex => 16f64.powf(1.0 / f64::from(1 << m)),
    };
    Ball(julia(DVec4::ZERO, algebra, JuliaFn::Sqr, m), radius)
}

#[test]
fn with_c_zero_the_quaternion_set_is_a_ball() {
    let b = ball(Algebra::Quaternion);
    let r = b.1;
    let ray = Ray::new(DVec3::new(-3.0, 0.0, 0.0), DVec3::new(2.0, 0.0, 0.0));
    let hits = all_crossings(&b, &ray);
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert!((hits[0].t - (3.0 - r) / 2.0).abs() < 1e-12 && (hits[1].t - (3.0 + r) / 2.0).abs() < 1e-12, "{hits:?}");
    assert!((hits[0].normal.normalize() - DVec3::NEG_X).length() < 1e-9);
    assert!((hits[1].normal.normalize() - DVec3::X).length() < 1e-9);
    let found = check_solid(&b, &mut Rng::new(5), 300, 1e-9, &|_| false);
    assert!(found > 100, "{found}");
}

#[test]
fn with_c_zero_the_hypercomplex_set_meets_the_z_plane_in_a_disc() {
    // In the plane z = 0 the two complex halves have equal size, so the norm is
    // multiplicative there and the formula holds (with one step fewer).
    let b = ball(Algebra::Hypercomplex);
    let ray = Ray::new(DVec3::new(0.3, -3.0, 0.0), DVec3::Y);
    let hits = all_crossings(&b, &ray);
    assert_eq!(hits.len(), 2, "{hits:?}");
    let y = (b.1 * b.1 - 0.09).sqrt();
    assert!((hits[0].t - (3.0 - y)).abs() < 1e-12 && (hits[1].t - (3.0 + y)).abs() < 1e-12, "{hits:?}");
    let n = hits[0].normal.normalize();
    assert!((n - DVec3::new(0.3, -y, 0.0).normalize()).length() < 1e-9, "{n:?}");
}

#[test]
fn crossings_bracket_the_escape_boundary() {
    // Just before each crossing the orbit is on one side of escaping, just after on the
    // other, and the normal says which.
    for (algebra, function) in [
        (Algebra::Quaternion, JuliaFn::Sqr),
        (Algebra::Quaternion, JuliaFn::Cube),
        (Algebra::Hypercomplex, JuliaFn::Sqr),
    ] {
        let j = julia(DVec4::new(-0.083, 0.0, -0.83, -0.025), algebra, function, 8);
        let mut rng = Rng::new(9);
        let mut found = 0;
        for _ in 0..200 {
            let ray = rng.ray_at_box(&j.bounds().unwrap());
            let eps = 1e-9 / ray.dir.length();
            for c in all_crossings(&Ball(j.clone(), 0.0), &ray) {
                let entering = c.normal.dot(ray.dir) < 0.0;
                assert!(!j.inside(ray.at(c.t)), "a crossing is put on the outside");
                let beyond = if entering { c.t + eps } else { c.t - eps };
                assert!(j.inside(ray.at(beyond)), "{algebra:?} {function:?}: no inside next to {c:?}");
                assert!(c.normal.length() > 0.0 && c.normal.is_finite(), "{c:?}");
                found += 1;
            }
        }
        assert!(found > 30, "{algebra:?} {function:?}: {found}");
    }
}

#[test]
fn the_normal_is_the_gradient_of_the_last_norm() {
    // Few steps keep |h|^2 smooth; compare with central differences over
    // `max_iteration` steps, one more than the inside test takes.
    for (algebra, function) in [
        (Algebra::Quaternion, JuliaFn::Sqr),
        (Algebra::Quaternion, JuliaFn::Cube),
        (Algebra::Hypercomplex, JuliaFn::Exp),
    ] {
        let j = julia(DVec4::new(0.1, 0.2, -0.3, 0.1), algebra, function, 2);
        let norm = |p: DVec3| {
            let h = j.lift(p);
            match algebra {
                Algebra::Quaternion => {
                    let mut h = h;
                    for _ in 0..j.params.max_iteration {
                        let sq = super::qsqr(h);
                        h = if function == JuliaFn::Cube { super::qmul(h, sq) } else { sq } + j.params.c;
                    }
                    h.length_squared()
                }
                Algebra::Hypercomplex => {
                    let (mut a, mut b) = split(h);
                    let (ca, cb) = split(j.params.c);
                    for _ in 0..j.params.max_iteration {
                        a = apply(function, a) + ca;
                        b = apply(function, b) + cb;
                    }
                    0.5 * (a.norm2() + b.norm2())
                }
            }
        };
        let p = DVec3::new(0.3, -0.2, 0.4);
        let e = 1e-6;
        let g = DVec3::new(
            norm(p + e * DVec3::X) - norm(p - e * DVec3::X),
            norm(p + e * DVec3::Y) - norm(p - e * DVec3::Y),
            norm(p + e * DVec3::Z) - norm(p - e * DVec3::Z),
        ) / (2.0 * e);
        let n = j.normal(p);
        // Only the direction matters.
        assert!((n.normalize() - g.normalize()).length() < 1e-6, "{algebra:?} {function:?}: {n:?} vs {g:?}");
    }
}

#[test]
fn the_slice_lifts_points_onto_its_hyperplane() {
    let params = JuliaParams { slice: DVec4::new(0.0, 0.0, 1.0, 1.0), distance: 0.5, ..JuliaParams::default() };
    let j = Julia::new(params).unwrap();
    let h = j.lift(DVec3::new(0.2, 0.3, 0.4));
    // On the plane (z + w) / sqrt(2) = 0.5.
    assert!(((h.z + h.w) / 2f64.sqrt() - 0.5).abs() < 1e-15, "{h:?}");
    assert_eq!(h.truncate(), DVec3::new(0.2, 0.3, 0.4));
}

#[test]
fn hypercomplex_products_follow_the_table() {
    let mul = |p: DVec4, q: DVec4| {
        let (a, b) = split(p);
        let (c, d) = split(q);
        join(a * c, b * d)
    };
    let (one, i, j, k) = (DVec4::X, DVec4::Y, DVec4::Z, DVec4::W);
    assert_eq!(mul(i, j), k);
    assert_eq!(mul(j, i), k);
    assert_eq!(mul(j, k), -i);
    assert_eq!(mul(k, j), -i);
    assert_eq!(mul(k, i), -j);
    assert_eq!(mul(i, k), -j);
    assert_eq!(mul(i, i), -one);
    assert_eq!(mul(j, j), -one);
    assert_eq!(mul(k, k), one);
    assert_eq!(mul(mul(i, j), k), one);
    let h = DVec4::new(0.3, -0.2, 0.7, 0.1);
    let (a, b) = split(h);
    assert!((join(a, b) - h).length() < 1e-15);
    // The norm is half the sum of the halves' norms.
    assert!((0.5 * (a.norm2() + b.norm2()) - h.length_squared()).abs() < 1e-15);
}

#[test]
fn each_function_has_its_slope() {
    let all = [
        JuliaFn::Sqr,
        JuliaFn::Cube,
        JuliaFn::Exp,
        JuliaFn::Reciprocal,
        JuliaFn::Sin,
        JuliaFn::Asin,
        JuliaFn::Sinh,
        JuliaFn::Asinh,
        JuliaFn::Cos,
        JuliaFn::Acos,
        JuliaFn::Cosh,
        JuliaFn::Acosh,
        JuliaFn::Tan,
        JuliaFn::Atan,
        JuliaFn::Tanh,
        JuliaFn::Atanh,
        JuliaFn::Ln,
        JuliaFn::Pwr(2.5, 0.5),
    ];
    let z = Cx::new(0.4, 0.3);
    let e = 1e-6;
    for f in all {
        let fd = (apply(f, z + Cx::new(e, 0.0)) - apply(f, z - Cx::new(e, 0.0))) * Cx::new(0.5 / e, 0.0);
        let s = slope(f, z);
        assert!((fd - s).norm2().sqrt() < 1e-6 * (1.0 + s.norm2().sqrt()), "{f:?}: {fd:?} vs {s:?}");
    }
    // The inverse functions undo theirs near the origin.
    for (f, inv) in [(JuliaFn::Sin, JuliaFn::Asin), (JuliaFn::Cos, JuliaFn::Acos), (JuliaFn::Tan, JuliaFn::Atan)] {
        let back = apply(inv, apply(f, z));
        assert!((back - z).norm2().sqrt() < 1e-12, "{f:?}: {back:?}");
    }
    for (f, inv) in [
        (JuliaFn::Sinh, JuliaFn::Asinh),
        (JuliaFn::Cosh, JuliaFn::Acosh),
        (JuliaFn::Tanh, JuliaFn::Atanh),
        (JuliaFn::Exp, JuliaFn::Ln),
    ] {
        let back = apply(inv, apply(f, z));
        assert!((back - z).norm2().sqrt() < 1e-12, "{f:?}: {back:?}");
    }
    // pwr(2, 0) is the square.
    let p = apply(JuliaFn::Pwr(2.0, 0.0), z);
    assert!((p - z * z).norm2().sqrt() < 1e-15);
}

#[test]
fn parameters_are_checked() {
    let with = |f: &dyn Fn(&mut JuliaParams)| {
        let mut p = JuliaParams::default();
        f(&mut p);
        Julia::new(p)
    };
    assert_eq!(with(&|p| p.slice = DVec4::new(0.0, 0.0, 1.0, 0.0)).unwrap_err(), ShapeParamError::SliceWithoutW);
    assert!(matches!(with(&|p| p.slice = DVec4::ZERO), Err(ShapeParamError::ZeroVector { .. })));
    assert_eq!(with(&|p| p.function = JuliaFn::Exp).unwrap_err(), ShapeParamError::QuaternionFunction);
    assert!(matches!(with(&|p| p.max_iteration = 0), Err(ShapeParamError::NotPositive { .. })));
    assert!(matches!(with(&|p| p.c.x = f64::NAN), Err(ShapeParamError::NotFinite { .. })));
    // Precision below 1 is taken as 1.
    assert_eq!(with(&|p| p.precision = 0.25).unwrap().params.precision, 1.0);
    let ok = with(&|p| {
        p.algebra = Algebra::Hypercomplex;
        p.function = JuliaFn::Exp;
    });
    assert!(ok.is_ok());
}

#[test]
fn quaternion_hits_lie_where_the_orbit_leaves_one_plus_c() {
    // A ray along +z through (-0.8925, -0.0075): POV-Ray 3.7 puts its hit at
    // z = -0.83494 (read from a coordinate-encoding pigment, to 1e-4) and its normal
    // along (0.967, 0.001, -0.255) (from six parallel lights, to about a degree).
    let c = DVec4::new(-0.083, 0.0, -0.83, -0.025);
    let j = julia(c, Algebra::Quaternion, JuliaFn::Sqr, 8);
    let radius = 1.0 + c.length();
    assert!((j.bounds().unwrap().max - DVec3::splat(radius)).length() < 1e-15);
    let ray = Ray::new(DVec3::new(-0.8925, -0.0075, -5.0), DVec3::Z);
    let mut hits = Vec::new();
    j.crossings(&ray, Interval::new(0.0, f64::INFINITY), &mut hits);
    let p = ray.at(hits[0].t);
    assert!((p.z - -0.83494).abs() < 2e-4, "{p:?}");
    // There the orbit's seventh value sits on the escape sphere.
    let mut h = j.lift(p);
    for _ in 0..7 {
        h = super::qsqr(h) + c;
    }
    assert!((h.length() - radius).abs() < 1e-9, "{h:?}");
    let n = hits[0].normal.normalize();
    assert!(n.dot(DVec3::new(0.967, 0.001, -0.255).normalize()) > 0.9995, "{n:?}");
}

#[test]
fn hypercomplex_hits_lie_where_the_orbit_leaves_radius_four() {
    // As above, for the hypercomplex fractal: POV-Ray 3.7 hits at z = -0.86833 with its
    // normal along (0.666, 0.515, -0.540).
    let c = DVec4::new(-0.083, 0.0, -0.83, -0.025);
    let j = julia(c, Algebra::Hypercomplex, JuliaFn::Sqr, 8);
    let ray = Ray::new(DVec3::new(-0.8925, -0.0075, -5.0), DVec3::Z);
    let mut hits = Vec::new();
    j.crossings(&ray, Interval::new(0.0, f64::INFINITY), &mut hits);
    let p = ray.at(hits[0].t);
    assert!((p.z - -0.86833).abs() < 2e-4, "{p:?}");
    // There the orbit's seventh value sits on the sphere of radius 4.
    let (mut a, mut b) = split(j.lift(p));
    let (ca, cb) = split(c);
    for _ in 0..7 {
        a = apply(JuliaFn::Sqr, a) + ca;
        b = apply(JuliaFn::Sqr, b) + cb;
    }
    assert!((0.5 * (a.norm2() + b.norm2()) - 16.0).abs() < 1e-9, "{a:?} {b:?}");
    let n = hits[0].normal.normalize();
    assert!(n.dot(DVec3::new(0.666, 0.515, -0.540).normalize()) > 0.9995, "{n:?}");
}

#[test]
fn the_quaternion_escape_radius_is_capped_at_two() {
    // As in POV-Ray: 1 + |c| up to 2, then 2, for the bounds as for the escape test.
    let big = julia(DVec4::new(-1.1, 0.25, 0.1, 0.0), Algebra::Quaternion, JuliaFn::Sqr, 6);
    assert_eq!(big.bounds().unwrap().max, DVec3::splat(2.0));
    assert!(!big.inside(DVec3::new(2.0001, 0.0, 0.0)));
    let small = julia(DVec4::new(0.3, 0.0, 0.0, 0.0), Algebra::Quaternion, JuliaFn::Sqr, 6);
    assert!((small.bounds().unwrap().max.x - 1.3).abs() < 1e-15);
}
