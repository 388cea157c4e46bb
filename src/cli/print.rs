//! Everything the command line says: standard output, standard error, diagnostics.

use std::io::{IsTerminal, Write};
use std::process::ExitCode;

use miette::{GraphicalReportHandler, GraphicalTheme};

use rayscene::diag::{Diagnostic, SourceMap};
use rayscene::load::Failure;
use rayscene::report::{self, printable};

/// How a command ends early: with this exit status, after saying why where it could.
pub type Outcome = Result<(), ExitCode>;

/// Writes to standard output. A reader that went away (`| head`) ends the command
/// quietly and successfully: it has what it wanted. Any other failure (a full disk) is
/// an error, said on standard error.
pub fn out(text: &str) -> Outcome {
    out_bytes(text.as_bytes())
}

pub fn out_bytes(bytes: &[u8]) -> Outcome {
    let mut stdout = std::io::stdout().lock();
    match stdout.write_all(bytes).and_then(|()| stdout.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(ExitCode::SUCCESS),
        Err(e) => {
            let _ = err(&format!("error: cannot write to standard output: {}\n", rayscene::source::io_reason(&e)));
            Err(ExitCode::from(1))
        }
    }
}

/// Writes to standard error. When even that fails there is no one left to tell: the
/// command ends with status 1.
pub fn err(text: &str) -> Outcome {
    let mut stderr = std::io::stderr().lock();
    stderr.write_all(text.as_bytes()).and_then(|()| stderr.flush()).map_err(|_| ExitCode::from(1))
}

fn handler() -> GraphicalReportHandler {
    let terminal = std::io::stderr().is_terminal();
    let theme = if terminal { GraphicalTheme::unicode() } else { GraphicalTheme::unicode_nocolor() };
    GraphicalReportHandler::new_themed(theme).with_width(100)
}

/// Prints every warning and the first errors, then how many errors were left out.
pub fn print_diagnostics(diagnostics: &[Diagnostic], sources: &SourceMap) -> Outcome {
    let handler = handler();
    let (shown, more) = report::selection(diagnostics);
    for d in shown {
        err(&report::render(&handler, d, sources))?;
    }
    more.map_or(Ok(()), |line| err(&line))
}

pub fn print_debug_and_warnings(debug: &str, warnings: &[Diagnostic], sources: &SourceMap) -> Outcome {
    if !debug.is_empty() {
        let mut text = printable(debug, true).into_owned();
        if !text.ends_with('\n') {
            text.push('\n');
        }
        err(&text)?;
    }
    print_diagnostics(warnings, sources)
}

pub fn report_failure(f: &Failure) -> ExitCode {
    let _ = print_debug_and_warnings(&f.debug, &[], &f.sources)
        .and_then(|()| print_diagnostics(&f.diagnostics, &f.sources));
    ExitCode::from(1)
}

/// Reports a problem with no place in a scene file; always ends the command with 1.
pub fn fail_plain(message: &str) -> Outcome {
    fail_coded("rayscene::output", message)
}

/// `fail_plain` with the diagnostic's code.
pub fn fail_coded(code: &'static str, message: &str) -> Outcome {
    let _ = print_diagnostics(&[Diagnostic::global(code, message)], &SourceMap::default());
    Err(ExitCode::from(1))
}

/// Reports a mistake on the command line, with a hint; ends the command with 2.
pub fn fail_usage(message: &str, help: &str) -> Outcome {
    let mut text = format!("error: {message}\n");
    if !help.is_empty() {
        text.push_str(&format!("  help: {help}\n"));
    }
    err(&text)?;
    Err(ExitCode::from(2))
}

pub fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}
