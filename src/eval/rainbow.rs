//! `rainbow { }`: a fog-like arc of colour around a direction, declarable and used as
//! `rainbow { Name ... }`.

use glam::DVec3;

use super::context::{describe, misplaced};
use super::value::Value;
use super::{EvalResult, Evaluator, Sink, error};
use crate::diag::Span;
use crate::scene::graph::{Colour, Pattern, Rainbow, RainbowArc};
use crate::syntax::ast::{Block, Item, ItemKind, Setting};
use crate::syntax::keywords::Kw;

/// POV-Ray's distance for a rainbow that does not give one: far enough that objects
/// barely show it.
const DEFAULT_DISTANCE: f64 = 1e7;

impl Evaluator<'_> {
    /// `rainbow { direction V angle A width W color_map { } [distance D] [jitter J]
    /// [up V] [arc_angle A] [falloff_angle F] }`.
    pub(crate) fn rainbow(&mut self, b: &Block) -> EvalResult<()> {
        let rainbow = self.rainbow_spec(b)?;
        self.out.atmosphere.rainbows.push(rainbow);
        Ok(())
    }

    /// The rainbow a `rainbow { }` block describes, which may start from a declared one.
    pub(crate) fn rainbow_spec(&mut self, b: &Block) -> EvalResult<Rainbow> {
        let mut sink = RainbowBody::default();
        self.run(&b.items, &mut sink)?;
        sink.finish(b.span)
    }
}

#[derive(Default)]
struct RainbowBody {
    direction: Option<(DVec3, Span)>,
    angle: Option<f64>,
    width: Option<f64>,
    distance: Option<f64>,
    jitter: f64,
    colours: Option<Vec<(f64, Colour)>>,
    up: Option<(DVec3, Span)>,
    arc_angle: Option<f64>,
    falloff_angle: Option<(f64, Span)>,
}

impl RainbowBody {
    /// The rainbow, once the required items are known to be there.
    fn finish(self, span: Span) -> EvalResult<Rainbow> {
        let missing = |what: &str| {
            error(format!("`rainbow {{ }}` needs its `{what}`"), span, format!("no {what}")).map_err(|e| {
                e.with_help(
                    "write `rainbow { direction z angle 42.5 width 5 color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } }`",
                )
            })
        };
        let Some((direction, dir_span)) = self.direction else { return missing("direction") };
        let Some(angle) = self.angle else { return missing("angle") };
        let Some(width) = self.width else { return missing("width") };
        let Some(colours) = self.colours else { return missing("color_map") };
        let Some(direction) = direction.try_normalize() else {
            return error("a rainbow's `direction` cannot be the zero vector", dir_span, "zero vector");
        };
        let arc = match self.arc_angle {
            None => None,
            Some(arc_angle) => Some(arc(direction, self.up, arc_angle, self.falloff_angle, dir_span)?),
        };
        let distance = self.distance.unwrap_or(DEFAULT_DISTANCE);
        Ok(Rainbow { direction, angle, width, distance, jitter: self.jitter, colours, arc })
    }
}

/// The arc of a rainbow that has an `arc_angle`: `up` made perpendicular to the
/// direction (a default `up` is reported at the direction), and the falloff (the arc
/// itself unless given) checked against the arc.
fn arc(
    direction: DVec3,
    up: Option<(DVec3, Span)>,
    arc_angle: f64,
    falloff: Option<(f64, Span)>,
    dir_span: Span,
) -> EvalResult<RainbowArc> {
    let (up_v, up_span) = up.unwrap_or((DVec3::Y, dir_span));
    let Some(up) = (up_v - up_v.dot(direction) * direction).try_normalize() else {
        return error("a rainbow's `up` must not be parallel to its `direction`", up_span, "parallel to the direction")
            .map_err(|e| {
                e.with_help(
                    "`up` (y unless given) centres the arc around the direction: give one across it, such as `up x`",
                )
            });
    };
    let falloff_angle = match falloff {
        Some((f, at)) if f > arc_angle => {
            return error(
                "a rainbow's `falloff_angle` cannot be larger than its `arc_angle`",
                at,
                "larger than the arc",
            );
        }
        Some((f, _)) => f,
        None => arc_angle,
    };
    Ok(RainbowArc { up, arc_angle, falloff_angle })
}

impl Sink for RainbowBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match &item.kind {
            ItemKind::Setting(s) => self.setting(ev, s, item),
            ItemKind::Block(b) if matches!(b.kw, Kw::ColorMap | Kw::ColourMap) => {
                self.colours = Some(solid_colours(ev, b)?);
                Ok(())
            }
            ItemKind::Value(e) => match ev.eval(e)? {
                Value::Rainbow(declared) => {
                    self.start_from(&declared, e.span);
                    Ok(())
                }
                other => error(
                    format!("a rainbow can start from a declared rainbow, and this is {}", other.type_name()),
                    e.span,
                    "not a rainbow",
                ),
            },
            _ => misplaced(item, &describe(item), "a rainbow"),
        }
    }
}

impl RainbowBody {
    /// Every setting of a declared rainbow, as if written at `span`; later items
    /// change them.
    fn start_from(&mut self, r: &Rainbow, span: Span) {
        self.direction = Some((r.direction, span));
        self.angle = Some(r.angle);
        self.width = Some(r.width);
        self.distance = Some(r.distance);
        self.jitter = r.jitter;
        self.colours = Some(r.colours.clone());
        if let Some(arc) = r.arc {
            self.up = Some((arc.up, span));
            self.arc_angle = Some(arc.arc_angle);
            self.falloff_angle = Some((arc.falloff_angle, span));
        }
    }
}

impl RainbowBody {
    fn setting(&mut self, ev: &mut Evaluator<'_>, s: &Setting, item: &Item) -> EvalResult<()> {
        let span = s.args.first().map_or(s.keyword_span, |a| a.span);
        match s.kw {
            Kw::Direction => self.direction = Some((ev.setting_vec3(s)?, span)),
            Kw::Angle => self.angle = Some(ev.setting_float(s)?),
            Kw::Width => self.width = Some(positive(ev.setting_float(s)?, "width", span)?),
            Kw::Distance => self.distance = Some(positive(ev.setting_float(s)?, "distance", span)?),
            Kw::Jitter => {
                let j = ev.setting_float(s)?;
                if j < 0.0 {
                    return error("a rainbow's `jitter` cannot be negative", span, "negative");
                }
                self.jitter = j;
            }
            Kw::Up => self.up = Some((ev.setting_vec3(s)?, span)),
            Kw::ArcAngle => self.arc_angle = Some(degrees_up_to_360(ev.setting_float(s)?, "arc_angle", span)?),
            Kw::FalloffAngle => {
                self.falloff_angle = Some((degrees_up_to_360(ev.setting_float(s)?, "falloff_angle", span)?, span))
            }
            _ => return misplaced(item, &describe(item), "a rainbow"),
        }
        Ok(())
    }
}

fn positive(v: f64, what: &str, span: Span) -> EvalResult<f64> {
    if v > 0.0 { Ok(v) } else { error(format!("a rainbow's `{what}` must be greater than 0"), span, "not positive") }
}

fn degrees_up_to_360(v: f64, what: &str, span: Span) -> EvalResult<f64> {
    if (0.0..=360.0).contains(&v) {
        Ok(v)
    } else {
        error(format!("a rainbow's `{what}` is from 0 to 360 degrees"), span, "not from 0 to 360")
    }
}

/// A colour map's entries as plain colours (a rainbow has no point to evaluate a
/// patterned entry at).
fn solid_colours(ev: &mut Evaluator<'_>, b: &Block) -> EvalResult<Vec<(f64, Colour)>> {
    let map = ev.colour_map(b)?;
    if map.is_empty() {
        return error("a rainbow's `color_map` needs at least one entry", b.span, "no entries");
    }
    map.iter()
        .map(|(v, p)| match p.pattern {
            Pattern::Solid(c) => Ok((*v, c)),
            _ => error("a rainbow's `color_map` holds plain colours", b.span, "not a plain colour map"),
        })
        .collect()
}
