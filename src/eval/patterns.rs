//! Reading patterns: the pattern keyword with its own parameters, the modifiers every
//! pattern takes (`frequency`, waves, `turbulence`, `warp { }`, ...), and the maps
//! (`color_map`, `pigment_map`, `normal_map`, `texture_map`, `slope_map`).
//!
//! One reader serves `pigment { }`, `normal { }` and `texture { }`: each body hands its
//! settings to [`Evaluator::pattern_setting`] and its blocks to
//! [`Evaluator::pattern_block`] first, and builds its own entries.

use glam::{DVec2, DVec3};

use super::context::{describe, misplaced};
use super::value::Value;
use super::{Dialect, EvalResult, Evaluator, Sink, error};
use crate::diag::{Diagnostic, Severity, Span};
use crate::pattern::cellular::Crackle;
use crate::pattern::fractals::{Fractal, FractalKind, MagnetType};
use crate::pattern::noise::NoiseGenerator;
use crate::pattern::pavement::{self, Pavement};
use crate::pattern::tiling::TILING_COUNT;
use std::rc::Rc;
use std::sync::Arc;

use crate::pattern::patterns::{Altitude, Facets, Pattern, PointClosure, Slope, SlopeTowards};
use crate::pattern::spec::PatternSpec;
use crate::pattern::turbulence::Turbulence;
use crate::pattern::warp::{BlackHole, Mapping, MappingKind, Repeat, Warp};
use crate::pattern::wave::Wave;
use crate::scene::build::{StandalonePigment, over_budget};
use crate::scene::graph::{MAX_MAP_ENTRIES, MapOf, Pigment, SlopeMap};
use crate::scene::probe::Probe;
use crate::syntax::ast::{Block, Expr, Item, ItemKind, MapEntry, Setting};
use crate::syntax::keywords::Kw;

/// Where a pattern is read, for the patterns and modifiers that only belong in some.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PatternUse {
    Pigment,
    Normal,
    Texture,
}

impl PatternUse {
    fn block(self) -> &'static str {
        match self {
            PatternUse::Pigment => "a pigment",
            PatternUse::Normal => "a normal",
            PatternUse::Texture => "a texture",
        }
    }
}

/// A pattern as read so far. Modifiers may come before or after the pattern keyword;
/// they are applied when the pattern is complete.
#[derive(Default)]
pub(crate) struct PatternDraft {
    pub pattern: Option<Pattern>,
    /// Where the pattern keyword was written.
    pub at: Option<Span>,
    pub warps: Vec<Warp>,
    turbulence: Option<DVec3>,
    octaves: Option<u32>,
    omega: Option<f64>,
    lambda: Option<f64>,
    frequency: Option<f64>,
    phase: Option<f64>,
    wave: Option<Wave>,
    generator: Option<NoiseGenerator>,
    magnet: Option<MagnetType>,
}

impl PatternDraft {
    /// A draft continuing the pattern of `spec` (a declared pigment edited further).
    pub fn from_spec(spec: &PatternSpec) -> PatternDraft {
        PatternDraft {
            pattern: Some(spec.pattern.clone()),
            warps: spec.warps.clone(),
            turbulence: spec.turbulence.map(|t| t.amount),
            octaves: spec.turbulence.map(|t| t.octaves),
            omega: spec.turbulence.map(|t| t.omega),
            lambda: spec.turbulence.map(|t| t.lambda),
            frequency: Some(spec.frequency),
            phase: Some(spec.phase),
            wave: spec.wave,
            generator: spec.generator,
            ..PatternDraft::default()
        }
    }

    /// The checks that need the whole pattern block: a pavement's pattern number against its
    /// tile size (POV-Ray reads the three settings in any order), and the pavements rayscene
    /// does not draw.
    pub fn check(&self) -> EvalResult<()> {
        let Some(Pattern::Pavement(p)) = &self.pattern else { return Ok(()) };
        let at = self.at.unwrap_or_default();
        let Some(count) = pavement::pattern_count(p.sides, p.tiles) else {
            return error(
                format!("a pavement of {}-sided cells has tiles of 1 to 5 cells", p.sides),
                at,
                format!("number_of_tiles {}", p.tiles),
            )
            .map_err(|e| e.with_help("not every tile of six hexagons paves the plane, and POV-Ray has none"));
        };
        if p.pattern > count {
            return error(
                format!("pattern {} is out of range: tiles of {} cells have patterns 1 to {count}", p.pattern, p.tiles),
                at,
                "this pavement",
            )
            .map_err(|e| {
                e.with_help(
                    "for 1 to 6 cells: triangles 1, 1, 1, 3, 4, 12 patterns; squares 1, 1, 2, 5, 12, 35; \
                     hexagons 1, 1, 3, 7, 22",
                )
            });
        }
        if !pavement::available(p.sides) {
            return Err(Diagnostic::error(
                "rayscene::unsupported",
                format!("a pavement of {}-sided cells is not available in rayscene", p.sides),
                at,
            )
            .with_label("not available")
            .with_help("rayscene draws square pavements: write `number_of_sides 4`")
            .into());
        }
        Ok(())
    }

    /// Whether the pattern is `average`, whose map holds weights.
    pub fn is_average(&self) -> bool {
        self.pattern == Some(Pattern::Average)
    }

    /// The finished pattern with its modifiers, or `None` if no pattern was named.
    pub fn spec(&self) -> Option<PatternSpec> {
        let pattern = self.pattern.clone()?;
        let mut spec = PatternSpec::new(pattern);
        spec.warps = self.warps.clone();
        if let Some(amount) = self.turbulence {
            let d = Turbulence::default();
            spec.turbulence = Some(Turbulence {
                amount,
                octaves: self.octaves.unwrap_or(d.octaves),
                omega: self.omega.unwrap_or(d.omega),
                lambda: self.lambda.unwrap_or(d.lambda),
            });
        }
        // Block patterns ignore frequency and phase, as POV-Ray does.
        if spec.pattern.block_count().is_none() {
            spec.frequency = self.frequency.unwrap_or(spec.frequency);
            spec.phase = self.phase.unwrap_or(spec.phase);
        }
        spec.wave = self.wave.or(spec.wave);
        spec.generator = self.generator.or(spec.generator);
        Some(spec)
    }
}

impl Evaluator<'_> {
    /// Reads `s` into `draft` if it names a pattern or a pattern modifier. Returns the
    /// values written after a pattern keyword that the pattern does not use itself: a
    /// block pattern's entries (`checker Red, Blue`) or a normal's amount (`bumps 0.5`),
    /// or `None` if `s` is not about patterns.
    pub(crate) fn pattern_setting<'s>(
        &mut self,
        draft: &mut PatternDraft,
        s: &'s Setting,
        used: PatternUse,
    ) -> EvalResult<Option<&'s [Expr]>> {
        if let Some(pattern) = self.pattern_keyword(draft, s, used)? {
            draft.pattern = Some(pattern);
            draft.at = Some(s.keyword_span);
            let own = own_values(s.kw);
            return Ok(Some(&s.args[own.min(s.args.len())..]));
        }
        if self.pattern_modifier(draft, s)? {
            return Ok(Some(&[]));
        }
        Ok(None)
    }

    /// The pattern a keyword names, with its own parameters.
    fn pattern_keyword(
        &mut self,
        draft: &mut PatternDraft,
        s: &Setting,
        used: PatternUse,
    ) -> EvalResult<Option<Pattern>> {
        let arg = |i: usize| s.args.get(i);
        Ok(Some(match s.kw {
            Kw::Agate => Pattern::Agate { turb: 1.0 },
            Kw::Aoi => Pattern::Aoi,
            Kw::Average => Pattern::Average,
            Kw::Boxed => Pattern::Boxed,
            Kw::Bozo => Pattern::Bozo,
            Kw::Brick => Pattern::Brick { size: DVec3::new(8.0, 3.0, 4.5), mortar: 0.5 },
            Kw::Bumps => Pattern::Bumps,
            Kw::Cells => Pattern::Cells,
            Kw::Checker => Pattern::Checker,
            Kw::Crackle => Pattern::Crackle(Crackle::default()),
            Kw::Cubic => Pattern::Cubic,
            Kw::Cylindrical => Pattern::Cylindrical,
            Kw::Dents => Pattern::Dents,
            Kw::Facets => {
                if used != PatternUse::Normal {
                    return error(
                        "`facets` is a normal pattern only",
                        s.keyword_span,
                        format!("not allowed in {}", used.block()),
                    )
                    .map_err(|e| e.with_help("write it in `normal { facets }`"));
                }
                Pattern::Facets(Facets::Size(0.1))
            }
            Kw::Gradient => Pattern::Gradient(self.setting_vec3(s)?),
            Kw::Granite => Pattern::Granite,
            Kw::Hexagon => Pattern::Hexagon,
            Kw::Leopard => Pattern::Leopard,
            Kw::Marble => Pattern::Marble,
            Kw::Onion => Pattern::Onion,
            Kw::Pavement => Pattern::Pavement(Pavement::default()),
            Kw::Planar => Pattern::Planar,
            Kw::Quilted => Pattern::Quilted { control0: 1.0, control1: 1.0 },
            Kw::Radial => Pattern::Radial,
            Kw::Ripples => Pattern::Ripples,
            Kw::Spherical => Pattern::Spherical,
            Kw::Spiral1 => Pattern::Spiral1(self.setting_float(s)?),
            Kw::Spiral2 => Pattern::Spiral2(self.setting_float(s)?),
            Kw::Spotted => Pattern::Spotted,
            Kw::Square => Pattern::Square,
            Kw::Tiling => Pattern::Tiling(self.tiling_number(s)?),
            Kw::Triangular => Pattern::Triangular,
            Kw::Waves => Pattern::Waves,
            Kw::Wood => Pattern::Wood,
            Kw::Wrinkles => Pattern::Wrinkles,
            Kw::Slope => {
                let values: Vec<&Expr> = s.args.iter().collect();
                self.slope(None, &values, None, s.keyword_span)?
            }
            Kw::Mandel => {
                let iterations = match arg(0) {
                    Some(e) => self.iterations(e)?,
                    None => 64,
                };
                let kind = match draft.magnet {
                    Some(t) => FractalKind::MagnetMandel(t),
                    None => FractalKind::Mandel,
                };
                Pattern::Fractal(Fractal::new(kind, iterations))
            }
            Kw::Julia => {
                let Some(c) = arg(0) else {
                    return error("`julia` needs its complex constant", s.keyword_span.after(), "missing `<re, im>`");
                };
                let c = self.eval_vec3(c, "for `julia`")?;
                let iterations = match arg(1) {
                    Some(e) => self.iterations(e)?,
                    None => 64,
                };
                let c = DVec2::new(c.x, c.y);
                let kind = match draft.magnet {
                    Some(t) => FractalKind::MagnetJulia(t, c),
                    None => FractalKind::Julia(c),
                };
                Pattern::Fractal(Fractal::new(kind, iterations))
            }
            _ => return Ok(None),
        }))
    }

    /// A pattern written as a block inside a pigment, normal or texture, read into
    /// `draft`: `b` is `pigment_pattern { }` or `slope { }`.
    pub(crate) fn pattern_block(&mut self, draft: &mut PatternDraft, b: &Block) -> EvalResult<()> {
        let pattern = if b.kw == Kw::PigmentPattern { self.pigment_pattern(b)? } else { self.slope_block(b)? };
        draft.pattern = Some(pattern);
        draft.at = Some(b.keyword);
        Ok(())
    }

    /// `slope { <D> [, lo, hi] [altitude <A> [, lo, hi]] }` or `slope { point_at <P> ... }`.
    fn slope_block(&mut self, b: &Block) -> EvalResult<Pattern> {
        let (mut values, mut point_at, mut altitude) = (Vec::new(), None, None);
        for item in &b.items {
            match &item.kind {
                ItemKind::Value(e) => values.push(e),
                ItemKind::Setting(s) if s.kw == Kw::PointAt && values.is_empty() && point_at.is_none() => {
                    point_at = Some(self.setting_vec3(s)?);
                }
                ItemKind::Setting(s) if s.kw == Kw::Altitude && altitude.is_none() => altitude = Some(s),
                _ => return misplaced(item, &describe(item), "`slope { }`"),
            }
        }
        let altitude = match altitude {
            Some(s) => Some(self.slope_altitude(s, point_at.is_some())?),
            None => None,
        };
        self.slope(point_at, &values, altitude, b.keyword)
    }

    /// `pigment_pattern { PIGMENT }`: the grey of the pigment (0.297 r + 0.589 g + 0.114 b,
    /// as POV-Ray weighs them); like any value, one outside 0..1 wraps (1.5 looks like 0.5).
    fn pigment_pattern(&mut self, b: &Block) -> EvalResult<Pattern> {
        let pigment = self.pigment(b, Pigment::default())?;
        let flat = StandalonePigment::new(&pigment, &self.memory).map_err(|e| over_budget(e, b.span))?;
        let grey = move |p: DVec3| {
            let [r, g, b, ..] = flat.at(p);
            crate::colour::grey(DVec3::new(r, g, b))
        };
        Ok(Pattern::Function(PointClosure(Arc::new(grey))))
    }

    /// `object { OBJECT A, B }`: the inside test into `draft`; returns the entries' items
    /// (at most two), for the block reading it to turn into its own kind of entry.
    pub(crate) fn object_pattern<'b>(&mut self, draft: &mut PatternDraft, b: &'b Block) -> EvalResult<&'b [Item]> {
        let Some((first, entries)) = b.items.split_first() else {
            return error("the `object` pattern needs an object", b.span, "no object")
                .map_err(|e| e.with_help("write `object { Shape color Outside, color Inside }`"));
        };
        let node = match &first.kind {
            ItemKind::Value(e) => match self.eval(e)? {
                Value::Object(o) => o,
                other => {
                    return error(
                        format!("the `object` pattern takes an object first, found {}", other.type_name()),
                        e.span,
                        "not an object",
                    )
                    .map_err(|e| e.with_help("declare the object first: `#declare Shape = sphere { 0, 1 }`"));
                }
            },
            ItemKind::Block(o) if o.kw.is_object() => Rc::new(self.object(o)?),
            _ => return misplaced(first, &describe(first), "the `object` pattern, which takes an object first"),
        };
        if let Some(extra) = entries.get(2) {
            let found = format!("the `object` pattern takes at most 2 entries, found {}", entries.len());
            return error(found, extra.span, "one entry too many")
                .map_err(|e| e.with_help("the first entry is used outside the object, the second inside"));
        }
        let probe = Arc::new(Probe::new(&node, &self.memory)?);
        let inside = move |p: DVec3| probe.inside(p);
        draft.pattern = Some(Pattern::Object(PointClosure(Arc::new(inside))));
        draft.at = Some(b.keyword);
        Ok(entries)
    }

    /// `slope`'s direction (unless it aims at `point_at`) and its optional range.
    fn slope(
        &mut self,
        point_at: Option<DVec3>,
        values: &[&Expr],
        altitude: Option<Altitude>,
        at: Span,
    ) -> EvalResult<Pattern> {
        let (towards, rest) = match point_at {
            Some(q) => (SlopeTowards::Point(q), values),
            None => {
                let Some((first, rest)) = values.split_first() else {
                    return error("`slope` needs a direction", at.after(), "missing `<x, y, z>`")
                        .map_err(|e| e.with_help("write the direction the slope is measured against: `slope { y }`"));
                };
                let d = self.eval_vec3(first, "for the slope's direction")?;
                (SlopeTowards::Direction(d.normalize_or_zero(), d.length()), rest)
            }
        };
        if let SlopeTowards::Direction(DVec3::ZERO, _) = towards {
            return error("the slope's direction has zero length", values[0].span, "no direction");
        }
        let range = self.slope_range(rest, "`Lo_slope, Hi_slope`")?;
        Ok(Pattern::Slope(Slope { towards, range, altitude }))
    }

    /// `altitude <A> [, Lo_alt, Hi_alt]`.
    fn slope_altitude(&mut self, s: &Setting, aims_at_point: bool) -> EvalResult<Altitude> {
        if aims_at_point {
            return error("`altitude` does not go with `point_at`", s.keyword_span, "not with `point_at`")
                .map_err(|e| e.with_help("measure the slope against a direction to add an altitude"));
        }
        let a = self.eval_vec3(&s.args[0], "for `altitude`")?;
        if a == DVec3::ZERO {
            return error("the altitude's direction has zero length", s.args[0].span, "no direction");
        }
        let rest: Vec<&Expr> = s.args[1..].iter().collect();
        let range = self.slope_range(&rest, "`Lo_alt, Hi_alt`")?;
        Ok(Altitude { direction: a.normalize(), weight: a.length(), range })
    }

    /// The two numbers of a slope's or an altitude's range, or 0 and 1 without them.
    fn slope_range(&mut self, values: &[&Expr], what: &str) -> EvalResult<(f64, f64)> {
        match values {
            [] => Ok((0.0, 1.0)),
            [lo, hi] => Ok((self.eval_float(lo)?, self.eval_float(hi)?)),
            [only] => error(format!("the range needs two numbers: {what}"), only.span.after(), "the second is missing"),
            [_, _, extra, ..] => error(format!("the range takes two numbers: {what}"), extra.span, "one too many"),
        }
    }

    /// `number_of_sides`: 3, 4 or 6 (truncated, as POV-Ray reads it).
    fn pavement_sides(&mut self, s: &Setting) -> EvalResult<u32> {
        let n = self.setting_float(s)?.trunc();
        if ![3.0, 4.0, 6.0].contains(&n) {
            return error("`number_of_sides` must be 3, 4 or 6", self_arg(s)?.span, "not 3, 4 or 6")
                .map_err(|e| e.with_help("3 paves with triangles, 4 with squares, 6 with hexagons"));
        }
        Ok(n as u32)
    }

    /// `number_of_tiles` or `pattern`: a whole number from 1 to `max` (truncated); how far
    /// `pattern` may go depends on the other two, checked when the pattern is complete.
    fn pavement_count(&mut self, s: &Setting, max: u32, what: &str) -> EvalResult<u32> {
        let n = self.setting_float(s)?.trunc();
        if !(1.0..=f64::from(max)).contains(&n) {
            let range = if max == u32::MAX { "1 or more".to_string() } else { format!("between 1 and {max}") };
            return error(format!("`{what}` must be {range}"), self_arg(s)?.span, "out of range").map_err(|e| {
                e.with_help("a pavement's tile has 1 to 6 cells (1 to 5 hexagons), its patterns are numbered from 1")
            });
        }
        Ok(n as u32)
    }

    /// `interior` or `exterior` of a pavement: one number (any, truncated).
    fn pavement_shape(&mut self, s: &Setting) -> EvalResult<i64> {
        if s.args.len() != 1 {
            return error(format!("`{}` of a pavement takes one value", s.kw.text()), s.keyword_span, "one value")
                .map_err(|e| e.with_help("0 keeps the corner square, 1 cuts it, 2 rounds it"));
        }
        Ok(self.setting_float(s)? as i64)
    }

    /// `tiling N`: POV-Ray truncates N and refuses what is not 1 to 27.
    fn tiling_number(&mut self, s: &Setting) -> EvalResult<u32> {
        let n = self.setting_float(s)?.trunc();
        if !(1.0..=f64::from(TILING_COUNT)).contains(&n) {
            let span = s.args.first().map_or(s.keyword_span, |e| e.span);
            return error(format!("the tiling number must be between 1 and {TILING_COUNT}"), span, "out of range")
                .map_err(|e| {
                    e.with_help("`tiling 1` is squares, `tiling 2` hexagons, ... `tiling 27` Penrose rhombs")
                });
        }
        Ok(n as u32)
    }

    fn iterations(&mut self, e: &Expr) -> EvalResult<u32> {
        let n = self.eval_float(e)?;
        if !(1.0..=1e9).contains(&n) {
            return error("the iteration count must be between 1 and 1000000000", e.span, "out of range");
        }
        Ok(n as u32)
    }

    /// A modifier of the pattern (or of the pattern named in `draft`); `false` if `s`
    /// is none.
    fn pattern_modifier(&mut self, draft: &mut PatternDraft, s: &Setting) -> EvalResult<bool> {
        match s.kw {
            Kw::Frequency => draft.frequency = Some(self.setting_float(s)?),
            Kw::Phase => draft.phase = Some(self.setting_float(s)?),
            Kw::RampWave => draft.wave = Some(Wave::Ramp),
            Kw::TriangleWave => draft.wave = Some(Wave::Triangle),
            Kw::SineWave => draft.wave = Some(Wave::Sine),
            Kw::ScallopWave => draft.wave = Some(Wave::Scallop),
            Kw::CubicWave => draft.wave = Some(Wave::Cubic),
            Kw::PolyWave => {
                let e = if s.args.is_empty() { 1.0 } else { self.setting_float(s)? };
                draft.wave = Some(Wave::Poly(e));
            }
            Kw::Turbulence => draft.turbulence = Some(self.setting_vec3(s)?),
            Kw::Octaves => {
                let n = self.setting_float(s)?;
                if !(1.0..=10.0).contains(&n) {
                    return error("`octaves` must be between 1 and 10", s.args[0].span, "out of range");
                }
                draft.octaves = Some(n as u32);
            }
            Kw::Omega => draft.omega = Some(self.setting_float(s)?),
            Kw::Lambda => draft.lambda = Some(self.setting_float(s)?),
            Kw::NoiseGenerator => {
                let n = self.setting_float(s)?;
                if ![1.0, 2.0, 3.0].contains(&n) {
                    return error("`noise_generator` is 1, 2 or 3", s.args[0].span, "not 1, 2 or 3");
                }
                draft.generator = Some(NoiseGenerator::from_number(n as i64));
            }
            Kw::Magnet => {
                let n = self.setting_float(s)?;
                draft.magnet = Some(if n == 2.0 { MagnetType::Two } else { MagnetType::One });
            }
            _ => return self.pattern_parameter(draft, s),
        }
        Ok(true)
    }

    /// A parameter of one particular pattern (`mortar`, `control0`, `metric`, ...).
    fn pattern_parameter(&mut self, draft: &mut PatternDraft, s: &Setting) -> EvalResult<bool> {
        let kw = s.kw;
        let owner = match kw {
            Kw::AgateTurb => "agate",
            Kw::BrickSize | Kw::Mortar => "brick",
            Kw::Control0 | Kw::Control1 => "quilted",
            Kw::Metric | Kw::Form | Kw::Offset | Kw::Solid => "crackle",
            Kw::Exponent | Kw::MaxIteration | Kw::Exterior | Kw::Interior => "mandel",
            Kw::NumberOfSides | Kw::NumberOfTiles | Kw::Pattern => "pavement",
            Kw::Coords | Kw::Size => "facets",
            _ => return Ok(false),
        };
        let wrong = || {
            error(
                format!("`{}` belongs to the `{owner}` pattern", kw.text()),
                s.keyword_span,
                "no such pattern before it",
            )
        };
        let Some(pattern) = draft.pattern.as_mut() else { return wrong() };
        match (pattern, kw) {
            (Pattern::Agate { turb }, Kw::AgateTurb) => *turb = self.setting_float(s)?,
            (Pattern::Brick { size, .. }, Kw::BrickSize) => *size = self.setting_vec3(s)?,
            (Pattern::Brick { mortar, .. }, Kw::Mortar) => *mortar = self.setting_float(s)?,
            (Pattern::Quilted { control0, .. }, Kw::Control0) => *control0 = self.setting_float(s)?,
            (Pattern::Quilted { control1, .. }, Kw::Control1) => *control1 = self.setting_float(s)?,
            (Pattern::Crackle(c), Kw::Metric) => c.metric = self.setting_float(s)?,
            (Pattern::Crackle(c), Kw::Form) => c.form = self.setting_vec3(s)?,
            (Pattern::Crackle(c), Kw::Offset) => c.offset = self.setting_float(s)?,
            (Pattern::Crackle(c), Kw::Solid) => c.solid = self.flag(s)?,
            (Pattern::Fractal(f), Kw::Exponent) => f.exponent = self.setting_float(s)?.clamp(2.0, 33.0) as u32,
            (Pattern::Fractal(f), Kw::MaxIteration) => f.max_iteration = self.iterations(self_arg(s)?)?,
            (Pattern::Fractal(f), Kw::Exterior | Kw::Interior) => {
                let [kind, factor] = s.args.as_slice() else {
                    return error(format!("`{}` takes a type and a factor", kw.text()), s.keyword_span, "two values");
                };
                let pair = (self.eval_float(kind)?.clamp(0.0, 8.0) as u8, self.eval_float(factor)?);
                if kw == Kw::Exterior { f.exterior = pair } else { f.interior = pair }
            }
            (Pattern::Pavement(p), Kw::NumberOfSides) => p.sides = self.pavement_sides(s)?,
            (Pattern::Pavement(p), Kw::NumberOfTiles) => p.tiles = self.pavement_count(s, 6, "number_of_tiles")?,
            (Pattern::Pavement(p), Kw::Pattern) => p.pattern = self.pavement_count(s, u32::MAX, "pattern")?,
            (Pattern::Pavement(p), Kw::Form) => p.form = self.setting_float(s)? as i64,
            (Pattern::Pavement(p), Kw::Interior) => p.interior = self.pavement_shape(s)?,
            (Pattern::Pavement(p), Kw::Exterior) => p.exterior = self.pavement_shape(s)?,
            (Pattern::Facets(f), Kw::Coords) => *f = Facets::Coords(self.setting_float(s)?),
            (Pattern::Facets(f), Kw::Size) => *f = Facets::Size(self.setting_float(s)?),
            _ => return wrong(),
        }
        Ok(true)
    }

    /// `warp { ... }`.
    pub(crate) fn warp_block(&mut self, b: &Block) -> EvalResult<Warp> {
        let mut sink = WarpBody { warp: None, turbulence: Turbulence::default() };
        self.run(&b.items, &mut sink)?;
        match sink.warp {
            Some(w) => Ok(w),
            None => error("this `warp { }` names no warp", b.span, "empty warp")
                .map_err(|e| e.with_help("write `warp { turbulence 0.5 }`, `warp { repeat x }`, ...")),
        }
    }
}

fn self_arg(s: &Setting) -> EvalResult<&Expr> {
    match s.args.as_slice() {
        [one] => Ok(one),
        _ => error(format!("`{}` takes one value", s.kw.text()), s.keyword_span, "one value"),
    }
}

/// How many of a pattern keyword's values are its own parameters.
fn own_values(kw: Kw) -> usize {
    match kw {
        Kw::Gradient | Kw::Spiral1 | Kw::Spiral2 | Kw::Mandel | Kw::Tiling => 1,
        Kw::Julia => 2,
        Kw::Slope => 3,
        _ => 0,
    }
}

struct WarpBody {
    warp: Option<Warp>,
    turbulence: Turbulence,
}

impl WarpBody {
    fn set(&mut self, w: Warp, span: Span) -> EvalResult<()> {
        if self.warp.is_some() {
            return error("a `warp { }` holds one warp", span, "a second warp")
                .map_err(|e| e.with_help("write each warp in its own `warp { }`, in the order they apply"));
        }
        self.warp = Some(w);
        Ok(())
    }

    fn modify(&mut self, ev: &mut Evaluator<'_>, s: &Setting) -> EvalResult<bool> {
        let f = |ev: &mut Evaluator<'_>| ev.setting_float(s);
        match (&mut self.warp, s.kw) {
            (Some(Warp::Turbulence(t)), Kw::Octaves) => t.octaves = f(ev)?.clamp(1.0, 10.0) as u32,
            (Some(Warp::Turbulence(t)), Kw::Omega) => t.omega = f(ev)?,
            (Some(Warp::Turbulence(t)), Kw::Lambda) => t.lambda = f(ev)?,
            (Some(Warp::Repeat(r)), Kw::Offset) => r.offset = ev.setting_vec3(s)?,
            (Some(Warp::Repeat(r)), Kw::Flip) => r.flip = ev.setting_vec3(s)?,
            (Some(Warp::BlackHole(h)), Kw::Strength) => h.strength = f(ev)?,
            (Some(Warp::BlackHole(h)), Kw::Falloff) => h.falloff = f(ev)?,
            (Some(Warp::BlackHole(h)), Kw::Inverse) => h.inverse = true,
            (Some(Warp::BlackHole(h)), Kw::Repeat) => h.repeat = ev.setting_vec3(s)?,
            (Some(Warp::BlackHole(h)), Kw::Turbulence) => h.turbulence = ev.setting_vec3(s)?,
            (Some(Warp::Mapping(m)), Kw::Orientation) => m.orientation = ev.setting_vec3(s)?,
            (Some(Warp::Mapping(m)), Kw::DistExp) => m.dist_exp = f(ev)?,
            (Some(Warp::Mapping(m)), Kw::MajorRadius) => m.major_radius = f(ev)?,
            (None, Kw::Octaves) => self.turbulence.octaves = f(ev)?.clamp(1.0, 10.0) as u32,
            (None, Kw::Omega) => self.turbulence.omega = f(ev)?,
            (None, Kw::Lambda) => self.turbulence.lambda = f(ev)?,
            _ => return Ok(false),
        }
        Ok(true)
    }
}

impl Sink for WarpBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        let ItemKind::Setting(s) = &item.kind else {
            return misplaced(item, &describe(item), "a `warp { }`");
        };
        let mapping = |kind| Mapping { kind, orientation: DVec3::Z, dist_exp: 0.0, major_radius: 1.0 };
        let warp = match s.kw {
            // Inside a black hole, `turbulence` is the hole's own, read by `modify`.
            Kw::Turbulence if !matches!(self.warp, Some(Warp::BlackHole(_))) => {
                let amount = ev.setting_vec3(s)?;
                Warp::Turbulence(Turbulence { amount, ..self.turbulence })
            }
            Kw::Repeat if self.warp.is_none() => {
                Warp::Repeat(Repeat { direction: ev.setting_vec3(s)?, offset: DVec3::ZERO, flip: DVec3::ZERO })
            }
            Kw::BlackHole => {
                let [c, r] = s.args.as_slice() else {
                    return error("`black_hole` takes a centre and a radius", s.keyword_span, "two values");
                };
                Warp::BlackHole(BlackHole {
                    center: ev.eval_vec3(c, "for the centre")?,
                    radius: ev.eval_float(r)?,
                    strength: 1.0,
                    falloff: 2.0,
                    inverse: false,
                    repeat: DVec3::ZERO,
                    turbulence: DVec3::ZERO,
                })
            }
            Kw::Cylindrical => Warp::Mapping(mapping(MappingKind::Cylindrical)),
            Kw::Spherical => Warp::Mapping(mapping(MappingKind::Spherical)),
            Kw::Toroidal => Warp::Mapping(mapping(MappingKind::Toroidal)),
            Kw::Cubic => Warp::Mapping(mapping(MappingKind::Cubic)),
            Kw::Planar => {
                let (normal, distance) = match s.args.as_slice() {
                    [] => (DVec3::Z, 0.0),
                    [n, d] => (ev.eval_vec3(n, "for the plane's normal")?, ev.eval_float(d)?),
                    _ => {
                        return error("`planar` takes a normal and a distance", s.keyword_span, "two values")
                            .map_err(|e| e.with_help("write `planar z, 0` (the source plane), or `planar` alone"));
                    }
                };
                Warp::Planar { normal, distance }
            }
            _ => {
                if self.modify(ev, s)? {
                    return Ok(());
                }
                return misplaced(item, &describe(item), "a `warp { }`");
            }
        };
        self.set(warp, s.keyword_span)
    }
}

/// Reads a map block's entries where they stand, so that the directives among them
/// (`#local`, `#while`, `#if`, macro calls) run between them as anywhere else.
struct MapSink<T, F> {
    kw: Kw,
    /// The values are an `average`'s weights, of any size and order.
    weights: bool,
    entries: Vec<(f64, T)>,
    entry: F,
}

impl<T, F> Sink for MapSink<T, F>
where
    F: FnMut(&mut Evaluator<'_>, &MapEntry, Span) -> EvalResult<T>,
{
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        let ItemKind::MapEntry(e) = &item.kind else {
            return misplaced(item, &describe(item), &format!("a `{}`", self.kw.text()));
        };
        if self.entries.len() == MAX_MAP_ENTRIES {
            return error(
                format!("a `{}` holds at most {MAX_MAP_ENTRIES} entries", self.kw.text()),
                item.span,
                "one entry too many",
            );
        }
        let v = ev.eval_float(&e.key)?;
        if !self.weights {
            ev.check_map_value(v, self.entries.last().map(|l| l.0), e.key.span, false)?;
        }
        let read = (self.entry)(ev, e, item.span)?;
        self.entries.push((v, read));
        Ok(())
    }
}

impl Evaluator<'_> {
    /// The `[value ...]` entries of a map block, each read by `entry` when it is met:
    /// values checked to be in 0..1 and in increasing order (a `.pov` scene gets a
    /// warning instead, as in POV-Ray), and at most [`MAX_MAP_ENTRIES`].
    pub(crate) fn map_entries<T>(
        &mut self,
        b: &Block,
        entry: impl FnMut(&mut Evaluator<'_>, &MapEntry, Span) -> EvalResult<T>,
    ) -> EvalResult<Vec<(f64, T)>> {
        // Taken, so that the maps inside the entries are checked as usual.
        let weights = std::mem::take(&mut self.map_weights);
        let mut sink = MapSink { kw: b.kw, weights, entries: Vec::new(), entry };
        self.run(&b.items, &mut sink)?;
        if sink.entries.is_empty() {
            return error(format!("this `{}` has no entries", b.kw.text()), b.span, "empty map")
                .map_err(|e| e.with_help("write entries as `[0.5 color rgb 1]`"));
        }
        Ok(sink.entries)
    }

    /// Checks a map entry's value against the one before (`previous`): in 0..1 and not
    /// smaller. An error, or a warning in a `.pov` scene, as in POV-Ray. `declared`: the
    /// value is a declared map's, being used, and `span` is where it is used.
    fn check_map_value(&mut self, v: f64, previous: Option<f64>, span: Span, declared: bool) -> EvalResult<()> {
        let out_of_order = previous.is_some_and(|p| v < p);
        let out_of_range = !(0.0..=1.0).contains(&v);
        if !out_of_order && !out_of_range {
            return Ok(());
        }
        let (message, label) = match (out_of_range, declared) {
            (true, false) => (format!("map values run from 0 to 1, this one is {v}"), "outside 0..1"),
            (false, false) => ("map entries must be in increasing order".into(), "smaller than the entry before"),
            (true, true) => (format!("map values run from 0 to 1, and this declared map has {v}"), "this map"),
            (false, true) => ("the entries of this declared map are not in increasing order".into(), "this map"),
        };
        let help = if declared {
            "a map's values run from 0 to 1 in increasing order; only an `average` takes them as weights"
        } else {
            "write the entries with their values in increasing order, from 0 to 1"
        };
        let d = Diagnostic::error("rayscene::map", message, span).with_label(label).with_help(help);
        if self.out.dialect == Some(Dialect::Pov) {
            self.warn(Diagnostic { severity: Severity::Warning, ..d });
            Ok(())
        } else {
            Err(d.into())
        }
    }

    /// A colour written as channel settings alone (`red 1 blue 0.4`), over black; `None`
    /// if the items are anything else.
    fn channels_only(&mut self, items: &[Item]) -> EvalResult<Option<crate::scene::graph::Colour>> {
        let all_channels = !items.is_empty()
            && items
                .iter()
                .all(|i| matches!(&i.kind, ItemKind::Setting(s) if super::materials::channel(s.kw).is_some()));
        if !all_channels {
            return Ok(None);
        }
        let mut c = crate::scene::graph::Colour::BLACK;
        for i in items {
            if let ItemKind::Setting(s) = &i.kind {
                let v = self.setting_float(s)?;
                super::materials::set_channel(&mut c, s.kw, v);
            }
        }
        Ok(Some(c))
    }

    /// `color_map { [v colour] ... }` (or a declared colour map inside it).
    pub(crate) fn colour_map(&mut self, b: &Block) -> EvalResult<MapOf<Pigment>> {
        let mut declared = None;
        let read = self.map_entries_or_declared(b, &mut declared, |ev, e, span| ev.colour_entry(e, span))?;
        if let Some(Value::Map(m)) = declared {
            return match &*m {
                super::value::MapValue::Pigments(p) => Ok(p.clone()),
                other => error(format!("expected a colour map, found {}", other.name()), b.span, "not a colour map"),
            };
        }
        let mut out = Vec::with_capacity(read.len());
        for (v, (first, second)) in read {
            out.push((v, first));
            out.extend(second);
        }
        if out.len() > MAX_MAP_ENTRIES {
            return error(
                format!("a `{}` holds at most {MAX_MAP_ENTRIES} entries", b.kw.text()),
                b.span,
                "too many entries",
            );
        }
        Ok(out.into())
    }

    /// One colour map entry's colour; POV-Ray's older form `[v1, v2 colour1 colour2]`
    /// adds a second entry at `v2`.
    fn colour_entry(&mut self, e: &MapEntry, span: Span) -> EvalResult<(Pigment, Option<(f64, Pigment)>)> {
        if let Some(c) = self.channels_only(&e.items)? {
            // `[0.5 blue 0.4]`: channel settings alone, over black, as POV-Ray reads them.
            return Ok((Pigment::solid(c), None));
        }
        let values: Option<Vec<&Expr>> = e
            .items
            .iter()
            .map(|item| match &item.kind {
                ItemKind::Value(x) => Some(x),
                _ => None,
            })
            .collect();
        match values.as_deref() {
            Some([c]) => Ok((Pigment::solid(self.eval_colour(c)?), None)),
            Some([v2, c1, c2]) => {
                let v2 = self.eval_float(v2)?;
                let first = Pigment::solid(self.eval_colour(c1)?);
                Ok((first, Some((v2, Pigment::solid(self.eval_colour(c2)?)))))
            }
            _ => {
                let bad = e.items.iter().find(|i| !matches!(i.kind, ItemKind::Value(_)));
                let (at, label) = bad.map_or((span, "expected `[value colour]`"), |i| (i.span, "not a colour"));
                error("a colour map entry holds one colour", at, label)
                    .map_err(|e| e.with_help("write it as `[0.5 color rgb <1, 0.5, 0>]`"))
            }
        }
    }

    /// The entries of a map block, each read by `entry`, or a declared map written inside
    /// it (then no entries, and the map in `declared`).
    pub(crate) fn map_entries_or_declared<T>(
        &mut self,
        b: &Block,
        declared: &mut Option<Value>,
        entry: impl FnMut(&mut Evaluator<'_>, &MapEntry, Span) -> EvalResult<T>,
    ) -> EvalResult<Vec<(f64, T)>> {
        if let [item] = b.items.as_slice()
            && let ItemKind::Value(e) = &item.kind
        {
            let v = self.eval(e)?;
            if let Value::Map(m) = &v {
                // A declared map's values were left unchecked, for an `average`.
                if !self.map_weights {
                    let mut previous = None;
                    for value in m.values() {
                        self.check_map_value(value, previous, e.span, true)?;
                        previous = Some(value);
                    }
                }
                *declared = Some(v);
                return Ok(Vec::new());
            }
            return error(format!("expected a map, found {}", v.type_name()), e.span, "not a map")
                .map_err(|e| e.with_help("write entries as `[0.5 color rgb 1]`, or a declared map"));
        }
        self.map_entries(b, entry)
    }

    /// `slope_map { [v <height, slope>] ... }`.
    pub(crate) fn slope_map(&mut self, b: &Block) -> EvalResult<SlopeMap> {
        let mut declared = None;
        let out = self.map_entries_or_declared(b, &mut declared, |ev, e, span| {
            let [item] = e.items.as_slice() else {
                return error("a slope map entry holds `<height, slope>`", span, "expected `[value <h, s>]`");
            };
            let ItemKind::Value(x) = &item.kind else {
                return error("a slope map entry holds `<height, slope>`", item.span, "not a vector");
            };
            let hs = ev.eval_vec3(x, "for the height and slope")?;
            Ok([hs.x, hs.y])
        })?;
        if let Some(Value::Map(m)) = declared {
            return match &*m {
                super::value::MapValue::Slopes(s) => Ok(s.clone()),
                other => error(format!("expected a slope map, found {}", other.name()), b.span, "not a slope map"),
            };
        }
        Ok(out.into())
    }
}
