//! `poly { N, <A1, A2, ..., An> [sturm] }` for orders N = 2 to 7, and its fixed-order
//! forms `cubic { <A1, ..., A20> [sturm] }` (N = 3) and `quartic { <A1, ..., A35>
//! [sturm] }` (N = 4): the surface sum A_m x^i y^j z^k = 0 over all i + j + k <= N, with
//! n = (N+1)(N+2)(N+3)/6 coefficients.
//!
//! POV-Ray's term order (its manual's table, checked entry by entry for orders 2 to 7):
//! x's power falls fastest-last: for i = N down to 0, for j = N - i down to 0, for k =
//! N - i - j down to 0, the term x^i y^j z^k. So order 2 reads x^2, xy, xz, x, y^2, yz, y,
//! z^2, z, 1. The coefficients are the shape's data, so its object space is the written
//! space; it is unbounded. POV-Ray's inside is value < 1e-4 (measured with `inside()`:
//! an absolute tolerance on the value as written, for every order), so points just
//! outside the surface count as inside.
//!
//! A ray gives a polynomial of degree at most N in t, solved by [`super::solve`]. POV-Ray
//! allows orders up to 35; beyond 7 is refused here, since the solver stops at 7.

use glam::DVec3;

use super::crossing::{Crossing, Param, ShapeParamError, check_finite, nearest_origin, sort_from};
use super::solve::{MAX_DEGREE, SmallRoots, roots_in};
use super::{Aabb, Interval, Ray};

/// The highest order accepted.
pub const MAX_ORDER: usize = MAX_DEGREE;

/// POV-Ray's inside tolerance for polynomial shapes.
pub const INSIDE_TOLERANCE: f64 = 1e-4;

/// A polynomial in x, y, z with one univariate polynomial per power: `c[i]` multiplies
/// `t^i`.
type Univariate = [f64; MAX_ORDER + 1];

/// A polynomial surface (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Poly {
    pub order: usize,
    /// In POV-Ray's term order; there are [`Poly::term_count`] of them.
    pub coeffs: Vec<f64>,
    /// POV-Ray's `sturm` picks its Sturm solver over closed forms for orders 3 and 4. The
    /// solver here always isolates with a Sturm sequence, so the flag changes nothing;
    /// it is kept so the scene still says what was written.
    pub sturm: bool,
}

impl Poly {
    /// Checks the order (2 to [`MAX_ORDER`]), the number of coefficients and that each
    /// is finite.
    pub fn new(order: usize, coeffs: &[f64], sturm: bool) -> Result<Poly, ShapeParamError> {
        if !(2..=MAX_ORDER).contains(&order) {
            return Err(ShapeParamError::PolyOrder { order, max: MAX_ORDER });
        }
        let expected = Poly::term_count(order);
        if coeffs.len() != expected {
            return Err(ShapeParamError::CoefficientCount { order, expected, found: coeffs.len() });
        }
        for (i, &c) in coeffs.iter().enumerate() {
            check_finite(&[(Param::Coefficient(i), c)])?;
        }
        Ok(Poly { order, coeffs: coeffs.to_vec(), sturm })
    }

    /// `cubic { <20 coefficients> }`.
    pub fn cubic(coeffs: &[f64], sturm: bool) -> Result<Poly, ShapeParamError> {
        Poly::new(3, coeffs, sturm)
    }

    /// `quartic { <35 coefficients> }`.
    pub fn quartic(coeffs: &[f64], sturm: bool) -> Result<Poly, ShapeParamError> {
        Poly::new(4, coeffs, sturm)
    }

    /// (N+1)(N+2)(N+3)/6: the number of terms of order N.
    pub const fn term_count(order: usize) -> usize {
        (order + 1) * (order + 2) * (order + 3) / 6
    }

    /// The powers (i, j, k) of x, y, z of each coefficient, in POV-Ray's order.
    pub fn terms(order: usize) -> impl Iterator<Item = (usize, usize, usize)> {
        (0..=order).rev().flat_map(move |i| {
            (0..=order - i).rev().flat_map(move |j| (0..=order - i - j).rev().map(move |k| (i, j, k)))
        })
    }

    /// The polynomial at `p`.
    pub fn value(&self, p: DVec3) -> f64 {
        let [x, y, z] = [p.x, p.y, p.z].map(|v| powers(v, self.order));
        Poly::terms(self.order).zip(&self.coeffs).map(|((i, j, k), &c)| c * x[i] * y[j] * z[k]).sum()
    }

    /// The gradient at `p`: the outward normal on the surface.
    pub fn gradient(&self, p: DVec3) -> DVec3 {
        let [x, y, z] = [p.x, p.y, p.z].map(|v| powers(v, self.order));
        let lower = |a: &Univariate, i: usize| if i == 0 { 0.0 } else { i as f64 * a[i - 1] };
        let mut g = DVec3::ZERO;
        for ((i, j, k), &c) in Poly::terms(self.order).zip(&self.coeffs) {
            g += c * DVec3::new(lower(&x, i) * y[j] * z[k], x[i] * lower(&y, j) * z[k], x[i] * y[j] * lower(&z, k));
        }
        g
    }

    /// Every crossing within `range`, in ascending `t`, appended to `out`. The ray's
    /// polynomial is expanded about its point nearest the origin.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let start = out.len();
        if range.min.partial_cmp(&range.max) != Some(std::cmp::Ordering::Less) {
            return;
        }
        let mid = nearest_origin(ray).max(range.min).min(range.max);
        let origin = ray.at(mid);
        let along = self.along(origin, ray.dir);
        let mut high_first = [0.0; MAX_ORDER + 1];
        for (h, &c) in high_first.iter_mut().zip(along[..=self.order].iter().rev()) {
            *h = c;
        }
        let mut roots = SmallRoots::new();
        roots_in(&high_first[..=self.order], range.min - mid, range.max - mid, &mut roots);
        for &s in roots.as_slice() {
            let t = mid + s;
            if range.surrounds(t) {
                out.push(Crossing { t, normal: self.gradient(origin + s * ray.dir) });
            }
        }
        sort_from(out, start);
    }

    /// POV-Ray's inside: value < [`INSIDE_TOLERANCE`].
    pub fn inside(&self, p: DVec3) -> bool {
        self.value(p) < INSIDE_TOLERANCE
    }

    /// Polynomial surfaces are unbounded.
    pub fn bounds(&self) -> Option<Aabb> {
        None
    }

    /// The polynomial along `o + t d`, low powers first: sum of c X_i Y_j Z_k with X_i =
    /// (o.x + t d.x)^i, nested so each product is formed once per (i, j) and per i.
    fn along(&self, o: DVec3, d: DVec3) -> Univariate {
        let n = self.order;
        let [xs, ys, zs] = [(o.x, d.x), (o.y, d.y), (o.z, d.z)].map(|(o, d)| binomial_powers(o, d, n));
        let mut coeffs = self.coeffs.iter();
        let mut total = [0.0; MAX_ORDER + 1];
        for i in (0..=n).rev() {
            let mut yz = [0.0; MAX_ORDER + 1];
            for j in (0..=n - i).rev() {
                let mut z = [0.0; MAX_ORDER + 1];
                for k in (0..=n - i - j).rev() {
                    let c = coeffs.next().copied().unwrap_or(0.0);
                    add_scaled(&mut z, &zs[k], c);
                }
                add_product(&mut yz, &ys[j], &z);
            }
            add_product(&mut total, &xs[i], &yz);
        }
        total
    }
}

/// 1, v, v^2, ..., v^n.
fn powers(v: f64, n: usize) -> Univariate {
    let mut out = [0.0; MAX_ORDER + 1];
    out[0] = 1.0;
    for i in 1..=n {
        out[i] = out[i - 1] * v;
    }
    out
}

/// (o + t d)^i as polynomials in t, for i = 0 to n.
fn binomial_powers(o: f64, d: f64, n: usize) -> [Univariate; MAX_ORDER + 1] {
    let mut out = [[0.0; MAX_ORDER + 1]; MAX_ORDER + 1];
    out[0][0] = 1.0;
    for i in 1..=n {
        let (before, rest) = out.split_at_mut(i);
        let (prev, next) = (&before[i - 1], &mut rest[0]);
        for m in 0..=i {
            let from_o = if m < i { prev[m] * o } else { 0.0 };
            let from_d = if m > 0 { prev[m - 1] * d } else { 0.0 };
            next[m] = from_o + from_d;
        }
    }
    out
}

fn add_scaled(acc: &mut Univariate, a: &Univariate, c: f64) {
    if c != 0.0 {
        acc.iter_mut().zip(a).for_each(|(s, &v)| *s += c * v);
    }
}

/// acc += a * b, truncated at degree [`MAX_ORDER`] (the caller's degrees never exceed it).
fn add_product(acc: &mut Univariate, a: &Univariate, b: &Univariate) {
    for (i, &ai) in a.iter().enumerate().filter(|(_, ai)| **ai != 0.0) {
        for (j, &bj) in b[..=MAX_ORDER - i].iter().enumerate() {
            acc[i + j] += ai * bj;
        }
    }
}

#[cfg(test)]
mod tests;
