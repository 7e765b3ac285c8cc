//! TEMPORARY stand-in until the BSDF branch lands: everything is Lambertian.
use super::{Bsdf, BsdfSample, Lobes, Transport};
use crate::sampling::{cosine_hemisphere_pdf, square_to_cosine_hemisphere};
use crate::scene::desc::{BsdfDesc, Rgb};
use glam::{Vec2, Vec3};
#[derive(Debug)]
struct Lambert(Rgb);
impl Bsdf for Lambert {
    fn lobes(&self) -> Lobes {
        Lobes::DIFFUSE
    }
    fn eval(&self, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        if !mask.intersects(Lobes::DIFFUSE) || wo.z <= 0.0 || wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        self.0 * std::f32::consts::FRAC_1_PI
    }
    fn pdf(&self, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        if !mask.intersects(Lobes::DIFFUSE) || wo.z <= 0.0 {
            return 0.0;
        }
        cosine_hemisphere_pdf(wi.z)
    }
    fn sample(&self, wo: Vec3, _ul: f32, u: Vec2, mask: Lobes, _m: Transport) -> Option<BsdfSample> {
        if !mask.intersects(Lobes::DIFFUSE) || wo.z <= 0.0 {
            return None;
        }
        let wi = square_to_cosine_hemisphere(u);
        Some(BsdfSample { wi, weight: self.0, pdf: cosine_hemisphere_pdf(wi.z), lobe: Lobes::DIFFUSE })
    }
}
/// Builds a BSDF.
pub fn build_bsdf(d: &BsdfDesc) -> Box<dyn Bsdf> {
    match d {
        BsdfDesc::Diffuse { reflectance } | BsdfDesc::RoughDiffuse { reflectance, .. } => Box::new(Lambert(*reflectance)),
        BsdfDesc::TwoSided(b) => build_bsdf(b),
        _ => Box::new(Lambert(Rgb::splat(0.5))),
    }
}
