//! Every POV-Ray 3.7 pattern as one closed enum, and its raw value at a point.
//!
//! ```pov
//! pigment { PATTERN [parameters] [modifiers] color_map { ... } }
//! ```
//!
//! [`Pattern::value`] is POV-Ray's raw value, before frequency, phase and wave; the block
//! patterns answer [`Pattern::block_index`] instead. Formulas are the manual's, with the details
//! it leaves open read back from POV-Ray 3.7 renders (`tools/pattern-probe/README.md`).

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use glam::DVec3;

use super::blocks::{self, fract};
use super::cellular::{self, Crackle};
use super::fractals::Fractal;
use super::noise::{NoiseGenerator, noise};
use super::turbulence::Turbulence;

/// A pattern and its own parameters (the modifiers shared by all patterns live in
/// [`super::spec::PatternSpec`]).
#[derive(Clone, Debug, PartialEq)]
pub enum Pattern {
    /// `agate [agate_turb T]`: banded noise; `turb` defaults to 1.
    Agate { turb: f64 },
    /// `aoi`: the angle between ray and normal; needs a [`PatternContext`].
    Aoi,
    /// `average`: the entries of its map averaged, the map's values being their weights.
    /// It has no value of its own (0).
    Average,
    /// `boxed`: `1 - min(1, max(|x|, |y|, |z|))`.
    Boxed,
    /// `bozo`: noise.
    Bozo,
    /// `brick [brick_size S] [mortar M]`: block pattern, 0 mortar, 1 brick. Size components
    /// should be > 0, mortar >= 0.
    Brick { size: DVec3, mortar: f64 },
    /// `bumps` as a pigment: noise, like bozo.
    Bumps,
    /// `cells`: a random value per unit cube.
    Cells,
    /// `checker`: block pattern of unit cubes, 2 entries.
    Checker,
    /// `crackle ...`.
    Crackle(Crackle),
    /// `cubic`: block pattern of six pyramids, 6 entries.
    Cubic,
    /// `cylindrical`: `1 - min(1, sqrt(x^2 + z^2))`.
    Cylindrical,
    /// `dents` as a pigment: the cube of the noise.
    Dents,
    /// `facets [coords C | size S]`: normal only (a POV-Ray pigment error); its value is 0.
    Facets(Facets),
    /// `gradient V`: `p . V / |V|`, wrapped when above 1; a zero vector gives 0.
    Gradient(DVec3),
    /// `granite`: six octaves of folded noise.
    Granite,
    /// `hexagon`: block pattern, 3 entries.
    Hexagon,
    /// `mandel`, `julia`, `magnet`.
    Fractal(Fractal),
    /// `leopard`: `((sin x + sin y + sin z) / 3)^2`.
    Leopard,
    /// `marble`: `x`, plus the x amount of a classic turbulence times `Turbulence()`.
    Marble,
    /// `onion`: `fract(|p|)`.
    Onion,
    /// `pavement ...`: one polyomino paving the xz plane.
    Pavement(super::pavement::Pavement),
    /// `planar`: `1 - min(1, |y|)`.
    Planar,
    /// `quilted [control0 C0] [control1 C1]` (both default 1, any finite values).
    Quilted { control0: f64, control1: f64 },
    /// `radial`: the angle about y, 0 at +x, 0.25 at -z.
    Radial,
    /// `ripples`: rings about the wave sources.
    Ripples,
    /// `spherical`: `1 - min(1, |p|)`.
    Spherical,
    /// `spiral1 N`: `z + r + N phi / 2 pi`, phi about z; any arm count.
    Spiral1(f64),
    /// `spiral2 N`: a spiral combined with rings, `tri(z + r + N phi / 2 pi) + tri(r)`.
    Spiral2(f64),
    /// `spotted`: noise, like bozo.
    Spotted,
    /// `slope { ... }`: the angle between the surface normal and a direction, optionally
    /// mixed with a gradient; needs a [`PatternContext`].
    Slope(Slope),
    /// `square`: block pattern, 4 entries.
    Square,
    /// `tiling N`: one of the 27 tilings of the xz plane, N in 1..=27 (others read as 1).
    Tiling(u32),
    /// `triangular`: block pattern, 6 entries.
    Triangular,
    /// `waves`: broader rings about the wave sources.
    Waves,
    /// `wood`: `sqrt(x^2 + y^2)`, with a classic turbulence folded in.
    Wood,
    /// `wrinkles` as a pigment: ten octaves of noise.
    Wrinkles,
    /// `function { ... }` of x, y and z; also `pigment_pattern { }`, the grey of a pigment.
    Function(ScalarFunction),
    /// No pattern: 0 everywhere. A `normal { bump_size 1.5 }` without a pattern holds it,
    /// and tilts nothing.
    Plain,
    /// `object { OBJECT A, B }`: block pattern, 2 entries, A outside the object and B
    /// inside.
    Object(InsideTest),
    /// `image_pattern { ... }`, and the image of an `image_map` or a `bump_map`.
    Image(super::image::ImageMap),
}

/// A closure of the point, type-erased so that patterns depend neither on the function
/// language nor on the scene. Two are equal only if they are the same closure.
#[derive(Clone)]
pub struct PointClosure<R>(pub std::sync::Arc<dyn Fn(DVec3) -> R + Send + Sync>);

/// A user function (or a pigment's grey) as a pattern.
pub type ScalarFunction = PointClosure<f64>;

/// Whether a point is inside an object, for the `object` pattern.
pub type InsideTest = PointClosure<bool>;

impl<R> std::fmt::Debug for PointClosure<R> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("closure")
    }
}

impl<R> PartialEq for PointClosure<R> {
    fn eq(&self, other: &PointClosure<R>) -> bool {
        std::sync::Arc::ptr_eq(&self.0, &other.0)
    }
}

/// The two forms of `facets` (see [`super::normals::facets_size`] and
/// [`super::normals::facets_coords`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Facets {
    /// `facets size S` (the default form, S = 0.1): facets on curved surfaces. S > 0.
    Size(f64),
    /// `facets coords C`: facets the size of crackle cells scaled by C. C != 0.
    Coords(f64),
}

/// What a `turbulence` outside any `warp` does to a pattern, as measured with POV-Ray 3.7 by
/// comparing `P turbulence T` with `P warp { turbulence T }` and with the formulas below.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClassicTurbulence {
    /// Most patterns: exactly a turbulence warp applied first in pattern space, i.e. after all
    /// the pattern's transformations and warps (bit-identical renders).
    Displace,
    /// marble (`x + T.x Turbulence(p)`) and wood (x and y bent by `sin(2 pi (p + DTurbulence)
    /// T)`): the point does not move; the pattern folds the turbulence into its formula.
    BuiltIn,
    /// agate and the spirals: the point moves as for [`ClassicTurbulence::Displace`], and the
    /// pattern then also reads the turbulence at the moved point: agate its octaves, omega and
    /// lambda (the amount being `agate_turb`), the spirals `T.x Turbulence(p)` (spiral1 with a
    /// y-only amount equals the warp exactly; with `<0.01, 0, 0>` the displacement plus the
    /// built-in term matches POV-Ray to 6e-5).
    DisplaceAndBuiltIn,
}

/// The surface information `aoi` and `slope` need.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatternContext {
    /// The unit surface normal in world space, turned to face the ray and perturbed by the
    /// texture's own `normal` (measured: a plane seen from its back gives 1 head-on, like
    /// its front, and `bumps` change a slope).
    pub normal: DVec3,
    /// The unit ray direction.
    pub ray_dir: DVec3,
    /// The surface point in world space (`slope { point_at P }` aims from it).
    pub point: DVec3,
    /// The surface coordinates `(u, v, 0)` there, where a `uv_mapping`ed pattern is
    /// evaluated instead of at `point`.
    pub uv: DVec3,
}

/// `slope { <Direction> [, Lo, Hi] [altitude <A> [, Lo_alt, Hi_alt]] }` or
/// `slope { point_at <P> [, Lo, Hi] }`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slope {
    pub towards: SlopeTowards,
    /// The slope that gives 0 and the one that gives 1 (default 0 and 1).
    pub range: (f64, f64),
    /// The gradient mixed in, weighted by the two vectors' lengths.
    pub altitude: Option<Altitude>,
}

/// What a slope measures the normal against.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SlopeTowards {
    /// A fixed world direction, unit, and the length it was written with (its weight).
    Direction(DVec3, f64),
    /// The direction from the surface point to a world point.
    Point(DVec3),
}

/// A slope's gradient part: the pattern-space point along a unit direction, from `range.0`
/// (0) to `range.1` (1), weighted by `weight`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Altitude {
    pub direction: DVec3,
    pub weight: f64,
    pub range: (f64, f64),
}

/// The shared settings some patterns read while computing their value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatternEnv {
    /// `noise_generator`.
    pub generator: NoiseGenerator,
    /// A `turbulence` written directly in the pattern, for the patterns that fold it in.
    pub classic_turbulence: Option<Turbulence>,
    /// The pattern's frequency and phase, which ripples and waves also use inside.
    pub frequency: f64,
    /// See `frequency`.
    pub phase: f64,
    /// `global_settings { number_of_waves N }` (default 10); 0 acts as 1.
    pub number_of_waves: u32,
    /// Surface information for `aoi`; without it aoi gives 0.5.
    pub context: Option<PatternContext>,
}

impl Default for PatternEnv {
    fn default() -> Self {
        PatternEnv {
            generator: NoiseGenerator::default(),
            classic_turbulence: None,
            frequency: 1.0,
            phase: 0.0,
            number_of_waves: 10,
            context: None,
        }
    }
}

impl Pattern {
    /// The number of list entries of a block pattern, or `None` for a continuous pattern.
    pub fn block_count(&self) -> Option<usize> {
        match self {
            Pattern::Checker | Pattern::Brick { .. } | Pattern::Object(_) => Some(2),
            Pattern::Hexagon => Some(3),
            Pattern::Square => Some(4),
            Pattern::Triangular | Pattern::Cubic => Some(6),
            _ => None,
        }
    }

    /// The list entry a block pattern picks at `p`; 0 for continuous patterns.
    pub fn block_index(&self, p: DVec3) -> usize {
        match self {
            Pattern::Checker => blocks::checker(p),
            Pattern::Object(inside) => usize::from((inside.0)(p)),
            Pattern::Brick { size, mortar } => blocks::brick(p, *size, *mortar),
            Pattern::Hexagon => blocks::hexagon(p),
            Pattern::Square => blocks::square(p),
            Pattern::Triangular => blocks::triangular(p),
            Pattern::Cubic => blocks::cubic(p),
            // A material map: the texel's index (interpolated first, as in POV-Ray).
            Pattern::Image(m) => m.value(p).max(0.0) as usize,
            _ => 0,
        }
    }

    /// The wave POV-Ray uses when none is written: triangle for marble, wood and the spirals.
    pub fn default_wave(&self) -> super::wave::Wave {
        match self {
            Pattern::Marble | Pattern::Wood | Pattern::Spiral1(_) | Pattern::Spiral2(_) => super::wave::Wave::Triangle,
            _ => super::wave::Wave::Ramp,
        }
    }

    /// How a `turbulence` written directly in the pattern block acts (measured, see
    /// [`ClassicTurbulence`]).
    pub fn classic_turbulence(&self) -> ClassicTurbulence {
        match self {
            Pattern::Marble | Pattern::Wood => ClassicTurbulence::BuiltIn,
            Pattern::Agate { .. } | Pattern::Spiral1(_) | Pattern::Spiral2(_) => ClassicTurbulence::DisplaceAndBuiltIn,
            _ => ClassicTurbulence::Displace,
        }
    }

    /// Whether the pattern's own formula reads a classic turbulence (marble, wood, agate and
    /// the spirals); see [`Pattern::classic_turbulence`] for whether the point moves as well.
    pub fn uses_classic_turbulence(&self) -> bool {
        self.classic_turbulence() != ClassicTurbulence::Displace
    }

    /// The raw value with default settings (noise generator 2, no classic turbulence).
    pub fn value(&self, p: DVec3) -> f64 {
        self.value_in(p, &PatternEnv::default())
    }

    /// The raw value: for block patterns, the index as a float.
    pub fn value_in(&self, p: DVec3, env: &PatternEnv) -> f64 {
        let g = env.generator;
        match self {
            Pattern::Agate { turb } => agate(p, *turb, env),
            Pattern::Aoi => env.context.map_or(0.5, aoi),
            Pattern::Slope(slope) => slope_value(slope, p, env.context),
            Pattern::Plain => 0.0,
            Pattern::Average => 0.0,
            Pattern::Boxed => 1.0 - p.abs().max_element().min(1.0),
            Pattern::Bozo | Pattern::Bumps | Pattern::Spotted => noise(p, g),
            Pattern::Cells => cellular::cells(p),
            Pattern::Crackle(c) => c.value(p, g),
            Pattern::Cylindrical => 1.0 - (p.x * p.x + p.z * p.z).sqrt().min(1.0),
            Pattern::Dents => noise(p, g).powi(3),
            Pattern::Facets(_) => 0.0,
            Pattern::Gradient(v) => gradient(p, *v),
            Pattern::Granite => granite(p, g),
            Pattern::Fractal(f) => f.value(p),
            Pattern::Leopard => ((p.x.sin() + p.y.sin() + p.z.sin()) / 3.0).powi(2),
            Pattern::Marble => p.x + classic_scalar(p, env, |t| t.amount.x),
            Pattern::Onion => fract(p.length()),
            Pattern::Pavement(pavement) => pavement.value(p),
            Pattern::Planar => 1.0 - p.y.abs().min(1.0),
            Pattern::Quilted { control0, control1 } => quilted(p, *control0, *control1),
            Pattern::Radial => radial(p),
            Pattern::Ripples => super::waves::ripples(p, env),
            Pattern::Spherical => 1.0 - p.length().min(1.0),
            Pattern::Spiral1(arms) => spiral1(p, *arms) + classic_scalar(p, env, |t| t.amount.x),
            Pattern::Spiral2(arms) => spiral2(p, *arms) + classic_scalar(p, env, |t| t.amount.x),
            Pattern::Tiling(n) => super::tiling::tiling(*n, p),
            Pattern::Waves => super::waves::waves(p, env),
            Pattern::Wood => wood(p, env),
            Pattern::Wrinkles => wrinkles(p, g),
            // As POV-Ray gives it: values above 1 wrap here (2 gives 0, 1 stays 1), negative
            // ones in the pipeline, like `gradient`'s.
            Pattern::Image(m) => m.value(p),
            Pattern::Function(f) => {
                let v = (f.0)(p);
                if v > 1.0 { fract(v) } else { v }
            }
            _ => self.block_index(p) as f64,
        }
    }
}

/// `amount(turbulence) * Turbulence(p)` for the patterns with classic turbulence, else 0.
fn classic_scalar(p: DVec3, env: &PatternEnv, amount: impl Fn(&Turbulence) -> f64) -> f64 {
    env.classic_turbulence.map_or(0.0, |t| amount(&t) * t.scalar(p, env.generator))
}

/// `gradient`: measured to normalise the vector and to wrap values above 1 itself (x =
/// 1.0000025 gives 0) while negative values reach the pipeline's wrap unchanged, which shows
/// with a frequency: `gradient x frequency 3` differs by 3e-5 between the two at x = -0.3.
fn gradient(p: DVec3, v: DVec3) -> f64 {
    let d = p.dot(v.normalize_or_zero());
    if d > 1.0 { fract(d) } else { d }
}

/// `radial`: 0.25 at -z, 0.5 at -x, 0.75 at +z, 1 at +x and 0.25 on the y axis. Measured:
/// the raw value lies in [0.25, 1.25), so the first quadrant is its fraction plus 1, which
/// shows with a frequency through the pipeline's period of 1.00001.
fn radial(p: DVec3) -> f64 {
    if p.x == 0.0 && p.z == 0.0 {
        return 0.25;
    }
    let a = (-p.z).atan2(p.x) / TAU;
    let a = if a < 0.0 { a + 1.0 } else { a };
    if a < 0.25 { a + 1.0 } else { a }
}

/// The angle of (x, y) about the z axis used by the spirals: 0 at -y, pi/2 at +x.
fn spiral_angle(p: DVec3, rad: f64) -> f64 {
    if rad == 0.0 {
        return 0.0;
    }
    let s = (p.y / rad).clamp(-1.0, 1.0).asin();
    if p.x < 0.0 { 3.0 * FRAC_PI_2 - s } else { FRAC_PI_2 + s }
}

/// `spiral1`: measured as `z + r + arms * phi / 2 pi`.
fn spiral1(p: DVec3, arms: f64) -> f64 {
    let rad = (p.x * p.x + p.y * p.y).sqrt();
    p.z + rad + arms * spiral_angle(p, rad) / TAU
}

/// `spiral2`: measured as `tri(z + r + arms phi / 2 pi) + tri(r)` with `tri` the triangle
/// wave of period 1: a spiral over rings, whose sum has flat stretches where one rises as the
/// other falls (e.g. 0.5 for r in [0.25, 0.5] along +x with one arm).
fn spiral2(p: DVec3, arms: f64) -> f64 {
    let rad = (p.x * p.x + p.y * p.y).sqrt();
    let turn = arms * spiral_angle(p, rad) / TAU;
    let tri = |v: f64| super::wave::Wave::Triangle.apply(fract(v));
    tri(p.z + rad + turn) + tri(rad)
}

/// `quilted`: with `v = fract(p) - 0.5` and `t = |v|`, the Bezier
/// `t^3 + 3t(1-t)^2 c0 + 3t^2(1-t) c1` times `(|vx| + |vy| + |vz|) / (1.5 sqrt 3)`;
/// the normalisation was fitted to POV-Ray to 1e-5.
fn quilted(p: DVec3, c0: f64, c1: f64) -> f64 {
    let v = p - p.floor() - DVec3::splat(0.5);
    let t = v.length();
    let it = 1.0 - t;
    let q = t * t * t + 3.0 * t * it * it * c0 + 3.0 * t * t * it * c1;
    q * (v.x.abs() + v.y.abs() + v.z.abs()) / (1.5 * 3f64.sqrt())
}

/// `aoi`: `acos(N . D) / pi` with N facing the ray: 1 head-on, 0.5 at grazing (matches POV-Ray
/// on an orthographic view of a sphere to 1e-5).
fn aoi(c: PatternContext) -> f64 {
    c.normal.dot(c.ray_dir).clamp(-1.0, 1.0).acos() / PI
}

/// `slope`: `1 - angle(N, D) / pi` (0 facing away from D, 0.5 across it, 1 along it),
/// stretched so that `Lo` gives 0 and `Hi` 1; with an altitude, the mean of that and the
/// gradient `(p . A - Lo_alt) / (Hi_alt - Lo_alt)` weighted by `|D|` and `|A|`. Matches
/// POV-Ray on an orthographic view of a sphere to 1e-5: the angle, not its cosine, is
/// linear, the normal is the world's whatever the pattern's transform, and values outside
/// 0..1 wrap like any pattern's. Without a surface (a sky or a medium) the slope is 0.
fn slope_value(slope: &Slope, p: DVec3, context: Option<PatternContext>) -> f64 {
    let stretch = |v: f64, (lo, hi): (f64, f64)| if hi != lo { (v - lo) / (hi - lo) } else { v - lo };
    let (value, weight) = match context {
        None => (0.0, 1.0),
        Some(c) => {
            let (d, weight) = match slope.towards {
                SlopeTowards::Direction(d, weight) => (d, weight),
                SlopeTowards::Point(q) => ((q - c.point).normalize_or_zero(), 1.0),
            };
            (stretch(1.0 - c.normal.dot(d).clamp(-1.0, 1.0).acos() / PI, slope.range), weight)
        }
    };
    match slope.altitude {
        None => value,
        Some(a) => {
            let height = stretch(p.dot(a.direction), a.range);
            (weight * value + a.weight * height) / (weight + a.weight)
        }
    }
}

/// `agate`: `0.5 (1 + sin(2 pi (1.3 t + 1.1 z)))^0.77` with `t = agate_turb * Turbulence(p)`,
/// the turbulence taking its octaves, omega and lambda from a classic turbulence if any.
fn agate(p: DVec3, agate_turb: f64, env: &PatternEnv) -> f64 {
    let t = env.classic_turbulence.unwrap_or_default();
    let turb = agate_turb * t.scalar(p, env.generator);
    let v = 0.5 * (1.0 + (TAU * (1.3 * turb + 1.1 * p.z)).sin());
    v.clamp(0.0, 1.0).powf(0.77)
}

/// `wood`: the distance from the z axis, after a classic turbulence bends x and y by
/// `sin(2 pi (p + DTurbulence(p)) * amount)` (measured: a z-only amount changes nothing).
fn wood(p: DVec3, env: &PatternEnv) -> f64 {
    let q = match env.classic_turbulence {
        Some(t) => {
            let d = t.vector(p);
            let bend = |c: f64, dc: f64, a: f64| c + (TAU * (c + dc) * a).sin();
            DVec3::new(bend(p.x, d.x, t.amount.x), bend(p.y, d.y, t.amount.y), p.z)
        }
        None => p,
    };
    (q.x * q.x + q.y * q.y).sqrt()
}

/// `granite`: `sum_i |0.5 - N(2^i p)| / 2^i` over six octaves, generators 2 and 3 using the
/// stretched octave `2 N - 0.5` of the turbulence.
fn granite(p: DVec3, g: NoiseGenerator) -> f64 {
    let mut sum = 0.0;
    let mut freq = 1.0;
    for _ in 0..6 {
        let n = noise(p * (4.0 * freq), g);
        let n = if g == NoiseGenerator::Original { n } else { (2.0 * n - 0.5).clamp(0.0, 1.0) };
        sum += (0.5 - n).abs() / freq;
        freq *= 2.0;
    }
    sum
}

/// `wrinkles` as a pigment: ten octaves `sum omega^i N(lambda^i p)`, halved.
fn wrinkles(p: DVec3, g: NoiseGenerator) -> f64 {
    let octave = |q: DVec3| {
        let n = noise(q, g);
        if g == NoiseGenerator::Original { n } else { (2.0 * n - 0.5).clamp(0.0, 1.0) }
    };
    let (mut lambda, mut omega, mut v) = (2.0, 0.5, octave(p));
    for _ in 1..10 {
        v += omega * octave(p * lambda);
        lambda *= 2.0;
        omega *= 0.5;
    }
    v / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 2e-5
    }

    #[test]
    fn documented_formulas() {
        assert!(close(Pattern::Boxed.value(at(0.3, 0.2, 0.0)), 0.7));
        assert!(close(Pattern::Boxed.value(at(0.6, -0.5, 0.0)), 0.4));
        assert!(close(Pattern::Cylindrical.value(at(0.3, 5.0, 0.4)), 0.5));
        assert!(close(Pattern::Spherical.value(at(0.3, 0.0, 0.4)), 0.5));
        assert!(close(Pattern::Planar.value(at(9.0, -0.25, 3.0)), 0.75));
        assert!(close(Pattern::Onion.value(at(0.3, 0.2, 0.0)), 0.36056));
        assert!(close(Pattern::Onion.value(at(-0.2, -0.9, 0.0)), 0.92195));
        assert!(close(Pattern::Leopard.value(at(0.3, 0.2, 0.0)), 0.02713));
        assert!(close(Pattern::Leopard.value(at(1.7, 0.3, 0.0)), 0.18410));
        assert!(close(Pattern::Marble.value(at(-0.75, 3.0, 1.0)), -0.75));
        assert!(close(Pattern::Wood.value(at(0.3, 0.4, 7.0)), 0.5));
    }

    #[test]
    fn measured_values() {
        // Read back from POV-Ray 3.7 (ramp_wave where the default wave is triangle).
        let wrapped = |v: f64| super::super::wave::frequency_phase(v, 1.0, 0.0);
        assert!(close(wrapped(Pattern::Spiral1(3.0).value(at(0.3, 0.2, 0.0))), 0.39130));
        assert!(close(wrapped(Pattern::Spiral1(3.0).value(at(-0.7, 0.4, 0.0))), 0.80833));
        assert!(close(wrapped(Pattern::Spiral2(3.0).value(at(0.3, 0.2, 0.0))), 0.50372));
        assert!(close(wrapped(Pattern::Spiral2(1.0).value(at(0.02, 0.0, 0.1))), 0.78));
        assert!(close(wrapped(Pattern::Spiral2(1.0).value(at(0.0, 0.3, 0.0))), 1.0));
        assert!(close(Pattern::Gradient(DVec3::X * 2.0).value(at(0.0625, 0.0, 0.0)), 0.0625));
        assert!(close(Pattern::Gradient(DVec3::new(1.0, 1.0, 0.0)).value(at(0.125, 0.5, 0.0)), 0.44194));
        assert!(Pattern::Gradient(DVec3::X).value(at(1.0000025, 0.0, 0.0)) < 1e-5);
        let q = Pattern::Quilted { control0: 1.0, control1: 1.0 };
        assert!(close(q.value(at(0.3, 0.2, 0.0)), 0.36318));
        assert!(close(q.value(DVec3::ZERO), 0.57597));
        let q = Pattern::Quilted { control0: 0.0, control1: 1.0 };
        assert!(close(q.value(at(0.05, 0.5, 0.5)), 0.07366));
        assert!(close(Pattern::Radial.value(DVec3::ZERO), 0.25));
        assert!(close(Pattern::Radial.value(at(0.0, 0.0, -1.0)), 0.25));
        assert!(close(Pattern::Radial.value(at(-1.0, 0.0, 0.0)), 0.5));
        assert!(close(Pattern::Radial.value(at(0.0, 0.0, 1.0)), 0.75));
        assert!(close(Pattern::Radial.value(at(1.0, 0.0, -0.1)), 1.0 + (0.1f64).atan() / TAU));
    }

    #[test]
    fn aoi_matches_povray_on_a_sphere() {
        // Orthographic view of a unit sphere along +z: at x = -0.733, y = 0 POV-Ray gives 0.73796.
        let (x, y) = (-0.733_333_f64, 0.0_f64);
        let normal = DVec3::new(x, y, -(1.0 - x * x - y * y).sqrt());
        let context = PatternContext { normal, ray_dir: DVec3::Z, point: normal, uv: DVec3::ZERO };
        let env = PatternEnv { context: Some(context), ..PatternEnv::default() };
        assert!(close(Pattern::Aoi.value_in(normal, &env), 0.73796));
        assert_eq!(Pattern::Aoi.value(DVec3::ZERO), 0.5);
    }

    /// The slope at a point of the unit sphere seen along +z, as POV-Ray reports it.
    fn slope_at(slope: Slope, y: f64) -> f64 {
        let normal = DVec3::new(0.0, y, -(1.0 - y * y).sqrt());
        let context = PatternContext { normal, ray_dir: DVec3::Z, point: normal, uv: DVec3::ZERO };
        let env = PatternEnv { context: Some(context), ..PatternEnv::default() };
        Pattern::Slope(slope).value_in(normal, &env)
    }

    #[test]
    fn slope_matches_povray_on_a_sphere() {
        let up = |weight: f64| SlopeTowards::Direction(DVec3::Y, weight);
        let plain = Slope { towards: up(1.0), range: (0.0, 1.0), altitude: None };
        // Measured with POV-Ray 3.7: n.y = 0.5973 gives 0.70376, n.y = -0.7964 gives 0.20674.
        assert!((slope_at(plain, 0.5973) - 0.70376).abs() < 1e-4);
        assert!((slope_at(plain, -0.7964) - 0.20674).abs() < 1e-4);
        assert!((slope_at(plain, 0.0) - 0.5).abs() < 1e-12);
        // Lo 0.5, Hi 1: 0.5638 is stretched to 0.1276.
        let upper = Slope { range: (0.5, 1.0), ..plain };
        assert!((slope_at(upper, 0.1991) - 0.1276).abs() < 1e-4);
        // `slope { y*2 altitude y*0.5 }` at y = 0.5973: (2 * 0.70375 + 0.5 * 0.5973) / 2.5.
        let altitude = Altitude { direction: DVec3::Y, weight: 0.5, range: (0.0, 1.0) };
        let mixed = Slope { towards: up(2.0), altitude: Some(altitude), ..plain };
        assert!((slope_at(mixed, 0.5973) - 0.68246).abs() < 1e-4);
        // Towards a point along the normal from the surface point (0, 0.6, -0.8): 1.
        let above = Slope { towards: SlopeTowards::Point(DVec3::new(0.0, 6.6, -8.8)), ..plain };
        assert!(slope_at(above, 0.6) > 0.999);
        // No surface: 0.
        assert_eq!(Pattern::Slope(plain).value(DVec3::ONE), 0.0);
    }

    #[test]
    fn block_counts_and_indices_agree() {
        let size = DVec3::new(8.0, 3.0, 4.5);
        for p in [
            Pattern::Checker,
            Pattern::Hexagon,
            Pattern::Square,
            Pattern::Triangular,
            Pattern::Cubic,
            Pattern::Brick { size, mortar: 0.5 },
        ] {
            let n = p.block_count().unwrap();
            for i in 0..50 {
                let q = at(i as f64 * 0.37 - 9.0, i as f64 * 0.21 - 4.0, i as f64 * -0.53 + 7.0);
                assert!(p.block_index(q) < n);
            }
        }
        assert_eq!(Pattern::Bozo.block_count(), None);
    }

    #[test]
    fn noise_patterns_stay_in_range() {
        for p in [Pattern::Bozo, Pattern::Dents, Pattern::Wrinkles, Pattern::Agate { turb: 1.0 }, Pattern::Cells] {
            for i in 0..100 {
                let v = p.value(at(i as f64 * 0.37, i as f64 * 0.11, 0.5));
                assert!((0.0..=1.0).contains(&v), "{p:?} {v}");
            }
        }
    }
}
