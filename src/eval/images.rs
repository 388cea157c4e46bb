//! Image files: finding and decoding them (for height fields and image maps), and the
//! bodies of `image_map { }`, `image_pattern { }` and `bump_map { }`.
//!
//! ```pov
//! image_map { png "file.png" [gamma G] [premultiplied B] map_type 1 interpolate 2 once
//!             filter all 0.5  transmit 3, 1 }
//! ```
//!
//! Colour handling, measured with POV-Ray 3.7 (`assumed_gamma 1`): an image map decodes
//! PNG, TGA, JPEG, GIF and BMP files as sRGB (a PNG with a `gAMA` chunk and no `sRGB`
//! chunk by its gamma) and PPM and PGM files as linear; `image_pattern` and `bump_map`
//! read every file as linear. `gamma G` decodes with the power G instead. Alpha becomes
//! transmit (1 - alpha), straight unless `premultiplied` says otherwise; `transmit all`
//! adds to it, `filter all` sets the filter.

use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::Arc;

use glam::DAffine3;

use super::context::{describe, misplaced};
use super::patterns::PatternDraft;
use super::{EvalResult, Evaluator, Sink, error};
use crate::diag::{Diagnostic, Span};
use crate::pattern::image::{ImageMap, ImageValue, Interpolate, MapType, Texels};
use crate::pattern::patterns::Pattern;
use crate::scene::graph::Texture;
use crate::syntax::ast::{Block, Expr, ExprKind, Item, ItemKind, Setting};
use crate::syntax::keywords::Kw;

/// At most this many texels (or height field samples) per image.
pub(crate) const MAX_TEXELS: usize = 1 << 28;

/// The file type keywords of an image.
pub(crate) fn is_image_type(kw: Kw) -> bool {
    matches!(
        kw,
        Kw::Png | Kw::Pgm | Kw::Ppm | Kw::Tga | Kw::Jpeg | Kw::Gif | Kw::Iff | Kw::Tiff | Kw::Sys | Kw::Exr | Kw::Hdr
    )
}

/// How a file's values are encoded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum FileGamma {
    Srgb,
    /// Decoded as `v^g` (1: linear).
    Power(f64),
}

impl FileGamma {
    fn decode(self, v: f32) -> f32 {
        match self {
            FileGamma::Srgb if v <= 0.04045 => v / 12.92,
            FileGamma::Srgb => ((v + 0.055) / 1.055).powf(2.4),
            FileGamma::Power(g) => v.powf(g as f32),
        }
    }
}

/// A decoded image file.
pub(crate) struct ImageFile {
    /// The file and its type, naming the decoded image in the evaluator's caches.
    pub key: String,
    pub image: image::DynamicImage,
    /// The palette index of each pixel, row 0 first, for paletted PNG files.
    pub indices: Option<Vec<u8>>,
    /// How the file says its colours are encoded (for image maps).
    pub gamma: FileGamma,
}

/// The formats the decoder reads, by type name (a type keyword's text, or `bmp`).
fn format_of(kind: &str) -> Option<image::ImageFormat> {
    Some(match kind {
        "png" => image::ImageFormat::Png,
        "pgm" | "ppm" => image::ImageFormat::Pnm,
        "tga" => image::ImageFormat::Tga,
        "jpeg" => image::ImageFormat::Jpeg,
        "gif" => image::ImageFormat::Gif,
        "bmp" => image::ImageFormat::Bmp,
        _ => return None,
    })
}

/// The type a file name's extension stands for.
fn type_of_extension(name: &str) -> Option<&'static str> {
    let ext = Path::new(name).extension()?.to_str()?.to_ascii_lowercase();
    Some(match ext.as_str() {
        "png" => "png",
        "pgm" => "pgm",
        "ppm" | "pnm" => "ppm",
        "tga" => "tga",
        "jpg" | "jpeg" => "jpeg",
        "gif" => "gif",
        "bmp" => "bmp",
        "iff" => "iff",
        "tif" | "tiff" => "tiff",
        "exr" => "exr",
        "hdr" => "hdr",
        "sys" => "sys",
        _ => return None,
    })
}

/// A file next to the scene, in the current folder or in an `-I` folder.
pub(crate) fn find_file(ev: &Evaluator<'_>, name: &str, span: Span) -> Option<PathBuf> {
    if Path::new(name).is_absolute() {
        return Path::new(name).is_file().then(|| PathBuf::from(name));
    }
    let mut dirs: Vec<PathBuf> = Vec::new();
    if let Some(dir) = ev.sources.dir_of(span.file) {
        dirs.push(dir.to_path_buf());
    }
    dirs.push(PathBuf::from("."));
    dirs.extend(ev.options.include_dirs.iter().cloned());
    dirs.into_iter().map(|d| d.join(name)).find(|p| p.is_file())
}

impl Evaluator<'_> {
    /// The image file `e` names, of type `kw` (`png "file"`), or of the type its
    /// extension says when no keyword is written (`"file.png"`).
    /// Each file is decoded once per scene (per type it is read as).
    pub(crate) fn image_file(&mut self, kw: Option<Kw>, e: &Expr) -> EvalResult<Rc<ImageFile>> {
        let name = self.eval_string(e, "an image file name")?;
        let Some(kind) = kw.map(Kw::text).or_else(|| type_of_extension(&name)) else {
            return error(format!("cannot tell the type of the image file `{name}`"), e.span, "no known extension")
                .map_err(|e| e.with_help("write the type before the name, as in `png \"file.png\"`"));
        };
        let Some(format) = format_of(kind) else {
            return error(format!("{kind} images cannot be read by rayscene"), e.span, "unsupported format")
                .map_err(|e| e.with_help("convert the image to PNG, TGA, JPEG, GIF, BMP or PPM"));
        };
        let Some(path) = find_file(self, &name, e.span) else {
            return error(format!("cannot find image file `{name}`"), e.span, "not found").map_err(|e| {
                e.with_help("the file is looked for next to the scene, in the current folder and in `-I` folders")
            });
        };
        let key = format!("{}|{kind}", path.display());
        if let Some(file) = self.image_files.get(&key) {
            return Ok(file.clone());
        }
        let bytes = std::fs::read(&path).map_err(|err| {
            Diagnostic::error("rayscene::image", format!("cannot read image file `{name}`: {err}"), e.span)
                .with_label("here")
        })?;
        let image = image::load_from_memory_with_format(&bytes, format).map_err(|err| {
            Diagnostic::error("rayscene::image", format!("cannot decode `{name}` as {kind}: {err}"), e.span)
                .with_label("here")
                .with_help("check that the file type keyword matches the file")
        })?;
        if image.width() as usize * image.height() as usize > MAX_TEXELS {
            return error(format!("the image `{name}` is too large"), e.span, "too many pixels");
        }
        if image.width() == 0 || image.height() == 0 {
            return error(format!("the image `{name}` has no pixels"), e.span, "empty image");
        }
        let (indices, gamma) = match kind {
            "png" => png_details(&bytes),
            "pgm" | "ppm" => (None, FileGamma::Power(1.0)),
            _ => (None, FileGamma::Srgb),
        };
        let file = Rc::new(ImageFile { key: key.clone(), image, indices, gamma });
        self.image_files.insert(key, file.clone());
        Ok(file)
    }

    /// `material_map { FILE [map_type N] [once] [interpolate N] texture { } ...
    /// [transforms] }`: the textures, and as the pattern that picks them the image's
    /// palette index, or for an image without a palette its red value 0 to 255, taken
    /// modulo the number of textures (as in POV-Ray); with the transforms written in it.
    pub(crate) fn material_map(&mut self, b: &Block) -> EvalResult<(ImageMap, Vec<Rc<Texture>>, DAffine3)> {
        let mut body =
            MaterialMapBody { image: ImageBody::new(b.kw), textures: Vec::new(), transform: DAffine3::IDENTITY };
        self.run(&b.items, &mut body)?;
        if body.textures.is_empty() {
            return error("this `material_map` has no textures", b.span, "no textures").map_err(|e| {
                e.with_help("after the image, write the textures it picks: `texture { ... } texture { ... }`")
            });
        }
        let (map, _) = body.image.finish(self, b)?;
        Ok((map, body.textures, body.transform))
    }

    /// `image_map { }`, `image_pattern { }` or `bump_map { }` as the pattern of `draft`;
    /// returns a bump map's `bump_size`.
    pub(crate) fn image_pattern(&mut self, draft: &mut PatternDraft, b: &Block) -> EvalResult<Option<f64>> {
        let mut body = ImageBody::new(b.kw);
        self.run(&b.items, &mut body)?;
        let (map, bump_size) = body.finish(self, b)?;
        draft.pattern = Some(Pattern::Image(map));
        draft.at = Some(b.keyword);
        Ok(bump_size)
    }
}

/// The palette indices and the encoding of a PNG file. A file the PNG decoder cannot
/// read again gives neither (the image itself was decoded already).
fn png_details(bytes: &[u8]) -> (Option<Vec<u8>>, FileGamma) {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::IDENTITY);
    let Ok(mut reader) = decoder.read_info() else { return (None, FileGamma::Srgb) };
    let info = reader.info();
    let gamma = match (info.srgb, info.source_gamma) {
        (None, Some(g)) if g.into_value() > 0.0 => FileGamma::Power(1.0 / f64::from(g.into_value())),
        _ => FileGamma::Srgb,
    };
    if info.color_type != png::ColorType::Indexed {
        return (None, gamma);
    }
    let (width, height, bits) = (info.width as usize, info.height as usize, info.bit_depth as usize);
    let Some(size) = reader.output_buffer_size() else { return (None, gamma) };
    let mut buf = vec![0; size];
    let Ok(frame) = reader.next_frame(&mut buf) else { return (None, gamma) };
    let mut indices = Vec::with_capacity(width * height);
    for row in buf.chunks(frame.line_size).take(height) {
        for x in 0..width {
            let bit = x * bits;
            let byte = row[bit / 8];
            let shift = 8 - bits - bit % 8;
            indices.push((byte >> shift) & ((1u16 << bits) - 1) as u8);
        }
    }
    (Some(indices), gamma)
}

/// `filter` or `transmit` for one palette index, or for every texel.
#[derive(Debug)]
struct Transparency {
    /// 3 for filter, 4 for transmit.
    channel: usize,
    index: Option<u8>,
    amount: f32,
}

struct ImageBody {
    kw: Kw,
    file: Option<(Rc<ImageFile>, Span)>,
    gamma: Option<FileGamma>,
    premultiplied: Option<bool>,
    map_type: MapType,
    interpolate: Interpolate,
    once: bool,
    value: ImageValue,
    bump_size: Option<f64>,
    transparency: Vec<Transparency>,
    /// `filter` or `transmit` written without values, waiting for its `all A`.
    pending_all: Option<(usize, Span)>,
}

impl ImageBody {
    fn new(kw: Kw) -> ImageBody {
        ImageBody {
            kw,
            file: None,
            gamma: None,
            premultiplied: None,
            map_type: MapType::Planar,
            interpolate: Interpolate::None,
            once: false,
            // A material map picks by index (see `texels`).
            value: if kw == Kw::MaterialMap { ImageValue::Index } else { ImageValue::Grey },
            bump_size: None,
            transparency: Vec::new(),
            pending_all: None,
        }
    }

    fn context(&self) -> String {
        format!("`{} {{ }}`", self.kw.text())
    }

    /// The image with its mapping, and a bump map's `bump_size`. Images read the same
    /// way share their texels.
    fn finish(mut self, ev: &mut Evaluator<'_>, b: &Block) -> EvalResult<(ImageMap, Option<f64>)> {
        if let Some((_, span)) = self.pending_all {
            return missing_all(span);
        }
        let Some((file, _)) = self.file.take() else {
            let help = format!("write the file first: `{} {{ png \"file.png\" }}`", self.kw.text());
            return error(format!("`{}` names no image file", self.kw.text()), b.span, "no file")
                .map_err(|e| e.with_help(&help));
        };
        let gamma = self.gamma.unwrap_or(if self.kw == Kw::ImageMap { file.gamma } else { FileGamma::Power(1.0) });
        let key = format!("{}|{gamma:?}|{:?}|{:?}|{:?}", file.key, self.premultiplied, self.transparency, self.kw);
        let texels = match ev.image_texels.get(&key) {
            Some(t) => t.clone(),
            None => {
                let t = Arc::new(self.texels(&file, gamma));
                ev.image_texels.insert(key, t.clone());
                t
            }
        };
        let map = ImageMap {
            texels,
            map_type: self.map_type,
            interpolate: self.interpolate,
            once: self.once,
            value: self.value,
            bump: self.kw == Kw::BumpMap,
        };
        Ok((map, self.bump_size))
    }

    /// The file's texels decoded to linear colours, with their transparency.
    fn texels(&self, file: &ImageFile, gamma: FileGamma) -> Texels {
        let has_alpha = file.image.color().has_alpha();
        let (width, height) = (file.image.width() as usize, file.image.height() as usize);
        let rgba = file.image.to_rgba32f();
        let mut colours = rgba
            .pixels()
            .map(|p| {
                let [r, g, b, a] = p.0;
                // Premultiplied colours are divided by alpha once decoded (measured).
                let un = if self.premultiplied == Some(true) && a > 0.0 { 1.0 / a } else { 1.0 };
                let c = [r, g, b].map(|v| gamma.decode(v.clamp(0.0, 1.0)) * un);
                [c[0], c[1], c[2], 0.0, if has_alpha { 1.0 - a } else { 0.0 }]
            })
            .collect::<Vec<_>>();
        for t in &self.transparency {
            for (i, c) in colours.iter_mut().enumerate() {
                let hit = match (t.index, &file.indices) {
                    (None, _) => true,
                    (Some(k), Some(ix)) => ix[i] == k,
                    (Some(_), None) => false,
                };
                // Filter is set; transmit adds to the alpha's (measured: alpha 64 with
                // `transmit all 0.3` lets 0.749 + 0.3 through).
                if hit && t.channel == 3 {
                    c[3] = t.amount;
                } else if hit {
                    c[4] += t.amount;
                }
            }
        }
        // A material map picks by palette index, or by red value without a palette.
        let indices = match &file.indices {
            None if self.kw == Kw::MaterialMap => Some(file.image.to_rgb8().pixels().map(|p| p.0[0]).collect()),
            indices => indices.clone(),
        };
        Texels::new(width, height, colours, indices)
    }

    fn setting(&mut self, ev: &mut Evaluator<'_>, s: &Setting, item: &Item) -> EvalResult<()> {
        let map = self.kw == Kw::ImageMap;
        // A material map reads indices, not colours: no gamma, no premultiplied alpha.
        let colours = self.kw != Kw::MaterialMap;
        match s.kw {
            Kw::Gamma if colours => {
                let g = ev.setting_float(s)?;
                if g <= 0.0 {
                    return error("an image's `gamma` must be above 0", s.args[0].span, "not above 0");
                }
                self.gamma = Some(FileGamma::Power(g));
            }
            Kw::Premultiplied if colours => self.premultiplied = Some(ev.flag(s)?),
            Kw::MapType => self.map_type = map_type(ev, s)?,
            Kw::Interpolate => self.interpolate = interpolate(ev, s)?,
            Kw::Once => self.once = ev.flag(s)?,
            Kw::Filter | Kw::Transmit if map => self.transparency(ev, s)?,
            Kw::All if map => {
                let Some((channel, _)) = self.pending_all.take() else {
                    return error("`all` follows `filter` or `transmit`", s.keyword_span, "nothing before it");
                };
                let amount = ev.setting_float(s)? as f32;
                self.transparency.push(Transparency { channel, index: None, amount });
            }
            Kw::UseAlpha if self.kw == Kw::ImagePattern => self.value = ImageValue::Alpha,
            Kw::UseIndex if self.kw == Kw::BumpMap => self.value = ImageValue::Index,
            Kw::UseColor | Kw::UseColour if self.kw == Kw::BumpMap => self.value = ImageValue::Grey,
            Kw::BumpSize if self.kw == Kw::BumpMap => self.bump_size = Some(ev.setting_float(s)?),
            _ if !colours => {
                return misplaced(item, &describe(item), &self.context()).map_err(|e| {
                    e.with_help(
                        "a material_map takes its image, `map_type`, `once`, `interpolate`, textures and transforms",
                    )
                });
            }
            _ => return misplaced(item, &describe(item), &self.context()),
        }
        Ok(())
    }

    /// `filter I, A` or `transmit I, A` (palette entry I), or the start of `filter all A`.
    fn transparency(&mut self, ev: &mut Evaluator<'_>, s: &Setting) -> EvalResult<()> {
        let channel = if s.kw == Kw::Filter { 3 } else { 4 };
        match s.args.as_slice() {
            [] => self.pending_all = Some((channel, s.keyword_span)),
            [index, amount] => {
                let i = ev.eval_float(index)?;
                if i.fract() != 0.0 || !(0.0..=255.0).contains(&i) {
                    return error(format!("palette index {i}"), index.span, "must be a whole number, 0 to 255");
                }
                let amount = ev.eval_float(amount)? as f32;
                self.transparency.push(Transparency { channel, index: Some(i as u8), amount });
            }
            _ => {
                return error(
                    format!(
                        "`{}` in an image map takes a palette index and an amount, or `all` and an amount",
                        s.kw.text()
                    ),
                    s.keyword_span,
                    "expected `I, A` or `all A`",
                );
            }
        }
        Ok(())
    }
}

/// The body of a `material_map { }`: an image body, with textures and transforms.
struct MaterialMapBody {
    image: ImageBody,
    textures: Vec<Rc<Texture>>,
    transform: DAffine3,
}

impl Sink for MaterialMapBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        if let Some(m) = ev.transform_item(item)? {
            self.transform = m * self.transform;
            return Ok(());
        }
        match &item.kind {
            ItemKind::Block(b) if b.kw == Kw::Texture => {
                self.textures.push(Rc::new(ev.texture(b)?));
                Ok(())
            }
            _ => self.image.accept(ev, item),
        }
    }
}

/// `filter` or `transmit` (at `span`) with no values and no `all A` after it.
fn missing_all<T>(span: Span) -> EvalResult<T> {
    error("`all` must follow here", span.after(), "missing `all A`")
        .map_err(|e| e.with_help("write `filter all 0.5`, or `filter 3, 0.5` for palette entry 3"))
}

fn map_type(ev: &mut Evaluator<'_>, s: &Setting) -> EvalResult<MapType> {
    let n = ev.setting_float(s)?;
    Ok(match n {
        0.0 => MapType::Planar,
        1.0 => MapType::Spherical,
        2.0 => MapType::Cylindrical,
        5.0 => MapType::Torus,
        _ => {
            return error(format!("`map_type {n}` is not a mapping rayscene has"), s.args[0].span, "unknown map type")
                .map_err(|e| e.with_help("use 0 (planar), 1 (spherical), 2 (cylindrical) or 5 (torus)"));
        }
    })
}

fn interpolate(ev: &mut Evaluator<'_>, s: &Setting) -> EvalResult<Interpolate> {
    let n = ev.setting_float(s)?;
    Ok(match n {
        0.0 | 1.0 => Interpolate::None,
        2.0 => Interpolate::Bilinear,
        4.0 => Interpolate::NormalizedDistance,
        _ => {
            return error(format!("`interpolate {n}` is not an interpolation rayscene has"), s.args[0].span, "unknown")
                .map_err(|e| e.with_help("use 2 (bilinear) or 4 (normalized distance)"));
        }
    })
}

impl Sink for ImageBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        if let Some((_, span)) = self.pending_all
            && !matches!(&item.kind, ItemKind::Setting(s) if s.kw == Kw::All)
        {
            return missing_all(span);
        }
        let file = match &item.kind {
            ItemKind::Setting(s) if is_image_type(s.kw) => Some((Some(s.kw), ev.one_arg(s)?)),
            ItemKind::Value(e) if matches!(e.kind, ExprKind::Str(_)) || self.file.is_none() => Some((None, e)),
            _ => None,
        };
        if let Some((kw, e)) = file {
            if self.file.is_some() {
                return error(format!("`{}` takes one image file", self.kw.text()), item.span, "a second file");
            }
            let f = ev.image_file(kw, e)?;
            self.file = Some((f, e.span));
            return Ok(());
        }
        match &item.kind {
            ItemKind::Setting(s) => self.setting(ev, s, item),
            _ => misplaced(item, &describe(item), &self.context()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 3 x 1 paletted PNG of 2-bit indices 0, 3, 1.
    fn paletted() -> Vec<u8> {
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, 3, 1);
        encoder.set_color(png::ColorType::Indexed);
        encoder.set_depth(png::BitDepth::Two);
        encoder.set_palette(vec![0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255]);
        let mut writer = encoder.write_header().unwrap();
        writer.write_image_data(&[0b0011_0100]).unwrap();
        writer.finish().unwrap();
        out
    }

    /// One texel of grey 128 at alpha 64, decoded by an image map with `settings`.
    fn one_texel(settings: impl FnOnce(&mut ImageBody)) -> [f32; 5] {
        let pixel = image::RgbaImage::from_raw(1, 1, vec![128, 128, 128, 64]).unwrap();
        let file = ImageFile {
            key: String::new(),
            image: image::DynamicImage::ImageRgba8(pixel),
            indices: None,
            gamma: FileGamma::Srgb,
        };
        let mut body = ImageBody::new(Kw::ImageMap);
        settings(&mut body);
        body.texels(&file, FileGamma::Srgb).colours[0]
    }

    #[test]
    fn alpha_gives_transmit_which_transmit_all_adds_to() {
        let grey = FileGamma::Srgb.decode(128.0 / 255.0);
        let alpha = 64.0 / 255.0;
        let c = one_texel(|_| {});
        assert!((c[0] - grey).abs() < 1e-6 && c[3] == 0.0 && (c[4] - (1.0 - alpha)).abs() < 1e-6, "{c:?}");
        let c = one_texel(|b| {
            b.transparency.push(Transparency { channel: 4, index: None, amount: 0.3 });
            b.transparency.push(Transparency { channel: 3, index: None, amount: 0.2 });
        });
        assert!((c[4] - (1.3 - alpha)).abs() < 1e-6 && c[3] == 0.2, "{c:?}");
        // Premultiplied: the decoded colour divided by alpha (POV-Ray gives 0.860).
        let c = one_texel(|b| b.premultiplied = Some(true));
        assert!((c[0] - grey / alpha).abs() < 1e-5 && (c[0] - 0.860).abs() < 1e-3, "{c:?}");
    }

    #[test]
    fn palette_indices_are_read_from_packed_rows() {
        let (indices, gamma) = png_details(&paletted());
        assert_eq!(indices, Some(vec![0, 3, 1]));
        assert_eq!(gamma, FileGamma::Srgb);
    }
}
