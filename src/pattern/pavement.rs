//! `pavement`: the xz plane paved with copies of one polyomino, each bevelled towards its
//! edges.
//!
//! ```pov
//! pigment { pavement number_of_sides 4 number_of_tiles 5 pattern 7 form 2 exterior 1
//!   color_map { [0 rgb 0.8] [0.8 rgb 0.8] [1 rgb 0.2] } }
//! ```
//!
//! The value is 0 deep inside a tile and 1 on its edges, rising over half a cell: each cell
//! of the unit grid looks at which of its sides are tile edges and at its corners. A corner
//! where the tile turns inward (both sides open, the diagonal cell another tile) is concave
//! and shaped by `interior`; one between two edges is convex and shaped by `exterior`; a
//! cell where the tile turns a corner (two adjacent edges, the opposite corner concave) is
//! shaped by `form`. For each, 0 keeps the square corner, 1 cuts it at 45 degrees and 2
//! rounds it; `form 3` (or any other number) leaves the turning cell to `interior`.
//!
//! The polyomino tilings are POV-Ray's (numbered as it numbers them); each is stored as the
//! edges of one period of cells, read back from POV-Ray 3.7 renders and matched by its
//! values everywhere (`tests/pattern_reference.rs`). Only square cells are here: the
//! triangle and hexagon pavements are refused by the evaluator.

use glam::DVec3;

/// `pavement` and its settings, as POV-Ray truncates them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pavement {
    /// 3, 4 or 6: the cell polygon.
    pub sides: u32,
    /// How many cells one tile has, 1 to 6 (1 to 5 for hexagons).
    pub tiles: u32,
    /// Which of the tilings with that many cells, from 1.
    pub pattern: u32,
    /// The cells where a tile turns: 0 square, 1 cut, 2 round, else as `interior`.
    pub form: i64,
    /// Concave corners: 1 cut, 2 round, else square.
    pub interior: i64,
    /// Convex corners: 1 cut, 2 round, else square.
    pub exterior: i64,
}

impl Default for Pavement {
    fn default() -> Pavement {
        Pavement { sides: 3, tiles: 1, pattern: 1, form: 0, interior: 0, exterior: 0 }
    }
}

/// How many tilings POV-Ray has for `tiles` cells of `sides` sides, or `None` if it has
/// no such tile.
pub fn pattern_count(sides: u32, tiles: u32) -> Option<u32> {
    let counts: &[u32] = match sides {
        3 => &[1, 1, 1, 3, 4, 12],
        4 => &[1, 1, 2, 5, 12, 35],
        6 => &[1, 1, 3, 7, 22],
        _ => return None,
    };
    counts.get((tiles as usize).checked_sub(1)?).copied()
}

/// Whether rayscene evaluates pavements of this cell polygon (squares only).
pub fn available(sides: u32) -> bool {
    sides == 4
}

/// One polyomino tiling: the edges of a `width` x `height` block of cells (row by row from
/// z = 0 up, x from 0), which repeats along x every `width` cells and along z every `height`
/// rows, shifted by `shift` cells along x. Each cell's code has bit 1 for an edge on its top
/// side (z + 1) and bit 2 for one on its right side (x + 1), written as the digits 0 to 3.
struct Polyomino {
    width: u8,
    height: u8,
    shift: u8,
    edges: &'static [u8],
}

/// The square tilings by tile size (1 to 6 cells), in POV-Ray's order.
const SQUARES: [&[Polyomino]; 6] = [
    // 1 square
    &[Polyomino { width: 1, height: 1, shift: 0, edges: b"3" }],
    // 2 squares
    &[Polyomino { width: 1, height: 2, shift: 0, edges: b"23" }],
    // 3 squares
    &[
        Polyomino { width: 3, height: 1, shift: 0, edges: b"113" },
        Polyomino { width: 3, height: 2, shift: 0, edges: b"212133" },
    ],
    // 4 squares
    &[
        Polyomino { width: 4, height: 1, shift: 0, edges: b"1113" },
        Polyomino { width: 4, height: 2, shift: 0, edges: b"21121133" },
        Polyomino { width: 4, height: 1, shift: 2, edges: b"1033" },
        Polyomino { width: 2, height: 2, shift: 0, edges: b"0213" },
        Polyomino { width: 2, height: 2, shift: 1, edges: b"3013" },
    ],
    // 5 squares
    &[
        Polyomino { width: 5, height: 1, shift: 0, edges: b"11113" },
        Polyomino { width: 5, height: 2, shift: 0, edges: b"2111211133" },
        Polyomino { width: 5, height: 2, shift: 2, edges: b"3020011313" },
        Polyomino { width: 5, height: 1, shift: 3, edges: b"11033" },
        Polyomino { width: 5, height: 1, shift: 3, edges: b"10332" },
        Polyomino { width: 10, height: 1, shift: 9, edges: b"2211311223" },
        Polyomino { width: 10, height: 1, shift: 9, edges: b"3212131212" },
        Polyomino { width: 10, height: 1, shift: 7, edges: b"0123232113" },
        Polyomino { width: 5, height: 1, shift: 4, edges: b"21123" },
        Polyomino { width: 5, height: 2, shift: 2, edges: b"2112310332" },
        Polyomino { width: 5, height: 2, shift: 1, edges: b"3013013113" },
        Polyomino { width: 10, height: 1, shift: 2, edges: b"1031132322" },
    ],
    // 6 squares
    &[
        Polyomino { width: 6, height: 1, shift: 0, edges: b"111113" },
        Polyomino { width: 6, height: 2, shift: 0, edges: b"011132311113" },
        Polyomino { width: 6, height: 2, shift: 0, edges: b"101132331111" },
        Polyomino { width: 6, height: 2, shift: 0, edges: b"110132133111" },
        Polyomino { width: 6, height: 1, shift: 1, edges: b"130113" },
        Polyomino { width: 6, height: 2, shift: 0, edges: b"001302131113" },
        Polyomino { width: 6, height: 2, shift: 0, edges: b"302100111313" },
        Polyomino { width: 6, height: 1, shift: 1, edges: b"113013" },
        Polyomino { width: 3, height: 2, shift: 0, edges: b"300113" },
        Polyomino { width: 3, height: 2, shift: 0, edges: b"002113" },
        Polyomino { width: 4, height: 3, shift: 0, edges: b"210202121133" },
        Polyomino { width: 6, height: 1, shift: 5, edges: b"112123" },
        Polyomino { width: 4, height: 3, shift: 0, edges: b"101223231113" },
        Polyomino { width: 3, height: 4, shift: 0, edges: b"103221213131" },
        Polyomino { width: 3, height: 2, shift: 1, edges: b"102213" },
        Polyomino { width: 6, height: 1, shift: 4, edges: b"210213" },
        Polyomino { width: 6, height: 2, shift: 5, edges: b"101323231103" },
        Polyomino { width: 6, height: 2, shift: 5, edges: b"231112011323" },
        Polyomino { width: 6, height: 1, shift: 5, edges: b"211223" },
        Polyomino { width: 6, height: 1, shift: 1, edges: b"301132" },
        Polyomino { width: 6, height: 1, shift: 1, edges: b"320113" },
        Polyomino { width: 4, height: 3, shift: 0, edges: b"011232231311" },
        Polyomino { width: 4, height: 3, shift: 0, edges: b"211210322323" },
        Polyomino { width: 6, height: 2, shift: 2, edges: b"121123201313" },
        Polyomino { width: 2, height: 3, shift: 0, edges: b"122113" },
        Polyomino { width: 2, height: 3, shift: 0, edges: b"021231" },
        Polyomino { width: 2, height: 3, shift: 0, edges: b"032113" },
        Polyomino { width: 6, height: 1, shift: 5, edges: b"211213" },
        Polyomino { width: 6, height: 2, shift: 2, edges: b"123213211301" },
        Polyomino { width: 6, height: 2, shift: 3, edges: b"321031112312" },
        Polyomino { width: 6, height: 2, shift: 3, edges: b"011323310132" },
        Polyomino { width: 6, height: 1, shift: 2, edges: b"231013" },
        Polyomino { width: 3, height: 4, shift: 0, edges: b"112032213113" },
        Polyomino { width: 12, height: 1, shift: 5, edges: b"011323231103" },
        Polyomino { width: 4, height: 3, shift: 2, edges: b"211201323223" },
    ],
];

/// A corner of the unit cell.
type Corner = (f64, f64);
const TOP_LEFT: Corner = (0.0, 1.0);
const TOP_RIGHT: Corner = (1.0, 1.0);
const BOTTOM_RIGHT: Corner = (1.0, 0.0);
const BOTTOM_LEFT: Corner = (0.0, 0.0);

impl Polyomino {
    /// The edge code of cell (i, j), any integers.
    fn code(&self, i: i64, j: i64) -> u8 {
        let (w, h) = (i64::from(self.width), i64::from(self.height));
        let period = j.div_euclid(h);
        let row = j.rem_euclid(h);
        let col = i.wrapping_sub(period.wrapping_mul(i64::from(self.shift))).rem_euclid(w);
        // row and col are in range by construction; the table is checked in the tests.
        let k = (row * w + col) as usize;
        self.edges.get(k).map_or(0, |c| c.wrapping_sub(b'0'))
    }

    fn top(&self, i: i64, j: i64) -> bool {
        self.code(i, j) & 1 != 0
    }

    fn right(&self, i: i64, j: i64) -> bool {
        self.code(i, j) & 2 != 0
    }
}

/// The tile edges around one cell, and its concave corners.
struct Cell {
    top: bool,
    right: bool,
    bottom: bool,
    left: bool,
    concave: Vec<Corner>,
}

impl Cell {
    fn at(tiling: &Polyomino, i: i64, j: i64) -> Cell {
        let (up, down, before) = (j.wrapping_add(1), j.wrapping_sub(1), i.wrapping_sub(1));
        let top = tiling.top(i, j);
        let right = tiling.right(i, j);
        let bottom = tiling.top(i, down);
        let left = tiling.right(before, j);
        // A corner is concave when both its sides are open but the two cells beyond them
        // are split by an edge: the diagonal cell belongs to another tile.
        let concave = [
            (!top && !left && tiling.right(before, up), TOP_LEFT),
            (!top && !right && tiling.right(i, up), TOP_RIGHT),
            (!bottom && !right && tiling.right(i, down), BOTTOM_RIGHT),
            (!bottom && !left && tiling.right(before, down), BOTTOM_LEFT),
        ]
        .into_iter()
        .filter_map(|(c, corner)| c.then_some(corner))
        .collect();
        Cell { top, right, bottom, left, concave }
    }

    /// The concave corner of a cell where the tile turns: two adjacent sides are edges and
    /// the opposite corner is concave.
    fn turn(&self) -> Option<Corner> {
        [
            (self.right && self.bottom, TOP_LEFT),
            (self.bottom && self.left, TOP_RIGHT),
            (self.top && self.left, BOTTOM_RIGHT),
            (self.top && self.right, BOTTOM_LEFT),
        ]
        .into_iter()
        .find(|&(edges, corner)| edges && self.concave.contains(&corner))
        .map(|(_, corner)| corner)
    }

    /// The convex corners: those between two edges.
    fn convex(&self) -> impl Iterator<Item = Corner> + '_ {
        [
            (self.right && self.bottom, BOTTOM_RIGHT),
            (self.bottom && self.left, BOTTOM_LEFT),
            (self.top && self.left, TOP_LEFT),
            (self.top && self.right, TOP_RIGHT),
        ]
        .into_iter()
        .filter_map(|(edges, corner)| edges.then_some(corner))
    }
}

/// Distances from (x, z) in the cell to a corner in three metrics.
fn chebyshev((x, z): (f64, f64), (cx, cz): Corner) -> f64 {
    (x - cx).abs().max((z - cz).abs())
}
fn manhattan((x, z): (f64, f64), (cx, cz): Corner) -> f64 {
    (x - cx).abs() + (z - cz).abs()
}
fn euclid((x, z): (f64, f64), (cx, cz): Corner) -> f64 {
    (x - cx).hypot(z - cz)
}

impl Pavement {
    /// The value at `p` (only x and z matter); 0 for the cell polygons not evaluated here.
    pub fn value(&self, p: DVec3) -> f64 {
        let tiling = match self.sides {
            4 => SQUARES.get((self.tiles as usize).wrapping_sub(1)),
            _ => None,
        }
        .and_then(|t| t.get((self.pattern as usize).wrapping_sub(1)));
        let Some(tiling) = tiling else { return 0.0 };
        let (i, j) = (p.x.floor(), p.z.floor());
        // Saturating casts: NaN gives cell 0.
        let cell = Cell::at(tiling, i as i64, j as i64);
        self.in_cell(&cell, (p.x - i, p.z - j))
    }

    fn in_cell(&self, cell: &Cell, q: (f64, f64)) -> f64 {
        let turn = cell.turn();
        if let Some(c) = turn {
            match self.form {
                1 => return (2.0 * manhattan(q, c) - 1.0).abs().min(1.0),
                2 => return (2.0 * euclid(q, c) - 1.0).abs().min(1.0),
                _ => {}
            }
        }
        // Each edge rises from 0 half a cell away to 1 on it.
        let (x, z) = q;
        let edges = [(cell.top, 1.0 - z), (cell.right, 1.0 - x), (cell.bottom, z), (cell.left, x)];
        let mut v = edges.iter().filter(|e| e.0).map(|e| 1.0 - 2.0 * e.1).fold(0.0, f64::max);
        if let Some(c) = turn
            && self.form == 0
        {
            return v.max(1.0 - 2.0 * chebyshev(q, c));
        }
        let interior = match self.interior {
            1 => manhattan,
            2 => euclid,
            _ => chebyshev,
        };
        for &c in &cell.concave {
            v = v.max(1.0 - 2.0 * interior(q, c));
        }
        for c in cell.convex() {
            match self.exterior {
                // Rounded about the cell's centre, in the quarter towards the corner.
                2 if (x - 0.5) * (c.0 - 0.5) >= 0.0 && (z - 0.5) * (c.1 - 0.5) >= 0.0 => {
                    v = v.max((2.0 * euclid(q, (0.5, 0.5))).min(1.0));
                }
                1 => v = v.max((2.0 - 2.0 * manhattan(q, c)).min(1.0)),
                _ => {}
            }
        }
        v
    }
}

#[cfg(test)]
mod tests;
