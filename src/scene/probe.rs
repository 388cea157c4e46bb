//! One object flattened on its own, for the scene language's questions about it:
//! `trace`, `inside`, `min_extent` and `max_extent`.

use glam::DVec3;

use super::build::{GraphSink, SceneBuilder};
use super::graph::ObjectNode;
use crate::budget::Memory;
use crate::diag::Diagnostic;
use crate::geometry::{Instance, Interval, Ray, ShapeStore};

/// POV-Ray's extent of an object without bounds, in each direction.
const BOUND_HUGE: f64 = 1.0e10;

pub struct Probe {
    instances: Vec<Instance>,
    /// The bounded instances' box, `None` when there are none.
    bounds: Option<(DVec3, DVec3)>,
    unbounded: bool,
    store: ShapeStore,
}

impl Probe {
    pub fn new(node: &ObjectNode, memory: &Memory) -> Result<Probe, Diagnostic> {
        let mut builder = SceneBuilder::new(memory.clone(), false);
        builder.object(node.clone())?;
        let (mut instances, unbounded, store) = builder.into_objects()?;
        // The exact boxes, not the tracer's padded single-precision ones.
        let bounds = instances.iter().filter_map(|i| store.bounds(i)).fold(None, |acc: Option<(DVec3, DVec3)>, b| {
            Some(acc.map_or((b.min, b.max), |(a, c)| (a.min(b.min), c.max(b.max))))
        });
        let has_unbounded = !unbounded.is_empty();
        instances.extend(unbounded);
        Ok(Probe { instances, bounds, unbounded: has_unbounded, store })
    }

    /// The nearest point where the ray from `origin` along `dir` meets the object,
    /// with the surface's outward normal there (not turned to face the ray, as in
    /// POV-Ray).
    pub fn trace(&self, origin: DVec3, dir: DVec3) -> Option<(DVec3, DVec3)> {
        let ray = Ray::new(origin, dir);
        let mut best: Option<(f64, DVec3)> = None;
        for inst in &self.instances {
            let range = Interval::new(Interval::EPSILON, best.map_or(Interval::MAX_DISTANCE, |b| b.0));
            if let Some(h) = self.store.nearest(inst, &ray, range) {
                best = Some((h.t, h.normal));
            }
        }
        best.map(|(t, n)| (ray.at(t), n.normalize_or_zero()))
    }

    /// Whether `p` is inside the object (never, for an object without an inside).
    pub fn inside(&self, p: DVec3) -> bool {
        self.instances.iter().any(|inst| self.store.inside(inst, p))
    }

    /// The corners of the object's bounding box; huge where it has no bounds.
    pub fn extent(&self) -> (DVec3, DVec3) {
        if self.unbounded {
            return (DVec3::splat(-BOUND_HUGE), DVec3::splat(BOUND_HUGE));
        }
        self.bounds.unwrap_or((DVec3::ZERO, DVec3::ZERO))
    }
}
