//! `blendbsdf`: Mitsuba 3's weighted mixture of two nested BSDFs (a float or float-texture `weight`, no
//! default).

use super::{Bsdf, BsdfSample, Lobes, ShadingPoint, Textured, Transport};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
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
    /// Weight of the second BSDF, in `[0, 1]` (a texture's values are clamped to it, as Mitsuba's are).
    pub weight: Textured<f32>,
    /// The two components.
    pub bsdfs: [Arc<dyn Bsdf>; 2],
}

impl Blend {
    /// `(1 - weight) first + weight second`.
    pub fn new(weight: impl Into<Textured<f32>>, first: Arc<dyn Bsdf>, second: Arc<dyn Bsdf>) -> Self {
        let weight = weight.into();
        debug_assert!(
            weight.constant().is_none_or(|w| (0.0..=1.0).contains(&w)),
            "blend weight {weight:?} outside [0, 1]"
        );
        Self { weight, bsdfs: [first, second] }
    }

    fn weights(&self, at: &ShadingPoint) -> [f32; 2] {
        let w = self.weight.eval(at.uv).clamp(0.0, 1.0);
        [1.0 - w, w]
    }

    /// Probability of sampling each component under `mask`, given the components' weights `w`.
    fn selection(&self, w: [f32; 2], mask: Lobes) -> [f32; 2] {
        let a = |i: usize| if self.bsdfs[i].lobes().intersects(mask) { w[i] } else { 0.0 };
        let (a0, a1) = (a(0), a(1));
        let sum = a0 + a1;
        if sum > 0.0 {
            [a0 / sum, a1 / sum]
        } else {
            [0.0, 0.0]
        }
    }

    /// `f` of the blend with the components weighted by `w`.
    fn eval_weighted(&self, w: [f32; 2], at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        w.iter().zip(&self.bsdfs).filter(|(w, _)| **w > 0.0).map(|(w, b)| *w * b.eval(at, wo, wi, mask)).sum()
    }

    /// The mixture pdf with the components selected with probabilities `p`.
    fn pdf_selected(&self, p: [f32; 2], at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        p.iter().zip(&self.bsdfs).filter(|(p, _)| **p > 0.0).map(|(p, b)| p * b.pdf(at, wo, wi, mask)).sum()
    }
}

impl Bsdf for Blend {
    fn lobes(&self) -> Lobes {
        // A textured weight may take any value: both components' lobes.
        let w = self.weight.constant().map_or([1.0; 2], |w| [1.0 - w, w]);
        let l = |i: usize| if w[i] > 0.0 { self.bsdfs[i].lobes() } else { Lobes::NONE };
        l(0) | l(1)
    }

    fn eval(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        self.eval_weighted(self.weights(at), at, wo, wi, mask)
    }

    fn pdf(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        self.pdf_selected(self.selection(self.weights(at), mask), at, wo, wi, mask)
    }

    fn sample(
        &self,
        at: &ShadingPoint,
        wo: Vec3,
        u_lobe: f32,
        u: Vec2,
        mask: Lobes,
        mode: Transport,
    ) -> Option<BsdfSample> {
        // The weight texture is evaluated once per sample.
        let w = self.weights(at);
        let p = self.selection(w, mask);
        let (i, u_lobe) = if u_lobe < p[0] {
            (0, u_lobe / p[0])
        } else if p[1] > 0.0 {
            (1, (u_lobe - p[0]) / p[1])
        } else {
            return None;
        };
        // Reuse the selection variable, kept inside [0, 1) against rounding.
        let u_lobe = u_lobe.clamp(0.0, 1.0 - f32::EPSILON / 2.0);
        let s = self.bsdfs[i].sample(at, wo, u_lobe, u, mask, mode)?;
        let sample = if s.lobe.intersects(Lobes::SPECULAR) {
            BsdfSample { weight: s.weight * (w[i] / p[i]), pdf: p[i] * s.pdf, ..s }
        } else {
            let pdf = self.pdf_selected(p, at, wo, s.wi, mask);
            if pdf <= 0.0 {
                return None;
            }
            BsdfSample { weight: self.eval_weighted(w, at, wo, s.wi, mask) * (s.wi.z.abs() / pdf), pdf, ..s }
        };
        (sample.weight.is_finite() && sample.weight.min_element() >= 0.0).then_some(sample)
    }

    fn diffuse_constant(&self, at: &ShadingPoint, wo: Vec3) -> Option<Rgb> {
        let w = self.weights(at);
        let mut sum = Rgb::ZERO;
        for (w, b) in w.iter().zip(&self.bsdfs).filter(|(w, _)| **w > 0.0) {
            if b.lobes().intersects(Lobes::NON_DELTA) {
                sum += *w * b.diffuse_constant(at, wo)?;
            }
        }
        Some(sum)
    }
}

/// Reads a `<bsdf type="blendbsdf">` and its two nested BSDFs.
pub(crate) fn build<'a, 'i>(p: &Props<'_, 'a, 'i>, nested: &mut super::Nested<'_, 'a, 'i>) -> Result<Arc<dyn Bsdf>> {
    if p.given("weight").is_none() {
        return Err(p.ctx.err(p.node, "blendbsdf needs a `weight`: a <float> in [0, 1] or a texture"));
    }
    let weight = p.texture_float("weight", 0.5, super::unit, "in [0, 1]")?;
    let inner = p.objects("bsdf");
    let [a, b] = inner.as_slice() else {
        return Err(p.ctx.err(p.node, format!("blendbsdf needs exactly two nested BSDFs, found {}", inner.len())));
    };
    let (a, b) = (nested(*a)?, nested(*b)?);
    p.finish(&["weight"])?;
    Ok(Arc::new(Blend::new(weight, a, b)))
}
