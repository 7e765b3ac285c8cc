//! The report's five-term split of the rendering equation (its equation 12), one estimator per term. With
//! `E` the camera, `L` a light, `S` a vertex scattering through a Dirac lobe (perfect specular reflection or
//! refraction) and `N` one scattering through a lobe with a density (diffuse or glossy, [`Lobes::NON_DELTA`]):
//!
//! 1. emission seen directly or through chains of specular vertices: paths `E S* L`;
//! 2. direct light at the first vertex: `E N L`, by shadow rays to the lights, and at vertices with a glossy
//!    lobe also by the BSDF sample of term 3, the two combined by multiple importance sampling;
//! 3. indirect light by BSDF sampling ended by Russian roulette: `E N (S* N)+ ... L` and `E N (S* N)+ S+ L`;
//! 4. indirect specular and transmitted light, everything seen through specular vertices that reaches a
//!    non-delta one: `E S+ N ... L`;
//! 5. caustics at the first vertex from the photon map: `E N S+ L`.
//!
//! The report's diffuse vertices are the `N` vertices here: light sampling, indirect sampling and the photon
//! map serve every lobe with a density, diffuse or glossy, and the specular chains of terms 1, 4 and 5 follow
//! Dirac lobes only. Photons are stored on surfaces with a non-delta lobe and gathered through those lobes.
//!
//! The photon map serves every non-delta vertex. At the first one of a camera path (term 5, and term 4 for
//! the first one seen through specular surfaces) it answers with the full gather, the k nearest photons.
//! Behind it, where a k-nearest gather per vertex would cost more than the rest of the path, it answers
//! with a coarse one: few nearest photons within a wider radius over a thinned map (see
//! [`crate::photon::CausticMap::with_deep`]), whose blur the non-delta reflection nearer the camera hides. Tracing that light instead, by the
//! specular chain of the vertex's BSDF sample reaching an emitter, leaves fireflies wherever the light is
//! small (a cosine-sampled direction rarely passes through the glass to it); it remains for scenes
//! without a photon map and with `deep_caustics` set to `traced`.
//!
//! Each vertex is classified by the lobe that scatters there (a blend of diffuse and specular splits into
//! both), so every light path is counted by exactly one term and the five sum to the full solution. Light
//! reaching a non-delta vertex straight from an emitter (`x N L`, the direct light of that vertex: term 2 at
//! the first vertex, part of term 3 or 4 deeper) is counted by its shadow rays alone when the vertex is
//! purely diffuse, where light sampling is the better technique for every light the scenes have. At a
//! vertex with a glossy lobe, whose narrow lobe meets a small light rarely by a shadow ray, the BSDF sample
//! that starts the next level also counts the emitter it finds first (before any specular vertex), and the
//! two estimates are weighted by the power heuristic over `n` light samples and one BSDF sample (Veach's
//! thesis, section 9.2.4), so each such path still counts once, in the group of the vertex's direct light.
//! That BSDF sample is drawn whether or not the roulette or the bounce limit lets its level go on; when it
//! may not (or term 3 is not computed), it makes one segment for the emitter alone. Light through specular
//! chains is counted by the photon map (or, deeper, by the traced chains where it does not serve). Each
//! sub-estimator draws from its own random stream, so a term rendered alone is bit-identical to that term of
//! a full render.
//!
//! As stages: a primary walker follows the camera ray through specular vertices (terms 1 and 4 read its
//! chain) and, at a non-delta vertex, asks for the shadow rays of term 2 (or 4), looks up term 5 and starts
//! an indirect walker for term 3 (or 4). An indirect walker is one level of the recursion of term 3: a
//! BSDF-sampled direction and the specular chain behind it; at the non-delta vertex that ends the chain it
//! asks for that vertex's shadow rays and becomes the next level. A vertex with both non-delta and specular
//! lobes (a blend) continues both ways: the specular branch goes on as a new walker on a child stream.
//!
//! Work the scene cannot use is skipped (see [`crate::skip`]): the estimators of terms not asked for, with
//! the rays only they trace, and shadow rays from vertices without a non-delta lobe. `no_skip` forces both.

use super::FiveTermDesc;
use crate::accel::RayQuery;
use crate::bsdf::{Lobes, Transport};
use crate::color::Rgb;
use crate::integrator::nee::{found_emission, sample_light, FORCED_SHADOW};
use crate::light::LightContext;
use crate::photon::CausticLookup;
use crate::render::integrator::{Integrator, Shading, Walker, ROLE_MAIN};
use crate::sampler::SampleStream;
use crate::sampling::{power_heuristic, roulette_survival};
use crate::scene::render_scene::Intersection;
use crate::skip::{SkipKind, SkipSet};
use crate::transport::{SpecularChain, Vertex};
use glam::Vec3;
use std::sync::Arc;

/// Non-delta vertices after which throughput-based Russian roulette may end a path.
const NON_DELTA_RR_DEPTH: u32 = 3;

/// Random-stream tag of the specular branch of an indirect walker at a vertex with both kinds of lobe.
const SPECULAR_BRANCH: u64 = 0x5bec_b4a2;

/// Packet key of the shadow rays forced at specular vertices.
const ROLE_FORCED: u8 = 7;

/// Packet key of the walkers and shadow rays that serve output group `group` (the primary walker, which
/// serves several, is [`ROLE_MAIN`]).
fn role(group: usize) -> u8 {
    1 + group as u8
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

/// Where a walker is in the estimator.
#[derive(Clone, Copy, Debug)]
enum Stage {
    /// The camera ray and its specular chain; `vertex` counts the vertices reached.
    Primary { vertex: u64 },
    /// One level of term 3's recursion (term 4's below a specular chain), adding to output `group`;
    /// `depth` counts the non-delta vertices from the camera to where the level started. With
    /// `traced_caustics`, emission the level's specular chain reaches is that vertex's caustic light
    /// (otherwise the photon map gave it).
    Indirect { depth: u32, caustic_only: bool, traced_caustics: bool, group: u8 },
    /// The BSDF sample of a glossy vertex whose level does not go on: one segment, for the emitter it may
    /// find (see [`MisEmission`]).
    Hop,
}

/// The BSDF-sampling half of the direct light at a vertex with a glossy lobe: what an emitter found at the
/// end of the walker's first segment adds, weighted against the vertex's shadow rays.
#[derive(Clone, Copy, Debug)]
struct MisEmission {
    /// Output group of the vertex's direct light.
    group: u8,
    /// Throughput to the vertex times the sample's `f cos / pdf` (no roulette factor: the sample is always
    /// drawn).
    weight: Rgb,
    /// Solid-angle pdf of the sample.
    pdf: f32,
    /// The vertex.
    from: LightContext,
}

/// What the BSDF sample that starts a level of term 3 serves.
#[derive(Clone, Copy, Debug)]
struct Serves {
    /// Output group of the level, if it is computed.
    level: Option<usize>,
    /// Output group of the vertex's direct light, when the sample's emitter is weighted against its shadow
    /// rays (a glossy vertex).
    mis: Option<usize>,
    /// Emission the level's specular chain reaches is the vertex's caustic light (no photon map gave it).
    traced_caustics: bool,
}

impl Serves {
    /// At the first non-delta vertex, whose caustic light term 5 (or 4) gathers.
    fn first(level: Option<usize>, mis: Option<usize>) -> Self {
        Self { level, mis, traced_caustics: false }
    }
}

/// A five-term walker between two vertices.
#[derive(Clone, Debug)]
pub struct FiveTermState {
    stage: Stage,
    /// Primary: the sample's stream, from which each vertex takes its children. Indirect: the level's stream.
    rng: SampleStream,
    /// What the level's results are multiplied by (the throughput from the camera to where it started).
    weight: Rgb,
    /// The eta scale of `weight` (see [`roulette_survival`]).
    eta_scale: f32,
    /// The level's chain: the throughput since the level started (its first sample's weight included),
    /// with its eta scale, and the specular vertices so far.
    chain: SpecularChain,
    /// Set on the first segment of a level started at a glossy vertex.
    mis: Option<MisEmission>,
}

/// True when the direct light of `v` is estimated by light and BSDF sampling together.
fn direct_by_mis(v: &Vertex) -> bool {
    v.has(Lobes::GLOSSY)
}

/// Continues a chain through the specular lobes of `v` (see [`SpecularChain::step`]): the next query.
fn specular_step(v: &Vertex, rng: &mut SampleStream, chain: &mut SpecularChain) -> Option<RayQuery> {
    chain.step(v, rng, Transport::Radiance).map(|wi| RayQuery::new(v.spawn(wi), f32::INFINITY))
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

    /// Adds `value` to `group`, unless the group is a term computed only because its skip is off.
    fn add<S>(&self, out: &mut Shading<S>, group: usize, value: Rgb) {
        if self.asked(group as u8 + 1) {
            out.add(group, value);
        }
    }

    /// With [`SkipKind::SpecularShadowRays`] off, the shadow rays of a vertex without a non-delta lobe: their
    /// light meets the zero BSDF. They draw from a stream of their own, so the image is unchanged.
    fn forced_shadow_rays(&self, v: &Vertex, rng: &SampleStream, out: &mut Shading<FiveTermState>) {
        if self.no_skip.contains(SkipKind::SpecularShadowRays) {
            self.direct(v, &mut rng.child(FORCED_SHADOW), Rgb::ZERO, None, out);
        }
    }

    /// Term 2 at one vertex: `shadow_rays` light samples through the non-delta lobes, each adding
    /// `weight f L / (pdf n)` to `group` if its shadow ray arrives (nothing, if the term is computed only
    /// because its skip is off), times the power heuristic's weight against the BSDF sample at a vertex with
    /// a glossy lobe. With `group` `None` the rays are forced ones towards directions the non-delta lobes do
    /// not reflect, and add nothing.
    fn direct(
        &self,
        v: &Vertex,
        rng: &mut SampleStream,
        weight: Rgb,
        group: Option<usize>,
        out: &mut Shading<FiveTermState>,
    ) {
        let n = self.params.shadow_rays.max(1);
        for _ in 0..n {
            let f = |wi: Vec3| {
                let wi = v.frame.to_local(wi);
                v.bsdf.eval(&v.at, v.wo, wi, Lobes::NON_DELTA) * wi.z.abs()
            };
            if let Some((ls, f, shadow)) = sample_light(out.scene, &v.its, rng, f, group.is_none()) {
                match group {
                    Some(g) if self.asked(g as u8 + 1) => {
                        let mut li = f * ls.weight / n as f32;
                        if direct_by_mis(v) && !ls.delta {
                            let pdf = v.bsdf.pdf(&v.at, v.wo, v.frame.to_local(ls.wi), Lobes::NON_DELTA);
                            li *= power_heuristic(n as f32 * ls.pdf, pdf);
                        }
                        out.shadow(shadow, role(g), g, weight * li)
                    }
                    Some(g) => out.shadow(shadow, role(g), g, Rgb::ZERO),
                    None => {
                        debug_assert!(!(f.max_element() > 0.0), "a vertex without a non-delta lobe reflected light");
                        out.shadow(shadow, ROLE_FORCED, 0, Rgb::ZERO);
                    }
                }
            }
        }
    }

    fn caustic(&self, v: &Vertex) -> Rgb {
        self.caustics.as_ref().map_or(Rgb::ZERO, |c| c.radiance(&v.its, &v.frame, &v.at, v.wo, v.bsdf))
    }

    /// The first query of one level of term 3 at vertex `v` (light reflected at least once more through a
    /// non-delta lobe), adding to output group `serves.level`: a direction from the BSDF's own sampling of
    /// those lobes. `depth` counts the non-delta vertices of the path so far, `beta` is the throughput from
    /// the camera to `v` and `beta_eta` its eta scale; `None` when the path ends here.
    ///
    /// With `serves.mis`, `v` has a glossy lobe and its direct light, in that group, is weighted against this
    /// sample: the sample is then drawn even where the level ends (or, with no `level`, is not computed at
    /// all), and the walker makes at least the one segment that may find an emitter.
    fn indirect(
        &self,
        v: &Vertex,
        mut rng: SampleStream,
        depth: u32,
        beta: Rgb,
        beta_eta: f32,
        serves: Serves,
    ) -> Option<Walker<FiveTermState>> {
        let Serves { level, mis, traced_caustics } = serves;
        debug_assert!(level.is_some() || mis.is_some());
        // Termination: a fixed number of non-delta bounces, the report's fixed-probability roulette before
        // sampling, or roulette on the throughput after it. At the last allowed non-delta vertex only its
        // caustic light is still traced (no further non-delta vertex), unless the photon map supplied it
        // (at the first vertex, and behind it with `traced_caustics` false).
        let mut scale = 1.0;
        let mut caustic_only = false;
        let mut goes_on = level.is_some();
        let throughput_roulette = match (self.params.max_bounces, self.params.rr_termination) {
            (Some(n), _) => {
                if depth >= n {
                    if !traced_caustics {
                        mis?;
                        goes_on = false;
                    }
                    caustic_only = true;
                }
                false
            }
            (None, Some(p)) => {
                if rng.next_1d() < p {
                    mis?;
                    goes_on = false;
                }
                scale = 1.0 / (1.0 - p);
                false
            }
            (None, None) => depth >= NON_DELTA_RR_DEPTH,
        };
        let bs = v.bsdf.sample(&v.at, v.wo, rng.next_1d(), rng.next_2d(), Lobes::NON_DELTA, Transport::Radiance)?;
        let eta_scale = bs.eta * bs.eta;
        if throughput_roulette {
            // Continue with the probability of the throughput the path would carry on (pbrt-v4, 14.1.4).
            let q = roulette_survival(beta * bs.weight, beta_eta * eta_scale);
            if !(rng.next_1d() < q) {
                mis?;
                goes_on = false;
            }
            scale = 1.0 / q;
        }
        let stage = match level {
            Some(group) if goes_on => Stage::Indirect { depth, caustic_only, traced_caustics, group: group as u8 },
            _ => Stage::Hop,
        };
        let mis = mis.map(|g| MisEmission {
            group: g as u8,
            weight: beta * bs.weight,
            pdf: bs.pdf,
            from: v.its.light_context(),
        });
        let chain = SpecularChain::new(bs.weight * scale, eta_scale);
        let state = FiveTermState { stage, rng, weight: beta, eta_scale: beta_eta, chain, mis };
        let group = level.or(mis.map(|m| m.group as usize)).unwrap_or(0);
        Some(Walker { query: RayQuery::new(v.spawn(bs.wi), f32::INFINITY), role: role(group), state })
    }

    /// A vertex of the camera's chain.
    fn shade_primary(&self, w: &mut Walker<FiveTermState>, v: Vertex, out: &mut Shading<FiveTermState>) -> bool {
        let Stage::Primary { vertex } = w.state.stage else { return false };
        let s = &mut w.state;
        let (beta, beta_eta) = (s.chain.throughput, s.chain.eta_scale);
        let vr = s.rng.child(vertex);
        if v.has(Lobes::NON_DELTA) {
            if s.chain.vertices == 0 {
                if self.on(2) {
                    self.direct(&v, &mut vr.child(2), beta, Some(1), out);
                }
                if self.on(5) {
                    self.add(out, 4, beta * self.caustic(&v));
                }
                // Term 3's sample, which also carries term 2's BSDF half at a glossy vertex.
                let mis = (self.on(2) && direct_by_mis(&v)).then_some(1);
                if self.on(3) || mis.is_some() {
                    let serves = Serves::first(self.on(3).then_some(2), mis);
                    if let Some(next) = self.indirect(&v, vr.child(3), 1, beta, beta_eta, serves) {
                        out.spawn(next);
                    }
                }
            } else if self.on(4) {
                // Everything the non-delta vertex reflects: direct, caustic and indirect light.
                let mut r4 = vr.child(4);
                self.direct(&v, &mut r4, beta, Some(3), out);
                self.add(out, 3, beta * self.caustic(&v));
                let serves = Serves::first(Some(3), direct_by_mis(&v).then_some(3));
                if let Some(next) = self.indirect(&v, r4, 1, beta, beta_eta, serves) {
                    out.spawn(next);
                }
            }
        } else {
            self.forced_shadow_rays(&v, &vr, out);
        }
        if !(self.on(1) || self.on(4)) && s.chain.vertices == 0 {
            return false;
        }
        match specular_step(&v, &mut vr.child(1), &mut s.chain) {
            Some(query) => {
                w.query = query;
                s.stage = Stage::Primary { vertex: vertex + 1 };
                true
            }
            None => false,
        }
    }

    /// A vertex of one level of term 3's recursion.
    fn shade_indirect(&self, w: &mut Walker<FiveTermState>, v: Vertex, out: &mut Shading<FiveTermState>) -> bool {
        let Stage::Indirect { depth, caustic_only, group, .. } = w.state.stage else { return false };
        let group = group as usize;
        let s = &mut w.state;
        let (beta, beta_eta) = (s.weight * s.chain.throughput, s.eta_scale * s.chain.eta_scale);
        if v.has(Lobes::NON_DELTA) && !caustic_only {
            // The vertex reflects its direct light, its caustic light (from the photons where they serve it,
            // else through the specular chain of the next level's sample: see the module docs) and the next
            // level's.
            self.direct(&v, &mut s.rng, beta, Some(group), out);
            let deep = self.caustics.as_ref().and_then(|c| c.deep_radiance(&v.its, &v.frame, &v.at, v.wo, v.bsdf));
            if let Some(l) = deep {
                self.add(out, group, beta * l);
            }
            let branch = v.has(Lobes::SPECULAR).then(|| s.rng.child(SPECULAR_BRANCH));
            let mis = direct_by_mis(&v).then_some(group);
            let serves = Serves { level: Some(group), mis, traced_caustics: deep.is_none() };
            let next = self.indirect(&v, s.rng.clone(), depth + 1, beta, beta_eta, serves);
            let Some(rng) = branch else {
                // No Dirac lobe: this level ends and the walker becomes the next one.
                return match next {
                    Some(next) => {
                        *w = next;
                        true
                    }
                    None => false,
                };
            };
            if let Some(next) = next {
                out.spawn(next);
            }
            s.rng = rng;
        } else if !v.has(Lobes::NON_DELTA) {
            self.forced_shadow_rays(&v, &s.rng, out);
        }
        match specular_step(&v, &mut s.rng, &mut s.chain) {
            Some(query) => {
                w.query = query;
                true
            }
            None => false,
        }
    }
}

impl Integrator for FiveTerm {
    type State = FiveTermState;

    fn groups(&self) -> usize {
        5
    }

    fn start(&self, camera: RayQuery, rng: SampleStream) -> Walker<FiveTermState> {
        let state = FiveTermState {
            stage: Stage::Primary { vertex: 0 },
            rng,
            weight: Rgb::ONE,
            eta_scale: 1.0,
            chain: SpecularChain::new(Rgb::ONE, 1.0),
            mis: None,
        };
        Walker { query: camera, role: ROLE_MAIN, state }
    }

    fn shade(
        &self,
        w: &mut Walker<FiveTermState>,
        its: Option<Intersection>,
        out: &mut Shading<FiveTermState>,
    ) -> bool {
        // Emission the walker finds, on a surface or (the environment's) at infinity; at the end of a glossy
        // vertex's BSDF sample, its share of that vertex's direct light.
        let mis = w.state.mis.take();
        let (emitted, light_pdf) = found_emission(out.scene, its.as_ref(), w.query.ray.d, mis.map(|m| m.from));
        if let Some(m) = mis.filter(|_| emitted != Rgb::ZERO) {
            let n = self.params.shadow_rays.max(1) as f32;
            self.add(out, m.group as usize, m.weight * emitted * power_heuristic(m.pdf, n * light_pdf));
        }
        match w.state.stage {
            Stage::Primary { .. } if self.on(1) => self.add(out, 0, w.state.chain.throughput * emitted),
            // Caustics of deeper vertices (`x S+ L`) the photons do not serve are traced: see the module docs.
            Stage::Indirect { traced_caustics: true, group, .. } if w.state.chain.vertices > 0 => {
                self.add(out, group as usize, w.state.weight * (w.state.chain.throughput * emitted))
            }
            _ => {}
        }
        let Some(its) = its else { return false };
        let v = Vertex::new(out.scene, its, &w.query.ray);
        match w.state.stage {
            Stage::Primary { .. } => self.shade_primary(w, v, out),
            Stage::Indirect { .. } => self.shade_indirect(w, v, out),
            Stage::Hop => false,
        }
    }
}
