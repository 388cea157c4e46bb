//! Fog along rays and the sky sphere behind everything (POV-Ray 3.7's constant and
//! ground fogs, and `sky_sphere`).

use glam::DVec3;

use super::pigment::{self, Sample};
use crate::geometry::Ray;
use crate::pattern::noise::NoiseGenerator;
use crate::scene::flat::{FlatPigment, PatternNode};
use crate::scene::graph::{Colour, Fog, FogTurbulence, Rainbow, RainbowArc};

/// How much of the light along `ray` over `dist` (infinite for a ray that hits
/// nothing) survives the fogs, and the fogs' own light added: the seen colour becomes
/// `kept * colour + added`. As in POV-Ray, each fog keeps `k = exp(-depth / distance)`
/// of the light (at least its colour's transmit), tinted by its filter, and adds
/// `(1 - k)` of its colour; the fogs' losses multiply and their colours add.
pub fn through_fogs(fogs: &[Fog], ray: &Ray, dist: f64, generator: NoiseGenerator) -> (DVec3, DVec3) {
    let mut kept = DVec3::ONE;
    let mut added = DVec3::ZERO;
    for fog in fogs {
        let depth = match fog.ground {
            None => dist,
            Some(g) => ground_depth(g.offset, g.alt, ray.origin.dot(g.up), ray.dir.dot(g.up), dist),
        };
        let depth = fog.turbulence.map_or(depth, |t| depth * stirred(&t, ray, dist, fog.distance, generator));
        let k = if depth.is_finite() { (-depth / fog.distance).exp() } else { 0.0 };
        let k = k.max(fog.colour.transmit);
        let filter = fog.colour.filter;
        kept *= k * (DVec3::splat(1.0 - filter) + filter * fog.colour.rgb);
        added += (1.0 - k) * fog.colour.rgb;
    }
    (kept, added)
}

/// How much of a stirred fog's optical depth is left along `ray` over `dist`:
/// `exp(-turb_depth * T / 2.7)`, where `T` is the turbulence (about 1 on average with the
/// default omega, more with a larger one) at the point `turb_depth` of the way along the
/// ray, scaled by the turbulence amount; a ray that hits nothing is sampled as if it
/// ended at the fog's `distance`; the noise is the scene's `noise_generator`. The scale was chosen so that the thinning's mean and
/// spread match POV-Ray's renders: about a sixth of the fog gone at `turb_depth 0.5`.
fn stirred(t: &FogTurbulence, ray: &Ray, dist: f64, fog_distance: f64, generator: NoiseGenerator) -> f64 {
    let reach = if dist.is_finite() { dist } else { fog_distance };
    let at = (ray.origin + ray.dir * (t.depth * reach)) * t.turbulence.amount;
    let turb = t.turbulence.scalar(at, generator);
    (-t.depth * turb / 2.7).exp()
}

/// How the rainbows change the light along `ray` over `dist`, as `(kept, added)` like
/// `through_fogs`; each is applied to the colour in the order written.
pub fn through_rainbows(rainbows: &[Rainbow], ray: &Ray, dist: f64) -> (DVec3, DVec3) {
    let dir = ray.dir.normalize_or_zero();
    rainbows.iter().fold((DVec3::ONE, DVec3::ZERO), |(kept, added), r| {
        let (k, a) = rainbow(r, dir, dist);
        (k * kept, k * added + a)
    })
}

/// One rainbow seen along the unit direction `dir`: a fog of the colour map's colour
/// at the ray's place across the band, faded at the ends of its arc. Unlike a fog's,
/// its filter only acts on the light it takes away, `filter * (1 - k)`.
fn rainbow(r: &Rainbow, dir: DVec3, dist: f64) -> (DVec3, DVec3) {
    let untouched = (DVec3::ONE, DVec3::ZERO);
    let theta = dir.dot(r.direction).clamp(-1.0, 1.0).acos().to_degrees();
    // Jitter moves the band's edges too, so it comes before the test for the band.
    let jitter = if r.jitter > 0.0 { r.jitter * (2.0 * direction_hash(dir) - 1.0) } else { 0.0 };
    let index = (theta - (r.angle - r.width / 2.0)) / r.width + jitter;
    if !(0.0..=1.0).contains(&index) {
        return untouched;
    }
    let fade = r.arc.map_or(1.0, |arc| arc_fade(&arc, r.direction, dir));
    if fade <= 0.0 {
        return untouched;
    }
    let c = map_colour(&r.colours, index);
    let k = if dist.is_finite() { (-dist / r.distance).exp() } else { 0.0 };
    let k = k.max(c.transmit);
    let filter = c.filter * (1.0 - k);
    let kept = k * (DVec3::splat(1.0 - filter) + filter * c.rgb);
    let added = (1.0 - k) * c.rgb;
    (DVec3::splat(1.0 - fade) + fade * kept, fade * added)
}

/// How much of a rainbow shows along `dir` for its arc: 1 within `falloff_angle / 2`
/// of `up` around the direction, 0 beyond `arc_angle / 2`, and a smooth step between.
fn arc_fade(arc: &RainbowArc, direction: DVec3, dir: DVec3) -> f64 {
    let across = dir - dir.dot(direction) * direction;
    let right = direction.cross(arc.up);
    let phi = across.dot(right).atan2(across.dot(arc.up)).to_degrees().abs();
    let (half_arc, half_falloff) = (arc.arc_angle / 2.0, arc.falloff_angle / 2.0);
    if phi >= half_arc {
        0.0
    } else if phi <= half_falloff {
        1.0
    } else {
        let t = (half_arc - phi) / (half_arc - half_falloff);
        t * t * (3.0 - 2.0 * t)
    }
}

/// A colour map's colour at `v`: below the first entry or above the last, that entry;
/// between two, a linear blend.
fn map_colour(map: &[(f64, Colour)], v: f64) -> Colour {
    let mix = |a: [f64; 5], b: [f64; 5], t: f64| std::array::from_fn(|i| a[i] + (b[i] - a[i]) * t);
    match pigment::map_lookup(map, v) {
        pigment::Pick::One(c) => *c,
        pigment::Pick::Blend(a, b, t) => Colour::from_array(mix(a.to_array(), b.to_array(), t)),
        pigment::Pick::Average(_) => unreachable!("a map lookup picks one entry or a blend"),
    }
}

/// A number in [0, 1) that depends only on the direction: jitter that is the same on
/// every run and every thread.
fn direction_hash(dir: DVec3) -> f64 {
    let mut h: u64 = 0x9e37_79b9_7f4a_7c15;
    for c in dir.to_array() {
        h = (h ^ c.to_bits()).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        h ^= h >> 31;
    }
    h = h.wrapping_mul(0x94d0_49bb_1331_11eb);
    h ^= h >> 29;
    (h >> 11) as f64 / (1u64 << 53) as f64
}

/// The fog's optical depth along a ray starting at height `h0`, rising `dh` per unit,
/// for `dist`: density 1 at or below `offset`, `1 / (1 + ((h - offset) / alt)^2)` above.
fn ground_depth(offset: f64, alt: f64, h0: f64, dh: f64, dist: f64) -> f64 {
    if dh.abs() < 1e-10 {
        let density = if h0 <= offset { 1.0 } else { 1.0 / (1.0 + ((h0 - offset) / alt).powi(2)) };
        return density * dist;
    }
    // The density integrated over height from the offset to h.
    let integral = |h: f64| {
        if h <= offset { h - offset } else { alt * ((h - offset) / alt).atan() }
    };
    let h1 = if dist.is_finite() { h0 + dh * dist } else { dh.signum() * f64::INFINITY };
    ((integral(h1) - integral(h0)) / dh).abs()
}

/// The sky seen along the unit direction `dir`: its pigments layered, later ones on
/// top, over the background.
pub fn sky(layers: &[FlatPigment], patterns: &[PatternNode<FlatPigment>], dir: DVec3, background: DVec3) -> DVec3 {
    layers.iter().fold(background, |below, &p| {
        let s: Sample = pigment::sample(p, dir, patterns);
        let opacity = 1.0 - s.filter - s.transmit;
        opacity * s.rgb + s.transmitted() * below
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::graph::{Colour, GroundFog};

    fn fog(distance: f64, ground: Option<GroundFog>) -> Fog {
        Fog { distance, colour: Colour::rgb(DVec3::new(0.5, 0.5, 0.5)), ground, turbulence: None }
    }

    #[test]
    fn constant_fog_keeps_exp_minus_distance() {
        let ray = Ray::new(DVec3::ZERO, DVec3::Z);
        let (k, added) = through_fogs(&[fog(10.0, None)], &ray, 10.0, NoiseGenerator::default());
        let e = (-1.0f64).exp();
        assert!((k - DVec3::splat(e)).abs().max_element() < 1e-12);
        assert!((added - DVec3::splat(0.5 * (1.0 - e))).abs().max_element() < 1e-12);
        // A ray to infinity sees only fog.
        let (k, _) = through_fogs(&[fog(10.0, None)], &ray, f64::INFINITY, NoiseGenerator::default());
        assert_eq!(k, DVec3::ZERO);
    }

    #[test]
    fn ground_fog_is_constant_below_its_offset_and_thins_above() {
        let g = GroundFog { offset: 1.0, alt: 0.5, up: DVec3::Y };
        // Level below the offset: like a constant fog.
        assert!((ground_depth(1.0, 0.5, 0.0, 0.0, 3.0) - 3.0).abs() < 1e-12);
        // Straight up from the offset to infinity: the integral of 1 / (1 + (h/alt)^2) is
        // alt * pi / 2.
        let up = 0.5 * std::f64::consts::FRAC_PI_2;
        assert!((ground_depth(1.0, 0.5, 1.0, 1.0, f64::INFINITY) - up).abs() < 1e-12);
        // From 0 up to 2: 1 below the offset, then alt * atan(1 / alt) above.
        let want = 1.0 + 0.5 * 2f64.atan();
        assert!((ground_depth(1.0, 0.5, 0.0, 1.0, 2.0) - want).abs() < 1e-12);
        // The same going down.
        assert!((ground_depth(1.0, 0.5, 2.0, -1.0, 2.0) - want).abs() < 1e-12);
        let ray = Ray::new(DVec3::ZERO, DVec3::Y);
        let (k, _) = through_fogs(&[fog(1.0, Some(g))], &ray, f64::INFINITY, NoiseGenerator::default());
        assert!((k.x - (-(1.0 + up)).exp()).abs() < 1e-12);
    }

    /// A rainbow around +z at 20 degrees, 10 wide: red inside, green half clear in the
    /// middle, blue outside.
    fn bow(arc: Option<RainbowArc>) -> Rainbow {
        let c = |r, g, b, f, t| Colour::from_array([r, g, b, f, t]);
        Rainbow {
            direction: DVec3::Z,
            angle: 20.0,
            width: 10.0,
            distance: 1e7,
            jitter: 0.0,
            colours: vec![
                (0.0, c(1.0, 0.0, 0.0, 0.0, 0.0)),
                (0.5, c(0.0, 1.0, 0.0, 0.4, 0.5)),
                (1.0, c(0.0, 0.0, 1.0, 0.0, 0.0)),
            ],
            arc,
        }
    }

    /// The unit direction `theta` degrees from +z, `phi` degrees around it from +y.
    fn at(theta: f64, phi: f64) -> Ray {
        let (t, p) = (theta.to_radians(), phi.to_radians());
        Ray::new(DVec3::ZERO, DVec3::new(t.sin() * p.sin(), t.sin() * p.cos(), t.cos()))
    }

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).abs().max_element() < 1e-9
    }

    #[test]
    fn a_ray_at_the_rainbow_angle_takes_the_middle_colour_as_a_fog() {
        let (kept, added) = through_rainbows(&[bow(None)], &at(20.0, 30.0), f64::INFINITY);
        // k = transmit 0.5; the filter acts on the half taken away: 0.4 * 0.5 = 0.2, so
        // kept = 0.5 * (0.8 + 0.2 * rgb) and added = 0.5 * rgb.
        assert!(close(kept, DVec3::new(0.4, 0.5, 0.4)), "{kept}");
        assert!(close(added, DVec3::new(0.0, 0.5, 0.0)), "{added}");
    }

    #[test]
    fn rays_outside_the_band_are_untouched() {
        for theta in [14.9, 25.1, 90.0, 180.0] {
            assert_eq!(through_rainbows(&[bow(None)], &at(theta, 0.0), f64::INFINITY), (DVec3::ONE, DVec3::ZERO));
        }
        // Just inside the inner edge: the first entry, opaque red.
        let (kept, added) = through_rainbows(&[bow(None)], &at(15.001, 0.0), f64::INFINITY);
        assert!(kept.max_element() < 1e-3 && (added - DVec3::X).length() < 1e-3);
    }

    #[test]
    fn a_near_object_shows_the_rainbow_by_its_distance() {
        let mut r = bow(None);
        r.distance = 10.0;
        let (kept, added) = through_rainbows(&[r], &at(15.001, 0.0), 10.0);
        let k = (-1.0f64).exp();
        assert!((kept - DVec3::splat(k)).abs().max_element() < 1e-3);
        assert!((added.x - (1.0 - k)).abs() < 1e-3);
    }

    #[test]
    fn arc_angle_cuts_the_rainbow_and_falloff_fades_it() {
        let arc = RainbowArc { up: DVec3::Y, arc_angle: 120.0, falloff_angle: 60.0 };
        let seen = |phi| through_rainbows(&[bow(Some(arc))], &at(15.001, phi), f64::INFINITY).1.x;
        assert!((seen(0.0) - 1.0).abs() < 1e-3);
        assert!((seen(-25.0) - 1.0).abs() < 1e-3);
        // Halfway through the falloff (from 30 to 60 degrees): a smooth step's middle.
        assert!((seen(45.0) - 0.5).abs() < 1e-3);
        assert_eq!(seen(61.0), 0.0);
        assert_eq!(seen(90.0), 0.0);
        assert_eq!(seen(180.0), 0.0);
    }

    #[test]
    fn rainbows_apply_in_order_and_jitter_is_repeatable() {
        let mut green = bow(None);
        green.colours = vec![(0.0, Colour::rgb(DVec3::Y))];
        // Opaque red, then opaque green over it: green.
        let (kept, added) = through_rainbows(&[bow(None), green], &at(15.001, 0.0), f64::INFINITY);
        assert!(kept.max_element() < 1e-12 && close(added, DVec3::Y));
        let mut j = bow(None);
        j.jitter = 0.2;
        let ray = at(20.0, 10.0);
        assert_eq!(through_rainbows(&[j.clone()], &ray, 5.0), through_rainbows(&[j], &ray, 5.0));
        let h = direction_hash(ray.dir);
        assert!((0.0..1.0).contains(&h) && h != direction_hash(at(20.0, 11.0).dir));
    }

    #[test]
    fn turbulence_thins_a_fog_more_the_deeper_it_reaches() {
        use crate::pattern::turbulence::Turbulence;
        let stir = |depth| FogTurbulence { turbulence: Turbulence::with_amount(DVec3::splat(0.5)), depth };
        let ray = Ray::new(DVec3::new(0.3, 0.2, 0.1), DVec3::Z);
        let mut f = fog(10.0, None);
        let (plain, _) = through_fogs(&[f], &ray, 10.0, NoiseGenerator::default());
        // No reach into the fog: untouched.
        f.turbulence = Some(stir(0.0));
        assert_eq!(through_fogs(&[f], &ray, 10.0, NoiseGenerator::default()).0, plain);
        // The depth is scaled by exp(-turb_depth * T / 2.7), T the turbulence at the point
        // turb_depth of the way along the ray, scaled by the amount.
        f.turbulence = Some(stir(0.5));
        let t = Turbulence::with_amount(DVec3::splat(0.5))
            .scalar((ray.origin + ray.dir * 5.0) * 0.5, NoiseGenerator::default());
        assert!(t > 0.0);
        let want = (-(10.0 * (-0.5 * t / 2.7f64).exp()) / 10.0).exp();
        let (kept, _) = through_fogs(&[f], &ray, 10.0, NoiseGenerator::default());
        assert!((kept.x - want).abs() < 1e-12 && kept.x > plain.x);
    }
}
