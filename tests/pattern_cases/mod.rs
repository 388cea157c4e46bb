//! The pattern cases shared by the POV-Ray probe (`tests/pattern_probe.rs`, which renders them
//! with POV-Ray) and the reference check (`tests/pattern_reference.rs`, which compares our
//! values with the small tables the probe wrote).

#![allow(dead_code)]

use glam::{DAffine3, DVec2, DVec3};
use rayscene::pattern::cellular::Crackle;
use rayscene::pattern::fractals::{Fractal, FractalKind, MagnetType};
use rayscene::pattern::noise::NoiseGenerator;
use rayscene::pattern::patterns::Pattern;
use rayscene::pattern::pavement::Pavement;
use rayscene::pattern::spec::PatternSpec;
use rayscene::pattern::turbulence::Turbulence;
use rayscene::pattern::warp::{BlackHole, Mapping, MappingKind, Repeat, Warp};
use rayscene::pattern::wave::Wave;

/// Which plane the probe renders.
#[derive(Clone, Copy, PartialEq)]
pub enum Plane {
    /// z = depth, x right, y up.
    Xy,
    /// y = depth, x right, z up.
    Xz,
}

/// How a case is compared.
#[derive(Clone, Copy, PartialEq)]
pub enum Compare {
    /// Pixel by pixel.
    Exact,
    /// Mean and standard deviation only (solid noise is our own).
    Stats,
}

/// One pattern rendered by POV-Ray and evaluated by us over the same points.
pub struct Case {
    pub name: &'static str,
    pub pov: String,
    pub spec: PatternSpec,
    pub plane: Plane,
    /// x0, x1, y0, y1 of the rendered window.
    pub window: [f64; 4],
    pub depth: f64,
    pub compare: Compare,
    /// Block patterns: entries in the colour list (values are index / (n - 1)).
    pub blocks: Option<usize>,
    pub globals: &'static str,
}

/// The colour map that turns a value into the same grey.
pub const GREY_MAP: &str = "color_map { [0 rgb 0] [1 rgb 1] }";

impl Case {
    fn new(name: &'static str, pov: &str, spec: PatternSpec, plane: Plane, window: [f64; 4]) -> Case {
        Case {
            name,
            pov: pov.to_string(),
            spec,
            plane,
            window,
            depth: 0.0,
            compare: Compare::Exact,
            blocks: None,
            globals: "",
        }
    }

    fn depth(mut self, d: f64) -> Case {
        self.depth = d;
        self
    }

    fn stats(mut self) -> Case {
        self.compare = Compare::Stats;
        self
    }

    fn globals(mut self, g: &'static str) -> Case {
        self.globals = g;
        self
    }

    /// The pigment body POV-Ray renders.
    pub fn pigment(&self) -> String {
        match self.blocks {
            Some(n) => {
                let list: Vec<String> = (0..n).map(|i| format!("rgb {}", i as f64 / (n - 1) as f64)).collect();
                format!("{} {}", self.pov.replacen("LIST", &list.join(", "), 1), "")
            }
            None => format!("{} {}", self.pov, GREY_MAP),
        }
    }

    /// The point sampled by pixel (c, r) of a `w` x `h` render.
    pub fn point(&self, c: usize, r: usize, w: usize, h: usize) -> DVec3 {
        let [x0, x1, y0, y1] = self.window;
        let u = x0 + (c as f64 + 0.5) * (x1 - x0) / w as f64;
        let v = y1 - (r as f64 + 0.5) * (y1 - y0) / h as f64;
        match self.plane {
            Plane::Xy => DVec3::new(u, v, self.depth),
            Plane::Xz => DVec3::new(u, self.depth, v),
        }
    }

    /// Our grey at a point, clamped as the colour map clamps.
    pub fn ours(&self, p: DVec3) -> f64 {
        match self.blocks {
            Some(n) => self.spec.block(p) as f64 / (n - 1) as f64,
            None => self.spec.evaluate(p).clamp(0.0, 1.0),
        }
    }
}

fn spec(p: Pattern) -> PatternSpec {
    PatternSpec::new(p)
}

fn with(mut s: PatternSpec, f: impl FnOnce(&mut PatternSpec)) -> PatternSpec {
    f(&mut s);
    s
}

fn inv_scale(s: f64) -> Warp {
    Warp::Transform(DAffine3::from_scale(DVec3::splat(s)).inverse())
}

fn block(name: &'static str, pov: &str, p: Pattern, plane: Plane, window: [f64; 4]) -> Case {
    let n = p.block_count().unwrap();
    Case { blocks: Some(n), ..Case::new(name, pov, spec(p), plane, window) }
}

fn fractal(kind: FractalKind, iterations: u32, f: impl FnOnce(&mut Fractal)) -> PatternSpec {
    let mut fr = Fractal::new(kind, iterations);
    f(&mut fr);
    spec(Pattern::Fractal(fr))
}

/// The deterministic cases: our values must equal POV-Ray's.
pub fn exact_cases() -> Vec<Case> {
    use Plane::*;
    let w2 = [-2.1, 2.3, -1.9, 2.2];
    let quilt = |c0, c1| Pattern::Quilted { control0: c0, control1: c1 };
    let brick = Pattern::Brick { size: DVec3::new(8.0, 3.0, 4.5), mortar: 0.5 };
    let small_brick = Pattern::Brick { size: DVec3::new(0.5, 0.2, 0.25), mortar: 0.03 };
    vec![
        Case::new("gradient_x", "gradient x", spec(Pattern::Gradient(DVec3::X)), Xy, w2),
        Case::new(
            "gradient_oblique",
            "gradient <1, 2, 0.5>",
            spec(Pattern::Gradient(DVec3::new(1.0, 2.0, 0.5))),
            Xy,
            w2,
        )
        .depth(0.3),
        Case::new("marble", "marble", spec(Pattern::Marble), Xy, w2),
        Case::new("wood", "wood", spec(Pattern::Wood), Xy, w2),
        Case::new("onion", "onion", spec(Pattern::Onion), Xy, w2).depth(0.4),
        Case::new(
            "leopard",
            "leopard scale 0.3",
            with(spec(Pattern::Leopard), |s| s.warps = vec![inv_scale(0.3)]),
            Xy,
            w2,
        )
        .depth(0.2),
        Case::new("boxed", "boxed", spec(Pattern::Boxed), Xy, w2).depth(0.1),
        Case::new("spherical", "spherical", spec(Pattern::Spherical), Xy, w2).depth(0.3),
        Case::new("cylindrical", "cylindrical", spec(Pattern::Cylindrical), Xz, w2),
        Case::new("planar", "planar", spec(Pattern::Planar), Xy, w2),
        Case::new("radial", "radial", spec(Pattern::Radial), Xz, w2),
        Case::new(
            "radial_freq",
            "radial frequency 8 sine_wave",
            with(spec(Pattern::Radial), |s| {
                s.frequency = 8.0;
                s.wave = Some(Wave::Sine);
            }),
            Xz,
            w2,
        ),
        Case::new("quilted", "quilted", spec(quilt(1.0, 1.0)), Xy, w2).depth(0.35),
        Case::new(
            "quilted_compat",
            "quilted control0 0.2 control1 1 scale 0.4",
            with(spec(quilt(0.2, 1.0)), |s| s.warps = vec![inv_scale(0.4)]),
            Xy,
            w2,
        )
        .depth(0.1),
        Case::new("spiral2", "spiral2 3", spec(Pattern::Spiral2(3.0)), Xy, w2).depth(0.2),
        Case::new(
            "spiral2_ramp",
            "spiral2 1 ramp_wave frequency 2",
            with(spec(Pattern::Spiral2(1.0)), |s| {
                s.wave = Some(Wave::Ramp);
                s.frequency = 2.0;
            }),
            Xy,
            w2,
        )
        .depth(-0.3),
        Case::new("spiral1", "spiral1 3", spec(Pattern::Spiral1(3.0)), Xy, w2).depth(0.2),
        Case::new(
            "waves_shapes",
            "gradient x frequency 3 phase 0.2 scallop_wave",
            with(spec(Pattern::Gradient(DVec3::X)), |s| {
                s.frequency = 3.0;
                s.phase = 0.2;
                s.wave = Some(Wave::Scallop);
            }),
            Xy,
            w2,
        ),
        Case::new(
            "cubic_wave",
            "onion cubic_wave frequency -1.5",
            with(spec(Pattern::Onion), |s| {
                s.frequency = -1.5;
                s.wave = Some(Wave::Cubic);
            }),
            Xy,
            w2,
        ),
        Case::new(
            "poly_wave",
            "boxed poly_wave 2.5",
            with(spec(Pattern::Boxed), |s| s.wave = Some(Wave::Poly(2.5))),
            Xy,
            w2,
        ),
        block("checker", "checker LIST", Pattern::Checker, Xy, w2).depth(0.5),
        block("hexagon", "hexagon LIST", Pattern::Hexagon, Xz, [-3.1, 3.3, -2.9, 3.2]),
        block("square", "square LIST", Pattern::Square, Xz, [-3.1, 3.3, -2.9, 3.2]),
        block("triangular", "triangular LIST", Pattern::Triangular, Xz, [-3.1, 3.3, -2.9, 3.2]),
        block("cubic", "cubic LIST", Pattern::Cubic, Xy, w2).depth(0.4),
        block("brick", "brick LIST", brick.clone(), Xy, [-9.0, 9.0, -4.0, 7.0]).depth(1.0),
        block("brick_top", "brick LIST", brick, Xz, [-9.0, 9.0, -4.0, 7.0]).depth(1.0),
        block(
            "brick_small",
            "brick LIST brick_size <0.5, 0.2, 0.25> mortar 0.03",
            small_brick,
            Xy,
            [-0.7, 0.7, -0.5, 0.5],
        )
        .depth(0.1),
        Case::new("mandel", "mandel 30", fractal(FractalKind::Mandel, 30, |_| {}), Xy, [-2.2, 1.0, -1.2, 1.2]),
        Case::new(
            "mandel_exp3",
            "mandel 20 exponent 3 exterior 2, 0.3 interior 1, 1",
            fractal(FractalKind::Mandel, 20, |f| {
                f.exponent = 3;
                f.exterior = (2, 0.3);
                f.interior = (1, 1.0);
            }),
            Xy,
            [-1.6, 1.6, -1.2, 1.2],
        ),
        Case::new(
            "julia",
            "julia <0.353, 0.288>, 30",
            fractal(FractalKind::Julia(DVec2::new(0.353, 0.288)), 30, |_| {}),
            Xy,
            [-1.6, 1.6, -1.2, 1.2],
        ),
        Case::new(
            "julia_exp5",
            "julia <0.3, 0.5>, 25 exponent 5 exterior 6, 0.2",
            fractal(FractalKind::Julia(DVec2::new(0.3, 0.5)), 25, |f| {
                f.exponent = 5;
                f.exterior = (6, 0.2);
            }),
            Xy,
            [-1.6, 1.6, -1.2, 1.2],
        ),
        Case::new(
            "magnet1",
            "magnet 1 mandel 30",
            fractal(FractalKind::MagnetMandel(MagnetType::One), 30, |_| {}),
            Xy,
            [-2.0, 4.0, -2.2, 2.2],
        ),
        Case::new(
            "magnet2_julia",
            "magnet 2 julia <1.2, 0.4>, 30",
            fractal(FractalKind::MagnetJulia(MagnetType::Two, DVec2::new(1.2, 0.4)), 30, |_| {}),
            Xy,
            [-2.0, 3.0, -2.0, 2.0],
        ),
        Case::new(
            "repeat_warp",
            "gradient x warp { repeat x*0.7 offset <0, 0.3, 0.2> flip <1, 0, 0> } scale 0.8",
            with(spec(Pattern::Gradient(DVec3::X)), |s| {
                s.warps = vec![
                    Warp::Repeat(Repeat {
                        direction: DVec3::X * 0.7,
                        offset: DVec3::new(0.0, 0.3, 0.2),
                        flip: DVec3::X,
                    }),
                    inv_scale(0.8),
                ];
            }),
            Xy,
            w2,
        ),
        Case::new(
            "black_hole",
            "onion warp { black_hole <0.2, 0.1, 0>, 1.5 falloff 3 strength 1.5 }",
            with(spec(Pattern::Onion), |s| {
                s.warps = vec![Warp::BlackHole(BlackHole {
                    center: DVec3::new(0.2, 0.1, 0.0),
                    radius: 1.5,
                    strength: 1.5,
                    falloff: 3.0,
                    inverse: false,
                    repeat: DVec3::ZERO,
                    turbulence: DVec3::ZERO,
                })];
            }),
            Xy,
            w2,
        )
        .depth(0.2),
        Case::new(
            "cylindrical_warp",
            "gradient <1, 1, 1> scale 0.3 warp { cylindrical dist_exp 0.5 }",
            with(spec(Pattern::Gradient(DVec3::ONE)), |s| {
                s.warps = vec![
                    inv_scale(0.3),
                    Warp::Mapping(Mapping {
                        kind: MappingKind::Cylindrical,
                        orientation: DVec3::Z,
                        dist_exp: 0.5,
                        major_radius: 1.0,
                    }),
                ];
            }),
            Xy,
            w2,
        )
        .depth(0.3),
        Case::new(
            "spherical_warp",
            "gradient <1, 1, 1> scale 0.3 warp { spherical }",
            with(spec(Pattern::Gradient(DVec3::ONE)), |s| {
                s.warps = vec![
                    inv_scale(0.3),
                    Warp::Mapping(Mapping {
                        kind: MappingKind::Spherical,
                        orientation: DVec3::Z,
                        dist_exp: 0.0,
                        major_radius: 1.0,
                    }),
                ];
            }),
            Xy,
            w2,
        )
        .depth(0.3),
        Case::new(
            "toroidal_warp",
            "gradient <1, 1, 1> scale 0.3 warp { toroidal major_radius 1.5 }",
            with(spec(Pattern::Gradient(DVec3::ONE)), |s| {
                s.warps = vec![
                    inv_scale(0.3),
                    Warp::Mapping(Mapping {
                        kind: MappingKind::Toroidal,
                        orientation: DVec3::Z,
                        dist_exp: 0.0,
                        major_radius: 1.5,
                    }),
                ];
            }),
            Xy,
            w2,
        )
        .depth(0.3),
        Case::new(
            "cubic_warp",
            "gradient <1, 1, 1> scale 0.3 warp { cubic }",
            with(spec(Pattern::Gradient(DVec3::ONE)), |s| {
                s.warps = vec![
                    inv_scale(0.3),
                    Warp::Mapping(Mapping {
                        kind: MappingKind::Cubic,
                        orientation: DVec3::Z,
                        dist_exp: 0.0,
                        major_radius: 1.0,
                    }),
                ];
            }),
            Xy,
            w2,
        )
        .depth(0.3),
        Case::new(
            "oriented_warp",
            "gradient <1, 1, 1> scale 0.3 warp { spherical orientation <1, -2, 3> dist_exp 0.5 }",
            with(spec(Pattern::Gradient(DVec3::ONE)), |s| {
                s.warps = vec![
                    inv_scale(0.3),
                    Warp::Mapping(Mapping {
                        kind: MappingKind::Spherical,
                        orientation: DVec3::new(1.0, -2.0, 3.0),
                        dist_exp: 0.5,
                        major_radius: 1.0,
                    }),
                ];
            }),
            Xy,
            w2,
        )
        .depth(0.3),
        Case::new(
            "planar_warp",
            "gradient <1, 1, 1> scale 0.3 warp { planar <0, 1, 1>, 0.4 }",
            with(spec(Pattern::Gradient(DVec3::ONE)), |s| {
                s.warps = vec![inv_scale(0.3), Warp::Planar { normal: DVec3::new(0.0, 1.0, 1.0), distance: 0.4 }];
            }),
            Xy,
            w2,
        )
        .depth(0.3),
        Case::new(
            "toroidal_dist",
            "gradient <1, 1, 1> scale 0.3 warp { toroidal dist_exp 1 orientation y }",
            with(spec(Pattern::Gradient(DVec3::ONE)), |s| {
                s.warps = vec![
                    inv_scale(0.3),
                    Warp::Mapping(Mapping {
                        kind: MappingKind::Toroidal,
                        orientation: DVec3::Y,
                        dist_exp: 1.0,
                        major_radius: 1.0,
                    }),
                ];
            }),
            Xy,
            w2,
        )
        .depth(0.3),
        Case::new(
            "wood_zturb",
            "wood turbulence <0, 0, 1>",
            with(spec(Pattern::Wood), |s| s.turbulence = Some(Turbulence::with_amount(DVec3::Z))),
            Xy,
            w2,
        ),
    ]
    .into_iter()
    .chain(tiling_cases())
    .chain(pavement_cases())
    .collect()
}

/// Square pavements of each tile size, with the corner shapes in several combinations.
fn pavement_cases() -> Vec<Case> {
    let window = [-5.3, 6.1, -4.9, 6.5];
    let cases: [(u32, u32, i64, i64, i64); 10] = [
        (1, 1, 0, 0, 0),
        (2, 1, 0, 0, 2),
        (3, 2, 1, 0, 0),
        (4, 3, 2, 0, 0),
        (5, 7, 3, 2, 1),
        (5, 12, 0, 0, 0),
        (6, 1, 0, 0, 1),
        (6, 17, 0, 1, 2),
        (6, 25, 1, 1, 0),
        (6, 35, 2, 2, 2),
    ];
    cases
        .into_iter()
        .map(|(tiles, pattern, form, interior, exterior)| {
            let name: &'static str = Box::leak(format!("pavement_4_{tiles}_{pattern}_{form}{interior}{exterior}").into_boxed_str());
            let pov = format!(
                "pavement number_of_sides 4 number_of_tiles {tiles} pattern {pattern} form {form} interior {interior} exterior {exterior}"
            );
            let p = Pavement { sides: 4, tiles, pattern, form, interior, exterior };
            Case::new(name, &pov, spec(Pattern::Pavement(p)), Plane::Xz, window).depth(0.2)
        })
        .collect()
}

/// Every tiling over a window of a few tiles (off-centre, so that no row of pixels runs
/// along a tile edge), and the Penrose tilings also far from their centre, where the
/// subdivision runs several cycles deep.
fn tiling_cases() -> Vec<Case> {
    let near = [-3.1, 4.3, -2.7, 3.9];
    let far = [41.3, 47.9, -30.2, -23.6];
    let case = |name: String, n: u32, window| {
        let name: &'static str = Box::leak(name.into_boxed_str());
        Case::new(name, &format!("tiling {n}"), spec(Pattern::Tiling(n)), Plane::Xz, window).depth(0.2)
    };
    (1..=27)
        .map(|n| case(format!("tiling_{n}"), n, near))
        .chain((25..=27).map(|n| case(format!("tiling_{n}_far"), n, far)))
        .collect()
}

fn turb(a: f64) -> Option<Turbulence> {
    Some(Turbulence::with_amount(DVec3::splat(a)))
}

/// The solid-noise cases: compared by mean and standard deviation.
pub fn stats_cases() -> Vec<Case> {
    use Plane::*;
    let big = [0.37, 60.37, 0.21, 60.21];
    let generator = |g| move |s: &mut PatternSpec| s.generator = Some(g);
    vec![
        Case::new(
            "bozo_g1",
            "bozo noise_generator 1",
            with(spec(Pattern::Bozo), generator(NoiseGenerator::Original)),
            Xy,
            big,
        )
        .depth(0.37)
        .stats(),
        Case::new("bozo_g2", "bozo", spec(Pattern::Bozo), Xy, big).depth(0.37).stats(),
        Case::new("bozo_g2_z0", "bozo", spec(Pattern::Bozo), Xy, big).stats(),
        Case::new("bozo_g2_z05", "bozo", spec(Pattern::Bozo), Xy, big).depth(0.5).stats(),
        Case::new(
            "bozo_g3_z0",
            "bozo noise_generator 3",
            with(spec(Pattern::Bozo), generator(NoiseGenerator::Perlin)),
            Xy,
            big,
        )
        .stats(),
        Case::new(
            "bozo_g3",
            "bozo noise_generator 3",
            with(spec(Pattern::Bozo), generator(NoiseGenerator::Perlin)),
            Xy,
            big,
        )
        .depth(0.37)
        .stats(),
        Case::new("dents", "dents", spec(Pattern::Dents), Xy, big).depth(0.37).stats(),
        Case::new("granite", "granite", spec(Pattern::Granite), Xy, big).depth(0.37).stats(),
        Case::new("wrinkles", "wrinkles", spec(Pattern::Wrinkles), Xy, big).depth(0.37).stats(),
        Case::new("agate", "agate", spec(Pattern::Agate { turb: 1.0 }), Xy, big).depth(0.37).stats(),
        Case::new(
            "marble_turb",
            "marble turbulence 0.8",
            with(spec(Pattern::Marble), |s| s.turbulence = turb(0.8)),
            Xy,
            big,
        )
        .depth(0.37)
        .stats(),
        Case::new(
            "wood_turb",
            "wood turbulence 0.1 scale 0.15",
            with(spec(Pattern::Wood), |s| {
                s.turbulence = turb(0.1);
                s.warps = vec![inv_scale(0.15)];
            }),
            Xy,
            [0.37, 10.37, 0.21, 10.21],
        )
        .depth(0.37)
        .stats(),
        Case::new(
            "bozo_warp_turb",
            "bozo warp { turbulence 1 } scale 3",
            with(spec(Pattern::Bozo), |s| {
                s.warps = vec![Warp::Turbulence(Turbulence::with_amount(DVec3::ONE)), inv_scale(3.0)];
            }),
            Xy,
            big,
        )
        .depth(0.37)
        .stats(),
        Case::new(
            "gradient_turb",
            "gradient x turbulence 0.5",
            with(spec(Pattern::Gradient(DVec3::X)), |s| s.turbulence = turb(0.5)),
            Xy,
            big,
        )
        .depth(0.37)
        .stats(),
        Case::new("crackle", "crackle", spec(Pattern::Crackle(Crackle::default())), Xy, [0.37, 20.37, 0.21, 20.21])
            .depth(0.37)
            .stats(),
        Case::new(
            "crackle_form",
            "crackle form <1, 0, 0>",
            spec(Pattern::Crackle(Crackle { form: DVec3::X, ..Crackle::default() })),
            Xy,
            [0.37, 20.37, 0.21, 20.21],
        )
        .depth(0.37)
        .stats(),
        Case::new(
            "crackle_solid",
            "crackle solid",
            spec(Pattern::Crackle(Crackle { solid: true, ..Crackle::default() })),
            Xy,
            [0.37, 20.37, 0.21, 20.21],
        )
        .depth(0.37)
        .stats(),
        Case::new(
            "crackle_metric1",
            "crackle metric 1 offset 0.2",
            spec(Pattern::Crackle(Crackle { metric: 1.0, offset: 0.2, ..Crackle::default() })),
            Xy,
            [0.37, 20.37, 0.21, 20.21],
        )
        .depth(0.37)
        .stats(),
        Case::new("cells", "cells", spec(Pattern::Cells), Xy, [0.37, 40.37, 0.21, 40.21]).depth(0.37).stats(),
        Case::new("ripples", "ripples", spec(Pattern::Ripples), Xy, [-8.0, 8.0, -8.0, 8.0]).depth(0.37).stats(),
        Case::new("waves", "waves", spec(Pattern::Waves), Xy, [-8.0, 8.0, -8.0, 8.0]).depth(0.37).stats(),
    ]
}

/// Keep the compiler quiet about helpers only one of the two test binaries uses.
pub fn unused() -> Case {
    Case::new("x", "bozo", spec(Pattern::Bozo), Plane::Xy, [0.0; 4]).globals("")
}
