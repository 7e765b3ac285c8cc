//! `dielectric`: smooth glass, Dirac reflection and refraction weighted by the exact Fresnel equations
//! (Mitsuba 3's defaults: `int_ior` "bk7", `ext_ior` "air", both tints 1).
//!
//! Our extension: `<string name="fresnel" value="schlick"/>` weights them by Schlick's approximation instead,
//! the model of the report the five-term integrator follows (its figures' scenes use it). Mitsuba refuses the
//! parameter.

use super::conductor::reflect;
use super::fresnel;
use super::{Bsdf, BsdfSample, Lobes, ShadingPoint, Textured, Transport};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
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

/// Which Fresnel reflectance a [`Dielectric`] uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum FresnelModel {
    /// The Fresnel equations ([`fresnel::dielectric`]), as Mitsuba.
    #[default]
    Exact,
    /// Schlick's approximation ([`fresnel::schlick`]), as the report.
    Schlick,
}

impl FresnelModel {
    /// The reflectance at signed cosine `cos_i` of an interface of relative index `eta`.
    pub fn reflectance(self, cos_i: f32, eta: f32) -> f32 {
        match self {
            FresnelModel::Exact => fresnel::dielectric(cos_i, eta),
            FresnelModel::Schlick => fresnel::schlick(cos_i, eta),
        }
    }
}

/// A smooth dielectric interface, two-sided by nature (`wo.z < 0` is the interior side).
#[derive(Clone, Debug, PartialEq)]
pub struct Dielectric {
    /// Interior index over exterior index.
    pub eta: f32,
    /// The Fresnel reflectance.
    pub fresnel: FresnelModel,
    /// Tint of reflection.
    pub specular_reflectance: Textured<Rgb>,
    /// Tint of transmission.
    pub specular_transmittance: Textured<Rgb>,
}

impl Dielectric {
    /// Glass between an interior of index `int_ior` and an exterior of index `ext_ior`, with exact Fresnel.
    pub fn new(
        int_ior: f32,
        ext_ior: f32,
        specular_reflectance: impl Into<Textured<Rgb>>,
        specular_transmittance: impl Into<Textured<Rgb>>,
    ) -> Self {
        debug_assert!(int_ior > 0.0 && ext_ior > 0.0);
        Self {
            eta: int_ior / ext_ior,
            fresnel: FresnelModel::Exact,
            specular_reflectance: specular_reflectance.into(),
            specular_transmittance: specular_transmittance.into(),
        }
    }

    /// The same interface with another Fresnel model.
    pub fn with_fresnel(self, fresnel: FresnelModel) -> Self {
        Self { fresnel, ..self }
    }
}

impl Bsdf for Dielectric {
    fn lobes(&self) -> Lobes {
        Lobes::SPECULAR
    }

    fn eval(&self, _at: &ShadingPoint, _wo: Vec3, _wi: Vec3, _mask: Lobes) -> Rgb {
        Rgb::ZERO
    }

    fn pdf(&self, _at: &ShadingPoint, _wo: Vec3, _wi: Vec3, _mask: Lobes) -> f32 {
        0.0
    }

    fn sample(
        &self,
        at: &ShadingPoint,
        wo: Vec3,
        u_lobe: f32,
        _u: Vec2,
        mask: Lobes,
        mode: Transport,
    ) -> Option<BsdfSample> {
        if wo.z == 0.0 {
            return None;
        }
        let f = self.fresnel.reflectance(wo.z, self.eta);
        let tints = (&self.specular_reflectance, &self.specular_transmittance);
        sample_interface(at, wo, u_lobe, mask, mode, f, tints, || refract(wo, self.eta))
    }
}

/// Samples the two Dirac lobes of a smooth interface of reflectance `f`: reflection with probability `f` when
/// `mask` holds both (the Fresnel factor then cancels in the weight), else the one asked for, weighted by its
/// share. `tints` are the reflection and transmission tints, evaluated at `at` for the lobe chosen;
/// `transmitted` gives the transmitted direction and the index of its side over `wo`'s, `None` under total
/// internal reflection.
#[allow(clippy::too_many_arguments)]
pub(super) fn sample_interface(
    at: &ShadingPoint,
    wo: Vec3,
    u_lobe: f32,
    mask: Lobes,
    mode: Transport,
    f: f32,
    tints: (&Textured<Rgb>, &Textured<Rgb>),
    transmitted: impl FnOnce() -> Option<(Vec3, f32)>,
) -> Option<BsdfSample> {
    let has_r = mask.intersects(Lobes::SPECULAR_REFLECTION);
    let has_t = mask.intersects(Lobes::SPECULAR_TRANSMISSION);
    // Probability of choosing reflection, and the Fresnel factor left in the weight.
    let (p_r, scale_r, scale_t) = match (has_r, has_t) {
        (true, true) => (f, 1.0, 1.0),
        (true, false) => (1.0, f, 0.0),
        (false, true) => (0.0, 0.0, 1.0 - f),
        (false, false) => return None,
    };
    let sample = if u_lobe < p_r {
        BsdfSample {
            wi: reflect(wo),
            weight: tints.0.eval(at.uv) * scale_r,
            pdf: p_r,
            lobe: Lobes::SPECULAR_REFLECTION,
            eta: 1.0,
        }
    } else {
        let (wi, eta) = transmitted()?;
        // Radiance is scaled by (n_wo / n_wi)^2 across the interface, importance is not (Veach 1997, 5.2).
        let k = match mode {
            Transport::Radiance => 1.0 / (eta * eta),
            Transport::Importance => 1.0,
        };
        let weight = tints.1.eval(at.uv) * (scale_t * k);
        BsdfSample { wi, weight, pdf: 1.0 - p_r, lobe: Lobes::SPECULAR_TRANSMISSION, eta }
    };
    (sample.pdf > 0.0 && sample.weight.max_element() > 0.0).then_some(sample)
}

/// Reads what every smooth interface has (`dielectric`, `thindielectric`): the relative index
/// `int_ior / ext_ior` (default "bk7" in "air") and the reflection and transmission tints.
pub(super) fn read_interface(p: &Props) -> Result<(f32, Textured<Rgb>, Textured<Rgb>)> {
    let eta = relative_ior(p, "bk7")?;
    let specular_reflectance = p.texture_color("specular_reflectance", Vec3::ONE, super::unit, "in [0, 1]")?;
    let specular_transmittance = p.texture_color("specular_transmittance", Vec3::ONE, super::unit, "in [0, 1]")?;
    Ok((eta, specular_reflectance, specular_transmittance))
}

/// `int_ior / ext_ior` (`int_default` naming the interior when absent, air outside), refused unless it is a
/// normal positive float.
pub(super) fn relative_ior(p: &Props, int_default: &str) -> Result<f32> {
    let (int_ior, ext_ior) = (p.ior("int_ior", int_default)?, p.ior("ext_ior", "air")?);
    let eta = int_ior / ext_ior;
    if !eta.is_normal() {
        return Err(p
            .ctx
            .err(p.node, format!("int_ior / ext_ior = {int_ior} / {ext_ior} is not a usable index ratio")));
    }
    Ok(eta)
}

/// The parameters [`read_interface`] reads.
pub(super) const INTERFACE_PARAMS: [&str; 4] = ["int_ior", "ext_ior", "specular_reflectance", "specular_transmittance"];

/// Reads a `<bsdf type="dielectric">`.
pub(crate) fn build(p: &Props, _: &mut super::Nested) -> Result<Arc<dyn Bsdf>> {
    let (eta, tint_r, tint_t) = read_interface(p)?;
    let fresnel = read_fresnel(p)?;
    p.finish(&[&INTERFACE_PARAMS[..], &["fresnel"]].concat())?;
    Ok(Arc::new(Dielectric::new(eta, 1.0, tint_r, tint_t).with_fresnel(fresnel)))
}

/// Reads our `fresnel` extension: `exact` (the default, Mitsuba's) or `schlick`.
pub(crate) fn read_fresnel(p: &Props) -> Result<FresnelModel> {
    match p.string("fresnel")? {
        None => Ok(FresnelModel::Exact),
        Some((s, _)) if s == "exact" => Ok(FresnelModel::Exact),
        Some((s, _)) if s == "schlick" => Ok(FresnelModel::Schlick),
        Some((s, n)) => Err(p.ctx.attr_err(n, "value", format!("unknown fresnel \"{s}\"; expected exact or schlick"))),
    }
}
