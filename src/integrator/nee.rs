//! Next-event estimation: shadow rays to points chosen on the lights.

use crate::accel::RayQuery;
use crate::light::Light;
use crate::sampler::SampleStream;
use crate::sampling::square_to_uniform_sphere;
use crate::scene::desc::Rgb;
use crate::scene::render_scene::{Intersection, RenderScene};
use glam::Vec3;
use std::f32::consts::PI;

/// Random-stream tag of the shadow rays forced at vertices without a diffuse lobe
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

/// Picks a light in proportion to its power and a point uniformly on it. Unless `f(wi)` (the BSDF times
/// the cosine, say) is zero for the light's direction and `force` is false, returns the sample, `f(wi)` and
/// the shadow ray that must arrive for the sample to count.
///
/// The solid angle of the area element is `dA cos(alpha) / d^2` (the report's equation 14), so
/// `weight = L / pdf = L A cos(alpha) / (d^2 p_light)` as in its equation 15.
pub fn sample_light(
    scene: &RenderScene,
    its: &Intersection,
    rng: &mut SampleStream,
    f: impl FnOnce(Vec3) -> Rgb,
    force: bool,
) -> Option<(LightSample, Rgb, RayQuery)> {
    let (index, pmf, u_pick) = scene.lights.pick(rng.next_1d())?;
    let light = &scene.lights.lights[index];
    let u = rng.next_2d();
    // Lights at infinity: a direction, and a shadow ray that runs to infinity.
    let at_infinity = match light {
        // Irradiance E from -d: a Dirac delta in direction.
        Light::Directional(d) => Some((-d.direction, d.irradiance / pmf, pmf, true)),
        Light::Environment(e) => {
            let pdf = pmf / (4.0 * PI);
            Some((square_to_uniform_sphere(u), e.radiance / pdf, pdf, false))
        }
        _ => None,
    };
    if let Some((wi, weight, pdf, delta)) = at_infinity {
        let value = f(wi);
        if (value == Rgb::ZERO && !force) || weight == Rgb::ZERO {
            return None;
        }
        return Some((LightSample { wi, weight, pdf, delta }, value, RayQuery::new(its.sp.spawn(wi), f32::INFINITY)));
    }
    let lp = light.sample_point(&scene.geometry, u_pick, u);
    let d = lp.p - its.sp.p;
    let dist2 = d.length_squared();
    if !(dist2 > 0.0) || !dist2.is_finite() {
        return None;
    }
    let wi = d / dist2.sqrt();
    let (weight, pdf, delta) = match light {
        Light::Area { .. } => {
            let cos_l = -wi.dot(lp.n);
            if !(cos_l > 0.0) {
                return None;
            }
            let pdf = pmf * lp.pdf_area * dist2 / cos_l;
            (lp.emission / pdf, pdf, false)
        }
        Light::Point { .. } => (light.emitted_toward(&lp, -wi) / (dist2 * pmf), pmf, true),
        Light::Directional(_) | Light::Environment(_) => unreachable!("lights at infinity return above"),
    };
    if !(pdf > 0.0) || !pdf.is_finite() || weight == Rgb::ZERO {
        return None;
    }
    let value = f(wi);
    if value == Rgb::ZERO && !force {
        return None;
    }
    let (ray, t_max) = its.sp.spawn_to(lp.p, lp.p_err, lp.n);
    Some((LightSample { wi, weight, pdf, delta }, value, RayQuery::new(ray, t_max)))
}

/// The emission a ray along `d` finds: on the emitter it hit, or the environment's when it left the scene
/// (`its` is `None`). With `mis_from`, the vertex the ray left, also the solid-angle pdf with which
/// [`sample_light`] would have chosen that direction there (for multiple importance sampling); else 0.
pub fn found_emission(scene: &RenderScene, its: Option<&Intersection>, d: Vec3, mis_from: Option<Vec3>) -> (Rgb, f32) {
    match its {
        Some(its) => {
            let le = scene.emitted(its, -d);
            let pdf = match mis_from {
                Some(from) if le != Rgb::ZERO => light_pdf(scene, its, from),
                _ => 0.0,
            };
            (le, pdf)
        }
        None => match scene.environment() {
            Some((i, e)) => (e.radiance, if mis_from.is_some() { scene.lights.pmf(i) / (4.0 * PI) } else { 0.0 }),
            None => (Rgb::ZERO, 0.0),
        },
    }
}

/// Solid-angle pdf with which [`sample_light`] would choose the point `its` on an area light, seen from
/// `from` (for multiple importance sampling).
pub fn light_pdf(scene: &RenderScene, its: &Intersection, from: Vec3) -> f32 {
    let Some(li) = its.info.light else { return 0.0 };
    let Light::Area { sampler, .. } = &scene.lights.lights[li as usize] else { return 0.0 };
    let d = its.sp.p - from;
    let dist2 = d.length_squared();
    let cos_l = (d.normalize_or_zero().dot(its.sp.ng)).abs();
    if !(cos_l > 0.0) {
        return 0.0;
    }
    scene.lights.pmf(li as usize) / sampler.area() * dist2 / cos_l
}
