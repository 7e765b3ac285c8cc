//! `diffuse`: Mitsuba 3's ideal diffuse reflection, the Lambertian BRDF (`reflectance`, default 0.5).

use super::{Bsdf, BsdfSample, Lobes, ShadingPoint, Textured, Transport};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
use crate::sampling::{cosine_hemisphere_pdf, square_to_cosine_hemisphere};
use glam::{Vec2, Vec3};
use std::f32::consts::FRAC_1_PI;
use std::sync::Arc;

/// Ideal diffuse reflection, one-sided like Mitsuba's `diffuse`: `f = reflectance / pi`.
#[derive(Clone, Debug, PartialEq)]
pub struct Lambertian {
    /// Albedo.
    pub reflectance: Textured<Rgb>,
}

impl Lambertian {
    /// A Lambertian BRDF with this albedo.
    pub fn new(reflectance: impl Into<Textured<Rgb>>) -> Self {
        Self { reflectance: reflectance.into() }
    }
}

/// Pdf of the cosine-weighted sampling shared by the one-sided diffuse BSDFs: zero unless the mask holds
/// the diffuse lobe and both directions lie on the front side.
pub(super) fn diffuse_lobe_pdf(wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
    if !mask.intersects(Lobes::DIFFUSE) || wo.z <= 0.0 || wi.z <= 0.0 {
        return 0.0;
    }
    cosine_hemisphere_pdf(wi.z)
}

/// A cosine-weighted front-side direction and its pdf, for the one-sided diffuse BSDFs.
pub(super) fn sample_diffuse_lobe(wo: Vec3, u: Vec2, mask: Lobes) -> Option<(Vec3, f32)> {
    if !mask.intersects(Lobes::DIFFUSE) || wo.z <= 0.0 {
        return None;
    }
    let wi = square_to_cosine_hemisphere(u);
    (wi.z > 0.0).then(|| (wi, cosine_hemisphere_pdf(wi.z)))
}

impl Bsdf for Lambertian {
    fn lobes(&self) -> Lobes {
        Lobes::DIFFUSE
    }

    fn eval(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        if !mask.intersects(Lobes::DIFFUSE) || wo.z <= 0.0 || wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        self.reflectance.eval(at.uv) * FRAC_1_PI
    }

    fn pdf(&self, _at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        diffuse_lobe_pdf(wo, wi, mask)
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
        let (wi, pdf) = sample_diffuse_lobe(wo, u, mask)?;
        Some(BsdfSample { wi, weight: self.reflectance.eval(at.uv), pdf, lobe: Lobes::DIFFUSE, eta: 1.0 })
    }

    fn diffuse_constant(&self, at: &ShadingPoint, wo: Vec3) -> Option<Rgb> {
        Some(if wo.z > 0.0 { self.reflectance.eval(at.uv) * FRAC_1_PI } else { Rgb::ZERO })
    }
}

/// Reads a `<bsdf type="diffuse">`.
pub(crate) fn build(p: &Props, _: &mut super::Nested) -> Result<Arc<dyn Bsdf>> {
    let reflectance = p.texture_color("reflectance", Vec3::splat(0.5), super::unit, "in [0, 1]")?;
    p.finish(&["reflectance"])?;
    Ok(Arc::new(Lambertian::new(reflectance)))
}
