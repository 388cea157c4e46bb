//! Canonical shapes and their intersection, in object space.
//!
//! Every primitive is one of a handful of fixed shapes ([`Shape`]); size, position and
//! orientation live in the object's matrix. A ray is carried into object space by
//! `object_from_world` without renormalising its direction, so the hit distance `t` is
//! the same in both spaces; the normal comes back through the inverse transpose.

mod aabb;
pub mod bvh;
mod cone;
pub mod crossing;
mod cube;
mod cylinder;
pub mod disc;
mod interval;
pub mod ovus;
mod plane;
pub mod poly;
pub mod polygon;
pub mod quadric;
mod ray;
pub mod smooth_triangle;
pub mod solve;
mod sphere;
pub mod superellipsoid;
pub mod testkit;
pub mod torus;
pub mod triangle;

pub use aabb::Aabb;
pub use interval::Interval;
pub use ray::Ray;

use glam::DVec3;

/// The canonical primitives. Sizes are fixed; everything else is in the matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// Unit sphere at the origin.
    Sphere,
    /// The plane y = 0, normal +y; its inside is y < 0.
    Plane,
    /// The cube [-1, 1]^3.
    Cube,
    /// Radius 1 around the y axis, y in [0, 1]; `open` drops the end caps.
    Cylinder { open: bool },
    /// The cone x^2 + z^2 = y^2 for y in [cut, 1] (apex at the origin, radius 1 at
    /// y = 1); `cut` > 0 makes a frustum. `open` drops the end caps.
    Cone { open: bool, cut: f32 },
}

impl Shape {
    pub fn name(self) -> &'static str {
        match self {
            Shape::Sphere => "sphere",
            Shape::Plane => "plane",
            Shape::Cube => "box",
            Shape::Cylinder { .. } => "cylinder",
            Shape::Cone { .. } => "cone",
        }
    }

    /// The object-space bounding box; `None` for the plane.
    pub fn local_bounds(self) -> Option<Aabb> {
        match self {
            Shape::Plane => None,
            Shape::Sphere | Shape::Cube => Some(Aabb::new(DVec3::splat(-1.0), DVec3::splat(1.0))),
            Shape::Cylinder { .. } => Some(Aabb::new(DVec3::new(-1.0, 0.0, -1.0), DVec3::ONE)),
            Shape::Cone { cut, .. } => Some(Aabb::new(DVec3::new(-1.0, f64::from(cut), -1.0), DVec3::ONE)),
        }
    }
}

/// A hit in object space: distance along the ray and the unnormalised object-space
/// normal, which for these shapes needs no computation: sphere <x,y,z>, plane <0,1,0>,
/// cylinder <x,0,z>, cone <x,-y,z> at the hit point <x,y,z>.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocalHit {
    pub t: f64,
    pub normal: DVec3,
}

/// The nearest hit of `ray` (already in object space) with `shape` inside `range`.
pub fn intersect(shape: Shape, ray: &Ray, range: Interval) -> Option<LocalHit> {
    match shape {
        Shape::Sphere => sphere::intersect(ray, range),
        Shape::Plane => plane::intersect(ray, range),
        Shape::Cube => cube::intersect(ray, range),
        Shape::Cylinder { open } => cylinder::intersect(ray, range, open),
        Shape::Cone { open, cut } => cone::intersect(ray, range, open, f64::from(cut)),
    }
}

/// Every crossing of `ray` with `shape` inside `range`, nearest first, at most four;
/// shadow rays need them all to filter light through transparent objects.
pub fn crossings(shape: Shape, ray: &Ray, range: Interval, out: &mut Crossings) {
    out.len = 0;
    match shape {
        Shape::Sphere => sphere::crossings(ray, range, out),
        Shape::Plane => plane::crossings(ray, range, out),
        Shape::Cube => cube::crossings(ray, range, out),
        Shape::Cylinder { open } => cylinder::crossings(ray, range, open, out),
        Shape::Cone { open, cut } => cone::crossings(ray, range, open, f64::from(cut), out),
    }
}

/// A small fixed list of crossing distances.
#[derive(Clone, Copy, Debug, Default)]
pub struct Crossings {
    pub t: [f64; 4],
    pub len: usize,
}

impl Crossings {
    pub fn push(&mut self, t: f64) {
        if self.len < self.t.len() {
            self.t[self.len] = t;
            self.len += 1;
        }
    }

    pub fn as_slice(&self) -> &[f64] {
        &self.t[..self.len]
    }

    fn sort(&mut self) {
        self.t[..self.len].sort_unstable_by(f64::total_cmp);
    }
}

/// The two roots of `a t^2 + 2 b t + c = 0` (note the halved `b`), ascending, or `None`
/// when the ray misses. Uses the numerically stable form that avoids cancellation.
pub(crate) fn solve_quadratic(a: f64, half_b: f64, c: f64) -> Option<(f64, f64)> {
    let disc = half_b * half_b - a * c;
    if disc < 0.0 || a == 0.0 {
        return None;
    }
    let q = -(half_b + half_b.signum() * disc.sqrt());
    let (t0, t1) = if q == 0.0 { (0.0, 0.0) } else { (q / a, c / q) };
    Some(if t0 <= t1 { (t0, t1) } else { (t1, t0) })
}
