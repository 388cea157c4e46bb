//! `cylinder { P1, P2, r [open] }` is the unit cylinder around the y axis, radius 1,
//! y in [0, 1], stretched from P1 to P2 and scaled by r across. Its inside is the solid
//! cylinder, caps or not.

use glam::DVec3;

use super::{Crossing, Interval, LocalHit, Ray, solve_quadratic};

pub(super) fn intersect(ray: &Ray, range: Interval, open: bool) -> Option<LocalHit> {
    candidates(ray, open).into_iter().flatten().filter(|h| range.surrounds(h.t)).min_by(|a, b| a.t.total_cmp(&b.t))
}

pub(super) fn crossings(ray: &Ray, range: Interval, open: bool, out: &mut Vec<Crossing>) {
    let start = out.len();
    for h in candidates(ray, open).into_iter().flatten() {
        if range.surrounds(h.t) {
            out.push(Crossing { t: h.t, normal: h.normal });
        }
    }
    out[start..].sort_unstable_by(|a, b| a.t.total_cmp(&b.t));
}

/// The solid cylinder, even when `open` (POV-Ray's 1e-10 slack).
pub(super) fn inside(p: DVec3) -> bool {
    const SLACK: f64 = 1e-10;
    p.x * p.x + p.z * p.z <= 1.0 + SLACK && (-SLACK..=1.0 + SLACK).contains(&p.y)
}

/// The side hits within 0 <= y <= 1 and, unless open, the cap hits within the unit disc.
fn candidates(ray: &Ray, open: bool) -> [Option<LocalHit>; 4] {
    let (o, d) = (ray.origin, ray.dir);
    let mut out = [None; 4];
    let a = d.x * d.x + d.z * d.z;
    if let Some((t0, t1)) = solve_quadratic(a, o.x * d.x + o.z * d.z, o.x * o.x + o.z * o.z - 1.0) {
        for (slot, t) in [t0, t1].into_iter().enumerate() {
            let p = ray.at(t);
            if (0.0..=1.0).contains(&p.y) {
                out[slot] = Some(LocalHit::new(t, DVec3::new(p.x, 0.0, p.z)));
            }
        }
    }
    if !open && d.y != 0.0 {
        for (slot, (y, ny)) in [(0.0, -1.0), (1.0, 1.0)].into_iter().enumerate() {
            let t = (y - o.y) / d.y;
            let p = ray.at(t);
            if p.x * p.x + p.z * p.z <= 1.0 {
                out[2 + slot] = Some(LocalHit::new(t, DVec3::new(0.0, ny, 0.0)));
            }
        }
    }
    out
}
