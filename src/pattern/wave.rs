//! Frequency, phase and wave shaping, applied to a pattern's raw value before the map lookup.
//!
//! ```pov
//! pigment { gradient x frequency 2 phase 0.3 sine_wave color_map { ... } }
//! ```
//!
//! POV-Ray's order: `v = fmod(v * frequency + phase, 1.00001)`, then a negative `v` wraps with
//! `v -= floor(v)`, then the wave. All checked against POV-Ray 3.7 renders: `sine_wave` is the
//! exact sine (no table), `scallop_wave` is `|sin(pi v)|`.

use std::f64::consts::PI;

/// The wave types (`ramp_wave` ... `poly_wave E`).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum Wave {
    /// `ramp_wave`: the value as it is.
    #[default]
    Ramp,
    /// `triangle_wave`: up from 0 to 1 over the first half, back down over the second.
    Triangle,
    /// `sine_wave`: `(1 + sin(2 pi v)) / 2`.
    Sine,
    /// `scallop_wave`: `|sin(pi v)|`.
    Scallop,
    /// `cubic_wave`: `3 v^2 - 2 v^3`.
    Cubic,
    /// `poly_wave E`: `v^E` (default exponent 1). Any finite exponent.
    Poly(f64),
}

impl Wave {
    /// Shape a value in [0, 1.00001).
    pub fn apply(self, v: f64) -> f64 {
        match self {
            Wave::Ramp => v,
            Wave::Triangle => triangle(v),
            Wave::Sine => 0.5 * (1.0 + (2.0 * PI * v).sin()),
            Wave::Scallop => (PI * v).sin().abs(),
            Wave::Cubic => v * v * (3.0 - 2.0 * v),
            Wave::Poly(e) => v.powf(e),
        }
    }
}

/// `triangle_wave` on the fractional part of `v`.
fn triangle(v: f64) -> f64 {
    let f = v - v.floor();
    if f < 0.5 { 2.0 * f } else { 2.0 * (1.0 - f) }
}

/// POV-Ray's period for frequency and phase: slightly above 1, so that a value of exactly 1 (the
/// top of most patterns) keeps the last map entry instead of wrapping to the first.
pub const WAVE_PERIOD: f64 = 1.00001;

/// `fmod(v * frequency + phase, 1.00001)`, wrapped into [0, 1.00001). Skipped by the caller when
/// the frequency is 0 (block patterns).
pub fn frequency_phase(v: f64, frequency: f64, phase: f64) -> f64 {
    let w = (v * frequency + phase) % WAVE_PERIOD;
    if w < 0.0 { w - w.floor() } else { w }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-6
    }

    #[test]
    fn waves_match_povray_samples() {
        // Values read back from POV-Ray 3.7 renders of `gradient x` at x = 0.0625.
        assert!(close(Wave::Sine.apply(0.0625), 0.691342));
        assert!(close(Wave::Scallop.apply(0.0625), 0.195090));
        assert!(close(Wave::Triangle.apply(0.0625), 0.125));
        assert!(close(Wave::Triangle.apply(0.5625), 0.875));
        assert!(close(Wave::Cubic.apply(0.0625), 0.011230));
        assert!(close(Wave::Poly(2.0).apply(0.0625), 0.00390625));
        assert_eq!(Wave::Ramp.apply(0.3), 0.3);
    }

    #[test]
    fn frequency_and_phase_wrap_like_povray() {
        assert!(close(frequency_phase(0.0625, 2.0, 0.3), 0.425));
        assert!(close(frequency_phase(0.4375, 2.0, 0.3), 1.175 - WAVE_PERIOD));
        assert!(close(frequency_phase(0.0625, -1.0, 0.0), 0.9375));
        // A value of exactly 1 stays 1; 1.00001 wraps to 0.
        assert_eq!(frequency_phase(1.0, 1.0, 0.0), 1.0);
        assert!(frequency_phase(1.00001, 1.0, 0.0) < 1e-12);
    }
}
