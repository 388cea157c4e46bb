//! Real roots of a polynomial of degree 1 to 7 inside an interval, without allocating.
//!
//! Degrees 1 and 2 use closed forms (the quadratic in its cancellation-free form, with
//! the discriminant computed to nearly full precision). Degrees 3 to 7 go through a
//! Sturm sequence: the variable is first scaled by a power of two so that every root
//! lies in [-1, 1] and the polynomial is monic, the sequence counts the distinct roots
//! in an interval, bisection isolates them one per interval, and a bracketed Newton
//! iteration (bisection whenever Newton would leave the bracket) polishes each, stopping
//! once the value is below its rounding error. A Sturm sequence in floating point is
//! unreliable exactly where roots (nearly) coincide, so when a remainder cancels by more
//! than six digits the sequence is dropped for isolation between the roots of the
//! derivative (Rolle's theorem, recursively down to the quadratic), which needs no count.
//!
//! Multiplicity is reported by parity, which is what a ray tracer needs: a root where
//! the polynomial changes sign (odd multiplicity, a real crossing) is reported once; a
//! root where it only touches zero (even multiplicity, a tangent ray) twice. The signs
//! are sampled between the roots found, where they can be trusted, so the number of
//! roots before any `t` always has the parity of the sign change before it, and an
//! inside test based on it never flips at a graze.
//!
//! Accuracy: a simple root is exact for coefficients perturbed by a few roundings (the
//! tests check 8 to 16), so its error is about eps times its condition number. A
//! double root is only located to about the square root of the rounding (1e-8 to 1e-6
//! in the tests), and may come out as two close crossings or as none when rounding
//! splits it: all three are tangent rays.

/// The highest degree [`roots_in`] solves.
pub const MAX_DEGREE: usize = 7;

/// Up to [`MAX_DEGREE`] real roots, ascending, in a fixed array.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SmallRoots {
    roots: [f64; MAX_DEGREE],
    len: usize,
}

impl SmallRoots {
    /// No roots.
    pub const fn new() -> SmallRoots {
        SmallRoots { roots: [0.0; MAX_DEGREE], len: 0 }
    }

    /// The roots, ascending.
    pub fn as_slice(&self) -> &[f64] {
        &self.roots[..self.len]
    }

    /// How many roots there are.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Forgets the roots.
    pub fn clear(&mut self) {
        self.len = 0;
    }

    /// Adds a root; a degree-7 polynomial has at most seven counted with multiplicity,
    /// so a full array can only mean rounding noise, and the extra root is dropped.
    fn push(&mut self, t: f64) {
        if self.len < MAX_DEGREE {
            self.roots[self.len] = t;
            self.len += 1;
        }
    }

    fn sort(&mut self) {
        self.roots[..self.len].sort_unstable_by(f64::total_cmp);
    }
}

/// The real roots of `c[0] t^n + c[1] t^(n-1) + ... + c[n]` in `[lo, hi]`, ascending,
/// written to `out` (cleared first). An even-multiplicity root is listed twice, an
/// odd-multiplicity one once (see the module docs). Leading zero coefficients lower the
/// degree, as does a leading term too small to matter anywhere in the interval. Returns
/// nothing for a constant or all-zero polynomial, for more than [`MAX_DEGREE`] + 1
/// significant coefficients, for non-finite input, or when `lo > hi`.
pub fn roots_in(coeffs_high_first: &[f64], lo: f64, hi: f64, out: &mut SmallRoots) {
    out.clear();
    // NaN ends are refused with the empty interval; infinite ends are fine.
    if lo.is_nan() || hi.is_nan() || lo > hi {
        return;
    }
    let Some(mut p) = Poly::from_high_first(coeffs_high_first) else { return };
    p.drop_negligible_leading(lo.abs().max(hi.abs()));
    match p.deg {
        0 => {}
        1 => push_in(out, -p.c[0] / p.c[1], lo, hi),
        2 => quadratic(&p, lo, hi, out),
        _ => sturm::solve(&p, lo, hi, out),
    }
    out.sort();
}

fn push_in(out: &mut SmallRoots, t: f64, lo: f64, hi: f64) {
    if lo <= t && t <= hi {
        out.push(t);
    }
}

/// `c2 t^2 + c1 t + c0` in the form that avoids cancellation: q = -(c1 + sign(c1) sqrt(D))/2
/// gives the roots q/c2 and c0/q. A zero discriminant is a double root, listed twice.
fn quadratic(p: &Poly, lo: f64, hi: f64, out: &mut SmallRoots) {
    let [c0, c1, c2] = [p.c[0], p.c[1], p.c[2]];
    let disc = discriminant(c0, c1, c2);
    if disc < 0.0 {
        return;
    }
    if disc == 0.0 {
        let t = -c1 / (2.0 * c2);
        push_in(out, t, lo, hi);
        push_in(out, t, lo, hi);
        return;
    }
    let q = -0.5 * (c1 + c1.signum() * disc.sqrt());
    push_in(out, q / c2, lo, hi);
    push_in(out, c0 / q, lo, hi);
}

/// The first zero of a convex function on the way from `from` (where it is >= 0) to
/// `towards`, by Newton steps: each tangent lies below a convex function, so the steps
/// creep up on the zero without passing it. `g` returns the value and the slope (any
/// subgradient at a kink). `None` when the function turns back up, or the steps leave
/// the span, before reaching zero: there is no zero that way. Values below `noise` count
/// as zero.
pub(crate) fn convex_newton(g: impl Fn(f64) -> (f64, f64), from: f64, towards: f64, noise: f64) -> Option<f64> {
    let forward = towards > from;
    let mut t = from;
    for _ in 0..100 {
        let (value, slope) = g(t);
        if value <= noise {
            return Some(t);
        }
        let step = -value / slope;
        let advancing = if forward { step > 0.0 } else { step < 0.0 };
        if !advancing || !step.is_finite() {
            return None;
        }
        let next = t + step;
        if next != towards && (next > towards) == forward {
            return None;
        }
        if (next - t).abs() <= 2.0 * f64::EPSILON * t.abs() {
            return Some(next);
        }
        t = next;
    }
    // Only a tangent ray converges this slowly (linearly): it touches.
    (g(t).0 <= 1e3 * noise.max(f64::EPSILON)).then_some(t)
}

/// b^2 - 4ac for `c2 t^2 + c1 t + c0`, to within about a rounding of its exact value
/// (exactly zero when that is): plainly, unless it cancels, where a near-tangent ray
/// needs the extra precision.
pub(crate) fn discriminant(c0: f64, c1: f64, c2: f64) -> f64 {
    let (bb, ac4) = (c1 * c1, 4.0 * c2 * c0);
    let plain = bb - ac4;
    if plain.abs() > 1e-6 * (bb + ac4.abs()) { plain } else { diff_of_products(c1, c1, 4.0 * c2, c0) }
}

/// `a * b - c * d` to within about one rounding (Kahan's algorithm with a fused
/// multiply-add); exactly zero when the exact value is. Without a hardware FMA in the
/// target this calls a slow exact software one, so hot paths use it only as a fallback.
pub(crate) fn diff_of_products(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let cd = c * d;
    let err = (-c).mul_add(d, cd);
    a.mul_add(b, -cd) + err
}

/// A polynomial with `c[i]` multiplying `t^i`, degree `deg`, `c[deg] != 0` unless zero.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Poly {
    c: [f64; MAX_DEGREE + 1],
    deg: usize,
}

impl Poly {
    const ZERO: Poly = Poly { c: [0.0; MAX_DEGREE + 1], deg: 0 };

    /// Reverses the coefficients into a `Poly`, skipping leading zeros; `None` when any
    /// is not finite or the degree is above [`MAX_DEGREE`].
    fn from_high_first(coeffs: &[f64]) -> Option<Poly> {
        if coeffs.iter().any(|c| !c.is_finite()) {
            return None;
        }
        let first = coeffs.iter().position(|&c| c != 0.0)?;
        let coeffs = &coeffs[first..];
        if coeffs.len() > MAX_DEGREE + 1 {
            return None;
        }
        let mut p = Poly { deg: coeffs.len() - 1, ..Poly::ZERO };
        for (i, &c) in coeffs.iter().rev().enumerate() {
            p.c[i] = c;
        }
        Some(p)
    }

    /// Lowers the degree while the leading term is below the rounding error of the
    /// other terms everywhere in `|t| <= reach`: dropping it then changes no evaluation
    /// in the interval, and keeping it would only add a root far outside it.
    fn drop_negligible_leading(&mut self, reach: f64) {
        while self.deg > 0 && self.c[self.deg] == 0.0 {
            self.deg -= 1;
        }
        if !(reach.is_finite() && reach > 0.0) {
            return;
        }
        while self.deg > 0 {
            // Sum of |c_i| reach^(i - deg) for i < deg: the other terms relative to the
            // leading power, computed without forming reach^deg.
            let mut rest = 0.0;
            let mut factor = 1.0;
            for i in (0..self.deg).rev() {
                factor /= reach;
                rest += self.c[i].abs() * factor;
            }
            if self.c[self.deg].abs() > f64::EPSILON * rest {
                break;
            }
            self.deg -= 1;
        }
    }

    fn eval(&self, t: f64) -> f64 {
        self.c[..=self.deg].iter().rev().fold(0.0, |acc, &c| acc * t + c)
    }

    /// The value and the slope at `t`, and a bound on the value's rounding error.
    fn eval_with_slope_and_error(&self, t: f64) -> (f64, f64, f64) {
        let a = t.abs();
        let mut v = self.c[self.deg];
        let mut d: f64 = 0.0;
        let mut sum = v.abs();
        for &c in self.c[..self.deg].iter().rev() {
            d = d * t + v;
            v = v * t + c;
            sum = sum * a + c.abs();
        }
        (v, d, 4.0 * (self.deg as f64 + 1.0) * f64::EPSILON * sum)
    }

    /// A bound on the rounding error of [`Poly::eval`] at `t`.
    fn eval_error(&self, t: f64) -> f64 {
        let a = t.abs();
        let sum = self.c[..=self.deg].iter().rev().fold(0.0, |acc, &c| acc * a + c.abs());
        4.0 * (self.deg as f64 + 1.0) * f64::EPSILON * sum
    }

    fn derivative(&self) -> Poly {
        let mut d = Poly { deg: self.deg.saturating_sub(1), ..Poly::ZERO };
        for i in 1..=self.deg {
            d.c[i - 1] = self.c[i] * i as f64;
        }
        d
    }

    fn max_abs(&self) -> f64 {
        self.c[..=self.deg].iter().fold(0.0, |m, c| m.max(c.abs()))
    }

    /// Scales so the largest coefficient has magnitude one (signs unchanged).
    fn normalised(mut self) -> Poly {
        let m = self.max_abs();
        if m > 0.0 {
            self.c[..=self.deg].iter_mut().for_each(|c| *c /= m);
        }
        self
    }
}

mod rolle;
mod sturm;

#[cfg(test)]
mod tests;
