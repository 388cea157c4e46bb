//! Micro-benchmarks of the hot kernels: primitive intersection, BVH build and
//! traversal, and parse plus evaluate. Run with `cargo bench`; compare runs of the same
//! machine, not absolute numbers.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use glam::{DAffine3, DQuat, DVec3};
use rayscene::eval::{Define, Options};
use rayscene::geometry::bvh::{Box32, Bvh};
use rayscene::geometry::cuboid::Cuboid;
use rayscene::geometry::{Aabb, Interval, Ray, Shape};

fn grid_boxes(n: usize) -> Vec<Box32> {
    let mut out = Vec::with_capacity(n * n * n);
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                let c = DVec3::new(i as f64, j as f64, k as f64);
                out.push(Box32::from_aabb(&Aabb::new(c - 0.35, c + 0.35)));
            }
        }
    }
    out
}

fn primitives(c: &mut Criterion) {
    let mut g = c.benchmark_group("intersect");
    let m = DAffine3::from_scale_rotation_translation(
        DVec3::new(1.5, 0.7, 1.1),
        DQuat::from_rotation_y(0.4),
        DVec3::new(0.2, 0.1, 5.0),
    );
    let inv = m.inverse();
    let rays: Vec<Ray> = (0..256)
        .map(|i| {
            let a = i as f64 / 256.0;
            Ray::new(DVec3::new(a - 0.5, 0.5 - a * 0.7, -3.0), DVec3::new(0.05 * a, 0.02, 1.0).normalize())
                .transformed(&inv)
        })
        .collect();
    for shape in [
        Shape::Sphere,
        Shape::Plane,
        Shape::Cuboid(std::sync::Arc::new(Cuboid { lo: DVec3::splat(-1.0), hi: DVec3::ONE })),
        Shape::Cylinder { open: false },
        Shape::Cone { open: false, cut: 0.3 },
    ] {
        g.bench_with_input(BenchmarkId::from_parameter(shape.name()), &shape, |b, shape| {
            b.iter(|| {
                let mut hits = 0;
                for r in &rays {
                    hits += usize::from(shape.intersect(black_box(r), Interval::RAY).is_some());
                }
                hits
            })
        });
    }
    g.finish();
}

fn bvh(c: &mut Criterion) {
    let mut g = c.benchmark_group("bvh");
    g.sample_size(10);
    for n in [32usize, 100] {
        let boxes = grid_boxes(n);
        g.bench_function(BenchmarkId::new("build_grid", n * n * n), |b| {
            b.iter(|| Bvh::build(black_box(boxes.clone())))
        });
    }
    let tree = Bvh::build(grid_boxes(100));
    let rays: Vec<Ray> = (0..4096)
        .map(|i| {
            let (u, v) = ((i % 64) as f64 / 64.0, (i / 64) as f64 / 64.0);
            let origin = DVec3::new(-60.0, 130.0, -150.0);
            Ray::new(origin, (DVec3::new(u * 100.0, v * 100.0, 50.0) - origin).normalize())
        })
        .collect();
    g.bench_function("traverse_grid_1M", |b| {
        b.iter(|| {
            let mut visited = 0usize;
            for r in &rays {
                let mut t_max = f64::INFINITY;
                tree.traverse(r, 0.001, &mut t_max, |leaf, t_max| {
                    visited += leaf.len();
                    *t_max = t_max.min(1000.0);
                    false
                });
            }
            visited
        })
    });
    g.finish();
}

fn parse_and_evaluate(c: &mut Criterion) {
    let mut g = c.benchmark_group("load");
    g.sample_size(10);
    let scene = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("bench/spheres1M.pov");
    for n in [20.0, 50.0] {
        let options = Options { defines: vec![("N".into(), Define::Float(n))], ..Options::default() };
        g.bench_function(BenchmarkId::new("spheres", (n as usize).pow(3)), |b| {
            b.iter(|| rayscene::load::load_scene(&scene, &options).map(|l| l.value.objects.len()).unwrap_or(0))
        });
    }
    g.finish();
}

/// Solid noise: the improved noise under every generator, and the vector noise behind bumps
/// and turbulence.
fn noise(c: &mut Criterion) {
    use rayscene::pattern::noise::{dnoise, improved_noise};
    let points: Vec<DVec3> =
        (0..1024).map(|i| DVec3::new(i as f64 * 0.37, (i % 17) as f64 * 1.3 - 9.0, i as f64 * -0.11)).collect();
    let mut g = c.benchmark_group("noise");
    g.bench_function("improved", |b| b.iter(|| points.iter().map(|&p| improved_noise(black_box(p))).sum::<f64>()));
    g.bench_function("dnoise", |b| b.iter(|| points.iter().map(|&p| dnoise(black_box(p)).x).sum::<f64>()));
    g.finish();
}

criterion_group!(benches, primitives, bvh, parse_and_evaluate, noise);
criterion_main!(benches);
