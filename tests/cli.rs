//! The command line as a user drives it: exit codes, output files, and what is printed.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn rayscene(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rayscene")).args(args).current_dir(cwd).output().expect("run rayscene")
}

/// A fresh empty folder for one test.
fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rayscene-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn scene(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(name).display().to_string()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn write(dir: &Path, name: &str, text: &[u8]) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

#[test]
fn renders_png_with_srgb_chunk() {
    let dir = temp_dir("png");
    let o = rayscene(&["render", &scene("whitted.scn"), "-o", "out.png", "-W", "32", "-H", "24", "--quiet"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    let bytes = std::fs::read(dir.join("out.png")).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert!(bytes.windows(4).any(|w| w == b"sRGB"), "no sRGB chunk");
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let reader = decoder.read_info().unwrap();
    assert_eq!((reader.info().width, reader.info().height), (32, 24));
}

#[test]
fn default_output_is_the_scene_name_as_ppm_in_the_current_folder() {
    let dir = temp_dir("default");
    let o = rayscene(&["render", &scene("whitted.scn"), "-W", "8", "-H", "6", "--quiet"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    let bytes = std::fs::read(dir.join("whitted.ppm")).unwrap();
    let header = b"P6\n8 6\n255\n";
    assert_eq!(&bytes[..header.len()], header);
    assert_eq!(bytes.len(), header.len() + 8 * 6 * 3);
}

#[test]
fn same_bytes_for_any_thread_count() {
    let dir = temp_dir("threads");
    let glass = scene("glass.scn");
    for aa in [&[][..], &["--aa", "2"], &["--aa-threshold", "0.1"]] {
        let mut outputs = Vec::new();
        for threads in ["1", "2", "3", "7"] {
            let out = format!("t{threads}.ppm");
            let mut args = vec!["render", &glass, "-o", &out, "-W", "61", "-H", "47", "--threads", threads, "--quiet"];
            args.extend_from_slice(aa);
            let o = rayscene(&args, &dir);
            assert!(o.status.success(), "{}", stderr(&o));
            outputs.push(std::fs::read(dir.join(out)).unwrap());
        }
        assert!(outputs.windows(2).all(|w| w[0] == w[1]), "images differ between thread counts with {aa:?}");
    }
}

#[test]
fn antialiasing_smooths_edges_and_the_adaptive_mode_samples_less() {
    let dir = temp_dir("aa");
    let whitted = scene("whitted.scn");
    let render = |flags: &[&str], out: &str| {
        let mut args = vec!["render", &whitted, "-o", out, "-W", "48", "-H", "36", "--stats", "--quiet"];
        args.extend_from_slice(flags);
        let o = rayscene(&args, &dir);
        assert!(o.status.success(), "{}", stderr(&o));
        let err = stderr(&o);
        let count = err.split("primary ").nth(1).and_then(|s| s.split(|c: char| !c.is_ascii_digit()).next());
        let primary: u64 = count.and_then(|n| n.parse().ok()).expect("--stats prints the primary ray count");
        (std::fs::read(dir.join(out)).unwrap(), primary)
    };
    let (plain, p0) = render(&[], "plain.ppm");
    let (full, p1) = render(&["--aa", "3"], "full.ppm");
    let (adaptive, p2) = render(&["--aa-threshold", "0.3"], "adaptive.ppm");
    assert_eq!(p0, 48 * 36);
    assert_eq!(p1, 48 * 36 * 9);
    assert!(p2 > p0 && p2 < p1, "adaptive traced {p2} primary rays");
    assert_ne!(plain, full);
    assert_ne!(plain, adaptive);
}

#[test]
fn scene_errors_exit_1_and_leave_existing_output_untouched() {
    let dir = temp_dir("bad-scene");
    let bad = write(&dir, "bad.scn", b"sphere { <0,0,0>, <1,2,3> }\n");
    std::fs::write(dir.join("out.ppm"), b"keep me").unwrap();
    let o = rayscene(&["render", &bad, "-o", "out.ppm", "--quiet"], &dir);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("expected a float radius, found a 3-component vector"), "{}", stderr(&o));
    assert_eq!(std::fs::read(dir.join("out.ppm")).unwrap(), b"keep me");
    // No temporary file is left behind either.
    let names: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names.len(), 2, "{names:?}");
}

#[test]
fn unknown_extension_is_refused_before_rendering() {
    let dir = temp_dir("ext");
    let o = rayscene(&["render", &scene("whitted.scn"), "-o", "out.jpg", "--quiet"], &dir);
    assert_eq!(o.status.code(), Some(2), "a bad extension is a command-line mistake");
    assert!(stderr(&o).contains(".ppm or .png"), "{}", stderr(&o));
    assert!(!dir.join("out.jpg").exists());
}

#[test]
fn unwritable_output_exits_1() {
    let dir = temp_dir("unwritable");
    let o = rayscene(
        &["render", &scene("whitted.scn"), "-o", "no/such/folder/out.ppm", "-W", "4", "-H", "4", "--quiet"],
        &dir,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("does not exist"), "{}", stderr(&o));
}

#[test]
fn absurd_sizes_are_refused_up_front() {
    let dir = temp_dir("sizes");
    let o = rayscene(&["render", &scene("whitted.scn"), "-W", "0"], &dir);
    assert_eq!(o.status.code(), Some(2));
    let o = rayscene(&["render", &scene("whitted.scn"), "-W", "4000000", "-H", "4000000"], &dir);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("too large"), "{}", stderr(&o));
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
}

#[test]
fn missing_scene_and_bad_utf8_are_diagnosed() {
    let dir = temp_dir("read");
    let o = rayscene(&["check", "nope.scn"], &dir);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("cannot read scene file `nope.scn`: no such file"), "{}", stderr(&o));
    let bad = write(&dir, "latin1.scn", b"// caf\xe9\nsphere { 0, 1 }\n");
    let o = rayscene(&["check", &bad], &dir);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("not valid UTF-8"), "{}", stderr(&o));
}

#[test]
fn check_prints_a_summary() {
    let dir = temp_dir("check");
    let o = rayscene(&["check", &scene("loops.scn")], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("ok, 65 objects, 1 light"), "{out}");
}

#[test]
fn defines_are_visible_to_the_scene() {
    let dir = temp_dir("defines");
    let s = write(&dir, "d.scn", b"#ifndef (R) #declare R = 1; #end\n#declare Name = \"x\";\nsphere { 0, R }\n");
    let o = rayscene(&["dump", &s, "--scene", "-D", "R=2.5"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("[2.5 0 0 | 0]"), "{out}");
    let o = rayscene(&["dump", &s, "--scene", "-D", "R=\"big\""], &dir);
    assert_eq!(o.status.code(), Some(1), "a string radius must be refused");
    let o = rayscene(&["dump", &s, "--scene", "-D", "R=3", "-D", "R"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("[1 0 0 | 0]"), "-D NAME alone means NAME=1");
    let o = rayscene(&["dump", &s, "--scene", "-D", "1R"], &dir);
    assert_eq!(o.status.code(), Some(2), "a define that is not a name is a command-line error");
}

#[test]
fn dump_ast_and_stats() {
    let dir = temp_dir("dump");
    let o = rayscene(&["dump", &scene("whitted.scn"), "--ast"], &dir);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains("sphere  @"));
    let o =
        rayscene(&["render", &scene("whitted.scn"), "-o", "s.ppm", "-W", "16", "-H", "12", "--stats", "--quiet"], &dir);
    assert!(o.status.success());
    let err = stderr(&o);
    for word in ["parse", "evaluate", "build", "render", "write", "rays", "M rays/s"] {
        assert!(err.contains(word), "--stats lacks {word}: {err}");
    }
}

#[test]
fn output_problems_are_found_before_rendering() {
    let dir = temp_dir("out-dir");
    std::fs::create_dir(dir.join("taken.png")).unwrap();
    let o =
        rayscene(&["render", &scene("whitted.scn"), "-o", "taken.png", "-W", "4000", "-H", "4000", "--quiet"], &dir);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("it is a directory"), "{}", stderr(&o));
    assert!(!stderr(&o).contains("render "), "no rendering happened");
}

#[test]
fn runaway_macros_and_bad_defines_are_refused() {
    let dir = temp_dir("macro-calls");
    let s = write(&dir, "tree.scn", b"#macro T(N) #if (N > 0) T(N - 1) T(N - 1) #end #end\nT(30)\n");
    let o = rayscene(&["check", &s, "--max-macro-calls", "1000"], &dir);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("more than 1000 macro calls"), "{}", stderr(&o));
    for bad in ["N=inf", "N=nan", "1N=2", "x=1"] {
        let o = rayscene(&["check", &s, "-D", bad], &dir);
        assert_eq!(o.status.code(), Some(2), "-D {bad}");
    }
}

#[test]
fn a_device_or_folder_is_not_read_as_a_scene() {
    let dir = temp_dir("not-a-file");
    let o = rayscene(&["check", "/dev/zero"], &dir);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("not a regular file"), "{}", stderr(&o));
    let o = rayscene(&["check", "."], &dir);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("it is a directory"), "{}", stderr(&o));
}

/// Issue 9, item 1: a label past column 65,535 once made the report renderer panic.
#[test]
fn a_label_far_along_a_line_is_reported_not_a_panic() {
    let dir = temp_dir("long-line");
    let text =
        format!("#macro M()\n  #local Outer = 2;\n  #declare {} color rgb 1, color rgb 0 }} }}", "A".repeat(65_500));
    let s = write(&dir, "long.scn", text.as_bytes());
    let o = rayscene(&["check", &s], &dir);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("unclosed `#macro`") && err.contains("`}` found here first"), "{err}");
    assert!(err.len() < 4000, "the report printed {} bytes", err.len());
}

/// Issue 9, item 11: two labels thousands of lines apart printed every line between.
#[test]
fn labels_far_apart_print_only_their_own_lines() {
    let dir = temp_dir("far-labels");
    let mut text = "sphere { 0, 1 }\n".repeat(2100);
    text.push_str("union {\n");
    text.push_str(&"  sphere { 0, 1 }\n".repeat(2000));
    text.push_str("#end\n");
    let s = write(&dir, "far.scn", text.as_bytes());
    let o = rayscene(&["check", &s], &dir);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(err.contains("2101 │ union {") && err.contains("4102 │ #end"), "{err}");
    assert!(err.lines().count() < 30, "{} lines printed", err.lines().count());
}

/// Issue 9, item 3: a reader that stops reading ends the command quietly.
#[test]
fn a_closed_pipe_on_standard_output_ends_quietly() {
    use std::io::{BufRead, BufReader};
    let dir = temp_dir("pipe");
    let text: String = (0..20_000).map(|i| format!("sphere {{ <{i}, 0, 0>, 0.5 }}\n")).collect();
    let s = write(&dir, "big.scn", text.as_bytes());
    let mut child = Command::new(env!("CARGO_BIN_EXE_rayscene"))
        .args(["dump", &s, "--scene"])
        .current_dir(&dir)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap()).read_line(&mut first).unwrap();
    assert_eq!(first, "image 800x600\n");
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(0));
    assert_eq!(stderr(&o), "");
}

/// Issue 9, item 3: a full disk behind standard output or standard error is an error,
/// not a panic.
#[cfg(target_os = "linux")]
#[test]
fn a_full_disk_on_standard_output_or_error_is_a_clean_failure() {
    let dir = temp_dir("full");
    let full = || std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap();
    let run = |args: &[&str], out: std::fs::File, err: std::process::Stdio| {
        Command::new(env!("CARGO_BIN_EXE_rayscene"))
            .args(args)
            .current_dir(&dir)
            .stdout(out)
            .stderr(err)
            .output()
            .unwrap()
    };
    let o = run(&["check", &scene("whitted.scn")], full(), std::process::Stdio::piped());
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("cannot write to standard output"), "{}", stderr(&o));
    let o = run(&["--help"], full(), std::process::Stdio::piped());
    assert_eq!(o.status.code(), Some(1), "help on a full disk");
    let s = write(&dir, "debug.scn", b"#debug \"hello\\n\"\nsphere { 0, 1 }\n");
    let o = run(&["check", &s], std::fs::File::create(dir.join("out.txt")).unwrap(), full().into());
    assert_eq!(o.status.code(), Some(1));
}

/// Issue 9, item 5: an image that cannot fit the memory budget is refused before the
/// scene is read, not after seconds of rendering.
#[test]
fn an_image_too_large_for_the_memory_budget_is_refused_at_once() {
    let dir = temp_dir("huge-image");
    let s = write(&dir, "empty.scn", b"");
    let start = std::time::Instant::now();
    let o = rayscene(&["render", &s, "-W", "16384", "-H", "16384", "--max-memory", "4G", "--quiet"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("more than the memory budget of 4.0 GiB"), "{}", stderr(&o));
    assert!(start.elapsed().as_secs_f64() < 2.0, "took {:?}", start.elapsed());
    assert!(!dir.join("empty.ppm").exists());
    let o = rayscene(&["check", &s, "--max-memory", "lots"], &dir);
    assert_eq!(o.status.code(), Some(2));
}

/// Issue 9, items 6 and the memory budget: pattern and object tables that outgrow the
/// budget are an error at the object that did not fit.
#[test]
fn tables_that_outgrow_the_memory_budget_are_a_located_error() {
    let dir = temp_dir("tables");
    let s = write(
        &dir,
        "checkers.scn",
        b"#for (I, 0, 20000)\n  sphere { <I, 0, 0>, 1 pigment { checker rgb 1, rgb 0 scale 0.1 } }\n#end\n",
    );
    let o = rayscene(&["check", &s, "--max-memory", "6M"], &dir);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(err.contains("the scene needs about") && err.contains("memory budget of 6.0 MiB"), "{err}");
    assert!(err.contains("checkers.scn:2:3"), "{err}");
    let o = rayscene(&["check", &s, "--max-memory", "64M"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// Issue 9, item 4: one item too large to read within the memory budget is refused at
/// its first word, once, instead of growing the parser's memory without bound.
#[test]
fn an_item_too_large_to_read_is_refused_at_its_start() {
    let dir = temp_dir("huge_item");
    let elements = vec!["1"; 100_000].join(",");
    let text = format!("#declare Small = 1;\n#declare A = array[100000] {{{elements}}}\nsphere {{ 0, 1 }}\n");
    let s = write(&dir, "huge.scn", text.as_bytes());
    let o = rayscene(&["check", &s, "--max-memory", "6M"], &dir);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(err.contains("this item is too large to read within the memory budget"), "{err}");
    assert!(err.contains("huge.scn:2:1"), "{err}");
    assert_eq!(err.matches("rayscene::").count(), 1, "one error, not the middle of the item: {err}");
    let o = rayscene(&["check", &s], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// Issue 9, item 9: the image never replaces the scene or a file the scene includes.
#[test]
fn the_image_is_never_written_over_the_scene_or_its_includes() {
    let dir = temp_dir("overwrite");
    let text = b"sphere { 0, 1 pigment { rgb 1 } }\n";
    let s = write(&dir, "s.png", text);
    let o = rayscene(&["render", &s, "-o", "s.png", "-W", "4", "-H", "4", "--quiet"], &dir);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("it is the scene file itself"), "{}", stderr(&o));
    assert_eq!(std::fs::read(dir.join("s.png")).unwrap(), text);
    // The default output name is the scene's own when the scene is named `w.ppm`.
    write(&dir, "w.ppm", text);
    let o = rayscene(&["render", "w.ppm", "-W", "4", "-H", "4", "--quiet"], &dir);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read(dir.join("w.ppm")).unwrap(), text);
    write(&dir, "part.ppm", text);
    let main = write(&dir, "main.scn", b"#include \"part.ppm\"\n");
    let o = rayscene(&["render", &main, "-o", "part.ppm", "-W", "4", "-H", "4", "--quiet"], &dir);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("part.ppm`,") && stderr(&o).contains("which the scene reads"), "{}", stderr(&o));
    assert_eq!(std::fs::read(dir.join("part.ppm")).unwrap(), text);
}

/// Issue 9, item 8: the temporary file is never opened through a planted link, and
/// none is left behind.
#[cfg(unix)]
#[test]
fn the_temporary_file_is_fresh_and_leaves_no_trace() {
    let dir = temp_dir("tmp-file");
    std::fs::write(dir.join("precious"), b"keep").unwrap();
    // Links at every name the old scheme could have chosen for a nearby process id.
    let me = std::process::id();
    for pid in me.saturating_sub(50)..me + 200 {
        std::os::unix::fs::symlink(dir.join("precious"), dir.join(format!(".out.ppm.{pid}.tmp"))).unwrap();
    }
    let o = rayscene(&["render", &scene("whitted.scn"), "-o", "out.ppm", "-W", "8", "-H", "6", "--quiet"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read(dir.join("precious")).unwrap(), b"keep");
    assert_eq!(std::fs::read(dir.join("out.ppm")).unwrap().len(), 11 + 8 * 6 * 3);
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp") && !n.starts_with(".out.ppm."))
        .collect();
    assert!(left.is_empty(), "{left:?}");
}

/// Issue 9, item 19: a scene name that is not UTF-8 keeps its bytes in the default
/// output name.
#[cfg(unix)]
#[test]
fn the_default_output_name_keeps_the_scene_names_bytes() {
    use std::os::unix::ffi::OsStrExt;
    let dir = temp_dir("bytes-name");
    let name = std::ffi::OsStr::from_bytes(b"sc\xe9ne.scn");
    std::fs::write(dir.join(name), b"sphere { 0, 1 }\n").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_rayscene"))
        .arg("render")
        .arg(name)
        .args(["-W", "4", "-H", "4", "--quiet"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(dir.join(std::ffi::OsStr::from_bytes(b"sc\xe9ne.ppm")).is_file());
}

/// Issue 9, item 7: strings held by a recursive macro's locals count against the memory
/// budget together, though each one is within the per-string cap.
#[test]
fn strings_held_by_a_deep_macro_recursion_count_against_the_budget() {
    let dir = temp_dir("strings");
    let mut text = String::from(
        "#declare S = \"0123456789abcdef\";\n#while (strlen(S) < 1048576) #declare S = concat(S, S); #end\n\
         #macro Deep(N)\n",
    );
    for i in 1..=12 {
        text.push_str(&format!("  #local A{i} = concat(S, \"\");\n"));
    }
    text.push_str("  #if (N > 0) Deep(N - 1) #end\n#end\nDeep(390)\n");
    let s = write(&dir, "deep.scn", text.as_bytes());
    let o = rayscene(&["check", &s, "--max-memory", "40M"], &dir);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(err.contains("the scene's strings take about") && err.contains("memory budget of 40.0 MiB"), "{err}");
    assert!(err.contains("deep.scn:") && err.contains("while expanding macro `Deep`"), "{err}");
}

/// Issue 9, item 12: including a named pipe says what it is, and does not wait for a
/// writer.
#[cfg(unix)]
#[test]
fn including_a_named_pipe_is_refused_without_blocking() {
    let dir = temp_dir("fifo");
    let made = Command::new("mkfifo").arg(dir.join("pipe.inc")).status().expect("run mkfifo");
    assert!(made.success());
    let s = write(&dir, "s.scn", b"#include \"pipe.inc\"\n");
    let o = rayscene(&["check", &s], &dir);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("cannot read `pipe.inc`: it is a named pipe"), "{}", stderr(&o));
}

/// Issue 9, item 13: a name of ten million characters is not repeated whole.
#[test]
fn a_huge_unknown_name_is_quoted_cut_short() {
    let dir = temp_dir("huge-name");
    let text = format!("sphere {{ 0, {} }}\n", "A".repeat(10_000_000));
    let s = write(&dir, "name.scn", text.as_bytes());
    let o = rayscene(&["check", &s], &dir);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(err.contains(&format!("unknown identifier `{}…`", "A".repeat(64))), "{err}");
    assert!(err.len() < 3000, "{} bytes printed", err.len());
}

/// Issue 9, item 20: control characters from strings and from the file reach the
/// terminal only as visible escapes.
#[test]
fn control_characters_never_reach_the_terminal_raw() {
    let dir = temp_dir("escapes");
    let text = b"#debug concat(\"a\", chr(27), \"[2J\\n\")\n#warning concat(chr(27), \"]0;title\", chr(7))\n\
        sphere { 0, 1 } // \x1b[31m\nsphere { 0, Undefined } // \x1b[31m\xc2\x9b\n";
    let s = write(&dir, "esc.scn", text);
    let o = rayscene(&["check", &s], &dir);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(!err.bytes().any(|b| b == 0x1b || b == 0x07), "{err:?}");
    assert!(!err.contains('\u{9b}'), "{err:?}");
    assert!(err.contains("a\\x1b[2J") && err.contains("\\x1b]0;title\\x07"), "{err}");
    assert!(err.contains("// \\x1b[31m\\u{9b}"), "{err}");
}

/// A scene folder `scene/` and a folder beside it, `outside/`, holding `data.txt`.
fn sandbox(name: &str) -> (PathBuf, PathBuf) {
    let dir = temp_dir(name);
    let (scene, outside) = (dir.join("scene"), dir.join("outside"));
    std::fs::create_dir_all(&scene).unwrap();
    std::fs::create_dir_all(&outside).unwrap();
    write(&outside, "data.txt", b"1, 2\n");
    (scene, outside)
}

/// Runs `check` on a scene that opens `file` in `mode`, from the scene's folder.
fn fopen_in(scene: &Path, file: &str, mode: &str, extra: &[&str]) -> Output {
    let text = format!("#include \"lib.inc\"\n#fopen F \"{file}\" {mode}\n#write (F, \"overwritten\")\n");
    let text = if mode == "read" { text.replace("#write (F, \"overwritten\")", "#read (F, A)") } else { text };
    write(scene, "lib.inc", b"#declare Lib = 1;\n");
    let s = write(scene, "scene.scn", text.as_bytes());
    let mut args = vec!["check", s.as_str()];
    args.extend_from_slice(extra);
    rayscene(&args, scene)
}

#[test]
fn written_values_read_back_the_same() {
    let (scene, _) = sandbox("fileio-round-trip");
    let text = br#"#declare V = <1, -2.5, 3e-7>;
#fopen Out "values.txt" write
#write (Out, "\"a, b\",", -123.45, ",", V, ",", 1/4, ",", <0.5, 2>, "\n")
#fclose Out
#fopen Out "values.txt" append
#write (Out, 1234567, ",", 1/3, "\n")
#fclose Out
#fopen In "values.txt" read
#read (In, S, F, W, Q, U)
#read (In, Big, Third)
#if (strcmp(S, "a, b") != 0 | F != -123.45 | W.x != 1 | W.y != -2.5 | W.z != 3e-7 | Q != 0.25 | U.u != 0.5 | U.v != 2)
  #error "a value did not read back"
#end
#if (Big != 1234570 | Third != 0.333333) #error "six significant digits expected" #end
#debug concat("read back: ", S, " ", str(F, 0, 2), "\n")
"#;
    let s = write(&scene, "round.scn", text);
    let o = rayscene(&["check", &s], &scene);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("read back: a, b -123.45"), "{}", stderr(&o));
    let written = std::fs::read_to_string(scene.join("values.txt")).unwrap();
    assert_eq!(written, "\"a, b\",-123.45,<1,-2.5,3e-07>,0.25,<0.5,2>\n1.23457e+06,0.333333\n");
}

/// Binary word types write the value after them as integers of that size and byte
/// order, rounded and clamped; a string after one is an error at the string.
#[test]
fn binary_words_are_written_rounded_in_their_byte_order() {
    let (scene, _) = sandbox("fileio-binary");
    let text = br#"#fopen F "words.bin" write
#write (F, uint8 65.4, uint8 300, sint8 -1, sint16be -2, uint16le 258, "x", sint32le <1, -1>, uint16be 0.5)
#fclose F
"#;
    let s = write(&scene, "words.scn", text);
    let o = rayscene(&["check", &s], &scene);
    assert!(o.status.success(), "{}", stderr(&o));
    let bytes = std::fs::read(scene.join("words.bin")).unwrap();
    let want: &[u8] = &[0x41, 0xff, 0xff, 0xff, 0xfe, 0x02, 0x01, b'x', 1, 0, 0, 0, 0xff, 0xff, 0xff, 0xff, 0, 1];
    assert_eq!(bytes, want);
    let s = write(&scene, "word_string.scn", b"#fopen F \"w2.bin\" write\n#write (F, uint8 \"A\")\n");
    let o = rayscene(&["check", &s], &scene);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("`uint8` writes floats and vectors as binary words, not a string"), "{}", stderr(&o));
}

#[test]
fn files_still_open_at_the_end_are_written() {
    let (scene, _) = sandbox("fileio-unclosed");
    let s = write(&scene, "open.scn", b"#fopen F \"left_open.txt\" write\n#write (F, \"kept\", 2)\n");
    let o = rayscene(&["check", &s], &scene);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(scene.join("left_open.txt")).unwrap(), "kept2");
}

#[test]
fn writing_outside_the_allowed_folders_is_refused() {
    let (scene, outside) = sandbox("fileio-write-escape");
    let absolute = outside.join("abs.txt").display().to_string();
    std::os::unix::fs::symlink(outside.join("data.txt"), scene.join("link.txt")).unwrap();
    std::os::unix::fs::symlink(&outside, scene.join("linked_dir")).unwrap();
    std::fs::create_dir_all(scene.join("sub")).unwrap();
    for file in [
        "../outside/data.txt",
        "../outside/new.txt",
        "./sub/../../outside/new.txt",
        &absolute,
        "link.txt",
        "linked_dir/new.txt",
    ] {
        let o = fopen_in(&scene, file, "write", &[]);
        assert_eq!(o.status.code(), Some(1), "{file}");
        let err = stderr(&o);
        assert!(err.contains("is outside the folders"), "{file}: {err}");
        assert!(
            err.contains("--allow-write") && err.contains(&scene.canonicalize().unwrap().display().to_string()),
            "{err}"
        );
    }
    assert_eq!(std::fs::read_to_string(outside.join("data.txt")).unwrap(), "1, 2\n");
    assert!(!outside.join("new.txt").exists() && !outside.join("abs.txt").exists());
}

#[test]
fn the_scene_and_its_includes_are_never_written() {
    let (scene, _) = sandbox("fileio-self");
    std::os::unix::fs::symlink(scene.join("scene.scn"), scene.join("to_scene.txt")).unwrap();
    for file in ["scene.scn", "./lib.inc", "../scene/scene.scn", "to_scene.txt"] {
        for mode in ["write", "append"] {
            let o = fopen_in(&scene, file, mode, &[]);
            assert_eq!(o.status.code(), Some(1), "{file}");
            assert!(stderr(&o).contains("the scene reads it"), "{file}: {}", stderr(&o));
            assert!(!std::fs::read_to_string(scene.join("scene.scn")).unwrap().contains("overwritten\n"));
            assert_eq!(std::fs::read_to_string(scene.join("lib.inc")).unwrap(), "#declare Lib = 1;\n");
        }
    }
}

#[test]
fn allow_write_widens_the_sandbox() {
    let (scene, outside) = sandbox("fileio-allow");
    let o = fopen_in(&scene, "../outside/new.txt", "write", &["--allow-write", "../outside"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(outside.join("new.txt")).unwrap(), "overwritten");
    // Another folder is still closed.
    let o = fopen_in(&scene, "../new.txt", "write", &["--allow-write", "../outside"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
}

#[test]
fn reading_outside_the_allowed_folders_is_refused() {
    let (scene, outside) = sandbox("fileio-read-escape");
    std::os::unix::fs::symlink(outside.join("data.txt"), scene.join("link.txt")).unwrap();
    let absolute = outside.join("data.txt").display().to_string();
    for file in ["../outside/data.txt", &absolute, "link.txt"] {
        let o = fopen_in(&scene, file, "read", &[]);
        assert_eq!(o.status.code(), Some(1), "{file}");
        assert!(stderr(&o).contains("is outside the folders"), "{file}: {}", stderr(&o));
    }
    // An `-I` folder may be read.
    let o = fopen_in(&scene, "link.txt", "read", &["-I", "../outside"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn only_regular_files_are_opened() {
    let (scene, _) = sandbox("fileio-special");
    let fifo = scene.join("fifo");
    let made = Command::new("mkfifo").arg(&fifo).status().is_ok_and(|s| s.success());
    let mut cases = vec![("/dev/zero", "read", vec!["-I", "/dev"]), (".", "read", vec![]), (".", "write", vec![])];
    if made {
        cases.push(("fifo", "read", vec![]));
        cases.push(("fifo", "write", vec![]));
    }
    for (file, mode, extra) in cases {
        let o = fopen_in(&scene, file, mode, &extra);
        assert_eq!(o.status.code(), Some(1), "{file}");
        let err = stderr(&o);
        assert!(err.contains("it is not a regular file") || err.contains("it is a folder"), "{file} {mode}: {err}");
    }
}

#[test]
fn a_loop_cannot_open_files_without_end() {
    let (scene, _) = sandbox("fileio-many");
    let text =
        b"#for (I, 1, 20000)\n  #fopen F concat(\"f\", str(mod(I, 3), 0, 0), \".txt\") write\n  #fclose F\n#end\n";
    let s = write(&scene, "many.scn", text);
    let o = rayscene(&["check", &s], &scene);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("opened more than 10000 files for writing"), "{}", stderr(&o));
}

#[test]
fn a_file_is_used_only_the_way_it_was_opened() {
    let (scene, _) = sandbox("fileio-mode");
    let s = write(&scene, "mode.scn", b"#fopen F \"w.txt\" write\n#read (F, A)\n");
    let o = rayscene(&["check", &s], &scene);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("`F` was opened for writing"), "{}", stderr(&o));
    let s = write(&scene, "closed.scn", b"#fopen F \"w.txt\" write\n#fclose F\n#write (F, 1)\n");
    let o = rayscene(&["check", &s], &scene);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("`F` is not an open file"), "{}", stderr(&o));
}
