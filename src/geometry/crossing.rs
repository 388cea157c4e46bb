use glam::DVec3;

/// Where a ray crosses a surface, in object space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossing {
    pub t: f64,
    /// Outward surface normal at the crossing, object space, not necessarily unit length
    /// (for shapes without an inside, e.g. a triangle, any consistent side).
    pub normal: DVec3,
}
