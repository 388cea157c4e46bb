//! Warps: geometric remappings of the point before a pattern sees it.
//!
//! ```pov
//! warp { turbulence <0.5, 0.5, 0> octaves 3 }
//! warp { repeat x*2 offset z*0.05 flip x }
//! warp { black_hole <0, 0, 0>, 1 strength 1 falloff 2 inverse repeat <2, 2, 0> turbulence 0.2 }
//! warp { cylindrical orientation y dist_exp 1 }   // spherical, toroidal (major_radius), cubic
//! warp { planar z, 0 }
//! ```
//!
//! Every formula here was measured with POV-Ray 3.7 by reading back the warped coordinates
//! (see `tools/pattern-probe/README.md`). A pattern's warps and transformations form one list,
//! applied to the point from the last written to the first: that is what
//! [`super::spec::PatternSpec`] does with [`Warp::apply`].

use std::f64::consts::TAU;

use glam::{DAffine3, DVec3};

use super::noise::splitmix;
use super::turbulence::Turbulence;

/// One entry of a pattern's warp-and-transform list.
#[derive(Clone, Debug, PartialEq)]
pub enum Warp {
    /// A transformation written in the pattern (`scale`, `rotate`, ...), stored as its inverse:
    /// the map from the enclosing space into the pattern's.
    Transform(DAffine3),
    /// `warp { turbulence ... }`: `p + amount * DTurbulence(p)`.
    Turbulence(Turbulence),
    /// `warp { repeat ... }`.
    Repeat(Repeat),
    /// `warp { black_hole ... }`.
    BlackHole(BlackHole),
    /// `warp { cylindrical | spherical | toroidal | cubic ... }`.
    Mapping(Mapping),
    /// `warp { planar [normal, distance] }`: the pattern of a plane, extruded along z.
    Planar {
        /// Normal of the source plane (default z). Any non-zero vector; zero means z.
        normal: DVec3,
        /// Distance of the plane along the normal (default 0). Any finite value.
        distance: f64,
    },
}

impl Warp {
    /// The warped point.
    pub fn apply(&self, p: DVec3) -> DVec3 {
        match self {
            Warp::Transform(m) => m.transform_point3(p),
            Warp::Turbulence(t) => t.displace(p),
            Warp::Repeat(r) => r.apply(p),
            Warp::BlackHole(b) => b.apply(p),
            Warp::Mapping(m) => m.apply(p),
            Warp::Planar { normal, distance } => planar(p, *normal, *distance),
        }
    }
}

/// `repeat V offset O flip F`: copies of the slab `0 <= p.axis < |V|` side by side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Repeat {
    /// The direction and width; only its largest component counts (POV-Ray requires the other
    /// two to be 0). A zero vector leaves the point alone.
    pub direction: DVec3,
    /// Added once per copy: copy `n` is shifted by `n * offset`. Any finite vector.
    pub offset: DVec3,
    /// Which axes to mirror in every other copy (non-zero components mean yes).
    pub flip: DVec3,
}

impl Repeat {
    /// Measured: copy `n = floor(p.axis / width)` maps to the first slab; in odd copies each
    /// flipped axis is negated (the repeat axis as `width - local`); then `n * offset` is added.
    pub fn apply(&self, p: DVec3) -> DVec3 {
        let axis = self.direction.abs().max_position();
        let width = self.direction[axis].abs();
        if width == 0.0 || !width.is_finite() {
            return p;
        }
        let copy = (p[axis] / width).floor();
        let mut q = p;
        q[axis] -= copy * width;
        if copy.rem_euclid(2.0) == 1.0 {
            for i in 0..3 {
                if self.flip[i] != 0.0 {
                    q[i] = if i == axis { width - q[i] } else { -q[i] };
                }
            }
        }
        q + copy * self.offset
    }
}

/// `black_hole C, R strength S falloff F [inverse] [repeat V] [turbulence T]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlackHole {
    /// The centre (with `repeat`, the offset of the centre inside each block).
    pub center: DVec3,
    /// Radius of influence; points at or beyond it are untouched. Must be > 0 to have an effect.
    pub radius: f64,
    /// Multiplies the force (default 1). Any finite value.
    pub strength: f64,
    /// Exponent of the closeness (default 2). Any finite value.
    pub falloff: f64,
    /// Push points towards the centre instead of away from it.
    pub inverse: bool,
    /// Block size for repeated holes; a zero component does not repeat along that axis.
    pub repeat: DVec3,
    /// Random jitter of each repeated hole's centre, up to this much per axis (our own hash).
    pub turbulence: DVec3,
}

impl BlackHole {
    /// Measured: with closeness `c = 1 - |d| / R`, the force is `min(1, strength * c^falloff)`
    /// and the point moves by `force * d` away from the centre (towards it when `inverse`).
    /// The apparent pattern is thus sucked in, as the manual says.
    pub fn apply(&self, p: DVec3) -> DVec3 {
        let d = p - self.hole_center(p);
        let len = d.length();
        if len.partial_cmp(&self.radius) != Some(std::cmp::Ordering::Less) || len == 0.0 {
            return p;
        }
        let closeness = 1.0 - len / self.radius;
        let force = (self.strength * closeness.powf(self.falloff)).min(1.0);
        if self.inverse { p - d * force } else { p + d * force }
    }

    /// The centre of the hole that governs `p`.
    fn hole_center(&self, p: DVec3) -> DVec3 {
        if self.repeat == DVec3::ZERO {
            return self.center;
        }
        let mut block = DVec3::ZERO;
        for i in 0..3 {
            if self.repeat[i] != 0.0 {
                block[i] = (p[i] / self.repeat[i]).floor();
            }
        }
        self.center + block * self.repeat + self.turbulence * block_jitter(block)
    }
}

/// A per-block random vector in [0, 1)^3 from our own hash.
fn block_jitter(block: DVec3) -> DVec3 {
    let key = (block.x as i64 as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15)
        ^ (block.y as i64 as u64).wrapping_mul(0xc2b2_ae3d_27d4_eb4f)
        ^ (block.z as i64 as u64).wrapping_mul(0x1656_67b1_9e37_79f9);
    let unit = |k: u64| (splitmix(key ^ k) >> 11) as f64 / (1u64 << 53) as f64;
    DVec3::new(unit(1), unit(2), unit(3))
}

/// The mapping warps, which turn a point into the (u, v, depth) of an image map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mapping {
    /// Which surface to map from.
    pub kind: MappingKind,
    /// The axis of the mapping (default z); any non-zero vector (zero acts as z). See `orient`
    /// for the measured (and odd) way it acts.
    pub orientation: DVec3,
    /// Scales u (and v for spherical and toroidal) by `distance^dist_exp` (default 0).
    pub dist_exp: f64,
    /// Toroidal only: the torus's major radius (default 1).
    pub major_radius: f64,
}

/// The surfaces of [`Mapping`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MappingKind {
    /// `cylindrical`: u = angle about y, v = y, depth = distance from the y axis.
    Cylindrical,
    /// `spherical`: u = longitude about y, v = latitude from -y, depth = distance from origin.
    Spherical,
    /// `toroidal`: u = angle about y, v = angle around the tube, depth = distance from the tube's
    /// core circle.
    Toroidal,
    /// `cubic`: box uv mapping of the six faces; depth = the largest coordinate magnitude.
    Cubic,
}

impl Mapping {
    /// The mapped point, in the default frame and then turned by the orientation.
    pub fn apply(&self, p: DVec3) -> DVec3 {
        let uvw = match self.kind {
            MappingKind::Cylindrical => self.cylindrical(p),
            MappingKind::Spherical => self.spherical(p),
            MappingKind::Toroidal => self.toroidal(p),
            MappingKind::Cubic => cubic_uv(p),
        };
        orient(uvw, self.orientation)
    }

    fn cylindrical(&self, p: DVec3) -> DVec3 {
        let len = (p.x * p.x + p.z * p.z).sqrt();
        if len == 0.0 {
            return p;
        }
        let u = angle_about_y(p, len) * len.powf(self.dist_exp);
        DVec3::new(u, p.y, len)
    }

    fn spherical(&self, p: DVec3) -> DVec3 {
        let r = p.length();
        if r == 0.0 {
            return p;
        }
        let len = (p.x * p.x + p.z * p.z).sqrt();
        let u = if len == 0.0 { 0.0 } else { angle_about_y(p, len) };
        let v = (-p.y / r).clamp(-1.0, 1.0).acos() / std::f64::consts::PI;
        let scale = r.powf(self.dist_exp);
        DVec3::new(u * scale, v * scale, r)
    }

    fn toroidal(&self, p: DVec3) -> DVec3 {
        let len = (p.x * p.x + p.z * p.z).sqrt();
        if len == 0.0 {
            return p;
        }
        let (radial, height) = (len - self.major_radius, p.y);
        let depth = (radial * radial + height * height).sqrt();
        let u = angle_about_y(p, len);
        let v = 0.5 + height.atan2(radial) / TAU;
        let scale = depth.powf(self.dist_exp);
        DVec3::new(u * scale, v * scale, depth)
    }
}

/// The angle of `p` about the y axis as a fraction of a turn, 0 at +x and 0.25 at +z.
fn angle_about_y(p: DVec3, len: f64) -> f64 {
    let phi = (p.x / len).clamp(-1.0, 1.0).acos();
    (if p.z < 0.0 { TAU - phi } else { phi }) / TAU
}

/// Box uv mapping: the six faces laid out as a cross in the unit square (u in quarters,
/// v in thirds): -x, +z, +x, -z across the middle row, -y below and +y above; measured.
fn cubic_uv(p: DVec3) -> DVec3 {
    let a = p.abs();
    let depth = a.max_element();
    if depth == 0.0 {
        return p;
    }
    // (face column, face row, in-face s, in-face t), each of s and t in [-1, 1].
    let (col, row, s, t) = if a.x >= a.y && a.x >= a.z {
        if p.x < 0.0 { (0.0, 1.0, p.z / a.x, p.y / a.x) } else { (2.0, 1.0, -p.z / a.x, p.y / a.x) }
    } else if a.y >= a.z {
        if p.y > 0.0 { (1.0, 2.0, p.x / a.y, -p.z / a.y) } else { (1.0, 0.0, p.x / a.y, p.z / a.y) }
    } else if p.z > 0.0 {
        (1.0, 1.0, p.x / a.z, p.y / a.z)
    } else {
        (3.0, 1.0, -p.x / a.z, p.y / a.z)
    };
    DVec3::new((col + 0.5 * (1.0 + s)) / 4.0, (row + 0.5 * (1.0 + t)) / 3.0, depth)
}

/// Carry a mapped point from the default z orientation to `o` (normalised). Fitted to POV-Ray
/// over five orientations (x, y, z, <1, 1, 0>, <1, -2, 3>), each exact to 1e-4: the map is
/// linear but not a rotation, `(u, v, w) -> ((c + b) u + a w, (c + a) v - b w, -a u + b v + c w)`
/// for `o = (a, b, c)`.
fn orient(v: DVec3, o: DVec3) -> DVec3 {
    let o = o.normalize_or_zero();
    if o == DVec3::ZERO {
        return v;
    }
    let (a, b, c) = (o.x, o.y, o.z);
    DVec3::new((c + b) * v.x + a * v.z, (c + a) * v.y - b * v.z, -a * v.x + b * v.y + c * v.z)
}

/// `warp { planar N, D }`: measured as `(x, y, D)` turned like the mapping warps' result, so
/// the default `(z, 0)` gives `(x, y, 0)`, `planar y, 0.5` gives `(x, -0.5, y)` and
/// `planar x, 0` gives `(0, y, -x)`.
fn planar(p: DVec3, normal: DVec3, distance: f64) -> DVec3 {
    orient(DVec3::new(p.x, p.y, distance), normal)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).abs().max_element() < 2e-4
    }

    #[test]
    fn repeat_matches_povray_samples() {
        // warp { repeat x*0.5 offset <0, 0.25, 0.5> flip <1, 1, 0> }, read back from POV-Ray.
        let r =
            Repeat { direction: DVec3::X * 0.5, offset: DVec3::new(0.0, 0.25, 0.5), flip: DVec3::new(1.0, 1.0, 0.0) };
        assert!(close(r.apply(DVec3::new(-1.1556, 0.9778, 0.0)), DVec3::new(0.1556, -1.7278, -1.5)));
        assert!(close(r.apply(DVec3::new(0.8667, 0.9778, 0.0)), DVec3::new(0.1333, -0.7278, 0.5)));
        assert!(close(r.apply(DVec3::new(0.2889, 0.7333, 0.0)), DVec3::new(0.2889, 0.7333, 0.0)));
        assert!(close(r.apply(DVec3::new(-0.2889, 0.4889, 0.0)), DVec3::new(0.2889, -0.7389, -0.5)));
    }

    #[test]
    fn repeated_black_holes_match_povray_samples() {
        // black_hole <0.5, 0.5, 0.5>, 0.4 repeat <1, 1, 1>, read back from POV-Ray.
        let b = BlackHole {
            center: DVec3::splat(0.5),
            radius: 0.4,
            strength: 1.0,
            falloff: 2.0,
            inverse: false,
            repeat: DVec3::ONE,
            turbulence: DVec3::ZERO,
        };
        assert!(close(b.apply(DVec3::new(0.5778, 0.4889, 0.3)), DVec3::new(0.5944, 0.4865, 0.2572)));
        assert!(close(b.apply(DVec3::new(-0.2889, 0.7333, 0.3)), DVec3::new(-0.2879, 0.7343, 0.2992)));
    }

    #[test]
    fn black_hole_matches_povray_samples() {
        let mut b = BlackHole {
            center: DVec3::ZERO,
            radius: 1.0,
            strength: 1.0,
            falloff: 2.0,
            inverse: false,
            repeat: DVec3::ZERO,
            turbulence: DVec3::ZERO,
        };
        assert!(close(b.apply(DVec3::X * 0.1), DVec3::X * 0.181));
        assert!(close(b.apply(DVec3::X * 0.5), DVec3::X * 0.625));
        assert!(close(b.apply(DVec3::X * 1.1), DVec3::X * 1.1));
        b.falloff = 1.0;
        b.strength = 3.0;
        b.inverse = true;
        assert!(close(b.apply(DVec3::X * 0.8), DVec3::X * 0.32));
        assert!(close(b.apply(DVec3::X * 0.5), DVec3::ZERO));
    }

    #[test]
    fn mappings_match_povray_samples() {
        let p = DVec3::new(-1.1556, 0.9778, 0.3);
        let m = |kind, dist_exp, orientation| Mapping { kind, orientation, dist_exp, major_radius: 1.0 };
        let z = DVec3::Z;
        assert!(close(m(MappingKind::Cylindrical, 0.0, z).apply(p), DVec3::new(0.4595, 0.9778, 1.1938)));
        assert!(close(m(MappingKind::Cylindrical, 1.0, z).apply(p), DVec3::new(0.5486, 0.9778, 1.1938)));
        assert!(close(m(MappingKind::Spherical, 0.0, z).apply(p), DVec3::new(0.4595, 0.71835, 1.5432)));
        assert!(close(m(MappingKind::Spherical, 1.0, z).apply(p), DVec3::new(0.7092, 1.1086, 1.5432)));
        assert!(close(m(MappingKind::Toroidal, 0.0, z).apply(p), DVec3::new(0.4595, 0.7188, 0.9968)));
        assert!(close(m(MappingKind::Cubic, 0.0, z).apply(p), DVec3::new(0.1574, 0.641, 1.1556)));
        assert!(close(m(MappingKind::Cylindrical, 0.0, DVec3::Y).apply(p), DVec3::new(0.4595, -1.1938, 0.9778)));
        assert!(close(m(MappingKind::Cylindrical, 0.0, DVec3::X).apply(p), DVec3::new(1.1938, 0.9778, -0.4595)));
        assert!(close(
            m(MappingKind::Cylindrical, 0.0, DVec3::new(1.0, 1.0, 0.0)).apply(p),
            DVec3::new(1.1692, -0.1528, 0.3664)
        ));
        let q = DVec3::new(-1.1556, 0.9778, 0.3);
        let got = m(MappingKind::Spherical, 0.0, DVec3::new(1.0, -2.0, 3.0)).apply(q);
        assert!(close(got, DVec3::new(0.5352, 1.593, 0.7304)), "{got}");
    }

    #[test]
    fn degenerate_parameters_do_not_panic() {
        let r = Repeat { direction: DVec3::ZERO, offset: DVec3::ONE, flip: DVec3::ONE };
        assert_eq!(r.apply(DVec3::ONE), DVec3::ONE);
        let b = BlackHole {
            center: DVec3::ZERO,
            radius: 0.0,
            strength: f64::NAN,
            falloff: -1.0,
            inverse: true,
            repeat: DVec3::new(1.0, 0.0, 0.0),
            turbulence: DVec3::ONE,
        };
        let _ = b.apply(DVec3::splat(0.5));
        let m = Mapping { kind: MappingKind::Toroidal, orientation: DVec3::ZERO, dist_exp: 0.0, major_radius: 0.0 };
        assert_eq!(m.apply(DVec3::ZERO), DVec3::ZERO);
        assert_eq!(planar(DVec3::ONE, DVec3::ZERO, 1.0), DVec3::ONE);
        assert_eq!(planar(DVec3::new(2.0, 3.0, 4.0), DVec3::Y, 0.5), DVec3::new(2.0, -0.5, 3.0));
        assert!(close(planar(DVec3::new(2.0, 3.0, 4.0), DVec3::X, 0.0), DVec3::new(0.0, 3.0, -2.0)));
    }
}
