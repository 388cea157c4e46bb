//! The Whitted tracer: nearest hits, shadow rays, and the recursion for reflection
//! and refraction, in POV-Ray 3.7's form (POV_REFERENCE §3-§4).
//!
//! A ray at trace level `level` (primary rays are level 1) is refused, and returns
//! black, once the level passes `max_trace_level` or its weight falls below
//! `adc_bailout`. Passing straight through a surface of ior 1 does not use up a level.

use glam::DVec3;

use super::RayCounts;
use super::atmosphere;
use super::camera;
use super::dispersion::Band;
use super::lights::{self, Incidence};
use super::pigment;
use super::shading::{self, Surface};
use super::surface::{self, Layer, Materials, SurfacePoint};
use crate::geometry::bvh::Bvh;
use crate::geometry::{Geom, Hit, Instance, Interval, Ray, Shape, ShapeStore};
use crate::pattern::patterns::PatternContext;
use crate::scene::Scene;
use crate::scene::flat::NONE;
use crate::scene::flat::{Camera, FlatPigment, GlobalSettings, Light, LightGroup};
use crate::scene::graph::{Fog, Rainbow};

/// Straight passes through ior-1 surfaces allowed for one ray, a guard against rays
/// that make no progress.
const MAX_STRAIGHT_PASSES: u32 = 1024;

/// Hits nearer than the best so far by less than this fraction of its distance are
/// ties, which the surface tested first wins: coincident surfaces then show one of
/// them consistently instead of speckles of both.
const TIE: f64 = 1e-9;

/// Rays (shadow rays included) traced for one sample at most: far more than any sensible
/// ray tree needs (a glass scene at trace level 10 uses a few thousand). Each straight
/// pass through a surface may spawn a reflection without using up a trace level, so a
/// stack of transparent mirrors can make the ray tree grow exponentially; past this
/// many rays the sample stops (counted in [`RayCounts::truncated_samples`]).
pub const MAX_RAYS_PER_SAMPLE: u64 = 20_000;

/// A ray that continues straight through a surface: the filter it passed, its weight
/// after it, and the medium it enters or leaves. The ray state is updated in place
/// from it, as copying a whole state per surface passed shows in the profile.
struct Onward {
    filter: DVec3,
    ray: Ray,
    weight: f64,
    passage: Passage,
}

/// The scene prepared for tracing: objects in BVH order, unbounded ones apart.
pub struct Tracer {
    objects: Vec<Instance>,
    bvh: Bvh,
    planes: Vec<Instance>,
    /// The planes among them as shadow rays see them.
    shadow_planes: ShadowPlanes,
    /// The objects of lights' `projected_through`, which are not drawn.
    projectors: Vec<Vec<Instance>>,
    store: ShapeStore,
    materials: Materials,
    pub lights: Vec<Light>,
    pub light_groups: Vec<LightGroup>,
    pub background: DVec3,
    fogs: Vec<Fog>,
    rainbows: Vec<Rainbow>,
    sky: Vec<FlatPigment>,
    pub settings: GlobalSettings,
    pub camera: Camera,
}

/// What a shadow ray has let through so far, and room for the crossings of the object
/// it is passing.
struct Passed {
    filter: DVec3,
    crossings: Vec<Hit>,
}

/// The unbounded objects as shadow rays test them: every shadow ray meets every one,
/// so opaque planes that cast shadows are tested by their heights alone, and only the
/// rest in full.
#[derive(Debug, Default)]
struct ShadowPlanes {
    /// The matrices of opaque, shadow-casting planes.
    opaque: Vec<u32>,
    /// The other unbounded objects, by index.
    others: Vec<usize>,
}

impl ShadowPlanes {
    fn new(planes: &[Instance], materials: &Materials) -> ShadowPlanes {
        let mut sorted = ShadowPlanes::default();
        for (i, inst) in planes.iter().enumerate() {
            match inst.geom {
                Geom::Shape { xform, shape: Shape::Plane } if !inst.no_shadow && materials.is_opaque(inst.material) => {
                    sorted.opaque.push(xform)
                }
                _ => sorted.others.push(i),
            }
        }
        sorted
    }
}

/// Per-ray recursion state.
#[derive(Clone, Copy, Debug)]
pub struct RayState {
    pub level: u32,
    pub weight: f64,
    pub media: Media,
    pub straight_passes: u32,
    pub sight: Sight,
    /// The band of the spectrum a ray split by dispersion carries; `None` for white light.
    pub band: Option<Band>,
}

impl RayState {
    pub fn primary() -> RayState {
        RayState {
            level: 1,
            weight: 1.0,
            media: Media::default(),
            straight_passes: 0,
            sight: Sight::Camera,
            band: None,
        }
    }

    /// The state of a ray refracted from this one, one level deeper, before it passes
    /// the surface's media.
    fn refracted(&self, weight: f64, band: Option<Band>) -> RayState {
        RayState { level: self.level + 1, weight, media: self.media, straight_passes: 0, sight: Sight::Refracted, band }
    }
}

/// What kind of ray looks for a hit, for the objects hidden from it. A ray that passes
/// straight through a surface keeps its kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sight {
    /// From the camera: `no_image` objects are not seen.
    Camera,
    /// Mirrored by a surface: `no_reflection` objects are not seen.
    Reflected,
    Refracted,
}

impl Sight {
    fn hides(self, inst: &Instance) -> bool {
        match self {
            Sight::Camera => inst.no_image,
            Sight::Reflected => inst.no_reflection,
            Sight::Refracted => false,
        }
    }
}

/// The objects a ray is inside, innermost last, by medium id and material; the index
/// of refraction is the material's. Up to 16 nested objects are tracked; deeper ones
/// are counted, and the ray keeps the index of refraction of the 16th until it leaves
/// them (docs/language.md, Limits). Kept small: every ray state carries a copy.
#[derive(Clone, Copy, Debug, Default)]
pub struct Media {
    ids: [u32; 16],
    materials: [u32; 16],
    len: u32,
    untracked: u32,
}

/// How a ray passes a surface: into the medium of its object or out of it.
#[derive(Clone, Copy, Debug)]
enum Passage {
    Enter { medium: u32, material: u32 },
    Leave { medium: u32 },
}

impl Media {
    fn top(&self) -> usize {
        self.len as usize
    }

    /// The material of the medium the ray travels in, if it is inside anything.
    fn material(&self) -> Option<u32> {
        (self.len > 0).then(|| self.materials[self.top() - 1])
    }

    /// The index of refraction of the medium the ray travels in (1 outside everything).
    fn ior(&self, materials: &Materials) -> f64 {
        self.ior_below(self.top(), materials)
    }

    /// The index of refraction the ray travels in once it leaves medium `id`.
    fn ior_after_leaving(&self, id: u32, materials: &Materials) -> f64 {
        let top = self.top();
        match self.ids[..top].iter().rposition(|&x| x == id) {
            Some(i) if i + 1 == top => self.ior_below(top - 1, materials),
            _ => self.ior_below(top, materials),
        }
    }

    /// The index of refraction of the innermost of the first `n` media (1 for none).
    fn ior_below(&self, n: usize, materials: &Materials) -> f64 {
        if n == 0 { 1.0 } else { f64::from(materials.list[self.materials[n - 1] as usize].ior) }
    }

    fn pass(&mut self, passage: Passage) {
        match passage {
            Passage::Enter { medium, material } => self.enter(medium, material),
            Passage::Leave { medium } => self.leave(medium),
        }
    }

    fn enter(&mut self, id: u32, material: u32) {
        let top = self.top();
        if top < self.ids.len() {
            self.ids[top] = id;
            self.materials[top] = material;
            self.len += 1;
        } else {
            self.untracked += 1;
        }
    }

    fn leave(&mut self, id: u32) {
        let top = self.top();
        if let Some(i) = self.ids[..top].iter().rposition(|&x| x == id) {
            self.ids.copy_within(i + 1..top, i);
            self.materials.copy_within(i + 1..top, i);
            self.len -= 1;
        } else {
            self.untracked = self.untracked.saturating_sub(1);
        }
    }
}

impl Tracer {
    /// Builds the acceleration structure and reorders the objects to match it.
    pub fn new(mut scene: Scene) -> Tracer {
        let materials = Materials::take(&mut scene);
        let mut bvh = Bvh::assemble(scene.bounds, scene.blocks);
        let mut objects = scene.objects;
        bvh.permute_into_leaf_order(&mut objects);
        let shadow_planes = ShadowPlanes::new(&scene.unbounded, &materials);
        Tracer {
            objects,
            bvh,
            planes: scene.unbounded,
            shadow_planes,
            projectors: scene.projectors,
            store: scene.store,
            materials,
            lights: std::mem::take(&mut scene.lights),
            light_groups: std::mem::take(&mut scene.light_groups),
            background: scene.background,
            fogs: std::mem::take(&mut scene.fogs),
            rainbows: std::mem::take(&mut scene.rainbows),
            sky: std::mem::take(&mut scene.sky),
            settings: scene.settings,
            camera: scene.camera,
        }
    }

    /// The nearest surface the ray meets within `range`. Among surfaces met at the
    /// same distance (a box standing on a plane), the one tested first wins, as in
    /// POV-Ray: unbounded objects come first, and a later hit must be nearer by more
    /// than the rounding of double precision.
    pub fn nearest(&self, ray: &Ray, range: Interval, sight: Sight) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        let mut t_max = range.max;
        let mut consider = |h: Hit, t_max: &mut f64| {
            if best.is_none_or(|b| h.t < b.t - TIE * b.t.max(1.0)) {
                *t_max = h.t;
                best = Some(h);
            }
        };
        for inst in self.planes.iter().filter(|i| !sight.hides(i)) {
            if let Some(h) = self.store.nearest(inst, ray, Interval::new(range.min, t_max)) {
                consider(h, &mut t_max);
            }
        }
        self.bvh.traverse(ray, range.min, &mut t_max, |leaf, t_max| {
            for inst in leaf.map(|i| &self.objects[i]).filter(|i| !sight.hides(i)) {
                if let Some(h) = self.store.nearest(inst, ray, Interval::new(range.min, *t_max)) {
                    consider(h, t_max);
                }
            }
            false
        });
        best
    }

    /// How much of a light reaches `origin` from `dist` away along the unit vector
    /// `dir`: every surface crossed multiplies it by `C * filter + transmit`, ignoring
    /// refraction, as POV-Ray does. `no_shadow` objects are skipped. Stops at the first
    /// opaque surface.
    pub fn shadow(&self, origin: DVec3, dir: DVec3, dist: f64) -> DVec3 {
        let ray = Ray::new(origin, dir);
        let range = Interval::new(Interval::EPSILON, dist - Interval::EPSILON);
        if self.shadow_planes.opaque.iter().any(|&x| self.store.crosses_plane(x, &ray, range)) {
            return DVec3::ZERO;
        }
        let mut passed = Passed { filter: DVec3::ONE, crossings: Vec::new() };
        if self.shadow_planes.others.iter().any(|&i| self.blocks(&self.planes[i], &ray, range, &mut passed)) {
            return DVec3::ZERO;
        }
        let mut blocked = false;
        let mut t_max = range.max;
        self.bvh.traverse(&ray, range.min, &mut t_max, |leaf, _| {
            blocked = leaf.into_iter().any(|i| self.blocks(&self.objects[i], &ray, range, &mut passed));
            blocked
        });
        if blocked { DVec3::ZERO } else { passed.filter }
    }

    /// Whether `inst` stops the shadow ray; surfaces that let light through multiply
    /// `passed.filter` by what they let through instead.
    #[inline]
    fn blocks(&self, inst: &Instance, ray: &Ray, range: Interval, passed: &mut Passed) -> bool {
        if inst.no_shadow {
            return false;
        }
        if !matches!(inst.geom, Geom::Csg(_)) && self.materials.is_opaque(inst.material) {
            return self.store.nearest(inst, ray, range).is_some();
        }
        self.filter_through(inst, ray, range, passed)
    }

    /// [`Tracer::blocks`] for an object that may let light through: every crossing
    /// multiplies the filter, and an opaque one (a CSG's opaque part) blocks.
    fn filter_through(&self, inst: &Instance, ray: &Ray, range: Interval, passed: &mut Passed) -> bool {
        let crossings = &mut passed.crossings;
        crossings.clear();
        self.store.crossings(inst, ray, range, crossings);
        // Where the ray entered the object's fading interior: at its start until a
        // crossing says otherwise (a point inside the object).
        let mut entered = Some(range.min);
        for h in crossings.iter().filter(|h| !h.no_shadow) {
            if self.materials.is_opaque(h.material) {
                return true;
            }
            // Light fades over the length it travels inside the object, as a view ray's
            // does, except with `fade_power 0`, which dims only what is seen through the
            // object (measured in POV-Ray).
            let facing = h.normal.dot(ray.dir);
            let entering = facing < 0.0;
            if entering {
                entered = Some(h.t);
            } else if let (Some(from), Some(fade)) = (entered.take(), self.materials.fade(h.material))
                && fade.power > 0.0
            {
                passed.filter *= fade.keep(h.t - from);
            }
            let point = ray.at(h.t);
            let n = h.normal.normalize();
            let normal = if entering { n } else { -n };
            let context = PatternContext { normal, ray_dir: ray.dir, point, uv: h.uv.extend(0.0) };
            passed.filter *= self.materials.transmittance(h.material, context);
            let caustics = self.materials.caustics(h.material);
            if caustics != 0.0 {
                passed.filter *= caustic_gain(caustics, facing);
            }
        }
        passed.filter == DVec3::ZERO
    }

    /// How much of light `i`, arriving at `p` as `inc`, gets there: its shadow, sampled
    /// over the light's grid for an area light.
    fn visibility(&self, i: usize, p: DVec3, inc: &Incidence, counts: &mut RayCounts) -> DVec3 {
        let light = &self.lights[i];
        match light.area {
            Some(ref area) if inc.area => lights::area_visibility(area, |u, v| {
                let jitter = if area.jitter { lights::jitter(p, i, u, v) } else { (0.0, 0.0) };
                let q = lights::area_point(light, area, p, u, v, jitter);
                // A parallel light's grid is centred where the point's own ray meets the
                // light's plane, as in POV-Ray, so its shadows look alike everywhere.
                let to = if light.parallel { inc.l * inc.dist + (q - light.location) } else { q - p };
                // One square root for both the distance and the direction.
                let dist = to.length();
                let rcp = 1.0 / dist;
                let dir = if rcp.is_finite() && rcp > 0.0 { to * rcp } else { DVec3::ZERO };
                self.ray_to_light(light, p, dir, dist, counts)
            }),
            _ => self.ray_to_light(light, p, inc.l, inc.dist, counts),
        }
    }

    /// The light let through along one shadow ray: none unless the ray passes through
    /// the light's `projected_through` object, then whatever the objects between leave.
    fn ray_to_light(&self, light: &Light, p: DVec3, dir: DVec3, dist: f64, counts: &mut RayCounts) -> DVec3 {
        counts.shadow += 1;
        counts.pixel_rays = counts.pixel_rays.saturating_add(1);
        let mut dist = dist;
        if let Some(k) = light.projected_through {
            let ray = Ray::new(p, dir);
            let range = Interval::new(Interval::EPSILON, dist - Interval::EPSILON);
            let entry = self.projectors[k as usize]
                .iter()
                .filter_map(|inst| self.store.nearest(inst, &ray, range))
                .map(|h| h.t)
                .reduce(f64::min);
            let Some(entry) = entry else { return DVec3::ZERO };
            dist = entry;
        }
        self.shadow(p, dir, dist)
    }

    /// What the rainbows and then the fogs do to the light along `ray` over `dist`, as
    /// `(kept, added)`: the seen colour becomes `kept * colour + added`.
    fn atmosphere(&self, ray: &Ray, dist: f64) -> (DVec3, DVec3) {
        let (rk, ra) = atmosphere::through_rainbows(&self.rainbows, ray, dist);
        let (fk, fa) = atmosphere::through_fogs(&self.fogs, ray, dist, self.settings.noise_generator);
        (fk * rk, fk * ra + fa)
    }

    /// The camera ray through image-plane (u, v), tilted by the camera's `normal { }`
    /// if it has one: the ray's unit direction is the normal the pattern perturbs, and
    /// the pattern is evaluated at the ray's lens point ([`camera::lens_point`]), as in
    /// POV-Ray.
    pub fn tilt_camera_ray(&self, ray: Ray, (u, v): (f64, f64)) -> Ray {
        if self.camera.normal == NONE {
            return ray;
        }
        let d = ray.dir.normalize();
        let lens = camera::lens_point(&self.camera, u, v);
        let at = SurfacePoint { point: lens, uv: lens };
        let tilted = surface::perturb(&self.materials.normals, self.camera.normal, at, d);
        Ray::new(ray.origin, tilted.normalize_or(d))
    }

    /// The colour seen along `ray`. Passing straight through surfaces of ior 1 is a loop
    /// rather than a recursion, so those passes cost no stack; only reflection and
    /// refraction recurse, at most `max_trace_level` deep.
    pub fn trace(&self, ray: &Ray, state: RayState, counts: &mut RayCounts) -> DVec3 {
        let (mut ray, mut state) = (*ray, state);
        let mut total = DVec3::ZERO;
        // The filters of the surfaces passed straight through so far.
        let mut through = DVec3::ONE;
        loop {
            if state.level > self.settings.max_trace_level || state.weight < self.settings.adc_bailout {
                return total;
            }
            if counts.pixel_rays >= MAX_RAYS_PER_SAMPLE {
                // Count each cut-short sample once: u64::MAX marks it as counted.
                if counts.pixel_rays != u64::MAX {
                    counts.truncated_samples += 1;
                    counts.pixel_rays = u64::MAX;
                }
                return total;
            }
            counts.pixel_rays += 1;
            let leaves_camera = state.sight == Sight::Camera && state.level == 1 && state.straight_passes == 0;
            let range = if leaves_camera { Interval::FROM_CAMERA } else { Interval::RAY };
            let hit = self.nearest(&ray, range, state.sight);
            if !self.fogs.is_empty() || !self.rainbows.is_empty() {
                let (kept, added) = self.atmosphere(&ray, hit.map_or(f64::INFINITY, |h| h.t));
                total += through * added;
                through *= kept;
            }
            let Some(hit) = hit else {
                return total + through * self.sky(ray.dir);
            };
            if let Some(fade) = state.media.material().and_then(|m| self.materials.fade(m)) {
                through *= fade.keep(hit.t);
            }
            let (colour, onward) = self.shade(&ray, &hit, &state, counts);
            total += through * colour;
            match onward {
                Some(Onward { filter, ray: next, weight, passage }) => {
                    through *= filter;
                    ray = next;
                    state.weight = weight;
                    state.straight_passes += 1;
                    state.media.pass(passage);
                }
                None => return total,
            }
        }
    }

    /// What a ray that hits nothing sees: the sky sphere over the background.
    fn sky(&self, dir: DVec3) -> DVec3 {
        if self.sky.is_empty() {
            return self.background;
        }
        atmosphere::sky(&self.sky, &self.materials.patterns, dir, self.background)
    }

    /// The colour at a hit, and the straight continuation through it if there is one.
    fn shade(&self, ray: &Ray, hit: &Hit, state: &RayState, counts: &mut RayCounts) -> (DVec3, Option<Onward>) {
        let p = ray.at(hit.t);
        let n = hit.normal.normalize();
        // Every surface is two-sided: the normal is turned to face the ray.
        let entering = n.dot(ray.dir) < 0.0;
        let n = if entering { n } else { -n };
        let at = At { ray, hit, p, entering };
        let tables = &self.materials;
        let uv = hit.uv.extend(0.0);
        let surface = PatternContext { normal: n, ray_dir: ray.dir, point: p, uv };
        let material = tables.facing(hit.material, entering);
        match tables.single(material) {
            Some(m) => {
                let here = SurfacePoint { point: p, uv };
                let normal = if m.normal == NONE { n } else { surface::perturb(&tables.normals, m.normal, here, n) };
                let context = Some(PatternContext { normal, ..surface });
                let pigment = pigment::sample_on(m.pigment, p, context, &tables.patterns);
                let finish = &tables.finishes[m.finish as usize];
                let layer = Layer { weight: DVec3::ONE, pigment, finish, normal };
                self.shade_layers(&at, std::slice::from_ref(&layer), pigment.transmitted(), state, counts)
            }
            None => {
                let mut layers = Vec::new();
                let through = tables.layers(material, surface, &mut layers);
                if layers.is_empty() {
                    return (DVec3::ZERO, None);
                }
                self.shade_layers(&at, &layers, through, state, counts)
            }
        }
    }

    /// The colour of the texture layers at a hit (top layer first), `through` being the
    /// light the whole surface lets through.
    #[inline(always)]
    fn shade_layers<'l>(
        &self,
        at: &At<'_>,
        layers: &[Layer<'l>],
        through: DVec3,
        state: &RayState,
        counts: &mut RayCounts,
    ) -> (DVec3, Option<Onward>) {
        let (p, d) = (at.p, at.ray.dir);
        let material = &self.materials.list[at.hit.material as usize];
        let (double_illuminate, light_group) = (material.double_illuminate, material.light_group);
        let surface = |l: &Layer<'l>| -> Surface<'l> {
            Surface { point: p, dir: d, normal: l.normal, pigment: l.pigment, finish: l.finish, double_illuminate }
        };
        let mut colour = DVec3::ZERO;
        let lights = shading::Lights { all: &self.lights, groups: &self.light_groups, group: light_group };
        for l in layers {
            let lit =
                shading::local_light(&surface(l), &self.settings, &lights, |i, inc| self.visibility(i, p, inc, counts));
            let grain = if l.finish.crand > 0.0 { l.finish.crand * lights::jitter(p, usize::MAX, 0, 0).0 } else { 0.0 };
            colour += l.weight * (lit - DVec3::splat(grain));
        }
        let material = &self.materials.list[at.hit.material as usize];
        // A dispersive object's index, for the band a split ray carries.
        let own_ior = match state.band {
            Some(band) => match self.materials.dispersion(at.hit.material) {
                Some((d, _)) => band.ior(f64::from(material.ior), d),
                None => f64::from(material.ior),
            },
            None => f64::from(material.ior),
        };
        let (ior_from, ior_to, passage) = if at.entering {
            let passage = Passage::Enter { medium: at.hit.medium, material: at.hit.material };
            (state.media.ior(&self.materials), own_ior, passage)
        } else {
            let after = state.media.ior_after_leaving(at.hit.medium, &self.materials);
            (own_ior, after, Passage::Leave { medium: at.hit.medium })
        };
        let top = surface(&layers[0]);
        let crossing =
            Crossing { cos_i: -d.dot(top.normal), surface: top, ior_from, ior_to, passage, material: at.hit.material };
        let (refl, exponent) = reflectivity(&crossing, layers);
        // Under conserve_energy, what the surface reflects it does not also let through.
        let through =
            if layers[0].finish.conserve_energy { through * (DVec3::ONE - refl).max(DVec3::ZERO) } else { through };
        let mut onward = None;
        match self.transmit(&crossing, through, state, counts) {
            Transmission::TotalInternal => {
                // Total internal reflection replaces the finish's reflection, at full strength.
                counts.reflected += 1;
                let next = RayState { level: state.level + 1, straight_passes: 0, sight: Sight::Reflected, ..*state };
                colour += self.trace(&crossing.mirror(), next, counts);
            }
            Transmission::Refracted(c) => {
                colour += c;
                colour += self.reflect(&crossing, refl, exponent, state, counts);
            }
            Transmission::Straight(straight_on) => {
                onward = straight_on;
                colour += self.reflect(&crossing, refl, exponent, state, counts);
            }
        }
        (colour, onward)
    }

    /// The light that comes through the surface: refracted (traced here, one level
    /// deeper), or carried straight on by the caller when the index does not change.
    // `transmit` and `reflect` are parts of `shade`, split out to be read apart; kept
    // inline, as out of line they cost whitted.pov about 10% (large moved values).
    #[inline(always)]
    fn transmit(&self, x: &Crossing<'_>, filtered: DVec3, state: &RayState, counts: &mut RayCounts) -> Transmission {
        if crate::colour::grey(filtered).abs().min(1.0) <= self.settings.adc_bailout {
            return Transmission::Straight(None);
        }
        let weight = state.weight * filtered.max_element();
        // Dispersion splits white light, even at an index of 1, whose bands still bend.
        if state.band.is_none()
            && let Some((dispersion, bands)) = self.materials.dispersion(x.material)
        {
            let ior = f64::from(self.materials.list[x.material as usize].ior);
            let split = Split { dispersion, bands: bands.min(u32::from(u16::MAX)) as u16, ior };
            return self.disperse(x, split, filtered, weight, state, counts);
        }
        let eta = x.ior_from / x.ior_to;
        if (eta - 1.0).abs() < 1e-10 {
            // No bend: the ray continues at the same trace level.
            if state.straight_passes >= MAX_STRAIGHT_PASSES {
                return Transmission::Straight(None);
            }
            let ray = Ray::new(x.surface.point, x.surface.dir);
            return Transmission::Straight(Some(Onward { filter: filtered, ray, weight, passage: x.passage }));
        }
        match shading::refract(x.surface.dir, x.surface.normal, x.cos_i, eta) {
            Some(t) => {
                counts.refracted += 1;
                let mut next = state.refracted(weight, state.band);
                next.media.pass(x.passage);
                Transmission::Refracted(filtered * self.trace(&Ray::new(x.surface.point, t), next, counts))
            }
            None => Transmission::TotalInternal,
        }
    }

    /// White light refracting through a dispersive surface: one ray per band of the
    /// spectrum, each with its band's index and carrying its band's colour. A band
    /// that cannot get through is reflected whole, as total internal reflection is.
    fn disperse(
        &self,
        x: &Crossing<'_>,
        split: Split,
        filtered: DVec3,
        weight: f64,
        state: &RayState,
        counts: &mut RayCounts,
    ) -> Transmission {
        let mut sum = DVec3::ZERO;
        for index in 0..split.bands {
            let band = Band { index, count: split.bands };
            let ior = band.ior(split.ior, split.dispersion);
            let (from, to) = match x.passage {
                Passage::Enter { .. } => (x.ior_from, ior),
                Passage::Leave { .. } => (ior, x.ior_to),
            };
            let mut next = state.refracted(weight, Some(band));
            let seen = match shading::refract(x.surface.dir, x.surface.normal, x.cos_i, from / to) {
                Some(t) => {
                    counts.refracted += 1;
                    next.media.pass(x.passage);
                    filtered * self.trace(&Ray::new(x.surface.point, t), next, counts)
                }
                None => {
                    counts.reflected += 1;
                    self.trace(&x.mirror(), RayState { sight: Sight::Reflected, media: state.media, ..next }, counts)
                }
            };
            sum += band.colour() * seen;
        }
        Transmission::Refracted(sum)
    }

    /// The light the layers' `reflection` mirrors, one level deeper.
    #[inline(always)]
    fn reflect(
        &self,
        x: &Crossing<'_>,
        refl: DVec3,
        exponent: Option<f64>,
        state: &RayState,
        counts: &mut RayCounts,
    ) -> DVec3 {
        let strongest = refl.max_element();
        let Some(e) = exponent.filter(|_| strongest > 0.0) else { return DVec3::ZERO };
        counts.reflected += 1;
        let next = RayState {
            level: state.level + 1,
            weight: state.weight * strongest,
            straight_passes: 0,
            sight: Sight::Reflected,
            ..*state
        };
        let seen = self.trace(&x.mirror(), next, counts);
        refl * if e == 1.0 { seen } else { seen.max(DVec3::ZERO).powf(1.0 / e) }
    }
}

/// Faked caustics: a shadow ray crossing a surface whose normal `n` makes a cosine `c`
/// with it lets `1 + c^(45 caustics)` times the light through, brightening a
/// transparent object's shadow where its surface faces the light.
pub fn caustic_gain(caustics: f64, n_dot_dir: f64) -> f64 {
    1.0 + n_dot_dir.abs().min(1.0).powf(45.0 * caustics)
}

/// The layers' reflectivity at a crossing, and the exponent of the first that reflects.
#[inline(always)]
fn reflectivity(x: &Crossing<'_>, layers: &[Layer<'_>]) -> (DVec3, Option<f64>) {
    let mut refl = DVec3::ZERO;
    let mut exponent = None;
    for l in layers {
        let reflection = &l.finish.reflection;
        if !reflection.is_none() {
            refl += l.weight * shading::reflectivity(reflection, x.cos_i, x.ior_to / x.ior_from, l.pigment.rgb);
            exponent.get_or_insert(reflection.exponent);
        }
    }
    (refl, exponent)
}

/// Where a ray hit, for shading.
struct At<'a> {
    ray: &'a Ray,
    hit: &'a Hit,
    p: DVec3,
    entering: bool,
}

/// A ray meeting a surface, with the normal turned towards the ray: the indices of
/// refraction on either side, and whether passing through enters or leaves a medium.
struct Crossing<'a> {
    surface: Surface<'a>,
    cos_i: f64,
    ior_from: f64,
    ior_to: f64,
    passage: Passage,
    /// The material of the surface: white light crossing a dispersive one splits.
    material: u32,
}

/// How white light splits at a dispersive surface: the object's index and dispersion,
/// and the number of bands.
#[derive(Clone, Copy)]
struct Split {
    dispersion: f64,
    bands: u16,
    ior: f64,
}

impl Crossing<'_> {
    fn mirror(&self) -> Ray {
        let Surface { point, dir, normal, .. } = self.surface;
        Ray::new(point, dir + 2.0 * self.cos_i * normal)
    }
}

/// What happened to the light through a surface. Only ever returned and matched at
/// once, so the large variant is not boxed (that would allocate per ray).
#[allow(clippy::large_enum_variant)]
enum Transmission {
    /// Bent by a change of index, with the light it brought back.
    Refracted(DVec3),
    /// Passed on unbent (when anything passes at all).
    Straight(Option<Onward>),
    /// Entirely reflected back inside.
    TotalInternal,
}
