//! Parity with POV-Ray 3.7: the scenes in `tests/parity/` rendered by rayscene must
//! reach 35 dB PSNR against POV-Ray's own renders in `tests/parity/ref/` (160x120, no
//! anti-aliasing). `tests/parity/render-refs.sh` regenerates the references with
//! POV-Ray (`apt-get install povray`); the scenes set `right x*image_width/image_height`
//! so both renderers frame them the same way.

mod common;

use std::path::Path;

use rayscene::eval::Options;
use rayscene::render::RenderOptions;

const MIN_PSNR: f64 = 35.0;

#[test]
fn parity_scenes_match_pov_ray() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/parity");
    let mut scenes: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "pov"))
        .collect();
    scenes.sort();
    assert!(scenes.len() >= 3);
    let mut report = Vec::new();
    for scene in &scenes {
        let name = scene.file_stem().unwrap().to_string_lossy().into_owned();
        let (w, h, expected) =
            common::read_png(&dir.join("ref").join(format!("{name}.png"))).expect("an 8-bit RGB reference");
        let loaded =
            rayscene::load::load_scene(&common::relative(scene), &Options { image: (w, h), ..Options::default() })
                .unwrap_or_else(|f| panic!("{name}:\n{}", common::render_reports(&f.diagnostics, &f.sources)));
        let gamma = loaded.value.settings.assumed_gamma;
        let (image, _) = rayscene::render::render(
            loaded.value,
            &RenderOptions { width: w, height: h, threads: Some(2), antialias: None, ..RenderOptions::default() },
            &|_| {},
        )
        .unwrap();
        let p = common::psnr(&rayscene::image::encode(&image, gamma), &expected);
        report.push((name, p));
    }
    let failed: Vec<String> =
        report.iter().filter(|(_, p)| *p < MIN_PSNR).map(|(n, p)| format!("{n}: {p:.2} dB")).collect();
    assert!(failed.is_empty(), "below {MIN_PSNR} dB: {failed:?} (all: {report:?})");
}
