//! An animation's frames: the scene is parsed once and evaluated per frame, and an
//! include file that changes between frames is read again.

use rayscene::animation::Animation;
use rayscene::eval::Options;
use rayscene::load::{self, Input};

fn temp_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rayscene-animation-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn animation(frames: i64) -> Animation {
    Animation { initial_frame: 1, final_frame: frames, initial_clock: 0.0, final_clock: 1.0, cyclic: false }
}

/// The radius of the scene's one sphere, from its world-space bounding box.
fn radius(scene: &rayscene::scene::Scene) -> f64 {
    let b = scene.bounds.first().expect("one bounded object");
    f64::from(b.max.x - b.min.x) / 2.0
}

#[test]
fn each_file_is_parsed_once_for_the_whole_animation() {
    let dir = temp_dir("once");
    std::fs::write(dir.join("size.inc"), "#declare Size = 1 + clock;\n").unwrap();
    let scene = dir.join("s.scn");
    std::fs::write(&scene, "#include \"size.inc\"\nsphere { 0, Size }\n").unwrap();
    let a = animation(3);
    let clocks: Vec<_> = (1..=3).map(|f| a.clock(f)).collect();
    let (mut parsed, mut radii) = (Vec::new(), Vec::new());
    load::load_frames(&Input::File(scene), &Options::default(), &clocks, &mut |frame| {
        let frame = frame.expect("the frame loads");
        parsed.push(frame.stats.files_parsed);
        radii.push(radius(&frame.value));
        true
    });
    assert_eq!(parsed, [2, 0, 0], "the scene and its include are parsed in the first frame only");
    for (r, want) in radii.iter().zip([1.0, 1.5, 2.0]) {
        assert!((r - want).abs() < 1e-3, "{radii:?}");
    }
}

#[test]
fn an_include_that_changes_between_frames_is_read_again() {
    let dir = temp_dir("changed");
    let inc = dir.join("size.inc");
    std::fs::write(&inc, "#declare Size = 1;\n").unwrap();
    let scene = dir.join("s.scn");
    std::fs::write(&scene, "#include \"size.inc\"\nsphere { 0, Size }\n").unwrap();
    let a = animation(2);
    let clocks: Vec<_> = (1..=2).map(|f| a.clock(f)).collect();
    let (mut radii, mut parsed) = (Vec::new(), Vec::new());
    load::load_frames(&Input::File(scene), &Options::default(), &clocks, &mut |frame| {
        let frame = frame.expect("the frame loads");
        radii.push(radius(&frame.value));
        parsed.push(frame.stats.files_parsed);
        // A longer file: its size changes, whatever the clock's resolution.
        std::fs::write(&inc, "#declare Size = 2.5;\n").unwrap();
        true
    });
    assert!((radii[0] - 1.0).abs() < 1e-3 && (radii[1] - 2.5).abs() < 1e-3, "{radii:?}");
    assert_eq!(parsed, [2, 1]);
}

#[test]
fn a_syntax_error_ends_the_animation_at_once() {
    let a = animation(5);
    let clocks: Vec<_> = (1..=5).map(|f| a.clock(f)).collect();
    let input = Input::Text { name: "bad.scn".into(), text: "sphere { 0, 1 ".into() };
    let mut calls = 0;
    load::load_frames(&input, &Options::default(), &clocks, &mut |frame| {
        calls += 1;
        assert!(frame.is_err());
        true
    });
    assert_eq!(calls, 1);
}
