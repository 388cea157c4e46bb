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
use super::patterns::{PatternDraft, PatternUse};
use super::value::{MapValue, Value};
use super::{EvalResult, Evaluator, Sink, error};
use crate::diag::{Diagnostic, Span};
use crate::pattern::warp::Warp;
use crate::scene::graph::{
    Colour, Entries, Fade, Finish, Interior, Irid, MAX_PATTERN_DEPTH, MapOf, Mapped, Normal, Pattern, Pigment,
    Reflection, SlopeMap, Texture, Transform,
};
use crate::syntax::ast::{Block, Expr, ExprKind, Item, ItemKind, Setting};
use crate::syntax::keywords::{Kw, TransformOp};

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
        let mut sink = PigmentBody::new(base);
        self.run(&b.items, &mut sink)?;
        sink.finish(b.span)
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
        let mut sink = TextureBody::new((*self.default_texture).clone());
        self.run(&b.items, &mut sink)?;
        sink.finish(b.span)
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

    /// `irid { amount [thickness T] [turbulence U] }`: the amount is required.
    fn irid(&mut self, b: &Block) -> EvalResult<Irid> {
        let mut sink = IridBody { amount: None, irid: Irid::default() };
        self.run(&b.items, &mut sink)?;
        let Some(amount) = sink.amount else {
            return error("`irid { }` needs its amount", b.span, "no amount")
                .map_err(|e| e.with_help("write `irid { 0.25 thickness 0.5 }`: the amount comes first"));
        };
        Ok(Irid { amount, ..sink.irid })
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
            Kw::Normal => self.texture.normal = Some(ev.normal(b, self.texture.normal.clone())?),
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
    /// The pattern being written, if any (a patterned base pigment starts it).
    draft: PatternDraft,
    /// The base pigment's entries, kept unless new ones are written.
    entries: Option<Entries<Pigment>>,
    /// A block pattern's entries as written after its keyword.
    list: Option<Vec<Pigment>>,
    map: Option<MapOf<Pigment>>,
    /// The block pattern whose entries were just written, with how many it takes: a
    /// colour right after them is one entry too many.
    entries_just_read: Option<(Kw, usize)>,
    /// The pattern is an `image_map`: the image's colours, with no entries.
    image_map: bool,
    /// `quick_color red 0.9 green 0.6`: POV-Ray's old colour form, whose channel
    /// settings belong to the preview colour, not to the pigment.
    in_quick_colour: bool,
    /// The base pigment is `uv_mapping`ed, so transforms no longer move it (see
    /// [`PigmentBody::start_uv_mapping`]).
    sealed: bool,
}

impl PigmentBody {
    fn new(base: Pigment) -> PigmentBody {
        let mut body = PigmentBody {
            pigment: Pigment::default(),
            draft: PatternDraft::default(),
            entries: None,
            list: None,
            map: None,
            entries_just_read: None,
            image_map: false,
            in_quick_colour: false,
            sealed: false,
        };
        body.replace(base);
        body
    }

    /// Starts again from `p`, keeping nothing written before.
    fn replace(&mut self, p: Pigment) {
        (self.draft, self.entries) = match &p.pattern {
            Pattern::Mapped(m) => (PatternDraft::from_spec(&m.spec), Some(m.entries.clone())),
            Pattern::Solid(_) => (PatternDraft::default(), None),
        };
        self.list = None;
        self.map = None;
        self.image_map = matches!(&p.pattern, Pattern::Mapped(m) if m.is_image_map());
        self.sealed = p.uv_mapped;
        self.pigment = p;
    }

    fn transform(&mut self, m: DAffine3) {
        if !self.sealed {
            self.pigment.transform = self.pigment.transform.then(m);
        }
    }

    /// `uv_mapping`. POV-Ray reads it as a wrapper around the rest of its block: the
    /// pattern is evaluated at the surface coordinates with the transforms written after
    /// the keyword, and a transform applied to the wrapper from outside (`pigment {
    /// UvPigment scale 2 }`, an object's `scale`) changes nothing (measured). Pigments,
    /// normals and textures alike.
    fn start_uv_mapping(&mut self) {
        self.pigment.uv_mapped = true;
        self.pigment.transform = Transform::IDENTITY;
        self.sealed = false;
    }

    /// A warp applies after the transforms written before it, which therefore move into
    /// the pattern's warp list.
    fn warp(&mut self, w: Warp) {
        push_warp(&mut self.draft, &mut self.pigment.transform, w);
    }

    /// The pigment with its pattern and entries put together.
    fn finish(mut self, span: Span) -> EvalResult<Pigment> {
        self.draft.check()?;
        let Some(spec) = self.draft.spec() else { return Ok(self.pigment) };
        let entries = match spec.pattern.block_count() {
            _ if self.image_map => {
                if self.map.is_some() {
                    return error("an `image_map` takes no colour or pigment map", span, "image map with a map")
                        .map_err(|e| e.with_help("use `image_pattern { }` to pick from a map by the image's grey"));
                }
                Entries::List(Vec::new())
            }
            Some(n) => {
                let mut list = self.list.take().unwrap_or_else(|| match self.entries.take() {
                    Some(Entries::List(l)) => l,
                    _ => Vec::new(),
                });
                let defaults = block_defaults(&spec.pattern);
                while list.len() < n {
                    list.push(Pigment::solid(Colour::rgb(defaults[list.len() % defaults.len()])));
                }
                Entries::List(list)
            }
            None => match (self.map.take(), self.entries.take()) {
                (Some(m), _) | (None, Some(Entries::Map(m) | Entries::Average(m))) => entries_of_map(&spec, m, span)?,
                _ if spec.pattern == crate::pattern::patterns::Pattern::Average => {
                    return average_without_map(span, "pigment_map");
                }
                _ => Entries::Map(default_map(&spec.pattern)),
            },
        };
        let mapped = Mapped::new(spec, entries).or_else(|_| too_deep(span))?;
        self.pigment.pattern = Pattern::Mapped(Rc::new(mapped));
        Ok(self.pigment)
    }
}

/// A map's entries for `spec`: looked up by the pattern's value, or, for `average`,
/// all of them weighted by their values.
fn entries_of_map<T>(spec: &crate::pattern::spec::PatternSpec, map: MapOf<T>, span: Span) -> EvalResult<Entries<T>> {
    if spec.pattern != crate::pattern::patterns::Pattern::Average {
        return Ok(Entries::Map(map));
    }
    if map.iter().any(|(w, _)| *w < 0.0) || map.iter().map(|(w, _)| w).sum::<f64>() <= 0.0 {
        return error("the weights of an `average` map must not be negative, and not all 0", span, "bad weights")
            .map_err(|e| e.with_help("each entry's value is its weight: `[1 A] [2 B]` weighs B twice as much as A"));
    }
    Ok(Entries::Average(map))
}

fn average_without_map<T>(span: Span, map: &str) -> EvalResult<T> {
    error(format!("`average` needs a `{map}` of the entries to average"), span, "nothing to average")
        .map_err(|e| e.with_help("write the entries in a map after it: `average pigment_map { [1 A] [1 B] }`"))
}

/// Adds a warp to the pattern: it applies after the transforms written before it, which
/// therefore move from `transform` into the warp list.
fn push_warp(draft: &mut PatternDraft, transform: &mut Transform, w: Warp) {
    let before = std::mem::replace(transform, Transform::IDENTITY);
    if before != Transform::IDENTITY {
        draft.warps.push(Warp::Transform(before.matrix().inverse()));
    }
    draft.warps.push(w);
}

/// The map a continuous pattern uses without one: black to white, except for the six
/// patterns that POV-Ray 3.7 gives a map of their own. Their entries were read back from
/// POV-Ray's renders, pairing each pixel's colour with the pattern's value there (the same
/// pattern under a black-to-white map, written as 16-bit linear data).
fn default_map(p: &crate::pattern::patterns::Pattern) -> MapOf<Pigment> {
    use crate::pattern::fractals::FractalKind;
    use crate::pattern::patterns::Pattern as P;
    let entries: &[(f64, [f64; 3])] = match p {
        P::Agate { .. } => &DEFAULT_AGATE,
        P::Bozo => &DEFAULT_BOZO,
        P::Fractal(f) if f.kind == FractalKind::Mandel => &DEFAULT_MANDEL,
        P::Marble => &DEFAULT_MARBLE,
        P::Radial => &DEFAULT_RADIAL,
        P::Wood => &DEFAULT_WOOD,
        _ => &[(0.0, [0.0; 3]), (1.0, [1.0; 3])],
    };
    entries.iter().map(|&(v, c)| (v, Pigment::solid(Colour::rgb(DVec3::from_array(c))))).collect()
}

const CYAN: [f64; 3] = [0.0, 1.0, 1.0];
const MAGENTA: [f64; 3] = [1.0, 0.0, 1.0];
const YELLOW: [f64; 3] = [1.0, 1.0, 0.0];
/// Brown and white, smooth.
const DEFAULT_AGATE: [(f64, [f64; 3]); 6] = [
    (0.0, [1.0, 1.0, 1.0]),
    (0.5, [0.95, 0.75, 0.5]),
    (0.5, [0.9, 0.7, 0.5]),
    (0.6, [0.9, 0.7, 0.4]),
    (0.6, [1.0, 0.7, 0.4]),
    (1.0, [0.6, 0.3, 0.0]),
];
/// White, green, blue and red bands with sharp edges.
const DEFAULT_BOZO: [(f64, [f64; 3]); 8] = [
    (0.0, [1.0, 1.0, 1.0]),
    (0.4, [1.0, 1.0, 1.0]),
    (0.4, [0.0, 1.0, 0.0]),
    (0.6, [0.0, 1.0, 0.0]),
    (0.6, [0.0, 0.0, 1.0]),
    (0.8, [0.0, 0.0, 1.0]),
    (0.8, [1.0, 0.0, 0.0]),
    (1.0, [1.0, 0.0, 0.0]),
];
/// Black inside, then cyan, yellow, magenta and back to cyan close to the set.
const DEFAULT_MANDEL: [(f64, [f64; 3]); 6] =
    [(0.0, [0.0; 3]), (0.001, [0.0; 3]), (0.001, CYAN), (0.012, YELLOW), (0.015, MAGENTA), (0.1, CYAN)];
/// Pale to deep red, then black veins.
const DEFAULT_MARBLE: [(f64, [f64; 3]); 4] =
    [(0.0, [0.9, 0.8, 0.8]), (0.9, [0.9, 0.08, 0.08]), (0.9, [0.0; 3]), (1.0, [0.0; 3])];
/// Cyan, yellow, magenta and round to cyan again.
const DEFAULT_RADIAL: [(f64, [f64; 3]); 4] = [(0.0, CYAN), (0.333, YELLOW), (0.666, MAGENTA), (1.0, CYAN)];
/// Light and dark brown rings with sharp edges.
const DEFAULT_WOOD: [(f64, [f64; 3]); 4] =
    [(0.0, [0.666, 0.312, 0.2]), (0.6, [0.666, 0.312, 0.2]), (0.6, [0.4, 0.1333, 0.066]), (1.0, [0.4, 0.1333, 0.066])];

/// POV-Ray's default colours of the block patterns.
fn block_defaults(p: &crate::pattern::patterns::Pattern) -> &'static [DVec3] {
    use crate::pattern::patterns::Pattern as P;
    const BLUE: DVec3 = DVec3::new(0.0, 0.0, 1.0);
    const GREEN: DVec3 = DVec3::new(0.0, 1.0, 0.0);
    const RED: DVec3 = DVec3::new(1.0, 0.0, 0.0);
    const BRICK: [DVec3; 2] = [DVec3::new(0.5, 0.5, 0.5), DVec3::new(0.6, 0.15, 0.15)];
    const HEXAGON: [DVec3; 3] = [BLUE, GREEN, RED];
    const OTHERS: [DVec3; 6] =
        [BLUE, GREEN, RED, DVec3::new(1.0, 1.0, 0.0), DVec3::new(0.0, 1.0, 1.0), DVec3::new(1.0, 0.0, 1.0)];
    match p {
        P::Brick { .. } => &BRICK,
        P::Hexagon => &HEXAGON,
        _ => &OTHERS,
    }
}

fn too_deep<T>(span: Span) -> EvalResult<T> {
    error(format!("patterns nested more than {MAX_PATTERN_DEPTH} deep"), span, "one level too many")
}

/// A block pattern's entries: at most as many as the pattern has.
fn check_entry_count(pattern: Option<&crate::pattern::patterns::Pattern>, s: &Setting, given: usize) -> EvalResult<()> {
    let Some(n) = pattern.and_then(|p| p.block_count()) else {
        if let Some(extra) = s.args.get(s.args.len() - given) {
            return error(format!("`{}` takes no entries", s.kw.text()), extra.span, "unexpected value")
                .map_err(|e| e.with_help("a colour for a continuous pattern goes in a `color_map { }`"));
        }
        return Ok(());
    };
    if given > n {
        let extra = &s.args[s.args.len() - given + n];
        return error(
            format!("`{}` takes at most {n} entries, found {given}", s.kw.text()),
            extra.span,
            "one entry too many",
        );
    }
    Ok(())
}

impl Sink for PigmentBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        if let (Some((kw, n)), ItemKind::Value(e)) = (self.entries_just_read.take(), &item.kind) {
            return error(format!("`{}` takes at most {n} entries", kw.text()), e.span, "one entry too many")
                .map_err(|err| err.with_help("a colour after a block pattern's entries would replace the pattern"));
        }
        let in_quick_colour = std::mem::take(&mut self.in_quick_colour);
        if let ItemKind::Setting(s) = &item.kind
            && in_quick_colour
            && channel(s.kw).is_some()
        {
            ev.setting_float(s)?;
            self.in_quick_colour = true;
            return Ok(());
        }
        if let Some(m) = ev.transform_item(item)? {
            self.transform(m);
            return Ok(());
        }
        match &item.kind {
            ItemKind::Value(e) => {
                match ev.eval(e)? {
                    // A declared pigment replaces the whole pigment.
                    Value::Pigment(p) => self.replace((*p).clone()),
                    // `function { ... }`: the pattern is the function's value.
                    Value::Function(f) => {
                        self.draft.pattern = Some(function_pattern(&f, e.span)?);
                        self.draft.at = Some(e.span);
                    }
                    // A colour replaces the pattern; transforms are kept.
                    v => {
                        if let Value::Float(f) = v {
                            ev.warn(float_colour_warning(f, e.span));
                        }
                        let c = ev.colour_of(&v, e.span)?;
                        finite(&c.to_array(), e.span)?;
                        let transform = self.pigment.transform.clone();
                        let uv_mapped = self.pigment.uv_mapped;
                        self.replace(Pigment { pattern: Pattern::Solid(c), transform, uv_mapped });
                    }
                }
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
            ItemKind::Setting(s) if s.kw == Kw::UvMapping => {
                ev.no_args(s)?;
                self.start_uv_mapping();
                Ok(())
            }
            ItemKind::Setting(s) if matches!(s.kw, Kw::QuickColor | Kw::QuickColour) => {
                // Only for quick previews; it never changes a full render.
                if s.args.is_empty() {
                    self.in_quick_colour = true;
                    return Ok(());
                }
                ev.eval_colour(ev.one_arg(s)?).map(|_| ())
            }
            ItemKind::Setting(s) => {
                let Some(rest) = ev.pattern_setting(&mut self.draft, s, PatternUse::Pigment)? else {
                    return misplaced(item, &describe(item), "a pigment");
                };
                if ev_is_pattern_keyword(&self.draft, s) {
                    self.image_map = false;
                    check_entry_count(self.draft.pattern.as_ref(), s, rest.len())?;
                    if !rest.is_empty() {
                        let mut list = Vec::with_capacity(rest.len());
                        for e in rest {
                            list.push(ev.pigment_entry(e)?);
                        }
                        let full = self.draft.pattern.as_ref().and_then(|p| p.block_count());
                        if full == Some(list.len()) {
                            self.entries_just_read = full.map(|n| (s.kw, n));
                        }
                        self.list = Some(list);
                    }
                }
                Ok(())
            }
            ItemKind::Block(b) => match b.kw {
                Kw::Slope | Kw::PigmentPattern => ev.pattern_block(&mut self.draft, b),
                Kw::Object => {
                    let items = ev.object_pattern(&mut self.draft, b)?;
                    if !items.is_empty() {
                        self.list = Some(ev.item_entries(items, Kw::Pigment, Evaluator::pigment_entry, |ev, b| {
                            ev.pigment(b, Pigment::default())
                        })?);
                    }
                    Ok(())
                }
                Kw::Warp => {
                    let w = ev.warp_block(b)?;
                    self.warp(w);
                    Ok(())
                }
                Kw::ColorMap | Kw::ColourMap => {
                    self.map = Some(ev.colour_map(b)?);
                    Ok(())
                }
                Kw::PigmentMap => {
                    self.map = Some(ev.weighted_if(self.draft.is_average(), |ev| ev.pigment_map(b))?);
                    Ok(())
                }
                Kw::ImageMap | Kw::ImagePattern => {
                    ev.image_pattern(&mut self.draft, b)?;
                    self.image_map = b.kw == Kw::ImageMap;
                    self.list = None;
                    Ok(())
                }
                _ => misplaced(item, &describe(item), "a pigment"),
            },
            _ => misplaced(item, &describe(item), "a pigment"),
        }
    }
}

/// A function of x, y and z as a pattern.
fn function_pattern(
    f: &std::sync::Arc<crate::function::Function>,
    span: Span,
) -> EvalResult<crate::pattern::patterns::Pattern> {
    if f.arity != 3 {
        return error(
            format!("a function pattern takes x, y and z, and this function takes {}", f.arity),
            span,
            "not a function of x, y, z",
        );
    }
    let f = f.clone();
    let value = move |p: glam::DVec3| f.eval(&[p.x, p.y, p.z]);
    let value = crate::pattern::patterns::PointClosure(std::sync::Arc::new(value));
    Ok(crate::pattern::patterns::Pattern::Function(value))
}

/// Whether `s` is the pattern keyword just read into `draft` (not a modifier).
fn ev_is_pattern_keyword(draft: &PatternDraft, s: &Setting) -> bool {
    draft.at == Some(s.keyword_span)
}

impl Evaluator<'_> {
    /// Runs `read` with the map's values taken as weights if `weights` (an `average`).
    fn weighted_if<T>(&mut self, weights: bool, read: impl FnOnce(&mut Self) -> EvalResult<T>) -> EvalResult<T> {
        let outer = std::mem::replace(&mut self.map_weights, weights);
        let result = read(self);
        self.map_weights = outer;
        result
    }

    /// `pigment_map { [v pigment items] ... }`.
    fn pigment_map(&mut self, b: &Block) -> EvalResult<MapOf<Pigment>> {
        let declared = |m: &MapValue| if let MapValue::Pigments(p) = m { Some(p.clone()) } else { None };
        self.read_map(b, "pigment map", declared, |ev, items, span| {
            let mut sink = PigmentBody::new(Pigment::default());
            ev.run(items, &mut sink)?;
            sink.finish(span)
        })
    }

    /// `normal { ... }` edited from `base`.
    pub(crate) fn normal(&mut self, b: &Block, base: Option<Rc<Normal>>) -> EvalResult<Rc<Normal>> {
        let mut sink = NormalBody::new(base.as_deref().cloned());
        self.run(&b.items, &mut sink)?;
        let pov = self.out.dialect == Some(super::Dialect::Pov);
        sink.finish(b.span, pov).map(Rc::new)
    }

    /// `normal_map { [v normal items] ... }`.
    fn normal_map(&mut self, b: &Block) -> EvalResult<MapOf<Normal>> {
        let declared = |m: &MapValue| if let MapValue::Normals(n) = m { Some(n.clone()) } else { None };
        self.read_map(b, "normal map", declared, |ev, items, span| {
            let mut sink = NormalBody::new(None);
            ev.run(items, &mut sink)?;
            let pov = ev.out.dialect == Some(super::Dialect::Pov);
            sink.finish(span, pov)
        })
    }

    /// `texture_map { [v texture items] ... }`.
    fn texture_map(&mut self, b: &Block) -> EvalResult<MapOf<Rc<Texture>>> {
        let declared = |m: &MapValue| if let MapValue::Textures(t) = m { Some(t.clone()) } else { None };
        self.read_map(b, "texture map", declared, |ev, items, span| {
            let mut sink = TextureBody::new((*ev.default_texture).clone());
            ev.run(items, &mut sink)?;
            sink.finish(span).map(Rc::new)
        })
    }

    /// A map block of `what`s: its entries, each read by `entry`, or a declared map of
    /// the right kind (which `declared` picks out) written inside it.
    fn read_map<T>(
        &mut self,
        b: &Block,
        what: &str,
        declared: impl Fn(&MapValue) -> Option<MapOf<T>>,
        mut entry: impl FnMut(&mut Evaluator<'_>, &[Item], Span) -> EvalResult<T>,
    ) -> EvalResult<MapOf<T>> {
        let mut given = None;
        let read = self.map_entries_or_declared(b, &mut given, |ev, e, span| entry(ev, &e.items, span))?;
        if let Some(Value::Map(m)) = given {
            return declared(&m).map_or_else(
                || error(format!("expected a {what}, found {}", m.name()), b.span, format!("not a {what}")),
                Ok,
            );
        }
        Ok(read.into())
    }

    /// A declared map: `#declare M = color_map { ... }`. Its values are checked where
    /// it is used, since an `average` takes them as weights of any size and order.
    pub(crate) fn map_value(&mut self, b: &Block) -> EvalResult<Value> {
        let m = self.weighted_if(true, |ev| {
            Ok(match b.kw {
                Kw::ColorMap | Kw::ColourMap => MapValue::Pigments(ev.colour_map(b)?),
                Kw::PigmentMap => MapValue::Pigments(ev.pigment_map(b)?),
                Kw::NormalMap => MapValue::Normals(ev.normal_map(b)?),
                Kw::TextureMap => MapValue::Textures(ev.texture_map(b)?),
                _ => MapValue::Slopes(ev.slope_map(b)?),
            })
        })?;
        Ok(Value::Map(Rc::new(m)))
    }

    /// A normal from a value or a `normal { }` block: a block pattern's entries.
    fn normal_entry(&mut self, e: &Expr) -> EvalResult<Normal> {
        if let ExprKind::Block(b) = &e.kind
            && b.kw == Kw::Normal
        {
            return self.normal(b, None).map(|n| (*n).clone());
        }
        match self.eval(e)? {
            Value::Normal(n) => Ok((*n).clone()),
            v => error(format!("expected a normal, found {}", v.type_name()), e.span, "not a normal"),
        }
    }

    /// `tiles { TEXTURE... tile2 TEXTURE... }`: POV-Ray's old form of `checker`, with the
    /// textures before `tile2` (layered, later ones on top) in one set of squares and those
    /// after it in the other.
    fn tiles(&mut self, b: &Block) -> EvalResult<[Rc<Texture>; 2]> {
        let mut sides: [Option<Rc<Texture>>; 2] = [None, None];
        let mut side = 0;
        for item in &b.items {
            match &item.kind {
                ItemKind::Setting(s) if s.kw == Kw::Tile2 && side == 0 => side = 1,
                ItemKind::Block(t) if t.kw == Kw::Texture => {
                    let mut top = self.texture(t)?;
                    if let Some(below) = sides[side].take() {
                        if top.under.is_some() {
                            return error(
                                "a tile's layered texture cannot go over another layer",
                                t.span,
                                "layered twice",
                            )
                            .map_err(|e| e.with_help("write each layer as its own `texture { }`"));
                        }
                        top.under = Some(below);
                    }
                    sides[side] = Some(Rc::new(top));
                }
                _ => return misplaced(item, &describe(item), "`tiles { }`, which holds textures and `tile2`"),
            }
        }
        match sides {
            [Some(a), Some(b)] => Ok([a, b]),
            _ => error("`tiles { }` needs a texture, `tile2`, and another texture", b.span, "a tile missing")
                .map_err(|e| e.with_help("write `tiles { texture { A } tile2 texture { B } }`")),
        }
    }

    /// A block pattern's entries written as items of its block (`object { Shape A, B }`):
    /// each a value, or a block of the entries' own kind.
    fn item_entries<T>(
        &mut self,
        items: &[Item],
        kind: Kw,
        of_value: fn(&mut Self, &Expr) -> EvalResult<T>,
        of_block: fn(&mut Self, &Block) -> EvalResult<T>,
    ) -> EvalResult<Vec<T>> {
        let entry = |ev: &mut Self, item: &Item| match &item.kind {
            ItemKind::Value(e) => of_value(ev, e),
            ItemKind::Block(b) if b.kw == kind => of_block(ev, b),
            _ => misplaced(item, &describe(item), "the `object` pattern's entries"),
        };
        items.iter().map(|item| entry(self, item)).collect()
    }

    /// A texture from a value or a `texture { }` block: a block pattern's entries.
    fn texture_entry(&mut self, e: &Expr) -> EvalResult<Rc<Texture>> {
        if let ExprKind::Block(b) = &e.kind
            && b.kw == Kw::Texture
        {
            return self.texture(b).map(Rc::new);
        }
        match self.eval(e)? {
            Value::Texture(t) => Ok(t),
            v => error(format!("expected a texture, found {}", v.type_name()), e.span, "not a texture"),
        }
    }
}

struct NormalBody {
    normal: Option<Normal>,
    draft: PatternDraft,
    amount: Option<f64>,
    accuracy: Option<f64>,
    slope_map: Option<SlopeMap>,
    list: Option<Vec<Normal>>,
    map: Option<MapOf<Normal>>,
    transform: Transform,
    uv_mapped: bool,
    /// The base normal is `uv_mapping`ed (see [`PigmentBody::start_uv_mapping`]).
    sealed: bool,
}

impl NormalBody {
    fn new(base: Option<Normal>) -> NormalBody {
        let mut body = NormalBody {
            normal: None,
            draft: PatternDraft::default(),
            amount: None,
            accuracy: None,
            slope_map: None,
            list: None,
            map: None,
            transform: Transform::IDENTITY,
            uv_mapped: false,
            sealed: false,
        };
        if let Some(n) = base {
            body.replace(n);
        }
        body
    }

    fn replace(&mut self, n: Normal) {
        self.draft = PatternDraft::from_spec(&n.spec);
        self.amount = Some(n.amount);
        self.accuracy = Some(n.accuracy);
        self.slope_map = n.slope_map.clone();
        self.list = None;
        self.map = None;
        self.transform = n.transform.clone();
        self.uv_mapped = n.uv_mapped;
        self.sealed = n.uv_mapped;
        self.normal = Some(n);
    }

    /// `pov`: a normal without a pattern is POV-Ray's, tilting nothing; in a `.scn` scene it
    /// is an error, since it is almost always a pattern left out.
    fn finish(self, span: Span, pov: bool) -> EvalResult<Normal> {
        let base = self.normal;
        self.draft.check()?;
        let Some(spec) = self.draft.spec() else {
            return match base {
                Some(mut n) => {
                    n.transform = self.transform;
                    n.uv_mapped = self.uv_mapped;
                    Ok(n)
                }
                None if !pov => error("this `normal { }` names no pattern", span, "no pattern")
                    .map_err(|e| e.with_help("write a pattern and its depth, such as `normal { bumps 0.5 }`")),
                // As in POV-Ray: no tilt, but the settings stay for a normal built on this
                // one (`#default { normal { bump_size 1.5 } }`).
                None => Ok(Normal {
                    spec: crate::pattern::spec::PatternSpec::new(crate::pattern::patterns::Pattern::Plain),
                    amount: self.amount.unwrap_or(crate::pattern::normals::DEFAULT_AMOUNT),
                    accuracy: self.accuracy.unwrap_or(crate::pattern::normals::DEFAULT_ACCURACY),
                    slope_map: self.slope_map,
                    entries: None,
                    transform: self.transform,
                    uv_mapped: self.uv_mapped,
                }),
            };
        };
        let entries = match (self.list, self.map) {
            (Some(list), _) => Some(Entries::List(list)),
            (None, Some(map)) => Some(entries_of_map(&spec, map, span)?),
            (None, None) if spec.pattern == crate::pattern::patterns::Pattern::Average => {
                return average_without_map(span, "normal_map");
            }
            (None, None) => base.as_ref().and_then(|b| b.entries.as_ref()).map(|m| m.entries.clone()),
        };
        let entries = match entries {
            Some(e) => Some(Rc::new(Mapped::new(spec.clone(), e).or_else(|_| too_deep(span))?)),
            None => None,
        };
        Ok(Normal {
            spec,
            amount: self.amount.unwrap_or(crate::pattern::normals::DEFAULT_AMOUNT),
            accuracy: self.accuracy.unwrap_or(crate::pattern::normals::DEFAULT_ACCURACY),
            slope_map: self.slope_map,
            entries,
            transform: self.transform,
            uv_mapped: self.uv_mapped,
        })
    }
}

impl Sink for NormalBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        if let Some(m) = ev.transform_item(item)? {
            if !self.sealed {
                self.transform = self.transform.then(m);
            }
            return Ok(());
        }
        match &item.kind {
            ItemKind::Value(e) => match ev.eval(e)? {
                Value::Normal(n) => {
                    self.replace((*n).clone());
                    Ok(())
                }
                // `onion 0.6`: the depth after a pattern that takes no values of its own.
                Value::Float(f) if self.draft.pattern.is_some() => {
                    super::expr::finite(&[f], e.span)?;
                    self.amount = Some(f);
                    Ok(())
                }
                other => error(format!("expected a normal, found {}", other.type_name()), e.span, "not a normal")
                    .map_err(|err| match other {
                        Value::Float(_) => err.with_help("a depth follows the pattern: `normal { bumps 0.5 }`"),
                        _ => err,
                    }),
            },
            ItemKind::Setting(s) if s.kw == Kw::UvMapping => {
                ev.no_args(s)?;
                (self.uv_mapped, self.sealed, self.transform) = (true, false, Transform::IDENTITY);
                Ok(())
            }
            ItemKind::Setting(s) if matches!(s.kw, Kw::BumpSize | Kw::Accuracy | Kw::NoBumpScale) => {
                match s.kw {
                    Kw::BumpSize => self.amount = Some(ev.setting_float(s)?),
                    Kw::Accuracy => self.accuracy = Some(ev.setting_float(s)?),
                    _ => {
                        ev.flag(s)?;
                    }
                }
                Ok(())
            }
            ItemKind::Setting(s) => {
                let Some(rest) = ev.pattern_setting(&mut self.draft, s, PatternUse::Normal)? else {
                    return misplaced(item, &describe(item), "a normal");
                };
                if !ev_is_pattern_keyword(&self.draft, s) {
                    return Ok(());
                }
                let block = self.draft.pattern.as_ref().and_then(|p| p.block_count());
                match (block, rest) {
                    (_, []) => {}
                    (None, [amount]) => self.amount = Some(ev.eval_float(amount)?),
                    (None, [_, extra, ..]) => {
                        return error(format!("`{}` takes one depth", s.kw.text()), extra.span, "unexpected value");
                    }
                    (Some(_), rest) => {
                        // `checker 0.5`: a block pattern with a depth but no entries.
                        if let [one] = rest
                            && !matches!(one.kind, ExprKind::Block(_))
                            && let Value::Float(f) = ev.eval(one)?
                        {
                            self.amount = Some(f);
                            return Ok(());
                        }
                        check_entry_count(self.draft.pattern.as_ref(), s, rest.len())?;
                        let mut list = Vec::with_capacity(rest.len());
                        for e in rest {
                            list.push(ev.normal_entry(e)?);
                        }
                        self.list = Some(list);
                    }
                }
                Ok(())
            }
            ItemKind::Block(b) => match b.kw {
                Kw::Slope | Kw::PigmentPattern => ev.pattern_block(&mut self.draft, b),
                Kw::Object => {
                    let items = ev.object_pattern(&mut self.draft, b)?;
                    if !items.is_empty() {
                        self.list = Some(ev.item_entries(items, Kw::Normal, Evaluator::normal_entry, |ev, b| {
                            ev.normal(b, None).map(|n| (*n).clone())
                        })?);
                    }
                    Ok(())
                }
                Kw::Warp => {
                    let w = ev.warp_block(b)?;
                    push_warp(&mut self.draft, &mut self.transform, w);
                    Ok(())
                }
                Kw::SlopeMap => {
                    self.slope_map = Some(ev.slope_map(b)?);
                    Ok(())
                }
                Kw::NormalMap => {
                    self.map = Some(ev.weighted_if(self.draft.is_average(), |ev| ev.normal_map(b))?);
                    Ok(())
                }
                Kw::BumpMap | Kw::ImagePattern => {
                    let bump_size = ev.image_pattern(&mut self.draft, b)?;
                    if b.kw == Kw::BumpMap {
                        self.amount = Some(bump_size.unwrap_or(crate::pattern::image::DEFAULT_BUMP_SIZE));
                    }
                    self.list = None;
                    Ok(())
                }
                _ => misplaced(item, &describe(item), "a normal"),
            },
            _ => misplaced(item, &describe(item), "a normal"),
        }
    }
}

pub(super) fn channel(kw: Kw) -> Option<usize> {
    match kw {
        Kw::Red => Some(0),
        Kw::Green => Some(1),
        Kw::Blue => Some(2),
        Kw::Filter => Some(3),
        Kw::Transmit => Some(4),
        _ => None,
    }
}

pub(super) fn set_channel(c: &mut Colour, kw: Kw, v: f64) {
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
            ItemKind::Block(b) if b.kw == Kw::Irid => {
                self.unchanged = None;
                self.finish.irid = ev.irid(b)?;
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
            Kw::ConserveEnergy => f.conserve_energy = ev.flag(s)?,
            Kw::Crand => f.crand = ev.setting_float(s)?,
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

/// The items of an `irid { }` block: the amount as a bare value, then settings.
struct IridBody {
    amount: Option<f64>,
    irid: Irid,
}

impl Sink for IridBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        if let ItemKind::Value(e) = &item.kind
            && self.amount.is_none()
        {
            self.amount = Some(ev.eval_float_named(e, "iridescence amount")?);
            return Ok(());
        }
        let ItemKind::Setting(s) = &item.kind else {
            return misplaced(item, &describe(item), "an irid block");
        };
        let slot = match s.kw {
            Kw::Thickness => &mut self.irid.thickness,
            Kw::Turbulence => &mut self.irid.turbulence,
            _ => return misplaced(item, &describe(item), "an irid block"),
        };
        let v = ev.setting_float(s)?;
        if v < 0.0 {
            return error(format!("`{}` cannot be negative", s.kw.text()), s.args[0].span, "below 0")
                .map_err(|e| e.with_help("the film's thickness and its variation are 0 or more"));
        }
        *slot = v;
        Ok(())
    }
}

struct TextureBody {
    texture: Texture,
    /// A pattern of textures: `texture_map` or a block pattern of textures.
    draft: PatternDraft,
    list: Option<Vec<Rc<Texture>>>,
    map: Option<MapOf<Rc<Texture>>>,
    /// The transforms written so far, for a pattern of textures.
    transform: Transform,
    /// The base texture is `uv_mapping`ed (see [`PigmentBody::start_uv_mapping`]).
    sealed: bool,
}

impl TextureBody {
    fn new(base: Texture) -> TextureBody {
        let mut body = TextureBody {
            texture: base.clone(),
            draft: PatternDraft::default(),
            list: None,
            map: None,
            transform: Transform::IDENTITY,
            sealed: false,
        };
        body.replace(base);
        body
    }

    fn replace(&mut self, t: Texture) {
        self.draft = PatternDraft::default();
        self.list = None;
        self.map = None;
        self.transform = Transform::IDENTITY;
        if let Some((m, transform)) = &t.mapped {
            self.draft = PatternDraft::from_spec(&m.spec);
            self.transform = transform.clone();
            match &m.entries {
                Entries::Map(e) | Entries::Average(e) => self.map = Some(e.clone()),
                Entries::List(l) => self.list = Some(l.clone()),
            }
        }
        self.sealed = t.uv_mapped;
        self.texture = t;
    }

    fn transform(&mut self, m: DAffine3) {
        if !self.sealed {
            self.texture.transform_by(m);
            self.transform = self.transform.then(m);
        }
    }

    fn finish(mut self, span: Span) -> EvalResult<Texture> {
        self.draft.check()?;
        let Some(spec) = self.draft.spec() else {
            if self.map.is_some() {
                return error("this `texture_map` has no pattern to follow", span, "no pattern").map_err(|e| {
                    e.with_help("write a pattern before the map, such as `gradient x texture_map { ... }`")
                });
            }
            return Ok(self.texture);
        };
        let material_map = matches!(spec.pattern, crate::pattern::patterns::Pattern::Image(_));
        let entries = match (spec.pattern.block_count(), self.list.take(), self.map.take()) {
            (Some(n), Some(list), _) if list.len() == n => Entries::List(list),
            // A material_map's image picks its textures by index.
            (None, Some(list), None) if material_map => Entries::List(list),
            (None, _, Some(map)) => entries_of_map(&spec, map, span)?,
            (Some(n), _, _) => {
                return error(format!("this pattern of textures needs {n} textures"), span, "textures missing")
                    .map_err(|e| e.with_help("write them after the pattern: `checker texture { A } texture { B }`"));
            }
            (None, _, None) => {
                return error("this texture's pattern has no `texture_map`", span, "no texture map").map_err(|e| {
                    e.with_help("a pattern in a texture picks textures: add `texture_map { [0 T1] [1 T2] }`")
                });
            }
        };
        let mapped = Mapped::new(spec, entries).or_else(|_| too_deep(span))?;
        self.texture.mapped = Some((Rc::new(mapped), self.transform));
        Ok(self.texture)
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
                    self.replace((*t).clone());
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
            ItemKind::Setting(s) if s.kw == Kw::UvMapping => {
                ev.no_args(s)?;
                (self.texture.uv_mapped, self.sealed) = (true, false);
                Ok(())
            }
            ItemKind::Setting(s) => {
                let Some(rest) = ev.pattern_setting(&mut self.draft, s, PatternUse::Texture)? else {
                    return misplaced(item, &describe(item), "a texture");
                };
                if ev_is_pattern_keyword(&self.draft, s) {
                    check_entry_count(self.draft.pattern.as_ref(), s, rest.len())?;
                    if !rest.is_empty() {
                        let mut list = Vec::with_capacity(rest.len());
                        for e in rest {
                            list.push(ev.texture_entry(e)?);
                        }
                        self.list = Some(list);
                    }
                }
                Ok(())
            }
            ItemKind::Block(b) => match b.kw {
                Kw::Tiles => {
                    let [first, second] = ev.tiles(b)?;
                    self.draft.pattern = Some(crate::pattern::patterns::Pattern::Checker);
                    self.draft.at = Some(b.keyword);
                    // Measured: the first tile takes the squares of checker's second entry.
                    self.list = Some(vec![second, first]);
                    Ok(())
                }
                Kw::Slope | Kw::PigmentPattern => ev.pattern_block(&mut self.draft, b),
                Kw::Object => {
                    let items = ev.object_pattern(&mut self.draft, b)?;
                    if !items.is_empty() {
                        self.list = Some(ev.item_entries(items, Kw::Texture, Evaluator::texture_entry, |ev, b| {
                            ev.texture(b).map(Rc::new)
                        })?);
                    }
                    Ok(())
                }
                Kw::Pigment => {
                    let base = self.texture.pigment.clone();
                    self.texture.pigment = ev.pigment(b, base)?;
                    Ok(())
                }
                Kw::Finish => {
                    self.texture.finish = ev.finish(b, &self.texture.finish.clone())?;
                    Ok(())
                }
                Kw::Normal => {
                    self.texture.normal = Some(ev.normal(b, self.texture.normal.clone())?);
                    Ok(())
                }
                Kw::TextureMap => {
                    self.map = Some(ev.weighted_if(self.draft.is_average(), |ev| ev.texture_map(b))?);
                    Ok(())
                }
                Kw::ImagePattern => {
                    ev.image_pattern(&mut self.draft, b)?;
                    self.list = None;
                    Ok(())
                }
                Kw::MaterialMap => {
                    let (map, textures, transform) = ev.material_map(b)?;
                    self.draft.pattern = Some(crate::pattern::patterns::Pattern::Image(map));
                    self.draft.at = Some(b.keyword);
                    self.list = Some(textures);
                    self.map = None;
                    self.transform = self.transform.then(transform);
                    Ok(())
                }
                Kw::Warp => {
                    let w = ev.warp_block(b)?;
                    push_warp(&mut self.draft, &mut self.transform, w);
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
            ItemKind::Setting(s)
                if matches!(s.kw, Kw::FadeDistance | Kw::FadePower | Kw::FadeColor | Kw::FadeColour) =>
            {
                let fade = self.interior.fade.get_or_insert(Fade { distance: 0.0, power: 0.0, colour: DVec3::ZERO });
                match s.kw {
                    Kw::FadeDistance => fade.distance = ev.setting_float(s)?,
                    Kw::FadePower => fade.power = ev.setting_float(s)?,
                    _ => fade.colour = ev.eval_colour(ev.one_arg(s)?)?.rgb,
                }
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::Ior => {
                let ior = ev.setting_float(s)?;
                if ior <= 0.0 {
                    return error("`ior` must be greater than 0", s.args[0].span, "not positive")
                        .map_err(|e| e.with_help("glass is about 1.5, water 1.33, diamond 2.4"));
                }
                self.interior.ior = ior;
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::Dispersion => {
                let d = ev.setting_float(s)?;
                if d <= 0.0 {
                    return error("`dispersion` must be greater than 0", s.args[0].span, "not positive")
                        .map_err(|e| e.with_help("1 is no dispersion; 1.01 to 1.1 give a prismatic fringe"));
                }
                self.interior.dispersion = d;
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::DispersionSamples => {
                let n = ev.setting_float(s)?;
                if !(2.0..=1000.0).contains(&n) {
                    return error("`dispersion_samples` takes 2 to 1000 bands", s.args[0].span, "out of range")
                        .map_err(|e| e.with_help("the default is 7; more bands give a smoother spectrum"));
                }
                self.interior.dispersion_samples = n as u32;
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::Caustics => {
                let c = ev.setting_float(s)?;
                if c < 0.0 {
                    return error("`caustics` cannot be negative", s.args[0].span, "below 0")
                        .map_err(|e| e.with_help("0 turns faked caustics off; about 0.5 to 1 gives a bright spot"));
                }
                self.interior.caustics = c;
                Ok(())
            }
            _ => misplaced(item, &describe(item), "an interior"),
        }
    }
}

impl Evaluator<'_> {
    /// `material { [Name] texture { } ... interior { } transforms }`: several textures
    /// are layers, as on an object.
    pub(crate) fn material(&mut self, b: &Block) -> EvalResult<super::value::Material> {
        let mut sink = MaterialBody { material: Default::default() };
        self.run(&b.items, &mut sink)?;
        Ok(sink.material)
    }
}

struct MaterialBody {
    material: super::value::Material,
}

impl Sink for MaterialBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        if let Some(m) = ev.transform_item(item)? {
            if let Some(t) = &mut self.material.texture {
                t.move_by(m);
            }
            return Ok(());
        }
        match &item.kind {
            ItemKind::Value(e) => match ev.eval(e)? {
                Value::Material(m) => {
                    self.material = (*m).clone();
                    Ok(())
                }
                other => error(format!("expected a material, found {}", other.type_name()), e.span, "not a material"),
            },
            ItemKind::Block(b) if b.kw == Kw::Texture => {
                let mut top = ev.texture(b)?;
                top.under = self.material.texture.take().map(Rc::new);
                self.material.texture = Some(top);
                Ok(())
            }
            ItemKind::Block(b) if b.kw == Kw::Interior => {
                let base = self.material.interior.unwrap_or_default();
                self.material.interior = Some(ev.interior(b, base)?);
                Ok(())
            }
            _ => misplaced(item, &describe(item), "a material"),
        }
    }
}
