//! `#include`: the search path, the built-in library, cycle and depth checks.
//!
//! A file is searched for in the including file's folder, then the current directory,
//! then each `-I` folder, then the built-in library (docs/language.md, Includes). A name without an
//! extension also tries `.inc`. Each file is read and parsed once per run (once per
//! animation), however often it is included; its `#local`s live in a table of its own.

use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::time::Instant;

use super::value::Value;
use super::{EvalResult, Evaluator, Sink, Stop, error};
use crate::diag::{Diagnostic, FileId, Note, Span};
use crate::syntax::ast::{Ast, Expr, Item, ItemKind};

/// The include files compiled into rayscene, written for it (not copied from POV-Ray).
pub const BUILTIN_INCLUDES: &[(&str, &str)] =
    &[("colors.inc", include_str!("library/colors.inc")), ("finish.inc", include_str!("library/finish.inc"))];

/// POV-Ray's own include folders, where POV-Ray is installed, for the search after the
/// `-I` folders: those `POVRAY_INCLUDE` names (separated like `PATH`), or else the first
/// of the usual install locations that exists.
pub fn installed_pov_include_dirs() -> Vec<PathBuf> {
    if let Some(list) = std::env::var_os("POVRAY_INCLUDE") {
        return std::env::split_paths(&list).filter(|d| d.is_dir()).collect();
    }
    const USUAL: &[&str] = &[
        "/usr/share/povray-3.7/include",
        "/usr/local/share/povray-3.7/include",
        "/opt/homebrew/share/povray-3.7/include",
        "/usr/share/povray/include",
    ];
    USUAL.iter().map(PathBuf::from).find(|d| d.is_dir()).into_iter().collect()
}

/// Where a resolved include comes from.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
enum Origin {
    /// The canonical path (the file's identity, for caching and cycles) and the path to
    /// show in diagnostics, relative the way the user wrote it.
    File {
        path: PathBuf,
        display: String,
    },
    Builtin(&'static str),
}

/// Included files already parsed, by their identity (the canonical path). An animation
/// keeps it from one frame to the next, so that each file is parsed once for the whole
/// run; a file whose size or modification time has changed since is read again.
#[derive(Default)]
pub struct IncludeCache {
    entries: std::collections::HashMap<PathBuf, CachedInclude>,
}

struct CachedInclude {
    ast: Rc<Ast>,
    file: FileId,
    /// The file's size and modification time when it was read; `None` for the library.
    stamp: Option<FileStamp>,
    /// Whether the stamp has been compared with the file in this run.
    checked: bool,
}

type FileStamp = (u64, Option<std::time::SystemTime>);

fn stamp_of(path: &Path) -> Option<FileStamp> {
    std::fs::metadata(path).ok().map(|m| (m.len(), m.modified().ok()))
}

impl IncludeCache {
    /// The cache for a new run: every file is checked again before it is reused.
    pub fn for_next_run(mut self) -> IncludeCache {
        for entry in self.entries.values_mut() {
            entry.checked = false;
        }
        self
    }

    fn get(&mut self, key: &Path) -> Option<(Rc<Ast>, FileId)> {
        let entry = self.entries.get_mut(key)?;
        if !entry.checked {
            if entry.stamp.is_some() && entry.stamp != stamp_of(key) {
                self.entries.remove(key);
                return None;
            }
            entry.checked = true;
        }
        Some((entry.ast.clone(), entry.file))
    }

    fn insert(&mut self, key: PathBuf, ast: Rc<Ast>, file: FileId, stamp: Option<FileStamp>) {
        self.entries.insert(key, CachedInclude { ast, file, stamp, checked: true });
    }
}

impl Evaluator<'_> {
    pub(crate) fn include(&mut self, e: &Expr, span: Span, sink: &mut dyn Sink) -> EvalResult<()> {
        let name = self.eval_string(e, "a file name")?;
        let origin = self.resolve_include(&name, span)?;
        let key = match &origin {
            Origin::File { path, .. } => path.clone(),
            Origin::Builtin(n) => PathBuf::from(format!("<built-in>/{n}")),
        };
        if let Some(pos) = self.include_stack.iter().position(|(k, _)| *k == key) {
            let mut d = Diagnostic::error("rayscene::include_cycle", format!("`{name}` includes itself"), span)
                .with_label("this #include closes a cycle")
                .with_help("remove one of the #include directives in the cycle");
            for (_, at) in self.include_stack[pos..].iter().rev() {
                d = d.with_note(*at, "included from here");
            }
            return Err(d.into());
        }
        let max = self.options.limits.max_include_depth;
        if self.include_stack.len() >= max {
            return Err(Diagnostic::error(
                "rayscene::include_depth",
                format!("includes nested more than {max} deep"),
                span,
            )
            .with_label("one include too many")
            .into());
        }
        let (ast, _file) = self.load_include(&name, origin, key.clone(), span)?;
        self.include_stack.push((key, span));
        self.scopes.push_frame();
        let result = self.run(&ast.items, sink);
        self.scopes.pop_frame();
        self.include_stack.pop();
        result.map_err(|stop| match stop {
            Stop::Error(mut d)
                if d.span.is_some_and(|s| s.file != span.file) && !d.notes.iter().any(|n| n.span == span) =>
            {
                d.notes.push(Note { span, label: format!("in `{name}`, included here") });
                Stop::Error(d)
            }
            other => other,
        })
    }

    /// `#include "file"` where a value goes: runs the file, whose one item that is not
    /// a directive is the value (POV-Ray reads the file's tokens in place).
    pub(crate) fn include_value(&mut self, e: &Expr, span: Span) -> EvalResult<Value> {
        let mut capture = ValueCapture { value: None };
        self.include(e, span, &mut capture)?;
        match capture.value {
            Some(value) => Ok(value),
            None => error(
                "the included file holds no value",
                span,
                "a value was expected from this file, such as an object or a number",
            ),
        }
    }

    fn resolve_include(&self, name: &str, span: Span) -> EvalResult<Origin> {
        let names: Vec<String> = if Path::new(name).extension().is_some() {
            vec![name.to_string()]
        } else {
            vec![format!("{name}.inc"), name.to_string()]
        };
        // Each folder with the way to show it: the including file's folder as the user
        // named that file, the current folder as `.`, `-I` folders as given.
        let mut dirs: Vec<(PathBuf, PathBuf)> = Vec::new();
        if let Some(dir) = self.sources.dir_of(span.file) {
            let shown =
                Path::new(&self.sources.get(span.file).name).parent().map(Path::to_path_buf).unwrap_or_default();
            dirs.push((dir.to_path_buf(), shown));
        }
        dirs.push((PathBuf::from("."), PathBuf::from(".")));
        dirs.extend(self.options.include_dirs.iter().map(|d| (d.clone(), d.clone())));
        // A folder or device of the name is only taken when no regular file is found:
        // reading it then says what it is, instead of "cannot find".
        let mut not_a_file = None;
        for (dir, shown) in &dirs {
            for n in &names {
                let candidate = dir.join(n);
                let Ok(meta) = std::fs::metadata(&candidate) else { continue };
                let display = if shown.as_os_str().is_empty() || shown == Path::new(".") {
                    n.clone()
                } else {
                    shown.join(n).display().to_string()
                };
                if !meta.is_file() {
                    not_a_file.get_or_insert(Origin::File { path: candidate, display });
                    continue;
                }
                let path = candidate.canonicalize().unwrap_or(candidate);
                return Ok(Origin::File { path, display });
            }
        }
        for n in &names {
            if let Some((builtin, _)) = BUILTIN_INCLUDES.iter().find(|(b, _)| b == n) {
                return Ok(Origin::Builtin(builtin));
            }
        }
        if let Some(origin) = not_a_file {
            return Ok(origin);
        }
        let mut searched: Vec<String> = Vec::new();
        for (_, shown) in &dirs {
            let s = if shown.as_os_str().is_empty() { ".".into() } else { shown.display().to_string() };
            if !searched.contains(&s) {
                searched.push(s);
            }
        }
        Err(Diagnostic::error("rayscene::include_missing", format!("cannot find include file `{name}`"), span)
            .with_label("not found")
            .with_help(format!(
                "searched {} and the built-in library ({}); add a folder with `-I DIR`",
                searched.join(", "),
                BUILTIN_INCLUDES.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
            ))
            .into())
    }

    fn load_include(&mut self, name: &str, origin: Origin, key: PathBuf, span: Span) -> EvalResult<(Rc<Ast>, FileId)> {
        if let Some(found) = self.include_cache.get(&key) {
            return Ok(found);
        }
        // Taken before the file is read, so that a change while it is read shows later.
        let stamp = match &origin {
            Origin::File { path, .. } => stamp_of(path),
            Origin::Builtin(_) => None,
        };
        // `latin1_at`: the file was not UTF-8 and was read as Latin-1, as POV-Ray reads
        // it; the offset of its first byte that is not UTF-8, for the warning.
        let (text, path, latin1_at): (Rc<str>, Option<PathBuf>, Option<usize>) = match &origin {
            Origin::Builtin(n) => {
                let text = BUILTIN_INCLUDES.iter().find(|(b, _)| b == n).map(|(_, t)| *t).unwrap_or_default();
                (Rc::from(text), None, None)
            }
            Origin::File { path: p, .. } => match crate::source::read_source(p) {
                Ok(t) => (Rc::from(t.as_str()), Some(p.clone()), None),
                Err(crate::source::ReadError::Io(e)) => {
                    return Err(Diagnostic::error(
                        "rayscene::include_read",
                        format!("cannot read `{name}`: {}", crate::source::io_reason(&e)),
                        span,
                    )
                    .with_label("included here")
                    .into());
                }
                Err(crate::source::ReadError::Utf8 { latin1: (text, offset), .. })
                    if self.out.dialect == Some(super::Dialect::Pov) =>
                {
                    (Rc::from(text.as_str()), Some(p.clone()), Some(offset))
                }
                Err(crate::source::ReadError::Utf8 { text, offset, .. }) => {
                    let shown = match &origin {
                        Origin::File { display, .. } => display.clone(),
                        Origin::Builtin(n) => n.to_string(),
                    };
                    let file = self.sources.add(shown, Some(p.clone()), text.into());
                    self.errors.push(crate::source::utf8_error(file, offset).with_note(span, "included here"));
                    return Err(Stop::Poisoned);
                }
            },
        };
        let display = match &origin {
            Origin::File { display, .. } => display.clone(),
            Origin::Builtin(n) => format!("<built-in>/{n}"),
        };
        let file = self.sources.add(display, path, text.to_string().into());
        if let Some(at) = latin1_at {
            self.warn(crate::source::latin1_warning(file, at).with_note(span, "included here"));
        }
        let start = Instant::now();
        let parsed = crate::syntax::parse(
            &text,
            file,
            self.names,
            crate::syntax::ReadPlan::for_len(text.len(), self.options.threads),
        );
        self.out.include_parse_time += start.elapsed();
        self.out.includes_parsed += 1;
        match parsed {
            Ok(ast) => {
                let ast = Rc::new(ast);
                self.include_cache.insert(key, ast.clone(), file, stamp);
                Ok((ast, file))
            }
            Err(errors) => {
                for d in errors {
                    self.errors.push(d.with_note(span, format!("in `{name}`, included here")));
                }
                Err(Stop::Poisoned)
            }
        }
    }
}

/// The built-in include file that declares `name`, for "did you forget to include" hints.
pub fn builtin_declaring(name: &str) -> Option<&'static str> {
    let needle = format!("#declare {name} ");
    BUILTIN_INCLUDES.iter().find(|(_, text)| text.contains(&needle)).map(|(n, _)| *n)
}

/// Takes the value of a file included where a value goes.
struct ValueCapture {
    value: Option<Value>,
}

impl Sink for ValueCapture {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        let value = match &item.kind {
            ItemKind::Block(b) => ev.block_value(b)?,
            ItemKind::Value(e) => ev.eval(e)?,
            _ => {
                return error("a file included as a value may hold directives and one value", item.span, "not a value");
            }
        };
        if self.value.is_some() {
            return error(
                "a file included as a value may hold only one value",
                item.span,
                "a second value in the file",
            );
        }
        self.value = Some(value);
        Ok(())
    }
}
