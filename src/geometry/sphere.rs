//! `sphere { C, r }` is the unit sphere at the origin, scaled by r and moved to C.
//! Inside is strict, as in POV-Ray: the surface itself is outside.

use glam::DVec3;

use super::{Crossing, Interval, LocalHit, Ray, solve_quadratic};

pub(super) fn intersect(ray: &Ray, range: Interval) -> Option<LocalHit> {
    let (t0, t1) = roots(ray)?;
    let t = [t0, t1].into_iter().find(|&t| range.surrounds(t))?;
    Some(LocalHit { t, normal: ray.at(t) })
}

pub(super) fn crossings(ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
    if let Some((t0, t1)) = roots(ray) {
        for t in [t0, t1] {
            if range.surrounds(t) {
                out.push(Crossing { t, normal: ray.at(t) });
            }
        }
    }
}

pub(super) fn inside(p: DVec3) -> bool {
    p.length_squared() < 1.0
}

fn roots(ray: &Ray) -> Option<(f64, f64)> {
    let (o, d) = (ray.origin, ray.dir);
    solve_quadratic(d.length_squared(), o.dot(d), o.length_squared() - 1.0)
}
