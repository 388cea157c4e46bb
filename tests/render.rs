//! Render snapshot tests: every scene in `scenes/` rendered at 64x48 and compared with
//! the PNG reference in `tests/ref/render/`.
//!
//! Tolerance: an image passes when its PSNR against the reference is at least 45 dB and
//! no channel of any pixel differs by more than 48/255 (a stray edge pixel). Both are
//! well below what a real change in shading produces, and well above the last-bit
//! differences another platform's maths library can cause.
//!
//! On failure the rendered image and a diff (differences times 8) are written to
//! `target/render-diff/`. Set `UPDATE_RENDER_REFS=1` to rewrite the references instead.

mod common;

use std::path::{Path, PathBuf};

use rayscene::eval::Options;
use rayscene::render::RenderOptions;

const WIDTH: u32 = 64;
const HEIGHT: u32 = 48;
const MIN_PSNR: f64 = 45.0;
const MAX_CHANNEL_DIFF: u8 = 48;

fn render_scene(path: &Path, width: u32, height: u32) -> Vec<u8> {
    let options = Options { image: (width, height), ..Options::default() };
    let loaded = rayscene::load::load_scene(path, &options)
        .unwrap_or_else(|f| panic!("{}:\n{}", path.display(), common::render_reports(&f.diagnostics, &f.sources)));
    let gamma = loaded.value.settings.assumed_gamma;
    let opts = RenderOptions { width, height, threads: Some(2), antialias: None, ..RenderOptions::default() };
    let (image, _) = rayscene::render::render(loaded.value, &opts, &|_| {}).expect("render");
    rayscene::image::encode(&image, gamma)
}

fn write_png(path: &Path, w: u32, h: u32, rgb: &[u8]) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let bytes = rayscene::image::to_bytes(rayscene::image::Format::Png, w, h, rgb).unwrap();
    std::fs::write(path, bytes).unwrap();
}

#[test]
fn scenes_match_their_references() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(root.join("scenes"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "scn"))
        .collect();
    scenes.sort();
    assert!(!scenes.is_empty());
    let update = std::env::var_os("UPDATE_RENDER_REFS").is_some();
    let mut failures = Vec::new();
    for scene in &scenes {
        let name = scene.file_stem().unwrap().to_string_lossy().into_owned();
        let rgb = render_scene(&common::relative(scene), WIDTH, HEIGHT);
        let reference = root.join("tests/ref/render").join(format!("{name}.png"));
        if update {
            write_png(&reference, WIDTH, HEIGHT, &rgb);
            continue;
        }
        let Some((w, h, expected)) = common::read_png(&reference) else {
            failures.push(format!("{name}: no reference at {} (run with UPDATE_RENDER_REFS=1)", reference.display()));
            continue;
        };
        assert_eq!((w, h), (WIDTH, HEIGHT), "{name}: reference size");
        let p = common::psnr(&rgb, &expected);
        let worst = rgb.iter().zip(&expected).map(|(&a, &b)| a.abs_diff(b)).max().unwrap_or(0);
        if p < MIN_PSNR || worst > MAX_CHANNEL_DIFF {
            let out = root.join("target/render-diff");
            write_png(&out.join(format!("{name}.actual.png")), WIDTH, HEIGHT, &rgb);
            let diff: Vec<u8> = rgb.iter().zip(&expected).map(|(&a, &b)| a.abs_diff(b).saturating_mul(8)).collect();
            write_png(&out.join(format!("{name}.diff.png")), WIDTH, HEIGHT, &diff);
            failures.push(format!("{name}: PSNR {p:.1} dB, worst channel difference {worst} (see {})", out.display()));
        }
    }
    assert!(failures.is_empty(), "render mismatches:\n{}", failures.join("\n"));
}

/// The linear colours of `scene` (text) rendered at 64x48 without anti-aliasing.
fn render_text(name: &str, scene: &str) -> Vec<[f32; 3]> {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let path = dir.join(format!("{name}.pov"));
    std::fs::write(&path, scene).unwrap();
    let options = Options { image: (WIDTH, HEIGHT), ..Options::default() };
    let loaded = rayscene::load::load_scene(&path, &options)
        .unwrap_or_else(|f| panic!("{name}:\n{}", common::render_reports(&f.diagnostics, &f.sources)));
    let opts =
        RenderOptions { width: WIDTH, height: HEIGHT, threads: Some(2), antialias: None, ..RenderOptions::default() };
    rayscene::render::render(loaded.value, &opts, &|_| {}).expect("render").0.pixels
}

/// A rainbow around the view direction whose middle passes through pixel (48, 23); its
/// middle colour is green, half clear, over a grey background.
fn rainbow_scene(arc: &str) -> String {
    // Pixel 48's centre is 0.34375 across for a 4/3 right vector and direction 1, and
    // pixel 23's is 1/96 up: the middle of the band is at that ray's angle to z.
    let angle = (0.34375f64.hypot(1.0 / 96.0)).atan().to_degrees();
    format!(
        "camera {{ location 0 look_at z }}
         background {{ rgb 0.2 }}
         rainbow {{ direction z angle {angle} width 10 {arc}
           color_map {{ [0 rgb <1, 0, 0>] [0.4 rgbt <0, 1, 0, 0.5>] [0.6 rgbt <0, 1, 0, 0.5>] [1 rgb <0, 0, 1>] }} }}"
    )
}

#[test]
fn a_rainbow_mixes_its_middle_colour_in_as_a_fog_and_its_arc_cuts_it() {
    let close = |p: [f32; 3], want: [f32; 3]| p.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-5);
    let at = |pixels: &[[f32; 3]], x: usize, y: usize| pixels[y * WIDTH as usize + x];
    let full = render_text("rainbow_full", &rainbow_scene(""));
    // Half the background kept (the colour's transmit), half the green added.
    assert!(close(at(&full, 48, 23), [0.1, 0.6, 0.1]), "{:?}", at(&full, 48, 23));
    // The centre of the image is inside the ring, outside the band: untouched.
    assert!(close(at(&full, 32, 23), [0.2, 0.2, 0.2]));
    // An arc of 120 degrees centred on up (y) does not reach the pixel, almost level with
    // the centre; centred on x it does.
    let cut = render_text("rainbow_cut", &rainbow_scene("arc_angle 120"));
    assert!(close(at(&cut, 48, 23), [0.2, 0.2, 0.2]));
    let turned = render_text("rainbow_turned", &rainbow_scene("arc_angle 120 up x"));
    assert!(close(at(&turned, 48, 23), [0.1, 0.6, 0.1]));
}

/// A flat bicubic patch over [-1, 1]^2 in the plane z = 0, lit head-on: diffuse
/// shading of its normal, and the background where it ends.
#[test]
fn a_flat_bicubic_patch_is_shaded_by_its_normal() {
    let points: Vec<String> = (0..16)
        .map(|k| format!("<{}, {}, 0>", -1.0 + 2.0 * (k % 4) as f64 / 3.0, -1.0 + 2.0 * (k / 4) as f64 / 3.0))
        .collect();
    let scene = format!(
        "camera {{ location <0, 0, -4> look_at 0 }}
         light_source {{ <0, 0, -1000>, rgb 1 }}
         background {{ rgb <0, 0, 1> }}
         bicubic_patch {{ type 1 u_steps 2 v_steps 2 {}
           pigment {{ rgb 0.5 }} finish {{ ambient 0 diffuse 1 }} }}",
        points.join(", ")
    );
    let pixels = render_text("bicubic_flat", &scene);
    let at = |x: usize, y: usize| pixels[y * WIDTH as usize + x];
    // Near the middle the light is head-on: 0.5 * N.L with N.L within 1e-5 of 1.
    let c = at(32, 24);
    assert!(c.iter().all(|v| (v - 0.5).abs() < 1e-4), "{c:?}");
    // The patch spans half the view's height (|y| < 1 at distance 4, where the view
    // reaches +-2): the top rows are background.
    assert_eq!(at(32, 1), [0.0, 0.0, 1.0]);
    assert!(at(32, 14).iter().all(|v| (v - 0.5).abs() < 1e-3), "{:?}", at(32, 14));
}

/// With `c = 0` a quaternion julia fractal is the unit ball (the orbit `h^(2^k)` stays
/// within the escape radius `1 + |c| = 1`), as POV-Ray renders it: rays passing nearer
/// the origin than 1 hit it, the others miss.
#[test]
fn a_julia_fractal_with_c_zero_is_a_ball() {
    let scene = "camera { location <0, 0, -5> }
         background { rgb <0, 0, 1> }
         julia_fractal { <0, 0, 0, 0> max_iteration 4 precision 40
           pigment { rgb <1, 0.5, 0> } finish { ambient 1 diffuse 0 } }";
    let pixels = render_text("julia_ball", scene);
    let r = 1.0;
    let mut judged = 0;
    for y in [10, 24, 30] {
        for x in 0..WIDTH as usize {
            // The camera ray's direction, and its distance from the origin.
            let dx = ((x as f64 + 0.5) / WIDTH as f64 - 0.5) * 1.33;
            let dy = 0.5 - (y as f64 + 0.5) / HEIGHT as f64;
            let dist = 5.0 * dx.hypot(dy) / (dx * dx + dy * dy + 1.0).sqrt();
            let p = pixels[y * WIDTH as usize + x];
            if dist < r - 0.01 {
                assert_eq!(p, [1.0, 0.5, 0.0], "pixel ({x}, {y}) at {dist}");
                judged += 1;
            } else if dist > r + 0.01 {
                assert_eq!(p, [0.0, 0.0, 1.0], "pixel ({x}, {y}) at {dist}");
                judged += 1;
            }
        }
    }
    assert!(judged > 150, "{judged}");
}
