//! A bounding volume hierarchy over world-space boxes.
//!
//! Built with binned SAH (16 bins; one axis for large nodes, all three below); the two
//! halves of large splits are built in parallel with rayon and assembled in a fixed
//! order, so the node layout, and with it every traversal, is the same whatever the
//! thread count. Leaves refer to a contiguous range of the primitive order the build
//! produced; the caller reorders its primitives to match ([`Bvh::order`]).
//!
//! Nodes are 32 bytes with single-precision boxes, padded outwards so that rounding
//! can only make a box larger.

use glam::{Vec3, Vec3A, Vec4};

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

#[derive(Debug, Default)]
pub struct Bvh {
    pub nodes: Vec<Node>,
    /// `order[i]` is the index (in the input) of the primitive at leaf position `i`.
    pub order: Vec<u32>,
}

/// A leaf is split while it holds more than this many primitives...
const MAX_LEAF: usize = 8;
/// ...and this many or fewer are always a leaf, without weighing a split.
const ALWAYS_LEAF: usize = 2;
const BINS: usize = 16;
/// Subtrees larger than this are built on two threads.
const PARALLEL_THRESHOLD: usize = 16 * 1024;
/// Nodes with at most this many primitives are split at the median instead of binned.
const MEDIAN_SPLIT_UP_TO: usize = 16;
/// Nodes with more primitives than this are binned along one axis only.
const SINGLE_AXIS_ABOVE: usize = 4096;
/// Relative cost of a box test against a primitive test.
const TRAVERSAL_COST: f32 = 0.5;

/// A single-precision box, padded outwards so that rounding can only make it larger.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Box32 {
    pub min: Vec3,
    pub max: Vec3,
}

impl Box32 {
    const EMPTY: Box32 = Box32 { min: Vec3::INFINITY, max: Vec3::NEG_INFINITY };

    pub fn from_aabb(b: &Aabb) -> Box32 {
        let (min, max) = (b.min.as_vec3(), b.max.as_vec3());
        let pad = (min.abs().max(max.abs()) + Vec3::ONE) * 1e-6;
        Box32 { min: min - pad, max: max + pad }
    }

    fn area(&self) -> f32 {
        let d = (self.max - self.min).max(Vec3::ZERO);
        2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)
    }
}

/// A primitive's box during the build, packed into two 16-byte lanes so that loads
/// and swaps are aligned: `lo` is (min, index bits), `hi` is (max, 0).
#[derive(Clone, Copy)]
#[repr(C, align(16))]
struct Prim {
    lo: Vec4,
    hi: Vec4,
}

impl Prim {
    fn new(b: &Box32, index: u32) -> Prim {
        Prim { lo: b.min.extend(f32::from_bits(index)), hi: b.max.extend(0.0) }
    }

    fn min(&self) -> Vec3A {
        Vec3A::from_vec4(self.lo)
    }

    fn max(&self) -> Vec3A {
        Vec3A::from_vec4(self.hi)
    }

    fn index(&self) -> u32 {
        self.lo.w.to_bits()
    }

    /// Twice the centre: the binning only compares centres, so the halving is skipped.
    fn centre2(&self) -> Vec3A {
        self.min() + self.max()
    }
}

/// Bounds of a node's boxes and of their (doubled) centres, handed from a split to its
/// children so that each node needs one pass fewer.
#[derive(Clone, Copy)]
struct NodeBounds {
    boxes: Box32,
    centres: (Vec3A, Vec3A),
}

impl NodeBounds {
    fn of(prims: &[Prim]) -> NodeBounds {
        let mut b = NodeBounds { boxes: Box32::EMPTY, centres: (Vec3A::INFINITY, Vec3A::NEG_INFINITY) };
        for p in prims {
            b.include(p);
        }
        b
    }

    fn include(&mut self, p: &Prim) {
        self.boxes = Box32 { min: self.boxes.min.min(p.min().into()), max: self.boxes.max.max(p.max().into()) };
        let c = p.centre2();
        self.centres = (self.centres.0.min(c), self.centres.1.max(c));
    }
}

impl Bvh {
    /// Builds the tree over `bounds` (consumed, to keep the peak memory of a
    /// million-object build down).
    pub fn build(bounds: Vec<Box32>) -> Bvh {
        if bounds.is_empty() {
            return Bvh::default();
        }
        let mut prims: Vec<Prim> = bounds.iter().enumerate().map(|(i, b)| Prim::new(b, i as u32)).collect();
        drop(bounds);
        let root = NodeBounds::of(&prims);
        let tree = build_subtree(&mut prims, 0, root);
        let order = prims.iter().map(Prim::index).collect();
        drop(prims);
        let mut nodes = Vec::with_capacity(tree.node_count());
        nodes.push(Node::default());
        tree.emit(0, &mut nodes);
        Bvh { nodes, order }
    }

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
        // Deep enough for any balanced tree; a degenerate one spills to the heap.
        let mut stack = [0u32; 64];
        let mut spill: Vec<u32> = Vec::new();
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
                        let (near, far) =
                            if ta <= tb { (node.first, node.first + 1) } else { (node.first + 1, node.first) };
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
                let next = match spill.pop() {
                    Some(n) => n,
                    None if top == 0 => return,
                    None => {
                        top -= 1;
                        stack[top]
                    }
                };
                let n = &self.nodes[next as usize];
                if r.enter(n, t_min as f32, *t_max as f32).is_some() {
                    node = n;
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

/// A subtree during the build: the top levels are splits built in parallel, each
/// ending in a sequentially built block of nodes that index each other from 0.
enum Subtree {
    Split { bounds: Box32, left: Box<Subtree>, right: Box<Subtree> },
    Block(Vec<Node>),
}

impl Subtree {
    fn node_count(&self) -> usize {
        match self {
            Subtree::Split { left, right, .. } => 1 + left.node_count() + right.node_count(),
            Subtree::Block(nodes) => nodes.len(),
        }
    }

    /// Writes the subtree with its root at `at`, appending the rest to `out`. Each block
    /// is freed once copied, so the finished array never coexists with all of them.
    fn emit(self, at: usize, out: &mut Vec<Node>) {
        match self {
            Subtree::Split { bounds, left, right } => {
                let first = out.len();
                out.push(Node::default());
                out.push(Node::default());
                out[at] = interior(bounds, first);
                left.emit(first, out);
                right.emit(first + 1, out);
            }
            Subtree::Block(nodes) => {
                // Node 0 goes to `at`, node j > 0 to `base + j - 1`.
                let base = out.len() as u32;
                let relocate = |n: &Node| {
                    let map = |j: u32| if j == 0 { at as u32 } else { base + j - 1 };
                    if n.is_leaf() { *n } else { Node { first: map(n.first), ..*n } }
                };
                let root = relocate(&nodes[0]);
                out[at] = root;
                out.extend(nodes[1..].iter().map(relocate));
            }
        }
    }
}

/// Builds the subtree over `prims` (which sit at `offset` in the final order).
fn build_subtree(prims: &mut [Prim], offset: usize, bounds: NodeBounds) -> Subtree {
    let split = if prims.len() > PARALLEL_THRESHOLD { split(prims, &bounds) } else { None };
    let Some((mid, lb, rb)) = split else {
        let mut nodes = vec![Node::default()];
        build_sequential(prims, offset, bounds, &mut nodes, 0);
        return Subtree::Block(nodes);
    };
    let (left, right) = prims.split_at_mut(mid);
    let (l, r) = rayon::join(|| build_subtree(left, offset, lb), || build_subtree(right, offset + mid, rb));
    Subtree::Split { bounds: bounds.boxes, left: Box::new(l), right: Box::new(r) }
}

fn interior(b: Box32, first: usize) -> Node {
    Node { min: b.min.into(), first: first as u32, max: b.max.into(), count: 0 }
}

fn build_sequential(prims: &mut [Prim], offset: usize, bounds: NodeBounds, nodes: &mut Vec<Node>, at: usize) {
    let Some((mid, lb, rb)) = split(prims, &bounds) else {
        let b = bounds.boxes;
        nodes[at] = Node { min: b.min.into(), first: offset as u32, max: b.max.into(), count: prims.len() as u32 };
        return;
    };
    let first = nodes.len();
    nodes.push(Node::default());
    nodes.push(Node::default());
    nodes[at] = interior(bounds.boxes, first);
    let (left, right) = prims.split_at_mut(mid);
    build_sequential(left, offset, lb, nodes, first);
    build_sequential(right, offset + mid, rb, nodes, first + 1);
}

#[derive(Clone, Copy)]
struct Bin {
    count: u32,
    min: Vec3A,
    max: Vec3A,
}

impl Bin {
    const EMPTY: Bin = Bin { count: 0, min: Vec3A::INFINITY, max: Vec3A::NEG_INFINITY };

    fn add(&mut self, o: &Bin) {
        self.count += o.count;
        self.min = self.min.min(o.min);
        self.max = self.max.max(o.max);
    }

    fn area(&self) -> f32 {
        let d = (self.max - self.min).max(Vec3A::ZERO);
        2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)
    }
}

/// Small nodes are split at the median centre along their longest axis, which costs
/// far less than binning and is nearly as good at this size; a node small enough to be
/// a leaf becomes one unless the split is cheaper by the SAH.
fn median_split(prims: &mut [Prim], bounds: &NodeBounds) -> Option<(usize, NodeBounds, NodeBounds)> {
    let n = prims.len();
    let axis = (bounds.centres.1 - bounds.centres.0).max_position();
    let mid = n / 2;
    prims.select_nth_unstable_by(mid, |a, b| a.centre2()[axis].total_cmp(&b.centre2()[axis]));
    let (left, right) = (NodeBounds::of(&prims[..mid]), NodeBounds::of(&prims[mid..]));
    if n <= MAX_LEAF {
        let cost = left.boxes.area() * mid as f32 + right.boxes.area() * (n - mid) as f32;
        let split_cost = TRAVERSAL_COST + cost / bounds.boxes.area().max(f32::MIN_POSITIVE);
        if split_cost >= n as f32 {
            return None;
        }
    }
    Some((mid, left, right))
}

/// The cheapest split found so far: cost, axis and last bin on the left.
struct Candidate {
    cost: f32,
    axis: usize,
    bin: usize,
}

/// Partitions `prims` by the cheapest binned SAH split and returns the split point with
/// the bounds of both halves, or `None` when a leaf is cheaper (only allowed for small
/// counts). One pass bins all the axes tried at once; the partition pass measures the
/// halves for the children.
fn split(prims: &mut [Prim], bounds: &NodeBounds) -> Option<(usize, NodeBounds, NodeBounds)> {
    let n = prims.len();
    if n <= ALWAYS_LEAF {
        return None;
    }
    let (cmin, cmax) = bounds.centres;
    let extent = cmax - cmin;
    if extent.max_element() <= 0.0 {
        // Every centre coincides: split in the middle if a leaf would be too big.
        if n <= MAX_LEAF {
            return None;
        }
        let mid = n / 2;
        return Some((mid, NodeBounds::of(&prims[..mid]), NodeBounds::of(&prims[mid..])));
    }
    if n <= MEDIAN_SPLIT_UP_TO {
        return median_split(prims, bounds);
    }
    // Smaller nodes use fewer bins: the fixed cost of a split matters more than its
    // precision there.
    let binning = Binning::new(cmin, extent, if n <= 64 { BINS / 2 } else { BINS });
    // Large nodes are binned along their longest centroid axis only: three times less
    // work where the data is too big for the cache, at a negligible cost in quality.
    let axes: &[usize] = if n > SINGLE_AXIS_ABOVE { &[extent.max_position()] } else { &[0, 1, 2] };
    let bins = binning.fill(prims, axes);
    let best =
        axes.iter().filter(|&&axis| extent[axis] > 0.0).filter_map(|&axis| binning.sweep(&bins[axis], axis)).fold(
            None,
            |best: Option<Candidate>, c| if best.as_ref().is_none_or(|b| c.cost < b.cost) { Some(c) } else { best },
        )?;
    let split_cost = TRAVERSAL_COST + best.cost / bounds.boxes.area().max(f32::MIN_POSITIVE);
    if n <= MAX_LEAF && split_cost >= n as f32 {
        return None;
    }
    Some(binning.partition(prims, &best))
}

/// Maps centres (stored doubled, as `min + max`) to bins along each axis.
struct Binning {
    cmin: Vec3A,
    scale: Vec3A,
    top: Vec3A,
    used: usize,
}

impl Binning {
    fn new(cmin: Vec3A, extent: Vec3A, used: usize) -> Binning {
        let scale = Vec3A::select(extent.cmpgt(Vec3A::ZERO), Vec3A::splat(used as f32) / extent, Vec3A::ZERO);
        Binning { cmin, scale, top: Vec3A::splat((used - 1) as f32), used }
    }

    fn index(&self, c: Vec3A) -> glam::UVec3 {
        ((c - self.cmin) * self.scale).min(self.top).as_uvec3()
    }

    /// One pass over the primitives fills the bins of every axis in `axes`.
    fn fill(&self, prims: &[Prim], axes: &[usize]) -> [[Bin; BINS]; 3] {
        let mut bins = [[Bin::EMPTY; BINS]; 3];
        for p in prims {
            let (lo, hi) = (p.min(), p.max());
            let idx = self.index(lo + hi);
            for &axis in axes {
                let b = &mut bins[axis][idx[axis] as usize & (BINS - 1)];
                b.count += 1;
                b.min = b.min.min(lo);
                b.max = b.max.max(hi);
            }
        }
        bins
    }

    /// The cheapest split between bins of one axis: suffix unions from the right,
    /// then a sweep from the left.
    fn sweep(&self, bins: &[Bin; BINS], axis: usize) -> Option<Candidate> {
        let bins = &bins[..self.used];
        let mut right = [Bin::EMPTY; BINS];
        let mut acc = Bin::EMPTY;
        for i in (1..self.used).rev() {
            acc.add(&bins[i]);
            right[i] = acc;
        }
        let mut best: Option<Candidate> = None;
        let mut left = Bin::EMPTY;
        for i in 0..self.used - 1 {
            left.add(&bins[i]);
            let r = &right[i + 1];
            if left.count == 0 || r.count == 0 {
                continue;
            }
            let cost = left.area() * left.count as f32 + r.area() * r.count as f32;
            if best.as_ref().is_none_or(|b| cost < b.cost) {
                best = Some(Candidate { cost, axis, bin: i });
            }
        }
        best
    }

    /// Moves the primitives left of the split to the front, measuring both halves on
    /// the way.
    fn partition(&self, prims: &mut [Prim], split: &Candidate) -> (usize, NodeBounds, NodeBounds) {
        let empty = || NodeBounds { boxes: Box32::EMPTY, centres: (Vec3A::INFINITY, Vec3A::NEG_INFINITY) };
        let (mut left, mut right) = (empty(), empty());
        let (mut i, mut j) = (0, prims.len());
        while i < j {
            if (self.index(prims[i].centre2())[split.axis] as usize) <= split.bin {
                left.include(&prims[i]);
                i += 1;
            } else {
                j -= 1;
                prims.swap(i, j);
                right.include(&prims[j]);
            }
        }
        (i, left, right)
    }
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
