//! Patterns: POV-Ray's scalar functions of a point, with their modifiers.
//!
//! Pure maths, depending only on `glam`: solid noise ([`noise`]), turbulence
//! ([`turbulence`]), frequency, phase and waves ([`wave`]), warps ([`warp`]), the patterns
//! themselves ([`patterns`], with [`blocks`], [`cellular`], [`fractals`], [`pavement`],
//! [`tiling`] and [`waves`]), the evaluation pipeline ([`spec`]) and normal perturbation
//! ([`normals`]).
//!
//! Every formula was calibrated against POV-Ray 3.7 renders; what matched exactly, what only
//! statistically (solid noise is our own) and what not at all is listed with the measured
//! numbers in `tools/pattern-probe/README.md`. The deterministic patterns are checked against
//! POV-Ray's own output in `tests/pattern_reference.rs`.
//!
//! Wiring a pattern block into a [`spec::PatternSpec`]:
//!
//! * each `translate`/`rotate`/`scale`/`matrix`/`transform` becomes
//!   [`warp::Warp::Transform`] holding the inverse (pattern-from-parent) map, and each
//!   `warp { }` its own [`warp::Warp`], all in the order written;
//! * a `turbulence` outside any warp, with its `octaves`/`omega`/`lambda`, goes to
//!   `PatternSpec::turbulence`: the spec applies it as POV-Ray does for each pattern (see
//!   [`patterns::ClassicTurbulence`]);
//! * `frequency`, `phase`, the wave type and `noise_generator` (pattern or global) are fields;
//!   block patterns keep frequency 0 and pick a list entry with [`spec::PatternSpec::block`];
//! * a map looks up [`spec::PatternSpec::evaluate`] (clamping below its first and above its
//!   last entry);
//! * `normal { P amount }` is [`normals::perturb`] with the normal turned to face the ray,
//!   `amount` defaulting to [`normals::DEFAULT_AMOUNT`] and `accuracy` to
//!   [`normals::DEFAULT_ACCURACY`]; a `slope_map` is passed as the shaping function. A block
//!   pattern with a list of normals picks the entry with `block` and perturbs with that entry.
//!
//! Not here: the default colour maps of agate, bozo, mandel, marble, radial and wood (the
//! evaluator gives a pigment without a map its map); pavements of triangles and hexagons;
//! `average` and `density_file`. Images (`image_map`, `image_pattern`, `bump_map`) are [`image`]. A
//! `function` pattern and `pigment_pattern` are [`patterns::Pattern::Function`], a closure
//! over the compiled function or the flattened pigment; the `object` pattern is
//! [`patterns::Pattern::Object`], a closure over the object's inside test.

pub mod blocks;
pub mod cellular;
pub mod fractals;
pub mod image;
pub mod noise;
pub mod normals;
pub mod patterns;
pub mod pavement;
pub mod spec;
pub mod tiling;
pub mod turbulence;
pub mod warp;
pub mod wave;
pub mod waves;
