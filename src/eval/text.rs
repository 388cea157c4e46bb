//! `text { ttf "font.ttf" "string" thickness, offset }`: finding the font and building
//! the glyphs' prism (see [`crate::geometry::text`]).
//!
//! The font is looked for in the scene file's folder, the current folder, each `-I`
//! folder, then the system's DejaVu fonts and POV-Ray's own include folder (where
//! POV-Ray's `timrom.ttf`, `cyrvetic.ttf` and others are installed). Fonts are read
//! from there at run time. Failing those, the DejaVu fonts built into rayscene (from the
//! `dejavu` crate) answer to their file names, so `DejaVuSans.ttf` works everywhere.
//! A name without an extension is also tried with `.ttf` (`ttf "cyrvetic"`), as in
//! POV-Ray.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::DVec2;

use super::expr::{expect_float, finite};
use super::value::Value;
use super::{EvalResult, Evaluator, Stop, error};
use crate::diag::{Diagnostic, Span};
use crate::geometry::Shape;
use crate::geometry::text::{outlines, text_prism};
use crate::scene::graph::Primitive;
use crate::syntax::ast::Setting;

/// The DejaVu fonts built into rayscene, by file name.
fn builtin_font(name: &str) -> Option<&'static [u8]> {
    let path = Path::new(name);
    let file = path.file_name()?.to_str()?;
    // A name without an extension stands for the `.ttf` file, as when looking on disk.
    let file = if path.extension().is_none() { format!("{file}.ttf") } else { file.to_string() };
    Some(match file.as_str() {
        "DejaVuSans.ttf" => dejavu::sans::regular(),
        "DejaVuSans-Bold.ttf" => dejavu::sans::bold(),
        "DejaVuSansMono.ttf" => dejavu::sans_mono::regular(),
        "DejaVuSerif.ttf" => dejavu::serif::regular(),
        _ => return None,
    })
}

/// Folders searched after the scene's own and the `-I` folders.
const SYSTEM_FONT_DIRS: &[&str] = &["/usr/share/fonts/truetype/dejavu", "/usr/share/povray-3.7/include"];

const USAGE: &str = "write it as `text { ttf \"font.ttf\" \"string\" thickness, offset }`";

impl Evaluator<'_> {
    /// The text object of a `ttf` setting.
    pub(crate) fn text_primitive(&mut self, s: &Setting) -> EvalResult<Primitive> {
        if s.args.len() < 4 {
            let at = s.args.last().map_or(s.keyword_span.after(), |e| e.span.after());
            let missing = ["font file", "string", "thickness", "offset"][s.args.len()];
            return Err(Diagnostic::error("rayscene::parameters", format!("`ttf` is missing its {missing}"), at)
                .with_label(format!("the {missing} goes here"))
                .with_help(USAGE)
                .into());
        }
        let font_name = self.string_arg(&s.args[0], "the font file")?;
        let text = self.string_arg(&s.args[1], "the string to set")?;
        let v = self.eval(&s.args[2])?;
        let thickness = expect_float(&v, s.args[2].span, format_args!("a float thickness"))?;
        finite(&[thickness], s.args[2].span)?;
        let offset = match self.eval(&s.args[3])? {
            Value::Float(f) => DVec2::new(f, 0.0),
            v => {
                let o = super::expr::expect_vec3(&v, s.args[3].span, format_args!("offset"))?;
                finite(&o.to_array(), s.args[3].span)?;
                if o.z != 0.0 {
                    return error(
                        "the offset of a text object cannot move letters along z",
                        s.args[3].span,
                        "z is not 0",
                    )
                    .map_err(|e| {
                        e.with_help("rayscene sets all the letters in one slab; give the offset as <x, y> or a float")
                    });
                }
                o.truncate()
            }
        };
        if thickness == 0.0 {
            return error("a text object's thickness must not be 0", s.args[2].span, "no depth")
                .map_err(|e| e.with_help(USAGE));
        }
        let path = match builtin_font(&font_name) {
            Some(bytes) => match self.find_font(&font_name, s.args[0].span) {
                Ok(path) => path,
                Err(_) => return self.text_from(bytes, Path::new(&font_name), &text, offset, thickness, s),
            },
            None => self.find_font(&font_name, s.args[0].span)?,
        };
        let bytes = std::fs::read(&path).map_err(|e| {
            Stop::from(
                Diagnostic::error(
                    "rayscene::font",
                    format!("cannot read font `{}`: {e}", path.display()),
                    s.args[0].span,
                )
                .with_label("this font"),
            )
        })?;
        self.text_from(&bytes, &path, &text, offset, thickness, s)
    }

    /// The text object of `text` set in the font `bytes` (read from `path`).
    fn text_from(
        &self,
        bytes: &[u8],
        path: &Path,
        text: &str,
        offset: DVec2,
        thickness: f64,
        s: &Setting,
    ) -> EvalResult<Primitive> {
        let contours = outlines(bytes, text, offset).map_err(|e| {
            Stop::from(
                Diagnostic::error("rayscene::font", format!("cannot use `{}`: {e}", path.display()), s.args[0].span)
                    .with_label("this font")
                    .with_help("give a TrueType (.ttf) or OpenType (.otf) font file"),
            )
        })?;
        let (prism, base) = text_prism(&contours, thickness);
        Ok(Primitive { shape: Shape::Prism(Arc::new(prism)), base })
    }

    fn string_arg(&mut self, e: &crate::syntax::ast::Expr, what: &str) -> EvalResult<String> {
        match self.eval(e)? {
            Value::Str(s) => Ok(s.to_string()),
            other => {
                error(format!("expected a string for {what}, found {}", other.type_name()), e.span, "not a string")
                    .map_err(|e| e.with_help(USAGE))
            }
        }
    }

    /// The font file `name`, looked for as the module docs say.
    fn find_font(&self, name: &str, span: Span) -> EvalResult<PathBuf> {
        // Each folder with the way to show it: the scene's folder as the user named the
        // scene, the others as they are.
        let mut dirs: Vec<(PathBuf, PathBuf)> = Vec::new();
        if let Some(dir) = self.sources.dir_of(span.file) {
            let shown =
                Path::new(&self.sources.get(span.file).name).parent().map(Path::to_path_buf).unwrap_or_default();
            dirs.push((dir.to_path_buf(), shown));
        }
        dirs.push((PathBuf::from("."), PathBuf::from(".")));
        dirs.extend(self.options.include_dirs.iter().map(|d| (d.clone(), d.clone())));
        dirs.extend(SYSTEM_FONT_DIRS.iter().map(|d| (PathBuf::from(d), PathBuf::from(d))));
        if Path::new(name).is_absolute() {
            dirs = vec![(PathBuf::new(), PathBuf::new())];
        }
        // As in POV-Ray, a name without an extension is also tried with `.ttf`.
        let mut names = vec![name.to_string()];
        if Path::new(name).extension().is_none() {
            names.push(format!("{name}.ttf"));
        }
        for (dir, _) in &dirs {
            for n in &names {
                let candidate = dir.join(n);
                if candidate.is_file() {
                    return Ok(candidate);
                }
            }
        }
        let mut searched: Vec<String> = Vec::new();
        for (d, shown) in &dirs {
            let s = if d.as_os_str().is_empty() {
                name.to_string()
            } else if shown.as_os_str().is_empty() {
                ".".to_string()
            } else {
                shown.display().to_string()
            };
            if !searched.contains(&s) {
                searched.push(s);
            }
        }
        Err(Diagnostic::error("rayscene::font", format!("cannot find font `{name}`"), span)
            .with_label("not found")
            .with_help(format!(
                "searched {}; add a folder with `-I DIR` (DejaVuSans.ttf, DejaVuSans-Bold.ttf, DejaVuSansMono.ttf and DejaVuSerif.ttf are built in)",
                searched.join(", ")
            ))
            .into())
    }
}
