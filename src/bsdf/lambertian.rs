//! The Lambertian BRDF.

use super::{Bsdf, BsdfSample, Lobes, Transport};
use crate::sampling::{cosine_hemisphere_pdf, square_to_cosine_hemisphere};
use crate::scene::desc::Rgb;
use glam::{Vec2, Vec3};
use std::f32::consts::FRAC_1_PI;

/// Ideal diffuse reflection, one-sided like Mitsuba's `diffuse`: `f = reflectance / pi`.
#[derive(Clone, Debug)]
pub struct Lambertian {
    /// Albedo.
    pub reflectance: Rgb,
}

impl Lambertian {
    /// A Lambertian BRDF with this albedo.
    pub fn new(reflectance: Rgb) -> Self {
        Self { reflectance }
    }
}

impl Bsdf for Lambertian {
    fn lobes(&self) -> Lobes {
        Lobes::DIFFUSE
    }

    fn eval(&self, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        if !mask.intersects(Lobes::DIFFUSE) || wo.z <= 0.0 || wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        self.reflectance * FRAC_1_PI
    }

    fn pdf(&self, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        if !mask.intersects(Lobes::DIFFUSE) || wo.z <= 0.0 || wi.z <= 0.0 {
            return 0.0;
        }
        cosine_hemisphere_pdf(wi.z)
    }

    fn sample(&self, wo: Vec3, _u_lobe: f32, u: Vec2, mask: Lobes, _mode: Transport) -> Option<BsdfSample> {
        if !mask.intersects(Lobes::DIFFUSE) || wo.z <= 0.0 {
            return None;
        }
        let wi = square_to_cosine_hemisphere(u);
        if wi.z <= 0.0 {
            return None;
        }
        Some(BsdfSample { wi, weight: self.reflectance, pdf: cosine_hemisphere_pdf(wi.z), lobe: Lobes::DIFFUSE })
    }
}
