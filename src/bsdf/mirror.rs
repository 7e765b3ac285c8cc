//! The perfect mirror.

use super::{Bsdf, BsdfSample, Lobes, Transport};
use crate::scene::desc::Rgb;
use glam::{Vec2, Vec3};

/// Mirror reflection about the normal in the local frame.
pub fn reflect(wo: Vec3) -> Vec3 {
    Vec3::new(-wo.x, -wo.y, wo.z)
}

/// A Dirac reflection lobe, one-sided like Mitsuba's `conductor` with `material="none"`.
#[derive(Clone, Debug)]
pub struct Mirror {
    /// Reflectance tint.
    pub specular_reflectance: Rgb,
}

impl Mirror {
    /// A mirror with this tint.
    pub fn new(specular_reflectance: Rgb) -> Self {
        Self { specular_reflectance }
    }
}

impl Bsdf for Mirror {
    fn lobes(&self) -> Lobes {
        Lobes::SPECULAR_REFLECTION
    }

    fn eval(&self, _wo: Vec3, _wi: Vec3, _mask: Lobes) -> Rgb {
        Rgb::ZERO
    }

    fn pdf(&self, _wo: Vec3, _wi: Vec3, _mask: Lobes) -> f32 {
        0.0
    }

    fn sample(&self, wo: Vec3, _u_lobe: f32, _u: Vec2, mask: Lobes, _mode: Transport) -> Option<BsdfSample> {
        if !mask.intersects(Lobes::SPECULAR_REFLECTION) || wo.z <= 0.0 {
            return None;
        }
        Some(BsdfSample {
            wi: reflect(wo),
            weight: self.specular_reflectance,
            pdf: 1.0,
            lobe: Lobes::SPECULAR_REFLECTION,
        })
    }
}
