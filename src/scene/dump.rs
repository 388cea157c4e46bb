//! `rayscene dump --scene`: the flattened scene as deterministic text, for diffing and
//! snapshot tests. Numbers are rounded to six decimals so that the text does not
//! depend on the last bits of floating-point rounding.

use std::fmt::Write;

use glam::{DAffine3, DVec3};

use super::build::GraphSink;
use super::camera;
use super::flat::{Light, LightKind, NONE};
use super::flatten::{FlatLeaf, FlatNode, FlatObject, FlatSink, flatten};
use super::graph::{
    Atmosphere, CameraSpec, Colour, Entries, Finish, Fog, GlobalSettings, ObjectNode, Pattern, Pigment, Rainbow,
    Texture,
};
use crate::budget::{Account, Memory, OverBudget};
use crate::diag::{Diagnostic, Span};
use crate::geometry::Shape;

/// The most text one pattern node prints: its two colours and its matrix.
const PATTERN_TEXT_BYTES: u64 = 400;

/// The dump's text counts against the memory budget, as a render's tables would.
pub struct SceneDump {
    objects: String,
    lights: String,
    object_count: usize,
    light_count: usize,
    projector_count: u32,
    light_group_count: u32,
    memory: Memory,
}

impl GraphSink for SceneDump {
    fn object(&mut self, node: ObjectNode) -> Result<(), Diagnostic> {
        flatten(&node, self)
    }

    fn memory(&self) -> Memory {
        self.memory.clone()
    }
}

impl SceneDump {
    pub fn new(memory: Memory) -> SceneDump {
        SceneDump {
            objects: String::new(),
            lights: String::new(),
            object_count: 0,
            light_count: 0,
            projector_count: 0,
            light_group_count: 0,
            memory,
        }
    }

    fn count_text(&self) -> Result<(), OverBudget> {
        self.memory.set(Account::Tables, (self.objects.capacity() + self.lights.capacity()) as u64)
    }

    fn write_object(&mut self, o: &FlatObject<'_>) {
        match o {
            FlatObject::Leaf(leaf) => {
                let _ = writeln!(self.objects, "object {} {}", self.object_count, shape_text(&leaf.shape));
                write_leaf(&mut self.objects, leaf, "  ");
            }
            FlatObject::Csg { nodes, .. } => {
                let _ = writeln!(self.objects, "object {} csg ({} nodes, root last)", self.object_count, nodes.len());
                for (i, n) in nodes.iter().enumerate() {
                    match n {
                        FlatNode::Leaf(leaf) => {
                            let inv = if leaf.inverted { " inverted" } else { "" };
                            let _ = writeln!(self.objects, "  node {i} {}{inv}", shape_text(&leaf.shape));
                            write_leaf(&mut self.objects, leaf, "    ");
                        }
                        FlatNode::Op { op, children, clip } => {
                            let clip = if clip.is_empty() { String::new() } else { format!(" clipped by {clip:?}") };
                            let _ = writeln!(self.objects, "  node {i} {op:?} of {children:?}{clip}");
                        }
                    }
                }
            }
        }
        self.object_count += 1;
    }
}

impl FlatSink for SceneDump {
    fn object(&mut self, o: &FlatObject<'_>) -> Result<(), Diagnostic> {
        let over = |e| super::build::over_budget(e, o.span());
        // A pigment that copies itself prints exponentially: refuse it before printing.
        self.memory.check(o.pattern_nodes().saturating_mul(PATTERN_TEXT_BYTES)).map_err(over)?;
        self.write_object(o);
        self.count_text().map_err(over)
    }

    fn begin_projector(&mut self) -> u32 {
        let _ = writeln!(self.objects, "projected_through {} (not drawn):", self.projector_count);
        self.projector_count += 1;
        self.projector_count - 1
    }

    fn end_projector(&mut self) {
        let _ = writeln!(self.objects, "end of projected_through");
    }

    fn light_group(&mut self, parent: u32, global_lights: bool) -> u32 {
        let n = self.light_group_count;
        self.light_group_count += 1;
        let _ = write!(self.objects, "light_group {n}");
        if parent != NONE {
            let _ = write!(self.objects, " in light_group {parent}");
        }
        let _ = writeln!(self.objects, "{}", if global_lights { " global_lights on" } else { "" });
        n
    }

    fn count(&self) -> usize {
        self.object_count
    }

    fn light(&mut self, l: Light, span: Span) -> Result<(), Diagnostic> {
        let _ = write!(self.lights, "light {} at {} colour {}", self.light_count, vec3(l.location), vec3(l.colour));
        self.light_count += 1;
        if l.shadowless {
            self.lights.push_str(" shadowless");
        }
        if l.fade_power > 0.0 {
            let _ = write!(self.lights, " fade_distance {} fade_power {}", num(l.fade_distance), num(l.fade_power));
        }
        self.lights.push_str(&light_kind(&l));
        if let Some(a) = l.area {
            let _ = write!(self.lights, " area {} x {} {}, {}", a.size1, a.size2, vec3(a.axis1), vec3(a.axis2));
            let flags = [
                (a.adaptive > 0, format!(" adaptive {}", a.adaptive)),
                (a.jitter, " jitter".into()),
                (a.circular, " circular".into()),
                (a.orient, " orient".into()),
                (a.illumination, " area_illumination".into()),
            ];
            for (on, text) in flags {
                if on {
                    self.lights.push_str(&text);
                }
            }
        }
        if let Some(p) = l.projected_through {
            let _ = write!(self.lights, " projected_through {p}");
        }
        if l.group != NONE {
            let _ = write!(self.lights, " in light_group {}", l.group);
        }
        self.lights.push('\n');
        self.count_text().map_err(|e| super::build::over_budget(e, span))
    }
}

/// A light's kind and beam, as the tracer sees them (a spotlight's angles in degrees).
fn light_kind(l: &Light) -> String {
    let parallel = if l.parallel { " parallel" } else { "" };
    match l.kind {
        LightKind::Point if l.parallel => format!(" parallel along {}", vec3(l.axis)),
        LightKind::Point => String::new(),
        LightKind::Spot => format!(
            " spotlight{parallel} along {} radius {} falloff {} tightness {}",
            vec3(l.axis),
            num(l.radius.acos().to_degrees()),
            num(l.falloff.acos().to_degrees()),
            num(l.tightness)
        ),
        LightKind::Cylinder => format!(
            " cylinder along {} radius {} falloff {} tightness {}",
            vec3(l.axis),
            num(l.radius),
            num(l.falloff),
            num(l.tightness)
        ),
    }
}

impl SceneDump {
    pub fn finish(
        self,
        camera: Option<&CameraSpec>,
        background: Colour,
        settings: &GlobalSettings,
        atmosphere: &Atmosphere,
        image: (u32, u32),
        dialect: crate::eval::Dialect,
    ) -> Result<String, Diagnostic> {
        let c = camera::resolve(camera.unwrap_or(&CameraSpec::default()), image, dialect)?;
        let mut out = String::new();
        let _ = writeln!(out, "image {}x{}", image.0, image.1);
        let _ = writeln!(out, "camera");
        let _ = writeln!(out, "  location {}", vec3(c.location));
        let _ = writeln!(out, "  direction {}", vec3(c.direction));
        let _ = writeln!(out, "  right {}", vec3(c.right));
        let _ = writeln!(out, "  up {}", vec3(c.up));
        if let Some(n) = camera.and_then(|c| c.normal.as_ref()) {
            let frame = n.transform.matrix();
            let _ = writeln!(out, "  normal {} amount {}{}", spec_text(&n.spec), num(n.amount), frame_text(&frame));
        }
        if c.kind != crate::scene::flat::CameraKind::Perspective {
            let _ = writeln!(out, "  {:?} angle {} {}", c.kind, num(c.angle.to_degrees()), num(c.angle_v.to_degrees()));
        }
        if let Some(b) = c.blur {
            let _ = writeln!(
                out,
                "  focal blur aperture {} focal distance {} samples {}..{} confidence {} variance {}",
                num(b.aperture),
                num(b.focal_distance),
                b.min_samples,
                b.max_samples,
                num(b.confidence),
                num(b.variance)
            );
        }
        let _ = writeln!(out, "background {}", colour_text(&background));
        let _ = writeln!(
            out,
            "global_settings ambient_light {} max_trace_level {} adc_bailout {} assumed_gamma {}",
            vec3(settings.ambient_light),
            settings.max_trace_level,
            num(settings.adc_bailout),
            num(settings.assumed_gamma)
        );
        if settings.irid_wavelength != GlobalSettings::default().irid_wavelength {
            let _ = writeln!(out, "global_settings irid_wavelength {}", vec3(settings.irid_wavelength));
        }
        for p in &atmosphere.sky {
            let _ = writeln!(out, "sky_sphere pigment {}", pigment_text(p, Frame::world(DAffine3::IDENTITY)));
        }
        for r in &atmosphere.rainbows {
            out.push_str(&rainbow_text(r));
        }
        for f in &atmosphere.fogs {
            out.push_str(&fog_text(f));
        }
        out.push_str(&self.lights);
        out.push_str(&self.objects);
        let _ = writeln!(out, "{} objects, {} lights", self.object_count, self.light_count);
        Ok(out)
    }
}

/// A rainbow's lines: its band, colours and arc.
fn rainbow_text(r: &Rainbow) -> String {
    let mut out = format!(
        "rainbow direction {} angle {} width {} distance {} jitter {}\n",
        vec3(r.direction),
        num(r.angle),
        num(r.width),
        num(r.distance),
        num(r.jitter)
    );
    for (v, c) in &r.colours {
        let _ = writeln!(out, "  [{} {}]", num(*v), colour_text(c));
    }
    if let Some(a) = r.arc {
        let _ = writeln!(
            out,
            "  arc up {} arc_angle {} falloff_angle {}",
            vec3(a.up),
            num(a.arc_angle),
            num(a.falloff_angle)
        );
    }
    out
}

/// A fog's line.
fn fog_text(f: &Fog) -> String {
    let mut out = format!("fog distance {} {}", num(f.distance), colour_text(&f.colour));
    if let Some(g) = f.ground {
        let _ = write!(out, " ground offset {} alt {} up {}", num(g.offset), num(g.alt), vec3(g.up));
    }
    if let Some(t) = f.turbulence {
        let turb = &t.turbulence;
        let _ = write!(
            out,
            " turbulence {} turb_depth {} octaves {} omega {} lambda {}",
            vec3(turb.amount),
            num(t.depth),
            turb.octaves,
            num(turb.omega),
            num(turb.lambda)
        );
    }
    out.push('\n');
    out
}

fn shape_text(shape: &Shape) -> String {
    let detail = match shape {
        Shape::Cylinder { open: true } => " open".to_string(),
        Shape::Cuboid(b) => format!(" {} {}", vec3(b.lo), vec3(b.hi)),
        Shape::Cone { open, cut } => format!(" cut {}{}", num(*cut), if *open { " open" } else { "" }),
        Shape::BicubicPatch(p) => {
            let flatness = if p.flatness > 0.0 { format!(" flatness {}", num(p.flatness)) } else { String::new() };
            format!(" u_steps {} v_steps {}{flatness} triangles {}", p.u_steps, p.v_steps, p.triangle_count())
        }
        Shape::Julia(j) => julia_text(&j.params),
        _ => String::new(),
    };
    format!("{}{detail}", shape.name())
}

/// A julia fractal's parameters, after its name.
fn julia_text(p: &crate::geometry::julia::JuliaParams) -> String {
    use crate::geometry::julia::{Algebra, JuliaFn};
    let v4 = |v: glam::DVec4| format!("<{}, {}, {}, {}>", num(v.x), num(v.y), num(v.z), num(v.w));
    let algebra = match p.algebra {
        Algebra::Quaternion => "quaternion",
        Algebra::Hypercomplex => "hypercomplex",
    };
    let function = match p.function {
        JuliaFn::Pwr(x, y) => format!("pwr({}, {})", num(x), num(y)),
        f => format!("{f:?}").to_lowercase(),
    };
    format!(
        " {} {algebra} {function} max_iteration {} precision {} slice {}, {}",
        v4(p.c),
        p.max_iteration,
        num(p.precision),
        v4(p.slice),
        num(p.distance)
    )
}

/// A blob's component textures, each under the number of its component.
fn write_part_textures(out: &mut String, o: &FlatLeaf<'_>, indent: &str) {
    let deeper = format!("{indent}    ");
    for (i, part) in o.part_textures.iter().enumerate() {
        match part {
            Some(t) => {
                let _ = writeln!(out, "{indent}component {i} texture");
                write_texture(out, t, Frame::world(o.world_from_local), &deeper);
            }
            None => {
                let _ = writeln!(out, "{indent}component {i} texture (the blob's)");
            }
        }
    }
}

/// A primitive's matrix and material, each line starting with `indent`.
fn write_leaf(out: &mut String, o: &FlatLeaf<'_>, indent: &str) {
    write_matrix(out, indent, "world_from_object", &o.world_from_object);
    match o.texture {
        Some(t) => write_texture(out, t, Frame::world(o.texture_frame), indent),
        None => {
            let _ = writeln!(
                out,
                "{indent}pigment (default) {}",
                pigment_text(&Pigment::default(), Frame::world(DAffine3::IDENTITY))
            );
            let _ = writeln!(out, "{indent}finish (default)");
        }
    }
    write_part_textures(out, o, indent);
    if let Some(i) = o.interior {
        let caustics = if i.caustics == 0.0 { String::new() } else { format!(" caustics {}", num(i.caustics)) };
        let dispersion = if i.dispersion == 1.0 {
            String::new()
        } else {
            format!(" dispersion {} dispersion_samples {}", num(i.dispersion), i.dispersion_samples)
        };
        let _ = writeln!(out, "{indent}interior ior {}{caustics}{dispersion}", num(i.ior));
    }
    if let Some((t, frame)) = o.interior_texture {
        let _ = writeln!(out, "{indent}interior_texture");
        write_texture(out, t, Frame::world(frame), &format!("{indent}  "));
    }
    let flags = [
        (o.no_shadow, "no_shadow"),
        (o.no_image, "no_image"),
        (o.no_reflection, "no_reflection"),
        (o.double_illuminate, "double_illuminate"),
    ];
    for (set, word) in flags {
        if set {
            let _ = writeln!(out, "{indent}{word}");
        }
    }
    if o.light_group != NONE {
        let _ = writeln!(out, "{indent}in light_group {}", o.light_group);
    }
}

fn write_matrix(out: &mut String, indent: &str, name: &str, m: &DAffine3) {
    let _ = writeln!(out, "{indent}{name}");
    for i in 0..3 {
        let _ = writeln!(
            out,
            "{indent}  [{} {} {} | {}]",
            num(m.matrix3.x_axis[i]),
            num(m.matrix3.y_axis[i]),
            num(m.matrix3.z_axis[i]),
            num(m.translation[i])
        );
    }
}

/// Where a texture's parts sit: the world from their enclosing frame, and whether a
/// `uv_mapping` encloses them (then the frame is the surface coordinates' own).
#[derive(Clone, Copy)]
struct Frame {
    world_from_frame: DAffine3,
    uv: bool,
}

impl Frame {
    fn world(world_from_frame: DAffine3) -> Frame {
        Frame { world_from_frame, uv: false }
    }

    /// The frame inside a part that may be `uv_mapping`ed, then moved by `transform`.
    fn enter(self, uv_mapped: bool, transform: DAffine3) -> Frame {
        let start = super::build::uv_frame(self.world_from_frame, self.uv, uv_mapped);
        Frame { world_from_frame: start * transform, uv: self.uv || uv_mapped }
    }

    fn mark(self, uv_mapped: bool) -> &'static str {
        if uv_mapped && !self.uv { "uv_mapping " } else { "" }
    }
}

/// A texture's pigment, finish and normal, or its pattern of textures, then the layers
/// under it.
fn write_texture(out: &mut String, t: &Texture, frame: Frame, indent: &str) {
    if !frame.mark(t.uv_mapped).is_empty() {
        let _ = writeln!(out, "{indent}uv_mapping");
    }
    let inner = frame.enter(t.uv_mapped, DAffine3::IDENTITY);
    match &t.mapped {
        Some((m, transform)) => {
            let frame = inner.enter(false, transform.matrix());
            let _ =
                writeln!(out, "{indent}texture pattern {}{}", spec_text(&m.spec), frame_text(&frame.world_from_frame));
            let entries: Vec<(String, &Texture)> = match &m.entries {
                Entries::List(l) => l.iter().enumerate().map(|(i, e)| (format!("entry {i}"), &**e)).collect(),
                Entries::Map(map) | Entries::Average(map) => {
                    map.iter().map(|(v, e)| (format!("[{}]", num(*v)), &**e)).collect()
                }
            };
            for (key, e) in entries {
                let _ = writeln!(out, "{indent}  {key}");
                write_texture(out, e, frame, &format!("{indent}    "));
            }
        }
        None => {
            let _ = writeln!(out, "{indent}pigment {}", pigment_text(&t.pigment, inner));
            let _ = writeln!(out, "{indent}finish {}", finish_text(&t.finish));
            if let Some(n) = &t.normal {
                let mark = inner.mark(n.uv_mapped);
                let frame = inner.enter(n.uv_mapped, n.transform.matrix());
                let _ = writeln!(
                    out,
                    "{indent}{mark}normal {} amount {}{}",
                    spec_text(&n.spec),
                    num(n.amount),
                    frame_text(&frame.world_from_frame)
                );
            }
        }
    }
    if let Some(u) = &t.under {
        let _ = writeln!(out, "{indent}layer under");
        write_texture(out, u, frame, &format!("{indent}  "));
    }
}

fn pigment_text(p: &Pigment, frame: Frame) -> String {
    let mark = frame.mark(p.uv_mapped);
    let frame = frame.enter(p.uv_mapped, p.transform.matrix());
    match &p.pattern {
        Pattern::Solid(c) => format!("{mark}{}", colour_text(c)),
        Pattern::Mapped(m) => {
            let entries: Vec<String> = match &m.entries {
                Entries::List(l) => l.iter().map(|e| pigment_text(e, frame)).collect(),
                Entries::Map(map) | Entries::Average(map) => {
                    map.iter().map(|(v, e)| format!("[{} {}]", num(*v), pigment_text(e, frame))).collect()
                }
            };
            format!("{mark}{}({}){}", spec_text(&m.spec), entries.join(", "), frame_text(&frame.world_from_frame))
        }
    }
}

/// A pattern with the modifiers that differ from its defaults.
fn spec_text(spec: &crate::pattern::spec::PatternSpec) -> String {
    let name = format!("{:?}", spec.pattern);
    let mut s = name.split([' ', '(', '{']).next().unwrap_or("").to_lowercase();
    if let crate::pattern::patterns::Pattern::Gradient(v) = spec.pattern {
        let _ = write!(s, " {}", vec3(v));
    }
    if let crate::pattern::patterns::Pattern::Image(m) = &spec.pattern {
        let _ = write!(s, " {:?} {:?} {:?}", m.texels, m.map_type, m.interpolate);
        if m.once {
            s.push_str(" once");
        }
        if m.bump {
            s.push_str(" bump_map");
        }
        if m.value != crate::pattern::image::ImageValue::Grey {
            let _ = write!(s, " {:?}", m.value);
        }
    }
    let default = crate::pattern::spec::PatternSpec::new(spec.pattern.clone());
    if spec.frequency != default.frequency {
        let _ = write!(s, " frequency {}", num(spec.frequency));
    }
    if spec.phase != default.phase {
        let _ = write!(s, " phase {}", num(spec.phase));
    }
    if let Some(w) = spec.wave {
        let _ = write!(s, " {}_wave", format!("{w:?}").to_lowercase());
    }
    if let Some(t) = spec.turbulence {
        let _ = write!(s, " turbulence {}", vec3(t.amount));
    }
    if !spec.warps.is_empty() {
        let _ = write!(s, " warps {}", spec.warps.len());
    }
    s
}

fn frame_text(m: &DAffine3) -> String {
    if *m == DAffine3::IDENTITY {
        return String::new();
    }
    format!(
        " world_from_pattern [{} {} {} {} {} {} {} {} {} | {}]",
        num(m.matrix3.x_axis.x),
        num(m.matrix3.y_axis.x),
        num(m.matrix3.z_axis.x),
        num(m.matrix3.x_axis.y),
        num(m.matrix3.y_axis.y),
        num(m.matrix3.z_axis.y),
        num(m.matrix3.x_axis.z),
        num(m.matrix3.y_axis.z),
        num(m.matrix3.z_axis.z),
        vec3(m.translation)
    )
}

fn colour_text(c: &Colour) -> String {
    format!("rgbft <{}, {}, {}, {}, {}>", num(c.rgb.x), num(c.rgb.y), num(c.rgb.z), num(c.filter), num(c.transmit))
}

/// Only the fields that differ from the default, so a dump reads like the source.
fn finish_text(f: &Finish) -> String {
    let d = Finish::default();
    let mut parts = Vec::new();
    let mut field = |name: &str, v: String, default: String| {
        if v != default {
            parts.push(format!("{name} {v}"));
        }
    };
    field("ambient", vec3(f.ambient), vec3(d.ambient));
    field("emission", vec3(f.emission), vec3(d.emission));
    field("diffuse", num(f.diffuse), num(d.diffuse));
    field("diffuse_back", num(f.diffuse_back), num(d.diffuse_back));
    field("brilliance", num(f.brilliance), num(d.brilliance));
    field("phong", num(f.phong), num(d.phong));
    field("phong_size", num(f.phong_size), num(d.phong_size));
    field("specular", num(f.specular), num(d.specular));
    field("roughness", num(f.roughness), num(d.roughness));
    field("metallic", num(f.metallic), num(d.metallic));
    let r = &f.reflection;
    if !r.is_none() {
        let mut s = format!("{{{} {}", vec3(r.min), vec3(r.max));
        if r.fresnel {
            s.push_str(" fresnel");
        }
        if r.falloff != 1.0 {
            let _ = write!(s, " falloff {}", num(r.falloff));
        }
        if r.exponent != 1.0 {
            let _ = write!(s, " exponent {}", num(r.exponent));
        }
        if r.metallic != 0.0 {
            let _ = write!(s, " metallic {}", num(r.metallic));
        }
        s.push('}');
        parts.push(format!("reflection {s}"));
    }
    let i = &f.irid;
    if *i != d.irid {
        parts.push(format!(
            "irid {{{} thickness {} turbulence {}}}",
            num(i.amount),
            num(i.thickness),
            num(i.turbulence)
        ));
    }
    if parts.is_empty() { "(default)".into() } else { parts.join(" ") }
}

fn vec3(v: DVec3) -> String {
    format!("<{}, {}, {}>", num(v.x), num(v.y), num(v.z))
}

/// Six decimals, trailing zeros dropped, and no negative zero.
pub fn num(v: f64) -> String {
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}
