//! The Sturm-sequence path of [`super::roots_in`], for degrees 3 to 7.
//!
//! Invariants: the polynomial is scaled to be monic with every root in [-1, 1] before
//! the sequence is built, so one absolute noise level serves the whole sequence; every
//! member is normalised to a largest coefficient of one; interval ends are chosen where
//! the polynomial's sign is reliable, so a missing sign change means an even root.

use super::{MAX_DEGREE, Poly, SmallRoots, rolle};

/// A remainder whose leading coefficient cancelled below this fraction of the terms it
/// came from has lost too many digits: the sequence is abandoned for [`rolle`].
const MIN_KEPT: f64 = 1e-6;

/// Intervals narrower than this (in the scaled variable, where roots are at most 1)
/// hold one cluster of roots, whatever the sequence says.
const ABSOLUTE_WIDTH: f64 = 1e-30;

/// The most sign-change counts one solve may spend; only pathological input reaches it.
const BUDGET: u32 = 1500;

/// Roots of `p` (degree 3 to 7) in `[lo, hi]`, added to `out` unsorted.
pub(super) fn solve(p: &Poly, lo: f64, hi: f64, out: &mut SmallRoots) {
    let Some((q, sigma)) = scaled(p) else {
        root_at_zero(p.deg, lo, hi, out);
        return;
    };
    let (a, b) = ((lo / sigma).max(-1.0), (hi / sigma).min(1.0));
    if a > b {
        return;
    }
    let mut places = SmallRoots::new();
    match Chain::new(&q) {
        Some(chain) => Isolation { chain: &chain, p: &q, budget: BUDGET }.run(a, b, &mut places),
        None => rolle::places(&q, a, b, &mut places),
    }
    let mut found = SmallRoots::new();
    classify(&q, a, b, &mut places, &mut found);
    for &s in found.as_slice() {
        let t = s * sigma;
        if lo <= t && t <= hi {
            out.push(t);
        }
    }
}

/// `c t^n` has one root, 0, of multiplicity n.
fn root_at_zero(n: usize, lo: f64, hi: f64, out: &mut SmallRoots) {
    if lo <= 0.0 && 0.0 <= hi {
        out.push(0.0);
        if n.is_multiple_of(2) {
            out.push(0.0);
        }
    }
}

/// The monic polynomial q(s) = p(sigma s) / (c_n sigma^n) with sigma a power of two no
/// smaller than Fujiwara's root bound, so all roots of q lie in [-1, 1] and its other
/// coefficients are at most 2^-(n-i). `None` when p is c_n t^n.
fn scaled(p: &Poly) -> Option<(Poly, f64)> {
    let n = p.deg;
    let lead = p.c[n].abs().log2();
    let mut bound = f64::NEG_INFINITY;
    for i in (0..n).filter(|&i| p.c[i] != 0.0) {
        let halve = if i == 0 { 1.0 } else { 0.0 };
        bound = bound.max((p.c[i].abs().log2() - lead - halve) / (n - i) as f64);
    }
    if bound == f64::NEG_INFINITY {
        return None;
    }
    let e = (bound.ceil() as i32 + 1).clamp(-960, 960);
    let inv_sigma = 2f64.powi(-e);
    let mut q = Poly { deg: n, ..Poly::ZERO };
    q.c[n] = 1.0;
    for i in 0..n {
        // Power-of-two steps are exact; by the bound the product never overflows.
        let mut c = p.c[i];
        for _ in i..n {
            c *= inv_sigma;
        }
        q.c[i] = c / p.c[n];
    }
    Some((q, 2f64.powi(e)))
}

/// p, p', then the negated remainders, each normalised, ending at a constant.
struct Chain {
    polys: [Poly; MAX_DEGREE + 1],
    len: usize,
}

impl Chain {
    /// The sequence, or `None` when a remainder cancels so much that its sign can no
    /// longer be trusted: p then has (nearly) multiple roots, and the counts would be
    /// wrong just where they matter.
    fn new(p: &Poly) -> Option<Chain> {
        let mut chain = Chain { polys: [Poly::ZERO; MAX_DEGREE + 1], len: 2 };
        chain.polys[0] = p.normalised();
        chain.polys[1] = p.derivative().normalised();
        while chain.polys[chain.len - 1].deg > 0 {
            let r = negated_remainder(&chain.polys[chain.len - 2], &chain.polys[chain.len - 1])?;
            chain.polys[chain.len] = r.normalised();
            chain.len += 1;
        }
        Some(chain)
    }

    /// The number of sign changes along the sequence at `x`, zeros skipped. The count
    /// of distinct roots in (a, b] is `sign_changes(a) - sign_changes(b)`.
    fn sign_changes(&self, x: f64) -> i32 {
        let mut count = 0;
        let mut last = 0.0;
        for poly in &self.polys[..self.len] {
            let v = poly.eval(x);
            if v != 0.0 {
                if last != 0.0 && (v > 0.0) != (last > 0.0) {
                    count += 1;
                }
                last = v;
            }
        }
        count
    }
}

/// `-(a mod b)`, exactly one degree below `b` (a generic sequence drops one degree a
/// step); `None` when cancellation leaves its leading coefficient, or the whole
/// remainder, too small to trust.
fn negated_remainder(a: &Poly, b: &Poly) -> Option<Poly> {
    let k = b.deg;
    let mut r = a.c;
    let mut quotient_max: f64 = 0.0;
    for i in (0..=a.deg - k).rev() {
        let q = r[i + k] / b.c[k];
        quotient_max = quotient_max.max(q.abs());
        for j in 0..k {
            r[i + j] -= q * b.c[j];
        }
        r[i + k] = 0.0;
    }
    let scale = a.max_abs() + quotient_max * b.max_abs();
    if r[k - 1].abs() <= MIN_KEPT * scale {
        return None;
    }
    let mut out = Poly { deg: k - 1, ..Poly::ZERO };
    for (o, &ri) in out.c.iter_mut().zip(&r[..k]) {
        *o = -ri;
    }
    Some(out)
}

/// An interval (a, b] with the sequence's sign changes and p's values at its ends.
#[derive(Clone, Copy)]
struct Span {
    a: f64,
    b: f64,
    va: i32,
    vb: i32,
    fa: f64,
    fb: f64,
}

impl Span {
    fn count(&self) -> i32 {
        self.va - self.vb
    }

    fn sign_change(&self) -> bool {
        (self.fa < 0.0 && self.fb > 0.0) || (self.fa > 0.0 && self.fb < 0.0)
    }

    /// The sequence counts a root, or p changes sign (which the sequence, spoiled by
    /// rounding, may have missed).
    fn holds_root(&self) -> bool {
        self.count() > 0 || self.sign_change()
    }

    fn too_narrow(&self) -> bool {
        let mid = 0.5 * (self.a + self.b);
        let width = self.b - self.a;
        mid <= self.a || mid >= self.b || width <= 4.0 * f64::EPSILON * self.a.abs().max(self.b.abs()) + ABSOLUTE_WIDTH
    }
}

/// Bisection with the Sturm count until each interval holds one distinct root, then
/// the place of that root; multiplicity is left to [`classify`].
struct Isolation<'a> {
    chain: &'a Chain,
    p: &'a Poly,
    budget: u32,
}

impl Isolation<'_> {
    fn run(&mut self, a: f64, b: f64, out: &mut SmallRoots) {
        // Only spans that hold a root wait on the stack, so it never holds more than
        // the roots there are, plus one.
        let mut stack = [self.span(a, b); 2 * MAX_DEGREE + 2];
        let mut len = usize::from(stack[0].holds_root());
        while len > 0 {
            len -= 1;
            let span = stack[len];
            if span.count() <= 1 {
                self.refine(&span, out);
            } else if span.too_narrow() || self.budget == 0 || len + 2 > stack.len() {
                self.cluster(&span, out);
            } else {
                let m = self.split_point(span.a, span.b);
                let (vm, fm) = (self.sign_changes(m), self.p.eval(m));
                for half in [Span { b: m, vb: vm, fb: fm, ..span }, Span { a: m, va: vm, fa: fm, ..span }] {
                    if half.holds_root() {
                        stack[len] = half;
                        len += 1;
                    }
                }
            }
        }
    }

    fn span(&mut self, a: f64, b: f64) -> Span {
        let (va, vb) = (self.sign_changes(a), self.sign_changes(b));
        Span { a, b, va, vb, fa: self.p.eval(a), fb: self.p.eval(b) }
    }

    fn sign_changes(&mut self, x: f64) -> i32 {
        self.budget = self.budget.saturating_sub(1);
        self.chain.sign_changes(x)
    }

    /// A point near the middle of (a, b) where p is clearly away from zero, so the sign
    /// there can be trusted; the middle itself when there is none.
    fn split_point(&self, a: f64, b: f64) -> f64 {
        [0.5, 0.4375, 0.5625, 0.375, 0.625]
            .into_iter()
            .map(|w| a + (b - a) * w)
            .find(|&m| reliable(self.p, m))
            .unwrap_or(0.5 * (a + b))
    }

    /// The place of the one distinct root in (a, b] (two places when p turns out to dip
    /// through zero between ends of one sign).
    fn refine(&mut self, span: &Span, out: &mut SmallRoots) {
        if span.fb == 0.0 {
            out.push(span.b);
        } else if span.sign_change() {
            out.push(newton_bisect(self.p, span.a, span.b, span.fa));
        } else {
            let x = self.sturm_bisect(span);
            let fx = self.p.eval(x);
            if (fx > 0.0) != (span.fa > 0.0) && reliable(self.p, x) {
                // Two close crossings the sequence could not tell apart.
                out.push(newton_bisect(self.p, span.a, x, span.fa));
                out.push(newton_bisect(self.p, x, span.b, fx));
            } else {
                out.push(x);
            }
        }
    }

    /// Roots too close to separate: one place, the middle.
    fn cluster(&self, span: &Span, out: &mut SmallRoots) {
        out.push(0.5 * (span.a + span.b));
    }

    /// Halves (a, b] down to rounding width, keeping the half the sequence puts the
    /// root in; for roots without a sign change, where Newton has nothing to bracket.
    fn sturm_bisect(&mut self, span: &Span) -> f64 {
        let mut s = *span;
        while !s.too_narrow() && self.budget > 0 {
            let m = 0.5 * (s.a + s.b);
            let vm = self.sign_changes(m);
            if s.va - vm >= 1 {
                s.b = m;
                s.vb = vm;
            } else {
                s.a = m;
                s.va = vm;
            }
        }
        0.5 * (s.a + s.b)
    }
}

/// The root of `p` in (a, b), where p(a) has the sign of `fa` and p(b) the other:
/// Newton steps while they stay in the bracket and shrink fast enough, bisection
/// otherwise (the safeguarded Newton of Numerical Recipes' `rtsafe`).
pub(super) fn newton_bisect(p: &Poly, mut a: f64, mut b: f64, fa: f64) -> f64 {
    let mut x = 0.5 * (a + b);
    let mut step_before = b - a;
    for _ in 0..100 {
        let (f, slope, noise) = p.eval_with_slope_and_error(x);
        // Below its rounding the value says little more: one last Newton step polishes
        // x, and further ones would only wander.
        if f.abs() <= noise {
            let polished = x - f / slope;
            return if polished >= a && polished <= b { polished } else { x };
        }
        if (f > 0.0) == (fa > 0.0) {
            a = x;
        } else {
            b = x;
        }
        let newton = x - f / slope;
        let next = if newton > a && newton < b && (2.0 * f).abs() <= (step_before * slope).abs() {
            newton
        } else {
            0.5 * (a + b)
        };
        step_before = (next - x).abs();
        x = next;
        if step_before <= 2.0 * f64::EPSILON * x.abs() || b - a <= 4.0 * f64::EPSILON * a.abs().max(b.abs()) {
            break;
        }
    }
    x
}

/// Whether the computed sign of p at `x` is certain (the value exceeds its rounding).
pub(super) fn reliable(p: &Poly, x: f64) -> bool {
    p.eval(x).abs() > p.eval_error(x)
}

/// The sign of p at `x` when it is certain.
fn sign_at(p: &Poly, x: f64) -> Option<bool> {
    reliable(p, x).then(|| p.eval(x) > 0.0)
}

/// Turns root places into roots with multiplicity parity: p's sign is sampled between
/// neighbouring places (and before the first, after the last), and a place with a
/// different sign on each side is a crossing, listed once; one with the same sign is a
/// touch, listed twice if p is zero there up to rounding and dropped otherwise (a
/// rounding-spoiled sequence can point at a root that is not there). Places whose
/// separating sample is swamped by rounding are one cluster. The parity of the result is
/// therefore always that of the sign change across the interval.
fn classify(p: &Poly, a: f64, b: f64, places: &mut SmallRoots, out: &mut SmallRoots) {
    places.sort();
    let merged = merge_clusters(p, places.as_slice());
    let xs = merged.as_slice();
    let Some((&first, &last)) = xs.first().zip(xs.last()) else { return };
    let mut before = sign_at(p, a).or_else(|| sign_at(p, 0.5 * (a + first)));
    for (k, &x) in xs.iter().enumerate() {
        let after = match xs.get(k + 1) {
            Some(&next) => sign_at(p, 0.5 * (x + next)),
            None => sign_at(p, b).or_else(|| sign_at(p, 0.5 * (last + b))),
        };
        match (before, after) {
            (Some(s0), Some(s1)) if s0 != s1 => out.push(x),
            _ if p.eval(x).abs() <= 16.0 * p.eval_error(x) => {
                out.push(x);
                out.push(x);
            }
            _ => {}
        }
        before = after.or(before);
    }
}

/// Runs of sorted places with no trustworthy sign between neighbours, each as its
/// middle.
fn merge_clusters(p: &Poly, xs: &[f64]) -> SmallRoots {
    let mut merged = SmallRoots::new();
    let mut i = 0;
    while i < xs.len() {
        let mut j = i;
        while j + 1 < xs.len() && !reliable(p, 0.5 * (xs[j] + xs[j + 1])) {
            j += 1;
        }
        merged.push(0.5 * (xs[i] + xs[j]));
        i = j + 1;
    }
    merged
}
