//! Next-event estimation: shadow rays to points chosen on the lights.

use crate::accel::RayQuery;
use crate::color::Rgb;
use crate::light::{LightContext, ShadowTarget};
use crate::sampler::SampleStream;
use crate::scene::render_scene::{Intersection, RenderScene};
use glam::Vec3;

/// Random-stream tag of the shadow rays forced at vertices without a non-delta lobe
/// (`--no-skip specular-shadow`).
pub(super) const FORCED_SHADOW: u64 = 0x5bec_5a0d;

/// Light arriving at a point from one sampled point on a light.
#[derive(Clone, Copy, Debug)]
pub struct LightSample {
    /// Unit direction to the light, world space.
    pub wi: Vec3,
    /// Incident radiance divided by the solid-angle pdf (for point lights: intensity / (d^2 pmf)).
    pub weight: Rgb,
    /// Solid-angle pdf of `wi` (the pick probability for point lights).
    pub pdf: f32,
    /// True for point lights.
    pub delta: bool,
}

/// Picks a light for `its` ([`crate::light::LightSet::pick_at`]: by power, or by the light tree) and a
/// direction towards it ([`crate::light::Light::sample_li`]). Unless `f(wi)` (the BSDF times the cosine,
/// say) is zero for the light's direction and `force` is false, returns the sample, `f(wi)` and the shadow
/// ray that must arrive for the sample to count.
///
/// The weight is the incident radiance over the density of the direction, the choice of the light
/// included: for an area light `L A cos(alpha) / (d^2 p_light)`, the report's equation 15.
pub fn sample_light(
    scene: &RenderScene,
    its: &Intersection,
    rng: &mut SampleStream,
    f: impl FnOnce(Vec3) -> Rgb,
    force: bool,
) -> Option<(LightSample, Rgb, RayQuery)> {
    let ctx = its.light_context();
    let (index, pmf, u_pick) = scene.lights.pick_at(rng.next_1d(), &ctx)?;
    let light = scene.lights.get(index);
    let ls = light.sample_li(&scene.geometry, &ctx, u_pick, rng.next_2d())?;
    let pdf = pmf * ls.pdf;
    if !(pdf > 0.0) || !pdf.is_finite() {
        return None;
    }
    let weight = ls.li / pdf;
    if weight == Rgb::ZERO {
        return None;
    }
    let value = f(ls.wi);
    if value == Rgb::ZERO && !force {
        return None;
    }
    let query = match ls.target {
        ShadowTarget::Infinity => RayQuery::new(its.sp.spawn(ls.wi), f32::INFINITY),
        ShadowTarget::Point { p, p_err, n } => {
            let (ray, t_max) = its.sp.spawn_to(p, p_err, n);
            RayQuery::new(ray, t_max)
        }
    };
    Some((LightSample { wi: ls.wi, weight, pdf, delta: ls.delta }, value, query))
}

/// The emission a ray along `d` finds: on the emitter it hit, or the environment's when it left the scene
/// (`its` is `None`). With `mis_from`, the vertex the ray left, also the solid-angle pdf with which
/// [`sample_light`] would have chosen that direction there (for multiple importance sampling); else 0.
pub fn found_emission(
    scene: &RenderScene,
    its: Option<&Intersection>,
    d: Vec3,
    mis_from: Option<LightContext>,
) -> (Rgb, f32) {
    match its {
        Some(its) => {
            let le = scene.emitted(its, -d);
            let pdf = match mis_from {
                Some(from) if le != Rgb::ZERO => light_pdf(scene, its, &from),
                _ => 0.0,
            };
            (le, pdf)
        }
        None => match scene.lights.environment() {
            Some((i, env)) => {
                let le = env.radiance_at_infinity(d);
                let pdf = match mis_from {
                    Some(from) if le != Rgb::ZERO => {
                        scene.lights.pmf_at(i, &from) * env.pdf_li(&scene.geometry, &from, None, d)
                    }
                    _ => 0.0,
                };
                (le, pdf)
            }
            None => (Rgb::ZERO, 0.0),
        },
    }
}

/// Solid-angle pdf with which [`sample_light`] would choose the point `its` on an area light, seen from
/// `from` (for multiple importance sampling), the pick's pmf at `from` included.
pub fn light_pdf(scene: &RenderScene, its: &Intersection, from: &LightContext) -> f32 {
    let Some(li) = its.info.light else { return 0.0 };
    let d = (its.sp.p - from.p).normalize_or_zero();
    scene.lights.pmf_at(li as usize, from)
        * scene.lights.get(li as usize).pdf_li(&scene.geometry, from, Some(&its.sp), d)
}
