//! The Penrose tilings: 25 (pentagons, pentagrams, boats and diamonds: P1), 26 (kites and
//! darts: P2) and 27 (thick and thin rhombs: P3).
//!
//! Each is the tiling centred on the origin that substitution leaves unchanged. A point is
//! folded into a 36-degree wedge by the tiling's ten-fold dihedral symmetry, placed in a root
//! piece grown by whole substitution cycles until it holds the point, and followed down the
//! subdivision, the piece holding it being rescaled to side 1 at each step, until the pieces
//! have the tiles' size. Each piece lives in its own frame, mirrored onto `z >= 0`, so one
//! step is: pick the child holding the point, move the point into the child's frame, grow by
//! the golden ratio.
//!
//! The last piece gives the value: `(kind + bevel) / kinds`, the bevel rising towards the
//! piece's outer edges with slopes POV-Ray chose empirically (`KITE_SLOPE` and the others).

use glam::DVec2;

/// The golden ratio and its inverse powers.
const PHI: f64 = 1.618_033_988_749_895;
const INV_PHI: f64 = 0.618_033_988_749_895;
const INV_SQR_PHI: f64 = 0.381_966_011_250_105_1;

/// Bevel slopes (per unit of distance, tiles of side 1): kites and darts, rhombs, P1.
const KITE_SLOPE: f64 = 4.46;
const RHOMB_SLOPE: f64 = 5.55;
const P1_SLOPE: f64 = 5.55 * INV_PHI;

/// How close to the origin (the centre of symmetry) counts as the origin, where the value
/// is 1.
const CENTRE_RADIUS: f64 = 1e-10;

/// The margin that keeps each kind's values inside its own sixth (or half).
const KIND_MARGIN: f64 = 1e-6;

/// More cycles than any finite f64 point needs (1e308 is about phi^1475).
const MAX_CYCLES: u32 = 800;

/// The unit vector at `deg` degrees.
fn dir(deg: f64) -> DVec2 {
    DVec2::from_angle(deg.to_radians())
}

/// `p` turned by `deg` degrees counter-clockwise (x towards z).
fn turn(p: DVec2, deg: f64) -> DVec2 {
    dir(deg).rotate(p)
}

/// `p` with `z >= 0`: each piece's frame is symmetric about its x axis.
fn upper(p: DVec2) -> DVec2 {
    DVec2::new(p.x, p.y.abs())
}

/// The distance from `p` to the line through `q` at `deg` degrees.
fn line_distance(p: DVec2, q: DVec2, deg: f64) -> f64 {
    dir(deg).perp_dot(p - q).abs()
}

/// Whether `p` lies below the line through `(x0, 0)` at `deg` degrees.
fn below(p: DVec2, x0: f64, deg: f64) -> bool {
    p.y < (p.x - x0) * deg.to_radians().tan()
}

/// Folds `p` into the wedge between 0 and 36 degrees by the five rotations and the mirror.
fn fold_into_wedge(p: DVec2) -> DVec2 {
    let r = p.length();
    let p = upper(p);
    let cos = |deg: f64| deg.to_radians().cos();
    if p.x >= r * cos(36.0) {
        return p;
    }
    upper(turn(p, if p.x < r * cos(108.0) { -144.0 } else { -72.0 }))
}

/// The number of substitution cycles (each growing pieces by `growth`) after which a root
/// piece of side 1 holds a point at `extent` (in units of that piece).
fn cycles(extent: f64, growth: f64) -> u32 {
    // A saturating cast: NaN and negative logarithms give 0.
    ((extent.ln() / growth.ln()).ceil().max(0.0) as u32).min(MAX_CYCLES)
}

/// `p / growth^cycles`, in two halves so that the factor does not underflow.
fn shrink(p: DVec2, inv_growth: f64, cycles: u32) -> DVec2 {
    let half = (cycles / 2) as i32;
    p * inv_growth.powi(half) * inv_growth.powi(cycles as i32 - half)
}

/// `kind + bevel` over `kinds`, kept inside the kind's range by `KIND_MARGIN`.
fn in_kind(kind: f64, bevel: f64, kinds: f64) -> f64 {
    let lo = if kind == 0.0 { 0.0 } else { kind + KIND_MARGIN * kinds };
    let hi = kind + 1.0 - KIND_MARGIN * kinds;
    (kind + bevel).clamp(lo, hi) / kinds
}

// ---- P2 and P3: half-kites and half-darts ---------------------------------------------

/// The two Robinson triangles. A half-kite has its apex at the origin, its axis from there to
/// (1, 0) and its third corner at 36 degrees, distance 1; a half-dart the same apex and axis,
/// its third corner at (1, 0) + (cos 144, sin 144) / phi.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Half {
    Kite,
    Dart,
}

/// One subdivision step of a half-kite or half-dart.
fn subdivide(half: Half, p: DVec2) -> (Half, DVec2) {
    let p = upper(p);
    let (child, q) = match half {
        // A half-dart at the apex, below the line through (1/phi, 0) at 144 degrees; above it,
        // the kite whose apex is the third corner.
        Half::Kite if below(p, INV_PHI, 144.0) => (Half::Dart, p),
        Half::Kite => (Half::Kite, turn(p - dir(36.0), 108.0)),
        // A kite at the apex, below the line through (1/phi, 0) at 108 degrees; above it,
        // the dart whose apex is the end of the axis.
        Half::Dart if below(p, INV_PHI, 108.0) => (Half::Kite, turn(p, -36.0)),
        Half::Dart => (Half::Dart, turn(p - DVec2::X, -144.0)),
    };
    (child, q * PHI)
}

/// `tiling 26`: kites (0 to 1/2) and darts (1/2 to 1).
pub(super) fn kites_and_darts(p: DVec2) -> f64 {
    robinson(p, false)
}

/// `tiling 27`: thin rhombs (0 to 1/2) and thick ones (1/2 to 1).
pub(super) fn rhombs(p: DVec2) -> f64 {
    robinson(p, true)
}

fn robinson(p: DVec2, rhombs: bool) -> f64 {
    if !p.is_finite() {
        return 0.0;
    }
    if p.length() <= CENTRE_RADIUS {
        return 1.0;
    }
    let mut q = fold_into_wedge(p);
    if rhombs {
        // The rhombs are the kites and darts of the next smaller generation, regrouped.
        q *= INV_PHI;
    }
    // The root half-kite's base is perpendicular to its bisector at 18 degrees.
    let extent = q.dot(dir(18.0)) / 18f64.to_radians().cos();
    let n = cycles(extent, PHI * PHI);
    q = shrink(q, INV_SQR_PHI, n);
    if n % 2 == 1 {
        // Two steps grow the pattern by phi^2 and mirror it about the bisector.
        q = upper(turn(q, -36.0));
    }
    let mut half = Half::Kite;
    for _ in 0..2 * n {
        (half, q) = subdivide(half, q);
    }
    let q = upper(q);
    let rise = |slope: f64, d: f64| 1.0 - slope * d;
    match (half, rhombs) {
        (Half::Kite, false) => {
            let b = rise(KITE_SLOPE, line_distance(q, DVec2::ZERO, 36.0))
                .max(rise(KITE_SLOPE, line_distance(q, DVec2::X, 108.0)));
            in_kind(0.0, b.max(0.0), 2.0)
        }
        (Half::Dart, false) => {
            let b = rise(KITE_SLOPE, q.y).max(rise(KITE_SLOPE, line_distance(q, DVec2::X, 144.0)));
            in_kind(1.0, b.max(0.0), 2.0)
        }
        // A half-kite holds half a thick rhomb (below the line through (1/phi, 0) at 72
        // degrees) and half a thin one.
        (Half::Kite, true) => {
            let cut = line_distance(q, DVec2::new(INV_PHI, 0.0), 72.0);
            if below(q, INV_PHI, 72.0) {
                let b = rise(RHOMB_SLOPE, cut).max(rise(RHOMB_SLOPE, line_distance(q, DVec2::X, 108.0)));
                in_kind(1.0, b.max(0.0), 2.0)
            } else {
                let b = rise(RHOMB_SLOPE, q.y).max(rise(RHOMB_SLOPE, cut));
                in_kind(0.0, b.max(0.0), 2.0)
            }
        }
        // A half-dart is half a thin rhomb.
        (Half::Dart, true) => {
            let b = rise(RHOMB_SLOPE, line_distance(q, DVec2::ZERO, 36.0))
                .max(rise(RHOMB_SLOPE, line_distance(q, DVec2::X, 144.0)));
            in_kind(0.0, b.max(0.0), 2.0)
        }
    }
}

// ---- P1: pentagons, pentagrams, boats and diamonds ----------------------------------

/// The pieces of P1. The three pentagon kinds differ by their neighbourhoods; the flags say
/// which part of its parent a piece came from, which decides its own subdivision.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Piece {
    Pentagon1,
    Pentagon2 { in_quad: bool },
    Pentagon3 { in_wedge: bool },
    Star,
    Boat { in_wedge: bool },
    Diamond { side_a: bool },
}

/// Lengths of a pentagon of side 1: its apothem and circumradius.
const APOTHEM: f64 = 0.688_190_960_235_587_1;
const CIRCUMRADIUS: f64 = 0.850_650_808_352_04;

/// One subdivision step of a P1 piece.
fn subdivide_p1(piece: Piece, p: DVec2) -> (Piece, DVec2) {
    let p = upper(p);
    let cos72 = 72f64.to_radians().cos();
    let (child, q) = match piece {
        Piece::Pentagon1 => {
            let p = fold_into_wedge(p);
            if p.y < (p.x - APOTHEM) * 54f64.to_radians().tan() + 0.5 {
                (Piece::Pentagon2 { in_quad: false }, p - DVec2::X * (APOTHEM + INV_PHI * CIRCUMRADIUS * cos72))
            } else {
                (Piece::Star, turn(p, -36.0))
            }
        }
        Piece::Pentagon2 { in_quad: true } => {
            let x0 = INV_SQR_PHI * CIRCUMRADIUS;
            if below(p, x0, 54.0) {
                (Piece::Pentagon1, p - DVec2::X * CIRCUMRADIUS)
            } else if below(p, x0, 162.0) {
                (Piece::Diamond { side_a: true }, DVec2::new(-p.x, p.y))
            } else {
                (Piece::Pentagon2 { in_quad: true }, turn(p, 108.0) + DVec2::X * INV_PHI * CIRCUMRADIUS)
            }
        }
        Piece::Pentagon2 { in_quad: false } => {
            if below(p, -CIRCUMRADIUS, 18.0) {
                (Piece::Diamond { side_a: false }, p + DVec2::X * (CIRCUMRADIUS - INV_SQR_PHI * CIRCUMRADIUS))
            } else {
                let t = turn(p, -36.0);
                (Piece::Pentagon3 { in_wedge: false }, DVec2::new(-t.x, t.y) - dir(72.0) * CIRCUMRADIUS)
            }
        }
        Piece::Pentagon3 { in_wedge: true } if p.x > INV_SQR_PHI * CIRCUMRADIUS * cos72 => {
            let x = p.x - INV_SQR_PHI * CIRCUMRADIUS * cos72 - INV_PHI * APOTHEM;
            (Piece::Pentagon2 { in_quad: true }, DVec2::new(-x, p.y))
        }
        Piece::Pentagon3 { in_wedge: false } if p.x < CIRCUMRADIUS * 108f64.to_radians().cos() => {
            (Piece::Pentagon2 { in_quad: false }, turn(p, -144.0) - DVec2::X * CIRCUMRADIUS)
        }
        Piece::Pentagon3 { in_wedge: false } if !below(p, INV_SQR_PHI * CIRCUMRADIUS, 126.0) => {
            let t = turn(p, 36.0);
            (Piece::Pentagon3 { in_wedge: false }, DVec2::new(-t.x, t.y) - dir(72.0) * CIRCUMRADIUS)
        }
        Piece::Pentagon3 { in_wedge } => (Piece::Boat { in_wedge }, p),
        Piece::Star if p.x < INV_PHI * APOTHEM => (Piece::Pentagon1, p),
        Piece::Star => (Piece::Pentagon3 { in_wedge: true }, DVec2::new(2.0 * INV_PHI * APOTHEM - p.x, p.y)),
        Piece::Boat { in_wedge: true } if p.x > PHI * CIRCUMRADIUS * 108f64.to_radians().cos() => {
            (Piece::Pentagon1, DVec2::new(-p.x, p.y))
        }
        Piece::Boat { in_wedge } => {
            let t = if in_wedge { p } else { turn(p, 72.0) };
            (Piece::Pentagon3 { in_wedge: true }, t + DVec2::X * CIRCUMRADIUS)
        }
        Piece::Diamond { side_a: true } => (Piece::Pentagon1, p),
        Piece::Diamond { side_a: false } => (Piece::Pentagon3 { in_wedge: true }, p),
    };
    (child, q * PHI)
}

/// `tiling 25`: three kinds of pentagon (0, 1/6, 2/6), pentagrams (3/6), boats (4/6) and
/// diamonds (5/6), each kind rising by 1/6 towards its edges.
pub(super) fn pentagons(p: DVec2) -> f64 {
    if !p.is_finite() {
        return 0.0;
    }
    if p.length() <= CENTRE_RADIUS {
        return 1.0;
    }
    // The root is a pentagon (centred on the origin): its extent is the distance along the
    // wedge's axis over the apothem. One cycle is four steps and grows by phi^4.
    let mut q = fold_into_wedge(p);
    let n = cycles(q.x / APOTHEM, PHI.powi(4));
    q = shrink(q, INV_SQR_PHI * INV_SQR_PHI, n);
    let mut piece = Piece::Pentagon1;
    for _ in 0..4 * n {
        (piece, q) = subdivide_p1(piece, q);
    }
    p1_value(piece, upper(q))
}

/// The value in a P1 piece of side 1.
fn p1_value(piece: Piece, q: DVec2) -> f64 {
    let rise = |d: f64| 1.0 - P1_SLOPE * d;
    // The pentagram's and the boat's points: the line through (phi R, 0) at 162 degrees.
    let point_edge = |q: DVec2| line_distance(q, DVec2::X * PHI * CIRCUMRADIUS, 162.0);
    let pentagon = |kind: f64| in_kind(kind, rise((fold_into_wedge(q).x - APOTHEM).abs()).max(0.0), 6.0);
    match piece {
        Piece::Pentagon1 => pentagon(0.0),
        Piece::Pentagon2 { .. } => pentagon(1.0),
        Piece::Pentagon3 { .. } => pentagon(2.0),
        Piece::Star => in_kind(3.0, rise(point_edge(q)).max(0.0), 6.0),
        Piece::Boat { .. } => {
            let stern = rise((q.x - INV_PHI * CIRCUMRADIUS * 72f64.to_radians().cos()).abs());
            let bow = rise(point_edge(fold_into_wedge(DVec2::new(-q.x, q.y))));
            in_kind(4.0, stern.max(bow).max(0.0), 6.0)
        }
        Piece::Diamond { .. } => {
            in_kind(5.0, rise(line_distance(q, DVec2::X * -INV_PHI * CIRCUMRADIUS, 18.0)).max(0.0), 6.0)
        }
    }
}
