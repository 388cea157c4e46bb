//! Evaluating a flattened pigment at a world-space point: for the tracer, and for
//! pigment functions (`function { pigment { ... } }`).

use glam::DVec3;

use crate::pattern::image::ImageMap;
use crate::pattern::patterns::{Pattern, PatternContext};
use crate::scene::flat::{FlatEntries, FlatPigment, PatternNode};

/// A pigment sample: colour, filter, transmit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    pub rgb: DVec3,
    pub filter: f64,
    pub transmit: f64,
}

impl Sample {
    /// Light let through a surface of this colour: tinted by filter, untinted by
    /// transmit (`C * f + t`, POV-Ray's `rgbTransm`).
    pub fn transmitted(&self) -> DVec3 {
        self.rgb * self.filter + DVec3::splat(self.transmit)
    }

    fn solid(c: [f32; 5]) -> Sample {
        Sample { rgb: DVec3::new(c[0].into(), c[1].into(), c[2].into()), filter: c[3].into(), transmit: c[4].into() }
    }

    fn lerp(self, other: Sample, t: f64) -> Sample {
        Sample {
            rgb: self.rgb.lerp(other.rgb, t),
            filter: self.filter + (other.filter - self.filter) * t,
            transmit: self.transmit + (other.transmit - self.transmit) * t,
        }
    }
}

/// The pigment at a point with no surface (a sky, a pigment function): `aoi` and `slope`
/// take their values for no surface.
pub fn sample(p: FlatPigment, at: DVec3, patterns: &[PatternNode<FlatPigment>]) -> Sample {
    sample_on(p, at, None, patterns)
}

/// The pigment at a point, on a surface if `context` describes one.
pub fn sample_on(
    p: FlatPigment,
    at: DVec3,
    context: Option<PatternContext>,
    patterns: &[PatternNode<FlatPigment>],
) -> Sample {
    match p {
        FlatPigment::Solid(c) => Sample::solid(c),
        FlatPigment::Pattern(i) => {
            let node = &patterns[i as usize];
            if let Some(image) = image_map(node) {
                let c = image.colour(node.spec.pattern_point(node_point(node, at, context)));
                return Sample { rgb: DVec3::new(c[0], c[1], c[2]), filter: c[3], transmit: c[4] };
            }
            let sample = |e: FlatPigment| sample_on(e, at, context, patterns);
            match pick(node, at, context) {
                Pick::One(e) => sample(*e),
                Pick::Blend(a, b, t) => sample(*a).lerp(sample(*b), t),
                Pick::Average(entries) => {
                    let mut sum = Sample { rgb: DVec3::ZERO, filter: 0.0, transmit: 0.0 };
                    for (w, e) in entries {
                        let s = sample(*e);
                        sum = Sample {
                            rgb: sum.rgb + *w * s.rgb,
                            filter: sum.filter + w * s.filter,
                            transmit: sum.transmit + w * s.transmit,
                        };
                    }
                    sum
                }
            }
        }
    }
}

/// The image of an `image_map` node, whose colour is the image's own.
fn image_map<T>(node: &PatternNode<T>) -> Option<&ImageMap> {
    match (&node.spec.pattern, &node.entries) {
        (Pattern::Image(m), FlatEntries::List(l)) if l.is_empty() => Some(m),
        _ => None,
    }
}

/// What a pattern picks at a point: one entry, a blend of two (`t` of the way from
/// the first to the second), or all of them with weights that add up to 1.
pub enum Pick<'a, T> {
    One(&'a T),
    Blend(&'a T, &'a T, f64),
    Average(&'a [(f64, T)]),
}

/// Where `node` is evaluated for the world point `at`: there, or at the surface
/// coordinates of `context` if the node is `uv_mapping`ed.
#[inline]
pub fn node_point<T>(node: &PatternNode<T>, at: DVec3, context: Option<PatternContext>) -> DVec3 {
    match context {
        Some(c) if node.uv_mapped => c.uv,
        _ => at,
    }
}

/// The entry or entries of `node` at the world point `at`.
pub fn pick<T>(node: &PatternNode<T>, at: DVec3, context: Option<PatternContext>) -> Pick<'_, T> {
    let at = node_point(node, at, context);
    match &node.entries {
        FlatEntries::List(list) => Pick::One(&list[list_entry(node.spec.block(at), list.len())]),
        FlatEntries::Map(map) => map_lookup(map, node.spec.evaluate_with(at, context)),
        FlatEntries::Average(entries) => Pick::Average(entries),
    }
}

/// The entry of a list of `n` that `index` picks. Block patterns pick within their own
/// count; a material map's image index can be larger, and then POV-Ray's rule applies:
/// an index above `n` wraps round modulo `n`, and an index of exactly `n` (or any left
/// out of range) takes the last entry.
pub fn list_entry(index: usize, n: usize) -> usize {
    let i = if index > n { index % n } else { index };
    i.min(n - 1)
}

/// POV-Ray's map lookup: below the first entry or above the last, that entry; between
/// two, a linear blend; exactly on a sharp step (two entries of one value) the
/// earlier entry.
pub fn map_lookup<T>(map: &[(f64, T)], v: f64) -> Pick<'_, T> {
    let first = &map[0];
    if v <= first.0 || map.len() == 1 {
        return Pick::One(&first.1);
    }
    for w in map.windows(2) {
        let (lo, hi) = (&w[0], &w[1]);
        if v <= hi.0 {
            let span = hi.0 - lo.0;
            let t = if span > 0.0 { (v - lo.0) / span } else { 1.0 };
            return Pick::Blend(&lo.1, &hi.1, t);
        }
    }
    Pick::One(&map[map.len() - 1].1)
}

/// Whether a pigment can never let light through, so a shadow ray can stop at it.
pub fn always_opaque(p: FlatPigment, patterns: &[PatternNode<FlatPigment>]) -> bool {
    match p {
        FlatPigment::Solid(c) => c[3] == 0.0 && c[4] == 0.0,
        FlatPigment::Pattern(i) if let Some(m) = image_map(&patterns[i as usize]) => m.opaque(),
        FlatPigment::Pattern(i) => match &patterns[i as usize].entries {
            FlatEntries::List(e) => e.iter().all(|&x| always_opaque(x, patterns)),
            FlatEntries::Map(e) | FlatEntries::Average(e) => e.iter().all(|&(_, x)| always_opaque(x, patterns)),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn list_entries_wrap_as_povray_material_maps_do() {
        // Measured with three textures and image indices 0 to 5: A B C C B C.
        let picked: Vec<usize> = (0..6).map(|i| list_entry(i, 3)).collect();
        assert_eq!(picked, [0, 1, 2, 2, 1, 2]);
        assert_eq!(list_entry(255, 4), 3);
        assert_eq!(list_entry(0, 1), 0);
    }

    fn value(p: Pick<'_, u32>) -> f64 {
        match p {
            Pick::One(&e) => f64::from(e),
            Pick::Blend(&a, &b, t) => f64::from(a) + (f64::from(b) - f64::from(a)) * t,
            Pick::Average(e) => e.iter().map(|&(w, x)| w * f64::from(x)).sum(),
        }
    }

    #[test]
    fn map_lookup_clamps_blends_and_steps() {
        let map = [(0.2, 0u32), (0.6, 10), (0.6, 20), (1.0, 30)];
        assert_eq!(value(map_lookup(&map, 0.0)), 0.0);
        assert!((value(map_lookup(&map, 0.4)) - 5.0).abs() < 1e-12);
        // Exactly at the step the earlier entry wins, just above it the later one.
        assert_eq!(value(map_lookup(&map, 0.6)), 10.0);
        assert!((value(map_lookup(&map, 0.6 + 1e-9)) - 20.0).abs() < 1e-6);
        assert!((value(map_lookup(&map, 0.8)) - 25.0).abs() < 1e-12);
        assert_eq!(value(map_lookup(&map, 1.5)), 30.0);
    }
}
