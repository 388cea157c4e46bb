//! Building the compact render scene from the graph, one top-level object at a time.
//!
//! The evaluator hands each finished top-level object to [`SceneBuilder::object`]; the
//! builder flattens objects in batches, so the graph of a million-object scene is never
//! held in memory at once, and flattening time is measured apart from evaluation.

use std::collections::{HashMap, HashSet};
use std::rc::Rc;
use std::sync::Arc;
use std::time::{Duration, Instant};

use glam::{DAffine3, DVec3};

use super::blocks::BlockBuilder;
use super::camera;
use super::flat::{
    BLEND, Blend, BlendWeights, Camera, FlatEntries, FlatNormal, FlatPigment, Inside, Light, LightGroup, Material,
    NONE, PatternNode, Scene,
};
use super::flatten::{FlatLeaf, FlatNode, FlatObject, FlatSink, SetOp, flatten};
use super::graph::{
    Atmosphere, CameraSpec, Colour, Entries, Finish, GlobalSettings, Interior, Nested, Normal, ObjectNode, Pattern,
    Pigment, Texture,
};
use crate::budget::{self, Account, Memory, OverBudget};
use crate::diag::{Diagnostic, Span};
use crate::geometry::blob::Blob;
use crate::geometry::bvh::Box32;
use crate::geometry::csg::{CsgNode, CsgTree, Leaf, NodeKind};
use crate::geometry::{Aabb, Geom, Instance, Shape, ShapeStore, Xform};
use crate::pattern::spec::PatternSpec;
use crate::pattern::warp::Warp;

/// Where the evaluator delivers top-level objects (and lights, which are objects too).
pub trait GraphSink {
    fn object(&mut self, node: ObjectNode) -> Result<(), Diagnostic>;
    /// The memory budget the sink's tables count against; the interpreter's strings
    /// count against the same one.
    fn memory(&self) -> Memory;
}

/// Objects are flattened this many at a time.
const BATCH: usize = 1024;

/// The acceleration structure is budgeted for this many objects at a time.
const BVH_CHUNK: usize = 4096;

/// Bytes each bounded object will need beyond its instance and box: its share of the
/// acceleration structure and of the tracer's reordered copy.
const BVH_BYTES_PER_OBJECT: u64 = budget::BYTES_PER_OBJECT - 96;

pub struct SceneBuilder {
    objects: Vec<Instance>,
    bounds: Vec<Box32>,
    unbounded: Vec<Instance>,
    store: ShapeStore,
    /// Primitives received so far, CSG leaves included.
    primitives: usize,
    /// The next medium id: one per top-level object, and one per other interior inside
    /// a CSG tree.
    next_medium: u32,
    /// Lights' `projected_through` objects, and which one is being flattened.
    projectors: Vec<Vec<Instance>>,
    projecting: Option<usize>,
    lights: Vec<Light>,
    light_groups: Vec<LightGroup>,
    materials: Materials,
    pending: Vec<ObjectNode>,
    memory: Memory,
    /// The acceleration structure's blocks, built as the bounds come in.
    blocks: BlockBuilder,
    /// Time spent flattening, for `--stats`.
    pub flatten_time: Duration,
}

/// Time spent building the acceleration structure's blocks while the scene was read,
/// for `--stats`.
#[derive(Clone, Copy, Debug, Default)]
pub struct BlockTime {
    /// On the reading thread, as part of flattening.
    pub inline: Duration,
    /// On a thread of their own, beside the reading.
    pub beside: Duration,
}

impl GraphSink for SceneBuilder {
    fn object(&mut self, node: ObjectNode) -> Result<(), Diagnostic> {
        self.pending.push(node);
        if self.pending.len() >= BATCH { self.flush() } else { Ok(()) }
    }

    fn memory(&self) -> Memory {
        self.memory.clone()
    }
}

impl SceneBuilder {
    /// A builder whose tables count against `memory`; `parallel`: it may build the
    /// acceleration structure's blocks on a thread of their own.
    pub fn new(memory: Memory, parallel: bool) -> SceneBuilder {
        SceneBuilder {
            objects: Vec::new(),
            bounds: Vec::new(),
            unbounded: Vec::new(),
            store: ShapeStore::default(),
            primitives: 0,
            next_medium: 0,
            projectors: Vec::new(),
            projecting: None,
            lights: Vec::new(),
            light_groups: Vec::new(),
            materials: Materials::default(),
            pending: Vec::new(),
            memory,
            blocks: BlockBuilder::new(parallel),
            flatten_time: Duration::ZERO,
        }
    }

    /// The flattened objects so far, bounded and unbounded, and the store they refer
    /// to; for a probe of one object.
    pub(super) fn into_objects(mut self) -> Result<(Vec<Instance>, Vec<Instance>, ShapeStore), Diagnostic> {
        self.flush()?;
        Ok((self.objects, self.unbounded, self.store))
    }

    fn flush(&mut self) -> Result<(), Diagnostic> {
        let start = Instant::now();
        let pending = std::mem::take(&mut self.pending);
        let mut result = Ok(());
        for node in &pending {
            result = flatten(node, self);
            if result.is_err() {
                break;
            }
        }
        self.pending = pending;
        self.pending.clear();
        self.flatten_time += start.elapsed();
        result
    }

    /// Flattens what is left and assembles the scene; also says how long the
    /// acceleration structure's blocks took.
    pub fn finish(
        mut self,
        camera: Option<&CameraSpec>,
        background: Colour,
        settings: GlobalSettings,
        atmosphere: &Atmosphere,
        image: (u32, u32),
        dialect: crate::eval::Dialect,
    ) -> Result<(Scene, BlockTime), Diagnostic> {
        self.flush()?;
        let (blocks, time, beside) = self.blocks.finish();
        let block_time = if beside {
            BlockTime { beside: time, ..BlockTime::default() }
        } else {
            BlockTime { inline: time, ..BlockTime::default() }
        };
        let spec = camera.unwrap_or(&CameraSpec::default()).clone();
        let mut camera: Camera = camera::resolve(&spec, image, dialect)?;
        if let Some(n) = &spec.normal {
            camera.normal = self
                .materials
                .normal(n, DAffine3::IDENTITY, false, &self.memory)
                .map_err(|e| over_budget(e, spec.span))?;
        }
        let mut sky = Vec::with_capacity(atmosphere.sky.len());
        for p in &atmosphere.sky {
            sky.push(
                self.materials
                    .pigment(p, DAffine3::IDENTITY, false, &self.memory)
                    .map_err(|e| over_budget(e, Span::default()))?,
            );
        }
        let Materials { list, finishes, mut patterns, mut normals, mut texture_maps, insides, backs, blends, .. } =
            self.materials;
        let specs = patterns
            .iter_mut()
            .map(|n| &mut n.spec)
            .chain(normals.iter_mut().map(|n| &mut n.spec))
            .chain(texture_maps.iter_mut().map(|n| &mut n.spec));
        for spec in specs {
            spec.take_scene_settings(settings.noise_generator, settings.number_of_waves);
        }
        let scene = Scene {
            camera,
            lights: self.lights,
            light_groups: self.light_groups,
            // POV-Ray premultiplies a background's transmit at parse time.
            background: background.rgb * (1.0 - background.transmit),
            settings,
            objects: self.objects,
            bounds: self.bounds,
            blocks,
            unbounded: self.unbounded,
            store: self.store,
            projectors: self.projectors,
            materials: list,
            finishes,
            patterns,
            normals,
            texture_maps,
            insides,
            backs,
            blends,
            fogs: atmosphere.fogs.clone(),
            rainbows: atmosphere.rainbows.clone(),
            sky,
        };
        Ok((scene, block_time))
    }
}

impl FlatSink for SceneBuilder {
    fn object(&mut self, o: &FlatObject<'_>) -> Result<(), Diagnostic> {
        self.add(o).map_err(|e| over_budget(e, o.span()))
    }

    fn light(&mut self, light: Light, span: Span) -> Result<(), Diagnostic> {
        budget::push(&mut self.lights, light, &self.memory).map_err(|e| over_budget(e, span))
    }

    fn begin_projector(&mut self) -> u32 {
        self.projectors.push(Vec::new());
        self.projecting = Some(self.projectors.len() - 1);
        (self.projectors.len() - 1) as u32
    }

    fn end_projector(&mut self) {
        self.projecting = None;
    }

    fn light_group(&mut self, parent: u32, global_lights: bool) -> u32 {
        self.light_groups.push(LightGroup { parent, global_lights });
        (self.light_groups.len() - 1) as u32
    }

    fn count(&self) -> usize {
        self.primitives
    }
}

/// The error for a scene whose tables outgrow the memory budget, at the object that
/// did not fit.
pub fn over_budget(e: OverBudget, span: Span) -> Diagnostic {
    Diagnostic::error("rayscene::memory", format!("the scene needs {}", e.describe()), span)
        .with_label("no memory left for this object")
        .with_help("raise the budget with `--max-memory`, or use fewer objects and patterns")
}

impl SceneBuilder {
    fn add(&mut self, o: &FlatObject<'_>) -> Result<(), OverBudget> {
        let medium = self.next_medium;
        self.next_medium += 1;
        let (instance, bounds) = match o {
            FlatObject::Leaf(leaf) => {
                self.primitives += 1;
                let material = self.materials.intern(leaf, &self.memory)?;
                let uv_mapped = self.materials.uses_uv(material);
                let geom = self.geom(leaf, uv_mapped)?;
                let bounds = world_bounds(&leaf.shape, &leaf.world_from_object);
                let instance = Instance {
                    geom,
                    material,
                    medium,
                    no_shadow: leaf.no_shadow,
                    no_image: leaf.no_image,
                    no_reflection: leaf.no_reflection,
                    uv_mapped,
                };
                (instance, bounds)
            }
            FlatObject::Csg { nodes, interior, .. } => {
                // A CSG is hidden from a kind of ray when all of it is.
                let leaves = || nodes.iter().filter_map(|n| if let FlatNode::Leaf(l) = n { Some(l) } else { None });
                let (no_image, no_reflection) = (leaves().all(|l| l.no_image), leaves().all(|l| l.no_reflection));
                let tree = self.csg(nodes, *interior, medium)?;
                let bounds = tree.bounds();
                budget::push(&mut self.store.csgs, tree, &self.memory)?;
                let geom = Geom::Csg((self.store.csgs.len() - 1) as u32);
                // The tree's leaves carry their own materials and shadow flags.
                let instance =
                    Instance { geom, material: 0, medium, no_shadow: false, no_image, no_reflection, uv_mapped: false };
                (instance, bounds)
            }
        };
        let memory = &self.memory;
        match (self.projecting, bounds) {
            (Some(p), _) => budget::push(&mut self.projectors[p], instance, memory)?,
            (None, Some(b)) => {
                if self.objects.len().is_multiple_of(BVH_CHUNK) {
                    memory.grow(Account::Tables, BVH_CHUNK as u64 * BVH_BYTES_PER_OBJECT)?;
                }
                budget::push(&mut self.objects, instance, memory)?;
                budget::push(&mut self.bounds, Box32::from_aabb(&b), memory)?;
                self.blocks.grow(&self.bounds);
            }
            (None, None) => budget::push(&mut self.unbounded, instance, memory)?,
        }
        Ok(())
    }

    /// A sphere that is only moved and uniformly scaled (or rotated) needs no matrix,
    /// unless a `uv_mapping`ed texture follows its rotation.
    fn geom(&mut self, leaf: &FlatLeaf<'_>, uv_mapped: bool) -> Result<Geom, OverBudget> {
        if *leaf.shape == Shape::Sphere
            && !uv_mapped
            && let Some(radius) = uniform_scale(&leaf.world_from_object)
        {
            return Ok(Geom::Sphere { centre: leaf.world_from_object.translation, radius });
        }
        budget::push(&mut self.store.xforms, Xform::new(&leaf.object_from_world), &self.memory)?;
        Ok(Geom::Shape { xform: (self.store.xforms.len() - 1) as u32, shape: leaf.shape.clone().into_owned() })
    }

    /// The tree for a flattened CSG object. Leaves with the root's interior share the
    /// root's medium; any other interior gets one of its own.
    fn csg(&mut self, nodes: &[FlatNode<'_>], root: Option<&Rc<Interior>>, medium: u32) -> Result<CsgTree, OverBudget> {
        let mut mediums: HashMap<*const Interior, u32> = HashMap::new();
        if let Some(i) = root {
            mediums.insert(Rc::as_ptr(i), medium);
        }
        self.memory.check((nodes.len() * std::mem::size_of::<CsgNode>()) as u64)?;
        let mut out: Vec<CsgNode> = Vec::with_capacity(nodes.len());
        for n in nodes {
            let node = match n {
                FlatNode::Leaf(l) => {
                    self.primitives += 1;
                    let leaf_medium = match l.interior {
                        Some(i) => *mediums.entry(Rc::as_ptr(i)).or_insert_with(|| {
                            self.next_medium += 1;
                            self.next_medium - 1
                        }),
                        None => medium,
                    };
                    let bounds = if l.inverted { None } else { world_bounds(&l.shape, &l.world_from_object) };
                    let material = self.materials.intern(l, &self.memory)?;
                    let leaf = Leaf {
                        shape: l.shape.clone().into_owned(),
                        xform: Xform::new(&l.object_from_world),
                        inverted: l.inverted,
                        material,
                        medium: leaf_medium,
                        no_shadow: l.no_shadow,
                        uv_mapped: self.materials.uses_uv(material),
                    };
                    CsgNode { kind: NodeKind::Leaf(leaf), bounds, clip: Vec::new() }
                }
                FlatNode::Op { op, children, clip } => op_node(*op, children, clip, &out),
            };
            out.push(node);
        }
        Ok(CsgTree::new(out))
    }
}

/// An operation node, with bounds from its children's.
fn op_node(op: SetOp, children: &[u32], clip: &[u32], done: &[CsgNode]) -> CsgNode {
    let mut child_bounds = children.iter().map(|&c| done[c as usize].bounds);
    let mut bounds = match op {
        SetOp::Union | SetOp::Merge => child_bounds.try_fold(Aabb::EMPTY, |acc, b| Some(acc.union(b?))),
        // An intersection lies within each of its bounded children.
        SetOp::Intersection => child_bounds.flatten().reduce(Aabb::intersect),
    };
    for b in clip.iter().filter_map(|&c| done[c as usize].bounds) {
        bounds = Some(bounds.map_or(b, |a| a.intersect(b)));
    }
    let kind = match op {
        SetOp::Union => NodeKind::Union(children.to_vec()),
        SetOp::Merge => NodeKind::Merge(children.to_vec()),
        SetOp::Intersection => NodeKind::Intersection(children.to_vec()),
    };
    CsgNode { kind, bounds, clip: clip.to_vec() }
}

/// The radius, when `m` maps the unit sphere to a sphere: its linear part is a rotation
/// (or reflection) times a uniform scale.
fn uniform_scale(m: &DAffine3) -> Option<f64> {
    let (x, y, z) = (m.matrix3.x_axis, m.matrix3.y_axis, m.matrix3.z_axis);
    let r2 = x.length_squared();
    let tol = 1e-12 * r2;
    let same = |a: f64| (a - r2).abs() <= tol;
    let orthogonal = |a: f64| a.abs() <= tol;
    (same(y.length_squared())
        && same(z.length_squared())
        && orthogonal(x.dot(y))
        && orthogonal(y.dot(z))
        && orthogonal(x.dot(z)))
    .then(|| r2.sqrt())
}

/// The world-space box of a shape; exact for spheres (an ellipsoid's extent along axis
/// i is the length of row i of the linear part).
pub fn world_bounds(shape: &Shape, world_from_object: &DAffine3) -> Option<Aabb> {
    let local = shape.local_bounds()?;
    if *shape == Shape::Sphere {
        let m = world_from_object.matrix3.transpose();
        let half = DVec3::new(m.x_axis.length(), m.y_axis.length(), m.z_axis.length());
        let c = world_from_object.translation;
        return Some(Aabb::new(c - half, c + half));
    }
    Some(local.transformed(world_from_object))
}

/// A material reused by several objects, with the values that key it kept alive.
struct SharedMaterial {
    _texture: Option<Rc<Texture>>,
    _interior: Option<Rc<Interior>>,
    id: u32,
}

/// Material tables, shared between objects where the scene shares them.
#[derive(Default)]
struct Materials {
    list: Vec<Material>,
    finishes: Vec<Finish>,
    patterns: Vec<PatternNode<FlatPigment>>,
    normals: Vec<FlatNormal>,
    texture_maps: Vec<PatternNode<u32>>,
    insides: Vec<Inside>,
    backs: Vec<(u32, u32)>,
    blends: Vec<Blend>,
    /// Equal finishes are stored once.
    finish_ids: HashMap<[u64; 29], u32>,
    /// The finish of the previous object, which the next one very often shares; the
    /// `Rc` keeps its address from being reused.
    last_finish: Option<(Rc<Finish>, u32)>,
    shared: HashMap<(*const Texture, *const Interior), SharedMaterial>,
    /// The materials with a `uv_mapping`ed pattern in them (in a layer, a texture under
    /// them or their interior texture): their objects' hits need surface coordinates.
    uv_materials: HashSet<u32>,
}

impl Materials {
    fn uses_uv(&self, material: u32) -> bool {
        self.uv_materials.contains(&material)
    }

    /// How many pigment, normal and texture-map nodes there are so far.
    fn node_counts(&self) -> [usize; 3] {
        [self.patterns.len(), self.normals.len(), self.texture_maps.len()]
    }

    /// Whether a node made since `before` ([`Materials::node_counts`]) is `uv_mapping`ed.
    fn made_uv_nodes_since(&self, [p, n, t]: [usize; 3]) -> bool {
        self.patterns[p..].iter().any(|x| x.uv_mapped)
            || self.normals[n..].iter().any(|x| x.uv_mapped)
            || self.texture_maps[t..].iter().any(|x| x.uv_mapped)
    }

    fn intern(&mut self, o: &FlatLeaf<'_>, memory: &Memory) -> Result<u32, OverBudget> {
        if !o.part_textures.is_empty() {
            return self.push(o, memory);
        }
        let uniform = o.texture.is_none_or(|t| t.is_uniform());
        // A texture used by one object only needs no lookup; this keeps a scene of a
        // million individually coloured spheres free of a million-entry map.
        let shareable = uniform
            && !o.double_illuminate
            && o.light_group == NONE
            && o.interior_texture.is_none()
            && (o.texture_inherited
                || o.texture.is_none_or(|t| Rc::strong_count(t) > 1)
                || o.interior.is_some_and(|i| Rc::strong_count(i) > 1));
        if !shareable {
            return self.push(o, memory);
        }
        let key = (o.texture.map_or(std::ptr::null(), Rc::as_ptr), o.interior.map_or(std::ptr::null(), Rc::as_ptr));
        if let Some(shared) = self.shared.get(&key) {
            return Ok(shared.id);
        }
        let id = self.push(o, memory)?;
        memory.grow(Account::Tables, 2 * std::mem::size_of::<((usize, usize), SharedMaterial)>() as u64)?;
        self.shared.insert(key, SharedMaterial { _texture: o.texture.cloned(), _interior: o.interior.cloned(), id });
        Ok(id)
    }

    fn push(&mut self, o: &FlatLeaf<'_>, memory: &Memory) -> Result<u32, OverBudget> {
        // A pattern that copies itself expands exponentially: refuse it before expanding.
        let nodes = o.texture.map_or(0, |t| t.nodes());
        memory.check(nodes.saturating_mul(std::mem::size_of::<PatternNode<FlatPigment>>() as u64))?;
        let ior = o.interior.map_or(1.0, |i| i.ior) as f32;
        let own = match o.texture {
            Some(t) => self.texture(t, o.texture_frame, ior, false, memory)?,
            None => {
                let finish = self.default_finish(memory)?;
                self.add(Material::plain(FlatPigment::Solid([0.0; 5]), finish, ior), memory)?
            }
        };
        let mut id = match &*o.shape {
            Shape::Blob(blob) if !o.part_textures.is_empty() => self.blend(o, blob, own, ior, memory)?,
            Shape::Mesh(_) if !o.part_textures.is_empty() => self.corner_blend(o, own, ior, memory)?,
            _ => own,
        };
        if o.double_illuminate || o.light_group != NONE {
            // A copy marked for this object: the tables it points into stay shared.
            let m = self.list[id as usize];
            let marked = Material { double_illuminate: o.double_illuminate, light_group: o.light_group, ..m };
            let copy = self.add(marked, memory)?;
            if self.uses_uv(id) {
                self.uv_materials.insert(copy);
            }
            id = copy;
        }
        if let Some((back, frame)) = o.interior_texture {
            let back = self.texture(back, frame, ior, false, memory)?;
            budget::push(&mut self.backs, (id, back), memory)?;
            // Hits carry surface coordinates if either side needs them.
            if self.uses_uv(back) {
                self.uv_materials.insert(id);
            }
        }
        if let Some(interior) = o.interior {
            let fade = interior.fade.filter(|f| f.distance > 0.0);
            if fade.is_some() || interior.caustics != 0.0 || interior.dispersion != 1.0 {
                let inside = Inside {
                    fade,
                    caustics: interior.caustics,
                    dispersion: interior.dispersion,
                    dispersion_samples: interior.dispersion_samples,
                };
                budget::push(&mut self.insides, inside, memory)?;
                self.list[id as usize].inside = (self.insides.len() - 1) as u32;
            }
        }
        Ok(id)
    }

    /// The material of a blob whose components carry textures: theirs, and `own` (the
    /// blob's) for those without, blended at each point by the components' fields.
    fn blend(
        &mut self,
        o: &FlatLeaf<'_>,
        blob: &Arc<Blob>,
        own: u32,
        ior: f32,
        memory: &Memory,
    ) -> Result<u32, OverBudget> {
        let mut entries = Vec::with_capacity(o.part_textures.len());
        for part in o.part_textures {
            entries.push(match part {
                Some(t) => self.texture(t, o.world_from_local, ior, false, memory)?,
                None => own,
            });
        }
        let weights = BlendWeights::Blob { blob: blob.clone(), blob_from_world: o.object_from_world };
        let uv_mapped = entries.iter().any(|&e| self.uses_uv(e));
        self.add_blend(Blend { weights, entries }, uv_mapped, ior, memory)
    }

    /// The material of a mesh2 part whose faces blend three textures, one per corner:
    /// its hits carry the corners' weights as surface coordinates.
    fn corner_blend(&mut self, o: &FlatLeaf<'_>, own: u32, ior: f32, memory: &Memory) -> Result<u32, OverBudget> {
        let mut entries = Vec::with_capacity(3);
        for part in o.part_textures {
            entries.push(match part {
                Some(t) => self.texture(t, o.world_from_local, ior, false, memory)?,
                None => own,
            });
        }
        self.add_blend(Blend { weights: BlendWeights::Corners, entries }, true, ior, memory)
    }

    fn add_blend(&mut self, blend: Blend, uv_mapped: bool, ior: f32, memory: &Memory) -> Result<u32, OverBudget> {
        budget::push(&mut self.blends, blend, memory)?;
        let finish = self.default_finish(memory)?;
        let texture_map = BLEND | (self.blends.len() - 1) as u32;
        let plain = Material::plain(FlatPigment::Solid([0.0; 5]), finish, ior);
        let id = self.add(Material { texture_map, ..plain }, memory)?;
        if uv_mapped {
            self.uv_materials.insert(id);
        }
        Ok(id)
    }

    fn add(&mut self, m: Material, memory: &Memory) -> Result<u32, OverBudget> {
        budget::push(&mut self.list, m, memory)?;
        Ok((self.list.len() - 1) as u32)
    }

    /// The material of `t` with its layers under it, `world_from_frame` being where the
    /// texture's enclosing space sits in the world; `uv` when an enclosing texture is
    /// `uv_mapping`ed.
    fn texture(
        &mut self,
        t: &Texture,
        world_from_frame: DAffine3,
        ior: f32,
        uv: bool,
        memory: &Memory,
    ) -> Result<u32, OverBudget> {
        // Every node made from here on belongs to this texture (its layers' included).
        let nodes_before = self.node_counts();
        let under = match &t.under {
            Some(u) => self.texture(u, world_from_frame, ior, uv, memory)?,
            None => NONE,
        };
        let world_from_frame = uv_frame(world_from_frame, uv, t.uv_mapped);
        let uv = uv || t.uv_mapped;
        let material = match &t.mapped {
            Some((mapped, transform)) => {
                let world_from_pattern = world_from_frame * transform.matrix();
                let entries =
                    flat_entries(&mapped.entries, |tex| self.texture(tex, world_from_pattern, ior, uv, memory))?;
                let node = PatternNode { spec: world_spec(&mapped.spec, world_from_pattern), entries, uv_mapped: uv };
                budget::push(&mut self.texture_maps, node, memory)?;
                let finish = self.default_finish(memory)?;
                let texture_map = (self.texture_maps.len() - 1) as u32;
                Material { under, texture_map, ..Material::plain(FlatPigment::Solid([0.0; 5]), finish, ior) }
            }
            None => {
                let pigment = self.pigment(&t.pigment, world_from_frame, uv, memory)?;
                let finish = self.finish(&t.finish, memory)?;
                let normal = match &t.normal {
                    Some(n) if !n.tilts_nothing() => self.normal(n, world_from_frame, uv, memory)?,
                    _ => NONE,
                };
                Material { normal, under, ..Material::plain(pigment, finish, ior) }
            }
        };
        let id = self.add(material, memory)?;
        if self.made_uv_nodes_since(nodes_before) {
            self.uv_materials.insert(id);
        }
        Ok(id)
    }

    fn normal(&mut self, n: &Normal, world_from_frame: DAffine3, uv: bool, memory: &Memory) -> Result<u32, OverBudget> {
        let world_from_pattern = uv_frame(world_from_frame, uv, n.uv_mapped) * n.transform.matrix();
        let uv = uv || n.uv_mapped;
        let (spec, entries) = match &n.entries {
            Some(m) => {
                let entries = flat_entries(&m.entries, |sub| self.normal(sub, world_from_pattern, uv, memory))?;
                (&m.spec, Some(entries))
            }
            None => (&n.spec, None),
        };
        let flat = FlatNormal {
            spec: world_spec(spec, world_from_pattern),
            amount: n.amount,
            accuracy: n.accuracy,
            slope_map: n.slope_map.as_ref().map(|m| m.to_vec()),
            entries,
            uv_mapped: uv,
        };
        budget::push(&mut self.normals, flat, memory)?;
        Ok((self.normals.len() - 1) as u32)
    }

    fn finish(&mut self, f: &Rc<Finish>, memory: &Memory) -> Result<u32, OverBudget> {
        if let Some((_, id)) = self.last_finish.as_ref().filter(|(last, _)| Rc::ptr_eq(last, f)) {
            return Ok(*id);
        }
        let id = self.finish_by_value(f, memory)?;
        self.last_finish = Some((f.clone(), id));
        Ok(id)
    }

    fn finish_by_value(&mut self, f: &Finish, memory: &Memory) -> Result<u32, OverBudget> {
        let key = f.key();
        if let Some(&id) = self.finish_ids.get(&key) {
            return Ok(id);
        }
        let id = self.finishes.len() as u32;
        budget::push(&mut self.finishes, *f, memory)?;
        // The map's entry: the key and the id, and about as much again for the table.
        memory.grow(Account::Tables, 2 * std::mem::size_of::<([u64; 29], u32)>() as u64)?;
        self.finish_ids.insert(key, id);
        Ok(id)
    }

    fn default_finish(&mut self, memory: &Memory) -> Result<u32, OverBudget> {
        self.finish_by_value(&Finish::default(), memory)
    }

    /// `world_from_frame` is where the pigment's enclosing space sits in the world; `uv`
    /// when an enclosing texture is `uv_mapping`ed.
    fn pigment(
        &mut self,
        p: &Pigment,
        world_from_frame: DAffine3,
        uv: bool,
        memory: &Memory,
    ) -> Result<FlatPigment, OverBudget> {
        flatten_pigment(p, world_from_frame, uv, &mut self.patterns, memory)
    }
}

/// The frame a pattern's own transforms start from. Surface coordinates do not move
/// with the object, as POV-Ray has it (measured: an object's `scale` or `translate`
/// leaves its `uv_mapping`ed pattern where it was on the surface), so where `uv_mapping`
/// begins only the transforms written inside it count.
pub(crate) fn uv_frame(world_from_frame: DAffine3, enclosed_in_uv: bool, uv_mapped: bool) -> DAffine3 {
    if uv_mapped && !enclosed_in_uv { DAffine3::IDENTITY } else { world_from_frame }
}

/// Flattens `p`, whose enclosing space sits at `world_from_frame`, appending its
/// pattern nodes to `patterns`; `uv` when something enclosing it is `uv_mapping`ed.
fn flatten_pigment(
    p: &Pigment,
    world_from_frame: DAffine3,
    uv: bool,
    patterns: &mut Vec<PatternNode<FlatPigment>>,
    memory: &Memory,
) -> Result<FlatPigment, OverBudget> {
    let world_from_pattern = uv_frame(world_from_frame, uv, p.uv_mapped) * p.transform.matrix();
    let uv = uv || p.uv_mapped;
    Ok(match &p.pattern {
        Pattern::Solid(c) => FlatPigment::Solid(c.to_array().map(|v| v as f32)),
        Pattern::Mapped(m) => {
            let entries = flat_entries(&m.entries, |e| flatten_pigment(e, world_from_pattern, uv, patterns, memory))?;
            let node = PatternNode { spec: world_spec(&m.spec, world_from_pattern), entries, uv_mapped: uv };
            budget::push(patterns, node, memory)?;
            FlatPigment::Pattern((patterns.len() - 1) as u32)
        }
    })
}

/// The pattern of a `pattern { ... }` block (read as a pigment), placed in the space it
/// was declared in, for a pattern function; whether it picks from a list (`checker`,
/// `hexagon`, `brick`), whose value is then the index it picks. `None` for a pigment
/// with no pattern.
pub fn standalone_pattern(p: &Pigment) -> Option<(PatternSpec, bool)> {
    match &p.pattern {
        Pattern::Solid(_) => None,
        Pattern::Mapped(m) => {
            let list = matches!(m.entries, Entries::List(_));
            Some((world_spec(&m.spec, p.transform.matrix()), list))
        }
    }
}

/// A pigment flattened on its own, for a pigment function: evaluated at points of the
/// space it was declared in.
pub struct StandalonePigment {
    root: FlatPigment,
    patterns: Vec<PatternNode<FlatPigment>>,
}

impl StandalonePigment {
    pub fn new(p: &Pigment, memory: &Memory) -> Result<StandalonePigment, OverBudget> {
        let mut patterns = Vec::new();
        let root = flatten_pigment(p, DAffine3::IDENTITY, false, &mut patterns, memory)?;
        Ok(StandalonePigment { root, patterns })
    }

    /// The colour at `at`: red, green, blue, filter, transmit.
    pub fn at(&self, at: DVec3) -> [f64; 5] {
        let s = super::pigment::sample(self.root, at, &self.patterns);
        [s.rgb.x, s.rgb.y, s.rgb.z, s.filter, s.transmit]
    }
}

/// The entries of a pattern, each flattened by `flatten`.
fn flat_entries<T, U, E>(
    entries: &Entries<T>,
    mut flatten: impl FnMut(&T) -> Result<U, E>,
) -> Result<FlatEntries<U>, E> {
    Ok(match entries {
        Entries::Map(m) => FlatEntries::Map(m.iter().map(|(v, e)| Ok((*v, flatten(e)?))).collect::<Result<_, E>>()?),
        Entries::List(l) => FlatEntries::List(l.iter().map(flatten).collect::<Result<_, E>>()?),
        Entries::Average(m) => {
            let total: f64 = m.iter().map(|(w, _)| w).sum();
            FlatEntries::Average(m.iter().map(|(w, e)| Ok((w / total, flatten(e)?))).collect::<Result<_, E>>()?)
        }
    })
}

/// `spec` evaluated at world points: the map from the world into pattern space comes
/// first, so it is the innermost (last) entry of the warp list.
fn world_spec(spec: &PatternSpec, world_from_pattern: DAffine3) -> PatternSpec {
    let mut spec = spec.clone();
    if world_from_pattern != DAffine3::IDENTITY {
        spec.warps.push(Warp::Transform(world_from_pattern.inverse()));
    }
    spec
}
