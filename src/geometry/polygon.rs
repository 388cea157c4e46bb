//! `polygon { N, P1, P2, ..., PN }`: a flat shape made of closed sub-polygons, filled by
//! the even-odd rule (where an even number of sub-polygons overlap there is a hole). The
//! points are the shape's data, so its object space is the written space; it has no
//! inside.
//!
//! POV-Ray's rules, from its manual and confirmed by rendering: 2D points are promoted to
//! z = 0 (by the evaluator, before they get here); a point equal to the first point of
//! the current sub-polygon closes it and the next point starts a new one; an unclosed
//! last sub-polygon is closed with a warning ([`Polygon::auto_closed`] tells the
//! evaluator to warn); fewer than 3 points is an error. The manual says points off the
//! common plane are an error; POV-Ray 3.7 in fact draws nothing for such a polygon
//! (measured: a point 1e-10 off a unit square still draws, 1e-9 off draws nothing). Here
//! a point farther than 1e-9 of the polygon's size from the plane is an error.
//!
//! Canonical form: the plane through the first point with unit normal `normal`, and the
//! edges in that plane's 2D frame (`u`, `v`); a hit is inside when a half-line from it
//! crosses an odd number of edges.

use glam::{DVec2, DVec3};

use super::crossing::{Crossing, Param, ShapeParamError, check_finite_vecs};
use super::triangle::corner_bounds;
use super::{Aabb, Interval, Ray};

/// How far off the plane a point may be, over the polygon's extent.
const PLANE_TOLERANCE: f64 = 1e-9;

/// A polygon in its plane (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    /// The first point: the origin of the 2D frame.
    pub origin: DVec3,
    /// Unit normal of the plane; `u` x `v`.
    pub normal: DVec3,
    /// Unit axes of the 2D frame in the plane.
    pub u: DVec3,
    pub v: DVec3,
    /// Every edge of every sub-polygon, in frame coordinates.
    pub edges: Vec<[DVec2; 2]>,
    pub bounds: Aabb,
    /// The last sub-polygon was not closed by repeating its first point and has been
    /// closed here; POV-Ray warns "Polygon not closed. Closing it."
    pub auto_closed: bool,
}

impl Polygon {
    /// Builds the polygon from its points in order, checking them (see the module docs).
    pub fn new(points: &[DVec3]) -> Result<Polygon, ShapeParamError> {
        if points.len() < 3 {
            return Err(ShapeParamError::TooFewPoints { found: points.len() });
        }
        for (i, &p) in points.iter().enumerate() {
            check_finite_vecs(&[(Param::Point(i), p)])?;
        }
        let (origin, normal, u) = plane_of(points)?;
        let extent = points.iter().map(|&p| (p - origin).length()).fold(0.0, f64::max);
        for (i, &p) in points.iter().enumerate() {
            let distance = (p - origin).dot(normal).abs();
            if distance > PLANE_TOLERANCE * extent {
                return Err(ShapeParamError::PointOffPlane { param: Param::Point(i), distance });
            }
        }
        let v = normal.cross(u);
        let to_2d = |p: DVec3| DVec2::new((p - origin).dot(u), (p - origin).dot(v));
        let (edges, auto_closed) = sub_polygon_edges(points, to_2d);
        Ok(Polygon { origin, normal, u, v, edges, bounds: corner_bounds(points), auto_closed })
    }

    /// The crossing, if the ray meets the filled area within `range`.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Crossing>) {
        let along = ray.dir.dot(self.normal);
        if along == 0.0 {
            return;
        }
        let t = (self.origin - ray.origin).dot(self.normal) / along;
        if !range.surrounds(t) {
            return;
        }
        let q = ray.at(t) - self.origin;
        if self.covers(DVec2::new(q.dot(self.u), q.dot(self.v))) {
            out.push(Crossing { t, normal: self.normal });
        }
    }

    /// Even-odd rule: the half-line from `q` towards +u crosses an odd number of edges.
    /// Each edge counts its lower end and not its upper one, so a vertex on the line is
    /// counted once.
    pub fn covers(&self, q: DVec2) -> bool {
        let mut odd = false;
        for &[a, b] in &self.edges {
            if (a.y > q.y) != (b.y > q.y) {
                let x = a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y);
                if x > q.x {
                    odd = !odd;
                }
            }
        }
        odd
    }

    /// A polygon has no inside.
    pub fn inside(&self, _p: DVec3) -> bool {
        false
    }

    /// The box around the points (of zero thickness across a polygon square to an axis).
    pub fn bounds(&self) -> Option<Aabb> {
        Some(self.bounds)
    }
}

/// The first point, the unit normal, and a unit in-plane axis, from the first points
/// as written: the first point, the next one clearly apart from it, and the next one
/// clearly off the line through both ("clearly": by a thousandth of the polygon's
/// size), so a mistyped later point is the one reported off the plane.
fn plane_of(points: &[DVec3]) -> Result<(DVec3, DVec3, DVec3), ShapeParamError> {
    let origin = points[0];
    let extent = points.iter().map(|&p| (p - origin).length()).fold(0.0, f64::max);
    let second = points.iter().find(|&&p| (p - origin).length() > 1e-3 * extent);
    let axis = second.and_then(|&p| (p - origin).try_normalize()).ok_or(ShapeParamError::CollinearPolygon)?;
    // Off the line by more than a millionth of the way to it (a sine of the angle), so that
    // long thin outlines (a 2 by 20000 rectangle) have a plane too.
    let third =
        points.iter().map(|&p| (axis.cross(p - origin), (p - origin).length())).find(|(c, d)| c.length() > 1e-6 * d);
    let third = third.map(|(c, _)| c);
    let normal = third.and_then(|c| c.try_normalize()).ok_or(ShapeParamError::CollinearPolygon)?;
    Ok((origin, normal, axis))
}

/// Splits the points into sub-polygons by POV-Ray's rule and returns every edge in 2D,
/// with whether the last sub-polygon had to be closed.
fn sub_polygon_edges(points: &[DVec3], to_2d: impl Fn(DVec3) -> DVec2) -> (Vec<[DVec2; 2]>, bool) {
    let mut edges = Vec::with_capacity(points.len());
    let mut first = 0;
    let mut i = 1;
    while i < points.len() {
        edges.push([to_2d(points[i - 1]), to_2d(points[i])]);
        if points[i] == points[first] {
            // Closed: the next point, if any, starts the next sub-polygon.
            first = i + 1;
            i += 2;
        } else {
            i += 1;
        }
    }
    let open = first < points.len();
    if open && first < points.len() - 1 {
        edges.push([to_2d(points[points.len() - 1]), to_2d(points[first])]);
    }
    (edges, open)
}

#[cfg(test)]
mod tests;
