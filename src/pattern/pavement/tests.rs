use super::*;

fn squares(tiles: u32, pattern: u32) -> Pavement {
    Pavement { sides: 4, tiles, pattern, ..Pavement::default() }
}

fn at(x: f64, z: f64) -> DVec3 {
    DVec3::new(x, -0.7, z)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

/// The sizes of the tiles that lie wholly inside an n x n block of cells.
fn tile_sizes(tiling: &Polyomino, n: i64) -> Vec<usize> {
    let mut seen = vec![false; (n * n) as usize];
    let mut sizes = Vec::new();
    for start in 0..n * n {
        if seen[start as usize] {
            continue;
        }
        let (mut stack, mut size, mut inside) = (vec![(start % n, start / n)], 0, true);
        seen[start as usize] = true;
        while let Some((i, j)) = stack.pop() {
            size += 1;
            let open = [
                (!tiling.top(i, j), (i, j + 1)),
                (!tiling.right(i, j), (i + 1, j)),
                (!tiling.top(i, j - 1), (i, j - 1)),
                (!tiling.right(i - 1, j), (i - 1, j)),
            ];
            for (open, (a, b)) in open {
                if !open {
                    continue;
                }
                if !(0..n).contains(&a) || !(0..n).contains(&b) {
                    inside = false;
                    continue;
                }
                let k = (b * n + a) as usize;
                if !seen[k] {
                    seen[k] = true;
                    stack.push((a, b));
                }
            }
        }
        if inside {
            sizes.push(size);
        }
    }
    sizes
}

#[test]
fn every_square_tiling_is_made_of_its_polyomino() {
    for (t, tilings) in SQUARES.iter().enumerate() {
        assert_eq!(pattern_count(4, t as u32 + 1), Some(tilings.len() as u32));
        for (k, tiling) in tilings.iter().enumerate() {
            let cells = usize::from(tiling.width) * usize::from(tiling.height);
            assert_eq!(tiling.edges.len(), cells, "{} cells, pattern {}", t + 1, k + 1);
            assert!(tiling.edges.iter().all(|c| (b'0'..=b'3').contains(c)));
            let sizes = tile_sizes(tiling, 30);
            assert!(sizes.len() > 20 && sizes.iter().all(|&s| s == t + 1), "{} cells, pattern {}", t + 1, k + 1);
        }
    }
}

#[test]
fn a_single_square_rises_half_a_cell_to_its_edges() {
    let p = squares(1, 1);
    assert!(close(p.value(at(0.5, 0.5)), 0.0));
    assert!(close(p.value(at(3.25, -1.5)), 0.5));
    assert!(close(p.value(at(0.5, 0.95)), 0.9));
    // Convex corners: square, cut at 45 degrees, rounded about the centre.
    let q = at(0.3, 0.35);
    assert!(close(p.value(q), 0.4));
    assert!(close(Pavement { exterior: 1, ..p }.value(q), 2.0 - 2.0 * 0.65));
    let r = at(0.2, 0.3);
    assert!(close(Pavement { exterior: 2, ..p }.value(r), (2.0 * 0.3f64.hypot(0.2)).min(1.0)));
}

#[test]
fn dominoes_join_without_an_edge() {
    // Tiling 2: vertical 1 x 2 dominoes; the cells meet at z = 1 with no edge.
    let p = squares(2, 1);
    assert!(close(p.value(at(0.5, 0.99)), 0.0));
    assert!(close(p.value(at(0.5, 1.95)), 0.9));
    assert!(close(p.value(at(0.5, 0.05)), 0.9));
}

#[test]
fn a_turning_cell_follows_form_and_its_concave_corner_interior() {
    // Tiling 3, pattern 2 (L trominoes): cell (2, 0) has edges right and below, the tile
    // turning round its top-left corner; (0.25, 0.75) lies 0.25 from that corner both ways.
    let p = |form, interior| Pavement { form, interior, ..squares(3, 2) };
    let q = at(2.25, 0.75);
    let r = 0.25f64.hypot(0.25);
    assert!(close(p(0, 0).value(q), 0.5));
    assert!(close(p(1, 0).value(q), (2.0 * 0.5 - 1.0f64).abs()));
    assert!(close(p(2, 0).value(q), (2.0 * r - 1.0).abs()));
    // form 3 leaves the corner to interior: square, cut, round.
    assert!(close(p(3, 0).value(q), 0.5));
    assert!(close(p(3, 1).value(q), 0.0));
    assert!(close(p(3, 2).value(q), 1.0 - 2.0 * r));
    // Any other form acts like 3.
    assert_eq!(p(-4, 2).value(q), p(3, 2).value(q));
}

#[test]
fn odd_points_and_settings_do_not_panic() {
    let odd = [0.0, -0.0, 0.3, -7.6, 1e300, -1e300, f64::INFINITY, f64::NAN];
    for sides in [0, 3, 4, 6, 99] {
        for tiles in 0..8 {
            for pattern in [0, 1, 2, 35, 36, u32::MAX] {
                let p = Pavement { sides, tiles, pattern, form: 2, interior: 1, exterior: 2 };
                for &x in &odd {
                    for &z in &odd {
                        let v = p.value(at(x, z));
                        assert!(v.is_nan() || (0.0..=1.0).contains(&v));
                    }
                }
            }
        }
    }
}
