//! Flattening: nested objects to world-space primitives and CSG trees.
//!
//! Frame naming: `world_from_local` is an object's own transforms composed with its
//! parents' (`world_from_parent * parent_from_local`, glam composes right to left), and
//! `world_from_object = world_from_local * local_from_canonical` places the canonical
//! shape. Each primitive gets that matrix, its inverse `object_from_world` and the
//! normal matrix, computed once here.
//!
//! A plain union dissolves into independent objects. A CSG object (and a union that is
//! inverted or clipped) stays together as one tree, whose leaves have their own
//! matrices; `inverse` is pushed down to the leaves by De Morgan's laws.
//!
//! Textures follow POV-Ray: a child with no texture of its own takes its parent's, in
//! the parent's frame, so a checker on a union stays continuous across the children.

use std::borrow::Cow;
use std::rc::Rc;
use std::sync::Arc;

use glam::{DAffine3, DMat3, DVec3};

use super::flat::{AreaLight, Light, NONE};
use super::graph::{
    AttachedTexture, CsgOp, Interior, LightKind, LightSpec, Nested, ObjectKind, ObjectNode, Primitive, Texture,
};
use crate::diag::{Diagnostic, Span};
use crate::geometry::Shape;

/// One flattened primitive: a plain object, or a leaf of a CSG tree.
pub struct FlatLeaf<'a> {
    /// The shape as written, or as placed where its placement changes it.
    pub shape: Cow<'a, Shape>,
    pub world_from_object: DAffine3,
    pub object_from_world: DAffine3,
    /// Inverse transpose of the linear part of `world_from_object`.
    pub normal_to_world: DMat3,
    /// `None`: the object has no texture anywhere up its parents, so it gets the default.
    pub texture: Option<&'a Rc<Texture>>,
    /// `world_from_texture`: where the texture's own space sits in the world.
    pub texture_frame: DAffine3,
    /// The texture came from a parent, so other objects are likely to use it too.
    pub texture_inherited: bool,
    /// `interior_texture`, with its `world_from_texture`: the back of the surface.
    pub interior_texture: Option<(&'a Rc<Texture>, DAffine3)>,
    /// A blob's component textures (see [`super::graph::ObjectExtra::part_textures`]),
    /// whose frame is `world_from_local`; empty for every other object.
    pub part_textures: &'a [Option<Rc<Texture>>],
    pub world_from_local: DAffine3,
    pub interior: Option<&'a Rc<Interior>>,
    pub no_shadow: bool,
    pub no_image: bool,
    pub no_reflection: bool,
    /// See [`super::graph::ObjectNode::double_illuminate`]; children of a group or CSG
    /// with it have it.
    pub double_illuminate: bool,
    /// The innermost `light_group` the object is in (see [`FlatSink::light_group`]), or
    /// [`NONE`]: the scene's lights outside every group light it.
    pub light_group: u32,
    /// Inside a CSG tree: inside and outside swap.
    pub inverted: bool,
    pub span: Span,
}

/// A node of a flattened CSG tree; children are indices of earlier nodes. Short-lived
/// (one tree at a time), so the size difference of the variants does not matter.
#[allow(clippy::large_enum_variant)]
pub enum FlatNode<'a> {
    Leaf(FlatLeaf<'a>),
    Op { op: SetOp, children: Vec<u32>, clip: Vec<u32> },
}

/// The set operations a tree node performs, after `difference` and `inverse` are
/// resolved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetOp {
    Union,
    Merge,
    Intersection,
}

/// What flattening hands to a [`FlatSink`]: a plain primitive, or a CSG tree (root
/// last) with the interior of its root. Only ever borrowed, one at a time.
#[allow(clippy::large_enum_variant)]
pub enum FlatObject<'a> {
    Leaf(FlatLeaf<'a>),
    Csg { nodes: Vec<FlatNode<'a>>, interior: Option<&'a Rc<Interior>>, span: Span },
}

impl FlatObject<'_> {
    /// Where the object was written.
    pub fn span(&self) -> Span {
        match self {
            FlatObject::Leaf(l) => l.span,
            FlatObject::Csg { span, .. } => *span,
        }
    }

    /// Pattern nodes the object's pigments flatten into, all leaves together
    /// (saturating): a pigment that copies itself grows exponentially when expanded.
    pub fn pattern_nodes(&self) -> u64 {
        let leaf = |l: &FlatLeaf<'_>| l.texture.map_or(0, |t| t.nodes());
        match self {
            FlatObject::Leaf(l) => leaf(l),
            FlatObject::Csg { nodes, .. } => nodes
                .iter()
                .filter_map(|n| if let FlatNode::Leaf(l) = n { Some(leaf(l)) } else { None })
                .fold(0, u64::saturating_add),
        }
    }
}

/// Receives flattened objects and lights: the compact render scene, or the text dump.
pub trait FlatSink {
    fn object(&mut self, object: &FlatObject<'_>) -> Result<(), Diagnostic>;
    /// A light; `span` is where it was written, for a light that does not fit.
    fn light(&mut self, light: Light, span: Span) -> Result<(), Diagnostic>;
    /// The objects flattened until [`FlatSink::end_projector`] shape a light's
    /// `projected_through` instead of being drawn; returns the projector's index.
    fn begin_projector(&mut self) -> u32;
    fn end_projector(&mut self);
    /// A `light_group` inside the group `parent` (or [`NONE`]); returns its number, which
    /// its objects and lights then carry. Its objects see the lights of its own group
    /// and of the groups around it, and, with `global_lights`, the lights outside every
    /// group.
    fn light_group(&mut self, parent: u32, global_lights: bool) -> u32;
    /// How many primitives have been received so far.
    fn count(&self) -> usize;
}

/// A scene may hold at most this many primitives. Declared objects are shared, so a few
/// lines can describe an exponential number of them (a union of two copies of itself,
/// forty times); the limit turns that into an error instead of an allocation failure.
pub const MAX_OBJECTS: usize = 20_000_000;

/// What a node inherits from its parents.
#[derive(Clone, Copy)]
struct Inherited<'a> {
    world_from_parent: DAffine3,
    /// The nearest texture up the tree, and `world_from_texture` for it.
    texture: Option<(&'a Rc<Texture>, DAffine3)>,
    /// Whether `texture` belongs to an ancestor rather than the node itself.
    texture_inherited: bool,
    /// The nearest `interior_texture` up the tree, and `world_from_texture` for it.
    interior_texture: Option<(&'a Rc<Texture>, DAffine3)>,
    interior: Option<&'a Rc<Interior>>,
    no_shadow: bool,
    no_image: bool,
    no_reflection: bool,
    double_illuminate: bool,
    /// The innermost light group, or [`NONE`].
    light_group: u32,
}

/// Flattens one top-level object into `sink`.
pub fn flatten(node: &ObjectNode, sink: &mut impl FlatSink) -> Result<(), Diagnostic> {
    flatten_node(node, root_with(DAffine3::IDENTITY), sink)
}

impl<'a> Inherited<'a> {
    /// What `node` passes on to its children (and uses itself).
    fn below(self, node: &'a ObjectNode) -> Inherited<'a> {
        let world_from_local = self.world_from_parent * node.transform;
        Inherited {
            world_from_parent: world_from_local,
            texture: match &node.texture {
                Some(t) => Some((&t.texture, texture_frame(world_from_local, t))),
                None => self.texture,
            },
            texture_inherited: node.texture.is_none() && self.texture.is_some(),
            interior_texture: match node.interior_texture() {
                Some(t) => Some((&t.texture, texture_frame(world_from_local, t))),
                None => self.interior_texture,
            },
            interior: node.interior.as_ref().or(self.interior),
            no_shadow: self.no_shadow || node.no_shadow,
            no_image: self.no_image || node.no_image,
            no_reflection: self.no_reflection || node.no_reflection,
            double_illuminate: self.double_illuminate || node.double_illuminate,
            light_group: self.light_group,
        }
    }

    /// [`Inherited::below`], opening the node's light group if it is one.
    fn below_with_group(self, node: &'a ObjectNode, sink: &mut impl FlatSink) -> Inherited<'a> {
        let here = self.below(node);
        match node.light_group() {
            Some(global_lights) => Inherited { light_group: sink.light_group(self.light_group, global_lights), ..here },
            None => here,
        }
    }

    /// What a group passes to its children: its own texture reaches them as an
    /// inherited one.
    fn for_children(self) -> Inherited<'a> {
        Inherited { texture_inherited: self.texture.is_some(), ..self }
    }
}

fn flatten_node<'a>(node: &'a ObjectNode, parent: Inherited<'a>, sink: &mut impl FlatSink) -> Result<(), Diagnostic> {
    let here = parent.below_with_group(node, sink);
    let grouped = node.inverse || !node.clipped_by().is_empty();
    match &node.kind {
        ObjectKind::Primitive(p) if !grouped => {
            check_count(sink, node.span)?;
            sink.object(&FlatObject::Leaf(leaf(node, p, here, false)?))
        }
        ObjectKind::Union(children) if !grouped => {
            for child in children.iter() {
                flatten_node(child, here.for_children(), sink)?;
            }
            Ok(())
        }
        ObjectKind::Light(spec) => light(spec, &here, node.span, sink),
        _ => {
            let mut tree = Tree { nodes: Vec::new() };
            tree.node_below(node, here, false, sink)?;
            sink.object(&FlatObject::Csg { nodes: tree.nodes, interior: here.interior, span: node.span })
        }
    }
}

fn check_count(sink: &impl FlatSink, span: Span) -> Result<(), Diagnostic> {
    if sink.count() >= MAX_OBJECTS {
        return Err(Diagnostic::error(
            "rayscene::too_many_objects",
            format!("the scene has more than {MAX_OBJECTS} objects"),
            span,
        )
        .with_label("this object is one too many")
        .with_help("a union that contains copies of a union multiplies the objects at every level"));
    }
    Ok(())
}

fn leaf<'a>(
    node: &'a ObjectNode,
    p: &'a Primitive,
    here: Inherited<'a>,
    inverted: bool,
) -> Result<FlatLeaf<'a>, Diagnostic> {
    let span = node.span;
    let world_from_object = here.world_from_parent * p.base;
    let (object_from_world, normal_to_world) = invert(&world_from_object, span)?;
    Ok(FlatLeaf {
        shape: placed(&p.shape, &world_from_object),
        part_textures: node.extra.as_ref().map_or(&[], |e| &e.part_textures),
        world_from_local: here.world_from_parent,
        world_from_object,
        object_from_world,
        normal_to_world,
        texture: here.texture.map(|(t, _)| t),
        texture_frame: here.texture.map_or(DAffine3::IDENTITY, |(_, f)| f),
        texture_inherited: here.texture_inherited,
        interior_texture: here.interior_texture,
        interior: here.interior,
        no_shadow: here.no_shadow,
        no_image: here.no_image,
        no_reflection: here.no_reflection,
        double_illuminate: here.double_illuminate,
        light_group: here.light_group,
        inverted,
        span,
    })
}

/// The shape to trace: a bicubic patch with a flatness is cut by how flat it is in the
/// world, every other shape is the same wherever it is.
fn placed<'a>(shape: &'a Shape, world_from_object: &DAffine3) -> Cow<'a, Shape> {
    match shape {
        Shape::BicubicPatch(p) if p.depends_on_placement() => {
            Cow::Owned(Shape::BicubicPatch(Arc::new(p.placed(world_from_object.matrix3))))
        }
        _ => Cow::Borrowed(shape),
    }
}

/// A CSG tree being flattened.
struct Tree<'a> {
    nodes: Vec<FlatNode<'a>>,
}

impl<'a> Tree<'a> {
    /// Adds `node` (and its subtree) with `invert` applied, and returns its index.
    fn node(
        &mut self,
        node: &'a ObjectNode,
        parent: Inherited<'a>,
        invert: bool,
        sink: &mut impl FlatSink,
    ) -> Result<u32, Diagnostic> {
        let here = parent.below_with_group(node, sink);
        self.node_below(node, here, invert, sink)
    }

    /// [`Tree::node`] with what `node` passes on already worked out.
    fn node_below(
        &mut self,
        node: &'a ObjectNode,
        here: Inherited<'a>,
        invert: bool,
        sink: &mut impl FlatSink,
    ) -> Result<u32, Diagnostic> {
        let invert = invert != node.inverse;
        let id = match &node.kind {
            ObjectKind::Primitive(p) => {
                check_count(sink, node.span)?;
                // A shape without an inside (a triangle) is never inside, inverted or not.
                let inverted = invert && p.shape.is_solid();
                self.push(FlatNode::Leaf(leaf(node, p, here, inverted)?))
            }
            ObjectKind::Union(children) => self.op(CsgOp::Union, children, here, invert, sink)?,
            ObjectKind::Csg(op, children) => self.op(*op, children, here, invert, sink)?,
            ObjectKind::Light(spec) => {
                light(spec, &here, node.span, sink)?;
                // A light adds no surface and no volume: an empty union, or inverted the
                // whole of space (an empty intersection), so that cutting away a union of
                // an object and a light cuts away the object alone.
                let op = if invert { SetOp::Intersection } else { SetOp::Union };
                self.push(FlatNode::Op { op, children: Vec::new(), clip: Vec::new() })
            }
        };
        let clips = node.clipped_by();
        if !clips.is_empty() {
            let mut clip = Vec::with_capacity(clips.len());
            for c in clips {
                // The clipping objects live in the object's frame and are never inverted
                // along with it; they take its texture like children do, which no one sees.
                clip.push(self.node(c, here.for_children(), false, sink)?);
            }
            // A wrapper after the clipping subtrees, so that every node refers to
            // earlier ones only.
            return Ok(self.push(FlatNode::Op { op: SetOp::Union, children: vec![id], clip }));
        }
        Ok(id)
    }

    fn op(
        &mut self,
        op: CsgOp,
        children: &'a [ObjectNode],
        here: Inherited<'a>,
        invert: bool,
        sink: &mut impl FlatSink,
    ) -> Result<u32, Diagnostic> {
        let mut ids = Vec::with_capacity(children.len());
        for (i, child) in children.iter().enumerate() {
            // Every child after the first of a difference is inverted.
            let negated = op == CsgOp::Difference && i > 0;
            ids.push(self.node(child, here.for_children(), invert != negated, sink)?);
        }
        let set = match (op, invert) {
            (CsgOp::Union, false) => SetOp::Union,
            (CsgOp::Merge, false) => SetOp::Merge,
            (CsgOp::Intersection | CsgOp::Difference, false) => SetOp::Intersection,
            // De Morgan: the inverse of a union is the intersection of the inverses.
            (CsgOp::Union | CsgOp::Merge, true) => SetOp::Intersection,
            (CsgOp::Intersection | CsgOp::Difference, true) => SetOp::Merge,
        };
        Ok(self.push(FlatNode::Op { op: set, children: ids, clip: Vec::new() }))
    }

    fn push(&mut self, n: FlatNode<'a>) -> u32 {
        self.nodes.push(n);
        (self.nodes.len() - 1) as u32
    }
}

fn texture_frame(world_from_local: DAffine3, t: &AttachedTexture) -> DAffine3 {
    if t.local_from_texture.is_identity() { world_from_local } else { world_from_local * t.local_from_texture.matrix() }
}

/// A light source, with its `looks_like` object drawn at it and its
/// `projected_through` object.
fn light(spec: &LightSpec, here: &Inherited<'_>, span: Span, sink: &mut impl FlatSink) -> Result<(), Diagnostic> {
    let world_from_local = &here.world_from_parent;
    let mut light = place_light(spec, world_from_local);
    light.group = here.light_group;
    if let Some(p) = &spec.projected_through {
        let id = sink.begin_projector();
        let result = flatten_node(p, root_with(*world_from_local), sink);
        sink.end_projector();
        result?;
        light.projected_through = Some(id);
    }
    if let Some(o) = &spec.looks_like {
        // The object stands at the light, moves with it, and casts no shadow.
        let at = *world_from_local * DAffine3::from_translation(spec.location);
        flatten_node(o, Inherited { no_shadow: true, light_group: here.light_group, ..root_with(at) }, sink)?;
    }
    sink.light(light, span)
}

fn root_with(world_from_parent: DAffine3) -> Inherited<'static> {
    Inherited {
        world_from_parent,
        texture: None,
        texture_inherited: false,
        interior_texture: None,
        interior: None,
        no_shadow: false,
        no_image: false,
        no_reflection: false,
        double_illuminate: false,
        light_group: NONE,
    }
}

pub fn place_light(spec: &LightSpec, world_from_local: &DAffine3) -> Light {
    let location = world_from_local.transform_point3(spec.location);
    let point_at = world_from_local.transform_point3(spec.point_at);
    let axis = (point_at - location).try_normalize().unwrap_or(DVec3::NEG_Y);
    let (radius, falloff, tightness) = match spec.kind {
        // Spotlights keep cosines; the defaults are radius 30, falloff 45, tightness 0.
        LightKind::Spot => (
            spec.radius.unwrap_or(30.0).to_radians().cos(),
            spec.falloff.unwrap_or(45.0).to_radians().cos(),
            spec.tightness.unwrap_or(0.0),
        ),
        LightKind::Cylinder => {
            (spec.radius.unwrap_or(0.75), spec.falloff.unwrap_or(1.0), spec.tightness.unwrap_or(0.0))
        }
        LightKind::Point => (1.0, 1.0, 0.0),
    };
    let area = spec.area.map(|a| AreaLight {
        axis1: world_from_local.transform_vector3(a.axis1),
        axis2: world_from_local.transform_vector3(a.axis2),
        size1: a.size1,
        size2: a.size2,
        adaptive: a.adaptive,
        jitter: a.jitter,
        circular: a.circular,
        orient: a.orient,
        illumination: a.illumination,
    });
    Light {
        location,
        colour: spec.colour,
        shadowless: spec.shadowless,
        fade_distance: spec.fade_distance,
        fade_power: spec.fade_power,
        kind: spec.kind,
        axis,
        // A cylinder light is parallel too.
        parallel: spec.parallel || spec.kind == LightKind::Cylinder,
        radius,
        falloff,
        tightness,
        area,
        projected_through: None,
        group: NONE,
    }
}

/// The inverse and the normal matrix. Every transform was checked for invertibility
/// where it was written; this catches products that underflow to singular, overflow
/// to infinite, or leave the range the tracer's single-precision bounding boxes hold.
fn invert(m: &DAffine3, span: Span) -> Result<(DAffine3, DMat3), Diagnostic> {
    let det = m.matrix3.determinant();
    let too_large = !m.is_finite() || !det.is_finite() || det.abs() > 1e300;
    if too_large {
        return Err(Diagnostic::error("rayscene::singular", "this object is too large to place", span)
            .with_label("the combined matrix overflows")
            .with_help("sizes and scales multiply; keep the object's combined size well below 1e30"));
    }
    if det.abs() < 1e-300 {
        return Err(Diagnostic::error("rayscene::singular", "this object's transforms collapse it to nothing", span)
            .with_label("the combined matrix cannot be inverted")
            .with_help("look for a scale that is zero or extremely small along some axis"));
    }
    let inv = m.inverse();
    if !within_tracer_range(m) || !within_tracer_range(&inv) {
        let d = Diagnostic::error("rayscene::singular", "this object is too large or too small to render", span)
            .with_label("its matrix is out of the tracer's range")
            .with_help("the tracer handles sizes of about 1e-30 to 1e30; scale the scene to sizes nearer 1");
        return Err(d);
    }
    Ok((inv, inv.matrix3.transpose()))
}

/// Whether every entry of `m` is finite and at most 1e30 in size, so that the object's
/// bounds fit the tracer's single-precision boxes with room to spare.
fn within_tracer_range(m: &DAffine3) -> bool {
    // NaN and infinities fail the comparison too. No early exit, so that the twelve
    // tests run side by side: this is on the path of every object.
    m.to_cols_array().iter().fold(true, |ok, v| ok & (v.abs() <= 1e30))
}
