//! Blob component textures against the documented blend: at a surface point each
//! component's texture is weighted by the absolute value of its field there,
//! `|s| (1 - d^2 / r^2)^2`, divided by the sum of those values. The camera looks along +z
//! at the origin, so the centre pixel is the blob's surface on the z axis; with
//! `ambient 1 diffuse 0` the pixel is the blended pigment.

mod common;

use glam::DVec3;

const CAMERA: &str = "camera { location <0, 0, -10> look_at <0, 0, 0> }";
const GLOW: &str = "finish { ambient 1 diffuse 0 }";

/// A sphere component: centre, radius, strength, colour.
type Part = (DVec3, f64, f64, DVec3);

fn density(p: DVec3, (c, r, s, _): &Part) -> f64 {
    let k = 1.0 - (p - *c).length_squared() / (r * r);
    if k > 0.0 { s * k * k } else { 0.0 }
}

/// The expected centre pixel: the first point on the z axis (from the camera) where the
/// field reaches the threshold, found by bisection, and the blend there.
fn expected(parts: &[Part], threshold: f64) -> DVec3 {
    let field = |z: f64| parts.iter().map(|c| density(DVec3::new(0.0, 0.0, z), c)).sum::<f64>();
    let z_in = (0..4000).map(|i| -2.0 + i as f64 * 0.001).find(|&z| field(z) > threshold).expect("a hit");
    let (mut lo, mut hi) = (z_in - 0.001, z_in);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if field(mid) > threshold { hi = mid } else { lo = mid }
    }
    let p = DVec3::new(0.0, 0.0, hi);
    let weights: Vec<f64> = parts.iter().map(|c| density(p, c).abs()).collect();
    let total: f64 = weights.iter().sum();
    parts.iter().zip(&weights).map(|(c, w)| c.3 * (w / total)).sum()
}

fn scene(parts: &[Part], threshold: f64) -> String {
    let comps: String = parts
        .iter()
        .map(|(c, r, s, col)| {
            format!(
                "sphere {{ <{}, {}, {}>, {r}, {s} texture {{ pigment {{ rgb <{}, {}, {}> }} {GLOW} }} }}\n",
                c.x, c.y, c.z, col.x, col.y, col.z
            )
        })
        .collect();
    format!("blob {{ threshold {threshold} {comps} }}")
}

#[track_caller]
fn assert_near(got: [f64; 3], want: DVec3) {
    let got = DVec3::from_array(got);
    assert!((got - want).abs().max_element() < 2e-3, "got {got}, expected {want}");
}

#[test]
fn two_components_blend_by_their_fields() {
    let parts = [
        (DVec3::new(-0.3, 0.0, 0.0), 1.2, 1.0, DVec3::new(1.0, 0.0, 0.0)),
        (DVec3::new(0.6, 0.1, 0.0), 1.4, 2.0, DVec3::new(0.0, 0.0, 1.0)),
    ];
    let want = expected(&parts, 0.6);
    // Neither texture alone: the test would pass by accident otherwise.
    assert!(want.x > 0.1 && want.z > 0.1, "{want}");
    assert_near(common::centre_pixel(CAMERA, &scene(&parts, 0.6)), want);
}

#[test]
fn a_negative_component_adds_its_texture_by_its_absolute_field() {
    let parts = [
        (DVec3::new(0.0, 0.0, 0.0), 1.5, 1.0, DVec3::new(1.0, 0.0, 0.0)),
        (DVec3::new(0.0, 0.3, -0.8), 0.9, -0.5, DVec3::new(0.0, 1.0, 0.0)),
    ];
    let want = expected(&parts, 0.4);
    assert!(want.y > 0.05, "the negative component must reach the hit: {want}");
    assert_near(common::centre_pixel(CAMERA, &scene(&parts, 0.4)), want);
}

#[test]
fn a_component_without_a_texture_shows_the_blobs() {
    let body = format!(
        "blob {{ threshold 0.5 sphere {{ <-0.4, 0, 0>, 1.2, 1 texture {{ pigment {{ rgb <1, 0, 0> }} {GLOW} }} }} \
         sphere {{ <0.4, 0, 0>, 1.2, 1 }} texture {{ pigment {{ rgb <0, 1, 0> }} {GLOW} }} }}"
    );
    // Symmetric about x = 0: half each.
    assert_near(common::centre_pixel(CAMERA, &body), DVec3::new(0.5, 0.5, 0.0));
}

#[test]
fn a_components_later_transforms_move_its_texture() {
    // One component moved by -0.25 x after its texture: at the hit (x = 0) the pattern
    // sees x = 0.25. Written after the move, the texture stays put and sees x = 0.
    let part = |order: &str| {
        common::centre_pixel(CAMERA, &format!("blob {{ threshold 0.5 sphere {{ <0, 0, 0>, 1, 1 {order} }} }}"))
    };
    let texture = format!("texture {{ pigment {{ gradient x }} {GLOW} }}");
    assert_near(part(&format!("{texture} translate -0.25 * x")), DVec3::splat(0.25));
    assert_near(part(&format!("translate -0.25 * x {texture}")), DVec3::ZERO);
}

#[test]
fn a_blob_without_component_textures_keeps_one_material() {
    let text = "blob { threshold 0.5 sphere { <0, 0, 0>, 1, 1 } pigment { rgb 1 } }";
    let options = rayscene::eval::Options::default();
    let loaded = rayscene::load::load_scene_text("case.scn", text, &options)
        .unwrap_or_else(|f| panic!("{}", common::render_reports(&f.diagnostics, &f.sources)));
    assert!(loaded.value.blends.is_empty());
}
