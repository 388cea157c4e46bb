//! Camera, light sources, background and global settings.

use glam::{DAffine3, DVec3};

use super::context::{describe, misplaced};
use super::params::Args;
use super::value::Value;
use super::{EvalResult, Evaluator, Sink, error};
use crate::diag::{Diagnostic, Span};
use crate::scene::graph::{
    AreaSpec, CameraKind, CameraSpec, Fog, FogTurbulence, GroundFog, LightKind, LightSpec, ObjectKind, ObjectNode,
    Pigment,
};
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
        let spec = LightSpec {
            location,
            colour,
            shadowless: false,
            fade_distance: 0.0,
            fade_power: 0.0,
            kind: LightKind::Point,
            parallel: false,
            point_at: glam::DVec3::Z,
            radius: None,
            falloff: None,
            tightness: None,
            area: None,
            looks_like: None,
            projected_through: None,
            span,
        };
        ObjectNode::new(ObjectKind::Light(Box::new(spec)), span)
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
        let mut body = GlobalBody { charset: None };
        self.run(&b.items, &mut body)?;
        match body.charset {
            Some(at) => charset_missing(at),
            None => Ok(()),
        }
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
        Kw::Spotlight => {
            ev.no_args(s)?;
            light.kind = LightKind::Spot;
        }
        Kw::Cylinder => {
            ev.no_args(s)?;
            light.kind = LightKind::Cylinder;
        }
        Kw::Parallel => {
            ev.no_args(s)?;
            light.parallel = true;
        }
        Kw::PointAt => {
            let p = ev.setting_vec3(s)?;
            if (p - light.location).length_squared() < 1e-20 {
                return error("`point_at` is the light's own location", s.args[0].span, "no direction")
                    .map_err(|e| e.with_help("point the light at another point, e.g. the scene's centre"));
            }
            light.point_at = p;
        }
        Kw::Radius => light.radius = Some(ev.setting_float(s)?),
        Kw::Falloff => light.falloff = Some(ev.setting_float(s)?),
        Kw::Tightness => light.tightness = Some(ev.setting_float(s)?),
        Kw::AreaLight => light.area = Some(area_light(ev, s)?),
        Kw::Adaptive | Kw::Jitter | Kw::Circular | Kw::Orient | Kw::AreaIllumination => area_modifier(ev, light, s)?,
        // Lights interact with media, which rayscene does not render; the flags change
        // nothing here.
        Kw::MediaInteraction | Kw::MediaAttenuation => {
            ev.flag(s)?;
        }
        _ => return Ok(false),
    }
    Ok(true)
}

/// `area_light <axis1>, <axis2>, n1, n2`.
fn area_light(ev: &mut Evaluator<'_>, s: &Setting) -> EvalResult<AreaSpec> {
    let [a1, a2, n1, n2] = s.args.as_slice() else {
        return error("`area_light` takes two axes and two sizes", s.keyword_span, "expected 4 values")
            .map_err(|e| e.with_help("write `area_light <1, 0, 0>, <0, 0, 1>, 4, 4`"));
    };
    let axis1 = ev.eval_vec3(a1, "first axis")?;
    let axis2 = ev.eval_vec3(a2, "second axis")?;
    let mut size = |e: &crate::syntax::ast::Expr| -> EvalResult<u32> {
        let n = ev.eval_float_named(e, "number of lights")?;
        if !(1.0..=1024.0).contains(&n) {
            return error(format!("an area light needs 1 to 1024 lights in a row, found {n}"), e.span, "out of range")
                .map_err(|e| e.with_help("rows and columns count the point lights of the grid, e.g. 4, 4"));
        }
        Ok(n as u32)
    };
    let (size1, size2) = (size(n1)?, size(n2)?);
    Ok(AreaSpec {
        axis1,
        axis2,
        size1,
        size2,
        adaptive: 0,
        jitter: false,
        circular: false,
        orient: false,
        illumination: false,
    })
}

fn area_modifier(ev: &mut Evaluator<'_>, light: &mut LightSpec, s: &Setting) -> EvalResult<()> {
    let Some(area) = &mut light.area else {
        // POV-Ray ignores an area light's settings on a light without `area_light`.
        if ev.out.dialect == Some(super::Dialect::Pov) {
            for e in &s.args {
                ev.eval(e)?;
            }
            ev.warn(
                Diagnostic::warning(
                    "rayscene::area_light",
                    format!("`{}` only applies to an area light, and is ignored", s.kw.text()),
                    s.keyword_span,
                )
                .with_label("no `area_light` before it"),
            );
            return Ok(());
        }
        return error(
            format!("`{}` only applies to an area light", s.kw.text()),
            s.keyword_span,
            "no `area_light` before it",
        )
        .map_err(|e| e.with_help("write `area_light <1, 0, 0>, <0, 0, 1>, 4, 4` first"));
    };
    match s.kw {
        Kw::Adaptive => {
            let a = ev.setting_float(s)?;
            if !(0.0..=16.0).contains(&a) {
                return error(format!("`adaptive {a}` is out of range"), s.args[0].span, "must be 0 to 16");
            }
            area.adaptive = a as u32;
        }
        Kw::Jitter => area.jitter = ev.flag(s)?,
        Kw::Circular => area.circular = ev.flag(s)?,
        Kw::Orient => area.orient = ev.flag(s)?,
        _ => area.illumination = ev.flag(s)?,
    }
    Ok(())
}

/// Checks a finished light: a spotlight whose falloff is inside its radius ends
/// sharply at the radius, as in POV-Ray, which is worth saying.
pub(crate) fn check_light(ev: &mut Evaluator<'_>, node: &ObjectNode) {
    let ObjectKind::Light(l) = &node.kind else { return };
    if l.kind == LightKind::Spot && l.falloff.unwrap_or(45.0) < l.radius.unwrap_or(30.0) {
        ev.warn(
            Diagnostic::warning("rayscene::spotlight", "this spotlight's falloff is smaller than its radius", l.span)
                .with_label("the light ends sharply at the radius")
                .with_help(
                    "`falloff` is where the light ends and `radius` where it starts to fade; make falloff the larger",
                ),
        );
    }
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
            ItemKind::Block(b) if b.kw == Kw::Normal => {
                spec.normal = Some(ev.normal(b, spec.normal.clone())?);
                Ok(())
            }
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

struct GlobalBody {
    /// A `charset` keyword waiting for its character set.
    charset: Option<Span>,
}

/// `charset` (at `at`) without `ascii`, `utf8` or `sys` after it.
fn charset_missing<T>(at: Span) -> EvalResult<T> {
    error("`charset` needs a character set after it", at.after(), "expected `ascii`, `utf8` or `sys`")
        .map_err(|e| e.with_help("write `charset utf8`; rayscene reads every scene's strings as UTF-8"))
}

impl Sink for GlobalBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        let ItemKind::Setting(s) = &item.kind else {
            return misplaced(item, &describe(item), "global_settings");
        };
        // `charset ascii | utf8 | sys`: accepted, and changes nothing, since strings are
        // read as UTF-8 (a scene's Latin-1 bytes are decoded, with a warning, when read).
        if let Some(at) = self.charset.take() {
            if !matches!(s.kw, Kw::Ascii | Kw::Utf8 | Kw::Sys) || !s.args.is_empty() {
                return charset_missing(at);
            }
            return Ok(());
        }
        match s.kw {
            Kw::Charset => {
                ev.no_args(s)?;
                self.charset = Some(s.keyword_span);
            }
            Kw::AmbientLight => ev.out.settings.ambient_light = ev.setting_rgb(s)?,
            // Deprecated in POV-Ray 3.7, where it changes nothing and warns.
            Kw::HfGray16 => {
                if let Some(e) = s.args.first() {
                    ev.eval_float(e)?;
                }
                ev.warn(
                    Diagnostic::warning("rayscene::deprecated", "`hf_gray_16` changes nothing", s.keyword_span)
                        .with_label("deprecated")
                        .with_help("POV-Ray 3.7 deprecated it and ignores it too; the image is written in colour"),
                );
            }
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
            Kw::NoiseGenerator => {
                let n = ev.setting_float(s)?;
                if !matches!(n, 1.0 | 2.0 | 3.0) {
                    return error("`noise_generator` is 1, 2 or 3", s.args[0].span, "not 1, 2 or 3");
                }
                ev.out.settings.noise_generator = crate::pattern::noise::NoiseGenerator::from_number(n as i64);
            }
            Kw::NumberOfWaves => {
                let n = ev.setting_float(s)?;
                if !(0.0..=1000.0).contains(&n) || n.fract() != 0.0 {
                    return error(
                        "`number_of_waves` is a whole number from 0 to 1000",
                        s.args[0].span,
                        "not a whole number from 0 to 1000",
                    );
                }
                ev.out.settings.number_of_waves = n as u32;
            }
            Kw::IridWavelength => {
                let w = ev.setting_rgb(s)?;
                if w.min_element() <= 0.0 {
                    return error(
                        "`irid_wavelength` must be greater than 0 in every channel",
                        s.args[0].span,
                        "not positive",
                    )
                    .map_err(|e| e.with_help("POV-Ray's default is rgb <0.70, 0.52, 0.48>"));
                }
                ev.out.settings.irid_wavelength = w;
            }
            _ => return misplaced(item, &describe(item), "global_settings"),
        }
        Ok(())
    }
}

impl Evaluator<'_> {
    /// `fog { [fog_type 1|2] distance D colour [fog_offset O fog_alt A up V]
    /// [turbulence T turb_depth D octaves N omega W lambda L] }`.
    pub(crate) fn fog(&mut self, b: &Block) -> EvalResult<()> {
        let mut sink = FogBody {
            distance: None,
            colour: None,
            kind: 1.0,
            offset: 0.0,
            alt: 1.0,
            up: DVec3::Y,
            turbulence: None,
            turb: crate::pattern::turbulence::Turbulence::default(),
            turb_depth: 0.5,
        };
        self.run(&b.items, &mut sink)?;
        let Some(distance) = sink.distance else {
            return error("`fog { }` needs its `distance`", b.span, "no distance").map_err(|e| {
                e.with_help("write `fog { distance 50 color rgb 0.8 }`: the distance light keeps 37% of itself")
            });
        };
        if distance <= 0.0 {
            return error("a fog's `distance` must be greater than 0", b.span, "not positive");
        }
        let ground = (sink.kind == 2.0).then(|| GroundFog {
            offset: sink.offset,
            alt: sink.alt,
            up: sink.up.try_normalize().unwrap_or(DVec3::Y),
        });
        let colour = sink.colour.unwrap_or(crate::scene::graph::Colour::BLACK);
        let turbulence = sink.turbulence.map(|amount| FogTurbulence {
            turbulence: crate::pattern::turbulence::Turbulence { amount, ..sink.turb },
            depth: sink.turb_depth,
        });
        self.out.atmosphere.fogs.push(Fog { distance, colour, ground, turbulence });
        Ok(())
    }

    /// `sky_sphere { pigment { } ... transforms }`.
    pub(crate) fn sky_sphere(&mut self, b: &Block) -> EvalResult<()> {
        self.out.atmosphere.sky = self.sky_pigments(b)?;
        Ok(())
    }

    /// The pigments of a `sky_sphere` block, which may start from a declared one.
    pub(crate) fn sky_pigments(&mut self, b: &Block) -> EvalResult<Vec<Pigment>> {
        let mut sink = SkyBody { pigments: Vec::new() };
        self.run(&b.items, &mut sink)?;
        if sink.pigments.is_empty() {
            return error("`sky_sphere { }` needs a pigment", b.span, "no pigment")
                .map_err(|e| e.with_help("write `sky_sphere { pigment { gradient y color_map { ... } } }`"));
        }
        Ok(sink.pigments)
    }
}

struct FogBody {
    distance: Option<f64>,
    colour: Option<crate::scene::graph::Colour>,
    kind: f64,
    offset: f64,
    alt: f64,
    up: DVec3,
    /// The amount, if the fog is stirred at all; `turb` holds its octaves, omega and lambda.
    turbulence: Option<DVec3>,
    turb: crate::pattern::turbulence::Turbulence,
    turb_depth: f64,
}

impl Sink for FogBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match &item.kind {
            ItemKind::Value(e) => self.colour = Some(ev.eval_colour(e)?),
            ItemKind::Setting(s) => match s.kw {
                Kw::Distance => self.distance = Some(ev.setting_float(s)?),
                Kw::FogType => {
                    let t = ev.setting_float(s)?;
                    if t != 1.0 && t != 2.0 {
                        return error("`fog_type` is 1 (constant) or 2 (ground fog)", s.args[0].span, "not 1 or 2");
                    }
                    self.kind = t;
                }
                Kw::FogOffset => self.offset = ev.setting_float(s)?,
                Kw::FogAlt => {
                    let a = ev.setting_float(s)?;
                    if a <= 0.0 {
                        return error("`fog_alt` must be greater than 0", s.args[0].span, "not positive");
                    }
                    self.alt = a;
                }
                Kw::Up => self.up = ev.setting_vec3(s)?,
                Kw::Turbulence => self.turbulence = Some(ev.setting_vec3(s)?),
                Kw::TurbDepth => self.turb_depth = ev.setting_float(s)?,
                Kw::Octaves => {
                    let n = ev.setting_float(s)?;
                    if !(1.0..=10.0).contains(&n) {
                        return error("`octaves` must be between 1 and 10", s.args[0].span, "out of range");
                    }
                    self.turb.octaves = n as u32;
                }
                Kw::Omega => self.turb.omega = ev.setting_float(s)?,
                Kw::Lambda => self.turb.lambda = ev.setting_float(s)?,
                _ => return misplaced(item, &describe(item), "a fog"),
            },
            _ => return misplaced(item, &describe(item), "a fog"),
        }
        Ok(())
    }
}

struct SkyBody {
    pigments: Vec<Pigment>,
}

impl Sink for SkyBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        if let Some(m) = ev.transform_item(item)? {
            for p in &mut self.pigments {
                p.transform = p.transform.then(m);
            }
            return Ok(());
        }
        match &item.kind {
            ItemKind::Block(b) if b.kw == Kw::Pigment => {
                self.pigments.push(ev.pigment(b, Pigment::default())?);
                Ok(())
            }
            ItemKind::Value(e) => match ev.eval(e)? {
                Value::SkySphere(declared) => {
                    self.pigments.extend(declared.iter().cloned());
                    Ok(())
                }
                other => error(
                    format!("a sky_sphere can start from a declared sky_sphere, and this is {}", other.type_name()),
                    e.span,
                    "not a sky_sphere",
                ),
            },
            _ => misplaced(item, &describe(item), "a sky_sphere"),
        }
    }
}
