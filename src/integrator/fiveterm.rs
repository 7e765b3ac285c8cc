//! The report's five-term split of the rendering equation (its equation 12), one estimator per term:
//!
//! 1. emission seen directly or through chains of specular vertices: paths `E S* L`;
//! 2. direct diffuse light by shadow rays at the first vertex: `E D L`;
//! 3. indirect diffuse light by cosine-weighted sampling ended by Russian roulette: `E D (S* D)+ ... L`
//!    and `E D (S* D)+ S+ L`;
//! 4. indirect specular and transmitted light, everything seen through specular vertices that reaches a
//!    diffuse one: `E S+ D ... L`;
//! 5. caustics at the first vertex from the photon map: `E D S+ L`.
//!
//! The photon map serves the first diffuse vertex of a camera path (term 5, and term 4 for the first diffuse
//! vertex seen through specular surfaces). Caustic light arriving at deeper diffuse vertices is part of the
//! indirect light of the vertex before them and is estimated by the specular chain of their diffuse sample
//! reaching an emitter: a photon lookup per deep vertex would cost more than the rest of the path and the
//! estimate there is blurred by two diffuse reflections anyway.
//!
//! Each vertex is classified by the lobe that scatters there (a blend of diffuse and specular splits into
//! both), so every light path is counted by exactly one term and the five sum to the full solution.
//! Emission found after a diffuse vertex is never added: direct light is counted by the shadow rays,
//! light through specular chains by the photon map. Each sub-estimator draws from its own random stream,
//! so a term rendered alone is bit-identical to that term of a full render.
//!
//! Work the scene cannot use is skipped (see [`crate::skip`]): the estimators of terms not asked for, with
//! the rays only they trace, and shadow rays from vertices without a diffuse lobe. `no_skip` forces both.

use super::direct::{sample_light, FORCED_SHADOW};
use super::{Integrator, Tracer};
use crate::bsdf::{Bsdf, Lobes, Transport};
use crate::geometry::{Frame, Ray};
use crate::sampler::SampleStream;
use crate::scene::desc::{FiveTermDesc, Rgb};
use crate::scene::render_scene::Intersection;
use crate::skip::{SkipKind, SkipSet};
use glam::Vec3;
use std::sync::Arc;

/// Specular vertices after which Russian roulette may end a specular chain.
const SPECULAR_RR_DEPTH: u32 = 8;

/// Diffuse vertices after which throughput-based Russian roulette may end a path.
const DIFFUSE_RR_DEPTH: u32 = 3;

/// Caustic radiance at a diffuse point (term 5), from a photon map.
pub trait CausticLookup: Send + Sync {
    /// Outgoing caustic radiance towards `wo` (local) at `its`, through the diffuse lobes of `bsdf`.
    fn radiance(&self, its: &Intersection, frame: &Frame, wo: Vec3, bsdf: &dyn Bsdf) -> Rgb;
}

/// The five-term integrator.
#[derive(Clone)]
pub struct FiveTerm {
    /// Parameters from the scene file and the command line.
    pub params: FiveTermDesc,
    /// The caustic photon map, when the scene has one.
    pub caustics: Option<Arc<dyn CausticLookup>>,
    /// Skips turned off: [`SkipKind::Terms`] computes all five terms (those not asked for are then zeroed),
    /// [`SkipKind::SpecularShadowRays`] traces shadow rays from specular vertices too.
    pub no_skip: SkipSet,
}

/// A scattering point: the intersection with its shading frame, outgoing direction and BSDF.
struct Vertex<'a> {
    its: Intersection,
    frame: Frame,
    /// Direction to the previous vertex, local frame.
    wo: Vec3,
    bsdf: &'a dyn Bsdf,
}

impl<'a> Vertex<'a> {
    fn new(tr: &Tracer<'a>, its: Intersection, ray: &Ray) -> Self {
        let frame = its.sp.frame();
        Self { its, frame, wo: frame.to_local(-ray.d), bsdf: tr.scene.bsdf(&its) }
    }

    fn has(&self, lobes: Lobes) -> bool {
        self.bsdf.lobes().intersects(lobes)
    }
}

impl FiveTerm {
    /// The integrator for `params` with the photon map `caustics`, skipping all it can.
    pub fn new(params: FiveTermDesc, caustics: Option<Arc<dyn CausticLookup>>) -> Self {
        Self { params, caustics, no_skip: SkipSet::NONE }
    }

    fn asked(&self, term: u8) -> bool {
        self.params.terms & (1 << (term - 1)) != 0
    }

    /// True when term `term` is computed.
    fn on(&self, term: u8) -> bool {
        self.asked(term) || self.no_skip.contains(SkipKind::Terms)
    }

    /// With [`SkipKind::SpecularShadowRays`] off, the shadow rays of a vertex without a diffuse lobe: their
    /// light meets the zero BSDF. They draw from a stream of their own, so the image is unchanged.
    fn forced_shadow_rays(&self, tr: &mut Tracer, v: &Vertex, rng: &SampleStream) {
        if self.no_skip.contains(SkipKind::SpecularShadowRays) {
            let zero = self.direct(tr, v, &mut rng.child(FORCED_SHADOW), true);
            debug_assert!(!(zero.max_element() > 0.0), "a vertex without a diffuse lobe reflected direct light");
        }
    }

    /// Term 2 at one vertex: `shadow_rays` light samples through the diffuse lobes; shadow rays towards
    /// directions those lobes do not reflect are traced only when `force` is set.
    fn direct(&self, tr: &mut Tracer, v: &Vertex, rng: &mut SampleStream, force: bool) -> Rgb {
        let n = self.params.shadow_rays.max(1);
        let mut sum = Rgb::ZERO;
        for _ in 0..n {
            let f = |wi: Vec3| {
                let wi = v.frame.to_local(wi);
                v.bsdf.eval(v.wo, wi, Lobes::DIFFUSE) * wi.z.abs()
            };
            if let Some((ls, f)) = sample_light(tr, &v.its, rng, f, force) {
                sum += f * ls.weight;
            }
        }
        sum / n as f32
    }

    fn caustic(&self, v: &Vertex) -> Rgb {
        self.caustics.as_ref().map_or(Rgb::ZERO, |c| c.radiance(&v.its, &v.frame, v.wo, v.bsdf))
    }

    /// Everything reflected by the diffuse lobes at a vertex: direct, caustic and indirect light. `beta` is
    /// the throughput from the camera to `v` (for Russian roulette only: the result does not include it).
    fn diffuse_reflected(&self, tr: &mut Tracer, v: &Vertex, rng: &mut SampleStream, depth: u32, beta: Rgb) -> Rgb {
        let caustic = if depth == 1 { self.caustic(v) } else { Rgb::ZERO };
        self.direct(tr, v, rng, false) + caustic + self.indirect(tr, v, rng, depth, beta)
    }

    /// Term 3 at one vertex: light that has been diffusely reflected at least once more, by a
    /// cosine-weighted direction (the diffuse BSDF's own sampling) and the specular chain behind it.
    /// `depth` counts the diffuse vertices on the path so far; `beta` is the throughput from the camera to `v`.
    fn indirect(&self, tr: &mut Tracer, v: &Vertex, rng: &mut SampleStream, depth: u32, beta: Rgb) -> Rgb {
        // Termination: a fixed number of diffuse bounces, the report's fixed-probability roulette before
        // sampling, or roulette on the throughput after it. At the last allowed diffuse vertex only its
        // caustic light is still traced (no further diffuse vertex), as the photon map supplies it at the
        // first one.
        let mut scale = 1.0;
        let mut caustic_only = false;
        let throughput_roulette = match (self.params.max_bounces, self.params.rr_termination) {
            (Some(n), _) => {
                if depth >= n {
                    if depth < 2 {
                        return Rgb::ZERO;
                    }
                    caustic_only = true;
                }
                false
            }
            (None, Some(p)) => {
                if rng.next_1d() < p {
                    return Rgb::ZERO;
                }
                scale = 1.0 / (1.0 - p);
                false
            }
            (None, None) => depth >= DIFFUSE_RR_DEPTH,
        };
        let Some(bs) = v.bsdf.sample(v.wo, rng.next_1d(), rng.next_2d(), Lobes::DIFFUSE, Transport::Radiance) else {
            return Rgb::ZERO;
        };
        if throughput_roulette {
            // Continue with the probability of the throughput the path would carry on (pbrt-v4, 14.1.4).
            let q = (beta * bs.weight).max_element().min(0.95);
            if !(rng.next_1d() < q) {
                return Rgb::ZERO;
            }
            scale = 1.0 / q;
        }
        let mut throughput = bs.weight * scale;
        let mut ray = v.its.sp.spawn(v.frame.to_world(bs.wi));
        let mut result = Rgb::ZERO;
        let mut specular = 0;
        while let Some(its) = tr.intersect(&ray, f32::INFINITY) {
            // Caustics of deeper vertices (`x S+ L`) are traced, not looked up: see the module docs.
            if depth >= 2 && specular > 0 {
                result += throughput * tr.scene.emitted(&its, -ray.d);
            }
            let y = Vertex::new(tr, its, &ray);
            if y.has(Lobes::DIFFUSE) && !caustic_only {
                result += throughput * self.diffuse_reflected(tr, &y, rng, depth + 1, beta * throughput);
            } else if !y.has(Lobes::DIFFUSE) {
                self.forced_shadow_rays(tr, &y, rng);
            }
            match self.specular_step(&y, rng, &mut throughput, &mut specular) {
                Some(r) => ray = r,
                None => break,
            }
        }
        result
    }

    /// Continues a path through the specular lobes of a vertex, with Russian roulette on long chains.
    fn specular_step(&self, v: &Vertex, rng: &mut SampleStream, throughput: &mut Rgb, count: &mut u32) -> Option<Ray> {
        if !v.has(Lobes::SPECULAR) {
            return None;
        }
        let bs = v.bsdf.sample(v.wo, rng.next_1d(), rng.next_2d(), Lobes::SPECULAR, Transport::Radiance)?;
        *throughput *= bs.weight;
        *count += 1;
        if *count > SPECULAR_RR_DEPTH {
            let q = throughput.max_element().min(0.95);
            if !(rng.next_1d() < q) {
                return None;
            }
            *throughput /= q;
        }
        (*throughput != Rgb::ZERO).then(|| v.its.sp.spawn(v.frame.to_world(bs.wi)))
    }
}

impl Integrator for FiveTerm {
    fn groups(&self) -> usize {
        5
    }

    fn sample(&self, tr: &mut Tracer, ray: Ray, t_max: f32, rng: &mut SampleStream, out: &mut [Rgb]) {
        let (mut ray, mut t_max) = (ray, t_max);
        let mut throughput = Rgb::ONE;
        let mut specular = 0u32;
        let need_chain = self.on(1) || self.on(4);
        for vertex in 0u64.. {
            let Some(its) = tr.intersect(&ray, t_max) else { break };
            t_max = f32::INFINITY;
            if self.on(1) {
                out[0] += throughput * tr.scene.emitted(&its, -ray.d);
            }
            let v = Vertex::new(tr, its, &ray);
            let vr = rng.child(vertex);
            if v.has(Lobes::DIFFUSE) {
                if specular == 0 {
                    if self.on(2) {
                        out[1] += throughput * self.direct(tr, &v, &mut vr.child(2), false);
                    }
                    if self.on(5) {
                        out[4] += throughput * self.caustic(&v);
                    }
                    if self.on(3) {
                        out[2] += throughput * self.indirect(tr, &v, &mut vr.child(3), 1, throughput);
                    }
                } else if self.on(4) {
                    out[3] += throughput * self.diffuse_reflected(tr, &v, &mut vr.child(4), 1, throughput);
                }
            } else {
                self.forced_shadow_rays(tr, &v, &vr);
            }
            if !need_chain && specular == 0 {
                break;
            }
            match self.specular_step(&v, &mut vr.child(1), &mut throughput, &mut specular) {
                Some(r) => ray = r,
                None => break,
            }
        }
        // Terms computed only because the skip was turned off are not part of the image.
        if self.no_skip.contains(SkipKind::Terms) {
            for term in (1..=5).filter(|&t| !self.asked(t)) {
                out[term as usize - 1] = Rgb::ZERO;
            }
        }
    }
}
