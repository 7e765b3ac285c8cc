//! Unbiased path tracing with next-event estimation and multiple importance sampling (Veach's thesis,
//! chapter 9), with Mitsuba 3's `max_depth` / `rr_depth` meaning: the reference for the five-term split.
//! Vertices without a diffuse lobe trace no shadow ray (their BSDF is zero for any light direction).

use super::direct::{light_pdf, sample_light, FORCED_SHADOW};
use super::{Integrator, Tracer};
use crate::bsdf::{Bsdf, Lobes, Transport};
use crate::geometry::{Frame, Ray};
use crate::sampler::SampleStream;
use crate::sampling::power_heuristic;
use crate::scene::desc::Rgb;
use crate::scene::render_scene::Intersection;
use crate::skip::{SkipKind, SkipSet};
use glam::Vec3;

/// Mitsuba's `path` integrator.
#[derive(Clone, Debug)]
pub struct PathTracer {
    /// Longest path in segments, -1 for unlimited (1: only emitters seen directly; 2: direct light).
    pub max_depth: i32,
    /// Depth from which Russian roulette may end paths.
    pub rr_depth: i32,
    /// Skips turned off: [`SkipKind::SpecularShadowRays`] traces shadow rays from specular vertices too.
    pub no_skip: SkipSet,
}

impl PathTracer {
    /// Mitsuba's `path` with `max_depth` and `rr_depth`, skipping all it can.
    pub fn new(max_depth: i32, rr_depth: i32) -> Self {
        Self { max_depth, rr_depth, no_skip: SkipSet::NONE }
    }

    /// Next-event estimation at one vertex, weighted against BSDF sampling and scaled by `throughput`;
    /// `None` when no light sample arrives or the BSDF is zero for it.
    fn nee(
        tracer: &mut Tracer,
        v: (&Intersection, &Frame, Vec3, &dyn Bsdf),
        throughput: Rgb,
        rng: &mut SampleStream,
        force: bool,
    ) -> Option<Rgb> {
        let (its, frame, wo, bsdf) = v;
        let (ls, f) = sample_light(tracer, its, rng, |wi| bsdf.eval(wo, frame.to_local(wi), Lobes::ALL), force)?;
        let wi = frame.to_local(ls.wi);
        let mis = if ls.delta { 1.0 } else { power_heuristic(ls.pdf, bsdf.pdf(wo, wi, Lobes::ALL)) };
        Some(throughput * f * wi.z.abs() * ls.weight * mis)
    }
}

impl Integrator for PathTracer {
    fn groups(&self) -> usize {
        1
    }

    fn sample(&self, tracer: &mut Tracer, ray: Ray, t_max: f32, rng: &mut SampleStream, out: &mut [Rgb]) {
        let scene = tracer.scene;
        let max_depth = if self.max_depth < 0 { u32::MAX } else { self.max_depth as u32 };
        let (mut ray, mut t_max) = (ray, t_max);
        let mut throughput = Rgb::ONE;
        let mut result = Rgb::ZERO;
        let (mut prev_pdf, mut prev_delta, mut prev_p) = (1.0f32, true, Vec3::ZERO);
        let mut depth = 0u32;
        while depth < max_depth {
            let Some(its) = tracer.intersect(&ray, t_max) else { break };
            t_max = f32::INFINITY;
            let wo_world = -ray.d;
            // Emission found by BSDF sampling, weighted against light sampling.
            let le = scene.emitted(&its, wo_world);
            if le != Rgb::ZERO {
                let mis = if depth == 0 || prev_delta {
                    1.0
                } else {
                    power_heuristic(prev_pdf, light_pdf(tracer, &its, prev_p))
                };
                result += throughput * mis * le;
            }
            if depth + 1 >= max_depth {
                break;
            }
            let bsdf = scene.bsdf(&its);
            let frame = its.sp.frame();
            let wo = frame.to_local(wo_world);
            // Next-event estimation; forced at a vertex without a diffuse lobe, it meets the zero BSDF on a
            // stream of its own.
            let vertex = (&its, &frame, wo, bsdf);
            if bsdf.lobes().intersects(Lobes::DIFFUSE) {
                if let Some(l) = Self::nee(tracer, vertex, throughput, rng, false) {
                    result += l;
                }
            } else if self.no_skip.contains(SkipKind::SpecularShadowRays) {
                let zero = Self::nee(tracer, vertex, throughput, &mut rng.child(FORCED_SHADOW), true);
                debug_assert!(
                    zero.is_none_or(|l| !(l.max_element() > 0.0)),
                    "a vertex without a diffuse lobe reflected direct light"
                );
            }
            // BSDF sampling.
            let Some(bs) = bsdf.sample(wo, rng.next_1d(), rng.next_2d(), Lobes::ALL, Transport::Radiance) else {
                break;
            };
            throughput *= bs.weight;
            prev_delta = bs.lobe.intersects(Lobes::SPECULAR);
            prev_pdf = bs.pdf;
            prev_p = its.sp.p;
            ray = its.sp.spawn(frame.to_world(bs.wi));
            depth += 1;
            // Russian roulette (Mitsuba 3's rule, without its eta^2 factor).
            if depth as i32 >= self.rr_depth {
                let q = throughput.max_element().min(0.95);
                if !(rng.next_1d() < q) {
                    break;
                }
                throughput /= q;
            }
            if throughput == Rgb::ZERO {
                break;
            }
        }
        out[0] = result;
    }
}
