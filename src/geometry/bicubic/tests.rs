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
    let p = BicubicPatch::new(grid(|_, _| 0.0), 2, 2, 0.0).unwrap();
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
    let p = BicubicPatch::new(pts, 0, 0, 0.0).unwrap();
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

/// The distance from `q` to the nearest of the surface's points on an `n` by `n` grid of
/// (u, v), and that point's (u, v).
fn nearest_sample(p: &BicubicPatch, q: DVec3, n: usize) -> (f64, (f64, f64)) {
    let (mut best, mut at) = (f64::MAX, (0.0, 0.0));
    for i in 0..=n {
        for j in 0..=n {
            let (u, v) = (i as f64 / n as f64, j as f64 / n as f64);
            let d = (p.point(u, v) - q).length();
            if d < best {
                (best, at) = (d, (u, v));
            }
        }
    }
    (best, at)
}

#[test]
fn hits_lie_near_the_surface_and_normals_follow_it() {
    // Fine steps: the triangles stay within a small distance of the true surface.
    let pts = saddle();
    let p = BicubicPatch::new(pts, 5, 5, 0.0).unwrap();
    let mut rng = Rng::new(11);
    let mut found = 0;
    for _ in 0..300 {
        let ray = rng.ray_at_box(&p.bounds().unwrap());
        for c in all_crossings(&p, &ray) {
            let q = ray.at(c.t);
            let (best, at) = nearest_sample(&p, q, 200);
            assert!(best < 0.02, "{best} at {q:?}");
            let n = c.normal.normalize();
            // Unit corner normals this close together blend to nearly unit length.
            assert!(c.normal.length() > 0.5 && n.is_finite(), "{:?}", c.normal);
            assert!(n.dot(unit_normal(&pts, at.0, at.1).unwrap()).abs() > 0.99, "{n:?} at {at:?}");
            found += 1;
        }
    }
    assert!(found > 100, "{found}");
}

#[test]
fn a_patch_has_no_inside() {
    let p = BicubicPatch::new(saddle(), 3, 3, 0.0).unwrap();
    assert!(!p.inside(DVec3::new(1.5, 1.5, 0.0)));
    assert!(!p.inside(DVec3::new(1.5, 1.5, -0.1)));
}

#[test]
fn a_pinched_edge_has_the_worlds_x_for_its_normal() {
    // The whole first row at one point, as at the top of a lid.
    let mut pts = grid(|i, j| (i * j) as f64 * 0.3);
    for p in &mut pts[..4] {
        *p = DVec3::ZERO;
    }
    assert_eq!(unit_normal(&pts, 0.0, 0.3), None);
    assert!(unit_normal(&pts, 0.01, 0.3).is_some());
    let p = BicubicPatch::new(pts, 0, 0, 0.0).unwrap();
    assert!(p.depends_on_placement());
    // One cell: the triangle at the point is degenerate, the other has the point's
    // normal, +x, at its first corner. A ray just beside the point meets nearly +x.
    let near = |p: &BicubicPatch| {
        let q = p.point(0.0, 0.0) * 0.998 + p.point(1.0, 1.0) * 0.001 + p.point(1.0, 0.0) * 0.001;
        let ray = Ray::new(q - DVec3::Z * 5.0, DVec3::Z);
        all_crossings(p, &ray)[0].normal.normalize()
    };
    assert!(near(&p).abs().dot(DVec3::X) > 0.99, "{:?}", near(&p));
    // Placed turned a quarter about z, the normal is still the world's +x: in the
    // patch's own space, the one the turn takes to +x.
    let turn = glam::DMat3::from_rotation_z(std::f64::consts::FRAC_PI_2);
    let n = near(&p.placed(turn));
    assert!((turn * n).abs().dot(DVec3::X) > 0.99, "{n:?}");
    // Without a pinch or a flatness, the placement changes nothing.
    assert!(!BicubicPatch::new(saddle(), 2, 2, 0.0).unwrap().depends_on_placement());
}

#[test]
fn steps_are_capped() {
    let p = BicubicPatch::new(saddle(), 40, 0, 0.0).unwrap();
    assert_eq!(p.u_steps, super::MAX_STEPS);
    assert_eq!(p.triangle_count(), 2 << super::MAX_STEPS);
}

#[test]
fn control_points_must_be_finite() {
    let mut pts = saddle();
    pts[5].y = f64::NAN;
    assert!(BicubicPatch::new(pts, 1, 1, 0.0).is_err());
}

/// A patch curved along v only: its rows rise by `lift` at their inner points, so
/// each row's inner points stand `lift` off the plane of the corners.
fn vault(lift: f64) -> [DVec3; 16] {
    grid(|_, j| if j == 1 || j == 2 { lift } else { 0.0 })
}

#[test]
fn a_flat_patch_with_a_flatness_is_two_triangles() {
    let p = BicubicPatch::new(grid(|_, _| 0.0), 5, 5, 0.01).unwrap();
    assert_eq!(p.triangle_count(), 2);
    // Tilted, still flat.
    let p = BicubicPatch::new(grid(|i, j| 0.3 * i as f64 - 0.2 * j as f64), 4, 3, 1e-6).unwrap();
    assert_eq!(p.triangle_count(), 2);
}

#[test]
fn flatness_halves_both_directions_until_the_control_points_are_near_the_corner_plane() {
    // Lift 1: the whole patch is 1 off its plane. A quarter (de Casteljau at the
    // middle) has rows 0, 1/2, 3/4, 3/4 high at x = 0, 1/2, 1, 3/2, whose inner points
    // lie 3/8 / sqrt(1.5^2 + 0.75^2) = 0.2236 off the quarter's plane; an eighth,
    // 0.0559.
    let cells = |f: f64| BicubicPatch::new(vault(1.0), 3, 3, f).unwrap().triangle_count() / 2;
    assert_eq!(cells(1.5), 1);
    // Not nearer than 1: the test is strict.
    assert_eq!(cells(1.0), 4);
    assert_eq!(cells(0.5), 4);
    assert_eq!(cells(0.2237), 4);
    assert_eq!(cells(0.2236), 16);
    assert_eq!(cells(0.1), 16);
    assert_eq!(cells(0.05), 64);
    // The steps still bound the halving, each direction on its own.
    let p = BicubicPatch::new(vault(1.0), 1, 3, 0.05).unwrap();
    assert_eq!(p.triangle_count(), 2 * 2 * 8);
}

#[test]
fn a_twisted_patch_is_not_flat_though_its_rows_are_straight() {
    // z = 2uv: every row and column is a straight line, the corners are not coplanar.
    let twist = grid(|i, j| 2.0 * (i * j) as f64 / 9.0);
    let cells = |us, vs, f| BicubicPatch::new(twist, us, vs, f).unwrap().triangle_count() / 2;
    // Every quarter's fourth corner is 0.5 above the plane z = 0 at its first corner's
    // height, and the first quarter's plane is that one (the corners next to the first
    // are level): 0.5 away. The other quarters' planes tilt, which brings their points
    // nearer: 1.5 * 0.5 / sqrt(1.5^2 + 0.5^2) = 0.474 for the two next to the first.
    assert_eq!(cells(3, 3, 2.01), 1);
    assert_eq!(cells(3, 3, 0.51), 4);
    assert_eq!(cells(3, 3, 0.5), 3 + 4);
    assert_eq!(cells(3, 3, 0.474), 1 + 3 * 4);
    // With one u step, the v direction is halved on alone.
    assert_eq!(cells(1, 4, 0.1), 32);
}

#[test]
fn flatness_is_measured_where_the_patch_is_placed() {
    let p = BicubicPatch::new(vault(1.0), 3, 3, 0.5).unwrap();
    assert_eq!(p.triangle_count(), 8);
    // Scaled to a third, the lift of 1 is 1/3: flat at once.
    let small = p.placed(glam::DMat3::from_diagonal(DVec3::splat(1.0 / 3.0)));
    assert_eq!(small.triangle_count(), 2);
    // Twice the size: the quarters are 0.447 off, still flat; four times, not.
    assert_eq!(p.placed(glam::DMat3::from_diagonal(DVec3::splat(2.0))).triangle_count(), 8);
    assert_eq!(p.placed(glam::DMat3::from_diagonal(DVec3::splat(4.0))).triangle_count(), 32);
    // Only the size matters: a rotation changes nothing.
    assert_eq!(p.placed(glam::DMat3::from_rotation_z(0.7)).triangle_count(), 8);
    // Without a flatness, the grid is the same wherever the patch is.
    let full = BicubicPatch::new(vault(1.0), 3, 3, 0.0).unwrap();
    assert_eq!(full.placed(glam::DMat3::from_diagonal(DVec3::splat(0.1))).triangle_count(), 128);
}

#[test]
fn a_pinched_first_row_is_measured_against_the_last_row() {
    // The first row at one point: the plane is the one through the point and the
    // last row's ends. A gentle cone rises 0.1 at its middle rows.
    let mut pts = grid(|i, j| if (i == 1 || i == 2) && (j == 1 || j == 2) { 0.1 } else { 0.0 });
    for p in &mut pts[..4] {
        *p = DVec3::new(1.5, 0.0, 0.0);
    }
    assert_eq!(BicubicPatch::new(pts, 3, 3, 0.2).unwrap().triangle_count(), 2);
    // Halved, the quarters at the point lie 0.035 off their planes, the others 0.064.
    assert_eq!(BicubicPatch::new(pts, 3, 3, 0.05).unwrap().triangle_count(), 2 * (2 + 2 * 4));
    assert_eq!(BicubicPatch::new(pts, 3, 3, 1e9).unwrap().triangle_count(), 2);
    // A pinched first column has no such stand-in: the sub-patches along it are never
    // flat, however large the flatness. Each halving leaves two of them at the column
    // and two flat ones beside them, down to the eight of the finest grid there:
    // 2 + 4 + 8 + 8 cells.
    let turned: [DVec3; 16] = std::array::from_fn(|k| {
        let p = pts[4 * (k % 4) + k / 4];
        DVec3::new(p.y, p.x, p.z)
    });
    assert_eq!(BicubicPatch::new(turned, 3, 3, 1e9).unwrap().triangle_count(), 2 * 22);
}

#[test]
fn halving_keeps_the_surface() {
    // The halves' own Bezier surfaces are the patch's halves.
    let pts = saddle();
    let (top, bottom) = super::halve(&pts, 4, 1);
    let (left, right) = super::halve(&pts, 1, 4);
    let at = |net: &[DVec3; 16], u: f64, v: f64| super::blend(net, super::bernstein(u), super::bernstein(v));
    for (u, v) in [(0.0, 0.0), (0.3, 0.8), (1.0, 0.25), (0.6, 1.0)] {
        assert!((at(&top, u, v) - at(&pts, u / 2.0, v)).length() < 1e-12);
        assert!((at(&bottom, u, v) - at(&pts, 0.5 + u / 2.0, v)).length() < 1e-12);
        assert!((at(&left, u, v) - at(&pts, u, v / 2.0)).length() < 1e-12);
        assert!((at(&right, u, v) - at(&pts, u, 0.5 + v / 2.0)).length() < 1e-12);
    }
}

#[test]
fn hits_with_a_flatness_lie_near_the_surface() {
    // Each cell's control points are within the flatness of its plane, and so is the
    // surface over it: the triangles stay within twice that.
    let f = 0.05;
    let p = BicubicPatch::new(saddle(), 8, 8, f).unwrap();
    assert!(p.triangle_count() < 2 << 16, "{}", p.triangle_count());
    let mut rng = Rng::new(5);
    let mut found = 0;
    for _ in 0..200 {
        let ray = rng.ray_at_box(&p.bounds().unwrap());
        for c in all_crossings(&p, &ray) {
            let q = ray.at(c.t);
            let (best, _) = nearest_sample(&p, q, 150);
            assert!(best < 2.0 * f + 0.03, "{best} at {q:?}");
            found += 1;
        }
    }
    assert!(found > 60, "{found}");
}
