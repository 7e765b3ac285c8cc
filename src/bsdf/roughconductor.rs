//! `roughconductor`: Mitsuba 3's rough metal, a microfacet BRDF (Walter et al. 2007, equation 20) with the
//! conductor Fresnel term, one-sided (black when `wo.z <= 0` or `wi.z <= 0`) and one glossy reflection lobe.
//!
//! Parameters as Mitsuba's: `distribution` (`beckmann`, the default, or `ggx`), `alpha` (default 0.1) or both
//! `alpha_u` and `alpha_v`, `sample_visible` (default true), `specular_reflectance` (default 1), and `material`
//! (default `none`, Fresnel 1) or `eta` and `k`.

use super::conductor::{self, ComplexIor};
use super::microfacet::{Microfacet, MicrofacetType};
use super::{Bsdf, BsdfSample, Lobes, Transport};
use crate::scene::desc::Rgb;
use crate::scene::props::Props;
use crate::scene::Result;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// A rough conductor: `f = F(wo.h) D(h) G(wo, wi, h) / (4 cos theta_o cos theta_i)` with `h` the half vector.
#[derive(Clone, Debug, PartialEq)]
pub struct RoughConductor {
    /// The microfacet distribution.
    pub distribution: Microfacet,
    /// The complex index of refraction; `None` for `material="none"`, whose Fresnel term is 1.
    pub ior: Option<ComplexIor>,
    /// Tint (1 for physical realism).
    pub specular_reflectance: Rgb,
}

impl RoughConductor {
    /// A rough conductor of index `ior` (`None`: reflecting everything), tinted.
    pub fn new(distribution: Microfacet, ior: Option<ComplexIor>, specular_reflectance: Rgb) -> Self {
        Self { distribution, ior, specular_reflectance }
    }

    /// Fresnel reflectance times the tint, at cosine `cos_i` between the viewer and the microfacet normal.
    fn fresnel(&self, cos_i: f32) -> Rgb {
        self.ior.map_or(Rgb::ONE, |ior| ior.reflectance(cos_i)) * self.specular_reflectance
    }
}

impl Bsdf for RoughConductor {
    fn lobes(&self) -> Lobes {
        Lobes::GLOSSY_REFLECTION
    }

    fn eval(&self, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        if !mask.intersects(Lobes::GLOSSY_REFLECTION) || wo.z <= 0.0 || wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        let h = (wo + wi).normalize();
        let d = self.distribution.d(h);
        if d == 0.0 {
            return Rgb::ZERO;
        }
        let g = self.distribution.g(wo, wi, h);
        self.fresnel(wo.dot(h)) * (d * g / (4.0 * wo.z * wi.z))
    }

    fn pdf(&self, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        if !mask.intersects(Lobes::GLOSSY_REFLECTION) || wo.z <= 0.0 || wi.z <= 0.0 {
            return 0.0;
        }
        let h = (wo + wi).normalize();
        let (oh, ih) = (wo.dot(h), wi.dot(h));
        if !(oh > 0.0 && ih > 0.0) {
            return 0.0;
        }
        // The normal's density times the Jacobian of reflection, 1 / (4 wi.h) (Walter et al. 2007, eq. 14).
        let m = &self.distribution;
        if m.sample_visible {
            m.d(h) * m.g1(wo, h) / (4.0 * wo.z)
        } else {
            m.pdf(wo, h) / (4.0 * ih)
        }
    }

    fn sample(&self, wo: Vec3, _u_lobe: f32, u: Vec2, mask: Lobes, _mode: Transport) -> Option<BsdfSample> {
        if !mask.intersects(Lobes::GLOSSY_REFLECTION) || wo.z <= 0.0 {
            return None;
        }
        let dist = &self.distribution;
        let (m, pdf_m) = dist.sample(wo, u);
        let om = wo.dot(m);
        let wi = 2.0 * om * m - wo;
        if !(pdf_m > 0.0 && om > 0.0 && wi.z > 0.0) {
            return None;
        }
        // f cos / pdf with the common factors cancelled (Heitz and d'Eon 2014, equation 10, for visible
        // normals; Walter et al. 2007, equation 41, for the whole distribution).
        let w = if dist.sample_visible { dist.g1(wi, m) } else { dist.g(wo, wi, m) * om / (wo.z * m.z) };
        let weight = self.fresnel(om) * w;
        let pdf = pdf_m / (4.0 * om);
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
    let kind = match p.string("distribution")? {
        None => MicrofacetType::Beckmann,
        Some((name, n)) => MicrofacetType::from_name(&name).ok_or_else(|| {
            p.ctx.attr_err(n, "value", format!("unknown distribution \"{name}\"; expected \"beckmann\" or \"ggx\""))
        })?,
    };
    let (alpha_u, alpha_v) = read_alpha(p)?;
    let sample_visible = p.bool_or("sample_visible", true)?;
    let ior = conductor::read_ior(p)?;
    let specular_reflectance = p.color("specular_reflectance", Vec3::ONE, super::unit, "in [0, 1]")?;
    let mut accepted = vec!["distribution", "alpha", "alpha_u", "alpha_v", "sample_visible"];
    accepted.extend(conductor::PARAMS);
    p.finish(&accepted)?;
    let distribution = Microfacet::new(kind, alpha_u, alpha_v, sample_visible);
    Ok(Arc::new(RoughConductor::new(distribution, ior, specular_reflectance)))
}

/// `alpha`, or `alpha_u` and `alpha_v` (both, and not with `alpha`), each positive; default 0.1.
pub(crate) fn read_alpha(p: &Props) -> Result<(f32, f32)> {
    let positive = |name: &str| -> Result<Option<f32>> {
        match p.float(name)? {
            None => Ok(None),
            Some((v, _)) if v > 0.0 => Ok(Some(v)),
            Some((v, n)) => Err(p.ctx.attr_err(n, "value", format!("`{name}` must be positive, found {v}"))),
        }
    };
    let (alpha, u, v) = (positive("alpha")?, positive("alpha_u")?, positive("alpha_v")?);
    match (alpha, u, v) {
        (Some(a), None, None) => Ok((a, a)),
        (None, None, None) => Ok((0.1, 0.1)),
        (None, Some(u), Some(v)) => Ok((u, v)),
        (Some(_), _, _) => {
            let n = p.child("alpha_u").or_else(|| p.child("alpha_v")).unwrap_or(p.node);
            Err(p.ctx.err(n, "give either `alpha` or `alpha_u` and `alpha_v`, not both"))
        }
        (None, _, _) => {
            let n = p.child("alpha_u").or_else(|| p.child("alpha_v")).unwrap_or(p.node);
            Err(p.ctx.err(n, "`alpha_u` and `alpha_v` must be given together"))
        }
    }
}
