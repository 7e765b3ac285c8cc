//! `roughdielectric`: Mitsuba 3's rough glass, microfacet reflection and refraction with the exact Fresnel
//! term (Walter et al. 2007, equations 20 and 21), two-sided by nature (`wo.z < 0` is the interior side).
//!
//! Parameters as Mitsuba's: `distribution` (`beckmann`, the default, or `ggx`), `alpha` (default 0.1) or both
//! `alpha_u` and `alpha_v`, `sample_visible` (default true), `int_ior` (default "bk7") and `ext_ior` (default
//! "air"), which must differ, and the tints `specular_reflectance` and `specular_transmittance` (default 1).
//!
//! Directions on the two sides meet through the generalized half vector `m ~ wo + eta_p wi` (Walter et al.
//! 2007, equation 16), `eta_p` the index of `wi`'s side over `wo`'s, turned to the macro-normal's side.
//! [`Bsdf::eval`] is the radiance BSDF: its transmission carries refraction's `1 / eta_p^2`, so that
//! `f(wo, wi) / n_o^2 = f(wi, wo) / n_i^2` with `n_o`, `n_i` the indices on `wo`'s and `wi`'s sides (Veach
//! 1997, equation 5.23); [`Bsdf::sample`] in [`Transport::Importance`] weighs by the adjoint, `eta_p^2` times
//! that, as Mitsuba's importance mode does.

use super::microfacet::{Microfacet, Roughness};
use super::{fresnel, Bsdf, BsdfSample, Lobes, ShadingPoint, Textured, Transport};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// A rough dielectric interface.
#[derive(Clone, Debug, PartialEq)]
pub struct RoughDielectric {
    /// The microfacet distribution.
    pub distribution: Roughness,
    /// Interior index over exterior index (never 1).
    pub eta: f32,
    /// Tint of reflection.
    pub specular_reflectance: Textured<Rgb>,
    /// Tint of transmission.
    pub specular_transmittance: Textured<Rgb>,
}

/// Refracts `v` through a microfacet of normal `m` (either side): `eta` is the interior index over the exterior
/// one, `m` on the exterior side. Returns the direction and the index of its side over `v`'s, `None` under
/// total internal reflection.
pub(crate) fn refract_about(v: Vec3, m: Vec3, eta: f32) -> Option<(Vec3, f32)> {
    let c = v.dot(m);
    let etap = if c >= 0.0 { eta } else { 1.0 / eta };
    let sin2_t = (1.0 - c * c).max(0.0) / (etap * etap);
    if sin2_t >= 1.0 {
        return None;
    }
    let cos_t = (1.0 - sin2_t).sqrt().copysign(c);
    Some(((c / etap - cos_t) * m - v / etap, etap))
}

impl RoughDielectric {
    /// Rough glass between an interior of index `int_ior` and an exterior of index `ext_ior`.
    pub fn new(
        distribution: impl Into<Roughness>,
        int_ior: f32,
        ext_ior: f32,
        specular_reflectance: impl Into<Textured<Rgb>>,
        specular_transmittance: impl Into<Textured<Rgb>>,
    ) -> Self {
        debug_assert!(int_ior > 0.0 && ext_ior > 0.0 && int_ior != ext_ior);
        Self {
            distribution: distribution.into(),
            eta: int_ior / ext_ior,
            specular_reflectance: specular_reflectance.into(),
            specular_transmittance: specular_transmittance.into(),
        }
    }

    /// The distribution normals are sampled from: with `sample_visible` false, Walter et al.'s (2007,
    /// section 5.3) roughness widened by `1.2 - 0.2 sqrt(|cos theta_o|)` to tame the weights, as Mitsuba.
    fn sampling(m: &Microfacet, cos_o: f32) -> Microfacet {
        if m.sample_visible {
            return *m;
        }
        let s = 1.2 - 0.2 * cos_o.abs().sqrt();
        Microfacet::new(m.kind, m.alpha_u * s, m.alpha_v * s, false)
    }

    /// The probability of the lobe `reflect` picks given Fresnel reflectance `f` and the lobes in `mask`, and
    /// whether `mask` holds it at all.
    fn lobe_probability(f: f32, reflect: bool, mask: Lobes) -> Option<f32> {
        let (r, t) = (mask.intersects(Lobes::GLOSSY_REFLECTION), mask.intersects(Lobes::GLOSSY_TRANSMISSION));
        match (reflect, r, t) {
            (true, true, true) => Some(f),
            (false, true, true) => Some(1.0 - f),
            (true, true, false) | (false, false, true) => Some(1.0),
            _ => None,
        }
    }

    /// The generalized half vector of `wo` and `wi` on the macro-normal's side, whether they lie on one side,
    /// and `eta_p` (1 for reflection); `None` at grazing `wo` or `wi` or for a degenerate pair.
    fn half_vector(&self, wo: Vec3, wi: Vec3) -> Option<(Vec3, bool, f32)> {
        if wo.z == 0.0 || wi.z == 0.0 {
            return None;
        }
        let reflect = wo.z * wi.z > 0.0;
        let etap = match (reflect, wo.z > 0.0) {
            (true, _) => 1.0,
            (false, true) => self.eta,
            (false, false) => 1.0 / self.eta,
        };
        let m = (wo + wi * etap).normalize();
        let m = if m.z < 0.0 { -m } else { m };
        // Microfacets seen from behind by either direction carry nothing (Mitsuba filters them alike).
        let ok = m.is_finite() && wo.dot(m) * wo.z > 0.0 && wi.dot(m) * wi.z > 0.0;
        ok.then_some((m, reflect, etap))
    }

    /// `|d m / d wi|`: `1 / (4 |wi.m|)` for reflection, `eta_p^2 |wi.m| / (wo.m + eta_p wi.m)^2` for
    /// refraction (Walter et al. 2007, equations 14 and 17).
    fn jacobian(wo: Vec3, wi: Vec3, m: Vec3, reflect: bool, etap: f32) -> f32 {
        let im = wi.dot(m);
        if reflect {
            1.0 / (4.0 * im.abs())
        } else {
            let d = wo.dot(m) + etap * im;
            etap * etap * im.abs() / (d * d)
        }
    }
}

impl Bsdf for RoughDielectric {
    fn lobes(&self) -> Lobes {
        Lobes::GLOSSY
    }

    fn eval(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        let Some((m, reflect, etap)) = self.half_vector(wo, wi) else { return Rgb::ZERO };
        let lobe = if reflect { Lobes::GLOSSY_REFLECTION } else { Lobes::GLOSSY_TRANSMISSION };
        if !mask.intersects(lobe) {
            return Rgb::ZERO;
        }
        let dist = self.distribution.at(at);
        let d = dist.d(m);
        if d == 0.0 {
            return Rgb::ZERO;
        }
        let (om, im) = (wo.dot(m), wi.dot(m));
        let f = fresnel::dielectric(om, self.eta);
        let dg = d * dist.g(wo, wi, m) / (wo.z * wi.z).abs();
        if reflect {
            self.specular_reflectance.eval(at.uv) * (f * dg / 4.0)
        } else {
            // Walter et al. 2007, equation 21, times the radiance scale 1 / eta_p^2.
            let denom = om + etap * im;
            self.specular_transmittance.eval(at.uv) * ((1.0 - f) * dg * (om * im).abs() / (denom * denom))
        }
    }

    fn pdf(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        let Some((m, reflect, etap)) = self.half_vector(wo, wi) else { return 0.0 };
        let f = fresnel::dielectric(wo.dot(m), self.eta);
        let Some(p_lobe) = Self::lobe_probability(f, reflect, mask) else { return 0.0 };
        let dist = Self::sampling(&self.distribution.at(at), wo.z);
        let v = if wo.z < 0.0 { -wo } else { wo };
        dist.pdf(v, m) * p_lobe * Self::jacobian(wo, wi, m, reflect, etap)
    }

    fn sample(
        &self,
        at: &ShadingPoint,
        wo: Vec3,
        u_lobe: f32,
        u: Vec2,
        mask: Lobes,
        mode: Transport,
    ) -> Option<BsdfSample> {
        if wo.z == 0.0 || !mask.intersects(Lobes::GLOSSY) {
            return None;
        }
        let dist = self.distribution.at(at);
        let sampling = Self::sampling(&dist, wo.z);
        let v = if wo.z < 0.0 { -wo } else { wo };
        let (m, pdf_m) = sampling.sample(v, u);
        if !(pdf_m > 0.0) {
            return None;
        }
        let om = wo.dot(m);
        let f = fresnel::dielectric(om, self.eta);
        let (has_r, has_t) = (mask.intersects(Lobes::GLOSSY_REFLECTION), mask.intersects(Lobes::GLOSSY_TRANSMISSION));
        let reflect = has_r && (!has_t || u_lobe < f);
        let p_lobe = Self::lobe_probability(f, reflect, mask)?;
        // With one lobe asked for, its Fresnel share stays in the weight; with both it cancels.
        let share = match (has_r && has_t, reflect) {
            (true, _) => 1.0,
            (false, true) => f,
            (false, false) => 1.0 - f,
        };
        if om * wo.z <= 0.0 {
            return None;
        }
        let (wi, etap, tint, k) = if reflect {
            (2.0 * om * m - wo, 1.0, self.specular_reflectance.eval(at.uv), 1.0)
        } else {
            let (wi, etap) = refract_about(wo, m, self.eta)?;
            // Radiance is scaled by (n_wo / n_wi)^2 across the interface, importance is not (Veach 1997, 5.2).
            let k = match mode {
                Transport::Radiance => 1.0 / (etap * etap),
                Transport::Importance => 1.0,
            };
            (wi, etap, self.specular_transmittance.eval(at.uv), k)
        };
        if (wi.z * wo.z > 0.0) != reflect || wi.dot(m) * wi.z <= 0.0 {
            return None;
        }
        // f |cos theta_i| / pdf with the common factors cancelled: G1(wi, m) for visible normals (Heitz and
        // d'Eon 2014, equation 10); G |wo.m| / (|cos theta_o| cos theta_m) for the whole distribution (Walter
        // et al. 2007, equation 41), times D / D' when it was sampled from the widened D'.
        let g = if dist.sample_visible {
            dist.g1(wi, m)
        } else {
            dist.g(wo, wi, m) * om.abs() / (wo.z.abs() * m.z) * (dist.d(m) / sampling.d(m))
        };
        let weight = tint * (share * k * g);
        let pdf = pdf_m * p_lobe * Self::jacobian(wo, wi, m, reflect, etap);
        let lobe = if reflect { Lobes::GLOSSY_REFLECTION } else { Lobes::GLOSSY_TRANSMISSION };
        (pdf > 0.0 && pdf.is_finite() && weight.is_finite() && weight.max_element() > 0.0).then_some(BsdfSample {
            wi,
            weight,
            pdf,
            lobe,
            eta: etap,
        })
    }
}

/// Reads a `<bsdf type="roughdielectric">`.
pub(crate) fn build(p: &Props, _: &mut super::Nested) -> Result<Arc<dyn Bsdf>> {
    let roughness = Roughness::read(p)?;
    let (eta, tint_r, tint_t) = super::dielectric::read_interface(p)?;
    if eta == 1.0 {
        return Err(p.ctx.err(p.node, "the interior and exterior indices of refraction must differ"));
    }
    p.finish(&[&Roughness::PARAMS[..], &super::dielectric::INTERFACE_PARAMS[..]].concat())?;
    Ok(Arc::new(RoughDielectric::new(roughness, eta, 1.0, tint_r, tint_t)))
}
