//! `blob { threshold T  sphere { <c>, r, s }  cylinder { <a>, <b>, r, s } ... }`: the
//! surface where a sum of density fields equals the threshold.
//!
//! Each component contributes POV-Ray's density `s (1 - (d / r)^2)^2` within its radius
//! `r` and nothing outside, where `d` is the distance to its centre (a sphere) or to its
//! axis segment (a cylinder, whose field has hemispherical ends). Strengths may be
//! negative. A component may carry its own transform, applied to its field.
//!
//! Along a ray, `d^2` is a quadratic in `t` in each stretch where the same part of a
//! component is nearest, so between the boundaries of all components the sum of the
//! fields minus the threshold is a quartic. Each stretch is solved with the polynomial
//! solver of [`super::solve`]; the field and its slope are continuous across the
//! boundaries, so no crossing is lost or doubled at a seam. Inside is where the density
//! exceeds the threshold; the outward normal is minus the field's gradient.

use glam::{DAffine3, DMat3, DVec3};

use super::crossing::{Crossing, Param, ShapeParamError, check_finite, check_finite_vecs, clip_to_box, sort_from};
use super::solve::{SmallRoots, roots_in};
use super::{Aabb, Interval, Ray, solve_quadratic};

/// The shape of one component's field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Field {
    /// Around a centre.
    Sphere { centre: DVec3 },
    /// Around the segment from `a` to `b`, with hemispherical ends.
    Cylinder { a: DVec3, b: DVec3 },
}

/// One component: its field, radius and strength, and where it sits in the blob.
#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    pub field: Field,
    pub radius: f64,
    pub strength: f64,
    /// From the blob's space into the component's (the inverse of its transform).
    local_from_blob: DAffine3,
    /// Its 3x3 part, transposed: carries a gradient back to the blob's space.
    gradient_to_blob: DMat3,
    bounds: Aabb,
}

impl Component {
    /// A component with its transform (`blob_from_local`, identity when none was
    /// written). The radius must be positive and everything finite; a cylinder needs
    /// two different ends.
    pub fn new(
        field: Field,
        radius: f64,
        strength: f64,
        blob_from_local: DAffine3,
    ) -> Result<Component, ShapeParamError> {
        check_finite(&[(Param::Named("radius"), radius), (Param::Named("strength"), strength)])?;
        match field {
            Field::Sphere { centre } => check_finite_vecs(&[(Param::Named("centre"), centre)])?,
            Field::Cylinder { a, b } => {
                check_finite_vecs(&[(Param::Named("base point"), a), (Param::Named("cap point"), b)])?;
                if a == b {
                    return Err(ShapeParamError::ZeroVector { param: Param::Named("axis") });
                }
            }
        }
        if radius <= 0.0 {
            return Err(ShapeParamError::NotPositive { param: Param::Named("radius"), value: radius });
        }
        let local_from_blob = blob_from_local.inverse();
        let r = DVec3::splat(radius);
        let local = match field {
            Field::Sphere { centre } => Aabb::new(centre - r, centre + r),
            Field::Cylinder { a, b } => Aabb::new(a.min(b) - r, a.max(b) + r),
        };
        Ok(Component {
            field,
            radius,
            strength,
            gradient_to_blob: local_from_blob.matrix3.transpose(),
            local_from_blob,
            bounds: local.transformed(&blob_from_local),
        })
    }

    /// The density and its gradient (in the blob's space) at a blob-space point.
    fn density(&self, p: DVec3) -> (f64, DVec3) {
        let q = self.local_from_blob.transform_point3(p);
        let nearest = match self.field {
            Field::Sphere { centre } => centre,
            Field::Cylinder { a, b } => {
                let axis = b - a;
                let h = ((q - a).dot(axis) / axis.length_squared()).clamp(0.0, 1.0);
                a + h * axis
            }
        };
        let off = q - nearest;
        let r2 = self.radius * self.radius;
        let k = 1.0 - off.length_squared() / r2;
        if k <= 0.0 {
            return (0.0, DVec3::ZERO);
        }
        let grad_local = off * (-4.0 * self.strength * k / r2);
        (self.strength * k * k, self.gradient_to_blob * grad_local)
    }

    /// The stretches of `origin + s dir` (blob space) where this component's field is
    /// one quadratic `q(s) = 1 - d^2 / r^2`, and that quadratic, appended to `out`.
    fn pieces(&self, origin: DVec3, dir: DVec3, out: &mut Vec<Piece>) {
        let o = self.local_from_blob.transform_point3(origin);
        let d = self.local_from_blob.transform_vector3(dir);
        let r2 = self.radius * self.radius;
        let mut push = |span: Option<(f64, f64)>, q: [f64; 3]| {
            if let Some((lo, hi)) = span.filter(|(lo, hi)| lo < hi) {
                out.push(Piece { lo, hi, q, strength: self.strength });
            }
        };
        match self.field {
            Field::Sphere { centre } => {
                let (span, q) = ball(o - centre, d, r2);
                push(span, q);
            }
            Field::Cylinder { a, b } => {
                let axis = b - a;
                let len = axis.length();
                let u = axis / len;
                let w = o - a;
                let (h0, h1) = (w.dot(u), d.dot(u));
                // Where the nearest point of the segment is its base, its inside, its cap.
                let (before, slab, after) = if h1 == 0.0 {
                    let at = |inside: bool| inside.then_some((f64::NEG_INFINITY, f64::INFINITY));
                    (at(h0 < 0.0), at((0.0..=len).contains(&h0)), at(h0 > len))
                } else {
                    let (s0, s1) = (-h0 / h1, (len - h0) / h1);
                    let (first, last) = if h1 > 0.0 { (s0, s1) } else { (s1, s0) };
                    let (neg, pos) = ((f64::NEG_INFINITY, first), (last, f64::INFINITY));
                    let (before, after) = if h1 > 0.0 { (neg, pos) } else { (pos, neg) };
                    (Some(before), Some((first, last)), Some(after))
                };
                let (base, qa) = ball(w, d, r2);
                push(clip(base, before), qa);
                let (cap, qb) = ball(o - b, d, r2);
                push(clip(cap, after), qb);
                // The perpendicular distance: |w + s d|^2 - h(s)^2.
                let aa = d.length_squared() - h1 * h1;
                let half_b = w.dot(d) - h0 * h1;
                let c = w.length_squared() - h0 * h0;
                let q = [-aa / r2, -2.0 * half_b / r2, 1.0 - c / r2];
                let tube = if aa <= 1e-15 * d.length_squared() {
                    (c < r2).then_some((f64::NEG_INFINITY, f64::INFINITY))
                } else {
                    solve_quadratic(aa, half_b, c - r2)
                };
                push(clip(tube, slab), q);
            }
        }
    }
}

/// Where `w + s d` is within `sqrt(r2)` of the origin, and `1 - |w + s d|^2 / r2`.
fn ball(w: DVec3, d: DVec3, r2: f64) -> (Option<(f64, f64)>, [f64; 3]) {
    let (a, half_b, c) = (d.length_squared(), w.dot(d), w.length_squared());
    (solve_quadratic(a, half_b, c - r2), [-a / r2, -2.0 * half_b / r2, 1.0 - c / r2])
}

fn clip(a: Option<(f64, f64)>, b: Option<(f64, f64)>) -> Option<(f64, f64)> {
    let ((a0, a1), (b0, b1)) = (a?, b?);
    let (lo, hi) = (a0.max(b0), a1.min(b1));
    (lo < hi).then_some((lo, hi))
}

/// A stretch of the ray where one component's field is `strength * q(s)^2`.
#[derive(Clone, Copy, Debug)]
struct Piece {
    lo: f64,
    hi: f64,
    /// q2, q1, q0.
    q: [f64; 3],
    strength: f64,
}

/// A blob in its own space (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Blob {
    pub threshold: f64,
    pub components: Vec<Component>,
    /// POV-Ray's `sturm` picks a more careful solver; ours is always the careful one,
    /// so the flag is kept only to say what was written.
    pub sturm: bool,
    bounds: Aabb,
}

impl Blob {
    /// The threshold must be positive (outside every component the density is 0, so a
    /// threshold of 0 or less would fill all space); at least one component is needed.
    pub fn new(threshold: f64, components: Vec<Component>, sturm: bool) -> Result<Blob, ShapeParamError> {
        check_finite(&[(Param::Named("threshold"), threshold)])?;
        if threshold <= 0.0 {
            return Err(ShapeParamError::NotPositive { param: Param::Named("threshold"), value: threshold });
        }
        // Only components that add density can hold the surface.
        let bounds = components
            .iter()
            .filter(|c| c.strength > 0.0)
            .map(|c| c.bounds)
            .reduce(Aabb::union)
            .unwrap_or(Aabb::new(DVec3::ZERO, DVec3::ZERO));
        Ok(Blob { threshold, components, sturm, bounds })
    }

    /// Whether any component can reach the threshold: otherwise there is no surface.
    fn has_surface(&self) -> bool {
        self.components.iter().any(|c| c.strength > 0.0)
    }

    /// The density and its gradient at `p`.
    pub fn density(&self, p: DVec3) -> (f64, DVec3) {
        self.components.iter().fold((0.0, DVec3::ZERO), |(v, g), c| {
            let (cv, cg) = c.density(p);
            (v + cv, g + cg)
        })
    }

    /// How much each component adds to the field at `p`, in absolute value: the
    /// weights of the components' textures there (before normalising).
    pub fn contributions(&self, p: DVec3) -> impl Iterator<Item = f64> + '_ {
        self.components.iter().map(move |c| c.density(p).0.abs())
    }

    /// Every crossing within `range`, ascending, appended to `out`.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let start = out.len();
        if !self.has_surface() {
            return;
        }
        let Some((t0, t1)) = clip_to_box(ray, &self.bounds, range) else { return };
        // Expand about the middle of the span, where the ray is near the blob.
        let mid = 0.5 * (t0 + t1);
        let origin = ray.at(mid);
        let mut pieces = Vec::with_capacity(2 * self.components.len());
        for c in &self.components {
            c.pieces(origin, ray.dir, &mut pieces);
        }
        let mut cuts: Vec<f64> = pieces.iter().flat_map(|p| [p.lo, p.hi]).filter(|s| s.is_finite()).collect();
        cuts.sort_unstable_by(f64::total_cmp);
        cuts.dedup();
        let mut roots = SmallRoots::new();
        for w in cuts.windows(2) {
            let (lo, hi) = (w[0], w[1]);
            let centre = 0.5 * (lo + hi);
            let mut poly = [0.0, 0.0, 0.0, 0.0, -self.threshold];
            let mut any_positive = false;
            for p in pieces.iter().filter(|p| p.lo <= centre && centre < p.hi) {
                let [a, b, c] = p.q;
                let s = p.strength;
                poly[0] += s * a * a;
                poly[1] += s * 2.0 * a * b;
                poly[2] += s * (b * b + 2.0 * a * c);
                poly[3] += s * 2.0 * b * c;
                poly[4] += s * c * c;
                any_positive |= s > 0.0;
            }
            if !any_positive {
                continue;
            }
            roots_in(&poly, lo, hi, &mut roots);
            for &s in roots.as_slice().iter().filter(|&&s| s < hi) {
                let t = mid + s;
                if range.surrounds(t) {
                    let (_, grad) = self.density(origin + s * ray.dir);
                    let normal = if grad == DVec3::ZERO { -ray.dir } else { -grad };
                    out.push(Crossing { t, normal });
                }
            }
        }
        sort_from(out, start);
    }

    /// POV-Ray's inside: the density exceeds the threshold.
    pub fn inside(&self, p: DVec3) -> bool {
        self.density(p).0 > self.threshold
    }

    /// The union of the bounds of the components that add density.
    pub fn bounds(&self) -> Option<Aabb> {
        Some(self.bounds)
    }
}

#[cfg(test)]
mod tests;
