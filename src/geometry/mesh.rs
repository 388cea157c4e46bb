//! `mesh` and `mesh2`: many triangles as one shape, with a bounding hierarchy of their
//! own.
//!
//! The triangles, their vertices and normals are [`MeshData`], behind an `Arc`: copies
//! of a declared mesh (`object { M translate x }`) share it and add only a matrix. The
//! data holds a binned-SAH [`Bvh`] over all its triangles (their order is the tree's
//! leaf order). A [`Mesh`] is what the `Shape` holds: the data, and optionally a part of
//! it (the triangles that share one texture) with a tree of its own; a mesh whose
//! triangles carry different textures becomes one part per texture, and every part
//! answers the inside test for the whole mesh.
//!
//! Each triangle is hit with the watertight test of [`super::triangle`], the ray set up
//! once per ray, so a ray cannot slip between two triangles that share an edge. A flat
//! triangle's normal is (P2 - P1) x (P3 - P1); a smooth one's is its normalised corner
//! normals blended by the hit's barycentric weights, as `smooth_triangle`.
//!
//! The inside test is POV-Ray's: with an `inside_vector`, a point is inside when a ray
//! from it along that vector crosses the mesh an odd number of times; without one, a
//! mesh has no inside.

use std::fmt;
use std::sync::Arc;

use glam::{DVec2, DVec3};

use super::bvh::{Box32, Bvh};
use super::triangle::WatertightRay;
use super::{Aabb, Crossing, Interval, LocalHit, Ray};

/// No normal: the triangle is flat.
pub const FLAT: u32 = u32::MAX;

/// One triangle: indices of its corners in [`MeshData::vertices`], of its corner
/// normals in [`MeshData::normals`] (`[FLAT; 3]` for a flat triangle), and of its
/// texture in the mesh's texture list (`FLAT` for the mesh's own texture).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeshTriangle {
    pub v: [u32; 3],
    pub n: [u32; 3],
    pub texture: u32,
}

impl MeshTriangle {
    pub fn is_smooth(&self) -> bool {
        self.n[0] != FLAT
    }
}

/// The shared triangles of a mesh.
#[derive(Clone)]
pub struct MeshData {
    pub vertices: Vec<DVec3>,
    /// Unit length.
    pub normals: Vec<DVec3>,
    /// In the leaf order of `bvh`.
    pub triangles: Vec<MeshTriangle>,
    bvh: Bvh,
    bounds: Aabb,
    /// The direction of the inside test's ray; `None`: the mesh has no inside.
    pub inside_vector: Option<DVec3>,
    /// The surface coordinates of the triangles' corners, if the mesh has them.
    uvs: Option<MeshUvs>,
}

/// A mesh's `uv_vectors`: the coordinates, and for each triangle (in the order of
/// [`MeshData::triangles`]) the indices of its corners' coordinates.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshUvs {
    pub coords: Vec<DVec2>,
    pub corners: Vec<[u32; 3]>,
}

impl fmt::Debug for MeshData {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("MeshData")
            .field("vertices", &self.vertices.len())
            .field("triangles", &self.triangles.len())
            .field("inside_vector", &self.inside_vector)
            .finish()
    }
}

/// Checks a mesh's triangles; see [`MeshData::new`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshError {
    /// The mesh has no triangles at all.
    Empty,
}

impl MeshData {
    /// Builds the tree over `triangles` (whose indices must be in range: the evaluator
    /// checks them, naming the index). Corner normals must be unit length.
    pub fn new(
        vertices: Vec<DVec3>,
        normals: Vec<DVec3>,
        triangles: Vec<MeshTriangle>,
        inside_vector: Option<DVec3>,
    ) -> Result<MeshData, MeshError> {
        Self::with_uvs(vertices, normals, triangles, inside_vector, None)
    }

    /// [`MeshData::new`] with surface coordinates: `uvs.corners` has one entry per
    /// triangle, in the order of `triangles`, and its indices are in range.
    pub fn with_uvs(
        vertices: Vec<DVec3>,
        normals: Vec<DVec3>,
        mut triangles: Vec<MeshTriangle>,
        inside_vector: Option<DVec3>,
        mut uvs: Option<MeshUvs>,
    ) -> Result<MeshData, MeshError> {
        if triangles.is_empty() {
            return Err(MeshError::Empty);
        }
        let mut bvh = Bvh::build_with(triangles.len(), |i| Box32::from_aabb(&tri_bounds(&vertices, &triangles[i])));
        match uvs.as_mut().filter(|u| u.corners.len() == triangles.len()) {
            Some(u) => {
                // The tree reorders the triangles once: their coordinates move with them.
                let mut paired: Vec<(MeshTriangle, [u32; 3])> =
                    triangles.iter().copied().zip(u.corners.iter().copied()).collect();
                bvh.permute_into_leaf_order(&mut paired);
                (triangles, u.corners) = paired.into_iter().unzip();
            }
            None => {
                uvs = None;
                bvh.permute_into_leaf_order(&mut triangles);
            }
        }
        let bounds = triangles.iter().fold(Aabb::EMPTY, |b, t| b.union(tri_bounds(&vertices, t)));
        Ok(MeshData { vertices, normals, triangles, bvh, bounds, inside_vector, uvs })
    }

    /// The surface coordinates at barycentric `weights` of the triangle at position
    /// `index`; zero for a mesh without coordinates.
    fn uv(&self, index: usize, weights: DVec3) -> DVec2 {
        let Some(uvs) = &self.uvs else { return DVec2::ZERO };
        let [a, b, c] = uvs.corners[index].map(|i| uvs.coords[i as usize]);
        a * weights.x + b * weights.y + c * weights.z
    }

    pub fn bounds(&self) -> Aabb {
        self.bounds
    }

    fn corners(&self, t: &MeshTriangle) -> [DVec3; 3] {
        t.v.map(|i| self.vertices[i as usize])
    }

    /// The normal of triangle `t` for barycentric `weights`.
    fn normal(&self, t: &MeshTriangle, weights: DVec3) -> DVec3 {
        let [p0, p1, p2] = self.corners(t);
        let flat = (p1 - p0).cross(p2 - p0);
        if !t.is_smooth() {
            return flat;
        }
        let [n0, n1, n2] = t.n.map(|i| self.normals[i as usize]);
        (n0 * weights.x + n1 * weights.y + n2 * weights.z).try_normalize().unwrap_or_else(|| flat.normalize())
    }

    /// Every hit with the triangles at `tris` (positions in `self.triangles`) found
    /// through `bvh`, in range; `nearest` shrinks the range to each hit found.
    fn walk(
        &self,
        bvh: &Bvh,
        tris: Option<&[u32]>,
        ray: &Ray,
        range: Interval,
        nearest: bool,
        mut found: impl FnMut(f64, usize, DVec3),
    ) {
        let Some(w) = WatertightRay::new(ray) else { return };
        let mut t_max = range.max;
        bvh.traverse(ray, range.min, &mut t_max, |leaf, t_max| {
            for i in leaf {
                let position = tris.map_or(i, |t| t[i] as usize);
                let tri = &self.triangles[position];
                let [p0, p1, p2] = self.corners(tri);
                if let Some(h) = w.hit(p0, p1, p2)
                    && range.min < h.t
                    && h.t < *t_max
                {
                    if nearest {
                        *t_max = h.t;
                    }
                    found(h.t, position, h.weights);
                }
            }
            false
        });
    }

    /// How many times the ray crosses the mesh within `range`. A ray through an edge
    /// or corner meets every triangle there (the watertight test counts edges as
    /// hits); hits at the same distance count once.
    fn count_crossings(&self, ray: &Ray, range: Interval) -> usize {
        let mut ts = Vec::new();
        self.walk(&self.bvh, None, ray, range, false, |t, _, _| ts.push(t));
        ts.sort_unstable_by(f64::total_cmp);
        let tol = 1e-9 * (1.0 + ts.last().copied().unwrap_or(0.0).abs());
        ts.dedup_by(|a, b| (*a - *b).abs() <= tol);
        ts.len()
    }

    /// POV-Ray's inside test (see the module docs).
    pub fn inside(&self, p: DVec3) -> bool {
        let Some(v) = self.inside_vector else { return false };
        if !self.bounds.hit(&Ray::new(p, v), Interval::new(-1.0, f64::INFINITY)) {
            return false;
        }
        self.count_crossings(&Ray::new(p, v), Interval::new(0.0, f64::INFINITY)) % 2 == 1
    }
}

fn tri_bounds(vertices: &[DVec3], t: &MeshTriangle) -> Aabb {
    t.v.iter().fold(Aabb::EMPTY, |b, &i| {
        let p = vertices[i as usize];
        b.union(Aabb::new(p, p))
    })
}

/// The triangles of one texture, with their own tree.
struct Part {
    /// Positions in [`MeshData::triangles`], in the leaf order of `bvh`.
    tris: Vec<u32>,
    bvh: Bvh,
    bounds: Aabb,
    /// The part's triangles blend three textures, one per corner (a mesh2 face with
    /// three texture indices): a hit's surface coordinates are then its barycentric
    /// weights of the second and third corners, which the material blends by.
    corner_weights: bool,
}

/// A mesh, or the part of one that has one texture (see the module docs).
#[derive(Clone)]
pub struct Mesh {
    pub data: Arc<MeshData>,
    part: Option<Arc<Part>>,
}

impl fmt::Debug for Mesh {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Mesh")
            .field("data", &self.data)
            .field("part", &self.part.as_ref().map(|p| p.tris.len()))
            .finish()
    }
}

impl PartialEq for Mesh {
    fn eq(&self, other: &Mesh) -> bool {
        Arc::ptr_eq(&self.data, &other.data)
            && match (&self.part, &other.part) {
                (None, None) => true,
                (Some(a), Some(b)) => Arc::ptr_eq(a, b),
                _ => false,
            }
    }
}

impl Mesh {
    /// The whole mesh.
    pub fn whole(data: Arc<MeshData>) -> Mesh {
        Mesh { data, part: None }
    }

    /// The triangles of `data` at the positions `tris`.
    pub fn part(data: Arc<MeshData>, tris: Vec<u32>) -> Mesh {
        Self::new_part(data, tris, false)
    }

    /// [`Mesh::part`] for triangles that blend a texture per corner: a hit's surface
    /// coordinates are the barycentric weights `(w1, w2)` of its second and third
    /// corners (the first's is `1 - w1 - w2`).
    pub fn corner_blended_part(data: Arc<MeshData>, tris: Vec<u32>) -> Mesh {
        Self::new_part(data, tris, true)
    }

    fn new_part(data: Arc<MeshData>, tris: Vec<u32>, corner_weights: bool) -> Mesh {
        let mut tris = tris;
        let mut bvh = Bvh::build_with(tris.len(), |k| {
            Box32::from_aabb(&tri_bounds(&data.vertices, &data.triangles[tris[k] as usize]))
        });
        bvh.permute_into_leaf_order(&mut tris);
        let bounds =
            tris.iter().fold(Aabb::EMPTY, |b, &i| b.union(tri_bounds(&data.vertices, &data.triangles[i as usize])));
        Mesh { data, part: Some(Arc::new(Part { tris, bvh, bounds, corner_weights })) }
    }

    /// The triangles this shape draws.
    pub fn triangle_count(&self) -> usize {
        self.part.as_ref().map_or(self.data.triangles.len(), |p| p.tris.len())
    }

    pub fn bounds(&self) -> Option<Aabb> {
        Some(self.part.as_ref().map_or(self.data.bounds, |p| p.bounds))
    }

    fn walk(&self, ray: &Ray, range: Interval, nearest: bool, found: impl FnMut(f64, usize, DVec3)) {
        match &self.part {
            None => self.data.walk(&self.data.bvh, None, ray, range, nearest, found),
            Some(p) => self.data.walk(&p.bvh, Some(&p.tris), ray, range, nearest, found),
        }
    }

    /// The nearest hit within `range`.
    pub fn intersect(&self, ray: &Ray, range: Interval) -> Option<LocalHit> {
        let mut best: Option<(f64, usize, DVec3)> = None;
        self.walk(ray, range, true, |t, position, w| {
            if best.is_none_or(|b| t < b.0) {
                best = Some((t, position, w));
            }
        });
        best.map(|(t, position, w)| LocalHit {
            t,
            normal: self.data.normal(&self.data.triangles[position], w),
            uv: if self.part.as_ref().is_some_and(|p| p.corner_weights) {
                DVec2::new(w.y, w.z)
            } else {
                self.data.uv(position, w)
            },
        })
    }

    /// Every crossing within `range`, ascending.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let start = out.len();
        self.walk(ray, range, false, |t, i, w| {
            out.push(Crossing { t, normal: self.data.normal(&self.data.triangles[i], w) })
        });
        super::crossing::sort_from(out, start);
    }

    pub fn inside(&self, p: DVec3) -> bool {
        self.data.inside(p)
    }

    pub fn is_solid(&self) -> bool {
        self.data.inside_vector.is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The unit cube's surface as 12 flat triangles.
    fn cube(inside: Option<DVec3>) -> MeshData {
        let v: Vec<DVec3> =
            (0..8).map(|i| DVec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, (i >> 2) as f64)).collect();
        let quads = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]];
        let mut t = vec![];
        for q in quads {
            t.push(MeshTriangle { v: [q[0], q[1], q[2]], n: [FLAT; 3], texture: FLAT });
            t.push(MeshTriangle { v: [q[0], q[2], q[3]], n: [FLAT; 3], texture: FLAT });
        }
        MeshData::new(v, vec![], t, inside).unwrap()
    }

    #[test]
    fn hits_at_the_known_distance() {
        let m = Mesh::whole(Arc::new(cube(None)));
        let ray = Ray::new(DVec3::new(0.3, 0.6, -2.0), DVec3::Z);
        let h = m.intersect(&ray, Interval::RAY).unwrap();
        assert_eq!(h.t, 2.0);
        assert!(
            h.normal.normalize().abs_diff_eq(DVec3::NEG_Z, 1e-12) || h.normal.normalize().abs_diff_eq(DVec3::Z, 1e-12)
        );
        let mut xs = vec![];
        m.crossings(&ray, Interval::RAY, &mut xs);
        assert_eq!(xs.len(), 2);
        assert_eq!(xs[0].t, 2.0);
        assert!((xs[1].t - 3.0).abs() < 1e-12);
        assert!(m.intersect(&Ray::new(DVec3::new(1.5, 0.5, -2.0), DVec3::Z), Interval::RAY).is_none());
    }

    /// A ray through a shared edge or corner hits exactly once per face pair side: no
    /// gaps between triangles.
    #[test]
    fn shared_edges_are_watertight() {
        let m = Mesh::whole(Arc::new(cube(None)));
        // Through the diagonal that the front face's two triangles share.
        let ray = Ray::new(DVec3::new(0.5, 0.5, -1.0), DVec3::Z);
        let mut xs = vec![];
        m.crossings(&ray, Interval::RAY, &mut xs);
        assert!(!xs.is_empty());
        assert_eq!(xs[0].t, 1.0);
        for k in 0..200 {
            let s = 0.01 + 0.98 * k as f64 / 199.0;
            let ray = Ray::new(DVec3::new(s, s, -1.0), DVec3::new(1e-9, -2e-9, 1.0));
            assert!(m.intersect(&ray, Interval::RAY).is_some(), "slipped through at {s}");
        }
    }

    #[test]
    fn inside_by_parity_along_the_inside_vector() {
        let closed = cube(Some(DVec3::new(0.3, 0.7, 1.0)));
        assert!(closed.inside(DVec3::splat(0.5)));
        assert!(closed.inside(DVec3::new(0.1, 0.9, 0.2)));
        assert!(!closed.inside(DVec3::new(1.5, 0.5, 0.5)));
        assert!(!closed.inside(DVec3::new(0.5, 0.5, -3.0)));
        let open = Mesh::whole(Arc::new(cube(None)));
        assert!(!open.inside(DVec3::splat(0.5)));
        assert!(!open.is_solid());
    }

    #[test]
    fn smooth_normals_are_interpolated() {
        let n = [DVec3::Z, DVec3::new(1.0, 0.0, 1.0).normalize(), DVec3::new(0.0, 1.0, 1.0).normalize()];
        let t = MeshTriangle { v: [0, 1, 2], n: [0, 1, 2], texture: FLAT };
        let d = MeshData::new(vec![DVec3::ZERO, DVec3::X, DVec3::Y], n.to_vec(), vec![t], None).unwrap();
        let m = Mesh::whole(Arc::new(d));
        let h = m.intersect(&Ray::new(DVec3::new(0.5, 0.0, -1.0), DVec3::Z), Interval::RAY).unwrap();
        assert_eq!(h.t, 1.0);
        assert!(h.normal.abs_diff_eq((n[0] + n[1]).normalize(), 1e-12));
        let h = m.intersect(&Ray::new(DVec3::new(0.25, 0.25, -1.0), DVec3::Z), Interval::RAY).unwrap();
        assert!(h.normal.abs_diff_eq((n[0] * 0.5 + n[1] * 0.25 + n[2] * 0.25).normalize(), 1e-12));
    }

    #[test]
    fn a_part_draws_its_triangles_and_answers_inside_for_the_whole() {
        let d = Arc::new(cube(Some(DVec3::Y)));
        // The positions of the triangles of the z = 0 face.
        let front: Vec<u32> = (0..12u32)
            .filter(|&i| d.triangles[i as usize].v.iter().all(|&v| d.vertices[v as usize].z == 0.0))
            .collect();
        assert_eq!(front.len(), 2);
        let part = Mesh::part(d.clone(), front);
        assert_eq!(part.triangle_count(), 2);
        let ray = Ray::new(DVec3::new(0.3, 0.6, -2.0), DVec3::Z);
        let mut xs = vec![];
        part.crossings(&ray, Interval::RAY, &mut xs);
        assert_eq!(xs.len(), 1);
        assert!(part.inside(DVec3::splat(0.5)));
        assert_eq!(part.bounds().unwrap().max.z, 0.0);
    }

    #[test]
    fn many_triangles_match_brute_force() {
        // A 40 x 40 grid of bumpy triangles.
        let n = 41;
        let v: Vec<DVec3> = (0..n * n)
            .map(|k| {
                let (i, j) = ((k % n) as f64, (k / n) as f64);
                DVec3::new(i / 40.0, 0.1 * (i * 0.7).sin() * (j * 0.4).cos(), j / 40.0)
            })
            .collect();
        let mut t = vec![];
        for j in 0..n - 1 {
            for i in 0..n - 1 {
                let a = (j * n + i) as u32;
                let (b, c, e) = (a + 1, a + n as u32, a + n as u32 + 1);
                t.push(MeshTriangle { v: [a, b, e], n: [FLAT; 3], texture: FLAT });
                t.push(MeshTriangle { v: [a, e, c], n: [FLAT; 3], texture: FLAT });
            }
        }
        let d = MeshData::new(v, vec![], t, None).unwrap();
        let m = Mesh::whole(Arc::new(d));
        let mut s = 1u64;
        let mut r = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..300 {
            let o = DVec3::new(r() * 1.2 - 0.1, 1.0, r() * 1.2 - 0.1);
            let ray = Ray::new(o, DVec3::new(r() - 0.5, -1.0, r() - 0.5));
            let w = WatertightRay::new(&ray).unwrap();
            let brute = m
                .data
                .triangles
                .iter()
                .filter_map(|t| {
                    let [p0, p1, p2] = m.data.corners(t);
                    w.hit(p0, p1, p2).map(|h| h.t).filter(|&t| Interval::RAY.surrounds(t))
                })
                .fold(f64::INFINITY, f64::min);
            let got = m.intersect(&ray, Interval::RAY).map_or(f64::INFINITY, |h| h.t);
            assert_eq!(got, brute);
        }
    }
}
