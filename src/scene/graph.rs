//! The scene graph the evaluator builds: objects with their modifiers still nested
//! (a union holds its children, each with its own transform and texture), plus the
//! camera, lights and global settings as written.
//!
//! Frames are named destination-from-source. An object's `transform` is
//! `world_from_local`: the product of the transforms written in its body, later ones on
//! the left. A primitive's `base` is `local_from_canonical`, the matrix that turns the
//! canonical shape into the written one (`sphere { C, r }` is scale r, then move to C).

use std::rc::Rc;

use glam::{DAffine3, DVec3};

use crate::diag::Span;
use crate::geometry::Shape;
use crate::pattern::spec::PatternSpec;

/// A colour with POV-Ray's five channels: linear red, green, blue, then filter
/// (light passes, tinted by the colour) and transmit (light passes untinted).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Colour {
    pub rgb: DVec3,
    pub filter: f64,
    pub transmit: f64,
}

impl Colour {
    pub const BLACK: Colour = Colour { rgb: DVec3::ZERO, filter: 0.0, transmit: 0.0 };

    pub fn rgb(rgb: DVec3) -> Colour {
        Colour { rgb, filter: 0.0, transmit: 0.0 }
    }

    pub fn from_array(c: [f64; 5]) -> Colour {
        Colour { rgb: DVec3::new(c[0], c[1], c[2]), filter: c[3], transmit: c[4] }
    }

    pub fn to_array(self) -> [f64; 5] {
        [self.rgb.x, self.rgb.y, self.rgb.z, self.filter, self.transmit]
    }
}

/// An affine transform that is nearly always the identity (a pigment's own transform,
/// a texture's attachment frame), kept to one pointer so that objects stay small.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Transform(Option<Box<DAffine3>>);

impl Transform {
    pub const IDENTITY: Transform = Transform(None);

    pub fn new(m: DAffine3) -> Transform {
        if m == DAffine3::IDENTITY { Transform(None) } else { Transform(Some(Box::new(m))) }
    }

    pub fn matrix(&self) -> DAffine3 {
        self.0.as_deref().copied().unwrap_or(DAffine3::IDENTITY)
    }

    pub fn is_identity(&self) -> bool {
        self.0.is_none()
    }

    /// This transform followed by `m`: `m * self`.
    pub fn then(&self, m: DAffine3) -> Transform {
        Transform::new(m * self.matrix())
    }
}

/// What a pigment looks like at a point, before its transform is applied.
#[derive(Clone, Debug, PartialEq)]
pub enum Pattern {
    Solid(Colour),
    /// A pattern choosing between, or blending, pigments: `gradient y color_map { }`,
    /// `checker Red, Blue`, `bozo pigment_map { }`. Shared, not copied: a pigment made of
    /// two copies of itself, again and again, stays as small as the scene that wrote it.
    Mapped(Rc<Mapped<Pigment>>),
}

/// Patterns nest at most this deep (a checker of checkers of ...). Flattening and
/// shading recurse once per level.
pub const MAX_PATTERN_DEPTH: u32 = 1000;

/// A map or block list holds at most this many entries, as in POV-Ray.
pub const MAX_MAP_ENTRIES: usize = 256;

/// A map's `[value entry]` pairs, shared.
pub type MapOf<T> = Rc<[(f64, T)]>;

/// A `slope_map`: values to `<height, slope>`.
pub type SlopeMap = MapOf<[f64; 2]>;

/// A pattern with what it picks or blends: pigments, normals or textures.
#[derive(Clone, Debug, PartialEq)]
pub struct Mapped<T> {
    pub spec: PatternSpec,
    pub entries: Entries<T>,
    /// Nodes this flattens into (its own and its entries'), saturating: sharing keeps
    /// the graph small, but flattening copies every use.
    pub nodes: u64,
    /// Levels of patterns, this one included.
    pub depth: u32,
}

/// The entries of a pattern.
#[derive(Clone, Debug, PartialEq)]
pub enum Entries<T> {
    /// `[value entry]` pairs, values in increasing order: values between two entries
    /// blend them, values outside take the nearest end.
    Map(MapOf<T>),
    /// A block pattern's entries, picked by index.
    List(Vec<T>),
    /// `average`: every entry, weighted by its value.
    Average(MapOf<T>),
}

impl<T> Entries<T> {
    pub fn items(&self) -> impl Iterator<Item = &T> {
        let (map, list) = match self {
            Entries::Map(m) | Entries::Average(m) => (Some(m.iter().map(|(_, t)| t)), None),
            Entries::List(l) => (None, Some(l.iter())),
        };
        map.into_iter().flatten().chain(list.into_iter().flatten())
    }
}

/// What nests: pigments, normals and textures, sized for the nesting limits.
pub trait Nested {
    fn nodes(&self) -> u64;
    fn depth(&self) -> u32;
}

impl<T> Mapped<T> {
    /// An `image_map`: the image as the pattern and no entries; the colour is the image's.
    pub fn is_image_map(&self) -> bool {
        is_image_map(&self.spec, matches!(&self.entries, Entries::List(l) if l.is_empty()))
    }
}

/// Whether a pattern with (or without) entries is an `image_map`.
pub fn is_image_map(spec: &PatternSpec, no_entries: bool) -> bool {
    no_entries && matches!(spec.pattern, crate::pattern::patterns::Pattern::Image(_))
}

impl<T: Nested> Mapped<T> {
    /// The pattern with its entries, unless that nests deeper than [`MAX_PATTERN_DEPTH`].
    pub fn new(spec: PatternSpec, entries: Entries<T>) -> Result<Mapped<T>, TooDeep> {
        let depth = 1 + entries.items().map(Nested::depth).max().unwrap_or(0);
        if depth > MAX_PATTERN_DEPTH {
            return Err(TooDeep);
        }
        let nodes = entries.items().map(Nested::nodes).fold(1u64, u64::saturating_add);
        Ok(Mapped { spec, entries, nodes, depth })
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Pigment {
    pub pattern: Pattern,
    /// `world_from_pattern` as written inside the pigment (`checker ... scale 0.5`).
    pub transform: Transform,
    /// `uv_mapping`: evaluated at the surface's (u, v, 0) instead of the point.
    pub uv_mapped: bool,
}

impl Pigment {
    pub fn solid(c: Colour) -> Pigment {
        Pigment { pattern: Pattern::Solid(c), transform: Transform::IDENTITY, uv_mapped: false }
    }

    /// A pigment whose colour does not depend on the point.
    pub fn is_uniform(&self) -> bool {
        matches!(self.pattern, Pattern::Solid(_))
    }
}

impl Nested for Pigment {
    /// Pattern nodes this pigment flattens into.
    fn nodes(&self) -> u64 {
        match &self.pattern {
            Pattern::Solid(_) => 0,
            Pattern::Mapped(m) => m.nodes,
        }
    }

    /// Levels of patterns: 0 for a plain colour.
    fn depth(&self) -> u32 {
        match &self.pattern {
            Pattern::Solid(_) => 0,
            Pattern::Mapped(m) => m.depth,
        }
    }
}

/// `normal { PATTERN amount ... }`: how a pattern tilts the surface normal.
#[derive(Clone, Debug, PartialEq)]
pub struct Normal {
    pub spec: PatternSpec,
    /// The bump height (`bumps 0.5`, `bump_size 0.5`); POV-Ray's default 0.5.
    pub amount: f64,
    /// The offset of the numerical slope's samples (default 0.02).
    pub accuracy: f64,
    /// `slope_map { [value <height, slope>] }`: shapes the pattern before its slope.
    pub slope_map: Option<SlopeMap>,
    /// `normal_map { }` or a block pattern of normals: the entries replace the pattern's
    /// own perturbation.
    pub entries: Option<Rc<Mapped<Normal>>>,
    /// `world_from_pattern`.
    pub transform: Transform,
    /// `uv_mapping`: evaluated at the surface's (u, v, 0) instead of the point.
    pub uv_mapped: bool,
}

impl Normal {
    /// A normal without a pattern (`normal { bump_size 1.5 }`): the surface keeps its own.
    pub fn tilts_nothing(&self) -> bool {
        self.spec.pattern == crate::pattern::patterns::Pattern::Plain && self.entries.is_none()
    }
}

impl Nested for Normal {
    fn nodes(&self) -> u64 {
        self.entries.as_ref().map_or(1, |m| m.nodes)
    }
    fn depth(&self) -> u32 {
        self.entries.as_ref().map_or(1, |m| m.depth)
    }
}

impl Default for Pigment {
    /// POV-Ray's default: black.
    fn default() -> Pigment {
        Pigment::solid(Colour::BLACK)
    }
}

/// `reflection` in either form: `reflection 0.5` or `reflection { min, max ... }`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reflection {
    pub min: DVec3,
    pub max: DVec3,
    pub fresnel: bool,
    pub falloff: f64,
    pub exponent: f64,
    pub metallic: f64,
}

impl Default for Reflection {
    fn default() -> Reflection {
        Reflection { min: DVec3::ZERO, max: DVec3::ZERO, fresnel: false, falloff: 1.0, exponent: 1.0, metallic: 0.0 }
    }
}

impl Reflection {
    pub fn is_none(&self) -> bool {
        self.min == DVec3::ZERO && self.max == DVec3::ZERO
    }
}

/// Surface response, with POV-Ray 3.7's defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Finish {
    pub ambient: DVec3,
    pub emission: DVec3,
    pub diffuse: f64,
    /// The second `diffuse` value: light on the side facing away from the light.
    pub diffuse_back: f64,
    pub brilliance: f64,
    pub phong: f64,
    pub phong_size: f64,
    pub specular: f64,
    pub roughness: f64,
    pub metallic: f64,
    pub reflection: Reflection,
    /// `conserve_energy`: light a surface reflects is not also let through.
    pub conserve_energy: bool,
    /// `crand`: up to this much is taken off the lit colour at random, point by point
    /// (a grainy look; the randomness is a hash of the point, the same on every run).
    pub crand: f64,
    /// `irid { }`: thin-film interference on the diffuse light.
    pub irid: Irid,
}

/// `irid { amount thickness T turbulence U }`: a thin transparent film over the surface.
/// Each light's diffuse term is multiplied, per channel of wavelength `w`, by
/// `1 + amount * cos(2 pi * thickness * (cos_light + cos_eye) / w)`, where the cosines
/// are those of the angles between the normal and the light and eye directions
/// (measured against POV-Ray 3.7). `turbulence` varies the thickness over the surface.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Irid {
    pub amount: f64,
    pub thickness: f64,
    pub turbulence: f64,
}

impl Default for Finish {
    fn default() -> Finish {
        Finish {
            ambient: DVec3::splat(0.1),
            emission: DVec3::ZERO,
            diffuse: 0.6,
            diffuse_back: 0.0,
            brilliance: 1.0,
            phong: 0.0,
            phong_size: 40.0,
            specular: 0.0,
            roughness: 0.05,
            metallic: 0.0,
            reflection: Reflection::default(),
            conserve_energy: false,
            crand: 0.0,
            irid: Irid::default(),
        }
    }
}

impl Finish {
    /// The finish's exact bit pattern, for sharing equal finishes between objects.
    pub fn key(&self) -> [u64; 29] {
        let r = &self.reflection;
        let v = [
            self.ambient.x,
            self.ambient.y,
            self.ambient.z,
            self.emission.x,
            self.emission.y,
            self.emission.z,
            self.diffuse,
            self.diffuse_back,
            self.brilliance,
            self.phong,
            self.phong_size,
            self.specular,
            self.roughness,
            self.metallic,
            r.min.x,
            r.min.y,
            r.min.z,
            r.max.x,
            r.max.y,
            r.max.z,
            f64::from(u8::from(r.fresnel)),
            r.falloff,
            r.exponent,
            r.metallic,
            f64::from(u8::from(self.conserve_energy)),
            self.crand,
            self.irid.amount,
            self.irid.thickness,
            self.irid.turbulence,
        ];
        v.map(f64::to_bits)
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    pub pigment: Pigment,
    pub finish: Rc<Finish>,
    pub normal: Option<Rc<Normal>>,
    /// `texture_map { }` or a block pattern of textures, with `world_from_pattern`:
    /// when present it replaces the pigment, finish and normal.
    pub mapped: Option<(Rc<Mapped<Rc<Texture>>>, Transform)>,
    /// The layer under this one: `texture { A } texture { B }` puts B over A, and A shows
    /// where B lets light through.
    pub under: Option<Rc<Texture>>,
    /// `uv_mapping`: every pattern of this layer is evaluated at the surface's (u, v, 0).
    pub uv_mapped: bool,
}

impl Texture {
    pub fn new(default_finish: &Rc<Finish>) -> Texture {
        Texture {
            pigment: Pigment::default(),
            finish: default_finish.clone(),
            normal: None,
            mapped: None,
            under: None,
            uv_mapped: false,
        }
    }

    /// A texture that looks the same everywhere, so its frame does not matter.
    pub fn is_uniform(&self) -> bool {
        self.pigment.is_uniform()
            && self.normal.is_none()
            && self.mapped.is_none()
            && self.under.as_ref().is_none_or(|t| t.is_uniform())
    }

    /// Moves the texture from outside its block, by an object's transform or another
    /// texture's: [`Texture::transform_by`], except that a `uv_mapping`ed texture does not
    /// move.
    pub fn move_by(&mut self, m: DAffine3) {
        if !self.uv_mapped {
            self.transform_by(m);
        }
    }

    /// Moves the texture by `m` (applied after the transforms it already has). A
    /// `uv_mapping`ed part does not move: its pattern follows the surface coordinates,
    /// which only transforms written inside it change, as in POV-Ray.
    pub fn transform_by(&mut self, m: DAffine3) {
        if !self.pigment.is_uniform() && !self.pigment.uv_mapped {
            self.pigment.transform = self.pigment.transform.then(m);
        }
        if let Some(n) = self.normal.as_mut().filter(|n| !n.uv_mapped) {
            let n = Rc::make_mut(n);
            n.transform = n.transform.then(m);
        }
        if let Some((_, t)) = &mut self.mapped {
            *t = t.then(m);
        }
        if let Some(u) = &mut self.under {
            Rc::make_mut(u).move_by(m);
        }
    }
}

impl Nested for Rc<Texture> {
    fn nodes(&self) -> u64 {
        let own = match &self.mapped {
            Some((m, _)) => m.nodes,
            None => 1 + self.pigment.nodes() + self.normal.as_ref().map_or(0, |n| n.nodes()),
        };
        own.saturating_add(self.under.as_ref().map_or(0, |u| u.nodes()))
    }
    fn depth(&self) -> u32 {
        let own = match &self.mapped {
            Some((m, _)) => m.depth,
            None => self.pigment.depth().max(self.normal.as_ref().map_or(0, |n| n.depth())),
        };
        own.max(self.under.as_ref().map_or(0, |u| u.depth()))
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interior {
    pub ior: f64,
    /// `fade_distance`, `fade_power` and `fade_color`: light travelling `s` inside keeps
    /// `F + (1 - F) / (1 + (s / distance)^power)` of itself (POV_REFERENCE §4).
    pub fade: Option<Fade>,
    /// `caustics C`: faked caustics. A shadow ray crossing the surface where its normal
    /// makes a cosine `c` with the ray lets `1 + c^(45 C)` times the usual light through
    /// (measured against POV-Ray 3.7); 0 turns it off.
    pub caustics: f64,
    /// `dispersion D`: the ratio of the index of refraction for violet to that for red;
    /// 1 for none. `dispersion_samples`: the bands the light is split into (at least 2).
    pub dispersion: f64,
    pub dispersion_samples: u32,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fade {
    pub distance: f64,
    pub power: f64,
    pub colour: DVec3,
}

impl Fade {
    /// What light keeps of itself over `s` inside.
    pub fn keep(&self, s: f64) -> DVec3 {
        let f = self.colour;
        if self.power >= 1000.0 {
            ((DVec3::ONE - f) * (-s / self.distance)).exp()
        } else {
            f + (DVec3::ONE - f) / (1.0 + (s / self.distance).powf(self.power))
        }
    }
}

impl Default for Interior {
    fn default() -> Interior {
        Interior { ior: 1.0, fade: None, caustics: 0.0, dispersion: 1.0, dispersion_samples: 7 }
    }
}

/// A texture as attached to an object. Transforms written after the texture move it
/// with the object; ones written before do not. `local_from_texture` records the
/// difference: the inverse of the object's transform at the moment of attachment.
#[derive(Clone, Debug, PartialEq)]
pub struct AttachedTexture {
    pub texture: Rc<Texture>,
    /// Usually the identity: a texture written before any transform.
    pub local_from_texture: Transform,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ObjectNode {
    pub kind: ObjectKind,
    /// `world_from_local`: the transforms of this object's body, composed.
    pub transform: DAffine3,
    pub texture: Option<AttachedTexture>,
    pub interior: Option<Rc<Interior>>,
    pub no_shadow: bool,
    /// `no_image`: camera rays pass through the object; it still casts shadows and shows
    /// in reflections.
    pub no_image: bool,
    /// `double_illuminate`: lights behind the surface light it too (diffuse by the
    /// cosine's size, highlights as usual), as in POV-Ray.
    pub double_illuminate: bool,
    /// `no_reflection`: reflected rays pass through the object.
    pub no_reflection: bool,
    /// `inverse`: inside and outside swap (for CSG).
    pub inverse: bool,
    /// `clipped_by` and `bounded_by`, which few objects have.
    pub extra: Option<Box<ObjectExtra>>,
    /// Where the object was written, for errors found when the scene is built.
    pub span: Span,
    /// Levels of unions below and including this node: 0 for a primitive or a light.
    pub depth: u32,
}

/// The rarely used parts of an object.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct ObjectExtra {
    /// `clipped_by { ... }`: only the parts inside all of these are kept. Written in the
    /// object's own frame, so they move with it.
    pub clipped_by: Vec<ObjectNode>,
    /// `bounded_by { ... }`: a bound for speed only; it never changes the image.
    pub bounded_by: Vec<ObjectNode>,
    /// `interior_texture { ... }`: the texture of the surface's back, seen from inside.
    pub interior_texture: Option<AttachedTexture>,
    /// A blob's components' own textures, one per component in order, each in the
    /// blob's frame; empty when no component has one. A component without one shows
    /// the blob's texture.
    pub part_textures: Vec<Option<Rc<Texture>>>,
    /// `light_group { }`: its objects are lit by its own lights (and those of the groups
    /// around it), and by the scene's other lights only with `global_lights on`, the
    /// value kept here; its lights light nothing outside it.
    pub light_group: Option<bool>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ObjectKind {
    Primitive(Primitive),
    /// A union whose children are separate objects for the tracer (`split_union on`,
    /// POV-Ray's default).
    Union(Rc<[ObjectNode]>),
    /// A CSG object whose children stay together as one tree.
    Csg(CsgOp, Rc<[ObjectNode]>),
    /// A light source; inside a union it moves with the union.
    Light(Box<LightSpec>),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CsgOp {
    /// `union { split_union off }`, or a union inside another CSG object.
    Union,
    Merge,
    Intersection,
    /// An intersection of the first child with the inverse of the others.
    Difference,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Primitive {
    pub shape: Shape,
    /// `local_from_canonical`.
    pub base: DAffine3,
}

/// Unions nest at most this deep. Syntax nests only 200 deep, but a loop that places a
/// declared union in a new one adds a level per iteration; flattening and freeing
/// such a tree recurse once per level, so the depth is bounded where it grows.
pub const MAX_UNION_DEPTH: u32 = 10_000;

/// A union would nest deeper than [`MAX_UNION_DEPTH`], or a pattern deeper than
/// [`MAX_PATTERN_DEPTH`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TooDeep;

impl ObjectNode {
    pub fn new(kind: ObjectKind, span: Span) -> ObjectNode {
        ObjectNode {
            kind,
            transform: DAffine3::IDENTITY,
            texture: None,
            interior: None,
            no_shadow: false,
            no_image: false,
            double_illuminate: false,
            no_reflection: false,
            inverse: false,
            extra: None,
            span,
            depth: 0,
        }
    }

    /// Makes this node the group `make(children)` (a union or a CSG operation).
    pub fn set_children(
        &mut self,
        children: Vec<ObjectNode>,
        make: impl FnOnce(Vec<ObjectNode>) -> ObjectKind,
    ) -> Result<(), TooDeep> {
        let depth = children.iter().map(|c| c.depth).max().unwrap_or(0) + 1;
        if depth > MAX_UNION_DEPTH {
            return Err(TooDeep);
        }
        self.depth = depth;
        self.kind = make(children);
        Ok(())
    }

    pub fn clipped_by(&self) -> &[ObjectNode] {
        self.extra.as_ref().map_or(&[], |e| &e.clipped_by)
    }

    pub fn interior_texture(&self) -> Option<&AttachedTexture> {
        self.extra.as_ref().and_then(|e| e.interior_texture.as_ref())
    }

    /// For a `light_group`, whether its objects see the scene's other lights too.
    pub fn light_group(&self) -> Option<bool> {
        self.extra.as_ref().and_then(|e| e.light_group)
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct LightSpec {
    pub location: DVec3,
    pub colour: DVec3,
    pub shadowless: bool,
    pub fade_distance: f64,
    pub fade_power: f64,
    pub kind: LightKind,
    /// `parallel`: every point gets the light from the direction `point_at - location`.
    pub parallel: bool,
    pub point_at: DVec3,
    /// `radius`, `falloff` and `tightness` as written (degrees for a spotlight, units
    /// for a cylinder light); `None` takes the kind's default.
    pub radius: Option<f64>,
    pub falloff: Option<f64>,
    pub tightness: Option<f64>,
    pub area: Option<AreaSpec>,
    /// `looks_like { object }`: drawn at the light, casting no shadow.
    pub looks_like: Option<Rc<ObjectNode>>,
    /// `projected_through { object }`: the light only reaches points it reaches through it.
    pub projected_through: Option<Rc<ObjectNode>>,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightKind {
    Point,
    Spot,
    Cylinder,
}

/// `area_light <axis1>, <axis2>, n1, n2` and its modifiers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AreaSpec {
    pub axis1: DVec3,
    pub axis2: DVec3,
    pub size1: u32,
    pub size2: u32,
    pub adaptive: u32,
    pub jitter: bool,
    pub circular: bool,
    pub orient: bool,
    /// `area_illumination`: light every sample, not only its shadow.
    pub illumination: bool,
}

/// A camera as written. POV-Ray applies the modifiers in a fixed order whatever order
/// they are written in (`scene::camera` does that), so this only records them.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct CameraSpec {
    pub kind: CameraKind,
    pub location: Option<DVec3>,
    pub look_at: Option<(DVec3, Span)>,
    pub angle: Option<(f64, Span)>,
    /// The second value of `angle H V` (spherical camera).
    pub angle_v: Option<f64>,
    /// `aperture`, `focal_point`, `blur_samples`, `confidence`, `variance`.
    pub blur: BlurSpec,
    pub right: Option<DVec3>,
    pub up: Option<DVec3>,
    pub direction: Option<DVec3>,
    pub sky: Option<DVec3>,
    /// Applied after everything else.
    pub transform: Option<DAffine3>,
    /// `normal { }`: a pattern that tilts every camera ray.
    pub normal: Option<Rc<Normal>>,
    pub span: Span,
}

/// The projection a camera makes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum CameraKind {
    #[default]
    Perspective,
    Orthographic,
    Fisheye,
    UltraWideAngle,
    Omnimax,
    Panoramic,
    /// `cylinder 1` to `cylinder 4`.
    Cylinder(u8),
    Spherical,
}

/// Focal blur as written; `aperture` 0 (the default) means none.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct BlurSpec {
    pub aperture: f64,
    pub focal_point: Option<DVec3>,
    /// `blur_samples [min,] max`.
    pub samples: Option<(u32, u32)>,
    pub confidence: Option<f64>,
    pub variance: Option<f64>,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlobalSettings {
    pub ambient_light: DVec3,
    pub max_trace_level: u32,
    pub adc_bailout: f64,
    /// 1.0 means the scene's colours are linear (POV-Ray 3.7 with `assumed_gamma 1.0`).
    pub assumed_gamma: f64,
    /// The noise of the patterns that do not choose their own.
    pub noise_generator: crate::pattern::noise::NoiseGenerator,
    /// The sources that `waves` and `ripples` sum.
    pub number_of_waves: u32,
    /// `irid_wavelength`: the wavelengths of red, green and blue for `irid`, in the
    /// same units as the film's thickness.
    pub irid_wavelength: DVec3,
}

impl Default for GlobalSettings {
    fn default() -> GlobalSettings {
        GlobalSettings {
            ambient_light: DVec3::ONE,
            max_trace_level: 5,
            adc_bailout: 1.0 / 255.0,
            assumed_gamma: 1.0,
            noise_generator: crate::pattern::noise::NoiseGenerator::default(),
            number_of_waves: 10,
            irid_wavelength: DVec3::new(0.70, 0.52, 0.48),
        }
    }
}

/// `fog { }` and `sky_sphere { }`: what rays meet on their way and where they go to.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Atmosphere {
    /// Applied in the order written.
    pub fogs: Vec<Fog>,
    /// Applied in the order written, before the fogs.
    pub rainbows: Vec<Rainbow>,
    /// The sky's pigments, bottom first; each is evaluated at the ray's direction.
    pub sky: Vec<Pigment>,
}

/// A fog: light along a ray of length d keeps `k = exp(-d / distance)` of itself and
/// takes `1 - k` of the fog's colour (POV-Ray's constant fog); a ground fog thins out
/// above `offset` along `up`, its density falling as `1 / (1 + (h / alt)^2)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fog {
    pub distance: f64,
    /// rgb, with filter and transmit: transmit is the least of the light the fog lets
    /// through, however far; filter tints the light it lets through.
    pub colour: Colour,
    pub ground: Option<GroundFog>,
    /// `turbulence` stirs the fog: it thins along each ray by the turbulence found
    /// `turb_depth` of the way along it.
    pub turbulence: Option<FogTurbulence>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogTurbulence {
    /// `amount` scales the point the turbulence is evaluated at.
    pub turbulence: crate::pattern::turbulence::Turbulence,
    pub depth: f64,
}

/// A rainbow: a fog seen only by rays whose angle to `direction` lies within
/// `width / 2` of `angle`; that angle picks its colour from `colours`, 0 at the inner
/// edge and 1 at the outer one.
#[derive(Clone, Debug, PartialEq)]
pub struct Rainbow {
    /// Unit vector.
    pub direction: DVec3,
    /// Degrees.
    pub angle: f64,
    /// Degrees.
    pub width: f64,
    pub distance: f64,
    /// The largest shift of the colour map index, either way.
    pub jitter: f64,
    pub colours: Vec<(f64, Colour)>,
    pub arc: Option<RainbowArc>,
}

/// Where a rainbow is cut: its arc spans `arc_angle` degrees centred on `up` (around
/// the rainbow's direction), fading out over the outer `(arc_angle - falloff_angle) / 2`
/// at each end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RainbowArc {
    /// Unit vector perpendicular to the rainbow's direction.
    pub up: DVec3,
    pub arc_angle: f64,
    pub falloff_angle: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroundFog {
    pub offset: f64,
    pub alt: f64,
    /// The unit direction height is measured along.
    pub up: DVec3,
}
