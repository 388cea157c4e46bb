//! The command line's arguments, and the readers of their values.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

use rayscene::budget;
use rayscene::eval::{Define, Limits};

#[derive(Parser)]
#[command(name = "rayscene", version, about = "Render POV-like .scn scene files", propagate_version = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Render a scene to a PPM or PNG image (or to an animation's frames, or to a part
    /// of the image).
    #[command(after_help = "The image is the scene's name with .ppm unless -o says otherwise; \
                            for PNG, name the file with .png (-o scene.png).")]
    Render(RenderArgs),
    /// Parse and evaluate a scene without rendering it, and print a summary.
    Check(CheckArgs),
    /// Print the syntax tree or the flattened scene.
    Dump(DumpArgs),
    /// Join images rendered with --region or --tile into the whole image.
    Merge(MergeArgs),
    /// Render, then render again whenever the scene or a file it includes changes.
    Watch(RenderArgs),
    /// Print a completion script for a shell.
    Completions(CompletionsArgs),
    /// Print the manual page (roff), for `man -l -` or a man folder.
    Man,
}

#[derive(Args)]
pub struct SceneArgs {
    /// The scene file (.scn, or a .pov file within the supported language); `-` reads
    /// it from standard input.
    pub scene: PathBuf,
    /// Image width in pixels (also `image_width` in the scene).
    #[arg(short = 'W', long = "width", default_value_t = 800, value_parser = clap::value_parser!(u32).range(1..))]
    pub width: u32,
    /// Image height in pixels (also `image_height` in the scene).
    #[arg(short = 'H', long = "height", default_value_t = 600, value_parser = clap::value_parser!(u32).range(1..))]
    pub height: u32,
    /// Add a folder to the #include search path.
    #[arg(short = 'I', long = "include", value_name = "DIR")]
    pub include: Vec<PathBuf>,
    /// Let #fopen write files under this folder too (besides the current folder and
    /// the scene's folder).
    #[arg(long = "allow-write", value_name = "DIR")]
    pub allow_write: Vec<PathBuf>,
    /// Declare NAME as a float or a "quoted string" before the scene is read; NAME
    /// alone means NAME=1.
    #[arg(short = 'D', long = "define", value_name = "NAME=VALUE", value_parser = parse_define)]
    pub define: Vec<(String, Define)>,
    /// Stop with an error after this many #while/#for iterations in total.
    #[arg(long, value_name = "N", default_value_t = Limits::default().max_loop_iterations)]
    pub max_loop_iterations: u64,
    /// Stop with an error after this many macro calls in total.
    #[arg(long, value_name = "N", default_value_t = Limits::default().max_macro_calls)]
    pub max_macro_calls: u64,
    /// Read the scene with POV-Ray's rules (pov) or rayscene's (scn); default: from the
    /// file's extension (.pov and .inc are pov, anything else scn).
    #[arg(long, value_enum)]
    pub dialect: Option<DialectArg>,
    /// Memory for the image, the scene's tables and the scene's strings, such as 2G or
    /// 512M (default: half the machine's memory). What cannot fit is refused up front.
    #[arg(long, value_name = "SIZE", value_parser = parse_memory)]
    pub max_memory: Option<u64>,
    /// The value of `clock` (POV-Ray's +K), for one image.
    #[arg(long, value_name = "T", value_parser = parse_finite)]
    pub clock: Option<f64>,
}

#[derive(Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Output file; the extension picks the format (.ppm or .png); `-` writes to
    /// standard output. Default: the scene's name with .ppm, in the current folder.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// The format of an image written to standard output (`-o -`).
    #[arg(long, value_enum)]
    pub format: Option<FormatArg>,
    /// Anti-aliasing: N x N jittered samples per pixel (deterministic). With
    /// --aa-threshold, only where neighbours differ.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=16))]
    pub aa: Option<u32>,
    /// Adaptive anti-aliasing as POV-Ray's +A: supersample (3 x 3 unless --aa says
    /// otherwise) only pixels that differ from a neighbour by at least T.
    #[arg(long, value_name = "T", value_parser = parse_threshold)]
    pub aa_threshold: Option<f64>,
    /// Number of threads for rendering and for reading a large scene (default: all
    /// cores). The image is the same for any value.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub threads: Option<u32>,
    /// Render the frames FIRST..LAST of an animation (POV-Ray's +KFI +KFF); each is
    /// written to the output name with its number (out001.png, ...).
    #[arg(long, value_name = "FIRST..LAST", conflicts_with = "clock",
          value_parser = rayscene::animation::parse_frame_range)]
    pub frames: Option<std::ops::RangeInclusive<i64>>,
    /// The frames of the whole animation, when --frames renders only some of them
    /// (POV-Ray's +SF +EF): each frame keeps the clock it has in the whole.
    #[arg(long, value_name = "FIRST..LAST", requires = "frames",
          value_parser = rayscene::animation::parse_frame_range)]
    pub animation: Option<std::ops::RangeInclusive<i64>>,
    /// The clock at the animation's first and last frames (POV-Ray's +KI +KF).
    #[arg(long, value_name = "START..END", default_value = "0..1", requires = "frames",
          value_parser = rayscene::animation::parse_clock_range)]
    pub clock_range: (f64, f64),
    /// A cyclic animation (POV-Ray's +KC): the last frame stops one step before the end
    /// of the clock range, so that the animation loops smoothly.
    #[arg(long, requires = "frames")]
    pub cyclic: bool,
    /// Render only the pixels from (X0, Y0) to (X1, Y1), the ends excluded; a number
    /// with a decimal point is a fraction of the image (0.5). The part records where it
    /// belongs, for `rayscene merge`.
    #[arg(long, value_name = "X0,Y0,X1,Y1", value_parser = parse_region, conflicts_with = "tile")]
    pub region: Option<[RegionEdge; 4]>,
    /// Render the I-th of N horizontal bands of the image (1/4 is the top quarter), for
    /// `rayscene merge`.
    #[arg(long, value_name = "I/N", value_parser = parse_tile)]
    pub tile: Option<(u32, u32)>,
    /// Print times and ray counts on stderr; `--stats=json` prints one JSON object.
    #[arg(long, value_enum, num_args = 0..=1, require_equals = true, default_missing_value = "text",
          value_name = "FORMAT")]
    pub stats: Option<StatsFormat>,
    /// No progress bar and no closing line.
    #[arg(short, long)]
    pub quiet: bool,
}

#[derive(Args)]
pub struct CheckArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Print parse and evaluation times on stderr; `--stats=json` prints one JSON object.
    #[arg(long, value_enum, num_args = 0..=1, require_equals = true, default_missing_value = "text",
          value_name = "FORMAT")]
    pub stats: Option<StatsFormat>,
}

#[derive(Args)]
#[group(id = "what", required = true, multiple = false)]
pub struct DumpArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Print the syntax tree.
    #[arg(long, group = "what")]
    pub ast: bool,
    /// Print the flattened scene: camera, lights, objects with world matrices and materials.
    #[arg(long = "scene", group = "what")]
    pub scene_dump: bool,
}

#[derive(Args)]
pub struct MergeArgs {
    /// The parts: images written by `render --region` or `render --tile`.
    #[arg(required = true, value_name = "PART")]
    pub parts: Vec<PathBuf>,
    /// The whole image; the extension picks the format (.ppm or .png).
    #[arg(short = 'o', long = "output", value_name = "FILE", required = true)]
    pub output: PathBuf,
    /// No closing line.
    #[arg(short, long)]
    pub quiet: bool,
}

#[derive(Args)]
pub struct CompletionsArgs {
    /// The shell to complete for.
    #[arg(value_enum)]
    pub shell: clap_complete::Shell,
}

/// `--dialect`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum DialectArg {
    /// POV-Ray's own rules, as for a .pov file.
    Pov,
    /// rayscene's rules, as for a .scn file.
    Scn,
}

/// `--format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FormatArg {
    Ppm,
    Png,
}

/// `--stats`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum StatsFormat {
    /// Lines for people.
    Text,
    /// One JSON object.
    Json,
}

/// One edge of `--region`: a pixel, or a fraction of the image's width or height.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RegionEdge {
    Pixel(u32),
    Fraction(f64),
}

impl RegionEdge {
    /// The pixel this edge falls on in an image `size` pixels across.
    pub fn resolve(self, size: u32) -> u64 {
        match self {
            RegionEdge::Pixel(p) => u64::from(p),
            RegionEdge::Fraction(f) => (f * f64::from(size)).round() as u64,
        }
    }
}

fn parse_region(s: &str) -> Result<[RegionEdge; 4], String> {
    let bad =
        || format!("`{s}` is not a region; write X0,Y0,X1,Y1 in pixels (0,0,400,300) or fractions (0.0,0.0,0.5,0.5)");
    let edges: Vec<RegionEdge> = s
        .split(',')
        .map(|v| {
            let v = v.trim();
            if v.contains('.') {
                v.parse::<f64>().ok().filter(|f| (0.0..=1.0).contains(f)).map(RegionEdge::Fraction)
            } else {
                v.parse::<u32>().ok().map(RegionEdge::Pixel)
            }
        })
        .collect::<Option<_>>()
        .ok_or_else(bad)?;
    edges.try_into().map_err(|_| bad())
}

fn parse_tile(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("`{s}` is not a tile; write I/N for the I-th of N bands, such as 2/4");
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let (i, n): (u32, u32) = (i.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
    if n == 0 || i == 0 || i > n {
        return Err(format!("`{s}`: tiles are numbered 1 to N"));
    }
    Ok((i, n))
}

fn parse_threshold(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(t) if t >= 0.0 && t.is_finite() => Ok(t),
        _ => Err(format!("`{s}` is not a threshold (a number of at least 0, such as 0.3)")),
    }
}

fn parse_finite(s: &str) -> Result<f64, String> {
    s.trim().parse::<f64>().ok().filter(|f| f.is_finite()).ok_or_else(|| format!("`{s}` is not a number"))
}

fn parse_memory(s: &str) -> Result<u64, String> {
    budget::parse_size(s)
        .ok_or_else(|| format!("`{s}` is not a size (bytes, or a number with K, M, G or T, such as 2G)"))
}

/// The built-in values an animation sets, with the option that sets each.
const CLOCK_NAMES: &[(&str, &str)] = &[
    ("clock", "--clock T, or --frames for an animation"),
    ("clock_delta", "--frames and --clock-range"),
    ("clock_on", "--clock or --frames"),
    ("initial_clock", "--clock-range"),
    ("final_clock", "--clock-range"),
    ("frame_number", "--frames"),
    ("initial_frame", "--frames (or --animation)"),
    ("final_frame", "--frames (or --animation)"),
];

fn parse_define(s: &str) -> Result<(String, Define), String> {
    let (name, value) = s.split_once('=').unwrap_or((s, "1"));
    let valid_name = name.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !valid_name {
        return Err(format!("`{name}` is not a valid identifier"));
    }
    if let Some((_, option)) = CLOCK_NAMES.iter().find(|(n, _)| *n == name) {
        return Err(format!("`{name}` is built in; set it with {option}"));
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defines_regions_and_tiles_are_read() {
        assert!(matches!(parse_define("N"), Ok((n, Define::Float(1.0))) if n == "N"));
        assert!(parse_define("clock=0.25").unwrap_err().contains("--clock"));
        assert_eq!(
            parse_region("0,10,0.5,1.0"),
            Ok([RegionEdge::Pixel(0), RegionEdge::Pixel(10), RegionEdge::Fraction(0.5), RegionEdge::Fraction(1.0)])
        );
        assert!(parse_region("0,0,1.5,1").is_err());
        assert!(parse_region("0,0,4").is_err());
        assert_eq!(parse_tile("2/4"), Ok((2, 4)));
        assert!(parse_tile("0/4").is_err());
        assert!(parse_tile("5/4").is_err());
        assert_eq!(RegionEdge::Fraction(0.5).resolve(101), 51);
    }
}
