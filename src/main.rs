//! The `rayscene` command line: argument parsing and dispatch. Only the `cli` module
//! and this file print.
//!
//! Exit status: 0 success; 1 the scene or its files are at fault (a diagnostic is
//! printed); 2 the command line is wrong.

mod cli;

use std::process::ExitCode;

use clap::Parser;

use cli::args::{Cli, Command};

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return command_line_error(&e),
    };
    let max_memory = match &cli.command {
        Command::Render(a) | Command::Watch(a) => a.scene.max_memory,
        Command::Check(a) => a.scene.max_memory,
        Command::Dump(a) => a.scene.max_memory,
        Command::Merge(_) | Command::Completions(_) | Command::Man => None,
    };
    rayscene::syntax::limit_parse_work(max_memory.unwrap_or_else(rayscene::budget::default_limit));
    let result = match cli.command {
        Command::Render(a) => cli::render_command(a),
        Command::Watch(a) => cli::watch_command(a),
        Command::Check(a) => cli::check_command(a),
        Command::Dump(a) => cli::dump_command(a),
        Command::Merge(a) => cli::merge_command(a),
        Command::Completions(a) => cli::completions_command(a),
        Command::Man => cli::man_command(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(code) => code,
    }
}

/// Prints clap's help, version or error, and exits as clap would, unless the printing
/// failed for another reason than a reader that went away: then with status 1.
fn command_line_error(e: &clap::Error) -> ExitCode {
    let code = u8::try_from(e.exit_code()).unwrap_or(2);
    match e.print() {
        Err(err) if err.kind() != std::io::ErrorKind::BrokenPipe => ExitCode::from(code.max(1)),
        _ => ExitCode::from(code),
    }
}
