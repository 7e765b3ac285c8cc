//! Textures: values that vary over a surface with its texture coordinates (Mitsuba 3's `Texture`), one
//! file per Mitsuba plugin, registered in `PLUGINS`.
//!
//! A texture is evaluated at a hit's `uv` ([`crate::geometry::SurfacePoint::uv`]) as RGB
//! ([`Texture::eval`]) or as one float ([`Texture::eval_1`]), and reports its mean (Mitsuba uses it for
//! sampling weights). A plugin parameter that Mitsuba reads with `props.texture(...)` is read here as a
//! [`Textured`] value: a constant, or a texture (nested, or a `<ref>` to a top-level `<texture id>`),
//! which is what a BSDF holds and evaluates at the hit's `uv` ([`crate::bsdf::ShadingPoint`]).

mod bitmap;
mod checkerboard;
mod rawconstant;

pub use bitmap::{BitmapTexture, FilterType, WrapMode};
pub use checkerboard::Checkerboard;
pub use rawconstant::RawConstant;

pub use crate::plugin::texture::{Texture, Textured};

use crate::plugin::{Props, Result};
use glam::{Affine2, DMat4, DVec2, Vec2};
use std::sync::Arc;

/// Mitsuba's `to_uv`: a 2D affine map applied to the texture coordinates before a lookup, read from a
/// `<transform>` as Mitsuba's `AffineTransform4f::extract()` reads it: the upper-left 2x2 of the 4x4 and
/// its translation column, the z row and column left out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UvTransform(pub Affine2);

impl UvTransform {
    /// The identity.
    pub const IDENTITY: Self = Self(Affine2::IDENTITY);

    /// The 2D part of a `<transform>`.
    pub fn from_transform(m: &DMat4) -> Self {
        let (x, y, t) = (m.x_axis, m.y_axis, m.w_axis);
        let c = |v: DVec2| v.as_vec2();
        Self(Affine2::from_cols(c(DVec2::new(x.x, x.y)), c(DVec2::new(y.x, y.y)), c(DVec2::new(t.x, t.y))))
    }

    /// `uv` mapped.
    #[inline]
    pub fn apply(&self, uv: Vec2) -> Vec2 {
        self.0.transform_point2(uv)
    }

    /// Reads the optional `to_uv` of a texture plugin.
    pub(crate) fn read(p: &Props) -> Result<Self> {
        let Some((m, node)) = p.transform("to_uv")? else { return Ok(Self::IDENTITY) };
        let t = Self::from_transform(&m);
        if !(t.0.matrix2.is_finite() && t.0.translation.is_finite()) {
            return Err(p.ctx.err(node, "`to_uv` does not fit in single precision"));
        }
        Ok(t)
    }
}

/// Reads one `<texture>` of a plugin.
pub(crate) type BuildFn = fn(&Props) -> Result<Arc<dyn Texture>>;

/// The texture plugins, by Mitsuba name.
pub(crate) const PLUGINS: &[(&str, BuildFn)] =
    &[("bitmap", bitmap::build), ("checkerboard", checkerboard::build), ("rawconstant", rawconstant::build)];
