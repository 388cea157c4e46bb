use glam::DVec3;

use super::{Triangle, WatertightRay, intersect_triangle};
use crate::geometry::crossing::{Param, ShapeParamError};
use crate::geometry::testkit::Rng;
use crate::geometry::{Interval, Ray};

fn random_point(rng: &mut Rng, size: f64) -> DVec3 {
    DVec3::new(rng.range(-size, size), rng.range(-size, size), rng.range(-size, size))
}

#[test]
fn a_hit_has_its_distance_and_weights() {
    let (p0, p1, p2) = (DVec3::ZERO, DVec3::X, DVec3::Y);
    let ray = Ray::new(DVec3::new(0.25, 0.5, -2.0), DVec3::new(0.0, 0.0, 4.0));
    let hit = intersect_triangle(&ray, p0, p1, p2).unwrap();
    assert_eq!(hit.t, 0.5);
    assert!((hit.weights - DVec3::new(0.25, 0.25, 0.5)).length() < 1e-15);
    // From behind, and along -z, it is the same hit.
    let back = Ray::new(DVec3::new(0.25, 0.5, 2.0), DVec3::new(0.0, 0.0, -4.0));
    assert_eq!(intersect_triangle(&back, p0, p1, p2).unwrap().t, 0.5);
    assert!(intersect_triangle(&Ray::new(DVec3::new(0.75, 0.5, -2.0), DVec3::Z), p0, p1, p2).is_none());
    assert!(intersect_triangle(&Ray::new(DVec3::new(0.2, 0.2, -2.0), DVec3::ZERO), p0, p1, p2).is_none());
    // A ray in the triangle's plane meets no area.
    assert!(intersect_triangle(&Ray::new(DVec3::new(-1.0, 0.2, 0.0), DVec3::X), p0, p1, p2).is_none());
}

#[test]
fn edges_and_corners_are_hits() {
    let (p0, p1, p2) = (DVec3::ZERO, DVec3::X, DVec3::Y);
    for target in [DVec3::new(0.5, 0.0, 0.0), DVec3::new(0.5, 0.5, 0.0), DVec3::ZERO, DVec3::X] {
        let ray = Ray::new(target - DVec3::Z, DVec3::Z);
        assert!(intersect_triangle(&ray, p0, p1, p2).is_some(), "{target:?}");
    }
}

#[test]
fn random_hits_lie_on_the_triangle() {
    let mut rng = Rng::new(31);
    for _ in 0..20_000 {
        let size = 10f64.powf(rng.range(-3.0, 3.0));
        let corners = [random_point(&mut rng, size), random_point(&mut rng, size), random_point(&mut rng, size)];
        let Ok(tri) = Triangle::new(corners[0], corners[1], corners[2]) else { continue };
        let origin = random_point(&mut rng, 3.0 * size);
        let w = [rng.range(-0.2, 1.0), rng.range(0.0, 1.0), rng.range(0.0, 1.0)];
        let w = w.map(|x| x / (w[0] + w[1] + w[2]));
        let target = corners[0] * w[0] + corners[1] * w[1] + corners[2] * w[2];
        let ray = Ray::new(origin, (target - origin) * rng.range(0.2, 5.0));
        let mut out = Vec::new();
        tri.crossings(&ray, Interval::new(f64::NEG_INFINITY, f64::INFINITY), &mut out);
        let n = tri.normal().normalize();
        let inside = w.iter().all(|&x| x >= 0.0);
        for c in &out {
            let p = ray.at(c.t);
            assert!((p - corners[0]).dot(n).abs() <= 1e-9 * size, "off the plane");
            let hit = intersect_triangle(&ray, corners[0], corners[1], corners[2]).unwrap();
            assert!(hit.weights.min_element() >= -1e-9 && (hit.weights.element_sum() - 1.0).abs() < 1e-9);
            let back = corners[0] * hit.weights.x + corners[1] * hit.weights.y + corners[2] * hit.weights.z;
            assert!((back - p).length() <= 1e-9 * size);
        }
        // Clear insiders and outsiders agree with the weights the ray was aimed by.
        let margin = w.iter().all(|&x| x.abs() > 0.01);
        if margin {
            assert_eq!(out.len(), usize::from(inside), "{corners:?} {ray:?} {w:?}");
        }
        assert!(!tri.inside(target));
    }
}

/// A jittered grid of triangles sharing corners: every ray through the square hits at
/// least one of them, never zero (no cracks), including rays aimed at the shared edges
/// and corners.
#[test]
fn a_shared_edge_lets_no_ray_through() {
    let mut rng = Rng::new(8);
    let n = 8;
    let mut grid = vec![vec![DVec3::ZERO; n + 1]; n + 1];
    for (i, row) in grid.iter_mut().enumerate() {
        for (j, p) in row.iter_mut().enumerate() {
            let jitter = |r: &mut Rng, k: usize| if k == 0 || k == n { 0.0 } else { r.range(-0.3, 0.3) };
            let (x, y) = (i as f64 + jitter(&mut rng, i), j as f64 + jitter(&mut rng, j));
            *p = DVec3::new(x, y, rng.range(-0.5, 0.5)) * 0.1;
        }
    }
    let mut tris = Vec::new();
    for i in 0..n {
        for j in 0..n {
            tris.push([grid[i][j], grid[i + 1][j], grid[i + 1][j + 1]]);
            tris.push([grid[i][j], grid[i + 1][j + 1], grid[i][j + 1]]);
        }
    }
    let mut aims: Vec<DVec3> = Vec::new();
    for t in &tris {
        aims.extend(t.iter().copied());
        aims.push((t[0] + t[1]) * 0.5);
        aims.push((t[1] + t[2]) * 0.5);
        aims.push((t[0] + t[2]) * 0.5);
    }
    for _ in 0..20_000 {
        aims.push(DVec3::new(rng.range(0.01, 0.79), rng.range(0.01, 0.79), 0.0));
    }
    for aim in aims {
        if aim.x <= 0.0 || aim.y <= 0.0 || aim.x >= 0.8 || aim.y >= 0.8 {
            continue;
        }
        let origin = DVec3::new(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0), -3.0);
        // Aim at the point of the surface above or below `aim`: find the z where the
        // vertical line through it meets the mesh, then shoot there from `origin`.
        let vertical = WatertightRay::new(&Ray::new(DVec3::new(aim.x, aim.y, -10.0), DVec3::Z)).unwrap();
        let Some(z) = tris.iter().find_map(|t| vertical.hit(t[0], t[1], t[2])).map(|h| h.t - 10.0) else {
            panic!("vertical ray through {aim:?} found a crack");
        };
        let target = DVec3::new(aim.x, aim.y, z);
        let ray = WatertightRay::new(&Ray::new(origin, target - origin)).unwrap();
        assert!(tris.iter().any(|t| ray.hit(t[0], t[1], t[2]).is_some()), "ray at {target:?} found a crack");
    }
}

#[test]
fn degenerate_triangles_are_refused() {
    let e = Err(ShapeParamError::DegenerateTriangle);
    assert_eq!(Triangle::new(DVec3::ZERO, DVec3::X, DVec3::X * 2.0), e);
    assert_eq!(Triangle::new(DVec3::ZERO, DVec3::ZERO, DVec3::Y), e);
    assert_eq!(Triangle::new(DVec3::ONE * 0.1, DVec3::ONE * 0.2, DVec3::ONE * 0.3), e);
    assert_eq!(
        Triangle::new(DVec3::ZERO, DVec3::new(f64::NAN, 0.0, 0.0), DVec3::Y),
        Err(ShapeParamError::NotFinite { param: Param::Point(1) })
    );
    // Tiny and thin are not degenerate.
    assert!(Triangle::new(DVec3::ZERO, DVec3::X * 1e-11, DVec3::Y * 1e-11).is_ok());
    assert!(Triangle::new(DVec3::ZERO, DVec3::X, DVec3::new(0.5, 1e-9, 0.0)).is_ok());
    assert_eq!(ShapeParamError::NotFinite { param: Param::Point(1) }.to_string(), "point 2 is not a finite number");
}
