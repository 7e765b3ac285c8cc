//! A bounding-volume hierarchy over the lights of a scene, descended by the importance of each child seen
//! from the receiving point (pbrt-v4's `BVHLightSampler`, after Conty Estevez and Kulla 2018, "Importance
//! Sampling of Many Lights with Adaptive Tree Splitting").

use super::bounds::LightBounds;
use super::LightContext;
use crate::geometry::Aabb;
use std::f32::consts::{FRAC_PI_2, PI};

/// Buckets of the split search along each axis (pbrt-v4's 12).
const BUCKETS: usize = 12;

/// Deepest level a light may sit at: its bit trail has one bit per level.
const MAX_DEPTH: u32 = 63;

/// The largest `f32` below 1.
const ONE_MINUS_EPSILON: f32 = 1.0 - f32::EPSILON / 2.0;

/// Flag of a leaf in [`Node::child_or_light`].
const LEAF: u32 = 1 << 31;

/// A node: the bounds of its lights, and its second child (the first is the next node) or its light.
#[derive(Clone, Copy, Debug)]
struct Node {
    bounds: LightBounds,
    /// For a leaf, [`LEAF`] with the light's index in the set; else the index of the second child.
    child_or_light: u32,
}

impl Node {
    fn light(&self) -> Option<usize> {
        (self.child_or_light & LEAF != 0).then_some((self.child_or_light & !LEAF) as usize)
    }
}

/// The light tree of a scene: its nodes in depth-first order, and the bit trail of each light in it.
#[derive(Clone, Debug, Default)]
pub struct LightTree {
    nodes: Vec<Node>,
    /// Per light of the set, the path from the root to its leaf (bit `d` set: the second child at depth
    /// `d`), or `None` for a light not in the tree.
    trails: Vec<Option<u64>>,
}

/// The probability of descending into the first child, from the two children's importances; `None` when
/// neither can contribute. Summed in f64, so that two huge importances never overflow to a NaN.
fn first_child_probability(c0: f32, c1: f32) -> Option<f32> {
    let sum = c0 as f64 + c1 as f64;
    (sum > 0.0).then(|| (c0 as f64 / sum) as f32)
}

/// The orientation-weighted surface-area cost of a cluster (pbrt-v4's `EvaluateCost`; Conty Estevez and
/// Kulla 2018, equation 1): power times the solid-angle measure `M_Omega` of its normal cone widened by
/// `theta_e`, times its surface area, times `Kr`, which penalises thin slabs across the split axis.
fn cost(b: &LightBounds, parent: &Aabb, dim: usize) -> f64 {
    if b.phi == 0.0 {
        return 0.0;
    }
    let theta_o = b.cos_theta_o.clamp(-1.0, 1.0).acos() as f64;
    let theta_e = b.cos_theta_e.clamp(-1.0, 1.0).acos() as f64;
    let theta_w = (theta_o + theta_e).min(PI as f64);
    let (sin_o, cos_o) = theta_o.sin_cos();
    let m_omega = 2.0 * PI as f64 * (1.0 - cos_o)
        + FRAC_PI_2 as f64 * (2.0 * theta_w * sin_o - (theta_o - 2.0 * theta_w).cos() - 2.0 * theta_o * sin_o + cos_o);
    let diag = parent.extent();
    let kr = diag.max_element() as f64 / diag[dim] as f64;
    let e = b.bounds.extent().max(glam::Vec3::ZERO).as_dvec3();
    let area = 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
    b.phi as f64 * m_omega * kr * area
}

/// The bucket of `c` along `dim` of the centroid box `cb`.
fn bucket(cb: &Aabb, c: glam::Vec3, dim: usize) -> usize {
    let t = (c[dim] - cb.min[dim]) / (cb.max[dim] - cb.min[dim]);
    ((BUCKETS as f32 * t) as usize).min(BUCKETS - 1)
}

impl LightTree {
    /// The tree over `lights`, pairs of an index in the light set (below `count`) and the light's bounds;
    /// lights without power are left out. Empty when none has power.
    pub fn new(mut lights: Vec<(usize, LightBounds)>, count: usize) -> Self {
        lights.retain(|(_, b)| b.phi > 0.0);
        let mut tree = Self { nodes: Vec::with_capacity(2 * lights.len()), trails: vec![None; count] };
        if !lights.is_empty() {
            tree.build(&mut lights, 0, 0);
        }
        tree
    }

    /// True when no light is in the tree.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Number of lights in the tree.
    pub fn len(&self) -> usize {
        self.trails.iter().filter(|t| t.is_some()).count()
    }

    /// Builds the subtree of `lights` at depth `depth` reached by `trail`; returns its bounds.
    fn build(&mut self, lights: &mut [(usize, LightBounds)], trail: u64, depth: u32) -> LightBounds {
        if let [(light, b)] = lights {
            self.nodes.push(Node { bounds: *b, child_or_light: LEAF | *light as u32 });
            self.trails[*light] = Some(trail);
            return *b;
        }
        let mid = self.split(lights, depth);
        let at = self.nodes.len();
        self.nodes.push(Node { bounds: LightBounds::EMPTY, child_or_light: 0 });
        let (left, right) = lights.split_at_mut(mid);
        let b0 = self.build(left, trail, depth + 1);
        let second = self.nodes.len() as u32;
        let b1 = self.build(right, trail | (1 << depth), depth + 1);
        let b = b0.union(&b1);
        self.nodes[at] = Node { bounds: b, child_or_light: second };
        b
    }

    /// Reorders `lights` (at least two) into the two children of the cheapest split by [`cost`] and returns
    /// where the second starts; halves by count when no split has a positive cost, or when the depth left
    /// for a balanced subtree would run out of trail bits.
    fn split(&self, lights: &mut [(usize, LightBounds)], depth: u32) -> usize {
        let n = lights.len();
        let half = n / 2;
        if depth + usize::BITS - (n - 1).leading_zeros() + 1 >= MAX_DEPTH {
            return half;
        }
        let (bounds, centroids) =
            lights.iter().fold((Aabb::EMPTY, Aabb::EMPTY), |(b, c), (_, l)| (b.union(l.bounds), c.grow(l.centroid())));
        let mut best: Option<(f64, usize, usize)> = None;
        for dim in 0..3 {
            if centroids.max[dim] == centroids.min[dim] {
                continue;
            }
            let mut buckets = [LightBounds::EMPTY; BUCKETS];
            for (_, l) in lights.iter() {
                let k = bucket(&centroids, l.centroid(), dim);
                buckets[k] = buckets[k].union(l);
            }
            for split in 0..BUCKETS - 1 {
                let below = buckets[..=split].iter().fold(LightBounds::EMPTY, |a, b| a.union(b));
                let above = buckets[split + 1..].iter().fold(LightBounds::EMPTY, |a, b| a.union(b));
                let c = cost(&below, &bounds, dim) + cost(&above, &bounds, dim);
                if c > 0.0 && best.is_none_or(|(min, _, _)| c < min) {
                    best = Some((c, dim, split));
                }
            }
        }
        let Some((_, dim, split)) = best else { return half };
        let (low, high): (Vec<_>, Vec<_>) =
            lights.iter().partition(|(_, l)| bucket(&centroids, l.centroid(), dim) <= split);
        let mid = low.len();
        if mid == 0 || mid == n {
            return half;
        }
        for (slot, l) in lights.iter_mut().zip(low.into_iter().chain(high)) {
            *slot = l;
        }
        mid
    }

    /// The importances of the two children of interior node `i` seen from `ctx`.
    fn child_importances(&self, i: usize, ctx: &LightContext) -> (f32, f32) {
        let second = self.nodes[i].child_or_light as usize;
        (self.nodes[i + 1].bounds.importance(ctx), self.nodes[second].bounds.importance(ctx))
    }

    /// Chooses a light for `ctx` by descending from the root into each child with probability
    /// proportional to its importance; returns the light's index in the set, its probability and `u`
    /// remapped to `[0, 1)`. `None` when no light of the tree can reach `ctx`.
    pub fn sample(&self, ctx: &LightContext, u: f32) -> Option<(usize, f32, f32)> {
        let mut u = u.clamp(0.0, ONE_MINUS_EPSILON);
        let mut pmf = 1.0f32;
        let mut i = 0;
        loop {
            let node = self.nodes.get(i)?;
            if let Some(light) = node.light() {
                return (i > 0 || node.bounds.importance(ctx) > 0.0).then_some((light, pmf, u));
            }
            let (c0, c1) = self.child_importances(i, ctx);
            let p0 = first_child_probability(c0, c1)?;
            if u < p0 {
                pmf *= p0;
                u = (u / p0).min(ONE_MINUS_EPSILON);
                i += 1;
            } else {
                let p1 = 1.0 - p0;
                pmf *= p1;
                u = ((u - p0) / p1).clamp(0.0, ONE_MINUS_EPSILON);
                i = node.child_or_light as usize;
            }
        }
    }

    /// Probability that [`LightTree::sample`] at `ctx` returns light `light` (0 for a light not in the
    /// tree): the same products in the same order along the light's bit trail, so equal to the last bit.
    pub fn pmf(&self, ctx: &LightContext, light: usize) -> f32 {
        let Some(mut trail) = self.trails.get(light).copied().flatten() else { return 0.0 };
        let mut pmf = 1.0f32;
        let mut i = 0;
        loop {
            let node = &self.nodes[i];
            if node.light().is_some() {
                debug_assert_eq!(node.light(), Some(light));
                return if i > 0 || node.bounds.importance(ctx) > 0.0 { pmf } else { 0.0 };
            }
            let (c0, c1) = self.child_importances(i, ctx);
            let Some(p0) = first_child_probability(c0, c1) else { return 0.0 };
            if trail & 1 == 0 {
                pmf *= p0;
                i += 1;
            } else {
                pmf *= 1.0 - p0;
                i = node.child_or_light as usize;
            }
            trail >>= 1;
        }
    }
}
