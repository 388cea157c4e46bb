//! Light sources against their formulas (POV_REFERENCE §2, and POV-Ray 3.7's own
//! renders where noted): 3x3 renders, centre pixel, linear output. Unless a case says
//! otherwise the camera sits at z = -10 looking at a white wall z = 0 whose finish
//! has diffuse 1 and no ambient, so the pixel is the light arriving times N.L.

mod common;

fn centre(body: &str) -> f64 {
    let c = common::centre_pixel("camera { location <0, 0, -10> look_at <0, 0, 0> }", body);
    assert!((c[0] - c[1]).abs() < 1e-12 && (c[1] - c[2]).abs() < 1e-12, "{c:?}");
    c[0]
}

const WALL: &str = "plane { -z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }";

#[track_caller]
fn assert_near(got: f64, want: f64) {
    assert!((got - want).abs() < 1e-4, "got {got}, expected {want}");
}

fn smoothstep(e0: f64, e1: f64, x: f64) -> f64 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

#[test]
fn spotlight_fades_between_radius_and_falloff() {
    // The wall's centre is 15 degrees off the axis, between radius 10 and falloff 20.
    let aim = 10.0 * 15f64.to_radians().tan();
    let cos = |deg: f64| deg.to_radians().cos();
    let light = |extra: &str| {
        format!("light_source {{ <0, 0, -10>, rgb 1 spotlight point_at <{aim}, 0, 0> radius 10 falloff 20 {extra} }}")
    };
    let fade = smoothstep(cos(20.0), cos(10.0), cos(15.0));
    assert_near(centre(&format!("{WALL} {}", light(""))), fade);
    assert_near(centre(&format!("{WALL} {}", light("tightness 10"))), fade * cos(15.0).powi(10));
    // Inside the radius the light is whole; outside the falloff there is none.
    let on_axis = "light_source { <0, 0, -10>, rgb 1 spotlight point_at 0 radius 10 falloff 20 }";
    assert_near(centre(&format!("{WALL} {on_axis}")), 1.0);
    let away = "light_source { <0, 0, -10>, rgb 1 spotlight point_at <10, 0, 0> radius 10 falloff 20 }";
    assert_near(centre(&format!("{WALL} {away}")), 0.0);
}

#[test]
fn cylinder_light_fades_with_distance_from_its_axis() {
    // The axis runs parallel to the wall's normal, 1.5 from the centre.
    let light = |t: f64| {
        format!(
            "light_source {{ <1.5, 0, -10>, rgb 1 cylinder point_at <1.5, 0, 0> radius 1 falloff 2 tightness {t} }}"
        )
    };
    assert_near(centre(&format!("{WALL} {}", light(0.0))), 0.5);
    assert_near(centre(&format!("{WALL} {}", light(1.0))), 0.5 * 0.25);
}

#[test]
fn parallel_light_shines_along_point_at_everywhere() {
    // From <0, 0, -10> towards <10, 0, 0>: 45 degrees to the wall, even at its centre
    // straight ahead of the light.
    let light = "light_source { <0, 0, -10>, rgb 1 parallel point_at <10, 0, 0> }";
    assert_near(centre(&format!("{WALL} {light}")), std::f64::consts::FRAC_1_SQRT_2);
}

/// A small box that hides the area light's points with x > 0 from the wall's centre.
const HIDES_RIGHT: &str = "box { <0.3, -0.1, -5.1>, <0.7, 0.1, -4.9> }";

#[test]
fn area_light_shadows_average_the_grid_corners() {
    let two = "light_source { <0, 0, -10>, rgb 1 area_light <2, 0, 0>, <0, 1, 0>, 2, 1 adaptive 0 }";
    assert_near(centre(&format!("{WALL} {HIDES_RIGHT} {two}")), 0.5);
    // Three points, the right one hidden: the corners differ, so the row splits in
    // two halves, lit and half lit, as POV-Ray's adaptive sampling does: 3/4, not 2/3.
    let three = "light_source { <0, 0, -10>, rgb 1 area_light <2, 0, 0>, <0, 1, 0>, 3, 1 adaptive 0 }";
    assert_near(centre(&format!("{WALL} {HIDES_RIGHT} {three}")), 0.75);
    // With nothing in the way an area light shades like a point light at its centre.
    let wide = "light_source { <0, 0, -10>, rgb 1 area_light <20, 0, 0>, <0, 20, 0>, 5, 5 }";
    assert_near(centre(&format!("{WALL} {wide}")), 1.0);
}

#[test]
fn area_illumination_shades_from_every_grid_point() {
    // Points at x = -10, 0 and 10: N.L of 1/sqrt(2), 1 and 1/sqrt(2), a third each.
    let light =
        "light_source { <0, 0, -10>, rgb 1 area_light <20, 0, 0>, <0, 1, 0>, 3, 1 adaptive 0 area_illumination }";
    assert_near(centre(&format!("{WALL} {light}")), (1.0 + std::f64::consts::SQRT_2) / 3.0);
}

#[test]
fn area_illumination_dims_all_points_by_the_sampled_shadow() {
    // A box face lit from a light whose centre is behind it: POV-Ray 3.7 renders the
    // face's centre at 0.010330. The grid's one point in front (x = 0.5) gives a third
    // of its diffuse light; the shadow sampled over the grid lets through a quarter.
    let camera = "camera { orthographic location <0, 0.5, 0> look_at <1.5, 0.5, 0> right z*0.01 up y*0.01 }";
    let body = "box { <1.5, 0, -0.5>, <2.5, 1, 0.5> pigment { rgb 1 } finish { ambient 0 diffuse 0.5 } }
        light_source { <2, 3, -3> color rgb 1 area_light <3, 0, 0>, <0, 0, 3>, 3, 1 adaptive 0 area_illumination }";
    let got = common::centre_pixel(camera, body)[0];
    let to = glam::DVec3::new(0.5, 3.0, -3.0) - glam::DVec3::new(1.5, 0.5, 0.0);
    let cos = to.normalize().dot(glam::DVec3::NEG_X);
    assert_near(got, 0.25 * 0.5 * cos / 3.0);
    assert!((got - 0.010330).abs() < 2e-5, "{got}");
}

#[test]
fn projected_through_lights_only_what_its_object_covers() {
    let through = |at: &str| format!("light_source {{ <0, 0, -10>, rgb 1 projected_through {{ box {{ {at} }} }} }}");
    // The box is not drawn: the camera looks through it at the lit wall.
    assert_near(centre(&format!("{WALL} {}", through("<-1, -1, -5.1>, <1, 1, -4.9>"))), 1.0);
    assert_near(centre(&format!("{WALL} {}", through("<2, -1, -5.1>, <3, 1, -4.9>"))), 0.0);
}

#[test]
fn jittered_area_lights_are_deterministic() {
    let light = "light_source { <0, 0, -10>, rgb 1 area_light <2, 0, 0>, <0, 0.1, 0>, 4, 4 adaptive 1 jitter }";
    let body = format!("{WALL} {HIDES_RIGHT} {light}");
    let first = centre(&body);
    assert!(first > 0.2 && first < 0.9, "{first}");
    assert_eq!(first, centre(&body));
}
