//! Silhouettes of the shape kernels against POV-Ray 3.7's renders of the same shapes.
//!
//! Each case in `tests/data/silhouettes/cases.txt` names a shape and the numbers its
//! kernel takes; `tools/pov_silhouettes.py` rendered it with POV-Ray (orthographic camera
//! looking at the origin, `right x*4 up y*3`, 64x48, no anti-aliasing, white on black)
//! into a text mask. Here a ray goes through each pixel centre, exactly as POV-Ray's
//! orthographic camera with `look_at` builds it, and the mask is compared with whether
//! our kernel reports a crossing. Pixels whose centre lies within rounding of an edge can
//! go either way, so a case may differ in at most [`MAX_DIFFERENT`] pixels. (At the time
//! of writing one pixel differs in all 33 cases: `superellipsoid_pinched` (27, 19), where
//! the ray dips 2.6% into a thin spike of `<4, 0.6>` that POV-Ray's numerical search
//! misses.)

use std::fs;
use std::path::Path;

use glam::DVec3;
use rayscene::geometry::crossing::Crossing;
use rayscene::geometry::disc::{Disc, disc_frame};
use rayscene::geometry::ovus::Ovus;
use rayscene::geometry::poly::Poly;
use rayscene::geometry::polygon::Polygon;
use rayscene::geometry::quadric::Quadric;
use rayscene::geometry::smooth_triangle::SmoothTriangle;
use rayscene::geometry::superellipsoid::Superellipsoid;
use rayscene::geometry::torus::Torus;
use rayscene::geometry::triangle::Triangle;
use rayscene::geometry::{Interval, Ray};

const WIDTH: usize = 64;
const HEIGHT: usize = 48;
const RIGHT: f64 = 4.0;
const UP: f64 = 3.0;

/// Pixels a case may differ in: its edge passing within rounding of a pixel centre.
const MAX_DIFFERENT: usize = 2;

type Kernel = Box<dyn Fn(&Ray, Interval, &mut Vec<Crossing>)>;

fn v(n: &[f64]) -> DVec3 {
    DVec3::new(n[0], n[1], n[2])
}

/// Our kernel for a case's shape and numbers (as in `cases.txt`).
fn kernel(shape: &str, n: &[f64]) -> Kernel {
    let shape = shape.trim_end_matches("-nosturm");
    match shape {
        "torus" => {
            let t = Torus::new(n[0], n[1], true).unwrap();
            Box::new(move |r, i, o| t.crossings(r, i, o))
        }
        "disc" => {
            let d = Disc::new(v(&n[0..3]), v(&n[3..6]), n[6], n[7]).unwrap();
            let object_from_world = disc_frame(v(&n[0..3]), v(&n[3..6]), n[6]).inverse();
            Box::new(move |r, i, o| d.crossings(&r.transformed(&object_from_world), i, o))
        }
        "triangle" => {
            let t = Triangle::new(v(&n[0..3]), v(&n[3..6]), v(&n[6..9])).unwrap();
            Box::new(move |r, i, o| t.crossings(r, i, o))
        }
        "smooth_triangle" => {
            let p = |k: usize| v(&n[3 * k..3 * k + 3]);
            let t = SmoothTriangle::new(p(0), p(1), p(2), p(3), p(4), p(5)).unwrap();
            Box::new(move |r, i, o| t.crossings(r, i, o))
        }
        "polygon" => {
            let points: Vec<DVec3> = n.chunks(3).map(v).collect();
            let p = Polygon::new(&points).unwrap();
            Box::new(move |r, i, o| p.crossings(r, i, o))
        }
        "quadric" => {
            let q = Quadric::new(v(&n[0..3]), v(&n[3..6]), v(&n[6..9]), n[9]).unwrap();
            Box::new(move |r, i, o| q.crossings(r, i, o))
        }
        "cubic" | "quartic" | "poly" => {
            let p = match shape {
                "cubic" => Poly::cubic(n, true),
                "quartic" => Poly::quartic(n, true),
                _ => Poly::new(n[0] as usize, &n[1..], true),
            }
            .unwrap();
            Box::new(move |r, i, o| p.crossings(r, i, o))
        }
        "superellipsoid" => {
            let s = Superellipsoid::new(n[0], n[1]).unwrap();
            Box::new(move |r, i, o| s.crossings(r, i, o))
        }
        "ovus" => {
            let s = Ovus::new(n[0], n[1]).unwrap();
            Box::new(move |r, i, o| s.crossings(r, i, o))
        }
        _ => panic!("no kernel for shape {shape}"),
    }
}

/// The ray through the centre of pixel (px, py) of POV-Ray's orthographic camera at
/// `location` looking at the origin: d = normalize(look_at - location), right =
/// normalize(sky x d), up = d x right (its `Parse_Camera`), and the pixel's offsets
/// ((px + 0.5) / W - 0.5, 0.5 - (py + 0.5) / H) along them.
fn pixel_ray(location: DVec3, px: usize, py: usize) -> Ray {
    let d = (-location).normalize();
    let right = DVec3::Y.cross(d).normalize();
    let up = d.cross(right);
    let x = (px as f64 + 0.5) / WIDTH as f64 - 0.5;
    let y = 0.5 - (py as f64 + 0.5) / HEIGHT as f64;
    Ray::new(location + right * (x * RIGHT) + up * (y * UP), d)
}

struct Case {
    name: String,
    kernel: Kernel,
    camera: DVec3,
    clip: Option<(DVec3, DVec3)>,
    mask: Vec<Vec<bool>>,
}

fn numbers(s: &str) -> Vec<f64> {
    s.split_whitespace().map(|x| x.parse().unwrap()).collect()
}

fn load_cases() -> Vec<Case> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/silhouettes");
    let list = fs::read_to_string(dir.join("cases.txt")).unwrap();
    let mut cases = Vec::new();
    for line in list.lines().filter(|l| !l.trim().is_empty() && !l.starts_with('#')) {
        let fields: Vec<&str> = line.split('|').map(str::trim).collect();
        let mask_text = fs::read_to_string(dir.join(format!("{}.txt", fields[0]))).unwrap();
        let mask: Vec<Vec<bool>> =
            mask_text.lines().filter(|l| !l.starts_with('#')).map(|l| l.chars().map(|c| c == '#').collect()).collect();
        assert_eq!((mask.len(), mask[0].len()), (HEIGHT, WIDTH), "{}", fields[0]);
        let clip = fields.get(4).map(|c| numbers(c)).map(|c| (v(&c[0..3]), v(&c[3..6])));
        cases.push(Case {
            name: fields[0].to_string(),
            kernel: kernel(fields[1], &numbers(fields[2])),
            camera: v(&numbers(fields[3])),
            clip,
            mask,
        });
    }
    cases
}

/// Whether our kernel shows something at the pixel: a crossing in front of the camera
/// (inside the clip box, if the case has one, as `clipped_by { box }` keeps).
fn covered(case: &Case, px: usize, py: usize, scratch: &mut Vec<Crossing>) -> bool {
    let ray = pixel_ray(case.camera, px, py);
    scratch.clear();
    (case.kernel)(&ray, Interval::new(1e-6, f64::INFINITY), scratch);
    scratch.iter().any(|c| match case.clip {
        None => true,
        Some((lo, hi)) => {
            let p = ray.at(c.t);
            p.cmpge(lo).all() && p.cmple(hi).all()
        }
    })
}

#[test]
fn kernels_draw_the_silhouettes_pov_ray_draws() {
    let cases = load_cases();
    assert!(cases.len() >= 30);
    let mut scratch = Vec::new();
    let mut failures = Vec::new();
    for case in &cases {
        let mut different = Vec::new();
        let mut covered_pixels = 0;
        for py in 0..HEIGHT {
            for px in 0..WIDTH {
                let ours = covered(case, px, py, &mut scratch);
                covered_pixels += usize::from(case.mask[py][px]);
                if ours != case.mask[py][px] {
                    different.push((px, py, ours));
                }
            }
        }
        println!("{:28} {:5} pixels, {} different {:?}", case.name, covered_pixels, different.len(), different);
        if different.len() > MAX_DIFFERENT {
            failures.push(case.name.clone());
        }
    }
    assert!(failures.is_empty(), "silhouettes differ from POV-Ray's: {failures:?}");
}
