use glam::DVec3;

use super::{BicubicPatch, unit_normal};
use crate::geometry::testkit::{Rng, Solid, all_crossings};
use crate::geometry::{Aabb, Crossing, Interval, Ray};

impl Solid for BicubicPatch {
    fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        BicubicPatch::crossings(self, ray, range, out);
    }
    fn inside(&self, p: DVec3) -> bool {
        BicubicPatch::inside(self, p)
    }
    fn bounds(&self) -> Option<Aabb> {
        BicubicPatch::bounds(self)
    }
    fn surface_error(&self, _p: DVec3) -> f64 {
        0.0
    }
}

/// Points `<j, i, z(i, j)>` on a 4x4 grid, row i.
fn grid(z: impl Fn(usize, usize) -> f64) -> [DVec3; 16] {
    std::array::from_fn(|k| DVec3::new((k % 4) as f64, (k / 4) as f64, z(k / 4, k % 4)))
}

/// The saddle of the POV-Ray manual's example: corners lifted and lowered.
fn saddle() -> [DVec3; 16] {
    grid(|i, j| match (i, j) {
        (0, 0) | (3, 0) => 2.0,
        (0, 3) | (3, 3) => -2.0,
        _ => 0.0,
    })
}

#[test]
fn a_flat_patch_is_its_plane() {
    let p = BicubicPatch::new(grid(|_, _| 0.0), 2, 2).unwrap();
    assert_eq!(p.triangle_count(), 32);
    let ray = Ray::new(DVec3::new(1.2, 0.7, -5.0), DVec3::new(0.0, 0.0, 2.0));
    let hits = all_crossings(&p, &ray);
    assert_eq!(hits.len(), 1, "{hits:?}");
    assert!((hits[0].t - 2.5).abs() < 1e-12);
    assert!((hits[0].normal.normalize().abs() - DVec3::Z).length() < 1e-12);
    // Outside the square: no hit.
    assert!(all_crossings(&p, &Ray::new(DVec3::new(3.5, 1.0, -5.0), DVec3::Z)).is_empty());
}

#[test]
fn the_corners_are_control_points_and_the_edges_bezier_curves() {
    let pts = saddle();
    let p = BicubicPatch::new(pts, 0, 0).unwrap();
    assert_eq!(p.point(0.0, 0.0), pts[0]);
    assert_eq!(p.point(0.0, 1.0), pts[3]);
    assert_eq!(p.point(1.0, 0.0), pts[12]);
    assert_eq!(p.point(1.0, 1.0), pts[15]);
    // Along the first row, a cubic Bezier curve: at t = 1/2 it is (P0 + 3P1 + 3P2 + P3)/8.
    let mid = (pts[0] + 3.0 * pts[1] + 3.0 * pts[2] + pts[3]) / 8.0;
    assert!((p.point(0.0, 0.5) - mid).length() < 1e-15);
    // With no steps, two triangles.
    assert_eq!(p.triangle_count(), 2);
}

#[test]
fn hits_lie_near_the_surface_and_normals_follow_it() {
    // Fine steps: the triangles stay within a small distance of the true surface.
    let pts = saddle();
    let p = BicubicPatch::new(pts, 5, 5).unwrap();
    let mut rng = Rng::new(11);
    let mut found = 0;
    for _ in 0..300 {
        let ray = rng.ray_at_box(&p.bounds().unwrap());
        for c in all_crossings(&p, &ray) {
            let q = ray.at(c.t);
            // The nearest grid sample of the surface, searched finely.
            let (mut best, mut at) = (f64::MAX, (0.0, 0.0));
            for i in 0..=200 {
                for j in 0..=200 {
                    let (u, v) = (i as f64 / 200.0, j as f64 / 200.0);
                    let d = (p.point(u, v) - q).length();
                    if d < best {
                        (best, at) = (d, (u, v));
                    }
                }
            }
            assert!(best < 0.02, "{best} at {q:?}");
            let n = c.normal.normalize();
            // Unit corner normals this close together blend to nearly unit length.
            assert!(c.normal.length() > 0.5 && n.is_finite(), "{:?}", c.normal);
            assert!(n.dot(unit_normal(&pts, at.0, at.1)).abs() > 0.99, "{n:?} at {at:?}");
            found += 1;
        }
    }
    assert!(found > 100, "{found}");
}

#[test]
fn a_patch_has_no_inside() {
    let p = BicubicPatch::new(saddle(), 3, 3).unwrap();
    assert!(!p.inside(DVec3::new(1.5, 1.5, 0.0)));
    assert!(!p.inside(DVec3::new(1.5, 1.5, -0.1)));
}

#[test]
fn a_pinched_edge_still_has_normals() {
    // The whole first row at one point, as at the top of a lid.
    let mut pts = grid(|i, _| i as f64);
    for p in &mut pts[..4] {
        *p = DVec3::ZERO;
    }
    let n = unit_normal(&pts, 0.0, 0.3);
    assert!(n.is_finite() && (n.length() - 1.0).abs() < 1e-12, "{n:?}");
}

#[test]
fn steps_are_capped() {
    let p = BicubicPatch::new(saddle(), 40, 0).unwrap();
    assert_eq!(p.u_steps, super::MAX_STEPS);
    assert_eq!(p.triangle_count(), 2 << super::MAX_STEPS);
}

#[test]
fn control_points_must_be_finite() {
    let mut pts = saddle();
    pts[5].y = f64::NAN;
    assert!(BicubicPatch::new(pts, 1, 1).is_err());
}
