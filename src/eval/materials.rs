//! Pigments, finishes, textures, interiors and transforms.
//!
//! A block edits a starting value, as in POV-Ray: `pigment { }` on an object starts
//! from the object's pigment, `finish { phong 1 }` keeps the other fields of the finish
//! it edits, and a declared identifier at the start of a block replaces the starting
//! value with a copy of itself.

use std::rc::Rc;

use glam::{DAffine3, DMat3, DVec3};

use super::builtins::rotation_xyz;
use super::context::{describe, misplaced};
use super::expr::{finite, float_colour_warning};
use super::value::Value;
use super::{EvalResult, Evaluator, Sink, error};
use crate::diag::{Diagnostic, Span};
use crate::scene::graph::{Colour, Finish, Interior, MAX_PATTERN_DEPTH, Pattern, Pigment, Reflection, Texture};
use crate::syntax::ast::{Block, Expr, ExprKind, Item, ItemKind, Setting};
use crate::syntax::keywords::{Kw, TransformOp};

/// POV-Ray's default checker colours.
const CHECKER_DEFAULTS: [DVec3; 2] = [DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, 1.0, 0.0)];

impl Evaluator<'_> {
    pub(crate) fn transform_op(&mut self, op: TransformOp, e: &Expr, span: Span) -> EvalResult<DAffine3> {
        match op {
            TransformOp::Translate => Ok(DAffine3::from_translation(self.eval_vec3(e, "for `translate`")?)),
            TransformOp::Rotate => Ok(DAffine3::from_mat3(rotation_xyz(self.eval_vec3(e, "for `rotate`")?))),
            TransformOp::Scale => {
                let s = self.eval_vec3(e, "for `scale`")?;
                if let Some(axis) = (0..3).find(|&i| s[i] == 0.0) {
                    let a = ["x", "y", "z"][axis];
                    return Err(Diagnostic::error("rayscene::singular", "scaling by zero collapses the object", span)
                        .with_label(format!("the {a} scale is 0"))
                        .with_help("a zero scale cannot be undone, so the object could not be rendered; use a small value such as 0.001")
                        .into());
                }
                Ok(DAffine3::from_scale(s))
            }
            TransformOp::Matrix => self.matrix(e, span),
        }
    }

    /// `matrix <a,b,c, d,e,f, g,h,i, tx,ty,tz>`: x' = a*x + d*y + g*z + tx, and so on.
    fn matrix(&mut self, e: &Expr, span: Span) -> EvalResult<DAffine3> {
        let ExprKind::Vector(items) = &e.kind else {
            return error("`matrix` takes twelve numbers in angle brackets", e.span, "expected `<a, b, ..., l>`");
        };
        if items.len() != 12 {
            return error(format!("`matrix` takes 12 values, found {}", items.len()), e.span, "wrong count");
        }
        let mut m = [0.0; 12];
        for (slot, item) in m.iter_mut().zip(items) {
            *slot = self.eval_float(item)?;
            finite(&[*slot], item.span)?;
        }
        let linear =
            DMat3::from_cols(DVec3::new(m[0], m[1], m[2]), DVec3::new(m[3], m[4], m[5]), DVec3::new(m[6], m[7], m[8]));
        let det = linear.determinant();
        let norm = linear.x_axis.length() * linear.y_axis.length() * linear.z_axis.length();
        if det.abs() <= 1e-12 * norm.max(1e-300) {
            return Err(Diagnostic::error("rayscene::singular", "this matrix collapses the object", span)
                .with_label("the matrix cannot be inverted (its determinant is 0)")
                .with_help("the first nine values must not make any axis a combination of the others")
                .into());
        }
        Ok(DAffine3::from_mat3_translation(linear, DVec3::new(m[9], m[10], m[11])))
    }

    /// The matrix of `item` when it is a transformation (`translate v`, ...,
    /// `transform { }`), which every kind of body accepts the same way.
    pub(crate) fn transform_item(&mut self, item: &Item) -> EvalResult<Option<DAffine3>> {
        match &item.kind {
            ItemKind::Transform(op, e) => self.transform_op(*op, e, item.span).map(Some),
            ItemKind::Block(b) if b.kw == Kw::Transform => self.transform_block(b).map(Some),
            // `transform Name`
            ItemKind::Setting(s) if s.kw == Kw::Transform => {
                let mut sink = TransformBody { m: DAffine3::IDENTITY, inverse: false };
                sink.compose_value(self, self.one_arg(s)?)?;
                Ok(Some(sink.m))
            }
            _ => Ok(None),
        }
    }

    pub(crate) fn transform_block(&mut self, b: &Block) -> EvalResult<DAffine3> {
        let mut sink = TransformBody { m: DAffine3::IDENTITY, inverse: false };
        self.run(&b.items, &mut sink)?;
        Ok(if sink.inverse { sink.m.inverse() } else { sink.m })
    }

    pub(crate) fn pigment(&mut self, b: &Block, base: Pigment) -> EvalResult<Pigment> {
        let mut sink = PigmentBody { pigment: base };
        self.run(&b.items, &mut sink)?;
        Ok(sink.pigment)
    }

    /// A `finish { }` block edited from `base`. A block that only names a declared
    /// finish returns that finish itself, so a million objects written with
    /// `finish { F }` share one finish.
    pub(crate) fn finish(&mut self, b: &Block, base: &Rc<Finish>) -> EvalResult<Rc<Finish>> {
        let mut sink = FinishBody { finish: **base, unchanged: Some(base.clone()) };
        self.run(&b.items, &mut sink)?;
        Ok(sink.unchanged.unwrap_or_else(|| Rc::new(sink.finish)))
    }

    pub(crate) fn texture(&mut self, b: &Block) -> EvalResult<Texture> {
        let mut sink = TextureBody { texture: (*self.default_texture).clone() };
        self.run(&b.items, &mut sink)?;
        Ok(sink.texture)
    }

    pub(crate) fn interior(&mut self, b: &Block, base: Interior) -> EvalResult<Interior> {
        let mut sink = InteriorBody { interior: base };
        self.run(&b.items, &mut sink)?;
        Ok(sink.interior)
    }

    /// A pigment from a colour expression or a declared pigment: checker entries.
    fn pigment_entry(&mut self, e: &Expr) -> EvalResult<Pigment> {
        if let ExprKind::Block(b) = &e.kind
            && b.kw == Kw::Pigment
        {
            return self.pigment(b, Pigment::default());
        }
        match self.eval(e)? {
            Value::Pigment(p) => Ok((*p).clone()),
            v => {
                let c = self.colour_of(&v, e.span)?;
                finite(&c.to_array(), e.span)?;
                Ok(Pigment::solid(c))
            }
        }
    }

    fn reflection(&mut self, b: &Block) -> EvalResult<Reflection> {
        let mut r = Reflection::default();
        let mut sink = ReflectionBody { r: &mut r, values: Vec::new() };
        self.run(&b.items, &mut sink)?;
        let values = sink.values;
        match values.as_slice() {
            [one] if r.fresnel => (r.min, r.max) = (DVec3::ZERO, *one),
            [one] => (r.min, r.max) = (*one, *one),
            [min, max] => (r.min, r.max) = (*min, *max),
            _ => {}
        }
        Ok(r)
    }
}

impl Evaluator<'_> {
    /// `#default { pigment { } finish { } texture { } }`: the texture objects without
    /// one get from here on.
    pub(crate) fn set_default(&mut self, items: &[Item]) -> EvalResult<()> {
        let mut sink = DefaultBody { texture: (*self.default_texture).clone() };
        self.run(items, &mut sink)?;
        self.default_texture = Rc::new(sink.texture);
        Ok(())
    }

    /// A top-level object without a texture gets the default texture in force now, as
    /// in POV-Ray; its children without one take it from there.
    pub(crate) fn give_default_texture(&self, node: &mut crate::scene::graph::ObjectNode) {
        if node.texture.is_none() && !matches!(node.kind, crate::scene::graph::ObjectKind::Light(_)) {
            self.attach_texture(node, (*self.default_texture).clone());
        }
    }
}

/// The body of `#default { }`.
struct DefaultBody {
    texture: Texture,
}

impl Sink for DefaultBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        let ItemKind::Block(b) = &item.kind else {
            return misplaced(item, &describe(item), "`#default`");
        };
        match b.kw {
            Kw::Pigment => self.texture.pigment = ev.pigment(b, self.texture.pigment.clone())?,
            Kw::Finish => self.texture.finish = ev.finish(b, &self.texture.finish.clone())?,
            Kw::Texture => self.texture = ev.texture(b)?,
            _ => {
                return misplaced(item, &describe(item), "`#default`").map_err(|e| {
                    e.with_help("`#default` takes `pigment { }`, `normal { }`, `finish { }` or `texture { }`")
                });
            }
        }
        Ok(())
    }
}

struct TransformBody {
    m: DAffine3,
    inverse: bool,
}

impl TransformBody {
    fn compose_value(&mut self, ev: &mut Evaluator<'_>, e: &Expr) -> EvalResult<()> {
        match ev.eval(e)? {
            Value::Transform(t) => {
                self.m = *t * self.m;
                Ok(())
            }
            other => error(format!("expected a transform, found {}", other.type_name()), e.span, "not a transform"),
        }
    }
}

impl Sink for TransformBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        if let Some(m) = ev.transform_item(item)? {
            self.m = m * self.m;
            return Ok(());
        }
        match &item.kind {
            ItemKind::Value(e) => self.compose_value(ev, e),
            ItemKind::Setting(s) if s.kw == Kw::Inverse => {
                ev.no_args(s)?;
                self.inverse = true;
                Ok(())
            }
            _ => misplaced(item, &describe(item), "a transform"),
        }
    }
}

struct PigmentBody {
    pigment: Pigment,
}

impl PigmentBody {
    fn transform(&mut self, m: DAffine3) {
        self.pigment.transform = self.pigment.transform.then(m);
    }
}

impl Sink for PigmentBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        if let Some(m) = ev.transform_item(item)? {
            self.transform(m);
            return Ok(());
        }
        match &item.kind {
            ItemKind::Value(e) => {
                match ev.eval(e)? {
                    // A declared pigment replaces the whole pigment.
                    Value::Pigment(p) => self.pigment = (*p).clone(),
                    // A colour replaces the pattern; transforms are kept.
                    v => {
                        if let Value::Float(f) = v {
                            ev.warn(float_colour_warning(f, e.span));
                        }
                        let c = ev.colour_of(&v, e.span)?;
                        finite(&c.to_array(), e.span)?;
                        self.pigment.pattern = Pattern::Solid(c);
                    }
                }
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::Checker => {
                let entries = &s.args;
                let mut pigments = [
                    Pigment::solid(Colour::rgb(CHECKER_DEFAULTS[0])),
                    Pigment::solid(Colour::rgb(CHECKER_DEFAULTS[1])),
                ];
                for (slot, e) in pigments.iter_mut().zip(entries) {
                    *slot = ev.pigment_entry(e)?;
                }
                self.pigment.pattern = Pattern::checker(pigments).or_else(|_| {
                    error(
                        format!("patterns nested more than {MAX_PATTERN_DEPTH} deep"),
                        item.span,
                        "one level too many",
                    )
                })?;
                Ok(())
            }
            ItemKind::Setting(s) if channel(s.kw).is_some() => {
                let Pattern::Solid(c) = &mut self.pigment.pattern else {
                    return error(
                        format!("`{}` sets a channel of a plain colour, but this pigment is a pattern", s.kw.text()),
                        s.keyword_span,
                        "not a plain colour",
                    );
                };
                let v = ev.setting_float(s)?;
                set_channel(c, s.kw, v);
                Ok(())
            }
            _ => misplaced(item, &describe(item), "a pigment"),
        }
    }
}

fn channel(kw: Kw) -> Option<usize> {
    match kw {
        Kw::Red => Some(0),
        Kw::Green => Some(1),
        Kw::Blue => Some(2),
        Kw::Filter => Some(3),
        Kw::Transmit => Some(4),
        _ => None,
    }
}

fn set_channel(c: &mut Colour, kw: Kw, v: f64) {
    let mut a = c.to_array();
    if let Some(i) = channel(kw) {
        a[i] = v;
    }
    *c = Colour::from_array(a);
}

struct FinishBody {
    finish: Finish,
    /// The finish as a shared value while nothing has modified it.
    unchanged: Option<Rc<Finish>>,
}

impl Sink for FinishBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match &item.kind {
            ItemKind::Value(e) => match ev.eval(e)? {
                Value::Finish(f) => {
                    self.finish = *f;
                    self.unchanged = Some(f);
                    Ok(())
                }
                other => error(format!("expected a finish, found {}", other.type_name()), e.span, "not a finish"),
            },
            ItemKind::Setting(s) => {
                self.unchanged = None;
                self.setting(ev, s, item)
            }
            ItemKind::Block(b) if b.kw == Kw::Reflection => {
                self.unchanged = None;
                self.finish.reflection = ev.reflection(b)?;
                Ok(())
            }
            _ => misplaced(item, &describe(item), "a finish"),
        }
    }
}

impl FinishBody {
    fn setting(&mut self, ev: &mut Evaluator<'_>, s: &Setting, item: &Item) -> EvalResult<()> {
        if s.albedo {
            return error(
                "`albedo` is not supported by rayscene",
                s.keyword_span,
                "write the plain coefficient instead",
            );
        }
        let f = &mut self.finish;
        match s.kw {
            Kw::Ambient => f.ambient = ev.setting_rgb(s)?,
            Kw::Emission => f.emission = ev.setting_rgb(s)?,
            Kw::Diffuse => match s.args.as_slice() {
                [front, back] => {
                    f.diffuse = ev.eval_float_named(front, "diffuse")?;
                    f.diffuse_back = ev.eval_float_named(back, "backside diffuse")?;
                }
                _ => f.diffuse = ev.setting_float(s)?,
            },
            Kw::Brilliance => f.brilliance = ev.setting_float(s)?,
            Kw::Phong => f.phong = ev.setting_float(s)?,
            Kw::PhongSize => f.phong_size = ev.setting_float(s)?,
            Kw::Specular => f.specular = ev.setting_float(s)?,
            Kw::Roughness => {
                let r = ev.setting_float(s)?;
                if r <= 0.0 {
                    return error("`roughness` must be greater than 0", s.args[0].span, "not positive")
                        .map_err(|e| e.with_help("small values such as 0.001 give a sharp highlight"));
                }
                f.roughness = r;
            }
            // A bare `metallic` means 1.
            Kw::Metallic => f.metallic = if s.args.is_empty() { 1.0 } else { ev.setting_float(s)? },
            Kw::Reflection => {
                let c = ev.setting_rgb(s)?;
                f.reflection.min = c;
                f.reflection.max = c;
            }
            _ => return misplaced(item, &describe(item), "a finish"),
        }
        Ok(())
    }
}

/// A colour-valued setting such as `ambient 0.1` or `ambient rgb <.1, .2, .3>`; a float
/// sets all three channels.
struct ReflectionBody<'r> {
    r: &'r mut Reflection,
    /// The minimum and maximum reflection, as written first.
    values: Vec<DVec3>,
}

impl Sink for ReflectionBody<'_> {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        if let ItemKind::Value(e) = &item.kind
            && self.values.len() < 2
        {
            let c = match ev.eval(e)? {
                Value::Float(f) => DVec3::splat(f),
                v => ev.colour_of(&v, e.span)?.rgb,
            };
            finite(&c.to_array(), e.span)?;
            self.values.push(c);
            return Ok(());
        }
        let ItemKind::Setting(s) = &item.kind else {
            return misplaced(item, &describe(item), "a reflection block");
        };
        match s.kw {
            Kw::Fresnel => {
                self.r.fresnel = if s.args.is_empty() { true } else { super::expr::truthy(ev.setting_float(s)?) }
            }
            Kw::Falloff => self.r.falloff = ev.setting_float(s)?,
            Kw::Exponent => self.r.exponent = ev.setting_float(s)?,
            Kw::Metallic => self.r.metallic = if s.args.is_empty() { 1.0 } else { ev.setting_float(s)? },
            _ => return misplaced(item, &describe(item), "a reflection block"),
        }
        Ok(())
    }
}

struct TextureBody {
    texture: Texture,
}

impl TextureBody {
    fn transform(&mut self, m: DAffine3) {
        let p = &mut self.texture.pigment;
        p.transform = p.transform.then(m);
    }
}

impl Sink for TextureBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        if let Some(m) = ev.transform_item(item)? {
            self.transform(m);
            return Ok(());
        }
        match &item.kind {
            ItemKind::Value(e) => match ev.eval(e)? {
                Value::Texture(t) => {
                    self.texture = (*t).clone();
                    Ok(())
                }
                other => error(format!("expected a texture, found {}", other.type_name()), e.span, "not a texture")
                    .map_err(|err| match other {
                        Value::Pigment(_) | Value::Colour(_) => {
                            err.with_help("a pigment goes in `pigment { }` inside the texture")
                        }
                        _ => err,
                    }),
            },
            ItemKind::Block(b) => match b.kw {
                Kw::Pigment => {
                    let base = self.texture.pigment.clone();
                    self.texture.pigment = ev.pigment(b, base)?;
                    Ok(())
                }
                Kw::Finish => {
                    self.texture.finish = ev.finish(b, &self.texture.finish.clone())?;
                    Ok(())
                }
                _ => misplaced(item, &describe(item), "a texture"),
            },
            _ => misplaced(item, &describe(item), "a texture"),
        }
    }
}

struct InteriorBody {
    interior: Interior,
}

impl Sink for InteriorBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match &item.kind {
            ItemKind::Value(e) => match ev.eval(e)? {
                Value::Interior(i) => {
                    self.interior = *i;
                    Ok(())
                }
                other => error(format!("expected an interior, found {}", other.type_name()), e.span, "not an interior"),
            },
            ItemKind::Setting(s) if s.kw == Kw::Ior => {
                let ior = ev.setting_float(s)?;
                if ior <= 0.0 {
                    return error("`ior` must be greater than 0", s.args[0].span, "not positive")
                        .map_err(|e| e.with_help("glass is about 1.5, water 1.33, diamond 2.4"));
                }
                self.interior.ior = ior;
                Ok(())
            }
            _ => misplaced(item, &describe(item), "an interior"),
        }
    }
}
