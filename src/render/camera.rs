//! Primary rays for every projection, with POV-Ray's pixel-centre convention
//! (POV_REFERENCE §1) and its mappings, measured against POV-Ray 3.7's own rays.
//!
//! A pixel position becomes image-plane coordinates u, v in [-0.5, 0.5] (u to the
//! right, v up); each projection maps them to a ray. Some leave pixels without a ray
//! (outside a fisheye's circle): those are black, as in POV-Ray.

use std::f64::consts::PI;

use glam::DVec3;

use crate::geometry::Ray;
use crate::scene::flat::{Camera, CameraKind};

/// The ray through image position (`x`, `y`) in pixel units: (0, 0) is the top-left
/// corner of the image and (x + 0.5, y + 0.5) the centre of pixel (x, y). `None` where
/// the projection has no ray.
pub fn primary_ray(camera: &Camera, x: f64, y: f64, width: u32, height: u32) -> Option<Ray> {
    let u = x / f64::from(width) - 0.5;
    let v = 0.5 - y / f64::from(height);
    project(camera, u, v)
}

/// The ray for image-plane coordinates (u, v).
pub fn project(c: &Camera, u: f64, v: f64) -> Option<Ray> {
    let (r, up, d) = (c.right, c.up, c.direction);
    let unit = |w: DVec3| w.normalize_or_zero();
    let ray = |dir: DVec3| Some(Ray::new(c.location, dir.normalize()));
    match c.kind {
        CameraKind::Perspective => ray(d + u * r + v * up),
        CameraKind::Orthographic => Some(Ray::new(c.location + u * r + v * up, d.normalize())),
        CameraKind::Fisheye => {
            // A circle of radius 1 in coordinates stretched by the frame's aspect ratio;
            // the distance from its centre is the angle from the view direction.
            let (x0, y0) = (2.0 * u * r.length() / up.length(), 2.0 * v);
            let rad = x0.hypot(y0);
            if rad > 1.0 {
                return None;
            }
            let phi = y0.atan2(x0);
            let theta = rad * c.angle / 2.0;
            ray(theta.sin() * (phi.cos() * unit(r) + phi.sin() * unit(up)) + theta.cos() * unit(d))
        }
        CameraKind::UltraWideAngle => {
            // The vertical angle is the horizontal one scaled by |up| / |right|.
            let ax = u * c.angle;
            let ay = v * c.angle * up.length() / r.length();
            ray(ax.sin() * unit(r) + ay.sin() * unit(up) + ax.cos() * ay.cos() * unit(d))
        }
        CameraKind::Omnimax => omnimax(c, u, v),
        CameraKind::Panoramic => {
            // Cylindrical equirectangular: 180 degrees around, the vertical by tangent,
            // with the vectors' lengths as the ellipsoid's axes.
            let a = (0.5 - u) * PI;
            ray(a.cos() * r + (PI * v).tan() * up + a.sin() * d)
        }
        CameraKind::Cylinder(k) => cylinder(c, k, u, v),
        CameraKind::Spherical => {
            let (h, e) = (u * c.angle, v * c.angle_v);
            ray(h.sin() * e.cos() * unit(r) + e.sin() * unit(up) + h.cos() * e.cos() * unit(d))
        }
    }
}

/// The four cylindrical projections: 1 and 3 wrap the horizontal angle around a
/// vertical cylinder, 2 and 4 the vertical angle around a horizontal one; in 1 and 2 the
/// viewpoint is fixed, in 3 and 4 it moves along the cylinder's axis.
fn cylinder(c: &Camera, kind: u8, u: f64, v: f64) -> Option<Ray> {
    let (r, up, d) = (c.right, c.up, c.direction);
    let unit = |w: DVec3| w.normalize_or_zero();
    let (origin, dir) = match kind {
        1 => {
            let a = u * c.angle;
            (c.location, a.sin() * unit(r) + v * up + a.cos() * unit(d))
        }
        2 => {
            let a = v * c.angle;
            (c.location, u * r + a.sin() * unit(up) + a.cos() * unit(d))
        }
        3 => {
            let a = u * c.angle;
            (c.location + v * up, a.sin() * unit(r) + a.cos() * unit(d))
        }
        _ => {
            let a = v * c.angle;
            (c.location + u * r, a.sin() * unit(up) + a.cos() * unit(d))
        }
    };
    Some(Ray::new(origin, dir.normalize()))
}

/// The omnimax projection: a 180 degree fisheye whose circle is moved down and cut
/// at the top, as the dome theatres' films are.
fn omnimax(c: &Camera, u: f64, v: f64) -> Option<Ray> {
    let (r, up, d) = (c.right, c.up, c.direction);
    let unit = |w: DVec3| w.normalize_or_zero();
    let aspect = r.length() / up.length();
    let (x0, y0) = (2.0 * u * aspect, 2.0 * v + OMNIMAX_SHIFT);
    let rad = x0.hypot(y0);
    if rad > 1.0 {
        return None;
    }
    let phi = y0.atan2(x0);
    let theta = rad * PI / 2.0;
    Some(Ray::new(
        c.location,
        (theta.sin() * (phi.cos() * unit(r) + phi.sin() * unit(up)) + theta.cos() * unit(d)).normalize(),
    ))
}

/// How far the omnimax circle's centre sits below the image centre, in half-heights.
const OMNIMAX_SHIFT: f64 = 0.25;

#[cfg(test)]
mod tests {
    use super::*;

    fn camera(kind: CameraKind, angle_deg: f64) -> Camera {
        Camera {
            kind,
            location: DVec3::ZERO,
            direction: DVec3::Z,
            right: DVec3::X * 1.33,
            up: DVec3::Y,
            angle: angle_deg.to_radians(),
            angle_v: (angle_deg / 2.0).to_radians(),
            blur: None,
            normal: crate::scene::flat::NONE,
        }
    }

    /// POV_REFERENCE §1 [E:cam1]: the pixel centres of an 8-wide image with the default
    /// right vector sit at ((i + 0.5) / 8 - 0.5) * 1.33 on the plane z = 1.
    #[test]
    fn pixel_centres_match_pov_ray() {
        let cam = camera(CameraKind::Perspective, 90.0);
        let expected = [-0.5819, -0.4156, -0.2493, -0.0831, 0.0831, 0.2493, 0.4156, 0.5819];
        for (i, want) in expected.iter().enumerate() {
            let r = primary_ray(&cam, i as f64 + 0.5, 3.5, 8, 8).unwrap();
            let at_plane = r.dir / r.dir.z;
            assert!((at_plane.x - want).abs() < 1e-4, "pixel {i}: {} vs {want}", at_plane.x);
        }
        // Row 0 is the top of the image.
        assert!(primary_ray(&cam, 4.0, 0.5, 8, 8).unwrap().dir.y > 0.0);
    }

    /// Ray directions POV-Ray 3.7 traced for a 16x12 image (location 0, look_at z,
    /// default right and up), read back from a render; pixel (7, 5) and (0, 0).
    #[test]
    fn projections_match_pov_rays_rays() {
        // Kind, angle, the ray of pixel (7, 5), the ray of pixel (0, 0) if it has one.
        type Case = (CameraKind, f64, [f64; 3], Option<[f64; 3]>);
        let cases: [Case; 7] = [
            (CameraKind::Fisheye, 180.0, [-0.12984, 0.13014, 0.98297], None),
            (CameraKind::Panoramic, 90.0, [-0.12877, 0.13005, 0.98309], Some([-0.17165, 0.98508, 0.01271])),
            (CameraKind::UltraWideAngle, 150.0, [-0.08171, 0.08193, 0.99329], Some([-0.75729, 0.63113, 0.16796])),
            (CameraKind::Cylinder(1), 160.0, [-0.08708, 0.04164, 0.99533], Some([-0.87808, 0.41665, 0.23528])),
            (CameraKind::Cylinder(2), 160.0, [-0.04152, 0.11598, 0.99237], Some([-0.52905, 0.81295, 0.24337])),
            (CameraKind::Spherical, 360.0, [-0.19341, 0.13054, 0.97238], Some([-0.02547, 0.99145, -0.12801])),
            (CameraKind::Fisheye, 120.0, [-0.08684, 0.08705, 0.9924], None),
        ];
        for (kind, angle, at_7_5, at_0_0) in cases {
            let mut cam = camera(kind, angle);
            if kind == CameraKind::Spherical {
                cam.angle_v = 180f64.to_radians();
            }
            let dir = |x: f64, y: f64| primary_ray(&cam, x + 0.5, y + 0.5, 16, 12).map(|r| r.dir);
            let got = dir(7.0, 5.0).expect("a ray");
            assert!(got.abs_diff_eq(DVec3::from_array(at_7_5), 1e-4), "{kind:?}: {got} vs {at_7_5:?}");
            match at_0_0 {
                Some(want) => {
                    let got = dir(0.0, 0.0).expect("a ray in the corner");
                    assert!(got.abs_diff_eq(DVec3::from_array(want), 1e-4), "{kind:?} corner: {got} vs {want:?}");
                }
                // Outside the fisheye's circle: no ray, black in POV-Ray.
                None => assert!(dir(0.0, 0.0).is_none(), "{kind:?}"),
            }
        }
    }

    #[test]
    fn orthographic_rays_are_parallel_and_moving_viewpoints_move() {
        let mut cam = camera(CameraKind::Orthographic, 90.0);
        cam.right = DVec3::X * 8.0;
        cam.up = DVec3::Y * 6.0;
        let r = primary_ray(&cam, 0.5, 0.5, 16, 12).unwrap();
        assert!(r.origin.abs_diff_eq(DVec3::new(-3.75, 2.75, 0.0), 1e-9));
        assert_eq!(r.dir, DVec3::Z);
        // cylinder 3: the viewpoint moves up the axis with v (POV-Ray: y 0.04167 at row 5).
        let cam = camera(CameraKind::Cylinder(3), 160.0);
        let r = primary_ray(&cam, 7.5, 5.5, 16, 12).unwrap();
        assert!((r.origin.y - 0.041667).abs() < 1e-5 && r.dir.y == 0.0);
    }
}
