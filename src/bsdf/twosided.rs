//! `twosided`: Mitsuba 3's two-sided wrapper of one nested one-sided reflective BSDF (a different BSDF
//! per side is refused).

use super::{Bsdf, BsdfSample, Lobes, Transport};
use crate::scene::desc::Rgb;
use crate::scene::props::Props;
use crate::scene::Result;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// Mirrors `wo` and `wi` to the front face when `wo` is below the surface, so both faces show the same BSDF.
#[derive(Debug)]
pub struct TwoSided {
    /// The wrapped BSDF.
    pub inner: Arc<dyn Bsdf>,
}

impl TwoSided {
    /// Wraps `inner`.
    pub fn new(inner: Arc<dyn Bsdf>) -> Self {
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

/// Reads a `<bsdf type="twosided">` and its nested BSDF.
pub(crate) fn build<'a, 'i>(p: &Props<'_, 'a, 'i>, nested: &mut super::Nested<'_, 'a, 'i>) -> Result<Arc<dyn Bsdf>> {
    let inner = p.objects("bsdf");
    let inner = match inner.as_slice() {
        [one] => *one,
        [_, second] => {
            return Err(p.ctx.err(second.at, "twosided with a different BSDF per side is not supported; give one BSDF"))
        }
        _ => return Err(p.ctx.err(p.node, format!("twosided needs exactly one nested BSDF, found {}", inner.len()))),
    };
    let b = nested(inner)?;
    p.finish(&[])?;
    Ok(Arc::new(TwoSided::new(b)))
}
