//! The flattened scene the tracer reads: instances (canonical shapes with their
//! matrices, or CSG trees) referring to shared materials by index; nothing nested that
//! the tracer does not intersect as a whole.
//!
//! It is kept compact so that a million objects are cheap: a sphere needs no matrix,
//! materials are shared by index, and finishes are stored once per distinct finish.

use glam::DVec3;

// Finishes and settings are plain data, the same in the graph and the flat scene.
pub use super::graph::{Finish, GlobalSettings, Reflection};
use crate::geometry::bvh::{Block, Box32};
pub use crate::geometry::{Instance, ShapeStore};
use crate::pattern::spec::PatternSpec;

/// A pigment reduced to what the tracer evaluates: a colour, or a pattern node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FlatPigment {
    /// rgb, filter, transmit.
    Solid([f32; 5]),
    Pattern(u32),
}

/// A pattern with its full world-to-pattern map as the innermost entry of its warp
/// list, so that it is evaluated at world points, and what it picks: pigments (in
/// `Scene::patterns`), normals (`Scene::normals`) or materials (`Scene::texture_maps`).
#[derive(Clone, Debug, PartialEq)]
pub struct PatternNode<T> {
    pub spec: PatternSpec,
    pub entries: FlatEntries<T>,
    /// `uv_mapping`: evaluated at the surface's (u, v, 0), not the world point.
    pub uv_mapped: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub enum FlatEntries<T> {
    /// Values in increasing order.
    Map(Vec<(f64, T)>),
    List(Vec<T>),
    /// Every entry, weighted by its value (`average`); the weights add up to 1.
    Average(Vec<(f64, T)>),
}

/// A flattened `normal { }`: the pattern (evaluated at world points), or entries that
/// replace its own perturbation.
#[derive(Clone, Debug, PartialEq)]
pub struct FlatNormal {
    pub spec: PatternSpec,
    pub amount: f64,
    pub accuracy: f64,
    pub slope_map: Option<Vec<(f64, [f64; 2])>>,
    /// Indices into `Scene::normals`.
    pub entries: Option<FlatEntries<u32>>,
    /// `uv_mapping`: evaluated at the surface's (u, v, 0), not the world point.
    pub uv_mapped: bool,
}

/// No normal, layer or texture map.
pub const NONE: u32 = u32::MAX;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub pigment: FlatPigment,
    pub finish: u32,
    pub ior: f32,
    /// Index into `Scene::normals`, or [`NONE`].
    pub normal: u32,
    /// The layer under this one (an index into `Scene::materials`), or [`NONE`].
    pub under: u32,
    /// What blends whole textures here, if anything (see [`Material::mix`]): an index
    /// into `Scene::texture_maps`, or into `Scene::blends` with [`BLEND`] added, or
    /// [`NONE`]. When set, it decides the surface instead of this material's pigment,
    /// finish and normal. One field for both keeps the record small.
    pub texture_map: u32,
    /// Index into `Scene::insides`, or [`NONE`]: how light fades inside the object and
    /// its faked caustics.
    pub inside: u32,
    /// The object's `double_illuminate`: lights behind the surface light it too.
    pub double_illuminate: bool,
    /// The `light_group` of the object (an index into `Scene::light_groups`), or [`NONE`].
    pub light_group: u32,
}

/// Marks a [`Material::texture_map`] that indexes `Scene::blends`.
pub const BLEND: u32 = 1 << 31;

/// What decides a material's surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mix {
    /// Its own pigment, finish and normal.
    Plain,
    /// A texture map: an index into `Scene::texture_maps`.
    Map(u32),
    /// Textures blended by the shape's weights (a blob's components, a mesh2 face's
    /// corners): an index into `Scene::blends`.
    Blend(u32),
}

impl Material {
    pub fn mix(&self) -> Mix {
        match self.texture_map {
            NONE => Mix::Plain,
            i if i & BLEND != 0 => Mix::Blend(i & !BLEND),
            i => Mix::Map(i),
        }
    }

    /// A plain material of one texture layer.
    pub fn plain(pigment: FlatPigment, finish: u32, ior: f32) -> Material {
        Material {
            pigment,
            finish,
            ior,
            normal: NONE,
            under: NONE,
            texture_map: NONE,
            inside: NONE,
            double_illuminate: false,
            light_group: NONE,
        }
    }
}

/// Textures blended at a surface point by weights the shape gives there.
#[derive(Clone, Debug)]
pub struct Blend {
    pub weights: BlendWeights,
    /// One material per weight, in order.
    pub entries: Vec<u32>,
}

/// Where a [`Blend`]'s weights come from.
#[derive(Clone, Debug)]
pub enum BlendWeights {
    /// A blob's components, by how much each adds to the field at the point (its
    /// absolute density, normalised to sum to 1); the entries are the components'
    /// textures, the blob's own for those without.
    Blob {
        blob: std::sync::Arc<crate::geometry::blob::Blob>,
        /// From the world to the blob's own space, where its fields are evaluated.
        blob_from_world: glam::DAffine3,
    },
    /// A mesh2 face's three corners, by the hit's barycentric weights, which its
    /// surface coordinates carry (see `geometry::mesh::Mesh::corner_blended_part`).
    Corners,
}

/// An interior's effects on light other than its index of refraction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inside {
    pub fade: Option<super::graph::Fade>,
    /// See [`super::graph::Interior::caustics`].
    pub caustics: f64,
    /// See [`super::graph::Interior::dispersion`]; 1 for none.
    pub dispersion: f64,
    pub dispersion_samples: u32,
}

/// The resolved camera. For the perspective camera, rays leave `location` towards
/// `direction + x0 * right + y0 * up` for image-plane coordinates x0, y0 in [-0.5, 0.5];
/// the other projections are in `render::camera`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub kind: CameraKind,
    pub location: DVec3,
    pub direction: DVec3,
    pub right: DVec3,
    pub up: DVec3,
    /// The field angle of the angle-driven projections, in radians (the horizontal one
    /// for the spherical camera).
    pub angle: f64,
    /// The spherical camera's vertical field, in radians.
    pub angle_v: f64,
    pub blur: Option<FocalBlur>,
    /// Index into `Scene::normals` of the pattern that tilts every camera ray, or
    /// [`NONE`].
    pub normal: u32,
}

pub use super::graph::CameraKind;

/// Focal blur: rays start on a disc of diameter `aperture` around the location and
/// meet at the focal plane, `focal_distance` along the view direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FocalBlur {
    pub aperture: f64,
    pub focal_distance: f64,
    /// At least and at most this many rays per pixel.
    pub min_samples: u32,
    pub max_samples: u32,
    /// POV-Ray's adaptive stop: sampling ends once the mean colour is within
    /// `variance` with this confidence.
    pub confidence: f64,
    pub variance: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub location: DVec3,
    pub colour: DVec3,
    pub shadowless: bool,
    pub fade_distance: f64,
    pub fade_power: f64,
    pub kind: LightKind,
    /// The unit vector from the light towards `point_at`.
    pub axis: DVec3,
    pub parallel: bool,
    /// A spotlight's cosines of its radius and falloff angles; a cylinder light's
    /// radius and falloff distances.
    pub radius: f64,
    pub falloff: f64,
    pub tightness: f64,
    pub area: Option<AreaLight>,
    /// `projected_through`: the index of the object the light must pass through.
    pub projected_through: Option<u32>,
    /// The `light_group` the light is in (an index into `Scene::light_groups`), or
    /// [`NONE`]: it lights every object not in a group, and those of groups with
    /// `global_lights on`.
    pub group: u32,
}

pub use super::graph::LightKind;

/// A `light_group`: the group it is in, and whether its objects see the lights outside
/// every group.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LightGroup {
    /// The enclosing group's number, or [`NONE`].
    pub parent: u32,
    pub global_lights: bool,
}

/// Whether `light` lights the objects of group `group` ([`NONE`]: in no group): a light in
/// no group lights objects in no group and those of groups with `global_lights on`; a
/// group's light lights the objects of its group and of the groups inside it.
pub fn lights_group(light: &Light, group: u32, groups: &[LightGroup]) -> bool {
    if light.group == NONE {
        return group == NONE || groups[group as usize].global_lights;
    }
    let mut g = group;
    while g != NONE {
        if g == light.group {
            return true;
        }
        g = groups[g as usize].parent;
    }
    false
}

/// An area light's grid: `size1` x `size2` points spread over `axis1` and `axis2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AreaLight {
    pub axis1: DVec3,
    pub axis2: DVec3,
    pub size1: u32,
    pub size2: u32,
    pub adaptive: u32,
    pub jitter: bool,
    pub circular: bool,
    pub orient: bool,
    pub illumination: bool,
}

/// Everything the tracer needs, and nothing it does not.
#[derive(Debug)]
pub struct Scene {
    pub camera: Camera,
    pub lights: Vec<Light>,
    /// The `light_group`s, by number (see [`Light::group`] and [`Material::light_group`]).
    pub light_groups: Vec<LightGroup>,
    /// The colour of rays that hit nothing, already composited over black.
    pub background: DVec3,
    pub settings: GlobalSettings,
    /// Bounded objects; `bounds[i]` is the world-space box of `objects[i]`.
    pub objects: Vec<Instance>,
    pub bounds: Vec<Box32>,
    /// Trees already built over the first bounded objects, in order.
    pub blocks: Vec<Block>,
    /// Planes and other unbounded objects, which no box can hold.
    pub unbounded: Vec<Instance>,
    /// The matrices and CSG trees instances refer to.
    pub store: ShapeStore,
    /// The objects of lights' `projected_through`, by index.
    pub projectors: Vec<Vec<Instance>>,
    pub materials: Vec<Material>,
    pub finishes: Vec<Finish>,
    pub patterns: Vec<PatternNode<FlatPigment>>,
    pub normals: Vec<FlatNormal>,
    /// Texture maps; entries are indices into `materials`.
    pub texture_maps: Vec<PatternNode<u32>>,
    /// What interiors do to light beyond bending it.
    pub insides: Vec<Inside>,
    /// `(material, back)`: the material of a surface's back (`interior_texture`), for the
    /// few materials that have one, in increasing order of material.
    pub backs: Vec<(u32, u32)>,
    /// Blobs whose components carry their own textures.
    pub blends: Vec<Blend>,
    /// Fogs in the order written.
    pub fogs: Vec<super::graph::Fog>,
    /// Rainbows in the order written.
    pub rainbows: Vec<super::graph::Rainbow>,
    /// The sky sphere's pigments, bottom first.
    pub sky: Vec<FlatPigment>,
}

impl Scene {
    pub fn object_count(&self) -> usize {
        self.objects.len() + self.unbounded.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Groups 0 (`global_lights on`) and 1 inside it (off), and group 2 apart (off).
    #[test]
    fn a_light_lights_its_group_the_groups_inside_and_global_lights_where_asked() {
        let groups = [
            LightGroup { parent: NONE, global_lights: true },
            LightGroup { parent: 0, global_lights: false },
            LightGroup { parent: NONE, global_lights: false },
        ];
        let light = |group| Light {
            location: glam::DVec3::ZERO,
            colour: glam::DVec3::ONE,
            shadowless: false,
            fade_distance: 0.0,
            fade_power: 0.0,
            kind: LightKind::Point,
            axis: glam::DVec3::NEG_Y,
            parallel: false,
            radius: 1.0,
            falloff: 1.0,
            tightness: 0.0,
            area: None,
            projected_through: None,
            group,
        };
        let lit = |l: u32| [NONE, 0, 1, 2].map(|object| lights_group(&light(l), object, &groups));
        // Objects in no group, in 0, in 1 and in 2.
        assert_eq!(lit(NONE), [true, true, false, false]);
        assert_eq!(lit(0), [false, true, true, false]);
        assert_eq!(lit(1), [false, false, true, false]);
        assert_eq!(lit(2), [false, false, false, true]);
    }

    /// A million spheres must stay cheap: no matrix, and a small record.
    #[test]
    fn instances_stay_small() {
        assert!(std::mem::size_of::<Instance>() <= 56, "{}", std::mem::size_of::<Instance>());
        // Materials are interned: one record per distinct texture, which in a scene of
        // a million differently coloured spheres is still one per sphere.
        assert_eq!(std::mem::size_of::<Material>(), 56);
    }
}
