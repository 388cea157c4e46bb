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
    let (u, v) = image_plane(x, y, width, height);
    project(camera, u, v)
}

/// The image-plane coordinates (u, v) of image position (`x`, `y`) in pixel units.
pub fn image_plane(x: f64, y: f64, width: u32, height: u32) -> (f64, f64) {
    (x / f64::from(width) - 0.5, 0.5 - y / f64::from(height))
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
            // The distance from the circle's centre is the angle from the view direction.
            let (x0, y0) = fisheye_disc(c, u, v);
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

/// Where a camera `normal { }` is evaluated for the ray at image-plane (u, v): POV-Ray's
/// `(x0, y0, 0)`, the two coordinates each projection computes its ray from. They are
/// u and v themselves for the pinhole and orthographic cameras, and angles for most
/// others: a fisheye's or omnimax's polar angle and angle from the view direction, an
/// ultra-wide or spherical camera's two angles, a cylinder camera's angle and height.
pub fn lens_point(c: &Camera, u: f64, v: f64) -> DVec3 {
    let (r, up) = (c.right.length(), c.up.length());
    let (x0, y0) = match c.kind {
        CameraKind::Perspective | CameraKind::Orthographic => (u, v),
        CameraKind::Fisheye => {
            let (x, y) = fisheye_disc(c, u, v);
            (polar_angle(x, y), x.hypot(y) * c.angle / 2.0)
        }
        CameraKind::Omnimax => {
            let (x, y, radius) = omnimax_disc(c, u, v);
            (polar_angle(x, y), omnimax_angle(x.hypot(y) / radius))
        }
        CameraKind::UltraWideAngle => (u * c.angle, v * c.angle * up / r),
        CameraKind::Panoramic => ((0.5 - u) * PI, v * PI),
        CameraKind::Cylinder(1 | 3) => (u * c.angle, v * up),
        CameraKind::Cylinder(_) => (u * r, v * c.angle),
        CameraKind::Spherical => (u * c.angle, v * c.angle_v),
    };
    DVec3::new(x0, y0, 0.0)
}

/// A fisheye's coordinates for image-plane (u, v): its circle has radius 1, in
/// coordinates stretched by the frame's aspect ratio.
fn fisheye_disc(c: &Camera, u: f64, v: f64) -> (f64, f64) {
    (2.0 * u * c.right.length() / c.up.length(), 2.0 * v)
}

/// An omnimax camera's coordinates for image-plane (u, v), in half-heights from its
/// circle's centre (which sits below the frame's centre when the circle is taller than
/// the frame), and the circle's radius.
fn omnimax_disc(c: &Camera, u: f64, v: f64) -> (f64, f64, f64) {
    let aspect = c.right.length() / c.up.length();
    let radius = aspect.min(OMNIMAX_MAX_RADIUS);
    (2.0 * u * aspect, 2.0 * v + (radius - 1.0).max(0.0), radius)
}

/// The polar angle of (x, y) as POV-Ray's fisheye cameras take it: from the arcsine,
/// in [-pi/2, 3 pi/2), and 0 at the centre.
fn polar_angle(x: f64, y: f64) -> f64 {
    let rad = x.hypot(y);
    match rad {
        0.0 => 0.0,
        _ if x < 0.0 => PI - (y / rad).asin(),
        _ => (y / rad).asin(),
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

/// The omnimax projection, as POV-Ray 3.7 renders it (measured from its rays): a
/// fisheye about the view direction, whose angle from that direction grows with the
/// distance from the circle's centre by the measured [`OMNIMAX_ANGLES`], from 0 at the
/// centre to 90 degrees at the rim.
/// - The circle's radius is the frame's half-width, but at most [`OMNIMAX_MAX_RADIUS`]
///   half-heights; a circle larger than the frame is tall has its top at the frame's top.
/// - Rays more than 45 degrees below the view direction are not traced, which a wide
///   frame's bottom edge just reaches.
fn omnimax(c: &Camera, u: f64, v: f64) -> Option<Ray> {
    let (r, up, d) = (c.right, c.up, c.direction);
    let unit = |w: DVec3| w.normalize_or_zero();
    let (x0, y0, radius) = omnimax_disc(c, u, v);
    let rho = x0.hypot(y0) / radius;
    if rho > 1.0 {
        return None;
    }
    let phi = y0.atan2(x0);
    let theta = omnimax_angle(rho);
    let (ru, uu, du) = (unit(r), unit(up), unit(d));
    let dir = theta.sin() * (phi.cos() * ru + phi.sin() * uu) + theta.cos() * du;
    // Below the plane through the right vector at 45 degrees down: no ray.
    if dir.dot(uu) + dir.dot(du) < 0.0 {
        return None;
    }
    Some(Ray::new(c.location, dir.normalize()))
}

/// The omnimax angle from the view direction, in degrees, at distances 0, 1/40, ...,
/// 1 from the circle's centre (as fractions of its radius): read from POV-Ray 3.7's
/// rays along a 400-pixel radius, to within 0.01 degrees.
const OMNIMAX_ANGLES: [f64; 41] = [
    0.0000, 2.0218, 4.0426, 6.0622, 8.0808, 10.0978, 12.1115, 14.1242, 16.1332, 18.1397, 20.1449, 22.1467, 24.1484,
    26.1475, 28.1460, 30.1466, 32.1479, 34.1544, 36.1654, 38.1842, 40.2132, 42.2559, 44.3138, 46.3905, 48.4913,
    50.6199, 52.7807, 54.9788, 57.2200, 59.5095, 61.8547, 64.2623, 66.7395, 69.2960, 71.9375, 74.6753, 77.5189,
    80.4772, 83.5631, 86.7879, 90.1617,
];

/// The largest omnimax circle, in half-heights of the frame: the one for which the
/// frame's bottom edge lies at [`OMNIMAX_ANGLES`]' 45 degrees below the view direction
/// when the circle's top is at the frame's top.
const OMNIMAX_MAX_RADIUS: f64 = 1.28348;

/// The angle in radians at distance `rho` (0 to 1) from the omnimax circle's centre:
/// Catmull-Rom through [`OMNIMAX_ANGLES`], which is odd about the centre.
fn omnimax_angle(rho: f64) -> f64 {
    let n = OMNIMAX_ANGLES.len() - 1;
    let at = |k: isize| -> f64 {
        if k < 0 {
            -OMNIMAX_ANGLES[(-k) as usize]
        } else if k as usize > n {
            2.0 * OMNIMAX_ANGLES[n] - OMNIMAX_ANGLES[n - 1]
        } else {
            OMNIMAX_ANGLES[k as usize]
        }
    };
    let x = rho.clamp(0.0, 1.0) * n as f64;
    let i = (x.floor() as isize).min(n as isize - 1);
    let t = x - i as f64;
    let (p0, p1, p2, p3) = (at(i - 1), at(i), at(i + 1), at(i + 2));
    let degrees = 0.5
        * (2.0 * p1
            + (p2 - p0) * t
            + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t * t
            + (3.0 * p1 - p0 - 3.0 * p2 + p3) * t * t * t);
    degrees.to_radians()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The camera normal's evaluation points: the image-plane coordinates for the
    /// pinhole, angles for the others, with POV-Ray's arcsine polar angle.
    #[test]
    fn lens_points_follow_povray() {
        let c = camera(CameraKind::Perspective, 60.0);
        assert_eq!(lens_point(&c, 0.25, -0.1), DVec3::new(0.25, -0.1, 0.0));
        let c = camera(CameraKind::Panoramic, 60.0);
        assert!((lens_point(&c, 0.25, -0.1) - DVec3::new(0.25 * PI, -0.1 * PI, 0.0)).length() < 1e-12);
        assert_eq!(polar_angle(0.0, 0.0), 0.0);
        assert!((polar_angle(-1.0, 0.0) - PI).abs() < 1e-12);
        assert!((polar_angle(0.0, -1.0) + PI / 2.0).abs() < 1e-12);
        // Below and to the left: past pi, not negative as atan2 would have it.
        assert!((polar_angle(-1.0, -1.0) - 1.25 * PI).abs() < 1e-12);
    }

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

    /// Omnimax rays against POV-Ray 3.7's own, read from its render of a sky encoding
    /// the ray direction (160 x 120, `right x*4/3`): pixel (40, 30), pixel (120, 90), the
    /// top centre, and the pixel nearest the circle's centre, which sits 17 pixels below
    /// the frame's centre.
    #[test]
    fn omnimax_rays_match_pov_ray() {
        let mut cam = camera(CameraKind::Omnimax, 0.0);
        cam.right = DVec3::X * 4.0 / 3.0;
        let cases = [
            ((40, 30), DVec3::new(-0.5913, 0.6962, 0.4072)),
            ((120, 90), DVec3::new(0.667, -0.2222, 0.7111)),
            ((80, 0), DVec3::new(0.0065, 0.9999, 0.0127)),
            ((80, 76), DVec3::new(0.0092, 0.0093, 0.9999)),
        ];
        for ((x, y), want) in cases {
            let ray = primary_ray(&cam, x as f64 + 0.5, y as f64 + 0.5, 160, 120).expect("inside the circle");
            assert!((ray.dir - want).length() < 2e-3, "pixel ({x}, {y}): {} against {want}", ray.dir);
        }
        // The frame's corners are outside the circle.
        assert!(primary_ray(&cam, 0.5, 119.5, 160, 120).is_none());
    }

    /// In a square frame the omnimax circle fills the frame, centred, and rays more than
    /// 45 degrees below the view direction are cut: POV-Ray traces rows 0 to 92 of the
    /// centre column of a 120 x 120 image, and row 60's ray is the view direction
    /// tilted 0.67 degrees down.
    #[test]
    fn a_square_omnimax_frame_is_cut_45_degrees_down() {
        let mut cam = camera(CameraKind::Omnimax, 0.0);
        cam.right = DVec3::X;
        let at = |row: u32| primary_ray(&cam, 60.0, f64::from(row) + 0.5, 120, 120);
        assert!(at(92).is_some() && at(93).is_none());
        let level = at(60).unwrap().dir;
        assert!((level.y.atan2(level.z).to_degrees() + 0.674).abs() < 0.02, "{level}");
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
