//! Camera, light sources, background and global settings.

use glam::DAffine3;

use super::context::{describe, misplaced};
use super::params::Args;
use super::value::Value;
use super::{EvalResult, Evaluator, Sink, error};
use crate::diag::{Diagnostic, Span};
use crate::scene::graph::{CameraKind, CameraSpec, LightSpec, ObjectKind, ObjectNode};
use crate::syntax::ast::{Block, Item, ItemKind, Setting};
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
            ItemKind::Setting(s) => camera_setting(ev, spec, s, item),
            _ => misplaced(item, &describe(item), "a camera"),
        }
    }
}

fn camera_setting(ev: &mut Evaluator<'_>, spec: &mut CameraSpec, s: &Setting, item: &Item) -> EvalResult<()> {
    match s.kw {
        Kw::Location => spec.location = Some(ev.setting_vec3(s)?),
        Kw::LookAt => spec.look_at = Some((ev.setting_vec3(s)?, s.args[0].span)),
        Kw::Right => spec.right = Some(ev.setting_vec3(s)?),
        Kw::Up => spec.up = Some(ev.setting_vec3(s)?),
        Kw::Direction => spec.direction = Some(ev.setting_vec3(s)?),
        Kw::Sky => spec.sky = Some(ev.setting_vec3(s)?),
        // The ranges are checked with the rest of the camera in `scene::camera`.
        Kw::Angle => camera_angle(ev, spec, s)?,
        Kw::Perspective => kind(ev, spec, s, CameraKind::Perspective)?,
        Kw::Orthographic => kind(ev, spec, s, CameraKind::Orthographic)?,
        Kw::Fisheye => kind(ev, spec, s, CameraKind::Fisheye)?,
        Kw::UltraWideAngle => kind(ev, spec, s, CameraKind::UltraWideAngle)?,
        Kw::Omnimax => kind(ev, spec, s, CameraKind::Omnimax)?,
        Kw::Panoramic => kind(ev, spec, s, CameraKind::Panoramic)?,
        Kw::Spherical => kind(ev, spec, s, CameraKind::Spherical)?,
        Kw::Cylinder => {
            let Some(e) = s.args.first() else {
                return error("`cylinder` needs its type, 1 to 4", s.keyword_span.after(), "type missing")
                    .map_err(|e| e.with_help("write `cylinder 1`: 1 and 3 are vertical, 2 and 4 horizontal"));
            };
            let t = ev.eval_float(e)?;
            if ![1.0, 2.0, 3.0, 4.0].contains(&t) {
                return error(format!("camera `cylinder` type {t} does not exist"), e.span, "must be 1, 2, 3 or 4");
            }
            spec.kind = CameraKind::Cylinder(t as u8);
        }
        Kw::Aperture => {
            spec.blur.aperture = ev.setting_float(s)?;
            spec.blur.span = s.keyword_span;
        }
        Kw::FocalPoint => spec.blur.focal_point = Some(ev.setting_vec3(s)?),
        Kw::BlurSamples => spec.blur.samples = Some(blur_samples(ev, s)?),
        Kw::Confidence => spec.blur.confidence = Some(ev.setting_float(s)?),
        Kw::Variance => spec.blur.variance = Some(ev.setting_float(s)?),
        _ => return misplaced(item, &describe(item), "a camera"),
    }
    Ok(())
}

/// The projection keyword; it takes no value.
fn kind(ev: &mut Evaluator<'_>, spec: &mut CameraSpec, s: &Setting, k: CameraKind) -> EvalResult<()> {
    ev.no_args(s)?;
    spec.kind = k;
    Ok(())
}

/// `angle H [V]`; an orthographic camera's `angle` alone takes the angle of the
/// perspective camera with the same vectors.
fn camera_angle(ev: &mut Evaluator<'_>, spec: &mut CameraSpec, s: &Setting) -> EvalResult<()> {
    match s.args.as_slice() {
        [] => {
            let right = spec.right.map_or(1.33, |r| r.length());
            let d = spec.direction.map_or(1.0, |d| d.length());
            spec.angle = Some((2.0 * (0.5 * right / d).atan().to_degrees(), s.keyword_span));
        }
        [h, rest @ ..] => {
            spec.angle = Some((ev.eval_float_named(h, "angle")?, h.span));
            if let Some(v) = rest.first() {
                spec.angle_v = Some(ev.eval_float_named(v, "vertical angle")?);
            }
        }
    }
    Ok(())
}

/// `blur_samples [min,] max`.
fn blur_samples(ev: &mut Evaluator<'_>, s: &Setting) -> EvalResult<(u32, u32)> {
    let mut values = Vec::new();
    for e in &s.args {
        let n = ev.eval_float_named(e, "sample count")?;
        if !(1.0..=4096.0).contains(&n) {
            return error(format!("blur_samples {n} is out of range"), e.span, "must be 1 to 4096");
        }
        values.push(n as u32);
    }
    match values.as_slice() {
        [max] => Ok((1.min(*max), *max)),
        [min, max] => Ok((*min.min(max), *max)),
        _ => error("`blur_samples` takes one or two counts", s.keyword_span, "expected `blur_samples [min,] max`"),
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
