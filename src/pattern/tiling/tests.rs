use super::*;

const SQRT3: f64 = 1.732_050_807_568_877_2;

fn at(x: f64, z: f64) -> DVec3 {
    DVec3::new(x, 0.3, z)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

/// Twice the signed area of a polygon.
fn doubled_area(corners: &[[f64; 2]]) -> f64 {
    let n = corners.len();
    (0..n).map(|i| corners[i][0] * corners[(i + 1) % n][1] - corners[(i + 1) % n][0] * corners[i][1]).sum()
}

#[test]
fn tiles_fill_their_cell_exactly() {
    for (n, layout) in layouts::LAYOUTS.iter().enumerate() {
        let cell = (layout.a[0] * layout.b[1] - layout.b[0] * layout.a[1]).abs();
        let tiles: f64 = layout.tiles.iter().map(|t| doubled_area(t.corners) / 2.0).sum();
        assert!((tiles - cell).abs() < 1e-9, "tiling {}: tiles {tiles}, cell {cell}", n + 1);
        for t in layout.tiles {
            assert!(doubled_area(t.corners) > 0.0, "tiling {}: corners go clockwise", n + 1);
            assert!(t.kind < layout.kinds && !t.bevel.is_empty());
            assert!(t.bevel.len() == 1 || t.bevel.len() == t.corners.len());
        }
    }
}

#[test]
fn squares_rise_linearly_from_the_centre() {
    // Unit squares, bevel half a side: 0 at the centre, 1 on the edges.
    assert!(close(tiling(1, at(0.5, 0.5)), 0.0));
    assert!(close(tiling(1, at(0.5, 0.25)), 0.5));
    assert!(close(tiling(1, at(3.1, -7.5)), 0.8));
    assert!(close(tiling(1, at(2.0, 0.5)), 1.0));
}

#[test]
fn each_kind_has_its_own_range() {
    // Triangles: up 0..1/2, down 1/2..1; the centroids are the bottoms.
    assert!(close(tiling(3, at(0.5, SQRT3 / 6.0)), 0.0));
    assert!(close(tiling(3, at(1.0, SQRT3 / 3.0)), 0.5));
    // Hexagons and triangles: the hexagon at (0.5, sqrt3/2) is kind 2 of 3, bevelled over
    // the triangles' inradius only, so its middle is flat at 2/3.
    assert!(close(tiling(9, at(0.5, SQRT3 / 2.0)), 2.0 / 3.0));
    assert!(close(tiling(9, at(0.5, 0.1)), (2.0 + 1.0 - 0.1 * 2.0 * SQRT3) / 3.0));
    // A square ringed by rectangles: square 0, horizontal 1, vertical 2.
    assert!(close(tiling(11, at(1.5, 1.5)), 0.0));
    assert!(close(tiling(11, at(2.0, 0.5)), 1.0 / 3.0));
    assert!(close(tiling(11, at(0.5, 1.0)), 2.0 / 3.0));
}

#[test]
fn out_of_range_numbers_read_as_the_square_tiling() {
    for p in [at(0.2, 0.7), at(-3.3, 1.1)] {
        assert_eq!(tiling(0, p), tiling(1, p));
        assert_eq!(tiling(99, p), tiling(1, p));
    }
}

#[test]
fn values_stay_in_range_and_odd_points_do_not_panic() {
    for n in 0..=TILING_COUNT + 1 {
        for i in 0..200 {
            let v = tiling(n, at(i as f64 * 0.173 - 17.0, i as f64 * -0.291 + 23.0));
            assert!((0.0..=1.0).contains(&v), "tiling {n}: {v}");
        }
        for p in [at(f64::NAN, 0.0), at(f64::INFINITY, 1.0), at(1e300, -1e300), at(-1e18, 3.0)] {
            let _ = tiling(n, p);
        }
    }
}
