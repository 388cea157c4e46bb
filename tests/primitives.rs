//! Seeded property tests for every canonical primitive under random transforms
//! (rotation, non-uniform scale, translation):
//!
//! - a hit lies on the canonical surface, in object space;
//! - backing a ray up from a hit and re-intersecting finds the same point;
//! - a ray leaving a hit point along its direction does not hit that point again;
//! - the world-space normal (object normal through the inverse transpose) is
//!   perpendicular to the world-space surface tangents, and it holds as well through the
//!   compact single-precision instance matrices the tracer uses.

use std::sync::Arc;

use glam::{DAffine3, DQuat, DVec3};
use rayscene::geometry::cuboid::Cuboid;
use rayscene::geometry::{Interval, Ray, Shape, Xform};

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }

    fn unit(&mut self) -> DVec3 {
        loop {
            let v = DVec3::new(self.range(-1.0, 1.0), self.range(-1.0, 1.0), self.range(-1.0, 1.0));
            if (0.01..=1.0).contains(&v.length_squared()) {
                return v.normalize();
            }
        }
    }

    fn transform(&mut self) -> DAffine3 {
        let scale = DVec3::new(self.range(0.2, 3.0), self.range(0.2, 3.0), self.range(0.2, 3.0));
        let rotation = DQuat::from_axis_angle(self.unit(), self.range(0.0, std::f64::consts::TAU));
        let translation = DVec3::new(self.range(-5.0, 5.0), self.range(-5.0, 5.0), self.range(-5.0, 5.0));
        DAffine3::from_scale_rotation_translation(scale, rotation, translation)
    }
}

fn unit_cube() -> Shape {
    Shape::Cuboid(Arc::new(Cuboid { lo: DVec3::splat(-1.0), hi: DVec3::ONE }))
}

fn shapes() -> [Shape; 9] {
    [
        Shape::Sphere,
        Shape::Plane,
        unit_cube(),
        Shape::Cuboid(Arc::new(Cuboid { lo: DVec3::new(-1.0, -0.5, -2.0), hi: DVec3::new(1.5, 1.0, 0.5) })),
        Shape::Cylinder { open: false },
        Shape::Cylinder { open: true },
        Shape::Cone { open: false, cut: 0.0 },
        Shape::Cone { open: false, cut: 0.4 },
        Shape::Cone { open: true, cut: 0.25 },
    ]
}

/// How far an object-space point is from the canonical surface.
fn residual(shape: &Shape, q: DVec3) -> f64 {
    let radial = (q.x * q.x + q.z * q.z).sqrt();
    match shape {
        Shape::Sphere => (q.length() - 1.0).abs(),
        Shape::Plane => q.y.abs(),
        // On the surface, the largest signed distance beyond a face is zero.
        Shape::Cuboid(b) => (b.lo - q).max(q - b.hi).max_element().abs(),
        &Shape::Cylinder { open } => {
            let side = (radial - 1.0).abs() + outside(q.y, 0.0, 1.0);
            let caps = (q.y.abs().min((q.y - 1.0).abs())) + (radial - 1.0).max(0.0);
            if open { side } else { side.min(caps) }
        }
        &Shape::Cone { open, cut } => {
            let side = (radial - q.y).abs() + outside(q.y, cut, 1.0);
            let top = (q.y - 1.0).abs() + (radial - 1.0).max(0.0);
            let bottom = if cut > 0.0 { (q.y - cut).abs() + (radial - cut).max(0.0) } else { f64::INFINITY };
            if open { side } else { side.min(top).min(bottom) }
        }
        other => panic!("{other:?} has property tests of its own, next to its kernel"),
    }
}

fn outside(v: f64, lo: f64, hi: f64) -> f64 {
    (lo - v).max(0.0) + (v - hi).max(0.0)
}

/// A point inside the shape's bounds (or on the plane) to aim rays at.
fn target(shape: &Shape, rng: &mut Rng) -> DVec3 {
    match shape.local_bounds() {
        Some(b) => {
            DVec3::new(rng.range(b.min.x, b.max.x), rng.range(b.min.y, b.max.y), rng.range(b.min.z, b.max.z)) * 0.9
        }
        None => DVec3::new(rng.range(-3.0, 3.0), 0.0, rng.range(-3.0, 3.0)),
    }
}

/// The first crossing of `local` after the hit at `t`, as seen from the hit point.
enum Next {
    Clear(f64),
    None,
    Ambiguous,
}

/// Where a ray leaving the hit at `t` should meet the surface again, from the shape's
/// crossings (a separate computation from the nearest hit). `None` when the hit itself
/// is not among the crossings (a grazing ray).
fn next_crossing(shape: &Shape, local: &Ray, t: f64) -> Option<Next> {
    let mut xs = Vec::new();
    shape.crossings(local, Interval::new(0.0, f64::INFINITY), &mut xs);
    let xs: Vec<f64> = xs.iter().map(|c| c.t).collect();
    if !xs.iter().any(|&x| (x - t).abs() < 1e-9) {
        return None;
    }
    // Crossings within the epsilon of the hit are the surface being left.
    let later = xs.iter().map(|&x| x - t).find(|&d| d > 1e-9);
    Some(match later {
        None => Next::None,
        Some(d) if (d - Interval::EPSILON).abs() < 1e-6 => Next::Ambiguous,
        Some(d) if d < Interval::EPSILON => match xs.iter().map(|&x| x - t).find(|&d| d > Interval::EPSILON + 1e-6) {
            Some(d) => Next::Clear(d),
            None => Next::None,
        },
        Some(d) => Next::Clear(d),
    })
}

/// Two directions tangent to the surface at `q`, given the object-space normal there.
fn tangents(n: DVec3) -> (DVec3, DVec3) {
    let helper = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Z };
    let t1 = n.cross(helper).normalize();
    (t1, n.cross(t1).normalize())
}

#[test]
fn hits_are_on_the_surface_and_reproducible() {
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    for shape in &shapes() {
        let (mut hits, mut onward_checked) = (0, 0);
        for _ in 0..400 {
            let world_from_object = rng.transform();
            let object_from_world = world_from_object.inverse();
            let aim = world_from_object.transform_point3(target(shape, &mut rng));
            let origin = aim + rng.unit() * 20.0;
            let ray = Ray::new(origin, (aim - origin).normalize());
            let local = ray.transformed(&object_from_world);
            let Some(hit) = shape.intersect(&local, Interval::RAY) else { continue };
            hits += 1;
            let q = local.at(hit.t);
            assert!(residual(shape, q) < 1e-9, "{shape:?}: {q} is off the surface");

            // Back up along the ray and intersect again: the same point.
            let back = 0.75;
            let again = Ray::new(ray.at(hit.t - back), ray.dir).transformed(&object_from_world);
            let h2 = shape.intersect(&again, Interval::new(1e-9, f64::INFINITY)).expect("re-intersection");
            assert!((h2.t - back).abs() < 1e-7, "{shape:?}: re-hit at {} instead of {back}", h2.t);

            // Leaving the hit point: what is found is the ray's next crossing of the
            // surface, never the point it leaves; with no crossing further on, nothing.
            let onward = Ray::new(ray.at(hit.t), ray.dir).transformed(&object_from_world);
            let found = shape.intersect(&onward, Interval::RAY).map(|h| h.t);
            match next_crossing(shape, &local, hit.t) {
                Some(Next::Clear(t)) => {
                    onward_checked += 1;
                    let t3 = found.unwrap_or_else(|| panic!("{shape:?}: the crossing at {t} was missed"));
                    assert!((t3 - t).abs() < 1e-7, "{shape:?}: onward hit at {t3}, the next crossing is at {t}");
                    assert!((onward.at(t3) - onward.origin).length() > Interval::EPSILON);
                    assert!(residual(shape, onward.at(t3)) < 1e-9);
                }
                Some(Next::None) => {
                    onward_checked += 1;
                    assert_eq!(found, None, "{shape:?}: hit the point it left");
                }
                // A crossing just past the epsilon, which rounding may put on either side.
                Some(Next::Ambiguous) | None => {}
            }
        }
        assert!(hits > 100, "{shape:?}: only {hits} rays hit");
        assert!(onward_checked > hits * 9 / 10, "{shape:?}: only {onward_checked} of {hits} onward rays checked");
    }
}

#[test]
fn normals_are_perpendicular_to_the_surface_under_any_transform() {
    let mut rng = Rng(0x0dd_ba11_5eed_0002);
    for shape in &shapes() {
        for _ in 0..400 {
            let world_from_object = rng.transform();
            let object_from_world = world_from_object.inverse();
            let packed = Xform::new(&object_from_world);
            let aim = world_from_object.transform_point3(target(shape, &mut rng));
            let origin = aim + rng.unit() * 20.0;
            let ray = Ray::new(origin, (aim - origin).normalize());
            let local = ray.transformed(&object_from_world);
            let Some(hit) = shape.intersect(&local, Interval::RAY) else { continue };
            let (t1, t2) = tangents(hit.normal.normalize());
            // Inverse transpose, in double precision...
            let n = (object_from_world.matrix3.transpose() * hit.normal).normalize();
            // ...and through the tracer's instance matrix.
            let packed_n = packed.normal_to_world(hit.normal).normalize();
            assert!(n.dot(packed_n) > 1.0 - 1e-12, "{shape:?}: packed normal differs");
            for t in [t1, t2] {
                let tw = (world_from_object.matrix3 * t).normalize();
                assert!(n.dot(tw).abs() < 1e-9, "{shape:?}: normal not perpendicular ({})", n.dot(tw));
                assert!(packed_n.dot(tw).abs() < 1e-9, "{shape:?}: packed normal not perpendicular");
            }
            // The packed ray gives the same hit distance, to double precision.
            let packed_ray = packed.ray_to_object(&ray);
            let packed_t = shape.intersect(&packed_ray, Interval::RAY).map(|h| h.t);
            if let Some(pt) = packed_t {
                assert!((pt - hit.t).abs() < 1e-9 * hit.t.max(1.0), "{shape:?}: {pt} vs {}", hit.t);
            }
        }
    }
}

#[test]
fn crossings_agree_with_the_nearest_hit() {
    let mut rng = Rng(0xc0ff_ee00_5eed_0003);
    for shape in &shapes() {
        for _ in 0..200 {
            let world_from_object = rng.transform();
            let object_from_world = world_from_object.inverse();
            let aim = world_from_object.transform_point3(target(shape, &mut rng));
            let origin = aim + rng.unit() * 20.0;
            let local = Ray::new(origin, (aim - origin).normalize()).transformed(&object_from_world);
            let mut xs = Vec::new();
            shape.crossings(&local, Interval::RAY, &mut xs);
            let nearest = shape.intersect(&local, Interval::RAY).map(|h| h.t);
            assert_eq!(xs.first().map(|c| c.t), nearest, "{shape:?}");
            assert!(xs.windows(2).all(|w| w[0].t <= w[1].t));
            for c in &xs {
                assert!(residual(shape, local.at(c.t)) < 1e-9);
            }
        }
    }
}

/// Analytic distances for the canonical shapes, straight on.
#[test]
fn known_distances() {
    let ray = Ray::new(DVec3::new(0.0, 0.5, -5.0), DVec3::Z);
    let t = |s: Shape| s.intersect(&ray, Interval::RAY).map(|h| h.t);
    assert_eq!(t(Shape::Sphere), Some(5.0 - 0.75f64.sqrt()));
    assert_eq!(t(unit_cube()), Some(4.0));
    assert_eq!(t(Shape::Cylinder { open: false }), Some(4.0));
    // The cone's radius at y = 0.5 is 0.5.
    assert_eq!(t(Shape::Cone { open: false, cut: 0.0 }), Some(4.5));
    let down = Ray::new(DVec3::new(0.3, 4.0, 0.2), -DVec3::Y);
    assert_eq!(Shape::Plane.intersect(&down, Interval::RAY).map(|h| h.t), Some(4.0));
    // Looking down into an open tube sees its inside wall, never a cap.
    let into = Ray::new(DVec3::new(0.0, 1.2, 0.0), DVec3::new(1.0, -1.0, 0.0).normalize());
    let h = Shape::Cylinder { open: true }.intersect(&into, Interval::RAY).unwrap();
    assert!((h.t - 2f64.sqrt()).abs() < 1e-12 && h.normal.y == 0.0);
    let capped = Shape::Cylinder { open: false }.intersect(&into, Interval::RAY).unwrap();
    assert!((capped.t - 0.2 * 2f64.sqrt()).abs() < 1e-12 && capped.normal == DVec3::Y);
}

/// The inside test agrees with the crossings: between two crossings a ray is either in
/// or out, it changes at each crossing, and each normal points to the outside.
#[test]
fn inside_agrees_with_crossings_and_normals_point_out() {
    let mut rng = Rng(0x1bad_b002_5eed_0004);
    for shape in &shapes() {
        for _ in 0..300 {
            let aim = target(shape, &mut rng);
            let origin = aim + rng.unit() * 20.0;
            let ray = Ray::new(origin, (aim - origin).normalize());
            let mut xs = Vec::new();
            shape.crossings(&ray, Interval::new(0.0, f64::INFINITY), &mut xs);
            for c in &xs {
                let p = ray.at(c.t);
                let n = c.normal.normalize();
                let step = 1e-6;
                assert!(!shape.inside(p + step * n), "{shape:?}: outside along the normal at {p}");
                assert!(shape.inside(p - step * n), "{shape:?}: inside against the normal at {p}");
            }
            for w in xs.windows(2) {
                let mid = ray.at(0.5 * (w[0].t + w[1].t));
                let entering = w[0].normal.dot(ray.dir) < 0.0;
                assert_eq!(shape.inside(mid), entering, "{shape:?}: between crossings at {mid}");
            }
        }
    }
}
