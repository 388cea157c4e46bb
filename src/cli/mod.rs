//! The command line's subcommands. Only this module and `main` print.

pub mod args;
pub mod print;
pub mod render;
pub mod stats;
pub mod watch;

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use clap::CommandFactory;

use rayscene::budget;
use rayscene::eval::{Clock, Options};
use rayscene::image::{self, Format, part};
use rayscene::load::{self, Failure, Input, Loaded};
use rayscene::report::printable;

use args::{CheckArgs, Cli, CompletionsArgs, DialectArg, DumpArgs, MergeArgs, SceneArgs, StatsFormat};
use print::{Outcome, err, fail_plain, fail_usage, out, plural, print_debug_and_warnings, report_failure};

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

    pub fn options(&self) -> Options {
        Options {
            image: (self.width, self.height),
            clock: self.clock.map(Clock::still).unwrap_or_default(),
            // POV-Ray's own include folder comes after the -I folders (and before the
            // built-in library), so that its textures.inc and shapes.inc work as they are.
            include_dirs: self.include.iter().cloned().chain(rayscene::eval::installed_pov_include_dirs()).collect(),
            defines: self.define.clone(),
            limits: rayscene::eval::Limits {
                max_loop_iterations: self.max_loop_iterations,
                max_macro_calls: self.max_macro_calls,
                max_memory: self.max_memory.unwrap_or_else(budget::default_limit),
                ..rayscene::eval::Limits::default()
            },
            threads: None,
            dialect: self.dialect.map(|d| match d {
                DialectArg::Pov => rayscene::eval::Dialect::Pov,
                DialectArg::Scn => rayscene::eval::Dialect::Scn,
            }),
            write_dirs: self.write_dirs(),
        }
    }

    /// The scene: a file, or standard input read now (which must be UTF-8 text).
    pub fn input(&self) -> Result<Input, ExitCode> {
        if self.scene.as_os_str() != "-" {
            return Ok(Input::File(self.scene.clone()));
        }
        let mut bytes = Vec::new();
        if let Err(e) = std::io::Read::read_to_end(&mut std::io::stdin().lock(), &mut bytes) {
            return Err(fail_plain(&format!(
                "cannot read the scene from standard input: {}",
                rayscene::source::io_reason(&e)
            ))
            .unwrap_err());
        }
        String::from_utf8(bytes).map(|text| Input::Text { name: "<stdin>".into(), text }).map_err(|e| {
            let at = e.utf8_error().valid_up_to();
            fail_plain(&format!("the scene on standard input is not UTF-8 text (byte {at} is not)")).unwrap_err()
        })
    }
}

pub fn progress_bar(total: u64, quiet: bool) -> Option<indicatif::ProgressBar> {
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

pub fn render_command(a: args::RenderArgs) -> Outcome {
    let job = render::plan(&a)?;
    // An interrupt while the image is written must not leave the temporary file behind.
    let _ = ctrlc::set_handler(|| {
        image::remove_partial_output();
        std::process::exit(130);
    });
    render::run(&job, None).outcome
}

pub fn watch_command(a: args::RenderArgs) -> Outcome {
    let _ = ctrlc::set_handler(|| {
        image::remove_partial_output();
        std::process::exit(130);
    });
    watch::watch_command(a)
}

pub fn check_command(a: CheckArgs) -> Outcome {
    let loaded = load::load_input(&a.scene.input()?, &a.scene.options()).map_err(|f| report_failure(&f))?;
    print_debug_and_warnings(&loaded.debug, &loaded.warnings, &loaded.sources)?;
    let scene = &loaded.value;
    let name = printable(&a.scene.scene.display().to_string(), false).into_owned();
    let warnings = loaded.warnings.len();
    out(&format!(
        "{name}: ok, {} object{}, {} light{}{}\n",
        scene.object_count(),
        plural(scene.object_count()),
        scene.lights.len(),
        plural(scene.lights.len()),
        if warnings > 0 { format!(", {warnings} warning{}", plural(warnings)) } else { String::new() }
    ))?;
    let s = &loaded.stats;
    match a.stats {
        None => Ok(()),
        Some(StatsFormat::Json) => {
            let counts = (scene.object_count(), scene.lights.len(), warnings);
            err(&(stats::check_json(&name, s, counts) + "\n"))
        }
        Some(StatsFormat::Text) => err(&format!(
            "parse      {}\nevaluate   {}  ({} loop iterations)\nflatten    {}\n\
             objects    {} ({} bounded, {} planes), {} lights\n",
            stats::secs(s.parse),
            stats::secs(s.evaluate),
            s.loop_iterations,
            stats::secs(s.flatten),
            scene.object_count(),
            scene.objects.len(),
            scene.unbounded.len(),
            scene.lights.len()
        )),
    }
}

pub fn dump_command(a: DumpArgs) -> Outcome {
    let input = a.scene.input()?;
    let result: Result<Loaded<String>, Failure> =
        if a.ast { load::dump_ast_input(&input) } else { load::dump_scene_input(&input, &a.scene.options()) };
    let loaded = result.map_err(|f| report_failure(&f))?;
    print_debug_and_warnings(&loaded.debug, &loaded.warnings, &loaded.sources)?;
    out(&loaded.value)
}

pub fn merge_command(a: MergeArgs) -> Outcome {
    let start = Instant::now();
    let Some(format) = Format::from_path(&a.output) else {
        return fail_usage(
            &format!("cannot write `{}`: unknown image format", a.output.display()),
            "name the image with .ppm or .png, such as `-o whole.png`",
        );
    };
    if let Some(p) = a.parts.iter().find(|p| image::is_same_file(p, &a.output)) {
        return fail_usage(
            &format!("refusing to write the whole image over the part `{}`", p.display()),
            "name the whole image differently",
        );
    }
    if let Some(dir) = a.output.parent().filter(|d| !d.as_os_str().is_empty() && !d.is_dir()) {
        return fail_plain(&format!(
            "cannot write `{}`: the folder `{}` does not exist",
            a.output.display(),
            dir.display()
        ));
    }
    let parts: Vec<part::Part> = match a.parts.iter().map(|p| part::read_part(p)).collect() {
        Ok(parts) => parts,
        Err(e) => return print::fail_coded("rayscene::merge", &e.to_string()),
    };
    let (w, h, rgb) = match part::merge(&parts) {
        Ok(whole) => whole,
        Err(e) => return print::fail_coded("rayscene::merge", &e.to_string()),
    };
    if let Err(e) = image::write(&a.output, format, (w, h), &rgb, &[]) {
        return fail_plain(&format!("cannot write `{}`: {}", a.output.display(), rayscene::source::io_reason(&e)));
    }
    if !a.quiet {
        err(&format!(
            "merged {} part{} into {} ({w}x{h}) in {:.2} s\n",
            parts.len(),
            plural(parts.len()),
            a.output.display(),
            start.elapsed().as_secs_f64()
        ))?;
    }
    Ok(())
}

pub fn completions_command(a: CompletionsArgs) -> Outcome {
    let mut script = Vec::new();
    clap_complete::generate(a.shell, &mut Cli::command(), "rayscene", &mut script);
    print::out_bytes(&script)
}

pub fn man_command() -> Outcome {
    let mut page = Vec::new();
    if let Err(e) = clap_mangen::Man::new(Cli::command()).render(&mut page) {
        return fail_plain(&format!("cannot make the manual page: {e}"));
    }
    print::out_bytes(&page)
}
