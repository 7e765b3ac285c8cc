//! From the scene description to BSDF objects.

use super::{Blend, Bsdf, Dielectric, Lambertian, Mirror, OrenNayar, TwoSided};
use crate::scene::desc::BsdfDesc;

/// Builds the BSDF a validated [`BsdfDesc`] describes.
pub fn build_bsdf(desc: &BsdfDesc) -> Box<dyn Bsdf> {
    match desc {
        BsdfDesc::Diffuse { reflectance } => Box::new(Lambertian::new(*reflectance)),
        BsdfDesc::RoughDiffuse { reflectance, alpha } => Box::new(OrenNayar::new(*reflectance, *alpha)),
        BsdfDesc::Mirror { specular_reflectance } => Box::new(Mirror::new(*specular_reflectance)),
        BsdfDesc::Dielectric { int_ior, ext_ior, specular_reflectance, specular_transmittance } => {
            Box::new(Dielectric::new(*int_ior, *ext_ior, *specular_reflectance, *specular_transmittance))
        }
        BsdfDesc::Blend { weight, bsdfs } => {
            Box::new(Blend::new(*weight, build_bsdf(&bsdfs[0]), build_bsdf(&bsdfs[1])))
        }
        BsdfDesc::TwoSided(inner) => Box::new(TwoSided::new(build_bsdf(inner))),
    }
}
