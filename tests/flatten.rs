//! Flattening against known positions (POV_REFERENCE §9): nested transforms compose
//! with later transforms applied after earlier ones, and a parent's after the child's.

mod common;

use glam::{DAffine3, DVec3};
use rayscene::eval::Options;
use rayscene::geometry::{Geom, Instance, Shape};
use rayscene::scene::Scene;

fn load(text: &str) -> Scene {
    rayscene::load::load_scene_text("flatten.scn", text, &Options::default())
        .unwrap_or_else(|f| panic!("{}", common::render_reports(&f.diagnostics, &f.sources)))
        .value
}

/// Where an instance's canonical shape sits in the world.
fn world_from_object(scene: &Scene, o: &Instance) -> DAffine3 {
    match &o.geom {
        Geom::Sphere { centre, radius } => DAffine3::from_scale(DVec3::splat(*radius)).with_translation(*centre),
        Geom::Shape { xform, .. } => scene.store.xforms[*xform as usize].to_affine().inverse(),
        Geom::Csg(_) => panic!("a CSG object has no single matrix"),
    }
}

trait WithTranslation {
    fn with_translation(self, t: DVec3) -> Self;
}

impl WithTranslation for DAffine3 {
    fn with_translation(mut self, t: DVec3) -> DAffine3 {
        self.translation = t;
        self
    }
}

/// The world-space centre of each bounded object (the canonical origin, mapped).
fn centres(scene: &Scene) -> Vec<DVec3> {
    scene.objects.iter().map(|o| world_from_object(scene, o).transform_point3(DVec3::ZERO)).collect()
}

#[track_caller]
fn assert_near(a: DVec3, b: DVec3) {
    assert!(a.abs_diff_eq(b, 1e-6), "{a} is not {b}");
}

#[test]
fn a_later_transform_applies_after_an_earlier_one() {
    let s = load("sphere { 0, 1 translate 2*x rotate 90*y }  sphere { 0, 1 rotate 90*y translate 2*x }");
    let c = centres(&s);
    assert_near(c[0], DVec3::new(0.0, 0.0, -2.0));
    assert_near(c[1], DVec3::new(2.0, 0.0, 0.0));
}

#[test]
fn a_union_transform_applies_after_the_childs_own() {
    let s = load("union { sphere { 0, 1 translate x } translate y rotate 90*z }");
    assert_near(centres(&s)[0], DVec3::new(-1.0, 1.0, 0.0));
}

#[test]
fn declared_objects_and_transforms_compose_when_reused() {
    let s = load(
        "#declare Ball = sphere { x, 0.5 translate y };
         #declare T = transform { rotate 90*z translate z };
         object { Ball transform T }
         object { Ball transform { T inverse } }",
    );
    let c = centres(&s);
    // (1,1,0) rotated 90 about z is (-1,1,0), then moved by z.
    assert_near(c[0], DVec3::new(-1.0, 1.0, 1.0));
    // The inverse: move by -z, then rotate -90 about z: (1,1,-1) -> (1,-1,-1).
    assert_near(c[1], DVec3::new(1.0, -1.0, -1.0));
}

#[test]
fn parameter_forms_become_canonical_shapes_with_matrices() {
    let s = load("sphere { <1, 2, 3>, 2 }  box { <1, 1, 1>, <-1, 3, 2> } plane { <0, 2, 0>, 1 }");
    let c = centres(&s);
    assert_near(c[0], DVec3::new(1.0, 2.0, 3.0));
    // A box keeps its corners, sorted, and no matrix of its own.
    let Geom::Shape { shape: Shape::Cuboid(b), .. } = &s.objects[1].geom else { panic!("not a box") };
    assert_eq!((b.lo, b.hi), (DVec3::new(-1.0, 1.0, 1.0), DVec3::new(1.0, 3.0, 2.0)));
    assert_near(c[1], DVec3::ZERO);
    // plane { <0,2,0>, 1 } is y = 1: the canonical origin maps onto it.
    let plane = world_from_object(&s, &s.unbounded[0]);
    assert_near(plane.transform_point3(DVec3::ZERO), DVec3::new(0.0, 1.0, 0.0));
    assert_near(plane.transform_vector3(DVec3::Y).normalize(), DVec3::Y);
}

#[test]
fn lights_in_unions_move_with_them() {
    let s = load("union { light_source { <1, 0, 0>, rgb 1 } sphere { 0, 1 } translate <0, 5, 0> rotate 90*y }");
    assert_near(s.lights[0].location, DVec3::new(0.0, 5.0, -1.0));
}

#[test]
fn children_without_a_texture_share_the_parents_material() {
    let s = load(
        "union { sphere { 0, 1 } sphere { 2*x, 1 } sphere { 4*x, 1 pigment { rgb <1, 0, 0> } } pigment { rgb <0, 1, 0> } }",
    );
    let m: Vec<u32> = s.objects.iter().map(|o| o.material).collect();
    assert_eq!(m[0], m[1], "inherited texture is shared");
    assert_ne!(m[0], m[2], "a child's own pigment wins");
}
