//! Resolving a written camera into the four vectors the tracer uses.
//!
//! POV-Ray applies camera modifiers in a fixed order, whatever order they are written
//! in: right, direction, angle, up, sky, location, look_at, then the transforms.
//! rayscene differs in one deliberate way: without `right`, pixels are square
//! (`right = x * width / height`) instead of POV-Ray's fixed `<1.33, 0, 0>`.

use glam::DVec3;

use super::flat::{Camera, FocalBlur};
use super::graph::{CameraKind, CameraSpec};
use crate::diag::Diagnostic;
use crate::eval::Dialect;

pub fn resolve(spec: &CameraSpec, (width, height): (u32, u32), dialect: Dialect) -> Result<Camera, Diagnostic> {
    // POV-Ray's default right is <1.33, 0, 0> whatever the image; rayscene's gives
    // square pixels.
    let default_right = match dialect {
        Dialect::Pov => DVec3::X * 1.33,
        Dialect::Scn => DVec3::X * (f64::from(width) / f64::from(height)),
    };
    let mut right = spec.right.unwrap_or(default_right);
    let mut direction = spec.direction.unwrap_or(DVec3::Z);
    let angle = check_angle(spec)?;
    if spec.kind == CameraKind::Perspective
        && let Some(a) = angle
    {
        // `angle` is the horizontal field of view measured against |right|.
        direction = direction.normalize_or(DVec3::Z) * (0.5 * right.length() / (a.to_radians() / 2.0).tan());
    }
    let mut up = spec.up.unwrap_or(DVec3::Y);
    let sky = spec.sky.unwrap_or(DVec3::Y);
    let location = spec.location.unwrap_or(DVec3::ZERO);
    if spec.kind == CameraKind::Orthographic {
        let k = orthographic_scale(spec, angle, location, right, direction);
        right *= k;
        up *= k;
    }
    if let Some((target, span)) = spec.look_at {
        (direction, right, up) = look_at(target, span, location, sky, direction, right, up)?;
    }
    let blur = focal_blur(spec, location, direction)?;
    let (h_default, v_default) = if spec.kind == CameraKind::Spherical { (360.0, 180.0) } else { (90.0, 90.0) };
    let angle_h = angle.unwrap_or(h_default);
    let angle_v = spec.angle_v.unwrap_or(if spec.angle.is_some() { angle_h / 2.0 } else { v_default });
    let mut camera = Camera {
        kind: spec.kind,
        location,
        direction,
        right,
        up,
        angle: angle_h.to_radians(),
        angle_v: angle_v.to_radians(),
        blur,
        normal: super::flat::NONE,
    };
    if let Some(t) = spec.transform {
        camera.location = t.transform_point3(camera.location);
        camera.direction = t.transform_vector3(camera.direction);
        camera.right = t.transform_vector3(camera.right);
        camera.up = t.transform_vector3(camera.up);
    }
    check(&camera, spec)?;
    Ok(camera)
}

/// How much an orthographic camera's right and up grow, as in POV-Ray: with an angle,
/// to the width the angle spans at the look_at point; without one, and with neither
/// `right` nor `up` written, to the area a perspective camera sees there (its direction's
/// length against the distance). POV-Ray's default look_at is one unit ahead.
fn orthographic_scale(spec: &CameraSpec, angle: Option<f64>, location: DVec3, right: DVec3, direction: DVec3) -> f64 {
    let target = spec.look_at.map_or(DVec3::Z, |(t, _)| t);
    let distance = (target - location).length();
    match angle {
        Some(a) => 2.0 * (a.to_radians() / 2.0).tan() * distance / right.length(),
        None if spec.right.is_none() && spec.up.is_none() && distance > 1e-10 && direction.length() > 1e-10 => {
            distance / direction.length()
        }
        None => 1.0,
    }
}

/// `look_at`: the direction turns to the target and right and up follow, with their
/// lengths and the frame's handedness kept (POV_REFERENCE §1).
fn look_at(
    target: DVec3,
    span: crate::diag::Span,
    location: DVec3,
    sky: DVec3,
    direction: DVec3,
    right: DVec3,
    up: DVec3,
) -> Result<(DVec3, DVec3, DVec3), Diagnostic> {
    let (dl, ul, rl) = (direction.length(), up.length(), right.length());
    let handedness = up.cross(direction).dot(right);
    let to_target = target - location;
    if to_target.length_squared() < 1e-10 {
        return Err(Diagnostic::error("rayscene::camera", "the camera looks at its own location", span)
            .with_label("`look_at` equals `location`")
            .with_help("move the `look_at` point away from the camera"));
    }
    let d = to_target.normalize();
    // Looking straight along `sky` leaves the roll undefined: keep the old right.
    let r = sky.cross(d).try_normalize().unwrap_or_else(|| right.normalize_or(DVec3::X));
    let u = d.cross(r);
    Ok((d * dl, r * rl * if handedness > 0.0 { 1.0 } else { -1.0 }, u * ul))
}

/// The angle, checked for the camera kind: a perspective camera's must be less than
/// 180 degrees; the wide projections take up to 360.
fn check_angle(spec: &CameraSpec) -> Result<Option<f64>, Diagnostic> {
    let Some((angle, span)) = spec.angle else { return Ok(None) };
    let (max, what) = match spec.kind {
        CameraKind::Perspective | CameraKind::Orthographic => (180.0, "less than 180"),
        _ => (360.0 + 1e-9, "at most 360"),
    };
    if !(angle > 0.0 && angle < max) {
        return Err(Diagnostic::error("rayscene::camera", format!("camera angle {angle} is out of range"), span)
            .with_label(format!("must be more than 0 and {what} degrees"))
            .with_help("`angle` is the full horizontal field of view in degrees, e.g. `angle 60`"));
    }
    if let Some(v) = spec.angle_v.filter(|v| !(*v > 0.0 && *v <= 360.0)) {
        return Err(Diagnostic::error("rayscene::camera", format!("vertical camera angle {v} is out of range"), span)
            .with_label("must be more than 0 and at most 360 degrees"));
    }
    Ok(Some(angle))
}

/// Focal blur from `aperture` and `focal_point`, with POV-Ray's defaults: 16 samples
/// at most, confidence 0.9, variance 1/128.
fn focal_blur(spec: &CameraSpec, location: DVec3, direction: DVec3) -> Result<Option<FocalBlur>, Diagnostic> {
    let b = &spec.blur;
    if b.aperture <= 0.0 {
        return Ok(None);
    }
    let Some(focus) = b.focal_point else {
        return Err(Diagnostic::error("rayscene::camera", "focal blur needs a `focal_point`", b.span)
            .with_label("`aperture` without `focal_point`")
            .with_help("add `focal_point <x, y, z>`: the point that is in focus"));
    };
    let focal_distance = (focus - location).dot(direction.normalize_or(DVec3::Z));
    let (min_samples, max_samples) = b.samples.unwrap_or((4, 16));
    Ok(Some(FocalBlur {
        aperture: b.aperture,
        focal_distance: if focal_distance.abs() < 1e-9 { 1.0 } else { focal_distance },
        min_samples: min_samples.max(1),
        max_samples: max_samples.max(min_samples.max(1)),
        confidence: b.confidence.unwrap_or(0.9),
        variance: b.variance.unwrap_or(1.0 / 128.0),
    }))
}

/// A camera whose vectors are zero, parallel or not finite sees nothing: an error, like
/// an object whose transforms collapse it.
fn check(c: &Camera, spec: &CameraSpec) -> Result<(), Diagnostic> {
    let vectors = [("location", c.location), ("direction", c.direction), ("right", c.right), ("up", c.up)];
    let problem = vectors
        .into_iter()
        .find_map(|(name, v)| {
            if !v.is_finite() {
                Some(format!("the camera's `{name}` is not finite"))
            } else if name != "location" && v.length_squared() < 1e-24 {
                Some(format!("the camera's `{name}` vector is zero"))
            } else {
                None
            }
        })
        .or_else(|| {
            let volume = c.right.cross(c.up).dot(c.direction).abs();
            let scale = c.right.length() * c.up.length() * c.direction.length();
            (volume <= 1e-12 * scale).then(|| "the camera's `right`, `up` and `direction` lie in one plane".to_string())
        });
    match problem {
        None => Ok(()),
        Some(message) => Err(Diagnostic::error("rayscene::camera", message, spec.span)
            .with_label("this camera cannot form an image")
            .with_help("`direction` points into the scene; `right` and `up` span the image and must not be zero or parallel to it")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diag::Span;

    fn spec() -> CameraSpec {
        CameraSpec::default()
    }

    #[test]
    fn default_camera_has_square_pixels() {
        let c = resolve(&spec(), (800, 600), Dialect::Scn).unwrap();
        assert_eq!(c.right, DVec3::new(800.0 / 600.0, 0.0, 0.0));
        assert_eq!(c.up, DVec3::Y);
        assert_eq!(c.direction, DVec3::Z);
    }

    #[test]
    fn angle_sets_the_horizontal_field_of_view() {
        let s = CameraSpec { angle: Some((90.0, Span::default())), right: Some(DVec3::X * 1.33), ..spec() };
        let c = resolve(&s, (4, 3), Dialect::Scn).unwrap();
        // POV_REFERENCE §1: defaults with angle 90 give |direction| = 0.665.
        assert!((c.direction.length() - 0.665).abs() < 1e-12);
    }

    #[test]
    fn modifier_order_does_not_matter() {
        // `angle 90 right 2*x` and `right 2*x angle 90` are the same spec: the order is
        // fixed by resolve, not by the text.
        let s = CameraSpec { angle: Some((90.0, Span::default())), right: Some(DVec3::X * 2.0), ..spec() };
        let c = resolve(&s, (1, 1), Dialect::Scn).unwrap();
        assert!((c.direction.length() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn look_at_keeps_lengths_and_handedness() {
        let s = CameraSpec {
            location: Some(DVec3::new(0.0, 0.0, -5.0)),
            look_at: Some((DVec3::new(5.0, 0.0, -5.0), Span::default())),
            ..spec()
        };
        let c = resolve(&s, (2, 1), Dialect::Scn).unwrap();
        assert!(c.direction.abs_diff_eq(DVec3::X, 1e-12));
        // Looking along +x with sky +y, right is -z (left-handed frame).
        assert!(c.right.abs_diff_eq(DVec3::new(0.0, 0.0, -2.0), 1e-12));
        assert!(c.up.abs_diff_eq(DVec3::Y, 1e-12));
    }

    #[test]
    fn angle_of_180_is_refused() {
        let s = CameraSpec { angle: Some((180.0, Span::default())), ..spec() };
        assert!(resolve(&s, (1, 1), Dialect::Scn).is_err());
        let s = CameraSpec { angle: Some((0.0, Span::default())), ..spec() };
        assert!(resolve(&s, (1, 1), Dialect::Scn).is_err());
    }

    #[test]
    fn degenerate_vectors_are_refused() {
        for s in [
            CameraSpec { up: Some(DVec3::ZERO), ..spec() },
            CameraSpec { direction: Some(DVec3::ZERO), ..spec() },
            CameraSpec { right: Some(DVec3::Y), ..spec() },
            CameraSpec { location: Some(DVec3::splat(f64::NAN)), ..spec() },
        ] {
            assert!(resolve(&s, (4, 3), Dialect::Scn).is_err(), "{s:?}");
        }
    }
}
