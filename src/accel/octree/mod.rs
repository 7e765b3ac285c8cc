//! The native octree of the report the project follows (its section 2.2): the scene box split into eight
//! equal children while a node holds more than a few primitives, traversed nearest child first.
//!
//! Instancing is two-level: each shape group has its own octree in its own space, and the scene's octree
//! holds the instances as primitives with their world bounds. A ray reaching an instance is carried into
//! the group's space (not renormalised, so `t` means the same there, see [`crate::geometry::Instance`])
//! and traced through the group's octree up to the closest hit so far.

mod build;
mod overlap;

use super::{intersect_prim, Accel};
use crate::geometry::{Aabb, Geometry, Hit, Ray, NO_INSTANCE};

/// Deepest level of the tree; bounds the traversal stack.
const MAX_DEPTH: usize = 16;
/// Each level leaves at most seven siblings on the stack, the deepest at most eight.
const STACK_SIZE: usize = MAX_DEPTH * 8 + 8;
/// Slab distances carry rounding (pbrt-v4, section 6.8.2): boxes are tested against a slightly longer ray.
const GROW: f32 = 1.0 + 4.0 * f32::EPSILON;
/// High bit of [`Node::count`] marks a leaf.
const LEAF: u32 = 1 << 31;

/// One primitive of the scene: a shape index and a primitive inside it, or ([`INSTANCE`], instance index).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct PrimRef {
    shape: u32,
    prim: u32,
}

/// [`PrimRef::shape`] of a reference to a whole instance.
const INSTANCE: u32 = u32::MAX;

/// A node: its box and either `count` contiguous children from `first` or a leaf's range of references.
#[derive(Clone, Copy, Debug)]
pub(super) struct Node {
    bounds: Aabb,
    first: u32,
    count: u32,
}

impl Node {
    const EMPTY: Node = Node { bounds: Aabb::EMPTY, first: 0, count: 0 };

    fn leaf(bounds: Aabb, first: u32, count: u32) -> Self {
        debug_assert!(count < LEAF);
        Self { bounds, first, count: count | LEAF }
    }

    fn inner(bounds: Aabb, first: u32, count: u32) -> Self {
        debug_assert!((1..=8).contains(&count));
        Self { bounds, first, count }
    }

    fn is_leaf(&self) -> bool {
        self.count & LEAF != 0
    }

    fn range(&self) -> std::ops::Range<usize> {
        let n = (self.count & !LEAF) as usize;
        self.first as usize..self.first as usize + n
    }
}

/// Counts traversal work; the unit type counts nothing and compiles away.
trait Counter {
    fn node(&mut self) {}
    fn prim(&mut self) {}
}

impl Counter for () {}

impl Counter for (u64, u64) {
    fn node(&mut self) {
        self.0 += 1;
    }
    fn prim(&mut self) {
        self.1 += 1;
    }
}

/// One flat octree: `nodes[0]` is the root; leaves index `refs`.
#[derive(Default)]
pub(super) struct Tree {
    nodes: Vec<Node>,
    refs: Vec<PrimRef>,
    depth: u32,
}

/// A flat octree over every primitive of a [`Geometry`]; primitives straddling cells are referenced by each.
/// Each shape group has its own tree, which the scene's tree reaches through its instances.
pub struct Octree {
    geometry: Geometry,
    top: Tree,
    groups: Vec<Tree>,
}

impl Octree {
    /// Builds the octree (in parallel on the rayon pool; the result does not depend on the thread count).
    pub fn new(geometry: &Geometry) -> Self {
        let groups = (0..geometry.groups.len() as u32).map(|g| build::build_group(geometry, g)).collect();
        Self { geometry: geometry.clone(), top: build::build_top(geometry), groups }
    }

    fn trees(&self) -> impl Iterator<Item = &Tree> {
        std::iter::once(&self.top).chain(&self.groups)
    }

    /// Bytes held by the trees themselves (nodes and primitive references), not counting the geometry.
    pub fn memory_bytes(&self) -> usize {
        self.trees()
            .map(|t| t.nodes.len() * std::mem::size_of::<Node>() + t.refs.len() * std::mem::size_of::<PrimRef>())
            .sum()
    }

    /// Number of nodes, over the scene's tree and the groups' trees.
    pub fn node_count(&self) -> usize {
        self.trees().map(|t| t.nodes.len()).sum()
    }

    /// Number of primitive references in the leaves (at least the number of primitives; an instance counts
    /// once per leaf holding it).
    pub fn ref_count(&self) -> usize {
        self.trees().map(|t| t.refs.len()).sum()
    }

    /// Depth of the deepest leaf (the root is depth 0), a group's tree counting below its instance's leaf.
    pub fn depth(&self) -> u32 {
        let group = self.groups.iter().map(|t| t.depth + 1).max();
        if self.top.refs.iter().any(|r| r.shape == INSTANCE) {
            self.top.depth + group.unwrap_or(0)
        } else {
            self.top.depth
        }
    }

    /// Work of one closest-hit query: `(nodes visited, primitives tested)`. For tests of the tree's quality.
    #[doc(hidden)]
    pub fn traversal_stats(&self, ray: &Ray, t_max: f32) -> (u64, u64) {
        let mut c = (0, 0);
        self.traverse::<false>(&self.top, ray, t_max, &mut c);
        c
    }

    /// Visits the nodes of `tree` the ray crosses, nearest first; `ANY` returns the first hit found.
    #[inline]
    fn traverse<const ANY: bool>(&self, tree: &Tree, ray: &Ray, t_max: f32, counter: &mut impl Counter) -> Option<Hit> {
        if !ray.is_valid() || t_max.is_nan() || t_max <= 0.0 || tree.nodes.is_empty() {
            return None;
        }
        let inv_d = ray.d.recip();
        let mut best: Option<Hit> = None;
        let mut t_best = t_max;
        let mut stack = [(0u32, 0f32); STACK_SIZE];
        let mut sp = 0;
        if let Some((t0, _)) = tree.nodes[0].bounds.intersect_p(ray, inv_d, t_max * GROW) {
            stack[0] = (0, t0);
            sp = 1;
        }
        while sp > 0 {
            sp -= 1;
            let (ni, t_enter) = stack[sp];
            // Every remaining node starts after the closest hit so far.
            if t_enter > t_best * GROW {
                continue;
            }
            counter.node();
            let node = &tree.nodes[ni as usize];
            if node.is_leaf() {
                for r in &tree.refs[node.range()] {
                    counter.prim();
                    let found = if r.shape == INSTANCE {
                        self.instance_hit::<ANY>(r.prim, ray, t_best, counter)
                    } else {
                        let shape = &self.geometry.shapes[r.shape as usize];
                        intersect_prim(shape, r.prim, ray, t_best).map(|h| Hit {
                            t: h.t,
                            shape: r.shape,
                            prim: r.prim,
                            u: h.u,
                            v: h.v,
                            instance: NO_INSTANCE,
                        })
                    };
                    if let Some(h) = found {
                        t_best = h.t;
                        best = Some(h);
                        if ANY {
                            return best;
                        }
                    }
                }
                continue;
            }
            // Children sorted far to near, so the nearest is popped first.
            let mut order = [(0u32, 0f32); 8];
            let mut n = 0;
            for ci in node.range() {
                if let Some((t0, _)) = tree.nodes[ci].bounds.intersect_p(ray, inv_d, t_best * GROW) {
                    let mut j = n;
                    while j > 0 && order[j - 1].1 < t0 {
                        order[j] = order[j - 1];
                        j -= 1;
                    }
                    order[j] = (ci as u32, t0);
                    n += 1;
                }
            }
            debug_assert!(sp + n <= STACK_SIZE);
            stack[sp..sp + n].copy_from_slice(&order[..n]);
            sp += n;
        }
        best
    }

    /// The closest hit (or with `ANY` the first) before `t_max` in instance `instance`: the ray carried into
    /// its group's space, where `t` means the same, and traced through the group's tree.
    #[inline]
    fn instance_hit<const ANY: bool>(
        &self,
        instance: u32,
        ray: &Ray,
        t_max: f32,
        counter: &mut impl Counter,
    ) -> Option<Hit> {
        let inst = &self.geometry.instances[instance as usize];
        let tree = self.groups.get(inst.group as usize)?;
        let h = self.traverse::<ANY>(tree, &inst.ray_to_local(ray), t_max, counter)?;
        Some(Hit { instance, ..h })
    }
}

impl Accel for Octree {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Hit> {
        self.traverse::<false>(&self.top, ray, t_max, &mut ())
    }

    fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        self.traverse::<true>(&self.top, ray, t_max, &mut ()).is_some()
    }

    fn name(&self) -> &'static str {
        super::Backend::Octree.name()
    }
}
