//! Patterns: POV-Ray's scalar functions of a point, with their modifiers.
//!
//! Pure maths, depending only on `glam`: solid noise ([`noise`]), turbulence
//! ([`turbulence`]), frequency, phase and waves ([`wave`]), warps ([`warp`]), the patterns
//! themselves ([`patterns`], with [`blocks`], [`cellular`], [`fractals`] and [`waves`]), the
//! evaluation pipeline ([`spec`]) and normal perturbation ([`normals`]).
//!
//! Every formula was calibrated against POV-Ray 3.7 renders; what matched exactly, what only
//! statistically (solid noise is our own) and what not at all is listed with the measured
//! numbers in `tools/pattern-probe/README.md`. The deterministic patterns are checked against
//! POV-Ray's own output in `tests/pattern_reference.rs`.

pub mod blocks;
pub mod cellular;
pub mod fractals;
pub mod noise;
pub mod normals;
pub mod patterns;
pub mod spec;
pub mod turbulence;
pub mod warp;
pub mod wave;
pub mod waves;
