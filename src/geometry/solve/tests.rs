use super::{MAX_DEGREE, SmallRoots, roots_in};
use crate::geometry::testkit::Rng;

/// The coefficients (highest first) of `scale * prod (t - r_i)`.
fn from_roots(roots: &[f64], scale: f64) -> Vec<f64> {
    let mut c = vec![scale];
    for &r in roots {
        let mut next = c.clone();
        next.push(0.0);
        for (i, &ci) in c.iter().enumerate() {
            next[i + 1] -= r * ci;
        }
        c = next;
    }
    c
}

/// Multiplies two polynomials given highest first.
fn times(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, &x) in a.iter().enumerate() {
        for (j, &y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

fn solve(c: &[f64], lo: f64, hi: f64) -> Vec<f64> {
    let mut out = SmallRoots::new();
    roots_in(c, lo, hi, &mut out);
    out.as_slice().to_vec()
}

/// `a + b` as an unevaluated sum (Knuth's TwoSum).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// p(x) in about twice double precision (compensated Horner with fused multiply-adds),
/// so its sign is right except within a few units of the last place of a root.
fn eval_accurate(c: &[f64], x: f64) -> f64 {
    let (mut hi, mut lo): (f64, f64) = (c[0], 0.0);
    for &ci in &c[1..] {
        let p = hi * x;
        let pe = hi.mul_add(x, -p);
        let (s, se) = two_sum(p, ci);
        hi = s;
        lo = lo.mul_add(x, pe + se);
    }
    hi + lo
}

/// Σ |c_i| |x|^i: the size of the terms whose rounding limits any evaluation at `x`.
fn magnitude(c: &[f64], x: f64) -> f64 {
    c.iter().fold(0.0, |acc, &ci| acc * x.abs() + ci.abs())
}

/// The slope of the polynomial at `x`.
fn slope(c: &[f64], x: f64) -> f64 {
    let n = c.len() - 1;
    c[..n].iter().enumerate().fold(0.0, |acc, (i, &ci)| acc * x + ci * (n - i) as f64)
}

/// Backward stability: `x` is an exact root of the polynomial with every coefficient
/// changed by at most `k` roundings (its accurate value is that small).
fn assert_accurate_root(c: &[f64], x: f64, k: f64) {
    let residual = eval_accurate(c, x).abs();
    let allowed = k * f64::EPSILON * magnitude(c, x);
    assert!(residual <= allowed, "{x} is not a root of {c:?}: |p| = {residual:e} > {allowed:e}");
}

/// Forward error: a simple root `r` of the exact polynomial moves by at most about
/// cond * eps when its coefficients are rounded, cond = Σ|c_i||r|^i / |p'(r)|.
fn root_tolerance(c: &[f64], r: f64) -> f64 {
    64.0 * f64::EPSILON * magnitude(c, r) / slope(c, r).abs() + 1e-300
}

fn assert_close(found: &[f64], expected: &[f64], tol: f64) {
    assert_eq!(found.len(), expected.len(), "found {found:?}, expected {expected:?}");
    for (f, e) in found.iter().zip(expected) {
        assert!((f - e).abs() <= tol * e.abs().max(1.0), "found {found:?}, expected {expected:?} (tol {tol})");
    }
}

#[test]
fn linear_and_quadratic_closed_forms() {
    assert_close(&solve(&[2.0, -3.0], -10.0, 10.0), &[1.5], 0.0);
    assert_close(&solve(&[1.0, -3.0, 2.0], -10.0, 10.0), &[1.0, 2.0], 1e-16);
    assert_close(&solve(&[1.0, 0.0, 1.0], -10.0, 10.0), &[], 0.0);
    // A tangent ray: the double root is listed twice.
    assert_close(&solve(&[1.0, -2.0, 1.0], -10.0, 10.0), &[1.0, 1.0], 0.0);
    // Cancellation-free: the small root of t^2 - 1e8 t + 1 is 1e-8 to full precision.
    assert_close(&solve(&[1.0, -1e8, 1.0], 0.0, 1.0), &[1e-8], 1e-15);
}

#[test]
fn leading_zeros_lower_the_degree() {
    assert_close(&solve(&[0.0, 0.0, 1.0, -3.0, 2.0], -10.0, 10.0), &[1.0, 2.0], 1e-16);
    assert_close(&solve(&[0.0, 0.0, 0.0, 2.0, -1.0], -10.0, 10.0), &[0.5], 0.0);
    // A leading term that is rounding noise only adds a root far outside the interval.
    assert_close(&solve(&[1e-30, 1.0, -3.0, 2.0], 0.0, 10.0), &[1.0, 2.0], 1e-15);
    assert_close(&solve(&[1e-300, 0.0, 1.0, -6.0, 11.0, -6.0], 0.0, 1e7), &[1.0, 2.0, 3.0], 1e-14);
    assert!(solve(&[0.0, 0.0, 5.0], -1.0, 1.0).is_empty());
    assert!(solve(&[0.0; 6], -1.0, 1.0).is_empty());
    assert!(solve(&[], -1.0, 1.0).is_empty());
}

#[test]
fn bad_input_gives_no_roots() {
    assert!(solve(&[1.0, f64::NAN, 1.0, 0.0], -1.0, 1.0).is_empty());
    assert!(solve(&[1.0, 0.0, f64::INFINITY, 0.0], -1.0, 1.0).is_empty());
    assert!(solve(&[1.0, 0.0, -1.0, 0.0], 1.0, -1.0).is_empty());
    assert!(solve(&[1.0, 0.0, -1.0, 0.0], f64::NAN, 1.0).is_empty());
    assert!(solve(&[1.0; MAX_DEGREE + 2], -1.0, 1.0).is_empty());
    // Infinite ends are allowed.
    assert_close(
        &solve(&from_roots(&[-3.0, 1.0, 4.0], 1.0), f64::NEG_INFINITY, f64::INFINITY),
        &[-3.0, 1.0, 4.0],
        1e-15,
    );
}

#[test]
fn distinct_roots_of_every_degree() {
    let all = [-0.75, -0.5, 0.125, 0.25, 1.0, 2.0, 3.5];
    for n in 3..=MAX_DEGREE {
        let c = from_roots(&all[..n], 1.0);
        let found = solve(&c, -10.0, 10.0);
        assert_close(&found, &all[..n], 1e-14);
        found.iter().for_each(|&x| assert_accurate_root(&c, x, 8.0));
    }
}

#[test]
fn interval_selects_roots() {
    let c = from_roots(&[-2.0, -1.0, 1.0, 2.0, 3.0], 1.0);
    assert_close(&solve(&c, 0.0, 2.5), &[1.0, 2.0], 1e-15);
    assert_close(&solve(&c, -1.5, -0.5), &[-1.0], 1e-15);
    assert_close(&solve(&c, 3.5, 100.0), &[], 0.0);
}

#[test]
fn multiple_roots_report_their_parity() {
    // Double roots are touches (listed twice), a triple root is a crossing (once).
    let double = from_roots(&[1.0, 1.0, 3.0], 1.0);
    assert_close(&solve(&double, -10.0, 10.0), &[1.0, 1.0, 3.0], 1e-7);
    let two_doubles = from_roots(&[-2.0, -2.0, 1.0, 1.0, 5.0], 1.0);
    assert_close(&solve(&two_doubles, -10.0, 10.0), &[-2.0, -2.0, 1.0, 1.0, 5.0], 1e-7);
    let triple = from_roots(&[0.5, 0.5, 0.5, -1.0], 1.0);
    assert_close(&solve(&triple, -10.0, 10.0), &[-1.0, 0.5], 1e-5);
    let quadruple = from_roots(&[2.0, 2.0, 2.0, 2.0, -1.0], 1.0);
    assert_close(&solve(&quadruple, -10.0, 10.0), &[-1.0, 2.0, 2.0], 1e-3);
    // t^5: a root of multiplicity five at zero, a crossing.
    assert_close(&solve(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0], -1.0, 1.0), &[0.0], 0.0);
    assert_close(&solve(&[1.0, 0.0, 0.0, 0.0, 0.0], -1.0, 1.0), &[0.0, 0.0], 0.0);
}

#[test]
fn clustered_roots_are_separated() {
    let roots = [1.0, 1.0 + 1e-4, 1.0 + 2e-4, 3.0];
    let c = from_roots(&roots, 1.0);
    let found = solve(&c, 0.0, 10.0);
    for (f, r) in found.iter().zip(roots) {
        assert!((f - r).abs() <= root_tolerance(&c, r), "{found:?}");
    }
    found.iter().for_each(|&x| assert_accurate_root(&c, x, 8.0));
    // A near-tangent ray: two roots 1e-6 apart.
    let graze = from_roots(&[0.5, 0.5 + 1e-6, 2.0, -1.0], 1.0);
    let found = solve(&graze, -5.0, 5.0);
    assert_close(&found, &[-1.0, 0.5, 0.5 + 1e-6, 2.0], 1e-9);
    found.iter().for_each(|&x| assert_accurate_root(&graze, x, 8.0));
}

#[test]
fn wide_dynamic_range_of_roots_and_coefficients() {
    let roots = [1e-3, 1.0, 1e3, 1e6];
    let found = solve(&from_roots(&roots, 1.0), 0.0, 1e7);
    assert_close(&found, &roots, 1e-12);
    for scale in [1e-200, 1e-20, 1e20, 1e200] {
        let c = from_roots(&[-0.25, 0.5, 0.75, 4.0], scale);
        assert_close(&solve(&c, -10.0, 10.0), &[-0.25, 0.5, 0.75, 4.0], 1e-14);
    }
    // Roots of very different size in the variable itself.
    let tiny = [1e-9, 2e-9, 3e-9];
    let found = solve(&from_roots(&tiny, 1.0), 0.0, 1.0);
    assert_eq!(found.len(), 3);
    for (f, e) in found.iter().zip(tiny) {
        assert!((f - e).abs() <= 1e-12 * e, "{found:?}");
    }
}

#[test]
fn complex_pairs_are_not_roots() {
    // (t^2 + 1)(t^2 - 2t + 1.0001)(t - 0.5): one real root; the near-real pair at
    // 1 +- 0.01i is a near miss.
    let c = times(&times(&[1.0, 0.0, 1.0], &[1.0, -2.0, 1.0001]), &[1.0, -0.5]);
    assert_close(&solve(&c, -10.0, 10.0), &[0.5], 1e-14);
}

/// A random polynomial: real roots spread over [-1, 1] (at least `gap` apart), a
/// complex pair or two, and a random overall scale.
fn random_case(rng: &mut Rng, gap: f64) -> (Vec<f64>, Vec<f64>) {
    let real = rng.next_u64() as usize % 4 + 1;
    let pairs = rng.next_u64() as usize % 2 + usize::from(real < 3);
    let mut roots: Vec<f64> = Vec::new();
    while roots.len() < real {
        let r = rng.range(-1.0, 1.0);
        if roots.iter().all(|&x| (x - r).abs() > gap) {
            roots.push(r);
        }
    }
    roots.sort_by(f64::total_cmp);
    let mut c = from_roots(&roots, rng.range(0.1, 10.0) * 10f64.powi(rng.range(-8.0, 8.0) as i32));
    for _ in 0..pairs {
        let (re, im) = (rng.range(-1.0, 1.0), rng.range(0.01, 1.0));
        c = times(&c, &[1.0, -2.0 * re, re * re + im * im]);
    }
    (c, roots)
}

#[test]
fn random_polynomials_find_every_real_root() {
    let mut rng = Rng::new(7);
    let mut worst: f64 = 0.0;
    for _ in 0..20000 {
        let (c, roots) = random_case(&mut rng, 1e-3);
        let found = solve(&c, -2.0, 2.0);
        assert_eq!(found.len(), roots.len(), "{c:?}: found {found:?}, expected {roots:?}");
        for (&f, &r) in found.iter().zip(&roots) {
            let tol = root_tolerance(&c, r);
            assert!((f - r).abs() <= tol, "{c:?}: found {f}, expected {r} (tolerance {tol:e})");
            worst = worst.max((f - r).abs() / tol);
            assert_accurate_root(&c, f, 16.0);
        }
    }
    assert!(worst <= 1.0, "worst root error {worst} tolerances");
}

#[test]
fn random_double_roots_keep_parity() {
    let mut rng = Rng::new(11);
    for _ in 0..10000 {
        let (c, roots) = random_case(&mut rng, 1e-2);
        if c.len() > MAX_DEGREE - 1 {
            continue;
        }
        // An exactly representable double root, so its factor is exact.
        let d = (rng.range(-1.0, 1.0) * 64.0).round() / 64.0;
        if roots.iter().any(|r| (r - d).abs() < 1e-2) {
            continue;
        }
        let c = times(&c, &[1.0, -2.0 * d, d * d]);
        let found = solve(&c, -2.0, 2.0);
        // The double root may split into two close real roots or vanish into a complex
        // pair when the coefficients round; either way it adds an even number. A touch
        // is only located to about the square root of the rounding.
        let near_d = found.iter().filter(|f| (**f - d).abs() < 1e-5).count();
        assert!(near_d % 2 == 0, "double root {d} of {c:?}: {found:?}");
        assert_eq!(found.len() - near_d, roots.len(), "{c:?}: found {found:?}, expected {roots:?} and {d} twice");
        for f in found.iter().filter(|f| (**f - d).abs() >= 1e-5) {
            assert_accurate_root(&c, *f, 16.0);
        }
    }
}

#[test]
fn parity_matches_the_sign_change_across_the_interval() {
    let mut rng = Rng::new(3);
    for _ in 0..20000 {
        let n = rng.next_u64() as usize % 5 + 3;
        let c: Vec<f64> = (0..=n).map(|_| rng.range(-1.0, 1.0)).collect();
        let (lo, hi) = (rng.range(-3.0, 0.0), rng.range(0.0, 3.0));
        let found = solve(&c, lo, hi);
        let (a, b) = (eval_accurate(&c, lo), eval_accurate(&c, hi));
        assert_eq!(found.len() % 2 == 1, (a > 0.0) != (b > 0.0), "{c:?} on [{lo}, {hi}]: {found:?}");
        for &x in &found {
            assert!((lo..=hi).contains(&x));
        }
    }
}
