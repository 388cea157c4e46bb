//! `cone { P1, r1, P2, r2 [open] }` is a slice of the unit cone x^2 + z^2 = y^2: the
//! apex at the origin, radius 1 at y = 1, cut at y = `cut` (the ratio of the small
//! radius to the large one; 0 for a pointed cone). The matrix puts the large end at
//! the end with the larger radius. Its inside is the solid frustum, caps or not.

use glam::DVec3;

use super::{Crossing, Interval, LocalHit, Ray, solve_quadratic};

pub(super) fn intersect(ray: &Ray, range: Interval, open: bool, cut: f64) -> Option<LocalHit> {
    candidates(ray, open, cut).into_iter().flatten().filter(|h| range.surrounds(h.t)).min_by(|a, b| a.t.total_cmp(&b.t))
}

pub(super) fn crossings(ray: &Ray, range: Interval, open: bool, cut: f64, out: &mut Vec<Crossing>) {
    let start = out.len();
    for h in candidates(ray, open, cut).into_iter().flatten() {
        if range.surrounds(h.t) {
            out.push(Crossing { t: h.t, normal: h.normal });
        }
    }
    out[start..].sort_unstable_by(|a, b| a.t.total_cmp(&b.t));
}

/// The solid frustum, even when `open` (POV-Ray's 1e-10 slack).
pub(super) fn inside(p: DVec3, cut: f64) -> bool {
    const SLACK: f64 = 1e-10;
    p.x * p.x + p.z * p.z <= p.y * p.y + SLACK && (cut - SLACK..=1.0 + SLACK).contains(&p.y)
}

/// Side hits with cut <= y <= 1 (which also rules out the mirrored lower nappe) and,
/// unless open, hits on the cap discs at y = 1 (radius 1) and y = cut (radius cut).
fn candidates(ray: &Ray, open: bool, cut: f64) -> [Option<LocalHit>; 4] {
    let (o, d) = (ray.origin, ray.dir);
    let mut out = [None; 4];
    let a = d.x * d.x + d.z * d.z - d.y * d.y;
    let half_b = o.x * d.x + o.z * d.z - o.y * d.y;
    let c = o.x * o.x + o.z * o.z - o.y * o.y;
    let roots = if a.abs() < 1e-12 {
        // The ray runs parallel to a generator line: one root.
        (half_b != 0.0).then(|| {
            let t = -c / (2.0 * half_b);
            (t, t)
        })
    } else {
        solve_quadratic(a, half_b, c)
    };
    if let Some((t0, t1)) = roots {
        for (slot, t) in [t0, t1].into_iter().enumerate() {
            if slot == 1 && t1 == t0 {
                break;
            }
            let p = ray.at(t);
            if (cut..=1.0).contains(&p.y) {
                out[slot] = Some(LocalHit::new(t, DVec3::new(p.x, -p.y, p.z)));
            }
        }
    }
    if !open && d.y != 0.0 {
        for (slot, (y, ny)) in [(cut, -1.0), (1.0, 1.0)].into_iter().enumerate() {
            if y <= 0.0 {
                continue; // a pointed cone has no small cap
            }
            let t = (y - o.y) / d.y;
            let p = ray.at(t);
            if p.x * p.x + p.z * p.z <= y * y {
                out[2 + slot] = Some(LocalHit::new(t, DVec3::new(0.0, ny, 0.0)));
            }
        }
    }
    out
}
