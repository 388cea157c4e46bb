//! Patterns: POV-Ray's scalar functions of a point, with their modifiers.
//!
//! Pure maths, depending only on `glam`: solid noise ([`noise`]), turbulence
//! ([`turbulence`]), wave shaping ([`wave`]), warps ([`warp`]), the patterns themselves
//! ([`patterns`]), the full evaluation pipeline ([`spec`]) and normal perturbation
//! ([`normals`]).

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
