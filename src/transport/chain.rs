//! One step of a chain of specular vertices (perfect reflection or refraction): the camera chains of the
//! five-term integrator and the photons' paths from the lights to the surfaces they are stored on.

use super::Vertex;
use crate::bsdf::{Lobes, Transport};
use crate::color::Rgb;
use crate::sampler::SampleStream;
use crate::sampling::roulette_survival;
use glam::Vec3;

/// Specular vertices after which Russian roulette may end a chain.
pub const SPECULAR_RR_DEPTH: u32 = 8;

/// A chain in progress: what it carries and how far it got.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpecularChain {
    /// Throughput since the chain started (what it started with times each vertex's sample weight and
    /// roulette factor).
    pub throughput: Rgb,
    /// The product of the squared relative indices that scaled `throughput` (see
    /// [`crate::sampling::roulette_survival`]); it stays 1 in [`Transport::Importance`], whose weights
    /// refraction does not scale.
    pub eta_scale: f32,
    /// Specular vertices passed.
    pub vertices: u32,
}

impl SpecularChain {
    /// A chain starting with `throughput`, already scaled by `eta_scale`.
    pub fn new(throughput: Rgb, eta_scale: f32) -> Self {
        Self { throughput, eta_scale, vertices: 0 }
    }

    /// Continues the chain through the specular lobes of `v`, carrying `mode`: samples them (one 1D and one
    /// 2D draw from `rng`) and, past [`SPECULAR_RR_DEPTH`] vertices, plays Russian roulette (one more 1D
    /// draw; survivors are divided by the survival probability). Returns the sampled direction (local frame),
    /// or `None` where the chain ends: no specular lobe, no sample, roulette, or a throughput that is not
    /// positive.
    pub fn step(&mut self, v: &Vertex, rng: &mut SampleStream, mode: Transport) -> Option<Vec3> {
        if !v.has(Lobes::SPECULAR) {
            return None;
        }
        let bs = v.bsdf.sample(&v.at, v.wo, rng.next_1d(), rng.next_2d(), Lobes::SPECULAR, mode)?;
        self.throughput *= bs.weight;
        if mode == Transport::Radiance {
            self.eta_scale *= bs.eta * bs.eta;
        }
        self.vertices += 1;
        if self.vertices > SPECULAR_RR_DEPTH {
            let q = roulette_survival(self.throughput, self.eta_scale);
            if !(rng.next_1d() < q) {
                return None;
            }
            self.throughput /= q;
        }
        (self.throughput.max_element() > 0.0 && !self.throughput.is_nan()).then_some(bs.wi)
    }
}
