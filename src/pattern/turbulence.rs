//! Turbulence: POV-Ray's `Turbulence` (scalar) and `DTurbulence` (vector) sums of noise octaves.
//!
//! ```pov
//! pigment { marble turbulence <0.8, 0.2, 0> octaves 6 omega 0.5 lambda 2 }
//! warp { turbulence 0.5 octaves 3 }
//! ```
//!
//! Octave `i` (from 0) samples the noise at `lambda^i p` and weighs it by `omega^i`; the first
//! octave has weight 1. Measured with POV-Ray 3.7, using its own noise read back from `bozo`
//! renders as the oracle (exact to 2e-4): with `lambda 1` two octaves give exactly 1.5 times
//! one octave; for generators 2 and 3 the scalar sum's first octave is `clamp(2 N - 0.5, 0, 1)`
//! and the later ones `2 N - 0.5` unclamped; generator 1 sums plain `N`.

use glam::DVec3;

use super::noise::{NoiseGenerator, dnoise, noise};

/// The most octaves a turbulence sums; more are treated as this many.
pub const MAX_OCTAVES: u32 = 32;

/// The parameters of a turbulence: `turbulence <amount> octaves N omega W lambda L`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turbulence {
    /// Displacement per axis; `turbulence 0.5` is `<0.5, 0.5, 0.5>`. Any finite values.
    pub amount: DVec3,
    /// Number of octaves; POV-Ray accepts 1..=9 (values are clamped to 1..=[`MAX_OCTAVES`] here).
    pub octaves: u32,
    /// Weight ratio between successive octaves (default 0.5). Any finite value.
    pub omega: f64,
    /// Frequency ratio between successive octaves (default 2.0). Any finite value.
    pub lambda: f64,
}

impl Default for Turbulence {
    fn default() -> Self {
        Turbulence { amount: DVec3::ZERO, octaves: 6, omega: 0.5, lambda: 2.0 }
    }
}

impl Turbulence {
    /// Default octaves, omega and lambda with the given amount.
    pub fn with_amount(amount: DVec3) -> Self {
        Turbulence { amount, ..Self::default() }
    }

    /// The octave count actually used: at least one, and a bound that keeps the cost finite.
    fn octave_count(&self) -> u32 {
        self.octaves.clamp(1, MAX_OCTAVES)
    }

    /// The weighted sum of `count` octaves, `sum_i omega^i f(lambda^i p)`.
    fn sum<T>(&self, p: DVec3, count: u32, zero: T, f: impl Fn(DVec3) -> T) -> T
    where
        T: std::ops::Add<Output = T> + std::ops::Mul<f64, Output = T>,
    {
        let (mut scale, mut weight, mut total) = (1.0, 1.0, zero);
        for _ in 0..count {
            total = total + f(p * scale) * weight;
            scale *= self.lambda;
            weight *= self.omega;
        }
        total
    }

    /// POV-Ray's scalar `Turbulence()`, used by marble, agate and the spirals; about -0.5..2
    /// with the default omega.
    pub fn scalar(&self, p: DVec3, generator: NoiseGenerator) -> f64 {
        let first = turbulence_octave(p, generator).clamp(0.0, 1.0);
        let rest = self.sum(p * self.lambda, self.octave_count() - 1, 0.0, |q| turbulence_octave(q, generator));
        first + self.omega * rest
    }

    /// POV-Ray's `DTurbulence()`: the vector octave sum of [`dnoise`], not yet scaled by
    /// `amount`. Each component is about -2..2 with the default omega.
    pub fn vector(&self, p: DVec3) -> DVec3 {
        self.sum(p, self.octave_count(), DVec3::ZERO, dnoise)
    }

    /// The turbulence warp: `p + amount * DTurbulence(p)`.
    pub fn displace(&self, p: DVec3) -> DVec3 {
        p + self.amount * self.vector(p)
    }
}

/// One octave of the scalar turbulence: generator 1 uses the noise as it is, the others stretch
/// it about 0.5 (the caller clips the first octave only).
#[inline]
fn turbulence_octave(p: DVec3, generator: NoiseGenerator) -> f64 {
    let n = noise(p, generator);
    match generator {
        NoiseGenerator::Original => n,
        _ => 2.0 * n - 0.5,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn turb(octaves: u32, omega: f64, lambda: f64) -> Turbulence {
        Turbulence { amount: DVec3::ONE, octaves, omega, lambda }
    }

    #[test]
    fn one_octave_is_the_noise_itself() {
        let p = DVec3::new(0.3, 1.7, -2.2);
        assert_eq!(turb(1, 0.5, 2.0).vector(p), dnoise(p));
        let n = noise(p, NoiseGenerator::RangeCorrected);
        assert_eq!(turb(1, 0.5, 2.0).scalar(p, NoiseGenerator::RangeCorrected), (2.0 * n - 0.5).clamp(0.0, 1.0));
        assert_eq!(turb(1, 0.5, 2.0).scalar(p, NoiseGenerator::Original), noise(p, NoiseGenerator::Original));
    }

    #[test]
    fn octaves_are_weighted_by_omega_and_scaled_by_lambda() {
        let p = DVec3::new(0.3, 1.7, -2.2);
        // With lambda 1 every octave samples the same point, as measured in POV-Ray: 1.5x.
        let ratio = turb(2, 0.5, 1.0).vector(p) / dnoise(p);
        assert!((ratio - DVec3::splat(1.5)).abs().max_element() < 1e-12);
        let two = turb(2, 0.5, 2.0).vector(p);
        assert!((two - (dnoise(p) + 0.5 * dnoise(2.0 * p))).abs().max_element() < 1e-12);
        // The scalar sum clips only its first octave.
        let g = NoiseGenerator::RangeCorrected;
        let octave = |q: DVec3| 2.0 * noise(q, g) - 0.5;
        let expected = octave(p).clamp(0.0, 1.0) + 0.5 * octave(2.0 * p) + 0.25 * octave(4.0 * p);
        assert!((turb(3, 0.5, 2.0).scalar(p, g) - expected).abs() < 1e-12);
    }

    #[test]
    fn displacement_scales_per_axis_and_zero_octaves_count_as_one() {
        let p = DVec3::new(0.3, 1.7, -2.2);
        let t = Turbulence { amount: DVec3::new(1.0, 0.0, 2.0), octaves: 0, ..Default::default() };
        let d = t.displace(p) - p;
        assert_eq!(d.y, 0.0);
        assert!((d.z - 2.0 * dnoise(p).z).abs() < 1e-12);
    }
}
