//! `conductor` with `material="none"` (Mitsuba 3's default): the perfect mirror, tinted by
//! `specular_reflectance`. Other materials and `eta`/`k` are refused until conductors are complete.

use super::{Bsdf, BsdfSample, Lobes, Transport};
use crate::scene::desc::Rgb;
use crate::scene::props::Props;
use crate::scene::Result;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// Mirror reflection about the normal in the local frame.
pub fn reflect(wo: Vec3) -> Vec3 {
    Vec3::new(-wo.x, -wo.y, wo.z)
}

/// A Dirac reflection lobe, one-sided like Mitsuba's `conductor` with `material="none"`.
#[derive(Clone, Debug, PartialEq)]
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

/// Reads a `<bsdf type="conductor">`.
pub(crate) fn build(p: &Props, _: &mut super::Nested) -> Result<Arc<dyn Bsdf>> {
    let only = "only material=\"none\" (a perfect mirror)";
    for name in ["eta", "k"] {
        if let Some(n) = p.child(name) {
            return Err(p.ctx.attr_err(n, "name", format!("conductor `{name}` is not supported; {only}")));
        }
    }
    if let Some((m, n)) = p.string("material")? {
        if m != "none" {
            return Err(p.ctx.attr_err(n, "value", format!("conductor material \"{m}\" is not supported; {only}")));
        }
    }
    let specular_reflectance = p.color("specular_reflectance", Vec3::ONE, super::unit, "in [0, 1]")?;
    p.finish(&["material", "specular_reflectance"])?;
    Ok(Arc::new(Mirror::new(specular_reflectance)))
}
