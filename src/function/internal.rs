//! The built-in functions that `functions.inc` names as `internal(N)`, written from
//! POV-Ray's documented definitions. Each takes x, y, z and then its own parameters;
//! the surface is where the value is 0, the inside where it is negative.

/// How many arguments internal function `id` takes (x, y, z included), or `None` if
/// rayscene does not have it.
pub fn arity(id: u16) -> Option<usize> {
    Some(match id {
        // f_rounded_box: radius of curvature, then the box's half sizes.
        60 => 7,
        // f_sphere: radius.
        61 => 4,
        // f_torus: major and minor radius.
        70 => 5,
        _ => return None,
    })
}

/// Evaluates internal function `id`; `a` has `arity(id)` values.
pub fn call(id: u16, a: &[f64]) -> f64 {
    let (x, y, z) = (a[0], a[1], a[2]);
    match id {
        60 => rounded_box(x, y, z, a[3], a[4], a[5], a[6]),
        61 => (x * x + y * y + z * z).sqrt() - a[3],
        70 => {
            let ring = (x * x + z * z).sqrt() - a[3];
            (ring * ring + y * y).sqrt() - a[4]
        }
        _ => 0.0,
    }
}

/// A box of half sizes `sx, sy, sz` with edges rounded to radius `r`: the distance to
/// the box shrunk by `r`, minus `r`.
fn rounded_box(x: f64, y: f64, z: f64, r: f64, sx: f64, sy: f64, sz: f64) -> f64 {
    let dx = (x.abs() - (sx - r)).max(0.0);
    let dy = (y.abs() - (sy - r)).max(0.0);
    let dz = (z.abs() - (sz - r)).max(0.0);
    (dx * dx + dy * dy + dz * dz).sqrt() - r
}
