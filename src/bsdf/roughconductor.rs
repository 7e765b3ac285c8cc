//! `roughconductor`: Mitsuba 3's rough metal, a microfacet BRDF (Walter et al. 2007, equation 20) with the
//! conductor Fresnel term, one-sided (black when `wo.z <= 0` or `wi.z <= 0`) and one glossy reflection lobe.
//!
//! Parameters as Mitsuba's: `distribution` (`beckmann`, the default, or `ggx`), `alpha` (default 0.1) or both
//! `alpha_u` and `alpha_v`, `sample_visible` (default true), `specular_reflectance` (default 1), and `material`
//! (default `none`, Fresnel 1) or `eta` and `k` (constants or textures).

use super::conductor;
use super::conductor::ConductorIor;
use super::microfacet::Roughness;
use super::{Bsdf, BsdfSample, Lobes, ShadingPoint, Textured, Transport};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// A rough conductor: `f = F(wo.h) D(h) G(wo, wi, h) / (4 cos theta_o cos theta_i)` with `h` the half vector.
#[derive(Clone, Debug, PartialEq)]
pub struct RoughConductor {
    /// The microfacet distribution.
    pub distribution: Roughness,
    /// The complex index of refraction.
    pub ior: ConductorIor,
    /// Tint (1 for physical realism).
    pub specular_reflectance: Textured<Rgb>,
}

impl RoughConductor {
    /// A rough conductor of index `ior` (`None`: reflecting everything, or a [`ConductorIor`]), tinted.
    pub fn new(
        distribution: impl Into<Roughness>,
        ior: impl Into<ConductorIor>,
        specular_reflectance: impl Into<Textured<Rgb>>,
    ) -> Self {
        Self { distribution: distribution.into(), ior: ior.into(), specular_reflectance: specular_reflectance.into() }
    }

    /// Fresnel reflectance times the tint, at cosine `cos_i` between the viewer and the microfacet normal.
    fn fresnel(&self, at: &ShadingPoint, cos_i: f32) -> Rgb {
        self.ior.reflectance(at, cos_i) * self.specular_reflectance.eval(at.uv)
    }
}

impl Bsdf for RoughConductor {
    fn lobes(&self) -> Lobes {
        Lobes::GLOSSY_REFLECTION
    }

    fn eval(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        if !mask.intersects(Lobes::GLOSSY_REFLECTION) || wo.z <= 0.0 || wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        let h = (wo + wi).normalize();
        let m = self.distribution.at(at);
        let d = m.d(h);
        if d == 0.0 {
            return Rgb::ZERO;
        }
        let g = m.g(wo, wi, h);
        self.fresnel(at, wo.dot(h)) * (d * g / (4.0 * wo.z * wi.z))
    }

    fn pdf(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        if !mask.intersects(Lobes::GLOSSY_REFLECTION) {
            return 0.0;
        }
        self.distribution.at(at).reflection_pdf(wo, wi)
    }

    fn sample(
        &self,
        at: &ShadingPoint,
        wo: Vec3,
        _u_lobe: f32,
        u: Vec2,
        mask: Lobes,
        _mode: Transport,
    ) -> Option<BsdfSample> {
        if !mask.intersects(Lobes::GLOSSY_REFLECTION) || wo.z <= 0.0 {
            return None;
        }
        let dist = self.distribution.at(at);
        let (wi, m, pdf) = dist.sample_reflection(wo, u)?;
        let om = wo.dot(m);
        // f cos / pdf with the common factors cancelled (Heitz and d'Eon 2014, equation 10, for visible
        // normals; Walter et al. 2007, equation 41, for the whole distribution).
        let w = if dist.sample_visible { dist.g1(wi, m) } else { dist.g(wo, wi, m) * om / (wo.z * m.z) };
        let weight = self.fresnel(at, om) * w;
        (pdf.is_finite() && weight.is_finite()).then_some(BsdfSample {
            wi,
            weight,
            pdf,
            lobe: Lobes::GLOSSY_REFLECTION,
            eta: 1.0,
        })
    }
}

/// Reads a `<bsdf type="roughconductor">`.
pub(crate) fn build(p: &Props, _: &mut super::Nested) -> Result<Arc<dyn Bsdf>> {
    let roughness = Roughness::read(p)?;
    let ior = conductor::read_ior(p)?;
    let specular_reflectance = p.texture_color("specular_reflectance", Vec3::ONE, super::unit, "in [0, 1]")?;
    p.finish(&[&Roughness::PARAMS[..], &conductor::PARAMS[..]].concat())?;
    Ok(Arc::new(RoughConductor::new(roughness, ior, specular_reflectance)))
}
