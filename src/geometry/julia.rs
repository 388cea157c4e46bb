//! `julia_fractal { <c> [quaternion|hypercomplex] [function] [max_iteration N]
//! [precision P] [slice <n>, d] }`: a 3D slice of a 4D Julia set.
//!
//! A point `p` of 3D space is lifted onto the slice, the hyperplane `n . h = d` (with
//! `n` made unit length), as `h0 = <p.x, p.y, p.z, w>` with the `w` that puts it there.
//! It is inside when its orbit `h(k+1) = f(h(k)) + c` stays within the escape sphere
//! for `max_iteration - 1` steps: of radius `1 + |c|` (`|h|^2 <= (1 + |c|)^2`) with
//! quaternions, of radius 4 (`|h|^2 <= 16`) with hypercomplex numbers. That is where
//! POV-Ray's surfaces lie: measured at its hit points (read from a pigment that
//! encodes the coordinates), which sit on those spheres' preimages whatever `c`,
//! `max_iteration` and `precision` are.
//!
//! Quaternions (`ij = k`, `jk = i`, `ki = j`, `ii = jj = kk = -1`) take `sqr` and `cube`.
//! Hypercomplex numbers (`ij = ji = k`, `ii = jj = -1`, `kk = 1`) are commutative, and
//! split into a pair of complex numbers, `(a + d) + (b - c)i` and `(a - d) + (b + c)i`
//! for `a + bi + cj + dk`, on which every function acts separately: that is how the
//! complex functions (`exp`, `sin`, `pwr`, ...) extend to them. The norm is then
//! half the sum of the two complex norms.
//!
//! A ray is followed through the bounding sphere in steps of `1 / precision` (in
//! object units), testing each sample; where the state changes, bisection finds the
//! boundary, and the crossing is put on its outside. The normal is the gradient of
//! `|h(max_iteration)|^2`, one step further than the inside test goes; it is carried
//! along the iteration by its derivatives (forward differentiation), and seen through
//! the slice. That is POV-Ray's normal too, measured at its hit points by lighting
//! them from six directions.

use glam::{DVec3, DVec4};

use super::crossing::{Param, ShapeParamError, check_finite};
use super::{Aabb, Crossing, Interval, Ray, solve_quadratic};

/// The 4D algebra the orbit is computed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Algebra {
    Quaternion,
    Hypercomplex,
}

/// The function `f` of `h(k+1) = f(h(k)) + c`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JuliaFn {
    Sqr,
    Cube,
    Exp,
    Reciprocal,
    Sin,
    Asin,
    Sinh,
    Asinh,
    Cos,
    Acos,
    Cosh,
    Acosh,
    Tan,
    Atan,
    Tanh,
    Atanh,
    Ln,
    /// `h` to the complex power `x + iy`.
    Pwr(f64, f64),
}

impl JuliaFn {
    /// Whether quaternions can use it (only the powers can).
    pub fn quaternion(self) -> bool {
        matches!(self, JuliaFn::Sqr | JuliaFn::Cube)
    }
}

/// The most samples along one ray (a million: precision 20 over a sphere of radius
/// 25,000).
const MAX_STEPS: f64 = 1e6;

/// The hypercomplex escape test: `|h|^2` above this.
const BAILOUT: f64 = 16.0;

/// Where the normal's orbit stops, well short of overflowing.
const FAR: f64 = 1e100;

/// What the scene says about a julia fractal.
#[derive(Clone, Debug, PartialEq)]
pub struct JuliaParams {
    pub c: DVec4,
    pub algebra: Algebra,
    pub function: JuliaFn,
    pub max_iteration: u32,
    pub precision: f64,
    pub slice: DVec4,
    pub distance: f64,
}

impl Default for JuliaParams {
    /// POV-Ray's defaults, with `c` zero.
    fn default() -> JuliaParams {
        JuliaParams {
            c: DVec4::ZERO,
            algebra: Algebra::Quaternion,
            function: JuliaFn::Sqr,
            max_iteration: 20,
            precision: 20.0,
            slice: DVec4::W,
            distance: 0.0,
        }
    }
}

/// A julia fractal, ready to trace.
#[derive(Clone, Debug, PartialEq)]
pub struct Julia {
    pub params: JuliaParams,
    /// The unit slice normal.
    n: DVec4,
    /// The bounding sphere's radius, about the origin.
    radius: f64,
    /// The escape test: `|h|^2` above this.
    bailout: f64,
}

impl Julia {
    /// Checks the parameters: a slice normal with a fourth component, whole iterations,
    /// and a function the algebra has. `precision` below 1 is taken as 1.
    pub fn new(mut params: JuliaParams) -> Result<Julia, ShapeParamError> {
        let c = params.c;
        let s = params.slice;
        check_finite(&[
            (Param::Named("julia parameter"), c.x),
            (Param::Named("julia parameter"), c.y),
            (Param::Named("julia parameter"), c.z),
            (Param::Named("julia parameter"), c.w),
            (Param::Named("slice normal"), s.x),
            (Param::Named("slice normal"), s.y),
            (Param::Named("slice normal"), s.z),
            (Param::Named("slice normal"), s.w),
            (Param::Named("slice distance"), params.distance),
            (Param::Named("precision"), params.precision),
        ])?;
        let n = s.try_normalize().ok_or(ShapeParamError::ZeroVector { param: Param::Named("slice normal") })?;
        if n.w.abs() < 1e-12 {
            return Err(ShapeParamError::SliceWithoutW);
        }
        if params.max_iteration == 0 {
            return Err(ShapeParamError::NotPositive { param: Param::Named("max_iteration"), value: 0.0 });
        }
        if params.algebra == Algebra::Quaternion && !params.function.quaternion() {
            return Err(ShapeParamError::QuaternionFunction);
        }
        params.precision = params.precision.max(1.0);
        let radius = bounding_radius(&params);
        let bailout = bailout(&params);
        Ok(Julia { params, n, radius, bailout })
    }

    pub fn bounds(&self) -> Option<Aabb> {
        Some(Aabb::new(DVec3::splat(-self.radius), DVec3::splat(self.radius)))
    }

    /// The 4D point of the slice above `p`.
    fn lift(&self, p: DVec3) -> DVec4 {
        let n = self.n;
        let w = (self.params.distance - n.truncate().dot(p)) / n.w;
        p.extend(w)
    }

    /// How many steps of the orbit are tested (see the module docs).
    fn steps(&self) -> u32 {
        self.params.max_iteration - 1
    }

    /// Whether the orbit of `p` stays bounded for its steps.
    pub fn inside(&self, p: DVec3) -> bool {
        if p.length_squared() > self.radius * self.radius {
            return false;
        }
        let h = self.lift(p);
        match self.params.algebra {
            Algebra::Quaternion => self.quaternion_orbit(h),
            Algebra::Hypercomplex => self.hypercomplex_orbit(h),
        }
    }

    fn quaternion_orbit(&self, mut h: DVec4) -> bool {
        let c = self.params.c;
        let cube = self.params.function == JuliaFn::Cube;
        for _ in 0..self.steps() {
            let sq = qsqr(h);
            h = if cube { qmul(h, sq) } else { sq } + c;
            if h.length_squared() > self.bailout {
                return false;
            }
        }
        true
    }

    fn hypercomplex_orbit(&self, h: DVec4) -> bool {
        let (mut a, mut b) = split(h);
        let (ca, cb) = split(self.params.c);
        let f = self.params.function;
        for _ in 0..self.steps() {
            a = apply(f, a) + ca;
            b = apply(f, b) + cb;
            let norm = 0.5 * (a.norm2() + b.norm2());
            // A function can overflow (exp of a large number): that has escaped too.
            if norm.is_nan() || norm > self.bailout {
                return false;
            }
        }
        true
    }

    /// The outward normal at `p`: the gradient of `|h(N)|^2` (see the module docs).
    pub fn normal(&self, p: DVec3) -> DVec3 {
        let h = self.lift(p);
        // d h0 / d(x, y, z): along the axes, with w following the slice.
        let n = self.n;
        let dirs = [
            DVec4::new(1.0, 0.0, 0.0, -n.x / n.w),
            DVec4::new(0.0, 1.0, 0.0, -n.y / n.w),
            DVec4::new(0.0, 0.0, 1.0, -n.z / n.w),
        ];
        let g = match self.params.algebra {
            Algebra::Quaternion => self.quaternion_gradient(h, dirs),
            Algebra::Hypercomplex => self.hypercomplex_gradient(h, dirs),
        };
        if g.is_finite() && g != DVec3::ZERO { g } else { p }
    }

    fn quaternion_gradient(&self, mut h: DVec4, mut d: [DVec4; 3]) -> DVec3 {
        let c = self.params.c;
        let cube = self.params.function == JuliaFn::Cube;
        for _ in 0..self.params.max_iteration {
            let sq = qsqr(h);
            for dk in &mut d {
                *dk = if cube {
                    qmul(*dk, sq) + qmul(qmul(h, *dk), h) + qmul(sq, *dk)
                } else {
                    qmul(h, *dk) + qmul(*dk, h)
                };
            }
            h = if cube { qmul(h, sq) } else { sq } + c;
            rescale(&mut d);
            if h.is_nan() || h.length_squared() > FAR {
                break;
            }
        }
        DVec3::new(h.dot(d[0]), h.dot(d[1]), h.dot(d[2]))
    }

    fn hypercomplex_gradient(&self, h: DVec4, dirs: [DVec4; 3]) -> DVec3 {
        let (mut a, mut b) = split(h);
        let (ca, cb) = split(self.params.c);
        let mut da = dirs.map(|v| split(v).0);
        let mut db = dirs.map(|v| split(v).1);
        let f = self.params.function;
        for _ in 0..self.params.max_iteration {
            let (sa, sb) = (slope(f, a), slope(f, b));
            for k in 0..3 {
                da[k] = sa * da[k];
                db[k] = sb * db[k];
            }
            a = apply(f, a) + ca;
            b = apply(f, b) + cb;
            let big = da.iter().chain(&db).fold(0.0_f64, |m, z| m.max(z.re.abs()).max(z.im.abs()));
            if big > 1e100 {
                for z in da.iter_mut().chain(db.iter_mut()) {
                    *z = *z * Cx::new(1e-100, 0.0);
                }
            }
            let norm = 0.5 * (a.norm2() + b.norm2());
            if norm.is_nan() || norm > FAR {
                break;
            }
        }
        // d|h|^2 = d(|a|^2 + |b|^2) / 2, and d|z|^2 = 2 Re(conj(z) dz).
        let g = |k: usize| (a.conj() * da[k]).re + (b.conj() * db[k]).re;
        DVec3::new(g(0), g(1), g(2))
    }

    /// Every crossing within `range`, ascending, appended to `out`.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let (o, d) = (ray.origin, ray.dir);
        // Marched over a slightly larger sphere, so that it starts and ends outside even
        // where the set reaches the bounding sphere (the unit ball of `c = 0`).
        let r2 = (self.radius * (1.0 + 1e-9)).powi(2);
        let Some((t0, t1)) = solve_quadratic(d.length_squared(), o.dot(d), o.length_squared() - r2) else { return };
        let (start, end) = (t0.max(range.min), t1.min(range.max));
        if start.is_nan() || end.is_nan() || start >= end {
            return;
        }
        let step = 1.0 / (self.params.precision * d.length());
        // Counted steps: far from the origin `t + step` could round back to `t`.
        let n = ((end - start) / step).ceil().clamp(1.0, MAX_STEPS) as u64;
        let mut t = start;
        let mut was = self.inside(ray.at(t));
        for k in 1..=n {
            let next = if k == n { end } else { start + (end - start) * (k as f64 / n as f64) };
            let now = self.inside(ray.at(next));
            if now != was {
                let hit = self.boundary(ray, t, next, was);
                if range.surrounds(hit) {
                    self.push(out, ray, hit, now);
                }
                was = now;
            }
            t = next;
        }
    }

    /// The boundary between `a` (inside when `a_inside`) and `b`, by bisection, on its
    /// outside.
    fn boundary(&self, ray: &Ray, mut a: f64, mut b: f64, a_inside: bool) -> f64 {
        for _ in 0..48 {
            let m = 0.5 * (a + b);
            if m <= a.min(b) || m >= a.max(b) {
                break;
            }
            if self.inside(ray.at(m)) == a_inside {
                a = m;
            } else {
                b = m;
            }
        }
        if a_inside { b } else { a }
    }

    /// A crossing at `t`, its normal turned to agree with the ray entering or leaving.
    fn push(&self, out: &mut Vec<Crossing>, ray: &Ray, t: f64, entering: bool) {
        let mut normal = self.normal(ray.at(t));
        if (normal.dot(ray.dir) < 0.0) != entering {
            normal = -normal;
        }
        out.push(Crossing { t, normal });
    }
}

/// The escape radius, squared: `1 + |c|` but at most 2 for quaternions (POV-Ray's cap),
/// 4 for hypercomplex numbers. Beyond `1 + |c|` a quaternion orbit only grows
/// (`|h^2 + c| >= |h|^2 - |c| > |h|`, likewise for the cube), so it has escaped for good
/// there; with `|c| > 1` the cap also counts as escaped some orbits that would return.
fn bailout(p: &JuliaParams) -> f64 {
    match p.algebra {
        Algebra::Quaternion => quaternion_radius(p).powi(2),
        Algebra::Hypercomplex => BAILOUT,
    }
}

fn quaternion_radius(p: &JuliaParams) -> f64 {
    (1.0 + p.c.length()).min(2.0)
}

/// A sphere about the origin that holds the whole fractal. A quaternion point farther
/// than the escape radius has escaped before any step (see [`bailout`]). A hypercomplex
/// point farther than `sqrt(4 + |c|)` escapes at the first `sqr` step
/// (`|h^2 + c| >= |h|^2 - |c| > 4`, as a hypercomplex square is never smaller than the
/// square of the norm), and for `cube` beyond `cbrt(4 + |c|)`; other functions are kept
/// to the bailout sphere.
fn bounding_radius(p: &JuliaParams) -> f64 {
    let c = p.c.length();
    match (p.algebra, p.function) {
        (Algebra::Quaternion, _) => bailout(p).sqrt(),
        (_, JuliaFn::Sqr) => (4.0 + c).sqrt(),
        (_, JuliaFn::Cube) => (4.0 + c).cbrt().max(2.0),
        _ => BAILOUT.sqrt(),
    }
}

/// Scales three derivative vectors together when they grow huge, which keeps their
/// direction (all the normal needs).
fn rescale(d: &mut [DVec4; 3]) {
    let big = d.iter().fold(0.0_f64, |m, v| m.max(v.abs().max_element()));
    if big > 1e100 {
        for v in d {
            *v *= 1e-100;
        }
    }
}

/// The quaternion product `p q` (x is the real part).
fn qmul(p: DVec4, q: DVec4) -> DVec4 {
    DVec4::new(
        p.x * q.x - p.y * q.y - p.z * q.z - p.w * q.w,
        p.x * q.y + p.y * q.x + p.z * q.w - p.w * q.z,
        p.x * q.z - p.y * q.w + p.z * q.x + p.w * q.y,
        p.x * q.w + p.y * q.z - p.z * q.y + p.w * q.x,
    )
}

fn qsqr(h: DVec4) -> DVec4 {
    DVec4::new(h.x * h.x - h.y * h.y - h.z * h.z - h.w * h.w, 2.0 * h.x * h.y, 2.0 * h.x * h.z, 2.0 * h.x * h.w)
}

/// A complex number, for the hypercomplex functions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Cx {
    pub re: f64,
    pub im: f64,
}

impl Cx {
    pub const fn new(re: f64, im: f64) -> Cx {
        Cx { re, im }
    }
    const ONE: Cx = Cx::new(1.0, 0.0);
    const I: Cx = Cx::new(0.0, 1.0);
    fn norm2(self) -> f64 {
        self.re * self.re + self.im * self.im
    }
    fn conj(self) -> Cx {
        Cx::new(self.re, -self.im)
    }
    fn inv(self) -> Cx {
        let n = self.norm2();
        Cx::new(self.re / n, -self.im / n)
    }
    fn exp(self) -> Cx {
        let m = self.re.exp();
        Cx::new(m * self.im.cos(), m * self.im.sin())
    }
    fn ln(self) -> Cx {
        Cx::new(0.5 * self.norm2().ln(), self.im.atan2(self.re))
    }
    fn sqrt(self) -> Cx {
        let r = self.norm2().sqrt().sqrt();
        let a = 0.5 * self.im.atan2(self.re);
        Cx::new(r * a.cos(), r * a.sin())
    }
    fn sin(self) -> Cx {
        Cx::new(self.re.sin() * self.im.cosh(), self.re.cos() * self.im.sinh())
    }
    fn cos(self) -> Cx {
        Cx::new(self.re.cos() * self.im.cosh(), -self.re.sin() * self.im.sinh())
    }
    fn sinh(self) -> Cx {
        Cx::new(self.re.sinh() * self.im.cos(), self.re.cosh() * self.im.sin())
    }
    fn cosh(self) -> Cx {
        Cx::new(self.re.cosh() * self.im.cos(), self.re.sinh() * self.im.sin())
    }
}

impl std::ops::Add for Cx {
    type Output = Cx;
    fn add(self, o: Cx) -> Cx {
        Cx::new(self.re + o.re, self.im + o.im)
    }
}

impl std::ops::Sub for Cx {
    type Output = Cx;
    fn sub(self, o: Cx) -> Cx {
        Cx::new(self.re - o.re, self.im - o.im)
    }
}

impl std::ops::Mul for Cx {
    type Output = Cx;
    fn mul(self, o: Cx) -> Cx {
        Cx::new(self.re * o.re - self.im * o.im, self.re * o.im + self.im * o.re)
    }
}

impl std::ops::Div for Cx {
    type Output = Cx;
    fn div(self, o: Cx) -> Cx {
        let n = o.norm2();
        Cx::new((self.re * o.re + self.im * o.im) / n, (self.im * o.re - self.re * o.im) / n)
    }
}

/// The two complex numbers a hypercomplex number splits into (see the module docs).
fn split(h: DVec4) -> (Cx, Cx) {
    (Cx::new(h.x + h.w, h.y - h.z), Cx::new(h.x - h.w, h.y + h.z))
}

/// The inverse of [`split`].
#[cfg(test)]
fn join(a: Cx, b: Cx) -> DVec4 {
    DVec4::new(0.5 * (a.re + b.re), 0.5 * (a.im + b.im), 0.5 * (b.im - a.im), 0.5 * (a.re - b.re))
}

/// `f(z)` with the principal branches of the inverse functions.
fn apply(f: JuliaFn, z: Cx) -> Cx {
    let i = Cx::I;
    let one = Cx::ONE;
    match f {
        JuliaFn::Sqr => z * z,
        JuliaFn::Cube => z * z * z,
        JuliaFn::Exp => z.exp(),
        JuliaFn::Reciprocal => z.inv(),
        JuliaFn::Sin => z.sin(),
        JuliaFn::Asin => Cx::new(0.0, -1.0) * (i * z + (one - z * z).sqrt()).ln(),
        JuliaFn::Sinh => z.sinh(),
        JuliaFn::Asinh => (z + (z * z + one).sqrt()).ln(),
        JuliaFn::Cos => z.cos(),
        JuliaFn::Acos => Cx::new(0.0, -1.0) * (z + i * (one - z * z).sqrt()).ln(),
        JuliaFn::Cosh => z.cosh(),
        JuliaFn::Acosh => (z + (z + one).sqrt() * (z - one).sqrt()).ln(),
        JuliaFn::Tan => z.sin() / z.cos(),
        JuliaFn::Atan => Cx::new(0.0, 0.5) * ((one - i * z).ln() - (one + i * z).ln()),
        JuliaFn::Tanh => z.sinh() / z.cosh(),
        JuliaFn::Atanh => Cx::new(0.5, 0.0) * ((one + z).ln() - (one - z).ln()),
        JuliaFn::Ln => z.ln(),
        JuliaFn::Pwr(x, y) => (Cx::new(x, y) * z.ln()).exp(),
    }
}

/// `f'(z)`.
fn slope(f: JuliaFn, z: Cx) -> Cx {
    let one = Cx::ONE;
    match f {
        JuliaFn::Sqr => Cx::new(2.0, 0.0) * z,
        JuliaFn::Cube => Cx::new(3.0, 0.0) * z * z,
        JuliaFn::Exp => z.exp(),
        JuliaFn::Reciprocal => Cx::new(-1.0, 0.0) * (z * z).inv(),
        JuliaFn::Sin => z.cos(),
        JuliaFn::Asin => (one - z * z).sqrt().inv(),
        JuliaFn::Sinh => z.cosh(),
        JuliaFn::Asinh => (z * z + one).sqrt().inv(),
        JuliaFn::Cos => Cx::new(-1.0, 0.0) * z.sin(),
        JuliaFn::Acos => Cx::new(-1.0, 0.0) * (one - z * z).sqrt().inv(),
        JuliaFn::Cosh => z.sinh(),
        JuliaFn::Acosh => ((z + one).sqrt() * (z - one).sqrt()).inv(),
        JuliaFn::Tan => (z.cos() * z.cos()).inv(),
        JuliaFn::Atan => (one + z * z).inv(),
        JuliaFn::Tanh => (z.cosh() * z.cosh()).inv(),
        JuliaFn::Atanh => (one - z * z).inv(),
        JuliaFn::Ln => z.inv(),
        JuliaFn::Pwr(x, y) => {
            let p = Cx::new(x, y);
            p * ((p - one) * z.ln()).exp()
        }
    }
}

#[cfg(test)]
mod tests;
