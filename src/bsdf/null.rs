//! `null`: Mitsuba 3's invisible surface. Every ray passes straight through it, unscaled; it is a Dirac
//! transmission lobe in `wi = -wo`, so the integrators treat it like the other specular lobes.

use super::{Bsdf, BsdfSample, Lobes, ShadingPoint, Transport};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// The null BSDF: transmission straight on, weight 1, from both sides.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Null;

impl Bsdf for Null {
    fn lobes(&self) -> Lobes {
        Lobes::SPECULAR_TRANSMISSION
    }

    fn eval(&self, _at: &ShadingPoint, _wo: Vec3, _wi: Vec3, _mask: Lobes) -> Rgb {
        Rgb::ZERO
    }

    fn pdf(&self, _at: &ShadingPoint, _wo: Vec3, _wi: Vec3, _mask: Lobes) -> f32 {
        0.0
    }

    fn sample(
        &self,
        _at: &ShadingPoint,
        wo: Vec3,
        _u_lobe: f32,
        _u: Vec2,
        mask: Lobes,
        _mode: Transport,
    ) -> Option<BsdfSample> {
        (mask.intersects(Lobes::SPECULAR_TRANSMISSION) && wo.z != 0.0).then_some(BsdfSample {
            wi: -wo,
            weight: Rgb::ONE,
            pdf: 1.0,
            lobe: Lobes::SPECULAR_TRANSMISSION,
            eta: 1.0,
        })
    }
}

/// Reads a `<bsdf type="null">`.
pub(crate) fn build(p: &Props, _: &mut super::Nested) -> Result<Arc<dyn Bsdf>> {
    p.finish(&[])?;
    Ok(Arc::new(Null))
}
