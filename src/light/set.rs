//! The lights of a scene with their selection distributions: in proportion to power, and, in scenes with
//! many lights, by a light tree from the receiving point.

use super::bounds::scalar_power as scalar;
use super::{Light, LightContext, LightTree};
use crate::color::Rgb;
use crate::geometry::Geometry;
use std::sync::Arc;

/// Fewest lights with power for which a scene picks lights by the tree (at least one of them with
/// bounds). Measured with Mitsuba 3 at equal spp (README, "Light sampling"): on Veach's scene with
/// emitter samples only (five sphere lights, one a hundred times the power of the others) the power pick
/// gives 1.67x Mitsuba's RMSE, the tree 0.81x; with one emitter and a sky (`emitter_constant.xml`) the power
/// pick 1.78x Mitsuba's relative MSE, the tree with pbrt-v4's share for the sky 0.99x. So every scene that
/// has a choice to make uses the tree; one light with power keeps the shortcut that skips the pick.
pub const TREE_MIN_LIGHTS: usize = 2;

/// The largest `f32` below 1.
const ONE_MINUS_EPSILON: f32 = 1.0 - f32::EPSILON / 2.0;

/// All lights of a scene with the power-proportional selection distribution, and the light tree when the
/// scene uses one.
#[derive(Clone, Debug, Default)]
pub struct LightSet {
    /// The lights.
    pub lights: Vec<Arc<dyn Light>>,
    cdf: Vec<f32>,
    pmf: Vec<f32>,
    /// The only light with power, which [`LightSet::pick`] returns without searching the CDF.
    single: Option<usize>,
    /// The light that rays leaving the scene see.
    environment: Option<usize>,
    /// The light tree over the lights with bounds, when [`LightSet::pick_at`] uses it.
    tree: Option<Arc<LightTree>>,
    /// With the tree, the lights with power outside it (at infinity), in order.
    infinite: Vec<usize>,
    /// With the tree, the probability of picking each of `infinite`: `1 / (n + 1)` for `n` of them.
    p_each_infinite: f32,
}

impl LightSet {
    /// Builds the selection distribution; lights of zero power are never chosen.
    pub fn new(lights: Vec<Arc<dyn Light>>) -> Self {
        let powers: Vec<f32> = lights.iter().map(|l| scalar(l.power()).max(0.0)).collect();
        let total: f32 = powers.iter().sum();
        let pmf: Vec<f32> = if total > 0.0 && total.is_finite() {
            powers.iter().map(|p| p / total).collect()
        } else {
            vec![0.0; lights.len()]
        };
        let mut acc = 0.0;
        let cdf = pmf
            .iter()
            .map(|p| {
                acc += p;
                acc
            })
            .collect();
        let mut with_power = (0..pmf.len()).filter(|&i| pmf[i] > 0.0);
        let single = with_power.next().filter(|_| with_power.next().is_none());
        let environment = lights.iter().position(|l| l.is_environment());
        Self { lights, cdf, pmf, single, environment, tree: None, infinite: Vec::new(), p_each_infinite: 0.0 }
    }

    /// The same set picking by a light tree from the receiving point when at least [`TREE_MIN_LIGHTS`]
    /// lights have power and some of them have finite bounds in `geometry`, the lights at infinity beside
    /// it; unchanged otherwise.
    pub fn with_tree_if_many(self, geometry: &Geometry) -> Self {
        let with_power = self.pmf.iter().filter(|&&p| p > 0.0).count();
        let bounded: Vec<_> = (0..self.lights.len())
            .filter(|&i| self.pmf[i] > 0.0)
            .filter_map(|i| self.lights[i].bounds(geometry).map(|b| (i, b)))
            .collect();
        let finite = bounded
            .iter()
            .all(|(_, b)| b.bounds.min.is_finite() && b.bounds.max.is_finite() && b.phi.is_finite() && b.w.is_finite());
        if with_power < TREE_MIN_LIGHTS || bounded.is_empty() || !finite {
            return self;
        }
        let mut in_tree = vec![false; self.lights.len()];
        bounded.iter().for_each(|&(i, _)| in_tree[i] = true);
        let infinite: Vec<usize> = (0..self.lights.len()).filter(|&i| self.pmf[i] > 0.0 && !in_tree[i]).collect();
        let p_each_infinite = 1.0 / (infinite.len() + 1) as f32;
        let tree = LightTree::new(bounded, self.lights.len());
        Self { tree: Some(Arc::new(tree)), infinite, p_each_infinite, ..self }
    }

    /// The probability of picking one of the lights at infinity beside the tree.
    fn p_infinite(&self) -> f32 {
        self.infinite.len() as f32 * self.p_each_infinite
    }

    /// The light tree, when [`LightSet::pick_at`] uses one.
    pub fn tree(&self) -> Option<&LightTree> {
        self.tree.as_deref()
    }

    /// Picks a light for the receiving point `ctx`: by the tree when the scene uses one, else by power
    /// ([`LightSet::pick`]); returns its index, probability and the remapped uniform number. `None` also
    /// where the tree finds that none of its lights can reach `ctx`.
    ///
    /// With the tree, each of the `n` lights at infinity has probability `1 / (n + 1)` and the tree the
    /// rest (pbrt-v4's `BVHLightSampler`): a sky's power over the scene's bounding disk says little of what
    /// it gives a point (the power share cost `emitter_constant.xml` 1.8x Mitsuba's relative MSE).
    pub fn pick_at(&self, u: f32, ctx: &LightContext) -> Option<(usize, f32, f32)> {
        let Some(tree) = &self.tree else { return self.pick(u) };
        let p_infinite = self.p_infinite();
        if u < p_infinite {
            let k = ((u / self.p_each_infinite) as usize).min(self.infinite.len() - 1);
            let lo = k as f32 * self.p_each_infinite;
            let remapped = ((u - lo) / self.p_each_infinite).clamp(0.0, ONE_MINUS_EPSILON);
            return Some((self.infinite[k], self.p_each_infinite, remapped));
        }
        let p_tree = 1.0 - p_infinite;
        let (i, pmf, u) = tree.sample(ctx, ((u - p_infinite) / p_tree).clamp(0.0, ONE_MINUS_EPSILON))?;
        Some((i, p_tree * pmf, u))
    }

    /// Probability that [`LightSet::pick_at`] at `ctx` chooses light `i`, equal to the one it returns.
    pub fn pmf_at(&self, i: usize, ctx: &LightContext) -> f32 {
        let Some(tree) = &self.tree else { return self.pmf(i) };
        if self.infinite.contains(&i) {
            return self.p_each_infinite;
        }
        (1.0 - self.p_infinite()) * tree.pmf(ctx, i)
    }

    /// The same set, always picking by the CDF (`--no-skip light-pick`).
    pub fn without_shortcut(self) -> Self {
        Self { single: None, ..self }
    }

    /// The light [`LightSet::pick`] returns without a search, when only one light has power.
    pub fn single(&self) -> Option<usize> {
        self.single
    }

    /// Light `i`.
    pub fn get(&self, i: usize) -> &dyn Light {
        self.lights[i].as_ref()
    }

    /// The environment light and its index, if the scene has one.
    pub fn environment(&self) -> Option<(usize, &dyn Light)> {
        self.environment.map(|i| (i, self.get(i)))
    }

    /// True when no light can contribute.
    pub fn is_empty(&self) -> bool {
        self.pmf.iter().all(|&p| p == 0.0)
    }

    /// Picks a light with probability proportional to its power; returns its index, probability and the
    /// remapped uniform number.
    ///
    /// With one light of positive power the search is skipped: its pmf is `p / p = 1` and the lights
    /// before it have CDF 0, so the CDF would return it with `u` itself, clamped as here.
    pub fn pick(&self, u: f32) -> Option<(usize, f32, f32)> {
        if let Some(i) = self.single {
            return Some((i, self.pmf[i], u.clamp(0.0, 1.0 - f32::EPSILON)));
        }
        if self.is_empty() {
            return None;
        }
        let i = self.cdf.partition_point(|&c| c <= u).min(self.cdf.len() - 1);
        let i = (i..self.pmf.len()).chain((0..i).rev()).find(|&j| self.pmf[j] > 0.0)?;
        let lo = if i == 0 { 0.0 } else { self.cdf[i - 1] };
        let remapped = ((u - lo) / self.pmf[i]).clamp(0.0, 1.0 - f32::EPSILON);
        Some((i, self.pmf[i], remapped))
    }

    /// Probability that [`LightSet::pick`] chooses light `i`.
    pub fn pmf(&self, i: usize) -> f32 {
        self.pmf.get(i).copied().unwrap_or(0.0)
    }

    /// Total emitted flux.
    pub fn total_power(&self) -> Rgb {
        self.lights.iter().map(|l| l.power()).sum()
    }
}
