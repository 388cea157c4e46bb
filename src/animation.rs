//! Animation frames as POV-Ray numbers them: the clock of each frame, and the numbered
//! file names its frames are written to.
//!
//! An animation runs from `initial_frame` to `final_frame`, with `clock` going from
//! `initial_clock` to `final_clock`. A render may take only a subset of those frames;
//! each keeps the clock it has in the whole animation. A cyclic animation ends one step
//! before its final clock, so that its last frame leads back into its first: POV-Ray
//! does that by counting one frame more, and reports that count as `final_frame`.

use std::ffi::OsString;
use std::ops::RangeInclusive;
use std::path::{Path, PathBuf};

use crate::eval::Clock;

/// The whole animation, as POV-Ray's `+KFI +KFF +KI +KF +KC` set it.
#[derive(Clone, Debug, PartialEq)]
pub struct Animation {
    pub initial_frame: i64,
    pub final_frame: i64,
    pub initial_clock: f64,
    pub final_clock: f64,
    pub cyclic: bool,
}

impl Animation {
    /// The frame number the scene sees as `final_frame`: one more for a cyclic animation.
    fn effective_final_frame(&self) -> i64 {
        self.final_frame + i64::from(self.cyclic)
    }

    /// The clock step between frames; 0 for an animation of one frame.
    fn delta(&self) -> f64 {
        let steps = self.effective_final_frame() - self.initial_frame;
        if steps <= 0 { 0.0 } else { (self.final_clock - self.initial_clock) / steps as f64 }
    }

    /// The built-in values for frame `frame` of the animation.
    pub fn clock(&self, frame: i64) -> Clock {
        let delta = self.delta();
        Clock {
            clock: self.initial_clock + (frame - self.initial_frame) as f64 * delta,
            initial_clock: self.initial_clock,
            final_clock: self.final_clock,
            clock_delta: delta,
            clock_on: true,
            frame_number: frame,
            initial_frame: self.initial_frame,
            final_frame: self.effective_final_frame(),
        }
    }

    /// Digits in a frame's file name: as many as the scene's `final_frame` has.
    pub fn digits(&self) -> usize {
        self.effective_final_frame().max(0).to_string().len()
    }

    /// The file of frame `frame`: the number, zero-padded to [`Animation::digits`],
    /// goes between the name's stem and its extension (`out.png` -> `out007.png`).
    pub fn frame_path(&self, output: &Path, frame: i64) -> PathBuf {
        let mut name: OsString = output.file_stem().map(|s| s.to_os_string()).unwrap_or_default();
        name.push(format!("{frame:0width$}", width = self.digits()));
        if let Some(ext) = output.extension() {
            name.push(".");
            name.push(ext);
        }
        output.with_file_name(name)
    }
}

/// Reads `A..B` (inclusive at both ends, as POV-Ray's frame numbers are): two whole
/// numbers for frames.
pub fn parse_frame_range(s: &str) -> Result<RangeInclusive<i64>, String> {
    let bad = || format!("`{s}` is not a range of frames; write FIRST..LAST, such as 1..100");
    let (a, b) = s.split_once("..").ok_or_else(bad)?;
    let (a, b): (i64, i64) = (a.trim().parse().map_err(|_| bad())?, b.trim().parse().map_err(|_| bad())?);
    if a < 0 || b < a {
        return Err(format!("`{s}`: frames are numbered from 0 up, and the last is not before the first"));
    }
    Ok(a..=b)
}

/// Reads `C0..C1`: the clock at the first and at the last frame.
pub fn parse_clock_range(s: &str) -> Result<(f64, f64), String> {
    let bad = || format!("`{s}` is not a clock range; write START..END, such as 0..1");
    let (a, b) = s.split_once("..").ok_or_else(bad)?;
    let (a, b): (f64, f64) = (a.trim().parse().map_err(|_| bad())?, b.trim().parse().map_err(|_| bad())?);
    if !a.is_finite() || !b.is_finite() {
        return Err(bad());
    }
    Ok((a, b))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn animation(frames: RangeInclusive<i64>, cyclic: bool) -> Animation {
        Animation {
            initial_frame: *frames.start(),
            final_frame: *frames.end(),
            initial_clock: 0.0,
            final_clock: 1.0,
            cyclic,
        }
    }

    /// The values POV-Ray 3.7 reports for `+KFI1 +KFF10`, frame 3.
    #[test]
    fn clock_runs_over_the_whole_animation() {
        let c = animation(1..=10, false).clock(3);
        assert_eq!((c.frame_number, c.initial_frame, c.final_frame), (3, 1, 10));
        assert!((c.clock - 2.0 / 9.0).abs() < 1e-15);
        assert!((c.clock_delta - 1.0 / 9.0).abs() < 1e-15);
        assert!(c.clock_on);
        assert_eq!(animation(1..=10, false).clock(10).clock, 1.0);
    }

    /// `+KFI1 +KFF4 +KC`: POV-Ray counts five frames, so the clock stops at 0.75.
    #[test]
    fn a_cyclic_animation_stops_a_step_short() {
        let a = animation(1..=4, true);
        let clocks: Vec<f64> = (1..=4).map(|f| a.clock(f).clock).collect();
        assert_eq!(clocks, [0.0, 0.25, 0.5, 0.75]);
        assert_eq!(a.clock(1).final_frame, 5);
        // 1..9 cyclic reports 10 frames, so names get two digits, as POV-Ray's do.
        assert_eq!(animation(1..=9, true).digits(), 2);
    }

    #[test]
    fn frame_names_are_padded_to_the_last_frame() {
        let a = animation(1..=100, false);
        assert_eq!(a.frame_path(Path::new("out/loops.png"), 7), Path::new("out/loops007.png"));
        assert_eq!(animation(1..=9, false).frame_path(Path::new("a.ppm"), 3), Path::new("a3.ppm"));
    }

    #[test]
    fn one_frame_has_the_initial_clock() {
        let c = animation(3..=3, false).clock(3);
        assert_eq!((c.clock, c.clock_delta), (0.0, 0.0));
    }

    #[test]
    fn ranges_are_read_and_checked() {
        assert_eq!(parse_frame_range("1..100"), Ok(1..=100));
        assert!(parse_frame_range("5..2").is_err());
        assert!(parse_frame_range("1-5").is_err());
        assert_eq!(parse_clock_range("0..2.5"), Ok((0.0, 2.5)));
        assert!(parse_clock_range("0..inf").is_err());
    }
}
