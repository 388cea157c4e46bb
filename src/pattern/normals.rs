//! Normal perturbation: `normal { PATTERN amount [accuracy A] }`.
//!
//! ```pov
//! normal { bumps 0.4 scale 0.2 }            // bumps, dents, wrinkles, quilted, ripples, waves,
//! normal { gradient x, 0.5 accuracy 0.02 }  // facets: their own formulas; all others: the slope
//! normal { checker 0.5 }                    // block patterns: the slope of the index
//! ```
//!
//! Everything here was measured with POV-Ray 3.7 by lighting a plane from three directions and
//! solving for the shading normal (`tools/pattern-probe/README.md`), with POV-Ray's own noise
//! read back from renders where a formula uses noise:
//!
//! * The perturbation acts on the normal **already turned to face the ray**: a plane with
//!   normal +z or -z seen from -z shades the same.
//! * It is computed in **pattern space**: the normal is carried into pattern space (inverse
//!   transpose of the point map, then normalised), perturbed there, and carried back with the
//!   transpose and normalised; see [`in_pattern_space`]. So a uniform `scale` leaves the bump
//!   depth alone, while `scale <1, 1, 0.1>` on `gradient x` flattens its tilt tenfold.
//! * The generic route ([`slope_normal`]) samples the shaped value (wave, slope map) at the four
//!   unit [`PYRAMID`] vectors times `accuracy` and returns
//!   `normalize(N - amount * sum_i v_i d_i / (10 accuracy))`: for a linear pattern that is
//!   `N - (2/15) amount grad v`, independent of `accuracy`.

use glam::{DMat3, DVec3};

use super::noise::{NoiseGenerator, dnoise, noise};
use super::patterns::{Facets, Pattern, PatternEnv};
use super::spec::PatternSpec;

/// POV-Ray's default `accuracy`, the distance of the slope samples.
pub const DEFAULT_ACCURACY: f64 = 0.02;

/// The default bump amount when a normal pattern gives none.
pub const DEFAULT_AMOUNT: f64 = 0.5;

/// The tetrahedron of sample directions (unit vectors). Measured: a sample crossing the
/// discontinuity of `gradient x` at x = 1 moves the normal by exactly `d_i / (10 accuracy)`
/// for these vectors; the two with z = +-0.8165 are interchangeable.
pub const PYRAMID: [DVec3; 4] = [
    DVec3::new(0.942_809_041_582_063_4, -1.0 / 3.0, 0.0),
    DVec3::new(-0.471_404_520_791_031_7, -1.0 / 3.0, 0.816_496_580_927_726),
    DVec3::new(-0.471_404_520_791_031_7, -1.0 / 3.0, -0.816_496_580_927_726),
    DVec3::new(0.0, 1.0, 0.0),
];

/// The generic normal of any pattern: `eval` is the shaped value (after frequency, phase, wave
/// and slope map; for block patterns the list index as a float) at a pattern-space point, `p`
/// the pattern-space point and `normal` the unit normal facing the ray, in pattern space.
/// `accuracy` should be > 0; values <= 0 or non-finite fall back to 0.02.
pub fn slope_normal(eval: impl Fn(DVec3) -> f64, p: DVec3, normal: DVec3, amount: f64, accuracy: f64) -> DVec3 {
    let delta = if accuracy > 0.0 && accuracy.is_finite() { accuracy } else { DEFAULT_ACCURACY };
    let sum: DVec3 = PYRAMID.iter().map(|&d| d * eval(p + d * delta)).sum();
    (normal - sum * (amount / (10.0 * delta))).normalize_or(normal)
}

/// Run a pattern-space perturbation for a world-space normal: `pattern_from_world` is the
/// linear part of the map from the normal's space to the pattern's (the product of the
/// pattern's inverse transformations). A singular map leaves the normal alone.
pub fn in_pattern_space(normal: DVec3, pattern_from_world: DMat3, perturb: impl FnOnce(DVec3) -> DVec3) -> DVec3 {
    if pattern_from_world.determinant().abs() < 1e-300 {
        return normal;
    }
    let to_pattern = pattern_from_world.inverse().transpose();
    let n = (to_pattern * normal).normalize_or(normal);
    (pattern_from_world.transpose() * perturb(n)).normalize_or(normal)
}

/// `bumps`: `N + amount DNoise(p)` (matches POV-Ray with its own noise to 5e-5).
pub fn bumps(p: DVec3, normal: DVec3, amount: f64) -> DVec3 {
    (normal + dnoise(p) * amount).normalize_or(normal)
}

/// `dents`: `N + amount Noise(p)^3 DNoise(p)` (matched likewise).
pub fn dents(p: DVec3, normal: DVec3, amount: f64, generator: NoiseGenerator) -> DVec3 {
    let n = noise(p, generator);
    (normal + dnoise(p) * (amount * n * n * n)).normalize_or(normal)
}

/// `wrinkles`: `N + amount sum_{i<10} 0.5^i |DNoise(2^i p)|`, the absolute value taken per
/// component (matched likewise; nine octaves or no absolute value do not).
pub fn wrinkles(p: DVec3, normal: DVec3, amount: f64) -> DVec3 {
    let mut sum = DVec3::ZERO;
    let (mut scale, mut weight) = (1.0, 1.0);
    for _ in 0..10 {
        sum += dnoise(p * scale).abs() * weight;
        scale *= 2.0;
        weight *= 0.5;
    }
    (normal + sum * amount).normalize_or(normal)
}

/// `quilted`: with `v = fract(p) - 0.5` and the pigment's Bezier `q(|v|)`,
/// `N + amount q v 2 / sqrt 3` (matched to 1e-5).
pub fn quilted(p: DVec3, normal: DVec3, amount: f64, control0: f64, control1: f64) -> DVec3 {
    let v = p - p.floor() - DVec3::splat(0.5);
    let t = v.length();
    let it = 1.0 - t;
    let q = t * t * t + 3.0 * t * it * it * control0 + 3.0 * t * t * it * control1;
    (normal + v * (amount * q * 2.0 / 3f64.sqrt())).normalize_or(normal)
}

/// `facets size S` (our own formula, not POV-Ray's): the normal snapped to a jittered lattice
/// of directions with spacing `size` (clamped to at least 1e-3).
pub fn facets_size(normal: DVec3, size: f64) -> DVec3 {
    let s = if size.is_finite() { size.max(1e-3) } else { 0.1 };
    let cell = (normal / s).round();
    let jitter = DVec3::new(hash_unit(cell, 1), hash_unit(cell, 2), hash_unit(cell, 3)) - DVec3::splat(0.5);
    ((cell + jitter * 0.5) * s).normalize_or(normal)
}

/// `facets coords C` (our own formula): each crackle cell of the point scaled by `coords`
/// tilts the normal by its own random direction, so facet borders are crackle's.
pub fn facets_coords(p: DVec3, normal: DVec3, amount: f64, coords: f64) -> DVec3 {
    let c = if coords.is_finite() && coords != 0.0 { coords } else { 1.0 };
    let cell = super::cellular::nearest_feature(p / c).floor();
    let tilt = DVec3::new(hash_unit(cell, 4), hash_unit(cell, 5), hash_unit(cell, 6)) - DVec3::splat(0.5);
    (normal + tilt * amount).normalize_or(normal)
}

fn hash_unit(cell: DVec3, salt: u64) -> f64 {
    let k = (cell.x as i64 as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15)
        ^ (cell.y as i64 as u64).wrapping_mul(0xc2b2_ae3d_27d4_eb4f).rotate_left(17)
        ^ (cell.z as i64 as u64).wrapping_mul(0x1656_67b1_9e37_79f9).rotate_left(34);
    (super::noise::splitmix(k ^ salt.wrapping_mul(0x2545_f491_4f6c_dd1d)) >> 11) as f64 / (1u64 << 53) as f64
}

/// The perturbed normal of a whole `normal { }` pattern at a point: the special formulas for
/// bumps, dents, wrinkles, quilted, ripples, waves and facets, the slope route for every other
/// pattern (block patterns by their list index), all in pattern space as POV-Ray does.
///
/// `p` and `normal` (unit, facing the ray) are in the space the spec's warp list starts from;
/// `slope_map` shapes the value for the slope route (POV-Ray's `slope_map`, identity if none).
/// Block patterns with a list of normals pick their entry with [`PatternSpec::block`] instead.
pub fn perturb(
    spec: &PatternSpec,
    p: DVec3,
    normal: DVec3,
    amount: f64,
    accuracy: f64,
    slope_map: Option<&dyn Fn(f64) -> f64>,
) -> DVec3 {
    let linear = spec.pattern_from_world_linear();
    if let Some(n) = special(spec, p, normal, amount, linear) {
        return n;
    }
    let Some(world_from_pattern) = invert(linear) else { return normal };
    let shaped = |q: DVec3| match spec.pattern.block_count() {
        Some(_) => spec.block(q) as f64,
        None => slope_map.map_or_else(|| spec.evaluate(q), |f| f(spec.evaluate(q))),
    };
    // Samples sit at accuracy * d_i in pattern space, i.e. world_from_pattern * (accuracy * d_i).
    in_pattern_space(normal, linear, |n| {
        slope_normal(|off| shaped(p + world_from_pattern * off), DVec3::ZERO, n, amount, accuracy)
    })
}

fn invert(m: DMat3) -> Option<DMat3> {
    (m.determinant().abs() > 1e-300).then(|| m.inverse())
}

/// The normal-only formulas, or `None` for patterns that take the slope route.
fn special(spec: &PatternSpec, p: DVec3, normal: DVec3, amount: f64, linear: DMat3) -> Option<DVec3> {
    let q = spec.pattern_point(p);
    let env = PatternEnv {
        generator: spec.generator.unwrap_or_default(),
        frequency: spec.frequency,
        phase: spec.phase,
        number_of_waves: spec.number_of_waves,
        ..PatternEnv::default()
    };
    if let Pattern::Image(m) = &spec.pattern
        && m.bump
    {
        return Some(in_pattern_space(normal, linear, |n| m.bump(q, n, amount)));
    }
    let has_formula = matches!(
        spec.pattern,
        Pattern::Bumps
            | Pattern::Dents
            | Pattern::Wrinkles
            | Pattern::Quilted { .. }
            | Pattern::Ripples
            | Pattern::Waves
            | Pattern::Facets(_)
    );
    if !has_formula {
        return None;
    }
    // Dispatched inside the closure, so that no call allocates.
    let perturbed = |n: DVec3| match spec.pattern {
        Pattern::Bumps => bumps(q, n, amount),
        Pattern::Dents => dents(q, n, amount, env.generator),
        Pattern::Wrinkles => wrinkles(q, n, amount),
        Pattern::Quilted { control0, control1 } => quilted(q, n, amount, control0, control1),
        Pattern::Ripples => (n + super::waves::ripples_normal(q, &env, amount)).normalize_or(n),
        Pattern::Waves => (n + super::waves::waves_normal(q, &env, amount)).normalize_or(n),
        Pattern::Facets(Facets::Size(s)) => facets_size(n, s),
        Pattern::Facets(Facets::Coords(c)) => facets_coords(q, n, amount, c),
        _ => n,
    };
    Some(in_pattern_space(normal, linear, perturbed))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec3, b: DVec3, tol: f64) -> bool {
        (a - b).abs().max_element() < tol
    }

    #[test]
    fn the_pyramid_is_a_regular_unit_tetrahedron() {
        let sum: DVec3 = PYRAMID.iter().sum();
        assert!(sum.length() < 1e-12);
        for (i, a) in PYRAMID.iter().enumerate() {
            assert!((a.length() - 1.0).abs() < 1e-12);
            for b in &PYRAMID[i + 1..] {
                assert!((a.dot(*b) + 1.0 / 3.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn slope_normal_matches_povray_on_gradient() {
        // `normal { gradient x 1 }` on a plane facing -z: POV-Ray's normal (-0.13215, 0, -0.99123).
        let n = DVec3::NEG_Z;
        let ramp = |q: DVec3| q.x - q.x.floor();
        let got = slope_normal(ramp, DVec3::new(0.3, 0.5, 0.0), n, 1.0, 0.02);
        assert!(close(got, DVec3::new(-0.13215, 0.0, -0.99123), 2e-5), "{got}");
        // Independent of accuracy for a linear pattern.
        assert!(close(slope_normal(ramp, DVec3::new(0.3, 0.5, 0.0), n, 1.0, 0.04), got, 1e-9));
        // Near the ramp's drop (accuracy 0.2): the first vertex wraps at x = 0.85, as measured.
        let wrapped = |q: DVec3| if q.x > 1.0 { q.x - 1.0 } else { q.x };
        let got = slope_normal(wrapped, DVec3::new(0.9, 0.5, 0.0), n, 1.0, 0.2);
        assert!(close(got, DVec3::new(0.31633, -0.15596, -0.93574), 2e-5), "{got}");
    }

    #[test]
    fn pattern_space_round_trip_matches_povray_scaling() {
        // `gradient x 1 scale <1, 1, 0.1>` tilts the normal by 0.01334 in POV-Ray.
        let pattern_from_world = DMat3::from_diagonal(DVec3::new(1.0, 1.0, 10.0));
        let ramp = |q: DVec3| q.x - q.x.floor();
        let got =
            in_pattern_space(DVec3::NEG_Z, pattern_from_world, |n| slope_normal(ramp, DVec3::splat(0.3), n, 1.0, 0.02));
        assert!((got.x / got.z - 0.01334 / 0.99991).abs() < 1e-4, "{got}");
        // A uniform scale changes nothing.
        let got = in_pattern_space(DVec3::NEG_Z, DMat3::from_diagonal(DVec3::splat(2.0)), |n| {
            slope_normal(ramp, DVec3::splat(0.3), n, 1.0, 0.02)
        });
        assert!(close(got, DVec3::new(-0.13215, 0.0, -0.99123), 2e-5));
        assert_eq!(in_pattern_space(DVec3::Z, DMat3::ZERO, |n| n * 2.0), DVec3::Z);
    }

    #[test]
    fn perturb_routes_by_pattern_and_scales_in_pattern_space() {
        use glam::DAffine3;
        let mut spec = PatternSpec::new(Pattern::Gradient(DVec3::X));
        let p = DVec3::new(0.3, 0.45, 0.0);
        assert!(close(perturb(&spec, p, DVec3::NEG_Z, 1.0, 0.02, None), DVec3::new(-0.13215, 0.0, -0.99123), 2e-5));
        // `rotate z*90`: the tilt follows the pattern (POV-Ray: (0, -0.13215, -0.99123)).
        spec.warps = vec![crate::pattern::warp::Warp::Transform(
            DAffine3::from_rotation_z(std::f64::consts::FRAC_PI_2).inverse(),
        )];
        assert!(close(perturb(&spec, p, DVec3::NEG_Z, 1.0, 0.02, None), DVec3::new(0.0, -0.13215, -0.99123), 2e-5));
        // `scale <2, 1, 1>` on gradient <1, 1, 0>: POV-Ray (-0.04689, -0.09378, -0.99449).
        let mut spec = PatternSpec::new(Pattern::Gradient(DVec3::new(1.0, 1.0, 0.0)));
        spec.warps =
            vec![crate::pattern::warp::Warp::Transform(DAffine3::from_scale(DVec3::new(2.0, 1.0, 1.0)).inverse())];
        assert!(close(
            perturb(&spec, p, DVec3::NEG_Z, 1.0, 0.02, None),
            DVec3::new(-0.04689, -0.09378, -0.99449),
            5e-5
        ));
        let bumps_spec = PatternSpec::new(Pattern::Bumps);
        assert!(close(perturb(&bumps_spec, p, DVec3::NEG_Z, 0.5, 0.02, None), bumps(p, DVec3::NEG_Z, 0.5), 1e-12));
    }

    #[test]
    fn block_patterns_take_the_slope_of_their_index() {
        // `normal { hexagon 0.5 }` on the plane y = 0 seen from +y, measured in POV-Ray.
        let spec = PatternSpec::new(Pattern::Hexagon);
        let got = perturb(&spec, DVec3::new(0.74, 0.0, 0.427), DVec3::Y, 0.5, 0.02, None);
        assert!(close(got, DVec3::new(-0.87039, 0.49236, 0.0), 5e-5), "{got}");
        let got = perturb(&spec, DVec3::new(0.0, 0.0, 0.86), DVec3::Y, 0.5, 0.02, None);
        assert!(close(got, DVec3::new(0.39466, 0.61396, -0.6836), 5e-5), "{got}");
        let got = perturb(&spec, DVec3::new(-0.74, 0.0, 0.427), DVec3::Y, 0.5, 0.02, None);
        assert!(close(got, DVec3::new(0.43519, 0.49236, -0.75377), 5e-5), "{got}");
    }

    #[test]
    fn quilted_matches_povray() {
        // `normal { quilted 0.5 }` on the plane z = 0.3 facing -z.
        let got = quilted(DVec3::new(0.1, 0.9, 0.3), DVec3::NEG_Z, 0.5, 1.0, 1.0);
        assert!(close(got, DVec3::new(-0.18805, 0.18806, -0.96399), 5e-5), "{got}");
        let got = quilted(DVec3::new(0.3, 0.2, 0.3), DVec3::NEG_Z, 0.5, 1.0, 1.0);
        assert!(close(got, DVec3::new(-0.08332, -0.12498, -0.98865), 5e-5), "{got}");
    }

    #[test]
    fn special_normals_stay_unit_and_finite() {
        let p = DVec3::new(0.3, 1.1, -2.7);
        for n in [
            bumps(p, DVec3::Z, 0.5),
            dents(p, DVec3::Z, 2.0, NoiseGenerator::Perlin),
            wrinkles(p, DVec3::Z, 1.0),
            quilted(p, DVec3::Z, 1.0, 0.2, 1.0),
            facets_size(DVec3::new(0.6, 0.8, 0.0), 0.1),
            facets_coords(p, DVec3::Z, 0.3, 0.5),
            slope_normal(|_| f64::NAN, p, DVec3::Z, 1.0, -1.0),
            perturb(&PatternSpec::new(Pattern::Checker), p, DVec3::Z, 0.5, 0.02, None),
            perturb(&PatternSpec::new(Pattern::Ripples), p, DVec3::Z, 0.5, 0.02, None),
            perturb(&PatternSpec::new(Pattern::Facets(Facets::Size(0.2))), p, DVec3::Z, 0.5, 0.02, None),
        ] {
            assert!((n.length() - 1.0).abs() < 1e-9, "{n}");
        }
    }
}
