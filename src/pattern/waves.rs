//! `ripples` and `waves`: sums of sine rings about `number_of_waves` sources.
//!
//! ```pov
//! global_settings { number_of_waves 10 }
//! pigment { ripples frequency 2 phase 0.1 }
//! normal { waves 0.4 }
//! ```
//!
//! Measured with POV-Ray 3.7 (`number_of_waves 1`): the sources lie on the unit sphere (the
//! value at the origin is exactly 0.5), and the pattern's frequency and phase act both inside
//! the rings and again in the generic pipeline. POV-Ray takes its sources from its own noise;
//! ours come from [`dnoise`] at the integer points of the x axis, so the rings differ but their
//! statistics do not. The per-source frequencies of `waves` are our own choice.

use std::f64::consts::TAU;

use glam::DVec3;

use super::noise::{dnoise, splitmix};
use super::patterns::PatternEnv;

/// The source of wave `i`: a unit vector.
pub fn source(i: u32) -> DVec3 {
    let d = dnoise(DVec3::new(i as f64, 0.0, 0.0));
    let d = d.normalize_or_zero();
    if d == DVec3::ZERO { DVec3::X } else { d }
}

/// The relative frequency of wave `i` in `waves`, in [0.5, 1.5).
pub fn wave_frequency(i: u32) -> f64 {
    0.5 + (splitmix(0x3a7e_5eed ^ i as u64) >> 11) as f64 / (1u64 << 53) as f64
}

/// The number of sources, at least one.
fn count(env: &PatternEnv) -> u32 {
    env.number_of_waves.max(1)
}

/// Distance from the source, with POV-Ray's guard against the source itself.
fn distance(p: DVec3, i: u32) -> (DVec3, f64) {
    let d = p - source(i);
    let len = d.length();
    (d, if len == 0.0 { 1.0 } else { len })
}

/// `ripples`: `0.5 (1 + mean_i sin(2 pi (|p - s_i| frequency + phase)))`.
pub fn ripples(p: DVec3, env: &PatternEnv) -> f64 {
    let n = count(env);
    let sum: f64 = (0..n).map(|i| (TAU * (distance(p, i).1 * env.frequency + env.phase)).sin()).sum();
    0.5 * (1.0 + sum / n as f64)
}

/// `waves`: like ripples with a frequency per source, each ring weighted by its wavelength.
pub fn waves(p: DVec3, env: &PatternEnv) -> f64 {
    let n = count(env);
    let sum: f64 = (0..n)
        .map(|i| {
            let f = wave_frequency(i);
            (TAU * (distance(p, i).1 * env.frequency * f + env.phase)).sin() / f
        })
        .sum();
    (0.5 * (1.0 + sum / n as f64)).clamp(0.0, 1.0)
}

/// The `ripples` normal perturbation: `amount` times the mean ring slope along `p - s_i`.
pub fn ripples_normal(p: DVec3, env: &PatternEnv, amount: f64) -> DVec3 {
    let n = count(env);
    (0..n)
        .map(|i| {
            let (d, len) = distance(p, i);
            let s = (TAU * (len * env.frequency + env.phase)).sin() * amount;
            d * (s / (len * n as f64))
        })
        .sum()
}

/// The `waves` normal perturbation.
pub fn waves_normal(p: DVec3, env: &PatternEnv, amount: f64) -> DVec3 {
    let n = count(env);
    (0..n)
        .map(|i| {
            let (d, len) = distance(p, i);
            let f = wave_frequency(i);
            let s = (TAU * (len * env.frequency * f + env.phase)).sin() * amount;
            d * (s / (len * n as f64 * f))
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sources_are_unit_vectors_and_the_origin_is_mid_grey() {
        for i in 0..10 {
            assert!((source(i).length() - 1.0).abs() < 1e-12);
        }
        let env = PatternEnv::default();
        assert!((ripples(DVec3::ZERO, &env) - 0.5).abs() < 1e-9);
        let v = waves(DVec3::new(0.3, 0.2, 0.1), &PatternEnv { number_of_waves: 0, ..env });
        assert!((0.0..=1.0).contains(&v));
    }
}
