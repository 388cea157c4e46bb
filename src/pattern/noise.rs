//! Solid noise: `noise_generator 1 | 2 | 3`, and the vector noise behind turbulence and bumps.
//!
//! ```pov
//! pigment { bozo noise_generator 2 }   // 1: original, 2: range corrected (default), 3: Perlin
//! ```
//!
//! All three generators rest on one gradient noise of our own, Perlin's improved noise (2002:
//! quintic fade, twelve cube-edge gradients), over a permutation table built at compile time from
//! a seeded hash. POV-Ray's noise tables are its own code; ours differ, so noise patterns match
//! POV-Ray in their statistics, not pixel by pixel. The constants below were measured with
//! POV-Ray 3.7 (see `tools/pattern-probe/README.md`):
//!
//! * POV-Ray's raw noise `R` (the x component of `DNoise`) has, over a volume, mean -0.017 and
//!   standard deviation 0.254, and spans about -1.05..1.0. [`raw_noise`] is scaled to the same
//!   moments, and stretched in space so that its autocorrelation matches.
//! * Generator 1 is `clamp(R + 0.5, 0, 1)`: about 2.6 % of points clip to 0 and 1.8 % to 1, the
//!   plateaus the manual mentions.
//! * Generator 2 is `clamp(0.4899 R + 0.5156, 0, 1)`: in POV-Ray it is exactly an affine image
//!   of `R` (correlation 0.9999999), which never clips in practice.
//! * Generator 3 (POV-Ray's Perlin noise) has mean 0.494 and standard deviation 0.143 over a
//!   volume, and the autocorrelation of improved noise at unit scale.
//!
//! Everything here is a pure function of the point: no state, no allocation.

use glam::DVec3;

/// Which of POV-Ray's three noise generators a pattern uses (`noise_generator N`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NoiseGenerator {
    /// `noise_generator 1`: POV-Ray 3.1's noise, which clips to plateaus at 0 and 1.
    Original,
    /// `noise_generator 2`, the default: the original noise rescaled so that it does not clip.
    #[default]
    RangeCorrected,
    /// `noise_generator 3`: Perlin's improved noise.
    Perlin,
}

impl NoiseGenerator {
    /// The generator for POV-Ray's number; values outside 1..=3 are clamped into that range.
    pub fn from_number(n: i64) -> Self {
        match n {
            i64::MIN..=1 => Self::Original,
            2 => Self::RangeCorrected,
            _ => Self::Perlin,
        }
    }
}

/// Scale from improved noise (standard deviation 0.2706 over a volume) to POV-Ray's raw noise
/// spread (0.254 over a volume).
const RAW_SCALE: f64 = 0.9386;
/// POV-Ray's raw noise is centred slightly below zero.
const RAW_MEAN: f64 = -0.017;
/// POV-Ray's original noise is smoother than improved noise: its autocorrelation at a lag `d`
/// matches ours at `0.89 d`.
const RAW_FREQUENCY: f64 = 0.89;
/// Generator 2's affine map of the raw noise, fitted to POV-Ray's output.
const GEN2_SCALE: f64 = 0.4899;
const GEN2_OFFSET: f64 = 0.5156;
/// Generator 3's affine map of improved noise, fitted to POV-Ray's mean and spread.
const GEN3_SCALE: f64 = 0.5296;
const GEN3_OFFSET: f64 = 0.494;

/// Whole-cell offsets of the y and z components of [`dnoise`] from its x component: far-apart
/// lattice cells have unrelated gradients, so the components are uncorrelated, and sharing the
/// position within the cell lets one call compute all three.
const LANE_Y: [i64; 3] = [31, -43, 12];
const LANE_Z: [i64; 3] = [-28, 20, -55];
/// Whole cells, so that generator 3 keeps Perlin's lattice where POV-Ray has it: its spread is
/// lowest on the integer planes (0.138 at z = 0 against 0.151 at z = 0.37).
const OFFSET_PERLIN: DVec3 = DVec3::new(73.0, 41.0, -67.0);
/// Half a cell, so that our lattice planes fall between POV-Ray's: its original noise spreads
/// most on the integer planes (0.133 at z = 0 against 0.117 at z = 0.37), where improved noise
/// spreads least.
const OFFSET_RAW: DVec3 = DVec3::splat(0.5);

/// POV-Ray's `Noise()`: scalar solid noise in [0, 1], centred near 0.5.
#[inline]
pub fn noise(p: DVec3, generator: NoiseGenerator) -> f64 {
    let v = match generator {
        NoiseGenerator::Original => raw_noise(p) + 0.5,
        NoiseGenerator::RangeCorrected => GEN2_SCALE * raw_noise(p) + GEN2_OFFSET,
        NoiseGenerator::Perlin => GEN3_SCALE * improved_noise(p + OFFSET_PERLIN) + GEN3_OFFSET,
    };
    v.clamp(0.0, 1.0)
}

/// The unclamped noise that generators 1 and 2 rescale, with POV-Ray's moments (mean -0.017,
/// standard deviation 0.254 over a volume, range about -1..1).
#[inline]
pub fn raw_noise(p: DVec3) -> f64 {
    RAW_SCALE * improved_noise(p * RAW_FREQUENCY + OFFSET_RAW) + RAW_MEAN
}

/// POV-Ray's `DNoise()`: a vector noise whose components each have the distribution of
/// [`raw_noise`] (roughly -1..1) and are mutually uncorrelated. Its x component is
/// [`raw_noise`] itself, as in POV-Ray. It does not depend on the noise generator.
#[inline]
pub fn dnoise(p: DVec3) -> DVec3 {
    let cell = LatticeCell::containing(p * RAW_FREQUENCY + OFFSET_RAW);
    let lanes = DVec3::new(cell.blend([0, 0, 0]), cell.blend(LANE_Y), cell.blend(LANE_Z));
    RAW_SCALE * lanes + DVec3::splat(RAW_MEAN)
}

/// Perlin's improved noise (2002) over our own permutation; range about -1..1, zero at every
/// lattice point.
#[inline]
pub fn improved_noise(p: DVec3) -> f64 {
    LatticeCell::containing(p).blend([0, 0, 0])
}

/// A point's place in the noise lattice: its cell and its position inside it, with the fade
/// weights that every lattice shares.
struct LatticeCell {
    cell: [i64; 3],
    offset: DVec3,
    fade: DVec3,
}

impl LatticeCell {
    #[inline]
    fn containing(p: DVec3) -> Self {
        let corner = DVec3::new(fast_floor(p.x), fast_floor(p.y), fast_floor(p.z));
        let offset = p - corner;
        // The saturating cast keeps huge and NaN inputs finite; `blend` wraps the cell.
        let cell = [corner.x as i64, corner.y as i64, corner.z as i64];
        LatticeCell { cell, offset, fade: DVec3::new(fade(offset.x), fade(offset.y), fade(offset.z)) }
    }

    /// Improved noise at this position in the cell `shift` cells away: the gradients of its
    /// eight corners, blended by the fade weights.
    #[inline]
    fn blend(&self, shift: [i64; 3]) -> f64 {
        // The lattice repeats every 256 cells; two's complement makes `& 255` a Euclidean
        // remainder for negative cells.
        let wrap = |axis: usize| (self.cell[axis].wrapping_add(shift[axis]) & 255) as usize;
        let (xi, yi, zi) = (wrap(0), wrap(1), wrap(2));
        let a = PERM[xi] as usize + yi;
        let b = PERM[xi + 1] as usize + yi;
        let (aa, ab) = (PERM[a] as usize + zi, PERM[a + 1] as usize + zi);
        let (ba, bb) = (PERM[b] as usize + zi, PERM[b + 1] as usize + zi);

        let DVec3 { x, y, z } = self.offset;
        let DVec3 { x: u, y: v, z: w } = self.fade;
        let x0 = lerp(u, grad(PERM[aa], x, y, z), grad(PERM[ba], x - 1.0, y, z));
        let x1 = lerp(u, grad(PERM[ab], x, y - 1.0, z), grad(PERM[bb], x - 1.0, y - 1.0, z));
        let x2 = lerp(u, grad(PERM[aa + 1], x, y, z - 1.0), grad(PERM[ba + 1], x - 1.0, y, z - 1.0));
        let x3 = lerp(u, grad(PERM[ab + 1], x, y - 1.0, z - 1.0), grad(PERM[bb + 1], x - 1.0, y - 1.0, z - 1.0));
        lerp(w, lerp(v, x0, x1), lerp(v, x2, x3))
    }
}

/// `x.floor()` without the library call that baseline x86-64 makes of it.
#[inline]
fn fast_floor(x: f64) -> f64 {
    if x.abs() < 1e15 {
        let t = x as i64 as f64;
        if t > x { t - 1.0 } else { t }
    } else {
        x.floor()
    }
}

#[inline]
fn fade(t: f64) -> f64 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}

#[inline]
fn lerp(t: f64, a: f64, b: f64) -> f64 {
    a + t * (b - a)
}

/// Dot product of the offset with one of the twelve cube-edge gradients (four repeated), as
/// a table lookup: Perlin's bit tests as branches mispredict on every call.
#[inline]
fn grad(hash: u8, x: f64, y: f64, z: f64) -> f64 {
    let [gx, gy, gz] = GRADIENTS[(hash & 15) as usize];
    gx * x + gy * y + gz * z
}

/// Perlin's sixteen gradients, indexed by the low four bits of the hash.
const GRADIENTS: [[f64; 3]; 16] = [
    [1.0, 1.0, 0.0],
    [-1.0, 1.0, 0.0],
    [1.0, -1.0, 0.0],
    [-1.0, -1.0, 0.0],
    [1.0, 0.0, 1.0],
    [-1.0, 0.0, 1.0],
    [1.0, 0.0, -1.0],
    [-1.0, 0.0, -1.0],
    [0.0, 1.0, 1.0],
    [0.0, -1.0, 1.0],
    [0.0, 1.0, -1.0],
    [0.0, -1.0, -1.0],
    [1.0, 1.0, 0.0],
    [0.0, -1.0, 1.0],
    [-1.0, 1.0, 0.0],
    [0.0, -1.0, -1.0],
];

/// The permutation of 0..256, repeated so that `PERM[i + 1]` and `PERM[PERM[i] + j + 1]` never
/// need a wrap.
static PERM: [u8; 514] = build_permutation(0x005e_ed0f_7a5c_e11e);

/// A Fisher-Yates shuffle of 0..256 driven by splitmix64.
const fn build_permutation(seed: u64) -> [u8; 514] {
    let mut base = [0u8; 256];
    let mut i = 0;
    while i < 256 {
        base[i] = i as u8;
        i += 1;
    }
    let mut state = seed;
    let mut n = 255;
    while n > 0 {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let r = splitmix(state);
        let j = (r % (n as u64 + 1)) as usize;
        let t = base[n];
        base[n] = base[j];
        base[j] = t;
        n -= 1;
    }
    let mut out = [0u8; 514];
    let mut k = 0;
    while k < 514 {
        out[k] = base[k & 255];
        k += 1;
    }
    out
}

/// splitmix64's output mix: a good 64-bit hash of a counter.
pub(crate) const fn splitmix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Mean and standard deviation of `f` over a fixed grid of non-lattice points.
    fn moments(f: impl Fn(DVec3) -> f64) -> (f64, f64) {
        let mut sum = 0.0;
        let mut sq = 0.0;
        let mut n = 0.0;
        for i in 0..40 {
            for j in 0..40 {
                for k in 0..10 {
                    let p = DVec3::new(i as f64 * 0.737 + 0.13, j as f64 * 0.611 + 0.29, k as f64 * 1.93 + 0.41);
                    let v = f(p);
                    sum += v;
                    sq += v * v;
                    n += 1.0;
                }
            }
        }
        let mean = sum / n;
        (mean, (sq / n - mean * mean).sqrt())
    }

    #[test]
    fn improved_noise_vanishes_on_the_lattice_and_is_deterministic() {
        for p in [DVec3::ZERO, DVec3::new(3.0, -7.0, 12.0), DVec3::new(-256.0, 512.0, 1e6)] {
            assert_eq!(improved_noise(p), 0.0);
        }
        let p = DVec3::new(1.3, 2.7, -0.4);
        assert_eq!(improved_noise(p), improved_noise(p));
        assert_ne!(improved_noise(p), improved_noise(p + DVec3::X * 0.5));
    }

    #[test]
    fn the_generators_have_povray_moments() {
        // POV-Ray 3.7 over a volume: raw -0.017 / 0.254, gen1 0.484 / 0.247, gen2 0.507 / 0.124,
        // gen3 0.494 / 0.143.
        let (m, s) = moments(raw_noise);
        assert!((m + 0.017).abs() < 0.015 && (s - 0.254).abs() < 0.015, "raw {m} {s}");
        let (m, s) = moments(|p| noise(p, NoiseGenerator::Original));
        assert!((m - 0.484).abs() < 0.015 && (s - 0.247).abs() < 0.015, "gen1 {m} {s}");
        let (m, s) = moments(|p| noise(p, NoiseGenerator::RangeCorrected));
        assert!((m - 0.507).abs() < 0.01 && (s - 0.124).abs() < 0.008, "gen2 {m} {s}");
        let (m, s) = moments(|p| noise(p, NoiseGenerator::Perlin));
        assert!((m - 0.494).abs() < 0.01 && (s - 0.143).abs() < 0.008, "gen3 {m} {s}");
    }

    #[test]
    fn dnoise_components_share_raw_moments_and_are_uncorrelated() {
        let p = DVec3::new(1.3, 2.7, -0.4);
        assert_eq!(dnoise(p).x, raw_noise(p));
        for axis in 0..3 {
            let (m, s) = moments(|p| dnoise(p)[axis]);
            assert!((m + 0.017).abs() < 0.015 && (s - 0.254).abs() < 0.015, "axis {axis}: {m} {s}");
        }
        for (a, b) in [(0, 1), (0, 2), (1, 2)] {
            let (ma, sa) = moments(|p| dnoise(p)[a]);
            let (mb, sb) = moments(|p| dnoise(p)[b]);
            let (mab, _) = moments(|p| dnoise(p)[a] * dnoise(p)[b]);
            let correlation = (mab - ma * mb) / (sa * sb);
            assert!(correlation.abs() < 0.05, "axes {a} {b}: {correlation}");
        }
    }

    #[test]
    fn noise_stays_in_range_for_extreme_points() {
        for p in [DVec3::splat(1e300), DVec3::splat(-1e300), DVec3::splat(f64::NAN), DVec3::splat(f64::INFINITY)] {
            for g in [NoiseGenerator::Original, NoiseGenerator::RangeCorrected, NoiseGenerator::Perlin] {
                let v = noise(p, g);
                assert!(v.is_nan() || (0.0..=1.0).contains(&v));
            }
        }
    }

    #[test]
    fn the_gradient_table_is_perlins_bit_rule() {
        for h in 0..16u8 {
            let (x, y, z) = (0.3, -0.7, 0.11);
            let u = if h < 8 { x } else { y };
            let v = if h < 4 {
                y
            } else if h == 12 || h == 14 {
                x
            } else {
                z
            };
            let expected = (if h & 1 == 0 { u } else { -u }) + (if h & 2 == 0 { v } else { -v });
            assert!((grad(h, x, y, z) - expected).abs() < 1e-15, "{h}");
        }
    }

    #[test]
    fn fast_floor_is_floor() {
        for x in [0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 2.999, -2.999, 1e14 + 0.5, -1e14 - 0.5, 1e300, -1e300] {
            assert_eq!(fast_floor(x), x.floor(), "{x}");
        }
        assert!(fast_floor(f64::NAN).is_nan());
    }

    #[test]
    fn dnoise_x_is_the_raw_noise() {
        let p = DVec3::new(0.3, 9.1, -4.2);
        assert_eq!(dnoise(p).x, raw_noise(p));
    }
}
