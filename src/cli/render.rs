//! `rayscene render`, and what `watch` repeats: the command line turned into a job
//! (every mistake found before anything is read), then the job's frames loaded,
//! rendered and written.

use std::io::IsTerminal;
use std::ops::RangeInclusive;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

use rayscene::animation::Animation;
use rayscene::budget;
use rayscene::diag::{Diagnostic, SourceMap};
use rayscene::eval::{Clock, Options};
use rayscene::image::part::{PartInfo, digest};
use rayscene::image::{self, Format};
use rayscene::load::{self, Failure, Input, Loaded};
use rayscene::render::{Antialias, Region, RenderError, RenderOptions, Renderer};
use rayscene::report::printable;
use rayscene::scene::Scene;

use super::args::{FormatArg, RenderArgs, SceneArgs, StatsFormat};
use super::print::{
    Outcome, err, fail_plain, fail_usage, out_bytes, print_debug_and_warnings, print_diagnostics, report_failure,
};
use super::stats::{self, Totals};

/// Images larger than this many pixels are refused before anything is allocated.
const MAX_PIXELS: u64 = 1 << 28;

/// A render, as the command line asked for it, checked.
pub struct Job {
    pub input: Input,
    /// The scene as the command line named it, for messages.
    pub scene_name: String,
    pub target: Target,
    /// `None`: a still image.
    pub frames: Option<Frames>,
    pub render: RenderOptions,
    pub options: Options,
    pub quiet: bool,
    pub stats: Option<StatsFormat>,
    pub memory_limit: u64,
    /// What changes pixels besides the scene, recorded in parts so that `merge` can
    /// tell parts of different renders apart.
    pub settings: String,
}

/// Where images go.
pub enum Target {
    File { path: PathBuf, format: Format },
    Stdout(Format),
}

/// The frames to render and the animation they belong to.
pub struct Frames {
    pub animation: Animation,
    pub frames: RangeInclusive<i64>,
}

impl Job {
    /// The region rendered: all of the image unless `--region` or `--tile` said otherwise.
    fn region(&self) -> Region {
        self.render.region.unwrap_or(Region::whole(self.render.width, self.render.height))
    }

    /// The frames with their clocks; one for a still image (with no frame number).
    fn clocks(&self, still_clock: Clock) -> Vec<(Option<i64>, Clock)> {
        match &self.frames {
            None => vec![(None, still_clock)],
            Some(f) => f.frames.clone().map(|n| (Some(n), f.animation.clock(n))).collect(),
        }
    }

    /// The file frame `frame` is written to.
    fn path_of(&self, frame: Option<i64>) -> Option<PathBuf> {
        let Target::File { path, .. } = &self.target else { return None };
        Some(match (&self.frames, frame) {
            (Some(f), Some(n)) => f.animation.frame_path(path, n),
            _ => path.clone(),
        })
    }

    fn format(&self) -> Format {
        match self.target {
            Target::File { format, .. } | Target::Stdout(format) => format,
        }
    }
}

/// Checks the command line and makes the job. Every mistake is exit status 2, except
/// that a scene that cannot be read from standard input is 1.
pub fn plan(a: &RenderArgs) -> Result<Job, ExitCode> {
    let s = &a.scene;
    let memory_limit = s.max_memory.unwrap_or_else(budget::default_limit);
    check_image_size(s.width, s.height, memory_limit)?;
    warn_missing_include_dirs(s)?;
    let input = s.input()?;
    let target = target(a)?;
    let frames = frames(a)?;
    let region = region(a)?;
    let antialias = match (a.aa, a.aa_threshold) {
        (None | Some(1), None) => None,
        (grid, threshold) => Some(Antialias { grid: grid.unwrap_or(3), threshold }),
    };
    let threads = a.threads.map(|t| t as usize);
    let render = RenderOptions { width: s.width, height: s.height, threads, antialias, region, cancel: None };
    let options = Options { threads, ..s.options() };
    let settings = settings(a, &options);
    let job = Job {
        input,
        scene_name: printable(&s.scene.display().to_string(), false).into_owned(),
        target,
        frames,
        render,
        options,
        quiet: a.quiet,
        stats: a.stats,
        memory_limit,
        settings,
    };
    check_outputs(&job, &s.scene)?;
    Ok(job)
}

fn warn_missing_include_dirs(s: &SceneArgs) -> Outcome {
    for dir in s.include.iter().filter(|d| !d.is_dir()) {
        err(&format!(
            "warning: the include folder `{}` does not exist; #include will not look there\n",
            dir.display()
        ))?;
    }
    Ok(())
}

fn target(a: &RenderArgs) -> Result<Target, ExitCode> {
    let wanted = a.format.map(|f| match f {
        FormatArg::Ppm => Format::Ppm,
        FormatArg::Png => Format::Png,
    });
    let path = a.output.clone().unwrap_or_else(|| default_output(&a.scene.scene));
    if path.as_os_str() == "-" {
        if std::io::stdout().is_terminal() {
            fail_usage(
                "refusing to write an image to the terminal (`-o -`)",
                "send it to a file or a program: `rayscene render scene.scn -o - > scene.ppm`",
            )?;
        }
        return Ok(Target::Stdout(wanted.unwrap_or(Format::Ppm)));
    }
    let Some(format) = Format::from_path(&path) else {
        fail_usage(
            &format!("cannot write `{}`: unknown image format", path.display()),
            "name the image with .ppm or .png, such as `-o scene.png`",
        )?;
        unreachable!("fail_usage always ends the command")
    };
    if wanted.is_some_and(|w| w != format) {
        fail_usage(
            &format!("`--format` does not match the name `{}`", path.display()),
            "--format is for `-o -`; a file's extension picks its format",
        )?;
    }
    Ok(Target::File { path, format })
}

fn frames(a: &RenderArgs) -> Result<Option<Frames>, ExitCode> {
    let Some(frames) = a.frames.clone() else { return Ok(None) };
    let whole = a.animation.clone().unwrap_or_else(|| frames.clone());
    if frames.start() < whole.start() || frames.end() > whole.end() {
        fail_usage(
            &format!(
                "the frames {}..{} are not all in the animation {}..{}",
                frames.start(),
                frames.end(),
                whole.start(),
                whole.end()
            ),
            "--frames picks frames of the --animation range",
        )?;
    }
    let animation = Animation {
        initial_frame: *whole.start(),
        final_frame: *whole.end(),
        initial_clock: a.clock_range.0,
        final_clock: a.clock_range.1,
        cyclic: a.cyclic,
    };
    Ok(Some(Frames { animation, frames }))
}

fn region(a: &RenderArgs) -> Result<Option<Region>, ExitCode> {
    let (w, h) = (a.scene.width, a.scene.height);
    if let Some((i, n)) = a.tile {
        if n > h {
            fail_usage(&format!("an image {h} pixels high has fewer than {n} rows to share out"), "use fewer tiles")?;
        }
        let band = |k: u32| (u64::from(k) * u64::from(h) / u64::from(n)) as u32;
        return Ok(Some(Region { x0: 0, y0: band(i - 1), x1: w, y1: band(i) }));
    }
    let Some([x0, y0, x1, y1]) = a.region else { return Ok(None) };
    let (x0, y0, x1, y1) = (x0.resolve(w), y0.resolve(h), x1.resolve(w), y1.resolve(h));
    if x0 >= x1 || y0 >= y1 || x1 > u64::from(w) || y1 > u64::from(h) {
        fail_usage(
            &format!("the region {x0},{y0} to {x1},{y1} is not a rectangle inside the {w}x{h} image"),
            "give X0,Y0,X1,Y1 with X0 < X1 <= width and Y0 < Y1 <= height (the ends are excluded)",
        )?;
    }
    Ok(Some(Region { x0: x0 as u32, y0: y0 as u32, x1: x1 as u32, y1: y1 as u32 }))
}

/// What changes pixels besides the scene and the image size.
fn settings(a: &RenderArgs, options: &Options) -> String {
    let aa = match (a.aa, a.aa_threshold) {
        (None | Some(1), None) => "none".to_string(),
        (grid, None) => format!("{0}x{0}", grid.unwrap_or(3)),
        (grid, Some(t)) => format!("{0}x{0} threshold {t}", grid.unwrap_or(3)),
    };
    let defines: Vec<String> = options
        .defines
        .iter()
        .map(|(n, v)| match v {
            rayscene::eval::Define::Float(f) => format!("{n}={f}"),
            rayscene::eval::Define::Str(s) => format!("{n}={:?}", s),
        })
        .collect();
    let clock = a.scene.clock.map_or("none".to_string(), |c| c.to_string());
    let dialect = a.scene.dialect.map_or("auto".to_string(), |d| format!("{d:?}").to_lowercase());
    let text = format!("aa={aa}; clock={clock}; dialect={dialect}; defines=[{}]", defines.join(" "));
    text.escape_default().to_string()
}

/// The scene's file name with `.ppm`, in the current folder (`stdin.ppm` for a scene
/// read from standard input). Built from the name's bytes, so a name that is not UTF-8
/// keeps them.
fn default_output(scene: &Path) -> PathBuf {
    let mut name = match scene.file_stem() {
        _ if scene.as_os_str() == "-" => "stdin".into(),
        Some(s) => s.to_os_string(),
        None => "scene".into(),
    };
    name.push(".ppm");
    PathBuf::from(name)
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

/// Every file the job writes must be in a folder that exists, be a file that can be
/// written, and not be the scene itself.
fn check_outputs(job: &Job, scene: &Path) -> Outcome {
    for (frame, _) in job.clocks(Clock::default()) {
        if let Some(path) = job.path_of(frame) {
            check_output(&path, scene)?;
        }
    }
    Ok(())
}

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

/// How a run ended, and the files its scene read (for `watch`).
pub struct RunEnd {
    pub outcome: Outcome,
    /// The render was cancelled (by `watch`, for a newer version of the scene).
    pub cancelled: bool,
    pub read: Vec<PathBuf>,
}

/// Loads, renders and writes every frame of the job. The first failure ends the run;
/// frames written before it stay.
pub fn run(job: &Job, cancel: Option<Arc<AtomicBool>>) -> RunEnd {
    let start = Instant::now();
    let mut end = RunEnd { outcome: Ok(()), cancelled: false, read: Vec::new() };
    let renderer = match Renderer::new(job.render.threads) {
        Ok(r) => r,
        Err(e) => return RunEnd { outcome: fail_plain(&e.to_string()), ..end },
    };
    let still_clock = job.options.clock;
    let clocks = job.clocks(still_clock);
    let frame_pixels = job.region().pixels();
    let bar = super::progress_bar(frame_pixels * clocks.len() as u64, job.quiet);
    let mut totals = Totals::default();
    let mut frames = clocks.iter().map(|(n, _)| *n);
    let mut each = |result: Result<Loaded<Scene>, Failure>| -> bool {
        let frame = frames.next().flatten();
        let sources = match &result {
            Ok(l) => &l.sources,
            Err(f) => &f.sources,
        };
        end.read = sources.files().filter_map(|f| f.path.clone()).collect();
        let done = match result {
            Ok(loaded) => render_frame(job, &renderer, loaded, frame, &bar, &mut totals, cancel.clone()),
            Err(f) => Err(FrameEnd::Exit(report_failure(&f))),
        };
        match done {
            Ok(()) => true,
            Err(FrameEnd::Exit(code)) => {
                end.outcome = Err(code);
                false
            }
            Err(FrameEnd::Cancelled) => {
                end.cancelled = true;
                false
            }
        }
    };
    match &job.frames {
        None => {
            let options = Options { clock: still_clock, ..job.options.clone() };
            each(load::load_input(&job.input, &options));
        }
        Some(_) => {
            let only_clocks: Vec<Clock> = clocks.iter().map(|(_, c)| *c).collect();
            load::load_frames(&job.input, &job.options, &only_clocks, &mut each);
        }
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    if end.outcome.is_ok() && !end.cancelled {
        end.outcome = finish(job, &totals, start.elapsed());
    }
    end
}

/// How a frame ended early.
enum FrameEnd {
    Exit(ExitCode),
    Cancelled,
}

impl From<ExitCode> for FrameEnd {
    fn from(code: ExitCode) -> FrameEnd {
        FrameEnd::Exit(code)
    }
}

fn render_frame(
    job: &Job,
    renderer: &Renderer,
    loaded: Loaded<Scene>,
    frame: Option<i64>,
    bar: &Option<indicatif::ProgressBar>,
    totals: &mut Totals,
    cancel: Option<Arc<AtomicBool>>,
) -> Result<(), FrameEnd> {
    // The warnings are the same for every frame: say them once.
    let warnings: &[Diagnostic] = if totals.frames == 0 { &loaded.warnings } else { &[] };
    print_debug_and_warnings(&loaded.debug, warnings, &loaded.sources)?;
    let path = job.path_of(frame);
    if let Some(p) = &path {
        refuse_overwriting_sources(p, &loaded.sources)?;
    }
    let region = job.region();
    check_render_memory(loaded.stats.table_bytes, region.width(), region.height(), job.memory_limit)?;
    let gamma = loaded.value.settings.assumed_gamma;
    let (objects, lights) = (loaded.value.object_count(), loaded.value.lights.len());
    let tick = |n: u64| {
        if let Some(b) = bar {
            b.inc(n)
        }
    };
    let opts = RenderOptions { cancel, ..job.render.clone() };
    let (image, stats) = match renderer.render(loaded.value, &opts, &tick) {
        Ok(r) => r,
        Err(RenderError::Cancelled) => return Err(FrameEnd::Cancelled),
        Err(e) => return Err(fail_plain(&e.to_string()).unwrap_err().into()),
    };
    if stats.rays.truncated_samples > 0 {
        err(&format!(
            "warning: {} samples stopped after {} rays each; transparent surfaces with reflections multiply rays\n",
            stats.rays.truncated_samples,
            rayscene::render::trace::MAX_RAYS_PER_SAMPLE
        ))?;
    }
    print_diagnostics(&rayscene::eval::gradient_warnings(&loaded.gradient_checks), &loaded.sources)?;
    let write_start = Instant::now();
    let bytes = image::encode(&image, gamma);
    drop(image);
    let part = job.render.region.map(|region| PartInfo {
        width: job.render.width,
        height: job.render.height,
        region,
        scene: digest(loaded.sources.files().map(|f| f.text.as_bytes())),
        settings: frame_settings(job, frame),
    });
    let records = part.map(|p| p.records()).unwrap_or_default();
    write_image(job, path.as_deref(), (region.width(), region.height()), &bytes, &records)?;
    totals.add(&loaded.stats, &stats, write_start.elapsed(), objects, lights);
    Ok(())
}

/// A part's settings, with its frame: parts of different frames are different images.
fn frame_settings(job: &Job, frame: Option<i64>) -> String {
    match frame {
        Some(n) => format!("{}; frame={n}", job.settings),
        None => job.settings.clone(),
    }
}

fn write_image(
    job: &Job,
    path: Option<&Path>,
    size: (u32, u32),
    rgb: &[u8],
    records: image::Records<'_>,
) -> Result<(), FrameEnd> {
    let format = job.format();
    match path {
        Some(p) => {
            if let Err(e) = image::write(p, format, size, rgb, records) {
                fail_plain(&format!("cannot write `{}`: {}", p.display(), rayscene::source::io_reason(&e)))?;
            }
        }
        None => {
            let mut bytes = Vec::with_capacity(rgb.len() + 1024);
            if let Err(e) = image::write_to(&mut bytes, format, size, rgb, records) {
                fail_plain(&format!("cannot encode the image: {e}"))?;
            }
            out_bytes(&bytes)?;
        }
    }
    Ok(())
}

/// The closing line and the statistics.
fn finish(job: &Job, totals: &Totals, elapsed: Duration) -> Outcome {
    if !job.quiet {
        err(&format!("{}\n", closing_line(job, totals.frames, elapsed)))?;
    }
    match job.stats {
        None => Ok(()),
        Some(StatsFormat::Text) => err(&stats::render_text(totals)),
        Some(StatsFormat::Json) => err(&(stats::render_json(job, totals, elapsed) + "\n")),
    }
}

/// "wrote whitted.png (800x600) in 0.41 s", and the like for frames, parts and pipes.
fn closing_line(job: &Job, frames: usize, elapsed: Duration) -> String {
    let (w, h) = (job.render.width, job.render.height);
    let size = match job.render.region {
        Some(r) => format!("pixels {},{} to {},{} of {w}x{h}", r.x0, r.y0, r.x1, r.y1),
        None => format!("{w}x{h}"),
    };
    let what = match (&job.target, &job.frames) {
        (Target::Stdout(format), None) => format!("a {} image to standard output", format_name(*format)),
        (Target::Stdout(format), Some(_)) => format!("{frames} {} frames to standard output", format_name(*format)),
        (Target::File { .. }, None) => job.path_of(None).map(|p| p.display().to_string()).unwrap_or_default(),
        (Target::File { .. }, Some(f)) => {
            let first = job.path_of(Some(*f.frames.start())).unwrap_or_default();
            let last = job.path_of(Some(*f.frames.end())).unwrap_or_default();
            format!("{frames} frame{}, {} to {}", super::print::plural(frames), first.display(), last.display())
        }
    };
    format!("wrote {what} ({size}) in {:.2} s", elapsed.as_secs_f64())
}

fn format_name(format: Format) -> &'static str {
    match format {
        Format::Ppm => "PPM",
        Format::Png => "PNG",
    }
}
