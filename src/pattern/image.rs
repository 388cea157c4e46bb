//! Images wrapped around space: `image_map` (a pigment), `image_pattern` (a pattern) and
//! `bump_map` (a normal).
//!
//! ```pov
//! pigment { image_map { png "file.png" map_type 1 interpolate 2 once } }
//! ```
//!
//! The image fills the unit square of the xy plane (`map_type 0`), or wraps around a
//! sphere (1), a cylinder (2) or a torus (5) at the origin; image row 0 is the top
//! (v = 1). Measured with POV-Ray 3.7:
//!
//! * without interpolation, column `floor(u w)` and row `h - 1 - floor(v h)`, repeated over
//!   the plane (`once` makes everything outside the unit square fully transparent);
//! * `interpolate 2` blends the four texels around the point by their centres
//!   (bilinear, wrapping at the edges); `interpolate 4` weighs the same four by the
//!   inverse square of their distance to the point in texels;
//! * an image pattern's value is the texel's `0.297 r + 0.589 g + 0.114 b`, alpha
//!   ignored, or with `use_alpha` its transparency (1 - alpha).

use std::f64::consts::TAU;
use std::sync::Arc;

use glam::DVec3;

/// How the image wraps around space.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapType {
    /// `map_type 0`: the unit square of the xy plane, repeated.
    Planar,
    /// `map_type 1`: around the origin, u about the y axis from +x towards +z, v from the
    /// south pole (0) to the north pole (1).
    Spherical,
    /// `map_type 2`: around the y axis as for spherical; v is y, repeated.
    Cylindrical,
    /// `map_type 5`: around a torus of major radius 1 in the xz plane, u as for spherical;
    /// v around its tube, starting and ending on the inner rim.
    Torus,
}

/// How texels are blended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolate {
    /// The texel the point falls in.
    None,
    /// `interpolate 2`.
    Bilinear,
    /// `interpolate 4`.
    NormalizedDistance,
}

/// What an image gives as a pattern value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageValue {
    /// `0.297 r + 0.589 g + 0.114 b`.
    Grey,
    /// `use_alpha`: the texel's transparency, 1 - alpha.
    Alpha,
    /// `use_index`: the palette index itself, 0 to 255 (measured: index 3 is a height of 3);
    /// the grey value for images without a palette.
    Index,
}

/// Decoded texels: colour (red, green, blue, filter, transmit) per texel, row 0 at the top.
pub struct Texels {
    pub width: usize,
    pub height: usize,
    pub colours: Vec<[f32; 5]>,
    /// The palette index of each texel, for paletted images.
    pub indices: Option<Vec<u8>>,
    /// Whether every texel is fully opaque.
    pub opaque: bool,
}

impl std::fmt::Debug for Texels {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}x{}", self.width, self.height)
    }
}

impl Texels {
    /// `width` x `height` texels, row 0 first; `colours` holds `width * height` entries
    /// (and `indices` too, if given).
    pub fn new(width: usize, height: usize, colours: Vec<[f32; 5]>, indices: Option<Vec<u8>>) -> Texels {
        let opaque = colours.iter().all(|c| c[3] == 0.0 && c[4] == 0.0);
        Texels { width, height, colours, indices, opaque }
    }
}

/// An image with its mapping: the pigment of an `image_map`, the value of an
/// `image_pattern` or the heights of a `bump_map`.
#[derive(Clone, Debug)]
pub struct ImageMap {
    pub texels: Arc<Texels>,
    pub map_type: MapType,
    pub interpolate: Interpolate,
    pub once: bool,
    pub value: ImageValue,
    /// A `bump_map`: the image's values are heights that tilt the normal
    /// ([`ImageMap::bump`]), rather than a pattern's value.
    pub bump: bool,
}

impl PartialEq for ImageMap {
    /// Two maps are equal if they read the same decoded image the same way.
    fn eq(&self, other: &ImageMap) -> bool {
        Arc::ptr_eq(&self.texels, &other.texels)
            && self.map_type == other.map_type
            && self.interpolate == other.interpolate
            && self.once == other.once
            && self.value == other.value
            && self.bump == other.bump
    }
}

/// A bump map's `bump_size` when none is written.
pub const DEFAULT_BUMP_SIZE: f64 = 0.5;

/// The colour outside a `once` image: fully transparent.
pub const CLEAR: [f64; 5] = [0.0, 0.0, 0.0, 0.0, 1.0];

impl ImageMap {
    /// Whether the image map never lets light through: opaque texels, and no clear
    /// outside a `once` image.
    pub fn opaque(&self) -> bool {
        self.texels.opaque && !(self.once && matches!(self.map_type, MapType::Planar | MapType::Cylindrical))
    }

    /// The image's (u, v) at a pattern-space point, or `None` where `once` leaves no image.
    pub fn uv(&self, p: DVec3) -> Option<(f64, f64)> {
        let (u, v) = match self.map_type {
            MapType::Planar => (p.x, p.y),
            MapType::Spherical => {
                let len = p.length();
                let v = if len > 0.0 { 0.5 + (p.y / len).clamp(-1.0, 1.0).asin() / std::f64::consts::PI } else { 0.5 };
                (around_y(p), v)
            }
            MapType::Cylindrical => (around_y(p), p.y),
            MapType::Torus => {
                // v from the inner rim down under the tube (0.25), to the outer equator
                // (0.5), over the top (0.75) and back.
                let r = (p.x * p.x + p.z * p.z).sqrt() - 1.0;
                let v = ((-p.y).atan2(-r) / TAU).rem_euclid(1.0);
                (around_y(p), v)
            }
        };
        let inside = |t: f64| (0.0..=1.0).contains(&t);
        match self.map_type {
            MapType::Planar if self.once && !(inside(u) && inside(v)) => None,
            MapType::Cylindrical if self.once && !inside(v) => None,
            _ => Some((u, v)),
        }
    }

    /// The image's colour at a pattern-space point: red, green, blue, filter, transmit.
    pub fn colour(&self, p: DVec3) -> [f64; 5] {
        match self.uv(p) {
            Some((u, v)) => self.filtered(u, v, |i| self.texels.colours[i].map(f64::from)),
            None => CLEAR,
        }
    }

    /// The image's value at a pattern-space point; 0 where `once` leaves no image.
    pub fn value(&self, p: DVec3) -> f64 {
        match self.uv(p) {
            Some((u, v)) => self.filtered(u, v, |i| [self.texel_value(i), 0.0, 0.0, 0.0, 0.0])[0],
            None => 0.0,
        }
    }

    /// A `bump_map`'s normal at pattern-space point `p`, from the unit normal `n` facing
    /// the ray (in pattern space). Measured with POV-Ray 3.7 with single-texel images: the
    /// heights form the plane through the texel's own height h0 and those of the texels
    /// diagonally below it to the left (hl) and right (hr); per texel, it rises by
    /// `(hr - hl) / 2` along u and by `h0 - (hl + hr) / 2` along v, and the normal is
    /// `n - amount` times that slope along a frame laid into the surface.
    ///
    /// With `interpolate`, the three heights are interpolated at the point and at those
    /// offsets (measured likewise).
    /// Outside a `once` image the normal is left alone.
    pub fn bump(&self, p: DVec3, n: DVec3, amount: f64) -> DVec3 {
        let Some((u, v)) = self.uv(p) else { return n };
        let (x, y) = (u * self.texels.width as f64, (1.0 - v) * self.texels.height as f64);
        let height = |x: f64, y: f64| self.at_texel(x, y, |i| [self.texel_value(i), 0.0, 0.0, 0.0, 0.0])[0];
        let (h0, hl, hr) = (height(x, y), height(x - 1.0, y + 1.0), height(x + 1.0, y + 1.0));
        // The surface frame, whatever the map type: the pattern's y made perpendicular
        // to n, and n x that (measured on planes tilted about x, about y and about both,
        // and on spheres).
        let tv = (DVec3::Y - n * n.y).normalize_or_zero();
        let tu = n.cross(tv);
        let slope = tu * ((hr - hl) / 2.0) + tv * (h0 - (hl + hr) / 2.0);
        (n - slope * amount).normalize_or(n)
    }

    /// The index of the texel at column `col` and row `row`, wrapped into the image.
    fn texel_index(&self, col: f64, row: f64) -> usize {
        let (w, h) = (self.texels.width, self.texels.height);
        let c = (col.rem_euclid(w as f64) as usize).min(w - 1);
        let r = (row.rem_euclid(h as f64) as usize).min(h - 1);
        r * w + c
    }

    fn texel_value(&self, i: usize) -> f64 {
        let c = self.texels.colours[i].map(f64::from);
        match (self.value, &self.texels.indices) {
            (ImageValue::Alpha, _) => c[4],
            (ImageValue::Index, Some(indices)) => f64::from(indices[i]),
            _ => 0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2],
        }
    }

    /// `texel` (of a texel's index) at image coordinates (u, v), blended as asked.
    fn filtered(&self, u: f64, v: f64, texel: impl Fn(usize) -> [f64; 5]) -> [f64; 5] {
        self.at_texel(u * self.texels.width as f64, (1.0 - v) * self.texels.height as f64, texel)
    }

    /// `texel` at texel coordinates (x, y): x from the left edge, y from the top.
    fn at_texel(&self, x: f64, y: f64, texel: impl Fn(usize) -> [f64; 5]) -> [f64; 5] {
        let index = |col: f64, row: f64| self.texel_index(col, row);
        if self.interpolate == Interpolate::None {
            // Row h - 1 - floor(v h): rows counted from the bottom start at their lower
            // edge, so v = 0 is the bottom row (measured on a box face at v = 0).
            let h = self.texels.height as f64;
            return texel(index(x.floor(), h - 1.0 - (h - y).floor()));
        }
        // The four texels whose centres surround the point, with the point's offset
        // from the first one's centre.
        let (x0, y0) = ((x - 0.5).floor(), (y - 0.5).floor());
        let (fx, fy) = (x - 0.5 - x0, y - 0.5 - y0);
        let corners = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)];
        let weights = corners.map(|(dx, dy)| match self.interpolate {
            Interpolate::Bilinear => (if dx == 0.0 { 1.0 - fx } else { fx }) * (if dy == 0.0 { 1.0 - fy } else { fy }),
            _ => {
                let d2 = (fx - dx).powi(2) + (fy - dy).powi(2);
                if d2 < 1e-12 { 1e12 } else { 1.0 / d2 }
            }
        });
        let total: f64 = weights.iter().sum();
        let mut out = [0.0; 5];
        for ((dx, dy), wgt) in corners.into_iter().zip(weights) {
            let t = texel(index(x0 + dx, y0 + dy));
            for (o, c) in out.iter_mut().zip(t) {
                *o += wgt / total * c;
            }
        }
        out
    }
}

/// The angle about the y axis from +x towards +z, as a fraction of a turn in [0, 1).
fn around_y(p: DVec3) -> f64 {
    if p.x == 0.0 && p.z == 0.0 {
        return 0.0;
    }
    (p.z.atan2(p.x) / TAU).rem_euclid(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2 x 2 image: red, green on the top row; blue, white below.
    fn corners() -> ImageMap {
        let c = |r: f32, g: f32, b: f32| [r, g, b, 0.0, 0.0];
        let colours = vec![c(1.0, 0.0, 0.0), c(0.0, 1.0, 0.0), c(0.0, 0.0, 1.0), c(1.0, 1.0, 1.0)];
        ImageMap {
            texels: Arc::new(Texels::new(2, 2, colours, None)),
            map_type: MapType::Planar,
            interpolate: Interpolate::None,
            once: false,
            value: ImageValue::Grey,
            bump: false,
        }
    }

    fn rgb(c: [f64; 5]) -> [f64; 3] {
        [c[0], c[1], c[2]]
    }

    #[test]
    fn planar_puts_row_0_at_the_top_and_repeats() {
        let m = corners();
        assert_eq!(rgb(m.colour(DVec3::new(0.25, 0.75, 0.0))), [1.0, 0.0, 0.0]);
        assert_eq!(rgb(m.colour(DVec3::new(0.75, 0.75, 5.0))), [0.0, 1.0, 0.0]);
        assert_eq!(rgb(m.colour(DVec3::new(0.25, 0.25, 0.0))), [0.0, 0.0, 1.0]);
        assert_eq!(rgb(m.colour(DVec3::new(0.75, 0.25, 0.0))), [1.0, 1.0, 1.0]);
        assert_eq!(rgb(m.colour(DVec3::new(-0.25, 1.75, 0.0))), [0.0, 1.0, 0.0]);
        // On the edges: columns and rows (counted from the bottom) start at their lower edge.
        assert_eq!(rgb(m.colour(DVec3::new(0.0, 0.0, 0.0))), [0.0, 0.0, 1.0]);
        assert_eq!(rgb(m.colour(DVec3::new(0.5, 0.5, 0.0))), [0.0, 1.0, 0.0]);
    }

    #[test]
    fn once_is_clear_outside_the_unit_square() {
        let m = ImageMap { once: true, ..corners() };
        assert_eq!(m.colour(DVec3::new(1.25, 0.5, 0.0)), CLEAR);
        assert_eq!(m.value(DVec3::new(0.5, -0.1, 0.0)), 0.0);
        assert_eq!(rgb(m.colour(DVec3::new(0.25, 0.75, 0.0))), [1.0, 0.0, 0.0]);
    }

    #[test]
    fn bilinear_blends_texel_centres() {
        let m = ImageMap { interpolate: Interpolate::Bilinear, ..corners() };
        // At a texel centre, that texel.
        assert_eq!(rgb(m.colour(DVec3::new(0.25, 0.75, 0.0))), [1.0, 0.0, 0.0]);
        // Halfway between the top two centres: half red, half green.
        let c = m.colour(DVec3::new(0.5, 0.75, 0.0));
        assert!((c[0] - 0.5).abs() < 1e-12 && (c[1] - 0.5).abs() < 1e-12 && c[2].abs() < 1e-12);
        // A quarter of the way from red towards green and blue: the bilinear weights.
        let c = m.colour(DVec3::new(0.375, 0.625, 0.0));
        let expect = [0.75 * 0.75 + 0.25 * 0.25, 0.25 * 0.75 + 0.25 * 0.25, 0.75 * 0.25 + 0.25 * 0.25];
        for k in 0..3 {
            assert!((c[k] - expect[k]).abs() < 1e-12, "{c:?}");
        }
    }

    #[test]
    fn normalized_distance_weighs_by_inverse_square_distance() {
        let m = ImageMap { interpolate: Interpolate::NormalizedDistance, ..corners() };
        // Offsets (0.25, 0.25) texels from the red centre: squared distances 1/8, 5/8, 5/8, 9/8.
        let c = m.colour(DVec3::new(0.375, 0.625, 0.0));
        let w = [8.0, 1.6, 1.6, 8.0 / 9.0];
        let t: f64 = w.iter().sum();
        assert!((c[0] - (w[0] + w[3]) / t).abs() < 1e-12, "{c:?}");
        assert!((c[1] - (w[1] + w[3]) / t).abs() < 1e-12, "{c:?}");
    }

    #[test]
    fn spherical_cylindrical_and_torus_wrap_u_from_plus_x_towards_plus_z() {
        let m = ImageMap { map_type: MapType::Spherical, ..corners() };
        // Northern hemisphere, first half turn: red; second half turn: green.
        assert_eq!(rgb(m.colour(DVec3::new(1.0, 0.5, 0.1))), [1.0, 0.0, 0.0]);
        assert_eq!(rgb(m.colour(DVec3::new(1.0, 0.5, -0.1))), [0.0, 1.0, 0.0]);
        assert_eq!(rgb(m.colour(DVec3::new(-1.0, -0.5, -0.1))), [1.0, 1.0, 1.0]);
        let (u, v) = m.uv(DVec3::new(0.0, 0.0, 1.0)).unwrap();
        assert!((u - 0.25).abs() < 1e-12 && (v - 0.5).abs() < 1e-12);
        let m = ImageMap { map_type: MapType::Cylindrical, once: true, ..corners() };
        assert_eq!(rgb(m.colour(DVec3::new(0.0, 0.25, -1.0))), [1.0, 1.0, 1.0]);
        assert_eq!(m.colour(DVec3::new(0.0, 1.5, -1.0)), CLEAR);
        let m = ImageMap { map_type: MapType::Torus, ..corners() };
        // Measured: the outer equator at +x is (0, 0.5), the top of the tube v = 0.75,
        // its bottom 0.25; u is 0.25 at +z.
        let (u, v) = m.uv(DVec3::new(2.0, 0.0, 0.0)).unwrap();
        assert!(u.abs() < 1e-12 && (v - 0.5).abs() < 1e-12, "{u} {v}");
        let (_, v) = m.uv(DVec3::new(1.0, 1.0, 0.0)).unwrap();
        assert!((v - 0.75).abs() < 1e-12, "{v}");
        let (u, v) = m.uv(DVec3::new(0.0, -1.0, 1.0)).unwrap();
        assert!((u - 0.25).abs() < 1e-12 && (v - 0.25).abs() < 1e-12, "{u} {v}");
    }

    #[test]
    fn values_read_grey_alpha_or_index() {
        let mut m = corners();
        assert!((m.value(DVec3::new(0.25, 0.75, 0.0)) - 0.297).abs() < 1e-6);
        m.value = ImageValue::Alpha;
        assert_eq!(m.value(DVec3::new(0.25, 0.75, 0.0)), 0.0);
        let mut colours = m.texels.colours.clone();
        colours[1][4] = 0.5;
        m.texels = Arc::new(Texels::new(2, 2, colours, Some(vec![0, 51, 102, 255])));
        assert_eq!(m.value(DVec3::new(0.75, 0.75, 0.0)), 0.5);
        m.value = ImageValue::Index;
        assert_eq!(m.value(DVec3::new(0.75, 0.75, 0.0)), 51.0);
    }

    /// A 3 x 3 grey image, black but for a white centre texel.
    fn impulse() -> ImageMap {
        let mut colours = vec![[0.0; 5]; 9];
        colours[4] = [1.0, 1.0, 1.0, 0.0, 0.0];
        ImageMap { texels: Arc::new(Texels::new(3, 3, colours, None)), bump: true, ..corners() }
    }

    #[test]
    fn a_bump_map_tilts_by_the_texel_and_the_two_diagonally_below_it() {
        // The measured stencil on a plane facing -z, amount 1: the texel above-left of the
        // white one tilts by (-1/2, +1/2), above-right by (+1/2, +1/2), the white texel by
        // (0, -1); the texels beside and below it do not tilt.
        let m = impulse();
        let n = DVec3::NEG_Z;
        let tilt = |col: f64, row: f64| {
            let b = m.bump(DVec3::new((col + 0.5) / 3.0, 1.0 - (row + 0.5) / 3.0, 0.0), n, 1.0);
            [b.x / -b.z, b.y / -b.z]
        };
        let close = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12;
        assert!(close(tilt(0.0, 0.0), [-0.5, 0.5]), "{:?}", tilt(0.0, 0.0));
        assert!(close(tilt(2.0, 0.0), [0.5, 0.5]), "{:?}", tilt(2.0, 0.0));
        assert!(close(tilt(1.0, 1.0), [0.0, -1.0]), "{:?}", tilt(1.0, 1.0));
        assert!(close(tilt(0.0, 1.0), [0.0, 0.0]) && close(tilt(1.0, 2.0), [0.0, 0.0]));
        // Outside a `once` image the normal is left alone.
        let once = ImageMap { once: true, ..impulse() };
        assert_eq!(once.bump(DVec3::new(1.5, 0.5, 0.0), n, 1.0), n);
    }

    #[test]
    fn a_bump_map_frame_follows_a_tilted_surface() {
        // Measured on the plane with normal <0, -0.5, -1>, amount 1, above-left of the
        // white texel: POV-Ray's normal (-0.408, 0, -0.913).
        let m = impulse();
        let n = DVec3::new(0.0, -0.5, -1.0).normalize();
        let b = m.bump(DVec3::new(0.5 / 3.0, 1.0 - 0.5 / 3.0, 0.0), n, 1.0);
        assert!((b - DVec3::new(-0.408_248, 0.0, -0.912_871)).abs().max_element() < 1e-5, "{b}");
    }
}
