//! `bumpmap`: Mitsuba 3's bump-map adapter. A height field `h` (the nested texture's float, times
//! `scale`) moves the surface along its shading normal; the perturbed normal is that of the moved surface,
//! ignoring the normal's own change over the surface (Blinn 1978, as Mitsuba):
//! `dp_du' = dp_du + n (dh/du - n . dp_du)`, `dp_dv'` alike, `n' = dp_du' x dp_dv'` turned to the
//! geometric normal's side. The nested BSDF is queried in the frame around `n'` (see [`super::perturbed`],
//! which also reads `flip_invalid_normals` and `use_shadowing_function`).
//!
//! Only a constant height shifts nothing: the texture needs a gradient ([`crate::texture::Texture::eval_1_grad`]):
//! `bitmap` (zero with `nearest` filtering, as Mitsuba's) and `rawconstant`; a `checkerboard`, which
//! Mitsuba gives none, is refused.

use super::perturbed;
use super::perturbed::FrameMap;
use super::{Bsdf, ShadingPoint};
use crate::plugin::Props;
use crate::plugin::Result;
use crate::texture::Texture;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// Normals from the gradient of a height field.
#[derive(Debug)]
pub struct BumpMap {
    /// The height field.
    pub height: Arc<dyn Texture>,
    /// Mitsuba's `scale`: the gradient's multiplier.
    pub scale: f32,
}

impl FrameMap for BumpMap {
    #[inline]
    fn perturbation(&self, at: &ShadingPoint) -> Vec3 {
        let g = self.scale * self.height.eval_1_grad(at.uv).unwrap_or(Vec2::ZERO);
        let du = at.dp_du + Vec3::Z * (g.x - at.dp_du.z);
        let dv = at.dp_dv + Vec3::Z * (g.y - at.dp_dv.z);
        let n = du.cross(dv);
        if at.ng.dot(n) < 0.0 {
            -n
        } else {
            n
        }
    }
}

/// Reads a `<bsdf type="bumpmap">`: one nested texture (whatever its name), one nested BSDF and `scale`.
pub(crate) fn build<'a, 'i>(p: &Props<'_, 'a, 'i>, nested: &mut super::Nested<'_, 'a, 'i>) -> Result<Arc<dyn Bsdf>> {
    let ctx = p.ctx;
    let textures = p.objects("texture");
    let [tex] = textures.as_slice() else {
        return Err(ctx.err(p.node, format!("bumpmap needs exactly one nested texture, found {}", textures.len())));
    };
    let height = ctx.build_texture(*tex)?;
    if let Some(why) = height.float_refusal() {
        return Err(ctx.err(tex.at, format!("the bump map's height: {why}")));
    }
    if height.eval_1_grad(Vec2::ZERO).is_none() {
        let ty = tex.node.attribute("type").unwrap_or("?");
        return Err(
            ctx.err(tex.at, format!("a `{ty}` texture has no gradient for bumpmap (as in Mitsuba); use a bitmap"))
        );
    }
    let scale = p.float_in("scale", 1.0, f32::is_finite, "finite")?;
    let b = perturbed::read(p, nested, BumpMap { height, scale })?;
    p.finish(&[&["scale"][..], &perturbed::PARAMS[..]].concat())?;
    Ok(b)
}
