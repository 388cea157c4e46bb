//! The `rayscene` command line: argument parsing, the only place that prints.
//!
//! Exit status: 0 success; 1 the scene or its files are at fault (a diagnostic is
//! printed); 2 the command line is wrong.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

use clap::{Args, Parser, Subcommand};
use miette::{GraphicalReportHandler, GraphicalTheme};

use rayscene::diag::{Diagnostic, SourceMap};
use rayscene::eval::{Define, Limits, Options};
use rayscene::image::{self, Format};
use rayscene::load::{self, Failure, LoadStats, Loaded};
use rayscene::render::{self, Antialias, RenderOptions, RenderStats};
use rayscene::report::Report;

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
    let cli = Cli::parse();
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
    fn options(&self) -> Options {
        Options {
            image: (self.width, self.height),
            clock: 0.0,
            include_dirs: self.include.clone(),
            defines: self.define.clone(),
            limits: Limits {
                max_loop_iterations: self.max_loop_iterations,
                max_macro_calls: self.max_macro_calls,
                ..Limits::default()
            },
            threads: None,
            dialect: self.dialect.map(|d| match d {
                DialectArg::Pov => rayscene::eval::Dialect::Pov,
                DialectArg::Scn => rayscene::eval::Dialect::Scn,
            }),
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

fn render_command(a: RenderArgs) -> Result<(), ExitCode> {
    let (w, h) = (a.scene.width, a.scene.height);
    if u64::from(w) * u64::from(h) > MAX_PIXELS {
        eprintln!("error: an image of {w}x{h} pixels is too large (the limit is {MAX_PIXELS} pixels)");
        return Err(ExitCode::from(2));
    }
    let output = a.output.clone().unwrap_or_else(|| default_output(&a.scene.scene));
    let Some(format) = Format::from_path(&output) else {
        return fail_plain(&format!(
            "cannot write `{}`: unknown image format; use a .ppm or .png file name",
            output.display()
        ));
    };
    if let Some(dir) = output.parent().filter(|d| !d.as_os_str().is_empty() && !d.is_dir()) {
        return fail_plain(&format!(
            "cannot write `{}`: the folder `{}` does not exist",
            output.display(),
            dir.display()
        ));
    }
    if let Err(e) = image::check_writable(&output) {
        return fail_plain(&format!("cannot write `{}`: {}", output.display(), rayscene::source::io_reason(&e)));
    }
    // An interrupt while the image is written must not leave the temporary file behind.
    let _ = ctrlc::set_handler(|| {
        image::remove_partial_output();
        std::process::exit(130);
    });
    let options = Options { threads: a.threads.map(|t| t as usize), ..a.scene.options() };
    let loaded = load::load_scene(&a.scene.scene, &options).map_err(report_failure)?;
    print_debug_and_warnings(&loaded.debug, &loaded.warnings, &loaded.sources);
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
    let (image, stats) = render::render(loaded.value, &opts, &tick).map_err(|e| {
        eprintln!("error: {e}");
        ExitCode::from(1)
    })?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    if stats.rays.truncated_samples > 0 {
        eprintln!(
            "warning: {} samples stopped after {} rays each; transparent surfaces with reflections multiply rays",
            stats.rays.truncated_samples,
            render::trace::MAX_RAYS_PER_SAMPLE
        );
    }
    let write_start = Instant::now();
    let bytes = image::encode(&image, gamma);
    if let Err(e) = image::write(&output, format, w, h, &bytes) {
        return fail_plain(&format!("cannot write `{}`: {}", output.display(), rayscene::source::io_reason(&e)));
    }
    if a.stats {
        print_render_stats(&loaded.stats, &stats, write_start.elapsed(), objects, lights);
    }
    Ok(())
}

fn default_output(scene: &Path) -> PathBuf {
    let stem = scene.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "scene".into());
    PathBuf::from(format!("{stem}.ppm"))
}

fn check_command(a: CheckArgs) -> Result<(), ExitCode> {
    let loaded = load::load_scene(&a.scene.scene, &a.scene.options()).map_err(report_failure)?;
    print_debug_and_warnings(&loaded.debug, &loaded.warnings, &loaded.sources);
    let scene = &loaded.value;
    let warnings = loaded.warnings.len();
    println!(
        "{}: ok, {} object{}, {} light{}{}",
        a.scene.scene.display(),
        scene.object_count(),
        plural(scene.object_count()),
        scene.lights.len(),
        plural(scene.lights.len()),
        if warnings > 0 { format!(", {warnings} warning{}", plural(warnings)) } else { String::new() }
    );
    if a.stats {
        let s = &loaded.stats;
        eprintln!("parse      {}", secs(s.parse));
        eprintln!("evaluate   {}  ({} loop iterations)", secs(s.evaluate), s.loop_iterations);
        eprintln!("flatten    {}", secs(s.flatten));
        eprintln!(
            "objects    {} ({} bounded, {} planes), {} lights",
            scene.object_count(),
            scene.objects.len(),
            scene.unbounded.len(),
            scene.lights.len()
        );
    }
    Ok(())
}

fn dump_command(a: DumpArgs) -> Result<(), ExitCode> {
    let result: Result<Loaded<String>, Failure> =
        if a.ast { load::dump_ast(&a.scene.scene) } else { load::dump_scene(&a.scene.scene, &a.scene.options()) };
    let loaded = result.map_err(report_failure)?;
    print_debug_and_warnings(&loaded.debug, &loaded.warnings, &loaded.sources);
    print!("{}", loaded.value);
    Ok(())
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

fn secs(d: Duration) -> String {
    format!("{:8.3} s", d.as_secs_f64())
}

fn print_render_stats(load: &LoadStats, r: &RenderStats, write: Duration, objects: usize, lights: usize) {
    eprintln!("parse      {}", secs(load.parse));
    eprintln!("evaluate   {}", secs(load.evaluate));
    eprintln!(
        "build      {}  (flatten {:.3} s, bvh {:.3} s)",
        secs(load.flatten + r.build),
        load.flatten.as_secs_f64(),
        r.build.as_secs_f64()
    );
    eprintln!("render     {}  ({} threads)", secs(r.render), r.threads);
    eprintln!("write      {}", secs(write));
    eprintln!("objects    {objects}, lights {lights}");
    let rays = r.rays;
    let per_sec = rays.total() as f64 / r.render.as_secs_f64().max(1e-9);
    eprintln!(
        "rays       {} (primary {}, shadow {}, reflected {}, refracted {})",
        rays.total(),
        rays.primary,
        rays.shadow,
        rays.reflected,
        rays.refracted
    );
    eprintln!(
        "speed      {:.2} M rays/s ({:.2} M rays/s per thread)",
        per_sec / 1e6,
        per_sec / 1e6 / r.threads.max(1) as f64
    );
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

fn handler() -> GraphicalReportHandler {
    let terminal = std::io::stderr().is_terminal();
    let theme = if terminal { GraphicalTheme::unicode() } else { GraphicalTheme::unicode_nocolor() };
    GraphicalReportHandler::new_themed(theme).with_width(100)
}

fn print_diagnostics(diagnostics: &[Diagnostic], sources: &SourceMap) {
    let handler = handler();
    for d in diagnostics {
        let mut out = String::new();
        if handler.render_report(&mut out, &Report::new(d, sources)).is_ok() {
            eprint!("{out}");
        } else {
            eprintln!("{}: {}", if d.is_error() { "error" } else { "warning" }, d.message);
        }
    }
}

fn print_debug_and_warnings(debug: &str, warnings: &[Diagnostic], sources: &SourceMap) {
    if !debug.is_empty() {
        eprint!("{debug}");
        if !debug.ends_with('\n') {
            eprintln!();
        }
    }
    print_diagnostics(warnings, sources);
}

fn report_failure(f: Failure) -> ExitCode {
    print_debug_and_warnings(&f.debug, &[], &f.sources);
    print_diagnostics(&f.diagnostics, &f.sources);
    ExitCode::from(1)
}

fn fail_plain(message: &str) -> Result<(), ExitCode> {
    print_diagnostics(&[Diagnostic::global("rayscene::output", message)], &SourceMap::default());
    Err(ExitCode::from(1))
}
