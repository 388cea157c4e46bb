//! The block patterns, which pick an entry of a list by index.
//!
//! ```pov
//! pigment { checker C0, C1 }            // 2 entries
//! pigment { hexagon C0, C1, C2 }        // 3
//! pigment { brick C0, C1 brick_size <8, 3, 4.5> mortar 0.5 }   // 2: mortar, brick
//! pigment { square C0, C1, C2, C3 }     // 4
//! pigment { triangular C0, ..., C5 }    // 6
//! pigment { cubic C0, ..., C5 }         // 6: +x, +y, +z, -x, -y, -z
//! ```
//!
//! Layouts were read back from POV-Ray 3.7 renders (see `tools/pattern-probe/README.md`).

use glam::DVec3;

/// `sqrt(3) / 2`, the height of a unit equilateral triangle.
const HALF_SQRT3: f64 = 0.866_025_403_784_438_6;

/// `checker`: `(floor(x + 1e-10) + floor(y + 1e-10) + floor(z + 1e-10)) mod 2`.
pub fn checker(p: DVec3) -> usize {
    let c = (p + DVec3::splat(1e-10)).floor();
    ((c.x + c.y + c.z).rem_euclid(2.0)) as usize & 1
}

/// `brick`: 0 in the mortar, 1 in a brick. Rows of height `size.y`; odd rows shift by half a
/// brick along x and z. The point is first shifted by `mortar` plus a small tolerance, so the
/// mortar lies just below and behind each integer multiple of the brick size.
pub fn brick(p: DVec3, size: DVec3, mortar: f64) -> usize {
    let q = p + DVec3::splat(mortar + BRICK_TOLERANCE);
    if fract(q.y / size.y) <= mortar / size.y {
        return 0;
    }
    let odd_row = fract(q.y / size.y * 0.5) > 0.5;
    let shift = if odd_row { 0.5 } else { 0.0 };
    if fract(q.x / size.x + shift) <= mortar / size.x {
        return 0;
    }
    if fract(q.z / size.z + 0.5 - shift) <= mortar / size.z {
        return 0;
    }
    1
}

/// POV-Ray's shift of the brick grid beyond the mortar width.
const BRICK_TOLERANCE: f64 = 1e-6;

/// `hexagon`: hexagons of side 1 in the xz plane, corners on the x axis. Index 0 is centred at
/// the origin, 1 at `(0, sqrt 3)`, 2 at `(1.5, sqrt 3 / 2)`.
pub fn hexagon(p: DVec3) -> usize {
    // Axial coordinates on the basis a = (1.5, sqrt3/2), b = (0, sqrt3).
    let q = p.x / 1.5;
    let r = p.z / (2.0 * HALF_SQRT3) - p.x / 3.0;
    let (q, r) = cube_round(q, r);
    (r - q).rem_euclid(3.0) as usize
}

/// The nearest hexagon centre in axial coordinates (cube rounding).
fn cube_round(q: f64, r: f64) -> (f64, f64) {
    let s = -q - r;
    let (mut rq, mut rr, rs) = (q.round(), r.round(), s.round());
    let (dq, dr, ds) = ((rq - q).abs(), (rr - r).abs(), (rs - s).abs());
    if dq > dr && dq > ds {
        rq = -rr - rs;
    } else if dr > ds {
        rr = -rq - rs;
    }
    (rq, rr)
}

/// `square`: unit squares in the xz plane with four entries, period 2 along both axes.
pub fn square(p: DVec3) -> usize {
    let ix = p.x.floor().rem_euclid(2.0) as usize;
    let iz = p.z.floor().rem_euclid(2.0) as usize;
    [[0, 3], [1, 2]][iz & 1][ix & 1]
}

/// `triangular`: equilateral triangles of side 1 in the xz plane with six entries; strips of
/// height `sqrt 3 / 2` along z, the odd strips shifted by half a side.
pub fn triangular(p: DVec3) -> usize {
    let strip = (p.z / HALF_SQRT3).floor();
    let t = p.z / HALF_SQRT3 - strip;
    let odd = strip.rem_euclid(2.0) == 1.0;
    let xs = if odd { p.x - 0.5 } else { p.x };
    let k = xs.floor();
    let f = xs - k;
    let pick = |table: [usize; 3], i: f64| table[i.rem_euclid(3.0) as usize % 3];
    // The upward triangle spans [k, k + 1] at the strip's bottom; downward ones flank it.
    let (up, down) = if odd { ([4, 2, 0], [5, 1, 3]) } else { ([0, 4, 2], [1, 3, 5]) };
    if f < t * 0.5 {
        pick(down, k)
    } else if f < 1.0 - t * 0.5 {
        pick(up, if odd { k + 1.0 } else { k })
    } else {
        pick(down, k + 1.0)
    }
}

/// `cubic`: the six pyramids about the half axes, in the order +x, +y, +z, -x, -y, -z. Ties
/// go to the first of that order with the right sign, as measured.
pub fn cubic(p: DVec3) -> usize {
    let a = p.abs();
    let dominant = |i: usize| a[i] >= a[(i + 1) % 3] && a[i] >= a[(i + 2) % 3];
    for i in 0..3 {
        if p[i] >= 0.0 && dominant(i) {
            return i;
        }
    }
    (0..3).find(|&i| dominant(i)).map_or(0, |i| i + 3)
}

/// `x - floor(x)`.
pub(crate) fn fract(x: f64) -> f64 {
    x - x.floor()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn xz(x: f64, z: f64) -> DVec3 {
        DVec3::new(x, 0.0, z)
    }

    #[test]
    fn checker_follows_the_reference_notes() {
        assert_eq!(checker(DVec3::ZERO), 0); // the cell at the origin takes the first entry
        assert_eq!(checker(DVec3::new(-0.5, 0.0, 0.0)), 1);
        assert_eq!(checker(DVec3::new(0.5, 0.5, 0.0)), 0);
        assert_eq!(checker(DVec3::new(1.5, 0.5, 0.0)), 1);
        // On a boundary the nudge puts the point in the upper cell.
        assert_eq!(checker(DVec3::new(1.0 - 1e-11, 0.5, 0.0)), 1);
    }

    #[test]
    fn hexagon_layout_matches_povray() {
        assert_eq!(hexagon(xz(0.0, 0.0)), 0);
        assert_eq!(hexagon(xz(0.9, 0.0)), 0);
        assert_eq!(hexagon(xz(0.0, 3f64.sqrt())), 1);
        assert_eq!(hexagon(xz(0.0, -(3f64.sqrt()))), 2);
        assert_eq!(hexagon(xz(1.5, HALF_SQRT3)), 2);
        assert_eq!(hexagon(xz(-1.5, HALF_SQRT3)), 2);
        assert_eq!(hexagon(xz(1.5, -HALF_SQRT3)), 1);
    }

    #[test]
    fn square_triangular_and_cubic_layouts_match_povray() {
        assert_eq!([0.5, 1.5, 2.5].map(|x| square(xz(x, 0.5))), [0, 3, 0]);
        assert_eq!([0.5, 1.5].map(|x| square(xz(x, 1.5))), [1, 2]);
        // Bottom strip: up triangles 0, 4, 2 and down triangles 1, 3, 5.
        assert_eq!([0.5, 1.5, 2.5].map(|x| triangular(xz(x, 0.1))), [0, 4, 2]);
        assert_eq!([0.0, 1.0, 2.0].map(|x| triangular(xz(x, 0.8))), [1, 3, 5]);
        assert_eq!([1.0, 2.0, 0.0].map(|x| triangular(xz(x, 0.95))), [2, 0, 4]);
        assert_eq!([0.5, 1.5, 2.5].map(|x| triangular(xz(x, 1.7))), [5, 1, 3]);
        assert_eq!(cubic(DVec3::new(0.9, 0.9, 0.0)), 0);
        assert_eq!(cubic(DVec3::new(-0.9, 0.9, 0.0)), 1);
        assert_eq!(cubic(DVec3::new(-0.9, -0.9, 0.0)), 3);
        assert_eq!(cubic(DVec3::new(0.1, -0.9, 0.0)), 4);
        assert_eq!(cubic(DVec3::new(0.1, 0.2, -0.9)), 5);
        assert_eq!(cubic(DVec3::splat(f64::NAN)), 0);
    }

    #[test]
    fn brick_mortar_sits_below_integer_multiples() {
        let (size, mortar) = (DVec3::new(8.0, 3.0, 4.5), 0.5);
        assert_eq!(brick(DVec3::new(4.0, 1.5, 1.0), size, mortar), 1);
        assert_eq!(brick(DVec3::new(4.0, -0.25, 1.0), size, mortar), 0);
        assert_eq!(brick(DVec3::new(-0.25, 1.5, 1.0), size, mortar), 0);
        assert_eq!(brick(DVec3::new(4.0, 1.5, 2.0), size, mortar), 0);
        assert_eq!(brick(DVec3::new(4.0, 1.5, 2.0), DVec3::ZERO, f64::NAN), 1);
    }
}
