//! `thindielectric`: a thin pane of glass (Mitsuba 3's defaults: `int_ior` "bk7", `ext_ior` "air", both tints
//! 1). Light is reflected or passes straight through; the reflectance sums the pane's internal reflections,
//! `R + T R T + T R^3 T + ... = 2 R / (1 + R)` for the exact Fresnel reflectance `R` of one face.

use super::dielectric::{read_interface, sample_interface, INTERFACE_PARAMS};
use super::{fresnel, Bsdf, BsdfSample, Lobes, ShadingPoint, Textured, Transport};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// A thin dielectric sheet, two-sided; its transmission does not bend the ray.
#[derive(Clone, Debug, PartialEq)]
pub struct ThinDielectric {
    /// Index of the pane over the surrounding medium's.
    pub eta: f32,
    /// Tint of reflection.
    pub specular_reflectance: Textured<Rgb>,
    /// Tint of transmission.
    pub specular_transmittance: Textured<Rgb>,
}

impl ThinDielectric {
    /// A pane of index `int_ior` in a medium of index `ext_ior`.
    pub fn new(
        int_ior: f32,
        ext_ior: f32,
        specular_reflectance: impl Into<Textured<Rgb>>,
        specular_transmittance: impl Into<Textured<Rgb>>,
    ) -> Self {
        debug_assert!(int_ior > 0.0 && ext_ior > 0.0);
        Self {
            eta: int_ior / ext_ior,
            specular_reflectance: specular_reflectance.into(),
            specular_transmittance: specular_transmittance.into(),
        }
    }

    /// The pane's reflectance at `|cos_i|`, internal reflections included.
    pub fn reflectance(&self, cos_i: f32) -> f32 {
        let r = fresnel::dielectric(cos_i.abs(), self.eta);
        2.0 * r / (1.0 + r)
    }
}

impl Bsdf for ThinDielectric {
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
        let tints = (&self.specular_reflectance, &self.specular_transmittance);
        // Both sides see the same pane: no index change, so radiance and importance alike pass unscaled.
        sample_interface(at, wo, u_lobe, mask, mode, self.reflectance(wo.z), tints, || Some((-wo, 1.0)))
    }
}

/// Reads a `<bsdf type="thindielectric">`.
pub(crate) fn build(p: &Props, _: &mut super::Nested) -> Result<Arc<dyn Bsdf>> {
    let (eta, tint_r, tint_t) = read_interface(p)?;
    p.finish(&INTERFACE_PARAMS)?;
    Ok(Arc::new(ThinDielectric::new(eta, 1.0, tint_r, tint_t)))
}
