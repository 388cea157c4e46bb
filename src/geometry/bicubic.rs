//! `bicubic_patch { type 0|1 [u_steps U] [v_steps V] [flatness F] P1, ..., P16 }`: a
//! Bezier patch over a 4x4 grid of control points.
//!
//! The surface is `S(u, v) = sum B_i(u) B_j(v) P[4i + j]` with the cubic Bernstein
//! polynomials `B`, for u and v in [0, 1]: u runs down the four rows of points, v
//! along each row. Like POV-Ray, the patch is traced as a grid of `2^u_steps` by
//! `2^v_steps` cells, each cut into two triangles along the diagonal from its (u, v)
//! corner to its (u + du, v + dv) corner, with the surface's exact normal at every grid
//! point blended across each triangle. The triangles live in a [`Mesh`] with its own
//! bounding tree. A patch is not a solid: it has no inside.

use std::sync::Arc;

use glam::DVec3;

use super::crossing::{Param, ShapeParamError, check_finite_vecs};
use super::mesh::{FLAT, Mesh, MeshData, MeshTriangle};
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
    mesh: Mesh,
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
    /// The patch through `points` (row by row), cut into `2^u_steps` by `2^v_steps`
    /// cells; steps beyond [`MAX_STEPS`] are capped.
    pub fn new(points: [DVec3; 16], u_steps: u32, v_steps: u32) -> Result<BicubicPatch, ShapeParamError> {
        let named: Vec<(Param, DVec3)> = points.iter().enumerate().map(|(i, p)| (Param::Point(i), *p)).collect();
        check_finite_vecs(&named)?;
        let (u_steps, v_steps) = (u_steps.min(MAX_STEPS), v_steps.min(MAX_STEPS));
        let mesh = Mesh::whole(Arc::new(triangulate(&points, 1 << u_steps, 1 << v_steps)));
        Ok(BicubicPatch { points, u_steps, v_steps, mesh })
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

/// The unit normal `dS/du x dS/dv` at (u, v). Where the patch is pinched (a row of
/// equal points, as at the top of a teapot's lid) the cross product vanishes; the
/// normal is then taken a little way towards the middle of the patch.
fn unit_normal(points: &[DVec3; 16], u: f64, v: f64) -> DVec3 {
    let size = points.iter().fold(0.0_f64, |m, p| m.max((*p - points[0]).length())).max(1e-300);
    let (mut u, mut v) = (u, v);
    for _ in 0..8 {
        let du = blend(points, bernstein_slope(u), bernstein(v));
        let dv = blend(points, bernstein(u), bernstein_slope(v));
        let n = du.cross(dv);
        if n.length() > 1e-12 * size * size {
            return n.normalize();
        }
        u += (0.5 - u) * 1e-3;
        v += (0.5 - v) * 1e-3;
    }
    DVec3::Y
}

/// The grid of `rows + 1` by `cols + 1` surface points and their normals, two smooth
/// triangles a cell.
fn triangulate(points: &[DVec3; 16], rows: usize, cols: usize) -> MeshData {
    let mut vertices = Vec::with_capacity((rows + 1) * (cols + 1));
    let mut normals = Vec::with_capacity(vertices.capacity());
    for r in 0..=rows {
        let u = r as f64 / rows as f64;
        for c in 0..=cols {
            let v = c as f64 / cols as f64;
            vertices.push(blend(points, bernstein(u), bernstein(v)));
            normals.push(unit_normal(points, u, v));
        }
    }
    let at = |r: usize, c: usize| (r * (cols + 1) + c) as u32;
    let mut triangles = Vec::with_capacity(2 * rows * cols);
    for r in 0..rows {
        for c in 0..cols {
            let (a, b, d, e) = (at(r, c), at(r, c + 1), at(r + 1, c + 1), at(r + 1, c));
            for v in [[a, b, d], [a, d, e]] {
                triangles.push(MeshTriangle { v, n: v, texture: FLAT });
            }
        }
    }
    MeshData::new(vertices, normals, triangles, None).expect("a patch has at least two triangles")
}

#[cfg(test)]
mod tests;
