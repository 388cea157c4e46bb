//! The fractal patterns, iterated on the point's (x, y) as a complex number.
//!
//! ```pov
//! pigment { mandel 50 exponent 3 exterior 1, 1 interior 0, 1 }
//! pigment { julia <0.353, 0.288>, 30 interior 1, 1 }
//! pigment { magnet 1 mandel 40 }   // magnet 1|2, mandel | julia <c>
//! ```
//!
//! Bailout is `|z|^2 > 4`. The exterior value of the default type 1 is the number of completed
//! iterations over `max_iteration`; the interior default type 0 gives 1 (both times the factor
//! except for exterior types 1, 7 and 8, as the manual says). All four match POV-Ray exactly
//! (mandel exponents 2 and 3, julia 2 and 5, magnet 1 mandel, magnet 2 julia, several
//! colourings). Magnet stops either on `|z|^2 > 10^4` or on reaching its fixed point 1
//! (`|z - 1|^2 < 10^-4`), both tested after the step: those thresholds were fitted to
//! POV-Ray's renders (16384 pixels each, all equal).

use glam::{DVec2, DVec3};

/// How close to the fixed point 1 a magnet orbit must come to count as escaped.
const MAGNET_TOLERANCE: f64 = 1e-4;
/// The magnet maps' bailout on `|z|^2`, far beyond mandel's 4.
const MAGNET_BAILOUT: f64 = 1e4;

/// Which set to iterate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FractalKind {
    /// `mandel`: `z <- z^exponent + p`, from `z = p`.
    Mandel,
    /// `julia C`: `z <- z^exponent + C`, from `z = p`.
    Julia(DVec2),
    /// `magnet 1|2 mandel`: the magnet map with `c = p`, from `z = 0`.
    MagnetMandel(MagnetType),
    /// `magnet 1|2 julia C`: the magnet map with `c = C`, from `z = p`.
    MagnetJulia(MagnetType, DVec2),
}

/// The two magnetic renormalisation maps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MagnetType {
    /// `magnet 1`: `z <- ((z^2 + c - 1) / (2z + c - 2))^2`.
    One,
    /// `magnet 2`: `z <- ((z^3 + 3(c-1)z + (c-1)(c-2)) / (3z^2 + 3(c-2)z + (c-1)(c-2) + 1))^2`.
    Two,
}

/// A fractal pattern with its colouring.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fractal {
    /// The set.
    pub kind: FractalKind,
    /// Iteration limit; POV-Ray accepts 1..2^32-1. 0 is treated as 1.
    pub max_iteration: u32,
    /// `exponent`, 2..=33 for mandel and julia (clamped here); ignored by magnet.
    pub exponent: u32,
    /// `exterior TYPE, FACTOR`: type 0..=8 (default 1, factor 1); others act as 1.
    pub exterior: (u8, f64),
    /// `interior TYPE, FACTOR`: type 0..=6 (default 0, factor 1); others act as 0.
    pub interior: (u8, f64),
}

impl Fractal {
    /// A set with POV-Ray's default exponent and colouring.
    pub fn new(kind: FractalKind, max_iteration: u32) -> Self {
        Fractal { kind, max_iteration, exponent: 2, exterior: (1, 1.0), interior: (0, 1.0) }
    }

    /// The pattern value at `p` (only x and y are used).
    pub fn value(&self, p: DVec3) -> f64 {
        let point = DVec2::new(p.x, p.y);
        match self.kind {
            FractalKind::Mandel => self.escape(point, point),
            FractalKind::Julia(c) => self.escape(point, c),
            FractalKind::MagnetMandel(_) => self.converge(DVec2::ZERO, point),
            FractalKind::MagnetJulia(_, c) => self.converge(point, c),
        }
    }

    /// Mandel and julia: iterate until `|z|^2 > 4`.
    fn escape(&self, mut z: DVec2, c: DVec2) -> f64 {
        let max = self.max_iteration.max(1);
        // Measured: with exponent 2 POV-Ray tests each new point after the step (counting one
        // fewer completed iteration); its generic higher exponents test before the step.
        let after_step = self.exponent == 2;
        let mut smallest = f64::INFINITY;
        for n in 0..max {
            if after_step {
                z = self.step(z, c);
            }
            if z.length_squared() > 4.0 {
                return self.exterior_value(n, max, z);
            }
            smallest = smallest.min(z.length());
            if !after_step {
                z = self.step(z, c);
            }
        }
        if !after_step && z.length_squared() > 4.0 {
            return self.exterior_value(max, max, z);
        }
        self.interior_value(z, smallest.min(z.length()))
    }

    /// Magnet: stops after a step that leaves `|z|^2 <= MAGNET_BAILOUT` or comes within
    /// `MAGNET_TOLERANCE` of the fixed point 1; bounded chaotic orbits are interior.
    fn converge(&self, mut z: DVec2, c: DVec2) -> f64 {
        let max = self.max_iteration.max(1);
        let mut smallest = f64::INFINITY;
        for n in 0..max {
            z = self.step(z, c);
            if z.length_squared() > MAGNET_BAILOUT || (z - DVec2::X).length_squared() < MAGNET_TOLERANCE {
                return self.exterior_value(n, max, z);
            }
            smallest = smallest.min(z.length());
        }
        self.interior_value(z, smallest)
    }

    fn step(&self, z: DVec2, c: DVec2) -> DVec2 {
        match self.kind {
            FractalKind::Mandel | FractalKind::Julia(_) => cpow(z, self.exponent.clamp(2, 33)) + c,
            FractalKind::MagnetMandel(t) | FractalKind::MagnetJulia(t, _) => magnet_step(t, z, c),
        }
    }

    fn exterior_value(&self, n: u32, max: u32, z: DVec2) -> f64 {
        let (kind, factor) = self.exterior;
        let n = n as f64;
        match kind {
            0 => factor,
            2..=6 => orbit_value(kind, z) * factor,
            7 if factor != 0.0 => (n % factor) / factor,
            8 if factor != 0.0 => (n % (factor + 1.0)) / factor,
            _ => n / max as f64,
        }
    }

    fn interior_value(&self, z: DVec2, smallest: f64) -> f64 {
        let (kind, factor) = self.interior;
        match kind {
            1 => smallest * factor,
            2..=6 => orbit_value(kind, z) * factor,
            _ => factor,
        }
    }
}

/// Colouring types 2 to 6 from the last point of the orbit.
fn orbit_value(kind: u8, z: DVec2) -> f64 {
    match kind {
        2 => z.x,
        3 => z.y,
        4 => z.x * z.x,
        5 => z.y * z.y,
        _ => z.length(),
    }
}

fn cmul(a: DVec2, b: DVec2) -> DVec2 {
    DVec2::new(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x)
}

fn cdiv(a: DVec2, b: DVec2) -> DVec2 {
    let d = b.length_squared();
    if d == 0.0 {
        return DVec2::splat(f64::INFINITY);
    }
    DVec2::new(a.x * b.x + a.y * b.y, a.y * b.x - a.x * b.y) / d
}

/// `z^n` by repeated multiplication (n is at most 33).
fn cpow(z: DVec2, n: u32) -> DVec2 {
    let mut r = z;
    for _ in 1..n {
        r = cmul(r, z);
    }
    r
}

fn magnet_step(t: MagnetType, z: DVec2, c: DVec2) -> DVec2 {
    let one = DVec2::X;
    let q = match t {
        MagnetType::One => cdiv(cmul(z, z) + c - one, 2.0 * z + c - 2.0 * one),
        MagnetType::Two => {
            let (c1, c2) = (c - one, c - 2.0 * one);
            let num = cpow(z, 3) + 3.0 * cmul(c1, z) + cmul(c1, c2);
            let den = 3.0 * cmul(z, z) + 3.0 * cmul(c2, z) + cmul(c1, c2) + one;
            cdiv(num, den)
        }
    };
    cmul(q, q)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mandel_escape_counts() {
        let m = Fractal::new(FractalKind::Mandel, 10);
        // Inside the main cardioid: interior type 0 gives 1.
        assert_eq!(m.value(DVec3::new(-0.1, 0.1, 0.0)), 1.0);
        // c = 3: the first step escapes: no iteration completed.
        assert_eq!(m.value(DVec3::new(3.0, 0.0, 0.0)), 0.0);
        // c = 1: 1, 2, 5: the second step escapes (POV-Ray counts 1 of 10).
        assert_eq!(m.value(DVec3::new(1.0, 0.0, 0.0)), 0.1);
        // Measured in POV-Ray 3.7 (`mandel 30`): -1.3 + 0.1i gives 12/30, -0.75 + 0.12i 25/30.
        let m = Fractal::new(FractalKind::Mandel, 30);
        assert!((m.value(DVec3::new(-1.3, 0.1, 0.0)) - 12.0 / 30.0).abs() < 1e-12);
        assert!((m.value(DVec3::new(-0.75, 0.12, 0.0)) - 25.0 / 30.0).abs() < 1e-12);
    }

    #[test]
    fn exponents_and_magnets_stay_finite() {
        for e in [2, 3, 4, 7, 33, 0, 100] {
            let m = Fractal { exponent: e, ..Fractal::new(FractalKind::Julia(DVec2::new(0.35, 0.29)), 30) };
            assert!(m.value(DVec3::new(0.2, 0.1, 0.0)).is_finite());
        }
        for t in [MagnetType::One, MagnetType::Two] {
            let m = Fractal::new(FractalKind::MagnetMandel(t), 20);
            assert!(m.value(DVec3::new(1.0, 0.0, 0.0)).is_finite());
        }
        // Measured in POV-Ray 3.7 (`magnet 1 mandel 30`): -0.5 + 0.6i gives 6/30, 1.2 + 1i 30/30.
        let m = Fractal::new(FractalKind::MagnetMandel(MagnetType::One), 30);
        assert!((m.value(DVec3::new(-0.5, 0.6, 0.0)) - 6.0 / 30.0).abs() < 1e-12);
        assert_eq!(m.value(DVec3::new(1.2, 1.0, 0.0)), 1.0);
    }
}
