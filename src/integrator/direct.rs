//! Mitsuba 3's `direct` integrator: the light that reaches the first surface straight from an emitter,
//! estimated with `emitter_samples` light samples and `bsdf_samples` BSDF samples combined by the power
//! heuristic over the two sample counts (Veach's thesis, section 9.2.4, with `n_i p_i` in place of `p_i`).
//! Emitters seen by the camera ray count as they are (unless hidden).

use super::nee::{found_emission, sample_light};
use super::params::Overrides;
use super::{params, Integrator, IntegratorPlugin, Nested, RenderJob, Rendering, Shading, Walker, ROLE_MAIN};
use crate::accel::RayQuery;
use crate::bsdf::{Lobes, Transport};
use crate::color::Rgb;
use crate::light::LightContext;
use crate::plugin::{Props, Result};
use crate::sampler::SampleStream;
use crate::sampling::power_heuristic;
use crate::scene::desc::{IntegratorDesc, IntegratorParams};
use crate::scene::render_scene::Intersection;
use crate::transport::Vertex;
use glam::Vec3;
use std::sync::Arc;

/// Mitsuba's `direct` with its sample counts (its parameters too).
#[derive(Clone, Debug, PartialEq)]
pub struct DirectLighting {
    /// Light samples at the first vertex.
    pub emitter_samples: u32,
    /// BSDF samples at the first vertex.
    pub bsdf_samples: u32,
    /// Emitters hit by camera rays are not seen.
    pub hide_emitters: bool,
}

impl Default for DirectLighting {
    /// Mitsuba 3's defaults (direct.cpp): one light and one BSDF sample, emitters visible.
    fn default() -> Self {
        Self { emitter_samples: 1, bsdf_samples: 1, hide_emitters: false }
    }
}

impl IntegratorParams for DirectLighting {
    const PLUGIN: &'static str = "direct";
}

/// Reads `<integrator type="direct">`: Mitsuba 3's `shading_samples` sets both counts unless they are given.
pub(super) fn read<'a, 'i>(p: &Props<'_, 'a, 'i>, _nested: &mut Nested<'_, 'a, 'i>) -> Result<IntegratorDesc> {
    let d = DirectLighting::default();
    let shading = p.int_in("shading_samples", d.emitter_samples as i64, 0, 1 << 20)?;
    let emitter_samples = p.int_in("emitter_samples", shading, 0, 1 << 20)? as u32;
    let bsdf_samples = p.int_in("bsdf_samples", shading, 0, 1 << 20)? as u32;
    let hide_emitters = p.bool_or("hide_emitters", d.hide_emitters)?;
    p.finish(&["shading_samples", "emitter_samples", "bsdf_samples", "hide_emitters"])?;
    Ok(DirectLighting { emitter_samples, bsdf_samples, hide_emitters }.into())
}

/// What renders with [`DirectLighting`]'s parameters.
pub(super) struct Plugin;

/// The row of `super::PLUGINS`.
pub(super) const PLUGIN: Plugin = Plugin;

impl IntegratorPlugin for Plugin {
    fn apply(&self, _desc: &mut IntegratorDesc, o: &Overrides) -> std::result::Result<(), String> {
        if o.depth.is_some() || o.terms.is_some() || o.rr.is_some() || o.photons.is_some() {
            return Err("--depth, --terms, --rr and --photons do not apply to the scene's direct integrator".into());
        }
        Ok(())
    }

    fn rays_per_sample(&self, desc: &IntegratorDesc) -> u64 {
        // The camera ray, a shadow ray per light sample and a ray per BSDF sample.
        let d = params::<DirectLighting>(desc);
        1 + (d.emitter_samples + d.bsdf_samples) as u64
    }

    fn render(&self, desc: &IntegratorDesc, job: &RenderJob) -> Rendering {
        let it = Arc::new(params::<DirectLighting>(desc).clone());
        Rendering::without_photons(crate::render::render(job.scene, &mut |_| it.clone(), job.opts, job.progress))
    }
}

/// A camera ray, or one BSDF sample's ray from the first vertex.
#[derive(Clone, Debug)]
pub enum DirectState {
    /// The camera ray, with the sample's random stream.
    Camera(SampleStream),
    /// A BSDF sample: what an emitter it finds is multiplied by (BSDF weight over the sample count), the
    /// sample's solid-angle pdf (0 for a Dirac lobe) and the vertex it left.
    Bsdf {
        /// BSDF weight `f cos / pdf`, divided by the number of BSDF samples.
        weight: Rgb,
        /// Solid-angle pdf; 0 for a Dirac lobe.
        pdf: f32,
        /// The first vertex.
        from: LightContext,
    },
}

impl DirectLighting {
    /// The sample counts as fractions of all samples, the weights of the power heuristic.
    fn fractions(&self) -> (f32, f32) {
        let n = (self.emitter_samples + self.bsdf_samples).max(1) as f32;
        (self.emitter_samples as f32 / n, self.bsdf_samples as f32 / n)
    }
}

impl Integrator for DirectLighting {
    type State = DirectState;

    fn groups(&self) -> usize {
        1
    }

    fn start(&self, camera: RayQuery, rng: SampleStream) -> Walker<DirectState> {
        Walker { query: camera, role: ROLE_MAIN, state: DirectState::Camera(rng) }
    }

    fn shade(&self, w: &mut Walker<DirectState>, its: Option<Intersection>, out: &mut Shading<DirectState>) -> bool {
        let scene = out.scene;
        let (frac_light, frac_bsdf) = self.fractions();
        let rng = match &mut w.state {
            DirectState::Bsdf { weight, pdf, from } => {
                // What the BSDF sample finds (on a surface or at infinity), weighted against light sampling.
                let mis_from = (*pdf > 0.0).then_some(*from);
                let (le, light) = found_emission(scene, its.as_ref(), w.query.ray.d, mis_from);
                if le != Rgb::ZERO {
                    let mis =
                        if mis_from.is_some() { power_heuristic(*pdf * frac_bsdf, light * frac_light) } else { 1.0 };
                    out.add(0, *weight * le * mis);
                }
                return false;
            }
            DirectState::Camera(rng) => rng,
        };
        if !self.hide_emitters {
            out.add(0, found_emission(scene, its.as_ref(), w.query.ray.d, None).0);
        }
        let Some(its) = its else { return false };
        let v = Vertex::new(scene, its, &w.query.ray);
        let eval = |wi: Vec3| v.bsdf.eval(&v.at, v.wo, v.frame.to_local(wi), Lobes::ALL);
        for _ in 0..self.emitter_samples {
            if let Some((ls, f, shadow)) = sample_light(scene, &v.its, rng, eval, false) {
                let wi = v.frame.to_local(ls.wi);
                let mis = if ls.delta {
                    1.0
                } else {
                    power_heuristic(ls.pdf * frac_light, v.bsdf.pdf(&v.at, v.wo, wi, Lobes::ALL) * frac_bsdf)
                };
                let value = f * wi.z.abs() * ls.weight * mis / self.emitter_samples as f32;
                out.shadow(shadow, ROLE_MAIN, 0, value);
            }
        }
        for _ in 0..self.bsdf_samples {
            let (u_lobe, u_dir) = (rng.next_1d(), rng.next_2d());
            let Some(bs) = v.bsdf.sample(&v.at, v.wo, u_lobe, u_dir, Lobes::ALL, Transport::Radiance) else {
                continue;
            };
            let pdf = if bs.lobe.intersects(Lobes::SPECULAR) { 0.0 } else { bs.pdf };
            let weight = bs.weight / self.bsdf_samples as f32;
            let query = RayQuery::new(v.spawn(bs.wi), f32::INFINITY);
            out.spawn(Walker {
                query,
                role: ROLE_MAIN,
                state: DirectState::Bsdf { weight, pdf, from: v.its.light_context() },
            });
        }
        false
    }
}
