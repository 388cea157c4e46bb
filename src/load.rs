//! The pipeline from a scene file to a renderable scene: read, parse, evaluate,
//! flatten. Each step is timed for `--stats`.
//!
//! Parsing and evaluation run on a thread with a large stack, so that deeply nested
//! (but accepted) input cannot overflow the main thread's stack; the depth limits of the
//! parser and the interpreter are set well inside it.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::budget::Memory;
use crate::diag::{Diagnostic, FileId, SourceMap};
use crate::eval::{self, Options};
use crate::scene::build::BlockTime;
use crate::scene::dump::SceneDump;
use crate::scene::{GraphSink, Scene, SceneBuilder};
use crate::source::{ReadError, io_reason, read_source, utf8_error};
use crate::syntax::{self, intern::Interner};

/// Stack for the parse-and-evaluate thread, the same as for the parser's own threads.
/// Only the pages actually used are committed.
const STACK_SIZE: usize = syntax::PARSE_STACK;

/// Times and counts of loading a scene.
#[derive(Clone, Debug, Default)]
pub struct LoadStats {
    pub parse: Duration,
    pub evaluate: Duration,
    /// Flattening into instances.
    pub flatten: Duration,
    /// Building blocks of the acceleration structure on the reading thread, which
    /// the tracer joins (and builds the rest of).
    pub bvh_blocks: Duration,
    /// Building them on a thread of their own, beside the reading: not part of the
    /// time the scene took to load.
    pub bvh_beside: Duration,
    pub loop_iterations: u64,
    /// Bytes the flattened scene's tables take, as the memory budget counts them.
    pub table_bytes: u64,
    /// Files parsed: the scene (unless an earlier frame parsed it) and its includes.
    pub files_parsed: u64,
}

/// A successfully loaded scene and what was said on the way.
pub struct Loaded<T> {
    pub value: T,
    pub sources: SourceMap,
    pub warnings: Vec<Diagnostic>,
    /// `#debug` output.
    pub debug: String,
    pub stats: LoadStats,
    /// Isosurfaces to check against their `max_gradient` once rendered.
    pub gradient_checks: Vec<eval::GradientCheck>,
}

/// A failed load: the diagnostics, and the sources they point into.
pub struct Failure {
    pub sources: SourceMap,
    pub diagnostics: Vec<Diagnostic>,
    pub debug: String,
}

impl std::fmt::Debug for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.diagnostics.iter().map(|d| &d.message)).finish()
    }
}

/// Loads a scene for rendering.
pub fn load_scene(path: &Path, options: &Options) -> Result<Loaded<Scene>, Failure> {
    load_input(&Input::File(path.to_path_buf()), options)
}

/// Loads a scene from a file or from text.
pub fn load_input(input: &Input, options: &Options) -> Result<Loaded<Scene>, Failure> {
    let (input, options) = (input.clone(), options.clone());
    on_big_stack(move || load(&input, &options))
}

fn load(input: &Input, options: &Options) -> Result<Loaded<Scene>, Failure> {
    let mut builder = scene_builder(options);
    let ev = parse_and_evaluate(input, options, &mut builder)?;
    build_scene(builder, ev, options)
}

fn scene_builder(options: &Options) -> SceneBuilder {
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let parallel = options.threads.unwrap_or(cores) > 1 && cores > 1;
    SceneBuilder::new(Memory::new(options.limits.max_memory), parallel)
}

/// Finishes the scene graph the evaluation delivered into `builder`.
fn build_scene(builder: SceneBuilder, ev: Evaluated, options: &Options) -> Result<Loaded<Scene>, Failure> {
    let flatten_start = Instant::now();
    let flatten_during_eval = builder.flatten_time;
    let memory = builder.memory();
    let out = ev.out;
    let dialect = out.dialect.unwrap_or(eval::Dialect::Scn);
    let built =
        builder.finish(out.camera.as_ref(), out.background, out.settings, &out.atmosphere, options.image, dialect);
    let (scene, blocks) = match built {
        Ok((scene, blocks)) => (Ok(scene), blocks),
        Err(e) => (Err(e), BlockTime::default()),
    };
    let stats = LoadStats {
        table_bytes: memory.tables(),
        // Blocks built in place were built while flattening.
        flatten: (flatten_during_eval + flatten_start.elapsed()).saturating_sub(blocks.inline),
        bvh_blocks: blocks.inline,
        bvh_beside: blocks.beside,
        // Flattening happened in batches during evaluation; count it only once.
        evaluate: ev.stats.evaluate.saturating_sub(flatten_during_eval),
        ..ev.stats
    };
    let checks = out.gradient_checks;
    finish(ev.sources, out.warnings, out.debug, stats, scene).map(|l| Loaded { gradient_checks: checks, ..l })
}

/// Loads the frames of an animation: the scene is read and parsed once, then evaluated
/// with each frame's clock; so are its include files, unless one changes on disk.
/// `each` gets every frame's scene (or why it failed) in order, and returns whether to
/// go on. A syntax error ends the run at once, with one failure.
pub fn load_frames(
    input: &Input,
    options: &Options,
    clocks: &[eval::Clock],
    each: &mut (dyn FnMut(Result<Loaded<Scene>, Failure>) -> bool + Send),
) {
    // Shared with the loading thread, and used here only if that thread cannot start.
    let each = std::sync::Mutex::new(each);
    std::thread::scope(|scope| {
        let thread =
            std::thread::Builder::new().name("rayscene-load".into()).stack_size(STACK_SIZE).spawn_scoped(scope, || {
                let mut each = each.lock().unwrap_or_else(|e| e.into_inner());
                frames_on_this_thread(input, options, clocks, *each)
            });
        match thread {
            Ok(t) => t.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic)),
            Err(e) => {
                let mut each = each.lock().unwrap_or_else(|e| e.into_inner());
                each(Err(stack_failure(&e)));
            }
        }
    });
}

fn frames_on_this_thread(
    input: &Input,
    options: &Options,
    clocks: &[eval::Clock],
    each: &mut (dyn FnMut(Result<Loaded<Scene>, Failure>) -> bool + Send),
) {
    let mut sources = SourceMap::default();
    let mut names = Interner::default();
    let parsed = read_input(input, options.dialect, &mut sources).and_then(|(file, warning)| {
        let text = sources.get(file).text.clone();
        let start = Instant::now();
        let plan = syntax::ReadPlan::for_len(text.len(), options.threads);
        match syntax::parse(&text, file, &mut names, plan) {
            Ok(ast) => Ok((ast, warning, start.elapsed())),
            Err(diagnostics) => Err(Failure { sources: sources.clone(), diagnostics, debug: String::new() }),
        }
    });
    let (ast, read_warning, mut parse) = match parsed {
        Ok(p) => p,
        Err(f) => {
            each(Err(f));
            return;
        }
    };
    let mut includes = eval::IncludeCache::default();
    let mut first = true;
    for &clock in clocks {
        let options = Options { clock, ..options.clone() };
        let mut builder = scene_builder(&options);
        let mut ev = eval::Evaluator::new(&mut names, &mut sources, &options, &mut builder);
        ev.reuse_includes(std::mem::take(&mut includes));
        if let Some(w) = &read_warning {
            ev.warn(w.clone());
        }
        let start = Instant::now();
        for item in &ast.items {
            if !ev.run_top_item(item) {
                break;
            }
        }
        let evaluate = start.elapsed();
        includes = ev.take_includes();
        let (out, errors) = ev.into_results();
        // The scene was parsed once, before the first frame: its time and count go there.
        let scene_files = u64::from(std::mem::take(&mut first));
        let times = (std::mem::take(&mut parse), evaluate);
        let result = evaluated(out, errors, sources.clone(), times, scene_files)
            .and_then(|ev| build_scene(builder, ev, &options));
        if !each(result) {
            return;
        }
    }
}

/// Loads a scene from text; `name` is shown in diagnostics, and includes are searched
/// from the current folder.
pub fn load_scene_text(name: &str, text: &str, options: &Options) -> Result<Loaded<Scene>, Failure> {
    let input = Input::Text { name: name.to_string(), text: text.to_string() };
    let options = options.clone();
    on_big_stack(move || load(&input, &options))
}

/// `rayscene dump --scene`: the flattened scene as text.
pub fn dump_scene(path: &Path, options: &Options) -> Result<Loaded<String>, Failure> {
    dump_scene_input(&Input::File(path.to_path_buf()), options)
}

/// `rayscene dump --scene` of a file or of text.
pub fn dump_scene_input(input: &Input, options: &Options) -> Result<Loaded<String>, Failure> {
    let (input, options) = (input.clone(), options.clone());
    on_big_stack(move || {
        let mut dump = SceneDump::new(Memory::new(options.limits.max_memory));
        let ev = parse_and_evaluate(&input, &options, &mut dump)?;
        let out = ev.out;
        let dialect = out.dialect.unwrap_or(eval::Dialect::Scn);
        let text =
            dump.finish(out.camera.as_ref(), out.background, &out.settings, &out.atmosphere, options.image, dialect);
        finish(ev.sources, out.warnings, out.debug, ev.stats, text)
    })
}

/// `rayscene dump --ast`.
pub fn dump_ast(path: &Path) -> Result<Loaded<String>, Failure> {
    dump_ast_input(&Input::File(path.to_path_buf()))
}

/// `rayscene dump --ast` of a file or of text.
pub fn dump_ast_input(input: &Input) -> Result<Loaded<String>, Failure> {
    let input = input.clone();
    on_big_stack(move || {
        let mut sources = SourceMap::default();
        let mut names = Interner::default();
        let (file, _) = read_input(&input, None, &mut sources)?;
        let text = sources.get(file).text.clone();
        let start = Instant::now();
        let ast = syntax::parse(&text, file, &mut names, syntax::ReadPlan::for_len(text.len(), None)).map_err(
            |diagnostics| Failure { sources: std::mem::take(&mut sources), diagnostics, debug: String::new() },
        )?;
        let parse = start.elapsed();
        let text = syntax::printer::print(&ast, &names);
        let stats = LoadStats { parse, ..LoadStats::default() };
        Ok(Loaded {
            value: text,
            sources,
            warnings: Vec::new(),
            debug: String::new(),
            stats,
            gradient_checks: Vec::new(),
        })
    })
}

fn finish<T>(
    sources: SourceMap,
    mut warnings: Vec<Diagnostic>,
    debug: String,
    stats: LoadStats,
    result: Result<T, Diagnostic>,
) -> Result<Loaded<T>, Failure> {
    match result {
        Ok(value) => Ok(Loaded { value, sources, warnings, debug, stats, gradient_checks: Vec::new() }),
        Err(d) => {
            warnings.push(d);
            Err(Failure { sources, diagnostics: warnings, debug })
        }
    }
}

struct Evaluated {
    out: eval::Output,
    stats: LoadStats,
    sources: SourceMap,
}

/// Where a scene comes from: a file, or text such as standard input (whose includes are
/// searched for from the current folder).
#[derive(Clone, Debug)]
pub enum Input {
    File(PathBuf),
    Text { name: String, text: String },
}

/// Parses and evaluates one top-level item at a time, so that the syntax tree of a
/// large flat scene is never held whole. Evaluation stops at the first syntax error;
/// the rest of the file is still read for more. The report then holds the evaluation
/// errors of the items before that first syntax error, and every syntax error.
fn parse_and_evaluate(input: &Input, options: &Options, sink: &mut dyn GraphSink) -> Result<Evaluated, Failure> {
    let mut sources = SourceMap::default();
    let mut names = Interner::default();
    let (file, read_warning) = read_input(input, options.dialect, &mut sources)?;
    let text = sources.get(file).text.clone();
    let plan = syntax::ReadPlan::for_len(text.len(), options.threads);
    let start = Instant::now();
    let mut evaluate = Duration::ZERO;
    let read = syntax::read_items(&text, file, plan, |items| {
        let mut ev = eval::Evaluator::new(&mut names, &mut sources, options, sink);
        if let Some(w) = read_warning {
            ev.warn(w);
        }
        let mut evaluating = true;
        while let Some(item) = items.next_item(ev.names()) {
            if evaluating && !items.has_errors() {
                let start = Instant::now();
                evaluating = ev.run_top_item(&item);
                evaluate += start.elapsed();
            }
        }
        ev.into_results()
    });
    // Reading and evaluation interleave: the reading is what is left.
    let parse = start.elapsed().saturating_sub(evaluate);
    let ((out, errors), syntax_errors) = match read {
        Ok(results) => results,
        Err(diagnostics) => return Err(Failure { sources, diagnostics, debug: String::new() }),
    };
    let mut errors = errors;
    errors.extend(syntax_errors);
    evaluated(out, errors, sources, (parse, evaluate), 1)
}

/// The end of an evaluation: the failure if there were errors (after the warnings),
/// else the output with its times; `parse` and `evaluate` include the include files'
/// parsing, which is moved to `parse`. `scene_files` is 1 if the scene itself was parsed.
fn evaluated(
    out: eval::Output,
    errors: Vec<Diagnostic>,
    sources: SourceMap,
    (parse, evaluate): (Duration, Duration),
    scene_files: u64,
) -> Result<Evaluated, Failure> {
    if !errors.is_empty() {
        let mut diagnostics = out.warnings;
        diagnostics.extend(errors);
        return Err(Failure { sources, diagnostics, debug: out.debug });
    }
    let stats = LoadStats {
        parse: parse + out.include_parse_time,
        evaluate: evaluate.saturating_sub(out.include_parse_time),
        flatten: Duration::ZERO,
        bvh_blocks: Duration::ZERO,
        bvh_beside: Duration::ZERO,
        loop_iterations: out.loop_iterations,
        table_bytes: 0,
        files_parsed: scene_files + out.includes_parsed,
    };
    Ok(Evaluated { out, stats, sources })
}

/// Reads the scene into `sources`; a missing or unreadable file, or one that is not
/// UTF-8, is the failure, except that a POV-Ray file that is not UTF-8 is read as
/// Latin-1, as POV-Ray reads it, with the warning returned.
fn read_input(
    input: &Input,
    dialect: Option<eval::Dialect>,
    sources: &mut SourceMap,
) -> Result<(FileId, Option<Diagnostic>), Failure> {
    let fail = |sources: &mut SourceMap, d: Diagnostic| Failure {
        sources: std::mem::take(sources),
        diagnostics: vec![d],
        debug: String::new(),
    };
    match input {
        Input::Text { name, text } => {
            Ok((sources.add(name.clone(), None, crate::source::normalise_text(text).into()), None))
        }
        Input::File(path) => {
            let display = path.display().to_string();
            match read_source(path) {
                Ok(text) => Ok((sources.add(display, Some(absolute(path)), text.into()), None)),
                Err(ReadError::Io(e)) => {
                    let d = Diagnostic::global(
                        "rayscene::read",
                        format!("cannot read scene file `{display}`: {}", io_reason(&e)),
                    )
                    .with_help("check the path; scene files are read relative to the current directory");
                    Err(fail(sources, d))
                }
                Err(ReadError::Utf8 { latin1: (text, offset), .. })
                    if dialect.unwrap_or(eval::Dialect::of_path(path)) == eval::Dialect::Pov =>
                {
                    let file = sources.add(display, Some(absolute(path)), text.into());
                    Ok((file, Some(crate::source::latin1_warning(file, offset))))
                }
                Err(ReadError::Utf8 { text, offset, .. }) => {
                    let file = sources.add(display, Some(path.to_path_buf()), text.into());
                    Err(fail(sources, utf8_error(file, offset)))
                }
            }
        }
    }
}

fn absolute(path: &Path) -> PathBuf {
    std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf())
}

fn on_big_stack<T: Send + 'static>(f: impl FnOnce() -> Result<T, Failure> + Send + 'static) -> Result<T, Failure> {
    match std::thread::Builder::new().name("rayscene-load".into()).stack_size(STACK_SIZE).spawn(f) {
        Ok(thread) => thread.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic)),
        Err(e) => Err(stack_failure(&e)),
    }
}

fn stack_failure(e: &std::io::Error) -> Failure {
    let d = Diagnostic::global("rayscene::resources", format!("cannot start the scene loading thread: {e}")).with_help(
        format!("it needs {} MiB of address space for its stack; raise the limit (`ulimit -v`)", STACK_SIZE >> 20),
    );
    Failure { sources: SourceMap::default(), diagnostics: vec![d], debug: String::new() }
}
