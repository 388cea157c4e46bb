use std::sync::Arc;

use glam::DVec3;

use super::{DEFAULT_ACCURACY, Parametric, ParametricParams};
use crate::function::{BinOp, Builder, F1, Function, Op};
use crate::geometry::crossing::{Param, ShapeParamError};
use crate::geometry::isosurface::Container;
use crate::geometry::{Aabb, Interval, Ray};

fn arg(i: u8) -> Arc<Function> {
    let mut b = Builder::default();
    b.push(Op::Arg(i));
    Arc::new(b.finish(2))
}

fn constant(c: f64) -> Arc<Function> {
    let mut b = Builder::default();
    b.push(Op::Const(c));
    Arc::new(b.finish(2))
}

/// f1(u) * f2(v), or f1(u) alone.
fn product(f1: F1, a: u8, f2: Option<(F1, u8)>) -> Arc<Function> {
    let mut b = Builder::default();
    b.push(Op::Arg(a));
    b.push(Op::F1(f1));
    if let Some((f2, a2)) = f2 {
        b.push(Op::Arg(a2));
        b.push(Op::F1(f2));
        b.push(Op::Bin(BinOp::Mul));
    }
    Arc::new(b.finish(2))
}

fn params(functions: [Arc<Function>; 3], uv_min: (f64, f64), uv_max: (f64, f64)) -> ParametricParams {
    ParametricParams {
        functions,
        uv_min,
        uv_max,
        container: Container::Box(Aabb::new(DVec3::splat(-2.0), DVec3::splat(2.0))),
        max_gradient: 1.0,
        accuracy: DEFAULT_ACCURACY,
        precompute: None,
    }
}

#[test]
fn a_flat_patch_is_hit_where_it_lies() {
    // (u, v, 0.5) for u, v in [-1, 1].
    let p = Parametric::new(params([arg(0), arg(1), constant(0.5)], (-1.0, -1.0), (1.0, 1.0))).unwrap();
    let ray = Ray::new(DVec3::new(0.3, -0.2, -3.0), DVec3::new(0.0, 0.0, 2.0));
    let hit = p.first_hit(&ray, Interval::RAY).unwrap();
    // The hit is the entry of a box of size below the accuracy around the surface.
    assert!((hit.t - 3.5 / 2.0).abs() <= DEFAULT_ACCURACY / 2.0, "{hit:?}");
    assert!((hit.normal.normalize() - DVec3::Z).length() < 1e-9, "{hit:?}");
    // Outside the patch there is nothing.
    assert!(p.first_hit(&Ray::new(DVec3::new(1.3, 0.0, -3.0), DVec3::Z), Interval::RAY).is_none());
    assert!(!p.inside(DVec3::new(0.0, 0.0, 0.5)));
}

#[test]
fn a_sphere_is_hit_on_both_sides() {
    // (cos u cos v, sin v, sin u cos v): the unit sphere.
    let f =
        [product(F1::Cos, 0, Some((F1::Cos, 1))), product(F1::Sin, 1, None), product(F1::Sin, 0, Some((F1::Cos, 1)))];
    let half = std::f64::consts::FRAC_PI_2;
    let p = Parametric::new(params(f, (0.0, -half), (std::f64::consts::TAU, half))).unwrap();
    let ray = Ray::new(DVec3::new(0.2, 0.1, -4.0), DVec3::Z);
    let hit = p.first_hit(&ray, Interval::RAY).unwrap();
    let expected = 4.0 - (1.0f64 - 0.05).sqrt();
    assert!((hit.t - expected).abs() < 2e-3, "{hit:?} vs {expected}");
    // The tangents' cross product is consistent, pointing out or in everywhere.
    let n = hit.normal.normalize();
    assert!(n.dot(ray.at(hit.t)).abs() > 0.99, "{n:?}");
    let mut all = Vec::new();
    p.crossings(&ray, Interval::RAY, &mut all);
    assert_eq!(all.len(), 2, "{all:?}");
    assert!((all[1].t - (4.0 + (1.0f64 - 0.05).sqrt())).abs() < 2e-3, "{all:?}");
}

#[test]
fn parameters_are_checked() {
    let bad = Parametric::new(ParametricParams {
        max_gradient: 0.0,
        ..params([arg(0), arg(1), constant(0.0)], (0.0, 0.0), (1.0, 1.0))
    })
    .unwrap_err();
    assert_eq!(bad, ShapeParamError::NotPositive { param: Param::Named("max_gradient"), value: 0.0 });
}
