//! The closed set of canonical shapes, and dispatch to each one's maths.
//!
//! Shapes with data of their own keep it behind an `Arc`, so a shape stays two words
//! and copies of a declared object share their data.

use std::sync::Arc;

use glam::{DVec2, DVec3};

use super::bicubic::BicubicPatch;
use super::blob::Blob;
use super::cuboid::Cuboid;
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
use super::{Aabb, Crossing, Interval, LocalHit, Ray, cone, cylinder, plane, sphere};

/// The canonical primitives. Sizes are fixed where they can be; everything else is in
/// the object's matrix.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// Unit sphere at the origin.
    Sphere,
    /// The plane y = 0, normal +y; its inside is y < 0.
    Plane,
    /// The axis-aligned box between two corners.
    Cuboid(Arc<Cuboid>),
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
            Shape::Cuboid(_) => "box",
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
            Shape::Sphere => Some(Aabb::new(DVec3::splat(-1.0), DVec3::splat(1.0))),
            Shape::Cuboid(s) => s.bounds(),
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
            Shape::Cuboid(ref s) => s.intersect(ray, range),
            Shape::Cylinder { open } => cylinder::intersect(ray, range, open),
            Shape::Cone { open, cut } => cone::intersect(ray, range, open, cut),
            Shape::Mesh(ref s) => s.intersect(ray, range),
            Shape::HeightField(ref s) => s.intersect(ray, range),
            Shape::Isosurface(ref s) => s.first_hit(ray, range),
            Shape::Parametric(ref s) => s.first_hit(ray, range),
            Shape::BicubicPatch(ref s) => s.intersect(ray, range),
            _ => super::instance::with_scratch(|xs| {
                self.crossings(ray, range, xs);
                xs.first().map(|c| LocalHit::new(c.t, c.normal))
            }),
        }
    }

    /// The surface coordinates (u, v) of the hit `h` of `ray` (both in object space), for
    /// `uv_mapping`; `None` for a shape without them, which POV-Ray maps by the world
    /// point's x and y instead.
    pub fn surface_uv(&self, ray: &Ray, h: &LocalHit) -> Option<DVec2> {
        let p = ray.at(h.t);
        Some(match self {
            Shape::Sphere => sphere::uv(p),
            Shape::Cuboid(s) => s.uv(p, h.normal),
            Shape::Torus(s) => s.uv(p),
            Shape::Lathe(s) => s.uv(p),
            Shape::Sor(s) => s.uv(p, h.normal),
            // POV-Ray 3.7 maps an ovus as a sphere about half the top radius up the axis.
            Shape::Ovus(s) => sphere::uv(p - DVec3::Y * (0.5 * s.top_radius)),
            Shape::BicubicPatch(s) => s.uv(h.uv),
            Shape::Mesh(_) | Shape::Parametric(_) => h.uv,
            _ => return None,
        })
    }

    /// Whether the shape's coordinates come with its hits ([`LocalHit::uv`]) rather than
    /// from the hit point.
    pub fn carries_uv(&self) -> bool {
        matches!(self, Shape::Mesh(_) | Shape::BicubicPatch(_) | Shape::Parametric(_))
    }

    /// Every crossing of `ray` (in object space) inside `range`, appended to `out` in
    /// ascending order.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        match self {
            Shape::Sphere => sphere::crossings(ray, range, out),
            Shape::Plane => plane::crossings(ray, range, out),
            Shape::Cuboid(s) => s.crossings(ray, range, out),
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
            Shape::Cuboid(s) => s.inside(p),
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

#[cfg(test)]
mod uv_tests {
    //! Surface coordinates at chosen points, from POV-Ray's documented mappings (and
    //! matched against its renders: see `tests/parity/uv_mapping.pov`).

    use std::sync::Arc;

    use glam::{DVec2, DVec3};

    use super::Shape;
    use crate::geometry::bicubic::BicubicPatch;
    use crate::geometry::mesh::{FLAT, Mesh, MeshData, MeshTriangle, MeshUvs};
    use crate::geometry::{Interval, LocalHit, Ray};

    /// The coordinates where a ray from `from` towards the origin side first meets `shape`.
    fn uv_from(shape: &Shape, from: DVec3, dir: DVec3) -> DVec2 {
        let ray = Ray::new(from, dir);
        let h: LocalHit = shape.intersect(&ray, Interval::new(1e-9, f64::INFINITY)).expect("the ray hits");
        shape.surface_uv(&ray, &h).expect("the shape has coordinates")
    }

    fn close(a: DVec2, b: DVec2) -> bool {
        (a - b).abs().max_element() < 1e-9
    }

    #[test]
    fn sphere_u_turns_from_plus_x_towards_plus_z_and_v_climbs_from_the_south_pole() {
        let s = Shape::Sphere;
        assert!(close(uv_from(&s, DVec3::new(5.0, 0.0, 0.0), -DVec3::X), DVec2::new(0.0, 0.5)));
        assert!(close(uv_from(&s, DVec3::new(0.0, 0.0, 5.0), -DVec3::Z), DVec2::new(0.25, 0.5)));
        assert!(close(uv_from(&s, DVec3::new(0.0, 0.0, -5.0), DVec3::Z), DVec2::new(0.75, 0.5)));
        let up = uv_from(&s, DVec3::new(-5.0, 5.0, 0.0), DVec3::new(1.0, -1.0, 0.0));
        assert!(close(up, DVec2::new(0.5, 0.75)), "{up}");
    }

    #[test]
    fn box_faces_unfold_into_a_cross_of_quarters_and_thirds() {
        let c = Shape::Cuboid(Arc::new(super::Cuboid { lo: DVec3::splat(-1.0), hi: DVec3::ONE }));
        // Face centres: -x at u 1/8, +x at 5/8, -z (front) at 7/8, +z at 3/8, all at v 1/2;
        // -y and +y at u 3/8, v 1/6 and 5/6.
        let cases = [
            (-DVec3::X, DVec2::new(0.125, 0.5)),
            (DVec3::X, DVec2::new(0.625, 0.5)),
            (-DVec3::Z, DVec2::new(0.875, 0.5)),
            (DVec3::Z, DVec2::new(0.375, 0.5)),
            (-DVec3::Y, DVec2::new(0.375, 1.0 / 6.0)),
            (DVec3::Y, DVec2::new(0.375, 5.0 / 6.0)),
        ];
        for (side, expected) in cases {
            let uv = uv_from(&c, side * 5.0, -side);
            assert!(close(uv, expected), "{side}: {uv}");
        }
        // On the front face u falls as x grows, so that seen from outside it is not mirrored
        // when read as an unfolded cube (measured in POV-Ray).
        let left = uv_from(&c, DVec3::new(-0.5, 0.0, -5.0), DVec3::Z);
        assert!(close(left, DVec2::new(1.0 - 0.25 * 0.25, 0.5)), "{left}");
    }

    #[test]
    fn torus_u_runs_round_the_ring_and_v_round_the_tube() {
        let t = Shape::Torus(Arc::new(crate::geometry::torus::Torus::new(1.0, 0.25, false).unwrap()));
        // The outside of the ring on +x: u = 1 - (0 + pi) / 2 pi, v = (0 + pi) / 2 pi.
        assert!(close(uv_from(&t, DVec3::new(5.0, 0.0, 0.0), -DVec3::X), DVec2::new(0.5, 0.5)));
        // The top of the tube on +x: v a quarter turn further.
        assert!(close(uv_from(&t, DVec3::new(1.0, 5.0, 0.0), -DVec3::Y), DVec2::new(0.5, 0.75)));
        // The outside on +z: u a quarter turn on, clockwise seen from above.
        assert!(close(uv_from(&t, DVec3::new(0.0, 0.0, 5.0), -DVec3::Z), DVec2::new(0.25, 0.5)));
    }

    #[test]
    fn lathe_and_sor_v_share_the_curve_out_equally_by_segment() {
        use crate::geometry::spline2d::SplineKind;
        let points = [DVec2::new(1.0, 0.0), DVec2::new(1.0, 1.0), DVec2::new(1.0, 3.0)];
        let lathe = Shape::Lathe(Arc::new(crate::geometry::lathe::Lathe::new(SplineKind::Linear, &points).unwrap()));
        // Halfway up the first of two segments, on +x: v = (0 + 0.5) / 2.
        assert!(close(uv_from(&lathe, DVec3::new(5.0, 0.5, 0.0), -DVec3::X), DVec2::new(0.0, 0.25)));
        // A quarter of the way up the second (height 2 of 1..3), on +z.
        assert!(close(uv_from(&lathe, DVec3::new(0.0, 1.5, 5.0), -DVec3::Z), DVec2::new(0.25, 0.625)));
        let sor_points: Vec<DVec2> = [0.0, 1.0, 2.0, 3.0, 4.0].iter().map(|&y| DVec2::new(1.0, y)).collect();
        let sor = Shape::Sor(Arc::new(crate::geometry::sor::Sor::new(&sor_points, false).unwrap()));
        // Two segments between heights 1 and 3: at height 2.5, v = (0.5 + 1) / 2.
        assert!(close(uv_from(&sor, DVec3::new(5.0, 2.5, 0.0), -DVec3::X), DVec2::new(0.0, 0.75)));
        // The cap runs from 2 at its centre to 1 at its rim; the base from -1 to 0.
        assert!(close(uv_from(&sor, DVec3::new(0.5, 9.0, 0.0), -DVec3::Y), DVec2::new(0.0, 1.5)));
        assert!(close(uv_from(&sor, DVec3::new(0.5, -9.0, 0.0), DVec3::Y), DVec2::new(0.0, -0.5)));
    }

    #[test]
    fn mesh_and_patch_coordinates_blend_across_their_corners() {
        let vertices = vec![DVec3::ZERO, DVec3::X, DVec3::Y];
        let triangle = MeshTriangle { v: [0, 1, 2], n: [FLAT; 3], texture: FLAT };
        let uvs = MeshUvs {
            coords: vec![DVec2::new(0.2, 0.1), DVec2::new(0.8, 0.1), DVec2::new(0.2, 0.9)],
            corners: vec![[0, 1, 2]],
        };
        let data = MeshData::with_uvs(vertices, vec![], vec![triangle], None, Some(uvs)).unwrap();
        let mesh = Shape::Mesh(Arc::new(Mesh::whole(Arc::new(data))));
        // At (0.25, 0.5) the weights are 0.25, 0.25 and 0.5.
        let uv = uv_from(&mesh, DVec3::new(0.25, 0.5, -3.0), DVec3::Z);
        assert!(close(uv, DVec2::new(0.2 * 0.25 + 0.8 * 0.25 + 0.2 * 0.5, 0.1 * 0.5 + 0.9 * 0.5)), "{uv}");

        // A flat patch over the unit square: u along each row of control points, v across.
        let points: [DVec3; 16] = std::array::from_fn(|i| DVec3::new((i % 4) as f64 / 3.0, (i / 4) as f64 / 3.0, 0.0));
        let mut patch = BicubicPatch::new(points, 3, 3, 0.0).unwrap();
        let at = |p: &BicubicPatch, x: f64, y: f64| {
            uv_from(&Shape::BicubicPatch(Arc::new(p.clone())), DVec3::new(x, y, -3.0), DVec3::Z)
        };
        assert!(close(at(&patch, 0.25, 0.5), DVec2::new(0.25, 0.5)));
        patch.uv_corners = [DVec2::new(0.0, 0.0), DVec2::new(2.0, 0.0), DVec2::new(2.0, 1.0), DVec2::new(0.0, 1.0)];
        assert!(close(at(&patch, 0.25, 0.5), DVec2::new(0.5, 0.5)));
    }

    #[test]
    fn shapes_without_coordinates_leave_them_to_the_world_point() {
        let ray = Ray::new(DVec3::new(0.0, 5.0, 0.0), -DVec3::Y);
        let h = Shape::Plane.intersect(&ray, Interval::new(1e-9, f64::INFINITY)).unwrap();
        assert_eq!(Shape::Plane.surface_uv(&ray, &h), None);
    }
}
