//! A bounding volume hierarchy over world-space boxes.
//!
//! Built with binned SAH (16 bins; one axis for large nodes, all three below); the two
//! halves of large splits are built in parallel with rayon and assembled in a fixed
//! order, so the node layout, and with it every traversal, is the same whatever the
//! thread count. Leaves refer to a contiguous range of the primitive order the build
//! produced; the caller reorders its primitives to match ([`Bvh::order`]).
//!
//! The build is in `build`. Nodes are 32 bytes with single-precision boxes, padded outwards so that rounding
//! can only make a box larger.

mod build;

pub use build::{BLOCK, Block};

use glam::{Vec3, Vec3A};

use super::{Aabb, Ray};

/// A node: an interior node's children are `first` and `first + 1`; a leaf holds
/// primitives `first .. first + count`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(32))]
pub struct Node {
    min: [f32; 3],
    first: u32,
    max: [f32; 3],
    count: u32,
}

impl Node {
    pub fn is_leaf(&self) -> bool {
        self.count > 0
    }

    pub fn range(&self) -> std::ops::Range<usize> {
        self.first as usize..(self.first + self.count) as usize
    }
}

#[derive(Clone, Debug, Default)]
pub struct Bvh {
    pub nodes: Vec<Node>,
    /// `order[i]` is the index (in the input) of the primitive at leaf position `i`.
    pub order: Vec<u32>,
}

/// A single-precision box, padded outwards so that rounding can only make it larger.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Box32 {
    pub min: Vec3,
    pub max: Vec3,
}

impl Box32 {
    pub(super) const EMPTY: Box32 = Box32 { min: Vec3::INFINITY, max: Vec3::NEG_INFINITY };

    pub fn from_aabb(b: &Aabb) -> Box32 {
        let (min, max) = (b.min.as_vec3(), b.max.as_vec3());
        let pad = (min.abs().max(max.abs()) + Vec3::ONE) * 1e-6;
        Box32 { min: min - pad, max: max + pad }
    }

    pub(super) fn union(&self, o: &Box32) -> Box32 {
        Box32 { min: self.min.min(o.min), max: self.max.max(o.max) }
    }
}

impl Bvh {
    /// Reorders `items` (given in input order) into leaf order, in place; consumes
    /// `order`, which is no longer needed afterwards.
    pub fn permute_into_leaf_order<T>(&mut self, items: &mut [T]) {
        let order = std::mem::take(&mut self.order);
        let mut done = vec![false; order.len()];
        for start in 0..items.len() {
            if done[start] {
                continue;
            }
            // Follow the cycle through `start`: position j takes the item at order[j].
            let mut j = start;
            loop {
                done[j] = true;
                let k = order[j] as usize;
                if k == start {
                    break;
                }
                items.swap(j, k);
                j = k;
            }
        }
    }
    /// Visits leaves whose boxes the ray enters within `(t_min, *t_max)`, nearest box
    /// first. `leaf` gets each leaf's primitive range and may shrink `t_max`; returning
    /// `true` stops the traversal (an any-hit query found what it needed).
    #[inline]
    pub fn traverse(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: &mut f64,
        mut leaf: impl FnMut(std::ops::Range<usize>, &mut f64) -> bool,
    ) {
        if self.nodes.is_empty() {
            return;
        }
        let r = RayBoxes::new(ray);
        // Deep enough for any balanced tree; a degenerate one spills to the heap. Each
        // entry keeps the distance at which the ray enters the node's box, so that a
        // node the shrinking range no longer reaches is dropped without testing its box
        // again: it is reached exactly when that distance is within the range.
        let mut stack = [(0u32, 0f32); 32];
        let mut spill: Vec<(u32, f32)> = Vec::new();
        let mut top = 0usize;
        let root = &self.nodes[0];
        if r.enter(root, t_min as f32, *t_max as f32).is_none() {
            return;
        }
        let mut node = root;
        loop {
            if node.is_leaf() {
                if leaf(node.range(), t_max) {
                    return;
                }
            } else {
                let (a, b) = (&self.nodes[node.first as usize], &self.nodes[node.first as usize + 1]);
                let tmax = *t_max as f32;
                match (r.enter(a, t_min as f32, tmax), r.enter(b, t_min as f32, tmax)) {
                    (Some(ta), Some(tb)) => {
                        let (near, far) = if ta <= tb {
                            (node.first, (node.first + 1, tb))
                        } else {
                            (node.first + 1, (node.first, ta))
                        };
                        if top < stack.len() {
                            stack[top] = far;
                            top += 1;
                        } else {
                            spill.push(far);
                        }
                        node = &self.nodes[near as usize];
                        continue;
                    }
                    (Some(_), None) => {
                        node = a;
                        continue;
                    }
                    (None, Some(_)) => {
                        node = b;
                        continue;
                    }
                    (None, None) => {}
                }
            }
            // Pop, skipping nodes the shrunken range no longer reaches.
            loop {
                let (next, entry) = match spill.pop() {
                    Some(n) => n,
                    None if top == 0 => return,
                    None => {
                        top -= 1;
                        stack[top]
                    }
                };
                if entry <= *t_max as f32 {
                    node = &self.nodes[next as usize];
                    break;
                }
            }
        }
    }
}

/// A ray prepared for slab tests in single precision.
struct RayBoxes {
    origin: Vec3A,
    inv_dir: Vec3A,
}

impl RayBoxes {
    fn new(ray: &Ray) -> RayBoxes {
        // Infinite reciprocals become merely huge, so that a zero direction component
        // with the origin on a slab plane gives 0 rather than NaN.
        let inv = Vec3A::ONE / ray.dir.as_vec3a();
        RayBoxes { origin: ray.origin.as_vec3a(), inv_dir: inv.clamp(Vec3A::splat(-1e30), Vec3A::splat(1e30)) }
    }

    /// The entry distance if the ray meets the box within the range.
    #[inline]
    fn enter(&self, n: &Node, t_min: f32, t_max: f32) -> Option<f32> {
        let t0 = (Vec3A::from(n.min) - self.origin) * self.inv_dir;
        let t1 = (Vec3A::from(n.max) - self.origin) * self.inv_dir;
        let (lo, hi) = (t0.min(t1), t0.max(t1));
        // Plain comparisons: no operand can be NaN (see `new`), so the NaN-aware
        // `f32::max` and its extra instructions are not needed on this hot path.
        let near = max(max(lo.x, lo.y), max(lo.z, t_min));
        let far = min(min(hi.x, hi.y), min(hi.z, t_max));
        (near <= far).then_some(near)
    }
}

#[inline(always)]
fn max(a: f32, b: f32) -> f32 {
    if a > b { a } else { b }
}

#[inline(always)]
fn min(a: f32, b: f32) -> f32 {
    if a < b { a } else { b }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    fn lcg(s: &mut u64) -> f64 {
        *s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (*s >> 11) as f64 / (1u64 << 53) as f64
    }

    fn boxes(n: usize) -> Vec<Aabb> {
        let mut s = 7;
        (0..n)
            .map(|_| {
                let c = DVec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s)) * 100.0;
                Aabb::new(c - DVec3::splat(0.5), c + DVec3::splat(0.5))
            })
            .collect()
    }

    #[test]
    fn permutation_puts_items_in_leaf_order() {
        let b = boxes(5000);
        let mut bvh = Bvh::build(b.iter().map(Box32::from_aabb).collect());
        let expected: Vec<u32> = bvh.order.clone();
        let mut items: Vec<u32> = (0..5000).collect();
        bvh.permute_into_leaf_order(&mut items);
        assert_eq!(items, expected);
    }

    /// Every primitive appears in exactly one leaf, and every box contains its leaves.
    #[test]
    fn tree_covers_every_primitive_once() {
        for n in [1, 2, 5, 100, 40_000] {
            let b = boxes(n);
            let bvh = Bvh::build(b.iter().map(Box32::from_aabb).collect());
            assert_well_formed(&bvh, n);
        }
    }

    /// Every primitive appears in exactly one leaf, and every box contains its
    /// children's.
    fn assert_well_formed(bvh: &Bvh, n: usize) {
        let mut seen = vec![0; n];
        for i in &bvh.order {
            seen[*i as usize] += 1;
        }
        assert!(seen.iter().all(|&c| c == 1));
        let leaf_total: usize = bvh.nodes.iter().filter(|n| n.is_leaf()).map(|n| n.count as usize).sum();
        assert_eq!(leaf_total, n);
        for node in bvh.nodes.iter().filter(|n| !n.is_leaf()) {
            for child in [&bvh.nodes[node.first as usize], &bvh.nodes[node.first as usize + 1]] {
                for k in 0..3 {
                    assert!(child.min[k] >= node.min[k] && child.max[k] <= node.max[k]);
                }
            }
        }
    }

    /// Boxes on a line along x, in order, so that runs of them do not overlap.
    fn row(n: usize) -> Vec<Box32> {
        (0..n)
            .map(|i| {
                let c = DVec3::new(i as f64, 0.0, 0.0);
                Box32::from_aabb(&Aabb::new(c - DVec3::splat(0.4), c + DVec3::splat(0.4)))
            })
            .collect()
    }

    /// Blocks over runs that lie apart are kept whole: the root's children are the two
    /// blocks' roots, each with its block's box.
    #[test]
    fn blocks_that_lie_apart_are_joined_under_a_root() {
        let b = row(3000);
        let blocks = vec![Block::build(&b[..1000], 0), Block::build(&b[1000..2000], 1000)];
        let boxes: Vec<Box32> = blocks.iter().map(|k| k.bounds).collect();
        let bvh = Bvh::assemble(b.clone(), blocks);
        assert_well_formed(&bvh, 3000);
        let root = bvh.nodes[0];
        let (left, right) = (bvh.nodes[root.first as usize], bvh.nodes[root.first as usize + 1]);
        // Block 0 on one side; block 1 and the rest, built here, on the other.
        assert_eq!((left.min, left.max), (boxes[0].min.to_array(), boxes[0].max.to_array()));
        assert!(right.min[0] > 999.0 && right.min[0] < 1000.0 && right.max[0] > 2999.0 && right.max[0] < 3000.0);
        assert_eq!(&bvh.order[..1000], &Block::build(&b[..1000], 0).order[..]);
    }

    /// Blocks whose boxes overlap (objects in no spatial order) are not joined: the
    /// tree is the one built over everything at once.
    #[test]
    fn overlapping_blocks_give_the_tree_built_at_once() {
        let b: Vec<Box32> = boxes(5000).iter().map(Box32::from_aabb).collect();
        let blocks = vec![Block::build(&b[..2000], 0), Block::build(&b[2000..4000], 2000)];
        let joined = Bvh::assemble(b.clone(), blocks);
        let whole = Bvh::build(b);
        assert_eq!(joined.nodes, whole.nodes);
        assert_eq!(joined.order, whole.order);
    }

    /// A joined tree finds the same nearest boxes as a linear scan, also when the
    /// blocks cover every primitive and nothing is left to build.
    #[test]
    fn joined_blocks_traverse_like_brute_force() {
        let b = row(4096);
        let blocks = (0..4).map(|k| Block::build(&b[k * 1024..(k + 1) * 1024], k * 1024)).collect();
        let bvh = Bvh::assemble(b.clone(), blocks);
        assert_well_formed(&bvh, 4096);
        let mut s = 5;
        for _ in 0..300 {
            let x = lcg(&mut s) * 4100.0 - 2.0;
            let ray = Ray::new(DVec3::new(x, lcg(&mut s) - 0.5, -5.0), DVec3::new(0.0, 0.0, 1.0));
            let expected = b.iter().position(|bx| {
                let o = ray.origin.as_vec3();
                o.x >= bx.min.x && o.x <= bx.max.x && o.y >= bx.min.y && o.y <= bx.max.y
            });
            let mut found = None;
            let mut t_max = f64::INFINITY;
            bvh.traverse(&ray, 0.0, &mut t_max, |range, _| {
                for i in range {
                    let bx = &b[bvh.order[i] as usize];
                    let o = ray.origin.as_vec3();
                    if o.x >= bx.min.x && o.x <= bx.max.x && o.y >= bx.min.y && o.y <= bx.max.y {
                        found = Some(bvh.order[i] as usize);
                    }
                }
                false
            });
            assert_eq!(found, expected, "ray at x = {x}");
        }
    }

    /// A tree deeper than the traversal's fixed stack loses nothing: a hand-made comb
    /// of 100 levels where the ray always descends into the inner node first and pushes
    /// the leaf, so every leaf waits on the stack.
    #[test]
    fn deep_trees_spill_the_stack_without_losing_leaves() {
        let levels = 100u32;
        let boxed = |z: f32, first: u32, count: u32| Node { min: [-1.0, -1.0, z], first, max: [1.0, 1.0, 10.0], count };
        let mut nodes = vec![boxed(0.0, 1, 0)];
        for level in 0..levels {
            let inner_first = nodes.len() as u32 + 2;
            // The leaf starts farther along the ray than the inner node beside it.
            nodes.push(boxed(5.0, level, 1));
            if level + 1 < levels {
                nodes.push(boxed(1.0 + level as f32 * 0.001, inner_first, 0));
            } else {
                nodes.push(boxed(5.0, level, 1));
            }
        }
        let bvh = Bvh { nodes, order: (0..levels).collect() };
        let ray = Ray::new(DVec3::new(0.0, 0.0, -1.0), DVec3::Z);
        let mut t_max = f64::INFINITY;
        let mut leaves = 0;
        bvh.traverse(&ray, 0.0, &mut t_max, |_, _| {
            leaves += 1;
            false
        });
        assert_eq!(leaves, levels as usize + 1);
    }

    /// Traversal finds the same nearest box as a linear scan.
    #[test]
    fn traversal_matches_brute_force() {
        let b = boxes(20_000);
        let bvh = Bvh::build(b.iter().map(Box32::from_aabb).collect());
        let mut s = 99;
        for _ in 0..200 {
            let o = DVec3::new(lcg(&mut s), lcg(&mut s), -0.1) * DVec3::new(100.0, 100.0, 1.0);
            let d = DVec3::new(lcg(&mut s) - 0.5, lcg(&mut s) - 0.5, 1.0).normalize();
            let ray = Ray::new(o, d);
            let hit = |bx: &Aabb| -> Option<f64> {
                let t0 = (bx.min - o) / d;
                let t1 = (bx.max - o) / d;
                let near = t0.min(t1).max_element().max(0.0);
                let far = t0.max(t1).min_element();
                (near <= far).then_some(near)
            };
            let brute = b.iter().filter_map(hit).fold(f64::INFINITY, f64::min);
            let mut t_max = f64::INFINITY;
            let mut found = f64::INFINITY;
            bvh.traverse(&ray, 0.0, &mut t_max, |range, t_max| {
                for i in range {
                    if let Some(t) = hit(&b[bvh.order[i] as usize]).filter(|&t| t < *t_max) {
                        *t_max = t;
                        found = t;
                    }
                }
                false
            });
            assert_eq!(found.is_finite(), brute.is_finite());
            if brute.is_finite() {
                assert!((found - brute).abs() < 1e-9, "{found} vs {brute}");
            }
        }
    }
}
