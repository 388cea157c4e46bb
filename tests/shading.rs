//! POV-Ray 3.7's lighting equation, checked against the test vectors of
//! POV_REFERENCE (measured with POV-Ray itself): 3x3 renders, centre pixel, linear
//! output, camera at z = -10 looking at the plane z = 0 (normal -z) unless a case says
//! otherwise. Each expected value is the analytic one.

mod common;

/// Renders `body` after a standard header and returns the centre pixel (linear rgb).
fn centre(body: &str) -> [f64; 3] {
    common::centre_pixel("camera { location <0, 0, -10> look_at <0, 0, 0> }", body)
}

fn centre_with_camera(camera: &str, body: &str) -> [f64; 3] {
    common::centre_pixel(camera, body)
}

#[track_caller]
fn assert_rgb(actual: [f64; 3], expected: [f64; 3]) {
    for k in 0..3 {
        assert!((actual[k] - expected[k]).abs() < 1e-4, "got {actual:?}, expected {expected:?}");
    }
}

#[track_caller]
fn assert_grey(actual: [f64; 3], expected: f64) {
    assert_rgb(actual, [expected; 3]);
}

const WHITE_WALL: &str = "plane { -z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }";
const LIGHT_AT_CAMERA: &str = "light_source { <0, 0, -10>, rgb 1 }";
/// 45 degrees off the wall's normal, as seen from the centre of the wall.
const LIGHT_AT_45: &str = "light_source { <10, 0, -10>, rgb 1 }";

#[test]
fn l1_light_along_the_normal_gives_full_diffuse() {
    assert_grey(centre(&format!("{WHITE_WALL} {LIGHT_AT_CAMERA}")), 1.0);
}

#[test]
fn l2_diffuse_follows_the_cosine() {
    assert_grey(centre(&format!("{WHITE_WALL} {LIGHT_AT_45}")), std::f64::consts::FRAC_1_SQRT_2);
}

#[test]
fn l4_brilliance_raises_the_cosine_to_a_power() {
    let wall = "plane { -z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 brilliance 2 } }";
    assert_grey(centre(&format!("{wall} {LIGHT_AT_45}")), 0.5);
}

#[test]
fn l5_l6_default_finish_has_diffuse_06_and_ambient_01() {
    assert_grey(
        centre(&format!("plane {{ -z, 0 pigment {{ rgb 1 }} finish {{ ambient 0 }} }} {LIGHT_AT_CAMERA}")),
        0.6,
    );
    assert_grey(centre("plane { -z, 0 pigment { rgb 1 } }"), 0.1);
    assert_grey(centre(&format!("plane {{ -z, 0 pigment {{ rgb 1 }} }} {LIGHT_AT_CAMERA}")), 0.7);
}

#[test]
fn lights_do_not_fall_off_without_fade() {
    let far = "light_source { <0, 0, -1000>, rgb 1 }";
    assert_grey(centre(&format!("{WHITE_WALL} {far}")), 1.0);
}

#[test]
fn l8_fade_distance_and_power() {
    let light = "light_source { <0, 0, -10>, rgb 1 fade_distance 5 fade_power 2 }";
    assert_grey(centre(&format!("{WHITE_WALL} {light}")), 0.4);
    // fade_distance alone does nothing.
    let light = "light_source { <0, 0, -10>, rgb 1 fade_distance 5 }";
    assert_grey(centre(&format!("{WHITE_WALL} {light}")), 1.0);
}

#[test]
fn l10_l11_ambient_times_ambient_light_and_emission() {
    let body =
        "global_settings { ambient_light 0.5 } plane { -z, 0 pigment { rgb 1 } finish { ambient 0.4 diffuse 0 } }";
    assert_grey(centre(body), 0.2);
    let body = "global_settings { ambient_light rgb <1, 0.5, 0> } plane { -z, 0 pigment { rgb 1 } finish { ambient 0.5 diffuse 0 } }";
    assert_rgb(centre(body), [0.5, 0.25, 0.0]);
    assert_grey(centre("plane { -z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0 emission 0.3 } }"), 0.3);
}

#[test]
fn p2_p3_phong_takes_the_light_colour() {
    let wall = "plane { -z, 0 pigment { rgb <1, 0, 0> } finish { ambient 0 diffuse 0 phong 1 phong_size 2 } }";
    assert_grey(centre(&format!("{wall} {LIGHT_AT_45}")), 0.5);
    let green = "light_source { <10, 0, -10>, rgb <0, 1, 0> }";
    assert_rgb(centre(&format!("{wall} {green}")), [0.0, 0.5, 0.0]);
}

#[test]
fn s1_s2_specular_uses_the_half_vector() {
    let wall =
        |r: &str| format!("plane {{ -z, 0 pigment {{ rgb 1 }} finish {{ ambient 0 diffuse 0 specular 1 {r} }} }}");
    let cos = (22.5f64).to_radians().cos();
    assert_grey(centre(&format!("{} {LIGHT_AT_45}", wall("roughness 0.5"))), cos.powi(2));
    assert_grey(centre(&format!("{} {LIGHT_AT_45}", wall(""))), cos.powi(20));
}

#[test]
fn m1_metallic_highlights_take_the_pigment_colour_head_on() {
    let wall = "plane { -z, 0 pigment { rgb <1, 0.5, 0> } finish { ambient 0 diffuse 0 phong 1 metallic } }";
    let c = centre(&format!("{wall} {LIGHT_AT_CAMERA}"));
    // POV_REFERENCE §3: at normal incidence Hc is the pigment colour, to within the
    // metal Fresnel term's residue.
    for (got, want) in c.iter().zip([1.0, 0.5, 0.0]) {
        assert!((got - want).abs() < 1e-3, "{c:?}");
    }
}

#[test]
fn shadowless_lights_give_no_highlights() {
    let wall = "plane { -z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0.5 phong 1 } }";
    let light = "light_source { <0, 0, -10>, rgb 1 shadowless }";
    assert_grey(centre(&format!("{wall} {light}")), 0.5);
}

#[test]
fn t1b_highlights_ignore_opacity() {
    let wall = "plane { -z, 0 pigment { rgbt <1, 1, 1, 0.5> } finish { ambient 0 diffuse 0.2 phong 0.3 } }";
    // 0.5 opacity * 0.2 diffuse + 0.3 phong, and black behind.
    assert_grey(centre(&format!("{wall} {LIGHT_AT_CAMERA}")), 0.4);
}

const GLOWING_BACK: &str = "plane { -z, -5 pigment { rgb 1 } finish { ambient 1 diffuse 0 } }";

#[test]
fn t2_t3_filter_tints_transmit_does_not() {
    let front =
        |c: &str| format!("plane {{ -z, 0 pigment {{ {c} }} finish {{ ambient 1 diffuse 0 }} }} {GLOWING_BACK}");
    assert_rgb(centre(&front("rgbf <1, 0, 0, 0.5>")), [1.0, 0.0, 0.0]);
    assert_rgb(centre(&front("rgbt <1, 0, 0, 0.5>")), [1.0, 0.5, 0.5]);
}

#[test]
fn c1_a_bare_float_colour_is_half_transparent() {
    let body = "background { rgb <0, 1, 0> } plane { -z, 0 pigment { color 0.5 } finish { ambient 1 diffuse 0 } }";
    assert_rgb(centre(body), [0.0, 0.75, 0.0]);
}

#[test]
fn sh3_shadows_filter_once_per_surface_crossing() {
    let camera = "camera { location <10, 0, -10> look_at <0, 0, 0> }";
    let body = "plane { -z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0.5 } }
        light_source { <0, 0, -10>, rgb 1 }
        sphere { <0, 0, -5>, 1 pigment { rgbt <1, 1, 1, 0.6> } finish { ambient 0 diffuse 0 } interior { ior 1.5 } }";
    assert_grey(centre_with_camera(camera, body), 0.5 * 0.6 * 0.6);
    // A red filtering sphere casts a red shadow.
    let body = body.replace("rgbt <1, 1, 1, 0.6>", "rgbf <1, 0, 0, 1>");
    assert_rgb(centre_with_camera(camera, &body), [0.5, 0.0, 0.0]);
    // no_shadow objects cast none.
    let body = body.replace("interior", "no_shadow interior").replace("rgbf <1, 0, 0, 1>", "rgb 0");
    assert_grey(centre_with_camera(camera, &body), 0.5);
}

#[test]
fn r1_r2_reflection_and_fresnel() {
    let body = "background { rgb 1 } plane { -z, 0 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 0.5 } }";
    assert_grey(centre(body), 0.5);
    let body = "background { rgb 1 } plane { -z, 0 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } } interior { ior 1.5 } }";
    assert_grey(centre(body), 0.04);
    // With the default ior of 1 Fresnel reflection vanishes.
    let body = "background { rgb 1 } plane { -z, 0 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } } }";
    assert_grey(centre(body), 0.0);
}

#[test]
fn r5_r6_an_exhausted_trace_level_returns_black() {
    let mirrors = |level: u32, ambient: f64| {
        format!(
            "global_settings {{ max_trace_level {level} }}
             #declare M = finish {{ ambient {ambient} diffuse 0 reflection 1 }};
             plane {{ -z, 0 pigment {{ rgb 1 }} finish {{ M }} }}
             plane {{ z, -20 pigment {{ rgb 1 }} finish {{ M }} }}"
        )
    };
    assert_grey(centre(&mirrors(5, 0.1)), 0.5);
    assert_grey(centre(&mirrors(10, 0.05)), 0.5);
}

#[test]
fn i1_i2_only_bending_transmission_uses_up_trace_levels() {
    let boxes = |ior: f64| {
        let mut s = String::from("plane { -z, -30 pigment { rgb 1 } finish { ambient 1 diffuse 0 } }\n");
        for i in 0..10 {
            let z = f64::from(i) * 2.0;
            s += &format!(
                "box {{ <-1, -1, {z}>, <1, 1, {}> pigment {{ rgbt <1, 1, 1, 1> }} finish {{ ambient 0 diffuse 0 }} interior {{ ior {ior} }} }}\n",
                z + 1.0
            );
        }
        s
    };
    assert_grey(centre(&boxes(1.0)), 1.0);
    assert_grey(centre(&boxes(1.01)), 0.0);
}

#[test]
fn i3_magenta_behind_exhausted_glass_is_black_not_background() {
    let body = "global_settings { max_trace_level 1 } background { rgb <1, 0, 1> }
        plane { -z, 0 pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 } interior { ior 1.5 } }";
    assert_grey(centre(body), 0.0);
}

#[test]
fn backsides_are_not_lit() {
    // The light is behind the wall.
    let light = "light_source { <0, 0, 10>, rgb 1 }";
    let wall = "plane { -z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 phong 1 } }";
    assert_grey(centre(&format!("{wall} {light}")), 0.0);
}

#[test]
fn checker_cells_follow_pov_ray() {
    // The wall is the plane z = 0; the centre pixel looks at the origin, whose cell has
    // the first colour. Moving the pattern by half a cell gives the second.
    let wall = |t: &str| {
        format!(
            "plane {{ -z, 0 pigment {{ checker rgb <1, 0, 0>, rgb <0, 0, 1> {t} }} finish {{ ambient 1 diffuse 0 }} }}"
        )
    };
    assert_rgb(centre(&wall("")), [1.0, 0.0, 0.0]);
    assert_rgb(centre(&wall("translate <0.5, 0, 0>")), [0.0, 0.0, 1.0]);
    assert_rgb(centre(&wall("translate <0.5, 0.5, 0>")), [1.0, 0.0, 0.0]);
    // The defaults are blue and green, in that order.
    let plain = "plane { -z, 0 pigment { checker } finish { ambient 1 diffuse 0 } }";
    assert_rgb(centre(plain), [0.0, 0.0, 1.0]);
}

/// Straight passes through ior-1 surfaces loop instead of recursing, and reflections at
/// each pass nest at most max_trace_level deep: 20 transparent slabs between two mirrors
/// at trace level 256 must neither overflow the stack nor hang.
#[test]
fn deep_ray_trees_stay_bounded() {
    let mut body = String::from(
        "global_settings { max_trace_level 256 adc_bailout 0 }
         light_source { <0, 0, -10>, rgb 1 }
         plane { z, -20 finish { reflection 1 } } plane { z, 20 finish { reflection 1 } }",
    );
    for i in 0..20 {
        body += &format!("plane {{ z, {} pigment {{ rgbf 1 }} }}\n", f64::from(i) - 9.5);
    }
    let c = centre(&body);
    assert!(c.iter().all(|v| v.is_finite()), "{c:?}");
}

/// `no_image` hides an object from camera rays but not from reflected ones;
/// `no_reflection` hides it from reflected rays but not from the camera.
#[test]
fn no_image_and_no_reflection_hide_an_object_from_one_kind_of_ray() {
    let glow = |rgb: &str| format!("pigment {{ rgb {rgb} }} finish {{ ambient 1 diffuse 0 }}");
    let wall = format!("plane {{ -z, 0 {} }}", glow("<1, 0, 0>"));
    let in_front = |flag: &str| format!("{wall} sphere {{ <0, 0, -5>, 1 {} {flag} }}", glow("<0, 1, 0>"));
    assert_rgb(centre(&in_front("")), [0.0, 1.0, 0.0]);
    assert_rgb(centre(&in_front("no_image")), [1.0, 0.0, 0.0]);
    assert_rgb(centre(&in_front("no_reflection")), [0.0, 1.0, 0.0]);
    // A mirror wall, and a glowing sphere behind the camera that only its reflection shows.
    let mirror = "plane { -z, 0 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }";
    let behind = |flag: &str| format!("{mirror} sphere {{ <0, 0, -30>, 5 {} {flag} }}", glow("<0, 0, 1>"));
    assert_rgb(centre(&behind("")), [0.0, 0.0, 1.0]);
    assert_rgb(centre(&behind("no_image")), [0.0, 0.0, 1.0]);
    assert_rgb(centre(&behind("no_reflection")), [0.0, 0.0, 0.0]);
}

/// A white wall lit head-on through `irid { }`: both cosines are 1.
fn irid_wall(irid: &str) -> String {
    format!(
        "plane {{ -z, 0 pigment {{ rgb 1 }} finish {{ ambient 0 diffuse 1 irid {{ {irid} }} }} }} {LIGHT_AT_CAMERA}"
    )
}

#[test]
fn irid_with_amount_0_changes_nothing() {
    assert_grey(centre(&irid_wall("0 thickness 0.3")), 1.0);
}

#[test]
fn irid_at_normal_incidence_follows_the_film_phase() {
    // 1 + amount * cos(2 pi * thickness * (1 + 1) / wavelength), per default wavelength.
    let expected = [0.70, 0.52, 0.48].map(|w: f64| 1.0 + 0.5 * (std::f64::consts::TAU * 0.25 * 2.0 / w).cos());
    assert_rgb(centre(&irid_wall("0.5 thickness 0.25")), expected);
    // A film of no thickness is in phase everywhere: the full amount is added.
    assert_grey(centre(&irid_wall("0.5")), 1.5);
}

#[test]
fn irid_wavelength_sets_the_channels_phases() {
    // Half a wavelength of film, crossed twice: one whole period, in phase.
    let scene = format!("global_settings {{ irid_wavelength rgb 0.5 }} {}", irid_wall("0.5 thickness 0.25"));
    assert_grey(centre(&scene), 1.5);
}

#[test]
fn irid_scales_highlights_too() {
    // Head-on phong of size 1 gives 1; the film factor at thickness 0 is 1 + amount.
    let wall = "plane { -z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0 phong 1 phong_size 1 irid { 0.5 } } }";
    assert_grey(centre(&format!("{wall} {LIGHT_AT_CAMERA}")), 1.5);
}

/// The wall's centre in the shadow of a half-transparent sphere whose centre is `offset`
/// off the shadow ray, with `interior { caustics C }`.
fn shadow_with_caustics(offset: f64, caustics: f64) -> [f64; 3] {
    let camera = "camera { location <10, 0, -10> look_at <0, 0, 0> }";
    let body = format!(
        "plane {{ -z, 0 pigment {{ rgb 1 }} finish {{ ambient 0 diffuse 0.5 }} }}
        light_source {{ <0, 0, -10>, rgb 1 }}
        sphere {{ <{offset}, 0, -5>, 1 pigment {{ rgbt <1, 1, 1, 0.6> }} finish {{ ambient 0 diffuse 0 }}
            interior {{ ior 1.5 caustics {caustics} }} }}"
    );
    centre_with_camera(camera, &body)
}

#[test]
fn caustics_0_changes_nothing() {
    assert_grey(shadow_with_caustics(0.0, 0.0), 0.5 * 0.6 * 0.6);
}

#[test]
fn caustics_brighten_the_shadow_where_the_surface_faces_the_light() {
    // Through the centre both crossings face the light: each lets twice as much through.
    assert_grey(shadow_with_caustics(0.0, 1.0), 0.5 * 0.6 * 0.6 * 4.0);
    // Off centre each crossing's cosine is sqrt(1 - d^2), raised to 45 times the power.
    let gain = |caustics: f64| 1.0 + (1.0f64 - 0.1 * 0.1).sqrt().powf(45.0 * caustics);
    assert_grey(shadow_with_caustics(0.1, 1.0), 0.5 * 0.36 * gain(1.0).powi(2));
    // A higher power narrows the bright spot.
    assert_grey(shadow_with_caustics(0.1, 2.0), 0.5 * 0.36 * gain(2.0).powi(2));
    assert!(gain(2.0) < gain(1.0));
}

/// An orthographic camera 2 units wide looking along +z at a backdrop, black for x below
/// `edge` and white above, with a slab of dispersive glass turned by `rotation` about y
/// in between: each band's view is shifted sideways by its own index.
const SLAB_CAMERA: &str = "camera { orthographic location <0, 0, -10> look_at 0 right x*2 up y*2 }";

fn slab(rotation: f64, edge: f64, bands: u32) -> String {
    format!(
        "plane {{ -z, -5 pigment {{ gradient x color_map {{ [0 rgb 0] [0.5 rgb 0] [0.5 rgb 1] [1 rgb 1] }} \
           scale 40 translate ({edge} - 20)*x }} finish {{ ambient 1 diffuse 0 }} }}
         box {{ <-3, -3, -0.5>, <3, 3, 0.5> rotate {rotation}*y pigment {{ rgbt 1 }} finish {{ ambient 0 diffuse 0 }}
           interior {{ ior 1.5 dispersion 1.5 dispersion_samples {bands} }} }}"
    )
}

/// The bands' colours together.
fn bands_together(bands: &[rayscene::render::dispersion::Band]) -> [f64; 3] {
    bands.iter().map(|b| b.colour()).sum::<glam::DVec3>().to_array()
}

/// The sideways shift of a ray crossing a slab of thickness 1 at 45 degrees.
fn slab_shift(ior: f64) -> f64 {
    let incidence = std::f64::consts::FRAC_PI_4;
    let refraction = (incidence.sin() / ior).asin();
    (incidence - refraction).sin() / refraction.cos()
}

#[test]
fn dispersion_splits_white_light_into_its_bands() {
    use rayscene::render::dispersion::Band;
    // Head-on nothing bends: every band sees the same white, and the bands sum to
    // POV-Ray's white, <0.9938, 1, 0.9962>.
    let white: glam::DVec3 = (0..7).map(|index| Band { index, count: 7 }.colour()).sum();
    assert_rgb(common::centre_pixel(SLAB_CAMERA, &slab(0.0, -0.5, 7)), white.to_array());
    // At 45 degrees the rays land shifted towards +x, violet (which bends most)
    // farthest: with the edge between the two bands' landing points, only the violet
    // band sees white; with it beyond both, neither does.
    let (violet, red) = (Band { index: 0, count: 2 }, Band { index: 1, count: 2 });
    let (far, near) = (slab_shift(violet.ior(1.5, 1.5)), slab_shift(red.ior(1.5, 1.5)));
    assert_rgb(common::centre_pixel(SLAB_CAMERA, &slab(45.0, (far + near) / 2.0, 2)), violet.colour().to_array());
    assert_rgb(common::centre_pixel(SLAB_CAMERA, &slab(45.0, far + 0.01, 2)), [0.0; 3]);
    assert_rgb(common::centre_pixel(SLAB_CAMERA, &slab(45.0, near - 0.01, 2)), bands_together(&[violet, red]));
}

/// A camera's `normal { }` tilts each ray as a surface normal is tilted, the pattern
/// evaluated at the unit direction: a gradient along y tilts rays by a constant amount,
/// so the camera sees a vertical ramp shifted, and amount 0 changes nothing.
#[test]
fn a_camera_normal_tilts_the_rays() {
    let camera = |normal: &str| format!("camera {{ location <0, 0, -4> look_at 0 {normal} }}");
    let ramp = "plane { -z, -2 pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } scale 8 translate -4*y } \
                finish { ambient 1 diffuse 0 } }";
    let flat = common::centre_pixel(&camera(""), ramp);
    assert_rgb(common::centre_pixel(&camera("normal { gradient y 0 }"), ramp), flat);
    let tilted = common::centre_pixel(&camera("normal { gradient y 0.5 scale 4 }"), ramp);
    assert!((tilted[0] - flat[0]).abs() > 0.01, "the ray was not tilted: {tilted:?} against {flat:?}");
}

#[test]
fn double_illuminate_lights_the_surface_from_behind_by_the_cosines_size() {
    // The light is behind the wall, 45 degrees off its back's normal; nothing else is
    // in the way (the wall does not shadow its own surface point).
    let behind = "light_source { <10, 0, 10>, rgb 1 }";
    assert_grey(centre(&format!("{WHITE_WALL} {behind}")), 0.0);
    let wall = "plane { -z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } double_illuminate }";
    assert_grey(centre(&format!("{wall} {behind}")), std::f64::consts::FRAC_1_SQRT_2);
    // In front, nothing changes.
    assert_grey(centre(&format!("{wall} {LIGHT_AT_45}")), std::f64::consts::FRAC_1_SQRT_2);
}
