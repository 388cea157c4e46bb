//! `sphere { C, r }` is the unit sphere at the origin, scaled by r and moved to C.
//! Inside is strict, as in POV-Ray: the surface itself is outside.

use glam::{DVec2, DVec3};

use super::{Crossing, Interval, LocalHit, Ray, solve_quadratic};

pub(super) fn intersect(ray: &Ray, range: Interval) -> Option<LocalHit> {
    let (t0, t1) = roots(ray)?;
    let t = [t0, t1].into_iter().find(|&t| range.surrounds(t))?;
    Some(LocalHit::new(t, ray.at(t)))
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

/// POV-Ray's spherical surface coordinates of a point `p` of the unit sphere (any point
/// but the centre): u the angle about y from +x towards +z, v the latitude, both 0..1.
pub(super) fn uv(p: DVec3) -> DVec2 {
    let d = p.normalize_or_zero();
    DVec2::new(turn_about_y(d), 0.5 + d.y.clamp(-1.0, 1.0).asin() / std::f64::consts::PI)
}

/// The angle of `p` about the y axis from +x towards +z, as a fraction of a turn in
/// [0, 1); 0 on the axis.
pub(super) fn turn_about_y(p: DVec3) -> f64 {
    if p.x * p.x + p.z * p.z <= 1e-10 {
        return 0.0;
    }
    let turn = p.z.atan2(p.x) / std::f64::consts::TAU;
    if turn < 0.0 { turn + 1.0 } else { turn }
}
