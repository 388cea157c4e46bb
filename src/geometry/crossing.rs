//! The contract between a primitive and whoever combines primitives (CSG, the tracer):
//! every crossing of a ray with a surface, and the errors a shape's parameters can have.
//!
//! A shape reports each crossing once, in object space, with an outward normal; whether
//! the ray enters or leaves follows from the sign of `normal · dir`. A tangent touch of
//! a surface that has an inside is reported as two crossings at the same `t` (or not at
//! all), never one, so the parity of the crossings before a point always says whether
//! the point is inside.

use std::fmt;

use glam::DVec3;

use super::{Aabb, Interval, Ray};

/// Where a ray crosses a surface, in object space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossing {
    pub t: f64,
    /// Outward surface normal at the crossing, object space, not necessarily unit length
    /// (for shapes without an inside, e.g. a triangle, any consistent side).
    pub normal: DVec3,
}

/// Which written parameter of a shape is wrong. Points, normals and coefficients are
/// numbered from 0 in the data and from 1 when displayed, as the POV-Ray manual numbers
/// them (`P1`, `A1`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    /// A parameter with a name, such as "major radius".
    Named(&'static str),
    /// The point with this index (a triangle corner, a polygon point).
    Point(usize),
    /// The normal with this index (a smooth triangle's vertex normal).
    Normal(usize),
    /// The polynomial coefficient with this index, in POV-Ray's term order.
    Coefficient(usize),
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Param::Named(name) => f.write_str(name),
            Param::Point(i) => write!(f, "point {}", i + 1),
            Param::Normal(i) => write!(f, "normal {}", i + 1),
            Param::Coefficient(i) => write!(f, "coefficient {}", i + 1),
        }
    }
}

/// Why a shape refused its parameters. The evaluator attaches the location of the
/// parameter named in the error.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum ShapeParamError {
    #[error("{param} is not a finite number")]
    NotFinite { param: Param },
    #[error("{param} is {value}, but it must not be negative")]
    Negative { param: Param, value: f64 },
    #[error("{param} is {value}, but it must be greater than zero")]
    NotPositive { param: Param, value: f64 },
    #[error("{param} is the zero vector, so it gives no direction")]
    ZeroVector { param: Param },
    #[error("the hole radius {hole} is not smaller than the radius {radius}, so the disc is empty")]
    HoleTooLarge { hole: f64, radius: f64 },
    #[error("the triangle is degenerate: its corners lie on one line or coincide")]
    DegenerateTriangle,
    #[error("a polygon needs at least 3 points, but it has {found}")]
    TooFewPoints { found: usize },
    #[error("all points of the polygon lie on one line")]
    CollinearPolygon,
    #[error("{param} lies {distance} off the plane of the polygon's other points")]
    PointOffPlane { param: Param, distance: f64 },
    #[error("a poly's order must be 2 to {max}, but it is {order}")]
    PolyOrder { order: usize, max: usize },
    #[error("a poly of order {order} has {expected} coefficients, but {found} were given")]
    CoefficientCount { order: usize, expected: usize, found: usize },
    #[error("a {kind} needs at least {min} points, but {found} were given")]
    TooFewSplinePoints { kind: &'static str, min: usize, found: usize },
    #[error("a bezier_spline takes four points per segment, but {found} is not a multiple of 4")]
    BezierPointCount { found: usize },
    #[error("{param} is not higher than the point before it, but the heights must increase")]
    NotIncreasing { param: Param },
    #[error("{param} is level with the point two before it, so the slope there is undefined")]
    LevelSlope { param: Param },
    #[error("the slice normal's fourth component is 0, so the slice is not a 3D space of x, y and z")]
    SliceWithoutW,
    #[error("quaternions only take `sqr` and `cube`")]
    QuaternionFunction,
    #[error("a sphere_sweep with {kind} needs at least {min} spheres, but {found} were given")]
    TooFewSpheres { kind: &'static str, min: usize, found: usize },
}

/// Sorts the crossings a shape appended to `out` from index `start` on by `t`.
pub(crate) fn sort_from(out: &mut [Crossing], start: usize) {
    out[start..].sort_unstable_by(|a, b| a.t.total_cmp(&b.t));
}

/// Checks that every listed value is finite, naming the first that is not.
pub(crate) fn check_finite(values: &[(Param, f64)]) -> Result<(), ShapeParamError> {
    match values.iter().find(|(_, v)| !v.is_finite()) {
        Some(&(param, _)) => Err(ShapeParamError::NotFinite { param }),
        None => Ok(()),
    }
}

/// The part of `range` where the ray is inside the box `b`, padded by a relative 1e-9
/// so that a surface touching its bounding box keeps its roots; `None` if empty.
pub(crate) fn clip_to_box(ray: &Ray, b: &Aabb, range: Interval) -> Option<(f64, f64)> {
    let pad = 1e-9 * (b.max - b.min).max_element();
    let (mut t0, mut t1) = (range.min, range.max);
    for axis in 0..3 {
        let (o, d) = (ray.origin[axis], ray.dir[axis]);
        let (lo, hi) = (b.min[axis] - pad, b.max[axis] + pad);
        if d == 0.0 {
            if o < lo || o > hi {
                return None;
            }
            continue;
        }
        let (a, c) = ((lo - o) / d, (hi - o) / d);
        t0 = t0.max(a.min(c));
        t1 = t1.min(a.max(c));
    }
    (t0 <= t1).then_some((t0, t1))
}

/// Checks that every component of every listed vector is finite, naming the first
/// vector that is not.
pub(crate) fn check_finite_vecs(values: &[(Param, DVec3)]) -> Result<(), ShapeParamError> {
    match values.iter().find(|(_, v)| !v.is_finite()) {
        Some(&(param, _)) => Err(ShapeParamError::NotFinite { param }),
        None => Ok(()),
    }
}

/// The ray parameter nearest the origin: expanding a polynomial there, its coefficients
/// lose no digits to a far-away ray origin.
pub(crate) fn nearest_origin(ray: &Ray) -> f64 {
    let len2 = ray.dir.length_squared();
    if len2 > 0.0 { -ray.origin.dot(ray.dir) / len2 } else { 0.0 }
}
