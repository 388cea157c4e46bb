//! `sphere_sweep { linear_spline | b_spline | cubic_spline N, <c1>, r1, ..., <cN>, rN
//! [tolerance t] }`: the volume a sphere sweeps along a spline, its radius interpolated
//! with its centre.
//!
//! A linear sweep is exact: the spheres at the points and, between consecutive ones, the
//! cone frustum tangent to both, their union. The cubic kinds (POV-Ray's `cubic_spline`,
//! a Catmull-Rom curve from the second point to the last but one, also written
//! `cb_spline`; and `b_spline`, the uniform cubic B-spline, which passes near its points
//! rather than through them) are sampled at 32 points per segment and swept linearly
//! between them: the envelope of the sampled spheres is within a few millionths of the
//! segment's length of the true one for ordinary curvature. Crossings are the ends of the
//! union of the pieces' intervals along the ray.

use glam::{DVec3, DVec4};

use super::crossing::{Crossing, Param, ShapeParamError, check_finite, clip_to_box};
use super::solve::{SmallRoots, roots_in};
use super::{Aabb, Interval, Ray};

/// Samples per cubic segment.
const SAMPLES: usize = 32;

/// How the spheres are interpolated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SweepKind {
    Linear,
    BSpline,
    CatmullRom,
}

impl SweepKind {
    pub fn min_spheres(self) -> usize {
        match self {
            SweepKind::Linear => 2,
            _ => 4,
        }
    }

    pub fn keyword(self) -> &'static str {
        match self {
            SweepKind::Linear => "linear_spline",
            SweepKind::BSpline => "b_spline",
            SweepKind::CatmullRom => "cubic_spline",
        }
    }
}

/// The cone frustum tangent to two spheres, in the frame of the first: along the unit
/// `axis`, a point at height h and distance rho from the axis is inside when
/// `nh h + nr rho <= r0` for h in [ha, hb] (the two circles of tangency).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Frustum {
    c0: DVec3,
    axis: DVec3,
    r0: f64,
    nh: f64,
    nr: f64,
    ha: f64,
    hb: f64,
    bounds: Aabb,
}

/// A sphere sweep in its canonical place (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct SphereSweep {
    spheres: Vec<(DVec3, f64)>,
    cones: Vec<Frustum>,
    bounds: Aabb,
    pub tolerance: f64,
}

fn sphere_box(c: DVec3, r: f64) -> Aabb {
    Aabb::new(c - DVec3::splat(r), c + DVec3::splat(r))
}

impl SphereSweep {
    /// The sweep through `spheres` (centre, radius).
    pub fn new(kind: SweepKind, spheres: &[(DVec3, f64)]) -> Result<SphereSweep, ShapeParamError> {
        let n = spheres.len();
        let min = kind.min_spheres();
        if n < min {
            return Err(ShapeParamError::TooFewSpheres { kind: kind.keyword(), min, found: n });
        }
        for (i, &(c, r)) in spheres.iter().enumerate() {
            check_finite(&[(Param::Point(i), c.x), (Param::Point(i), c.y), (Param::Point(i), c.z)])?;
            check_finite(&[(Param::Named("radius"), r)])?;
            if r < 0.0 {
                return Err(ShapeParamError::Negative { param: Param::Named("radius"), value: r });
            }
        }
        let p: Vec<DVec4> = spheres.iter().map(|&(c, r)| c.extend(r)).collect();
        let samples: Vec<DVec4> = match kind {
            SweepKind::Linear => p,
            _ => {
                let mut out = Vec::new();
                for i in 0..n - 3 {
                    let [p0, p1, p2, p3] = [p[i], p[i + 1], p[i + 2], p[i + 3]];
                    let (a, b, c, d) = match kind {
                        SweepKind::CatmullRom => (
                            -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3,
                            p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3,
                            0.5 * (p2 - p0),
                            p1,
                        ),
                        _ => (
                            (-p0 + 3.0 * p1 - 3.0 * p2 + p3) / 6.0,
                            (3.0 * p0 - 6.0 * p1 + 3.0 * p2) / 6.0,
                            (-3.0 * p0 + 3.0 * p2) / 6.0,
                            (p0 + 4.0 * p1 + p2) / 6.0,
                        ),
                    };
                    let first = if i == 0 { 0 } else { 1 };
                    for k in first..=SAMPLES {
                        let s = k as f64 / SAMPLES as f64;
                        out.push(((a * s + b) * s + c) * s + d);
                    }
                }
                out
            }
        };
        let spheres: Vec<(DVec3, f64)> = samples.iter().map(|q| (q.truncate(), q.w.max(0.0))).collect();
        let mut cones = Vec::new();
        for w in spheres.windows(2) {
            let ((c0, r0), (c1, r1)) = (w[0], w[1]);
            let len = c0.distance(c1);
            if len <= (r0 - r1).abs() || len == 0.0 {
                continue;
            }
            let axis = (c1 - c0) / len;
            let nh = (r0 - r1) / len;
            let nr = (1.0 - nh * nh).sqrt();
            let bounds = sphere_box(c0, r0).union(sphere_box(c1, r1));
            cones.push(Frustum { c0, axis, r0, nh, nr, ha: r0 * nh, hb: len + r1 * nh, bounds });
        }
        let bounds =
            spheres.iter().fold(sphere_box(spheres[0].0, spheres[0].1), |b, &(c, r)| b.union(sphere_box(c, r)));
        Ok(SphereSweep { spheres, cones, bounds, tolerance: 1e-6 })
    }

    pub fn bounds(&self) -> Option<Aabb> {
        Some(self.bounds)
    }

    /// Every crossing within `range`, ascending, appended to `out`.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let all = Interval::new(f64::NEG_INFINITY, f64::INFINITY);
        if clip_to_box(ray, &self.bounds, all).is_none() {
            return;
        }
        let mut spans: Vec<(f64, DVec3, f64, DVec3)> = Vec::new();
        let mut roots = SmallRoots::new();
        for &(c, r) in &self.spheres {
            if r == 0.0 || clip_to_box(ray, &sphere_box(c, r), all).is_none() {
                continue;
            }
            let w = ray.origin - c;
            roots_in(
                &[ray.dir.length_squared(), 2.0 * w.dot(ray.dir), w.length_squared() - r * r],
                f64::NEG_INFINITY,
                f64::INFINITY,
                &mut roots,
            );
            if let [a, b] = *roots.as_slice() {
                spans.push((a, ray.at(a) - c, b, ray.at(b) - c));
            }
        }
        for f in &self.cones {
            if clip_to_box(ray, &f.bounds, all).is_some()
                && let Some(s) = f.span(ray, &mut roots)
            {
                spans.push(s);
            }
        }
        spans.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut push = |t: f64, n: DVec3| {
            if range.surrounds(t) {
                out.push(Crossing { t, normal: n });
            }
        };
        let mut iter = spans.into_iter();
        let Some(mut cur) = iter.next() else { return };
        for s in iter {
            if s.0 <= cur.2 {
                if s.2 > cur.2 {
                    cur.2 = s.2;
                    cur.3 = s.3;
                }
            } else {
                push(cur.0, cur.1);
                push(cur.2, cur.3);
                cur = s;
            }
        }
        push(cur.0, cur.1);
        push(cur.2, cur.3);
    }

    /// Inside some sphere or frustum of the sweep.
    pub fn inside(&self, p: DVec3) -> bool {
        self.spheres.iter().any(|&(c, r)| p.distance_squared(c) <= r * r) || self.cones.iter().any(|f| f.contains(p))
    }
}

impl Frustum {
    fn contains(&self, p: DVec3) -> bool {
        let w = p - self.c0;
        let h = w.dot(self.axis);
        let rho = (w - h * self.axis).length();
        h >= self.ha && h <= self.hb && self.nh * h + self.nr * rho <= self.r0
    }

    /// The ray's interval inside the frustum, with the normals at its ends.
    fn span(&self, ray: &Ray, roots: &mut SmallRoots) -> Option<(f64, DVec3, f64, DVec3)> {
        let (d, w0) = (ray.dir, ray.origin - self.c0);
        let (h0, hd) = (w0.dot(self.axis), d.dot(self.axis));
        let (nh, nr, r0) = (self.nh, self.nr, self.r0);
        let a = nr * nr * (d.length_squared() - hd * hd) - nh * nh * hd * hd;
        let b = 2.0 * (nr * nr * (w0.dot(d) - h0 * hd) + nh * hd * (r0 - nh * h0));
        let c = nr * nr * (w0.length_squared() - h0 * h0) - (r0 - nh * h0).powi(2);
        roots_in(&[a, b, c], f64::NEG_INFINITY, f64::INFINITY, roots);
        let mut cands: Vec<(f64, DVec3)> = Vec::with_capacity(4);
        let scale = r0.max(self.hb - self.ha).max(1e-300);
        for &t in roots.as_slice() {
            let h = h0 + t * hd;
            if r0 - nh * h >= -1e-12 * scale && h >= self.ha && h <= self.hb {
                let w = w0 + t * d;
                let radial = (w - h * self.axis).normalize_or_zero();
                cands.push((t, nh * self.axis + nr * radial));
            }
        }
        if hd != 0.0 {
            for (h, n) in [(self.ha, -self.axis), (self.hb, self.axis)] {
                let t = (h - h0) / hd;
                if self.contains(ray.at(t)) {
                    cands.push((t, n));
                }
            }
        }
        let lo = cands.iter().min_by(|x, y| x.0.total_cmp(&y.0))?;
        let hi = cands.iter().max_by(|x, y| x.0.total_cmp(&y.0))?;
        (hi.0 > lo.0).then_some((lo.0, lo.1, hi.0, hi.1))
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::{SphereSweep, SweepKind};
    use crate::geometry::crossing::Crossing;
    use crate::geometry::crossing::ShapeParamError;
    use crate::geometry::testkit::{Rng, Solid, all_crossings, check_contract};
    use crate::geometry::{Aabb, Interval, Ray};

    impl Solid for SphereSweep {
        fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
            SphereSweep::crossings(self, ray, range, out);
        }
        fn inside(&self, p: DVec3) -> bool {
            SphereSweep::inside(self, p)
        }
        fn bounds(&self) -> Option<Aabb> {
            SphereSweep::bounds(self)
        }
        /// Not used: these tests judge parity away from the surface themselves.
        fn surface_error(&self, _: DVec3) -> f64 {
            1.0
        }
    }

    /// A capsule: radius 0.5 from (0, 0, 0) to (2, 0, 0).
    fn capsule() -> SphereSweep {
        SphereSweep::new(SweepKind::Linear, &[(DVec3::ZERO, 0.5), (DVec3::new(2.0, 0.0, 0.0), 0.5)]).unwrap()
    }

    #[test]
    fn a_ray_across_the_capsule_meets_the_cylinder() {
        let hits = all_crossings(&capsule(), &Ray::new(DVec3::new(1.0, 3.0, 0.0), DVec3::NEG_Y));
        assert_eq!(hits.len(), 2, "{hits:?}");
        assert!((hits[0].t - 2.5).abs() < 1e-12 && (hits[1].t - 3.5).abs() < 1e-12, "{hits:?}");
        assert!((hits[0].normal.normalize() - DVec3::Y).length() < 1e-12);
        assert!((hits[1].normal.normalize() - DVec3::NEG_Y).length() < 1e-12);
    }

    #[test]
    fn along_the_axis_it_meets_the_end_spheres() {
        let hits = all_crossings(&capsule(), &Ray::new(DVec3::new(-3.0, 0.0, 0.0), DVec3::X));
        let ts: Vec<f64> = hits.iter().map(|c| c.t).collect();
        assert_eq!(ts.len(), 2, "{ts:?}");
        assert!((ts[0] - 2.5).abs() < 1e-12 && (ts[1] - 5.5).abs() < 1e-12, "{ts:?}");
        assert!((hits[0].normal.normalize() - DVec3::NEG_X).length() < 1e-12);
    }

    #[test]
    fn a_tapered_sweep_touches_both_spheres() {
        // Radii 1 and 0.5, centres 3 apart: the cone is tangent to both spheres.
        let s = SphereSweep::new(SweepKind::Linear, &[(DVec3::ZERO, 1.0), (DVec3::new(3.0, 0.0, 0.0), 0.5)]).unwrap();
        let (nh, nr) = (0.5 / 3.0, (1.0f64 - 0.25 / 9.0).sqrt());
        // At height h = 1.5 along the axis the cone's radius is (1 - nh h) / nr.
        let rho = (1.0 - nh * 1.5) / nr;
        let hits = all_crossings(&s, &Ray::new(DVec3::new(1.5, 5.0, 0.0), DVec3::NEG_Y));
        assert_eq!(hits.len(), 2, "{hits:?}");
        assert!((hits[0].t - (5.0 - rho)).abs() < 1e-12, "{hits:?} {rho}");
        let n = hits[0].normal.normalize();
        assert!((n - DVec3::new(nh, nr, 0.0)).length() < 1e-12, "{n:?}");
        assert!(s.inside(DVec3::new(1.5, rho - 1e-9, 0.0)) && !s.inside(DVec3::new(1.5, rho + 1e-9, 0.0)));
    }

    #[test]
    fn crossings_keep_the_contract_and_the_parity() {
        let s = SphereSweep::new(
            SweepKind::CatmullRom,
            &[
                (DVec3::new(-1.0, 0.0, 0.0), 0.2),
                (DVec3::new(0.0, 0.5, 0.0), 0.3),
                (DVec3::new(1.0, 0.0, 0.5), 0.25),
                (DVec3::new(2.0, 0.5, 0.0), 0.3),
                (DVec3::new(3.0, 0.0, 0.0), 0.2),
            ],
        )
        .unwrap();
        let mut rng = Rng::new(9);
        let mut found = 0;
        for _ in 0..300 {
            let ray = rng.ray_at_box(&s.bounds().unwrap());
            check_contract(&s, &ray, Interval::RAY);
            let hits = all_crossings(&s, &ray);
            assert!(hits.len().is_multiple_of(2), "{hits:?}");
            for w in hits.windows(2) {
                let mid = ray.at(0.5 * (w[0].t + w[1].t));
                let before = hits.iter().filter(|c| c.t <= w[0].t).count();
                if w[1].t - w[0].t > 1e-6 {
                    assert_eq!(s.inside(mid), before % 2 == 1, "{hits:?}");
                }
            }
            found += hits.len();
        }
        assert!(found > 100, "{found}");
    }

    #[test]
    fn parameters_are_checked() {
        assert_eq!(
            SphereSweep::new(SweepKind::BSpline, &[(DVec3::ZERO, 1.0); 3]),
            Err(ShapeParamError::TooFewSpheres { kind: "b_spline", min: 4, found: 3 })
        );
    }
}
