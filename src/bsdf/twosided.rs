//! `twosided`: Mitsuba 3's two-sided wrapper of one-sided reflective BSDFs: one nested BSDF seen from both
//! sides, or two, the first on the front face and the second on the back.

use super::{Bsdf, BsdfSample, Lobes, ShadingPoint, Transport};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// Mirrors `wo` and `wi` to the front face when `wo` is below the surface, and there uses the back BSDF.
#[derive(Debug)]
pub struct TwoSided {
    /// The BSDF of the front face.
    pub front: Arc<dyn Bsdf>,
    /// The BSDF of the back face, seen as if it were a front face.
    pub back: Arc<dyn Bsdf>,
}

impl TwoSided {
    /// The same BSDF on both faces.
    pub fn new(inner: Arc<dyn Bsdf>) -> Self {
        Self { front: inner.clone(), back: inner }
    }

    /// `front` on the front face and `back` on the back.
    pub fn with_back(front: Arc<dyn Bsdf>, back: Arc<dyn Bsdf>) -> Self {
        Self { front, back }
    }

    /// The BSDF seen from `wo`, and `wo`'s frame flipped to its front side.
    fn side(&self, wo: Vec3) -> (&dyn Bsdf, bool) {
        if wo.z < 0.0 {
            (&*self.back, true)
        } else {
            (&*self.front, false)
        }
    }
}

fn flip(v: Vec3) -> Vec3 {
    Vec3::new(v.x, v.y, -v.z)
}

fn flip_if(v: Vec3, f: bool) -> Vec3 {
    if f {
        flip(v)
    } else {
        v
    }
}

impl Bsdf for TwoSided {
    fn lobes(&self) -> Lobes {
        self.front.lobes() | self.back.lobes()
    }

    fn eval(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        let (b, f) = self.side(wo);
        b.eval(at, flip_if(wo, f), flip_if(wi, f), mask)
    }

    fn pdf(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        let (b, f) = self.side(wo);
        b.pdf(at, flip_if(wo, f), flip_if(wi, f), mask)
    }

    fn sample(
        &self,
        at: &ShadingPoint,
        wo: Vec3,
        u_lobe: f32,
        u: Vec2,
        mask: Lobes,
        mode: Transport,
    ) -> Option<BsdfSample> {
        let (b, f) = self.side(wo);
        let s = b.sample(at, flip_if(wo, f), u_lobe, u, mask, mode)?;
        Some(BsdfSample { wi: flip_if(s.wi, f), ..s })
    }

    fn diffuse_constant(&self, at: &ShadingPoint, wo: Vec3) -> Option<Rgb> {
        let (b, f) = self.side(wo);
        b.diffuse_constant(at, flip_if(wo, f))
    }
}

/// Reads a `<bsdf type="twosided">` and its one or two nested BSDFs.
pub(crate) fn build<'a, 'i>(p: &Props<'_, 'a, 'i>, nested: &mut super::Nested<'_, 'a, 'i>) -> Result<Arc<dyn Bsdf>> {
    let inner = p.objects("bsdf");
    let b = match inner.as_slice() {
        [one] => TwoSided::new(nested(*one)?),
        [front, back] => TwoSided::with_back(nested(*front)?, nested(*back)?),
        _ => return Err(p.ctx.err(p.node, format!("twosided needs one or two nested BSDFs, found {}", inner.len()))),
    };
    p.finish(&[])?;
    Ok(Arc::new(b))
}
