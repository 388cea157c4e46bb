//! The outlines of `text { ttf "font" "string" thickness, offset }`: each glyph's
//! TrueType outline, read with `ttf-parser`, scaled so that the font's em is 1 unit and
//! placed along +x, the next glyph starting one advance width further on plus `offset`,
//! closer or further by the font's kerning of the pair (its `kern` table), as POV-Ray
//! does.
//! Curves are flattened into short straight edges, finely enough (16 per curve) that
//! the silhouette matches POV-Ray's exact curves at any ordinary image size. The glyphs'
//! contours become one linear [`Prism`] (the even-odd rule gives the holes), extruded
//! along +z from 0 to `thickness` by the object's base matrix.

use glam::{DAffine3, DVec2, DVec3};

use super::prism::Prism;

/// Straight edges per quadratic or cubic curve of an outline.
const CURVE_STEPS: usize = 16;

/// Why a font could not be used.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FontError {
    #[error("it is not a TrueType or OpenType font ({0})")]
    Unreadable(String),
    #[error("the font has no units per em")]
    NoScale,
}

/// The contours of `text` set in `font`, in em units, the baseline on y = 0.
pub fn outlines(font: &[u8], text: &str, offset: DVec2) -> Result<Vec<Vec<DVec2>>, FontError> {
    let face = ttf_parser::Face::parse(font, 0).map_err(|e| FontError::Unreadable(e.to_string()))?;
    let upem = f64::from(face.units_per_em());
    if upem <= 0.0 {
        return Err(FontError::NoScale);
    }
    let kern = face.tables().kern;
    // POV-Ray's kerning lookup: the horizontal format 0 subtables' pairs in the order
    // stored, the scan stopping at the first pair whose left glyph is past the one
    // sought (which a font whose pairs are not sorted makes miss some).
    let kerning = |left: ttf_parser::GlyphId, right: ttf_parser::GlyphId| -> f64 {
        let Some(table) = kern else { return 0.0 };
        let mut sum = 0.0;
        for t in table.subtables.into_iter().filter(|t| t.horizontal && !t.has_cross_stream) {
            let ttf_parser::kern::Format::Format0(sub) = t.format else { continue };
            for p in sub.pairs {
                let (l, r) = ((p.pair >> 16) as u16, (p.pair & 0xffff) as u16);
                if l == left.0 && r == right.0 {
                    sum += f64::from(p.value);
                    break;
                }
                if l > left.0 {
                    break;
                }
            }
        }
        sum / upem
    };
    // POV-Ray's spacing: the first glyph's left edge at the origin; each later glyph at
    // the pen plus its left side bearing less its left edge plus the pair's kerning (which
    // are the same for most fonts); the pen moves by the advance width (less the first
    // glyph's bearing) plus the kerning, then by `offset`.
    let mut previous = None;
    let mut pen = DVec2::ZERO;
    let mut sink =
        Flatten { scale: 1.0 / upem, origin: pen, contours: Vec::new(), current: Vec::new(), last: DVec2::ZERO };
    for ch in text.chars() {
        let Some(id) = face.glyph_index(ch).or_else(|| face.glyph_index('\u{FFFD}')).or(Some(ttf_parser::GlyphId(0)))
        else {
            continue;
        };
        let advance = face.glyph_hor_advance(id).map_or(0.0, f64::from) / upem;
        let lsb = face.glyph_hor_side_bearing(id).map_or(0.0, f64::from) / upem;
        let x_min = face.glyph_bounding_box(id).map_or(0.0, |b| f64::from(b.x_min)) / upem;
        match previous {
            None => {
                sink.origin = DVec2::new(-x_min, 0.0);
                pen.x = advance - lsb;
            }
            Some(left) => {
                let k = kerning(left, id);
                sink.origin = pen + DVec2::new(lsb - x_min + k, 0.0);
                pen.x += advance + k;
            }
        }
        previous = Some(id);
        face.outline_glyph(id, &mut sink);
        sink.close();
        pen += offset;
    }
    Ok(sink.contours)
}

/// The prism and the base matrix of a text object: the outline plane (x, z) of the
/// canonical prism maps to the text's (x, y), its sweep axis y to the text's z.
pub fn text_prism(contours: &[Vec<DVec2>], thickness: f64) -> (Prism, DAffine3) {
    let (h1, h2) = (thickness.min(0.0), thickness.max(0.0));
    let prism = Prism::from_polygons(contours, h1, h2);
    let base = DAffine3::from_cols(DVec3::X, DVec3::Z, DVec3::Y, DVec3::ZERO);
    (prism, base)
}

/// Collects a glyph's contours as polygons, curves cut into straight edges.
struct Flatten {
    scale: f64,
    origin: DVec2,
    contours: Vec<Vec<DVec2>>,
    current: Vec<DVec2>,
    last: DVec2,
}

impl Flatten {
    fn point(&self, x: f32, y: f32) -> DVec2 {
        self.origin + DVec2::new(f64::from(x), f64::from(y)) * self.scale
    }

    fn push(&mut self, p: DVec2) {
        if self.current.last() != Some(&p) {
            self.current.push(p);
        }
        self.last = p;
    }

    fn close(&mut self) {
        let mut c = std::mem::take(&mut self.current);
        if c.len() > 1 && c.first() == c.last() {
            c.pop();
        }
        if c.len() >= 3 {
            self.contours.push(c);
        }
    }
}

impl ttf_parser::OutlineBuilder for Flatten {
    fn move_to(&mut self, x: f32, y: f32) {
        self.close();
        let p = self.point(x, y);
        self.push(p);
    }

    fn line_to(&mut self, x: f32, y: f32) {
        let p = self.point(x, y);
        self.push(p);
    }

    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        let (p0, p1, p2) = (self.last, self.point(x1, y1), self.point(x, y));
        for i in 1..=CURVE_STEPS {
            let s = i as f64 / CURVE_STEPS as f64;
            let q = (1.0 - s) * (1.0 - s) * p0 + 2.0 * s * (1.0 - s) * p1 + s * s * p2;
            self.push(q);
        }
    }

    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        let (p0, p1, p2, p3) = (self.last, self.point(x1, y1), self.point(x2, y2), self.point(x, y));
        for i in 1..=CURVE_STEPS {
            let s = i as f64 / CURVE_STEPS as f64;
            let r = 1.0 - s;
            let q = r * r * r * p0 + 3.0 * s * r * r * p1 + 3.0 * s * s * r * p2 + s * s * s * p3;
            self.push(q);
        }
    }

    fn close(&mut self) {
        Flatten::close(self);
    }
}

#[cfg(test)]
mod tests {
    use glam::{DVec2, DVec3};

    use super::{outlines, text_prism};
    use crate::geometry::Ray;
    use crate::geometry::testkit::all_crossings;

    /// A ray from the object's space along +z, through the base matrix.
    fn hits_along_z(contours: &[Vec<DVec2>], thickness: f64, x: f64, y: f64) -> Vec<f64> {
        let (prism, base) = text_prism(contours, thickness);
        let inv = base.inverse();
        let ray = Ray::new(inv.transform_point3(DVec3::new(x, y, -5.0)), inv.transform_vector3(DVec3::Z));
        all_crossings(&prism, &ray).iter().map(|c| c.t).collect()
    }

    #[test]
    fn a_square_with_a_hole_is_extruded_along_z() {
        let outer = vec![DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0), DVec2::new(1.0, 1.0), DVec2::new(0.0, 1.0)];
        let inner =
            vec![DVec2::new(0.25, 0.25), DVec2::new(0.75, 0.25), DVec2::new(0.75, 0.75), DVec2::new(0.25, 0.75)];
        let c = vec![outer, inner];
        let ts = hits_along_z(&c, 0.2, 0.1, 0.5);
        assert_eq!(ts.len(), 2, "{ts:?}");
        assert!((ts[0] - 5.0).abs() < 1e-12 && (ts[1] - 5.2).abs() < 1e-12, "{ts:?}");
        assert!(hits_along_z(&c, 0.2, 0.5, 0.5).is_empty(), "the hole");
        let (prism, base) = text_prism(&c, 0.2);
        let inside = |p: DVec3| prism.inside(base.inverse().transform_point3(p));
        assert!(inside(DVec3::new(0.1, 0.5, 0.1)) && !inside(DVec3::new(0.5, 0.5, 0.1)));
        assert!(!inside(DVec3::new(0.1, 0.5, 0.3)));
    }

    #[test]
    fn glyphs_are_em_scaled_and_advance() {
        let font = dejavu::sans::regular();
        // DejaVu Sans: 2048 units per em; "l" is a bar from x = 193 to 377, y = 0 to 1556,
        // advance 569. The first glyph is moved to start at x = 0, the pen then at
        // 569 - 193; the second glyph's edge is at the pen plus its bearing (193): 569.
        let c = outlines(font, "ll", DVec2::ZERO).unwrap();
        assert_eq!(c.len(), 2);
        let xs: Vec<f64> = c.iter().map(|p| p.iter().map(|q| q.x).fold(f64::INFINITY, f64::min)).collect();
        assert!(xs[0].abs() < 1e-12, "{xs:?}");
        assert!((xs[1] - 569.0 / 2048.0).abs() < 1e-9, "{xs:?}");
        let top = c[0].iter().map(|q| q.y).fold(f64::NEG_INFINITY, f64::max);
        assert!((top - 1556.0 / 2048.0).abs() < 1e-9, "{top}");
        // A ray along z through the bar crosses the front at z = 0 and the back at the thickness.
        let ts = hits_along_z(&c, 0.5, 0.05, 0.3);
        assert_eq!(ts.len(), 2, "{ts:?}");
        assert!((ts[0] - 5.0).abs() < 1e-12 && (ts[1] - 5.5).abs() < 1e-12, "{ts:?}");
        // The offset adds spacing after every glyph.
        let spaced = outlines(font, "ll", DVec2::new(0.5, 0.0)).unwrap();
        let x1 = spaced[1].iter().map(|q| q.x).fold(f64::INFINITY, f64::min);
        assert!((x1 - xs[1] - 0.5).abs() < 1e-9, "{x1}");
    }
}
