//! Instances: what the acceleration structure holds. An instance is a sphere (placed
//! without a matrix, so that a million of them stay small), any canonical shape through
//! its matrix, or a CSG tree. The shape store holds what instances refer to.

use glam::{DVec2, DVec3};

use super::csg::CsgTree;
use super::{Aabb, Crossing, Interval, LocalHit, Ray, Shape, Xform, solve_quadratic};

/// One renderable object. `material` and `medium` are the scene's: the material to
/// shade a hit with, and the identity of the object's interior for the refraction
/// stack.
#[derive(Clone, Debug, PartialEq)]
pub struct Instance {
    pub geom: Geom,
    pub material: u32,
    pub medium: u32,
    /// `no_shadow`: the object casts no shadow.
    pub no_shadow: bool,
    /// `no_image`: camera rays do not see the object.
    pub no_image: bool,
    /// `no_reflection`: reflected rays do not see the object.
    pub no_reflection: bool,
    /// Its texture is `uv_mapping`ed: hits carry surface coordinates.
    pub uv_mapped: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Geom {
    /// A sphere moved and scaled uniformly: its centre and radius are all it needs.
    Sphere { centre: DVec3, radius: f64 },
    /// A canonical shape through `ShapeStore::xforms[xform]`.
    Shape { xform: u32, shape: Shape },
    /// The CSG tree `ShapeStore::csgs[i]`.
    Csg(u32),
}

/// A world-space hit: the distance, the outward normal (not normalised), and what to
/// shade it with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    pub t: f64,
    pub normal: DVec3,
    /// The surface coordinates, for a `uv_mapping`ed texture; zero for other objects.
    pub uv: DVec2,
    pub material: u32,
    pub medium: u32,
    pub no_shadow: bool,
}

/// The out-of-line data instances refer to.
#[derive(Debug, Default)]
pub struct ShapeStore {
    pub xforms: Vec<Xform>,
    pub csgs: Vec<CsgTree>,
}

thread_local! {
    /// Object-space crossings of one shape, reused between calls.
    static SCRATCH: std::cell::RefCell<Vec<Crossing>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Runs `f` with an empty scratch list of crossings.
pub(crate) fn with_scratch<R>(f: impl FnOnce(&mut Vec<Crossing>) -> R) -> R {
    SCRATCH.with(|s| match s.try_borrow_mut() {
        Ok(mut v) => {
            v.clear();
            f(&mut v)
        }
        // Only reachable if a shape's crossings called back in here; stay correct anyway.
        Err(_) => f(&mut Vec::new()),
    })
}

impl ShapeStore {
    /// The nearest hit of `ray` with `inst` inside `range`.
    #[inline]
    pub fn nearest(&self, inst: &Instance, ray: &Ray, range: Interval) -> Option<Hit> {
        let hit = |t: f64, normal: DVec3, uv: DVec2| Hit {
            t,
            normal,
            uv,
            material: inst.material,
            medium: inst.medium,
            no_shadow: inst.no_shadow,
        };
        match &inst.geom {
            Geom::Sphere { centre, radius } => {
                let (t0, t1) = sphere_roots(ray, *centre, *radius)?;
                let t = [t0, t1].into_iter().find(|&t| range.surrounds(t))?;
                let n = (ray.at(t) - *centre) / *radius;
                Some(hit(t, n, if inst.uv_mapped { super::sphere::uv(n) } else { DVec2::ZERO }))
            }
            Geom::Shape { xform, shape } => {
                let x = &self.xforms[*xform as usize];
                if !inst.uv_mapped {
                    let h = match shape {
                        // Every shadow ray meets every plane: the plane needs only heights.
                        Shape::Plane => plane_hit(x, ray, range)?,
                        _ => shape.intersect(&x.ray_to_object(ray), range)?,
                    };
                    return Some(hit(h.t, x.normal_to_world(h.normal), DVec2::ZERO));
                }
                let local = x.ray_to_object(ray);
                let h = shape.intersect(&local, range)?;
                Some(hit(h.t, x.normal_to_world(h.normal), hit_uv(shape, &local, &h, ray.at(h.t))))
            }
            Geom::Csg(i) => self.csgs[*i as usize].nearest(ray, range),
        }
    }

    /// Whether `ray` crosses, inside `range`, the plane whose matrices are `xform`:
    /// exactly when [`ShapeStore::nearest`] finds a hit on it.
    #[inline]
    pub fn crosses_plane(&self, xform: u32, ray: &Ray, range: Interval) -> bool {
        plane_hit(&self.xforms[xform as usize], ray, range).is_some()
    }

    /// Every hit of `ray` with `inst` inside `range`, appended to `out` in ascending
    /// order.
    pub fn crossings(&self, inst: &Instance, ray: &Ray, range: Interval, out: &mut Vec<Hit>) {
        let hit = |t: f64, normal: DVec3, uv: DVec2| Hit {
            t,
            normal,
            uv,
            material: inst.material,
            medium: inst.medium,
            no_shadow: inst.no_shadow,
        };
        match &inst.geom {
            Geom::Sphere { centre, radius } => {
                if let Some((t0, t1)) = sphere_roots(ray, *centre, *radius) {
                    for t in [t0, t1].into_iter().filter(|&t| range.surrounds(t)) {
                        let n = (ray.at(t) - *centre) / *radius;
                        out.push(hit(t, n, if inst.uv_mapped { super::sphere::uv(n) } else { DVec2::ZERO }));
                    }
                }
            }
            Geom::Shape { xform, shape } => {
                let x = &self.xforms[*xform as usize];
                let ray_local = x.ray_to_object(ray);
                with_scratch(|local| {
                    shape.crossings(&ray_local, range, local);
                    out.extend(local.iter().map(|c| {
                        let uv =
                            if inst.uv_mapped { crossing_uv(shape, &ray_local, c, ray.at(c.t)) } else { DVec2::ZERO };
                        hit(c.t, x.normal_to_world(c.normal), uv)
                    }));
                });
            }
            Geom::Csg(i) => self.csgs[*i as usize].crossings(ray, range, out),
        }
    }

    /// POV-Ray's inside test for a world-space point.
    pub fn inside(&self, inst: &Instance, p: DVec3) -> bool {
        match &inst.geom {
            Geom::Sphere { centre, radius } => (p - *centre).length_squared() < radius * radius,
            Geom::Shape { xform, shape } => shape.inside(self.xforms[*xform as usize].point_to_object(p)),
            Geom::Csg(i) => self.csgs[*i as usize].inside(p),
        }
    }

    /// The world-space bounding box; `None` for unbounded instances.
    pub fn bounds(&self, inst: &Instance) -> Option<Aabb> {
        match &inst.geom {
            Geom::Sphere { centre, radius } => Some(Aabb::new(*centre - *radius, *centre + *radius)),
            Geom::Shape { xform, shape } => {
                let world_from_object = self.xforms[*xform as usize].to_affine().inverse();
                shape.local_bounds().map(|b| b.transformed(&world_from_object))
            }
            Geom::Csg(i) => self.csgs[*i as usize].bounds(),
        }
    }
}

/// The surface coordinates of the hit `h` of the object-space ray `local` on `shape`, for
/// `uv_mapping`: the shape's own, or as in POV-Ray the world point's x and y for shapes
/// without them.
pub(crate) fn hit_uv(shape: &Shape, local: &Ray, h: &LocalHit, world: DVec3) -> DVec2 {
    shape.surface_uv(local, h).unwrap_or(world.truncate())
}

/// [`hit_uv`] for a crossing, which carries no coordinates: a shape whose coordinates
/// are its own (a mesh's, a patch's) is hit again at the crossing's distance for them.
pub(crate) fn crossing_uv(shape: &Shape, local: &Ray, c: &Crossing, world: DVec3) -> DVec2 {
    let own = if shape.carries_uv() { hit_again(shape, local, c.t) } else { None };
    hit_uv(shape, local, &own.unwrap_or(LocalHit::new(c.t, c.normal)), world)
}

/// The object-space hit of `local` on `shape` at the distance `t` already found.
pub(crate) fn hit_again(shape: &Shape, local: &Ray, t: f64) -> Option<LocalHit> {
    let slack = 1e-9 * t.abs().max(1.0);
    shape.intersect(local, Interval::new(t - slack, t + slack))
}

/// The roots of |origin + t dir - centre|^2 = r^2.
#[inline]
fn sphere_roots(ray: &Ray, centre: DVec3, radius: f64) -> Option<(f64, f64)> {
    let o = ray.origin - centre;
    let d = ray.dir;
    solve_quadratic(d.length_squared(), o.dot(d), o.length_squared() - radius * radius)
}

/// The hit of `ray` on the plane through `x`, from the ray's object-space heights alone.
#[inline]
fn plane_hit(x: &Xform, ray: &Ray, range: Interval) -> Option<super::LocalHit> {
    let (oy, dy) = x.heights_to_object(ray);
    super::plane::intersect_heights(oy, dy, range)
}

#[cfg(test)]
mod tests {
    use glam::{DAffine3, DQuat};

    use super::*;

    /// The plane tests that use heights alone agree with the full hit, ray by ray, for a
    /// tilted, moved plane and rays from all sides, including ones parallel to it.
    #[test]
    fn crossing_a_plane_agrees_with_its_nearest_hit() {
        let world_from_object = DAffine3::from_rotation_translation(
            DQuat::from_euler(glam::EulerRot::XYZ, 0.3, -0.7, 0.2),
            DVec3::new(1.0, -2.0, 0.5),
        );
        let store = ShapeStore { xforms: vec![Xform::new(&world_from_object.inverse())], csgs: Vec::new() };
        let plane = Instance {
            geom: Geom::Shape { xform: 0, shape: Shape::Plane },
            material: 0,
            medium: 0,
            no_shadow: false,
            no_image: false,
            no_reflection: false,
            uv_mapped: false,
        };
        let mut seed = 11u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 8.0 - 4.0
        };
        let (mut crossing, mut missing) = (0, 0);
        for k in 0..2000 {
            let origin = DVec3::new(next(), next(), next());
            let dir = if k % 100 == 0 {
                world_from_object.transform_vector3(DVec3::X)
            } else {
                DVec3::new(next(), next(), next())
            };
            let ray = Ray::new(origin, dir);
            let range = Interval::new(Interval::EPSILON, next().abs() + 0.5);
            // The general path: the whole ray carried into object space.
            let hit = Shape::Plane.intersect(&store.xforms[0].ray_to_object(&ray), range).is_some();
            assert_eq!(store.crosses_plane(0, &ray, range), hit, "ray {origin} {dir}");
            assert_eq!(store.nearest(&plane, &ray, range).is_some(), hit, "ray {origin} {dir}");
            if hit { crossing += 1 } else { missing += 1 }
        }
        assert!(crossing > 100 && missing > 100, "{crossing} crossing, {missing} missing");
    }
}
