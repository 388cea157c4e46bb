//! Camera, light sources, background and global settings.

use glam::DAffine3;

use super::context::{describe, misplaced};
use super::params::Args;
use super::value::Value;
use super::{EvalResult, Evaluator, Sink, error};
use crate::diag::{Diagnostic, Span};
use crate::scene::graph::{CameraSpec, LightSpec, ObjectKind, ObjectNode};
use crate::syntax::ast::{Block, Item, ItemKind};
use crate::syntax::keywords::Kw;

impl Evaluator<'_> {
    pub(crate) fn camera(&mut self, b: &Block) -> EvalResult<CameraSpec> {
        let mut sink = CameraBody { spec: CameraSpec { span: b.span, ..CameraSpec::default() } };
        self.run(&b.items, &mut sink)?;
        Ok(sink.spec)
    }

    /// `light_source { <location>, colour [modifiers] }`, as an object so that it can
    /// sit in a union and move with it.
    pub(crate) fn light_node(&mut self, args: &Args, span: Span) -> ObjectNode {
        let location = args.vec3(0);
        let colour = match args.colour(1) {
            Some(c) => c.rgb,
            None => {
                self.warn(
                    Diagnostic::warning(
                        "rayscene::light_colour",
                        "this light source has no colour, so it gives no light",
                        args.span(0).after(),
                    )
                    .with_label("the colour goes here")
                    .with_help("add a colour after the location: `light_source { <x, y, z>, rgb 1 }`"),
                );
                glam::DVec3::ZERO
            }
        };
        let spec = LightSpec { location, colour, shadowless: false, fade_distance: 0.0, fade_power: 0.0 };
        ObjectNode::new(ObjectKind::Light(spec), span)
    }

    pub(crate) fn background(&mut self, b: &Block) -> EvalResult<()> {
        let mut sink = BackgroundBody { colour: None };
        self.run(&b.items, &mut sink)?;
        match sink.colour {
            Some(c) => {
                self.out.background = c;
                Ok(())
            }
            None => error("`background { }` needs a colour", b.span, "no colour")
                .map_err(|e| e.with_help("write `background { rgb <0.5, 0.7, 1> }`")),
        }
    }

    pub(crate) fn global_settings(&mut self, b: &Block) -> EvalResult<()> {
        self.run(&b.items, &mut GlobalBody)
    }
}

/// Light modifiers are applied by the object body: the light is an [`ObjectNode`].
pub(crate) fn light_setting(ev: &mut Evaluator<'_>, node: &mut ObjectNode, item: &Item) -> EvalResult<bool> {
    let ItemKind::Setting(s) = &item.kind else { return Ok(false) };
    let ObjectKind::Light(light) = &mut node.kind else { return Ok(false) };
    match s.kw {
        Kw::Shadowless => {
            ev.no_args(s)?;
            light.shadowless = true;
        }
        Kw::FadeDistance => light.fade_distance = ev.setting_float(s)?,
        Kw::FadePower => light.fade_power = ev.setting_float(s)?,
        _ => return Ok(false),
    }
    Ok(true)
}

struct CameraBody {
    spec: CameraSpec,
}

impl Sink for CameraBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        let spec = &mut self.spec;
        if let Some(m) = ev.transform_item(item)? {
            spec.transform = Some(m * spec.transform.unwrap_or(DAffine3::IDENTITY));
            return Ok(());
        }
        match &item.kind {
            ItemKind::Value(e) => match ev.eval(e)? {
                Value::Camera(c) => {
                    let span = spec.span;
                    *spec = (*c).clone();
                    spec.span = span;
                    Ok(())
                }
                other => error(format!("expected a camera, found {}", other.type_name()), e.span, "not a camera"),
            },
            ItemKind::Setting(s) => {
                match s.kw {
                    Kw::Location => spec.location = Some(ev.setting_vec3(s)?),
                    Kw::LookAt => spec.look_at = Some((ev.setting_vec3(s)?, s.args[0].span)),
                    Kw::Right => spec.right = Some(ev.setting_vec3(s)?),
                    Kw::Up => spec.up = Some(ev.setting_vec3(s)?),
                    Kw::Direction => spec.direction = Some(ev.setting_vec3(s)?),
                    Kw::Sky => spec.sky = Some(ev.setting_vec3(s)?),
                    // The range is checked with the rest of the camera in `scene::camera`.
                    Kw::Angle => spec.angle = Some((ev.setting_float(s)?, s.args[0].span)),
                    Kw::Perspective => ev.no_args(s)?,
                    _ => return misplaced(item, &describe(item), "a camera"),
                }
                Ok(())
            }
            _ => misplaced(item, &describe(item), "a camera"),
        }
    }
}

struct BackgroundBody {
    colour: Option<crate::scene::graph::Colour>,
}

impl Sink for BackgroundBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match &item.kind {
            ItemKind::Value(e) => {
                self.colour = Some(ev.eval_colour(e)?);
                Ok(())
            }
            _ => misplaced(item, &describe(item), "a background"),
        }
    }
}

struct GlobalBody;

impl Sink for GlobalBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        let ItemKind::Setting(s) = &item.kind else {
            return misplaced(item, &describe(item), "global_settings");
        };
        match s.kw {
            Kw::AmbientLight => ev.out.settings.ambient_light = ev.setting_rgb(s)?,
            Kw::MaxTraceLevel => {
                let v = ev.setting_float(s)?;
                let clamped = v.clamp(1.0, 256.0);
                if clamped != v {
                    ev.warn(
                        Diagnostic::warning(
                            "rayscene::max_trace_level",
                            format!("max_trace_level {v} is outside 1 to 256"),
                            s.args[0].span,
                        )
                        .with_label(format!("using {clamped}")),
                    );
                }
                ev.out.settings.max_trace_level = clamped as u32;
            }
            Kw::AdcBailout => {
                let b = ev.setting_float(s)?;
                if b < 0.0 {
                    return error("`adc_bailout` cannot be negative", s.args[0].span, "below 0")
                        .map_err(|e| e.with_help("0 traces every ray; POV-Ray's default is 1/255"));
                }
                ev.out.settings.adc_bailout = b;
            }
            Kw::AssumedGamma => {
                let g = ev.setting_float(s)?;
                if g <= 0.0 {
                    return error("`assumed_gamma` must be greater than 0", s.args[0].span, "not positive");
                }
                ev.out.settings.assumed_gamma = g;
            }
            _ => return misplaced(item, &describe(item), "global_settings"),
        }
        Ok(())
    }
}
