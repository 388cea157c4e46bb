//! Calibration against POV-Ray 3.7 itself: every case of `tests/pattern_cases` is rendered by
//! `tools/pattern-probe/render.sh` and compared with our values at the same points. Needs
//! `povray` on the PATH, so it is ignored by default:
//!
//! ```text
//! cargo test --test pattern_probe -- --ignored --nocapture
//! PATTERN_PROBE_WRITE=1 cargo test --test pattern_probe -- --ignored   # refresh the tables
//! ```
//!
//! With `PATTERN_PROBE_WRITE` set it also writes the 16x16 reference tables that
//! `tests/pattern_reference.rs` checks in every `cargo test`.

mod pattern_cases;

use std::path::{Path, PathBuf};
use std::process::Command;

use pattern_cases::{Case, Compare, Plane};

/// A 16-bit PPM as grey values (red channel) in [0, 1].
fn read_ppm16(path: &Path) -> (usize, usize, Vec<f64>) {
    let data = std::fs::read(path).expect("a rendered PPM");
    let mut fields = Vec::new();
    let mut i = 0;
    while fields.len() < 4 {
        while data[i].is_ascii_whitespace() {
            i += 1;
        }
        if data[i] == b'#' {
            while data[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        let start = i;
        while !data[i].is_ascii_whitespace() {
            i += 1;
        }
        fields.push(String::from_utf8_lossy(&data[start..i]).into_owned());
    }
    let (w, h): (usize, usize) = (fields[1].parse().unwrap(), fields[2].parse().unwrap());
    let px = &data[i + 1..];
    let grey = (0..w * h).map(|k| u16::from_be_bytes([px[6 * k], px[6 * k + 1]]) as f64 / 65535.0).collect();
    (w, h, grey)
}

fn render(case: &Case, w: usize, h: usize, out: &Path) -> Vec<f64> {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tools/pattern-probe/render.sh");
    let [x0, x1, y0, y1] = case.window;
    let plane = if case.plane == Plane::Xy { "xy" } else { "xz" };
    let status = Command::new(script)
        .arg(out)
        .args([w.to_string(), h.to_string(), plane.to_string()])
        .args([x0, x1, y0, y1, case.depth].map(|v| format!("{v}")))
        .arg(case.pigment())
        .arg(case.globals)
        .status()
        .expect("render.sh runs");
    assert!(status.success(), "POV-Ray failed on {}", case.name);
    let (rw, rh, grey) = read_ppm16(out);
    assert_eq!((rw, rh), (w, h));
    grey
}

fn moments(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    (mean, (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt())
}

fn ours(case: &Case, w: usize, h: usize) -> Vec<f64> {
    (0..h).flat_map(|r| (0..w).map(move |c| (r, c))).map(|(r, c)| case.ours(case.point(c, r, w, h))).collect()
}

fn write_table(case: &Case, grey: &[f64], n: usize) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/pattern");
    std::fs::create_dir_all(&dir).unwrap();
    let mut text = format!("# {} rendered by POV-Ray 3.7: {n}x{n} values x65535\n", case.pigment());
    for row in grey.chunks(n) {
        let line: Vec<String> = row.iter().map(|v| format!("{}", (v * 65535.0).round() as u32)).collect();
        text.push_str(&line.join(" "));
        text.push('\n');
    }
    std::fs::write(dir.join(format!("{}.txt", case.name)), text).unwrap();
}

#[test]
#[ignore = "needs POV-Ray"]
fn probe_patterns_against_povray() {
    let tmp = std::env::temp_dir().join(format!("pattern-probe-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let write = std::env::var_os("PATTERN_PROBE_WRITE").is_some();
    let only = std::env::var("PATTERN_PROBE_ONLY").ok();
    let wanted = |c: &Case| only.as_deref().is_none_or(|o| o.split(',').any(|n| n == c.name));
    println!(
        "{:<18} {:>8} {:>10} {:>10}   (exact: share of pixels off by more than 2/65535)",
        "case", "pixels", "max diff", "share off"
    );
    for case in pattern_cases::exact_cases().iter().filter(|c| wanted(c)) {
        let out: PathBuf = tmp.join(format!("{}.ppm", case.name));
        let n = 128;
        let pov = render(case, n, n, &out);
        let mine = ours(case, n, n);
        let diffs: Vec<f64> = pov.iter().zip(&mine).map(|(a, b)| (a - b).abs()).collect();
        let max = diffs.iter().cloned().fold(0.0, f64::max);
        let off = diffs.iter().filter(|d| **d > 2.0 / 65535.0).count() as f64 / diffs.len() as f64;
        println!("{:<18} {:>8} {:>10.6} {:>9.3}%", case.name, n * n, max, 100.0 * off);
        if write {
            write_table(case, &render(case, 16, 16, &out), 16);
        }
    }
    println!("\n{:<18} {:>9} {:>9} {:>9} {:>9}", "case", "POV mean", "our mean", "POV sd", "our sd");
    for case in pattern_cases::stats_cases().iter().filter(|c| case_is(c, Compare::Stats) && wanted(c)) {
        let out = tmp.join(format!("{}.ppm", case.name));
        let n = 300;
        let (pm, ps) = moments(&render(case, n, n, &out));
        let (om, os) = moments(&ours(case, n, n));
        println!("{:<18} {:>9.4} {:>9.4} {:>9.4} {:>9.4}", case.name, pm, om, ps, os);
    }
    std::fs::remove_dir_all(&tmp).ok();
}

fn case_is(c: &Case, compare: Compare) -> bool {
    c.compare == compare
}
