//! No pattern, warp or normal panics, whatever its parameters and the point: the evaluator
//! validates ranges and reports errors, so the maths only has to stay calm (it may return NaN
//! for NaN input).

use glam::{DAffine3, DVec2, DVec3};
use rayscene::pattern::cellular::Crackle;
use rayscene::pattern::fractals::{Fractal, FractalKind, MagnetType};
use rayscene::pattern::noise::NoiseGenerator;
use rayscene::pattern::normals::perturb;
use rayscene::pattern::patterns::{Altitude, Facets, Pattern, PatternContext, Slope, SlopeTowards};
use rayscene::pattern::pavement::Pavement;
use rayscene::pattern::spec::PatternSpec;
use rayscene::pattern::turbulence::Turbulence;
use rayscene::pattern::warp::{BlackHole, Mapping, MappingKind, Repeat, Warp};
use rayscene::pattern::wave::Wave;

const ODD: [f64; 9] = [0.0, -0.0, 1.0, -3.5, 1e-300, 1e300, -1e300, f64::INFINITY, f64::NAN];

fn odd_vectors() -> Vec<DVec3> {
    let mut v: Vec<DVec3> = ODD.iter().map(|&a| DVec3::splat(a)).collect();
    v.extend([DVec3::new(0.3, -7.1, 2.2), DVec3::new(1e9, -1e9, 0.5), DVec3::X, DVec3::ZERO]);
    v
}

fn patterns(a: f64, v: DVec3) -> Vec<Pattern> {
    let fractal = |kind| Fractal {
        kind,
        max_iteration: a.abs().min(50.0) as u32,
        exponent: a as u32,
        exterior: (a as u8, a),
        interior: (a as u8, a),
    };
    vec![
        Pattern::Agate { turb: a },
        Pattern::Aoi,
        Pattern::Slope(Slope {
            towards: SlopeTowards::Direction(v, a),
            range: (a, a),
            altitude: Some(Altitude { direction: v, weight: -a, range: (0.0, a) }),
        }),
        Pattern::Slope(Slope { towards: SlopeTowards::Point(v), range: (a, 1.0), altitude: None }),
        Pattern::Boxed,
        Pattern::Bozo,
        Pattern::Brick { size: v, mortar: a },
        Pattern::Bumps,
        Pattern::Cells,
        Pattern::Checker,
        Pattern::Crackle(Crackle { form: v, metric: a, offset: a, solid: a > 0.0 }),
        Pattern::Cubic,
        Pattern::Cylindrical,
        Pattern::Dents,
        Pattern::Facets(Facets::Size(a)),
        Pattern::Facets(Facets::Coords(a)),
        Pattern::Gradient(v),
        Pattern::Granite,
        Pattern::Hexagon,
        Pattern::Fractal(fractal(FractalKind::Mandel)),
        Pattern::Fractal(fractal(FractalKind::Julia(DVec2::new(a, 0.3)))),
        Pattern::Fractal(fractal(FractalKind::MagnetMandel(MagnetType::One))),
        Pattern::Fractal(fractal(FractalKind::MagnetJulia(MagnetType::Two, DVec2::splat(a)))),
        Pattern::Leopard,
        Pattern::Marble,
        Pattern::Onion,
        Pattern::Pavement(Pavement {
            sides: 4,
            tiles: a.abs().min(9.0) as u32,
            pattern: a as u32,
            form: a as i64,
            interior: -a as i64,
            exterior: a as i64,
        }),
        Pattern::Pavement(Pavement { sides: 4, tiles: 6, pattern: 35, form: 2, interior: 2, exterior: 2 }),
        Pattern::Pavement(Pavement::default()),
        Pattern::Planar,
        Pattern::Quilted { control0: a, control1: -a },
        Pattern::Radial,
        Pattern::Ripples,
        Pattern::Spherical,
        Pattern::Spiral1(a),
        Pattern::Spiral2(a),
        Pattern::Spotted,
        Pattern::Square,
        Pattern::Tiling(a as u32),
        Pattern::Tiling(13),
        Pattern::Tiling(22),
        Pattern::Tiling(25),
        Pattern::Tiling(26),
        Pattern::Tiling(27),
        Pattern::Triangular,
        Pattern::Waves,
        Pattern::Wood,
        Pattern::Wrinkles,
    ]
}

fn warps(a: f64, v: DVec3) -> Vec<Warp> {
    let turbulence = Turbulence { amount: v, octaves: a.abs().min(40.0) as u32, omega: a, lambda: a };
    vec![
        Warp::Transform(DAffine3::from_scale(v)),
        Warp::Turbulence(turbulence),
        Warp::Repeat(Repeat { direction: v, offset: v, flip: v }),
        Warp::BlackHole(BlackHole {
            center: v,
            radius: a,
            strength: a,
            falloff: a,
            inverse: a < 0.0,
            repeat: v,
            turbulence: v,
        }),
        Warp::Mapping(Mapping { kind: MappingKind::Toroidal, orientation: v, dist_exp: a, major_radius: a }),
        Warp::Mapping(Mapping { kind: MappingKind::Cubic, orientation: v, dist_exp: a, major_radius: a }),
        Warp::Planar { normal: v, distance: a },
    ]
}

#[test]
fn nothing_panics_on_odd_parameters_and_points() {
    let points = odd_vectors();
    for &a in &ODD {
        for &v in &[DVec3::splat(a), DVec3::new(a, 1.0, -2.0)] {
            for pattern in patterns(a, v) {
                let mut spec = PatternSpec::new(pattern);
                spec.warps = warps(a, v);
                spec.turbulence = Some(Turbulence { amount: v, octaves: 3, omega: a, lambda: 2.0 });
                spec.frequency = a;
                spec.phase = a;
                spec.wave = Some(Wave::Poly(a));
                spec.generator = Some(NoiseGenerator::from_number(a as i64));
                spec.number_of_waves = a.abs().min(20.0) as u32;
                for &p in &points {
                    let context = PatternContext { normal: v, ray_dir: p, point: v, uv: p };
                    let _ = spec.evaluate_with(p, Some(context));
                    let _ = spec.block(p);
                    let _ = perturb(&spec, p, DVec3::Y, a, a, None);
                }
            }
        }
    }
}
