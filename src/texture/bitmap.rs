//! `bitmap`: Mitsuba 3's image texture (`src/textures/bitmap.cpp`): `filename` (OpenEXR, HDR, PNG, JPEG,
//! BMP, TGA), `raw` (false: 8- and 16-bit images are decoded from sRGB), `filter_type` (`bilinear`,
//! `nearest`), `wrap_mode` (`repeat`, `mirror`, `clamp`), `to_uv`, and `accel` (read and ignored: it
//! selects CUDA's texture hardware).
//!
//! The lookup is Mitsuba's (Dr.Jit's `Texture`): the image's first row is `v = 0`, texel `(i, j)` has its
//! centre at `((i + 1/2) / w, (j + 1/2) / h)`; bilinear interpolation blends the four texels around
//! `uv * (w, h) - 1/2`, each of the four wrapped on its own; nearest takes texel `floor(uv * (w, h))`,
//! wrapped. Grey images have one channel (their RGB value is grey); the float value of an RGB image is its
//! luminance, and its mean the mean luminance of its texels.

use super::{Texture, UvTransform};
use crate::bitmap::Texels;
use crate::color::{luminance, Rgb};
use crate::plugin::Props;
use crate::plugin::Result;
use glam::Vec2;
use std::sync::Arc;

/// How texels are interpolated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FilterType {
    /// The texel under the point.
    Nearest,
    /// The four texels around the point, blended bilinearly.
    Bilinear,
}

/// What lies outside `[0, 1]^2`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WrapMode {
    /// The image tiled.
    Repeat,
    /// The image tiled, every other tile mirrored.
    Mirror,
    /// The edge texels extended.
    Clamp,
}

impl WrapMode {
    /// Texel index `i` of a row or column of `n` texels, wrapped into `0..n`.
    #[inline]
    pub fn wrap(self, i: i64, n: i64) -> usize {
        (match self {
            WrapMode::Repeat => i.rem_euclid(n),
            WrapMode::Clamp => i.clamp(0, n - 1),
            WrapMode::Mirror => {
                let m = i.rem_euclid(2 * n);
                if m < n {
                    m
                } else {
                    2 * n - 1 - m
                }
            }
        }) as usize
    }
}

/// An image texture.
#[derive(Clone, Debug)]
pub struct BitmapTexture {
    /// The texels, shared by every texture reading the same file with the same `raw`.
    pub image: Arc<Texels>,
    /// Interpolation.
    pub filter: FilterType,
    /// Outside `[0, 1]^2`.
    pub wrap: WrapMode,
    /// Mitsuba's `to_uv`.
    pub to_uv: UvTransform,
    mean: f32,
    max: f32,
}

impl BitmapTexture {
    /// A texture of `image` (finite texels, at least one pixel, 1 or 3 channels).
    pub fn new(image: Arc<Texels>, filter: FilterType, wrap: WrapMode, to_uv: UvTransform) -> Self {
        let n = (image.width as usize * image.height as usize).max(1);
        let (mut sum, mut max) = (0.0f64, f32::NEG_INFINITY);
        for i in 0..n {
            let c = texel(&image, i);
            sum += if image.channels == 1 { c.x as f64 } else { luminance(c) as f64 };
            max = max.max(c.max_element());
        }
        Self { image, filter, wrap, to_uv, mean: (sum / n as f64) as f32, max }
    }

    /// Texel `(x, y)` after wrapping, as RGB.
    #[inline]
    fn at(&self, x: i64, y: i64) -> Rgb {
        let (w, h) = (self.image.width as i64, self.image.height as i64);
        let (x, y) = (self.wrap.wrap(x, w), self.wrap.wrap(y, h));
        texel(&self.image, y * w as usize + x)
    }

    /// The interpolated value at `uv` (before `to_uv`), as RGB.
    #[inline]
    fn lookup(&self, uv: Vec2) -> Rgb {
        let res = Vec2::new(self.image.width as f32, self.image.height as f32);
        let uv = self.to_uv.apply(uv);
        match self.filter {
            FilterType::Nearest => {
                let p = (uv * res).floor();
                self.at(p.x as i64, p.y as i64)
            }
            FilterType::Bilinear => {
                let (w1, [c00, c10, c01, c11]) = self.cell(uv * res);
                let w0 = Vec2::ONE - w1;
                let v0 = w0.x * c00 + w1.x * c10;
                let v1 = w0.x * c01 + w1.x * c11;
                w0.y * v0 + w1.y * v1
            }
        }
    }

    /// The bilinear cell around texel coordinates `p` (after `to_uv`, in pixels): the weights of its far
    /// corner and its four texels, wrapped, `[(x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1)]`.
    #[inline]
    fn cell(&self, p: Vec2) -> (Vec2, [Rgb; 4]) {
        let p = p - Vec2::splat(0.5);
        let i = p.floor();
        let (x, y) = (i.x as i64, i.y as i64);
        (p - i, [self.at(x, y), self.at(x + 1, y), self.at(x, y + 1), self.at(x + 1, y + 1)])
    }
}

/// Texel `i` (row-major) of `image` as RGB: a grey texel on every channel.
#[inline]
fn texel(image: &Texels, i: usize) -> Rgb {
    if image.channels == 1 {
        Rgb::splat(image.data[i])
    } else {
        Rgb::new(image.data[3 * i], image.data[3 * i + 1], image.data[3 * i + 2])
    }
}

impl BitmapTexture {
    /// The one-float value of a texel or an interpolated colour: its one channel, or its luminance.
    #[inline]
    fn float(&self, c: Rgb) -> f32 {
        if self.image.channels == 1 {
            c.x
        } else {
            luminance(c)
        }
    }
}

impl Texture for BitmapTexture {
    fn eval(&self, uv: Vec2) -> Rgb {
        self.lookup(uv)
    }

    fn eval_1(&self, uv: Vec2) -> f32 {
        self.float(self.lookup(uv))
    }

    /// Mitsuba's `eval_1_grad`: zero for `nearest` (piecewise constant), else the derivative of the bilinear
    /// interpolation of the four texels' floats, in pixels, carried back through `to_uv` by the chain
    /// rule. (Mitsuba scales the transposed `to_uv` by the resolution afterwards, which is the same for
    /// square images or axis-aligned `to_uv`.)
    fn eval_1_grad(&self, uv: Vec2) -> Option<Vec2> {
        if self.filter == FilterType::Nearest {
            return Some(Vec2::ZERO);
        }
        let res = Vec2::new(self.image.width as f32, self.image.height as f32);
        let (w1, texels) = self.cell(self.to_uv.apply(uv) * res);
        let w0 = Vec2::ONE - w1;
        let [f00, f10, f01, f11] = texels.map(|c| self.float(c));
        let d_pixel = Vec2::new(w0.y * (f10 - f00) + w1.y * (f11 - f01), w0.x * (f01 - f00) + w1.x * (f11 - f10));
        let m = self.to_uv.0.matrix2;
        Some(Vec2::new((res * d_pixel).dot(m.x_axis), (res * d_pixel).dot(m.y_axis)))
    }

    fn mean(&self) -> f32 {
        self.mean
    }

    fn max(&self) -> f32 {
        self.max
    }
}

/// Reads a `<texture type="bitmap">`.
pub(crate) fn build(p: &Props) -> Result<Arc<dyn Texture>> {
    let ctx = p.ctx;
    let Some((file, fnode)) = p.string("filename")? else {
        return Err(ctx.err(p.node, "a bitmap texture needs <string name=\"filename\">"));
    };
    let raw = p.bool_or("raw", false)?;
    let filter = match p.string("filter_type")? {
        None => FilterType::Bilinear,
        Some((s, n)) => match s.as_str() {
            "bilinear" => FilterType::Bilinear,
            "nearest" => FilterType::Nearest,
            other => {
                let msg = format!("unknown filter_type \"{other}\"; expected bilinear or nearest");
                return Err(ctx.attr_err(n, "value", msg));
            }
        },
    };
    let wrap = match p.string("wrap_mode")? {
        None => WrapMode::Repeat,
        Some((s, n)) => match s.as_str() {
            "repeat" => WrapMode::Repeat,
            "mirror" => WrapMode::Mirror,
            "clamp" => WrapMode::Clamp,
            other => {
                let msg = format!("unknown wrap_mode \"{other}\"; expected repeat, mirror or clamp");
                return Err(ctx.attr_err(n, "value", msg));
            }
        },
    };
    let to_uv = UvTransform::read(p)?;
    let _ = p.bool_or("accel", true)?;
    // Mitsuba's texel storage; texels are f32 here whatever it says.
    if let Some((f, n)) = p.string("format")? {
        if !matches!(f.as_str(), "auto" | "variant" | "float16" | "fp16" | "uint8") {
            let msg = format!("invalid format \"{f}\"; expected auto, variant, float16 or uint8");
            return Err(ctx.attr_err(n, "value", msg));
        }
    }
    let image = ctx.textures.image(&ctx.resolve(&file), raw).map_err(|m| ctx.attr_err(fnode, "value", m))?;
    p.finish(&["filename", "raw", "filter_type", "wrap_mode", "to_uv", "accel", "format"])?;
    Ok(Arc::new(BitmapTexture::new(image, filter, wrap, to_uv)))
}
