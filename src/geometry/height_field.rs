//! `height_field`: a grid of heights over the unit square, x and z in [0, 1], heights
//! in [0, 1] along y. Sample (i, j) of a W x H grid sits at x = i / (W - 1),
//! z = j / (H - 1); each cell between four samples is two triangles, split along the
//! diagonal from (i + 1, j) to (i, j + 1), as POV-Ray splits them.
//!
//! A ray is intersected on the grid, not as a list of triangles: it is clipped to the
//! field's box, then walks the cells under it in order (a 2D DDA), and only the cells
//! whose height range the ray passes through are tested, with the watertight triangle
//! test. The first cell with a hit holds the nearest hit.
//!
//! `smooth` blends normals made at each sample from the slopes to its neighbours
//! (central differences), as the corner normals of smooth triangles. `water_level`
//! drops the surface below that height. The inside test is POV-Ray's: over the unit
//! square, a point is inside when it is below the surface.

use glam::DVec3;

use super::crossing::Crossing;
use super::triangle::WatertightRay;
use super::{Aabb, Interval, LocalHit, Ray};

#[derive(Clone, Debug, PartialEq)]
pub struct HeightField {
    width: usize,
    depth: usize,
    /// Row-major, `heights[j * width + i]`.
    heights: Vec<f32>,
    /// Per-cell lowest and highest sample, `cells[j * (width - 1) + i]`.
    cells: Vec<[f32; 2]>,
    /// Unit normals per sample when `smooth`.
    normals: Option<Vec<DVec3>>,
    water_level: f64,
    bounds: Aabb,
}

/// Why a grid cannot be a height field.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HeightFieldError {
    /// Fewer than 2 samples along a side.
    TooSmall { width: usize, depth: usize },
}

impl HeightField {
    /// `heights[j * width + i]`, each in [0, 1].
    pub fn new(
        width: usize,
        depth: usize,
        heights: Vec<f32>,
        smooth: bool,
        water_level: f64,
    ) -> Result<HeightField, HeightFieldError> {
        if width < 2 || depth < 2 || heights.len() != width * depth {
            return Err(HeightFieldError::TooSmall { width, depth });
        }
        let (sx, sz) = (1.0 / (width - 1) as f64, 1.0 / (depth - 1) as f64);
        let mut cells = Vec::with_capacity((width - 1) * (depth - 1));
        for j in 0..depth - 1 {
            for i in 0..width - 1 {
                let k = j * width + i;
                let h = [heights[k], heights[k + 1], heights[k + width], heights[k + width + 1]];
                cells.push([
                    h.iter().copied().fold(f32::INFINITY, f32::min),
                    h.iter().copied().fold(f32::NEG_INFINITY, f32::max),
                ]);
            }
        }
        let (lo, hi) = heights.iter().fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), &h| (a.min(h), b.max(h)));
        let normals = smooth.then(|| {
            (0..depth)
                .flat_map(|j| (0..width).map(move |i| (i, j)))
                .map(|(i, j)| {
                    let h = |i: usize, j: usize| f64::from(heights[j * width + i]);
                    let (i0, i1) = (i.saturating_sub(1), (i + 1).min(width - 1));
                    let (j0, j1) = (j.saturating_sub(1), (j + 1).min(depth - 1));
                    let dx = (h(i1, j) - h(i0, j)) / ((i1 - i0) as f64 * sx);
                    let dz = (h(i, j1) - h(i, j0)) / ((j1 - j0) as f64 * sz);
                    DVec3::new(-dx, 1.0, -dz).normalize()
                })
                .collect()
        });
        let bottom = f64::from(lo).max(water_level);
        let bounds = Aabb::new(DVec3::new(0.0, bottom, 0.0), DVec3::new(1.0, f64::from(hi).max(bottom), 1.0));
        Ok(HeightField { width, depth, heights, cells, normals, water_level, bounds })
    }

    pub fn bounds(&self) -> Option<Aabb> {
        Some(self.bounds)
    }

    /// The sample at grid point (i, j) as a point in object space.
    fn point(&self, i: usize, j: usize) -> DVec3 {
        DVec3::new(
            i as f64 / (self.width - 1) as f64,
            f64::from(self.heights[j * self.width + i]),
            j as f64 / (self.depth - 1) as f64,
        )
    }

    /// The hits in cell (i, j), at most two, with their normals.
    fn cell_hits(&self, w: &WatertightRay, i: usize, j: usize, range: Interval, out: &mut Vec<Crossing>) {
        let start = out.len();
        let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
        let p = corners.map(|(a, b)| self.point(a, b));
        for tri in [[0, 3, 1], [1, 3, 2]] {
            let [a, b, c] = tri;
            let Some(h) = w.hit(p[a], p[b], p[c]) else { continue };
            if !range.surrounds(h.t) {
                continue;
            }
            let y = p[a].y * h.weights.x + p[b].y * h.weights.y + p[c].y * h.weights.z;
            if y < self.water_level {
                continue;
            }
            let normal = match &self.normals {
                Some(n) => {
                    let at = |k: usize| n[corners[k].1 * self.width + corners[k].0];
                    (at(a) * h.weights.x + at(b) * h.weights.y + at(c) * h.weights.z).normalize()
                }
                None => {
                    let n = (p[b] - p[a]).cross(p[c] - p[a]);
                    if n.y < 0.0 { -n } else { n }
                }
            };
            out.push(Crossing { t: h.t, normal });
        }
        if out.len() - start == 2 && out[start].t > out[start + 1].t {
            out.swap(start, start + 1);
        }
    }

    /// Walks the cells under the ray in order; `stop_at_first` ends at the first cell
    /// with a hit.
    fn walk(&self, ray: &Ray, range: Interval, stop_at_first: bool, out: &mut Vec<Crossing>) {
        let Some((t0, t1)) = super::crossing::clip_to_box(ray, &self.bounds, range) else { return };
        let Some(w) = WatertightRay::new(ray) else { return };
        let (cw, cd) = ((self.width - 1) as f64, (self.depth - 1) as f64);
        // Grid coordinates along the ray: g(t) = (x * cw, z * cd).
        let (ox, oz) = (ray.origin.x * cw, ray.origin.z * cd);
        let (dx, dz) = (ray.dir.x * cw, ray.dir.z * cd);
        let start = ray.at(t0);
        let clampi = |v: f64, n: f64| (v.floor().max(0.0).min(n - 1.0)) as i64;
        let (mut i, mut j) = (clampi(start.x * cw, cw), clampi(start.z * cd, cd));
        let step_i: i64 = if dx > 0.0 { 1 } else { -1 };
        let step_j: i64 = if dz > 0.0 { 1 } else { -1 };
        // The ray parameter where the walk crosses the next cell boundary in i or j.
        let next_t = |g: i64, step: i64, o: f64, d: f64| -> f64 {
            if d == 0.0 {
                return f64::INFINITY;
            }
            let boundary = if step > 0 { (g + 1) as f64 } else { g as f64 };
            (boundary - o) / d
        };
        let (mut ti, mut tj) = (next_t(i, step_i, ox, dx), next_t(j, step_j, oz, dz));
        let mut t_enter = t0;
        let pad = 1e-9;
        loop {
            let t_exit = ti.min(tj).min(t1);
            // The ray's height over this stretch, against the cell's samples.
            let (ya, yb) = (ray.origin.y + ray.dir.y * t_enter, ray.origin.y + ray.dir.y * t_exit);
            let [lo, hi] = self.cells[j as usize * (self.width - 1) + i as usize];
            if ya.min(yb) <= f64::from(hi) + pad && ya.max(yb) >= f64::from(lo) - pad {
                let before = out.len();
                self.cell_hits(&w, i as usize, j as usize, range, out);
                if stop_at_first && out.len() > before {
                    return;
                }
            }
            if t_exit >= t1 {
                return;
            }
            if ti < tj {
                i += step_i;
                t_enter = ti;
                ti = next_t(i, step_i, ox, dx);
            } else {
                j += step_j;
                t_enter = tj;
                tj = next_t(j, step_j, oz, dz);
            }
            if i < 0 || j < 0 || i as f64 >= cw || j as f64 >= cd {
                return;
            }
        }
    }

    pub fn intersect(&self, ray: &Ray, range: Interval) -> Option<LocalHit> {
        super::instance::with_scratch(|xs| {
            self.walk(ray, range, true, xs);
            xs.iter().min_by(|a, b| a.t.total_cmp(&b.t)).map(|c| LocalHit::new(c.t, c.normal))
        })
    }

    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let start = out.len();
        self.walk(ray, range, false, out);
        super::crossing::sort_from(out, start);
    }

    /// The surface's height at (x, z) on the same triangles the rays hit.
    pub fn height_at(&self, x: f64, z: f64) -> f64 {
        let (cw, cd) = ((self.width - 1) as f64, (self.depth - 1) as f64);
        let (gx, gz) = ((x * cw).clamp(0.0, cw), (z * cd).clamp(0.0, cd));
        let (i, j) = ((gx.floor() as usize).min(self.width - 2), (gz.floor() as usize).min(self.depth - 2));
        let (u, v) = (gx - i as f64, gz - j as f64);
        let h = |a: usize, b: usize| f64::from(self.heights[b * self.width + a]);
        let (h00, h10, h11, h01) = (h(i, j), h(i + 1, j), h(i + 1, j + 1), h(i, j + 1));
        if u + v <= 1.0 {
            h00 + (h10 - h00) * u + (h01 - h00) * v
        } else {
            h11 + (h01 - h11) * (1.0 - u) + (h10 - h11) * (1.0 - v)
        }
    }

    /// Below the surface, over the unit square.
    pub fn inside(&self, p: DVec3) -> bool {
        (0.0..=1.0).contains(&p.x) && (0.0..=1.0).contains(&p.z) && p.y < self.height_at(p.x, p.z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn field(w: usize, d: usize, f: impl Fn(f64, f64) -> f64, smooth: bool) -> HeightField {
        let mut h = vec![];
        for j in 0..d {
            for i in 0..w {
                h.push(f(i as f64 / (w - 1) as f64, j as f64 / (d - 1) as f64) as f32);
            }
        }
        HeightField::new(w, d, h, smooth, 0.0).unwrap()
    }

    #[test]
    fn a_flat_field_is_hit_at_its_height() {
        let hf = field(5, 7, |_, _| 0.5, false);
        let h = hf.intersect(&Ray::new(DVec3::new(0.3, 2.0, 0.7), DVec3::NEG_Y), Interval::RAY).unwrap();
        assert!((h.t - 1.5).abs() < 1e-7);
        assert!(h.normal.normalize().abs_diff_eq(DVec3::Y, 1e-12));
        assert!(hf.inside(DVec3::new(0.3, 0.2, 0.7)));
        assert!(!hf.inside(DVec3::new(0.3, 0.6, 0.7)));
        assert!(!hf.inside(DVec3::new(1.3, 0.2, 0.7)));
        assert!(hf.intersect(&Ray::new(DVec3::new(1.3, 2.0, 0.7), DVec3::NEG_Y), Interval::RAY).is_none());
    }

    /// A slanted ray across many cells finds the same nearest hit as testing every
    /// triangle.
    #[test]
    fn the_grid_walk_matches_brute_force() {
        let hf = field(33, 17, |x, z| 0.5 + 0.4 * (x * 9.0).sin() * (z * 7.0).cos(), false);
        let mut s = 3u64;
        let mut r = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..400 {
            let o = DVec3::new(r() * 3.0 - 1.0, 1.5, r() * 3.0 - 1.0);
            let target = DVec3::new(r(), r() * 0.5, r());
            let ray = Ray::new(o, target - o);
            let w = WatertightRay::new(&ray).unwrap();
            let mut all = vec![];
            for j in 0..16 {
                for i in 0..32 {
                    hf.cell_hits(&w, i, j, Interval::RAY, &mut all);
                }
            }
            let brute = all.iter().map(|c| c.t).fold(f64::INFINITY, f64::min);
            let got = hf.intersect(&ray, Interval::RAY).map_or(f64::INFINITY, |h| h.t);
            assert_eq!(got, brute, "ray {ray:?}");
            let mut xs = vec![];
            hf.crossings(&ray, Interval::RAY, &mut xs);
            assert_eq!(xs.len(), all.len());
        }
    }

    #[test]
    fn smooth_normals_follow_the_slope() {
        // Height x: the slope is 1 in x everywhere, so the normal is (-1, 1, 0) / sqrt 2.
        let hf = field(9, 9, |x, _| x, true);
        let h = hf.intersect(&Ray::new(DVec3::new(0.4, 2.0, 0.4), DVec3::NEG_Y), Interval::RAY).unwrap();
        assert!((h.t - 1.6).abs() < 1e-7);
        assert!(h.normal.abs_diff_eq(DVec3::new(-1.0, 1.0, 0.0).normalize(), 1e-6));
    }

    #[test]
    fn water_level_drops_the_surface_below_it() {
        let mut h = vec![0.0f32; 9];
        h[4] = 1.0;
        let hf = HeightField::new(3, 3, h, false, 0.25).unwrap();
        assert!(hf.intersect(&Ray::new(DVec3::new(0.02, 2.0, 0.9), DVec3::NEG_Y), Interval::RAY).is_none());
        assert!(hf.intersect(&Ray::new(DVec3::new(0.5, 2.0, 0.5), DVec3::NEG_Y), Interval::RAY).is_some());
        assert_eq!(
            HeightField::new(1, 3, vec![0.0; 3], false, 0.0),
            Err(HeightFieldError::TooSmall { width: 1, depth: 3 })
        );
    }
}
