//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use rayscene::diag::{Diagnostic, SourceMap};

/// Diagnostics are rendered at this width, without colour, for snapshots.
pub const REPORT_WIDTH: usize = 90;

/// The fixture path relative to the package root, so that reports name files the same
/// way on every machine (tests run with the package root as working directory).
pub fn relative(path: &Path) -> PathBuf {
    path.strip_prefix(env!("CARGO_MANIFEST_DIR")).unwrap_or(path).to_path_buf()
}

pub fn render_reports(diagnostics: &[Diagnostic], sources: &SourceMap) -> String {
    rayscene::report::render_plain(diagnostics, sources, REPORT_WIDTH)
}

/// An 8-bit RGB PNG's size and pixels, or `None` if it cannot be read.
pub fn read_png(path: &Path) -> Option<(u32, u32, Vec<u8>)> {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).ok()?));
    let mut reader = decoder.read_info().ok()?;
    let mut buf = vec![0; reader.output_buffer_size()?];
    let info = reader.next_frame(&mut buf).ok()?;
    buf.truncate(info.buffer_size());
    (info.color_type == png::ColorType::Rgb).then_some((info.width, info.height, buf))
}

/// Peak signal-to-noise ratio of two equally sized 8-bit images, in dB.
pub fn psnr(a: &[u8], b: &[u8]) -> f64 {
    let se: f64 = a.iter().zip(b).map(|(&x, &y)| (f64::from(x) - f64::from(y)).powi(2)).sum();
    let mse = se / a.len() as f64;
    if mse == 0.0 { f64::INFINITY } else { 10.0 * (255.0 * 255.0 / mse).log10() }
}

/// Renders `body` as a 3x3 image after `#version 3.7`, linear gamma and `camera`, and
/// returns the centre pixel (linear rgb).
pub fn centre_pixel(camera: &str, body: &str) -> [f64; 3] {
    use rayscene::render::{RenderOptions, render};
    let text = format!("#version 3.7;\nglobal_settings {{ assumed_gamma 1.0 }}\n{camera}\n{body}\n");
    let options = rayscene::eval::Options { image: (3, 3), ..rayscene::eval::Options::default() };
    let loaded = rayscene::load::load_scene_text("case.scn", &text, &options)
        .unwrap_or_else(|f| panic!("{}", render_reports(&f.diagnostics, &f.sources)));
    let (image, _) = render(
        loaded.value,
        &RenderOptions { width: 3, height: 3, threads: Some(1), antialias: None, ..RenderOptions::default() },
        &|_| {},
    )
    .unwrap();
    image.pixels[4].map(f64::from)
}
