//! Internal functions 0 to 37 of `functions.inc` (those not in the parent module).
//!
//! Most are algebraic surfaces: a polynomial `r` scaled by a field strength and held to
//! -10..10 (see [`field`]). The "_2d" ones are plane curves in x and y that can first be
//! swept around the y axis (see [`swept_curve`]). Values agree with POV-Ray 3.7's to
//! rounding, including its odd corners (documented at each function).

use std::f64::consts::{PI, SQRT_2, TAU};

use glam::DVec3;

use crate::pattern::noise::{NoiseGenerator, noise};

/// How many arguments internal function `id` takes (x, y, z included), or `None` if
/// rayscene does not have it.
pub(super) fn arity(id: u16) -> Option<usize> {
    let parameters = match id {
        0..=3 | 6 => 5,
        4 | 5 | 8 => 2,
        7 | 10 | 19 | 32 | 37 => 4,
        9 | 11..=14 | 18 | 22 | 23 | 27 | 28 | 30 | 35 | 36 => 1,
        15 | 16 | 21 | 29 | 34 => 6,
        17 | 20 | 31 | 33 => 3,
        24 => 10,
        25 | 26 => 7,
        _ => return None,
    };
    Some(3 + parameters)
}

/// Evaluates internal function `id`; `a` has `arity(id)` values.
pub(super) fn call(id: u16, a: &[f64]) -> f64 {
    let (x, y, z, k) = (a[0], a[1], a[2], &a[3..]);
    match id {
        0..=3 => algebraic_cylinder(id, x, y, z, k),
        4 => bicorn(x, y, z, k),
        5 => bifolia(x, y, z, k),
        6 => blob(x, y, z, k),
        7 => blob2(x, y, z, k),
        8 => boy_surface(x, y, z, k),
        9 => comma(x, y, z, k[0]),
        10 => ellipsoid_trio(x, y, z, k, Trio::Largest),
        11 => crossed_trough(x, y, z, k[0]),
        12 => cubic_saddle(x, y, z, k[0]),
        13 => cushion(x, y, z, k[0]),
        14 => devils_curve(x, y, z, k[0]),
        15 => devils_curve_2d(x, y, z, k),
        16 => dupin_cyclid(x, y, z, k),
        17 => ellipsoid(x, y, z, k),
        18 => enneper(x, y, z, k[0]),
        19 => ellipsoid_trio(x, y, z, k, Trio::Sum),
        20 => folium_surface(x, y, z, k),
        21 => folium_surface_2d(x, y, z, k),
        22 => glob(x, y, z, k[0]),
        23 => heart(x, y, z, k[0]),
        24 => helical_torus(x, y, z, k),
        25 => helix1(x, y, z, k),
        26 => helix2(x, y, z, k),
        27 => hexagon_fold(x, y).x_distance(),
        28 => hexagon_fold(x, y).y_distance(),
        29 => {
            let generator = noise_generator(k[5]);
            hetero_mf(DVec3::new(x, y, z), k, |p| noise(p, generator))
        }
        30 => hunt_surface(x, y, z, k[0]),
        31 => hyperbolic_torus(x, y, z, k),
        32 => ellipsoid_trio(x, y, z, k, Trio::Smallest),
        33 => kampyle_of_eudoxus(x, y, z, k),
        34 => kampyle_of_eudoxus_2d(x, y, z, k),
        35 => klein_bottle(x, y, z, k[0]),
        36 => kummer_surface_v1(x, y, z, k[0]),
        37 => kummer_surface_v2(x, y, z, k),
        _ => 0.0,
    }
}

/// The larger of `a` and `b`, `a` when they are unordered (C++'s `std::max`), so that a
/// NaN falls through the way it does in POV-Ray.
fn larger(a: f64, b: f64) -> f64 {
    if a < b { b } else { a }
}

/// The smaller of `a` and `b`, `a` when they are unordered (C++'s `std::min`).
fn smaller(a: f64, b: f64) -> f64 {
    if b < a { b } else { a }
}

/// `strength * r` held to `-limit..=limit`, as POV-Ray bounds its polynomial surfaces
/// (a NaN comes out as `limit`, outside).
fn limited(strength: f64, r: f64, limit: f64) -> f64 {
    smaller(limit, larger(strength * r, -limit))
}

/// The usual bound: `strength * r` held to -10..10.
fn field(strength: f64, r: f64) -> f64 {
    limited(strength, r, 10.0)
}

/// The point's place in the plane of a "_2d" curve. When `sweep` is positive the curve is
/// revolved about the y axis: its x is the distance from that axis less `offset`, and the
/// (x, y) plane is then turned by `angle` degrees. Otherwise x and y are used as they are.
fn swept_curve(x: f64, y: f64, z: f64, sweep: f64, offset: f64, angle: f64) -> (f64, f64) {
    if sweep.is_nan() || sweep <= 0.0 {
        return (x, y);
    }
    let radial = (x * x + z * z).sqrt() - offset;
    let turn = angle * (PI / 180.0);
    if turn == 0.0 {
        return (radial, y);
    }
    let (sin, cos) = turn.sin_cos();
    (radial * cos - y * sin, radial * sin + y * cos)
}

/// f_algbr_cyl1..4: four algebraic plane curves extruded along z (or swept, see
/// [`swept_curve`]); k = strength, limit of the value, sweep switch, sweep offset and angle.
/// Curve 1 comes out with its sign flipped, as in POV-Ray.
fn algebraic_cylinder(id: u16, x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (x, y) = swept_curve(x, y, z, k[2], k[3], k[4]);
    let (x2, y2) = (x * x, y * y);
    let r = match id {
        0 => -(x2 * x.abs() - x2 + y2),
        1 => -(2.0 * x2 * x2 - 3.0 * x2 * y + y2 - 2.0 * y2 * y + y2 * y2),
        2 => -(x2 * x2 + x2 * y2 - 2.0 * x2 * y - x * y2 + y2),
        _ => -(x2 * x2 + y2 * y2 + 2.0 * x2 * y2 + 3.0 * x2 * y - y2 * y),
    };
    let value = limited(k[0], r, k[1]);
    if id == 0 { -value } else { value }
}

/// f_bicorn: the bicorn (cocked hat) revolved about y; k = strength, size (about the radius).
fn bicorn(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (size, flat) = (k[1], x * x + z * z);
    let a2 = size * size;
    let q = flat + 2.0 * size * y - a2;
    field(k[0], y * y * (a2 - flat) - q * q)
}

/// f_bifolia: the bifolium curve revolved about y; k = strength, size.
fn bifolia(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (x2, z2) = (x * x, z * z);
    let rho2 = x2 + y * y + z2;
    field(k[0], -(rho2 * rho2 - k[1] * (x2 + z2) * y))
}

/// f_blob: two polynomial blob components at x = ±k0/2; k = separation, then strength and
/// inverse radius of the component at -x, then of the one at +x. Negated: inside is below 0.
fn blob(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (half, y2, z2) = (k[0] * 0.5, y * y, z * z);
    let left = smaller(((x + half) * (x + half) + y2 + z2) * k[2] * k[2], 1.0);
    let right = smaller(((x - half) * (x - half) + y2 + z2) * k[4] * k[4], 1.0);
    -(k[1] * (1.0 - left) * (1.0 - left) + k[3] * (1.0 - right) * (1.0 - right))
}

/// f_blob2: two Gaussian blobs, at the origin and at x = k0; k = separation, inverse size,
/// strength, threshold.
fn blob2(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (y2, z2, dx) = (y * y, z * z, x - k[0]);
    let sum = (-(x * x + y2 + z2) * k[1]).exp() + (-(dx * dx + y2 + z2) * k[1]).exp();
    k[3] - sum * k[2]
}

/// f_boy_surface: Boy's surface (an immersion of the projective plane) as a sextic;
/// k = strength, a factor on the polynomial.
fn boy_surface(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    let w = 1.0 - z;
    let flat = x2 + y2;
    let near = 12.0
        * w
        * z
        * (27.0 * flat * flat - 24.0 * z2 * flat + 36.0 * SQRT_2 * y * z * (y2 - 3.0 * x2) + 4.0 * z2 * z2);
    let far = (9.0 * x2 + 9.0 * y2 - 2.0 * z2)
        * (-81.0 * flat * flat - 72.0 * z2 * flat + 108.0 * SQRT_2 * x * z * (x2 - 3.0 * y2) + 4.0 * z2 * z2);
    let r = k[1] * (64.0 * w * w * w * z2 * z - 48.0 * w * w * z2 * (3.0 * x2 + 3.0 * y2 + 2.0 * z2) + near + far);
    field(k[0], r)
}

/// f_comma: a comma shape, a ball with a tapering tail curling round it; k0 = size.
/// On the y axis POV-Ray nudges x to 1e-4 to have an angle; so does this.
fn comma(x: f64, y: f64, z: f64, size: f64) -> f64 {
    let x = if x == 0.0 && z == 0.0 { 1e-4 } else { x };
    let angle = z.atan2(x);
    let shifted = x + size * 0.25;
    let ring = (shifted * shifted + z * z).sqrt() - size * 0.75;
    let tail = smaller(z, (angle * 0.5).cos() * size * 0.5 - (ring * ring + y * y).sqrt());
    let dx = x - size * 0.5;
    let ball = size * 0.5 - (dx * dx + z * z + y * y).sqrt();
    -larger(tail, ball)
}

/// How [`ellipsoid_trio`] combines its three Gaussian ellipsoids.
#[derive(Clone, Copy)]
enum Trio {
    /// f_cross_ellipsoids: their union, the largest field.
    Largest,
    /// f_flange_cover: the sum of their fields.
    Sum,
    /// f_isect_ellipsoids: their intersection, the smallest field.
    Smallest,
}

/// Three Gaussian ellipsoids, one stretched along each axis; k = eccentricity, inverse size,
/// strength (diameter), threshold.
fn ellipsoid_trio(x: f64, y: f64, z: f64, k: &[f64], trio: Trio) -> f64 {
    let (x2, y2, z2, e, inverse_size) = (x * x, y * y, z * z, k[0], k[1]);
    let along_z = (-(x2 * e + y2 * e + z2) * inverse_size).exp();
    let along_y = (-(x2 * e + y2 + z2 * e) * inverse_size).exp();
    let along_x = (-(x2 + y2 * e + z2 * e) * inverse_size).exp();
    let combined = match trio {
        Trio::Largest => larger(larger(along_z, along_y), along_x),
        Trio::Sum => along_z + along_y + along_x,
        Trio::Smallest => smaller(smaller(along_z, along_y), along_x),
    };
    k[3] - combined * k[2]
}

/// f_crossed_trough: the quartic y = x²z², two troughs crossing; k0 = strength.
fn crossed_trough(x: f64, y: f64, z: f64, strength: f64) -> f64 {
    field(strength, x * x * z * z - y)
}

/// f_cubic_saddle: the monkey-saddle-like z = x³ - y³; k0 = strength.
fn cubic_saddle(x: f64, y: f64, z: f64, strength: f64) -> f64 {
    field(strength, -(x * x * x - y * y * y - z))
}

/// f_cushion: a quartic cushion; k0 = strength.
fn cushion(x: f64, y: f64, z: f64, strength: f64) -> f64 {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    let dip = x2 - z;
    let r = z2 * x2 - z2 * z2 - 2.0 * z * x2 + 2.0 * z2 * z + x2 - z2 - dip * dip - y2 * y2 - 2.0 * x2 * y2 - y2 * z2
        + 2.0 * y2 * z
        + y2;
    field(strength, r)
}

/// f_devils_curve: the devil's curve made a surface; k0 = strength.
fn devils_curve(x: f64, y: f64, z: f64, strength: f64) -> f64 {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    field(strength, -(x2 * x2 + 2.0 * x2 * z2 - 0.36 * x2 - y2 * y2 + 0.25 * y2 + z2 * z2))
}

/// f_devils_curve_2d: the devil's curve in x and y; k = strength, x factor, y factor, then
/// sweep switch, offset and angle ([`swept_curve`]).
fn devils_curve_2d(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (x, y) = swept_curve(x, y, z, k[3], k[4], k[5]);
    let (x2, y2) = (x * x, y * y);
    field(k[0], -(x2 * (x2 - k[1] * k[1]) - y2 * (y2 - k[2] * k[2])))
}

/// f_dupin_cyclid: a torus turned inside out by inversion in a sphere; k = strength, the
/// torus's major and minor radius, its x and y displacement, the inversion radius.
fn dupin_cyclid(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    let (major, minor, dx, dy) = (k[1], k[2], k[3], k[4]);
    let s2 = k[5] * k[5];
    let (minor2, dy2) = (minor * minor, dy * dy);
    let outer = minor2 - dy2 - (dx + major) * (dx + major);
    let inner = minor2 - dy2 - (dx - major) * (dx - major);
    let product = outer * inner;
    let squares = product * (x2 * x2 + y2 * y2 + z2 * z2);
    let cross_terms = 2.0 * (product * (x2 * y2 + x2 * z2 + y2 * z2));
    let tilt = (-dy2 - dx * dx + minor2 + major * major) * (2.0 * x * dx + 2.0 * y * dy - s2);
    let cubic = 2.0 * s2 * (tilt - 4.0 * dy * minor2 * y) * (x2 + y2 + z2);
    let shift = 4.0 * s2 * s2 * (dx * x + dy * y) * (-s2 + dy * y + dx * x);
    let lift = 4.0 * s2 * s2 * (major * major) * y2;
    field(k[0], -(squares + cross_terms + cubic + shift + lift + s2 * s2 * s2 * s2))
}

/// f_ellipsoid: the length of the point scaled by k = (x, y, z) inverse radii; the
/// ellipsoid is where it is 1 (there is no offset, so use threshold 1).
fn ellipsoid(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    (x * x * k[0] * k[0] + y * y * k[1] * k[1] + z * z * k[2] * k[2]).sqrt()
}

/// f_enneper: POV-Ray 3.7's version of Enneper's minimal surface as a sextic; k0 = strength.
/// Enneper's polynomial has constant terms 2/3 and 2/9 and a term -(x² + y² + 8z²/9)/4;
/// POV-Ray 3.7 computes those coefficients in integer arithmetic, so they are 0, and
/// this keeps to that (POV-Ray 3.8 changed it). Near z = 0 it divides by 0.2 instead of z,
/// losing z's sign.
fn enneper(x: f64, y: f64, z: f64, strength: f64) -> f64 {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    let divisor = if z.abs() < 0.2 { 0.2 } else { z };
    let a = (y2 - x2) / (2.0 * divisor) + 2.0 * z2 / 9.0;
    let b = (y2 - x2) / (4.0 * divisor);
    field(strength, -(a * a * a - 6.0 * b * b))
}

/// f_folium_surface: the folium curve revolved about x; k = strength, neck width factor,
/// divergence.
fn folium_surface(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let r = (y * y + z * z) * (1.0 + (k[2] - 4.0 * k[1]) * x) + x * x * (1.0 + k[2]);
    field(k[0], r)
}

/// f_folium_surface_2d: the folium curve in x and y; k = strength, neck width factor,
/// divergence, then sweep switch, offset and angle. Its sign is the opposite of the 3D one's.
fn folium_surface_2d(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (x, y) = swept_curve(x, y, z, k[3], k[4], k[5]);
    field(k[0], -(y * y * (1.0 + (k[2] - 4.0 * k[1]) * x) + x * x * (1.0 + k[2])))
}

/// f_glob: a quintic blob with a pointed end; k0 = strength.
fn glob(x: f64, y: f64, z: f64, strength: f64) -> f64 {
    let x2 = x * x;
    field(strength, 0.5 * x2 * x2 * x + 0.5 * x2 * x2 - (y * y + z * z))
}

/// f_heart: a heart-shaped sextic, pointing down z; k0 = strength.
fn heart(x: f64, y: f64, z: f64, strength: f64) -> f64 {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    let q = 2.0 * x2 + y2 + z2 - 1.0;
    field(strength, -(q * q * q - 0.1 * x2 * z2 * z - y2 * z2 * z))
}

/// f_helical_torus: a torus wound with a grooved helical band; k = major radius, number of
/// windings, twist, winding fatness, threshold, negative minor radius, second fatness,
/// groove period, groove amplitude, groove phase. On the y axis x is nudged to 1e-6, as in
/// POV-Ray.
fn helical_torus(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let axis_distance = (x * x + z * z).sqrt();
    let x = if x == 0.0 && z == 0.0 { 1e-6 } else { x };
    let around = x.atan2(z);
    let from_ring = axis_distance - k[0];
    let across = from_ring.atan2(y);
    let tube = (from_ring * from_ring + y * y).sqrt();
    let mut winding = (around * k[1] + across * k[2]) % TAU;
    if winding < 0.0 {
        winding += TAU;
    }
    let groove = ((winding - PI) * k[8]).atan2(tube - k[5]);
    let band = (groove * k[7] + around * k[9]).cos() * k[3] + k[4];
    let column = k[4] + k[5] - k[0] - axis_distance;
    let phase = winding - PI;
    let band_distance = smaller(((tube - k[5]) * (tube - k[5]) + phase * phase * k[6]).sqrt(), tube + k[5]);
    -larger(column, band - band_distance)
}

/// The distance-like size of a tube cross section at (u, v) in the section's plane:
/// `shape` 1 is a circle, 0 a square, other values a superellipse of exponent 2/shape.
fn cross_section(u: f64, v: f64, shape: f64) -> f64 {
    if shape == 1.0 {
        (u * u + v * v).sqrt()
    } else if shape != 0.0 {
        let exponent = 2.0 / shape;
        (u.abs().powf(exponent) + v.abs().powf(exponent)).powf(shape * 0.5)
    } else {
        larger(u.abs(), v.abs())
    }
}

/// f_helix1: one or more helical tubes winding up y; k = number of helices, period, minor
/// radius, major radius, shape (stretch along y), cross section (see [`cross_section`]),
/// cross section rotation in degrees.
fn helix1(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (count, period, minor, major, stretch, shape, rotation) = (k[0], k[1], k[2], k[3], k[4], k[5], k[6]);
    let axis_distance = (x * x + z * z).sqrt();
    let x = if x == 0.0 && z == 0.0 { 1e-6 } else { x };
    let mut phase = (z.atan2(x) * count + y * period * count) % TAU;
    if phase < 0.0 {
        phase += TAU;
    }
    let mut v = (phase - PI) / stretch / (period * count);
    let mut u = axis_distance - major;
    // A circle needs no turning (POV-Ray turns every other section).
    if shape != 1.0 && rotation != 0.0 {
        let (sin, cos) = (rotation * (PI / 180.0)).sin_cos();
        (u, v) = (u * cos - v * sin, u * sin + v * cos);
    }
    -minor + smaller(major + axis_distance, cross_section(u, v, shape))
}

/// f_helix2: a single helical tube whose minor radius may exceed its major radius; k = (unused),
/// period, minor radius, major radius, (unused), cross section ([`cross_section`]), and a
/// rotation that POV-Ray ignores here too.
fn helix2(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (sin, cos) = (y * k[1]).sin_cos();
    let (dx, dz) = (x - k[3] * cos, z - k[3] * sin);
    let u = dx * cos + dz * sin;
    let v = -dx * sin + dz * cos;
    cross_section(u, v, k[5]) - k[2]
}

/// A point folded into one cell of the hexagonal lattice that f_hex_x and f_hex_y tile:
/// offsets from the nearest lattice node.
struct HexagonFold {
    u: f64,
    v: f64,
    /// Whether the point is within 30 degrees of the u axis as seen from the node.
    near_u_axis: bool,
}

/// Folds (x, y) into the hexagon lattice (spacing √3 along x, 3 along y, with nodes
/// at the cell corners and centre).
fn hexagon_fold(x: f64, y: f64) -> HexagonFold {
    let half_width = 3f64.sqrt() / 2.0;
    let mut u = (x.abs() % 3f64.sqrt() - half_width).abs();
    let mut v = (y.abs() % 3.0 - 1.5).abs();
    let (u_other, v_other) = (half_width - u, 1.5 - v);
    if u * u + v * v > u_other * u_other + v_other * v_other {
        (u, v) = (u_other, v_other);
    }
    HexagonFold { u, v, near_u_axis: v.atan2(u) < PI / 6.0 }
}

impl HexagonFold {
    /// f_hex_x: distance across to the hexagonal lattice's lines in the x direction.
    fn x_distance(&self) -> f64 {
        if self.near_u_axis { self.u } else { (PI / 3.0).cos() * self.u + (PI / 3.0).sin() * self.v }
    }

    /// f_hex_y: distance across to the lattice's lines in the y direction.
    fn y_distance(&self) -> f64 {
        if self.near_u_axis { self.v } else { (-(PI / 3.0).sin() * self.u + (PI / 3.0).cos() * self.v).abs() }
    }
}

/// The generator POV-Ray's noise functions take from a parameter: its integer part's low two
/// bits (0 acts as 1, the original generator).
fn noise_generator(number: f64) -> NoiseGenerator {
    NoiseGenerator::from_number((number as i64) & 3)
}

/// More octaves than a double can resolve; bounds the octave loop of [`hetero_mf`].
const MAX_OCTAVES: f64 = 64.0;

/// f_hetero_mf: heterogeneous multifractal noise; k = H (roughness), lacunarity, octaves
/// (fractional allowed), offset, T (how strongly each octave is scaled by the signal so far,
/// a whole power), noise generator. `noise` samples the 0..1 noise at a point.
fn hetero_mf(p: DVec3, k: &[f64], mut noise: impl FnMut(DVec3) -> f64) -> f64 {
    let (h, lacunarity, octaves, offset) = (k[0], k[1], k[2], k[3]);
    let power = k[4].clamp(0.0, i32::MAX as f64) as i32;
    let mut sample = |q: DVec3| (noise(q) * 2.0 - 1.0) + offset;
    let mut signal = sample(p);
    let mut q = p * lacunarity;
    let step = lacunarity.powf(-h);
    let mut weight = step;
    let mut octave = 1.0;
    while octave < octaves && octave < MAX_OCTAVES {
        let increment = sample(q) * weight * signal.powi(power);
        signal += increment;
        q *= lacunarity;
        weight *= step;
        octave += 1.0;
    }
    let fraction = octaves - octaves.trunc();
    if fraction != 0.0 {
        signal += fraction * sample(q) * weight * signal;
    }
    signal
}

/// f_hunt_surface: Hunt's sextic surface; k0 = strength.
fn hunt_surface(x: f64, y: f64, z: f64, strength: f64) -> f64 {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    let shell = x2 + y2 + z2 - 13.0;
    let saddle = 3.0 * x2 + y2 - 4.0 * z2 - 12.0;
    field(strength, -(4.0 * shell * shell * shell + 27.0 * saddle * saddle))
}

/// f_hyperbolic_torus: a torus-like quartic whose tubes open out along z; k = strength,
/// major radius, minor radius.
fn hyperbolic_torus(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    let (a, b) = (k[1] * k[1], k[2] * k[2]);
    let r = x2 * x2 + 2.0 * x2 * y2 - 2.0 * x2 * z2 - 2.0 * (a + b) * x2 + y2 * y2 - 2.0 * y2 * z2
        + 2.0 * (a - b) * y2
        + z2 * z2
        + 2.0 * (a + b) * z2
        + (a - b) * (a - b);
    field(k[0], -r)
}

/// f_kampyle_of_eudoxus: the kampyle curve revolved about x; k = strength, dimple, closeness.
fn kampyle_of_eudoxus(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let x2 = x * x;
    let c2 = k[2] * k[2];
    field(k[0], -((y * y + z * z) - c2 * x2 * x2 + c2 * k[1] * k[1] * x2))
}

/// f_kampyle_of_eudoxus_2d: the kampyle curve in x and y; k = strength, dimple, closeness,
/// then sweep switch, offset and angle. As in POV-Ray, its x² term has dimple × closeness
/// where the 3D one has dimple².
fn kampyle_of_eudoxus_2d(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (x, y) = swept_curve(x, y, z, k[3], k[4], k[5]);
    let x2 = x * x;
    let c2 = k[2] * k[2];
    field(k[0], -(y * y - c2 * x2 * x2 + c2 * k[1] * k[2] * x2))
}

/// f_klein_bottle: an immersed Klein bottle as an implicit sextic; k0 = strength.
fn klein_bottle(x: f64, y: f64, z: f64, strength: f64) -> f64 {
    let rho2 = x * x + y * y + z * z;
    let (up, down) = (rho2 + 2.0 * y - 1.0, rho2 - 2.0 * y - 1.0);
    field(strength, -(up * (down * down - 8.0 * z * z) + 16.0 * x * z * down))
}

/// f_kummer_surface_v1: a Kummer quartic with tetrahedral symmetry; k0 = strength.
fn kummer_surface_v1(x: f64, y: f64, z: f64, strength: f64) -> f64 {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    let r = x2 * x2 + y2 * y2 + z2 * z2 - x2 - y2 - z2 - x2 * y2 - x2 * z2 - y2 * z2 + 1.0;
    field(strength, -r)
}

/// f_kummer_surface_v2: a family of Kummer-like quartics of rods; k = strength, rod width,
/// divergence, and the xyz coefficient that lengthens half the rods.
fn kummer_surface_v2(x: f64, y: f64, z: f64, k: &[f64]) -> f64 {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    let r =
        x2 * x2 + y2 * y2 + z2 * z2 + k[1] * (x2 + y2 + z2) + k[2] * (x2 * y2 + x2 * z2 + y2 * z2) + k[3] * x * y * z
            - 1.0;
    field(k[0], -r)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Whether `ours` agrees with POV-Ray's printed `pov`: to 1e-9 relative, or 1e-12 absolute
    /// for values near 0 (POV-Ray prints 15 decimals).
    fn agrees(ours: f64, pov: f64) -> bool {
        (ours - pov).abs() <= 1e-9 * pov.abs().max(1e-3)
    }

    /// (id, x y z and the parameters, the value POV-Ray 3.7 prints for that call). Per id and
    /// parameter set: random points, points within about 1e-4 of the surface (found by
    /// bisection in POV-Ray), and points on or near the y axis.
    #[rustfmt::skip]
    const POV_VALUES: &[(u16, &[f64], f64)] = &[
    (0, &[0.545, -0.682, 0.93, 1.0, 10.0, 0.0, 0.0, 0.0], 0.329977625),
    (0, &[-0.622, 0.147, 0.986, 1.0, 10.0, 0.0, 0.0, 0.0], -0.124633152),
    (0, &[-1.23, 0.74, -1.382, 1.0, 10.0, 0.0, 0.0, 0.0], 0.895567),
    (0, &[1.396, -1.519, 0.717, 1.0, 10.0, 0.0, 0.0, 0.0], 3.079092136),
    (0, &[-0.42, -1.025, -0.336, 1.0, 10.0, 0.0, 0.0, 0.0], 0.948313),
    (0, &[0.619262, 0.38211, 0.10658, 1.0, 10.0, 0.0, 0.0, 0.0], 5.78491893e-07),
    (0, &[0.0, 0.5, 0.0, 1.0, 10.0, 0.0, 0.0, 0.0], 0.25),
    (0, &[0.0, -0.3, 0.0, 1.0, 10.0, 0.0, 0.0, 0.0], 0.09),
    (0, &[0.4, 0.2, 0.1, 1.0, 10.0, 0.0, 0.0, 0.0], -0.056),
    (0, &[-0.2, 0.3, -0.15, 1.0, 10.0, 0.0, 0.0, 0.0], 0.058),
    (0, &[0.25, -0.7, 0.05, 1.0, 10.0, 0.0, 0.0, 0.0], 0.443125),
    (0, &[0.004, -0.272, -1.208, 0.7, 3.0, 1.0, 0.5, 30.0], -0.088727854039505),
    (0, &[0.073, -0.64, 1.495, 0.7, 3.0, 1.0, 0.5, 30.0], 0.181764421511736),
    (0, &[-0.374, -0.207, -0.87, 0.7, 3.0, 1.0, 0.5, 30.0], -0.084455305550974),
    (0, &[1.5, -0.57, 0.468, 0.7, 3.0, 1.0, 0.5, 30.0], 0.220316864091316),
    (0, &[1.064, -0.342, 0.817, 0.7, 3.0, 1.0, 0.5, 30.0], -0.045949851910394),
    (0, &[-0.436878, 0.057304, 0.6465, 0.7, 3.0, 1.0, 0.5, 30.0], -4.421026e-06),
    (0, &[-0.817928, -0.622213, 0.082029, 0.7, 3.0, 1.0, 0.5, 30.0], 2.8348303029e-05),
    (0, &[-0.157633, -0.582565, -1.29669, 0.7, 3.0, 1.0, 0.5, 30.0], 3.015922973e-06),
    (0, &[-0.708, -1.25, -1.465, 2.0, 5.0, 1.0, 0.3, 0.0], 4.277229280732639),
    (0, &[-0.163, 1.197, -0.95, 2.0, 5.0, 1.0, 0.3, 0.0], 2.569337166434216),
    (0, &[-0.19, 0.841, -0.716, 2.0, 5.0, 1.0, 0.3, 0.0], 1.197263238490395),
    (0, &[-1.112, 0.062, -0.239, 2.0, 5.0, 1.0, 0.3, 0.0], -0.220360033584286),
    (0, &[1.403, 1.272, -0.838, 2.0, 5.0, 1.0, 0.3, 0.0], 4.425850808469452),
    (0, &[-0.599742, -0.373621, -0.868172, 2.0, 5.0, 1.0, 0.3, 0.0], -5.3268744159e-05),
    (1, &[0.195, -0.268, -1.492, 1.0, 10.0, 0.0, 0.0, 0.0], -0.148944252226),
    (1, &[-0.178, 1.33, -0.631, 1.0, 10.0, 0.0, 0.0, 0.0], -0.068221801712001),
    (1, &[0.276, 0.673, -1.398, 1.0, 10.0, 0.0, 0.0, 0.0], 0.093762533007),
    (1, &[1.357, -1.251, -0.635, 1.0, 10.0, 0.0, 0.0, 0.0], -10.0),
    (1, &[0.691, -1.538, -0.399, 1.0, 10.0, 0.0, 0.0, 0.0], -10.0),
    (1, &[0.885528, 0.548876, -0.048209, 1.0, 10.0, 0.0, 0.0, 0.0], 9.4966513494e-05),
    (1, &[0.185187, 0.032507, -0.980635, 1.0, 10.0, 0.0, 0.0, 0.0], 3.098328248e-06),
    (1, &[0.856182, 0.517027, 0.053621, 1.0, 10.0, 0.0, 0.0, 0.0], -5.6511614407e-05),
    (1, &[0.0, 0.5, 0.0, 1.0, 10.0, 0.0, 0.0, 0.0], -0.0625),
    (1, &[0.0, -0.3, 0.0, 1.0, 10.0, 0.0, 0.0, 0.0], -0.1521),
    (1, &[0.4, 0.2, 0.1, 1.0, 10.0, 0.0, 0.0, 0.0], 0.0192),
    (1, &[-0.2, 0.3, -0.15, 1.0, 10.0, 0.0, 0.0, 0.0], -0.0113),
    (1, &[0.25, -0.7, 0.05, 1.0, 10.0, 0.0, 0.0, 0.0], -1.5551625),
    (1, &[-1.195, -0.085, -1.549, 0.7, 3.0, 1.0, 0.5, 30.0], -1.744256583521044),
    (1, &[-1.116, -0.888, -1.339, 0.7, 3.0, 1.0, 0.5, 30.0], -3.0),
    (1, &[-1.31, -0.978, 0.057, 0.7, 3.0, 1.0, 0.5, 30.0], -3.0),
    (1, &[-1.162, 1.028, -0.266, 0.7, 3.0, 1.0, 0.5, 30.0], -0.040909230000763),
    (1, &[-0.794, -0.829, 1.087, 0.7, 3.0, 1.0, 0.5, 30.0], -3.0),
    (1, &[0.307097, 0.695128, 0.945809, 0.7, 3.0, 1.0, 0.5, 30.0], 5.1123712193e-05),
    (1, &[-1.139532, 1.188467, 1.428623, 0.7, 3.0, 1.0, 0.5, 30.0], -7.1360277279e-05),
    (1, &[-1.237072, 0.990611, 0.112139, 0.7, 3.0, 1.0, 0.5, 30.0], -7.219860985e-06),
    (1, &[-1.45, 0.775, -1.288, 2.0, 5.0, 1.0, 0.3, 0.0], -5.0),
    (1, &[1.423, -0.294, 0.312, 2.0, 5.0, 1.0, 0.3, 0.0], -5.0),
    (1, &[1.162, -1.279, -1.395, 2.0, 5.0, 1.0, 0.3, 0.0], -5.0),
    (1, &[0.619, 0.28, 0.707, 2.0, 5.0, 1.0, 0.3, 0.0], -0.063605017608412),
    (1, &[-0.711, -0.01, -1.003, 2.0, 5.0, 1.0, 0.3, 0.0], -3.037081449679491),
    (1, &[-0.817155, 0.407193, -0.65541, 2.0, 5.0, 1.0, 0.3, 0.0], -0.000309502122984),
    (1, &[0.488421, 0.545476, -1.076849, 2.0, 5.0, 1.0, 0.3, 0.0], 0.000148836108991),
    (1, &[0.512666, 0.4861, -0.033952, 2.0, 5.0, 1.0, 0.3, 0.0], 0.000142460215377),
    (2, &[-0.201, -0.699, 0.274, 1.0, 10.0, 0.0, 0.0, 0.0], -0.664662608802),
    (2, &[-0.643, -0.721, 0.456, 1.0, 10.0, 0.0, 0.0, 0.0], -1.83616003821),
    (2, &[-1.326, 0.964, -0.014, 1.0, 10.0, 0.0, 0.0, 0.0], -3.497079713872),
    (2, &[-0.868, -1.232, 0.028, 1.0, 10.0, 0.0, 0.0, 0.0], -6.402944721152),
    (2, &[0.012, 0.702, -0.404, 1.0, 10.0, 0.0, 0.0, 0.0], -0.486759160512),
    (2, &[0.814568, 0.477764, 0.652868, 1.0, 10.0, 0.0, 0.0, 0.0], -2.792647658e-05),
    (2, &[0.53906, 0.579494, -0.85479, 1.0, 10.0, 0.0, 0.0, 0.0], -2.7036114507e-05),
    (2, &[0.0, 0.5, 0.0, 1.0, 10.0, 0.0, 0.0, 0.0], -0.25),
    (2, &[0.0, -0.3, 0.0, 1.0, 10.0, 0.0, 0.0, 0.0], -0.09),
    (2, &[0.4, 0.2, 0.1, 1.0, 10.0, 0.0, 0.0, 0.0], 0.008),
    (2, &[-0.2, 0.3, -0.15, 1.0, 10.0, 0.0, 0.0, 0.0], -0.0892),
    (2, &[0.25, -0.7, 0.05, 1.0, 10.0, 0.0, 0.0, 0.0], -0.48953125),
    (2, &[-0.281, 1.256, -0.724, 0.7, 3.0, 1.0, 0.5, 30.0], -1.376654370382195),
    (2, &[1.539, 1.256, 1.569, 0.7, 3.0, 1.0, 0.5, 30.0], -0.705374153878918),
    (2, &[1.418, -0.777, 1.006, 0.7, 3.0, 1.0, 0.5, 30.0], -3.0),
    (2, &[0.358, -0.947, 1.592, 0.7, 3.0, 1.0, 0.5, 30.0], -3.0),
    (2, &[0.473, 0.991, 0.186, 0.7, 3.0, 1.0, 0.5, 30.0], -0.650818032743538),
    (2, &[0.955273, -0.067646, -0.796891, 0.7, 3.0, 1.0, 0.5, 30.0], -1.03833021e-05),
    (2, &[-1.346, 1.163, -1.039, 2.0, 5.0, 1.0, 0.3, 0.0], -2.790316780031089),
    (2, &[-0.771, 0.372, -0.979, 2.0, 5.0, 1.0, 0.3, 0.0], -0.533361524991224),
    (2, &[-0.12, 0.683, -1.293, 2.0, 5.0, 1.0, 0.3, 0.0], -0.195991783499747),
    (2, &[0.514, -1.266, -0.078, 2.0, 5.0, 1.0, 0.3, 0.0], -2.905169173100155),
    (2, &[0.478, 0.599, -1.462, 2.0, 5.0, 1.0, 0.3, 0.0], -1.956441310831935),
    (2, &[-0.479119, 0.113594, -0.27685, 2.0, 5.0, 1.0, 0.3, 0.0], 1.0271538e-08),
    (3, &[-0.988, 1.473, -0.349, 1.0, 10.0, 0.0, 0.0, 0.0], -10.0),
    (3, &[-0.241, -0.401, 0.628, 1.0, 10.0, 0.0, 0.0, 0.0], -0.042519087924),
    (3, &[0.769, 0.481, -0.312, 1.0, 10.0, 0.0, 0.0, 0.0], -1.418920771284),
    (3, &[0.223, 0.049, -0.999, 1.0, 10.0, 0.0, 0.0, 0.0], -0.0099100509),
    (3, &[1.438, 1.488, 0.888, 1.0, 10.0, 0.0, 0.0, 0.0], -10.0),
    (3, &[0.182007, 0.563861, 1.315408, 1.0, 10.0, 0.0, 0.0, 0.0], -9.953508065e-06),
    (3, &[0.392118, -0.436012, -0.667919, 1.0, 10.0, 0.0, 0.0, 0.0], -1.1384439334e-05),
    (3, &[0.0, 0.5, 0.0, 1.0, 10.0, 0.0, 0.0, 0.0], 0.0625),
    (3, &[0.0, -0.3, 0.0, 1.0, 10.0, 0.0, 0.0, 0.0], -0.0351),
    (3, &[0.4, 0.2, 0.1, 1.0, 10.0, 0.0, 0.0, 0.0], -0.128),
    (3, &[-0.2, 0.3, -0.15, 1.0, 10.0, 0.0, 0.0, 0.0], -0.0259),
    (3, &[0.25, -0.7, 0.05, 1.0, 10.0, 0.0, 0.0, 0.0], -0.51700625),
    (3, &[1.576, -0.11, 1.085, 0.7, 3.0, 1.0, 0.5, 30.0], -3.0),
    (3, &[-0.83, 0.777, 0.688, 0.7, 3.0, 1.0, 0.5, 30.0], -0.018080011312664),
    (3, &[1.403, 1.067, 1.214, 0.7, 3.0, 1.0, 0.5, 30.0], -3.0),
    (3, &[-0.743, 0.92, -0.079, 0.7, 3.0, 1.0, 0.5, 30.0], -0.147702457047452),
    (3, &[-0.6, -0.421, 0.956, 0.7, 3.0, 1.0, 0.5, 30.0], -0.169360778415417),
    (3, &[-0.32175, -0.465631, -0.479003, 0.7, 3.0, 1.0, 0.5, 30.0], 2.2384658193e-05),
    (3, &[-0.049393, -0.74576, 1.060671, 0.7, 3.0, 1.0, 0.5, 30.0], 9.071125511e-06),
    (3, &[1.097, 1.103, 0.542, 2.0, 5.0, 1.0, 0.3, 0.0], -5.0),
    (3, &[-1.055, -1.102, 0.218, 2.0, 5.0, 1.0, 0.3, 0.0], -5.0),
    (3, &[-0.922, -0.523, -1.272, 2.0, 5.0, 1.0, 0.3, 0.0], -2.353369303201069),
    (3, &[-1.105, 0.695, -0.884, 2.0, 5.0, 1.0, 0.3, 0.0], -5.0),
    (3, &[1.113, -0.547, 1.116, 2.0, 5.0, 1.0, 0.3, 0.0], -2.414896717503828),
    (3, &[-0.709861, -0.532932, 0.886781, 2.0, 5.0, 1.0, 0.3, 0.0], -5.7837799732e-05),
    (3, &[0.143958, -0.429923, 0.668154, 2.0, 5.0, 1.0, 0.3, 0.0], 0.000113583984403),
    (4, &[-0.632, -0.744, -0.337, 1.0, 1.0], -3.631076743297),
    (4, &[-1.561, -0.206, -0.384, 1.0, 1.0], -1.441225054501),
    (4, &[-1.56, 1.157, -0.399, 1.0, 1.0], -10.0),
    (4, &[-1.599, 1.473, -0.869, 1.0, 1.0], -10.0),
    (4, &[-0.79, -1.522, -1.281, 1.0, 1.0], -6.095117531245),
    (4, &[-0.47417, 0.573109, 0.316119, 1.0, 1.0], -4.5733138241e-05),
    (4, &[0.0, 0.5, 0.0, 1.0, 1.0], 0.25),
    (4, &[0.0, -0.3, 0.0, 1.0, 1.0], -2.470000000000001),
    (4, &[0.4, 0.2, 0.1, 1.0, 1.0], -0.1517),
    (4, &[-0.2, 0.3, -0.15, 1.0, 1.0], -0.02953125),
    (4, &[0.25, -0.7, 0.05, 1.0, 1.0], -4.994075),
    (4, &[0.671, 0.262, 0.013, 1.1, 0.6], -0.187084964154),
    (4, &[-0.812, -0.682, 1.504, 1.1, 0.6], -4.652185527264001),
    (4, &[-0.409, 1.566, 1.237, 1.1, 0.6], -10.0),
    (4, &[-1.201, 1.114, -1.533, 1.1, 0.6], -10.0),
    (4, &[0.675, 0.991, 0.626, 1.1, 0.6], -3.6191008842802),
    (5, &[0.159, 1.001, -1.106, 1.0, 3.0], -1.315534717324),
    (5, &[0.127, -0.749, -0.323, 1.0, 3.0], -0.735055494681),
    (5, &[-0.988, 0.667, 0.234, 1.0, 3.0], -0.115122272521),
    (5, &[0.894, 0.41, 0.317, 1.0, 3.0], -0.033588480625),
    (5, &[1.35, 1.0, 0.214, 1.0, 3.0], -2.622233943616001),
    (5, &[-0.042698, 0.181314, -0.688731, 1.0, 3.0], -0.00011937632268),
    (5, &[0.0, 0.5, 0.0, 1.0, 3.0], -0.0625),
    (5, &[0.0, -0.3, 0.0, 1.0, 3.0], -0.0081),
    (5, &[0.4, 0.2, 0.1, 1.0, 3.0], 0.0579),
    (5, &[-0.2, 0.3, -0.15, 1.0, 3.0], 0.03299375),
    (5, &[0.25, -0.7, 0.05, 1.0, 3.0], -0.444525),
    (5, &[-0.556, 1.369, -0.412, 0.5, 2.0], -2.1128142538405),
    (5, &[-1.273, -0.533, 0.66, 0.5, 2.0], -3.834226900761999),
    (5, &[1.38, 0.466, 0.52, 0.5, 2.0], -1.847269952967999),
    (5, &[1.399, 0.889, -0.175, 0.5, 2.0], -2.0918730628045),
    (5, &[-0.122, 0.831, -0.583, 0.5, 2.0], -0.251545222778),
    (6, &[-1.249, 0.383, 0.989, 1.0, 1.0, 1.0, 1.0, 1.0], -0.0),
    (6, &[-0.806, 0.588, 1.256, 1.0, 1.0, 1.0, 1.0, 1.0], -0.0),
    (6, &[-1.192, -1.166, -0.022, 1.0, 1.0, 1.0, 1.0, 1.0], -0.0),
    (6, &[-0.53, 1.438, 1.589, 1.0, 1.0, 1.0, 1.0, 1.0], -0.0),
    (6, &[-0.174, 0.938, 0.421, 1.0, 1.0, 1.0, 1.0, 1.0], -0.0),
    (6, &[1.011637, 0.236327, 0.826085, 1.0, 1.0, 1.0, 1.0, 1.0], -0.0),
    (6, &[0.650856, 0.94482, -0.290729, 1.0, 1.0, 1.0, 1.0, 1.0], -1.175353e-09),
    (6, &[0.719545, -0.897662, 0.382076, 1.0, 1.0, 1.0, 1.0, 1.0], -4.35013e-10),
    (6, &[0.0, 0.5, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0], -0.5),
    (6, &[0.0, -0.3, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0], -0.8712),
    (6, &[0.4, 0.2, 0.1, 1.0, 1.0, 1.0, 1.0, 1.0], -0.9032),
    (6, &[-0.2, 0.3, -0.15, 1.0, 1.0, 1.0, 1.0, 1.0], -0.7940125),
    (6, &[0.25, -0.7, 0.05, 1.0, 1.0, 1.0, 1.0, 1.0], -0.198025),
    (6, &[-1.045, 1.51, -1.042, 0.8, 1.2, 1.5, 0.7, 0.9], -0.0),
    (6, &[-1.357, -0.152, -1.543, 0.8, 1.2, 1.5, 0.7, 0.9], -0.0),
    (6, &[-0.062, -0.281, 1.454, 0.8, 1.2, 1.5, 0.7, 0.9], -0.0),
    (6, &[-0.276, 1.119, 0.895, 0.8, 1.2, 1.5, 0.7, 0.9], -0.0),
    (6, &[0.276, -0.839, -0.625, 0.8, 1.2, 1.5, 0.7, 0.9], -0.007135494600999),
    (6, &[-0.140839, 0.819446, -0.520211, 0.8, 1.2, 1.5, 0.7, 0.9], -0.0),
    (6, &[0.502957, 0.926601, -0.604198, 0.8, 1.2, 1.5, 0.7, 0.9], -4.795108e-08),
    (6, &[-0.429486, 0.714406, 0.189971, 0.8, 1.2, 1.5, 0.7, 0.9], -1.438387e-09),
    (7, &[-0.027, -0.336, 0.466, 1.0, 2.0, 1.0, 0.5], -0.078734099609148),
    (7, &[0.017, -0.566, 0.342, 1.0, 2.0, 1.0, 0.5], 0.022856130460625),
    (7, &[1.589, -0.952, -0.526, 1.0, 2.0, 1.0, 0.5], 0.452501350436718),
    (7, &[-1.561, -1.3, -1.423, 1.0, 2.0, 1.0, 0.5], 0.499995462059139),
    (7, &[-0.247, 1.077, 0.633, 1.0, 2.0, 1.0, 0.5], 0.458996353344805),
    (7, &[-0.109739, 0.598312, 0.135389, 1.0, 2.0, 1.0, 0.5], -5.017168013e-05),
    (7, &[0.70412, 0.532952, 0.397555, 1.0, 2.0, 1.0, 0.5], 4.8977803386e-05),
    (7, &[0.328528, -0.615743, -0.251974, 1.0, 2.0, 1.0, 0.5], 4.2046084307e-05),
    (7, &[0.0, 0.5, 0.0, 1.0, 2.0, 1.0, 0.5], -0.188615658336532),
    (7, &[0.0, -0.3, 0.0, 1.0, 2.0, 1.0, 0.5], -0.448311742051722),
    (7, &[0.4, 0.2, 0.1, 1.0, 2.0, 1.0, 0.5], -0.597478474321056),
    (7, &[-0.2, 0.3, -0.15, 1.0, 2.0, 1.0, 0.5], -0.281947892950895),
    (7, &[0.25, -0.7, 0.05, 1.0, 2.0, 1.0, 0.5], 0.049203072491429),
    (7, &[1.492, 1.078, 0.275, 1.5, 1.3, 2.0, -0.2], -0.622286772835895),
    (7, &[0.257, -1.56, -0.373, 1.5, 1.3, 2.0, -0.2], -0.274214040174778),
    (7, &[-0.763, 0.386, -1.39, 1.5, 1.3, 2.0, -0.2], -0.262890287952588),
    (7, &[0.135, -0.398, -0.026, 1.5, 1.3, 2.0, -0.2], -1.932580087528662),
    (7, &[-0.306, -1.273, 0.741, 1.5, 1.3, 2.0, -0.2], -0.307213507067722),
    (8, &[0.961, 0.314, -1.229, 1.0, 1.0], -10.0),
    (8, &[0.317, 1.187, 1.557, 1.0, 1.0], -10.0),
    (8, &[0.827, -1.454, 1.211, 1.0, 1.0], -10.0),
    (8, &[0.528, -0.715, 1.344, 1.0, 1.0], -10.0),
    (8, &[1.043, 1.264, -0.808, 1.0, 1.0], -10.0),
    (8, &[0.080203, -0.149148, 0.214636, 1.0, 1.0], 2.6524630274e-05),
    (8, &[0.0, 0.5, 0.0, 1.0, 1.0], -10.0),
    (8, &[0.0, -0.3, 0.0, 1.0, 1.0], -0.531441),
    (8, &[0.4, 0.2, 0.1, 1.0, 1.0], -5.151091220715617),
    (8, &[-0.2, 0.3, -0.15, 1.0, 1.0], -4.855776277817342),
    (8, &[0.25, -0.7, 0.05, 1.0, 1.0], -10.0),
    (8, &[0.246, -0.388, -0.653, 0.2, 0.5], -10.0),
    (8, &[0.836, 0.373, -0.538, 0.2, 0.5], -10.0),
    (8, &[0.138, 1.371, 0.214, 0.2, 0.5], -10.0),
    (8, &[1.323, 0.211, 1.575, 0.2, 0.5], -2.296634135988279),
    (8, &[-1.507, -0.128, 0.167, 0.2, 0.5], -10.0),
    (8, &[-0.28298, 0.246838, 0.931872, 0.2, 0.5], -0.000193683356713),
    (9, &[0.726, 1.5, 0.395, 1.0], 1.045715340718157),
    (9, &[-0.07, 0.43, 0.107, 1.0], 0.221975761365989),
    (9, &[0.656, 1.43, -1.555, 1.0], 1.555),
    (9, &[-0.575, 1.204, -1.409, 1.0], 1.409),
    (9, &[0.929, -1.501, 0.474, 1.0], 1.102603397686604),
    (9, &[0.0, 0.5, 0.0, 1.0], 0.207036074044316),
    (9, &[0.0, -0.3, 0.0, 1.0], 0.083009442462127),
    (9, &[0.4, 0.2, 0.1, 1.0], -0.255051025721682),
    (9, &[-0.2, 0.3, -0.15, 1.0], 0.276208734813001),
    (9, &[0.25, -0.7, 0.05, 1.0], 0.244901738967324),
    (9, &[0.961, -0.838, -0.38, 0.7], 0.730894362436126),
    (9, &[-0.875, 0.655, 0.092, 0.7], 0.661229400956265),
    (9, &[0.338, -0.558, 0.277, 0.7], 0.231426021432854),
    (9, &[1.454, 0.893, 1.446, 0.7], 1.555425682982326),
    (9, &[-0.809, 0.051, -0.366, 0.7], 0.366),
    (9, &[0.063668, -0.20131, -0.002257, 0.7], 2.4033993382e-05),
    (10, &[-0.493, 0.971, -1.04, 0.3, 1.0, 1.0, 0.5], 0.072748010297912),
    (10, &[0.187, 0.877, 1.394, 0.3, 1.0, 1.0, 0.5], 0.072019865843598),
    (10, &[-1.54, -0.734, -0.022, 0.3, 1.0, 1.0, 0.5], 0.08255012425726),
    (10, &[1.396, -1.078, 1.091, 0.3, 1.0, 1.0, 0.5], 0.378009621242238),
    (10, &[-0.329, 0.153, 1.37, 0.3, 1.0, 1.0, 0.5], -0.038508875837843),
    (10, &[-0.898595, 1.013566, 0.37764, 0.3, 1.0, 1.0, 0.5], -4.9256348851e-05),
    (10, &[0.474058, 1.215308, -0.427315, 0.3, 1.0, 1.0, 0.5], -1.8857688876e-05),
    (10, &[1.334461, -0.724355, 0.039273, 0.3, 1.0, 1.0, 0.5], 1.9042603797e-05),
    (10, &[0.0, 0.5, 0.0, 0.3, 1.0, 1.0, 0.5], -0.427743486328553),
    (10, &[0.0, -0.3, 0.0, 0.3, 1.0, 1.0, 0.5], -0.473361241524337),
    (10, &[0.4, 0.2, 0.1, 0.3, 1.0, 1.0, 0.5], -0.432393819905948),
    (10, &[-0.2, 0.3, -0.15, 0.3, 1.0, 1.0, 0.5], -0.440352945739429),
    (10, &[0.25, -0.7, 0.05, 0.3, 1.0, 1.0, 0.5], -0.345142522641094),
    (10, &[-1.394, -0.546, -1.101, 2.0, 1.5, 1.2, 0.3], 0.299299336940363),
    (10, &[-1.172, -0.628, 0.642, 2.0, 1.5, 1.2, 0.3], 0.286400176213595),
    (10, &[0.257, -1.21, 0.965, 2.0, 1.5, 1.2, 0.3], 0.293300018027135),
    (10, &[0.023, -1.142, 1.025, 2.0, 1.5, 1.2, 0.3], 0.292754585139398),
    (10, &[1.026, -0.906, 1.407, 2.0, 1.5, 1.2, 0.3], 0.299776854814703),
    (10, &[-0.438773, 0.608848, 0.290313, 2.0, 1.5, 1.2, 0.3], 4.7882187453e-05),
    (11, &[0.993, -0.867, -1.597, 1.0], 3.381828244041),
    (11, &[1.175, 1.043, -1.288, 1.0], 1.24737956),
    (11, &[0.853, 0.874, 0.428, 1.0], -0.740713672944),
    (11, &[1.064, 1.551, -0.551, 1.0], -1.207294522304),
    (11, &[1.069, 1.347, -0.597, 1.0], -0.939709694751),
    (11, &[-1.003488, 0.00929, -0.095887, 1.0], -3.1431817838e-05),
    (11, &[0.667593, 0.33124, -0.862058, 1.0], -3.5276745402e-05),
    (11, &[0.010204, 3.3e-05, 1.091243, 1.0], 9.098919535e-05),
    (11, &[0.0, 0.5, 0.0, 1.0], -0.5),
    (11, &[0.0, -0.3, 0.0, 1.0], 0.3),
    (11, &[0.4, 0.2, 0.1, 1.0], -0.1984),
    (11, &[-0.2, 0.3, -0.15, 1.0], -0.2991),
    (11, &[0.25, -0.7, 0.05, 1.0], 0.70015625),
    (11, &[0.587, 0.59, 1.116, 0.3], -0.0482563414608),
    (11, &[0.214, -0.718, -0.795, 0.3], 0.22408326507),
    (11, &[0.137, -1.167, 1.151, 0.3], 0.3575595569907),
    (11, &[1.245, -0.825, 0.631, 0.3], 0.4326478512075),
    (11, &[0.554, -1.21, 0.891, 0.3], 0.4360964342988),
    (11, &[1.011423, 0.575257, 0.749837, 0.3], -2.4845339562e-05),
    (11, &[0.76276, 0.957168, 1.282531, 0.3], -5.0648020127e-05),
    (11, &[-0.207958, 0.007068, -0.402675, 0.3], -1.6709462435e-05),
    (12, &[0.852, -0.62, -1.286, 1.0], -2.142798208),
    (12, &[-0.698, 0.869, -0.107, 1.0], 0.889303301),
    (12, &[1.009, -1.089, -1.259, 1.0], -3.577711697999999),
    (12, &[-0.483, 1.216, -1.082, 1.0], 0.828724283),
    (12, &[-1.365, 0.809, -1.308, 1.0], 1.764777254),
    (12, &[-0.205815, 0.462137, -0.107428, 1.0], -1.0835334876e-05),
    (12, &[-0.062948, -0.445873, 0.088342, 1.0], -4.9342235638e-05),
    (12, &[-0.316805, 0.92703, -0.828645, 1.0], -0.000173411797713),
    (12, &[0.0, 0.5, 0.0, 1.0], 0.125),
    (12, &[0.0, -0.3, 0.0, 1.0], -0.027),
    (12, &[0.4, 0.2, 0.1, 1.0], 0.044),
    (12, &[-0.2, 0.3, -0.15, 1.0], -0.115),
    (12, &[0.25, -0.7, 0.05, 1.0], -0.308625),
    (12, &[0.537, -1.333, -0.81, 0.3], -1.000034157),
    (12, &[0.524, 1.195, -0.291, 0.3], 0.3814836153),
    (12, &[-0.161, -1.501, -0.51, 0.3], -1.166274366),
    (12, &[-0.825, 0.924, 0.686, 0.3], 0.6109213947),
    (12, &[0.91, 0.102, 0.638, 0.3], -0.0343529376),
    (12, &[-0.391156, 0.315808, -0.091449, 0.3], -3.1181477424e-05),
    (12, &[0.184714, -1.095412, 1.320681, 0.3], -1.0869870708e-05),
    (12, &[-0.150687, -0.153267, 0.000228, 0.3], 1.4767458182e-05),
    (13, &[-1.193, -0.368, -0.663, 1.0], -2.139500197265002),
    (13, &[-0.697, 0.765, -0.915, 1.0], -5.137792590380999),
    (13, &[-0.559, -0.696, 1.165, 1.0], -0.336988479609001),
    (13, &[0.443, -0.062, -0.384, 1.0], -0.244426608905),
    (13, &[1.349, 1.406, -0.161, 1.0], -10.0),
    (13, &[-0.342146, 0.07914, 0.282013, 1.0], -6.7983647113e-05),
    (13, &[0.904739, 0.30604, -0.17109, 1.0], -0.000166160196691),
    (13, &[0.350126, 0.288965, -0.226073, 1.0], -7.936613875e-05),
    (13, &[0.0, 0.5, 0.0, 1.0], 0.1875),
    (13, &[0.0, -0.3, 0.0, 1.0], 0.0819),
    (13, &[0.4, 0.2, 0.1, 1.0], 0.1511),
    (13, &[-0.2, 0.3, -0.15, 1.0], 0.03271875),
    (13, &[0.25, -0.7, 0.05, 1.0], 0.29041875),
    (13, &[0.214, 1.16, -0.78, 0.3], -1.7911734427248),
    (13, &[-0.772, -1.27, 0.006, 0.3], -0.7953113711184),
    (13, &[0.859, -1.099, -0.216, 0.3], -0.749800571694),
    (13, &[1.57, -0.06, -0.376, 0.3], -1.1066353879728),
    (13, &[1.086, 1.255, -0.396, 0.3], -1.9812888997083),
    (13, &[-0.864369, -0.507683, 0.999973, 0.3], -3.035915294e-06),
    (13, &[-0.41341, 0.680469, 0.908501, 0.3], -3.87437722e-07),
    (13, &[-0.349456, -0.387176, 0.538054, 0.3], 5.203100699e-06),
    (14, &[-1.205, 0.437, 0.769, 1.0], -3.663970436035),
    (14, &[1.354, 0.512, -0.615, 1.0], -4.227736357945001),
    (14, &[0.048, -0.679, -0.173, 1.0], 0.097089027392),
    (14, &[-0.102, 1.319, 1.299, 1.0], -0.286968290904),
    (14, &[1.364, -0.07, 1.486, 1.0], -10.0),
    (14, &[-0.679833, -0.853927, 0.505866, 1.0], 0.000175109808396),
    (14, &[0.190141, -0.433174, -0.011761, 1.0], -3.073768276e-06),
    (14, &[-0.380392, 0.623734, 0.425551, 1.0], 4.5345164949e-05),
    (14, &[0.0, 0.5, 0.0, 1.0], -0.0),
    (14, &[0.0, -0.3, 0.0, 1.0], -0.0144),
    (14, &[0.4, 0.2, 0.1, 1.0], 0.0203),
    (14, &[-0.2, 0.3, -0.15, 1.0], -0.00390625),
    (14, &[0.25, -0.7, 0.05, 1.0], 0.135875),
    (14, &[-1.155, 1.347, 0.449, 0.3], 0.2881738672215),
    (14, &[1.192, -0.277, 1.571, 0.3], -4.387609790875199),
    (14, &[-1.52, 1.113, 1.022, 0.3], -2.7595938804285),
    (14, &[-0.402, 1.052, -0.916, 0.3], 0.0014924244048),
    (14, &[0.808, -0.101, -0.284, 0.3], -0.0916400219997),
    (14, &[0.596086, -0.94856, 0.699117, 0.3], 2.2757286955e-05),
    (14, &[-0.325703, 0.890374, 0.76049, 0.3], 1.0482676088e-05),
    (14, &[0.634353, 0.99332, -0.7288, 0.3], 6.576364799e-05),
    (15, &[-0.971, 0.96, 0.739, 1.0, 0.6, 0.5, 0.0, 0.0, 0.0], 0.069420168719),
    (15, &[-1.315, 1.53, -0.892, 1.0, 0.6, 0.5, 0.0, 0.0, 0.0], 2.526889709375001),
    (15, &[-0.399, -0.273, 0.245, 1.0, 0.6, 0.5, 0.0, 0.0, 0.0], 0.01888972344),
    (15, &[1.249, 1.424, 0.426, 1.0, 0.6, 0.5, 0.0, 0.0, 0.0], 1.732928746174999),
    (15, &[-0.43, -1.256, -1.38, 1.0, 0.6, 0.5, 0.0, 0.0, 0.0], 2.126611821296),
    (15, &[-0.563968, -0.277906, 0.75098, 1.0, 0.6, 0.5, 0.0, 0.0, 0.0], -3.731173823e-06),
    (15, &[-0.559485, -0.394029, 0.221076, 1.0, 0.6, 0.5, 0.0, 0.0, 0.0], -4.644125213e-06),
    (15, &[-0.778512, -0.728529, 0.536994, 1.0, 0.6, 0.5, 0.0, 0.0, 0.0], -0.000133245053768),
    (15, &[0.0, 0.5, 0.0, 1.0, 0.6, 0.5, 0.0, 0.0, 0.0], 0.0),
    (15, &[0.0, -0.3, 0.0, 1.0, 0.6, 0.5, 0.0, 0.0, 0.0], -0.0144),
    (15, &[0.4, 0.2, 0.1, 1.0, 0.6, 0.5, 0.0, 0.0, 0.0], 0.0236),
    (15, &[-0.2, 0.3, -0.15, 1.0, 0.6, 0.5, 0.0, 0.0, 0.0], -0.0016),
    (15, &[0.25, -0.7, 0.05, 1.0, 0.6, 0.5, 0.0, 0.0, 0.0], 0.13619375),
    (15, &[0.06, 0.266, -0.169, 0.8, 0.7, 0.4, 1.0, 0.5, 20.0], 0.039171818435986),
    (15, &[1.544, -0.276, -0.477, 0.8, 0.7, 0.4, 1.0, 0.5, 20.0], -0.855432957211164),
    (15, &[-0.262, -1.05, 1.405, 0.8, 0.7, 0.4, 1.0, 0.5, 20.0], -1.146706130501041),
    (15, &[0.291, 0.137, -0.237, 0.8, 0.7, 0.4, 1.0, 0.5, 20.0], 0.009064014063676),
    (15, &[-0.8, -0.591, -0.021, 0.8, 0.7, 0.4, 1.0, 0.5, 20.0], 0.055292458676078),
    (15, &[-0.137003, 0.336089, 0.678567, 0.8, 0.7, 0.4, 1.0, 0.5, 20.0], 7.28952576e-07),
    (15, &[-0.988328, -0.546695, -0.314362, 0.8, 0.7, 0.4, 1.0, 0.5, 20.0], -3.3765147147e-05),
    (15, &[-0.97057, -1.129196, 0.548661, 0.8, 0.7, 0.4, 1.0, 0.5, 20.0], -0.000173473227502),
    (16, &[-0.172, 1.534, 0.202, 1.0, 4.9, 5.0, 0.5, 0.0, 3.0], -10.0),
    (16, &[-0.938, -1.428, -1.091, 1.0, 4.9, 5.0, 0.5, 0.0, 3.0], 10.0),
    (16, &[-0.493, 0.904, 1.246, 1.0, 4.9, 5.0, 0.5, 0.0, 3.0], 10.0),
    (16, &[-0.844, 0.897, -0.187, 1.0, 4.9, 5.0, 0.5, 0.0, 3.0], -10.0),
    (16, &[0.12, 0.105, -1.464, 1.0, 4.9, 5.0, 0.5, 0.0, 3.0], 10.0),
    (16, &[0.669429, -1.43842, -0.652008, 1.0, 4.9, 5.0, 0.5, 0.0, 3.0], -0.945739464819781),
    (16, &[-0.738315, -0.142897, 0.591176, 1.0, 4.9, 5.0, 0.5, 0.0, 3.0], -0.051995963911395),
    (16, &[0.860076, -0.966273, -0.290507, 1.0, 4.9, 5.0, 0.5, 0.0, 3.0], 0.441877374796604),
    (16, &[0.0, 0.5, 0.0, 1.0, 4.9, 5.0, 0.5, 0.0, 3.0], -10.0),
    (16, &[0.0, -0.3, 0.0, 1.0, 4.9, 5.0, 0.5, 0.0, 3.0], -10.0),
    (16, &[0.4, 0.2, 0.1, 1.0, 4.9, 5.0, 0.5, 0.0, 3.0], -10.0),
    (16, &[-0.2, 0.3, -0.15, 1.0, 4.9, 5.0, 0.5, 0.0, 3.0], -10.0),
    (16, &[0.25, -0.7, 0.05, 1.0, 4.9, 5.0, 0.5, 0.0, 3.0], -10.0),
    (16, &[-1.388, 0.536, 0.605, 0.01, 2.0, 1.0, 0.5, 0.3, 1.5], 0.603071563439692),
    (16, &[-0.383, 1.341, 1.024, 0.01, 2.0, 1.0, 0.5, 0.3, 1.5], -0.902538871621845),
    (16, &[-0.634, -1.386, 0.171, 0.01, 2.0, 1.0, 0.5, 0.3, 1.5], -0.994135099195461),
    (16, &[0.494, -0.882, -1.46, 0.01, 2.0, 1.0, 0.5, 0.3, 1.5], -0.245100898493721),
    (16, &[-0.041, -1.491, 0.758, 0.01, 2.0, 1.0, 0.5, 0.3, 1.5], -1.230547782399454),
    (16, &[0.998145, 0.202465, -1.404578, 0.01, 2.0, 1.0, 0.5, 0.3, 1.5], 0.000181587474624),
    (16, &[-1.027154, -0.443032, -0.111354, 0.01, 2.0, 1.0, 0.5, 0.3, 1.5], -7.343015822e-05),
    (16, &[-1.266024, -1.02709, 0.405008, 0.01, 2.0, 1.0, 0.5, 0.3, 1.5], -2.8867351288e-05),
    (17, &[0.402, -0.707, -0.174, 1.0, 1.0, 1.0], 0.831702470839182),
    (17, &[-0.855, -1.005, -1.019, 1.0, 1.0, 1.0], 1.667156561334298),
    (17, &[1.01, -0.149, 0.69, 1.0, 1.0, 1.0], 1.232234149827053),
    (17, &[-0.488, 0.982, 0.307, 1.0, 1.0, 1.0], 1.138734824267704),
    (17, &[0.493, -0.343, 0.198, 1.0, 1.0, 1.0], 0.632378051485027),
    (17, &[0.0, 0.5, 0.0, 1.0, 1.0, 1.0], 0.5),
    (17, &[0.0, -0.3, 0.0, 1.0, 1.0, 1.0], 0.3),
    (17, &[0.4, 0.2, 0.1, 1.0, 1.0, 1.0], 0.458257569495584),
    (17, &[-0.2, 0.3, -0.15, 1.0, 1.0, 1.0], 0.390512483795333),
    (17, &[0.25, -0.7, 0.05, 1.0, 1.0, 1.0], 0.744983221287567),
    (17, &[-0.99, 1.516, 0.551, 1.5, 0.7, 2.0], 2.132082184157074),
    (17, &[0.104, 0.444, -1.279, 1.5, 0.7, 2.0], 2.581529902983887),
    (17, &[-0.53, -0.862, 1.098, 1.5, 0.7, 2.0], 2.412163460464485),
    (17, &[-1.559, -0.177, 1.179, 1.5, 0.7, 2.0], 3.323266083237994),
    (17, &[0.904, 0.7, -0.635, 1.5, 0.7, 2.0], 1.9213890808475),
    (18, &[-0.857, 0.654, -0.644, 1.0], 0.049032335413936),
    (18, &[0.714, -0.48, 0.834, 1.0], 0.042088347082601),
    (18, &[0.234, 1.009, 1.554, 1.0], -0.462677291624026),
    (18, &[-0.388, 1.557, -1.568, 1.0], 0.79421425055236),
    (18, &[1.207, -1.505, 0.145, 1.0], -2.181879554858901),
    (18, &[-0.154761, 0.914634, 0.998784, 1.0], -1.4746430255e-05),
    (18, &[0.152519, -0.883227, 0.996192, 1.0], 1.5737453877e-05),
    (18, &[1.376358, -0.82955, -0.199984, 1.0], 10.0),
    (18, &[0.0, 0.5, 0.0, 1.0], 0.341796875),
    (18, &[0.0, -0.3, 0.0, 1.0], 0.064546875),
    (18, &[0.4, 0.2, 0.1, 1.0], 0.161404433470508),
    (18, &[-0.2, 0.3, -0.15, 1.0], 0.0212405),
    (18, &[0.25, -0.7, 0.05, 1.0], 0.490680504385824),
    (18, &[-0.358, 0.864, -0.592, 0.3], 0.149052771491365),
    (18, &[-0.934, 0.909, 0.161, 0.3], 0.006363767542018),
    (18, &[0.818, -0.034, -1.483, 0.3], -0.086346969895262),
    (18, &[0.868, -0.902, -0.09, 0.3], 0.009127091770313),
    (18, &[-1.598, -0.771, 0.53, 0.3], 3.245887941963728),
    (18, &[-1.119398, -0.252294, -0.980593, 0.3], 1.1118683529e-05),
    (18, &[-0.225948, -1.173111, 0.499347, 0.3], -7.3918391969e-05),
    (18, &[0.620607, 1.29788, 0.962355, 0.3], 1.9808359999e-05),
    (19, &[0.845, 0.437, -0.182, 0.1, 3.0, 1.5, 0.4], -1.475849507129767),
    (19, &[0.745, 0.54, -0.941, 0.1, 3.0, 1.5, 0.4], -0.286985919145823),
    (19, &[0.112, 0.313, 0.732, 0.1, 3.0, 1.5, 0.4], -2.033674464891032),
    (19, &[-0.967, -0.606, -0.502, 0.1, 3.0, 1.5, 0.4], -0.500982493099665),
    (19, &[-1.293, -0.485, 0.735, 0.1, 3.0, 1.5, 0.4], -0.156720212413214),
    (19, &[-1.01416, -0.539795, -1.077391, 0.1, 3.0, 1.5, 0.4], 0.000121252590595),
    (19, &[-1.289129, 0.404034, 1.145999, 0.1, 3.0, 1.5, 0.4], 3.3889557061e-05),
    (19, &[0.0, 0.5, 0.0, 0.1, 3.0, 1.5, 0.4], -3.09178028809718),
    (19, &[0.0, -0.3, 0.0, 0.1, 3.0, 1.5, 0.4], -3.66515296607829),
    (19, &[0.4, 0.2, 0.1, 0.1, 3.0, 1.5, 0.4], -3.149485499058736),
    (19, &[-0.2, 0.3, -0.15, 0.1, 3.0, 1.5, 0.4], -3.358491343748791),
    (19, &[0.25, -0.7, 0.05, 0.1, 3.0, 1.5, 0.4], -2.272358001426774),
    (19, &[0.248, -1.047, 0.741, 1.0, 1.0, 1.0, 0.5], -0.044339736553364),
    (19, &[-1.226, 0.804, -1.127, 1.0, 1.0, 1.0, 0.5], 0.401825494095254),
    (19, &[-1.291, -0.794, 0.048, 1.0, 1.0, 1.0, 0.5], 0.199049268793998),
    (19, &[-0.736, 1.229, 1.403, 1.0, 1.0, 1.0, 0.5], 0.446170504111424),
    (19, &[-0.693, 0.8, 0.626, 1.0, 1.0, 1.0, 0.5], -0.161323128029242),
    (19, &[0.419021, 0.947405, -0.847629, 1.0, 1.0, 1.0, 0.5], -6.4861767213e-05),
    (19, &[0.07588, 1.109192, 0.74554, 1.0, 1.0, 1.0, 0.5], 6.7540255875e-05),
    (19, &[-1.252908, 0.446909, -0.148843, 1.0, 1.0, 1.0, 0.5], -4.9562373294e-05),
    (20, &[0.196, -0.784, 1.439, 1.0, 1.0, 1.0], 1.183207324),
    (20, &[1.461, -1.558, -0.544, 1.0, 1.0, 1.0], -4.943881900000001),
    (20, &[-0.573, -0.965, -0.223, 1.0, 1.0, 1.0], 3.323871925999999),
    (20, &[1.274, -1.524, 1.074, 1.0, 1.0, 1.0], -6.563266744),
    (20, &[-0.611, -1.557, 1.279, 1.0, 1.0, 1.0], 10.0),
    (20, &[0.851652, 0.648773, 0.715718, 1.0, 1.0, 1.0], -0.000398400748329),
    (20, &[0.393738, -1.306123, -0.06687, 1.0, 1.0, 1.0], 0.000105564772713),
    (20, &[0.791059, -0.909965, 0.288902, 1.0, 1.0, 1.0], -0.000103068212246),
    (20, &[0.0, 0.5, 0.0, 1.0, 1.0, 1.0], 0.25),
    (20, &[0.0, -0.3, 0.0, 1.0, 1.0, 1.0], 0.09),
    (20, &[0.4, 0.2, 0.1, 1.0, 1.0, 1.0], 0.31),
    (20, &[-0.2, 0.3, -0.15, 1.0, 1.0, 1.0], 0.26),
    (20, &[0.25, -0.7, 0.05, 1.0, 1.0, 1.0], 0.248125),
    (20, &[-0.729, -0.921, -1.227, 0.7, 0.8, 1.5], 4.619579762699999),
    (20, &[-0.425, -1.217, -1.025, 0.7, 0.8, 1.5], 3.3687079055),
    (20, &[-0.8, 0.251, -0.172, 0.7, 0.8, 1.5], 1.27295042),
    (20, &[-0.624, 0.083, 0.877, 0.7, 0.8, 1.5], 1.80086052608),
    (20, &[0.717, -0.501, 1.338, 0.7, 0.8, 1.5], 0.58687577865),
    (21, &[0.932, 0.198, -0.078, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], -1.666837616),
    (21, &[-0.545, -1.171, 1.234, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], -4.207270035000001),
    (21, &[0.347, -1.284, 1.362, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], -0.173223104),
    (21, &[1.239, -1.492, 0.642, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], 2.977973888000001),
    (21, &[-0.838, 0.114, 1.069, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], -1.450155944),
    (21, &[0.40004, 1.2654, -0.216718, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], 0.0003755772592),
    (21, &[0.746339, -0.948138, -0.765359, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], -0.000210061958144),
    (21, &[0.0, 0.5, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], -0.25),
    (21, &[0.0, -0.3, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], -0.09),
    (21, &[0.4, 0.2, 0.1, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], -0.312),
    (21, &[-0.2, 0.3, -0.15, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], -0.224),
    (21, &[0.25, -0.7, 0.05, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], -0.2475),
    (21, &[-0.478, -0.005, 0.529, 1.0, 0.8, 1.5, 1.0, 0.3, 15.0], -0.403712860282822),
    (21, &[-0.985, 0.405, -0.239, 1.0, 0.8, 1.5, 1.0, 0.3, 15.0], -0.856075431425087),
    (21, &[1.544, -0.999, 0.675, 1.0, 0.8, 1.5, 1.0, 0.3, 15.0], -5.741327235104997),
    (21, &[-1.468, -0.723, -1.223, 1.0, 0.8, 1.5, 1.0, 0.3, 15.0], -7.439040970146133),
    (21, &[-1.123, 0.09, -1.042, 1.0, 0.8, 1.5, 1.0, 0.3, 15.0], -3.240963992727036),
    (22, &[0.943, -1.292, 0.394, 1.0], -1.056272983843029),
    (22, &[1.155, -1.195, -0.904, 1.0], -0.327697540076562),
    (22, &[0.848, -0.095, 1.383, 1.0], -1.443903839958016),
    (22, &[-0.519, -0.326, 1.464, 1.0], -2.232122438728799),
    (22, &[-0.5, 1.492, 1.251, 1.0], -3.77544),
    (22, &[0.825928, 0.161362, -0.631513, 1.0], -9.288549747e-06),
    (22, &[1.036756, -1.080664, 0.09769, 1.0], -0.000814877130833),
    (22, &[0.638414, -0.19625, 0.312429, 1.0], -4.3134088451e-05),
    (22, &[0.0, 0.5, 0.0, 1.0], -0.25),
    (22, &[0.0, -0.3, 0.0, 1.0], -0.09),
    (22, &[0.4, 0.2, 0.1, 1.0], -0.03208),
    (22, &[-0.2, 0.3, -0.15, 1.0], -0.11186),
    (22, &[0.25, -0.7, 0.05, 1.0], -0.49005859375),
    (22, &[-0.959, 0.147, 1.412, 0.4], -0.79920553223756),
    (22, &[-1.224, 1.116, 0.877, 0.4], -0.906389003448525),
    (22, &[0.798, 0.323, -1.28, 0.4], -0.551266847344006),
    (22, &[1.467, -1.272, 0.907, 0.4], 1.308922517338622),
    (22, &[0.714, -0.584, 0.591, 0.4], -0.187043835558035),
    (22, &[0.862481, 0.71665, -0.037663, 0.4], 0.000117643537216),
    (22, &[1.08589, -1.140213, 0.387902, 0.4], -0.000172391798146),
    (22, &[1.007116, 0.898657, -0.474074, 0.4], 3.9627431015e-05),
    (23, &[-0.286, 0.802, -1.461, 1.0], -9.34762675353674),
    (23, &[1.387, -0.37, 0.97, 1.0], -10.0),
    (23, &[-0.091, 1.0, -0.636, 1.0], -0.332121797738441),
    (23, &[0.144, -1.519, -0.034, 1.0], -2.460405628007567),
    (23, &[-1.347, 1.15, 0.567, 1.0], -10.0),
    (23, &[-0.47309, -0.79974, 0.756303, 1.0], -9.3522947042e-05),
    (23, &[-0.680704, 0.287358, 0.48657, 1.0], -4.4438926295e-05),
    (23, &[0.0, 0.5, 0.0, 1.0], 0.421875),
    (23, &[0.0, -0.3, 0.0, 1.0], 0.753571),
    (23, &[0.4, 0.2, 0.1, 1.0], 0.250103),
    (23, &[-0.2, 0.3, -0.15, 1.0], 0.526218171875),
    (23, &[0.25, -0.7, 0.05, 1.0], 0.056024171875),
    (23, &[-0.24, 1.518, 1.43, 0.4], -10.0),
    (23, &[1.462, -1.336, 0.653, 0.4], -10.0),
    (23, &[0.728, 0.339, -1.549, 0.4], -7.073536557928549),
    (23, &[1.356, -0.197, 0.304, 0.4], -8.860373322851405),
    (23, &[1.007, -0.719, -1.506, 0.4], -10.0),
    (23, &[-0.620371, -0.591347, 0.247791, 0.4], -2.150176228e-06),
    (24, &[1.355, -0.734, -1.468, 1.0, 7.0, 1.0, 0.1, 0.05, 0.2, 1.0, 3.0, 0.5, 0.5], 1.401874002986581),
    (24, &[-1.163, 1.583, 0.767, 1.0, 7.0, 1.0, 0.1, 0.05, 0.2, 1.0, 3.0, 0.5, 0.5], 1.804240852896446),
    (24, &[-0.928, -1.131, 1.273, 1.0, 7.0, 1.0, 0.1, 0.05, 0.2, 1.0, 3.0, 0.5, 0.5], 1.404651272051778),
    (24, &[0.527, 0.266, -1.18, 1.0, 7.0, 1.0, 0.1, 0.05, 0.2, 1.0, 3.0, 0.5, 0.5], 0.639531636668845),
    (24, &[-0.277, 1.429, -1.59, 1.0, 7.0, 1.0, 0.1, 0.05, 0.2, 1.0, 3.0, 0.5, 0.5], 1.606096954609281),
    (24, &[0.0, 0.5, 0.0, 1.0, 7.0, 1.0, 0.1, 0.05, 0.2, 1.0, 3.0, 0.5, 0.5], 0.75),
    (24, &[0.0, -0.3, 0.0, 1.0, 7.0, 1.0, 0.1, 0.05, 0.2, 1.0, 3.0, 0.5, 0.5], 0.746625465702804),
    (24, &[0.4, 0.2, 0.1, 1.0, 7.0, 1.0, 0.1, 0.05, 0.2, 1.0, 3.0, 0.5, 0.5], 0.84541262659132),
    (24, &[-0.2, 0.3, -0.15, 1.0, 7.0, 1.0, 0.1, 0.05, 0.2, 1.0, 3.0, 0.5, 0.5], 1.0),
    (24, &[0.25, -0.7, 0.05, 1.0, 7.0, 1.0, 0.1, 0.05, 0.2, 1.0, 3.0, 0.5, 0.5], 1.004950975679639),
    (24, &[-0.259, -1.417, 1.593, 0.8, 3.0, 0.0, 0.2, -0.1, 0.3, 0.5, 5.0, 1.0, 0.0], 1.888479296283124),
    (24, &[-1.266, 1.452, 1.092, 0.8, 3.0, 0.0, 0.2, -0.1, 0.3, 0.5, 5.0, 1.0, 0.0], 1.61886962077635),
    (24, &[0.741, -1.465, 0.625, 0.8, 3.0, 0.0, 0.2, -0.1, 0.3, 0.5, 5.0, 1.0, 0.0], 1.438355152265666),
    (24, &[-0.022, -0.028, -1.135, 0.8, 3.0, 0.0, 0.2, -0.1, 0.3, 0.5, 5.0, 1.0, 0.0], 0.087065085293508),
    (24, &[0.039, 0.966, -1.179, 0.8, 3.0, 0.0, 0.2, -0.1, 0.3, 0.5, 5.0, 1.0, 0.0], 0.684257015622132),
    (25, &[1.204, -0.256, -0.748, 2.0, 1.5, 0.1, 0.6, 1.0, 1.0, 0.0], 0.819291651145211),
    (25, &[-0.835, -0.129, 0.472, 2.0, 1.5, 0.1, 0.6, 1.0, 1.0, 0.0], 0.578132068665491),
    (25, &[0.224, 1.248, 0.037, 2.0, 1.5, 0.1, 0.6, 1.0, 1.0, 0.0], 0.384936169591883),
    (25, &[0.04, 1.565, -0.911, 2.0, 1.5, 0.1, 0.6, 1.0, 1.0, 0.0], 0.489414768897438),
    (25, &[-1.547, -0.549, -0.598, 2.0, 1.5, 0.1, 0.6, 1.0, 1.0, 0.0], 1.193923156389195),
    (25, &[0.0, 0.5, 0.0, 2.0, 1.5, 0.1, 0.6, 1.0, 1.0, 0.0], 0.5),
    (25, &[0.0, -0.3, 0.0, 2.0, 1.5, 0.1, 0.6, 1.0, 1.0, 0.0], 0.5),
    (25, &[0.4, 0.2, 0.1, 2.0, 1.5, 0.1, 0.6, 1.0, 1.0, 0.0], 0.609166446588786),
    (25, &[-0.2, 0.3, -0.15, 2.0, 1.5, 0.1, 0.6, 1.0, 1.0, 0.0], 0.373021364388171),
    (25, &[0.25, -0.7, 0.05, 2.0, 1.5, 0.1, 0.6, 1.0, 1.0, 0.0], 0.490172084775038),
    (25, &[-1.203, -0.262, -1.489, 3.0, 1.0, 0.15, 0.8, 1.5, 0.5, 30.0], 0.860577800856304),
    (25, &[1.347, -0.05, 1.212, 3.0, 1.0, 0.15, 0.8, 1.5, 0.5, 30.0], 0.849835723328066),
    (25, &[0.632, 0.736, 0.827, 3.0, 1.0, 0.15, 0.8, 1.5, 0.5, 30.0], 0.320911175588515),
    (25, &[-0.635, 0.733, -0.941, 3.0, 1.0, 0.15, 0.8, 1.5, 0.5, 30.0], 0.268405065069584),
    (25, &[0.175, 0.305, 0.882, 3.0, 1.0, 0.15, 0.8, 1.5, 0.5, 30.0], 0.265755644426883),
    (25, &[-1.063, -0.499, 1.038, 1.0, 2.0, 0.2, 0.5, 1.0, 0.0, 45.0], 1.123340676486447),
    (25, &[0.975, 1.529, -1.221, 1.0, 2.0, 0.2, 0.5, 1.0, 0.0, 45.0], 0.897990399235796),
    (25, &[-0.927, -1.259, 0.716, 1.0, 2.0, 0.2, 0.5, 1.0, 0.0, 45.0], 1.373364531616979),
    (25, &[0.785, 0.474, 0.894, 1.0, 2.0, 0.2, 0.5, 1.0, 0.0, 45.0], 0.76266536564955),
    (25, &[0.051, 0.199, 1.347, 1.0, 2.0, 0.2, 0.5, 1.0, 0.0, 45.0], 0.827627831186493),
    (25, &[-0.489433, 0.219364, 0.42222, 1.0, 2.0, 0.2, 0.5, 1.0, 0.0, 45.0], 5.750251742e-05),
    (25, &[0.474, 0.499, 0.284, 2.0, 1.0, 0.1, 0.7, 1.0, 2.0, 0.0], 0.579429011125003),
    (25, &[-0.019, 0.822, 0.232, 2.0, 1.0, 0.1, 0.7, 1.0, 2.0, 0.0], 0.832776717048763),
    (25, &[-1.187, -0.237, -0.252, 2.0, 1.0, 0.1, 0.7, 1.0, 2.0, 0.0], 1.813454984743975),
    (25, &[-0.217, 0.195, -0.443, 2.0, 1.0, 0.1, 0.7, 1.0, 2.0, 0.0], 0.367195208883625),
    (25, &[-0.348, -0.234, -0.411, 2.0, 1.0, 0.1, 0.7, 1.0, 2.0, 0.0], 0.998044357456482),
    (25, &[0.660462, -1.33681, -0.10966, 2.0, 1.0, 0.1, 0.7, 1.0, 2.0, 0.0], -5.1798821893e-05),
    (26, &[1.51, -1.311, -1.546, 0.0, 2.0, 0.3, 0.2, 0.0, 1.0, 0.0], 1.919785788440994),
    (26, &[0.709, -0.335, -0.164, 0.0, 2.0, 0.3, 0.2, 0.0, 1.0, 0.0], 0.253668217262462),
    (26, &[0.294, -0.426, -0.835, 0.0, 2.0, 0.3, 0.2, 0.0, 1.0, 0.0], 0.403459889685365),
    (26, &[-1.551, 1.196, 1.405, 0.0, 2.0, 0.3, 0.2, 0.0, 1.0, 0.0], 1.59277588595214),
    (26, &[-0.685, -0.111, -0.564, 0.0, 2.0, 0.3, 0.2, 0.0, 1.0, 0.0], 0.722215215810145),
    (26, &[0.086438, 1.401323, -0.053402, 0.0, 2.0, 0.3, 0.2, 0.0, 1.0, 0.0], 5.6152757795e-05),
    (26, &[0.0, 0.5, 0.0, 0.0, 2.0, 0.3, 0.2, 0.0, 1.0, 0.0], -0.1),
    (26, &[0.0, -0.3, 0.0, 0.0, 2.0, 0.3, 0.2, 0.0, 1.0, 0.0], -0.1),
    (26, &[0.4, 0.2, 0.1, 0.0, 2.0, 0.3, 0.2, 0.0, 1.0, 0.0], -0.083081795906401),
    (26, &[-0.2, 0.3, -0.15, 0.0, 2.0, 0.3, 0.2, 0.0, 1.0, 0.0], 0.149894873938875),
    (26, &[0.25, -0.7, 0.05, 0.0, 2.0, 0.3, 0.2, 0.0, 1.0, 0.0], 0.028195490995451),
    (26, &[-1.413, 1.257, 1.077, 0.0, 1.5, 0.4, 0.5, 0.0, 0.7, 0.0], 0.857248333073988),
    (26, &[-0.829, -0.785, 0.634, 0.0, 1.5, 0.4, 0.5, 0.0, 0.7, 0.0], 1.031982431077796),
    (26, &[0.95, -0.097, -0.36, 0.0, 1.5, 0.4, 0.5, 0.0, 0.7, 0.0], 0.108562892708737),
    (26, &[-0.853, 0.954, 1.163, 0.0, 1.5, 0.4, 0.5, 0.0, 0.7, 0.0], 0.66115893055668),
    (26, &[1.145, -1.234, 0.3, 0.0, 1.5, 0.4, 0.5, 0.0, 0.7, 0.0], 0.95465404488353),
    (26, &[1.553, 0.689, -0.13, 0.0, 1.0, 0.3, 0.2, 0.0, 0.0, 0.0], 0.787688686496503),
    (26, &[-1.136, -1.406, 0.742, 0.0, 1.0, 0.3, 0.2, 0.0, 0.0, 0.0], 0.818309641002607),
    (26, &[-1.38, 0.989, 0.53, 0.0, 1.0, 0.3, 0.2, 0.0, 0.0, 0.0], 1.144206656129687),
    (26, &[-0.085, 1.253, 1.384, 0.0, 1.0, 0.3, 0.2, 0.0, 0.0, 0.0], 0.788137729923257),
    (26, &[0.373, -1.281, 0.283, 0.0, 1.0, 0.3, 0.2, 0.0, 0.0, 0.0], 0.138315927285676),
    (27, &[-0.632, -2.003, 3.429, 0.0], 0.552623479995792),
    (27, &[1.842, -3.026, -2.169, 0.0], 0.109949192431123),
    (27, &[-1.259, 0.583, -1.402, 0.0], 0.741418214190766),
    (27, &[-0.483, 2.507, -2.546, 0.0], 0.668450524065728),
    (27, &[1.761, -1.355, 3.556, 0.0], 0.837076211353316),
    (27, &[0.0, 0.5, 0.0, 0.0], 0.433012701892219),
    (27, &[0.0, -0.3, 0.0, 0.0], 0.259807621135332),
    (27, &[0.4, 0.2, 0.1, 0.0], 0.4),
    (27, &[-0.2, 0.3, -0.15, 0.0], 0.359807621135332),
    (27, &[0.25, -0.7, 0.05, 0.0], 0.731217782649107),
    (28, &[3.614, -1.38, 0.848, 0.0], 0.12),
    (28, &[-3.114, -0.717, 0.986, 0.0], 0.055303107384742),
    (28, &[1.105, -1.259, -3.729, 0.0], 0.086458071181805),
    (28, &[-3.006, 0.484, -2.631, 0.0], 0.154727636223977),
    (28, &[-1.551, 0.947, 3.206, 0.0], 0.316705401269664),
    (28, &[0.0, 0.5, 0.0, 0.0], 0.25),
    (28, &[0.0, -0.3, 0.0, 0.0], 0.15),
    (28, &[0.4, 0.2, 0.1, 0.0], 0.2),
    (28, &[-0.2, 0.3, -0.15, 0.0], 0.023205080756888),
    (28, &[0.25, -0.7, 0.05, 0.0], 0.13349364905389),
    (30, &[0.049, -0.785, 0.275, 1.0], 10.0),
    (30, &[-0.718, 0.903, -1.101, 1.0], -10.0),
    (30, &[-0.762, -0.196, 1.306, 1.0], -10.0),
    (30, &[-1.071, -0.984, -1.179, 1.0], -10.0),
    (30, &[-0.916, -0.537, -0.336, 1.0], 10.0),
    (30, &[-0.193542, 0.83141, -0.945325, 1.0], 0.526349540766205),
    (30, &[1.058125, -0.539142, 1.074926, 1.0], 0.454022420777619),
    (30, &[0.641068, 0.81611, -0.982428, 1.0], -0.093375356337674),
    (30, &[0.0, 0.5, 0.0, 1.0], 10.0),
    (30, &[0.0, -0.3, 0.0, 1.0], 10.0),
    (30, &[0.4, 0.2, 0.1, 1.0], 10.0),
    (30, &[-0.2, 0.3, -0.15, 1.0], 10.0),
    (30, &[0.25, -0.7, 0.05, 1.0], 10.0),
    (30, &[0.831, -0.308, -0.08, 0.01], 10.0),
    (30, &[-0.331, 0.877, 1.29, 0.01], -10.0),
    (30, &[-0.238, 1.348, -0.798, 0.01], 3.570844446582669),
    (30, &[1.529, 0.081, 0.582, 0.01], 10.0),
    (30, &[-0.38, -0.731, -1.168, 0.01], -10.0),
    (30, &[0.061861, 0.974416, 0.920274, 0.01], -0.000777359344593),
    (30, &[1.03499, -0.821415, 1.044138, 0.01], -0.003912106311409),
    (30, &[0.628557, 1.311066, -0.897551, 0.01], 0.003297393915964),
    (31, &[1.233, -0.449, 0.636, 1.0, 0.6, 0.4], -0.695742631236),
    (31, &[-0.126, 0.085, -0.938, 1.0, 0.6, 0.4], -1.675425288049),
    (31, &[-1.033, -0.524, 0.581, 1.0, 0.6, 0.4], -0.399346122816),
    (31, &[0.139, -1.592, 0.674, 1.0, 0.6, 0.4], -5.914076841081003),
    (31, &[-0.214, -1.379, -0.768, 1.0, 0.6, 0.4], -3.209558577769),
    (31, &[0.939484, -0.215403, -0.065892, 1.0, 0.6, 0.4], -0.000185244742025),
    (31, &[0.0, 0.5, 0.0, 1.0, 0.6, 0.4], -0.2025),
    (31, &[0.0, -0.3, 0.0, 1.0, 0.6, 0.4], -0.0841),
    (31, &[0.4, 0.2, 0.1, 1.0, 0.6, 0.4], 0.0639),
    (31, &[-0.2, 0.3, -0.15, 1.0, 0.6, 0.4], -0.06935625),
    (31, &[0.25, -0.7, 0.05, 1.0, 0.6, 0.4], -0.4761),
    (31, &[-0.923, 1.033, 0.16, 0.5, 1.0, 0.3], -2.276918241361999),
    (31, &[-0.554, -0.805, -0.668, 0.5, 1.0, 0.3], -1.2849949630445),
    (31, &[-0.704, -0.492, 0.93, 0.5, 1.0, 0.3], -1.0449402642),
    (31, &[0.923, 0.634, 1.232, 0.5, 1.0, 0.3], -1.5404874078605),
    (31, &[0.493, -1.237, -1.458, 0.5, 1.0, 0.3], -3.920807481058),
    (31, &[1.237042, -0.050651, -1.016898, 0.5, 1.0, 0.3], 8.4745523197e-05),
    (32, &[-1.074, -0.774, 0.091, 0.3, 1.0, 1.0, 0.5], 0.237021526509431),
    (32, &[1.031, 0.274, -0.225, 0.3, 1.0, 1.0, 0.5], 0.167352297674061),
    (32, &[-0.825, 1.541, 0.811, 0.3, 1.0, 1.0, 0.5], 0.437724351226015),
    (32, &[-0.508, -1.453, 1.542, 0.3, 1.0, 1.0, 0.5], 0.454431833075333),
    (32, &[-0.781, 1.113, -1.225, 0.3, 1.0, 1.0, 0.5], 0.371938415261591),
    (32, &[0.206325, 0.142969, 0.821111, 0.3, 1.0, 1.0, 0.5], -1.0432140401e-05),
    (32, &[0.0, 0.5, 0.0, 0.3, 1.0, 1.0, 0.5], -0.278800783071405),
    (32, &[0.0, -0.3, 0.0, 0.3, 1.0, 1.0, 0.5], -0.413931185271228),
    (32, &[0.4, 0.2, 0.1, 0.3, 1.0, 1.0, 0.5], -0.339457020769207),
    (32, &[-0.2, 0.3, -0.15, 0.3, 1.0, 1.0, 0.5], -0.396954628127771),
    (32, &[0.25, -0.7, 0.05, 0.3, 1.0, 1.0, 0.5], -0.100795901676131),
    (32, &[0.49, -0.459, 1.245, 2.0, 1.5, 1.2, 0.3], 0.295929848038334),
    (32, &[-0.649, -1.278, -0.964, 2.0, 1.5, 1.2, 0.3], 0.299707550905755),
    (32, &[0.978, 1.532, 0.457, 2.0, 1.5, 1.2, 0.3], 0.299956444559766),
    (32, &[0.582, -0.697, -0.728, 2.0, 1.5, 1.2, 0.3], 0.265718294800236),
    (32, &[-1.322, 1.551, -1.461, 2.0, 1.5, 1.2, 0.3], 0.299999893972829),
    (33, &[0.36, -0.48, -1.003, 1.0, 0.0, 1.0], -1.21961284),
    (33, &[-0.205, 1.378, -0.807, 1.0, 0.0, 1.0], -2.548366899375),
    (33, &[-1.073, 0.414, 0.503, 1.0, 0.0, 1.0], 0.901153466241),
    (33, &[0.034, -1.025, 1.197, 1.0, 0.0, 1.0], -2.483432663664),
    (33, &[-1.245, -1.043, -0.826, 1.0, 0.0, 1.0], 0.632452500625001),
    (33, &[0.993144, 0.96586, 0.19909, 1.0, 0.0, 1.0], 0.000334373867565),
    (33, &[-1.282151, 1.323174, 0.9752, 1.0, 0.0, 1.0], 0.000639515813473),
    (33, &[0.992445, -0.565174, 0.806752, 1.0, 0.0, 1.0], -0.000149693270014),
    (33, &[0.0, 0.5, 0.0, 1.0, 0.0, 1.0], -0.25),
    (33, &[0.0, -0.3, 0.0, 1.0, 0.0, 1.0], -0.09),
    (33, &[0.4, 0.2, 0.1, 1.0, 0.0, 1.0], -0.0244),
    (33, &[-0.2, 0.3, -0.15, 1.0, 0.0, 1.0], -0.1109),
    (33, &[0.25, -0.7, 0.05, 1.0, 0.0, 1.0], -0.48859375),
    (33, &[0.044, -0.076, 0.172, 0.5, 0.3, 1.2], -0.01780275417088),
    (33, &[0.726, 1.261, -0.101, 0.5, 0.3, 1.2], -0.63429296576128),
    (33, &[-1.466, 1.059, -1.541, 0.5, 0.3, 1.2], 1.43824118008192),
    (33, &[-0.582, -1.142, 0.327, 0.5, 0.3, 1.2], -0.64488737251328),
    (33, &[0.902, -1.188, -0.658, 0.5, 0.3, 1.2], -0.49827048165248),
    (33, &[0.800934, -0.560556, 0.442039, 0.5, 0.3, 1.2], -8.7994169498e-05),
    (33, &[-0.998574, -1.020155, -0.511823, 0.5, 0.3, 1.2], -5.292957819e-05),
    (33, &[1.168077, -1.302935, 0.898184, 0.5, 0.3, 1.2], -0.00024990901276),
    (34, &[1.123, 0.605, -1.253, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0], 1.224421354641),
    (34, &[0.597, 0.941, -0.293, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0], -0.758453624719),
    (34, &[-1.103, 0.509, -0.579, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0], 1.221056458881),
    (34, &[-1.172, -1.073, -0.312, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0], 0.735404005056),
    (34, &[-1.194, -0.368, 0.165, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0], 1.897014004496),
    (34, &[-0.138294, -0.019135, 1.278739, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0], -3.7378577e-07),
    (34, &[-0.654359, -0.428301, -1.051302, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0], -9.8752162047e-05),
    (34, &[-0.56882, 0.323752, -0.681984, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0], -0.000126747863614),
    (34, &[0.0, 0.5, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0], -0.25),
    (34, &[0.0, -0.3, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0], -0.09),
    (34, &[0.4, 0.2, 0.1, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0], -0.0144),
    (34, &[-0.2, 0.3, -0.15, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0], -0.0884),
    (34, &[0.25, -0.7, 0.05, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0], -0.48609375),
    (34, &[0.167, -0.308, 0.961, 0.5, 0.3, 1.2, 1.0, 0.4, 25.0], 0.019122739111082),
    (34, &[-1.319, -0.545, 1.387, 0.5, 0.3, 1.2, 1.0, 0.4, 25.0], 4.071974214363179),
    (34, &[1.166, 1.347, 0.849, 0.5, 0.3, 1.2, 1.0, 0.4, 25.0], -1.402205409534954),
    (34, &[0.114, 0.92, 0.232, 0.5, 0.3, 1.2, 1.0, 0.4, 25.0], -0.317373515026963),
    (34, &[-1.224, -0.783, -1.288, 0.5, 0.3, 1.2, 1.0, 0.4, 25.0], 3.818562420926564),
    (34, &[0.168388, -0.728059, 0.89365, 0.5, 0.3, 1.2, 1.0, 0.4, 25.0], -1.78188419e-06),
    (34, &[-1.361014, 0.14162, -0.077371, 0.5, 0.3, 1.2, 1.0, 0.4, 25.0], 2.1398278714e-05),
    (34, &[0.6211, -0.410484, 0.663143, 0.5, 0.3, 1.2, 1.0, 0.4, 25.0], -2.9054825632e-05),
    (35, &[1.2, -0.57, -0.296, 1.0], 10.0),
    (35, &[0.122, -1.277, 0.659, 1.0], 9.669908549563804),
    (35, &[0.946, 0.948, 1.219, 1.0], 10.0),
    (35, &[-0.585, -1.135, 0.837, 1.0], 10.0),
    (35, &[0.618, -0.411, -0.501, 1.0], 1.439013262676404),
    (35, &[0.714912, -0.243704, -0.119852, 1.0], 6.3884591071e-05),
    (35, &[0.526258, 0.436204, -0.825505, 1.0], 0.001273584277592),
    (35, &[-0.015139, 0.628091, 0.568284, 1.0], -0.000873225710374),
    (35, &[0.0, 0.5, 0.0, 1.0], -0.765625),
    (35, &[0.0, -0.3, 0.0, 1.0], 0.145111),
    (35, &[0.4, 0.2, 0.1, 1.0], 1.282679),
    (35, &[-0.2, 0.3, -0.15, 1.0], 1.168825921875),
    (35, &[0.25, -0.7, 0.05, 1.0], 1.454786124999999),
    (35, &[-1.108, 1.062, -0.126, 0.2], 0.029037571239479),
    (35, &[0.999, -0.513, -0.572, 0.2], 2.950966665375199),
    (35, &[0.042, 0.786, 1.225, 0.2], 6.428408203527876),
    (35, &[-0.47, 0.619, -0.308, 0.2], 0.411288949053709),
    (35, &[1.157, 0.832, 0.177, 0.2], 0.333563128580814),
    (35, &[1.190049, -0.821304, 0.077993, 0.2], 0.000197612186379),
    (35, &[-0.062328, -0.942297, -0.720289, 0.2], -0.000302439936426),
    (35, &[0.89648, 0.139708, 1.110068, 0.2], -0.000221617417909),
    (36, &[-0.44, -0.724, 1.232, 1.0], -0.189493020928),
    (36, &[0.963, -0.623, -1.329, 1.0], 0.634899652736),
    (36, &[-0.976, 1.485, -1.475, 1.0], 2.800498733199002),
    (36, &[0.992, 0.093, 0.173, 1.0], -0.908488429425),
    (36, &[0.126, -0.287, 0.183, 1.0], -0.871826395609),
    (36, &[-0.245629, -0.761793, 0.853812, 1.0], -0.00014509918901),
    (36, &[0.437244, -0.607465, -0.72285, 1.0], 0.000225559626281),
    (36, &[-0.877061, -0.173783, 1.048176, 1.0], -5.8230248724e-05),
    (36, &[0.0, 0.5, 0.0, 1.0], -0.8125),
    (36, &[0.0, -0.3, 0.0, 1.0], -0.9181),
    (36, &[0.4, 0.2, 0.1, 1.0], -0.8089),
    (36, &[-0.2, 0.3, -0.15, 1.0], -0.85118125),
    (36, &[0.25, -0.7, 0.05, 1.0], -0.65700625),
    (36, &[-1.312, 1.343, -1.271, 0.2], 0.8227456190302),
    (36, &[-1.156, 0.552, 0.451, 0.2], -0.0669186595458),
    (36, &[0.981, 0.616, 1.378, 0.2], 0.0955886984262),
    (36, &[-1.435, -1.566, -0.842, 0.2], 0.3423917583054),
    (36, &[0.892, -1.111, 0.1, 0.2], -0.0228679795586),
    (36, &[0.544082, -1.158368, 0.614248, 0.2], -2.9118302147e-05),
    (36, &[-1.276905, -1.190667, -0.278753, 0.2], -2.2256060224e-05),
    (36, &[-0.423115, 1.377578, 1.072946, 0.2], -4.1226564979e-05),
    (37, &[0.865, -1.1, 0.088, 1.0, -0.95, -1.0, 0.0], 1.764186674238999),
    (37, &[1.282, 0.792, -0.326, 1.0, -0.95, -1.0, 0.0], 1.424538651376),
    (37, &[-0.067, -0.711, 1.474, 1.0, -0.95, -1.0, 0.0], -0.317185163009),
    (37, &[0.904, 0.577, -0.627, 1.0, -0.95, -1.0, 0.0], 2.257106439031),
    (37, &[0.742, -0.042, 0.954, 1.0, -0.95, -1.0, 0.0], 1.761540581696),
    (37, &[1.282701, -0.207279, 0.114272, 1.0, -0.95, -1.0, 0.0], -8.6809229956e-05),
    (37, &[-0.208537, -1.512764, 0.874192, 1.0, -0.95, -1.0, 0.0], 2.7296950973e-05),
    (37, &[-0.23824, 0.473441, 1.37198, 1.0, -0.95, -1.0, 0.0], -7.6690600314e-05),
    (37, &[0.0, 0.5, 0.0, 1.0, -0.95, -1.0, 0.0], 1.175),
    (37, &[0.0, -0.3, 0.0, 1.0, -0.95, -1.0, 0.0], 1.0774),
    (37, &[0.4, 0.2, 0.1, 1.0, -0.95, -1.0, 0.0], 1.1806),
    (37, &[-0.2, 0.3, -0.15, 1.0, -0.95, -1.0, 0.0], 1.14119375),
    (37, &[0.25, -0.7, 0.05, 1.0, -0.95, -1.0, 0.0], 1.31524375),
    (37, &[-0.436, 1.221, 0.591, 1.0, -0.8, -0.5, 0.3], 0.773081658858499),
    (37, &[-0.158, 0.201, 0.976, 1.0, -0.8, -0.5, 0.3], 0.945631914929),
    (37, &[0.093, 1.473, -1.577, 1.0, -0.8, -0.5, 0.3], -3.377440790141501),
    (37, &[1.271, 0.685, -0.034, 1.0, -0.8, -0.5, 0.3], 0.227922604118501),
    (37, &[1.12, -1.124, -0.52, 1.0, -0.8, -0.5, 0.3], 0.924193825023999),
    (37, &[-0.791, -1.323958, -0.034005, 1.0, -0.8, -0.5, 0.3], 0.00017452124573),
    (37, &[-1.220667, -0.85355, -1.534218, 1.0, -0.8, -0.5, 0.3], -0.000138102147419),
    (37, &[0.861859, 1.517813, -0.892961, 1.0, -0.8, -0.5, 0.3], 0.000971805585684),
    ];

    #[test]
    fn values_match_pov_ray() {
        let mut wrong = Vec::new();
        for &(id, args, pov) in POV_VALUES {
            assert_eq!(arity(id), Some(args.len()), "arity of {id}");
            let ours = call(id, args);
            if !agrees(ours, pov) {
                wrong.push(format!("{id} {args:?}: ours {ours}, POV-Ray {pov}"));
            }
        }
        assert!(wrong.is_empty(), "{} of {} differ:\n{}", wrong.len(), POV_VALUES.len(), wrong.join("\n"));
    }

    /// A point, f_hetero_mf's parameters, POV-Ray's value there and its noise samples.
    type HeteroCase = ([f64; 3], [f64; 6], f64, &'static [f64]);

    /// (x y z, f_hetero_mf's parameters, POV-Ray's value, POV-Ray's own noise at the points the
    /// octaves sample, read with f_noise_generator). rayscene's noise is not POV-Ray's, so the
    /// fractal is checked on POV-Ray's noise samples.
    #[rustfmt::skip]
    const HETERO_MF: &[HeteroCase] = &[
    ([0.856, 1.294, -0.508], [0.5, 2.0, 3.0, 0.3, 1.0, 0.0], 0.269483353679732, &[0.449932003166919, 0.52273749057033, 0.433618837096643]),
    ([1.977, 0.594, -1.819], [0.5, 2.0, 3.0, 0.3, 1.0, 0.0], -0.095003647249589, &[0.31272790926945, 0.601963768464557, 0.289638872509163]),
    ([-1.507, -1.695, 0.28], [0.5, 2.0, 3.0, 0.3, 1.0, 0.0], 0.914189980904133, &[0.665395758773775, 1.0, 0.105129773831575]),
    ([-0.712, -0.956, -0.21], [0.8, 2.1, 4.5, 0.2, 0.0, 1.0], 0.639793209387395, &[0.728854968586828, 0.516880827290258, 0.348828732667178, 0.118790358833749, 0.337040051769033, 0.121138221527736]),
    ([-1.687, 1.636, 1.353], [0.8, 2.1, 4.5, 0.2, 0.0, 1.0], -0.354258592714891, &[0.009941716329959, 0.574997348594243, 0.405272128804913, 0.780387127119222, 1.0, 1.0]),
    ([0.235, -0.222, -0.766], [0.8, 2.1, 4.5, 0.2, 0.0, 1.0], -0.226706963009257, &[0.076368194145693, 0.63135259312415, 0.534901708449782, 0.456200923542333, 0.762606095440615, 0.73110537571945]),
    ([0.411, -0.613, 1.902], [0.3, 1.9, 2.0, 0.5, 2.0, 2.0], 0.208024449769603, &[0.341726431908502, 0.692568277911867]),
    ([1.825, 0.907, 1.304], [0.3, 1.9, 2.0, 0.5, 2.0, 2.0], 0.536001711051864, &[0.482157632476813, 0.451561328127939]),
    ([-1.699, -1.505, -0.618], [0.3, 1.9, 2.0, 0.5, 2.0, 2.0], 0.443052847908794, &[0.446427242501525, 0.447161542561063]),
    ([-1.495, -0.31, 1.944], [0.5, 2.0, 3.3, 0.1, 1.7, 3.0], 0.451263799176231, &[0.686873382702691, 0.370304963805374, 0.569506949847154, 0.3642570875743, 0.588857434069536]),
    ([1.338, 1.835, -1.113], [0.5, 2.0, 3.3, 0.1, 1.7, 3.0], 0.291320930820349, &[0.585193635140222, 0.484109798960282, 0.369490567708679, 0.637674737723388, 0.362479804745283]),
    ([-1.113, -1.906, -0.905], [0.5, 2.0, 3.3, 0.1, 1.7, 3.0], 0.177230790593911, &[0.517702643227953, 0.614039922872937, 0.540250968122603, 0.417643132495315, 0.431953302485537]),
    ([-1.774, 0.113, -0.798], [0.9, 2.5, 1.0, 0.4, 1.0, -1.0], 0.198304377366487, &[0.399152188683243]),
    ([0.695, 0.244, 0.389], [0.9, 2.5, 1.0, 0.4, 1.0, -1.0], 0.443357069329826, &[0.521678534664913]),
    ([-0.801, 0.939, 0.757], [0.9, 2.5, 1.0, 0.4, 1.0, -1.0], 0.074427592974619, &[0.33721379648731]),
    ([0.857, -0.116, -0.145], [0.6, 2.0, 5.0, 0.0, 1.0, 2.0], -0.383630607142384, &[0.339138513978961, 0.534323225793372, 0.622588534668635, 0.509961607963615, 0.565697210323578]),
    ([-0.856, -1.84, -0.136], [0.6, 2.0, 5.0, 0.0, 1.0, 2.0], 0.137210435732156, &[0.564897835197407, 0.468259087307663, 0.583911083787356, 0.627093405274787, 0.389889189535566]),
    ([0.465, -1.256, 1.44], [0.6, 2.0, 5.0, 0.0, 1.0, 2.0], 0.134969376106407, &[0.576866401954822, 0.318178106309421, 0.550485442111796, 0.593223904288118, 0.632495898456542]),
    ];

    #[test]
    fn hetero_mf_matches_pov_ray_on_its_noise() {
        for &(p, k, pov, samples) in HETERO_MF {
            let mut next = samples.iter();
            let mut points = Vec::new();
            let ours = hetero_mf(DVec3::from(p), &k, |q| {
                points.push(q);
                *next.next().expect("more noise samples than POV-Ray takes")
            });
            assert!(next.next().is_none(), "fewer noise samples than POV-Ray takes: {p:?} {k:?}");
            assert!(agrees(ours, pov), "{p:?} {k:?}: ours {ours}, POV-Ray {pov}");
            // Each octave samples the point scaled by the lacunarity once more.
            for (i, q) in points.iter().enumerate() {
                let expected = DVec3::from(p) * k[1].powi(i as i32);
                assert!((*q - expected).length() <= 1e-9 * expected.length().max(1.0), "{p:?} {k:?} octave {i}");
            }
        }
    }

    #[test]
    fn every_id_of_the_range_is_here() {
        for id in 0..=37u16 {
            assert!(arity(id).is_some(), "{id}");
        }
        assert_eq!(arity(38), None);
    }

    #[test]
    fn non_finite_input_gives_a_value_without_panicking() {
        let odd = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0, -0.0, 1e300, -1e-300];
        for id in 0..=37u16 {
            let n = arity(id).unwrap();
            for (i, &v) in odd.iter().enumerate() {
                for slot in 0..n {
                    let mut args = vec![0.3; n];
                    args[slot] = v;
                    args[(slot + i) % n] = odd[(i + 1) % odd.len()];
                    let _ = call(id, &args);
                }
            }
        }
    }

    #[test]
    fn huge_octave_counts_stay_bounded() {
        let p = DVec3::new(0.3, 0.2, 0.1);
        for octaves in [1e9, f64::INFINITY, f64::NAN] {
            let mut calls = 0;
            let _ = hetero_mf(p, &[0.5, 2.0, octaves, 0.3, 1e12, 2.0], |_| {
                calls += 1;
                0.5
            });
            assert!(calls <= MAX_OCTAVES as usize + 1, "{octaves}: {calls}");
        }
    }
}
