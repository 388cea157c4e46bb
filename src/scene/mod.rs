//! Stage 3: the scene graph, and its flattening into per-object matrices.
//!
//! `graph` is what the evaluator builds; `flatten` turns each top-level object into
//! world-space instances; `build` packs them into the compact [`flat::Scene`] the tracer
//! reads, and `dump` prints them for `rayscene dump --scene`.

mod blocks;
pub mod build;
pub mod camera;
pub mod dump;
pub mod flat;
pub mod flatten;
pub mod graph;
pub mod pigment;
pub mod probe;
pub mod shapes;

pub use build::{GraphSink, SceneBuilder};
pub use flat::Scene;
