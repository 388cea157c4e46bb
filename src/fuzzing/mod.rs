//! Entry points for fuzzers: the cargo-fuzz targets in `fuzz/` and the time-boxed
//! structured fuzz test (`tests/fuzz.rs`) call these, so both run exactly the same
//! checks, and the targets' bodies build and run on a stable toolchain.
//!
//! Each function runs one stage of the pipeline in-process on arbitrary input and
//! panics if an invariant breaks. The invariants are the product's promises for any
//! input: no panic; a failure is at least one error diagnostic; every span points
//! inside a loaded file, on character boundaries; every report renders; and a file is
//! read the same on one thread and on several. Limits are small so that every input
//! finishes quickly.

pub mod generate;

use crate::budget;
use crate::diag::{Diagnostic, SourceMap};
use crate::eval::{Limits, Options};
use crate::load::{self, Failure};
use crate::render::{self, RenderOptions};
use crate::syntax::{self, ReadPlan, intern::Interner, printer};

/// Options for fuzzing: an 8x6 image and limits that keep every input fast.
pub fn options() -> Options {
    Options {
        image: (8, 6),
        limits: Limits {
            max_loop_iterations: 20_000,
            max_macro_calls: 20_000,
            max_memory: 64 << 20,
            ..Limits::default()
        },
        threads: Some(1),
        // No folder may be written to: `#fopen ... write` in a generated scene is an
        // error, so fuzzing never creates a file.
        write_dirs: Vec::new(),
        ..Options::default()
    }
}

/// The reader alone: structural scan, grammar and lowering, then the syntax tree
/// printer. The tree (or the errors) must be the same when the file is read in many
/// small stretches on several threads.
pub fn parse(data: &[u8]) {
    // On a stack as large as the loader's: an accepted expression of 10,000 terms is a
    // tree that deep, and printing it recurses as deep.
    std::thread::scope(|scope| {
        let reading = std::thread::Builder::new()
            .stack_size(syntax::PARSE_STACK)
            .spawn_scoped(scope, || parse_here(data))
            .expect("start the reading thread");
        if let Err(panic) = reading.join() {
            std::panic::resume_unwind(panic);
        }
    });
}

fn parse_here(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let file = crate::diag::FileId(0);
    let read = |plan: ReadPlan| {
        let mut names = Interner::default();
        syntax::parse(&text, file, &mut names, plan).map(|ast| printer::print(&ast, &names))
    };
    let sequential = read(ReadPlan::SEQUENTIAL);
    let mut sources = SourceMap::default();
    sources.add("fuzz.scn".into(), None, text.as_ref().into());
    if let Err(errors) = &sequential {
        check_failure(errors, &sources);
    }
    let parallel = read(ReadPlan { threads: 2, stretch_bytes: 48 });
    assert_eq!(sequential, parallel, "reading on several threads differs from reading on one");
}

/// Reads and evaluates `data` as `rayscene check` does; the loaded scene, if any.
pub fn check(data: &[u8]) -> Option<crate::scene::Scene> {
    let text = String::from_utf8_lossy(data);
    match load::load_scene_text("fuzz.scn", &text, &options()) {
        Ok(loaded) => {
            check_diagnostics(&loaded.warnings, &loaded.sources);
            assert!(loaded.warnings.iter().all(|w| !w.is_error()), "an error among the warnings");
            Some(loaded.value)
        }
        Err(f) => {
            check_loaded_failure(&f);
            None
        }
    }
}

/// [`check`], then a render at 8x6 of a scene that loaded; whether it rendered.
pub fn render(data: &[u8]) -> bool {
    let Some(scene) = check(data) else { return false };
    let (w, h) = options().image;
    assert!(budget::image_bytes(w, h) < options().limits.max_memory);
    let opts = RenderOptions { width: w, height: h, threads: Some(1), antialias: None, ..RenderOptions::default() };
    let Ok((image, _)) = render::render(scene, &opts, &|_| {}) else { return false };
    assert_eq!(image.pixels.len(), (w * h) as usize);
    let bytes = crate::image::encode(&image, 1.0);
    assert_eq!(bytes.len(), image.pixels.len() * 3);
    true
}

fn check_loaded_failure(f: &Failure) {
    check_failure(&f.diagnostics, &f.sources);
}

/// A failure holds at least one error, and every diagnostic is sound.
fn check_failure(diagnostics: &[Diagnostic], sources: &SourceMap) {
    assert!(diagnostics.iter().any(Diagnostic::is_error), "a failure without an error: {diagnostics:?}");
    check_diagnostics(diagnostics, sources);
}

/// Every span (and note) lies inside a loaded file, on character boundaries, and every
/// report renders.
fn check_diagnostics(diagnostics: &[Diagnostic], sources: &SourceMap) {
    for d in diagnostics {
        assert!(!d.message.is_empty(), "a diagnostic without a message");
        let spans = d.span.iter().chain(d.notes.iter().map(|n| &n.span));
        for span in spans {
            assert!((span.file.0 as usize) < sources.len(), "{}: span in unknown file {:?}", d.message, span);
            let text = &sources.get(span.file).text;
            let (start, end) = (span.start as usize, span.end as usize);
            assert!(
                start <= end && end <= text.len(),
                "{}: span {start}..{end} outside {} bytes",
                d.message,
                text.len()
            );
            assert!(
                text.is_char_boundary(start) || d.code == "rayscene::utf8",
                "{}: span starts inside a character",
                d.message
            );
        }
    }
    render_reports(diagnostics, sources);
}

#[cfg(feature = "cli")]
fn render_reports(diagnostics: &[Diagnostic], sources: &SourceMap) {
    let text = crate::report::render_plain(diagnostics, sources, 80);
    assert!(!text.bytes().any(|b| b == 0x1b), "an escape character in a report");
}

#[cfg(not(feature = "cli"))]
fn render_reports(diagnostics: &[Diagnostic], sources: &SourceMap) {
    for d in diagnostics {
        let _ = crate::report::Report::new(d, sources);
    }
}
