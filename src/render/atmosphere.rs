//! Fog along rays and the sky sphere behind everything (POV-Ray 3.7's constant and
//! ground fogs, and `sky_sphere`).

use glam::DVec3;

use super::pigment::{self, Sample};
use crate::geometry::Ray;
use crate::scene::flat::{FlatPigment, PatternNode};
use crate::scene::graph::Fog;

/// How much of the light along `ray` over `dist` (infinite for a ray that hits
/// nothing) survives the fogs, and the fogs' own light added: the seen colour becomes
/// `kept * colour + added`. As in POV-Ray, each fog keeps `k = exp(-depth / distance)`
/// of the light (at least its colour's transmit), tinted by its filter, and adds
/// `(1 - k)` of its colour; the fogs' losses multiply and their colours add.
pub fn through_fogs(fogs: &[Fog], ray: &Ray, dist: f64) -> (DVec3, DVec3) {
    let mut kept = DVec3::ONE;
    let mut added = DVec3::ZERO;
    for fog in fogs {
        let depth = match fog.ground {
            None => dist,
            Some(g) => ground_depth(g.offset, g.alt, ray.origin.dot(g.up), ray.dir.dot(g.up), dist),
        };
        let k = if depth.is_finite() { (-depth / fog.distance).exp() } else { 0.0 };
        let k = k.max(fog.colour.transmit);
        let filter = fog.colour.filter;
        kept *= k * (DVec3::splat(1.0 - filter) + filter * fog.colour.rgb);
        added += (1.0 - k) * fog.colour.rgb;
    }
    (kept, added)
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
        Fog { distance, colour: Colour::rgb(DVec3::new(0.5, 0.5, 0.5)), ground }
    }

    #[test]
    fn constant_fog_keeps_exp_minus_distance() {
        let ray = Ray::new(DVec3::ZERO, DVec3::Z);
        let (k, added) = through_fogs(&[fog(10.0, None)], &ray, 10.0);
        let e = (-1.0f64).exp();
        assert!((k - DVec3::splat(e)).abs().max_element() < 1e-12);
        assert!((added - DVec3::splat(0.5 * (1.0 - e))).abs().max_element() < 1e-12);
        // A ray to infinity sees only fog.
        let (k, _) = through_fogs(&[fog(10.0, None)], &ray, f64::INFINITY);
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
        let (k, _) = through_fogs(&[fog(1.0, Some(g))], &ray, f64::INFINITY);
        assert!((k.x - (-(1.0 + up)).exp()).abs() < 1e-12);
    }
}
