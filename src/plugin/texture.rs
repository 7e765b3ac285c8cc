//! The interface of textures (Mitsuba 3's `Texture`), which any plugin parameter may be, and the cache of
//! one scene's textures and decoded images. The texture plugins are in [`crate::texture`]; the loader
//! builds nested textures through `super::xml::Ctx::texture_builder`.

use super::xml::Key;
use crate::bitmap::{first_bad_texel, read_texels, Texels};
use crate::color::Rgb;
use glam::Vec2;
use std::cell::RefCell;
use std::collections::HashMap;
use std::fmt::Debug;
use std::path::{Path, PathBuf};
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

/// The textures and images of one scene being read.
#[derive(Default)]
pub struct TextureCache {
    /// Decoded images, by canonical path and `raw`.
    images: RefCell<HashMap<(PathBuf, bool), Arc<Texels>>>,
    /// Built textures, by element.
    pub(crate) built: RefCell<HashMap<Key, Arc<dyn Texture>>>,
    /// A plugin reads texture coordinates or the tangent.
    uv_read: std::cell::Cell<bool>,
}

impl TextureCache {
    /// Records that a plugin reads texture coordinates or the tangent (a parameter is a texture, or a
    /// roughness is anisotropic).
    pub fn need_uv(&self) {
        self.uv_read.set(true);
    }

    /// Whether a plugin reads texture coordinates or the tangent.
    pub fn uv_read(&self) -> bool {
        self.uv_read.get()
    }

    /// The texels of the image at `path` (decoded from sRGB unless `raw`), read on first use; an image
    /// with a texel that is not finite is refused with that texel's position.
    pub fn image(&self, path: &Path, raw: bool) -> std::result::Result<Arc<Texels>, String> {
        let k = (std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf()), raw);
        if let Some(t) = self.images.borrow().get(&k) {
            return Ok(t.clone());
        }
        let t = read_texels(path, raw)?;
        if let Some((x, y)) = first_bad_texel(&t) {
            return Err(format!("image \"{}\" has a texel that is not finite at pixel ({x}, {y})", path.display()));
        }
        let t = Arc::new(t);
        self.images.borrow_mut().insert(k, t.clone());
        Ok(t)
    }
}
