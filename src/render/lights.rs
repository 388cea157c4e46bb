//! What each kind of light gives a point, with POV-Ray 3.7's formulas (POV_REFERENCE
//! §2, and measured: a plane lit from above, read back from POV-Ray's renders).
//!
//! - A point light shines from its location; a `parallel` light (and a cylinder light)
//!   from the direction `location - point_at` everywhere, its shadows reaching back to
//!   the plane through the location.
//! - A spotlight multiplies by `cos^tightness` of the angle from its axis, and fades
//!   between `radius` and `falloff` by a smoothstep of the cosine.
//! - A cylinder light multiplies by `(1 - d / falloff)^tightness` of the distance from
//!   its axis, and fades between `radius` and `falloff` by a smoothstep of the distance.
//! - An area light shades like a point light at its centre; only its shadow is sampled
//!   over its grid, adaptively as POV-Ray does. With `area_illumination`, every grid
//!   point shades as a light of its share of the colour (its beam starting there),
//!   and the shadow sampled as before dims them all.

use glam::DVec3;

use crate::scene::flat::{AreaLight, Light, LightKind};

/// Light arriving at a point: the unit direction towards the light, how far a shadow
/// ray must go, and the light's colour after its beam and its fading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Incidence {
    pub l: DVec3,
    pub dist: f64,
    pub colour: DVec3,
    /// The shadow is to be sampled over the light's area rather than at its centre.
    pub area: bool,
}

/// What `light` gives point `p`, or `None` outside its beam.
pub fn incidence(light: &Light, p: DVec3) -> Option<Incidence> {
    let mut inc = incidence_from(light, light.location, p)?;
    inc.area = light.area.is_some();
    Some(inc)
}

/// What `light` gives point `p` when it shines from `from` (one point of an area
/// light; the beam stays the light's own, centred on its location).
pub fn incidence_from(light: &Light, from: DVec3, p: DVec3) -> Option<Incidence> {
    let (l, dist) = direction(light, from, p)?;
    let beam = match light.kind {
        LightKind::Point => 1.0,
        LightKind::Spot => spot(light, from, p),
        LightKind::Cylinder => cylinder(light, from, p),
    };
    if beam <= 0.0 {
        return None;
    }
    Some(Incidence { l, dist, colour: light.colour * (beam * fade(light, dist.abs())), area: false })
}

/// The unit vector from `p` towards light `light` shining from `from`, and how far a
/// shadow ray must go; `None` at the light itself.
pub fn direction(light: &Light, from: DVec3, p: DVec3) -> Option<(DVec3, f64)> {
    if light.parallel {
        let l = -light.axis;
        return Some((l, (from - p).dot(l)));
    }
    let to = from - p;
    let dist = to.length();
    (dist > 0.0).then(|| (to / dist, dist))
}

/// The jitter of grid point (u, v) of light `light` seen from `p`: two values in
/// [0, 1) that depend only on their arguments, so renders stay deterministic whatever
/// the order or the threads pixels are traced in.
pub fn jitter(p: DVec3, light: usize, u: u32, v: u32) -> (f64, f64) {
    let mut h = (light as u64) << 40 ^ u64::from(u) << 20 ^ u64::from(v);
    for x in [p.x, p.y, p.z] {
        h = mix(h ^ x.to_bits());
    }
    let unit = |bits: u64| (bits >> 11) as f64 / (1u64 << 53) as f64;
    (unit(h), unit(mix(h)))
}

/// SplitMix64's finaliser: every input bit affects every output bit.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

fn spot(light: &Light, from: DVec3, p: DVec3) -> f64 {
    let Some(to_point) = (p - from).try_normalize() else { return 0.0 };
    let cos = light.axis.dot(to_point);
    if cos <= 0.0 {
        return 0.0;
    }
    let mut a = if light.tightness > 0.0 { power(cos, light.tightness) } else { 1.0 };
    if cos < light.radius {
        a *= smoothstep(light.falloff, light.radius, cos);
    }
    a
}

fn cylinder(light: &Light, from: DVec3, p: DVec3) -> f64 {
    let v = p - from;
    let along = v.dot(light.axis);
    if along <= 0.0 {
        return 0.0;
    }
    let d = (v - along * light.axis).length();
    if d >= light.falloff {
        return 0.0;
    }
    let mut a = if light.tightness > 0.0 { power(1.0 - d / light.falloff, light.tightness) } else { 1.0 };
    if d > light.radius {
        a *= smoothstep(0.0, 1.0, (light.falloff - d) / (light.falloff - light.radius));
    }
    a
}

/// POV-Ray's light fading: none unless both `fade_distance` and `fade_power` are set;
/// then 1 at `fade_distance`, up to 2 nearer, falling off beyond.
pub fn fade(light: &Light, dist: f64) -> f64 {
    if light.fade_power > 0.0 && light.fade_distance.abs() > 1e-10 {
        2.0 / (1.0 + power(dist / light.fade_distance, light.fade_power))
    } else {
        1.0
    }
}

/// `x^e`. Tightness, fade powers and Phong sizes are mostly small whole numbers, and those take a
/// few multiplications instead of `powf`, which is much dearer; the two agree to
/// within rounding.
pub fn power(x: f64, e: f64) -> f64 {
    if e.fract() == 0.0 && e.abs() <= 64.0 { x.powi(e as i32) } else { x.powf(e) }
}

/// `(3 - 2t) t^2` of where `x` lies between `e0` and `e1`, clamped to [0, 1].
fn smoothstep(e0: f64, e1: f64, x: f64) -> f64 {
    if e1 == e0 {
        return if x >= e1 { 1.0 } else { 0.0 };
    }
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// An area light's sample points: grid point (u, v) of the light as seen from `p`,
/// jittered within its cell by `jitter` (two values in [0, 1)) when the light jitters.
pub fn area_point(light: &Light, area: &AreaLight, p: DVec3, u: u32, v: u32, jitter: (f64, f64)) -> DVec3 {
    let (ju, jv) = if area.jitter {
        (f64::from(u) + jitter.0 - 0.5, f64::from(v) + jitter.1 - 0.5)
    } else {
        (f64::from(u), f64::from(v))
    };
    let offset = |j: f64, size: u32| if size > 1 { j / f64::from(size - 1) - 0.5 } else { 0.0 };
    let (mut s, mut t) = (offset(ju, area.size1), offset(jv, area.size2));
    if area.circular {
        (s, t) = square_to_disc(2.0 * s, 2.0 * t);
        (s, t) = (0.5 * s, 0.5 * t);
    }
    let (a1, a2) = area_axes(light, area, p);
    light.location + s * a1 + t * a2
}

/// The light's two axes as seen from `p`: its own, or under `orient` turned to face
/// the point, so that it looks the same from everywhere.
fn area_axes(light: &Light, area: &AreaLight, p: DVec3) -> (DVec3, DVec3) {
    let (a1, a2) = (area.axis1, area.axis2);
    if !area.orient {
        return (a1, a2);
    }
    let Some(to) = (p - light.location).try_normalize() else { return (a1, a2) };
    let helper = if to.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    let e1 = to.cross(helper).normalize();
    let e2 = to.cross(e1);
    (e1 * a1.length(), e2 * a2.length())
}

/// Shirley and Chiu's concentric map of the square [-1, 1]^2 onto the unit disc.
fn square_to_disc(a: f64, b: f64) -> (f64, f64) {
    use std::f64::consts::FRAC_PI_4;
    if a == 0.0 && b == 0.0 {
        return (0.0, 0.0);
    }
    let (r, phi) =
        if a.abs() > b.abs() { (a, FRAC_PI_4 * (b / a)) } else { (b, 2.0 * FRAC_PI_4 - FRAC_PI_4 * (a / b)) };
    (r * phi.cos(), r * phi.sin())
}

/// POV-Ray's adaptive sampling of an area light's shadow: the corners of a block of
/// the grid are sampled (each grid point once); the block is split into four while it
/// is larger than one cell and either the level is below `adaptive` or two adjacent
/// corners differ by more than 0.1 (summed over the channels); the result is the mean
/// of the four corners (or of the four sub-blocks). `sample(u, v)` is the light let
/// through from grid point (u, v).
pub fn area_visibility(area: &AreaLight, sample: impl FnMut(u32, u32) -> DVec3) -> DVec3 {
    // This runs for every area light at every shaded point: the samples of common grids
    // live on the stack, in an array no larger than needed, built where it is used.
    match area.size1 as usize * area.size2 as usize {
        n if n <= 25 => AreaSampler { area, sample, grid: Inline::<25>::new() }.visibility(),
        n if n <= 81 => AreaSampler { area, sample, grid: Inline::<81>::new() }.visibility(),
        n => AreaSampler { area, sample, grid: vec![None; n] }.visibility(),
    }
}

struct AreaSampler<'a, F: FnMut(u32, u32) -> DVec3, G: Samples> {
    area: &'a AreaLight,
    sample: F,
    grid: G,
}

/// The samples taken so far, by grid index.
trait Samples {
    fn get(&self, i: usize) -> Option<DVec3>;
    fn set(&mut self, i: usize, c: DVec3);
}

/// Up to N samples (N at most 128), with a bit for each one taken.
struct Inline<const N: usize> {
    taken: u128,
    samples: [DVec3; N],
}

impl<const N: usize> Inline<N> {
    fn new() -> Self {
        Inline { taken: 0, samples: [DVec3::ZERO; N] }
    }
}

impl<const N: usize> Samples for Inline<N> {
    fn get(&self, i: usize) -> Option<DVec3> {
        (self.taken >> i & 1 == 1).then(|| self.samples[i])
    }

    fn set(&mut self, i: usize, c: DVec3) {
        self.taken |= 1 << i;
        self.samples[i] = c;
    }
}

impl Samples for Vec<Option<DVec3>> {
    fn get(&self, i: usize) -> Option<DVec3> {
        self[i]
    }

    fn set(&mut self, i: usize, c: DVec3) {
        self[i] = Some(c);
    }
}

impl<F: FnMut(u32, u32) -> DVec3, G: Samples> AreaSampler<'_, F, G> {
    /// The light's visibility (its shadow colour) over the whole grid.
    fn visibility(&mut self) -> DVec3 {
        self.block(0, 0, self.area.size1 - 1, self.area.size2 - 1, 0)
    }

    fn at(&mut self, u: u32, v: u32) -> DVec3 {
        let i = (v * self.area.size1 + u) as usize;
        if let Some(c) = self.grid.get(i) {
            return c;
        }
        let c = (self.sample)(u, v);
        self.grid.set(i, c);
        c
    }

    fn block(&mut self, u1: u32, v1: u32, u2: u32, v2: u32, level: u32) -> DVec3 {
        let mut c = [self.at(u1, v1), self.at(u2, v1), self.at(u1, v2), self.at(u2, v2)];
        let distance = |a: DVec3, b: DVec3| (a - b).abs().element_sum();
        let differ = distance(c[0], c[1]) > 0.1
            || distance(c[1], c[3]) > 0.1
            || distance(c[3], c[2]) > 0.1
            || distance(c[2], c[0]) > 0.1;
        if (u2 - u1 > 1 || v2 - v1 > 1) && (level < self.area.adaptive || differ) {
            let (lo_u, hi_u) = ((u1 + u2) / 2, (u1 + u2).div_ceil(2));
            let (lo_v, hi_v) = ((v1 + v2) / 2, (v1 + v2).div_ceil(2));
            c[0] = self.block(u1, v1, lo_u, lo_v, level + 1);
            c[1] = self.block(hi_u, v1, u2, lo_v, level + 1);
            c[2] = self.block(u1, hi_v, lo_u, v2, level + 1);
            c[3] = self.block(hi_u, hi_v, u2, v2, level + 1);
        }
        (c[0] + c[1] + c[2] + c[3]) * 0.25
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn light(kind: LightKind, radius: f64, falloff: f64, tightness: f64) -> Light {
        Light {
            location: DVec3::new(0.0, 4.0, 0.0),
            colour: DVec3::ONE,
            shadowless: false,
            fade_distance: 0.0,
            fade_power: 0.0,
            kind,
            axis: DVec3::NEG_Y,
            parallel: kind == LightKind::Cylinder,
            radius,
            falloff,
            tightness,
            area: None,
            projected_through: None,
            group: crate::scene::flat::NONE,
        }
    }

    /// Whole powers by multiplication agree with `powf` to within rounding, and other
    /// powers are `powf`'s own.
    #[test]
    fn power_matches_powf() {
        for x in [0.0, 0.1, 0.5, 0.93, 1.0, 1.7] {
            for e in [1.0, 2.0, 5.0, 10.0, 40.0, 64.0, -2.0] {
                let (ours, reference) = (power(x, e), f64::powf(x, e));
                let close = ours == reference || (ours - reference).abs() <= 1e-13 * reference.abs();
                assert!(close, "{x}^{e}: {ours} against {reference}");
            }
            for e in [0.5, 2.5, 65.0, 100.0] {
                assert_eq!(power(x, e), x.powf(e), "{x}^{e}");
            }
        }
    }

    /// The beam on the plane y = 0 under a light at height 4, against POV-Ray 3.7's
    /// render of the same (the diffuse value divided by the cosine where there is one).
    #[test]
    fn beams_match_pov_ray() {
        let at = |l: &Light, x: f64| incidence(l, DVec3::new(x, 0.0, 0.0)).map_or(0.0, |i| i.colour.x);
        // cylinder radius 1 falloff 2 tightness 0: x = 1.4545 gives 0.568, 1.9394 gives 0.0106.
        let c = light(LightKind::Cylinder, 1.0, 2.0, 0.0);
        assert!((at(&c, 0.9697) - 1.0).abs() < 1e-4);
        assert!((at(&c, 1.4545) - 0.568).abs() < 1e-3);
        assert!((at(&c, 1.9394) - 0.0106).abs() < 1e-3);
        // ... tightness 1: 0.7576 at 0.4848, 0.1549 at 1.4545; tightness 10: 0.0623 at 0.4848.
        assert!((at(&light(LightKind::Cylinder, 1.0, 2.0, 1.0), 0.4848) - 0.7576).abs() < 1e-3);
        assert!((at(&light(LightKind::Cylinder, 1.0, 2.0, 1.0), 1.4545) - 0.1549).abs() < 1e-3);
        assert!((at(&light(LightKind::Cylinder, 1.0, 2.0, 10.0), 0.4848) - 0.0623).abs() < 1e-3);
        // Defaults radius 0.75, falloff 1: 0.0405 at 0.9697.
        assert!((at(&light(LightKind::Cylinder, 0.75, 1.0, 0.0), 0.9697) - 0.0405).abs() < 1e-3);
        // spotlight radius 20 falloff 30: 0.3942 / cos at x = 1.9394 (25.87 degrees).
        let s = light(LightKind::Spot, 20f64.to_radians().cos(), 30f64.to_radians().cos(), 0.0);
        let cos = 4.0 / (4.0f64 * 4.0 + 1.9394 * 1.9394).sqrt();
        assert!((at(&s, 1.9394) * cos - 0.3942).abs() < 1e-3);
        assert!((at(&s, 1.4545) - 1.0).abs() < 1e-9);
        assert_eq!(at(&s, 3.0), 0.0);
    }

    #[test]
    fn parallel_light_comes_from_one_direction() {
        let mut l = light(LightKind::Point, 1.0, 1.0, 0.0);
        l.parallel = true;
        l.location = DVec3::new(1.0, 4.0, 0.0);
        l.axis = -l.location.normalize();
        let a = incidence(&l, DVec3::new(-3.0, 0.0, 2.0)).unwrap();
        let b = incidence(&l, DVec3::new(5.0, 0.0, -1.0)).unwrap();
        assert!(a.l.abs_diff_eq(b.l, 1e-12));
        // POV-Ray: N.L = 4 / sqrt(17) = 0.9701 for the plane.
        assert!((a.l.y - 0.9701).abs() < 1e-4);
    }

    #[test]
    fn adaptive_area_sampling_refines_only_where_shadows_change() {
        let area = AreaLight {
            axis1: DVec3::X,
            axis2: DVec3::Z,
            size1: 5,
            size2: 5,
            adaptive: 0,
            jitter: false,
            circular: false,
            orient: false,
            illumination: false,
        };
        // Fully lit: only the four corners are sampled.
        let mut calls = 0;
        let v = area_visibility(&area, |_, _| {
            calls += 1;
            DVec3::ONE
        });
        assert_eq!((v, calls), (DVec3::ONE, 4));
        // Half shadowed (u < 2 dark): the split follows the edge.
        let mut calls = 0;
        let v = area_visibility(&area, |u, _| {
            calls += 1;
            if u < 2 { DVec3::ZERO } else { DVec3::ONE }
        });
        assert!(calls > 4 && calls <= 25, "{calls}");
        assert!(v.x > 0.4 && v.x < 0.7, "{v}");
    }
}
