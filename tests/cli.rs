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
    assert_eq!(o.status.code(), Some(1));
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
    let o = rayscene(&["dump", &s, "--scene", "-D", "R"], &dir);
    assert_eq!(o.status.code(), Some(2), "a define without a value is a command-line error");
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
