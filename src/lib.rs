//! rayscene: a ray tracer for hand-written POV-like scene files.
//!
//! The pipeline, one module per stage, each depending only on the ones before it:
//! [`syntax`] (pest grammar to a spanned AST), [`eval`] (the interpreter, producing the
//! scene graph), [`scene`] (flattening into per-object matrices), [`render`] (the
//! tracer) and [`image`] (PPM and PNG output). [`load`] wires the first three together;
//! [`diag`] is the shared vocabulary of spans and diagnostics.

// A `Diagnostic` is returned only on the error path, once per failing item; boxing it
// everywhere would add noise at every construction site for no measurable gain.
#![allow(clippy::result_large_err)]

pub mod animation;
pub mod budget;
pub mod colour;
pub mod diag;
pub mod eval;
pub mod function;
pub mod fuzzing;
pub mod geometry;
pub mod image;
pub mod load;
pub mod pattern;
pub mod render;
pub mod report;
pub mod scene;
pub mod source;
pub mod syntax;
