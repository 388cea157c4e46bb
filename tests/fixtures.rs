//! Snapshot tests over fixture folders. Adding a case means adding a file:
//!
//! - `fixtures/parse/ok/*.scn`: the AST dump (`rayscene dump --ast`);
//! - `fixtures/parse/err/*.scn`: the rendered report for a syntax error;
//! - `fixtures/eval/ok/*.scn`: `#debug` output, warnings and the flattened scene
//!   (`rayscene dump --scene`);
//! - `fixtures/eval/err/*.scn`: the rendered report for an evaluation error.
//!
//! Reports are rendered without colour at a fixed width. Review changed snapshots
//! with `cargo insta review` (or set `INSTA_UPDATE=always` to accept them).

mod common;

use rayscene::eval::{Limits, Options};
use rayscene::load;

/// A fixed memory budget, so that reports that name it are the same on every machine.
fn options() -> Options {
    Options { image: (320, 240), limits: Limits { max_memory: 1 << 30, ..Limits::default() }, ..Options::default() }
}

#[test]
fn parse_ok() {
    insta::glob!("fixtures/parse/ok/*.scn", |path| {
        let path = common::relative(path);
        match load::dump_ast(&path) {
            Ok(l) => insta::assert_snapshot!(l.value),
            Err(f) => {
                panic!("{} should parse:\n{}", path.display(), common::render_reports(&f.diagnostics, &f.sources))
            }
        }
    });
}

#[test]
fn parse_err() {
    insta::glob!("fixtures/parse/err/*.scn", |path| {
        let path = common::relative(path);
        match load::dump_ast(&path) {
            Ok(_) => panic!("{} should fail to parse", path.display()),
            Err(f) => insta::assert_snapshot!(common::render_reports(&f.diagnostics, &f.sources)),
        }
    });
}

#[test]
fn eval_ok() {
    insta::glob!("fixtures/eval/ok/*.{scn,pov}", |path| {
        let path = common::relative(path);
        match load::dump_scene(&path, &options()) {
            Ok(l) => {
                let mut out = String::new();
                if !l.debug.is_empty() {
                    out.push_str("-- #debug\n");
                    out.push_str(&l.debug);
                    if !l.debug.ends_with('\n') {
                        out.push('\n');
                    }
                }
                if !l.warnings.is_empty() {
                    out.push_str("-- warnings\n");
                    out.push_str(&common::render_reports(&l.warnings, &l.sources));
                }
                out.push_str("-- scene\n");
                out.push_str(&l.value);
                insta::assert_snapshot!(out);
            }
            Err(f) => {
                panic!("{} should evaluate:\n{}", path.display(), common::render_reports(&f.diagnostics, &f.sources))
            }
        }
    });
}

#[test]
fn eval_err() {
    insta::glob!("fixtures/eval/err/*.scn", |path| {
        let path = common::relative(path);
        match load::dump_scene(&path, &options()) {
            Ok(_) => panic!("{} should fail to evaluate", path.display()),
            Err(f) => {
                let mut out = String::new();
                if !f.debug.is_empty() {
                    out.push_str("-- #debug\n");
                    out.push_str(&f.debug);
                    out.push('\n');
                }
                out.push_str(&common::render_reports(&f.diagnostics, &f.sources));
                insta::assert_snapshot!(out);
            }
        }
    });
}
