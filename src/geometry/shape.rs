//! The closed set of canonical shapes, and dispatch to each one's maths.
//!
//! Shapes with data of their own keep it behind an `Arc`, so a shape stays two words
//! and copies of a declared object share their data.

use std::sync::Arc;

use glam::DVec3;

use super::bicubic::BicubicPatch;
use super::blob::Blob;
use super::disc::Disc;
use super::height_field::HeightField;
use super::isosurface::Isosurface;
use super::julia::Julia;
use super::lathe::Lathe;
use super::mesh::Mesh;
use super::ovus::Ovus;
use super::parametric::Parametric;
use super::poly::Poly;
use super::polygon::Polygon;
use super::prism::Prism;
use super::quadric::Quadric;
use super::smooth_triangle::SmoothTriangle;
use super::sor::Sor;
use super::sphere_sweep::SphereSweep;
use super::superellipsoid::Superellipsoid;
use super::torus::Torus;
use super::triangle::Triangle;
use super::{Aabb, Crossing, Interval, LocalHit, Ray, cone, cube, cylinder, plane, sphere};

/// The canonical primitives. Sizes are fixed where they can be; everything else is in
/// the object's matrix.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// Unit sphere at the origin.
    Sphere,
    /// The plane y = 0, normal +y; its inside is y < 0.
    Plane,
    /// The cube [-1, 1]^3.
    Cube,
    /// Radius 1 around the y axis, y in [0, 1]; `open` drops the end caps.
    Cylinder {
        open: bool,
    },
    /// The cone x^2 + z^2 = y^2 for y in [cut, 1] (apex at the origin, radius 1 at
    /// y = 1); `cut` > 0 makes a frustum. `open` drops the end caps.
    Cone {
        open: bool,
        cut: f64,
    },
    /// A torus around +y in the xz plane.
    Torus(Arc<Torus>),
    /// The unit disc in y = 0 with a hole; its inside is y < 0.
    Disc(Disc),
    Triangle(Arc<Triangle>),
    SmoothTriangle(Arc<SmoothTriangle>),
    Polygon(Arc<Polygon>),
    Quadric(Arc<Quadric>),
    /// `poly`, `cubic` and `quartic`.
    Poly(Arc<Poly>),
    Superellipsoid(Arc<Superellipsoid>),
    Ovus(Arc<Ovus>),
    /// `mesh` and `mesh2`: shared triangles with their own tree.
    Mesh(Arc<Mesh>),
    /// `height_field`: a grid of heights over the unit square.
    HeightField(Arc<HeightField>),
    Blob(Arc<Blob>),
    Isosurface(Arc<Isosurface>),
    Parametric(Arc<Parametric>),
    /// A curve in (r, y) spun about the y axis.
    Lathe(Arc<Lathe>),
    /// A surface of revolution: r^2 a cubic in y.
    Sor(Arc<Sor>),
    /// An outline in the xz plane swept along y (also `text`).
    Prism(Arc<Prism>),
    /// The volume a sphere sweeps along a spline.
    SphereSweep(Arc<SphereSweep>),
    /// A 3D slice of a 4D Julia set.
    Julia(Arc<Julia>),
    /// A Bezier patch, traced as smooth triangles; no inside.
    BicubicPatch(Arc<BicubicPatch>),
}

impl Shape {
    pub fn name(&self) -> &'static str {
        match self {
            Shape::Sphere => "sphere",
            Shape::Plane => "plane",
            Shape::Cube => "box",
            Shape::Cylinder { .. } => "cylinder",
            Shape::Cone { .. } => "cone",
            Shape::Torus(_) => "torus",
            Shape::Disc(_) => "disc",
            Shape::Triangle(_) => "triangle",
            Shape::SmoothTriangle(_) => "smooth_triangle",
            Shape::Polygon(_) => "polygon",
            Shape::Quadric(_) => "quadric",
            Shape::Poly(_) => "poly",
            Shape::Superellipsoid(_) => "superellipsoid",
            Shape::Ovus(_) => "ovus",
            Shape::Mesh(_) => "mesh",
            Shape::HeightField(_) => "height_field",
            Shape::Blob(_) => "blob",
            Shape::Isosurface(s) => s.name(),
            Shape::Parametric(_) => "parametric",
            Shape::Lathe(_) => "lathe",
            Shape::Sor(_) => "sor",
            Shape::Prism(_) => "prism",
            Shape::SphereSweep(_) => "sphere_sweep",
            Shape::BicubicPatch(_) => "bicubic_patch",
            Shape::Julia(_) => "julia_fractal",
        }
    }

    /// The object-space bounding box; `None` for unbounded shapes.
    pub fn local_bounds(&self) -> Option<Aabb> {
        match self {
            Shape::Plane => None,
            Shape::Sphere | Shape::Cube => Some(Aabb::new(DVec3::splat(-1.0), DVec3::splat(1.0))),
            Shape::Cylinder { .. } => Some(Aabb::new(DVec3::new(-1.0, 0.0, -1.0), DVec3::ONE)),
            Shape::Cone { cut, .. } => Some(Aabb::new(DVec3::new(-1.0, *cut, -1.0), DVec3::ONE)),
            Shape::Torus(s) => s.bounds(),
            Shape::Disc(s) => s.bounds(),
            Shape::Triangle(s) => s.bounds(),
            Shape::SmoothTriangle(s) => s.bounds(),
            Shape::Polygon(s) => s.bounds(),
            Shape::Quadric(s) => s.bounds(),
            Shape::Poly(s) => s.bounds(),
            Shape::Superellipsoid(s) => s.bounds(),
            Shape::Ovus(s) => s.bounds(),
            Shape::Mesh(s) => s.bounds(),
            Shape::HeightField(s) => s.bounds(),
            Shape::Blob(s) => s.bounds(),
            Shape::Isosurface(s) => s.bounds(),
            Shape::Parametric(s) => s.bounds(),
            Shape::Lathe(s) => s.bounds(),
            Shape::Sor(s) => s.bounds(),
            Shape::Prism(s) => s.bounds(),
            Shape::SphereSweep(s) => s.bounds(),
            Shape::BicubicPatch(s) => s.bounds(),
            Shape::Julia(s) => s.bounds(),
        }
    }

    /// The nearest crossing of `ray` (already in object space) inside `range`.
    pub fn intersect(&self, ray: &Ray, range: Interval) -> Option<LocalHit> {
        match *self {
            Shape::Sphere => sphere::intersect(ray, range),
            Shape::Plane => plane::intersect(ray, range),
            Shape::Cube => cube::intersect(ray, range),
            Shape::Cylinder { open } => cylinder::intersect(ray, range, open),
            Shape::Cone { open, cut } => cone::intersect(ray, range, open, cut),
            Shape::Mesh(ref s) => s.intersect(ray, range),
            Shape::HeightField(ref s) => s.intersect(ray, range),
            Shape::Isosurface(ref s) => s.first_hit(ray, range),
            Shape::Parametric(ref s) => s.first_hit(ray, range),
            Shape::BicubicPatch(ref s) => s.intersect(ray, range),
            _ => super::instance::with_scratch(|xs| {
                self.crossings(ray, range, xs);
                xs.first().map(|c| LocalHit { t: c.t, normal: c.normal })
            }),
        }
    }

    /// Every crossing of `ray` (in object space) inside `range`, appended to `out` in
    /// ascending order.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        match self {
            Shape::Sphere => sphere::crossings(ray, range, out),
            Shape::Plane => plane::crossings(ray, range, out),
            Shape::Cube => cube::crossings(ray, range, out),
            &Shape::Cylinder { open } => cylinder::crossings(ray, range, open, out),
            &Shape::Cone { open, cut } => cone::crossings(ray, range, open, cut, out),
            Shape::Torus(s) => s.crossings(ray, range, out),
            Shape::Disc(s) => s.crossings(ray, range, out),
            Shape::Triangle(s) => s.crossings(ray, range, out),
            Shape::SmoothTriangle(s) => s.crossings(ray, range, out),
            Shape::Polygon(s) => s.crossings(ray, range, out),
            Shape::Quadric(s) => s.crossings(ray, range, out),
            Shape::Poly(s) => s.crossings(ray, range, out),
            Shape::Superellipsoid(s) => s.crossings(ray, range, out),
            Shape::Ovus(s) => s.crossings(ray, range, out),
            Shape::Mesh(s) => s.crossings(ray, range, out),
            Shape::HeightField(s) => s.crossings(ray, range, out),
            Shape::Blob(s) => s.crossings(ray, range, out),
            Shape::Isosurface(s) => s.crossings(ray, range, out),
            Shape::Parametric(s) => s.crossings(ray, range, out),
            Shape::Lathe(s) => s.crossings(ray, range, out),
            Shape::Sor(s) => s.crossings(ray, range, out),
            Shape::Prism(s) => s.crossings(ray, range, out),
            Shape::SphereSweep(s) => s.crossings(ray, range, out),
            Shape::BicubicPatch(s) => s.crossings(ray, range, out),
            Shape::Julia(s) => s.crossings(ray, range, out),
        }
    }

    /// POV-Ray's inside test for an object-space point.
    pub fn inside(&self, p: DVec3) -> bool {
        match self {
            Shape::Sphere => sphere::inside(p),
            Shape::Plane => plane::inside(p),
            Shape::Cube => cube::inside(p),
            Shape::Cylinder { .. } => cylinder::inside(p),
            &Shape::Cone { cut, .. } => cone::inside(p, cut),
            Shape::Torus(s) => s.inside(p),
            Shape::Disc(s) => s.inside(p),
            Shape::Triangle(s) => s.inside(p),
            Shape::SmoothTriangle(s) => s.inside(p),
            Shape::Polygon(s) => s.inside(p),
            Shape::Quadric(s) => s.inside(p),
            Shape::Poly(s) => s.inside(p),
            Shape::Superellipsoid(s) => s.inside(p),
            Shape::Ovus(s) => s.inside(p),
            Shape::Mesh(s) => s.inside(p),
            Shape::HeightField(s) => s.inside(p),
            Shape::Blob(s) => s.inside(p),
            Shape::Isosurface(s) => s.inside(p),
            Shape::Parametric(s) => s.inside(p),
            Shape::Lathe(s) => s.inside(p),
            Shape::Sor(s) => s.inside(p),
            Shape::Prism(s) => s.inside(p),
            Shape::SphereSweep(s) => s.inside(p),
            Shape::BicubicPatch(s) => s.inside(p),
            Shape::Julia(s) => s.inside(p),
        }
    }

    /// Whether the shape has an inside at all (a triangle has none), for `inverse` and
    /// CSG.
    pub fn is_solid(&self) -> bool {
        if let Shape::Mesh(m) = self {
            return m.is_solid();
        }
        !matches!(
            self,
            Shape::Triangle(_)
                | Shape::SmoothTriangle(_)
                | Shape::Polygon(_)
                | Shape::Parametric(_)
                | Shape::BicubicPatch(_)
        )
    }
}
