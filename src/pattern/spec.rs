//! The full pattern pipeline: warps and transformations, turbulence, the pattern, frequency,
//! phase and wave.
//!
//! ```pov
//! pigment { wood turbulence 0.1 warp { repeat x*2 } scale 0.5 frequency 2 sine_wave noise_generator 3 }
//! ```
//!
//! Order, measured with POV-Ray 3.7: the warp-and-transform list is applied to the point from
//! the last written to the first (so `warp { repeat x } scale 2` repeats with period 2); a
//! classic `turbulence` comes after all of them, in pattern space (it equals a turbulence warp
//! written first); then the raw value; then, unless the frequency is 0, `fmod(v * frequency +
//! phase, 1.00001)` wrapped to be non-negative; then the wave.

use glam::{DMat3, DVec3};

use super::noise::NoiseGenerator;
use super::patterns::{ClassicTurbulence, Pattern, PatternContext, PatternEnv};
use super::turbulence::Turbulence;
use super::warp::Warp;
use super::wave::{Wave, frequency_phase};

/// A pattern with every modifier POV-Ray applies to it.
#[derive(Clone, Debug, PartialEq)]
pub struct PatternSpec {
    /// The pattern.
    pub pattern: Pattern,
    /// Warps and inverse transformations in the order written.
    pub warps: Vec<Warp>,
    /// `turbulence` written outside any warp, with its `octaves`, `omega` and `lambda`.
    pub turbulence: Option<Turbulence>,
    /// `frequency` (default 1; POV-Ray sets 0 for block patterns, which skips the step).
    pub frequency: f64,
    /// `phase` (default 0).
    pub phase: f64,
    /// The wave type; `None` means the pattern's default ([`Pattern::default_wave`]).
    pub wave: Option<Wave>,
    /// The pattern's own `noise_generator`; `None` takes the scene's
    /// (`global_settings { noise_generator }`, default 2).
    pub generator: Option<NoiseGenerator>,
    /// `global_settings { number_of_waves }` (default 10), for ripples and waves.
    pub number_of_waves: u32,
}

impl PatternSpec {
    /// A pattern with every modifier at POV-Ray's default (block patterns get frequency 0).
    pub fn new(pattern: Pattern) -> Self {
        let frequency = if pattern.block_count().is_some() { 0.0 } else { 1.0 };
        PatternSpec {
            pattern,
            warps: Vec::new(),
            turbulence: None,
            frequency,
            phase: 0.0,
            wave: None,
            generator: None,
            number_of_waves: 10,
        }
    }

    /// Takes the scene's `global_settings` for what the pattern does not set itself:
    /// they apply to every pattern of the scene, wherever they are written.
    pub fn take_scene_settings(&mut self, generator: NoiseGenerator, number_of_waves: u32) {
        self.generator.get_or_insert(generator);
        self.number_of_waves = number_of_waves;
    }

    /// The point the pattern formula sees: warps from last to first, then the classic
    /// turbulence unless the pattern folds it in without moving the point.
    pub fn pattern_point(&self, p: DVec3) -> DVec3 {
        let q = self.warps.iter().rev().fold(p, |q, w| w.apply(q));
        match self.turbulence {
            Some(t) if self.pattern.classic_turbulence() != ClassicTurbulence::BuiltIn => t.displace(q),
            _ => q,
        }
    }

    fn env(&self, context: Option<PatternContext>) -> PatternEnv {
        PatternEnv {
            generator: self.generator.unwrap_or_default(),
            classic_turbulence: self.turbulence,
            frequency: self.frequency,
            phase: self.phase,
            number_of_waves: self.number_of_waves,
            context,
        }
    }

    /// The pattern's raw value at `p` (before frequency, phase and wave).
    pub fn raw(&self, p: DVec3, context: Option<PatternContext>) -> f64 {
        self.pattern.value_in(self.pattern_point(p), &self.env(context))
    }

    /// The value a map looks up, in [0, 1.00001) for continuous patterns with a non-zero
    /// frequency (some waves and raw fractal or crackle values can leave [0, 1]; maps clamp).
    pub fn evaluate(&self, p: DVec3) -> f64 {
        self.evaluate_with(p, None)
    }

    /// [`PatternSpec::evaluate`] with the surface information `aoi` needs.
    pub fn evaluate_with(&self, p: DVec3, context: Option<PatternContext>) -> f64 {
        let v = self.raw(p, context);
        self.shape(v)
    }

    /// Frequency, phase and wave applied to a raw value.
    pub fn shape(&self, v: f64) -> f64 {
        let v = if self.frequency != 0.0 { frequency_phase(v, self.frequency, self.phase) } else { v };
        self.wave.unwrap_or_else(|| self.pattern.default_wave()).apply(v)
    }

    /// The linear part of the map from the evaluation space into pattern space: the product of
    /// the transformations in the warp list (warps themselves are not linear and are left out).
    pub fn pattern_from_world_linear(&self) -> DMat3 {
        self.warps.iter().rev().fold(DMat3::IDENTITY, |m, w| match w {
            Warp::Transform(t) => t.matrix3 * m,
            _ => m,
        })
    }

    /// The list entry of a block pattern at `p` (0 for continuous patterns).
    pub fn block(&self, p: DVec3) -> usize {
        self.pattern.block_index(self.pattern_point(p))
    }
}

#[cfg(test)]
mod tests {
    use glam::DAffine3;

    use super::*;
    use crate::pattern::warp::Repeat;

    #[test]
    fn warps_apply_from_the_last_written() {
        // `gradient x warp { repeat x*0.5 } scale 2`, read back from POV-Ray.
        let mut s = PatternSpec::new(Pattern::Gradient(DVec3::X));
        let repeat = Warp::Repeat(Repeat { direction: DVec3::X * 0.5, offset: DVec3::ZERO, flip: DVec3::ZERO });
        let unscale = Warp::Transform(DAffine3::from_scale(DVec3::splat(2.0)).inverse());
        s.warps = vec![repeat.clone(), unscale.clone()];
        let got = [0.125, 0.875, 1.125].map(|x| s.evaluate(DVec3::new(x, 0.0, 0.0)));
        assert!((got[0] - 0.0625).abs() < 1e-9 && (got[1] - 0.4375).abs() < 1e-9 && (got[2] - 0.0625).abs() < 1e-9);
        // `gradient x scale 2 warp { repeat x*0.5 }`.
        s.warps = vec![unscale, repeat];
        let got = [0.375, 0.625].map(|x| s.evaluate(DVec3::new(x, 0.0, 0.0)));
        assert!((got[0] - 0.1875).abs() < 1e-9 && (got[1] - 0.0625).abs() < 1e-9);
    }

    #[test]
    fn default_waves_frequency_and_blocks() {
        let marble = PatternSpec::new(Pattern::Marble);
        assert!((marble.evaluate(DVec3::new(0.375, 0.0, 0.0)) - 0.75).abs() < 1e-9);
        let mut wood = PatternSpec::new(Pattern::Wood);
        wood.wave = Some(Wave::Ramp);
        wood.frequency = 2.0;
        wood.phase = 0.1;
        assert!((wood.evaluate(DVec3::new(0.3, 0.0, 5.0)) - 0.7).abs() < 1e-9);
        let checker = PatternSpec::new(Pattern::Checker);
        assert_eq!(checker.frequency, 0.0);
        assert_eq!(checker.block(DVec3::new(1.5, 0.5, 0.0)), 1);
    }

    #[test]
    fn classic_turbulence_moves_the_point_except_for_marble_and_wood() {
        let t = Turbulence::with_amount(DVec3::splat(0.5));
        let p = DVec3::new(0.3, 0.7, 0.2);
        let mut bozo = PatternSpec::new(Pattern::Bozo);
        bozo.turbulence = Some(t);
        assert_eq!(bozo.pattern_point(p), t.displace(p));
        let mut marble = PatternSpec::new(Pattern::Marble);
        marble.turbulence = Some(t);
        assert_eq!(marble.pattern_point(p), p);
        assert_ne!(marble.raw(p, None), p.x);
    }
}
