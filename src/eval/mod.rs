//! Stage 2: the interpreter. It walks the AST once, evaluating values, declarations,
//! loops, macros and includes, and delivers each finished top-level object to a
//! [`GraphSink`]. Loop bodies and macro bodies are evaluated from the AST; nothing is
//! re-parsed, and an included file is parsed once however often it is included.
//!
//! Every item list is run by [`Evaluator::run`], which handles the directives itself
//! and hands everything else to a [`Sink`] that knows its context: the top level, an
//! object's body, a finish, and so on. A macro call splices its body into the sink of
//! the place it was called from.

mod arrays;
mod builtins;
mod context;
mod datafile;
mod datetime;
mod deferred;
mod expr;
mod files;
mod flow;
mod functions;
mod images;
mod implicit;
mod include;
mod julia;
mod kernels;
mod materials;
mod meshes;
mod modifiers;
mod objects;
mod params;
mod patch;
mod patterns;
mod queries;
mod rainbow;
mod scope;
mod settings;
mod splines;
mod text;
mod texture_frame;
mod value;

use std::borrow::Cow;
use std::collections::HashMap;
use std::path::PathBuf;
use std::rc::Rc;
use std::time::Duration;

pub use implicit::{GradientCheck, gradient_warnings};
pub use include::{BUILTIN_INCLUDES, IncludeCache, installed_pov_include_dirs};
pub use value::Value;

use crate::budget::{Account, Memory};
use crate::diag::{Diagnostic, FileId, SourceMap, Span, did_you_mean};
use crate::scene::GraphSink;
use crate::scene::graph::{CameraSpec, Colour, Finish, GlobalSettings, Texture};
use crate::syntax::ast::{ExprKind, Item, ItemKind};
use crate::syntax::intern::{Interner, Symbol};
use crate::syntax::keywords::{self, Kw};
use scope::Scopes;

/// Limits that turn runaway scenes into errors instead of hangs or crashes.
#[derive(Clone, Debug)]
pub struct Limits {
    /// Total `#while`/`#for` iterations in one run.
    pub max_loop_iterations: u64,
    /// Nested macro calls.
    pub max_macro_depth: usize,
    /// Macro calls in one run, so that a macro calling itself twice per level (which
    /// doubles the work at every level) ends with an error.
    pub max_macro_calls: u64,
    /// Nested `#include`s.
    pub max_include_depth: usize,
    /// The memory budget, in bytes, for the interpreter's strings and the scene's tables
    /// (see [`crate::budget`]).
    pub max_memory: u64,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            max_loop_iterations: 10_000_000,
            max_macro_depth: 400,
            max_macro_calls: 10_000_000,
            max_include_depth: 64,
            max_memory: crate::budget::default_limit(),
        }
    }
}

/// A `-D NAME=VALUE` definition.
#[derive(Clone, Debug, PartialEq)]
pub enum Define {
    Float(f64),
    Str(String),
}

/// Which rules a scene follows (SPEC §2): POV-Ray's own, for `.pov` and `.inc` files,
/// or rayscene's, for `.scn` and anything else.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dialect {
    Pov,
    Scn,
}

impl Dialect {
    /// The dialect a scene file's name gives it.
    pub fn of_path(path: &std::path::Path) -> Dialect {
        match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
            Some("pov" | "inc") => Dialect::Pov,
            _ => Dialect::Scn,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Dialect::Pov => "pov",
            Dialect::Scn => "scn",
        }
    }
}

#[derive(Clone, Debug)]
pub struct Options {
    /// `image_width`, `image_height`.
    pub image: (u32, u32),
    /// `clock` and the animation's other built-in values.
    pub clock: Clock,
    /// `-I` folders, searched after the including file's folder and the current one.
    pub include_dirs: Vec<PathBuf>,
    pub defines: Vec<(String, Define)>,
    pub limits: Limits,
    /// At most this many threads read a large scene or include file (default: the
    /// number of cores).
    pub threads: Option<usize>,
    /// `--dialect`; `None` takes it from the scene file's extension.
    pub dialect: Option<Dialect>,
    /// The folders `#fopen` may write files under. Empty (the default) means no file
    /// is ever written; the command line allows the current folder, the scene's folder
    /// and each `--allow-write` folder.
    pub write_dirs: Vec<PathBuf>,
}

/// The values of `clock`, `frame_number` and their kin for one frame, as POV-Ray gives
/// them: all zero for a still image.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Clock {
    pub clock: f64,
    pub initial_clock: f64,
    pub final_clock: f64,
    pub clock_delta: f64,
    /// Whether the clock was set: by an animation or by a single clock value.
    pub clock_on: bool,
    pub frame_number: i64,
    pub initial_frame: i64,
    pub final_frame: i64,
}

impl Clock {
    /// A still image with `clock` set to `t` (POV-Ray's `+K`).
    pub fn still(t: f64) -> Clock {
        Clock { clock: t, clock_on: true, ..Clock::default() }
    }
}

impl Default for Options {
    fn default() -> Options {
        Options {
            image: (800, 600),
            clock: Clock::default(),
            include_dirs: Vec::new(),
            defines: Vec::new(),
            limits: Limits::default(),
            threads: None,
            dialect: None,
            write_dirs: Vec::new(),
        }
    }
}

/// What evaluation produces besides the objects it delivered to the sink.
#[derive(Debug, Default)]
pub struct Output {
    pub camera: Option<CameraSpec>,
    pub background: Colour,
    pub settings: GlobalSettings,
    pub atmosphere: crate::scene::graph::Atmosphere,
    pub warnings: Vec<Diagnostic>,
    /// Text written by `#debug`.
    pub debug: String,
    /// Time spent parsing included files (the rest of evaluation is "evaluate").
    pub include_parse_time: Duration,
    /// Include files parsed in this run (not those an earlier frame parsed).
    pub includes_parsed: u64,
    pub loop_iterations: u64,
    /// The rules the scene was read with.
    pub dialect: Option<Dialect>,
    /// Isosurfaces whose gradient is checked against their `max_gradient` after a render.
    pub gradient_checks: Vec<GradientCheck>,
}

/// The code of the error for an `internal(N)` function rayscene does not have.
pub(crate) const UNAVAILABLE_FUNCTION: &str = "rayscene::unsupported_function";

/// A declared function rayscene lacks: its error, shown where the name is used.
/// A name declared `deprecated`: its message, and whether it warns only once.
pub(crate) struct DeprecatedName {
    pub message: String,
    pub declared: Span,
    /// `Some(warned)` for `once`.
    pub once: Option<bool>,
}

pub(crate) struct Unavailable {
    pub diagnostic: Diagnostic,
    pub declared: Span,
}

impl Unavailable {
    pub(crate) fn used_at(&self, span: Span) -> Diagnostic {
        let d = &self.diagnostic;
        Diagnostic::error(UNAVAILABLE_FUNCTION, d.message.clone(), span)
            .with_label("used here")
            .with_note(self.declared, "declared here")
            .with_help(d.help.clone().unwrap_or_default())
    }
}

/// Why evaluation of an item stopped early.
#[derive(Debug)]
pub(crate) enum Stop {
    Error(Box<Diagnostic>),
    /// Caused by an earlier error that was already reported.
    Poisoned,
    /// `#break`, unwinding to the enclosing loop, `#switch` or macro.
    Break(Span),
}

impl Stop {
    /// Adds a hint to an error; other ways of stopping pass through unchanged.
    pub(crate) fn with_help(self, help: &str) -> Stop {
        match self {
            Stop::Error(mut d) => {
                d.help = Some(help.into());
                Stop::Error(d)
            }
            other => other,
        }
    }
}

impl From<Diagnostic> for Stop {
    fn from(d: Diagnostic) -> Stop {
        Stop::Error(Box::new(d))
    }
}

pub(crate) type EvalResult<T> = Result<T, Stop>;

/// Shorthand for an evaluation error.
pub(crate) fn error<T>(message: impl Into<String>, span: Span, label: impl Into<String>) -> EvalResult<T> {
    Err(Diagnostic::error("rayscene::eval", message, span).with_label(label).into())
}

/// The context an item list is run in: it receives every item that is not a directive.
pub(crate) trait Sink {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()>;

    /// A `;` after a value in a macro body or a branch: only a macro's value minds it.
    fn value_end(&mut self) {}
}

/// Evaluation stops after this many errors.
const MAX_ERRORS: usize = crate::diag::MAX_COUNTED_ERRORS;

/// Live strings are counted each time this many bytes of new strings have been made.
const STRING_COUNT_INTERVAL: usize = 16 << 20;

/// At most this many warnings are kept; past that, more of the same help nobody.
const MAX_WARNINGS: usize = 50;

pub struct Evaluator<'a> {
    pub(crate) names: &'a mut Interner,
    pub(crate) sources: &'a mut SourceMap,
    pub(crate) sink: &'a mut dyn GraphSink,
    pub(crate) options: &'a Options,
    pub(crate) scopes: Scopes,
    pub(crate) out: Output,
    pub(crate) errors: Vec<Diagnostic>,
    pub(crate) loop_iterations: u64,
    pub(crate) macro_calls: u64,
    pub(crate) macro_depth: usize,
    /// Files being included, outermost first, for cycle detection.
    pub(crate) include_stack: Vec<(PathBuf, Span)>,
    pub(crate) include_cache: IncludeCache,
    pub(crate) rand_streams: Vec<u32>,
    pub(crate) version: f64,
    /// What `#default` has made of the default texture so far.
    pub(crate) default_texture: Rc<Texture>,
    /// Names declared as functions rayscene lacks, reported where they are used.
    pub(crate) unavailable: HashMap<Symbol, Unavailable>,
    /// Names declared `deprecated`, which warn where they are used.
    pub(crate) deprecated: HashMap<Symbol, DeprecatedName>,
    /// The map being read is an `average`'s: its values are weights, not in 0..1.
    pub(crate) map_weights: bool,
    /// Image files decoded so far, by file and type.
    pub(crate) image_files: HashMap<String, Rc<images::ImageFile>>,
    /// Images' texels, by file and the settings that decode them.
    pub(crate) image_texels: HashMap<String, std::sync::Arc<crate::pattern::image::Texels>>,
    /// The texture just declared, which a following `texture { }` layers onto.
    pub(crate) texture_declared: Option<(Symbol, bool)>,
    /// The last macro called for its value ended that value with `;`.
    pub(crate) macro_value_ended: bool,
    /// Regions kept as text that are being read, innermost last, with their text as read
    /// (conditionals decided), for the regions nested in them.
    pub(crate) fragments: Vec<(Span, std::sync::Arc<str>)>,
    /// The budget the scene's strings and the sink's tables share.
    pub(crate) memory: Memory,
    /// Bytes of strings made since the live strings were last counted.
    pub(crate) new_string_bytes: usize,
    /// Objects asked about by `trace`, `inside` and the extents, flattened once each (by
    /// the object's address, the object kept alive so the address stays its own).
    pub(crate) probes: HashMap<usize, (Rc<crate::scene::graph::ObjectNode>, Rc<crate::scene::probe::Probe>)>,
    /// Files opened by `#fopen`, by handle; `None` once closed.
    pub(crate) files: Vec<Option<files::OpenFile>>,
    /// File identifiers whose file closed itself at its end, which `#fclose` accepts.
    pub(crate) closed_at_end: std::collections::HashSet<Symbol>,
    /// Bytes `#write` has written in this run.
    pub(crate) bytes_written: u64,
    /// `#fopen`s for writing or appending in this run.
    pub(crate) write_opens: u32,
}

impl<'a> Evaluator<'a> {
    /// An interpreter for one scene, with the command line's `-D` names declared.
    /// Objects go to `sink` as their top-level items finish.
    pub fn new(
        names: &'a mut Interner,
        sources: &'a mut SourceMap,
        options: &'a Options,
        sink: &'a mut dyn GraphSink,
    ) -> Evaluator<'a> {
        let memory = sink.memory();
        let mut ev = Evaluator {
            names,
            sources,
            sink,
            options,
            scopes: Scopes::default(),
            out: Output::default(),
            errors: Vec::new(),
            loop_iterations: 0,
            macro_calls: 0,
            macro_depth: 0,
            include_stack: Vec::new(),
            include_cache: IncludeCache::default(),
            probes: HashMap::new(),
            rand_streams: Vec::new(),
            version: 3.7,
            default_texture: Rc::new(Texture::new(&Rc::new(Finish::default()))),
            texture_declared: None,
            macro_value_ended: false,
            unavailable: HashMap::new(),
            deprecated: HashMap::new(),
            map_weights: false,
            image_files: HashMap::new(),
            image_texels: HashMap::new(),
            fragments: Vec::new(),
            memory,
            new_string_bytes: 0,
            files: Vec::new(),
            closed_at_end: std::collections::HashSet::new(),
            bytes_written: 0,
            write_opens: 0,
        };
        let from_name =
            (!ev.sources.is_empty()).then(|| ev.sources.get(FileId(0)).path.as_deref().map(Dialect::of_path)).flatten();
        ev.out.dialect = Some(options.dialect.or(from_name).unwrap_or(Dialect::Scn));
        ev.define_command_line();
        ev
    }

    /// The names table, shared with the parser that reads the items.
    pub fn names(&mut self) -> &mut Interner {
        self.names
    }

    /// Runs one top-level item, recovering after an error so that several independent
    /// mistakes are reported at once. Returns `false` once the scene must stop: after
    /// `#error`, or when too many errors have been reported.
    pub fn run_top_item(&mut self, item: &Item) -> bool {
        match self.run_item(item, &mut context::SceneItems) {
            Ok(()) | Err(Stop::Poisoned) => {}
            Err(Stop::Error(d)) => {
                // `#error` halts the scene; anything else is reported and skipped.
                let halt = d.code == flow::ERROR_DIRECTIVE;
                self.errors.push(*d);
                if halt {
                    return false;
                }
            }
            Err(Stop::Break(span)) => self.errors.push(
                Diagnostic::error("rayscene::eval", "`#break` outside a loop or `#switch`", span)
                    .with_label("nothing to break out of")
                    .with_help("`#break` ends a `#switch` case, a `#while` or `#for` loop, or a macro"),
            ),
        }
        self.errors.len() < MAX_ERRORS
    }

    /// What evaluation produced (warnings and `#debug` text even on failure) and the
    /// errors, if any.
    /// Starts with the files an earlier run (an animation's earlier frame) parsed.
    pub fn reuse_includes(&mut self, cache: IncludeCache) {
        self.include_cache = cache.for_next_run();
    }

    /// The files this run parsed, for the next.
    pub fn take_includes(&mut self) -> IncludeCache {
        std::mem::take(&mut self.include_cache)
    }

    pub fn into_results(mut self) -> (Output, Vec<Diagnostic>) {
        self.close_all_files();
        self.out.loop_iterations = self.loop_iterations;
        (self.out, self.errors)
    }

    fn define_command_line(&mut self) {
        for (name, value) in &self.options.defines {
            let sym = self.names.intern(name);
            let v = match value {
                Define::Float(f) => Value::Float(*f),
                Define::Str(s) => Value::Str(s.as_str().into()),
            };
            self.scopes.declare(sym, v);
        }
    }
}

impl Evaluator<'_> {
    /// Runs an item list in the context of `sink`.
    pub(crate) fn run(&mut self, items: &[Item], sink: &mut dyn Sink) -> EvalResult<()> {
        for item in items {
            self.run_item(item, sink)?;
        }
        Ok(())
    }

    fn run_item(&mut self, item: &Item, sink: &mut dyn Sink) -> EvalResult<()> {
        if let ItemKind::ValueEnd = item.kind {
            sink.value_end();
            return Ok(());
        }
        if self.texture_declared.is_some() {
            if let ItemKind::Block(b) = &item.kind
                && b.kw == Kw::Texture
            {
                return self.layer_declared_texture(b);
            }
            self.texture_declared = None;
        }
        match &item.kind {
            ItemKind::Declare(d) => self.declare(d),
            ItemKind::Undef(id) => {
                if !self.scopes.undef(id.sym) {
                    let name = self.name(id.sym);
                    self.warn(
                        Diagnostic::warning(
                            "rayscene::undef",
                            format!("`#undef {name}`: `{name}` is not defined"),
                            id.span,
                        )
                        .with_label("nothing to undefine"),
                    );
                }
                Ok(())
            }
            ItemKind::Version(e) => {
                self.version = self.eval_float(e)?;
                Ok(())
            }
            ItemKind::Include(e) => self.include(e, item.span, sink),
            ItemKind::Message(kind, e) => self.message(*kind, e, item.span),
            ItemKind::If(i) => self.run_if(i, sink),
            ItemKind::IfDef(i) => self.run_ifdef(i, sink),
            ItemKind::While(w) => self.run_while(w, item.span, sink),
            ItemKind::For(f) => self.run_for(f, item.span, sink),
            ItemKind::Switch(s) => self.run_switch(s, sink),
            ItemKind::Break => Err(Stop::Break(item.span)),
            ItemKind::Default(items) => self.set_default(items),
            ItemKind::Deferred(span) => self.run_deferred(*span, sink),
            ItemKind::Fopen(f) => self.fopen(f),
            ItemKind::Fclose(id) => self.fclose(*id),
            ItemKind::Read(r) => self.read(r, item.span),
            ItemKind::Write(w) => self.write(w),
            ItemKind::Macro(m) => {
                self.scopes.declare(m.name.sym, Value::Macro(m.clone()));
                Ok(())
            }
            ItemKind::Value(e) => match &e.kind {
                // A macro call splices the macro's body in; a function or spline call is a value.
                ExprKind::MacroCall(name, args) if !self.is_callable_value(name.sym) => {
                    self.call_macro(*name, args, e.span, sink)
                }
                _ => sink.accept(self, item),
            },
            _ => sink.accept(self, item),
        }
    }

    /// Records a warning once per place (a warning inside a loop is worth reading
    /// once), and at most [`MAX_WARNINGS`] in all.
    pub(crate) fn warn(&mut self, d: Diagnostic) {
        if self.out.warnings.len() >= MAX_WARNINGS {
            return;
        }
        if !self.out.warnings.iter().any(|w| w.span == d.span && w.message == d.message) {
            self.out.warnings.push(d);
        }
    }

    /// Whether `sym` names a function (or another value called like one), rather than a
    /// macro.
    fn is_callable_value(&self, sym: Symbol) -> bool {
        matches!(self.scopes.get(sym), Some(Value::Function(_) | Value::Spline(_)))
    }

    /// Notes `len` bytes of new string. Every [`STRING_COUNT_INTERVAL`] bytes, the
    /// strings the scene holds are counted against the memory budget: a string lives as
    /// long as a variable holds it, so a recursive macro's `#local` copies add up where
    /// each string alone is small.
    pub(crate) fn count_new_string(&mut self, len: usize, span: Span) -> EvalResult<()> {
        self.new_string_bytes += len;
        if self.new_string_bytes < STRING_COUNT_INTERVAL {
            return Ok(());
        }
        self.new_string_bytes = 0;
        let live = self.scopes.string_bytes() as u64;
        self.memory.set(Account::Strings, live).map_err(|e| {
            Diagnostic::error("rayscene::memory", format!("the scene's strings take {}", e.describe()), span)
                .with_label("no memory left for this string")
                .with_help("a string lives as long as a variable holds it; `#undef` the ones no longer needed, or raise `--max-memory`")
                .into()
        })
    }

    /// A name as messages quote it: cut short if it is very long.
    pub(crate) fn name(&self, sym: Symbol) -> Cow<'_, str> {
        crate::diag::shown_name(self.names.name(sym))
    }

    /// The error for an identifier that is not defined, with the nearest visible name
    /// or keyword as a suggestion.
    pub(crate) fn undefined(&self, sym: Symbol, span: Span) -> Stop {
        let full = self.names.name(sym);
        let name = self.name(sym);
        let visible: Vec<&str> = self.scopes.visible().into_iter().map(|s| self.names.name(s)).collect();
        let mut d = Diagnostic::error("rayscene::undefined", format!("unknown identifier `{name}`"), span)
            .with_label("not declared");
        if let Some(file) = include::builtin_declaring(full) {
            d = d.with_help(format!("`{name}` is declared in `{file}`; add `#include \"{file}\"` before using it"));
        } else if let Some(s) = did_you_mean(full, visible.iter().copied()) {
            d = d.with_help(format!("did you mean `{s}`?"));
        } else if !full.contains(|c: char| c.is_ascii_uppercase())
            && let Some(s) = did_you_mean(full, keywords::all_keywords())
        {
            // Keywords are lower case: a capitalised name is the scene's own.
            d = d.with_help(format!("did you mean the keyword `{s}`?"));
        }
        d.into()
    }
}
