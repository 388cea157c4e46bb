use glam::{DAffine3, DVec3};

/// An axis-aligned bounding box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: DVec3,
    pub max: DVec3,
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb { min: DVec3::INFINITY, max: DVec3::NEG_INFINITY };

    pub fn new(min: DVec3, max: DVec3) -> Aabb {
        Aabb { min, max }
    }

    pub fn union(self, other: Aabb) -> Aabb {
        Aabb { min: self.min.min(other.min), max: self.max.max(other.max) }
    }

    pub fn centre(&self) -> DVec3 {
        (self.min + self.max) * 0.5
    }

    /// The box around the transformed box: each output extent is the sum of the
    /// absolute matrix entries times the input half-extents (Arvo's method).
    pub fn transformed(&self, m: &DAffine3) -> Aabb {
        let centre = m.transform_point3(self.centre());
        let half = (self.max - self.min) * 0.5;
        let a = m.matrix3.transpose();
        let extent = DVec3::new(a.x_axis.abs().dot(half), a.y_axis.abs().dot(half), a.z_axis.abs().dot(half));
        Aabb { min: centre - extent, max: centre + extent }
    }
}

impl Aabb {
    /// Whether `ray` passes through the box anywhere inside `range` (slab test).
    pub fn hit(&self, ray: &super::Ray, range: super::Interval) -> bool {
        let inv = DVec3::ONE / ray.dir;
        let t0 = (self.min - ray.origin) * inv;
        let t1 = (self.max - ray.origin) * inv;
        let near = t0.min(t1).max_element().max(range.min);
        let far = t0.max(t1).min_element().min(range.max);
        // NaN (a zero direction component with the origin on a slab plane) counts as a hit.
        near.partial_cmp(&far) != Some(std::cmp::Ordering::Greater)
    }

    /// The overlap of two boxes (possibly empty).
    pub fn intersect(self, other: Aabb) -> Aabb {
        Aabb { min: self.min.max(other.min), max: self.max.min(other.max) }
    }

    pub fn is_empty(&self) -> bool {
        self.min.cmpgt(self.max).any()
    }
}
