//! Root places by critical points, for polynomials whose Sturm sequence cancels too much
//! to be trusted (nearly multiple roots: tangent and near-tangent rays).
//!
//! Between two neighbouring roots of p' the polynomial p is monotone (Rolle), so it has
//! a root there exactly when its sign differs at the two ends, and bracketed Newton
//! finds it. The roots of p' come from the same method one degree down, ending in the
//! closed forms. Nothing here depends on a count that rounding could spoil; a critical
//! point where p vanishes up to rounding is a touch, which `classify` lists twice.

use super::sturm::{newton_bisect, reliable};
use super::{Poly, SmallRoots};

/// The distinct root places of `p` in [a, b], ascending, touches included.
pub(super) fn places(p: &Poly, a: f64, b: f64, out: &mut SmallRoots) {
    let p = p.normalised();
    if p.deg <= 2 {
        low_degree_places(&p, a, b, out);
        return;
    }
    let mut critical = SmallRoots::new();
    places(&p.derivative(), a, b, &mut critical);
    let (mut x0, mut f0) = (a, p.eval(a));
    if f0 == 0.0 {
        out.push(a);
    }
    for (i, &c) in critical.as_slice().iter().chain(std::iter::once(&b)).enumerate() {
        let fc = p.eval(c);
        if (f0 < 0.0 && fc > 0.0) || (f0 > 0.0 && fc < 0.0) {
            out.push(newton_bisect(&p, x0, c, f0));
        } else if fc == 0.0 || (i < critical.len() && !reliable(&p, c)) {
            // An exact zero, or a critical point at zero height: a touch.
            out.push(c);
        }
        (x0, f0) = (c, fc);
    }
}

/// Places for degree 0 to 2: the line's root, or the quadratic's (its vertex when the
/// discriminant is zero up to rounding, for the caller to judge as a touch).
fn low_degree_places(p: &Poly, a: f64, b: f64, out: &mut SmallRoots) {
    let mut push = |t: f64| {
        if a <= t && t <= b {
            out.push(t);
        }
    };
    match p.deg {
        1 => push(-p.c[0] / p.c[1]),
        2 => {
            let [c0, c1, c2] = [p.c[0], p.c[1], p.c[2]];
            let disc = super::discriminant(c0, c1, c2);
            let vertex = -c1 / (2.0 * c2);
            if disc > 0.0 {
                let q = -0.5 * (c1 + c1.signum() * disc.sqrt());
                let (r0, r1) = (q / c2, c0 / q);
                push(r0.min(r1));
                push(r0.max(r1));
            } else if !reliable(p, vertex) {
                push(vertex);
            }
        }
        _ => {}
    }
}
