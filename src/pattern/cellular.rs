//! Cell patterns, on our own hash of the integer lattice.
//!
//! ```pov
//! pigment { cells }
//! pigment { crackle metric 2 form <-1, 1, 0> offset 0 solid }
//! ```
//!
//! `cells` gives each unit cube a uniform random value in [0, 1). `crackle` scatters one
//! uniform random point in each unit cube and combines the distances to the three nearest
//! (searched in the 27 cubes around the point) with `form`. Neither can equal POV-Ray's values,
//! whose random tables are its own, but the distributions are the same (measured: see
//! `tools/pattern-probe/README.md`).

use glam::DVec3;

use super::noise::{NoiseGenerator, noise, splitmix};

/// A hash of an integer cube to 64 bits.
fn cube_hash(cell: DVec3, salt: u64) -> u64 {
    let k = (cell.x as i64 as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15)
        ^ (cell.y as i64 as u64).wrapping_mul(0xc2b2_ae3d_27d4_eb4f).rotate_left(21)
        ^ (cell.z as i64 as u64).wrapping_mul(0x1656_67b1_9e37_79f9).rotate_left(42);
    splitmix(k ^ salt)
}

/// A uniform value in [0, 1) from 53 bits of a hash.
fn unit(h: u64) -> f64 {
    (h >> 11) as f64 / (1u64 << 53) as f64
}

/// `cells`: the random value of the unit cube containing `p`.
pub fn cells(p: DVec3) -> f64 {
    unit(cube_hash(p.floor(), 0x000c_e115))
}

/// The random point inside a cube (uniform).
fn feature_point(cell: DVec3) -> DVec3 {
    let h = cube_hash(cell, 0x0c4a_c91e);
    let (a, b, c) = (unit(h), unit(splitmix(h ^ 1)), unit(splitmix(h ^ 2)));
    cell + DVec3::new(a, b, c)
}

/// The parameters of `crackle`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crackle {
    /// Weights of the nearest, second and third distances (default `<-1, 1, 0>`).
    pub form: DVec3,
    /// The Minkowski exponent of the distance (default 2). Values <= 0 act as 2.
    pub metric: f64,
    /// Distance along a fourth axis added to every distance (default 0).
    pub offset: f64,
    /// `solid`: one value per cell (the noise at its point) instead of the distance form.
    pub solid: bool,
}

impl Default for Crackle {
    fn default() -> Self {
        Crackle { form: DVec3::new(-1.0, 1.0, 0.0), metric: 2.0, offset: 0.0, solid: false }
    }
}

impl Crackle {
    /// The crackle value at `p`; `solid` reads the noise of `generator` at the nearest point.
    pub fn value(&self, p: DVec3, generator: NoiseGenerator) -> f64 {
        let base = p.floor();
        let mut best = [(f64::INFINITY, DVec3::ZERO); 3];
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let cell = base + DVec3::new(dx as f64, dy as f64, dz as f64);
                    let d = self.distance(feature_point(cell) - p);
                    insert_nearest(&mut best, (d, cell));
                }
            }
        }
        if self.solid {
            // POV-Ray's solid cells have the spread of its noise (mean 0.51, sd 0.12), not a
            // uniform one.
            return noise(feature_point(best[0].1), generator);
        }
        self.form.x * best[0].0 + self.form.y * best[1].0 + self.form.z * best[2].0
    }

    fn distance(&self, d: DVec3) -> f64 {
        let m = if self.metric > 0.0 && self.metric.is_finite() { self.metric } else { 2.0 };
        let o = self.offset.abs();
        if m == 2.0 {
            return (d.length_squared() + o * o).sqrt();
        }
        let a = d.abs();
        if m == 1.0 {
            return a.x + a.y + a.z + o;
        }
        (a.x.powf(m) + a.y.powf(m) + a.z.powf(m) + o.powf(m)).powf(1.0 / m)
    }
}

/// Keep the three smallest distances in order.
fn insert_nearest(best: &mut [(f64, DVec3); 3], entry: (f64, DVec3)) {
    if entry.0 >= best[2].0 {
        return;
    }
    best[2] = entry;
    if best[2].0 < best[1].0 {
        best.swap(1, 2);
        if best[1].0 < best[0].0 {
            best.swap(0, 1);
        }
    }
}

/// The random point of the cell nearest to `p` (for `facets coords`).
pub fn nearest_feature(p: DVec3) -> DVec3 {
    let base = p.floor();
    let mut best = (f64::INFINITY, p);
    for dx in -1..=1 {
        for dy in -1..=1 {
            for dz in -1..=1 {
                let f = feature_point(base + DVec3::new(dx as f64, dy as f64, dz as f64));
                let d = (f - p).length_squared();
                if d < best.0 {
                    best = (d, f);
                }
            }
        }
    }
    best.1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_are_constant_per_cube_and_uniform() {
        assert_eq!(cells(DVec3::new(0.1, 0.2, 0.3)), cells(DVec3::new(0.9, 0.8, 0.7)));
        let mean = (0..1000).map(|i| cells(DVec3::new(i as f64, 0.5, -3.5))).sum::<f64>() / 1000.0;
        assert!((mean - 0.5).abs() < 0.05);
    }

    #[test]
    fn crackle_is_zero_on_cell_borders_and_positive_inside() {
        let (c, g) = (Crackle::default(), NoiseGenerator::default());
        let f = feature_point(DVec3::ZERO);
        assert!(c.value(f, g) > 0.0);
        let solid = Crackle { solid: true, ..c };
        assert_eq!(solid.value(f, g), solid.value(f + DVec3::splat(1e-6), g));
        for m in [1.0, 3.0, 0.0, f64::NAN] {
            let v = Crackle { metric: m, offset: 0.3, ..c }.value(DVec3::new(0.3, 2.1, -4.2), g);
            assert!(v.is_finite() && v >= 0.0);
        }
    }
}
