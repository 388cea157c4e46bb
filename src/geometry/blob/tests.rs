use glam::{DAffine3, DVec3};

use super::{Blob, Component, Field};
use crate::geometry::crossing::{Crossing, Param, ShapeParamError};
use crate::geometry::testkit::{Rng, Solid, all_crossings, check_solid};
use crate::geometry::{Aabb, Interval, Ray};

impl Solid for Blob {
    fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        Blob::crossings(self, ray, range, out);
    }
    fn inside(&self, p: DVec3) -> bool {
        Blob::inside(self, p)
    }
    fn bounds(&self) -> Option<Aabb> {
        Blob::bounds(self)
    }
    /// The field's distance to the threshold over its slope, over the blob's size.
    fn surface_error(&self, p: DVec3) -> f64 {
        let (v, g) = self.density(p);
        let size = self.scale();
        if g.length() < 1e-12 {
            return if (v - self.threshold).abs() < 1e-12 { 0.0 } else { 1.0 };
        }
        (v - self.threshold).abs() / g.length() / size
    }
    fn margin(&self) -> f64 {
        1e-7
    }
}

fn sphere(c: DVec3, r: f64, s: f64) -> Component {
    Component::new(Field::Sphere { centre: c }, r, s, DAffine3::IDENTITY).unwrap()
}

fn cylinder(a: DVec3, b: DVec3, r: f64, s: f64) -> Component {
    Component::new(Field::Cylinder { a, b }, r, s, DAffine3::IDENTITY).unwrap()
}

#[test]
fn one_sphere_component_is_a_sphere_of_known_radius() {
    // s (1 - d^2/r^2)^2 = T  =>  d = r sqrt(1 - sqrt(T / s)).
    let (r, s, t) = (2.0, 1.0, 0.25);
    let blob = Blob::new(t, vec![sphere(DVec3::ZERO, r, s)], false).unwrap();
    let radius = r * (1.0 - (t / s).sqrt()).sqrt();
    let ray = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::new(2.0, 0.0, 0.0));
    let hits = all_crossings(&blob, &ray);
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert!((hits[0].t - (5.0 - radius) / 2.0).abs() < 1e-12, "{hits:?}");
    assert!((hits[1].t - (5.0 + radius) / 2.0).abs() < 1e-12, "{hits:?}");
    assert!((hits[0].normal.normalize() - DVec3::NEG_X).length() < 1e-12);
    assert!((hits[1].normal.normalize() - DVec3::X).length() < 1e-12);
    assert!(blob.inside(DVec3::new(radius - 1e-9, 0.0, 0.0)));
    assert!(!blob.inside(DVec3::new(radius + 1e-9, 0.0, 0.0)));
}

#[test]
fn a_transformed_component_is_moved_and_scaled() {
    let m = DAffine3::from_translation(DVec3::new(3.0, 0.0, 0.0)) * DAffine3::from_scale(DVec3::new(1.0, 2.0, 1.0));
    let c = Component::new(Field::Sphere { centre: DVec3::ZERO }, 1.0, 1.0, m).unwrap();
    let blob = Blob::new(0.25, vec![c], false).unwrap();
    let radius = (0.5f64).sqrt();
    // Along y the field is stretched by 2.
    let ray = Ray::new(DVec3::new(3.0, -5.0, 0.0), DVec3::Y);
    let hits = all_crossings(&blob, &ray);
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert!((hits[0].t - (5.0 - 2.0 * radius)).abs() < 1e-12, "{hits:?}");
    assert!((hits[0].normal.normalize() - DVec3::NEG_Y).length() < 1e-12);
    assert!(blob.inside(DVec3::new(3.0, 1.3, 0.0)) && !blob.inside(DVec3::new(3.0 + 0.8, 0.0, 0.0)));
}

#[test]
fn a_cylinder_component_has_round_ends() {
    let blob = Blob::new(0.25, vec![cylinder(DVec3::ZERO, DVec3::new(0.0, 2.0, 0.0), 1.0, 1.0)], false).unwrap();
    let radius = (0.5f64).sqrt();
    // Across the body, and down the axis through both hemispherical ends.
    let across = all_crossings(&blob, &Ray::new(DVec3::new(-5.0, 1.0, 0.0), DVec3::X));
    assert!((across[0].t - (5.0 - radius)).abs() < 1e-12, "{across:?}");
    let down = all_crossings(&blob, &Ray::new(DVec3::new(0.0, 5.0, 0.0), DVec3::NEG_Y));
    assert_eq!(down.len(), 2, "{down:?}");
    assert!((down[0].t - (3.0 - radius)).abs() < 1e-12 && (down[1].t - (5.0 + radius)).abs() < 1e-12);
    assert!((down[0].normal.normalize() - DVec3::Y).length() < 1e-12);
}

#[test]
fn two_components_merge_between_them() {
    // Alone each sphere's surface is at 0.707 from its centre; together the field at
    // the midpoint is 2 (1 - 0.36)^2 = 0.82 > 0.25, so the two fuse.
    let blob = Blob::new(
        0.25,
        vec![sphere(DVec3::new(-0.6, 0.0, 0.0), 1.0, 1.0), sphere(DVec3::new(0.6, 0.0, 0.0), 1.0, 1.0)],
        false,
    )
    .unwrap();
    assert!(blob.inside(DVec3::ZERO));
    let hits = all_crossings(&blob, &Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X));
    assert_eq!(hits.len(), 2, "{hits:?}");
}

#[test]
fn a_negative_component_carves_a_hole() {
    let blob = Blob::new(0.25, vec![sphere(DVec3::ZERO, 2.0, 1.0), sphere(DVec3::ZERO, 0.5, -2.0)], false).unwrap();
    assert!(!blob.inside(DVec3::ZERO));
    assert!(blob.inside(DVec3::new(0.9, 0.0, 0.0)));
    let hits = all_crossings(&blob, &Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X));
    assert_eq!(hits.len(), 4, "{hits:?}");
    // The inner surface faces the hole.
    assert!(hits[1].normal.x > 0.0 && hits[2].normal.x < 0.0, "{hits:?}");
}

#[test]
fn parameters_are_checked() {
    let err = Blob::new(0.0, vec![sphere(DVec3::ZERO, 1.0, 1.0)], false).unwrap_err();
    assert_eq!(err, ShapeParamError::NotPositive { param: Param::Named("threshold"), value: 0.0 });
    let r = Component::new(Field::Sphere { centre: DVec3::ZERO }, -1.0, 1.0, DAffine3::IDENTITY).unwrap_err();
    assert_eq!(r, ShapeParamError::NotPositive { param: Param::Named("radius"), value: -1.0 });
    let same = Component::new(Field::Cylinder { a: DVec3::ONE, b: DVec3::ONE }, 1.0, 1.0, DAffine3::IDENTITY);
    assert!(matches!(same, Err(ShapeParamError::ZeroVector { .. })));
    // Only negative components: no surface, no crossings, no panic.
    let empty = Blob::new(0.5, vec![sphere(DVec3::ZERO, 1.0, -1.0)], false).unwrap();
    assert!(all_crossings(&empty, &Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X)).is_empty());
}

#[test]
fn random_blobs_pass_the_solid_checks() {
    let mut rng = Rng::new(31);
    let mut hits = 0;
    for _ in 0..40 {
        let mut comps = Vec::new();
        for _ in 0..4 {
            let c = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let strength = if rng.unit() < 0.2 { -rng.range(0.2, 1.0) } else { rng.range(0.5, 2.0) };
            let r = rng.range(0.4, 1.2);
            if rng.unit() < 0.4 {
                let b = c + rng.direction() * rng.range(0.3, 1.5);
                comps.push(cylinder(c, b, r, strength));
            } else {
                let m = DAffine3::from_scale(DVec3::new(rng.range(0.5, 2.0), 1.0, rng.range(0.5, 2.0)));
                comps.push(Component::new(Field::Sphere { centre: c }, r, strength, m).unwrap());
            }
        }
        let blob = Blob::new(rng.range(0.2, 0.8), comps, false).unwrap();
        hits += check_solid(&blob, &mut rng, 100, 1e-7, &|_| false);
    }
    assert!(hits > 2_000, "only {hits} crossings");
}
