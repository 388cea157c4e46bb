//! Canonical shapes and their intersection, in object space, and the instances and
//! CSG trees built from them.
//!
//! Every primitive is one of a fixed set of shapes ([`Shape`]); size, position and
//! orientation live in the object's matrix. A ray is carried into object space by
//! `object_from_world` without renormalising its direction, so the hit distance `t` is
//! the same in both spaces; the normal comes back through the inverse transpose. All of
//! it is double precision, from the world ray to the hit point.
//!
//! The contract every shape keeps: `crossings` gives every crossing of a ray with the
//! surface inside a range, each with its outward normal, in a growable list (nothing is
//! dropped); `inside` answers POV-Ray's inside test for a point; `intersect` is the fast
//! path for the nearest crossing alone.

mod aabb;
pub mod bicubic;
pub mod blob;
pub mod bvh;
mod cone;
pub mod crossing;
pub mod csg;
pub mod cuboid;
mod cylinder;
pub mod disc;
pub mod height_field;
pub mod instance;
mod interval;
pub mod isosurface;
pub mod julia;
pub mod lathe;
pub mod mesh;
pub mod ovus;
pub mod parametric;
mod plane;
pub mod poly;
pub mod polygon;
pub mod prism;
pub mod quadric;
mod ray;
mod shape;
pub mod smooth_triangle;
pub mod solve;
pub mod sor;
mod sphere;
pub mod sphere_sweep;
pub mod spline2d;
pub mod superellipsoid;
pub mod testkit;
pub mod text;
pub mod torus;
pub mod triangle;
mod xform;

pub use aabb::Aabb;
pub use crossing::Crossing;
pub use instance::{Geom, Hit, Instance, ShapeStore};
pub use interval::Interval;
pub use ray::Ray;
pub use shape::Shape;
pub use xform::Xform;

use glam::{DVec2, DVec3};

/// A hit in object space: distance along the ray and the unnormalised object-space
/// outward normal, which for these shapes needs no computation: sphere <x,y,z>, plane
/// <0,1,0>, cylinder <x,0,z>, cone <x,-y,z> at the hit point <x,y,z>.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocalHit {
    pub t: f64,
    pub normal: DVec3,
    /// The surface coordinates the shape itself carries (a mesh's interpolated
    /// `uv_vectors`, a patch's or a parametric surface's parameters); zero for shapes whose
    /// coordinates follow from the point (see [`Shape::surface_uv`]).
    pub uv: DVec2,
}

impl LocalHit {
    /// A hit whose surface coordinates, if any, follow from its point.
    pub const fn new(t: f64, normal: DVec3) -> LocalHit {
        LocalHit { t, normal, uv: DVec2::ZERO }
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
