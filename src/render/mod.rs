//! Stage 4: rendering. Pixels are traced in square tiles on a rayon pool; each pixel
//! depends only on its own coordinates, so the image is the same, bit for bit, for any
//! number of threads, and a region of the image is the same as that part of the whole.

pub mod atmosphere;
pub mod camera;
pub mod dispersion;
pub mod lights;
/// Pigment evaluation lives with the flattened scene it reads, so that the interpreter
/// can evaluate a pigment function too.
pub use crate::scene::pigment;
pub mod sampler;
pub mod shading;
pub mod surface;
pub mod trace;

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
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

    /// Adds `o`'s counts to these.
    pub fn add(&mut self, o: &RayCounts) {
        self.primary += o.primary;
        self.shadow += o.shadow;
        self.reflected += o.reflected;
        self.refracted += o.refracted;
        self.truncated_samples += o.truncated_samples;
    }
}

#[derive(Clone, Debug, Default)]
pub struct RenderOptions {
    /// The size of the whole image.
    pub width: u32,
    pub height: u32,
    /// Worker threads; `None` uses every core.
    pub threads: Option<usize>,
    /// `None`: one ray through each pixel centre.
    pub antialias: Option<Antialias>,
    /// Render only this part of the image; `None`: all of it.
    pub region: Option<Region>,
    /// Set from another thread to stop the render early.
    pub cancel: Option<Arc<AtomicBool>>,
}

/// A rectangle of the image in pixels, from (x0, y0) to (x1, y1), the ends excluded.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Region {
    pub x0: u32,
    pub y0: u32,
    pub x1: u32,
    pub y1: u32,
}

impl Region {
    pub fn whole(width: u32, height: u32) -> Region {
        Region { x0: 0, y0: 0, x1: width, y1: height }
    }

    pub fn width(&self) -> u32 {
        self.x1 - self.x0
    }

    pub fn height(&self) -> u32 {
        self.y1 - self.y0
    }

    pub fn pixels(&self) -> u64 {
        u64::from(self.width()) * u64::from(self.height())
    }

    /// This region grown by `n` pixels on every side, within a `width` x `height` image.
    fn grown(&self, n: u32, width: u32, height: u32) -> Region {
        Region {
            x0: self.x0.saturating_sub(n),
            y0: self.y0.saturating_sub(n),
            x1: (self.x1 + n).min(width),
            y1: (self.y1 + n).min(height),
        }
    }

    fn contains(&self, x: u32, y: u32) -> bool {
        (self.x0..self.x1).contains(&x) && (self.y0..self.y1).contains(&y)
    }

    /// The index of pixel (x, y) in this region's row-major pixels.
    fn index(&self, x: u32, y: u32) -> usize {
        (y - self.y0) as usize * self.width() as usize + (x - self.x0) as usize
    }
}

#[derive(Clone, Debug, Default)]
pub struct RenderStats {
    /// Building the acceleration structure.
    pub build: Duration,
    pub render: Duration,
    pub rays: RayCounts,
    pub threads: usize,
}

/// Why a render did not finish.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("could not start {0} render threads: {1}")]
    Threads(usize, String),
    #[error("the region {0:?} is not inside the {1}x{2} image")]
    Region(Region, u32, u32),
    #[error("the render was cancelled")]
    Cancelled,
}

/// A pool of render threads, kept for many renders (an animation's frames).
pub struct Renderer {
    pool: rayon::ThreadPool,
}

impl Renderer {
    /// `threads`: `None` for one per core.
    pub fn new(threads: Option<usize>) -> Result<Renderer, RenderError> {
        // Reflection and refraction recurse up to max_trace_level (256) deep; give the
        // workers room for that whatever the platform's default stack.
        let mut builder = rayon::ThreadPoolBuilder::new().stack_size(RENDER_STACK);
        if let Some(n) = threads {
            builder = builder.num_threads(n);
        }
        let pool = builder.build().map_err(|e| RenderError::Threads(threads.unwrap_or(0), e.to_string()))?;
        Ok(Renderer { pool })
    }

    /// Renders the scene, or the region of it that `opts` names; the image is that
    /// region's size. `progress` is called with the number of pixels finished as each
    /// tile completes.
    pub fn render(
        &self,
        scene: Scene,
        opts: &RenderOptions,
        progress: &(dyn Fn(u64) + Sync),
    ) -> Result<(Image, RenderStats), RenderError> {
        let region = opts.region.unwrap_or(Region::whole(opts.width, opts.height));
        if region.x0 >= region.x1 || region.y0 >= region.y1 || region.x1 > opts.width || region.y1 > opts.height {
            return Err(RenderError::Region(region, opts.width, opts.height));
        }
        self.pool.install(|| {
            let start = Instant::now();
            let tracer = Tracer::new(scene);
            let build = start.elapsed();
            let start = Instant::now();
            let view = View { tracer: &tracer, width: opts.width, height: opts.height, cancel: opts.cancel.as_deref() };
            let (image, rays) = render_region(&view, region, opts.antialias, progress);
            if view.cancelled() {
                return Err(RenderError::Cancelled);
            }
            let stats = RenderStats { build, render: start.elapsed(), rays, threads: rayon::current_num_threads() };
            Ok((image, stats))
        })
    }
}

/// Renders the scene on a pool of its own. `progress` is called with the number of
/// pixels finished as each tile completes.
pub fn render(
    scene: Scene,
    opts: &RenderOptions,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<(Image, RenderStats), RenderError> {
    Renderer::new(opts.threads)?.render(scene, opts, progress)
}

/// Renders the whole image on the current rayon pool with an already built tracer.
pub fn render_with(
    tracer: &Tracer,
    width: u32,
    height: u32,
    antialias: Option<Antialias>,
    progress: &(dyn Fn(u64) + Sync),
) -> (Image, RayCounts) {
    let view = View { tracer, width, height, cancel: None };
    render_region(&view, Region::whole(width, height), antialias, progress)
}

fn render_region(
    view: &View<'_>,
    region: Region,
    antialias: Option<Antialias>,
    progress: &(dyn Fn(u64) + Sync),
) -> (Image, RayCounts) {
    let mut counts = RayCounts::default();
    let pixels = match antialias {
        None => pass(view, region, &mut counts, progress, |x, y, c| to_f32(trace_at(view, x, y, (0.5, 0.5), c))),
        Some(Antialias { grid, threshold: None }) => pass(view, region, &mut counts, progress, |x, y, c| {
            let n = grid * grid;
            let sum: DVec3 = (0..n).map(|i| trace_at(view, x, y, sampler::sample_offset(x, y, i, grid), c)).sum();
            to_f32(sum / f64::from(n))
        }),
        Some(Antialias { grid, threshold: Some(t) }) => adaptive(view, region, grid, t, &mut counts, progress),
    };
    (Image { width: region.width(), height: region.height(), pixels }, counts)
}

/// POV-Ray's adaptive anti-aliasing (method 1): trace every pixel centre, then
/// supersample each pixel that differs from a neighbour (left, right, above or below)
/// by at least `threshold`, averaging the centre with the n x n samples. The centres
/// are traced one pixel beyond the region, so that its border pixels are decided as
/// they are in the whole image.
fn adaptive(
    view: &View<'_>,
    region: Region,
    grid: u32,
    threshold: f64,
    counts: &mut RayCounts,
    progress: &(dyn Fn(u64) + Sync),
) -> Vec<[f32; 3]> {
    let (width, height) = (view.width, view.height);
    let around = region.grown(1, width, height);
    let centres = pass(view, around, counts, progress, |x, y, c| to_f32(trace_at(view, x, y, (0.5, 0.5), c)));
    let at = |x: u32, y: u32| DVec3::from_array(centres[around.index(x, y)].map(f64::from));
    let marked = |x: u32, y: u32| {
        let here = at(x, y);
        let neighbours = [(x.wrapping_sub(1), y), (x, y.wrapping_sub(1)), (x + 1, y), (x, y + 1)];
        neighbours.into_iter().any(|(nx, ny)| around.contains(nx, ny) && sampler::differs(here, at(nx, ny), threshold))
    };
    let n = grid * grid;
    pass(view, region, counts, &|_| {}, |x, y, c| {
        if !marked(x, y) {
            return centres[around.index(x, y)];
        }
        let sum: DVec3 = (0..n).map(|s| trace_at(view, x, y, sampler::sample_offset(x, y, s, grid), c)).sum();
        to_f32((at(x, y) + sum) / f64::from(n + 1))
    })
}

/// Runs `pixel` over the region in parallel tiles and returns the results in row
/// order. Once the render is cancelled, the tiles not yet started are left black.
fn pass(
    view: &View<'_>,
    region: Region,
    counts: &mut RayCounts,
    progress: &(dyn Fn(u64) + Sync),
    pixel: impl Fn(u32, u32, &mut RayCounts) -> [f32; 3] + Sync,
) -> Vec<[f32; 3]> {
    let (width, height) = (region.width(), region.height());
    let tiles: Vec<(u32, u32)> = (0..height.div_ceil(TILE))
        .flat_map(|ty| (0..width.div_ceil(TILE)).map(move |tx| (tx * TILE, ty * TILE)))
        .collect();
    let rendered: Vec<(Vec<[f32; 3]>, RayCounts)> = tiles
        .par_iter()
        .map(|&(x0, y0)| {
            let (w, h) = (TILE.min(width - x0), TILE.min(height - y0));
            let mut c = RayCounts::default();
            if view.cancelled() {
                return (vec![[0.0; 3]; (w * h) as usize], c);
            }
            let mut out = Vec::with_capacity((w * h) as usize);
            for y in y0..y0 + h {
                for x in x0..x0 + w {
                    out.push(pixel(region.x0 + x, region.y0 + y, &mut c));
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

/// The tracer and the whole image it renders into.
struct View<'a> {
    tracer: &'a Tracer,
    width: u32,
    height: u32,
    cancel: Option<&'a AtomicBool>,
}

impl View<'_> {
    fn cancelled(&self) -> bool {
        self.cancel.is_some_and(|c| c.load(Ordering::Relaxed))
    }
}

/// The colour of the primary ray through (x + dx, y + dy): (0.5, 0.5) is the centre of
/// pixel (x, y).
fn trace_at(view: &View<'_>, x: u32, y: u32, (dx, dy): (f64, f64), counts: &mut RayCounts) -> DVec3 {
    let (tracer, w, h) = (view.tracer, view.width, view.height);
    // A pixel the projection sends no ray through is black, as in POV-Ray.
    let (u, v) = camera::image_plane(f64::from(x) + dx, f64::from(y) + dy, w, h);
    let Some(ray) = camera::project(&tracer.camera, u, v) else {
        return DVec3::ZERO;
    };
    let ray = tracer.tilt_camera_ray(ray, (u, v));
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
