//! The contexts items run in at the outside: the top level of a scene and a macro used
//! as a value; and the shared "this cannot appear here" diagnostics every body uses.

use super::value::Value;
use super::{EvalResult, Evaluator, Sink, Stop, error};
use crate::diag::Diagnostic;
use crate::syntax::ast::{Item, ItemKind};
use crate::syntax::keywords::{BlockClass, Kw};

/// The top level of a scene (or of an included file run there).
pub(crate) struct SceneItems;

impl Sink for SceneItems {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match &item.kind {
            ItemKind::Block(b) => match b.kw {
                Kw::Camera => {
                    ev.out.camera = Some(ev.camera(b)?);
                    Ok(())
                }
                Kw::Background => ev.background(b),
                Kw::Fog => ev.fog(b),
                Kw::Rainbow => ev.rainbow(b),
                Kw::SkySphere => ev.sky_sphere(b),
                Kw::GlobalSettings => ev.global_settings(b),
                kw if kw.is_object() => {
                    let mut node = ev.object(b)?;
                    ev.give_default_texture(&mut node);
                    ev.sink.object(node).map_err(Stop::from)
                }
                kw => misplaced(item, &format!("`{}`", kw.text()), "a scene's top level"),
            },
            ItemKind::Value(e) => {
                let v = ev.eval(e)?;
                let hint = match v {
                    Value::Object(_) => format!("place it with `object {{ {} }}`", ev.source_text(e.span)),
                    _ => "a value on its own does nothing here; did you mean to `#declare` it?".into(),
                };
                Err(Diagnostic::error(
                    "rayscene::misplaced",
                    format!("{} on its own is not a scene item", capitalised(&v.type_name())),
                    e.span,
                )
                .with_label("not a scene item")
                .with_help(hint)
                .into())
            }
            _ => misplaced(item, &describe(item), "a scene's top level"),
        }
    }
}

/// Collects the single value a macro produces when called in an expression.
#[derive(Default)]
pub(crate) struct ValueSink {
    pub value: Option<Value>,
    /// A `;` came right after the value.
    pub ended: bool,
}

impl Sink for ValueSink {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        let v = match &item.kind {
            ItemKind::Value(e) => ev.eval(e)?,
            ItemKind::Block(b) => ev.block_value(b)?,
            _ => return misplaced(item, &describe(item), "a macro used as a value"),
        };
        if self.value.is_some() {
            return error("a macro used as a value produced a second value", item.span, "one value too many");
        }
        self.value = Some(v);
        Ok(())
    }

    fn value_end(&mut self) {
        self.ended = self.value.is_some();
    }
}

/// "`phong` cannot appear in a union body", with a hint where it belongs.
pub(crate) fn misplaced<T>(item: &Item, what: &str, context: &str) -> EvalResult<T> {
    if let Some(kw) = keyword_of(item)
        && kw.info().unsupported
    {
        let span = match &item.kind {
            ItemKind::Block(b) => b.keyword,
            ItemKind::Setting(s) => s.keyword_span,
            _ => item.span,
        };
        return Err(crate::syntax::unsupported(kw.text(), span).into());
    }
    let mut d = Diagnostic::error("rayscene::misplaced", format!("{what} cannot appear in {context}"), item.span)
        .with_label("not allowed here");
    // A help naming the very context it was refused in would contradict the error.
    if let Some(home) = home_of(item).filter(|&home| home != context) {
        d = d.with_help(format!("{what} belongs inside {home}"));
    }
    Err(d.into())
}

pub(crate) fn describe(item: &Item) -> String {
    match &item.kind {
        ItemKind::Setting(s) => format!("`{}`", s.kw.text()),
        ItemKind::Block(b) => format!("`{}`", b.kw.text()),
        ItemKind::Transform(op, _) => format!("`{}`", op.text()),
        ItemKind::MapEntry(_) => "a map entry".into(),
        ItemKind::Value(_) => "a value".into(),
        ItemKind::Default(_) => "`#default`".into(),
        _ => "this".into(),
    }
}

fn keyword_of(item: &Item) -> Option<Kw> {
    match &item.kind {
        ItemKind::Setting(s) => Some(s.kw),
        ItemKind::Block(b) => Some(b.kw),
        _ => None,
    }
}

/// Where a misplaced item belongs, for the help line: from the keyword table.
fn home_of(item: &Item) -> Option<&'static str> {
    match &item.kind {
        ItemKind::Transform(..) => Some("an object, a pigment or a texture"),
        ItemKind::MapEntry(_) => Some("a map such as `color_map { }`"),
        _ => {
            let kw = keyword_of(item)?;
            if kw.info().block == Some(BlockClass::Object) {
                return None;
            }
            let home = kw.info().home;
            (!home.is_empty()).then_some(home)
        }
    }
}

/// "a float" to "A float", for the start of a message.
pub(crate) fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next().map(|f| f.to_uppercase().chain(c).collect()).unwrap_or_default()
}
