use glam::{DVec2, DVec3};

use super::Polygon;
use crate::geometry::crossing::{Param, ShapeParamError};
use crate::geometry::testkit::Rng;
use crate::geometry::{Interval, Ray};

fn flat(points: &[(f64, f64)]) -> Vec<DVec3> {
    points.iter().map(|&(x, y)| DVec3::new(x, y, 0.0)).collect()
}

/// Whether a ray straight down the z axis at (x, y) hits the polygon.
fn hits(p: &Polygon, x: f64, y: f64) -> bool {
    let mut out = Vec::new();
    p.crossings(&Ray::new(DVec3::new(x, y, -5.0), DVec3::Z), Interval::RAY, &mut out);
    assert!(out.len() <= 1);
    out.iter().for_each(|c| assert!((c.t - 5.0).abs() < 1e-12));
    !out.is_empty()
}

#[test]
fn the_letter_p_from_the_manual_has_its_hole() {
    let p = Polygon::new(&flat(&[
        (0.0, 0.0),
        (0.0, 6.0),
        (4.0, 6.0),
        (4.0, 3.0),
        (1.0, 3.0),
        (1.0, 0.0),
        (0.0, 0.0),
        (1.0, 4.0),
        (1.0, 5.0),
        (3.0, 5.0),
        (3.0, 4.0),
        (1.0, 4.0),
    ]))
    .unwrap();
    assert!(!p.auto_closed);
    assert_eq!(p.edges.len(), 10);
    assert!(hits(&p, 0.5, 0.5) && hits(&p, 3.5, 5.5) && hits(&p, 0.5, 4.5) && hits(&p, 3.5, 4.5));
    assert!(!hits(&p, 2.0, 4.5), "the hole");
    assert!(!hits(&p, 2.0, 1.0), "outside the stem");
    assert!(!hits(&p, -0.5, 1.0));
}

#[test]
fn overlapping_sub_polygons_cut_holes_where_an_even_number_overlap() {
    // The manual's 28-point example: a large triangle, three small triangles inside it
    // (holes), three small triangles outside it, all closed.
    let mut pts = Vec::new();
    for tri in [
        [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)],
        [(0.3, 0.7), (0.4, 0.7), (0.3, 0.8)],
        [(0.5, 0.5), (0.6, 0.5), (0.5, 0.6)],
        [(0.7, 0.3), (0.8, 0.3), (0.7, 0.4)],
        [(0.5, 0.2), (0.6, 0.2), (0.5, 0.3)],
        [(0.2, 0.5), (0.3, 0.5), (0.2, 0.6)],
        [(0.1, 0.1), (0.2, 0.1), (0.1, 0.2)],
    ] {
        pts.extend_from_slice(&tri);
        pts.push(tri[0]);
    }
    let p = Polygon::new(&flat(&pts)).unwrap();
    assert_eq!(p.edges.len(), 21);
    assert!(hits(&p, 0.05, 0.05) && hits(&p, 0.4, 0.3));
    assert!(!hits(&p, 0.12, 0.12), "hole #3");
    assert!(!hits(&p, 0.52, 0.22), "hole #1");
    // The small triangles beyond the hypotenuse x + y = 1 lie outside the big one, so
    // they are filled.
    assert!(hits(&p, 0.72, 0.32) && hits(&p, 0.32, 0.72) && hits(&p, 0.52, 0.52));
    assert!(!hits(&p, 0.8, 0.8));
}

#[test]
fn an_open_polygon_is_closed_and_flagged() {
    let p = Polygon::new(&flat(&[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)])).unwrap();
    assert!(p.auto_closed);
    assert_eq!(p.edges.len(), 3);
    assert!(hits(&p, 0.2, 0.2) && !hits(&p, 0.6, 0.6));
    // Closed first, then an open second sub-polygon.
    let p = Polygon::new(&flat(&[(0.0, 0.0), (4.0, 0.0), (0.0, 4.0), (0.0, 0.0), (1.0, 1.0), (2.0, 1.0), (1.0, 2.0)]))
        .unwrap();
    assert!(p.auto_closed);
    assert!(!hits(&p, 1.2, 1.2) && hits(&p, 0.5, 0.2));
}

#[test]
fn parameters_are_checked() {
    assert_eq!(Polygon::new(&flat(&[(0.0, 0.0), (1.0, 0.0)])), Err(ShapeParamError::TooFewPoints { found: 2 }));
    assert_eq!(Polygon::new(&flat(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)])), Err(ShapeParamError::CollinearPolygon));
    assert_eq!(Polygon::new(&flat(&[(1.0, 1.0), (1.0, 1.0), (1.0, 1.0)])), Err(ShapeParamError::CollinearPolygon));
    // The first three points set the plane; the mistyped fourth is the one named.
    let mut off = flat(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.0, 0.0)]);
    off[3].z = 1e-6;
    assert_eq!(Polygon::new(&off), Err(ShapeParamError::PointOffPlane { param: Param::Point(3), distance: 1e-6 }));
    off[3].z = 1e-12;
    assert!(Polygon::new(&off).is_ok(), "rounding-sized offsets are in the plane");
    off[2].y = f64::NAN;
    assert_eq!(Polygon::new(&off), Err(ShapeParamError::NotFinite { param: Param::Point(2) }));
    assert_eq!(
        ShapeParamError::PointOffPlane { param: Param::Point(2), distance: 1e-6 }.to_string(),
        "point 3 lies 0.000001 off the plane of the polygon's other points"
    );
}

#[test]
fn random_convex_polygons_in_random_planes() {
    let mut rng = Rng::new(12);
    for _ in 0..300 {
        // A regular-ish convex polygon around the origin, then placed in 3D.
        let n = rng.next_u64() as usize % 6 + 3;
        let mut angles: Vec<f64> = (0..n).map(|_| rng.range(0.0, std::f64::consts::TAU)).collect();
        angles.sort_by(f64::total_cmp);
        let ring: Vec<DVec2> = angles.iter().map(|a| DVec2::new(a.cos(), a.sin())).collect();
        let normal = rng.direction();
        let u = normal.any_orthonormal_vector();
        let v = normal.cross(u);
        let centre = DVec3::new(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0));
        let to_3d = |q: DVec2| centre + u * q.x + v * q.y;
        let mut points: Vec<DVec3> = ring.iter().map(|&q| to_3d(q)).collect();
        points.push(points[0]);
        let Ok(poly) = Polygon::new(&points) else { continue };
        assert!(!poly.auto_closed);
        for _ in 0..100 {
            let q = DVec2::new(rng.range(-1.2, 1.2), rng.range(-1.2, 1.2));
            // Signed distances to each edge line, positive inside the convex ring.
            let inside_by = ring
                .iter()
                .zip(ring.iter().cycle().skip(1))
                .map(|(&a, &b)| (b - a).perp_dot(q - a) / (b - a).length())
                .fold(f64::INFINITY, f64::min);
            let origin = to_3d(q) + rng.direction() * 4.0;
            let ray = Ray::new(origin, (to_3d(q) - origin) * rng.range(0.5, 2.0));
            let mut out = Vec::new();
            poly.crossings(&ray, Interval::new(f64::NEG_INFINITY, f64::INFINITY), &mut out);
            for c in &out {
                assert!((ray.at(c.t) - centre).dot(normal).abs() < 1e-9);
            }
            if inside_by.abs() > 1e-9 {
                assert_eq!(out.len(), usize::from(inside_by > 0.0), "{q:?} {inside_by}");
            }
        }
    }
}
