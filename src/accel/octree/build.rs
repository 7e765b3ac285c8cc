//! Octree construction: equal eight-way splits of the scene box (the report's section 2.2), with every
//! primitive stored in each child it really overlaps. An instance is stored as one primitive, in each
//! child its world bounds overlap; each group gets a tree of its own, in its own space.

use super::overlap::{quad_box, sphere_box, triangle_box};
use super::{Node, PrimRef, Tree, INSTANCE, MAX_DEPTH};
use crate::geometry::{Aabb, Geometry, Shape};
use glam::Vec3;
use rayon::prelude::*;

/// Split while a node holds more primitives than this.
const LEAF_SIZE: usize = 8;
/// A chain of this many splits that each cut through primitives yet keep all of them in one child (a fan
/// of triangles around a vertex) ends in a leaf.
const MAX_STALL: u32 = 3;
/// Nodes with more references than this split their eight children in parallel.
const PARALLEL_REFS: usize = 4096;

/// The tree before flattening.
enum Tmp {
    Leaf(Vec<PrimRef>),
    Inner(Vec<(Aabb, Tmp)>),
}

struct Ctx<'a> {
    geometry: &'a Geometry,
    /// World bounds of each instance.
    instance_bounds: &'a [Aabb],
    /// Every cell is grown by this much before overlap tests, so rounding never drops a primitive.
    eps: f32,
}

impl Ctx<'_> {
    fn bounds(&self, r: PrimRef) -> Aabb {
        if r.shape == INSTANCE {
            self.instance_bounds[r.prim as usize]
        } else {
            self.geometry.shapes[r.shape as usize].prim_bounds(r.prim)
        }
    }

    /// Exact overlap for primitives; an instance overlaps every cell its bounds do.
    fn overlaps(&self, r: PrimRef, cell: &Aabb) -> bool {
        if r.shape == INSTANCE {
            return true;
        }
        match &self.geometry.shapes[r.shape as usize] {
            Shape::Mesh(m) => triangle_box(m.triangle(r.prim), cell),
            Shape::Sphere(s) => sphere_box(s, cell),
            Shape::Quad(q) => quad_box(q, cell),
        }
    }

    fn grown(&self, cell: &Aabb) -> Aabb {
        Aabb::new(cell.min - Vec3::splat(self.eps), cell.max + Vec3::splat(self.eps))
    }

    /// The part of the grown cell covered by the primitives' bounds: the box the traversal tests.
    fn tight(&self, cell: &Aabb, refs: &[PrimRef]) -> Aabb {
        let g = self.grown(cell);
        let b = refs.iter().fold(Aabb::EMPTY, |b, &r| b.union(self.bounds(r)));
        Aabb::new(b.min.max(g.min), b.max.min(g.max))
    }

    fn child_cell(cell: &Aabb, octant: usize) -> Aabb {
        let c = cell.center();
        let pick = |bit: usize, axis: usize| {
            if octant & bit == 0 {
                (cell.min[axis], c[axis])
            } else {
                (c[axis], cell.max[axis])
            }
        };
        let (x, y, z) = (pick(1, 0), pick(2, 1), pick(4, 2));
        Aabb::new(Vec3::new(x.0, y.0, z.0), Vec3::new(x.1, y.1, z.1))
    }

    fn child_refs(&self, refs: &[PrimRef], cell: &Aabb) -> Vec<PrimRef> {
        let g = self.grown(cell);
        refs.iter().copied().filter(|&r| self.bounds(r).overlaps(&g) && self.overlaps(r, &g)).collect()
    }

    fn build(&self, cell: Aabb, refs: Vec<PrimRef>, depth: u32, stall: u32) -> Tmp {
        if refs.len() <= LEAF_SIZE || depth as usize >= MAX_DEPTH || stall >= MAX_STALL {
            return Tmp::Leaf(refs);
        }
        let split = |octant: usize| {
            let c = Self::child_cell(&cell, octant);
            (c, self.child_refs(&refs, &c))
        };
        let parts: Vec<(Aabb, Vec<PrimRef>)> = if refs.len() > PARALLEL_REFS {
            (0..8).into_par_iter().map(split).collect()
        } else {
            (0..8).map(split).collect()
        };
        let n = refs.len();
        let occupied = parts.iter().filter(|(_, r)| !r.is_empty()).count();
        // A split whose non-empty children all keep every primitive does not reduce the count.
        if occupied > 1 && parts.iter().all(|(_, r)| r.is_empty() || r.len() == n) {
            return Tmp::Leaf(refs);
        }
        drop(refs);
        let recurse = |(c, r): (Aabb, Vec<PrimRef>)| {
            let tight = self.tight(&c, &r);
            // Only one occupied child means the split cut empty space, which is progress, not a stall.
            let s = if r.len() == n && occupied > 1 { stall + 1 } else { 0 };
            (tight, self.build(c, r, depth + 1, s))
        };
        let parts = parts.into_iter().filter(|(_, r)| !r.is_empty());
        let children: Vec<(Aabb, Tmp)> = if n > PARALLEL_REFS {
            parts.collect::<Vec<_>>().into_par_iter().map(recurse).collect()
        } else {
            parts.map(recurse).collect()
        };
        Tmp::Inner(children)
    }
}

/// Writes `t` into `nodes[idx]` and its subtree after the current end; returns the subtree's depth.
fn flatten(t: Tmp, bounds: Aabb, idx: usize, nodes: &mut Vec<Node>, refs: &mut Vec<PrimRef>) -> u32 {
    match t {
        Tmp::Leaf(r) => {
            nodes[idx] = Node::leaf(bounds, refs.len() as u32, r.len() as u32);
            refs.extend(r);
            0
        }
        Tmp::Inner(children) => {
            let first = nodes.len();
            nodes[idx] = Node::inner(bounds, first as u32, children.len() as u32);
            nodes.resize(first + children.len(), Node::EMPTY);
            let mut depth = 0;
            for (i, (b, c)) in children.into_iter().enumerate() {
                depth = depth.max(1 + flatten(c, b, first + i, nodes, refs));
            }
            depth
        }
    }
}

fn finite(b: &Aabb) -> bool {
    b.min.is_finite() && b.max.is_finite()
}

/// The primitives of `shapes`, without those of non-finite bounds, which can never be hit and would
/// poison the scene box.
fn shape_refs(geometry: &Geometry, shapes: &[u32]) -> Vec<PrimRef> {
    let mut all = Vec::new();
    for &si in shapes {
        let s = &geometry.shapes[si as usize];
        all.extend((0..s.prim_count()).filter(|&p| finite(&s.prim_bounds(p))).map(|p| PrimRef { shape: si, prim: p }));
    }
    all
}

/// The scene's tree: the shapes outside every group, and every instance of a known group with finite,
/// non-empty world bounds.
pub(super) fn build_top(geometry: &Geometry) -> Tree {
    let mut refs = shape_refs(geometry, &geometry.top_level());
    let instance_bounds: Vec<Aabb> =
        (0..geometry.instances.len() as u32).map(|i| geometry.instance_bounds(i)).collect();
    refs.extend(
        (0..geometry.instances.len() as u32)
            .filter(|&i| {
                let b = &instance_bounds[i as usize];
                !b.is_empty() && finite(b) && (geometry.instances[i as usize].group as usize) < geometry.groups.len()
            })
            .map(|i| PrimRef { shape: INSTANCE, prim: i }),
    );
    build(geometry, &instance_bounds, refs)
}

/// The tree of group `group`, in its own space.
pub(super) fn build_group(geometry: &Geometry, group: u32) -> Tree {
    build(geometry, &[], shape_refs(geometry, &geometry.groups[group as usize].shapes))
}

/// Builds the octree over `all`.
fn build(geometry: &Geometry, instance_bounds: &[Aabb], all: Vec<PrimRef>) -> Tree {
    if all.is_empty() {
        return Tree::default();
    }
    let ctx = Ctx { geometry, instance_bounds, eps: 0.0 };
    let root = all.iter().fold(Aabb::EMPTY, |b, &r| b.union(ctx.bounds(r)));
    let scale = root.min.abs().max(root.max.abs()).max_element();
    let eps = (1e-6 * root.extent().max_element()).max(8.0 * f32::EPSILON * scale).max(f32::MIN_POSITIVE);
    let ctx = Ctx { eps, ..ctx };
    let tight = ctx.tight(&root, &all);
    let tree = ctx.build(root, all, 0, 0);
    let mut nodes = vec![Node::EMPTY];
    let mut refs = Vec::new();
    let depth = flatten(tree, tight, 0, &mut nodes, &mut refs);
    Tree { nodes, refs, depth }
}
