use glam::{DAffine3, DMat3, DVec3};

use super::Ray;

/// `object_from_world`, double precision, as three rows of an affine map.
///
/// The normal matrix (the inverse transpose of `world_from_object`) is the transpose of
/// this matrix's linear part, so it needs no storage of its own:
/// [`Self::normal_to_world`] multiplies by the transpose directly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Xform {
    rows: [[f64; 4]; 3],
}

impl Xform {
    pub fn new(object_from_world: &DAffine3) -> Xform {
        let m = object_from_world;
        let r = |i: usize| [m.matrix3.x_axis[i], m.matrix3.y_axis[i], m.matrix3.z_axis[i], m.translation[i]];
        Xform { rows: [r(0), r(1), r(2)] }
    }

    #[inline]
    fn row(&self, i: usize) -> (DVec3, f64) {
        let r = &self.rows[i];
        (DVec3::new(r[0], r[1], r[2]), r[3])
    }

    /// The ray in object space; `t` is unchanged because the direction is not normalised.
    #[inline]
    pub fn ray_to_object(&self, ray: &Ray) -> Ray {
        let (r0, t0) = self.row(0);
        let (r1, t1) = self.row(1);
        let (r2, t2) = self.row(2);
        let (o, d) = (ray.origin, ray.dir);
        Ray {
            origin: DVec3::new(r0.dot(o) + t0, r1.dot(o) + t1, r2.dot(o) + t2),
            dir: DVec3::new(r0.dot(d), r1.dot(d), r2.dot(d)),
        }
    }

    /// The object-space heights (y) of the ray's origin and direction: the parts of
    /// [`Xform::ray_to_object`] a plane needs, computed exactly as it computes them.
    #[inline]
    pub fn heights_to_object(&self, ray: &Ray) -> (f64, f64) {
        let (r1, t1) = self.row(1);
        (r1.dot(ray.origin) + t1, r1.dot(ray.dir))
    }

    /// A world-space point in object space.
    #[inline]
    pub fn point_to_object(&self, p: DVec3) -> DVec3 {
        let (r0, t0) = self.row(0);
        let (r1, t1) = self.row(1);
        let (r2, t2) = self.row(2);
        DVec3::new(r0.dot(p) + t0, r1.dot(p) + t1, r2.dot(p) + t2)
    }

    /// An object-space normal in world space (not normalised).
    #[inline]
    pub fn normal_to_world(&self, n: DVec3) -> DVec3 {
        let (r0, _) = self.row(0);
        let (r1, _) = self.row(1);
        let (r2, _) = self.row(2);
        r0 * n.x + r1 * n.y + r2 * n.z
    }

    pub fn to_affine(&self) -> DAffine3 {
        let (r0, t0) = self.row(0);
        let (r1, t1) = self.row(1);
        let (r2, t2) = self.row(2);
        DAffine3 { matrix3: DMat3::from_cols(r0, r1, r2).transpose(), translation: DVec3::new(t0, t1, t2) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_round_trip_and_transpose_gives_the_normal_matrix() {
        let world_from_object = DAffine3::from_scale_rotation_translation(
            DVec3::new(2.0, 0.5, 1.0),
            glam::DQuat::from_rotation_y(0.3),
            DVec3::new(1.0, 2.0, 3.0),
        );
        let inv = world_from_object.inverse();
        let packed = Xform::new(&inv);
        assert!(packed.to_affine().abs_diff_eq(inv, 1e-15));
        let n = DVec3::new(0.3, -0.2, 0.9);
        let expected = inv.matrix3.transpose() * n;
        assert!(packed.normal_to_world(n).abs_diff_eq(expected, 1e-15));
        let p = DVec3::new(-4.0, 0.25, 7.0);
        assert!(packed.point_to_object(p).abs_diff_eq(inv.transform_point3(p), 1e-15));
    }
}
