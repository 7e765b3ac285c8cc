//! `normalmap`: Mitsuba 3's normal-map adapter. The texture's colour `c` is the perturbed normal
//! `2 c - 1` in the local shading frame (`(0.5, 0.5, 1)` leaves the surface as it is); the nested BSDF is
//! queried in the frame around it (see [`super::perturbed`], which also reads `flip_invalid_normals` and
//! `use_shadowing_function`).
//!
//! The texture is read with [`super::Textured::eval`], as Mitsuba's `eval_3`: a normal map in an 8-bit
//! image needs `raw="true"`, or its texels are decoded from sRGB first, in both renderers.

use super::perturbed;
use super::perturbed::FrameMap;
use super::{Bsdf, ShadingPoint, Textured};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::Vec3;
use std::sync::Arc;

/// Normals from a texture.
#[derive(Debug)]
pub struct NormalMap {
    /// The encoded normals, `(n + 1) / 2`.
    pub normals: Textured<Rgb>,
}

impl FrameMap for NormalMap {
    #[inline]
    fn perturbation(&self, at: &ShadingPoint) -> Vec3 {
        2.0 * self.normals.eval(at.uv) - Vec3::ONE
    }
}

/// Reads a `<bsdf type="normalmap">`: its `normalmap` texture and one nested BSDF.
pub(crate) fn build<'a, 'i>(p: &Props<'_, 'a, 'i>, nested: &mut super::Nested<'_, 'a, 'i>) -> Result<Arc<dyn Bsdf>> {
    if p.given("normalmap").is_none() {
        return Err(p.ctx.err(p.node, "normalmap needs its normals: a texture (or colour) named `normalmap`"));
    }
    let normals = p.texture_color("normalmap", Rgb::ZERO, f32::is_finite, "finite")?;
    let b = perturbed::read(p, nested, NormalMap { normals })?;
    p.finish(&[&["normalmap"][..], &perturbed::PARAMS[..]].concat())?;
    Ok(b)
}
