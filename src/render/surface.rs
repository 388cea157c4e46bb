//! What a material looks like at a point: its texture layers, each with a pigment
//! sample, a finish and a normal tilted by the layer's `normal { }`.
//!
//! A plain texture is one layer. Layered textures (`texture { A } texture { B }`) give
//! B, then A weighted by the light B lets through (`C * filter + transmit`), as in
//! POV-Ray. A `texture_map` blends the layers of the two textures around the pattern's
//! value by their weights.

use glam::DVec3;

use super::pigment::{self, Pick, Sample};
use crate::pattern::normals;
use crate::pattern::patterns::PatternContext;
use crate::scene::Scene;
use crate::scene::flat::{
    Blend, BlendWeights, Finish, FlatEntries, FlatNormal, FlatPigment, Inside, Material, Mix, NONE, PatternNode,
};
use crate::scene::graph::Fade;

/// Texture layers nest (maps of layered textures of maps ...) at most this deep;
/// deeper ones are cut off, as the scene builder already refused deeper patterns.
const MAX_LAYER_DEPTH: u32 = 64;

/// The material tables of a flattened scene.
pub struct Materials {
    pub list: Vec<Material>,
    pub finishes: Vec<Finish>,
    pub patterns: Vec<PatternNode<FlatPigment>>,
    pub normals: Vec<FlatNormal>,
    pub texture_maps: Vec<PatternNode<u32>>,
    pub insides: Vec<Inside>,
    /// See [`crate::scene::flat::Scene::backs`].
    backs: Vec<(u32, u32)>,
    pub blends: Vec<Blend>,
    /// `opaque[m]`: material m never lets light through, so a shadow ray can stop at it.
    opaque: Vec<bool>,
}

/// One texture layer at a point.
#[derive(Clone, Copy, Debug)]
pub struct Layer<'a> {
    /// How much of this layer's light is seen, per channel.
    pub weight: DVec3,
    pub pigment: Sample,
    pub finish: &'a Finish,
    /// The unit normal, facing the ray, tilted by the layer's normal pattern.
    pub normal: DVec3,
}

impl Materials {
    /// Moves the material tables out of `scene`.
    pub fn take(scene: &mut Scene) -> Materials {
        let mut m = Materials {
            list: std::mem::take(&mut scene.materials),
            finishes: std::mem::take(&mut scene.finishes),
            patterns: std::mem::take(&mut scene.patterns),
            normals: std::mem::take(&mut scene.normals),
            texture_maps: std::mem::take(&mut scene.texture_maps),
            insides: std::mem::take(&mut scene.insides),
            backs: std::mem::take(&mut scene.backs),
            blends: std::mem::take(&mut scene.blends),
            opaque: Vec::new(),
        };
        m.opaque = (0..m.list.len() as u32).map(|i| m.opaque_material(i, 0)).collect();
        m
    }

    /// How light fades inside objects of `material`, if it does.
    pub fn fade(&self, material: u32) -> Option<&Fade> {
        self.inside(material).and_then(|i| i.fade.as_ref())
    }

    /// The faked caustics of objects of `material`; 0 for none.
    pub fn caustics(&self, material: u32) -> f64 {
        self.inside(material).map_or(0.0, |i| i.caustics)
    }

    /// The dispersion of objects of `material` and its number of bands, if it has any.
    #[inline]
    pub fn dispersion(&self, material: u32) -> Option<(f64, u32)> {
        self.inside(material).filter(|i| i.dispersion != 1.0).map(|i| (i.dispersion, i.dispersion_samples))
    }

    fn inside(&self, material: u32) -> Option<&Inside> {
        let i = self.list[material as usize].inside;
        (i != NONE).then(|| &self.insides[i as usize])
    }

    pub fn is_opaque(&self, material: u32) -> bool {
        self.opaque[material as usize]
    }

    fn opaque_material(&self, i: u32, depth: u32) -> bool {
        if depth > MAX_LAYER_DEPTH {
            return false;
        }
        let m = &self.list[i as usize];
        let own = match m.mix() {
            Mix::Blend(b) => self.blends[b as usize].entries.iter().all(|&e| self.opaque_material(e, depth + 1)),
            Mix::Map(t) => entries(&self.texture_maps[t as usize].entries).all(|&e| self.opaque_material(e, depth + 1)),
            Mix::Plain => pigment::always_opaque(m.pigment, &self.patterns),
        };
        own || (m.under != NONE && self.opaque_material(m.under, depth + 1))
    }

    /// The material seen at a surface: its back's (`interior_texture`) from inside.
    pub fn facing(&self, material: u32, entering: bool) -> u32 {
        if entering || self.backs.is_empty() {
            return material;
        }
        match self.backs.binary_search_by_key(&material, |&(m, _)| m) {
            Ok(i) => self.backs[i].1,
            Err(_) => material,
        }
    }

    /// A material of one plain layer: the common case, shaded without a layer list.
    pub fn single(&self, material: u32) -> Option<&Material> {
        let m = &self.list[material as usize];
        (m.under == NONE && m.texture_map == NONE).then_some(m)
    }

    /// The layers of `material` at the surface point `at.point`, top first, with
    /// `at.normal` the unit normal facing the ray; returns the light the whole surface lets
    /// through.
    pub fn layers<'a>(&'a self, material: u32, at: PatternContext, out: &mut Vec<Layer<'a>>) -> DVec3 {
        self.collect(material, at, Some(out), DVec3::ONE, 0)
    }

    /// The light the surface of `material` lets through at `at.point` (for shadow rays).
    pub fn transmittance(&self, material: u32, at: PatternContext) -> DVec3 {
        self.collect(material, at, None, DVec3::ONE, 0)
    }

    /// The layers of several textures, each weighted.
    fn collect_weighted<'a>(
        &'a self,
        entries: impl IntoIterator<Item = (f64, u32)>,
        at: PatternContext,
        mut out: Option<&mut Vec<Layer<'a>>>,
        weight: DVec3,
        depth: u32,
    ) -> DVec3 {
        let mut sum = DVec3::ZERO;
        for (w, e) in entries {
            if w > 0.0 {
                sum += w * self.collect(e, at, out.as_deref_mut(), weight * w, depth + 1);
            }
        }
        sum
    }

    /// The layers of a blend's textures at `at`, each weighted by its share there: a
    /// blob component's of the absolute field, a mesh2 corner's barycentric weight.
    fn collect_blend<'a>(
        &'a self,
        blend: &'a Blend,
        at: PatternContext,
        out: Option<&mut Vec<Layer<'a>>>,
        weight: DVec3,
        depth: u32,
    ) -> DVec3 {
        let (blob, blob_from_world) = match &blend.weights {
            BlendWeights::Blob { blob, blob_from_world } => (blob, blob_from_world),
            BlendWeights::Corners => {
                // The corners' textures see the surface's own coordinates, which carry
                // the weights here; the mesh refused uv-mapped ones.
                let (u, v) = (at.uv.x, at.uv.y);
                let shares = [1.0 - u - v, u, v];
                let entries = shares.into_iter().zip(blend.entries.iter().copied());
                return self.collect_weighted(entries, at, out, weight, depth);
            }
        };
        let p = blob_from_world.transform_point3(at.point);
        let total: f64 = blob.contributions(p).sum();
        if total <= 0.0 {
            // Off every component's reach (only by rounding): the first texture.
            return self.collect_weighted([(1.0, blend.entries[0])], at, out, weight, depth);
        }
        let shares = blob.contributions(p).map(|c| c / total);
        self.collect_weighted(shares.zip(blend.entries.iter().copied()), at, out, weight, depth)
    }

    fn collect<'a>(
        &'a self,
        i: u32,
        at: PatternContext,
        mut out: Option<&mut Vec<Layer<'a>>>,
        weight: DVec3,
        depth: u32,
    ) -> DVec3 {
        if depth > MAX_LAYER_DEPTH {
            return DVec3::ZERO;
        }
        let m = &self.list[i as usize];
        let p = at.point;
        let through = match m.mix() {
            Mix::Blend(b) => self.collect_blend(&self.blends[b as usize], at, out.as_deref_mut(), weight, depth),
            Mix::Map(t) => match pigment::pick(&self.texture_maps[t as usize], p, Some(at)) {
                Pick::One(&e) => self.collect(e, at, out.as_deref_mut(), weight, depth + 1),
                Pick::Blend(&a, &b, t) => {
                    self.collect_weighted([(1.0 - t, a), (t, b)], at, out.as_deref_mut(), weight, depth)
                }
                Pick::Average(entries) => {
                    self.collect_weighted(entries.iter().copied(), at, out.as_deref_mut(), weight, depth)
                }
            },
            Mix::Plain => {
                // The pigment sees the normal its own texture's `normal { }` tilts, as in POV-Ray;
                // a shadow ray's filter keeps the untilted one rather than pay for the tilt.
                let tilted = m.normal != NONE && out.is_some();
                let here = SurfacePoint { point: p, uv: at.uv };
                let normal = if tilted { perturb(&self.normals, m.normal, here, at.normal) } else { at.normal };
                let sample = pigment::sample_on(m.pigment, p, Some(PatternContext { normal, ..at }), &self.patterns);
                if let Some(layers) = out.as_deref_mut() {
                    layers.push(Layer { weight, pigment: sample, finish: &self.finishes[m.finish as usize], normal });
                }
                sample.transmitted()
            }
        };
        if m.under == NONE || through == DVec3::ZERO {
            return through;
        }
        through * self.collect(m.under, at, out, weight * through, depth + 1)
    }
}

fn entries<T>(e: &FlatEntries<T>) -> Box<dyn Iterator<Item = &T> + '_> {
    match e {
        FlatEntries::Map(m) | FlatEntries::Average(m) => Box::new(m.iter().map(|(_, t)| t)),
        FlatEntries::List(l) => Box::new(l.iter()),
    }
}

/// The normal `n` (unit, facing the ray) at `p` tilted by normal `i`.
pub fn perturb(normals: &[FlatNormal], i: u32, at: SurfacePoint, n: DVec3) -> DVec3 {
    let normal = &normals[i as usize];
    let p = if normal.uv_mapped { at.uv } else { at.point };
    match &normal.entries {
        None => {
            let slope = normal.slope_map.as_deref().map(|m| move |v: f64| slope_lookup(m, v));
            let slope = slope.as_ref().map(|f| f as &dyn Fn(f64) -> f64);
            normals::perturb(&normal.spec, p, n, normal.amount, normal.accuracy, slope)
        }
        Some(FlatEntries::List(list)) => {
            let e = list[normal.spec.block(p).min(list.len() - 1)];
            perturb(normals, e, at, n)
        }
        Some(FlatEntries::Map(map)) => match pigment::map_lookup(map, normal.spec.evaluate(p)) {
            Pick::One(&e) => perturb(normals, e, at, n),
            Pick::Blend(&a, &b, t) => {
                let blended = perturb(normals, a, at, n) * (1.0 - t) + perturb(normals, b, at, n) * t;
                blended.normalize_or(n)
            }
            Pick::Average(entries) => average_normal(normals, entries, at, n),
        },
        Some(FlatEntries::Average(entries)) => average_normal(normals, entries, at, n),
    }
}

/// A surface point in world space with its surface coordinates `(u, v, 0)`, where
/// `uv_mapping`ed normals are evaluated.
#[derive(Clone, Copy, Debug)]
pub struct SurfacePoint {
    pub point: DVec3,
    pub uv: DVec3,
}

/// The normals of `entries` at `at`, averaged by weight.
fn average_normal(normals: &[FlatNormal], entries: &[(f64, u32)], at: SurfacePoint, n: DVec3) -> DVec3 {
    let sum: DVec3 = entries.iter().map(|&(w, e)| w * perturb(normals, e, at, n)).sum();
    sum.normalize_or(n)
}

/// A `slope_map`: between two entries `[v <height, slope>]` the height follows the
/// cubic with those end heights and slopes (per unit of the pattern value).
pub fn slope_lookup(map: &[(f64, [f64; 2])], v: f64) -> f64 {
    let first = map[0];
    if v <= first.0 || map.len() == 1 {
        return first.1[0];
    }
    for w in map.windows(2) {
        let ((v0, [h0, s0]), (v1, [h1, s1])) = (w[0], w[1]);
        if v <= v1 {
            let span = v1 - v0;
            if span <= 0.0 {
                return h1;
            }
            let t = (v - v0) / span;
            let (t2, t3) = (t * t, t * t * t);
            return (2.0 * t3 - 3.0 * t2 + 1.0) * h0
                + (t3 - 2.0 * t2 + t) * s0 * span
                + (-2.0 * t3 + 3.0 * t2) * h1
                + (t3 - t2) * s1 * span;
        }
    }
    map[map.len() - 1].1[0]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slope_map_meets_its_entries_with_their_slopes() {
        let map = [(0.0, [0.0, 1.0]), (0.5, [1.0, 0.0]), (1.0, [0.0, -1.0])];
        assert_eq!(slope_lookup(&map, 0.0), 0.0);
        assert!((slope_lookup(&map, 0.5) - 1.0).abs() < 1e-12);
        assert!((slope_lookup(&map, 1.0)).abs() < 1e-12);
        // Slope 1 at the start: a small step rises by about the step.
        let h = slope_lookup(&map, 1e-4);
        assert!((h / 1e-4 - 1.0).abs() < 1e-3, "{h}");
        // A straight line when the slopes agree with the chord.
        let line = [(0.0, [0.0, 2.0]), (1.0, [2.0, 2.0])];
        assert!((slope_lookup(&line, 0.3) - 0.6).abs() < 1e-12);
    }
}
