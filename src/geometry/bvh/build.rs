//! Building the tree: binned SAH, the two halves of large splits in parallel.

use glam::{Vec3A, Vec4};

use super::{Box32, Bvh, Node};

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
/// children so that each node needs one pass fewer. Kept in vector registers' layout,
/// as they grow by one primitive at a time.
#[derive(Clone, Copy)]
struct NodeBounds {
    min: Vec3A,
    max: Vec3A,
    centres: (Vec3A, Vec3A),
}

impl NodeBounds {
    const EMPTY: NodeBounds =
        NodeBounds { min: Vec3A::INFINITY, max: Vec3A::NEG_INFINITY, centres: (Vec3A::INFINITY, Vec3A::NEG_INFINITY) };

    fn of(prims: &[Prim]) -> NodeBounds {
        let mut b = NodeBounds::EMPTY;
        for p in prims {
            b.include(p);
        }
        b
    }

    fn include(&mut self, p: &Prim) {
        let (lo, hi) = (p.min(), p.max());
        self.min = self.min.min(lo);
        self.max = self.max.max(hi);
        let c = lo + hi;
        self.centres = (self.centres.0.min(c), self.centres.1.max(c));
    }

    fn boxes(&self) -> Box32 {
        Box32 { min: self.min.into(), max: self.max.into() }
    }

    fn area(&self) -> f32 {
        let d = (self.max - self.min).max(Vec3A::ZERO);
        2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)
    }
}

impl Bvh {
    /// Builds the tree over `bounds` (consumed, to keep the peak memory of a
    /// million-object build down).
    pub fn build(bounds: Vec<Box32>) -> Bvh {
        let prims = prims_from(&bounds, 0);
        drop(bounds);
        Bvh::over(prims)
    }

    /// Builds the tree over `count` primitives whose boxes `bound` gives, without a
    /// list of the boxes beside the build's own.
    pub fn build_with(count: usize, bound: impl Fn(usize) -> Box32) -> Bvh {
        Bvh::over((0..count).map(|i| Prim::new(&bound(i), i as u32)).collect())
    }

    fn over(mut prims: Vec<Prim>) -> Bvh {
        if prims.is_empty() {
            return Bvh::default();
        }
        let root = NodeBounds::of(&prims);
        let tree = build_subtree(&mut prims, 0, root);
        let order = prims.iter().map(Prim::index).collect();
        drop(prims);
        let mut nodes = Vec::with_capacity(tree.node_count());
        nodes.push(Node::default());
        tree.emit(0, &mut nodes);
        Bvh { nodes, order }
    }
}

/// Primitives this many at a time get a tree of their own, a [`Block`], while the
/// scene is still being read; [`Bvh::assemble`] joins the blocks.
pub const BLOCK: usize = 1 << 16;

/// Blocks may share at most this fraction of their total volume pairwise and still be
/// joined; beyond it, the whole tree is built again over every primitive.
const MAX_BLOCK_OVERLAP: f32 = 0.25;

/// The tree over one contiguous run of primitives, built on its own, with leaves that
/// already refer to the run's place in the final order.
#[derive(Debug)]
pub struct Block {
    pub(super) nodes: Vec<Node>,
    /// The input indices of the run's primitives in leaf order.
    pub(super) order: Vec<u32>,
    pub(super) bounds: Box32,
}

impl Block {
    /// Builds the tree over `bounds` (not empty), the boxes of primitives `first..` in
    /// input order. Sequential: it runs beside the scene's reading, not instead of it.
    pub fn build(bounds: &[Box32], first: usize) -> Block {
        debug_assert!(!bounds.is_empty());
        let mut prims = prims_from(bounds, first);
        let root = NodeBounds::of(&prims);
        let nodes = sequential_nodes(&mut prims, first, root);
        Block { nodes, order: prims.iter().map(Prim::index).collect(), bounds: root.boxes() }
    }

    /// How many primitives the block holds.
    pub fn len(&self) -> usize {
        self.order.len()
    }

    pub fn is_empty(&self) -> bool {
        self.order.is_empty()
    }
}

fn prims_from(bounds: &[Box32], first: usize) -> Vec<Prim> {
    bounds.iter().enumerate().map(|(i, b)| Prim::new(b, (first + i) as u32)).collect()
}

impl Bvh {
    /// The tree over all of `bounds`, whose first primitives already have trees in
    /// `blocks`, in input order. The blocks and a tree over the rest are joined under a
    /// few top nodes when their boxes overlap little, as when a scene's objects come
    /// in spatial order (a loop over a grid); otherwise the tree is built again as by
    /// [`Bvh::build`]. Either way the result depends only on the input, not on the
    /// thread count.
    pub fn assemble(bounds: Vec<Box32>, blocks: Vec<Block>) -> Bvh {
        let covered: usize = blocks.iter().map(Block::len).sum();
        if blocks.is_empty() || covered > bounds.len() {
            return Bvh::build(bounds);
        }
        let mut tail = prims_from(&bounds[covered..], covered);
        let tail_bounds = (!tail.is_empty()).then(|| NodeBounds::of(&tail));
        let boxes: Vec<Box32> = blocks.iter().map(|b| b.bounds).chain(tail_bounds.map(|t| t.boxes())).collect();
        if !little_overlap(&boxes) {
            drop((tail, blocks));
            return Bvh::build(bounds);
        }
        drop(bounds);
        let mut order = Vec::with_capacity(covered + tail.len());
        let mut parts = Vec::with_capacity(boxes.len());
        for b in blocks {
            order.extend_from_slice(&b.order);
            parts.push((b.bounds, Subtree::Block(b.nodes)));
        }
        if let Some(root) = tail_bounds {
            let tree = build_subtree(&mut tail, covered, root);
            order.extend(tail.iter().map(Prim::index));
            parts.push((root.boxes(), tree));
        }
        drop(tail);
        let tree = join(parts);
        let mut nodes = Vec::with_capacity(tree.node_count());
        nodes.push(Node::default());
        tree.emit(0, &mut nodes);
        Bvh { nodes, order }
    }
}

/// Whether the boxes share at most [`MAX_BLOCK_OVERLAP`] of their total volume
/// pairwise. Each box is first thickened to a thousandth of the whole's size along
/// every axis, so that flat boxes (objects in one plane) count.
fn little_overlap(boxes: &[Box32]) -> bool {
    let whole = boxes.iter().fold(Box32::EMPTY, |a, b| a.union(b));
    let least = (whole.max - whole.min).max(glam::Vec3::ZERO) * 1e-3;
    let volume = |min: glam::Vec3, max: glam::Vec3| (max - min).max(least).element_product();
    let total: f32 = boxes.iter().map(|b| volume(b.min, b.max)).sum();
    let mut shared = 0.0;
    for (i, a) in boxes.iter().enumerate() {
        for b in &boxes[i + 1..] {
            let (min, max) = (a.min.max(b.min), a.max.min(b.max));
            if (max - min).cmpge(glam::Vec3::ZERO).all() {
                shared += volume(min, max);
            }
        }
    }
    shared <= MAX_BLOCK_OVERLAP * total
}

/// Joins subtrees under splits at the median of their boxes' centres along the axis
/// where the centres spread most.
fn join(mut parts: Vec<(Box32, Subtree)>) -> Subtree {
    if parts.len() == 1 {
        return parts.pop().expect("one part").1;
    }
    let bounds = parts.iter().fold(Box32::EMPTY, |a, (b, _)| a.union(b));
    let centre = |b: &Box32| b.min + b.max;
    let (lo, hi) = parts.iter().fold((glam::Vec3::INFINITY, glam::Vec3::NEG_INFINITY), |(lo, hi), (b, _)| {
        (lo.min(centre(b)), hi.max(centre(b)))
    });
    let axis = (hi - lo).max_position();
    parts.sort_by(|(a, _), (b, _)| centre(a)[axis].total_cmp(&centre(b)[axis]));
    let right = parts.split_off(parts.len() / 2);
    Subtree::Split { bounds, left: Box::new(join(parts)), right: Box::new(join(right)) }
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
        return Subtree::Block(sequential_nodes(prims, offset, bounds));
    };
    let (left, right) = prims.split_at_mut(mid);
    let (l, r) = rayon::join(|| build_subtree(left, offset, lb), || build_subtree(right, offset + mid, rb));
    Subtree::Split { bounds: bounds.boxes(), left: Box::new(l), right: Box::new(r) }
}

fn interior(b: Box32, first: usize) -> Node {
    Node { min: b.min.into(), first: first as u32, max: b.max.into(), count: 0 }
}

/// The nodes of the tree over `prims`, built on this thread. (Reserving the 2n - 1 nodes
/// a tree can have, instead of growing, was measured: the million spheres then peaked 20 MB
/// higher, the mesh2 bench no lower.)
fn sequential_nodes(prims: &mut [Prim], offset: usize, bounds: NodeBounds) -> Vec<Node> {
    let mut nodes = vec![Node::default()];
    build_sequential(prims, offset, bounds, &mut nodes, 0);
    nodes
}

fn build_sequential(prims: &mut [Prim], offset: usize, bounds: NodeBounds, nodes: &mut Vec<Node>, at: usize) {
    let Some((mid, lb, rb)) = split(prims, &bounds) else {
        let b = bounds.boxes();
        nodes[at] = Node { min: b.min.into(), first: offset as u32, max: b.max.into(), count: prims.len() as u32 };
        return;
    };
    let first = nodes.len();
    nodes.push(Node::default());
    nodes.push(Node::default());
    nodes[at] = interior(bounds.boxes(), first);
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
        let cost = left.area() * mid as f32 + right.area() * (n - mid) as f32;
        let split_cost = TRAVERSAL_COST + cost / bounds.area().max(f32::MIN_POSITIVE);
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
    let mut bins = [[Bin::EMPTY; BINS]; 3];
    binning.fill(prims, axes, &mut bins);
    let best =
        axes.iter().filter(|&&axis| extent[axis] > 0.0).filter_map(|&axis| binning.sweep(&bins[axis], axis)).fold(
            None,
            |best: Option<Candidate>, c| if best.as_ref().is_none_or(|b| c.cost < b.cost) { Some(c) } else { best },
        )?;
    let split_cost = TRAVERSAL_COST + best.cost / bounds.area().max(f32::MIN_POSITIVE);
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

    /// The bins of a (doubled) centre along the three axes. Each lane is rounded to
    /// the nearest integer by adding 1.5 * 2^23, which leaves the integer in the low
    /// bits of the sum: cheaper than `as`, which tests every lane for saturation. The
    /// half subtracted first makes bin `k` cover `k..k + 1` (a boundary itself goes to
    /// the even side); any mapping that never decreases would do, as long as the bins
    /// and the partition agree, so both use this one.
    fn index(&self, c: Vec3A) -> [usize; 3] {
        const ROUNDING: f32 = 12_582_912.0;
        let f = ((c - self.cmin) * self.scale - Vec3A::splat(0.5)).min(self.top) + Vec3A::splat(ROUNDING);
        let [x, y, z] = f.to_array();
        let bin = |v: f32| (v.to_bits() & (BINS as u32 - 1)) as usize;
        [bin(x), bin(y), bin(z)]
    }

    /// One pass over the primitives fills the bins of every axis in `axes`. Even and
    /// odd primitives go to separate sets of bins, merged at the end: neighbours in the
    /// input often share a bin, and one set would make each update wait for the last.
    fn fill(&self, prims: &[Prim], axes: &[usize], bins: &mut [[Bin; BINS]; 3]) {
        let mut odd = [[Bin::EMPTY; BINS]; 3];
        let add = |bins: &mut [[Bin; BINS]; 3], p: &Prim| {
            let (lo, hi) = (p.min(), p.max());
            let idx = self.index(lo + hi);
            for &axis in axes {
                let b = &mut bins[axis][idx[axis]];
                b.count += 1;
                b.min = b.min.min(lo);
                b.max = b.max.max(hi);
            }
        };
        let mut pairs = prims.chunks_exact(2);
        for pair in &mut pairs {
            add(bins, &pair[0]);
            add(&mut odd, &pair[1]);
        }
        if let [last] = pairs.remainder() {
            add(bins, last);
        }
        for &axis in axes {
            for (b, o) in bins[axis].iter_mut().zip(&odd[axis]) {
                b.add(o);
            }
        }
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
        let (mut left, mut right) = (NodeBounds::EMPTY, NodeBounds::EMPTY);
        let (mut i, mut j) = (0, prims.len());
        while i < j {
            if self.index(prims[i].centre2())[split.axis] <= split.bin {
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

    /// The rounding add must give every centre a bin in range, and never a lower bin to
    /// a larger centre, or the partition would not split where the bins were counted.
    #[test]
    fn bins_are_in_range_and_never_decrease() {
        for used in [BINS / 2, BINS] {
            let (cmin, extent) = (Vec3A::new(-3.0, 0.0, 1e-3), Vec3A::new(6.0, 1e4, 0.0));
            let binning = Binning::new(cmin, extent, used);
            let mut last = [0usize; 3];
            let steps = 10_000;
            for k in 0..=steps {
                let c = cmin + extent * (k as f32 / steps as f32);
                let bins = binning.index(c);
                for axis in 0..3 {
                    assert!(bins[axis] < used, "bin {} of {used} at {c}", bins[axis]);
                    assert!(bins[axis] >= last[axis], "bins fell from {last:?} to {bins:?} at {c}");
                }
                last = bins;
            }
            // The ends of a spread axis land in the first and last bins; a flat axis has one.
            assert_eq!(binning.index(cmin)[0], 0);
            assert_eq!(binning.index(cmin + extent)[0], used - 1);
            assert_eq!(last[2], 0);
        }
    }

    /// Every primitive lands in one bin: the counts add up, and the partition agrees
    /// with them about which side each primitive is on.
    #[test]
    fn partition_agrees_with_the_bins() {
        let prims: Vec<Prim> = (0..1000)
            .map(|i| {
                let x = ((i * 7919) % 1000) as f32 * 0.01;
                let b = Box32 { min: glam::Vec3::new(x, 0.0, 0.0), max: glam::Vec3::new(x + 0.5, 1.0, 1.0) };
                Prim::new(&b, i)
            })
            .collect();
        let bounds = NodeBounds::of(&prims);
        let extent = bounds.centres.1 - bounds.centres.0;
        let binning = Binning::new(bounds.centres.0, extent, BINS);
        let mut bins = [[Bin::EMPTY; BINS]; 3];
        binning.fill(&prims, &[0], &mut bins);
        assert_eq!(bins[0].iter().map(|b| b.count).sum::<u32>(), 1000);
        for bin in [0, 5, BINS - 2] {
            let mut ps = prims.clone();
            let (mid, _, _) = binning.partition(&mut ps, &Candidate { cost: 0.0, axis: 0, bin });
            let expected: u32 = bins[0][..=bin].iter().map(|b| b.count).sum();
            assert_eq!(mid as u32, expected);
        }
    }
}
