//! The structured fuzz test: scenes generated from the language's constructs (and the
//! project's own scenes and fixtures, mutated), each read, checked and rendered at 8x6
//! in-process, for a few seconds with a fixed seed. It fails on any panic or broken
//! invariant (see `rayscene::fuzzing`), and saves the scene that broke it.
//!
//! - `RAYSCENE_FUZZ_SECONDS` (default 4): how long to run; set it high for a long run.
//! - `RAYSCENE_FUZZ_SEED` (default fixed): the first seed; case `i` uses seed + i.
//! - `RAYSCENE_FUZZ_CASES`: stop after this many cases instead (1 replays one seed).
//!
//! A failing case is written to `target/fuzz-failures/seed-N.scn`; once fixed, it
//! belongs in `tests/fixtures/` as a regression test.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use rayscene::fuzzing::{self, generate};

const DEFAULT_SECONDS: f64 = 4.0;
const DEFAULT_SEED: u64 = 0x5eed_0009;

fn env<T: std::str::FromStr>(name: &str) -> Option<T> {
    std::env::var(name).ok().and_then(|v| v.parse().ok())
}

/// The project's scenes and fixtures, as bases to mutate.
fn bases() -> Vec<String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in ["scenes", "tests/fixtures", "tests/parity"] {
        collect(&root.join(dir), &mut files);
    }
    files.sort();
    files.iter().filter_map(|p| std::fs::read_to_string(p).ok()).collect()
}

fn collect(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            collect(&path, out);
        } else if path.extension().is_some_and(|e| e == "scn" || e == "pov" || e == "inc") {
            out.push(path);
        }
    }
}

/// Runs every stage on one scene: whether it rendered, or the panic message if an
/// invariant broke.
fn run_case(text: &str) -> Result<bool, String> {
    catch_unwind(AssertUnwindSafe(|| {
        fuzzing::parse(text.as_bytes());
        fuzzing::render(text.as_bytes())
    }))
    .map_err(|panic| {
        panic
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default()
    })
}

/// Leaves the case being run on disk, so that one that kills the process (which no
/// panic hook sees) can be found and replayed: `target/fuzz-failures/running.scn`.
fn note_running(seed: u64, text: &str) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fuzz-failures");
    let _ = std::fs::create_dir_all(&dir);
    let _ = std::fs::write(dir.join("running.scn"), format!("// fuzz seed {seed}\n{text}"));
}

fn save_failure(seed: u64, text: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fuzz-failures");
    let _ = std::fs::create_dir_all(&dir);
    let path = dir.join(format!("seed-{seed}.scn"));
    let _ = std::fs::write(&path, text);
    path
}

#[test]
fn generated_scenes_never_break_an_invariant() {
    let seconds: f64 = env("RAYSCENE_FUZZ_SECONDS").unwrap_or(DEFAULT_SECONDS);
    let first: u64 = env("RAYSCENE_FUZZ_SEED").unwrap_or(DEFAULT_SEED);
    let cases: Option<u64> = env("RAYSCENE_FUZZ_CASES");
    let deadline = Instant::now() + Duration::from_secs_f64(seconds);
    let bases = bases();
    assert!(bases.len() > 50, "only {} scenes to mutate", bases.len());
    let mut failures = Vec::new();
    let (mut n, mut rendered) = (0, 0);
    while cases.map_or(Instant::now() < deadline, |c| n < c) {
        let seed = first.wrapping_add(n);
        let text = generate::scene(seed, &bases);
        note_running(seed, &text);
        match run_case(&text) {
            Ok(r) => rendered += u64::from(r),
            Err(message) => failures.push(format!("seed {seed} ({}): {message}", save_failure(seed, &text).display())),
        }
        n += 1;
    }
    eprintln!("fuzz: {n} scenes from seed {first}, {rendered} rendered, {} failures", failures.len());
    assert!(failures.is_empty(), "{} of {n} scenes broke an invariant:\n{}", failures.len(), failures.join("\n"));
    assert!(n >= 50 || cases.is_some(), "only {n} scenes in {seconds} s");
}

/// The fuzz harness may not write files: `#fopen ... write` or `append` in a generated
/// scene is an error, and no file appears.
#[test]
fn fuzzing_never_writes_a_file() {
    assert!(fuzzing::options().write_dirs.is_empty());
    let name = format!("fuzz-probe-{}.txt", std::process::id());
    for mode in ["write", "append"] {
        let text = format!("#fopen F \"{name}\" {mode}\n#write (F, 1)\n#fclose F\n");
        assert!(fuzzing::check(text.as_bytes()).is_none(), "{mode} succeeded");
        assert!(!Path::new(&name).exists(), "{mode} created {name}");
    }
}
