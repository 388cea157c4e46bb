//! The `rayscene` command line: argument parsing, the only place that prints.
//!
//! Exit status: 0 success; 1 the scene or its files are at fault (a diagnostic is
//! printed); 2 the command line is wrong.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

use clap::{Args, Parser, Subcommand};
use miette::{GraphicalReportHandler, GraphicalTheme};

use rayscene::budget;
use rayscene::diag::{Diagnostic, SourceMap};
use rayscene::eval::{Define, Limits, Options};
use rayscene::image::{self, Format};
use rayscene::load::{self, Failure, LoadStats, Loaded};
use rayscene::render::{self, Antialias, RenderOptions, RenderStats};
use rayscene::report::{self, printable};
use rayscene::scene::Scene;

/// Images larger than this many pixels are refused before anything is allocated.
const MAX_PIXELS: u64 = 1 << 28;

#[derive(Parser)]
#[command(name = "rayscene", version, about = "Render POV-like .scn scene files", propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Render a scene to a PPM or PNG image.
    Render(RenderArgs),
    /// Parse and evaluate a scene without rendering it, and print a summary.
    Check(CheckArgs),
    /// Print the syntax tree or the flattened scene.
    Dump(DumpArgs),
}

#[derive(Args)]
struct SceneArgs {
    /// The scene file (.scn, or a .pov file within the supported language).
    scene: PathBuf,
    /// Image width in pixels (also `image_width` in the scene).
    #[arg(short = 'W', long = "width", default_value_t = 800, value_parser = clap::value_parser!(u32).range(1..))]
    width: u32,
    /// Image height in pixels (also `image_height` in the scene).
    #[arg(short = 'H', long = "height", default_value_t = 600, value_parser = clap::value_parser!(u32).range(1..))]
    height: u32,
    /// Add a folder to the #include search path.
    #[arg(short = 'I', long = "include", value_name = "DIR")]
    include: Vec<PathBuf>,
    /// Let #fopen write files under this folder too (besides the current folder and
    /// the scene's folder).
    #[arg(long = "allow-write", value_name = "DIR")]
    allow_write: Vec<PathBuf>,
    /// Declare NAME as a float or a "quoted string" before the scene is read.
    #[arg(short = 'D', long = "define", value_name = "NAME=VALUE", value_parser = parse_define)]
    define: Vec<(String, Define)>,
    /// Stop with an error after this many #while/#for iterations in total.
    #[arg(long, value_name = "N", default_value_t = Limits::default().max_loop_iterations)]
    max_loop_iterations: u64,
    /// Stop with an error after this many macro calls in total.
    #[arg(long, value_name = "N", default_value_t = Limits::default().max_macro_calls)]
    max_macro_calls: u64,
    /// Read the scene with POV-Ray's rules (pov) or rayscene's (scn); default: from the
    /// file's extension (.pov and .inc are pov, anything else scn).
    #[arg(long, value_enum)]
    dialect: Option<DialectArg>,
    /// Memory for the image, the scene's tables and the scene's strings, such as 2G or
    /// 512M (default: half the machine's memory). What cannot fit is refused up front.
    #[arg(long, value_name = "SIZE", value_parser = parse_memory)]
    max_memory: Option<u64>,
}

#[derive(Args)]
struct RenderArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Output file; the extension picks the format (.ppm or .png). Default: the scene's
    /// name with .ppm, in the current folder.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: Option<PathBuf>,
    /// Anti-aliasing: N x N jittered samples per pixel (deterministic). With
    /// --aa-threshold, only where neighbours differ.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=16))]
    aa: Option<u32>,
    /// Adaptive anti-aliasing as POV-Ray's +A: supersample (3 x 3 unless --aa says
    /// otherwise) only pixels that differ from a neighbour by at least T.
    #[arg(long, value_name = "T", value_parser = parse_threshold)]
    aa_threshold: Option<f64>,
    /// Number of threads for rendering and for reading a large scene (default: all
    /// cores). The image is the same for any value.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=1024))]
    threads: Option<u32>,
    /// Print times and ray counts on stderr.
    #[arg(long)]
    stats: bool,
    /// No progress bar.
    #[arg(short, long)]
    quiet: bool,
}

#[derive(Args)]
struct CheckArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Print parse and evaluation times on stderr.
    #[arg(long)]
    stats: bool,
}

#[derive(Args)]
#[group(id = "what", required = true, multiple = false)]
struct DumpArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Print the syntax tree.
    #[arg(long, group = "what")]
    ast: bool,
    /// Print the flattened scene: camera, lights, objects with world matrices and materials.
    #[arg(long = "scene", group = "what")]
    scene_dump: bool,
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return command_line_error(&e),
    };
    let scene_args = match &cli.command {
        Command::Render(a) => &a.scene,
        Command::Check(a) => &a.scene,
        Command::Dump(a) => &a.scene,
    };
    rayscene::syntax::limit_parse_work(scene_args.max_memory.unwrap_or_else(budget::default_limit));
    let result = match cli.command {
        Command::Render(a) => render_command(a),
        Command::Check(a) => check_command(a),
        Command::Dump(a) => dump_command(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(code) => code,
    }
}

fn parse_threshold(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(t) if t >= 0.0 && t.is_finite() => Ok(t),
        _ => Err(format!("`{s}` is not a threshold (a number of at least 0, such as 0.3)")),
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

fn parse_memory(s: &str) -> Result<u64, String> {
    budget::parse_size(s)
        .ok_or_else(|| format!("`{s}` is not a size (bytes, or a number with K, M, G or T, such as 2G)"))
}

fn parse_define(s: &str) -> Result<(String, Define), String> {
    let (name, value) = s.split_once('=').ok_or("expected NAME=VALUE")?;
    let valid_name = name.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !valid_name {
        return Err(format!("`{name}` is not a valid identifier"));
    }
    if rayscene::syntax::keywords::all_keywords().contains(&name) {
        return Err(format!("`{name}` is a keyword"));
    }
    let value = if let Some(s) = value.strip_prefix('"').and_then(|v| v.strip_suffix('"')) {
        // The same escapes as a string in a scene.
        Define::Str(rayscene::syntax::unescape(s))
    } else {
        let not_a_value = || format!("`{value}` is neither a number nor a \"quoted string\"");
        let f: f64 = value.trim().parse().map_err(|_| not_a_value())?;
        // Rust also reads `inf` and `nan`, which the scene language has no way to write.
        if !f.is_finite() {
            return Err(not_a_value());
        }
        Define::Float(f)
    };
    Ok((name.to_string(), value))
}

impl SceneArgs {
    /// Where the scene may write files: the current folder, the scene's folder and
    /// each `--allow-write` folder.
    fn write_dirs(&self) -> Vec<PathBuf> {
        let scene_dir = match self.scene.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        [PathBuf::from("."), scene_dir].into_iter().chain(self.allow_write.iter().cloned()).collect()
    }

    fn options(&self) -> Options {
        Options {
            image: (self.width, self.height),
            clock: 0.0,
            include_dirs: self.include.clone(),
            defines: self.define.clone(),
            limits: Limits {
                max_loop_iterations: self.max_loop_iterations,
                max_macro_calls: self.max_macro_calls,
                max_memory: self.max_memory.unwrap_or_else(budget::default_limit),
                ..Limits::default()
            },
            threads: None,
            dialect: self.dialect.map(|d| match d {
                DialectArg::Pov => rayscene::eval::Dialect::Pov,
                DialectArg::Scn => rayscene::eval::Dialect::Scn,
            }),
            write_dirs: self.write_dirs(),
        }
    }
}

/// `--dialect`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum DialectArg {
    /// POV-Ray's own rules, as for a .pov file.
    Pov,
    /// rayscene's rules, as for a .scn file.
    Scn,
}

/// How a command ends early: with this exit status, after saying why where it could.
type Outcome = Result<(), ExitCode>;

fn render_command(a: RenderArgs) -> Outcome {
    let (w, h) = (a.scene.width, a.scene.height);
    let memory_limit = a.scene.max_memory.unwrap_or_else(budget::default_limit);
    check_image_size(w, h, memory_limit)?;
    let output = a.output.clone().unwrap_or_else(|| default_output(&a.scene.scene));
    let Some(format) = Format::from_path(&output) else {
        return fail_plain(&format!(
            "cannot write `{}`: unknown image format; use a .ppm or .png file name",
            output.display()
        ));
    };
    check_output(&output, &a.scene.scene)?;
    // An interrupt while the image is written must not leave the temporary file behind.
    let _ = ctrlc::set_handler(|| {
        image::remove_partial_output();
        std::process::exit(130);
    });
    let options = Options { threads: a.threads.map(|t| t as usize), ..a.scene.options() };
    let loaded = load::load_scene(&a.scene.scene, &options).map_err(report_failure)?;
    print_debug_and_warnings(&loaded.debug, &loaded.warnings, &loaded.sources)?;
    refuse_overwriting_sources(&output, &loaded.sources)?;
    check_render_memory(loaded.stats.table_bytes, w, h, memory_limit)?;
    render_and_write(&a, loaded, &output, format)
}

/// Renders a loaded scene and writes the image.
fn render_and_write(a: &RenderArgs, loaded: Loaded<Scene>, output: &Path, format: Format) -> Outcome {
    let (w, h) = (a.scene.width, a.scene.height);
    let (objects, lights) = (loaded.value.object_count(), loaded.value.lights.len());
    let gamma = loaded.value.settings.assumed_gamma;
    let antialias = match (a.aa, a.aa_threshold) {
        (None | Some(1), None) => None,
        (grid, threshold) => Some(Antialias { grid: grid.unwrap_or(3), threshold }),
    };
    let opts = RenderOptions { width: w, height: h, threads: a.threads.map(|t| t as usize), antialias };
    let bar = progress_bar(u64::from(w) * u64::from(h), a.quiet);
    let tick = |n: u64| {
        if let Some(b) = &bar {
            b.inc(n)
        }
    };
    let rendered = render::render(loaded.value, &opts, &tick);
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let (image, stats) = match rendered {
        Ok(r) => r,
        Err(e) => return fail_plain(&e.to_string()),
    };
    if stats.rays.truncated_samples > 0 {
        err(&format!(
            "warning: {} samples stopped after {} rays each; transparent surfaces with reflections multiply rays\n",
            stats.rays.truncated_samples,
            render::trace::MAX_RAYS_PER_SAMPLE
        ))?;
    }
    print_diagnostics(&rayscene::eval::gradient_warnings(&loaded.gradient_checks), &loaded.sources)?;
    let write_start = Instant::now();
    let bytes = image::encode(&image, gamma);
    drop(image);
    if let Err(e) = image::write(output, format, w, h, &bytes) {
        return fail_plain(&format!("cannot write `{}`: {}", output.display(), rayscene::source::io_reason(&e)));
    }
    if a.stats {
        print_render_stats(&loaded.stats, &stats, write_start.elapsed(), objects, lights)?;
    }
    Ok(())
}

/// Refuses, before anything is read, an image too large to count or to fit the memory
/// budget: a command-line error.
fn check_image_size(w: u32, h: u32, memory_limit: u64) -> Outcome {
    if u64::from(w) * u64::from(h) > MAX_PIXELS {
        err(&format!("error: an image of {w}x{h} pixels is too large (the limit is {MAX_PIXELS} pixels)\n"))?;
        return Err(ExitCode::from(2));
    }
    let needed = budget::image_bytes(w, h);
    if needed > memory_limit {
        err(&format!(
            "error: an image of {w}x{h} pixels needs about {} to render, more than the memory budget of {}\n  \
             help: render a smaller image, or raise the budget with `--max-memory`\n",
            budget::size_text(needed),
            budget::size_text(memory_limit)
        ))?;
        return Err(ExitCode::from(2));
    }
    Ok(())
}

/// Refuses a scene whose tables and image together pass the memory budget, before the
/// image is allocated.
fn check_render_memory(table_bytes: u64, w: u32, h: u32, memory_limit: u64) -> Outcome {
    let image = budget::image_bytes(w, h);
    if table_bytes.saturating_add(image) <= memory_limit {
        return Ok(());
    }
    fail_plain(&format!(
        "the scene ({}) and a {w}x{h} image ({}) need more than the memory budget of {}; \
         render a smaller image, or raise the budget with `--max-memory`",
        budget::size_text(table_bytes),
        budget::size_text(image),
        budget::size_text(memory_limit)
    ))
}

/// The scene's file name with `.ppm`, in the current folder. Built from the name's
/// bytes, so a name that is not UTF-8 keeps them.
fn default_output(scene: &Path) -> PathBuf {
    let mut name = scene.file_stem().map(|s| s.to_os_string()).unwrap_or_else(|| "scene".into());
    name.push(".ppm");
    PathBuf::from(name)
}

/// The output's folder must exist, the output must be a file that can be written, and
/// it must not be the scene itself.
fn check_output(output: &Path, scene: &Path) -> Outcome {
    if let Some(dir) = output.parent().filter(|d| !d.as_os_str().is_empty() && !d.is_dir()) {
        return fail_plain(&format!(
            "cannot write `{}`: the folder `{}` does not exist",
            output.display(),
            dir.display()
        ));
    }
    if image::is_same_file(output, scene) {
        return refuse_overwrite(output, "the scene file itself");
    }
    if let Err(e) = image::check_writable(output) {
        return fail_plain(&format!("cannot write `{}`: {}", output.display(), rayscene::source::io_reason(&e)));
    }
    Ok(())
}

/// Refuses to write the image over a file the scene read: an include, or the scene.
fn refuse_overwriting_sources(output: &Path, sources: &SourceMap) -> Outcome {
    match sources.files().find(|f| f.path.as_deref().is_some_and(|p| image::is_same_file(output, p))) {
        Some(f) => refuse_overwrite(output, &format!("`{}`, which the scene reads", printable(&f.name, false))),
        None => Ok(()),
    }
}

fn refuse_overwrite(output: &Path, what: &str) -> Outcome {
    let d = Diagnostic::global(
        "rayscene::output",
        format!("refusing to write the image to `{}`: it is {what}", output.display()),
    )
    .with_help("name the image with `-o FILE.png` or `-o FILE.ppm`");
    print_diagnostics(&[d], &SourceMap::default())?;
    Err(ExitCode::from(2))
}

fn check_command(a: CheckArgs) -> Outcome {
    let loaded = load::load_scene(&a.scene.scene, &a.scene.options()).map_err(report_failure)?;
    print_debug_and_warnings(&loaded.debug, &loaded.warnings, &loaded.sources)?;
    let scene = &loaded.value;
    let warnings = loaded.warnings.len();
    out(&format!(
        "{}: ok, {} object{}, {} light{}{}\n",
        printable(&a.scene.scene.display().to_string(), false),
        scene.object_count(),
        plural(scene.object_count()),
        scene.lights.len(),
        plural(scene.lights.len()),
        if warnings > 0 { format!(", {warnings} warning{}", plural(warnings)) } else { String::new() }
    ))?;
    if a.stats {
        let s = &loaded.stats;
        err(&format!(
            "parse      {}\nevaluate   {}  ({} loop iterations)\nflatten    {}\n\
             objects    {} ({} bounded, {} planes), {} lights\n",
            secs(s.parse),
            secs(s.evaluate),
            s.loop_iterations,
            secs(s.flatten),
            scene.object_count(),
            scene.objects.len(),
            scene.unbounded.len(),
            scene.lights.len()
        ))?;
    }
    Ok(())
}

fn dump_command(a: DumpArgs) -> Outcome {
    let result: Result<Loaded<String>, Failure> =
        if a.ast { load::dump_ast(&a.scene.scene) } else { load::dump_scene(&a.scene.scene, &a.scene.options()) };
    let loaded = result.map_err(report_failure)?;
    print_debug_and_warnings(&loaded.debug, &loaded.warnings, &loaded.sources)?;
    out(&loaded.value)
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

fn secs(d: Duration) -> String {
    format!("{:8.3} s", d.as_secs_f64())
}

fn print_render_stats(load: &LoadStats, r: &RenderStats, write: Duration, objects: usize, lights: usize) -> Outcome {
    let rays = r.rays;
    let per_sec = rays.total() as f64 / r.render.as_secs_f64().max(1e-9);
    let lines = [
        format!("parse      {}", secs(load.parse)),
        format!("evaluate   {}", secs(load.evaluate)),
        format!(
            "build      {}  (flatten {:.3} s, bvh {:.3} s)",
            secs(load.flatten + r.build),
            load.flatten.as_secs_f64(),
            r.build.as_secs_f64()
        ),
        format!("render     {}  ({} threads)", secs(r.render), r.threads),
        format!("write      {}", secs(write)),
        format!("objects    {objects}, lights {lights}"),
        format!(
            "rays       {} (primary {}, shadow {}, reflected {}, refracted {})",
            rays.total(),
            rays.primary,
            rays.shadow,
            rays.reflected,
            rays.refracted
        ),
        format!(
            "speed      {:.2} M rays/s ({:.2} M rays/s per thread)",
            per_sec / 1e6,
            per_sec / 1e6 / r.threads.max(1) as f64
        ),
    ];
    err(&(lines.join("\n") + "\n"))
}

fn progress_bar(total: u64, quiet: bool) -> Option<indicatif::ProgressBar> {
    if quiet || !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new(total);
    let style = indicatif::ProgressStyle::with_template(
        "{spinner} rendering [{bar:40}] {percent:>3}% {elapsed_precise} eta {eta}",
    )
    .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
    .progress_chars("=> ");
    bar.set_style(style);
    Some(bar)
}

/// Writes to standard output. A reader that went away (`| head`) ends the command
/// quietly and successfully: it has what it wanted. Any other failure (a full disk) is
/// an error, said on standard error.
fn out(text: &str) -> Outcome {
    let mut stdout = std::io::stdout().lock();
    match stdout.write_all(text.as_bytes()).and_then(|()| stdout.flush()) {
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
fn err(text: &str) -> Outcome {
    let mut stderr = std::io::stderr().lock();
    stderr.write_all(text.as_bytes()).and_then(|()| stderr.flush()).map_err(|_| ExitCode::from(1))
}

fn handler() -> GraphicalReportHandler {
    let terminal = std::io::stderr().is_terminal();
    let theme = if terminal { GraphicalTheme::unicode() } else { GraphicalTheme::unicode_nocolor() };
    GraphicalReportHandler::new_themed(theme).with_width(100)
}

/// Prints every warning and the first errors, then how many errors were left out.
fn print_diagnostics(diagnostics: &[Diagnostic], sources: &SourceMap) -> Outcome {
    let handler = handler();
    let (shown, more) = report::selection(diagnostics);
    for d in shown {
        err(&report::render(&handler, d, sources))?;
    }
    more.map_or(Ok(()), |line| err(&line))
}

fn print_debug_and_warnings(debug: &str, warnings: &[Diagnostic], sources: &SourceMap) -> Outcome {
    if !debug.is_empty() {
        let mut text = printable(debug, true).into_owned();
        if !text.ends_with('\n') {
            text.push('\n');
        }
        err(&text)?;
    }
    print_diagnostics(warnings, sources)
}

fn report_failure(f: Failure) -> ExitCode {
    let _ = print_debug_and_warnings(&f.debug, &[], &f.sources)
        .and_then(|()| print_diagnostics(&f.diagnostics, &f.sources));
    ExitCode::from(1)
}

/// Reports a problem with no place in a scene file; always ends the command with 1.
fn fail_plain(message: &str) -> Outcome {
    let _ = print_diagnostics(&[Diagnostic::global("rayscene::output", message)], &SourceMap::default());
    Err(ExitCode::from(1))
}
