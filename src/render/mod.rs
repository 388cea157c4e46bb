//! Stage 4: rendering. Pixels are traced in square tiles on a rayon pool; each pixel
//! depends only on its own coordinates, so the image is the same, bit for bit, for any
//! number of threads.

pub mod atmosphere;
pub mod camera;
pub mod lights;
pub mod pigment;
pub mod sampler;
pub mod shading;
pub mod surface;
pub mod trace;

use std::time::{Duration, Instant};

use glam::DVec3;
use rayon::prelude::*;

pub use sampler::Antialias;
pub use trace::Tracer;

use crate::geometry::Ray;
use crate::image::Image;
use crate::scene::Scene;
use crate::scene::flat::FocalBlur;
use trace::RayState;

/// Tiles are this many pixels on a side.
const TILE: u32 = 16;

/// Stack for each render thread.
const RENDER_STACK: usize = 64 << 20;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RayCounts {
    pub primary: u64,
    pub shadow: u64,
    pub reflected: u64,
    pub refracted: u64,
    /// Samples whose ray tree reached [`trace::MAX_RAYS_PER_SAMPLE`] and was cut short.
    pub truncated_samples: u64,
    /// Rays traced for the current sample (not summed).
    pub(crate) pixel_rays: u64,
}

impl RayCounts {
    pub fn total(&self) -> u64 {
        self.primary + self.shadow + self.reflected + self.refracted
    }

    fn add(&mut self, o: &RayCounts) {
        self.primary += o.primary;
        self.shadow += o.shadow;
        self.reflected += o.reflected;
        self.refracted += o.refracted;
        self.truncated_samples += o.truncated_samples;
    }
}

#[derive(Clone, Debug)]
pub struct RenderOptions {
    pub width: u32,
    pub height: u32,
    /// Worker threads; `None` uses every core.
    pub threads: Option<usize>,
    /// `None`: one ray through each pixel centre.
    pub antialias: Option<Antialias>,
}

#[derive(Clone, Debug, Default)]
pub struct RenderStats {
    /// Building the acceleration structure.
    pub build: Duration,
    pub render: Duration,
    pub rays: RayCounts,
    pub threads: usize,
}

/// Why a render could not start.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("could not start {0} render threads: {1}")]
    Threads(usize, String),
}

/// Renders the scene. `progress` is called with the number of pixels finished as
/// each tile completes.
pub fn render(
    scene: Scene,
    opts: &RenderOptions,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<(Image, RenderStats), RenderError> {
    // Reflection and refraction recurse up to max_trace_level (256) deep; give the
    // workers room for that whatever the platform's default stack.
    let mut builder = rayon::ThreadPoolBuilder::new().stack_size(RENDER_STACK);
    if let Some(n) = opts.threads {
        builder = builder.num_threads(n);
    }
    let pool = builder.build().map_err(|e| RenderError::Threads(opts.threads.unwrap_or(0), e.to_string()))?;
    pool.install(|| {
        let start = Instant::now();
        let tracer = Tracer::new(scene);
        let build = start.elapsed();
        let start = Instant::now();
        let (image, rays) = render_with(&tracer, opts.width, opts.height, opts.antialias, progress);
        let stats = RenderStats { build, render: start.elapsed(), rays, threads: rayon::current_num_threads() };
        Ok((image, stats))
    })
}

/// Renders on the current rayon pool with an already built tracer.
pub fn render_with(
    tracer: &Tracer,
    width: u32,
    height: u32,
    antialias: Option<Antialias>,
    progress: &(dyn Fn(u64) + Sync),
) -> (Image, RayCounts) {
    let mut counts = RayCounts::default();
    let view = View { tracer, width, height };
    let pixels = match antialias {
        None => pass(width, height, &mut counts, progress, |x, y, c| to_f32(trace_at(&view, x, y, (0.5, 0.5), c))),
        Some(Antialias { grid, threshold: None }) => pass(width, height, &mut counts, progress, |x, y, c| {
            let n = grid * grid;
            let sum: DVec3 = (0..n).map(|i| trace_at(&view, x, y, sampler::sample_offset(x, y, i, grid), c)).sum();
            to_f32(sum / f64::from(n))
        }),
        Some(Antialias { grid, threshold: Some(t) }) => adaptive(&view, grid, t, &mut counts, progress),
    };
    (Image { width, height, pixels }, counts)
}

/// POV-Ray's adaptive anti-aliasing (method 1): trace every pixel centre, then
/// supersample each pixel that differs from its left or top neighbour by at least
/// `threshold` (and that neighbour), averaging the centre with the n x n samples.
fn adaptive(
    view: &View<'_>,
    grid: u32,
    threshold: f64,
    counts: &mut RayCounts,
    progress: &(dyn Fn(u64) + Sync),
) -> Vec<[f32; 3]> {
    let (width, height) = (view.width, view.height);
    let centres = pass(width, height, counts, progress, |x, y, c| to_f32(trace_at(view, x, y, (0.5, 0.5), c)));
    let at = |x: u32, y: u32| DVec3::from_array(centres[(y * width + x) as usize].map(f64::from));
    let mut marked = vec![false; centres.len()];
    for y in 0..height {
        for x in 0..width {
            let here = at(x, y);
            for (nx, ny) in [(x.wrapping_sub(1), y), (x, y.wrapping_sub(1))] {
                if nx < width && ny < height && sampler::differs(here, at(nx, ny), threshold) {
                    marked[(y * width + x) as usize] = true;
                    marked[(ny * width + nx) as usize] = true;
                }
            }
        }
    }
    let n = grid * grid;
    pass(width, height, counts, &|_| {}, |x, y, c| {
        let i = (y * width + x) as usize;
        if !marked[i] {
            return centres[i];
        }
        let sum: DVec3 = (0..n).map(|s| trace_at(view, x, y, sampler::sample_offset(x, y, s, grid), c)).sum();
        to_f32((at(x, y) + sum) / f64::from(n + 1))
    })
}

/// Runs `pixel` over the image in parallel tiles and returns the results in row order.
fn pass(
    width: u32,
    height: u32,
    counts: &mut RayCounts,
    progress: &(dyn Fn(u64) + Sync),
    pixel: impl Fn(u32, u32, &mut RayCounts) -> [f32; 3] + Sync,
) -> Vec<[f32; 3]> {
    let tiles: Vec<(u32, u32)> = (0..height.div_ceil(TILE))
        .flat_map(|ty| (0..width.div_ceil(TILE)).map(move |tx| (tx * TILE, ty * TILE)))
        .collect();
    let rendered: Vec<(Vec<[f32; 3]>, RayCounts)> = tiles
        .par_iter()
        .map(|&(x0, y0)| {
            let (w, h) = (TILE.min(width - x0), TILE.min(height - y0));
            let mut c = RayCounts::default();
            let mut out = Vec::with_capacity((w * h) as usize);
            for y in y0..y0 + h {
                for x in x0..x0 + w {
                    out.push(pixel(x, y, &mut c));
                }
            }
            progress(u64::from(w * h));
            (out, c)
        })
        .collect();
    let mut pixels = vec![[0.0; 3]; (width * height) as usize];
    for (&(x0, y0), (out, c)) in tiles.iter().zip(&rendered) {
        let w = TILE.min(width - x0) as usize;
        for (row, chunk) in out.chunks(w).enumerate() {
            let start = (y0 as usize + row) * width as usize + x0 as usize;
            pixels[start..start + w].copy_from_slice(chunk);
        }
        counts.add(c);
    }
    pixels
}

/// The tracer and the image it renders into.
struct View<'a> {
    tracer: &'a Tracer,
    width: u32,
    height: u32,
}

/// The colour of the primary ray through (x + dx, y + dy): (0.5, 0.5) is the centre of
/// pixel (x, y).
fn trace_at(view: &View<'_>, x: u32, y: u32, (dx, dy): (f64, f64), counts: &mut RayCounts) -> DVec3 {
    let (tracer, w, h) = (view.tracer, view.width, view.height);
    // A pixel the projection sends no ray through is black, as in POV-Ray.
    let Some(ray) = camera::primary_ray(&tracer.camera, f64::from(x) + dx, f64::from(y) + dy, w, h) else {
        return DVec3::ZERO;
    };
    match &tracer.camera.blur {
        None => {
            counts.primary += 1;
            counts.pixel_rays = 0;
            tracer.trace(&ray, RayState::primary(), counts)
        }
        Some(blur) => blurred(tracer, &ray, blur, (x, y), counts),
    }
}

/// Focal blur: rays from points of the aperture through the point of the focal plane
/// that the pinhole ray reaches, averaged until POV-Ray's statistical test says the
/// mean is within the variance with the given confidence (or the maximum is reached).
/// The lens points are a hash of the pixel and the sample, so the image is the same on
/// every run.
fn blurred(tracer: &Tracer, ray: &Ray, blur: &FocalBlur, pixel: (u32, u32), counts: &mut RayCounts) -> DVec3 {
    let cam = &tracer.camera;
    let d = cam.direction.normalize();
    let focus = ray.at(blur.focal_distance / ray.dir.dot(d));
    let (r, u) = (cam.right.normalize_or_zero(), cam.up.normalize_or_zero());
    // The two-sided normal quantile for the confidence (0.9 gives about 1.645).
    let z = sampler::normal_quantile(0.5 + blur.confidence.clamp(0.0, 0.9999) / 2.0);
    let (mut sum, mut sum_sq, mut n) = (DVec3::ZERO, 0.0, 0u32);
    while n < blur.max_samples {
        let (a, b) = sampler::disc_sample(pixel.0, pixel.1, n);
        let origin = ray.origin + 0.5 * blur.aperture * (a * r + b * u);
        let sample = Ray::new(origin, (focus - origin).normalize());
        counts.primary += 1;
        counts.pixel_rays = 0;
        let c = tracer.trace(&sample, RayState::primary(), counts);
        let g = crate::colour::grey(c);
        (sum, sum_sq, n) = (sum + c, sum_sq + g * g, n + 1);
        if n >= blur.min_samples.max(2) {
            let mean = crate::colour::grey(sum) / f64::from(n);
            let var = (sum_sq / f64::from(n) - mean * mean).max(0.0);
            if z * z * var / f64::from(n) <= blur.variance {
                break;
            }
        }
    }
    sum / f64::from(n.max(1))
}

fn to_f32(c: DVec3) -> [f32; 3] {
    [c.x as f32, c.y as f32, c.z as f32]
}
