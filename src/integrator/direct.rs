//! Mitsuba 3's `direct` integrator: the light that reaches the first surface straight from an emitter,
//! estimated with `emitter_samples` light samples and `bsdf_samples` BSDF samples combined by the power
//! heuristic over the two sample counts (Veach's thesis, section 9.2.4, with `n_i p_i` in place of `p_i`).
//! Emitters seen by the camera ray count as they are (unless hidden).

use super::nee::{found_emission, sample_light};
use super::{Integrator, Shading, Walker, ROLE_MAIN};
use crate::accel::RayQuery;
use crate::bsdf::{Lobes, Transport};
use crate::color::Rgb;
use crate::sampler::SampleStream;
use crate::sampling::power_heuristic;
use crate::scene::render_scene::Intersection;
use crate::transport::Vertex;
use glam::Vec3;

/// Mitsuba's `direct` with its sample counts.
#[derive(Clone, Debug)]
pub struct DirectLighting {
    /// Light samples at the first vertex.
    pub emitter_samples: u32,
    /// BSDF samples at the first vertex.
    pub bsdf_samples: u32,
    /// Emitters hit by camera rays are not seen.
    pub hide_emitters: bool,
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
        from: Vec3,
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
            out.spawn(Walker { query, role: ROLE_MAIN, state: DirectState::Bsdf { weight, pdf, from: v.its.sp.p } });
        }
        false
    }
}
