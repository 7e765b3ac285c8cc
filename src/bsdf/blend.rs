//! `blendbsdf`: Mitsuba 3's weighted mixture of two nested BSDFs (a float `weight`, no default).

use super::{Bsdf, BsdfSample, Lobes, Transport};
use crate::scene::desc::Rgb;
use crate::scene::props::Props;
use crate::scene::Result;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// `f = (1 - w) f0 + w f1`.
///
/// Sampling picks a component among those with a lobe in the mask, with probability proportional to its
/// weight (not to its albedo: a component's albedo under a mask is not known in closed form for every BSDF).
/// A non-delta sample gets the one-sample mixture pdf `sum_j p_j pdf_j` and the weight `f |cos| / pdf` of the
/// whole masked blend; a Dirac sample keeps the discrete probability `p_i pdf_i` and the weight
/// `w_i weight_i / p_i`, which is unbiased even when both components have a Dirac lobe in the same direction.
#[derive(Debug)]
pub struct Blend {
    /// Weight of the second BSDF, in `[0, 1]`.
    pub weight: f32,
    /// The two components.
    pub bsdfs: [Arc<dyn Bsdf>; 2],
}

impl Blend {
    /// `(1 - weight) first + weight second`.
    pub fn new(weight: f32, first: Arc<dyn Bsdf>, second: Arc<dyn Bsdf>) -> Self {
        debug_assert!((0.0..=1.0).contains(&weight), "blend weight {weight} outside [0, 1]");
        Self { weight, bsdfs: [first, second] }
    }

    fn weights(&self) -> [f32; 2] {
        [1.0 - self.weight, self.weight]
    }

    /// Probability of sampling each component under `mask`.
    fn selection(&self, mask: Lobes) -> [f32; 2] {
        let w = self.weights();
        let a = |i: usize| if self.bsdfs[i].lobes().intersects(mask) { w[i] } else { 0.0 };
        let (a0, a1) = (a(0), a(1));
        let sum = a0 + a1;
        if sum > 0.0 {
            [a0 / sum, a1 / sum]
        } else {
            [0.0, 0.0]
        }
    }
}

impl Bsdf for Blend {
    fn lobes(&self) -> Lobes {
        let w = self.weights();
        let l = |i: usize| if w[i] > 0.0 { self.bsdfs[i].lobes() } else { Lobes::NONE };
        l(0) | l(1)
    }

    fn eval(&self, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        let w = self.weights();
        w.iter().zip(&self.bsdfs).filter(|(w, _)| **w > 0.0).map(|(w, b)| *w * b.eval(wo, wi, mask)).sum()
    }

    fn pdf(&self, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        let p = self.selection(mask);
        p.iter().zip(&self.bsdfs).filter(|(p, _)| **p > 0.0).map(|(p, b)| p * b.pdf(wo, wi, mask)).sum()
    }

    fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2, mask: Lobes, mode: Transport) -> Option<BsdfSample> {
        let p = self.selection(mask);
        let (i, u_lobe) = if u_lobe < p[0] {
            (0, u_lobe / p[0])
        } else if p[1] > 0.0 {
            (1, (u_lobe - p[0]) / p[1])
        } else {
            return None;
        };
        // Reuse the selection variable, kept inside [0, 1) against rounding.
        let u_lobe = u_lobe.clamp(0.0, 1.0 - f32::EPSILON / 2.0);
        let s = self.bsdfs[i].sample(wo, u_lobe, u, mask, mode)?;
        let sample = if s.lobe.intersects(Lobes::SPECULAR) {
            BsdfSample { weight: s.weight * (self.weights()[i] / p[i]), pdf: p[i] * s.pdf, ..s }
        } else {
            let pdf = self.pdf(wo, s.wi, mask);
            if pdf <= 0.0 {
                return None;
            }
            BsdfSample { weight: self.eval(wo, s.wi, mask) * (s.wi.z.abs() / pdf), pdf, ..s }
        };
        (sample.weight.is_finite() && sample.weight.min_element() >= 0.0).then_some(sample)
    }

    fn diffuse_constant(&self, wo: Vec3) -> Option<Rgb> {
        let w = self.weights();
        let mut sum = Rgb::ZERO;
        for (w, b) in w.iter().zip(&self.bsdfs).filter(|(w, _)| **w > 0.0) {
            if b.lobes().intersects(Lobes::NON_DELTA) {
                sum += *w * b.diffuse_constant(wo)?;
            }
        }
        Some(sum)
    }
}

/// Reads a `<bsdf type="blendbsdf">` and its two nested BSDFs.
pub(crate) fn build<'a, 'i>(p: &Props<'_, 'a, 'i>, nested: &mut super::Nested<'_, 'a, 'i>) -> Result<Arc<dyn Bsdf>> {
    let Some((weight, wn)) = p.float("weight")? else {
        return Err(p.ctx.err(p.node, "blendbsdf needs <float name=\"weight\"> in [0, 1]"));
    };
    if !(0.0..=1.0).contains(&weight) {
        return Err(p.ctx.attr_err(wn, "value", format!("`weight` must be in [0, 1], found {weight}")));
    }
    let inner = p.objects("bsdf");
    let [a, b] = inner.as_slice() else {
        return Err(p.ctx.err(p.node, format!("blendbsdf needs exactly two nested BSDFs, found {}", inner.len())));
    };
    let (a, b) = (nested(*a)?, nested(*b)?);
    p.finish(&["weight"])?;
    Ok(Arc::new(Blend::new(weight, a, b)))
}
