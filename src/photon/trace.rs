//! The caustic photon pass: photons leave the lights in proportion to their flux, are kept only when
//! their first hit is specular, follow specular bounces and are stored at the non-delta (diffuse or glossy)
//! vertices after that (paths `L S+ N`, the report's caustic term; Jensen 1996).
//!
//! Storage rule: at every vertex with a non-delta lobe after at least one specular bounce the photon is
//! stored with its full flux (the lookup's BSDF then applies a blend's weight), and wherever the
//! surface has a specular lobe the photon also continues through it, sampled with the specular mask (the
//! sample's weight carries a blend's specular weight and the Schlick choice). Both branches count disjoint
//! light paths, so nothing is counted twice.

use super::emit::{Casters, ConeScratch};
use super::CausticParams;
use super::{Photon, PhotonMap};
use crate::bsdf::{Lobes, Transport};
use crate::color::Rgb;
use crate::geometry::Ray;
use crate::sampler::SampleStream;
use crate::scene::render_scene::RenderScene;
use crate::transport::{SpecularChain, Vertex};
use glam::DVec3;
use rayon::prelude::*;
use std::fmt;
use std::time::{Duration, Instant};

/// Random-stream domain of the caustic photons.
pub const DOMAIN_CAUSTIC: u64 = 0xca05_71c0;

/// Photons per parallel work item.
const CHUNK: u64 = 4096;

/// Light-to-caster rays per caster for the reachability test.
pub const REACH_TRIES: u32 = 64;

/// Result of one photon pass.
#[derive(Clone, Debug, Default)]
pub struct CausticPass {
    /// The photon map.
    pub map: PhotonMap,
    /// Photons emitted (the N that divides the flux).
    pub emitted: u64,
    /// Photons stored.
    pub stored: u64,
    /// Emitted photons that stored nothing.
    pub wasted: u64,
    /// Sum of the emitted photons' flux.
    pub emitted_flux: Rgb,
    /// Wall time of the pass.
    pub time: Duration,
}

/// Why a scene builds no caustic photon map.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Skip {
    /// No term rendered reads the photons (see [`CausticParams::needed`]).
    TermOff,
    /// The photon count is zero.
    NoPhotons,
    /// The scene has no light with positive power.
    NoLight,
    /// No surface has a specular or refractive lobe.
    NoSpecular,
    /// No specular surface is reached directly by a light (see [`Casters::reachable`]).
    Unreachable,
}

impl Skip {
    /// Why, in a few words.
    pub fn reason(self) -> &'static str {
        match self {
            Skip::TermOff => "no term rendered reads photons",
            Skip::NoPhotons => "zero caustic photons requested",
            Skip::NoLight => "no light",
            Skip::NoSpecular => "no specular or refractive surface",
            Skip::Unreachable => "no specular surface is reached by a light",
        }
    }
}

impl fmt::Display for Skip {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "skipped: {}", self.reason())
    }
}

/// Options of [`trace_photons_with`].
#[doc(hidden)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TraceOptions {
    /// Also store photons at the first hit (direct light), for tests of the density estimate.
    pub store_direct: bool,
    /// Aim the emission at the casters instead of the whole cosine lobe.
    pub aim: bool,
}

impl Default for TraceOptions {
    fn default() -> Self {
        Self { store_direct: false, aim: true }
    }
}

/// Decides whether the scene needs caustic photons and finds the casters to aim at.
pub fn plan(scene: &RenderScene, params: &CausticParams, seed: u64) -> Result<Casters, Skip> {
    plan_with(scene, params, seed, false).map(|(casters, _)| casters)
}

/// [`plan`], or with `force` the photon pass even where the scene needs none (`--no-skip photons`): for
/// unused terms, to every specular surface whether a light reaches it or not, and without any caster over
/// the whole emission lobe. Zero photons and no light still skip: there is nothing to trace.
///
/// Returns the casters and whether to aim at them (see [`TraceOptions::aim`]).
pub fn plan_with(scene: &RenderScene, params: &CausticParams, seed: u64, force: bool) -> Result<(Casters, bool), Skip> {
    if !params.needed && !force {
        return Err(Skip::TermOff);
    }
    if params.caustic_photons == 0 {
        return Err(Skip::NoPhotons);
    }
    if scene.lights.is_empty() {
        return Err(Skip::NoLight);
    }
    let all = Casters::all(scene);
    if all.shapes.is_empty() {
        return if force { Ok((all, false)) } else { Err(Skip::NoSpecular) };
    }
    let casters = all.clone().reachable(scene, REACH_TRIES, seed);
    if casters.is_empty() {
        return if force { Ok((all, true)) } else { Err(Skip::Unreachable) };
    }
    Ok((casters, true))
}

/// One caustic photon pass of `params.caustic_photons` photons for render pass `pass`; an empty pass when
/// [`plan`] skips the scene.
pub fn trace_caustic_photons(scene: &RenderScene, params: &CausticParams, pass: u32, seed: u64) -> CausticPass {
    let start = Instant::now();
    let Ok(casters) = plan(scene, params, seed) else { return CausticPass::default() };
    let mut out =
        trace_photons_with(scene, &casters, params.caustic_photons as u64, pass, seed, TraceOptions::default());
    out.time = start.elapsed();
    out
}

/// Traces `n` photons aimed at `casters` (or not, per `opts`); deterministic for a given seed and pass on
/// any number of threads.
#[doc(hidden)]
pub fn trace_photons_with(
    scene: &RenderScene,
    casters: &Casters,
    n: u64,
    pass: u32,
    seed: u64,
    opts: TraceOptions,
) -> CausticPass {
    let start = Instant::now();
    let chunks: Vec<_> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let mut photons = Vec::new();
            let mut scratch = ConeScratch::default();
            let (mut wasted, mut flux) = (0u64, DVec3::ZERO);
            for i in c * CHUNK..((c + 1) * CHUNK).min(n) {
                let mut rng = SampleStream::for_domain(seed, DOMAIN_CAUSTIC, pass as u64, i);
                let before = photons.len();
                flux += trace_one(scene, casters, n, &mut rng, opts, &mut scratch, &mut photons).as_dvec3();
                wasted += (photons.len() == before) as u64;
            }
            (photons, wasted, flux)
        })
        .collect();
    let mut all = Vec::with_capacity(chunks.iter().map(|c| c.0.len()).sum());
    let (mut wasted, mut flux) = (0, DVec3::ZERO);
    for (p, w, f) in chunks {
        all.extend(p);
        wasted += w;
        flux += f;
    }
    let map = PhotonMap::build(all);
    CausticPass {
        stored: map.len() as u64,
        map,
        emitted: n,
        wasted,
        emitted_flux: flux.as_vec3(),
        time: start.elapsed(),
    }
}

/// Emits and traces one photon into `out`; returns its emitted flux.
fn trace_one(
    scene: &RenderScene,
    casters: &Casters,
    n: u64,
    rng: &mut SampleStream,
    opts: TraceOptions,
    scratch: &mut ConeScratch,
    out: &mut Vec<Photon>,
) -> Rgb {
    let Some((li, pmf, u_pick)) = scene.lights.pick(rng.next_1d()) else { return Rgb::ZERO };
    let light = scene.lights.get(li);
    let emission = if opts.aim {
        casters.sample_emission(scene, light, u_pick, rng, scratch)
    } else {
        let (u_pos, u_dir) = (rng.next_2d(), rng.next_2d());
        Some(light.sample_emission(&scene.geometry, u_pick, u_pos, u_dir))
    };
    let Some(es) = emission else { return Rgb::ZERO };
    let flux0 = es.flux(pmf, n);
    if !flux0.is_finite() || flux0.max_element() <= 0.0 {
        return Rgb::ZERO;
    }
    let mut ray = Ray::new(es.ray_origin(), es.d);
    // The photon's share of `flux0`. Photons carry importance, whose weights refraction does not scale by
    // `1 / eta^2` (the BSDFs' `Transport::Importance`, Veach 1997, section 5.2), so the chain's eta scale
    // stays 1 and its roulette tests the throughput as it is, as pbrt-v4's photon pass does
    // (`SPPMIntegrator::Render`: the roulette on the ratio of `beta` after and before the bounce, no
    // `etaScale`).
    let mut chain = SpecularChain::new(Rgb::ONE, 1.0);
    while let Some(its) = scene.intersect(&ray, f32::INFINITY) {
        let v = Vertex::new(scene, its, &ray);
        let store = v.has(Lobes::NON_DELTA) && (chain.vertices > 0 || opts.store_direct);
        if !(store || v.has(Lobes::SPECULAR)) {
            break;
        }
        // A surface whose f is zero for every direction on the photon's side (the Cornell box's black
        // light) would only crowd the k nearest photons of the surfaces around it: the gather there
        // multiplies it by that zero.
        if store && v.bsdf.diffuse_constant(&v.at, v.wo) != Some(Rgb::ZERO) {
            out.push(Photon::new(v.its.sp.p, -ray.d, v.its.sp.ng, flux0 * chain.throughput));
        }
        let Some(wi) = chain.step(&v, rng, Transport::Importance) else { break };
        ray = v.its.sp.spawn(v.frame.to_world(wi).normalize_or_zero());
    }
    flux0
}
