//! Image maps rendered end to end: a small PNG written by the test, seen head-on through
//! an orthographic camera that frames the unit square, so that each pixel's colour is a
//! known texel (decoded from sRGB to linear, as POV-Ray 3.7 does).

mod common;

use std::path::{Path, PathBuf};

use rayscene::eval::Options;
use rayscene::render::RenderOptions;

/// A 2 x 2 PNG: red and 50% grey on the top row, blue and white below (one file per
/// test, as tests run at the same time).
fn corners_png(dir: &Path, name: &str) -> PathBuf {
    let path = dir.join(format!("{name}.png"));
    let rgb = [255, 0, 0, 128, 128, 128, 0, 0, 255, 255, 255, 255];
    let bytes = rayscene::image::to_bytes(rayscene::image::Format::Png, 2, 2, &rgb).unwrap();
    std::fs::write(&path, bytes).unwrap();
    path
}

/// Renders `pigment` on the plane z = 0, framed from x, y = 0 to 1 at `size` x `size`
/// pixels, with full ambient light; returns the linear colours, row 0 at the top.
fn render(name: &str, pigment: &str, size: u32) -> Vec<[f32; 3]> {
    let plane = format!("plane {{ z, 0 pigment {{ {pigment} }} finish {{ ambient 1 diffuse 0 }} }}");
    render_scene(name, &plane, size)
}

/// Renders `objects` (with FILE standing for the test image) framed as for [`render`].
fn render_scene(name: &str, objects: &str, size: u32) -> Vec<[f32; 3]> {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let png = corners_png(dir, name);
    let scene = format!(
        "#version 3.7;
         global_settings {{ assumed_gamma 1.0 }}
         camera {{ orthographic location <0.5, 0.5, -2> direction z right x up y }}
         background {{ rgb <0, 1, 1> }}
         {}",
        objects.replace("FILE", &format!("{:?}", png.display().to_string()))
    );
    let path = dir.join(format!("{name}.pov"));
    std::fs::write(&path, scene).unwrap();
    let options = Options { image: (size, size), ..Options::default() };
    let loaded = rayscene::load::load_scene(&path, &options)
        .unwrap_or_else(|f| panic!("{name}:\n{}", common::render_reports(&f.diagnostics, &f.sources)));
    let opts =
        RenderOptions { width: size, height: size, threads: Some(1), antialias: None, ..RenderOptions::default() };
    rayscene::render::render(loaded.value, &opts, &|_| {}).expect("render").0.pixels
}

/// sRGB 128 decoded to linear.
const GREY_128: f32 = 0.215_860_5;

#[track_caller]
fn assert_close(got: [f32; 3], want: [f32; 3]) {
    assert!(got.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-4), "got {got:?}, expected {want:?}");
}

#[test]
fn image_row_0_is_at_the_top_and_srgb_is_decoded() {
    let px = render("image_corners", "image_map { png FILE }", 2);
    assert_close(px[0], [1.0, 0.0, 0.0]);
    assert_close(px[1], [GREY_128; 3]);
    assert_close(px[2], [0.0, 0.0, 1.0]);
    assert_close(px[3], [1.0, 1.0, 1.0]);
}

#[test]
fn the_type_comes_from_the_extension_and_gamma_overrides_the_file() {
    let px = render("image_gamma", "image_map { FILE gamma 1.0 }", 2);
    assert_close(px[1], [128.0 / 255.0; 3]);
}

#[test]
fn bilinear_interpolation_blends_neighbouring_texels() {
    // At 4 x 4 pixels, pixel (1, 0) sits a quarter texel right of the red texel's centre
    // and a quarter texel above the top row's centre, where the rows wrap: weights 3/4
    // red and 1/4 grey across, 3/4 top row and 1/4 bottom row (blue, white) down.
    let px = render("image_bilinear", "image_map { png FILE interpolate 2 }", 4);
    let top = [0.75 + 0.25 * GREY_128, 0.25 * GREY_128, 0.25 * GREY_128];
    let bottom = [0.25, 0.25, 1.0];
    let want = [0, 1, 2].map(|k| 0.75 * top[k] + 0.25 * bottom[k]);
    assert_close(px[1], want);
}

#[test]
fn once_leaves_the_rest_of_the_plane_clear() {
    // Scaled to the lower-left quarter: the other three quarters show the background.
    let px = render("image_once", "image_map { png FILE once } scale 0.5", 4);
    assert_close(px[8], [1.0, 0.0, 0.0]);
    assert_close(px[15], [0.0, 1.0, 1.0]);
    assert_close(px[0], [0.0, 1.0, 1.0]);
}

#[test]
fn transmit_all_lets_the_background_through() {
    let px = render("image_transmit", "image_map { png FILE transmit all 0.25 }", 2);
    assert_close(px[0], [0.75, 0.25, 0.25]);
}

#[test]
fn an_image_pattern_picks_from_its_map_by_grey() {
    // Red's grey is 0.297 (POV-Ray's weights), read from the file as linear data.
    let px = render("image_pattern", "image_pattern { png FILE } color_map { [0 rgb 0] [1 rgb <1, 0, 0>] }", 2);
    assert_close(px[0], [0.297, 0.0, 0.0]);
    assert_close(px[1], [128.0 / 255.0, 0.0, 0.0]);
}

#[test]
fn a_bump_map_tilts_the_lit_surface_by_its_heights() {
    // The red texel's height is its grey 0.297; the two texels diagonally below it (the
    // image wraps) are white, height 1. So the surface rises 0.297 - 1 along v per
    // texel, and with bump_size 0.5 the normal is (0, 0.3515, -1) made unit: lit head-on,
    // the diffuse light is 1 / |(0, 0.3515, 1)|.
    let scene = "light_source { <0.25, 0.75, -1000>, rgb 1 }
                 plane { z, 0 pigment { rgb 1 } normal { bump_map { png FILE } } finish { ambient 0 diffuse 1 } }";
    let px = render_scene("image_bump", scene, 2);
    let want = 1.0 / (1.0f32 + 0.3515 * 0.3515).sqrt();
    assert_close(px[0], [want; 3]);
}

/// A 3 x 3 paletted PNG, palette index 51 in the middle and 0 around it, whose palette
/// makes index 0 white and index 51 black: grey values would give the opposite heights.
fn paletted_png(path: &Path) {
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, 3, 3);
    encoder.set_color(png::ColorType::Indexed);
    encoder.set_depth(png::BitDepth::Eight);
    let mut palette = vec![0u8; 256 * 3];
    palette[..3].copy_from_slice(&[255, 255, 255]);
    encoder.set_palette(palette);
    let mut writer = encoder.write_header().unwrap();
    writer.write_image_data(&[0, 0, 0, 0, 51, 0, 0, 0, 0]).unwrap();
    writer.finish().unwrap();
    std::fs::write(path, bytes).unwrap();
}

#[test]
fn a_paletted_height_field_takes_its_heights_from_the_palette_indices() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let png = dir.join("hf_paletted.png");
    paletted_png(&png);
    let scene = format!(
        "#version 3.7;
         #declare H = height_field {{ png {:?} }}
         #declare Up = trace(H, <0.5, 10, 0.5>, -y);
         #declare Edge = trace(H, <0, 10, 0>, -y);
         #debug concat(str(Up.y, 0, 6), \" \", str(Edge.y, 0, 6))",
        png.display().to_string()
    );
    let loaded = rayscene::load::load_scene_text("hf.pov", &scene, &Options::default())
        .unwrap_or_else(|f| panic!("{}", common::render_reports(&f.diagnostics, &f.sources)));
    // The middle grid point stands 51 / 255 high, the corner at index 0 at 0.
    assert_eq!(loaded.debug.trim(), "0.200000 0.000000");
}
