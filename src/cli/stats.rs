//! `--stats`: times and counts of a run, summed over its frames, as text or JSON.

use std::time::Duration;

use serde_json::json;

use rayscene::load::LoadStats;
use rayscene::render::{RayCounts, RenderStats};

use super::render::{Job, Target};

/// A run's times and counts, summed over its frames.
#[derive(Default)]
pub struct Totals {
    pub frames: usize,
    pub parse: Duration,
    pub evaluate: Duration,
    pub flatten: Duration,
    /// Building the acceleration structure.
    pub bvh: Duration,
    /// Building blocks of it beside the reading, off the path to the image.
    pub bvh_beside: Duration,
    pub render: Duration,
    pub write: Duration,
    pub rays: RayCounts,
    /// Scene and include files parsed: once each for a whole animation.
    pub files_parsed: u64,
    pub threads: usize,
    /// Of the last frame.
    pub objects: usize,
    pub lights: usize,
}

impl Totals {
    pub fn add(&mut self, load: &LoadStats, r: &RenderStats, write: Duration, objects: usize, lights: usize) {
        self.frames += 1;
        self.parse += load.parse;
        self.evaluate += load.evaluate;
        self.flatten += load.flatten;
        self.bvh += r.build + load.bvh_blocks;
        self.bvh_beside += load.bvh_beside;
        self.render += r.render;
        self.write += write;
        self.files_parsed += load.files_parsed;
        self.rays.add(&r.rays);
        self.threads = r.threads;
        (self.objects, self.lights) = (objects, lights);
    }

    fn rays_per_second(&self) -> f64 {
        self.rays.total() as f64 / self.render.as_secs_f64().max(1e-9)
    }
}

pub fn secs(d: Duration) -> String {
    format!("{:8.3} s", d.as_secs_f64())
}

/// The lines of `--stats`.
pub fn render_text(t: &Totals) -> String {
    let rays = t.rays;
    let per_sec = t.rays_per_second();
    let mut lines = Vec::new();
    if t.frames > 1 {
        lines.push(format!("frames     {}", t.frames));
    }
    lines.extend([
        format!("parse      {}", secs(t.parse)),
        format!("evaluate   {}", secs(t.evaluate)),
        format!(
            "build      {}  (flatten {:.3} s, bvh {:.3} s{})",
            secs(t.flatten + t.bvh),
            t.flatten.as_secs_f64(),
            t.bvh.as_secs_f64(),
            beside(t.bvh_beside)
        ),
        format!("render     {}  ({} threads)", secs(t.render), t.threads),
        format!("write      {}", secs(t.write)),
        format!("objects    {}, lights {}", t.objects, t.lights),
        format!(
            "rays       {} (primary {}, shadow {}, reflected {}, refracted {})",
            rays.total(),
            rays.primary,
            rays.shadow,
            rays.reflected,
            rays.refracted
        ),
        format!(
            "speed      {:.2} M rays/s ({:.2} M rays/s per thread)",
            per_sec / 1e6,
            per_sec / 1e6 / t.threads.max(1) as f64
        ),
    ]);
    lines.join("\n") + "\n"
}

/// The acceleration structure's blocks built beside the reading, when there were any.
fn beside(d: Duration) -> String {
    if d.is_zero() { String::new() } else { format!(", and {:.3} s beside evaluation", d.as_secs_f64()) }
}

/// `--stats=json`: one object (docs/language.md, "Statistics", gives its fields).
pub fn render_json(job: &Job, t: &Totals, elapsed: Duration) -> String {
    let output = match &job.target {
        Target::File { path, .. } => json!(path.display().to_string()),
        Target::Stdout(_) => json!("-"),
    };
    let region = job.render.region.map(|r| json!([r.x0, r.y0, r.x1, r.y1]));
    let value = json!({
        "scene": job.scene_name,
        "output": output,
        "width": job.render.width,
        "height": job.render.height,
        "region": region,
        "frames": t.frames,
        "files_parsed": t.files_parsed,
        "threads": t.threads,
        "objects": t.objects,
        "lights": t.lights,
        "seconds": {
            "parse": t.parse.as_secs_f64(),
            "evaluate": t.evaluate.as_secs_f64(),
            "build": (t.flatten + t.bvh).as_secs_f64(),
            "bvh_beside": t.bvh_beside.as_secs_f64(),
            "render": t.render.as_secs_f64(),
            "write": t.write.as_secs_f64(),
            "total": elapsed.as_secs_f64(),
        },
        "rays": {
            "total": t.rays.total(),
            "primary": t.rays.primary,
            "shadow": t.rays.shadow,
            "reflected": t.rays.reflected,
            "refracted": t.rays.refracted,
            "truncated_samples": t.rays.truncated_samples,
        },
        "rays_per_second": t.rays_per_second(),
    });
    value.to_string()
}

/// `check --stats=json`.
pub fn check_json(scene: &str, load: &LoadStats, counts: (usize, usize, usize)) -> String {
    let (objects, lights, warnings) = counts;
    json!({
        "scene": scene,
        "objects": objects,
        "lights": lights,
        "warnings": warnings,
        "loop_iterations": load.loop_iterations,
        "seconds": {
            "parse": load.parse.as_secs_f64(),
            "evaluate": load.evaluate.as_secs_f64(),
            "flatten": load.flatten.as_secs_f64(),
        },
    })
    .to_string()
}
