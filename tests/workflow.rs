//! The command line's workflow features: animation frames and clocks, region and tile
//! renders joined by `merge`, pipes, the closing line, JSON statistics, completions,
//! the manual page, exit codes and `watch`.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::Duration;

fn rayscene(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rayscene")).args(args).current_dir(cwd).output().expect("run rayscene")
}

/// Runs rayscene with `input` on standard input.
fn rayscene_with_input(args: &[&str], cwd: &Path, input: &[u8]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rayscene"))
        .args(args)
        .current_dir(cwd)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run rayscene");
    child.stdin.take().unwrap().write_all(input).unwrap();
    child.wait_with_output().unwrap()
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rayscene-workflow-{}-{name}", std::process::id()));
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

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

/// A scene that prints the animation's values and moves a ball with the clock.
const CLOCK_SCENE: &str = r#"#debug concat("frame ", str(frame_number,0,0), " of ", str(initial_frame,0,0), "..", str(final_frame,0,0),
  ": clock ", str(clock,0,4), " in ", str(initial_clock,0,2), "..", str(final_clock,0,2),
  " delta ", str(clock_delta,0,4), " on ", str(clock_on,0,0), "\n")
camera { location <0, 0, -4> look_at 0 }
light_source { <0, 5, -5>, rgb 1 }
sphere { <clock, 0, 0>, 1 pigment { rgb 1 } }
"#;

fn write_clock_scene(dir: &Path) -> String {
    let p = dir.join("clock.scn");
    std::fs::write(&p, CLOCK_SCENE).unwrap();
    p.display().to_string()
}

fn debug_lines(o: &Output) -> Vec<String> {
    stderr(o).lines().filter(|l| l.starts_with("frame ")).map(str::to_string).collect()
}

#[test]
fn frames_are_numbered_with_the_width_of_the_last() {
    let dir = temp_dir("frames");
    let s = write_clock_scene(&dir);
    let o = rayscene(&["render", &s, "-W", "4", "-H", "4", "--frames", "1..10", "-o", "out.png", "--quiet"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    let expected: Vec<String> = (1..=10).map(|i| format!("out{i:02}.png")).chain(["clock.scn".into()]).collect();
    let mut expected = expected;
    expected.sort();
    assert_eq!(names(&dir), expected);
    // Without -o: the scene's name with .ppm, numbered.
    let dir = temp_dir("frames-default");
    let s = write_clock_scene(&dir);
    let o = rayscene(&["render", &s, "-W", "4", "-H", "4", "--frames", "8..9", "--quiet"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(names(&dir), ["clock.scn", "clock8.ppm", "clock9.ppm"]);
}

/// The values POV-Ray 3.7 gives for the same options (+KFI1 +KFF4 +KC; +KFI1 +KFF10
/// +SF3 +EF4; +K0.3; no clock at all).
#[test]
fn clock_values_are_pov_rays() {
    let dir = temp_dir("clock");
    let s = write_clock_scene(&dir);
    let small = ["-W", "4", "-H", "4", "--quiet"];
    let run = |extra: &[&str]| {
        let args: Vec<&str> = ["render", s.as_str()].iter().chain(&small).chain(extra).copied().collect();
        let o = rayscene(&args, &dir);
        assert!(o.status.success(), "{}", stderr(&o));
        debug_lines(&o)
    };
    assert_eq!(
        run(&["--frames", "1..4", "--cyclic", "-o", "c.ppm"]),
        [
            "frame 1 of 1..5: clock 0.0000 in 0.00..1.00 delta 0.2500 on 1",
            "frame 2 of 1..5: clock 0.2500 in 0.00..1.00 delta 0.2500 on 1",
            "frame 3 of 1..5: clock 0.5000 in 0.00..1.00 delta 0.2500 on 1",
            "frame 4 of 1..5: clock 0.7500 in 0.00..1.00 delta 0.2500 on 1",
        ]
    );
    assert_eq!(
        run(&["--frames", "3..4", "--animation", "1..10", "-o", "s.ppm"]),
        [
            "frame 3 of 1..10: clock 0.2222 in 0.00..1.00 delta 0.1111 on 1",
            "frame 4 of 1..10: clock 0.3333 in 0.00..1.00 delta 0.1111 on 1",
        ]
    );
    assert!(names(&dir).contains(&"s03.ppm".to_string()), "{:?}", names(&dir));
    assert_eq!(
        run(&["--frames", "0..2", "--clock-range", "2..3", "-o", "r.ppm"]),
        [
            "frame 0 of 0..2: clock 2.0000 in 2.00..3.00 delta 0.5000 on 1",
            "frame 1 of 0..2: clock 2.5000 in 2.00..3.00 delta 0.5000 on 1",
            "frame 2 of 0..2: clock 3.0000 in 2.00..3.00 delta 0.5000 on 1",
        ]
    );
    assert_eq!(
        run(&["--clock", "0.3", "-o", "k.ppm"]),
        ["frame 0 of 0..0: clock 0.3000 in 0.00..0.00 delta 0.0000 on 1"]
    );
    assert_eq!(run(&["-o", "n.ppm"]), ["frame 0 of 0..0: clock 0.0000 in 0.00..0.00 delta 0.0000 on 0"]);
    // The clock moves the ball: frames differ.
    assert_ne!(std::fs::read(dir.join("r0.ppm")).unwrap(), std::fs::read(dir.join("r2.ppm")).unwrap());
}

/// Renders `scene` whole and as four tiles, merges the tiles, and compares bytes.
fn tiles_merge_to_the_whole(name: &str, extra: &[&str], ext: &str) {
    let dir = temp_dir(name);
    let s = scene("glass.scn");
    let size = ["-W", "40", "-H", "30", "--quiet"];
    let whole = format!("whole.{ext}");
    let args: Vec<&str> =
        ["render", s.as_str(), "-o", whole.as_str()].iter().chain(&size).chain(extra).copied().collect();
    let o = rayscene(&args, &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    let mut parts = Vec::new();
    for i in 1..=4 {
        let (tile, part) = (format!("{i}/4"), format!("part{i}.{ext}"));
        let args: Vec<&str> = ["render", s.as_str(), "--tile", tile.as_str(), "-o", part.as_str()]
            .iter()
            .chain(&size)
            .chain(extra)
            .copied()
            .collect();
        let o = rayscene(&args, &dir);
        assert!(o.status.success(), "{}", stderr(&o));
        parts.push(part);
    }
    let merged = format!("merged.{ext}");
    // The parts may come in any order.
    let args: Vec<&str> =
        ["merge"].into_iter().chain(parts.iter().rev().map(String::as_str)).chain(["-o", merged.as_str()]).collect();
    let o = rayscene(&args, &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("merged 4 parts"), "{}", stderr(&o));
    assert!(
        std::fs::read(dir.join(&merged)).unwrap() == std::fs::read(dir.join(&whole)).unwrap(),
        "{name}: the merged image differs from the whole render"
    );
}

#[test]
fn four_tiles_merge_into_the_whole_image() {
    tiles_merge_to_the_whole("tiles", &[], "ppm");
}

#[test]
fn four_tiles_merge_into_the_whole_image_with_anti_aliasing() {
    tiles_merge_to_the_whole("tiles-aa", &["--aa", "3"], "png");
    // Adaptive anti-aliasing looks at neighbours across the tiles' edges.
    tiles_merge_to_the_whole("tiles-adaptive", &["--aa-threshold", "0.05"], "ppm");
}

#[test]
fn regions_in_pixels_and_fractions_merge() {
    let dir = temp_dir("regions");
    let s = scene("whitted.scn");
    let size = ["-W", "30", "-H", "20", "--quiet"];
    let render = |extra: &[&str]| {
        let args: Vec<&str> = ["render", s.as_str()].iter().chain(&size).chain(extra).copied().collect();
        let o = rayscene(&args, &dir);
        assert!(o.status.success(), "{}", stderr(&o));
    };
    render(&["-o", "whole.ppm"]);
    render(&["--region", "0,0,0.5,1.0", "-o", "left.ppm"]);
    render(&["--region", "15,0,30,20", "-o", "right.ppm"]);
    let o = rayscene(&["merge", "left.ppm", "right.ppm", "-o", "merged.ppm"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::read(dir.join("merged.ppm")).unwrap() == std::fs::read(dir.join("whole.ppm")).unwrap());
    let header = std::fs::read(dir.join("left.ppm")).unwrap();
    let text = String::from_utf8_lossy(&header[..200]);
    assert!(text.contains("# rayscene-part: 0,0,15,20 of 30x20"), "{text}");
}

#[test]
fn merge_refuses_parts_that_do_not_fit_together() {
    let dir = temp_dir("merge-refuses");
    let s = scene("whitted.scn");
    let render = |extra: &[&str]| {
        let args: Vec<&str> =
            ["render", s.as_str(), "-W", "20", "-H", "20", "--quiet"].iter().chain(extra).copied().collect();
        let o = rayscene(&args, &dir);
        assert!(o.status.success(), "{}", stderr(&o));
    };
    render(&["--tile", "1/2", "-o", "top.ppm"]);
    render(&["--tile", "2/2", "-o", "bottom.ppm"]);
    render(&["--tile", "2/2", "--aa", "2", "-o", "bottom-aa.ppm"]);
    render(&["--region", "0,5,20,20", "-o", "low.ppm"]);
    render(&["-o", "whole.ppm"]);
    let other = dir.join("other.scn");
    std::fs::write(&other, std::fs::read_to_string(&s).unwrap() + "\n// changed\n").unwrap();
    let o = rayscene(
        &[
            "render",
            other.to_str().unwrap(),
            "-W",
            "20",
            "-H",
            "20",
            "--tile",
            "2/2",
            "-o",
            "bottom-other.ppm",
            "--quiet",
        ],
        &dir,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let o = rayscene(&["render", &s, "-W", "20", "-H", "30", "--tile", "2/2", "-o", "bottom-big.ppm", "--quiet"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    let cases: &[(&[&str], &str)] = &[
        (&["top.ppm"], "leave a gap: no part holds pixel (0, 10)"),
        (&["top.ppm", "low.ppm"], "overlap: both hold pixel (0, 5)"),
        (&["top.ppm", "bottom-aa.ppm"], "different renders: settings"),
        (&["top.ppm", "bottom-other.ppm"], "different renders: scene digests"),
        (&["top.ppm", "bottom-big.ppm"], "different renders: sizes `20x20` and `20x30`"),
        (&["top.ppm", "whole.ppm"], "`whole.ppm` is not a part of a larger image"),
        (&["top.ppm", "missing.ppm"], "cannot read `missing.ppm`"),
    ];
    for (parts, message) in cases {
        let args: Vec<&str> = ["merge"].iter().chain(parts.iter()).chain(&["-o", "out.ppm"]).copied().collect();
        let o = rayscene(&args, &dir);
        assert_eq!(o.status.code(), Some(1), "{parts:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(message), "{parts:?}: {}", stderr(&o));
        assert!(!dir.join("out.ppm").exists());
    }
    let o = rayscene(&["merge", "top.ppm", "bottom.ppm", "-o", "out.ppm"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn scenes_come_from_stdin_and_images_go_to_stdout() {
    let dir = temp_dir("pipes");
    std::fs::write(dir.join("ball.inc"), "#declare Ball = sphere { 0, 1 pigment { rgb <1, 0.5, 0> } }\n").unwrap();
    let text = "#include \"ball.inc\"\ncamera { location -3*z look_at 0 }\nlight_source { <2, 4, -3>, rgb 1 }\nobject { Ball }\n";
    std::fs::write(dir.join("ball.scn"), text).unwrap();
    let o = rayscene(&["render", "ball.scn", "-W", "12", "-H", "9", "-o", "file.png", "--quiet"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    let file = std::fs::read(dir.join("file.png")).unwrap();
    let o = rayscene_with_input(
        &["render", "-", "-W", "12", "-H", "9", "-o", "-", "--format", "png"],
        &dir,
        text.as_bytes(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(o.stdout == file, "the piped image differs from the file");
    assert!(stderr(&o).contains("wrote a PNG image to standard output (12x9)"), "{}", stderr(&o));
    // PPM by default; and mistakes in a piped scene are reported as <stdin>.
    let o = rayscene_with_input(&["render", "-", "-W", "2", "-H", "2", "-o", "-", "--quiet"], &dir, text.as_bytes());
    assert!(o.stdout.starts_with(b"P6\n2 2\n255\n"), "{:?}", &o.stdout[..12.min(o.stdout.len())]);
    let o = rayscene_with_input(&["render", "-", "-o", "-"], &dir, b"sphere { 0, <1, 2> }\n");
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("<stdin>:1:"), "{}", stderr(&o));
    assert!(o.stdout.is_empty());
    // check reads standard input too.
    let o = rayscene_with_input(&["check", "-"], &dir, text.as_bytes());
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("ok, 1 object"));
}

/// `-o -` is refused when standard output is a terminal; `script` (util-linux) gives
/// the command one.
#[test]
fn an_image_is_not_written_to_a_terminal() {
    if Command::new("script").arg("--version").output().is_err() {
        eprintln!("skipped: `script` (util-linux) is not installed, so there is no terminal to test with");
        return;
    }
    let dir = temp_dir("terminal");
    let command =
        format!("{} render {} -W 4 -H 4 -o -; echo status=$?", env!("CARGO_BIN_EXE_rayscene"), scene("whitted.scn"));
    let o = Command::new("script").args(["-qec", &command, "/dev/null"]).current_dir(&dir).output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("refusing to write an image to the terminal"), "{text}");
    assert!(text.contains("status=2"), "{text}");
}

#[test]
fn a_render_ends_with_one_line_unless_quiet() {
    let dir = temp_dir("closing");
    let o = rayscene(&["render", &scene("whitted.scn"), "-W", "16", "-H", "12", "-o", "w.png"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.starts_with("wrote w.png (16x12) in ") && err.ends_with(" s\n"), "{err}");
    let o = rayscene(&["render", &scene("whitted.scn"), "-W", "16", "-H", "12", "-o", "w.png", "--quiet"], &dir);
    assert!(o.stderr.is_empty(), "{}", stderr(&o));
}

#[test]
fn json_statistics_are_one_object() {
    let dir = temp_dir("json");
    let s = write_clock_scene(&dir);
    let o = rayscene(
        &["render", &s, "-W", "8", "-H", "6", "--frames", "1..3", "--stats=json", "--quiet", "-o", "f.ppm"],
        &dir,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let line = stderr(&o).lines().rfind(|l| l.starts_with('{')).expect("a JSON line").to_string();
    let v: serde_json::Value = serde_json::from_str(&line).expect("valid JSON");
    assert_eq!(v["frames"], 3);
    assert_eq!(v["files_parsed"], 1, "the scene is parsed once for all frames");
    assert_eq!((v["width"].as_u64(), v["height"].as_u64()), (Some(8), Some(6)));
    assert_eq!(v["rays"]["primary"], 3 * 8 * 6);
    assert_eq!(v["objects"], 1);
    assert_eq!(v["lights"], 1);
    assert!(v["region"].is_null());
    assert_eq!(v["output"], "f.ppm");
    for key in ["parse", "evaluate", "build", "render", "write", "total"] {
        assert!(v["seconds"][key].as_f64().is_some_and(|t| t >= 0.0), "{key}: {line}");
    }
    let total = v["rays"]["total"].as_u64().unwrap();
    let parts: u64 =
        ["primary", "shadow", "reflected", "refracted"].iter().map(|k| v["rays"][k].as_u64().unwrap()).sum();
    assert_eq!(total, parts);
    let o = rayscene(&["check", &s, "--stats=json"], &dir);
    let v: serde_json::Value = serde_json::from_str(stderr(&o).lines().last().unwrap()).expect("valid JSON");
    assert_eq!(v["objects"], 1);
}

#[test]
fn completions_and_the_manual_page_are_generated() {
    let dir = temp_dir("completions");
    for shell in ["bash", "zsh", "fish", "powershell"] {
        let o = rayscene(&["completions", shell], &dir);
        assert!(o.status.success(), "{shell}: {}", stderr(&o));
        let script = String::from_utf8_lossy(&o.stdout);
        assert!(script.contains("rayscene") && script.contains("merge") && script.contains("--region"), "{shell}");
    }
    let o = rayscene(&["completions", "tcsh"], &dir);
    assert_eq!(o.status.code(), Some(2));
    let o = rayscene(&["man"], &dir);
    assert!(o.status.success());
    let page = String::from_utf8_lossy(&o.stdout);
    assert!(page.starts_with(".ie") || page.contains(".TH rayscene"), "{}", &page[..200.min(page.len())]);
}

#[test]
fn command_line_mistakes_exit_2() {
    let dir = temp_dir("exit2");
    let s = scene("whitted.scn");
    let cases: &[(&[&str], &str)] = &[
        (&["render", &s, "-o", "out.jpg"], "unknown image format"),
        (&["render", &s, "-D", "clock=0.25"], "--clock"),
        (&["render", &s, "--regoin", "0,0,1,1"], "--region"),
        (&["render", &s, "--region", "0,0,900,10"], "not a rectangle inside the 800x600 image"),
        (&["render", &s, "--tile", "5/4"], "numbered 1 to N"),
        (&["render", &s, "--frames", "3..1"], "not before the first"),
        (&["render", &s, "--frames", "1..20", "--animation", "1..10"], "not all in the animation"),
        (&["render", &s, "--cyclic"], "--frames"),
        (&["render", &s, "-o", "a.png", "--format", "ppm"], "--format"),
        (&["merge", "a.ppm", "-o", "b.gif"], "unknown image format"),
        (&["watch", "-"], "needs a scene file"),
    ];
    for (args, message) in cases {
        let o = rayscene(args, &dir);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(message), "{args:?}: {}", stderr(&o));
    }
    assert!(names(&dir).is_empty(), "{:?}", names(&dir));
}

#[test]
fn an_include_folder_that_does_not_exist_warns() {
    let dir = temp_dir("include-warn");
    let o = rayscene(&["render", &scene("whitted.scn"), "-W", "4", "-H", "4", "-I", "nowhere", "--quiet"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("warning: the include folder `nowhere` does not exist"), "{}", stderr(&o));
}

#[test]
fn watch_renders_again_when_an_include_changes() {
    let dir = temp_dir("watch");
    let inc = dir.join("colour.inc");
    std::fs::write(&inc, "#declare C = rgb <1, 0, 0>;\n").unwrap();
    let text = "#include \"colour.inc\"\ncamera { location -3*z look_at 0 }\nlight_source { <0, 0, -5>, rgb 1 }\nsphere { 0, 1 pigment { C } }\nbackground { C }\n";
    std::fs::write(dir.join("w.scn"), text).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_rayscene"))
        .args(["watch", "w.scn", "-W", "4", "-H", "4", "-o", "w.ppm"])
        .current_dir(&dir)
        .stderr(Stdio::piped())
        .spawn()
        .expect("start watch");
    // Each render ends with "watching N files ..." once watch waits for the next change.
    let (lines, waiting) = std::sync::mpsc::channel();
    let stderr = child.stderr.take().unwrap();
    std::thread::spawn(move || {
        for line in std::io::BufRead::lines(std::io::BufReader::new(stderr)).map_while(Result::ok) {
            let _ = lines.send(line);
        }
    });
    let next_wait = || loop {
        match waiting.recv_timeout(Duration::from_secs(30)) {
            Ok(line) if line.starts_with("watching 2 files") => return true,
            Ok(_) => {}
            Err(_) => return false,
        }
    };
    let image = dir.join("w.ppm");
    let first = next_wait() && image.exists();
    let before = std::fs::read(&image).ok();
    // A mistake keeps the last good image.
    std::fs::write(&inc, "#declare C = rgb <0, 0, 1>\n#declare = ;\n").unwrap();
    let failed_render_done = next_wait();
    let kept = std::fs::read(&image).ok() == before;
    std::fs::write(&inc, "#declare C = rgb <0, 0, 1>;\n").unwrap();
    let changed = next_wait() && std::fs::read(&image).ok().is_some_and(|b| Some(b) != before);
    let _ = child.kill();
    let _ = child.wait();
    assert!(first, "watch wrote no first image");
    assert!(failed_render_done, "watch did not try the scene again after the include changed");
    assert!(kept, "a failed render replaced the image");
    assert!(changed, "watch did not render again after the include was fixed");
    let bytes = std::fs::read(&image).unwrap();
    let header = b"P6\n4 4\n255\n".len();
    assert_eq!(&bytes[header..header + 3], &[0, 0, 255], "the new image has the new colour");
}

/// The recipe of docs/distributed.md for GNU parallel: four tiles as four jobs, then
/// merge. Needs `parallel` (apt-get install parallel).
#[test]
fn gnu_parallel_recipe_renders_tiles_that_merge() {
    if Command::new("parallel").arg("--version").output().is_err() {
        eprintln!("skipped: GNU parallel is not installed (apt-get install parallel)");
        return;
    }
    let dir = temp_dir("parallel");
    let bin = env!("CARGO_BIN_EXE_rayscene");
    let s = scene("glass.scn");
    let o = rayscene(&["render", &s, "-W", "24", "-H", "16", "-o", "whole.png", "--quiet"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = Command::new("parallel")
        .args([
            "--will-cite",
            "-j",
            "2",
            bin,
            "render",
            &s,
            "-W",
            "24",
            "-H",
            "16",
            "--quiet",
            "--tile",
            "{}/4",
            "-o",
            "part{}.png",
            ":::",
            "1",
            "2",
            "3",
            "4",
        ])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let o = Command::new("sh")
        .args(["-c", &format!("{bin} merge part*.png -o merged.png --quiet")])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::read(dir.join("merged.png")).unwrap() == std::fs::read(dir.join("whole.png")).unwrap());
}
