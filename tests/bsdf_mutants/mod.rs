//! Deliberately broken BSDFs for the mutation checks: each wraps a correct BSDF through the public [`Bsdf`]
//! trait and breaks one promise of it, so that each statistical family (chi-square of the sampling,
//! `weight == f |cos| / pdf`, the furnace) can be shown to reject the bug it names.
#![allow(dead_code)]

use caustic::bsdf::{Bsdf, BsdfSample, Lobes, ShadingPoint, Transport};
use caustic::color::Rgb;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// One way of breaking a BSDF.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mutation {
    /// `eval` and the sampled weight scaled by the factor (0.95: 5% of the energy lost); the sampling and
    /// `weight == f |cos| / pdf` stay right, so only the furnace can see it.
    Energy(f32),
    /// `pdf` (and the sample's `pdf`) reported times the factor; directions and weights unchanged.
    Pdf(f32),
    /// The sampled weight scaled by the factor, `eval` and `pdf` unchanged: a weight that disagrees with
    /// `f |cos| / pdf`.
    Weight(f32),
    /// Directions drawn from a slightly wrong distribution: the first direction variate `u.x` replaced by
    /// `u.x^(1 + e)` before the wrapped sampler sees it, while `pdf` still reports the wrapped BSDF's density
    /// (and the weight is the wrapped BSDF's, so `weight == f |cos| / pdf` holds at each sample).
    Warp(f32),
}

/// A correct BSDF broken by one [`Mutation`].
#[derive(Debug)]
pub struct Mutant {
    /// The correct BSDF.
    pub inner: Arc<dyn Bsdf>,
    /// What is broken.
    pub mutation: Mutation,
}

impl Mutant {
    /// `inner` broken by `mutation`.
    pub fn new(inner: Arc<dyn Bsdf>, mutation: Mutation) -> Self {
        Self { inner, mutation }
    }
}

impl Bsdf for Mutant {
    fn lobes(&self) -> Lobes {
        self.inner.lobes()
    }

    fn eval(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        let f = self.inner.eval(at, wo, wi, mask);
        match self.mutation {
            Mutation::Energy(s) => f * s,
            _ => f,
        }
    }

    fn pdf(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        let p = self.inner.pdf(at, wo, wi, mask);
        match self.mutation {
            Mutation::Pdf(s) => p * s,
            _ => p,
        }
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
        let u = match self.mutation {
            Mutation::Warp(e) => Vec2::new(u.x.powf(1.0 + e), u.y),
            _ => u,
        };
        let mut s = self.inner.sample(at, wo, u_lobe, u, mask, mode)?;
        match self.mutation {
            Mutation::Energy(k) | Mutation::Weight(k) => s.weight *= k,
            Mutation::Pdf(k) => s.pdf *= k,
            Mutation::Warp(_) => {}
        }
        Some(s)
    }
}
