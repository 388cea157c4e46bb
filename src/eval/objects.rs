//! Object blocks: their positional parameters, their modifiers, unions, and
//! `object { Name ... }`.
//!
//! An object's body is read in order. The values that open it are its parameters
//! (`sphere { <0, 1, 0>, 1 ... }`); the first item that is not a value builds the
//! object, and everything after it modifies it.

use std::rc::Rc;

use glam::{DAffine3, DVec3};

use super::context::misplaced;
use super::params::Args;
use super::texture_frame::{attachment, rebase, rebase_texture};
use super::value::Value;
use super::{EvalResult, Evaluator, Sink, Stop, error};
use crate::diag::{Diagnostic, Span};
use crate::scene::graph::{
    AttachedTexture, CsgOp, MAX_UNION_DEPTH, ObjectKind, ObjectNode, Pigment, Texture, Transform,
};
use crate::scene::shapes::{self, ShapeError};
use crate::syntax::ast::{Block, Item, ItemKind};
use crate::syntax::keywords::Kw;

impl Evaluator<'_> {
    pub(crate) fn source_text(&self, span: Span) -> String {
        self.sources.text(span).to_string()
    }

    /// A block used as a value: `#declare X = sphere { ... };`, a macro argument, ...
    pub(crate) fn block_value(&mut self, b: &Block) -> EvalResult<Value> {
        Ok(match b.kw {
            k if k.is_object() => Value::Object(Rc::new(self.object(b)?)),
            Kw::Pigment => Value::Pigment(Rc::new(self.pigment(b, Default::default())?)),
            Kw::Normal => Value::Normal(self.normal(b, None)?),
            Kw::Material => Value::Material(Rc::new(self.material(b)?)),
            Kw::ColorMap | Kw::ColourMap | Kw::PigmentMap | Kw::NormalMap | Kw::TextureMap | Kw::SlopeMap => {
                self.map_value(b)?
            }
            Kw::Finish => {
                let base = self.default_texture.finish.clone();
                Value::Finish(self.finish(b, &base)?)
            }
            Kw::Texture => Value::Texture(Rc::new(self.texture(b)?)),
            Kw::Interior => Value::Interior(Rc::new(self.interior(b, Default::default())?)),
            Kw::Transform => Value::Transform(Rc::new(self.transform_block(b)?)),
            Kw::Camera => Value::Camera(Rc::new(self.camera(b)?)),
            Kw::SkySphere => Value::SkySphere(Rc::new(self.sky_pigments(b)?)),
            Kw::Rainbow => Value::Rainbow(Rc::new(self.rainbow_spec(b)?)),
            Kw::Spline => self.spline(b)?,
            other => {
                if other.info().unsupported {
                    return Err(crate::syntax::unsupported(other.text(), b.keyword).into());
                }
                return error(
                    format!("`{}` cannot be used as a value", other.text()),
                    b.keyword,
                    "only objects, pigments, finishes, textures, interiors, transforms and cameras can",
                );
            }
        })
    }

    /// Any object block: a primitive, a union, `object { Name ... }` or a light.
    pub(crate) fn object(&mut self, b: &Block) -> EvalResult<ObjectNode> {
        if b.kw.info().unsupported {
            return Err(crate::syntax::unsupported(b.kw.text(), b.keyword).into());
        }
        if b.kw == Kw::Object {
            return self.object_reference(b);
        }
        if matches!(b.kw, Kw::Mesh | Kw::Mesh2 | Kw::HeightField) {
            return self.mesh_object(b);
        }
        if matches!(b.kw, Kw::Blob | Kw::Isosurface | Kw::Parametric) {
            return self.implicit_object(b);
        }
        if b.kw == Kw::BicubicPatch {
            return self.bicubic_object(b);
        }
        if b.kw == Kw::JuliaFractal {
            return self.julia_object(b);
        }
        let mut body = ObjectBody::new(b);
        if let Some(kind) = group_kind(b.kw) {
            body.node = Some(ObjectNode::new(kind, b.span));
        }
        self.run(&b.items, &mut body)?;
        body.finish(self)
    }

    /// Just inside the block's `{`: where its first parameter goes. Comments between
    /// the keyword and the brace are skipped.
    fn body_start(&self, b: &BlockHead) -> Span {
        let text = self.sources.text(Span { start: b.keyword.end, ..b.span });
        let mut rest = text;
        loop {
            rest = rest.trim_start();
            if let Some(r) = rest.strip_prefix("//") {
                rest = r.find('\n').map_or("", |i| &r[i..]);
            } else if let Some(r) = rest.strip_prefix("/*") {
                rest = r.find("*/").map_or("", |i| &r[i + 2..]);
            } else {
                break;
            }
        }
        match rest.strip_prefix('{') {
            Some(after) => {
                let at = b.keyword.end + (text.len() - after.len()) as u32;
                Span { file: b.keyword.file, start: at, end: at }
            }
            None => b.keyword.after(),
        }
    }

    /// Builds the object of `b` from its positional parameters.
    fn build_object(
        &mut self,
        b: &BlockHead,
        values: &[(Value, Span)],
        opts: &super::kernels::CurveOptions,
    ) -> EvalResult<ObjectNode> {
        if b.kw.info().params.is_none() {
            return Err(crate::syntax::unsupported(b.kw.text(), b.keyword).into());
        }
        if b.kw == Kw::Text {
            return Err(Diagnostic::error(
                "rayscene::parameters",
                "a text object starts with its `ttf` font and string",
                self.body_start(b),
            )
            .with_label("`ttf` goes here")
            .with_help("write it as `text { ttf \"font.ttf\" \"string\" thickness, offset ... }`")
            .into());
        }
        let args = self.positional(b.kw, values, self.body_start(b))?;
        if b.kw == Kw::LightSource {
            return Ok(self.light_node(&args, b.span));
        }
        if let Some(prim) = super::kernels::primitive(self, b.kw, &args, opts)? {
            return Ok(ObjectNode::new(ObjectKind::Primitive(prim), b.span));
        }
        match primitive(b.kw, &args) {
            Some(Ok(prim)) => Ok(ObjectNode::new(ObjectKind::Primitive(prim), b.span)),
            Some(Err((ShapeError::FlatBox(axis), span))) if self.out.dialect == Some(super::Dialect::Pov) => {
                let face = flat_box_face(args.vec3(0), args.vec3(1), axis);
                let help = match face {
                    Some(_) => "it is drawn as a flat rectangle, as POV-Ray draws it",
                    None => "it is flat along two axes too, and nothing is drawn, as in POV-Ray",
                };
                self.warn(
                    Diagnostic::warning(
                        "rayscene::degenerate",
                        format!("this box has no thickness along {}", AXES[axis]),
                        span,
                    )
                    .with_label("both corners have the same coordinate")
                    .with_help(help),
                );
                let kind = face.map_or(ObjectKind::Union(Rc::from([])), ObjectKind::Primitive);
                Ok(ObjectNode::new(kind, b.span))
            }
            Some(Err((e, span))) => Err(shape_error(b.kw, e, span)),
            None => Err(crate::syntax::unsupported(b.kw.text(), b.keyword).into()),
        }
    }

    /// `object { Name modifiers }` or `object { sphere { ... } modifiers }`.
    fn object_reference(&mut self, b: &Block) -> EvalResult<ObjectNode> {
        let mut body = ObjectRef { body: None, block: b };
        self.run(&b.items, &mut body)?;
        match body.body {
            Some(body) => body.finish(self),
            None => error("`object { }` needs an object to place", b.span, "empty")
                .map_err(|e| e.with_help("write `object { Name }` with a declared object")),
        }
    }

    /// Applies a transform to an object.
    pub(crate) fn transform_object(&self, node: &mut ObjectNode, m: DAffine3) {
        node.transform = m * node.transform;
    }

    /// Attaches `texture` at this point of the object's body: transforms written later
    /// move it, earlier ones do not.
    pub(crate) fn attach_texture(&self, node: &mut ObjectNode, texture: Texture) {
        let local_from_texture = attachment(node.transform, &texture);
        node.texture = Some(AttachedTexture { texture: Rc::new(texture), local_from_texture });
    }

    /// Puts `texture` on top of the object's texture, if it has one: the layers below
    /// show where it lets light through.
    /// Attaches `texture` as the back of the object's surface, as [`Self::attach_texture`]
    /// does for its front.
    pub(crate) fn attach_interior_texture(&self, node: &mut ObjectNode, texture: Texture) {
        let local_from_texture = attachment(node.transform, &texture);
        let attached = AttachedTexture { texture: Rc::new(texture), local_from_texture };
        node.extra.get_or_insert_with(Default::default).interior_texture = Some(attached);
    }

    pub(crate) fn layer_texture(&self, node: &mut ObjectNode, mut texture: Texture) {
        if let Some(att) = node.texture.take() {
            let mut below = (*att.texture).clone();
            rebase_texture(&mut below, node.transform, &att.local_from_texture);
            texture.under = Some(Rc::new(below));
        }
        self.attach_texture(node, texture);
    }

    /// The object's pigment as it stands at this point of its body, as the base for a
    /// `pigment { }` block.
    pub(crate) fn current_pigment(&self, node: &ObjectNode) -> Pigment {
        match &node.texture {
            None => Pigment::default(),
            Some(att) => {
                let mut p = att.texture.pigment.clone();
                rebase(&mut p, node.transform, &att.local_from_texture);
                p
            }
        }
    }

    /// Edits the object's texture in place (it is copied only if shared), giving it the
    /// default texture first if it has none, and re-attaches it at this point of the body.
    pub(crate) fn edit_texture(&self, node: &mut ObjectNode, edit: impl FnOnce(&mut Texture)) {
        let now = node.transform;
        let att = node.texture.get_or_insert_with(|| AttachedTexture {
            texture: Rc::new((*self.default_texture).clone()),
            local_from_texture: Transform::IDENTITY,
        });
        let texture = Rc::make_mut(&mut att.texture);
        rebase_texture(texture, now, &att.local_from_texture);
        edit(texture);
        att.local_from_texture = attachment(now, texture);
    }
}

/// The shapes that take `sturm`.
/// Also `object { Declared_Quartic sturm }`, as POV-Ray's scenes write it.
fn takes_sturm(kw: Kw) -> bool {
    matches!(
        kw,
        Kw::Torus | Kw::Cubic | Kw::Quartic | Kw::Poly | Kw::Blob | Kw::Lathe | Kw::Prism | Kw::Sor | Kw::Object
    )
}

/// The empty group an object block of `kw` starts as, if it is a group.
fn group_kind(kw: Kw) -> Option<ObjectKind> {
    Some(match kw {
        Kw::Union | Kw::LightGroup => ObjectKind::Union(Rc::from([])),
        Kw::Merge => ObjectKind::Csg(CsgOp::Merge, Rc::from([])),
        Kw::Intersection => ObjectKind::Csg(CsgOp::Intersection, Rc::from([])),
        Kw::Difference => ObjectKind::Csg(CsgOp::Difference, Rc::from([])),
        _ => return None,
    })
}

/// The canonical shape and matrix for a primitive's parameters, or what is wrong with
/// them and which parameter to point at.
fn primitive(kw: Kw, a: &Args) -> Option<Result<crate::scene::graph::Primitive, (ShapeError, Span)>> {
    Some(match kw {
        Kw::Sphere => shapes::sphere(a.vec3(0), a.float(1)).map_err(|e| (e, a.span(1))),
        Kw::Box => shapes::cuboid(a.vec3(0), a.vec3(1)).map_err(|e| (e, a.span(0).to(a.span(1)))),
        Kw::Cylinder => {
            let span = if a.float(2) == 0.0 { a.span(2) } else { a.span(0).to(a.span(1)) };
            // `open` is applied by the body; the shape is rebuilt then.
            shapes::cylinder(a.vec3(0), a.vec3(1), a.float(2), false).map_err(|e| (e, span))
        }
        Kw::Cone => {
            shapes::cone(a.vec3(0), a.float(1), a.vec3(2), a.float(3), false).map_err(|e| (e, a.span(0).to(a.span(3))))
        }
        Kw::Plane => shapes::plane(a.vec3(0), a.float(1)).map_err(|e| (e, a.span(0))),
        _ => return None,
    })
}

/// What an object body needs to know about its block.
#[derive(Clone, Copy)]
pub(crate) struct BlockHead {
    kw: Kw,
    keyword: Span,
    span: Span,
}

/// The body of an object: parameters first, then modifiers, and the children of a
/// union.
pub(crate) struct ObjectBody {
    head: BlockHead,
    /// Built once the parameters are complete.
    pub node: Option<ObjectNode>,
    /// The parameters read so far, while `node` is `None`.
    params: Vec<(Value, Span)>,
    /// The children of a union or CSG object, so far.
    children: Vec<ObjectNode>,
    /// `open`, with where it was written.
    open: Option<Span>,
    /// `split_union off`: a union that stays one object.
    merged_union: bool,
    /// A `light_group`'s `global_lights`.
    global_lights: bool,
    /// The spline and sweep keywords written before a swept shape's values.
    curve: super::kernels::CurveOptions,
}

impl ObjectBody {
    fn new(b: &Block) -> ObjectBody {
        let head = BlockHead { kw: b.kw, keyword: b.keyword, span: b.span };
        ObjectBody {
            head,
            node: None,
            params: Vec::new(),
            children: Vec::new(),
            open: None,
            merged_union: false,
            global_lights: false,
            curve: Default::default(),
        }
    }

    /// An object that already exists (the object of `object { Name ... }`).
    fn built(node: ObjectNode, b: &Block) -> ObjectBody {
        let mut body = ObjectBody::new(b);
        body.node = Some(node);
        body
    }

    /// The object, building it from the parameters read so far if that has not
    /// happened yet.
    fn node(&mut self, ev: &mut Evaluator<'_>) -> EvalResult<&mut ObjectNode> {
        if self.node.is_none() {
            let params = std::mem::take(&mut self.params);
            self.node = Some(ev.build_object(&self.head, &params, &self.curve)?);
        }
        Ok(self.node.as_mut().expect("built above"))
    }

    fn finish(mut self, ev: &mut Evaluator<'_>) -> EvalResult<ObjectNode> {
        let kw = self.head.kw;
        let open = self.open;
        let children = std::mem::take(&mut self.children);
        let merged_union = self.merged_union;
        let keyword = self.head.keyword;
        let global_lights = self.global_lights;
        let node = self.node(ev)?;
        if kw == Kw::LightGroup {
            node.extra.get_or_insert_with(Default::default).light_group = Some(global_lights);
        }
        if group_kind(kw).is_some() {
            check_group(ev, kw, keyword, children.len())?;
            let op = match &node.kind {
                ObjectKind::Union(_) if merged_union => Some(CsgOp::Union),
                ObjectKind::Union(_) => None,
                ObjectKind::Csg(op, _) => Some(*op),
                _ => unreachable!("a group block builds a group"),
            };
            let grouped = node.set_children(children, |c| match op {
                Some(op) => ObjectKind::Csg(op, c.into()),
                None => ObjectKind::Union(c.into()),
            });
            if grouped.is_err() {
                return error(
                    format!("objects nested more than {MAX_UNION_DEPTH} deep"),
                    keyword,
                    "one level too many",
                )
                .map_err(|e| e.with_help("a loop that puts a declared group inside a new one adds a level each time"));
            }
        }
        if let Some(span) = open {
            let opened = match &mut node.kind {
                ObjectKind::Primitive(p) => shapes::open(p),
                _ => false,
            };
            if !opened {
                return error(
                    "`open` only applies to a cylinder, a cone, a lathe, a sor or a prism",
                    span,
                    "not a shape with ends to open",
                );
            }
        }
        let node = self.node.take().expect("built above");
        super::settings::check_light(ev, &node);
        Ok(node)
    }
}

impl Sink for ObjectBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        let max_params =
            self.head.kw.info().params.map_or(0, |p| if p.rest.is_some() { usize::MAX } else { p.list.len() });
        if self.node.is_none()
            && self.params.len() < max_params
            && let ItemKind::Value(e) = &item.kind
        {
            let v = ev.eval(e)?;
            // `light_source { Lamp ... }`: a declared light, edited by what follows.
            if let Value::Object(o) = &v
                && self.head.kw == Kw::LightSource
                && self.params.is_empty()
                && matches!(o.kind, ObjectKind::Light(_))
            {
                let mut node = (**o).clone();
                node.span = self.head.span;
                self.node = Some(node);
                return Ok(());
            }
            self.params.push((v, e.span));
            return Ok(());
        }
        match &item.kind {
            ItemKind::Setting(s) if s.kw == Kw::Ttf && self.head.kw == Kw::Text && self.node.is_none() => {
                let prim = ev.text_primitive(s)?;
                self.node = Some(ObjectNode::new(ObjectKind::Primitive(prim), self.head.span));
                Ok(())
            }
            ItemKind::Setting(s)
                if super::kernels::is_curve_option(s.kw) && super::kernels::takes_curve_options(self.head.kw) =>
            {
                ev.no_args(s)?;
                if self.node.is_some() || !self.params.is_empty() {
                    return error(
                        format!("`{}` must come before the {}'s values", s.kw.text(), self.head.kw.text()),
                        s.keyword_span,
                        "too late here",
                    )
                    .map_err(|e| {
                        e.with_help(&format!("write it first: `{} {{ {} ...`", self.head.kw.text(), s.kw.text()))
                    });
                }
                match s.kw {
                    Kw::LinearSweep => self.curve.conic = None,
                    Kw::ConicSweep => self.curve.conic = Some(s.keyword_span),
                    _ => self.curve.spline = Some((s.kw, s.keyword_span)),
                }
                Ok(())
            }
            ItemKind::Block(b) if b.kw.is_object() => {
                if group_kind(self.head.kw).is_none() {
                    return misplaced(item, &format!("`{}`", b.kw.text()), "this object")
                        .map_err(|e| e.with_help("group objects with `union { ... }`"));
                }
                let child = ev.object(b)?;
                self.children.push(child);
                Ok(())
            }
            // The root solver is robust whatever is written: `sturm` is accepted where POV-Ray
            // has it, and changes nothing.
            ItemKind::Setting(s) if s.kw == Kw::Sturm && takes_sturm(self.head.kw) => {
                self.node(ev)?;
                ev.flag(s).map(|_| ())
            }
            ItemKind::Setting(s) if s.kw == Kw::Tolerance && self.head.kw == Kw::SphereSweep => {
                let t = ev.setting_float(s)?;
                if t <= 0.0 {
                    return error("a sphere_sweep's tolerance must be greater than 0", s.keyword_span, "not positive");
                }
                if let ObjectKind::Primitive(p) = &mut self.node(ev)?.kind
                    && let crate::geometry::Shape::SphereSweep(sw) = &mut p.shape
                {
                    std::sync::Arc::make_mut(sw).tolerance = t;
                }
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::SplitUnion && self.head.kw == Kw::Union => {
                self.merged_union = !ev.flag(s)?;
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::GlobalLights && self.head.kw == Kw::LightGroup => {
                self.global_lights = ev.flag(s)?;
                Ok(())
            }
            // A light group takes declared objects and lights by name, without `object { }`.
            ItemKind::Value(e) if self.head.kw == Kw::LightGroup => match ev.eval(e)? {
                Value::Object(o) => {
                    self.children.push((*o).clone());
                    Ok(())
                }
                other => error(
                    format!("a `light_group` holds objects and lights, not {}", other.type_name()),
                    e.span,
                    "not an object or a light",
                )
                .map_err(|e| e.with_help("write objects, `light_source { }` and `global_lights on|off` here")),
            },
            ItemKind::Setting(s) if s.kw == Kw::Open => {
                ev.no_args(s)?;
                self.node(ev)?;
                self.open = Some(s.keyword_span);
                Ok(())
            }
            _ => {
                let node = self.node(ev)?;
                ev.object_modifier(node, item)
            }
        }
    }
}

/// `object { ... }`: the first item names (or writes) the object; the rest modify it.
struct ObjectRef<'b> {
    body: Option<ObjectBody>,
    block: &'b Block,
}

impl Sink for ObjectRef<'_> {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        if let Some(body) = &mut self.body {
            return body.accept(ev, item);
        }
        let node = match &item.kind {
            ItemKind::Value(e) => match ev.eval(e)? {
                Value::Object(o) => (*o).clone(),
                other => {
                    return error(
                        format!("`object` needs an object, found {}", other.type_name()),
                        e.span,
                        "not an object",
                    );
                }
            },
            ItemKind::Block(b) if b.kw.is_object() => ev.object(b)?,
            _ => {
                return error(
                    "`object { }` must start with the object it places",
                    item.span,
                    "expected an object first",
                )
                .map_err(|e| e.with_help("write `object { Name modifiers }`"));
            }
        };
        let mut node = node;
        node.span = self.block.span;
        let mut body = ObjectBody::built(node, self.block);
        // The placed object is not a union any more as far as this body goes: objects
        // written after it are not children.
        body.head.kw = Kw::Object;
        self.body = Some(body);
        Ok(())
    }
}

/// POV-Ray's checks on a CSG object's children: a difference needs something to cut
/// from; fewer than two children is worth a warning.
fn check_group(ev: &mut Evaluator<'_>, kw: Kw, keyword: Span, children: usize) -> EvalResult<()> {
    if kw == Kw::Difference && children == 0 {
        return error("this `difference` has no objects", keyword, "empty")
            .map_err(|e| e.with_help("a difference cuts the objects after the first out of the first one"));
    }
    if children < 2 && !matches!(kw, Kw::Union | Kw::LightGroup) {
        ev.warn(
            Diagnostic::warning(
                "rayscene::csg_children",
                format!("this `{}` has {children} object{}", kw.text(), if children == 1 { "" } else { "s" }),
                keyword,
            )
            .with_label("a CSG object should have at least 2 objects")
            .with_help("with one object the result is that object"),
        );
    } else if children == 0 {
        let what = kw.text();
        ev.warn(
            Diagnostic::warning("rayscene::empty_union", format!("this {what} has no objects"), keyword)
                .with_label("empty"),
        );
    }
    Ok(())
}

const AXES: [&str; 3] = ["x", "y", "z"];

/// A box flat along `axis` as POV-Ray draws it: the rectangle between its corners, seen
/// from both sides; `None` if it is flat along a second axis too (a line or a point).
fn flat_box_face(a: DVec3, b: DVec3, axis: usize) -> Option<crate::scene::graph::Primitive> {
    let (lo, hi) = (a.min(b), a.max(b));
    let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
    if lo[u] == hi[u] || lo[v] == hi[v] {
        return None;
    }
    let corner = |cu: f64, cv: f64| {
        let mut p = lo;
        p[u] = cu;
        p[v] = cv;
        p
    };
    let outline =
        [corner(lo[u], lo[v]), corner(hi[u], lo[v]), corner(hi[u], hi[v]), corner(lo[u], hi[v]), corner(lo[u], lo[v])];
    let polygon = crate::geometry::polygon::Polygon::new(&outline).ok()?;
    let shape = crate::geometry::Shape::Polygon(std::sync::Arc::new(polygon));
    Some(crate::scene::graph::Primitive { shape, base: DAffine3::IDENTITY })
}

fn shape_error(kw: Kw, e: ShapeError, span: Span) -> Stop {
    let name = kw.text();
    let d = match e {
        ShapeError::ZeroRadius => {
            Diagnostic::error("rayscene::degenerate", format!("this {name} has a radius of 0"), span)
                .with_label("radius 0")
                .with_help(format!("a {name} of radius 0 has no surface; give it a positive radius"))
        }
        ShapeError::FlatBox(axis) => {
            let a = AXES[axis];
            Diagnostic::error("rayscene::degenerate", format!("this box has no thickness along {a}"), span)
                .with_label(format!("both corners have the same {a}"))
                .with_help("a box needs two corners that differ in x, y and z")
        }
        ShapeError::SameEnds => {
            Diagnostic::error("rayscene::degenerate", format!("degenerate {name}: both ends are the same point"), span)
                .with_label("these end points coincide")
                .with_help(format!("a {name} needs two different end points"))
        }
        ShapeError::ZeroNormal => {
            Diagnostic::error("rayscene::degenerate", "a plane's normal cannot be the zero vector", span)
                .with_label("zero vector")
                .with_help("write the direction the plane faces, e.g. `plane { y, 0 }`")
        }
    };
    d.into()
}
