//! `roughplastic`: Mitsuba 3's rough plastic, a diffuse base under a rough dielectric coat, one-sided, with a
//! glossy reflection lobe (the coat's microfacet BRDF, Walter et al. 2007, equation 20, exact Fresnel) and
//! a diffuse lobe (light the coat lets in, scattered by the base and let out).
//!
//! Parameters as Mitsuba's: `distribution` (`beckmann`, the default, or `ggx`), `alpha` (a float, default
//! 0.1; isotropic only: `alpha_u` and `alpha_v` are accepted when equal, as Mitsuba does), `sample_visible`
//! (default true), `int_ior` (default "polypropylene"), `ext_ior` (default "air"), `diffuse_reflectance`
//! (default 0.5), `specular_reflectance` (default 1) and `nonlinear` (default false).
//!
//! The diffuse lobe is `f = rho' T(wo) T(wi) / (eta^2 pi)` with `T` the coat's directional transmittance and
//! `rho' = rho / (1 - R_i)`, or `rho / (1 - rho R_i)` with `nonlinear`, `R_i` its hemispherical reflectance
//! of diffuse light from inside. Both are tabulated at construction as Mitsuba does: `T` at 64 cosines,
//! by Gauss-Legendre quadrature over the visible normals of the coat, and `R_i` from the same quadrature of
//! the reflectance inside, averaged over those cosines.

use super::lambertian::{diffuse_lobe_pdf, sample_diffuse_lobe};
use super::microfacet::{Microfacet, Roughness};
use super::plastic;
use super::roughdielectric::refract_about;
use super::{fresnel, Bsdf, BsdfSample, Lobes, ShadingPoint, Textured, Transport};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{Vec2, Vec3};
use std::f32::consts::FRAC_1_PI;
use std::sync::Arc;

/// Cosines at which the coat's transmittance is tabulated (Mitsuba's `MI_ROUGH_TRANSMITTANCE_RES`).
const TABLE: usize = 64;

/// Rough plastic.
#[derive(Clone, Debug, PartialEq)]
pub struct RoughPlastic {
    /// The coat's (isotropic) microfacet distribution.
    pub distribution: Microfacet,
    /// Coat index over exterior index.
    pub eta: f32,
    /// The base's albedo `rho`.
    pub diffuse_reflectance: Textured<Rgb>,
    /// Tint of the coat's reflection.
    pub specular_reflectance: Textured<Rgb>,
    /// Sum the internal bounces as a geometric series in `rho`.
    nonlinear: bool,
    /// The weight of the glossy lobe in the lobe choice, before Fresnel (Mitsuba's).
    specular_weight: f32,
    /// The coat's transmittance `T(cos theta)` from outside, at cosines `i / (TABLE - 1)`.
    transmittance: [f32; TABLE],
    /// `R_i`: the coat's hemispherical reflectance of diffuse light from inside.
    internal_reflectance: f32,
}

impl RoughPlastic {
    /// Rough plastic of coat index `eta` relative to the exterior; `tinted` says whether
    /// `specular_reflectance` was given, which (as in Mitsuba) changes only how often each lobe is sampled.
    pub fn new(
        distribution: Microfacet,
        eta: f32,
        diffuse_reflectance: impl Into<Textured<Rgb>>,
        specular_reflectance: impl Into<Textured<Rgb>>,
        tinted: bool,
        nonlinear: bool,
    ) -> Self {
        debug_assert!(eta > 0.0 && distribution.alpha_u == distribution.alpha_v);
        let (diffuse_reflectance, specular_reflectance) = (diffuse_reflectance.into(), specular_reflectance.into());
        let specular_weight = plastic::specular_weight(&diffuse_reflectance, &specular_reflectance, tinted);
        // The tables always integrate over visible normals, whichever sampler the BSDF uses (Mitsuba's).
        let coat = Microfacet { sample_visible: true, ..distribution };
        let mu = |i: usize| (i as f32 / (TABLE - 1) as f32).max(1e-6);
        let dir = |mu: f32| Vec3::new((1.0 - mu * mu).max(0.0).sqrt(), 0.0, mu);
        let rule = |eta: f32| crate::special::gauss_legendre(if eta > 1.0 { 32 } else { 128 });
        let (outside, inside) = (rule(eta), rule(1.0 / eta));
        let transmittance = std::array::from_fn(|i| coat_albedo(&coat, dir(mu(i)), eta, false, &outside));
        let internal: f32 = (0..TABLE).map(|i| coat_albedo(&coat, dir(mu(i)), 1.0 / eta, true, &inside) * mu(i)).sum();
        Self {
            distribution,
            eta,
            diffuse_reflectance,
            specular_reflectance,
            nonlinear,
            specular_weight,
            transmittance,
            internal_reflectance: 2.0 * internal / TABLE as f32,
        }
    }

    /// `T(cos theta)`, linearly interpolated in the table.
    fn t(&self, cos: f32) -> f32 {
        let x = cos.clamp(0.0, 1.0) * (TABLE - 1) as f32;
        let i = (x as usize).min(TABLE - 2);
        let w = x - i as f32;
        (1.0 - w) * self.transmittance[i] + w * self.transmittance[i + 1]
    }

    /// The probability of sampling the glossy lobe, given the lobes asked for (Mitsuba's, by `1 - T(wo)`).
    fn p_specular(&self, wo: Vec3, mask: Lobes) -> f32 {
        plastic::coat_probability(1.0 - self.t(wo.z), self.specular_weight, Lobes::GLOSSY_REFLECTION, mask)
    }
}

/// The directional albedo of the coat seen from `v` (above it): reflected (`reflect`) or transmitted, the
/// single-scattering microfacet model integrated over the visible normals, `E[G1(wi, m) F]` or
/// `E[G1(wi, m) (1 - F)]`, by a Gauss-Legendre `rule` on `[-1, 1]` per axis of the sampler's unit square
/// (Mitsuba's `eval_reflectance` and `eval_transmittance`, which take 32 points from outside, `eta > 1`,
/// and 128 from inside).
fn coat_albedo(coat: &Microfacet, v: Vec3, eta: f32, reflect: bool, rule: &[(f64, f64)]) -> f32 {
    let mut sum = 0.0f64;
    for &(x, wx) in rule {
        for &(y, wy) in rule {
            let u = Vec2::new((0.5 * x + 0.5) as f32, (0.5 * y + 0.5) as f32);
            let (m, _) = coat.sample(v, u);
            let f = fresnel::dielectric(v.dot(m), eta);
            let value = if reflect {
                let wi = 2.0 * v.dot(m) * m - v;
                if wi.z > 0.0 {
                    coat.g1(wi, m) * f
                } else {
                    0.0
                }
            } else {
                match refract_about(v, m, eta) {
                    Some((wi, _)) if wi.z < 0.0 => coat.g1(wi, m) * (1.0 - f),
                    _ => 0.0,
                }
            };
            sum += (value as f64) * wx * wy;
        }
    }
    (0.25 * sum) as f32
}

impl Bsdf for RoughPlastic {
    fn lobes(&self) -> Lobes {
        Lobes::GLOSSY_REFLECTION | Lobes::DIFFUSE
    }

    fn eval(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        let mut f = Rgb::ZERO;
        if mask.intersects(Lobes::GLOSSY_REFLECTION) {
            let h = (wo + wi).normalize();
            let d = self.distribution.d(h);
            if d > 0.0 {
                let g = self.distribution.g(wo, wi, h);
                let fr = fresnel::dielectric(wo.dot(h), self.eta);
                f += self.specular_reflectance.eval(at.uv) * (fr * d * g / (4.0 * wo.z * wi.z));
            }
        }
        if mask.intersects(Lobes::DIFFUSE) {
            let rho = self.diffuse_reflectance.eval(at.uv);
            let rho = plastic::with_internal_bounces(rho, self.internal_reflectance, self.nonlinear);
            f += rho * (self.t(wo.z) * self.t(wi.z) * FRAC_1_PI / (self.eta * self.eta));
        }
        f
    }

    fn pdf(&self, _at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return 0.0;
        }
        let p_s = self.p_specular(wo, mask);
        let glossy = if p_s > 0.0 { p_s * self.distribution.reflection_pdf(wo, wi) } else { 0.0 };
        glossy + (1.0 - p_s) * diffuse_lobe_pdf(wo, wi, mask)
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
        if wo.z <= 0.0 || !mask.intersects(Lobes::GLOSSY_REFLECTION | Lobes::DIFFUSE) {
            return None;
        }
        let p_s = self.p_specular(wo, mask);
        let (wi, lobe) = if u_lobe < p_s {
            (self.distribution.sample_reflection(wo, u)?.0, Lobes::GLOSSY_REFLECTION)
        } else {
            (sample_diffuse_lobe(wo, u, mask)?.0, Lobes::DIFFUSE)
        };
        // Both lobes have densities: the weight is the whole f cos over the mixture's pdf (Mitsuba's).
        let pdf = self.pdf(at, wo, wi, mask);
        let weight = self.eval(at, wo, wi, mask) * (wi.z / pdf);
        (pdf > 0.0 && pdf.is_finite() && weight.is_finite()).then_some(BsdfSample { wi, weight, pdf, lobe, eta: 1.0 })
    }
}

/// Reads a `<bsdf type="roughplastic">`.
pub(crate) fn build(p: &Props, _: &mut super::Nested) -> Result<Arc<dyn Bsdf>> {
    let roughness = Roughness::read(p)?;
    let at = |name: &str| p.given(name).unwrap_or(p.node);
    let (Some(au), Some(av)) = (roughness.alpha_u.constant(), roughness.alpha_v.constant()) else {
        let name = if p.given("alpha").is_some() { "alpha" } else { "alpha_u" };
        return Err(p.ctx.err(at(name), format!("`{name}` of roughplastic is a float in Mitsuba 3, not a texture")));
    };
    if au != av {
        return Err(p
            .ctx
            .err(at("alpha_u"), "roughplastic does not support anisotropic roughness (alpha_u != alpha_v)"));
    }
    let distribution = Microfacet::new(roughness.kind, au, av, roughness.sample_visible);
    let eta = super::dielectric::relative_ior(p, "polypropylene")?;
    if eta == 1.0 {
        return Err(p.ctx.err(p.node, "the interior and exterior indices of refraction must differ"));
    }
    let (diffuse, specular, tinted, nonlinear) = plastic::read_layers(p)?;
    p.finish(&[&Roughness::PARAMS[..], &plastic::PARAMS[..]].concat())?;
    Ok(Arc::new(RoughPlastic::new(distribution, eta, diffuse, specular, tinted, nonlinear)))
}
