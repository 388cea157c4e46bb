//! `bicubic_patch { type 0|1 [flatness F] [u_steps U] [v_steps V] P1, ..., P16 }`.
//!
//! The patch settings may come in any order before, between or after the sixteen
//! control points; every other item is an object modifier, applied in order. The shape
//! is built when the body ends.

use std::sync::Arc;

use glam::{DAffine3, DVec2, DVec3};

use super::value::Value;
use super::{EvalResult, Evaluator, Sink, Stop, error};
use crate::diag::{Diagnostic, Span};
use crate::geometry::Shape;
use crate::geometry::bicubic::{BicubicPatch, DEFAULT_UV_CORNERS};
use crate::scene::graph::{ObjectKind, ObjectNode, Primitive};
use crate::syntax::ast::{Block, Item, ItemKind, Setting};
use crate::syntax::keywords::Kw;

const USAGE: &str = "write it as `bicubic_patch { type 1 u_steps 3 v_steps 3 <P1>, <P2>, ..., <P16> }`";

impl Evaluator<'_> {
    /// `bicubic_patch { }`.
    pub(crate) fn bicubic_object(&mut self, b: &Block) -> EvalResult<ObjectNode> {
        let mut body = PatchBody {
            node: ObjectNode::new(
                ObjectKind::Primitive(Primitive { shape: Shape::Sphere, base: DAffine3::IDENTITY }),
                b.span,
            ),
            points: Vec::new(),
            kind: None,
            u_steps: 0,
            v_steps: 0,
            flatness: 0.0,
            uv_corners: DEFAULT_UV_CORNERS,
        };
        self.run(&b.items, &mut body)?;
        if body.kind.is_none() {
            return Err(Diagnostic::error("rayscene::parameters", "this bicubic_patch has no `type`", b.keyword)
                .with_label("`type 0` or `type 1` missing")
                .with_help(USAGE)
                .into());
        }
        let points = control_points(&body.points, b.keyword)?;
        let mut patch = BicubicPatch::new(points, body.u_steps, body.v_steps, body.flatness).map_err(|e| {
            Stop::from(
                Diagnostic::error("rayscene::parameters", format!("this bicubic_patch: {e}"), b.keyword)
                    .with_label("here")
                    .with_help(USAGE),
            )
        })?;
        patch.uv_corners = body.uv_corners;
        if body.node.inverse {
            return error(
                "`inverse` has no effect on a bicubic_patch, which has no inside",
                b.keyword,
                "this surface is never inside anything",
            )
            .map_err(|e| e.with_help("a patch is a surface, not a solid; remove `inverse`"));
        }
        let mut node = body.node;
        node.kind =
            ObjectKind::Primitive(Primitive { shape: Shape::BicubicPatch(Arc::new(patch)), base: DAffine3::IDENTITY });
        Ok(node)
    }
}

/// The sixteen points, or an error at the first point too many or just after the last.
fn control_points(points: &[(DVec3, Span)], keyword: Span) -> EvalResult<[DVec3; 16]> {
    if points.len() == 16 {
        return Ok(std::array::from_fn(|i| points[i].0));
    }
    let at = match points.get(16) {
        Some((_, span)) => *span,
        None => points.last().map_or(keyword, |(_, s)| s.after()),
    };
    let label = if points.len() > 16 { "one point too many" } else { "more points expected" };
    Err(Diagnostic::error(
        "rayscene::parameters",
        format!("a bicubic_patch takes 16 control points (4 rows of 4), but {} were given", points.len()),
        at,
    )
    .with_label(label)
    .with_help(USAGE)
    .into())
}

struct PatchBody {
    node: ObjectNode,
    points: Vec<(DVec3, Span)>,
    kind: Option<u8>,
    u_steps: u32,
    v_steps: u32,
    flatness: f64,
    uv_corners: [DVec2; 4],
}

impl Sink for PatchBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match &item.kind {
            ItemKind::Value(e) => match ev.eval(e)? {
                Value::Vector(v) => {
                    let p = v.vec3();
                    super::expr::finite(&[p.x, p.y, p.z], e.span)?;
                    self.points.push((p, e.span));
                    Ok(())
                }
                Value::Poison => Err(Stop::Poisoned),
                other => error(
                    format!("a bicubic_patch's control point must be a vector, found {}", other.type_name()),
                    e.span,
                    "not a point",
                )
                .map_err(|d| d.with_help(USAGE)),
            },
            ItemKind::Setting(s) if s.kw == Kw::Type => {
                let t = ev.setting_float(s)?;
                if t != 0.0 && t != 1.0 {
                    return error(
                        format!("a bicubic_patch's type must be 0 or 1, found {t}"),
                        arg_span(s),
                        "not 0 or 1",
                    )
                    .map_err(|d| d.with_help("type 0 and type 1 give the same surface here; write `type 1`"));
                }
                self.kind = Some(t as u8);
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::Flatness => {
                let f = ev.setting_float(s)?;
                if f.is_nan() || f < 0.0 {
                    return error(format!("`flatness` must not be negative, found {f}"), arg_span(s), "negative")
                        .map_err(|d| d.with_help("0 (the default) subdivides the patch fully"));
                }
                self.flatness = f;
                Ok(())
            }
            ItemKind::Setting(s) if matches!(s.kw, Kw::USteps | Kw::VSteps) => {
                let n = ev.setting_float(s)?;
                if n.is_nan() || n < 0.0 || n.fract() != 0.0 {
                    return error(
                        format!("`{}` must be a whole number of 0 or more, found {n}", s.kw.text()),
                        arg_span(s),
                        "not a count",
                    )
                    .map_err(|d| d.with_help("the patch is cut into 2^u_steps by 2^v_steps cells; 3 is typical"));
                }
                let n = n.min(f64::from(u32::MAX)) as u32;
                if s.kw == Kw::USteps {
                    self.u_steps = n;
                } else {
                    self.v_steps = n;
                }
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::UvVectors => {
                self.uv_corners = uv_corners(ev, s)?;
                Ok(())
            }
            _ => ev.object_modifier(&mut self.node, item),
        }
    }
}

/// `uv_vectors <u1, v1>, <u2, v2>, <u3, v3>, <u4, v4>`: the surface coordinates of the
/// four corners, for `uv_mapping`.
fn uv_corners(ev: &mut Evaluator<'_>, s: &Setting) -> EvalResult<[DVec2; 4]> {
    let help = "write `uv_vectors <0, 0>, <1, 0>, <1, 1>, <0, 1>`, one `<u, v>` for each corner";
    uv_points(ev, s, "a bicubic_patch", "four", help)
}

/// `uv_vectors` with one `<u, v>` for each of `N` corners (`count` in words) of `what`.
pub(super) fn uv_points<const N: usize>(
    ev: &mut Evaluator<'_>,
    s: &Setting,
    what: &str,
    count: &str,
    help: &str,
) -> EvalResult<[DVec2; N]> {
    if s.args.len() != N {
        let at = s.args.last().map_or(s.keyword_span.after(), |a| a.span.after());
        return error(
            format!("`uv_vectors` in {what} takes the {count} corners' `<u, v>`, found {}", s.args.len()),
            at,
            format!("{count} corners expected"),
        )
        .map_err(|d| d.with_help(help));
    }
    let mut corners = [DVec2::ZERO; N];
    for (a, corner) in s.args.iter().zip(&mut corners) {
        match ev.eval(a)? {
            Value::Vector(v) if v.len == 2 => {
                super::expr::finite(&v.v[..2], a.span)?;
                *corner = DVec2::new(v.v[0], v.v[1]);
            }
            Value::Poison => return Err(Stop::Poisoned),
            other => {
                return error(
                    format!("a uv corner must be `<u, v>`, found {}", other.type_name()),
                    a.span,
                    "not `<u, v>`",
                )
                .map_err(|d| d.with_help(help));
            }
        }
    }
    Ok(corners)
}

fn arg_span(s: &Setting) -> Span {
    s.args.first().map_or(s.keyword_span, |a| a.span)
}
