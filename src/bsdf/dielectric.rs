//! `dielectric`: smooth glass, Dirac reflection and refraction weighted by Schlick's Fresnel term
//! (Mitsuba 3's defaults: `int_ior` "bk7", `ext_ior` "air", both tints 1).

use super::fresnel::schlick;
use super::mirror::reflect;
use super::{Bsdf, BsdfSample, Lobes, Transport};
use crate::scene::desc::Rgb;
use crate::scene::props::Props;
use crate::scene::Result;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// Refracts `wo` through the interface with normal +z by Snell's law; `eta` is the interior index over the
/// exterior one and `wo.z < 0` means `wo` lies inside. Returns `wi` and the index of `wi`'s side over `wo`'s,
/// or `None` under total internal reflection.
pub fn refract(wo: Vec3, eta: f32) -> Option<(Vec3, f32)> {
    if eta == 1.0 {
        return Some((-wo, 1.0));
    }
    let etap = if wo.z >= 0.0 { eta } else { 1.0 / eta };
    let sin2_t = (1.0 - wo.z * wo.z).max(0.0) / (etap * etap);
    if sin2_t >= 1.0 {
        return None;
    }
    let cos_t = (1.0 - sin2_t).sqrt();
    Some((Vec3::new(-wo.x / etap, -wo.y / etap, -cos_t.copysign(wo.z)), etap))
}

/// A smooth dielectric interface, two-sided by nature (`wo.z < 0` is the interior side).
#[derive(Clone, Debug, PartialEq)]
pub struct Dielectric {
    /// Interior index over exterior index.
    pub eta: f32,
    /// Tint of reflection.
    pub specular_reflectance: Rgb,
    /// Tint of transmission.
    pub specular_transmittance: Rgb,
}

impl Dielectric {
    /// Glass between an interior of index `int_ior` and an exterior of index `ext_ior`.
    pub fn new(int_ior: f32, ext_ior: f32, specular_reflectance: Rgb, specular_transmittance: Rgb) -> Self {
        debug_assert!(int_ior > 0.0 && ext_ior > 0.0);
        Self { eta: int_ior / ext_ior, specular_reflectance, specular_transmittance }
    }
}

impl Bsdf for Dielectric {
    fn lobes(&self) -> Lobes {
        Lobes::SPECULAR
    }

    fn eval(&self, _wo: Vec3, _wi: Vec3, _mask: Lobes) -> Rgb {
        Rgb::ZERO
    }

    fn pdf(&self, _wo: Vec3, _wi: Vec3, _mask: Lobes) -> f32 {
        0.0
    }

    fn sample(&self, wo: Vec3, u_lobe: f32, _u: Vec2, mask: Lobes, mode: Transport) -> Option<BsdfSample> {
        let has_r = mask.intersects(Lobes::SPECULAR_REFLECTION);
        let has_t = mask.intersects(Lobes::SPECULAR_TRANSMISSION);
        if wo.z == 0.0 || !(has_r || has_t) {
            return None;
        }
        let f = schlick(wo.z, self.eta);
        // Probability of choosing reflection, and the Fresnel factor left in the weight.
        let (p_r, scale_r, scale_t) = match (has_r, has_t) {
            (true, true) => (f, 1.0, 1.0),
            (true, false) => (1.0, f, 0.0),
            _ => (0.0, 0.0, 1.0 - f),
        };
        let sample = if u_lobe < p_r {
            BsdfSample {
                wi: reflect(wo),
                weight: self.specular_reflectance * scale_r,
                pdf: p_r,
                lobe: Lobes::SPECULAR_REFLECTION,
            }
        } else {
            let (wi, etap) = refract(wo, self.eta)?;
            // Radiance is scaled by (n_wo / n_wi)^2 across the interface, importance is not (Veach 1997, 5.2).
            let k = match mode {
                Transport::Radiance => 1.0 / (etap * etap),
                Transport::Importance => 1.0,
            };
            BsdfSample {
                wi,
                weight: self.specular_transmittance * (scale_t * k),
                pdf: 1.0 - p_r,
                lobe: Lobes::SPECULAR_TRANSMISSION,
            }
        };
        (sample.pdf > 0.0 && sample.weight.max_element() > 0.0).then_some(sample)
    }
}

/// Reads a `<bsdf type="dielectric">`.
pub(crate) fn build(p: &Props, _: &mut super::Nested) -> Result<Arc<dyn Bsdf>> {
    let int_ior = p.ior("int_ior", "bk7")?;
    let ext_ior = p.ior("ext_ior", "air")?;
    let specular_reflectance = p.color("specular_reflectance", Vec3::ONE, super::unit, "in [0, 1]")?;
    let specular_transmittance = p.color("specular_transmittance", Vec3::ONE, super::unit, "in [0, 1]")?;
    p.finish(&["int_ior", "ext_ior", "specular_reflectance", "specular_transmittance"])?;
    Ok(Arc::new(Dielectric::new(int_ior, ext_ior, specular_reflectance, specular_transmittance)))
}
