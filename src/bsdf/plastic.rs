//! `plastic`: a diffuse base under a smooth dielectric coat (Mitsuba 3's model and defaults:
//! `diffuse_reflectance` 0.5, `specular_reflectance` 1, `int_ior` "polypropylene", `ext_ior` "air",
//! `nonlinear` false).
//!
//! The coat reflects a Dirac lobe with the exact Fresnel reflectance `F`; light it transmits scatters at the
//! base and, after any number of reflections inside the coat (their mean reflectance `Fdr` of light from
//! inside, [`fresnel::diffuse_reflectance`]), leaves through it, giving the diffuse lobe
//! `f = rho' (1 - F(wo)) (1 - F(wi)) / (eta^2 pi)`, where `rho' = rho / (1 - Fdr)`, or `rho / (1 - rho Fdr)`
//! with `nonlinear` (the geometric series of the internal bounces, Weidlich and Wilkie 2007 in Mitsuba's form).

use super::conductor::reflect;
use super::lambertian::{diffuse_lobe_pdf, sample_diffuse_lobe};
use super::{fresnel, Bsdf, BsdfSample, Lobes, Transport};
use crate::scene::desc::Rgb;
use crate::scene::props::Props;
use crate::scene::Result;
use glam::{Vec2, Vec3};
use std::f32::consts::FRAC_1_PI;
use std::sync::Arc;

/// Smooth plastic, one-sided.
#[derive(Clone, Debug, PartialEq)]
pub struct Plastic {
    /// Coat index over exterior index.
    pub eta: f32,
    /// The base's albedo `rho`.
    pub diffuse_reflectance: Rgb,
    /// Tint of the coat's reflection.
    pub specular_reflectance: Rgb,
    /// The diffuse lobe's `rho'`, the internal bounces included.
    base: Rgb,
    /// The weight of the specular lobe in the lobe choice, before Fresnel (Mitsuba's).
    specular_weight: f32,
}

impl Plastic {
    /// Plastic of coat index `eta` relative to the exterior; `tinted` says whether `specular_reflectance` was
    /// given, which (as in Mitsuba) changes only how often each lobe is sampled.
    pub fn new(eta: f32, diffuse_reflectance: Rgb, specular_reflectance: Rgb, tinted: bool, nonlinear: bool) -> Self {
        debug_assert!(eta > 0.0);
        let fdr_int = fresnel::diffuse_reflectance(1.0 / eta);
        let base = if nonlinear {
            diffuse_reflectance / (Rgb::ONE - diffuse_reflectance * fdr_int)
        } else {
            diffuse_reflectance / (1.0 - fdr_int)
        };
        let d_mean = diffuse_reflectance.element_sum() / 3.0;
        let s_mean = if tinted { specular_reflectance.element_sum() / 3.0 } else { 1.0 };
        let specular_weight = if s_mean > 0.0 { s_mean / (d_mean + s_mean) } else { 0.0 };
        Self { eta, diffuse_reflectance, specular_reflectance, base, specular_weight }
    }

    /// The probability of sampling the specular lobe at `F(wo) = f_o`, given the lobes asked for.
    fn p_specular(&self, f_o: f32, mask: Lobes) -> f32 {
        match (mask.intersects(Lobes::SPECULAR_REFLECTION), mask.intersects(Lobes::DIFFUSE)) {
            (true, true) => {
                let s = f_o * self.specular_weight;
                let d = (1.0 - f_o) * (1.0 - self.specular_weight);
                if s + d > 0.0 {
                    s / (s + d)
                } else {
                    0.0
                }
            }
            (true, false) => 1.0,
            _ => 0.0,
        }
    }

    /// The diffuse lobe `f` for `wo`, `wi` on the front side, `f_o = F(wo)`.
    fn diffuse(&self, f_o: f32, wi: Vec3) -> Rgb {
        let f_i = fresnel::dielectric(wi.z, self.eta);
        self.base * ((1.0 - f_o) * (1.0 - f_i) * FRAC_1_PI / (self.eta * self.eta))
    }
}

impl Bsdf for Plastic {
    fn lobes(&self) -> Lobes {
        Lobes::DIFFUSE | Lobes::SPECULAR_REFLECTION
    }

    fn eval(&self, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        if !mask.intersects(Lobes::DIFFUSE) || wo.z <= 0.0 || wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        self.diffuse(fresnel::dielectric(wo.z, self.eta), wi)
    }

    fn pdf(&self, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        let pdf = diffuse_lobe_pdf(wo, wi, mask);
        if pdf == 0.0 {
            return 0.0;
        }
        pdf * (1.0 - self.p_specular(fresnel::dielectric(wo.z, self.eta), mask))
    }

    fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2, mask: Lobes, _mode: Transport) -> Option<BsdfSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let f_o = fresnel::dielectric(wo.z, self.eta);
        let p_s = self.p_specular(f_o, mask);
        if u_lobe < p_s {
            let weight = self.specular_reflectance * (f_o / p_s);
            return (weight.max_element() > 0.0).then_some(BsdfSample {
                wi: reflect(wo),
                weight,
                pdf: p_s,
                lobe: Lobes::SPECULAR_REFLECTION,
                eta: 1.0,
            });
        }
        let (wi, pdf) = sample_diffuse_lobe(wo, u, mask)?;
        let pdf = pdf * (1.0 - p_s);
        let weight = self.diffuse(f_o, wi) * (wi.z / pdf);
        (pdf > 0.0).then_some(BsdfSample { wi, weight, pdf, lobe: Lobes::DIFFUSE, eta: 1.0 })
    }
}

/// Reads a `<bsdf type="plastic">`.
pub(crate) fn build(p: &Props, _: &mut super::Nested) -> Result<Arc<dyn Bsdf>> {
    let eta = super::dielectric::relative_ior(p, "polypropylene")?;
    let diffuse = p.color("diffuse_reflectance", Vec3::splat(0.5), super::unit, "in [0, 1]")?;
    let tinted = p.child("specular_reflectance").is_some();
    let specular = p.color("specular_reflectance", Vec3::ONE, super::unit, "in [0, 1]")?;
    let nonlinear = p.bool_or("nonlinear", false)?;
    p.finish(&["int_ior", "ext_ior", "diffuse_reflectance", "specular_reflectance", "nonlinear"])?;
    Ok(Arc::new(Plastic::new(eta, diffuse, specular, tinted, nonlinear)))
}
