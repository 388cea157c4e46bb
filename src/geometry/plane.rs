//! `plane { N, d }` is the plane y = 0 (normal +y) rotated onto N and moved d along it.
//! Its inside is the half-space opposite the normal, y < 0 (with POV-Ray's 1e-10 slack).

use glam::DVec3;

use super::{Crossing, Interval, LocalHit, Ray};

pub(super) fn intersect(ray: &Ray, range: Interval) -> Option<LocalHit> {
    intersect_heights(ray.origin.y, ray.dir.y, range)
}

/// The hit of a ray whose origin and direction have object-space heights `oy` and
/// `dy`: all a plane needs, so that the tracer can skip the rest of the object-space ray.
#[inline]
pub(super) fn intersect_heights(oy: f64, dy: f64, range: Interval) -> Option<LocalHit> {
    let t = root(oy, dy)?;
    range.surrounds(t).then_some(LocalHit::new(t, DVec3::Y))
}

pub(super) fn crossings(ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
    if let Some(t) = root(ray.origin.y, ray.dir.y).filter(|&t| range.surrounds(t)) {
        out.push(Crossing { t, normal: DVec3::Y });
    }
}

pub(super) fn inside(p: DVec3) -> bool {
    p.y < 1e-10
}

fn root(oy: f64, dy: f64) -> Option<f64> {
    (dy != 0.0).then(|| -oy / dy)
}
