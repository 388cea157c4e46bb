//! File input and output: `#fopen`, `#read`, `#write` and `#fclose`, with POV-Ray's
//! semantics and a sandbox (docs/language.md, File input and output).
//!
//! A file identifier is a global holding [`Value::File`] while its file is open;
//! closing the file or reading past its end undefines it. Every path is resolved
//! (`..`, symbolic links) before it is checked: reading is allowed under the current
//! folder, the scene's folder and the `-I` folders; writing only under
//! [`super::Options::write_dirs`], never over the scene or a file it included, and
//! only to regular files. What one run reads from a file and writes in all is capped.

use std::fs::File;
use std::io::{BufWriter, Read as _, Write as _};
use std::path::{Path, PathBuf};

use super::datafile::DataReader;
use super::value::Value;
use super::{EvalResult, Evaluator, Stop, error};
use crate::diag::{Diagnostic, FileId, Span};
use crate::syntax::ast::{FileMode, Fopen, Ident, Read, Write};

/// At most this many bytes are read from one file, and written in one run: the cap on
/// scene files, so that no loop can fill the disk.
pub(crate) const MAX_FILE_BYTES: u64 = 256 << 20;

/// At most this many `#fopen`s for writing in one run, so that a loop cannot fill the
/// disk with empty files either.
pub(crate) const MAX_WRITE_OPENS: u32 = 10_000;

/// An open file and the name it is shown by.
#[derive(Debug)]
pub(crate) struct OpenFile {
    name: String,
    kind: FileKind,
}

#[derive(Debug)]
enum FileKind {
    Read(DataReader),
    Write(BufWriter<File>),
}

impl Evaluator<'_> {
    pub(crate) fn fopen(&mut self, f: &Fopen) -> EvalResult<()> {
        let name = self.eval_string(&f.path, "a file name")?;
        match self.scopes.get(f.name.sym) {
            None => {}
            Some(Value::File(_)) => {
                return error(
                    format!("`{}` is already an open file", self.name(f.name.sym)),
                    f.name.span,
                    "already open",
                )
                .map_err(|e| e.with_help("`#fclose` it first, or use another name"));
            }
            Some(other) => {
                let what = other.type_name();
                return error(
                    format!("`{}` is already defined as {what}", self.name(f.name.sym)),
                    f.name.span,
                    "a file needs a name not yet in use",
                )
                .map_err(|e| e.with_help("`#undef` it first, or use another name"));
            }
        }
        let kind = match f.mode {
            FileMode::Read => {
                let path = self.resolve_read(&name, f.path.span)?;
                let text = read_capped(&path).map_err(|why| {
                    Stop::from(
                        Diagnostic::error("rayscene::file", format!("cannot read `{name}`: {why}"), f.path.span)
                            .with_label("opened here"),
                    )
                })?;
                FileKind::Read(DataReader::new(text))
            }
            FileMode::Write | FileMode::Append => {
                self.write_opens += 1;
                if self.write_opens > MAX_WRITE_OPENS {
                    return error(
                        format!("this scene has opened more than {MAX_WRITE_OPENS} files for writing"),
                        f.path.span,
                        "one file too many",
                    )
                    .map_err(|e| {
                        e.with_help("an `#fopen` in a loop that runs too long can fill the disk; check the loop")
                    });
                }
                let path = self.resolve_write(&name, f.path.span)?;
                let file = std::fs::OpenOptions::new()
                    .write(true)
                    .create(true)
                    .append(f.mode == FileMode::Append)
                    .truncate(f.mode == FileMode::Write)
                    .open(&path)
                    .map_err(|e| {
                        Stop::from(
                            Diagnostic::error(
                                "rayscene::file",
                                format!("cannot write `{name}`: {}", crate::source::io_reason(&e)),
                                f.path.span,
                            )
                            .with_label("opened here"),
                        )
                    })?;
                FileKind::Write(BufWriter::new(file))
            }
        };
        self.closed_at_end.remove(&f.name.sym);
        let handle = self.files.len();
        self.files.push(Some(OpenFile { name: name.to_string(), kind }));
        self.scopes.set_at(super::scope::Location::Global(f.name.sym), f.name.sym, Value::File(handle));
        Ok(())
    }

    pub(crate) fn fclose(&mut self, id: Ident) -> EvalResult<()> {
        // Closing a file that reached its end (and so closed itself) is allowed.
        if self.scopes.get(id.sym).is_none() && self.closed_at_end.contains(&id.sym) {
            return Ok(());
        }
        let handle = self.open_file(id, "`#fclose`")?;
        self.close(id, handle)
    }

    pub(crate) fn read(&mut self, r: &Read, span: Span) -> EvalResult<()> {
        let handle = self.open_file(r.file, "`#read`")?;
        // The file moves on: a loop that only reads makes progress.
        self.scopes.note_global_change();
        for (target, indices) in &r.targets {
            let Some(OpenFile { name, kind: FileKind::Read(reader) }) = self.files[handle].as_mut() else {
                let name = self.name(r.file.sym).to_string();
                return error(format!("`{name}` was opened for writing"), r.file.span, "not open for reading")
                    .map_err(|e| e.with_help("open the file with `#fopen Name \"file\" read` to read it"));
            };
            let value = match reader.next_value() {
                Ok(Some(v)) => v,
                Ok(None) => {
                    // Past the end: the file closes and its identifier goes, so that
                    // `#while (defined(F))` ends. The remaining targets keep their values.
                    self.closed_at_end.insert(r.file.sym);
                    return self.close(r.file, handle);
                }
                Err((line, why)) => {
                    let shown = name.clone();
                    return Err(Diagnostic::error(
                        "rayscene::data_file",
                        format!("`{shown}`, line {line}: {why}"),
                        span,
                    )
                    .with_label("reading this value")
                    .with_help("a data file holds floats, vectors `<x, y, z>` and \"strings\", separated by commas")
                    .into());
                }
            };
            if let Value::Str(s) = &value {
                self.count_new_string(s.len(), span)?;
            }
            if indices.is_empty() {
                self.scopes.declare(target.sym, value);
            } else {
                self.assign_element(*target, indices, value)?;
            }
        }
        Ok(())
    }

    pub(crate) fn write(&mut self, w: &Write) -> EvalResult<()> {
        let handle = self.open_file(w.file, "`#write`")?;
        if !matches!(self.files[handle], Some(OpenFile { kind: FileKind::Write(_), .. })) {
            let name = self.name(w.file.sym).to_string();
            return error(format!("`{name}` was opened for reading"), w.file.span, "not open for writing")
                .map_err(|e| e.with_help("open the file with `write` or `append` to write to it"));
        }
        self.scopes.note_global_change();
        let mut text = Vec::new();
        for (word, e) in &w.values {
            match (word, self.eval(e)?) {
                (Some(t), Value::Float(f)) => text.extend(t.bytes(f)),
                (Some(t), Value::Vector(v)) => v.components().iter().for_each(|&c| text.extend(t.bytes(c))),
                (Some(t), Value::Colour(c)) => c.iter().for_each(|&c| text.extend(t.bytes(c))),
                (Some(t), other) if !matches!(other, Value::Poison) => {
                    return error(
                        format!("`{}` writes floats and vectors as binary words, not {}", t.text(), other.type_name()),
                        e.span,
                        "not a number",
                    );
                }
                (_, Value::Str(s)) => text.extend_from_slice(s.as_bytes()),
                (_, Value::Float(f)) => text.extend_from_slice(format_g(f).as_bytes()),
                (_, Value::Vector(v)) => push_vector(&mut text, v.components()),
                (_, Value::Colour(c)) => push_vector(&mut text, &c),
                (_, Value::Poison) => return Err(Stop::Poisoned),
                (_, other) => {
                    return error(
                        format!("`#write` writes strings, floats and vectors, not {}", other.type_name()),
                        e.span,
                        "cannot be written",
                    );
                }
            }
        }
        self.bytes_written += text.len() as u64;
        if self.bytes_written > MAX_FILE_BYTES {
            return error(
                format!("this scene has written more than {} MiB", MAX_FILE_BYTES >> 20),
                w.file.span,
                "one write too many",
            )
            .map_err(|e| e.with_help("`#write` in a loop that runs too long can fill the disk; check the loop"));
        }
        let Some(OpenFile { name, kind: FileKind::Write(out) }) = self.files[handle].as_mut() else {
            return Err(Stop::Poisoned);
        };
        out.write_all(&text).map_err(|e| {
            Diagnostic::error(
                "rayscene::file",
                format!("cannot write to `{name}`: {}", crate::source::io_reason(&e)),
                w.file.span,
            )
            .with_label("writing here")
            .into()
        })
    }

    /// Flushes every file still open; a failure is a warning, since the scene is done.
    pub(crate) fn close_all_files(&mut self) {
        for file in std::mem::take(&mut self.files).into_iter().flatten() {
            if let FileKind::Write(mut out) = file.kind
                && let Err(e) = out.flush()
            {
                self.out.warnings.push(Diagnostic::warning(
                    "rayscene::file",
                    format!("cannot finish writing `{}`: {}", file.name, crate::source::io_reason(&e)),
                    Span::default(),
                ));
            }
        }
    }

    /// The handle of the file `id` names, or an error at `id`.
    fn open_file(&self, id: Ident, directive: &str) -> EvalResult<usize> {
        let name = self.name(id.sym);
        match self.scopes.get(id.sym) {
            Some(Value::File(h)) if self.files.get(*h).is_some_and(Option::is_some) => Ok(*h),
            Some(Value::Poison) => Err(Stop::Poisoned),
            Some(other) => error(
                format!("{directive} needs an open file; `{name}` is {}", other.type_name()),
                id.span,
                "not a file",
            ),
            None => {
                let help = if self.closed_at_end.contains(&id.sym) {
                    format!("`{name}` reached the end of its file, which closed it; test `defined({name})` first")
                } else {
                    format!("open it first with `#fopen {name} \"file\" read` (or `write`, `append`)")
                };
                error(format!("`{name}` is not an open file"), id.span, "not open").map_err(|e| e.with_help(&help))
            }
        }
    }

    fn close(&mut self, id: Ident, handle: usize) -> EvalResult<()> {
        self.scopes.undef_global(id.sym);
        let Some(file) = self.files.get_mut(handle).and_then(Option::take) else { return Ok(()) };
        if let FileKind::Write(mut out) = file.kind {
            out.flush().map_err(|e| {
                Stop::from(
                    Diagnostic::error(
                        "rayscene::file",
                        format!("cannot finish writing `{}`: {}", file.name, crate::source::io_reason(&e)),
                        id.span,
                    )
                    .with_label("closed here"),
                )
            })?;
        }
        Ok(())
    }

    /// The folder of the scene file, as an absolute path.
    fn scene_dir(&self) -> Option<PathBuf> {
        if self.sources.is_empty() {
            return None;
        }
        let dir = self.sources.dir_of(FileId(0))?;
        canonical_dir(dir)
    }

    /// `file_exists(name)`: whether `#fopen` could read the file.
    pub(crate) fn file_exists(&self, name: &str, span: Span) -> bool {
        self.resolve_read(name, span).is_ok()
    }

    /// A file to read: looked for in the current folder, then the folder of the file
    /// with the `#fopen`, then the `-I` folders; it must lie under the current folder,
    /// the scene's folder or an `-I` folder once links are followed.
    fn resolve_read(&self, name: &str, span: Span) -> EvalResult<PathBuf> {
        let mut dirs = vec![PathBuf::from(".")];
        dirs.extend(self.sources.dir_of(span.file).map(Path::to_path_buf));
        dirs.extend(self.options.include_dirs.iter().cloned());
        let found = dirs.iter().map(|d| if d.as_os_str().is_empty() { Path::new(name).into() } else { d.join(name) });
        let Some(path) = found.clone().find(|p| p.symlink_metadata().is_ok()) else {
            return Err(Diagnostic::error("rayscene::file", format!("cannot find `{name}`"), span)
                .with_label("no such file")
                .with_help(
                    "a file to read is looked for in the current folder, the scene's folder and the `-I` folders",
                )
                .into());
        };
        let real = path.canonicalize().map_err(|e| {
            Stop::from(
                Diagnostic::error(
                    "rayscene::file",
                    format!("cannot open `{name}`: {}", crate::source::io_reason(&e)),
                    span,
                )
                .with_label("opened here"),
            )
        })?;
        let mut roots: Vec<PathBuf> = [PathBuf::from(".")].into_iter().chain(self.scene_dir()).collect();
        roots.extend(self.options.include_dirs.iter().cloned());
        let roots: Vec<PathBuf> = roots.iter().filter_map(|d| canonical_dir(d)).collect();
        if !roots.iter().any(|r| real.starts_with(r)) {
            return Err(self.outside(name, &roots, span, "read", "add its folder with `-I DIR`"));
        }
        regular_file(&real, name, span)?;
        Ok(real)
    }

    /// A file to write: relative to the current folder, as in POV-Ray. Its folder must
    /// exist; the file, links followed, must lie under a writable folder and be neither
    /// the scene nor a file it included.
    fn resolve_write(&self, name: &str, span: Span) -> EvalResult<PathBuf> {
        let roots: Vec<PathBuf> = self.options.write_dirs.iter().filter_map(|d| canonical_dir(d)).collect();
        if roots.is_empty() {
            return Err(Diagnostic::error(
                "rayscene::file_sandbox",
                format!("cannot write `{name}`: writing files is turned off"),
                span,
            )
            .with_label("no folder may be written to")
            .with_help("name a folder files may be written to with `--allow-write DIR`")
            .into());
        }
        let path = Path::new(name);
        let widen = "allow its folder with `--allow-write DIR`";
        let real = if path.symlink_metadata().is_ok() {
            // An existing file, folder or link: what it finally names is checked.
            let real = path.canonicalize().map_err(|e| {
                Stop::from(
                    Diagnostic::error(
                        "rayscene::file",
                        format!("cannot write `{name}`: {}", crate::source::io_reason(&e)),
                        span,
                    )
                    .with_label("a link to nowhere"),
                )
            })?;
            if !roots.iter().any(|r| real.starts_with(r)) {
                return Err(self.outside(name, &roots, span, "written", widen));
            }
            regular_file(&real, name, span)?;
            real
        } else {
            // A new file: its folder, links followed, must be writable.
            let parent = match path.parent() {
                Some(p) if !p.as_os_str().is_empty() => p,
                _ => Path::new("."),
            };
            let (Some(file_name), Some(dir)) = (path.file_name(), canonical_dir(parent)) else {
                return Err(Diagnostic::error(
                    "rayscene::file",
                    format!("cannot write `{name}`: no such folder"),
                    span,
                )
                .with_label("the folder of this file does not exist")
                .into());
            };
            let real = dir.join(file_name);
            if !roots.iter().any(|r| real.starts_with(r)) {
                return Err(self.outside(name, &roots, span, "written", widen));
            }
            real
        };
        let read_by_scene =
            self.sources.files().filter_map(|f| f.path.as_deref()).any(|p| p.canonicalize().is_ok_and(|p| p == real));
        if read_by_scene {
            return Err(Diagnostic::error(
                "rayscene::file_sandbox",
                format!("cannot write `{name}`: the scene reads it"),
                span,
            )
            .with_label("this is the scene file or a file it included")
            .with_help("write to a file of another name")
            .into());
        }
        Ok(real)
    }

    fn outside(&self, name: &str, roots: &[PathBuf], span: Span, verb: &str, widen: &str) -> Stop {
        let mut list: Vec<String> = Vec::new();
        for r in roots {
            let shown = format!("`{}`", r.display());
            if !list.contains(&shown) {
                list.push(shown);
            }
        }
        Diagnostic::error("rayscene::file_sandbox", format!("`{name}` is outside the folders that may be {verb}"), span)
            .with_label(format!("not under {}", list.join(", ")))
            .with_help(widen)
            .into()
    }
}

/// The absolute form of a folder, links followed; `None` if it does not exist.
fn canonical_dir(dir: &Path) -> Option<PathBuf> {
    let dir = if dir.as_os_str().is_empty() { Path::new(".") } else { dir };
    dir.canonicalize().ok().filter(|d| d.is_dir())
}

/// Only regular files are opened: a device, a FIFO or a folder would never end or
/// never answer.
fn regular_file(path: &Path, name: &str, span: Span) -> EvalResult<()> {
    match std::fs::metadata(path) {
        Ok(m) if m.is_file() => Ok(()),
        Ok(m) => {
            let what = if m.is_dir() { "a folder" } else { "not a regular file" };
            error(format!("cannot open `{name}`: it is {what}"), span, "only regular files can be opened")
        }
        Err(e) => error(format!("cannot open `{name}`: {}", crate::source::io_reason(&e)), span, "opened here"),
    }
}

/// The whole text of a file of at most [`MAX_FILE_BYTES`].
fn read_capped(path: &Path) -> Result<String, String> {
    let file = File::open(path).map_err(|e| crate::source::io_reason(&e).to_string())?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes).map_err(|e| crate::source::io_reason(&e).to_string())?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(format!("it is larger than {} MiB", MAX_FILE_BYTES >> 20));
    }
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

fn push_vector(out: &mut Vec<u8>, comps: &[f64]) {
    out.push(b'<');
    for (i, c) in comps.iter().enumerate() {
        if i > 0 {
            out.push(b',');
        }
        out.extend_from_slice(format_g(*c).as_bytes());
    }
    out.push(b'>');
}

/// C's `%g`, which POV-Ray writes floats with: six significant digits, trailing zeros
/// dropped, an exponent below 1e-4 and from 1e6 on.
pub(crate) fn format_g(v: f64) -> String {
    if !v.is_finite() {
        return if v.is_nan() {
            "nan".into()
        } else if v > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    if v == 0.0 {
        return if v.is_sign_negative() { "-0".into() } else { "0".into() };
    }
    let sci = format!("{v:.5e}");
    let (mantissa, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    let trim = |s: &str| {
        if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s.to_string() }
    };
    if !(-4..6).contains(&exp) {
        let sign = if exp < 0 { '-' } else { '+' };
        format!("{}e{sign}{:02}", trim(mantissa), exp.abs())
    } else {
        trim(&format!("{v:.*}", (5 - exp) as usize))
    }
}

#[cfg(test)]
mod tests {
    use super::format_g;

    #[test]
    fn formats_like_printf_g() {
        let cases = [
            (0.0, "0"),
            (1.0, "1"),
            (-123.45, "-123.45"),
            (0.1, "0.1"),
            (1.0 / 3.0, "0.333333"),
            (123456.0, "123456"),
            (1234567.0, "1.23457e+06"),
            (0.0001, "0.0001"),
            (0.00001234, "1.234e-05"),
            (999999.5, "1e+06"),
            (2.5e-300, "2.5e-300"),
        ];
        for (v, want) in cases {
            assert_eq!(format_g(v), want, "{v}");
        }
    }
}
