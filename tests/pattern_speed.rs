//! Throughput of the noise and a few patterns, on one thread. Ignored by default (timing is
//! not a test); run with
//! `cargo test --release --test pattern_speed -- --ignored --nocapture`.

use std::hint::black_box;
use std::time::Instant;

use glam::DVec3;
use rayscene::pattern::noise::{NoiseGenerator, dnoise, noise};
use rayscene::pattern::patterns::Pattern;
use rayscene::pattern::spec::PatternSpec;
use rayscene::pattern::turbulence::Turbulence;

/// Nanoseconds this thread has run on a CPU (Linux), so that a busy machine does not skew the
/// rate; wall time elsewhere.
fn cpu_ns() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    text.split_whitespace().next()?.parse().ok()
}

fn rate(name: &str, n: usize, f: impl Fn(DVec3) -> f64) {
    let points: Vec<DVec3> =
        (0..4096).map(|i| DVec3::new(i as f64 * 0.0137, (i % 977) as f64 * 0.031, (i % 131) as f64 * 0.077)).collect();
    let start = Instant::now();
    let cpu_start = cpu_ns();
    let mut acc = 0.0;
    for chunk in 0..n / points.len() {
        let offset = DVec3::splat(chunk as f64 * 0.173);
        for p in &points {
            acc += f(black_box(*p + offset));
        }
    }
    black_box(acc);
    let secs = match (cpu_start, cpu_ns()) {
        (Some(a), Some(b)) => (b - a) as f64 * 1e-9,
        _ => start.elapsed().as_secs_f64(),
    };
    println!("{name:<28} {:>8.1} M/s", n as f64 / secs / 1e6);
}

#[test]
#[ignore = "a timing report, not a test"]
fn pattern_throughput() {
    let n = 5_000_000;
    rate("baseline (p.x + p.y)", n, |p| p.x + p.y);
    rate("noise (generator 2)", n, |p| noise(p, NoiseGenerator::RangeCorrected));
    rate("noise (generator 3)", n, |p| noise(p, NoiseGenerator::Perlin));
    rate("dnoise (3 components)", n, |p| dnoise(p).element_sum());
    let t = Turbulence::with_amount(DVec3::ONE);
    rate("turbulence, 6 octaves", n / 10, |p| t.scalar(p, NoiseGenerator::RangeCorrected));
    rate("dturbulence, 6 octaves", n / 10, |p| t.vector(p).element_sum());
    let mut marble = PatternSpec::new(Pattern::Marble);
    marble.turbulence = Some(t);
    rate("marble turbulence 1", n / 10, |p| marble.evaluate(p));
    rate("granite", n / 10, |p| PatternSpec::new(Pattern::Granite).evaluate(p));
    rate("gradient x", n, |p| PatternSpec::new(Pattern::Gradient(DVec3::X)).evaluate(p));
}
