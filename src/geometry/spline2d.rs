//! Piecewise cubic curves in a plane, shared by `lathe` (the profile, in (r, y)) and
//! `prism` (the outline, in (x, z)).
//!
//! Each segment is `p(s) = A s^3 + B s^2 + C s + D` for s in [0, 1], with POV-Ray's
//! interpolation rules (from its manual): a linear spline joins consecutive points; a
//! quadratic spline runs from P[i+1] to P[i+2] with the slope at its start set by P[i]
//! (`B = (P[i] - 2 P[i+1] + P[i+2]) / 2`, `C = (P[i+2] - P[i]) / 2`); a cubic spline is the
//! Catmull-Rom curve from P[i+1] to P[i+2], P[i] and P[i+3] setting the slopes; a Bezier
//! spline takes four points per segment, two ends and two control points.

use glam::DVec2;

use super::solve::{SmallRoots, roots_in};

/// How a curve's points are interpolated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SplineKind {
    #[default]
    Linear,
    Quadratic,
    Cubic,
    Bezier,
}

impl SplineKind {
    /// The degree of each segment's polynomials.
    pub fn degree(self) -> usize {
        match self {
            SplineKind::Linear => 1,
            SplineKind::Quadratic => 2,
            SplineKind::Cubic | SplineKind::Bezier => 3,
        }
    }

    /// The keyword that selects it.
    pub fn keyword(self) -> &'static str {
        match self {
            SplineKind::Linear => "linear_spline",
            SplineKind::Quadratic => "quadratic_spline",
            SplineKind::Cubic => "cubic_spline",
            SplineKind::Bezier => "bezier_spline",
        }
    }
}

/// One cubic piece of a curve, with the box around it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    pub a: DVec2,
    pub b: DVec2,
    pub c: DVec2,
    pub d: DVec2,
    pub min: DVec2,
    pub max: DVec2,
}

impl Segment {
    /// The segment with these coefficients; its box comes from its ends and the zeros of
    /// its derivative.
    pub fn new(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> Segment {
        let mut s = Segment { a, b, c, d, min: DVec2::ZERO, max: DVec2::ZERO };
        let (p0, p1) = (s.at(0.0), s.at(1.0));
        let (mut min, mut max) = (p0.min(p1), p0.max(p1));
        let mut roots = SmallRoots::new();
        for axis in 0..2 {
            roots_in(&[3.0 * a[axis], 2.0 * b[axis], c[axis]], 0.0, 1.0, &mut roots);
            for &r in roots.as_slice() {
                let v = s.at(r)[axis];
                min[axis] = min[axis].min(v);
                max[axis] = max[axis].max(v);
            }
        }
        s.min = min;
        s.max = max;
        s
    }

    pub fn linear(p0: DVec2, p1: DVec2) -> Segment {
        Segment::new(DVec2::ZERO, DVec2::ZERO, p1 - p0, p0)
    }

    pub fn quadratic(p0: DVec2, p1: DVec2, p2: DVec2) -> Segment {
        Segment::new(DVec2::ZERO, 0.5 * p0 - p1 + 0.5 * p2, 0.5 * (p2 - p0), p1)
    }

    pub fn cubic(p0: DVec2, p1: DVec2, p2: DVec2, p3: DVec2) -> Segment {
        Segment::new(
            -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3,
            p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3,
            0.5 * (p2 - p0),
            p1,
        )
    }

    pub fn bezier(p0: DVec2, p1: DVec2, p2: DVec2, p3: DVec2) -> Segment {
        Segment::new(p3 - 3.0 * p2 + 3.0 * p1 - p0, 3.0 * p2 - 6.0 * p1 + 3.0 * p0, 3.0 * (p1 - p0), p0)
    }

    /// The point at parameter `s`.
    pub fn at(&self, s: f64) -> DVec2 {
        ((self.a * s + self.b) * s + self.c) * s + self.d
    }

    /// The derivative at parameter `s`.
    pub fn tangent(&self, s: f64) -> DVec2 {
        (3.0 * self.a * s + 2.0 * self.b) * s + self.c
    }

    /// One coordinate's polynomial, highest power first.
    pub fn poly(&self, axis: usize) -> [f64; 4] {
        [self.a[axis], self.b[axis], self.c[axis], self.d[axis]]
    }

    /// The parameters in [0, 1] where coordinate `axis` equals `value`.
    pub fn solve_axis(&self, axis: usize, value: f64, out: &mut SmallRoots) {
        let [a, b, c, d] = self.poly(axis);
        roots_in(&[a, b, c, d - value], 0.0, 1.0, out);
    }
}

/// The box around some segments.
pub fn bounds_of(segs: &[Segment]) -> (DVec2, DVec2) {
    let mut min = DVec2::splat(f64::INFINITY);
    let mut max = DVec2::splat(f64::NEG_INFINITY);
    for s in segs {
        min = min.min(s.min);
        max = max.max(s.max);
    }
    (min, max)
}

/// Polynomial product, lowest power first.
pub fn mul(a: &[f64], b: &[f64]) -> [f64; 8] {
    let mut out = [0.0; 8];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            if i + j < 8 {
                out[i + j] += x * y;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_interpolating_splines_pass_through_their_points() {
        let p = [DVec2::new(0.0, 0.0), DVec2::new(1.0, 2.0), DVec2::new(3.0, 1.0), DVec2::new(4.0, 5.0)];
        let q = Segment::quadratic(p[0], p[1], p[2]);
        assert_eq!((q.at(0.0), q.at(1.0)), (p[1], p[2]));
        let c = Segment::cubic(p[0], p[1], p[2], p[3]);
        assert!((c.at(0.0) - p[1]).length() < 1e-15 && (c.at(1.0) - p[2]).length() < 1e-15);
        // Catmull-Rom: the slope at each end is half the chord of its neighbours.
        assert!((c.tangent(0.0) - 0.5 * (p[2] - p[0])).length() < 1e-15);
        assert!((c.tangent(1.0) - 0.5 * (p[3] - p[1])).length() < 1e-14);
        let b = Segment::bezier(p[0], p[1], p[2], p[3]);
        assert!((b.at(0.0) - p[0]).length() < 1e-15 && (b.at(1.0) - p[3]).length() < 1e-14);
        assert!((b.tangent(0.0) - 3.0 * (p[1] - p[0])).length() < 1e-14);
    }

    #[test]
    fn the_box_holds_the_bulge() {
        // A parabola from (0,0) to (1,0) through (0.5, 0.5) bulges above its ends.
        let s = Segment::bezier(DVec2::ZERO, DVec2::new(0.0, 2.0 / 3.0), DVec2::new(1.0, 2.0 / 3.0), DVec2::X);
        assert!((s.max.y - 0.5).abs() < 1e-12, "{s:?}");
        assert_eq!(s.min.y, 0.0);
    }
}
