//! Anti-aliasing sample positions and POV-Ray's adaptive test.
//!
//! Samples form an n x n grid of strata inside the pixel, each jittered within its
//! stratum by a hash of the pixel and the sample index: the same scene gives the same
//! image on every run and with any number of threads.

use glam::DVec3;

/// How a pixel is sampled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Antialias {
    /// Samples per side of a supersampled pixel.
    pub grid: u32,
    /// `Some(t)`: POV-Ray's adaptive method 1, supersampling only pixels that differ
    /// from a neighbour by at least `t`; `None`: every pixel gets `grid` x `grid` samples.
    pub threshold: Option<f64>,
}

/// POV-Ray compares neighbours after encoding with this gamma (`Antialias_Gamma`).
const AA_GAMMA: f64 = 2.5;

/// The offset of sample `i` of an n x n grid from the pixel's corner, in pixels.
pub fn sample_offset(x: u32, y: u32, i: u32, grid: u32) -> (f64, f64) {
    let step = 1.0 / f64::from(grid);
    let (sx, sy) = (i % grid, i / grid);
    let h = hash(x, y, i);
    // Two independent values in [0, 1) from the hash's halves.
    let jx = f64::from((h & 0xffff_ffff) as u32) / 4_294_967_296.0;
    let jy = f64::from((h >> 32) as u32) / 4_294_967_296.0;
    ((f64::from(sx) + jx) * step, (f64::from(sy) + jy) * step)
}

/// A well-mixed 64-bit hash of a sample's coordinates (splitmix64's finaliser).
fn hash(x: u32, y: u32, i: u32) -> u64 {
    let mut z = (u64::from(x) << 40) ^ (u64::from(y) << 20) ^ u64::from(i) ^ 0x9e37_79b9_7f4a_7c15;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// POV-Ray's adaptive test: the summed channel difference of two colours after
/// clipping and encoding with the anti-aliasing gamma.
pub fn differs(a: DVec3, b: DVec3, threshold: f64) -> bool {
    let encode = |c: DVec3| c.clamp(DVec3::ZERO, DVec3::ONE).powf(1.0 / AA_GAMMA);
    let d = (encode(a) - encode(b)).abs();
    d.x + d.y + d.z >= threshold
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_stay_in_their_strata() {
        for i in 0..9 {
            let (dx, dy) = sample_offset(17, 5, i, 3);
            let (sx, sy) = (f64::from(i % 3), f64::from(i / 3));
            assert!((sx / 3.0..(sx + 1.0) / 3.0).contains(&dx), "{dx}");
            assert!((sy / 3.0..(sy + 1.0) / 3.0).contains(&dy), "{dy}");
        }
        // Deterministic, and different between pixels.
        assert_eq!(sample_offset(1, 2, 3, 4), sample_offset(1, 2, 3, 4));
        assert_ne!(sample_offset(1, 2, 3, 4), sample_offset(2, 1, 3, 4));
    }

    #[test]
    fn adaptive_test_uses_encoded_differences() {
        assert!(!differs(DVec3::splat(0.5), DVec3::splat(0.5), 0.01));
        assert!(differs(DVec3::ZERO, DVec3::new(0.1, 0.0, 0.0), 0.3));
        // 0.9 and 1.0 are close once encoded.
        assert!(!differs(DVec3::splat(0.9), DVec3::splat(1.0), 0.3));
    }
}

/// A point of the unit disc for lens sample `i` of pixel (x, y), by the concentric
/// mapping of two hashed values (so that strata of the square stay strata of the disc).
pub fn disc_sample(x: u32, y: u32, i: u32) -> (f64, f64) {
    let h = hash(x ^ 0x5bd1_e995, y.rotate_left(7), i.wrapping_add(0x68e3_1da4));
    let a = 2.0 * (f64::from((h & 0xffff_ffff) as u32) / 4_294_967_296.0) - 1.0;
    let b = 2.0 * (f64::from((h >> 32) as u32) / 4_294_967_296.0) - 1.0;
    if a == 0.0 && b == 0.0 {
        return (0.0, 0.0);
    }
    let (r, phi) = if a.abs() > b.abs() {
        (a, std::f64::consts::FRAC_PI_4 * (b / a))
    } else {
        (b, std::f64::consts::FRAC_PI_2 - std::f64::consts::FRAC_PI_4 * (a / b))
    };
    (r * phi.cos(), r * phi.sin())
}

/// The standard normal quantile (inverse CDF) by Acklam's rational approximation, good
/// to about 1e-9: for turning a confidence into a number of standard errors.
pub fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -39.696_830_286_653_76,
        220.946_098_424_520_5,
        -275.928_510_446_968_7,
        138.357_751_867_269,
        -30.664_798_066_147_16,
        2.506_628_277_459_239,
    ];
    const B: [f64; 5] = [
        -54.476_098_798_224_06,
        161.585_836_858_040_9,
        -155.698_979_859_886_6,
        66.801_311_887_719_72,
        -13.280_681_552_885_72,
    ];
    const C: [f64; 6] = [
        -0.007_784_894_002_430_293,
        -0.322_396_458_041_136_5,
        -2.400_758_277_161_838,
        -2.549_732_539_343_734,
        4.374_664_141_464_968,
        2.938_163_982_698_783,
    ];
    const D: [f64; 4] =
        [0.007_784_695_709_041_462, 0.322_467_129_070_039_8, 2.445_134_137_142_996, 3.754_408_661_907_416];
    let p = p.clamp(1e-12, 1.0 - 1e-12);
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    if p < 0.02425 {
        tail((-2.0 * p.ln()).sqrt())
    } else if p > 1.0 - 0.02425 {
        -tail((-2.0 * (1.0 - p).ln()).sqrt())
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    }
}

#[cfg(test)]
mod lens_tests {
    use super::*;

    #[test]
    fn lens_samples_fill_the_disc_and_quantiles_are_right() {
        for i in 0..200 {
            let (a, b) = disc_sample(3, 4, i);
            assert!(a * a + b * b <= 1.0 + 1e-12);
        }
        assert_eq!(disc_sample(1, 2, 3), disc_sample(1, 2, 3));
        assert!((normal_quantile(0.95) - 1.644_853_6).abs() < 1e-6);
        assert!((normal_quantile(0.5)).abs() < 1e-9);
        assert!((normal_quantile(0.025) + 1.959_964).abs() < 1e-5);
    }
}
