//! The keyword vocabulary: one table of every reserved word, with what it can be.
//!
//! POV-Ray reserves all its words: none can be a name. Each entry of [`Kw`] says whether
//! the word opens a block (`sphere { }`), is a setting with how many values it takes
//! (`phong 0.5`, `area_light <a>, <b>, 5, 5`), starts an expression (`rgb`, `sin`, `x`),
//! or is a directive word; and where it belongs, for "belongs inside" hints. The
//! grammar's keyword lists (grammar/lexical.pest, grammar/expr.pest) are checked against
//! this table by tests in `syntax`, so a word added here but not there (or there but
//! not here) fails in `cargo test`, never on user input.
//!
//! Expression words also have their own small enums ([`Builtin`], [`Constant`],
//! [`ColourModel`], [`Channel`], [`Member`]) for the evaluator to match on.

/// How many values a setting takes, and whether it also takes values (and pattern
/// blocks) written after it without commas: `checker rgb 1 rgb 0`, `angle 200 100`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Arity {
    pub min: u8,
    pub max: u8,
    /// Takes following bare values (and, if `blocks`, pigment, normal or texture
    /// blocks) as further values, up to `max`.
    pub absorbs: bool,
    pub blocks: bool,
}

/// What a keyword can be when it starts an item.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Info {
    /// Opens a block.
    pub block: Option<BlockClass>,
    /// Used as `keyword [values]`.
    pub setting: Option<Arity>,
    /// Starts an expression (`rgb`, `sin(`, `x`, `function`, `array`).
    pub expr: bool,
    /// A directive word (`#declare`).
    pub directive: bool,
    /// Where the word belongs, for help lines: "`finish { }`".
    pub home: &'static str,
    /// A POV-Ray feature rayscene does not implement: using it is "`X` is not supported".
    pub unsupported: bool,
    /// An object's positional parameters, in order, and how it is written.
    pub params: Option<&'static Params>,
}

/// An object's positional parameters: `sphere { <centre>, radius }`.
#[derive(Debug, PartialEq, Eq)]
pub struct Params {
    pub list: &'static [Param],
    /// Any number of further values of this kind (`polygon`'s points).
    pub rest: Option<Param>,
    /// How the object is written, for help lines: "`sphere { <x, y, z>, r }`".
    pub usage: &'static str,
}

/// One positional parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Param {
    /// What the parameter is, for messages: "radius", "base point".
    pub name: &'static str,
    pub ty: ParamType,
    /// May be left out (`light_source`'s colour; `disc`'s hole radius).
    pub optional: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamType {
    Float,
    Vector,
    Colour,
    /// `n` numbers in one `<...>`: the coefficients of `cubic` (20) or `quartic` (35);
    /// 0 for any number (`poly`, whose order sets it).
    Coefficients(usize),
}

const fn p(name: &'static str, ty: ParamType) -> Param {
    Param { name, ty, optional: false }
}

const fn opt(name: &'static str, ty: ParamType) -> Param {
    Param { name, ty, optional: true }
}

use ParamType::{Coefficients, Colour as C, Float as F, Vector as V};

const SPHERE: Params =
    Params { list: &[p("centre", V), p("radius", F)], rest: None, usage: "`sphere { <x, y, z>, r }`" };
const BOX: Params =
    Params { list: &[p("corner", V), p("corner", V)], rest: None, usage: "`box { <x1, y1, z1>, <x2, y2, z2> }`" };
const CYLINDER: Params = Params {
    list: &[p("base point", V), p("cap point", V), p("radius", F)],
    rest: None,
    usage: "`cylinder { <base>, <cap>, r }`",
};
const CONE: Params = Params {
    list: &[p("base point", V), p("base radius", F), p("cap point", V), p("cap radius", F)],
    rest: None,
    usage: "`cone { <base>, r1, <cap>, r2 }`",
};
const PLANE: Params =
    Params { list: &[p("normal", V), p("offset", F)], rest: None, usage: "`plane { <nx, ny, nz>, d }`" };
const LIGHT_SOURCE: Params =
    Params { list: &[p("location", V), opt("colour", C)], rest: None, usage: "`light_source { <x, y, z>, rgb 1 }`" };
const TORUS: Params =
    Params { list: &[p("major radius", F), p("minor radius", F)], rest: None, usage: "`torus { R, r }`" };
const DISC: Params = Params {
    list: &[p("centre", V), p("normal", V), p("radius", F), opt("hole radius", F)],
    rest: None,
    usage: "`disc { <centre>, <normal>, r [, hole_r] }`",
};
const TRIANGLE: Params = Params {
    list: &[p("corner", V), p("corner", V), p("corner", V)],
    rest: None,
    usage: "`triangle { <a>, <b>, <c> }`",
};
const SMOOTH_TRIANGLE: Params = Params {
    list: &[p("corner", V), p("normal", V), p("corner", V), p("normal", V), p("corner", V), p("normal", V)],
    rest: None,
    usage: "`smooth_triangle { <a>, <na>, <b>, <nb>, <c>, <nc> }`",
};
const QUADRIC: Params = Params {
    list: &[p("squared terms", V), p("mixed terms", V), p("linear terms", V), p("constant term", F)],
    rest: None,
    usage: "`quadric { <A, B, C>, <D, E, F>, <G, H, I>, J }`",
};
const CUBIC: Params =
    Params { list: &[p("coefficients", Coefficients(20))], rest: None, usage: "`cubic { <a1, a2, ..., a20> }`" };
const QUARTIC: Params =
    Params { list: &[p("coefficients", Coefficients(35))], rest: None, usage: "`quartic { <a1, a2, ..., a35> }`" };
const SUPERELLIPSOID: Params = Params { list: &[p("exponents", V)], rest: None, usage: "`superellipsoid { <e, n> }`" };
const POLYGON: Params = Params {
    list: &[p("number of points", F)],
    rest: Some(p("point", V)),
    usage: "`polygon { N, <x1, y1>, ..., <xN, yN> }`",
};
const POLY: Params = Params {
    list: &[p("order", F), p("coefficients", Coefficients(0))],
    rest: None,
    usage: "`poly { order, <a1, a2, ...> }`",
};
const LATHE: Params = Params {
    list: &[p("number of points", F)],
    rest: Some(p("point", V)),
    usage: "`lathe { [linear_spline | quadratic_spline | cubic_spline | bezier_spline] N, <r1, y1>, ..., <rN, yN> }`",
};
const SOR: Params = Params {
    list: &[p("number of points", F)],
    rest: Some(p("point", V)),
    usage: "`sor { N, <r1, y1>, ..., <rN, yN> [open] }`",
};
const PRISM: Params = Params {
    list: &[p("height 1", F), p("height 2", F), p("number of points", F)],
    rest: Some(p("point", V)),
    usage: "`prism { [linear_sweep | conic_sweep] [linear_spline | quadratic_spline | cubic_spline | bezier_spline] h1, h2, N, <x1, z1>, ..., <xN, zN> [open] }`",
};
const TEXT_PARAMS: Params =
    Params { list: &[], rest: None, usage: "`text { ttf \"font.ttf\" \"string\" thickness, offset }`" };
const SPHERE_SWEEP: Params = Params {
    list: &[p("number of spheres", F)],
    rest: Some(p("centre or radius", V)),
    usage: "`sphere_sweep { linear_spline | b_spline | cubic_spline N, <c1>, r1, ..., <cN>, rN [tolerance t] }`",
};
const OVUS: Params =
    Params { list: &[p("bottom radius", F), p("top radius", F)], rest: None, usage: "`ovus { bottom_r, top_r }`" };

/// What kind of block a keyword opens.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlockClass {
    /// An object: a shape, CSG, `object`, `light_source`.
    Object,
    /// Only at a scene's top level: `camera`, `global_settings`, `fog`, ...
    Scene,
    /// Any other block: `pigment`, `finish`, `color_map`, `warp`, ...
    Part,
}

impl Info {
    const NONE: Info =
        Info { block: None, setting: None, expr: false, directive: false, home: "", unsupported: false, params: None };

    const fn object() -> Info {
        Info { block: Some(BlockClass::Object), ..Info::NONE }
    }

    /// An object with positional parameters.
    const fn shape(params: &'static Params) -> Info {
        Info { block: Some(BlockClass::Object), params: Some(params), ..Info::NONE }
    }

    const fn scene() -> Info {
        Info { block: Some(BlockClass::Scene), home: "the top level", ..Info::NONE }
    }

    const fn part(home: &'static str) -> Info {
        Info { block: Some(BlockClass::Part), home, ..Info::NONE }
    }

    const fn set(min: u8, max: u8, home: &'static str) -> Info {
        Info { setting: Some(Arity { min, max, absorbs: false, blocks: false }), home, ..Info::NONE }
    }

    const fn expr() -> Info {
        Info { expr: true, ..Info::NONE }
    }

    const fn directive() -> Info {
        Info { directive: true, ..Info::NONE }
    }

    const fn unsupported() -> Info {
        Info { unsupported: true, ..Info::NONE }
    }

    /// Also a setting: `cylinder` is an object and a light type.
    const fn and_set(self, min: u8, max: u8) -> Info {
        Info { setting: Some(Arity { min, max, absorbs: false, blocks: false }), ..self }
    }

    /// Also a block: `reflection 0.5` and `reflection { ... }`.
    const fn and_part(self) -> Info {
        Info { block: Some(BlockClass::Part), ..self }
    }

    /// Takes further values written after it without commas.
    const fn absorbing(self) -> Info {
        match self.setting {
            Some(a) => Info { setting: Some(Arity { absorbs: true, ..a }), ..self },
            None => self,
        }
    }

    /// Takes further values and pattern blocks written after it: block patterns.
    const fn with_entries(self) -> Info {
        match self.setting {
            Some(a) => Info { setting: Some(Arity { absorbs: true, blocks: true, ..a }), ..self },
            None => self,
        }
    }
}

// Homes, for help lines.
const FINISH: &str = "`finish { }`";
const PIGMENT: &str = "`pigment { }`, `normal { }` or `texture { }`";
const PATTERN: &str = PIGMENT;
const CAMERA: &str = "`camera { }`";
const LIGHT: &str = "`light_source { }`";
const GLOBAL: &str = "`global_settings { }`";
const CHARSET: &str = "`charset` in `global_settings { }`";
const INTERIOR: &str = "`interior { }`";
const OBJECT: &str = "an object";
const TEXTURE: &str = "an object or a texture";
const NORMAL: &str = "`normal { }`";
const WARP: &str = "`warp { }`";
const IMAGE: &str = "`image_map { }`, `image_pattern { }`, `bump_map { }` or `height_field { }`";
const MESH: &str = "`mesh2 { }`";
const IRID: &str = "`irid { }`";
const FOG: &str = "`fog { }`";
const RAINBOW: &str = "`rainbow { }`";
const ISO: &str = "`isosurface { }` or `parametric { }`";
const JULIA: &str = "`julia_fractal { }`";
const SPLINE: &str = "a spline, `prism`, `lathe` or `sphere_sweep`";
const TEXT: &str = "`text { }`";
const PATCH: &str = "`bicubic_patch { }`";
const HF: &str = "`height_field { }`";
const CRACKLE: &str = "`crackle` or `pavement`";
const FRACTAL: &str = "`mandel`, `julia`, `magnet` or `pavement` patterns";
const PAVEMENT: &str = "`pavement`";
const CSG: &str = "`union { }`";
const COLOUR: &str = "a colour, as in `color Red filter 0.5`, or `pigment { }`";
const TRANSFORM: &str = "an object, a pigment, a texture or `transform { }`";

macro_rules! kw_table {
    ($( $variant:ident $text:literal $info:expr ;)*) => {
        /// Every reserved word.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Kw { $($variant),* }

        impl Kw {
            pub const ALL: &'static [Kw] = &[$(Kw::$variant),*];
            const INFO: &'static [Info] = &[$($info),*];

            pub fn text(self) -> &'static str {
                match self { $(Kw::$variant => $text),* }
            }

            pub fn from_text(text: &str) -> Option<Kw> {
                match text { $($text => Some(Kw::$variant),)* _ => None }
            }

            pub fn info(self) -> &'static Info {
                &Self::INFO[self as usize]
            }
        }
    };
}

kw_table! {
    AaLevel "aa_level" Info::unsupported();
    AaThreshold "aa_threshold" Info::unsupported();
    Abs "abs" Info::expr();
    Absorption "absorption" Info::unsupported();
    Accuracy "accuracy" Info::set(1, 1, "a `normal { }` or an `isosurface { }`");
    Acos "acos" Info::expr().and_set(0, 0);
    Acosh "acosh" Info::expr().and_set(0, 0);
    Adaptive "adaptive" Info::set(1, 1, LIGHT);
    AdcBailout "adc_bailout" Info::set(1, 1, GLOBAL);
    Agate "agate" Info::set(0, 0, PATTERN);
    AgateTurb "agate_turb" Info::set(1, 1, PATTERN);
    Albedo "albedo" Info::NONE;
    All "all" Info::set(1, 1, "`filter` or `transmit` in an `image_map { }`");
    AllIntersections "all_intersections" Info::set(0, 0, ISO);
    Alpha "alpha" Info::unsupported();
    Altitude "altitude" Info::set(1, 3, "`slope { }`");
    AlwaysSample "always_sample" Info::unsupported();
    Ambient "ambient" Info::set(1, 1, FINISH);
    AmbientLight "ambient_light" Info::set(1, 1, GLOBAL);
    Angle "angle" Info::set(0, 2, "`camera { }` or `rainbow { }`").absorbing();
    Aoi "aoi" Info::set(0, 0, PATTERN);
    Aperture "aperture" Info::set(1, 1, CAMERA);
    Append "append" Info::set(0, 0, "`#fopen`");
    ArcAngle "arc_angle" Info::set(1, 1, RAINBOW);
    AreaIllumination "area_illumination" Info::set(0, 1, LIGHT);
    AreaLight "area_light" Info::set(4, 4, LIGHT).absorbing();
    Array "array" Info::expr();
    Asc "asc" Info::expr();
    Ascii "ascii" Info::set(0, 0, CHARSET);
    Asin "asin" Info::expr().and_set(0, 0);
    Asinh "asinh" Info::expr().and_set(0, 0);
    AssumedGamma "assumed_gamma" Info::set(1, 1, GLOBAL);
    Atan "atan" Info::expr().and_set(0, 0);
    Atan2 "atan2" Info::expr();
    Atanh "atanh" Info::expr().and_set(0, 0);
    Autostop "autostop" Info::unsupported();
    Average "average" Info::set(0, 0, PATTERN);
    BSpline "b_spline" Info::set(0, 0, SPLINE);
    Background "background" Info::scene();
    BezierSpline "bezier_spline" Info::set(0, 0, SPLINE);
    BicubicPatch "bicubic_patch" Info::object();
    BitwiseAnd "bitwise_and" Info::expr();
    BitwiseOr "bitwise_or" Info::expr();
    BitwiseXor "bitwise_xor" Info::expr();
    BlackHole "black_hole" Info::set(2, 2, WARP);
    Blob "blob" Info::object();
    Blue "blue" Info::set(1, 1, COLOUR);
    BlurSamples "blur_samples" Info::set(1, 2, CAMERA);
    Bokeh "bokeh" Info::unsupported();
    BoundedBy "bounded_by" Info::part(OBJECT).and_set(0, 0);
    Box "box" Info::shape(&BOX);
    Boxed "boxed" Info::set(0, 0, PATTERN);
    Bozo "bozo" Info::set(0, 0, PATTERN);
    Break "break" Info::directive();
    Brick "brick" Info::set(0, 2, PATTERN).with_entries();
    BrickSize "brick_size" Info::set(1, 1, "a `brick` pattern");
    Brightness "brightness" Info::unsupported();
    Brilliance "brilliance" Info::set(1, 1, FINISH);
    Bump "bump" Info::unsupported();
    BumpMap "bump_map" Info::part(NORMAL);
    BumpSize "bump_size" Info::set(1, 1, NORMAL);
    Bumps "bumps" Info::set(0, 1, PATTERN);
    Camera "camera" Info::scene();
    Case "case" Info::directive();
    Caustics "caustics" Info::set(1, 1, INTERIOR);
    CbSpline "cb_spline" Info::set(0, 0, SPLINE);
    Ceil "ceil" Info::expr();
    Cells "cells" Info::set(0, 0, PATTERN);
    Charset "charset" Info::set(0, 0, GLOBAL);
    Checker "checker" Info::set(0, 2, PATTERN).with_entries();
    Chr "chr" Info::expr();
    Circular "circular" Info::set(0, 0, LIGHT);
    ClippedBy "clipped_by" Info::part(OBJECT).and_set(0, 0);
    Clock "clock" Info::expr();
    ClockDelta "clock_delta" Info::expr();
    ClockOn "clock_on" Info::expr();
    Collect "collect" Info::unsupported();
    Color "color" Info::expr();
    ColorMap "color_map" Info::part(PIGMENT);
    Colour "colour" Info::expr();
    ColourMap "colour_map" Info::part(PIGMENT);
    Component "component" Info::set(3, 3, "a `blob { }`");
    Composite "composite" Info::unsupported();
    Concat "concat" Info::expr();
    Cone "cone" Info::shape(&CONE);
    Confidence "confidence" Info::set(1, 1, CAMERA);
    ConicSweep "conic_sweep" Info::set(0, 0, "`prism { }`");
    ConserveEnergy "conserve_energy" Info::set(0, 1, FINISH);
    ContainedBy "contained_by" Info::part(ISO);
    Control0 "control0" Info::set(1, 1, "a `quilted` pattern");
    Control1 "control1" Info::set(1, 1, "a `quilted` pattern");
    Coords "coords" Info::set(1, 1, "a `facets` normal");
    Cos "cos" Info::expr().and_set(0, 0);
    Cosh "cosh" Info::expr().and_set(0, 0);
    Count "count" Info::unsupported();
    Crackle "crackle" Info::set(0, 0, PATTERN);
    Crand "crand" Info::set(1, 1, FINISH);
    Cube "cube" Info::set(0, 0, JULIA);
    Cubic "cubic" Info::shape(&CUBIC).and_set(0, 6).with_entries();
    CubicSpline "cubic_spline" Info::set(0, 0, SPLINE);
    CubicWave "cubic_wave" Info::set(0, 0, PATTERN);
    CutawayTextures "cutaway_textures" Info::set(0, 0, "a CSG object");
    Cylinder "cylinder" Info::shape(&CYLINDER).and_set(0, 1);
    Cylindrical "cylindrical" Info::set(0, 0, PATTERN).and_part();
    Datetime "datetime" Info::expr();
    Debug "debug" Info::directive();
    Declare "declare" Info::directive();
    Default "default" Info::directive();
    Defined "defined" Info::expr();
    Degrees "degrees" Info::expr();
    Density "density" Info::unsupported();
    DensityFile "density_file" Info::unsupported();
    DensityMap "density_map" Info::unsupported();
    Dents "dents" Info::set(0, 1, PATTERN);
    Deprecated "deprecated" Info::set(0, 0, "`#declare`");
    Df3 "df3" Info::unsupported();
    Difference "difference" Info::object();
    Diffuse "diffuse" Info::set(1, 2, FINISH);
    DimensionSize "dimension_size" Info::expr();
    Dimensions "dimensions" Info::expr();
    Direction "direction" Info::set(1, 1, "`camera { }` or `rainbow { }`");
    Disc "disc" Info::shape(&DISC);
    Dispersion "dispersion" Info::set(1, 1, INTERIOR);
    DispersionSamples "dispersion_samples" Info::set(1, 1, INTERIOR);
    DistExp "dist_exp" Info::set(1, 1, WARP);
    Distance "distance" Info::set(1, 1, "`fog { }` or `rainbow { }`");
    Div "div" Info::expr();
    DoubleIlluminate "double_illuminate" Info::set(0, 1, OBJECT);
    Eccentricity "eccentricity" Info::unsupported();
    Else "else" Info::directive();
    Elseif "elseif" Info::directive();
    Emission "emission" Info::set(1, 1, FINISH);
    End "end" Info::directive();
    Error "error" Info::directive();
    ErrorBound "error_bound" Info::unsupported();
    Evaluate "evaluate" Info::set(3, 3, ISO);
    Exp "exp" Info::expr().and_set(0, 0);
    ExpandThresholds "expand_thresholds" Info::unsupported();
    Exponent "exponent" Info::set(1, 1, "`reflection { }` or a fractal pattern");
    Exr "exr" Info::set(1, 1, IMAGE);
    Exterior "exterior" Info::set(1, 2, FRACTAL);
    Extinction "extinction" Info::unsupported();
    FaceIndices "face_indices" Info::part(MESH);
    Facets "facets" Info::set(0, 1, NORMAL);
    FadeColor "fade_color" Info::set(1, 1, INTERIOR);
    FadeColour "fade_colour" Info::set(1, 1, INTERIOR);
    FadeDistance "fade_distance" Info::set(1, 1, "`light_source { }` or `interior { }`");
    FadePower "fade_power" Info::set(1, 1, "`light_source { }` or `interior { }`");
    Falloff "falloff" Info::set(1, 1, "`light_source { }` or `reflection { }`");
    FalloffAngle "falloff_angle" Info::set(1, 1, RAINBOW);
    False "false" Info::expr();
    Fclose "fclose" Info::directive();
    FileExists "file_exists" Info::expr();
    Filter "filter" Info::set(1, 2, COLOUR);
    FinalClock "final_clock" Info::expr();
    FinalFrame "final_frame" Info::expr();
    Finish "finish" Info::part(TEXTURE);
    Fisheye "fisheye" Info::set(0, 0, CAMERA);
    Flatness "flatness" Info::set(1, 1, PATCH);
    Flip "flip" Info::set(1, 1, WARP);
    Floor "floor" Info::expr();
    FocalPoint "focal_point" Info::set(1, 1, CAMERA);
    Fog "fog" Info::scene();
    FogAlt "fog_alt" Info::set(1, 1, FOG);
    FogOffset "fog_offset" Info::set(1, 1, FOG);
    FogType "fog_type" Info::set(1, 1, FOG);
    Fopen "fopen" Info::directive();
    For "for" Info::directive();
    Form "form" Info::set(1, 1, CRACKLE);
    FrameNumber "frame_number" Info::expr();
    Frequency "frequency" Info::set(1, 1, PATTERN);
    Fresnel "fresnel" Info::set(0, 1, "`reflection { }` or `interior { }`");
    Function "function" Info::expr();
    Gamma "gamma" Info::set(1, 1, IMAGE);
    Gather "gather" Info::unsupported();
    Gif "gif" Info::set(1, 1, IMAGE);
    Global "global" Info::unsupported();
    GlobalLights "global_lights" Info::set(0, 1, "`light_group { }`");
    GlobalSettings "global_settings" Info::scene();
    Gradient "gradient" Info::set(1, 1, PATTERN);
    Granite "granite" Info::set(0, 0, PATTERN);
    Gray "gray" Info::set(0, 0, IMAGE);
    GrayThreshold "gray_threshold" Info::unsupported();
    Green "green" Info::set(1, 1, COLOUR);
    Hdr "hdr" Info::set(1, 1, IMAGE);
    HeightField "height_field" Info::object();
    Heightfield "heightfield" Info::unsupported();
    Hexagon "hexagon" Info::set(0, 3, PATTERN).with_entries();
    HfGray16 "hf_gray_16" Info::set(0, 1, GLOBAL);
    Hierarchy "hierarchy" Info::set(0, 1, "a `mesh`, `mesh2` or `height_field`");
    Hollow "hollow" Info::set(0, 1, OBJECT);
    Hypercomplex "hypercomplex" Info::set(0, 0, JULIA);
    If "if" Info::directive();
    Ifdef "ifdef" Info::directive();
    Iff "iff" Info::set(1, 1, IMAGE);
    Ifndef "ifndef" Info::directive();
    Image "image" Info::unsupported();
    ImageHeight "image_height" Info::expr();
    ImageMap "image_map" Info::part("`pigment { }`");
    ImagePattern "image_pattern" Info::part(PATTERN);
    ImageWidth "image_width" Info::expr();
    Import "import" Info::set(1, 1, MESH);
    Importance "importance" Info::unsupported();
    Include "include" Info::directive();
    InitialClock "initial_clock" Info::expr();
    InitialFrame "initial_frame" Info::expr();
    InputFileName "input_file_name" Info::expr();
    Inside "inside" Info::expr();
    InsideVector "inside_vector" Info::set(1, 1, "a `mesh` or `mesh2`");
    Int "int" Info::expr();
    Interior "interior" Info::part(TEXTURE).and_set(1, 2);
    InteriorTexture "interior_texture" Info::part(OBJECT);
    Internal "internal" Info::expr();
    Interpolate "interpolate" Info::set(1, 1, IMAGE);
    Intersection "intersection" Info::object();
    Intervals "intervals" Info::unsupported();
    Inverse "inverse" Info::set(0, 0, "an object or `transform { }`");
    Ior "ior" Info::set(1, 1, INTERIOR);
    Irid "irid" Info::part(FINISH);
    IridWavelength "irid_wavelength" Info::set(1, 1, GLOBAL);
    Isosurface "isosurface" Info::object();
    Jitter "jitter" Info::set(0, 1, "`light_source { }` or `rainbow { }`");
    Jpeg "jpeg" Info::set(1, 1, IMAGE);
    Julia "julia" Info::set(1, 2, PATTERN).absorbing();
    JuliaFractal "julia_fractal" Info::object();
    Lambda "lambda" Info::set(1, 1, PATTERN);
    Lathe "lathe" Info::shape(&LATHE);
    Leopard "leopard" Info::set(0, 0, PATTERN);
    LightGroup "light_group" Info::object();
    LightSource "light_source" Info::shape(&LIGHT_SOURCE);
    LinearSpline "linear_spline" Info::set(0, 0, SPLINE);
    LinearSweep "linear_sweep" Info::set(0, 0, "`prism { }`");
    Literals "literals" Info::unsupported();
    Ln "ln" Info::expr().and_set(0, 0);
    LoadFile "load_file" Info::unsupported();
    Local "local" Info::directive();
    Location "location" Info::set(1, 1, CAMERA);
    Log "log" Info::expr();
    LookAt "look_at" Info::set(1, 1, CAMERA);
    LooksLike "looks_like" Info::part(LIGHT);
    LowErrorFactor "low_error_factor" Info::unsupported();
    Macro "macro" Info::directive();
    Magnet "magnet" Info::set(1, 1, PATTERN);
    MajorRadius "major_radius" Info::set(1, 1, WARP);
    Mandel "mandel" Info::set(0, 1, PATTERN);
    Map "map" Info::unsupported();
    MapType "map_type" Info::set(1, 1, IMAGE);
    Maps "maps" Info::unsupported();
    Marble "marble" Info::set(0, 0, PATTERN);
    Material "material" Info::part(OBJECT);
    MaterialMap "material_map" Info::part("`texture { }`");
    Matrix "matrix" Info::set(1, 1, TRANSFORM);
    Max "max" Info::expr();
    MaxExtent "max_extent" Info::expr();
    MaxGradient "max_gradient" Info::set(1, 1, ISO);
    MaxIntersections "max_intersections" Info::set(1, 1, GLOBAL);
    MaxIteration "max_iteration" Info::set(1, 1, "a fractal pattern or `julia_fractal { }`");
    MaxSample "max_sample" Info::unsupported();
    MaxTrace "max_trace" Info::set(1, 1, ISO);
    MaxTraceLevel "max_trace_level" Info::set(1, 1, GLOBAL);
    MaximumReuse "maximum_reuse" Info::unsupported();
    Media "media" Info::unsupported();
    MediaAttenuation "media_attenuation" Info::set(0, 1, LIGHT);
    MediaInteraction "media_interaction" Info::set(0, 1, LIGHT);
    Merge "merge" Info::object();
    Mesh "mesh" Info::object();
    Mesh2 "mesh2" Info::object();
    MeshCamera "mesh_camera" Info::unsupported();
    Metallic "metallic" Info::set(0, 1, "`finish { }` or `reflection { }`");
    Method "method" Info::set(1, 1, ISO);
    Metric "metric" Info::set(1, 1, CRACKLE);
    Min "min" Info::expr();
    MinExtent "min_extent" Info::expr();
    MinimumReuse "minimum_reuse" Info::unsupported();
    MmPerUnit "mm_per_unit" Info::unsupported();
    Mod "mod" Info::expr();
    Mortar "mortar" Info::set(1, 1, "a `brick` pattern");
    NaturalSpline "natural_spline" Info::set(0, 0, SPLINE);
    NearestCount "nearest_count" Info::unsupported();
    No "no" Info::expr();
    NoBumpScale "no_bump_scale" Info::set(0, 1, NORMAL);
    NoImage "no_image" Info::set(0, 1, OBJECT);
    NoRadiosity "no_radiosity" Info::set(0, 1, OBJECT);
    NoReflection "no_reflection" Info::set(0, 1, OBJECT);
    NoShadow "no_shadow" Info::set(0, 1, OBJECT);
    NoiseGenerator "noise_generator" Info::set(1, 1, "a pattern or `global_settings { }`");
    Normal "normal" Info::part(TEXTURE);
    NormalIndices "normal_indices" Info::part(MESH);
    NormalMap "normal_map" Info::part(NORMAL);
    NormalVectors "normal_vectors" Info::part(MESH);
    Now "now" Info::expr();
    NumberOfSides "number_of_sides" Info::set(1, 1, PAVEMENT);
    NumberOfTiles "number_of_tiles" Info::set(1, 1, PAVEMENT);
    NumberOfWaves "number_of_waves" Info::set(1, 1, GLOBAL);
    Object "object" Info::object();
    Octaves "octaves" Info::set(1, 1, PATTERN);
    Off "off" Info::expr();
    Offset "offset" Info::set(1, 1, "`crackle` or `warp { repeat }`");
    Omega "omega" Info::set(1, 1, PATTERN);
    Omnimax "omnimax" Info::set(0, 0, CAMERA);
    On "on" Info::expr();
    Once "once" Info::set(0, 0, IMAGE);
    Onion "onion" Info::set(0, 0, PATTERN);
    Open "open" Info::set(0, 1, "a `cylinder`, `cone`, `lathe`, `prism`, `isosurface` or `bicubic_patch`");
    Orient "orient" Info::set(0, 0, LIGHT);
    Orientation "orientation" Info::set(1, 1, WARP);
    Orthographic "orthographic" Info::set(0, 0, CAMERA);
    Ovus "ovus" Info::shape(&OVUS);
    Panoramic "panoramic" Info::set(0, 0, CAMERA);
    Parallel "parallel" Info::set(0, 0, LIGHT);
    Parametric "parametric" Info::object();
    PassThrough "pass_through" Info::unsupported();
    Pattern "pattern" Info::part("`function { }` or `pavement`").and_set(1, 1);
    Pavement "pavement" Info::set(0, 0, PATTERN);
    Perspective "perspective" Info::set(0, 0, CAMERA);
    Pgm "pgm" Info::set(1, 1, IMAGE);
    Phase "phase" Info::set(1, 1, PATTERN);
    Phong "phong" Info::set(1, 1, FINISH);
    PhongSize "phong_size" Info::set(1, 1, FINISH);
    Photons "photons" Info::unsupported();
    Pi "pi" Info::expr();
    Pigment "pigment" Info::part(TEXTURE);
    PigmentMap "pigment_map" Info::part(PIGMENT);
    PigmentPattern "pigment_pattern" Info::part(PATTERN);
    Planar "planar" Info::set(0, 2, PATTERN).and_part();
    Plane "plane" Info::shape(&PLANE);
    Png "png" Info::set(1, 1, IMAGE);
    PointAt "point_at" Info::set(1, 1, LIGHT);
    Poly "poly" Info::shape(&POLY);
    PolyWave "poly_wave" Info::set(0, 1, PATTERN);
    Polygon "polygon" Info::shape(&POLYGON);
    Polynomial "polynomial" Info::unsupported();
    Pot "pot" Info::unsupported();
    Pow "pow" Info::expr();
    Ppm "ppm" Info::set(1, 1, IMAGE);
    Precision "precision" Info::set(1, 1, JULIA);
    Precompute "precompute" Info::set(2, 4, "`parametric { }`").absorbing();
    Premultiplied "premultiplied" Info::set(0, 1, IMAGE);
    PretraceEnd "pretrace_end" Info::unsupported();
    PretraceStart "pretrace_start" Info::unsupported();
    Prism "prism" Info::shape(&PRISM);
    Prod "prod" Info::expr();
    ProjectedThrough "projected_through" Info::part(LIGHT);
    Pwr "pwr" Info::set(2, 2, JULIA);
    QuadraticSpline "quadratic_spline" Info::set(0, 0, SPLINE);
    Quadric "quadric" Info::shape(&QUADRIC);
    Quartic "quartic" Info::shape(&QUARTIC);
    Quaternion "quaternion" Info::set(0, 0, JULIA);
    QuickColor "quick_color" Info::set(1, 1, TEXTURE);
    QuickColour "quick_colour" Info::set(1, 1, TEXTURE);
    Quilted "quilted" Info::set(0, 1, PATTERN);
    Radial "radial" Info::set(0, 0, PATTERN);
    Radians "radians" Info::expr();
    Radiosity "radiosity" Info::unsupported();
    Radius "radius" Info::set(1, 1, LIGHT);
    Rainbow "rainbow" Info::scene();
    RampWave "ramp_wave" Info::set(0, 0, PATTERN);
    Rand "rand" Info::expr();
    Range "range" Info::directive();
    Ratio "ratio" Info::unsupported();
    Read "read" Info::directive().and_set(0, 0);
    Reciprocal "reciprocal" Info::set(0, 0, JULIA);
    RecursionLimit "recursion_limit" Info::unsupported();
    Red "red" Info::set(1, 1, COLOUR);
    Reflection "reflection" Info::set(1, 1, FINISH).and_part();
    ReflectionExponent "reflection_exponent" Info::set(1, 1, FINISH);
    Refraction "refraction" Info::set(1, 1, FINISH);
    Render "render" Info::directive();
    Repeat "repeat" Info::set(1, 1, WARP);
    Rgb "rgb" Info::expr();
    Rgbf "rgbf" Info::expr();
    Rgbft "rgbft" Info::expr();
    Rgbt "rgbt" Info::expr();
    Right "right" Info::set(1, 1, CAMERA);
    Ripples "ripples" Info::set(0, 1, PATTERN);
    Rotate "rotate" Info::set(1, 1, TRANSFORM);
    Roughness "roughness" Info::set(1, 1, FINISH);
    Samples "samples" Info::unsupported();
    SaveFile "save_file" Info::unsupported();
    Scale "scale" Info::set(1, 1, TRANSFORM);
    ScallopWave "scallop_wave" Info::set(0, 0, PATTERN);
    Scattering "scattering" Info::unsupported();
    Seed "seed" Info::expr();
    Select "select" Info::expr();
    Setting "setting" Info::unsupported();
    Shadowless "shadowless" Info::set(0, 0, LIGHT);
    Sin "sin" Info::expr().and_set(0, 0);
    SineWave "sine_wave" Info::set(0, 0, PATTERN);
    Sinh "sinh" Info::expr().and_set(0, 0);
    Sint16be "sint16be" Info::set(0, 0, "`#write`");
    Sint16le "sint16le" Info::set(0, 0, "`#write`");
    Sint32be "sint32be" Info::set(0, 0, "`#write`");
    Sint32le "sint32le" Info::set(0, 0, "`#write`");
    Sint8 "sint8" Info::set(0, 0, "`#write`");
    Size "size" Info::set(1, 1, "a `facets` normal");
    Sky "sky" Info::set(1, 1, CAMERA);
    SkySphere "sky_sphere" Info::scene();
    Slice "slice" Info::set(2, 2, JULIA);
    Slope "slope" Info::set(1, 3, PATTERN).and_part();
    SlopeMap "slope_map" Info::part(NORMAL);
    Smooth "smooth" Info::set(0, 1, HF);
    SmoothTriangle "smooth_triangle" Info::shape(&SMOOTH_TRIANGLE);
    Solid "solid" Info::set(0, 1, CRACKLE);
    Sor "sor" Info::shape(&SOR);
    Spacing "spacing" Info::unsupported();
    Specular "specular" Info::set(1, 1, FINISH);
    Sphere "sphere" Info::shape(&SPHERE);
    SphereSweep "sphere_sweep" Info::shape(&SPHERE_SWEEP);
    Spherical "spherical" Info::set(0, 0, PATTERN).and_part();
    Spiral1 "spiral1" Info::set(1, 1, PATTERN);
    Spiral2 "spiral2" Info::set(1, 1, PATTERN);
    Spline "spline" Info::part("`#declare`");
    SplitUnion "split_union" Info::set(0, 1, CSG);
    Spotlight "spotlight" Info::set(0, 0, LIGHT);
    Spotted "spotted" Info::set(0, 0, PATTERN);
    Sqr "sqr" Info::set(0, 0, JULIA);
    Sqrt "sqrt" Info::expr();
    Square "square" Info::set(0, 4, PATTERN).with_entries();
    Srgb "srgb" Info::expr();
    Srgbf "srgbf" Info::expr();
    Srgbft "srgbft" Info::expr();
    Srgbt "srgbt" Info::expr();
    Statistics "statistics" Info::directive();
    Str "str" Info::expr();
    Strcmp "strcmp" Info::expr();
    Strength "strength" Info::set(1, 1, "`warp { black_hole }` or a `blob` component");
    Strlen "strlen" Info::expr();
    Strlwr "strlwr" Info::expr();
    Strupr "strupr" Info::expr();
    Sturm "sturm" Info::set(0, 1, "a polynomial shape, `blob`, `lathe`, `prism` or `sor`");
    Substr "substr" Info::expr();
    Subsurface "subsurface" Info::unsupported();
    Sum "sum" Info::expr();
    Superellipsoid "superellipsoid" Info::shape(&SUPERELLIPSOID);
    Switch "switch" Info::directive();
    Sys "sys" Info::set(1, 1, IMAGE);
    T "t" Info::expr();
    Tan "tan" Info::expr().and_set(0, 0);
    Tanh "tanh" Info::expr().and_set(0, 0);
    Target "target" Info::unsupported();
    Text "text" Info::shape(&TEXT_PARAMS);
    Texture "texture" Info::part(OBJECT);
    TextureList "texture_list" Info::part(MESH);
    TextureMap "texture_map" Info::part("`texture { }`");
    Tga "tga" Info::set(1, 1, IMAGE);
    Thickness "thickness" Info::set(1, 1, IRID);
    Threshold "threshold" Info::set(1, 1, "`blob { }` or `isosurface { }`");
    Tiff "tiff" Info::set(1, 1, IMAGE);
    Tightness "tightness" Info::set(1, 1, LIGHT);
    Tile2 "tile2" Info::set(0, 0, "`tiles { }`");
    Tiles "tiles" Info::part("`texture { }`");
    Tiling "tiling" Info::set(1, 1, PATTERN);
    Tolerance "tolerance" Info::set(1, 1, "`sphere_sweep { }`");
    Toroidal "toroidal" Info::set(0, 0, WARP).and_part();
    Torus "torus" Info::shape(&TORUS);
    Trace "trace" Info::expr();
    Transform "transform" Info::part(TRANSFORM).and_set(1, 1);
    Translate "translate" Info::set(1, 1, TRANSFORM);
    Translucency "translucency" Info::unsupported();
    Transmit "transmit" Info::set(1, 2, COLOUR);
    Triangle "triangle" Info::shape(&TRIANGLE);
    TriangleWave "triangle_wave" Info::set(0, 0, PATTERN);
    Triangular "triangular" Info::set(0, 6, PATTERN).with_entries();
    True "true" Info::expr();
    Ttf "ttf" Info::set(1, 4, TEXT).absorbing();
    TurbDepth "turb_depth" Info::set(1, 1, FOG);
    Turbulence "turbulence" Info::set(1, 1, "a pattern, `warp { }`, `fog { }` or `irid { }`");
    Type "type" Info::set(1, 1, "`bicubic_patch { }` or `magnet`");
    U "u" Info::expr();
    USteps "u_steps" Info::set(1, 1, PATCH);
    Uint16be "uint16be" Info::set(0, 0, "`#write`");
    Uint16le "uint16le" Info::set(0, 0, "`#write`");
    Uint8 "uint8" Info::set(0, 0, "`#write`");
    UltraWideAngle "ultra_wide_angle" Info::set(0, 0, CAMERA);
    Undef "undef" Info::directive();
    Union "union" Info::object();
    Up "up" Info::set(1, 1, "`camera { }`, `fog { }` or `rainbow { }`");
    UseAlpha "use_alpha" Info::set(0, 0, "`image_pattern { }`");
    UseColor "use_color" Info::set(0, 0, "`bump_map { }`");
    UseColour "use_colour" Info::set(0, 0, "`bump_map { }`");
    UseIndex "use_index" Info::set(0, 0, "`bump_map { }`");
    Utf8 "utf8" Info::set(0, 0, CHARSET);
    UvIndices "uv_indices" Info::part(MESH);
    UvMapping "uv_mapping" Info::set(0, 0, PIGMENT);
    UvVectors "uv_vectors" Info::part("`mesh2 { }`, `bicubic_patch { }` or a mesh triangle").and_set(3, 4);
    V "v" Info::expr();
    VSteps "v_steps" Info::set(1, 1, PATCH);
    Val "val" Info::expr();
    Variance "variance" Info::set(1, 1, CAMERA);
    VaxisRotate "vaxis_rotate" Info::expr();
    Vcross "vcross" Info::expr();
    Vdot "vdot" Info::expr();
    Version "version" Info { directive: true, ..Info::expr() };
    VertexVectors "vertex_vectors" Info::part(MESH);
    Vlength "vlength" Info::expr();
    Vnormalize "vnormalize" Info::expr();
    Vrotate "vrotate" Info::expr();
    Vstr "vstr" Info::expr();
    Vturbulence "vturbulence" Info::expr();
    Warning "warning" Info::directive();
    Warp "warp" Info::part(PATTERN);
    WaterLevel "water_level" Info::set(1, 1, HF);
    Waves "waves" Info::set(0, 1, PATTERN);
    While "while" Info::directive();
    Width "width" Info::set(1, 1, RAINBOW);
    Wood "wood" Info::set(0, 0, PATTERN);
    Wrinkles "wrinkles" Info::set(0, 1, PATTERN);
    Write "write" Info::directive().and_set(0, 0);
    X "x" Info::expr();
    Y "y" Info::expr();
    Yes "yes" Info::expr();
    Z "z" Info::expr();
}

impl Kw {
    /// Whether the word opens an object block (a shape, CSG, `object`, a light).
    pub fn is_object(self) -> bool {
        self.info().block == Some(BlockClass::Object)
    }

    /// Whether the word may open a block of any kind.
    pub fn opens_block(self) -> bool {
        self.info().block.is_some()
    }

    /// Whether the word opens one of a mesh2's lists of numbers and vectors (not
    /// `texture_list`, which holds textures).
    pub fn is_mesh2_list(self) -> bool {
        matches!(
            self,
            Kw::VertexVectors | Kw::NormalVectors | Kw::UvVectors | Kw::FaceIndices | Kw::NormalIndices | Kw::UvIndices
        )
    }
}

macro_rules! keyword_enum {
    ($(#[$meta:meta])* $name:ident { $($variant:ident = $text:literal),* $(,)? }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name { $($variant),* }

        impl $name {
            pub const ALL: &'static [$name] = &[$($name::$variant),*];

            pub fn from_text(text: &str) -> Option<$name> {
                match text { $($text => Some($name::$variant),)* _ => None }
            }

            pub fn text(self) -> &'static str {
                match self { $($name::$variant => $text),* }
            }
        }
    };
}

keyword_enum! {
    /// `translate`, `rotate`, `scale` and `matrix`, each taking one vector.
    TransformOp { Translate = "translate", Rotate = "rotate", Scale = "scale", Matrix = "matrix" }
}

keyword_enum! {
    /// Colour channels settable after `color`: `color Red filter 0.5`.
    Channel { Red = "red", Green = "green", Blue = "blue", Filter = "filter", Transmit = "transmit" }
}

keyword_enum! {
    /// Colour constructors: how many channels the operand fills, and whether it is sRGB.
    ColourModel {
        Rgb = "rgb", Rgbf = "rgbf", Rgbt = "rgbt", Rgbft = "rgbft",
        Srgb = "srgb", Srgbf = "srgbf", Srgbt = "srgbt", Srgbft = "srgbft",
    }
}

keyword_enum! {
    /// Built-in constants.
    Constant {
        X = "x", Y = "y", Z = "z", T = "t", U = "u", V = "v", Pi = "pi", True = "true",
        False = "false", On = "on", Off = "off", Yes = "yes", No = "no",
        ImageWidth = "image_width", ImageHeight = "image_height", Clock = "clock",
        ClockDelta = "clock_delta", ClockOn = "clock_on", InitialClock = "initial_clock",
        FinalClock = "final_clock", FrameNumber = "frame_number",
        InitialFrame = "initial_frame", FinalFrame = "final_frame", Version = "version",
        Now = "now", InputFileName = "input_file_name",
    }
}

keyword_enum! {
    /// Built-in functions.
    Builtin {
        Abs = "abs", Sin = "sin", Cos = "cos", Tan = "tan", Asin = "asin", Acos = "acos",
        Atan = "atan", Atan2 = "atan2", Sinh = "sinh", Cosh = "cosh", Tanh = "tanh",
        Asinh = "asinh", Acosh = "acosh", Atanh = "atanh", Sqrt = "sqrt", Pow = "pow",
        Exp = "exp", Log = "log", Ln = "ln", Int = "int", Floor = "floor", Ceil = "ceil",
        Mod = "mod", Div = "div", Min = "min", Max = "max", Radians = "radians",
        Degrees = "degrees", Vlength = "vlength", Vnormalize = "vnormalize", Vcross = "vcross",
        Vdot = "vdot", Vrotate = "vrotate", VaxisRotate = "vaxis_rotate", Select = "select",
        Seed = "seed", Rand = "rand", Str = "str", Concat = "concat", Strlen = "strlen",
        Strcmp = "strcmp", Substr = "substr", Chr = "chr", Val = "val", Vstr = "vstr",
        Strupr = "strupr", Strlwr = "strlwr", Defined = "defined", BitwiseAnd = "bitwise_and",
        BitwiseOr = "bitwise_or", BitwiseXor = "bitwise_xor", Asc = "asc",
        DimensionSize = "dimension_size", Dimensions = "dimensions", FileExists = "file_exists",
        Inside = "inside", Trace = "trace", MinExtent = "min_extent", MaxExtent = "max_extent",
        Vturbulence = "vturbulence", Datetime = "datetime", Sum = "sum", Prod = "prod",
        Internal = "internal",
    }
}

keyword_enum! {
    /// `.x`, `.red`, ...: component access on vectors and colours.
    Member {
        X = "x", Y = "y", Z = "z", T = "t", U = "u", V = "v", Red = "red", Green = "green",
        Blue = "blue", Filter = "filter", Transmit = "transmit", Gray = "gray", Grey = "grey",
    }
}

/// Every reserved word, sorted, for "did you mean" suggestions and the grammar check.
pub fn all_keywords() -> Vec<&'static str> {
    let mut all: Vec<&'static str> = Kw::ALL.iter().map(|k| k.text()).collect();
    all.sort_unstable();
    all
}

/// The words that open a block of the given class, for suggestions.
pub fn block_words(class: BlockClass) -> impl Iterator<Item = &'static str> {
    Kw::ALL.iter().filter(move |k| k.info().block == Some(class)).map(|k| k.text())
}

/// The directive words rayscene knows, for suggestions.
pub fn directives() -> impl Iterator<Item = &'static str> {
    Kw::ALL.iter().filter(|k| k.info().directive).map(|k| k.text())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_texts_round_trip_and_are_unique() {
        for &k in Kw::ALL {
            assert_eq!(Kw::from_text(k.text()), Some(k), "{k:?}");
        }
        let all = all_keywords();
        let mut dedup = all.clone();
        dedup.dedup();
        assert_eq!(all.len(), dedup.len(), "a keyword is listed twice");
    }

    /// The expression vocabularies are words of the table, marked as expression words.
    #[test]
    fn expression_enums_are_expression_words() {
        let words = Builtin::ALL
            .iter()
            .map(|b| b.text())
            .chain(Constant::ALL.iter().map(|c| c.text()))
            .chain(ColourModel::ALL.iter().map(|c| c.text()));
        for w in words {
            let kw = Kw::from_text(w).unwrap_or_else(|| panic!("`{w}` is not in the keyword table"));
            assert!(kw.info().expr, "`{w}` is not marked as an expression word");
        }
        for w in TransformOp::ALL.iter().map(|t| t.text()) {
            assert!(Kw::from_text(w).is_some_and(|k| k.info().setting.is_some()), "`{w}`");
        }
    }

    /// Every word is something: a block, a setting, an expression, a directive, or
    /// marked unsupported.
    #[test]
    fn every_word_has_a_role() {
        for &k in Kw::ALL {
            let i = k.info();
            let role = i.block.is_some() || i.setting.is_some() || i.expr || i.directive || i.unsupported;
            assert!(role || k == Kw::Albedo, "`{}` has no role", k.text());
            if let Some(a) = i.setting {
                assert!(a.min <= a.max, "`{}`", k.text());
            }
        }
    }
}
