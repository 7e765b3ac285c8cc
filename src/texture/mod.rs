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

pub(crate) use bitmap::first_bad_texel;
pub use bitmap::{BitmapTexture, FilterType, WrapMode};
pub use checkerboard::Checkerboard;
pub use rawconstant::RawConstant;

use crate::color::Rgb;
use crate::scene::props::Props;
use crate::scene::Result;
use glam::{Affine2, DMat4, DVec2, Vec2};
use std::fmt::Debug;
use std::sync::Arc;

/// A texture: immutable, shared by all threads and by every parameter that references it.
pub trait Texture: std::any::Any + Send + Sync + Debug {
    /// The value at texture coordinates `uv`, as linear RGB (Mitsuba's `eval` in its RGB variants; a
    /// one-channel texture gives grey).
    fn eval(&self, uv: Vec2) -> Rgb;
    /// The value at `uv` as one float (Mitsuba's `eval_1`).
    fn eval_1(&self, uv: Vec2) -> f32;
    /// The gradient of [`Texture::eval_1`] in `(u, v)` (Mitsuba's `eval_1_grad`, which `bumpmap` reads);
    /// `None` for a texture Mitsuba gives no gradient (its `eval_1_grad` throws).
    fn eval_1_grad(&self, _uv: Vec2) -> Option<Vec2> {
        None
    }
    /// The mean over the texture's domain (Mitsuba's `mean`).
    fn mean(&self) -> f32;
    /// The largest value of any channel (Mitsuba's `max`).
    fn max(&self) -> f32;
    /// False for textures that are the same everywhere (Mitsuba's `is_spatially_varying`).
    fn is_spatially_varying(&self) -> bool {
        true
    }
    /// Why the texture cannot stand for a float (Mitsuba's `eval_1` throws for it), if it cannot: the
    /// reader refuses it where a float is expected.
    fn float_refusal(&self) -> Option<String> {
        None
    }
}

/// A parameter that is a constant or a texture: `Textured<Rgb>` for colours, `Textured<f32>` for floats.
#[derive(Clone, Debug)]
pub enum Textured<T> {
    /// The same value everywhere.
    Constant(T),
    /// A texture evaluated at the hit's texture coordinates.
    Texture(Arc<dyn Texture>),
}

impl<T> From<T> for Textured<T> {
    fn from(c: T) -> Self {
        Textured::Constant(c)
    }
}

/// Constants are equal by value, textures by identity (the same texture object).
impl<T: PartialEq> PartialEq for Textured<T> {
    fn eq(&self, o: &Self) -> bool {
        match (self, o) {
            (Textured::Constant(a), Textured::Constant(b)) => a == b,
            (Textured::Texture(a), Textured::Texture(b)) => Arc::ptr_eq(a, b),
            _ => false,
        }
    }
}

impl<T: Copy> Textured<T> {
    /// The constant, for a parameter that is not a texture.
    pub fn constant(&self) -> Option<T> {
        match self {
            Textured::Constant(c) => Some(*c),
            Textured::Texture(_) => None,
        }
    }
}

impl Textured<Rgb> {
    /// The colour at texture coordinates `uv`.
    #[inline]
    pub fn eval(&self, uv: Vec2) -> Rgb {
        match self {
            Textured::Constant(c) => *c,
            Textured::Texture(t) => t.eval(uv),
        }
    }

    /// The colour as one float (Mitsuba's `eval_1`): a constant colour's mean channel, as its `srgb`
    /// spectrum gives in RGB variants.
    #[inline]
    pub fn eval_1(&self, uv: Vec2) -> f32 {
        match self {
            Textured::Constant(c) => (c.x + c.y + c.z) / 3.0,
            Textured::Texture(t) => t.eval_1(uv),
        }
    }

    /// The mean over the surface (a constant colour's mean channel, as Mitsuba's `srgb`).
    pub fn mean(&self) -> f32 {
        match self {
            Textured::Constant(c) => (c.x + c.y + c.z) / 3.0,
            Textured::Texture(t) => t.mean(),
        }
    }

    /// The largest channel anywhere.
    pub fn max(&self) -> f32 {
        match self {
            Textured::Constant(c) => c.max_element(),
            Textured::Texture(t) => t.max(),
        }
    }
}

impl Textured<f32> {
    /// The value at texture coordinates `uv`.
    #[inline]
    pub fn eval(&self, uv: Vec2) -> f32 {
        match self {
            Textured::Constant(c) => *c,
            Textured::Texture(t) => t.eval_1(uv),
        }
    }

    /// The mean over the surface.
    pub fn mean(&self) -> f32 {
        match self {
            Textured::Constant(c) => *c,
            Textured::Texture(t) => t.mean(),
        }
    }
}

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
