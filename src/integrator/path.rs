//! Unbiased path tracing with next-event estimation and multiple importance sampling (Veach's thesis,
//! chapter 9), with Mitsuba 3's `max_depth` / `rr_depth` meaning: the reference for the five-term split.
//! Vertices without a non-delta (diffuse or glossy) lobe trace no shadow ray (their BSDF is zero for any light
//! direction).

use super::nee::{found_emission, sample_light, FORCED_SHADOW};
use super::params::{IntParam, Overrides};
use super::{
    params, params_mut, Integrator, IntegratorPlugin, Nested, RenderJob, Rendering, Shading, Walker, ROLE_MAIN,
};
use crate::accel::RayQuery;
use crate::bsdf::{Lobes, Transport};
use crate::color::Rgb;
use crate::light::LightContext;
use crate::plugin::{Props, Result};
use crate::sampler::SampleStream;
use crate::sampling::{power_heuristic, roulette_survival};
use crate::scene::desc::{IntegratorDesc, IntegratorParams};
use crate::scene::render_scene::Intersection;
use crate::skip::{SkipKind, SkipSet};
use crate::transport::Vertex;
use glam::Vec3;
use std::sync::Arc;

/// The parameters of Mitsuba 3's `path` (path.cpp), which also reads `volpath` and `volpathmis`.
#[derive(Clone, Debug, PartialEq)]
pub struct PathParams {
    /// Longest path in segments; -1 is unlimited.
    pub max_depth: i32,
    /// Depth at which Russian roulette starts.
    pub rr_depth: i32,
    /// Emitters hit by camera rays are not seen (Mitsuba's `hide_emitters`).
    pub hide_emitters: bool,
}

impl Default for PathParams {
    /// Mitsuba 3's defaults: unlimited depth, roulette from depth 5, emitters visible.
    fn default() -> Self {
        Self { max_depth: -1, rr_depth: 5, hide_emitters: false }
    }
}

impl IntegratorParams for PathParams {
    const PLUGIN: &'static str = "path";
}

const MAX_DEPTH: IntParam = IntParam {
    name: "max_depth",
    lo: -1,
    hi: i32::MAX as i64,
    refusal: "--depth {v}: `max_depth` must be in [-1, 2147483647]",
};

/// Reads `<integrator type="path">` (or `volpath`, `volpathmis`).
pub(super) fn read<'a, 'i>(p: &Props<'_, 'a, 'i>, _nested: &mut Nested<'_, 'a, 'i>) -> Result<IntegratorDesc> {
    let d = PathParams::default();
    let max_depth = MAX_DEPTH.read(p, d.max_depth as i64)? as i32;
    let rr_depth = p.int_in("rr_depth", d.rr_depth as i64, 1, i32::MAX as i64)? as i32;
    let hide_emitters = p.bool_or("hide_emitters", d.hide_emitters)?;
    p.finish(&["max_depth", "rr_depth", "hide_emitters"])?;
    Ok(PathParams { max_depth, rr_depth, hide_emitters }.into())
}

/// What renders with [`PathParams`].
pub(super) struct Plugin;

/// The row of `super::PLUGINS`.
pub(super) const PLUGIN: Plugin = Plugin;

impl IntegratorPlugin for Plugin {
    fn apply(&self, desc: &mut IntegratorDesc, o: &Overrides) -> std::result::Result<(), String> {
        if o.terms.is_some() || o.rr.is_some() || o.photons.is_some() || o.deep_caustics.is_some() {
            return Err("--terms, --rr, --photons and --deep-caustics apply to the fiveterm integrator only".into());
        }
        let p = params_mut::<PathParams>(desc);
        if let Some(d) = o.depth {
            p.max_depth = MAX_DEPTH.check(d as i64)? as i32;
        }
        Ok(())
    }

    fn rays_per_sample(&self, _desc: &IntegratorDesc) -> u64 {
        // About three segments of a closest-hit and a shadow ray each.
        6
    }

    fn render(&self, desc: &IntegratorDesc, job: &RenderJob) -> Rendering {
        let it = Arc::new(PathTracer { params: params::<PathParams>(desc).clone(), no_skip: job.no_skip });
        Rendering::without_photons(crate::render::render(job.scene, &mut |_| it.clone(), job.opts, job.progress))
    }
}

/// Packet key of the shadow rays forced at specular vertices (`--no-skip specular-shadow`), apart from
/// the ones that count.
const ROLE_FORCED: u8 = 1;

/// Mitsuba's `path` integrator.
#[derive(Clone, Debug)]
pub struct PathTracer {
    /// Its parameters (a `max_depth` of 1 sees only emitters directly, 2 adds direct light).
    pub params: PathParams,
    /// Skips turned off: [`SkipKind::SpecularShadowRays`] traces shadow rays from specular vertices too.
    pub no_skip: SkipSet,
}

/// A path between two vertices.
#[derive(Clone, Debug)]
pub struct PathState {
    rng: SampleStream,
    throughput: Rgb,
    /// The product of the squared relative indices the path refracted through (Mitsuba's `eta^2`, pbrt-v4's
    /// `etaScale`).
    eta_scale: f32,
    /// Solid-angle pdf of the last BSDF sample, for weighting emission it finds against light sampling.
    prev_pdf: f32,
    /// The last vertex scattered through a Dirac lobe (or is the camera): emission found is not weighted.
    prev_delta: bool,
    /// The last vertex, as light sampling saw it there.
    prev: LightContext,
    /// Segments traced so far.
    depth: u32,
}

impl PathTracer {
    fn max_depth(&self) -> u32 {
        if self.params.max_depth < 0 {
            u32::MAX
        } else {
            self.params.max_depth as u32
        }
    }
}

impl Integrator for PathTracer {
    type State = PathState;

    fn groups(&self) -> usize {
        1
    }

    fn start(&self, camera: RayQuery, rng: SampleStream) -> Walker<PathState> {
        let state = PathState {
            rng,
            throughput: Rgb::ONE,
            eta_scale: 1.0,
            prev_pdf: 1.0,
            prev_delta: true,
            prev: LightContext::default(),
            depth: 0,
        };
        Walker { query: camera, role: ROLE_MAIN, state }
    }

    fn shade(&self, w: &mut Walker<PathState>, its: Option<Intersection>, out: &mut Shading<PathState>) -> bool {
        let scene = out.scene;
        let s = &mut w.state;
        // Emission found by BSDF sampling (on a surface or at infinity), weighted against light sampling.
        let mis_from = (s.depth > 0 && !s.prev_delta).then_some(s.prev);
        let (le, light_pdf) = found_emission(scene, its.as_ref(), w.query.ray.d, mis_from);
        if le != Rgb::ZERO && !(s.depth == 0 && self.params.hide_emitters) {
            let mis = if mis_from.is_some() { power_heuristic(s.prev_pdf, light_pdf) } else { 1.0 };
            out.add(0, s.throughput * mis * le);
        }
        let Some(its) = its else { return false };
        if s.depth + 1 >= self.max_depth() {
            return false;
        }
        let v = Vertex::new(scene, its, &w.query.ray);
        // Next-event estimation; forced at a vertex without a non-delta lobe, it meets the zero BSDF on a
        // stream of its own.
        let eval = |wi: Vec3| v.bsdf.eval(&v.at, v.wo, v.frame.to_local(wi), Lobes::ALL);
        if v.has(Lobes::NON_DELTA) {
            if let Some((ls, f, shadow)) = sample_light(scene, &v.its, &mut s.rng, eval, false) {
                let wi = v.frame.to_local(ls.wi);
                let mis = if ls.delta { 1.0 } else { power_heuristic(ls.pdf, v.bsdf.pdf(&v.at, v.wo, wi, Lobes::ALL)) };
                out.shadow(shadow, ROLE_MAIN, 0, s.throughput * f * wi.z.abs() * ls.weight * mis);
            }
        } else if self.no_skip.contains(SkipKind::SpecularShadowRays) {
            if let Some((_, f, shadow)) = sample_light(scene, &v.its, &mut s.rng.child(FORCED_SHADOW), eval, true) {
                debug_assert!(!(f.max_element() > 0.0), "a vertex without a non-delta lobe reflected direct light");
                out.shadow(shadow, ROLE_FORCED, 0, Rgb::ZERO);
            }
        }
        // BSDF sampling.
        let (u_lobe, u_dir) = (s.rng.next_1d(), s.rng.next_2d());
        let Some(bs) = v.bsdf.sample(&v.at, v.wo, u_lobe, u_dir, Lobes::ALL, Transport::Radiance) else {
            return false;
        };
        s.throughput *= bs.weight;
        s.prev_delta = bs.lobe.intersects(Lobes::SPECULAR);
        s.prev_pdf = bs.pdf;
        s.prev = v.its.light_context();
        w.query = RayQuery::new(v.spawn(bs.wi), f32::INFINITY);
        s.depth += 1;
        // Russian roulette on the throughput with the radiance scaling of refractions undone.
        s.eta_scale *= bs.eta * bs.eta;
        if s.depth as i32 >= self.params.rr_depth {
            let q = roulette_survival(s.throughput, s.eta_scale);
            if !(s.rng.next_1d() < q) {
                return false;
            }
            s.throughput /= q;
        }
        s.throughput != Rgb::ZERO
    }
}
