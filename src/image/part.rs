//! Parts of an image rendered apart (`--region`, `--tile`), and joining them.
//!
//! A part records where it belongs in the whole image and what it was rendered from,
//! as text in the file itself: PPM comments in the header, PNG `tEXt` chunks. `merge`
//! checks that the parts come from one scene, size and settings, that together they
//! cover the image exactly once, and copies their pixels into place.

use std::io::{BufRead, BufReader};
use std::path::Path;

use crate::render::Region;

/// Record keys, as PPM comment words and PNG text keywords.
const KEY_PART: &str = "rayscene-part";
const KEY_SCENE: &str = "rayscene-scene";
const KEY_SETTINGS: &str = "rayscene-settings";

/// Where a part belongs and what it was rendered from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PartInfo {
    /// The size of the whole image.
    pub width: u32,
    pub height: u32,
    pub region: Region,
    /// A digest of the text of the scene and of every file it read.
    pub scene: String,
    /// The settings that change pixels, as text: anti-aliasing, clock, `-D` values, dialect.
    pub settings: String,
}

impl PartInfo {
    /// The records to store in the image file, as (key, text).
    pub fn records(&self) -> Vec<(&'static str, String)> {
        let r = self.region;
        vec![
            (KEY_PART, format!("{},{},{},{} of {}x{}", r.x0, r.y0, r.x1, r.y1, self.width, self.height)),
            (KEY_SCENE, self.scene.clone()),
            (KEY_SETTINGS, self.settings.clone()),
        ]
    }

    /// The part described by records read from a file, if they are all there.
    fn from_records(records: &[(String, String)]) -> Option<PartInfo> {
        let get = |key: &str| records.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str());
        let (place, size) = get(KEY_PART)?.split_once(" of ")?;
        let c: Vec<u32> = place.split(',').map(|n| n.trim().parse().ok()).collect::<Option<_>>()?;
        let (w, h) = size.split_once('x')?;
        let [x0, y0, x1, y1] = c[..] else { return None };
        Some(PartInfo {
            width: w.trim().parse().ok()?,
            height: h.trim().parse().ok()?,
            region: Region { x0, y0, x1, y1 },
            scene: get(KEY_SCENE)?.to_string(),
            settings: get(KEY_SETTINGS)?.to_string(),
        })
    }
}

/// A 64-bit FNV-1a digest of `texts` in order, as hex: the same on every machine.
pub fn digest<'a>(texts: impl IntoIterator<Item = &'a [u8]>) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for text in texts {
        for &b in text.iter().chain(&(text.len() as u64).to_le_bytes()) {
            h = (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    format!("{h:016x}")
}

/// A part read back from its file.
#[derive(Clone, Debug)]
pub struct Part {
    /// The file's name, for messages.
    pub name: String,
    pub info: PartInfo,
    /// 8-bit RGB, row-major, the region's size.
    pub rgb: Vec<u8>,
}

/// Why parts could not be read or joined.
#[derive(Debug, thiserror::Error)]
pub enum MergeError {
    #[error("cannot read `{0}`: {1}")]
    Read(String, String),
    #[error("`{0}` is not a part of a larger image: it has no rayscene part records")]
    NotAPart(String),
    #[error("`{name}` says it holds {expected}, but its image is {actual}")]
    WrongSize { name: String, expected: String, actual: String },
    #[error("`{first}` and `{other}` come from different renders: {what} `{a}` and `{b}`")]
    Mismatch { first: String, other: String, what: &'static str, a: String, b: String },
    #[error("`{a}` and `{b}` overlap: both hold pixel ({x}, {y})")]
    Overlap { a: String, b: String, x: u32, y: u32 },
    #[error("the parts leave a gap: no part holds pixel ({x}, {y}); they cover {covered} of {total} pixels")]
    Gap { x: u32, y: u32, covered: u64, total: u64 },
    #[error("there are no parts to merge")]
    Empty,
}

/// Reads a part from a PPM or PNG file.
pub fn read_part(path: &Path) -> Result<Part, MergeError> {
    let name = path.display().to_string();
    let fail = |e: String| MergeError::Read(name.clone(), e);
    let file = std::fs::File::open(path).map_err(|e| fail(crate::source::io_reason(&e)))?;
    let mut reader = BufReader::new(file);
    let magic = reader.fill_buf().map_err(|e| fail(crate::source::io_reason(&e)))?;
    let (w, h, records, rgb) = if magic.starts_with(b"P6") {
        read_ppm(&mut reader).map_err(fail)?
    } else if magic.starts_with(b"\x89PNG") {
        read_png(reader).map_err(fail)?
    } else {
        return Err(fail("it is neither a binary PPM nor a PNG file".into()));
    };
    let info = PartInfo::from_records(&records).ok_or_else(|| MergeError::NotAPart(name.clone()))?;
    if (w, h) != (info.region.width(), info.region.height()) {
        let r = info.region;
        return Err(MergeError::WrongSize {
            name,
            expected: format!("pixels {},{} to {},{}", r.x0, r.y0, r.x1, r.y1),
            actual: format!("{w}x{h}"),
        });
    }
    Ok(Part { name, info, rgb })
}

type Decoded = (u32, u32, Vec<(String, String)>, Vec<u8>);

/// A binary PPM with 8-bit channels; its `# key: text` comments are the records.
fn read_ppm(r: &mut impl BufRead) -> Result<Decoded, String> {
    let mut records = Vec::new();
    let mut fields = Vec::new();
    let mut line = Vec::new();
    // The header is four fields (magic, width, height, maxval), comments between them.
    while fields.len() < 4 {
        line.clear();
        if r.read_until(b'\n', &mut line).map_err(|e| e.to_string())? == 0 {
            return Err("its PPM header ends early".into());
        }
        let text = String::from_utf8_lossy(&line);
        let (data, comment) = text.split_once('#').unwrap_or((&text, ""));
        fields.extend(data.split_whitespace().map(str::to_string));
        if let Some((k, v)) = comment.trim().split_once(": ") {
            records.push((k.to_string(), v.to_string()));
        }
    }
    let number = |s: &str| s.parse::<u32>().map_err(|_| format!("`{s}` in its PPM header is not a number"));
    let (w, h, max) = (number(&fields[1])?, number(&fields[2])?, number(&fields[3])?);
    if fields.len() != 4 || max != 255 {
        return Err("it is not an 8-bit PPM as rayscene writes them".into());
    }
    let mut rgb = vec![0; w as usize * h as usize * 3];
    r.read_exact(&mut rgb).map_err(|_| "its pixels end early".to_string())?;
    Ok((w, h, records, rgb))
}

fn read_png(r: impl BufRead + std::io::Seek) -> Result<Decoded, String> {
    let mut reader = png::Decoder::new(r).read_info().map_err(|e| e.to_string())?;
    let info = reader.info();
    let (w, h) = (info.width, info.height);
    if info.color_type != png::ColorType::Rgb || info.bit_depth != png::BitDepth::Eight {
        return Err("it is not an 8-bit RGB PNG as rayscene writes them".into());
    }
    let records = info.uncompressed_latin1_text.iter().map(|t| (t.keyword.clone(), t.text.clone())).collect();
    let mut rgb = vec![0; reader.output_buffer_size().ok_or("its image is too large")?];
    reader.next_frame(&mut rgb).map_err(|e| e.to_string())?;
    rgb.truncate(w as usize * h as usize * 3);
    Ok((w, h, records, rgb))
}

/// Joins the parts into the whole image: its width, height and 8-bit RGB pixels.
pub fn merge(parts: &[Part]) -> Result<(u32, u32, Vec<u8>), MergeError> {
    let first = parts.first().ok_or(MergeError::Empty)?;
    let (width, height) = (first.info.width, first.info.height);
    for p in &parts[1..] {
        check_same_render(first, p)?;
    }
    // Which part holds each pixel, to find overlaps and gaps.
    let mut owner: Vec<Option<u32>> = vec![None; width as usize * height as usize];
    let mut rgb = vec![0u8; owner.len() * 3];
    for (i, p) in parts.iter().enumerate() {
        let r = p.info.region;
        if r.x1 > width || r.y1 > height || r.x0 >= r.x1 || r.y0 >= r.y1 {
            return Err(MergeError::WrongSize {
                name: p.name.clone(),
                expected: format!("a region inside {width}x{height}"),
                actual: format!("pixels {},{} to {},{}", r.x0, r.y0, r.x1, r.y1),
            });
        }
        for y in r.y0..r.y1 {
            let row = y as usize * width as usize;
            for x in r.x0..r.x1 {
                if let Some(j) = owner[row + x as usize] {
                    return Err(MergeError::Overlap { a: parts[j as usize].name.clone(), b: p.name.clone(), x, y });
                }
                owner[row + x as usize] = Some(i as u32);
            }
            let src = (y - r.y0) as usize * r.width() as usize * 3;
            let dst = (row + r.x0 as usize) * 3;
            let len = r.width() as usize * 3;
            rgb[dst..dst + len].copy_from_slice(&p.rgb[src..src + len]);
        }
    }
    if let Some(i) = owner.iter().position(Option::is_none) {
        let covered = owner.iter().filter(|o| o.is_some()).count() as u64;
        let (x, y) = ((i % width as usize) as u32, (i / width as usize) as u32);
        return Err(MergeError::Gap { x, y, covered, total: owner.len() as u64 });
    }
    Ok((width, height, rgb))
}

fn check_same_render(first: &Part, p: &Part) -> Result<(), MergeError> {
    let (a, b) = (&first.info, &p.info);
    let differ = |what, x: String, y: String| MergeError::Mismatch {
        first: first.name.clone(),
        other: p.name.clone(),
        what,
        a: x,
        b: y,
    };
    if (a.width, a.height) != (b.width, b.height) {
        return Err(differ("sizes", format!("{}x{}", a.width, a.height), format!("{}x{}", b.width, b.height)));
    }
    if a.scene != b.scene {
        return Err(differ("scene digests", a.scene.clone(), b.scene.clone()));
    }
    if a.settings != b.settings {
        return Err(differ("settings", a.settings.clone(), b.settings.clone()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn part(name: &str, region: Region, value: u8) -> Part {
        let info = PartInfo { width: 4, height: 2, region, scene: "s".into(), settings: "aa=none".into() };
        Part { name: name.into(), info, rgb: vec![value; region.pixels() as usize * 3] }
    }

    #[test]
    fn records_read_back() {
        let p = part("a", Region { x0: 1, y0: 0, x1: 3, y1: 2 }, 0).info;
        let records: Vec<(String, String)> = p.records().into_iter().map(|(k, v)| (k.to_string(), v)).collect();
        assert_eq!(PartInfo::from_records(&records), Some(p));
        assert_eq!(PartInfo::from_records(&records[1..]), None);
    }

    #[test]
    fn parts_join_in_place() {
        let top = part("top", Region { x0: 0, y0: 0, x1: 4, y1: 1 }, 10);
        let bottom = part("bottom", Region { x0: 0, y0: 1, x1: 4, y1: 2 }, 20);
        let (w, h, rgb) = merge(&[bottom, top]).unwrap();
        assert_eq!((w, h), (4, 2));
        assert_eq!(&rgb[..12], &[10; 12]);
        assert_eq!(&rgb[12..], &[20; 12]);
    }

    #[test]
    fn gaps_overlaps_and_mismatches_are_refused() {
        let left = part("left", Region { x0: 0, y0: 0, x1: 2, y1: 2 }, 1);
        let wide = part("wide", Region { x0: 1, y0: 0, x1: 4, y1: 2 }, 2);
        let e = merge(&[left.clone(), wide]).unwrap_err();
        assert!(matches!(e, MergeError::Overlap { x: 1, y: 0, .. }), "{e}");
        let e = merge(std::slice::from_ref(&left)).unwrap_err();
        assert!(matches!(e, MergeError::Gap { x: 2, y: 0, covered: 4, total: 8 }), "{e}");
        let mut other = part("right", Region { x0: 2, y0: 0, x1: 4, y1: 2 }, 3);
        other.info.settings = "aa=3".into();
        let e = merge(&[left, other]).unwrap_err();
        assert!(matches!(e, MergeError::Mismatch { what: "settings", .. }), "{e}");
    }

    #[test]
    fn digests_depend_on_every_text_and_its_bounds() {
        let d = |t: &[&[u8]]| digest(t.iter().copied());
        assert_eq!(d(&[b"ab"]), d(&[b"ab"]));
        assert_ne!(d(&[b"ab"]), d(&[b"a", b"b"]));
        assert_ne!(d(&[b"ab"]), d(&[b"ac"]));
    }
}
