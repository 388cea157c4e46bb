//! Modifiers in object bodies: textures, interiors, transforms, flags, `clipped_by`
//! and `bounded_by`, and the helpers every body uses to read a setting's values.

use std::rc::Rc;

use glam::DVec3;

use super::context::{capitalised, describe, misplaced};
use super::expr::expect_vec3;
use super::value::Value;
use super::{EvalResult, Evaluator, Sink, Stop, error};
use crate::diag::{Diagnostic, Span};
use crate::scene::graph::{ObjectKind, ObjectNode};
use crate::syntax::ast::{Block, Expr, Item, ItemKind, Setting};
use crate::syntax::keywords::Kw;

impl Evaluator<'_> {
    /// A modifier in any object body.
    pub(crate) fn object_modifier(&mut self, node: &mut ObjectNode, item: &Item) -> EvalResult<()> {
        if let Some(m) = self.transform_item(item)? {
            self.transform_object(node, m);
            return Ok(());
        }
        match &item.kind {
            ItemKind::Block(b) if matches!(node.kind, ObjectKind::Light(_)) => self.light_block(node, b, item),
            ItemKind::Block(b) => self.object_block(node, b, item),
            ItemKind::Setting(s) => self.object_setting(node, s, item),
            ItemKind::Value(e) => Err(self.not_a_modifier(e)?),
            _ => misplaced(item, &describe(item), "an object"),
        }
    }

    /// `looks_like { object }` and `projected_through { object }` in a light.
    fn light_block(&mut self, node: &mut ObjectNode, b: &Block, item: &Item) -> EvalResult<()> {
        if !matches!(b.kw, Kw::LooksLike | Kw::ProjectedThrough) {
            return misplaced(item, &format!("`{}`", b.kw.text()), "a light source");
        }
        let mut objects = self.bounding_objects_of(b)?;
        let object = if objects.len() == 1 {
            objects.remove(0)
        } else {
            let mut u = ObjectNode::new(ObjectKind::Union(objects.into()), b.span);
            u.span = b.span;
            u
        };
        let ObjectKind::Light(light) = &mut node.kind else { unreachable!("checked by the caller") };
        if b.kw == Kw::LooksLike {
            light.looks_like = Some(Rc::new(object));
        } else {
            light.projected_through = Some(Rc::new(object));
        }
        Ok(())
    }

    fn object_block(&mut self, node: &mut ObjectNode, b: &Block, item: &Item) -> EvalResult<()> {
        match b.kw {
            Kw::Pigment => {
                let pigment = self.pigment(b, self.current_pigment(node))?;
                self.edit_texture(node, |t| t.pigment = pigment);
                Ok(())
            }
            Kw::Finish => {
                let base = node
                    .texture
                    .as_ref()
                    .map_or_else(|| self.default_texture.finish.clone(), |t| t.texture.finish.clone());
                let finish = self.finish(b, &base)?;
                self.edit_texture(node, |t| t.finish = finish);
                Ok(())
            }
            Kw::Texture => {
                let t = self.texture(b)?;
                self.layer_texture(node, t);
                Ok(())
            }
            Kw::InteriorTexture => {
                let t = self.texture(b)?;
                self.attach_interior_texture(node, t);
                Ok(())
            }
            Kw::Normal => {
                // A normal block edits the object's normal, or the default texture's for
                // an object without a texture yet, as in POV-Ray (`#default { normal {
                // bumps } }` then `normal { scale 2 }` scales the bumps).
                let base = match &node.texture {
                    Some(t) => t.texture.normal.clone(),
                    None => self.default_texture.normal.clone(),
                };
                let base = base.map(|n| {
                    let mut n = (*n).clone();
                    if let Some(att) = &node.texture {
                        let world_from_texture = node.transform * att.local_from_texture.matrix();
                        if world_from_texture != glam::DAffine3::IDENTITY {
                            n.transform = n.transform.then(world_from_texture);
                        }
                    }
                    Rc::new(n)
                });
                let normal = self.normal(b, base)?;
                self.edit_texture(node, |t| t.normal = Some(normal));
                Ok(())
            }
            Kw::Material => {
                let m = self.material(b)?;
                if let Some(t) = m.texture {
                    self.layer_texture(node, t);
                }
                if let Some(i) = m.interior {
                    node.interior = Some(Rc::new(i));
                }
                Ok(())
            }
            Kw::Interior => {
                let base = node.interior.as_deref().copied().unwrap_or_default();
                node.interior = Some(Rc::new(self.interior(b, base)?));
                Ok(())
            }
            Kw::ClippedBy | Kw::BoundedBy => {
                let objects = self.bounding_objects(node, b)?;
                let extra = node.extra.get_or_insert_with(Default::default);
                if b.kw == Kw::ClippedBy {
                    extra.clipped_by = objects
                } else {
                    extra.bounded_by = objects
                }
                Ok(())
            }
            other => misplaced(item, &format!("`{}`", other.text()), "an object"),
        }
    }

    /// The error for a value written among an object's modifiers, with the block it
    /// probably belongs in.
    fn not_a_modifier(&mut self, e: &Expr) -> EvalResult<Stop> {
        let v = self.eval(e)?;
        let block = match v {
            Value::Texture(_) => Some("texture"),
            Value::Pigment(_) | Value::Colour(_) => Some("pigment"),
            Value::Finish(_) => Some("finish"),
            Value::Transform(_) => Some("transform"),
            Value::Interior(_) => Some("interior"),
            _ => None,
        };
        let hint = match block {
            Some(b) => format!("write `{b} {{ {} }}`", self.source_text(e.span)),
            None => "an object body takes modifiers such as `translate`, `pigment { }` or `finish { }`".into(),
        };
        Ok(Diagnostic::error(
            "rayscene::misplaced",
            format!("{} on its own is not an object modifier", capitalised(&v.type_name())),
            e.span,
        )
        .with_label("not a modifier")
        .with_help(hint)
        .into())
    }

    pub(crate) fn object_setting(&mut self, node: &mut ObjectNode, s: &Setting, item: &Item) -> EvalResult<()> {
        if super::settings::light_setting(self, node, item)? {
            return Ok(());
        }
        match s.kw {
            Kw::NoShadow if matches!(node.kind, ObjectKind::Light(_)) => {
                error("`no_shadow` has no effect on a light source", s.keyword_span, "lights never cast shadows")
                    .map_err(|e| e.with_help("to stop a light casting shadows, write `shadowless`"))
            }
            Kw::NoShadow => {
                node.no_shadow = self.flag(s)?;
                Ok(())
            }
            Kw::NoImage => {
                node.no_image = self.flag(s)?;
                Ok(())
            }
            Kw::DoubleIlluminate => {
                node.double_illuminate = self.flag(s)?;
                Ok(())
            }
            Kw::NoReflection => {
                node.no_reflection = self.flag(s)?;
                Ok(())
            }
            // `hollow` only matters for media and fog inside objects.
            Kw::Hollow => self.flag(s).map(|_| ()),
            // Leaves the object out of radiosity's gathering: with no radiosity, of nothing.
            Kw::NoRadiosity => self.flag(s).map(|_| ()),
            Kw::Inverse => {
                self.no_args(s)?;
                if let ObjectKind::Primitive(p) = &node.kind
                    && !p.shape.is_solid()
                {
                    return error(
                        format!("`inverse` has no effect on a {}, which has no inside", p.shape.name()),
                        s.keyword_span,
                        "this shape is never inside anything",
                    )
                    .map_err(|e| e.with_help("only solid shapes can be inverted; a mesh needs `inside_vector` first"));
                }
                node.inverse = !node.inverse;
                Ok(())
            }
            _ => misplaced(item, &describe(item), "an object"),
        }
    }

    pub(crate) fn no_args(&self, s: &Setting) -> EvalResult<()> {
        if let Some(extra) = s.args.first() {
            return error(format!("`{}` takes no value", s.kw.text()), extra.span, "unexpected value");
        }
        Ok(())
    }

    /// A flag such as `no_shadow` or `hollow on`: bare, or with a boolean value.
    pub(crate) fn flag(&mut self, s: &Setting) -> EvalResult<bool> {
        if s.args.is_empty() {
            return Ok(true);
        }
        Ok(super::expr::truthy(self.setting_float(s)?))
    }

    /// The single argument of a setting, e.g. the `0.5` of `phong 0.5`.
    pub(crate) fn one_arg<'e>(&self, s: &'e Setting) -> EvalResult<&'e Expr> {
        match s.args.as_slice() {
            [one] => Ok(one),
            [] => error(format!("`{}` needs a value", s.kw.text()), s.keyword_span.after(), "value missing here"),
            [_, extra, ..] => error(format!("`{}` takes one value", s.kw.text()), extra.span, "unexpected value"),
        }
    }

    pub(crate) fn setting_float(&mut self, s: &Setting) -> EvalResult<f64> {
        let e = self.one_arg(s)?;
        let v = self.eval(e)?;
        let f = super::expr::expect_float(&v, e.span, format_args!("a float for `{}`", s.kw.text()))?;
        super::expr::finite(&[f], e.span)?;
        Ok(f)
    }

    pub(crate) fn setting_vec3(&mut self, s: &Setting) -> EvalResult<DVec3> {
        let e = self.one_arg(s)?;
        let v = self.eval(e)?;
        let p = expect_vec3(&v, e.span, format_args!("for `{}`", s.kw.text()))?;
        super::expr::finite(&p.to_array(), e.span)?;
        Ok(p)
    }

    /// An rgb amount such as `ambient 0.1` or `ambient rgb <0.1, 0.2, 0.3>`: a float
    /// means the same value in every channel.
    pub(crate) fn setting_rgb(&mut self, s: &Setting) -> EvalResult<DVec3> {
        let e = self.one_arg(s)?;
        let c = match self.eval(e)? {
            Value::Float(f) => DVec3::splat(f),
            v => self.colour_of(&v, e.span)?.rgb,
        };
        super::expr::finite(&c.to_array(), e.span)?;
        Ok(c)
    }
}

impl Evaluator<'_> {
    /// The objects of `clipped_by { }` or `bounded_by { }`, in the object's frame as it
    /// stands now. `clipped_by { bounded_by }` takes the bound as the clip, and the
    /// other way round.
    fn bounding_objects(&mut self, node: &ObjectNode, b: &Block) -> EvalResult<Vec<ObjectNode>> {
        let mut objects = Vec::new();
        let mut sink = ObjectList::default();
        self.run(&b.items, &mut sink)?;
        objects.append(&mut sink.objects);
        if let Some(other) = sink.other {
            let extra = node.extra.as_deref();
            let taken = match (b.kw, extra) {
                (Kw::ClippedBy, Some(e)) => e.bounded_by.clone(),
                (Kw::BoundedBy, Some(e)) => e.clipped_by.clone(),
                _ => Vec::new(),
            };
            if taken.is_empty() {
                let name = if b.kw == Kw::ClippedBy { "bounded_by" } else { "clipped_by" };
                return error(
                    format!("`{}` has no `{name}` to take", b.kw.text()),
                    other,
                    format!("this object has no `{name}` before this point"),
                );
            }
            objects.extend(taken);
        }
        if objects.is_empty() {
            return error(format!("`{}` needs an object", b.kw.text()), b.span, "empty")
                .map_err(|e| e.with_help(&format!("write e.g. `{} {{ box {{ -1, 1 }} }}`", b.kw.text())));
        }
        // Transforms written after this point move the clip with the object; the ones
        // before are in the object's frame already.
        let local_from_world = node.transform.inverse();
        for o in &mut objects {
            o.transform = local_from_world * o.transform;
        }
        Ok(objects)
    }
}

impl Evaluator<'_> {
    /// The objects of a block that lists objects (`looks_like { }`), at least one.
    fn bounding_objects_of(&mut self, b: &Block) -> EvalResult<Vec<ObjectNode>> {
        let mut sink = ObjectList::default();
        self.run(&b.items, &mut sink)?;
        if sink.objects.is_empty() {
            return error(format!("`{}` needs an object", b.kw.text()), b.span, "empty")
                .map_err(|e| e.with_help(&format!("write e.g. `{} {{ sphere {{ 0, 0.1 }} }}`", b.kw.text())));
        }
        Ok(sink.objects)
    }
}

/// The objects inside `clipped_by { }` or `bounded_by { }`.
#[derive(Default)]
struct ObjectList {
    objects: Vec<ObjectNode>,
    /// Where `clipped_by { bounded_by }` (or the reverse) names the other list.
    other: Option<Span>,
}

impl Sink for ObjectList {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match &item.kind {
            ItemKind::Block(b) if b.kw.is_object() => {
                let o = ev.object(b)?;
                self.objects.push(o);
                Ok(())
            }
            ItemKind::Value(e) => match ev.eval(e)? {
                Value::Object(o) => {
                    self.objects.push((*o).clone());
                    Ok(())
                }
                other => error(format!("expected an object, found {}", other.type_name()), e.span, "not an object"),
            },
            ItemKind::Setting(s) if matches!(s.kw, Kw::BoundedBy | Kw::ClippedBy) => {
                ev.no_args(s)?;
                self.other = Some(s.keyword_span);
                Ok(())
            }
            _ => misplaced(item, &describe(item), "a list of objects"),
        }
    }
}
