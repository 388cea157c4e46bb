//! POV-Ray's parameter forms turned into a canonical shape plus `local_from_canonical`.
//!
//! `sphere { C, r }`, `box { A, B }`, `cylinder { P1, P2, r }`,
//! `cone { P1, r1, P2, r2 }` and `plane { N, d }` each become one of the shapes of
//! [`crate::geometry::Shape`] and the matrix that stretches it into place. Errors are
//! span-less here; the evaluator knows which parameter to point at.

use std::sync::Arc;

use glam::{DAffine3, DMat3, DVec3};

use super::graph::Primitive;
use crate::geometry::Shape;
use crate::geometry::cuboid::Cuboid;

/// Why a primitive's parameters describe nothing renderable.
#[derive(Clone, Debug, PartialEq)]
pub enum ShapeError {
    ZeroRadius,
    FlatBox(usize),
    /// Both ends of a cylinder or cone coincide.
    SameEnds,
    ZeroNormal,
}

pub fn sphere(centre: DVec3, radius: f64) -> Result<Primitive, ShapeError> {
    if radius == 0.0 {
        return Err(ShapeError::ZeroRadius);
    }
    let r = radius.abs();
    Ok(Primitive { shape: Shape::Sphere, base: DAffine3::from_scale(DVec3::splat(r)).with_translation(centre) })
}

pub fn cuboid(a: DVec3, b: DVec3) -> Result<Primitive, ShapeError> {
    let (lo, hi) = (a.min(b), a.max(b));
    if let Some(axis) = (0..3).find(|&i| lo[i] == hi[i]) {
        return Err(ShapeError::FlatBox(axis));
    }
    Ok(Primitive { shape: Shape::Cuboid(Arc::new(Cuboid { lo, hi })), base: DAffine3::IDENTITY })
}

pub fn cylinder(base: DVec3, cap: DVec3, radius: f64, open: bool) -> Result<Primitive, ShapeError> {
    if radius == 0.0 {
        return Err(ShapeError::ZeroRadius);
    }
    let axis = cap - base;
    if axis.length_squared() < 1e-20 {
        return Err(ShapeError::SameEnds);
    }
    Ok(Primitive { shape: Shape::Cylinder { open }, base: along(axis, radius.abs(), base) })
}

/// A cone frustum. The canonical cone has its apex at the origin and radius 1 at y = 1;
/// the larger end goes to y = 1 and the smaller end to y = r_small / r_large.
pub fn cone(base: DVec3, r_base: f64, cap: DVec3, r_cap: f64, open: bool) -> Result<Primitive, ShapeError> {
    let (r_base, r_cap) = (r_base.abs(), r_cap.abs());
    if (cap - base).length_squared() < 1e-20 {
        return Err(ShapeError::SameEnds);
    }
    if r_base == 0.0 && r_cap == 0.0 {
        return Err(ShapeError::ZeroRadius);
    }
    let (big, r_big, small, r_small) =
        if r_base > r_cap { (base, r_base, cap, r_cap) } else { (cap, r_cap, base, r_base) };
    // Radii that differ only by rounding make a cylinder: the apex of such a cone would
    // lie absurdly far away.
    let cut = r_small / r_big;
    if cut > 1.0 - 1e-9 {
        return cylinder(base, cap, r_big, open);
    }
    // The apex lies beyond the small end, where the radius would reach zero.
    let apex = big + (small - big) / (1.0 - cut);
    Ok(Primitive { shape: Shape::Cone { open, cut }, base: along(big - apex, r_big, apex) })
}

/// `open`: drops the end caps of a cylinder or cone; false for any other shape.
pub fn open(p: &mut Primitive) -> bool {
    match &mut p.shape {
        Shape::Cylinder { open } | Shape::Cone { open, .. } => {
            *open = true;
            true
        }
        // A lathe has no caps to drop.
        Shape::Lathe(_) => true,
        Shape::Sor(s) => {
            std::sync::Arc::make_mut(s).open = true;
            true
        }
        Shape::Prism(s) => {
            std::sync::Arc::make_mut(s).open = true;
            true
        }
        _ => false,
    }
}

pub fn plane(normal: DVec3, offset: f64) -> Result<Primitive, ShapeError> {
    // POV-Ray normalises first, so `d` is measured along the unit normal.
    let n = normal.try_normalize().ok_or(ShapeError::ZeroNormal)?;
    let (u, w) = perpendicular_pair(n);
    Ok(Primitive { shape: Shape::Plane, base: DAffine3::from_mat3_translation(DMat3::from_cols(u, n, w), n * offset) })
}

/// Maps the canonical y axis onto `axis` (keeping its length), scales the x and z axes
/// to `radius`, and puts the origin at `origin`. The frame is right-handed.
fn along(axis: DVec3, radius: f64, origin: DVec3) -> DAffine3 {
    let (u, w) = perpendicular_pair(axis.normalize());
    DAffine3::from_mat3_translation(DMat3::from_cols(u * radius, axis, w * radius), origin)
}

/// Two unit vectors that, with `n`, form a right-handed orthonormal frame (u, n, w).
fn perpendicular_pair(n: DVec3) -> (DVec3, DVec3) {
    let helper = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Z };
    let u = (helper - n * helper.dot(n)).normalize();
    let w = u.cross(n);
    (u, w)
}

trait WithTranslation {
    fn with_translation(self, t: DVec3) -> Self;
}

impl WithTranslation for DAffine3 {
    fn with_translation(mut self, t: DVec3) -> DAffine3 {
        self.translation = t;
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cylinder_spans_its_end_points() {
        let p = cylinder(DVec3::new(1.0, 2.0, 3.0), DVec3::new(1.0, 2.0, 7.0), 0.5, false).unwrap();
        assert!(p.base.transform_point3(DVec3::ZERO).abs_diff_eq(DVec3::new(1.0, 2.0, 3.0), 1e-12));
        assert!(p.base.transform_point3(DVec3::Y).abs_diff_eq(DVec3::new(1.0, 2.0, 7.0), 1e-12));
        // A point on the rim is at distance 0.5 from the axis.
        let rim = p.base.transform_point3(DVec3::X);
        assert!(((rim - DVec3::new(1.0, 2.0, 3.0)).length() - 0.5).abs() < 1e-12);
        assert!(p.base.matrix3.determinant() > 0.0);
    }

    #[test]
    fn cone_frustum_has_both_radii() {
        let p = cone(DVec3::ZERO, 1.0, DVec3::new(0.0, 2.0, 0.0), 0.5, false).unwrap();
        let Shape::Cone { cut, .. } = p.shape else { panic!("not a cone") };
        assert_eq!(cut, 0.5);
        // Large end (y = 1 canonical) at the base point, small end (y = cut) at the cap.
        assert!(p.base.transform_point3(DVec3::Y).abs_diff_eq(DVec3::ZERO, 1e-12));
        let small = p.base.transform_point3(DVec3::new(0.0, 0.5, 0.0));
        assert!(small.abs_diff_eq(DVec3::new(0.0, 2.0, 0.0), 1e-12));
        let rim = p.base.transform_point3(DVec3::new(0.5, 0.5, 0.0));
        assert!(((rim - small).length() - 0.5).abs() < 1e-12);
    }

    #[test]
    fn nearly_equal_radii_keep_the_full_length() {
        let p = cone(DVec3::ZERO, 0.3, DVec3::Y, 0.1 + 0.2, false).unwrap();
        assert!(matches!(p.shape, Shape::Cylinder { .. }));
        let p = cone(DVec3::ZERO, 0.3, DVec3::Y, 0.2999, false).unwrap();
        let Shape::Cone { cut, .. } = p.shape else { panic!("not a cone") };
        let small = p.base.transform_point3(DVec3::new(0.0, cut, 0.0));
        assert!(small.abs_diff_eq(DVec3::Y, 1e-9), "{small}");
    }

    #[test]
    fn equal_radii_make_a_cylinder_and_equal_ends_are_refused() {
        assert!(matches!(cone(DVec3::ZERO, 1.0, DVec3::Y, 1.0, false).unwrap().shape, Shape::Cylinder { .. }));
        assert_eq!(cone(DVec3::Y, 1.0, DVec3::Y, 0.5, false), Err(ShapeError::SameEnds));
        assert_eq!(cylinder(DVec3::Y, DVec3::Y, 1.0, false), Err(ShapeError::SameEnds));
    }

    #[test]
    fn plane_offset_is_along_the_unit_normal() {
        let p = plane(DVec3::new(0.0, 2.0, 0.0), 1.0).unwrap();
        assert!(p.base.transform_point3(DVec3::ZERO).abs_diff_eq(DVec3::Y, 1e-12));
        assert!(p.base.transform_vector3(DVec3::Y).abs_diff_eq(DVec3::Y, 1e-12));
    }

    #[test]
    fn box_corners_are_sorted() {
        let p = cuboid(DVec3::new(1.0, 1.0, 1.0), DVec3::new(-1.0, 0.0, 3.0)).unwrap();
        let expected = Cuboid { lo: DVec3::new(-1.0, 0.0, 1.0), hi: DVec3::new(1.0, 1.0, 3.0) };
        assert_eq!(p.shape, Shape::Cuboid(Arc::new(expected)));
        assert_eq!(p.base, DAffine3::IDENTITY);
        assert_eq!(cuboid(DVec3::ZERO, DVec3::new(1.0, 0.0, 1.0)), Err(ShapeError::FlatBox(1)));
    }
}
