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
use super::{fresnel, Bsdf, BsdfSample, Lobes, ShadingPoint, Textured, Transport};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{Vec2, Vec3};
use std::f32::consts::FRAC_1_PI;
use std::sync::Arc;

/// Smooth plastic, one-sided.
#[derive(Clone, Debug, PartialEq)]
pub struct Plastic {
    /// Coat index over exterior index.
    pub eta: f32,
    /// The base's albedo `rho`.
    pub diffuse_reflectance: Textured<Rgb>,
    /// Tint of the coat's reflection.
    pub specular_reflectance: Textured<Rgb>,
    /// Sum the internal bounces as a geometric series in `rho`.
    nonlinear: bool,
    /// `Fdr` of light inside the coat.
    fdr_int: f32,
    /// The weight of the specular lobe in the lobe choice, before Fresnel (Mitsuba's).
    specular_weight: f32,
}

impl Plastic {
    /// Plastic of coat index `eta` relative to the exterior; `tinted` says whether `specular_reflectance` was
    /// given, which (as in Mitsuba) changes only how often each lobe is sampled: by the two reflectances'
    /// means over the surface.
    pub fn new(
        eta: f32,
        diffuse_reflectance: impl Into<Textured<Rgb>>,
        specular_reflectance: impl Into<Textured<Rgb>>,
        tinted: bool,
        nonlinear: bool,
    ) -> Self {
        debug_assert!(eta > 0.0);
        let (diffuse_reflectance, specular_reflectance) = (diffuse_reflectance.into(), specular_reflectance.into());
        let fdr_int = fresnel::diffuse_reflectance(1.0 / eta);
        let specular_weight = specular_weight(&diffuse_reflectance, &specular_reflectance, tinted);
        Self { eta, diffuse_reflectance, specular_reflectance, nonlinear, fdr_int, specular_weight }
    }

    /// The diffuse lobe's `rho'` at `at`, the internal bounces included.
    fn base(&self, at: &ShadingPoint) -> Rgb {
        with_internal_bounces(self.diffuse_reflectance.eval(at.uv), self.fdr_int, self.nonlinear)
    }

    /// The diffuse lobe `f` for `wo`, `wi` on the front side, `f_o = F(wo)`.
    fn diffuse(&self, at: &ShadingPoint, f_o: f32, wi: Vec3) -> Rgb {
        let f_i = fresnel::dielectric(wi.z, self.eta);
        self.base(at) * ((1.0 - f_o) * (1.0 - f_i) * FRAC_1_PI / (self.eta * self.eta))
    }
}

impl Bsdf for Plastic {
    fn lobes(&self) -> Lobes {
        Lobes::DIFFUSE | Lobes::SPECULAR_REFLECTION
    }

    fn eval(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        if !mask.intersects(Lobes::DIFFUSE) || wo.z <= 0.0 || wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        self.diffuse(at, fresnel::dielectric(wo.z, self.eta), wi)
    }

    fn pdf(&self, _at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        let pdf = diffuse_lobe_pdf(wo, wi, mask);
        if pdf == 0.0 {
            return 0.0;
        }
        pdf * (1.0
            - coat_probability(
                fresnel::dielectric(wo.z, self.eta),
                self.specular_weight,
                Lobes::SPECULAR_REFLECTION,
                mask,
            ))
    }

    fn sample(
        &self,
        at: &ShadingPoint,
        wo: Vec3,
        u_lobe: f32,
        u: Vec2,
        mask: Lobes,
        _mode: Transport,
    ) -> Option<BsdfSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let f_o = fresnel::dielectric(wo.z, self.eta);
        let p_s = coat_probability(f_o, self.specular_weight, Lobes::SPECULAR_REFLECTION, mask);
        if u_lobe < p_s {
            let weight = self.specular_reflectance.eval(at.uv) * (f_o / p_s);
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
        let weight = self.diffuse(at, f_o, wi) * (wi.z / pdf);
        (pdf > 0.0).then_some(BsdfSample { wi, weight, pdf, lobe: Lobes::DIFFUSE, eta: 1.0 })
    }
}

/// Mitsuba's weight of a coat's lobe in the lobe choice, before the coat's reflectance: the reflectances'
/// means over the surface (the specular one 1 unless `tinted`, given).
pub(super) fn specular_weight(diffuse: &Textured<Rgb>, specular: &Textured<Rgb>, tinted: bool) -> f32 {
    let d_mean = diffuse.mean();
    let s_mean = if tinted { specular.mean() } else { 1.0 };
    if s_mean > 0.0 {
        s_mean / (d_mean + s_mean)
    } else {
        0.0
    }
}

/// The probability of sampling the coat's lobe `coat` rather than the base's diffuse one, given the lobes in
/// `mask` (Mitsuba's choice by the coat's reflectance `r_o` at `wo` and [`specular_weight`]).
pub(super) fn coat_probability(r_o: f32, specular_weight: f32, coat: Lobes, mask: Lobes) -> f32 {
    match (mask.intersects(coat), mask.intersects(Lobes::DIFFUSE)) {
        (true, true) => {
            let s = r_o * specular_weight;
            let d = (1.0 - r_o) * (1.0 - specular_weight);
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

/// `rho'`: the base's albedo `rho` with the bounces under a coat that reflects `r_i` of the light inside it,
/// `rho / (1 - r_i)`, or the geometric series `rho / (1 - rho r_i)` when `nonlinear`.
pub(super) fn with_internal_bounces(rho: Rgb, r_i: f32, nonlinear: bool) -> Rgb {
    if nonlinear {
        rho / (Rgb::ONE - rho * r_i)
    } else {
        rho / (1.0 - r_i)
    }
}

/// Reads what plastics share: `diffuse_reflectance` (default 0.5), `specular_reflectance` (default 1), whether
/// the latter was given, and `nonlinear` (default false).
pub(super) fn read_layers(p: &Props) -> Result<(Textured<Rgb>, Textured<Rgb>, bool, bool)> {
    let diffuse = p.texture_color("diffuse_reflectance", Vec3::splat(0.5), super::unit, "in [0, 1]")?;
    let tinted = p.child("specular_reflectance").is_some();
    let specular = p.texture_color("specular_reflectance", Vec3::ONE, super::unit, "in [0, 1]")?;
    let nonlinear = p.bool_or("nonlinear", false)?;
    Ok((diffuse, specular, tinted, nonlinear))
}

/// The parameters of a plastic besides its roughness.
pub(super) const PARAMS: [&str; 5] = ["int_ior", "ext_ior", "diffuse_reflectance", "specular_reflectance", "nonlinear"];

/// Reads a `<bsdf type="plastic">`.
pub(crate) fn build(p: &Props, _: &mut super::Nested) -> Result<Arc<dyn Bsdf>> {
    let eta = super::dielectric::relative_ior(p, "polypropylene")?;
    let (diffuse, specular, tinted, nonlinear) = read_layers(p)?;
    p.finish(&PARAMS)?;
    Ok(Arc::new(Plastic::new(eta, diffuse, specular, tinted, nonlinear)))
}
