//! Helpers shared by the geometry property tests: a seeded generator, ray makers and
//! the checks every solid must pass (hits on the surface, outward normals, crossings
//! that agree with the inside test).
#![cfg(test)]

use glam::DVec3;

use super::crossing::Crossing;
use super::{Aabb, Interval, Ray};

/// SplitMix64: tiny, seeded, and good enough to spread test cases.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// A uniformly distributed direction.
    pub fn direction(&mut self) -> DVec3 {
        loop {
            let v = DVec3::new(self.range(-1.0, 1.0), self.range(-1.0, 1.0), self.range(-1.0, 1.0));
            let l = v.length_squared();
            if l > 1e-6 && l <= 1.0 {
                return v / l.sqrt();
            }
        }
    }

    /// A point uniformly in the box.
    pub fn in_box(&mut self, b: &Aabb) -> DVec3 {
        DVec3::new(self.range(b.min.x, b.max.x), self.range(b.min.y, b.max.y), self.range(b.min.z, b.max.z))
    }

    /// A ray from well outside `b` towards a random point of it, with a direction of
    /// random length (object-space rays are not unit).
    pub fn ray_at_box(&mut self, b: &Aabb) -> Ray {
        let size = (b.max - b.min).length().max(1e-3);
        let target = self.in_box(b);
        let origin = b.centre() + self.direction() * 2.0 * size;
        let dir = (target - origin).normalize() * self.range(0.3, 3.0);
        Ray::new(origin, dir)
    }
}

/// Everything the shared checks need from a solid primitive.
pub trait Solid {
    fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>);
    fn inside(&self, p: DVec3) -> bool;
    fn bounds(&self) -> Option<Aabb>;
    /// How far `p` is from the surface, as a multiple of the shape's size (0 on it,
    /// within rounding); only its magnitude near the surface matters.
    fn surface_error(&self, p: DVec3) -> f64;
    /// The shape's size, for steps along normals.
    fn scale(&self) -> f64 {
        self.test_box().max.distance(self.test_box().min)
    }
    /// Where the random rays aim: the bounding box, unless the shape has none.
    fn test_box(&self) -> Aabb {
        self.bounds().expect("an unbounded solid must say where to test")
    }
    /// Points nearer the surface than this (by `surface_error`) are not judged for
    /// parity: rounding, or a tolerance in the inside test, decides them.
    fn margin(&self) -> f64 {
        1e-9
    }
}

/// Every crossing within the range, sorted, for the whole line.
pub fn all_crossings(shape: &dyn Solid, ray: &Ray) -> Vec<Crossing> {
    let mut out = Vec::new();
    shape.crossings(ray, Interval::new(f64::NEG_INFINITY, f64::INFINITY), &mut out);
    out
}

/// Crossings come sorted, inside the range, appended after what was there.
pub fn check_contract(shape: &dyn Solid, ray: &Ray, range: Interval) {
    let sentinel = Crossing { t: f64::NAN, normal: DVec3::ZERO };
    let mut out = vec![sentinel];
    shape.crossings(ray, range, &mut out);
    assert!(out[0].t.is_nan(), "a shape must only append");
    for w in out[1..].windows(2) {
        assert!(w[0].t <= w[1].t, "crossings out of order: {:?}", out);
    }
    for c in &out[1..] {
        assert!(range.surrounds(c.t), "crossing {} outside {:?}", c.t, range);
        assert!(c.normal.is_finite() && c.normal != DVec3::ZERO, "bad normal {:?}", c.normal);
    }
}

/// Each crossing lies on the surface to `tol` of the shape's size.
pub fn check_on_surface(shape: &dyn Solid, ray: &Ray, tol: f64) {
    for c in all_crossings(shape, ray) {
        let p = ray.at(c.t);
        let err = shape.surface_error(p);
        assert!(err <= tol, "hit {p:?} at t = {} is {err:e} off the surface (ray {ray:?})", c.t);
    }
}

/// A step along the normal leaves the solid; a step against it enters. Crossings closer
/// than the step to another crossing or to an edge can't be judged, so `skip` decides.
pub fn check_normals(shape: &dyn Solid, ray: &Ray, skip: &dyn Fn(DVec3) -> bool) -> usize {
    let h = 1e-7 * shape.scale();
    let hits = all_crossings(shape, ray);
    let mut judged = 0;
    for (i, c) in hits.iter().enumerate() {
        let gap = neighbour_gap(&hits, i) * ray.dir.length();
        let p = ray.at(c.t);
        if gap < 100.0 * h || skip(p) {
            continue;
        }
        let n = c.normal.normalize();
        assert!(!shape.inside(p + h * n), "outside of the normal at {p:?} is inside (n = {n:?})");
        assert!(shape.inside(p - h * n), "inside of the normal at {p:?} is outside (n = {n:?})");
        judged += 1;
    }
    judged
}

fn neighbour_gap(hits: &[Crossing], i: usize) -> f64 {
    let before = if i > 0 { hits[i].t - hits[i - 1].t } else { f64::INFINITY };
    let after = hits.get(i + 1).map_or(f64::INFINITY, |n| n.t - hits[i].t);
    before.min(after)
}

/// Between crossings, and before the first and after the last, a point is inside
/// exactly when it is on the other side of an odd number of crossings from the start
/// of the line (which is outside a bounded shape). Points within `margin` of the
/// surface (by `surface_error`) are not judged.
pub fn check_parity(shape: &dyn Solid, ray: &Ray, margin: f64) -> usize {
    let hits = all_crossings(shape, ray);
    let ts: Vec<f64> = hits.iter().map(|c| c.t).collect();
    let first = ts.first().map_or(0.0, |t| t - 1.0);
    let mut samples = vec![first, ts.last().map_or(0.0, |t| t + 1.0)];
    samples.extend(ts.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    let start_inside = if shape.bounds().is_some() { false } else { shape.inside(ray.at(first)) };
    let mut judged = 0;
    for t in samples {
        let p = ray.at(t);
        if shape.surface_error(p) < margin {
            continue;
        }
        let before = ts.iter().filter(|&&c| c < t).count();
        let expected = start_inside != (before % 2 == 1);
        assert_eq!(shape.inside(p), expected, "parity at t = {t} ({p:?}), crossings {ts:?}, ray {ray:?}");
        judged += 1;
    }
    judged
}

/// From a point inside, a ray (in either direction) crosses out an odd number of times.
pub fn check_from_inside(shape: &dyn Solid, origin: DVec3, dir: DVec3) {
    let ray = Ray::new(origin, dir);
    let mut out = Vec::new();
    shape.crossings(&ray, Interval::new(0.0, f64::INFINITY), &mut out);
    assert!(out.len() % 2 == 1, "{} crossings from inside point {origin:?} along {dir:?}", out.len());
}

/// Runs the shared checks on `n` random rays at the bounding box, from inside points,
/// and grazing the surface; returns how many crossings were found, to show the rays
/// actually hit something.
pub fn check_solid(shape: &dyn Solid, rng: &mut Rng, n: usize, tol: f64, skip: &dyn Fn(DVec3) -> bool) -> usize {
    let b = shape.test_box();
    let margin = shape.margin();
    let mut hits = 0;
    for _ in 0..n {
        let ray = rng.ray_at_box(&b);
        check_contract(shape, &ray, Interval::RAY);
        check_on_surface(shape, &ray, tol);
        check_normals(shape, &ray, skip);
        check_parity(shape, &ray, margin);
        let found = all_crossings(shape, &ray);
        hits += found.len();
        if let Some(c) = found.first() {
            check_grazing(shape, rng, ray.at(c.t), c.normal, tol, margin);
        }
        // From inside an unbounded solid a ray may never leave.
        let p = rng.in_box(&b);
        if shape.bounds().is_some() && shape.inside(p) && shape.surface_error(p) > margin {
            check_from_inside(shape, p, rng.direction() * rng.range(0.5, 2.0));
        }
    }
    hits
}

/// Rays that skim a surface point along its tangent plane, just outside and just
/// inside: crossings must still lie on the surface and keep the parity.
fn check_grazing(shape: &dyn Solid, rng: &mut Rng, p: DVec3, normal: DVec3, tol: f64, margin: f64) {
    let n = normal.normalize();
    let tangent = n.any_orthonormal_vector();
    let bitangent = n.cross(tangent);
    let angle = rng.range(0.0, std::f64::consts::TAU);
    let d = tangent * angle.cos() + bitangent * angle.sin();
    for offset in [1e-12, 1e-9, 1e-6, -1e-6, -1e-9] {
        let origin = p + n * offset * shape.scale() - d * 3.0 * shape.scale();
        let ray = Ray::new(origin, d);
        check_on_surface(shape, &ray, tol);
        check_parity(shape, &ray, margin);
    }
}

/// Rays no shape should choke on: zero, tiny, huge and non-finite directions and
/// origins, and empty or inverted ranges.
#[test]
fn no_kernel_panics_on_degenerate_rays() {
    use super::disc::Disc;
    use super::ovus::Ovus;
    use super::poly::Poly;
    use super::polygon::Polygon;
    use super::quadric::Quadric;
    use super::smooth_triangle::SmoothTriangle;
    use super::superellipsoid::Superellipsoid;
    use super::torus::Torus;
    use super::triangle::Triangle;

    let mut quartic = vec![0.0; 35];
    quartic[0] = 1.0;
    quartic[34] = -1.0;
    let (x, y, z) = (DVec3::X, DVec3::Y, DVec3::Z);
    let polygon = Polygon::new(&[DVec3::ZERO, x, x + y, y]).unwrap();
    let blob = super::blob::Blob::new(
        0.5,
        vec![
            super::blob::Component::new(
                super::blob::Field::Sphere { centre: DVec3::ZERO },
                1.0,
                1.0,
                glam::DAffine3::IDENTITY,
            )
            .unwrap(),
            super::blob::Component::new(
                super::blob::Field::Cylinder { a: x, b: y },
                0.5,
                -0.5,
                glam::DAffine3::IDENTITY,
            )
            .unwrap(),
        ],
        false,
    )
    .unwrap();
    let sphere_fn = {
        use crate::function::{BinOp, Builder, Op};
        let mut b = Builder::default();
        for i in 0..3 {
            b.push(Op::Arg(i));
            b.push(Op::Arg(i));
            b.push(Op::Bin(BinOp::Mul));
        }
        b.push(Op::Bin(BinOp::Add));
        b.push(Op::Bin(BinOp::Add));
        std::sync::Arc::new(b.finish(3))
    };
    let iso = std::rc::Rc::new(
        super::isosurface::Isosurface::new(super::isosurface::IsoParams {
            function: sphere_fn,
            container: super::isosurface::Container::Box(Aabb::new(DVec3::splat(-1.0), DVec3::splat(1.0))),
            threshold: 0.5,
            accuracy: 0.001,
            max_gradient: 2.0,
            evaluate: None,
            open: false,
            max_trace: 1,
            all_intersections: false,
        })
        .unwrap(),
    );
    let iso2 = iso.clone();
    let corners: [DVec3; 16] = std::array::from_fn(|k| DVec3::new((k % 4) as f64, (k / 4) as f64, (k % 3) as f64));
    let patch = super::bicubic::BicubicPatch::new(corners, 2, 3, 0.0).unwrap();
    let julia = super::julia::Julia::new(super::julia::JuliaParams {
        c: glam::DVec4::new(-0.083, 0.0, -0.83, -0.025),
        max_iteration: 6,
        ..Default::default()
    })
    .unwrap();
    let hyper = super::julia::Julia::new(super::julia::JuliaParams {
        c: glam::DVec4::new(0.3, 0.1, 0.0, 0.0),
        algebra: super::julia::Algebra::Hypercomplex,
        function: super::julia::JuliaFn::Atanh,
        max_iteration: 6,
        ..Default::default()
    })
    .unwrap();
    type Kernel = Box<dyn Fn(&Ray, Interval, &mut Vec<Crossing>)>;
    let shapes: Vec<Kernel> = vec![
        Box::new(move |r, i, o| Torus::new(1.0, 0.3, true).unwrap().crossings(r, i, o)),
        Box::new(move |r, i, o| Torus::new(0.2, 1.0, false).unwrap().crossings(r, i, o)),
        Box::new(move |r, i, o| Disc::new(DVec3::ZERO, y, 1.0, 0.2).unwrap().crossings(r, i, o)),
        Box::new(move |r, i, o| Triangle::new(DVec3::ZERO, x, y).unwrap().crossings(r, i, o)),
        Box::new(move |r, i, o| SmoothTriangle::new(DVec3::ZERO, z, x, z, y, x).unwrap().crossings(r, i, o)),
        Box::new(move |r, i, o| polygon.crossings(r, i, o)),
        Box::new(move |r, i, o| Quadric::new(x, -y, z, -0.1).unwrap().crossings(r, i, o)),
        Box::new(move |r, i, o| Poly::quartic(&quartic, false).unwrap().crossings(r, i, o)),
        Box::new(move |r, i, o| Superellipsoid::new(0.3, 3.0).unwrap().crossings(r, i, o)),
        Box::new(move |r, i, o| Superellipsoid::new(1e-6, 1e-6).unwrap().crossings(r, i, o)),
        Box::new(move |r, i, o| Ovus::new(1.0, 0.5).unwrap().crossings(r, i, o)),
        Box::new(move |r, i, o| blob.crossings(r, i, o)),
        Box::new(move |r, i, o| iso.crossings(r, i, o)),
        Box::new(move |r, i, o| patch.crossings(r, i, o)),
        Box::new(move |r, i, o| julia.crossings(r, i, o)),
        Box::new(move |r, i, o| hyper.crossings(r, i, o)),
        Box::new(move |r, i, o| {
            if let Some(h) = iso2.first_hit(r, i) {
                o.push(Crossing { t: h.t, normal: h.normal });
            }
        }),
    ];
    let values = [0.0, 1e-300, -1e-300, 1e-8, 1.0, -3.0, 1e150, -1e300, f64::INFINITY, f64::NAN];
    let ranges = [Interval::RAY, Interval::new(f64::NEG_INFINITY, f64::INFINITY), Interval::new(1.0, 0.0)];
    let mut out = Vec::new();
    for shape in &shapes {
        for &a in &values {
            for &b in &values {
                for ray in [
                    Ray::new(DVec3::new(a, 0.2, -2.0), DVec3::new(0.1, b, 1.0)),
                    Ray::new(DVec3::new(0.3, a, b), DVec3::new(b, 0.0, a)),
                    Ray::new(DVec3::splat(a), DVec3::splat(b)),
                ] {
                    for range in ranges {
                        out.clear();
                        shape(&ray, range, &mut out);
                        assert!(out.iter().all(|c| range.surrounds(c.t)));
                    }
                }
            }
        }
    }
}
