//! `bicubic_patch { type 0|1 [u_steps U] [v_steps V] [flatness F] P1, ..., P16 }`: a
//! Bezier patch over a 4x4 grid of control points.
//!
//! The surface is `S(u, v) = sum B_i(u) B_j(v) P[4i + j]` with the cubic Bernstein
//! polynomials `B`, for u and v in [0, 1]: u runs down the four rows of points, v
//! along each row. Like POV-Ray, the patch is traced as cells of a grid of `2^u_steps`
//! by `2^v_steps`, each cut into two triangles along the diagonal from its (u, v)
//! corner to its (u + du, v + dv) corner, with the surface's exact normal at every
//! corner blended across each triangle. With `flatness 0` every cell of the grid is
//! used; with a flatness above 0 the patch is halved in both directions (each until its
//! steps are used up) only while it is not flat enough, so a gently curved part keeps
//! larger cells; how flat it is is measured where the patch is placed in the world
//! ([`BicubicPatch::placed`]). Where a large cell meets smaller ones the surface may
//! crack, as in POV-Ray. The triangles live in a [`Mesh`] with its own bounding tree. A patch is
//! not a solid: it has no inside.

use std::sync::Arc;

use glam::{DMat3, DVec2, DVec3};

use super::crossing::{Param, ShapeParamError, check_finite_vecs};
use super::mesh::{FLAT, Mesh, MeshData, MeshTriangle, MeshUvs};
use super::{Aabb, Crossing, Interval, LocalHit, Ray};

/// The most subdivision steps in each direction: 2^10 cells a side is already a
/// million triangles.
pub const MAX_STEPS: u32 = 10;

/// The patch as written, with its triangles.
#[derive(Clone, Debug, PartialEq)]
pub struct BicubicPatch {
    pub points: [DVec3; 16],
    pub u_steps: u32,
    pub v_steps: u32,
    pub flatness: f64,
    /// The vertices whose normal is undefined (see [`unit_normal`]), so the placement
    /// decides it.
    pinched: Vec<u32>,
    mesh: Mesh,
    /// `uv_vectors`: the surface coordinates of the corners at (u, v) = (0, 0), (1, 0),
    /// (1, 1) and (0, 1); in between they blend bilinearly.
    pub uv_corners: [DVec2; 4],
}

/// The corners' surface coordinates without `uv_vectors`: the patch's own (u, v).
pub const DEFAULT_UV_CORNERS: [DVec2; 4] =
    [DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0), DVec2::new(1.0, 1.0), DVec2::new(0.0, 1.0)];

/// A sub-patch's sixteen control points, row by row like the patch's.
type Net = [DVec3; 16];

/// A cell of the finest grid's lines: rows `r0..r1` (along u), columns `c0..c1`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Cell {
    r0: u32,
    r1: u32,
    c0: u32,
    c1: u32,
}

/// The cubic Bernstein polynomials at `t`.
fn bernstein(t: f64) -> [f64; 4] {
    let s = 1.0 - t;
    [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t]
}

/// Their derivatives at `t`.
fn bernstein_slope(t: f64) -> [f64; 4] {
    let s = 1.0 - t;
    [-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t]
}

impl BicubicPatch {
    /// The patch through `points` (row by row), cut into at most `2^u_steps` by
    /// `2^v_steps` cells: all of them at `flatness` 0 (or below, or NaN), fewer where
    /// the patch is flat enough otherwise. Steps beyond [`MAX_STEPS`] are capped.
    pub fn new(
        points: [DVec3; 16],
        u_steps: u32,
        v_steps: u32,
        flatness: f64,
    ) -> Result<BicubicPatch, ShapeParamError> {
        let named: Vec<(Param, DVec3)> = points.iter().enumerate().map(|(i, p)| (Param::Point(i), *p)).collect();
        check_finite_vecs(&named)?;
        let (u_steps, v_steps) = (u_steps.min(MAX_STEPS), v_steps.min(MAX_STEPS));
        let flatness = if flatness > 0.0 { flatness } else { 0.0 };
        Ok(BicubicPatch::cut(points, u_steps, v_steps, flatness, DMat3::IDENTITY))
    }

    /// Whether [`BicubicPatch::placed`] can change the patch.
    pub fn depends_on_placement(&self) -> bool {
        self.flatness > 0.0 || !self.pinched.is_empty()
    }

    /// The patch as placed in the world by `world_from_object`'s linear part. POV-Ray
    /// cuts the placed control points: it measures flatness on them, so a patch scaled
    /// up is cut finer, and a pinched corner's normal is the world's +x. Otherwise the
    /// patch is the same wherever it is.
    pub fn placed(&self, world_from_object: DMat3) -> BicubicPatch {
        if !self.depends_on_placement() || world_from_object == DMat3::IDENTITY {
            return self.clone();
        }
        if self.flatness > 0.0 {
            return BicubicPatch::cut(self.points, self.u_steps, self.v_steps, self.flatness, world_from_object);
        }
        // The same cells: only the undefined normals change.
        let mut data = MeshData::clone(&self.mesh.data);
        for &i in &self.pinched {
            data.normals[i as usize] = pinch_normal(world_from_object);
        }
        BicubicPatch { mesh: Mesh::whole(Arc::new(data)), ..self.clone() }
    }

    /// The patch cut into cells as placed by `world` (a linear map).
    fn cut(points: [DVec3; 16], u_steps: u32, v_steps: u32, flatness: f64, world: DMat3) -> BicubicPatch {
        let (rows, cols) = (1 << u_steps, 1 << v_steps);
        let pinch = pinch_normal(world);
        let (data, pinched) = if flatness > 0.0 {
            let mut cells = Vec::new();
            let whole = Cell { r0: 0, r1: rows, c0: 0, c1: cols };
            subdivide(&points.map(|p| world * p), whole, flatness, &mut cells);
            triangulate_cells(&points, rows, cols, &cells, pinch)
        } else {
            triangulate_grid(&points, rows as usize, cols as usize, pinch)
        };
        let mesh = Mesh::whole(Arc::new(data));
        BicubicPatch { points, u_steps, v_steps, flatness, pinched, mesh, uv_corners: DEFAULT_UV_CORNERS }
    }

    /// The surface coordinates at the patch parameters `param`, through the corners'.
    pub fn uv(&self, param: DVec2) -> DVec2 {
        let [a, b, c, d] = self.uv_corners;
        let (u, v) = (param.x, param.y);
        a * ((1.0 - u) * (1.0 - v)) + b * (u * (1.0 - v)) + c * (u * v) + d * ((1.0 - u) * v)
    }

    /// The surface point at (u, v).
    pub fn point(&self, u: f64, v: f64) -> DVec3 {
        blend(&self.points, bernstein(u), bernstein(v))
    }

    /// The triangles the patch is traced as.
    pub fn triangle_count(&self) -> usize {
        self.mesh.triangle_count()
    }

    pub fn bounds(&self) -> Option<Aabb> {
        self.mesh.bounds()
    }

    pub fn intersect(&self, ray: &Ray, range: Interval) -> Option<LocalHit> {
        self.mesh.intersect(ray, range)
    }

    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        self.mesh.crossings(ray, range, out);
    }

    /// A patch has no inside.
    pub fn inside(&self, _p: DVec3) -> bool {
        false
    }
}

fn blend(points: &[DVec3; 16], bu: [f64; 4], bv: [f64; 4]) -> DVec3 {
    let mut p = DVec3::ZERO;
    for i in 0..4 {
        for j in 0..4 {
            p += bu[i] * bv[j] * points[4 * i + j];
        }
    }
    p
}

/// The normal of a pinched corner in the patch's space, placed by `world` (a linear
/// map): the one the object's normal transform takes to +x. A mirroring placement
/// turns the other normals over in POV-Ray's cut of the placed points, so there it is
/// -x against them.
fn pinch_normal(world: DMat3) -> DVec3 {
    (world.transpose() * DVec3::X * world.determinant().signum()).try_normalize().unwrap_or(DVec3::X)
}

/// The unit normal `dS/du x dS/dv` at (u, v), or `None` where the patch is pinched (a
/// row of equal points, as at the top of a teapot's lid) and the cross product
/// vanishes. POV-Ray then takes the world's +x, whatever the surface around does.
fn unit_normal(points: &[DVec3; 16], u: f64, v: f64) -> Option<DVec3> {
    let size = points.iter().fold(0.0_f64, |m, p| m.max((*p - points[0]).length())).max(1e-300);
    let du = blend(points, bernstein_slope(u), bernstein(v));
    let dv = blend(points, bernstein(u), bernstein_slope(v));
    let n = du.cross(dv);
    (n.length() > 1e-12 * size * size).then(|| n.normalize())
}

/// Whether a sub-patch may stand as one cell: every control point lies nearer than
/// `flatness` to the plane through its first corner and the ends of its first row and
/// of its first column. Where those give no plane (the first row shrunk to a point, as
/// at a pinched edge) the last row's direction stands in for the first row's; a
/// sub-patch with no plane either way is never flat.
fn flat_enough(net: &Net, flatness: f64) -> bool {
    let o = net[0];
    let down = net[12] - o;
    let mut n = (net[3] - o).cross(down);
    if n == DVec3::ZERO {
        n = (net[15] - net[12]).cross(down);
    }
    let len = n.length();
    if len == 0.0 {
        return false;
    }
    let limit = flatness * len;
    net.iter().all(|p| (*p - o).dot(n).abs() < limit)
}

/// Appends the cells of `cell` (whose control points are `net`): itself when it is
/// flat enough or has no steps left, else those of its halves, halved in every
/// direction that still has steps.
fn subdivide(net: &Net, cell: Cell, flatness: f64, out: &mut Vec<Cell>) {
    let (split_u, split_v) = (cell.r1 - cell.r0 > 1, cell.c1 - cell.c0 > 1);
    if !(split_u || split_v) || flat_enough(net, flatness) {
        out.push(cell);
        return;
    }
    let halves_u = if split_u {
        let (a, b) = halve(net, 4, 1);
        let rm = (cell.r0 + cell.r1) / 2;
        [(a, Cell { r1: rm, ..cell }), (b, Cell { r0: rm, ..cell })].to_vec()
    } else {
        vec![(*net, cell)]
    };
    for (net, cell) in halves_u {
        if split_v {
            let (a, b) = halve(&net, 1, 4);
            let cm = (cell.c0 + cell.c1) / 2;
            subdivide(&a, Cell { c1: cm, ..cell }, flatness, out);
            subdivide(&b, Cell { c0: cm, ..cell }, flatness, out);
        } else {
            subdivide(&net, cell, flatness, out);
        }
    }
}

/// The two halves of a net at the middle of one parameter, by de Casteljau's
/// construction on each of its four curves in that direction: a curve's points are
/// `stride` apart in the net and the curves start `across` apart (4, 1 halves u; 1, 4
/// halves v).
fn halve(net: &Net, stride: usize, across: usize) -> (Net, Net) {
    let (mut a, mut b) = (*net, *net);
    for k in 0..4 {
        let at = |i: usize| k * across + i * stride;
        let [p0, p1, p2, p3] = [net[at(0)], net[at(1)], net[at(2)], net[at(3)]];
        let (p01, p12, p23) = ((p0 + p1) * 0.5, (p1 + p2) * 0.5, (p2 + p3) * 0.5);
        let (p012, p123) = ((p01 + p12) * 0.5, (p12 + p23) * 0.5);
        let mid = (p012 + p123) * 0.5;
        [a[at(0)], a[at(1)], a[at(2)], a[at(3)]] = [p0, p01, p012, mid];
        [b[at(0)], b[at(1)], b[at(2)], b[at(3)]] = [mid, p123, p23, p3];
    }
    (a, b)
}

/// The grid of `rows + 1` by `cols + 1` surface points and their normals (`pinch`
/// where undefined), two smooth triangles a cell; and the vertices whose normal was
/// undefined.
fn triangulate_grid(points: &[DVec3; 16], rows: usize, cols: usize, pinch: DVec3) -> (MeshData, Vec<u32>) {
    let mut pinched = Vec::new();
    let mut vertices = Vec::with_capacity((rows + 1) * (cols + 1));
    let mut normals = Vec::with_capacity(vertices.capacity());
    let mut params = Vec::with_capacity(vertices.capacity());
    for r in 0..=rows {
        let u = r as f64 / rows as f64;
        for c in 0..=cols {
            let v = c as f64 / cols as f64;
            params.push(DVec2::new(v, u));
            vertices.push(blend(points, bernstein(u), bernstein(v)));
            let n = unit_normal(points, u, v);
            if n.is_none() {
                pinched.push(normals.len() as u32);
            }
            normals.push(n.unwrap_or(pinch));
        }
    }
    let at = |r: usize, c: usize| (r * (cols + 1) + c) as u32;
    let mut triangles = Vec::with_capacity(2 * rows * cols);
    for r in 0..rows {
        for c in 0..cols {
            push_cell(&mut triangles, [at(r, c), at(r, c + 1), at(r + 1, c + 1), at(r + 1, c)]);
        }
    }
    (patch_mesh(vertices, normals, triangles, params), pinched)
}

/// The patch's triangles as a mesh whose surface coordinates are the vertices' patch
/// parameters, POV-Ray's u running along each row of four control points and v across
/// the rows.
fn patch_mesh(vertices: Vec<DVec3>, normals: Vec<DVec3>, triangles: Vec<MeshTriangle>, params: Vec<DVec2>) -> MeshData {
    let corners = triangles.iter().map(|t| t.v).collect();
    let uvs = MeshUvs { coords: params, corners };
    MeshData::with_uvs(vertices, normals, triangles, None, Some(uvs)).expect("a patch has at least two triangles")
}

/// A cell's two triangles, its corners given around it from its (u, v) corner; the
/// diagonal joins the first and the third.
fn push_cell(triangles: &mut Vec<MeshTriangle>, [a, b, d, e]: [u32; 4]) {
    for v in [[a, b, d], [a, d, e]] {
        triangles.push(MeshTriangle { v, n: v, texture: FLAT });
    }
}

/// Two smooth triangles a cell, over the surface points and normals (`pinch` where
/// undefined) at the corners of `cells` on a `rows` by `cols` grid, a corner shared by
/// cells one vertex; and the vertices whose normal was undefined.
fn triangulate_cells(points: &[DVec3; 16], rows: u32, cols: u32, cells: &[Cell], pinch: DVec3) -> (MeshData, Vec<u32>) {
    let mut pinched = Vec::new();
    let stride = cols as usize + 1;
    let mut index = vec![u32::MAX; (rows as usize + 1) * stride];
    let mut vertices = Vec::new();
    let mut normals = Vec::new();
    let mut params = Vec::new();
    let mut vertex = |r: u32, c: u32| {
        let slot = &mut index[r as usize * stride + c as usize];
        if *slot == u32::MAX {
            let (u, v) = (f64::from(r) / f64::from(rows), f64::from(c) / f64::from(cols));
            *slot = vertices.len() as u32;
            params.push(DVec2::new(v, u));
            vertices.push(blend(points, bernstein(u), bernstein(v)));
            let n = unit_normal(points, u, v);
            if n.is_none() {
                pinched.push(normals.len() as u32);
            }
            normals.push(n.unwrap_or(pinch));
        }
        *slot
    };
    let mut triangles = Vec::with_capacity(2 * cells.len());
    for cell in cells {
        let (a, b) = (vertex(cell.r0, cell.c0), vertex(cell.r0, cell.c1));
        let (d, e) = (vertex(cell.r1, cell.c1), vertex(cell.r1, cell.c0));
        push_cell(&mut triangles, [a, b, d, e]);
    }
    (patch_mesh(vertices, normals, triangles, params), pinched)
}

#[cfg(test)]
mod tests;
