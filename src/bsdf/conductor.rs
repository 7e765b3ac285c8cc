//! `conductor`: a smooth metal, a Dirac reflection lobe weighted by the conductor Fresnel term of its complex
//! index of refraction, and tinted by `specular_reflectance`. Mitsuba 3's parameters: a `material` name (see
//! [`conductor_data`](super::conductor_data)) or `eta` and `k`, constants or textures; the default
//! `material="none"` is the perfect mirror, which reflects everything.

use super::fresnel;
use super::{Bsdf, BsdfSample, Lobes, ShadingPoint, Textured, Transport};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// Mirror reflection about the normal in the local frame.
pub fn reflect(wo: Vec3) -> Vec3 {
    Vec3::new(-wo.x, -wo.y, wo.z)
}

/// The complex index of refraction `eta + i k` of a conductor, per channel, relative to the exterior.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComplexIor {
    /// Real part.
    pub eta: Rgb,
    /// Imaginary part (the extinction coefficient).
    pub k: Rgb,
}

impl ComplexIor {
    /// The Fresnel reflectance at `cos_i > 0`.
    pub fn reflectance(&self, cos_i: f32) -> Rgb {
        fresnel::conductor(cos_i, self.eta, self.k)
    }
}

/// The parameters every conductor reads (`conductor`, `roughconductor`).
pub(crate) const PARAMS: [&str; 4] = ["material", "eta", "k", "specular_reflectance"];

/// A conductor's index of refraction: none (the perfect mirror), one everywhere, or `eta` and `k` read at the
/// hit where either is a texture (Mitsuba's `props.texture("eta")` and `props.texture("k")`).
#[derive(Clone, Debug, PartialEq)]
pub enum ConductorIor {
    /// `material="none"` (or `eta = 0, k = 1`): Fresnel reflectance 1.
    Mirror,
    /// The same index everywhere.
    Constant(ComplexIor),
    /// `eta` and `k`, either or both a texture.
    Textured {
        /// Real part.
        eta: Textured<Rgb>,
        /// Imaginary part.
        k: Textured<Rgb>,
    },
}

impl From<Option<ComplexIor>> for ConductorIor {
    fn from(ior: Option<ComplexIor>) -> Self {
        ior.map_or(ConductorIor::Mirror, ConductorIor::Constant)
    }
}

impl ConductorIor {
    /// The Fresnel reflectance at `cos_i > 0` at the shading point `at`.
    #[inline]
    pub fn reflectance(&self, at: &ShadingPoint, cos_i: f32) -> Rgb {
        match self {
            ConductorIor::Mirror => Rgb::ONE,
            ConductorIor::Constant(ior) => ior.reflectance(cos_i),
            ConductorIor::Textured { eta, k } => fresnel::conductor(cos_i, eta.eval(at.uv), k.eval(at.uv)),
        }
    }
}

/// Reads a conductor's `material` or `eta`/`k` (Mitsuba 3's rules: either a material or the two values,
/// `material="none"` by default); `eta = 0, k = 1` is the perfect mirror, whose reflectance is 1.
pub(crate) fn read_ior(p: &Props) -> Result<ConductorIor> {
    let material = p.string("material")?;
    let explicit = p.given("eta").or_else(|| p.given("k"));
    let ior = match (material, explicit) {
        (Some((m, n)), Some(_)) if m != "none" => {
            return Err(p.ctx.attr_err(
                n,
                "value",
                format!("give either `material` or `eta` and `k`, not both (material \"{m}\")"),
            ));
        }
        (Some((m, n)), None) if m != "none" => match super::conductor_data::MATERIALS.iter().find(|e| e.0 == m) {
            Some(&(_, eta, k)) => ComplexIor { eta: Vec3::from(eta), k: Vec3::from(k) },
            None => {
                let names: Vec<&str> = super::conductor_data::MATERIALS.iter().map(|e| e.0).collect();
                return Err(p.ctx.attr_err(
                    n,
                    "value",
                    format!("unknown conductor material \"{m}\"; known: none, {}", names.join(", ")),
                ));
            }
        },
        _ => {
            let ok = |c: f32| c >= 0.0 && c.is_finite();
            let eta = p.texture_color("eta", Vec3::ZERO, ok, "finite and >= 0")?;
            let k = p.texture_color("k", Vec3::ONE, ok, "finite and >= 0")?;
            match (eta.constant(), k.constant()) {
                (Some(eta), Some(k)) => ComplexIor { eta, k },
                _ => return Ok(ConductorIor::Textured { eta, k }),
            }
        }
    };
    Ok(if ior == (ComplexIor { eta: Vec3::ZERO, k: Vec3::ONE }) {
        ConductorIor::Mirror
    } else {
        ConductorIor::Constant(ior)
    })
}

/// A Dirac reflection lobe, one-sided like Mitsuba's `conductor`.
#[derive(Clone, Debug, PartialEq)]
pub struct Conductor {
    /// Reflectance tint.
    pub specular_reflectance: Textured<Rgb>,
    /// The index of refraction.
    pub ior: ConductorIor,
}

impl Conductor {
    /// The perfect mirror with this tint (`material="none"`).
    pub fn mirror(specular_reflectance: impl Into<Textured<Rgb>>) -> Self {
        Self { specular_reflectance: specular_reflectance.into(), ior: ConductorIor::Mirror }
    }

    /// A metal of complex index `ior`, tinted.
    pub fn new(specular_reflectance: impl Into<Textured<Rgb>>, ior: ComplexIor) -> Self {
        Self { specular_reflectance: specular_reflectance.into(), ior: ConductorIor::Constant(ior) }
    }
}

impl Bsdf for Conductor {
    fn lobes(&self) -> Lobes {
        Lobes::SPECULAR_REFLECTION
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
        _u_lobe: f32,
        _u: Vec2,
        mask: Lobes,
        _mode: Transport,
    ) -> Option<BsdfSample> {
        if !mask.intersects(Lobes::SPECULAR_REFLECTION) || wo.z <= 0.0 {
            return None;
        }
        let f = self.ior.reflectance(at, wo.z);
        Some(BsdfSample {
            wi: reflect(wo),
            weight: self.specular_reflectance.eval(at.uv) * f,
            pdf: 1.0,
            lobe: Lobes::SPECULAR_REFLECTION,
            eta: 1.0,
        })
    }
}

/// Reads a `<bsdf type="conductor">`.
pub(crate) fn build(p: &Props, _: &mut super::Nested) -> Result<Arc<dyn Bsdf>> {
    let ior = read_ior(p)?;
    let specular_reflectance = p.texture_color("specular_reflectance", Vec3::ONE, super::unit, "in [0, 1]")?;
    p.finish(&PARAMS)?;
    Ok(Arc::new(Conductor { specular_reflectance, ior }))
}
