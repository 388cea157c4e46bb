//! Patterns, maps, normals and textures against their formulas: 3x3 renders, centre
//! pixel, linear output. The camera sits at z = -10 looking at a wall z = 0 lit head-on by
//! a white light behind the camera, so with `ambient 0 diffuse 1` the pixel is the
//! pigment's colour times N.L.

mod common;

use glam::DVec3;

const CAMERA: &str = "camera { location <0, 0, -10> look_at <0, 0, 0> }";
const LIGHT: &str = "light_source { <0, 0, -1000> color rgb 1 }";
const MATTE: &str = "finish { ambient 0 diffuse 1 }";

fn centre(wall_texture: &str) -> DVec3 {
    let c = common::centre_pixel(CAMERA, &format!("{LIGHT} plane {{ -z, 0 {wall_texture} }}"));
    DVec3::from_array(c)
}

#[track_caller]
fn assert_near(got: DVec3, want: DVec3) {
    assert!((got - want).abs().max_element() < 1e-4, "got {got}, expected {want}");
}

#[test]
fn a_colour_map_blends_linearly_between_entries() {
    // The pattern moved by -0.25 puts the wall's centre at x = 0.25 in pattern space,
    // where gradient x is 0.25: a quarter of the way from red to blue.
    let got = centre(&format!(
        "pigment {{ gradient x color_map {{ [0 color rgb <1, 0, 0>] [1 color rgb <0, 0, 1>] }} translate x * -0.25 }} {MATTE}"
    ));
    assert_near(got, DVec3::new(0.75, 0.0, 0.25));
}

#[test]
fn a_sharp_step_takes_the_later_entry_above_it() {
    let map = "color_map { [0.5 color rgb <1, 0, 0>] [0.5 color rgb <0, 1, 0>] }";
    let at = |x: f64| centre(&format!("pigment {{ gradient x {map} translate x * {} }} {MATTE}", -x));
    assert_near(at(0.4), DVec3::new(1.0, 0.0, 0.0));
    assert_near(at(0.6), DVec3::new(0.0, 1.0, 0.0));
}

#[test]
fn a_pigment_map_blends_the_pigments_it_evaluates() {
    // Half way between a checker (white at the centre's cell) and black.
    let got = centre(&format!(
        "pigment {{ gradient x pigment_map {{ [0 checker color rgb 1, color rgb 0] [1 color rgb 0] }} translate x * -0.5 }} {MATTE}"
    ));
    assert_near(got, DVec3::splat(0.5));
}

#[test]
fn a_transparent_top_layer_shows_the_layer_under_it() {
    // The top layer lets 0.75 through untinted: a quarter of its white, three quarters
    // of the red below.
    let got = centre(&format!(
        "texture {{ pigment {{ color rgb <1, 0, 0> }} {MATTE} }} texture {{ pigment {{ color rgbt <1, 1, 1, 0.75> }} {MATTE} }}"
    ));
    assert_near(got, DVec3::new(1.0, 0.25, 0.25));
    // An opaque top layer hides it.
    let hidden = centre(&format!(
        "texture {{ pigment {{ color rgb <1, 0, 0> }} {MATTE} }} texture {{ pigment {{ color rgb 0.5 }} {MATTE} }}"
    ));
    assert_near(hidden, DVec3::splat(0.5));
}

#[test]
fn a_texture_map_blends_lit_textures() {
    // A quarter of the way from a matte white texture to one with no diffuse light.
    let got = centre(&format!(
        "texture {{ gradient x texture_map {{ [0 pigment {{ color rgb 1 }} {MATTE}] [1 pigment {{ color rgb 1 }} finish {{ ambient 0 diffuse 0 }}] }} translate x * -0.25 }}"
    ));
    assert_near(got, DVec3::splat(0.75));
}

#[test]
fn a_normal_tilts_the_shading() {
    // A flat wall lit head-on is at full brightness; bumps tilt its normal away from the
    // light somewhere, so a row of points cannot all stay at 1.
    let flat = centre(&format!("pigment {{ color rgb 1 }} {MATTE}"));
    assert_near(flat, DVec3::ONE);
    let bumped: Vec<f64> = (0..8)
        .map(|i| {
            centre(&format!(
                "pigment {{ color rgb 1 }} normal {{ bumps 1 scale 0.3 translate x * {} }} {MATTE}",
                i as f64 * 0.37
            ))
            .x
        })
        .collect();
    assert!(bumped.iter().all(|&v| v <= 1.0 + 1e-9), "{bumped:?}");
    assert!(bumped.iter().any(|&v| v < 0.99), "{bumped:?}");
}

#[test]
fn gradient_normal_follows_the_slope() {
    // `normal { gradient x 1 }` has the same slope everywhere, so the wall's shading is
    // uniform and dimmer than flat, and the same at two points a period apart.
    let at =
        |x: f64| centre(&format!("pigment {{ color rgb 1 }} normal {{ gradient x 1 translate x * {x} }} {MATTE}")).x;
    let (a, b) = (at(0.3), at(1.3));
    assert!(a < 1.0 - 1e-3, "{a}");
    assert!((a - b).abs() < 1e-9, "{a} {b}");
}

/// `global_settings { noise_generator N number_of_waves N }` applies to every pattern of
/// the scene that does not choose its own, written before the patterns or after them.
#[test]
fn global_noise_settings_apply_to_every_pattern_wherever_written() {
    let wall = |pattern: &str, settings: &str, settings_first: bool| {
        let wall = format!("plane {{ -z, 0 pigment {{ {pattern} color_map {{ [0 rgb 0] [1 rgb 1] }} }} {MATTE} }}");
        let settings = format!("global_settings {{ {settings} }}");
        let body =
            if settings_first { format!("{settings} {LIGHT} {wall}") } else { format!("{LIGHT} {wall} {settings}") };
        DVec3::from_array(common::centre_pixel(CAMERA, &body))
    };
    let bozo = "bozo scale 0.37 translate <0.1, 0.2, 0.3>";
    let first = wall(bozo, "noise_generator 1", true);
    assert_eq!(first, wall(bozo, "noise_generator 1", false));
    assert_ne!(first, wall(bozo, "noise_generator 3", true));
    // A pattern's own generator wins over the scene's.
    let own = format!("{bozo} noise_generator 3");
    assert_eq!(wall(&own, "noise_generator 1", true), wall(bozo, "noise_generator 3", true));
    let ripples = "ripples scale 0.37 translate <0.1, 0.2, 0.3>";
    let one_wave = wall(ripples, "number_of_waves 1", false);
    assert_eq!(one_wave, wall(ripples, "number_of_waves 1", true));
    assert_ne!(one_wave, wall(ripples, "number_of_waves 10", true));
}

/// `average` weighs each entry of its map by the entry's value: red 1 and blue 3 give a
/// quarter red and three quarters blue, wherever the point is.
#[test]
fn an_average_weighs_its_entries_by_their_values() {
    let got = centre(&format!("pigment {{ average pigment_map {{ [1 rgb <1, 0, 0>] [3 rgb <0, 0, 1>] }} }} {MATTE}"));
    assert_near(got, DVec3::new(0.25, 0.0, 0.75));
}

/// The centre's colour with the pattern moved so that the centre sits at `at` in pattern
/// space, with no map given.
fn default_map_at(pattern: &str, at: DVec3) -> DVec3 {
    centre(&format!("pigment {{ {pattern} translate <{}, {}, {}> }} {MATTE}", -at.x, -at.y, -at.z))
}

#[test]
fn patterns_with_a_default_map_use_povrays_colours() {
    // marble: x = 0.225 is 0.45 after the triangle wave, half way along pale to deep red.
    assert_near(default_map_at("marble", DVec3::new(0.225, 0.0, 0.0)), DVec3::new(0.9, 0.44, 0.44));
    // marble above 0.9: the black veins.
    assert_near(default_map_at("marble", DVec3::new(0.47, 0.0, 0.0)), DVec3::ZERO);
    // wood: radius 0.2 is 0.4 (light brown), radius 0.4 is 0.8 (dark brown).
    assert_near(default_map_at("wood", DVec3::new(0.2, 0.0, 0.0)), DVec3::new(0.666, 0.312, 0.2));
    assert_near(default_map_at("wood", DVec3::new(0.0, 0.4, 0.0)), DVec3::new(0.4, 0.1333, 0.066));
    // radial: -x is 0.5, between yellow at 0.333 and magenta at 0.666.
    let t = (0.5 - 0.333) / 0.333;
    assert_near(default_map_at("radial", DVec3::new(-1.0, 0.0, 0.0)), DVec3::new(1.0, 1.0 - t, t));
    // mandel: inside the set (value 1) is cyan; far outside (value 0) black.
    assert_near(default_map_at("mandel 25", DVec3::new(-0.1, 0.1, 0.0)), DVec3::new(0.0, 1.0, 1.0));
    assert_near(default_map_at("mandel 25", DVec3::new(3.0, 0.0, 0.0)), DVec3::ZERO);
    // A pattern without a map of its own runs black to white: gradient x at 0.3.
    assert_near(default_map_at("gradient x", DVec3::new(0.3, 0.0, 0.0)), DVec3::splat(0.3));
}

#[test]
fn bozo_without_a_map_shows_only_its_four_colours() {
    let colours = [DVec3::ONE, DVec3::new(0.0, 1.0, 0.0), DVec3::new(0.0, 0.0, 1.0), DVec3::new(1.0, 0.0, 0.0)];
    for i in 0..12 {
        let got = default_map_at("bozo", DVec3::new(i as f64 * 0.37, i as f64 * -0.21, 0.5));
        assert!(colours.iter().any(|c| (got - *c).abs().max_element() < 1e-4), "bozo gave {got}");
    }
}

#[test]
fn slope_and_aoi_see_the_surface_normal_facing_the_ray() {
    // The wall's normal faces the camera, -z: 90 degrees from y, 45 from <0, 1, -1>.
    assert_near(centre(&format!("pigment {{ slope {{ y }} }} {MATTE}")), DVec3::splat(0.5));
    assert_near(centre(&format!("pigment {{ slope {{ <0, 1, -1> }} }} {MATTE}")), DVec3::splat(0.75));
    // With a range of 0.5 to 1, 0.75 is half way.
    assert_near(centre(&format!("pigment {{ slope {{ <0, 1, -1>, 0.5, 1 }} }} {MATTE}")), DVec3::splat(0.5));
    // An altitude along x, weighted 3 to the slope's 1, at x = 0.2 in pattern space.
    let mixed = format!("pigment {{ slope {{ y altitude x * 3 }} translate x * -0.2 }} {MATTE}");
    assert_near(centre(&mixed), DVec3::splat((0.5 + 3.0 * 0.2) / 4.0));
    // The wall turned 45 degrees: aoi gives 0.75 (1 head-on, 0.5 at grazing), lit at 45
    // degrees.
    let tilted = "rotate y * 45";
    let lit = std::f64::consts::FRAC_1_SQRT_2;
    assert_near(centre(&format!("pigment {{ aoi }} {MATTE} {tilted}")), DVec3::splat(0.75 * lit));
}

#[test]
fn the_object_pattern_picks_its_second_entry_inside_the_object() {
    // The wall's centre, moved to x = 0.5 in pattern space, is inside a unit sphere; at
    // x = 1.5 it is outside.
    let at = |x: f64| {
        centre(&format!(
            "pigment {{ object {{ sphere {{ 0, 1 }} color rgb <1, 0, 0>, color rgb <0, 0, 1> }} translate x * {} }} {MATTE}",
            -x
        ))
    };
    assert_near(at(0.5), DVec3::new(0.0, 0.0, 1.0));
    assert_near(at(1.5), DVec3::new(1.0, 0.0, 0.0));
}

#[test]
fn pigment_pattern_is_the_grey_of_its_pigment() {
    let map = "color_map { [0 color rgb 0] [1 color rgb 1] }";
    // Grey weights 0.297, 0.589, 0.114: pure green is 0.589.
    assert_near(
        centre(&format!("pigment {{ pigment_pattern {{ rgb <0, 1, 0> }} {map} }} {MATTE}")),
        DVec3::splat(0.589),
    );
    // A grey above 1 wraps, as POV-Ray's does: 1.25 looks like 0.25.
    assert_near(centre(&format!("pigment {{ pigment_pattern {{ rgb 1.25 }} {map} }} {MATTE}")), DVec3::splat(0.25));
}

#[test]
fn interior_texture_shows_on_the_back_of_the_surface() {
    let sphere = format!(
        "{LIGHT} sphere {{ 0, 1 texture {{ pigment {{ rgb <0, 1, 0> }} {MATTE} }} interior_texture {{ pigment {{ rgb <1, 0, 0> }} finish {{ ambient 1 diffuse 0 }} }} }}"
    );
    // From outside, the front: green, lit head-on.
    let outside = common::centre_pixel(CAMERA, &sphere);
    assert_near(DVec3::from_array(outside), DVec3::new(0.0, 1.0, 0.0));
    // From the centre, the back of the far side: red, by its ambient alone.
    let inside = common::centre_pixel("camera { location <0, 0, 0> look_at <0, 0, 1> }", &sphere);
    assert_near(DVec3::from_array(inside), DVec3::new(1.0, 0.0, 0.0));
}

#[test]
fn tiles_is_a_checker_with_its_first_texture_in_the_second_squares() {
    let tiles = format!(
        "texture {{ tiles {{ texture {{ pigment {{ rgb <1, 0, 0> }} {MATTE} }} tile2 texture {{ pigment {{ rgb <0, 0, 1> }} {MATTE} }} }} }}"
    );
    let checker = format!(
        "texture {{ checker texture {{ pigment {{ rgb <0, 0, 1> }} {MATTE} }}, texture {{ pigment {{ rgb <1, 0, 0> }} {MATTE} }} }}"
    );
    for shift in ["", "translate x"] {
        assert_near(centre(&format!("{tiles} {shift}")), centre(&format!("{checker} {shift}")));
    }
    assert_ne!(centre(&tiles), centre(&format!("{tiles} translate x")));
}
