//! CSG trees with POV-Ray's semantics (POV_REFERENCE §8), in world space.
//!
//! Each leaf is a canonical shape with its own matrix, material and medium. A node's
//! surface is made of its children's crossings, filtered by inside tests at the
//! crossing point, as POV-Ray does it:
//! - union: every crossing of every child (inner surfaces stay);
//! - merge: a crossing of child i is kept unless the point is inside another child;
//! - intersection: a crossing of child i is kept if the point is inside every other
//!   child (`difference` is an intersection whose later children are inverted);
//! - `clipped_by`: a crossing is kept if the point is inside every clipping object,
//!   whose own surfaces add nothing.
//!
//! `inverse` is applied when the tree is built, by De Morgan's laws (POV-Ray's
//! `CSG::Invert`): an inverted leaf flips its inside test and its normal; an inverted
//! union or merge becomes an intersection of inverted children, and an inverted
//! intersection a merge of them.

use glam::{DVec2, DVec3};

use super::instance::{Hit, crossing_uv, hit_again, hit_uv, with_scratch};
use super::{Aabb, Interval, Ray, Shape, Xform};

/// A CSG object: its nodes, the root last.
#[derive(Clone, Debug, PartialEq)]
pub struct CsgTree {
    pub nodes: Vec<CsgNode>,
    /// `parents[i]`: the node that has node i as a child (`u32::MAX` for the root and
    /// for clipping subtrees, whose crossings never count).
    parents: Vec<u32>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct CsgNode {
    pub kind: NodeKind,
    /// World-space bounds of the node's surface; `None` when unbounded.
    pub bounds: Option<Aabb>,
    /// `clipped_by`: the roots of the clipping subtrees.
    pub clip: Vec<u32>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum NodeKind {
    Leaf(Leaf),
    Union(Vec<u32>),
    Merge(Vec<u32>),
    Intersection(Vec<u32>),
}

/// A primitive in a CSG tree.
#[derive(Clone, Debug, PartialEq)]
pub struct Leaf {
    pub shape: Shape,
    pub xform: Xform,
    /// `inverse`: inside and outside swap, and so does the normal.
    pub inverted: bool,
    pub material: u32,
    pub medium: u32,
    pub no_shadow: bool,
    /// Its texture is `uv_mapping`ed: hits carry surface coordinates.
    pub uv_mapped: bool,
}

thread_local! {
    /// Candidate hits of one nearest-hit query, with their leaves, reused between calls.
    static CANDIDATES: std::cell::RefCell<Vec<(Hit, u32)>> = const { std::cell::RefCell::new(Vec::new()) };
}

impl CsgTree {
    /// A tree over `nodes`, each of which refers only to earlier ones; the root is last.
    pub fn new(nodes: Vec<CsgNode>) -> CsgTree {
        let mut parents = vec![u32::MAX; nodes.len()];
        for (i, n) in nodes.iter().enumerate() {
            if let NodeKind::Union(c) | NodeKind::Merge(c) | NodeKind::Intersection(c) = &n.kind {
                for &child in c {
                    parents[child as usize] = i as u32;
                }
            }
        }
        CsgTree { nodes, parents }
    }

    fn root(&self) -> u32 {
        (self.nodes.len() - 1) as u32
    }

    pub fn bounds(&self) -> Option<Aabb> {
        self.nodes.last().and_then(|n| n.bounds)
    }

    /// The nearest surviving crossing inside `range`. The leaves' crossings are tried
    /// nearest first, each checked against the filters of its ancestors, so that most
    /// queries stop at the first candidate.
    pub fn nearest(&self, ray: &Ray, range: Interval) -> Option<Hit> {
        let nearest = |hits: &mut Vec<(Hit, u32)>| {
            hits.clear();
            self.leaf_candidates(self.root(), ray, range, hits);
            hits.sort_unstable_by(|a, b| a.0.t.total_cmp(&b.0.t));
            hits.iter().find(|(h, leaf)| self.survives(*leaf, ray.at(h.t))).map(|&(h, leaf)| self.with_uv(h, leaf, ray))
        };
        CANDIDATES.with(|h| match h.try_borrow_mut() {
            Ok(mut hits) => nearest(&mut hits),
            Err(_) => nearest(&mut Vec::new()),
        })
    }

    /// `h`, the hit of `ray` on the leaf `id`, with its surface coordinates if the leaf's
    /// texture is `uv_mapping`ed: found only for the hit that is kept.
    fn with_uv(&self, mut h: Hit, id: u32, ray: &Ray) -> Hit {
        if let NodeKind::Leaf(l) = &self.nodes[id as usize].kind
            && l.uv_mapped
        {
            // The leaf is hit again at the kept distance for its object-space hit.
            let local = l.xform.ray_to_object(ray);
            h.uv = match hit_again(&l.shape, &local, h.t) {
                Some(again) => hit_uv(&l.shape, &local, &again, ray.at(h.t)),
                None => ray.at(h.t).truncate(),
            };
        }
        h
    }

    /// The crossings of every leaf under `id` whose bounds the ray meets, unfiltered,
    /// with the leaf they belong to.
    fn leaf_candidates(&self, id: u32, ray: &Ray, range: Interval, out: &mut Vec<(Hit, u32)>) {
        let node = &self.nodes[id as usize];
        if node.bounds.is_some_and(|b| !b.hit(ray, range)) {
            return;
        }
        match &node.kind {
            NodeKind::Leaf(l) => {
                let sign = if l.inverted { -1.0 } else { 1.0 };
                with_scratch(|local| {
                    l.shape.crossings(&l.xform.ray_to_object(ray), range, local);
                    out.extend(local.iter().map(|c| (leaf_hit(l, c.t, sign * l.xform.normal_to_world(c.normal)), id)));
                });
            }
            NodeKind::Union(c) | NodeKind::Merge(c) | NodeKind::Intersection(c) => {
                for &child in c {
                    self.leaf_candidates(child, ray, range, out);
                }
            }
        }
    }

    /// Whether a crossing of node `id` at `p` survives the filters of `id` and of every
    /// node above it.
    fn survives(&self, mut id: u32, p: DVec3) -> bool {
        loop {
            let node = &self.nodes[id as usize];
            if !node.clip.iter().all(|&c| self.node_inside(c, p)) {
                return false;
            }
            let parent = self.parents[id as usize];
            if parent == u32::MAX {
                return true;
            }
            let siblings = match &self.nodes[parent as usize].kind {
                NodeKind::Merge(c) => c.iter().filter(|&&s| s != id).all(|&s| !self.node_inside(s, p)),
                NodeKind::Intersection(c) => c.iter().filter(|&&s| s != id).all(|&s| self.node_inside(s, p)),
                _ => true,
            };
            if !siblings {
                return false;
            }
            id = parent;
        }
    }

    /// Every surviving crossing inside `range`, appended to `out` in ascending order.
    pub fn crossings(&self, ray: &Ray, range: Interval, out: &mut Vec<Hit>) {
        let start = out.len();
        self.node_crossings(self.root(), ray, range, out);
        out[start..].sort_unstable_by(|a, b| a.t.total_cmp(&b.t));
    }

    /// POV-Ray's inside test for a world-space point.
    pub fn inside(&self, p: DVec3) -> bool {
        self.node_inside(self.root(), p)
    }

    fn node_inside(&self, id: u32, p: DVec3) -> bool {
        let node = &self.nodes[id as usize];
        let inside = match &node.kind {
            NodeKind::Leaf(l) => l.shape.inside(l.xform.point_to_object(p)) != l.inverted,
            NodeKind::Union(c) | NodeKind::Merge(c) => c.iter().any(|&c| self.node_inside(c, p)),
            NodeKind::Intersection(c) => c.iter().all(|&c| self.node_inside(c, p)),
        };
        inside && node.clip.iter().all(|&c| self.node_inside(c, p))
    }

    /// Appends the crossings of node `id` that survive its own filtering (in no
    /// particular order).
    fn node_crossings(&self, id: u32, ray: &Ray, range: Interval, out: &mut Vec<Hit>) {
        let node = &self.nodes[id as usize];
        if node.bounds.is_some_and(|b| !b.hit(ray, range)) {
            return;
        }
        let start = out.len();
        match &node.kind {
            NodeKind::Leaf(l) => leaf_crossings(l, ray, range, out),
            NodeKind::Union(children) => {
                for &c in children {
                    self.node_crossings(c, ray, range, out);
                }
            }
            NodeKind::Merge(children) | NodeKind::Intersection(children) => {
                let keep_inside = matches!(node.kind, NodeKind::Intersection(_));
                for (i, &c) in children.iter().enumerate() {
                    let from = out.len();
                    self.node_crossings(c, ray, range, out);
                    self.retain(out, from, ray, |p| {
                        children.iter().enumerate().filter(|&(j, _)| j != i).all(|(_, &o)| {
                            let inside = self.node_inside(o, p);
                            if keep_inside { inside } else { !inside }
                        })
                    });
                }
            }
        }
        if !node.clip.is_empty() {
            self.retain(out, start, ray, |p| node.clip.iter().all(|&c| self.node_inside(c, p)));
        }
    }

    /// Keeps the hits in `out[from..]` whose points pass `keep`.
    fn retain(&self, out: &mut Vec<Hit>, from: usize, ray: &Ray, keep: impl Fn(DVec3) -> bool) {
        let mut w = from;
        for r in from..out.len() {
            if keep(ray.at(out[r].t)) {
                out[w] = out[r];
                w += 1;
            }
        }
        out.truncate(w);
    }
}

fn leaf_crossings(l: &Leaf, ray: &Ray, range: Interval, out: &mut Vec<Hit>) {
    let sign = if l.inverted { -1.0 } else { 1.0 };
    let local_ray = l.xform.ray_to_object(ray);
    with_scratch(|local| {
        l.shape.crossings(&local_ray, range, local);
        out.extend(local.iter().map(|c| {
            let mut h = leaf_hit(l, c.t, sign * l.xform.normal_to_world(c.normal));
            if l.uv_mapped {
                h.uv = crossing_uv(&l.shape, &local_ray, c, ray.at(c.t));
            }
            h
        }));
    });
}

fn leaf_hit(l: &Leaf, t: f64, normal: DVec3) -> Hit {
    Hit { t, normal, uv: DVec2::ZERO, material: l.material, medium: l.medium, no_shadow: l.no_shadow }
}

#[cfg(test)]
mod tests {
    use glam::DAffine3;

    use super::*;

    fn leaf(shape: Shape, world_from_object: DAffine3, inverted: bool, material: u32) -> CsgNode {
        let bounds = if inverted { None } else { shape.local_bounds().map(|b| b.transformed(&world_from_object)) };
        let xform = Xform::new(&world_from_object.inverse());
        CsgNode {
            kind: NodeKind::Leaf(Leaf {
                shape,
                xform,
                inverted,
                material,
                medium: material,
                no_shadow: false,
                uv_mapped: false,
            }),
            bounds,
            clip: Vec::new(),
        }
    }

    fn sphere_at(x: f64) -> DAffine3 {
        DAffine3::from_translation(DVec3::new(x, 0.0, 0.0))
    }

    /// Two unit spheres 1 apart along x, and a ray along x through both.
    fn two_spheres(kind: fn(Vec<u32>) -> NodeKind, second_inverted: bool) -> Vec<f64> {
        let tree = CsgTree::new(vec![
            leaf(Shape::Sphere, sphere_at(0.0), false, 0),
            leaf(Shape::Sphere, sphere_at(1.0), second_inverted, 1),
            CsgNode { kind: kind(vec![0, 1]), bounds: None, clip: Vec::new() },
        ]);
        let ray = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        let mut hits = Vec::new();
        tree.crossings(&ray, Interval::RAY, &mut hits);
        let ts: Vec<f64> = hits.iter().map(|h| h.t).collect();
        assert_eq!(tree.nearest(&ray, Interval::RAY).map(|h| h.t), ts.first().copied());
        ts
    }

    #[test]
    fn set_operations_keep_pov_rays_surfaces() {
        // Surfaces at x = -1, 1 (first) and 0, 2 (second): t = 4, 6 and 5, 7.
        assert_eq!(two_spheres(NodeKind::Union, false), vec![4.0, 5.0, 6.0, 7.0]);
        assert_eq!(two_spheres(NodeKind::Merge, false), vec![4.0, 7.0]);
        assert_eq!(two_spheres(NodeKind::Intersection, false), vec![5.0, 6.0]);
        // A difference is an intersection with the later children inverted.
        assert_eq!(two_spheres(NodeKind::Intersection, true), vec![4.0, 5.0]);
    }

    #[test]
    fn inverted_leaves_flip_the_normal_and_the_inside() {
        let tree = CsgTree::new(vec![
            leaf(
                Shape::Cuboid(std::sync::Arc::new(crate::geometry::cuboid::Cuboid {
                    lo: DVec3::splat(-1.0),
                    hi: DVec3::ONE,
                })),
                DAffine3::IDENTITY,
                false,
                0,
            ),
            leaf(Shape::Sphere, DAffine3::from_scale(DVec3::splat(0.5)), true, 7),
            CsgNode { kind: NodeKind::Intersection(vec![0, 1]), bounds: None, clip: Vec::new() },
        ]);
        assert!(tree.inside(DVec3::new(0.9, 0.0, 0.0)));
        assert!(!tree.inside(DVec3::ZERO));
        let ray = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        let hit = tree.nearest(&ray, Interval::RAY).expect("the box's face");
        assert_eq!((hit.t, hit.material), (4.0, 0));
        // The cavity's wall faces into the cavity and shows the cutter's material.
        let mut hits = Vec::new();
        tree.crossings(&ray, Interval::RAY, &mut hits);
        let wall = hits[1];
        assert_eq!((wall.t, wall.material), (4.5, 7));
        assert!(wall.normal.x > 0.0, "{:?}", wall.normal);
    }
}
