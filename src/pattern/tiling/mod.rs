//! `tiling N`: POV-Ray's 27 tilings of the xz plane, each tile bevelled towards its edges.
//!
//! ```pov
//! pigment { tiling 16 color_map { [0 rgb 1] [1/3 rgb <1, 0, 0>] [2/3 rgb 0] [1 rgb 0.5] } }
//! ```
//!
//! A tiling with `k` kinds of tile gives a tile of kind `i` the value `i / k` inside and
//! `(i + 1) / k` on its edges. In between, each edge `e` of the tile holding the point raises
//! the value by `max(0, 1 - d_e / w_e) / k`, `d_e` being the distance to the edge and `w_e`
//! its bevel width; the largest raise counts. Tilings 1 to 24 are periodic and described as
//! data ([`layouts`]): a lattice and the convex tiles of one cell. Tilings 25 to 27 are
//! Penrose tilings, built by subdivision ([`penrose`]).
//!
//! The layouts are the tilings' geometry (regular polygons of side 1, as POV-Ray draws them);
//! the kind of each tile and the bevel widths were read back from POV-Ray 3.7 renders, and
//! every tiling matches them to 1/65535 (`tests/pattern_reference.rs`).

mod layouts;

use std::sync::OnceLock;

use glam::{DVec2, DVec3};

/// The tilings POV-Ray numbers 1 to 27.
pub const TILING_COUNT: u32 = 27;

/// One periodic tiling: the tiles of one lattice cell.
struct Layout {
    /// How many kinds of tile the values are shared between.
    kinds: u8,
    /// The lattice's two periods in the xz plane.
    a: [f64; 2],
    b: [f64; 2],
    tiles: &'static [Tile],
}

/// A convex tile, its corners counter-clockwise in (x, z), its centroid in the cell spanned
/// by the lattice vectors.
struct Tile {
    kind: u8,
    /// The bevel width of each edge (edge `i` runs from corner `i` to corner `i + 1`), or a
    /// single width for all of them.
    bevel: &'static [f64],
    corners: &'static [[f64; 2]],
}

/// An edge as a half-plane: `normal . p - offset` is the distance inside.
#[derive(Clone, Copy, Debug)]
struct Edge {
    normal: DVec2,
    offset: f64,
    width: f64,
}

/// A tile ready for evaluation: its edges and bounding box.
#[derive(Debug)]
struct PreparedTile {
    kind: f64,
    edges: Vec<Edge>,
    min: DVec2,
    max: DVec2,
}

/// A layout ready for evaluation.
#[derive(Debug)]
struct Prepared {
    kinds: f64,
    a: DVec2,
    b: DVec2,
    /// Rows of the inverse of the matrix with columns `a` and `b`.
    inverse: [DVec2; 2],
    tiles: Vec<PreparedTile>,
}

/// The value of `tiling n` at `p` (only x and z matter). `n` outside 1..=27 reads as 1, as
/// POV-Ray's evaluation does (its parser refuses such numbers).
pub fn tiling(n: u32, p: DVec3) -> f64 {
    let q = DVec2::new(p.x, p.z);
    match n {
        25 => penrose::pentagons(q),
        26 => penrose::kites_and_darts(q),
        27 => penrose::rhombs(q),
        1..=24 => prepared().get(n as usize - 1).map_or(0.0, |layout| layout.value(q)),
        _ => tiling(1, p),
    }
}

mod penrose;

fn prepared() -> &'static [Prepared] {
    static PREPARED: OnceLock<Vec<Prepared>> = OnceLock::new();
    PREPARED.get_or_init(|| layouts::LAYOUTS.iter().map(Prepared::new).collect())
}

impl Prepared {
    fn new(layout: &Layout) -> Prepared {
        let a = DVec2::from(layout.a);
        let b = DVec2::from(layout.b);
        let det = a.x * b.y - b.x * a.y;
        let inverse = [DVec2::new(b.y, -b.x) / det, DVec2::new(-a.y, a.x) / det];
        let tiles = layout.tiles.iter().map(PreparedTile::new).collect();
        Prepared { kinds: f64::from(layout.kinds), a, b, inverse, tiles }
    }

    /// The tile holding `p` decides the kind; its edges, the bevel.
    fn value(&self, p: DVec2) -> f64 {
        // Into the cell: p = u a + v b with u, v in [0, 1).
        let u = self.inverse[0].dot(p).floor();
        let v = self.inverse[1].dot(p).floor();
        let q = p - u * self.a - v * self.b;
        // The tile holding q is the one q lies deepest in; tiles of the neighbouring cells
        // reach into this one, so those are tried too.
        let mut best: Option<(f64, &PreparedTile, DVec2)> = None;
        for i in -1..=1 {
            for j in -1..=1 {
                let r = q - f64::from(i) * self.a - f64::from(j) * self.b;
                for tile in self.tiles.iter().filter(|t| t.bounds(r)) {
                    let depth = tile.depth(r);
                    if best.is_none_or(|(d, _, _)| depth > d) {
                        best = Some((depth, tile, r));
                    }
                }
            }
        }
        match best {
            Some((_, tile, r)) => (tile.kind + tile.bevel(r)) / self.kinds,
            None => 0.0,
        }
    }
}

/// Slack of the bounding-box test, well above rounding and well below any tile.
const BOUNDS_SLACK: f64 = 1e-9;

impl PreparedTile {
    fn new(tile: &Tile) -> PreparedTile {
        let corners: Vec<DVec2> = tile.corners.iter().map(|&c| DVec2::from(c)).collect();
        let n = corners.len();
        let edges = (0..n)
            .map(|i| {
                let (from, to) = (corners[i], corners[(i + 1) % n]);
                let normal = (to - from).perp().normalize();
                let width = tile.bevel.get(i).or(tile.bevel.first()).copied().unwrap_or(1.0);
                Edge { normal, offset: normal.dot(from), width }
            })
            .collect();
        let min = corners.iter().fold(DVec2::INFINITY, |m, &c| m.min(c));
        let max = corners.iter().fold(DVec2::NEG_INFINITY, |m, &c| m.max(c));
        PreparedTile { kind: f64::from(tile.kind), edges, min, max }
    }

    fn bounds(&self, p: DVec2) -> bool {
        p.cmpge(self.min - BOUNDS_SLACK).all() && p.cmple(self.max + BOUNDS_SLACK).all()
    }

    /// The distance from `p` to the nearest edge, negative outside the tile.
    fn depth(&self, p: DVec2) -> f64 {
        self.edges.iter().map(|e| e.normal.dot(p) - e.offset).fold(f64::INFINITY, f64::min)
    }

    /// 0 deep inside, rising to 1 on an edge.
    fn bevel(&self, p: DVec2) -> f64 {
        let rise = |e: &Edge| 1.0 - (e.normal.dot(p) - e.offset) / e.width;
        self.edges.iter().map(rise).fold(0.0, f64::max).min(1.0)
    }
}

#[cfg(test)]
mod tests;
