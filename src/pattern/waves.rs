//! `ripples` and `waves`: sums of sine rings about `number_of_waves` sources.
//!
//! ```pov
//! global_settings { number_of_waves 10 }
//! pigment { ripples frequency 2 phase 0.1 }
//! normal { waves 0.4 }
//! ```
//!
//! The sources and the per-source frequencies of `waves` are POV-Ray 3.7's, measured: a
//! render of the pattern with `number_of_waves k` against one with `k - 1` isolates source
//! `k - 1`'s ring, and its centre and frequency were fitted to 16-bit renders of two planes to
//! within their rounding. Each source is a unit vector; the pattern's frequency and phase
//! act both inside the rings and again in the generic pipeline. POV-Ray has as many
//! sources as `number_of_waves` asks for; the first 32 are measured, and beyond them the
//! sources continue from [`dnoise`] at the integer points of the x axis, which is how
//! POV-Ray makes its own, though from its own noise.

use std::f64::consts::TAU;

use glam::DVec3;

use super::noise::{dnoise, splitmix};
use super::patterns::PatternEnv;

/// POV-Ray's first wave sources, measured (unit vectors to within 1e-7).
const SOURCES: [[f64; 3]; 32] = [
    [-0.60437822, 0.49204841, -0.62659024],
    [-0.55257311, -0.24607530, -0.79631018],
    [-0.44455106, 0.62332891, 0.64330042],
    [0.49658601, 0.66894815, 0.55309195],
    [-0.06437182, -0.80595163, -0.58847110],
    [0.24619025, -0.91455672, -0.32089931],
    [-0.66608912, -0.59187857, -0.45387779],
    [-0.52048900, -0.38602710, -0.76162607],
    [0.13794951, -0.70464204, -0.69602409],
    [0.56489692, 0.72204045, -0.39943593],
    [-0.03400917, 0.27587410, 0.96059193],
    [0.49679918, 0.48574961, 0.71919253],
    [-0.81277454, -0.55707603, -0.17048119],
    [-0.65245144, 0.44902557, 0.61047781],
    [0.43692076, 0.10939476, -0.89282307],
    [-0.85535646, -0.15198471, -0.49524334],
    [-0.75451042, 0.58449420, 0.29846366],
    [0.64601827, 0.66671686, -0.37168404],
    [-0.18796305, -0.78380795, -0.59187414],
    [-0.23766205, -0.59343719, -0.76899223],
    [-0.75451063, 0.58449436, 0.29846281],
    [0.80090057, 0.45842083, -0.38523840],
    [-0.18796279, -0.78380808, -0.59187404],
    [-0.06995087, -0.97360099, 0.21727398],
    [0.13795024, -0.70464232, -0.69602366],
    [-0.59968633, 0.62184366, -0.50367328],
    [0.37917766, -0.72075016, -0.58029606],
    [0.74341910, 0.26517420, 0.61401196],
    [-0.46063671, 0.68971356, 0.55866718],
    [0.81135898, -0.54096028, -0.22149174],
    [0.06369873, -0.02015465, -0.99776563],
    [0.91459010, -0.32154441, -0.24522265],
];

/// POV-Ray's relative frequencies of the first sources of `waves`, measured.
const FREQUENCIES: [f64; 32] = [
    0.919115899,
    0.960041196,
    0.433169628,
    0.709301081,
    0.689189375,
    0.991444686,
    0.782972868,
    0.400667431,
    0.229672183,
    0.168513174,
    0.309295007,
    0.792006307,
    0.940631521,
    0.345489984,
    0.965046264,
    0.704723490,
    0.833175692,
    0.655039305,
    0.345581607,
    0.835312340,
    0.428744524,
    0.305632674,
    0.053977141,
    0.850632420,
    0.457248808,
    0.560431978,
    0.911547111,
    0.398775126,
    0.572700603,
    0.991506085,
    0.483281250,
    0.380189678,
];

/// `waves` scales each ring by 0.4 over its relative frequency (measured).
const WAVES_AMPLITUDE: f64 = 0.4;

/// The source of wave `i`: a unit vector.
pub fn source(i: u32) -> DVec3 {
    if let Some(s) = SOURCES.get(i as usize) {
        return DVec3::from_array(*s);
    }
    let d = dnoise(DVec3::new(i as f64, 0.0, 0.0));
    let d = d.normalize_or_zero();
    if d == DVec3::ZERO { DVec3::X } else { d }
}

/// The relative frequency of wave `i` in `waves`: POV-Ray's for the first 32, then our own
/// in [0.05, 1), the range POV-Ray's fall in.
pub fn wave_frequency(i: u32) -> f64 {
    FREQUENCIES
        .get(i as usize)
        .copied()
        .unwrap_or_else(|| 0.05 + 0.95 * (splitmix(0x3a7e_5eed ^ i as u64) >> 11) as f64 / (1u64 << 53) as f64)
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
    (0.5 * (1.0 + WAVES_AMPLITUDE * sum / n as f64)).clamp(0.0, 1.0)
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
        for i in 0..40 {
            assert!((source(i).length() - 1.0).abs() < 1e-7, "source {i}");
            assert!((0.05..1.0).contains(&wave_frequency(i)), "frequency {i}");
        }
        let env = PatternEnv::default();
        assert!((ripples(DVec3::ZERO, &env) - 0.5).abs() < 1e-9);
        let v = waves(DVec3::new(0.3, 0.2, 0.1), &PatternEnv { number_of_waves: 0, ..env });
        assert!((0.0..=1.0).contains(&v));
    }

    /// Values read from POV-Ray 3.7's 16-bit renders of the two patterns on the plane
    /// z = 0 with the default ten waves (to within their rounding, 1.5e-5).
    #[test]
    fn ripples_and_waves_match_povray_renders() {
        let env = PatternEnv::default();
        let samples = [
            ((-1.33, 1.65), 0.630488, 0.454795),
            ((0.01, -0.01), 0.501061, 0.640848),
            ((-0.77, -1.01), 0.560983, 0.640131),
            ((1.61, 1.15), 0.517708, 0.597375),
        ];
        for ((x, y), ripple, wave) in samples {
            let p = DVec3::new(x, y, 0.0);
            assert!((ripples(p, &env) - ripple).abs() < 3e-5, "ripples at {p}: {}", ripples(p, &env));
            assert!((waves(p, &env) - wave).abs() < 3e-5, "waves at {p}: {}", waves(p, &env));
        }
    }
}
