//! Two-sided wrapper of a one-sided reflective BSDF, as Mitsuba's `twosided`.

use super::{Bsdf, BsdfSample, Lobes, Transport};
use crate::scene::desc::Rgb;
use glam::{Vec2, Vec3};

/// Mirrors `wo` and `wi` to the front face when `wo` is below the surface, so both faces show the same BSDF.
#[derive(Debug)]
pub struct TwoSided {
    /// The wrapped BSDF.
    pub inner: Box<dyn Bsdf>,
}

impl TwoSided {
    /// Wraps `inner`.
    pub fn new(inner: Box<dyn Bsdf>) -> Self {
        Self { inner }
    }
}

fn flip(v: Vec3) -> Vec3 {
    Vec3::new(v.x, v.y, -v.z)
}

impl Bsdf for TwoSided {
    fn lobes(&self) -> Lobes {
        self.inner.lobes()
    }

    fn eval(&self, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        if wo.z < 0.0 {
            self.inner.eval(flip(wo), flip(wi), mask)
        } else {
            self.inner.eval(wo, wi, mask)
        }
    }

    fn pdf(&self, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        if wo.z < 0.0 {
            self.inner.pdf(flip(wo), flip(wi), mask)
        } else {
            self.inner.pdf(wo, wi, mask)
        }
    }

    fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2, mask: Lobes, mode: Transport) -> Option<BsdfSample> {
        if wo.z < 0.0 {
            let s = self.inner.sample(flip(wo), u_lobe, u, mask, mode)?;
            Some(BsdfSample { wi: flip(s.wi), ..s })
        } else {
            self.inner.sample(wo, u_lobe, u, mask, mode)
        }
    }

    fn diffuse_constant(&self, wo: Vec3) -> Option<Rgb> {
        self.inner.diffuse_constant(if wo.z < 0.0 { flip(wo) } else { wo })
    }
}
