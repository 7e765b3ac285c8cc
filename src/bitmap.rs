//! Reading images as linear RGB: OpenEXR and Radiance HDR as stored, 8- and 16-bit formats (PNG, JPEG,
//! BMP, TGA) decoded from sRGB, as Mitsuba 3's `Bitmap` converts them to linear floats. [`read_texels`]
//! reads them for textures: grey images as one channel, and 8- and 16-bit values optionally left raw.

use crate::color::Rgb;
use std::io::Read;
use std::path::Path;

/// Most pixels of an image that is read (a quarter of a gigapixel).
pub const MAX_PIXELS: u64 = 1 << 28;

/// A linear-RGB image, rows top to bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct Bitmap {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The pixels, `width * height`, row-major from the top-left corner.
    pub pixels: Vec<Rgb>,
}

impl Bitmap {
    /// Pixel `(x, y)`, `y` counted from the top.
    pub fn at(&self, x: u32, y: u32) -> Rgb {
        self.pixels[(y * self.width + x) as usize]
    }
}

/// The sRGB transfer function inverted (IEC 61966-2-1).
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// An image as a texture stores it: one channel (grey images, as Mitsuba's `Y` format) or three, alpha
/// dropped, rows top to bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct Texels {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Channels per pixel: 1 or 3.
    pub channels: usize,
    /// `width * height * channels` values, row-major from the top-left corner.
    pub data: Vec<f32>,
}

/// Reads the image at `path` for a texture: grey 8- and 16-bit images (with or without alpha) as one
/// channel, everything else as RGB; 8- and 16-bit values decoded from sRGB unless `raw` (Mitsuba's
/// `raw`, which keeps the stored values); OpenEXR and HDR as stored.
pub fn read_texels(path: &Path, raw: bool) -> Result<Texels, String> {
    let format = detect(path)?;
    let Some(format) = format else {
        let b = read_exr(path)?;
        let data = b.pixels.iter().flat_map(|p| p.to_array()).collect();
        return Ok(Texels { width: b.width, height: b.height, channels: 3, data });
    };
    let decoded = decode(path, format)?;
    let float = matches!(decoded, image::DynamicImage::ImageRgb32F(_) | image::DynamicImage::ImageRgba32F(_));
    let grey = matches!(
        decoded,
        image::DynamicImage::ImageLuma8(_)
            | image::DynamicImage::ImageLumaA8(_)
            | image::DynamicImage::ImageLuma16(_)
            | image::DynamicImage::ImageLumaA16(_)
    );
    let (width, height) = (decoded.width(), decoded.height());
    let (channels, mut data) =
        if grey { (1, decoded.to_luma32f().into_raw()) } else { (3, decoded.to_rgb32f().into_raw()) };
    if !(float || raw) {
        data.iter_mut().for_each(|c| *c = srgb_to_linear(*c));
    }
    if width == 0 || height == 0 {
        return Err(format!("image \"{}\" is empty", path.display()));
    }
    Ok(Texels { width, height, channels, data })
}

/// The format of the image at `path` by its first bytes (TGA by its extension), `None` for OpenEXR.
fn detect(path: &Path) -> Result<Option<image::ImageFormat>, String> {
    let shown = path.display();
    let mut head = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(64).read_to_end(&mut head))
        .map_err(|e| format!("cannot read image \"{shown}\": {e}"))?;
    if head.starts_with(&[0x76, 0x2f, 0x31, 0x01]) {
        return Ok(None);
    }
    // TGA has no signature: it is known by its extension, as Mitsuba knows it.
    let by_name = image::ImageFormat::from_path(path).ok().filter(|f| *f == image::ImageFormat::Tga);
    let format = image::guess_format(&head)
        .ok()
        .or(by_name)
        .ok_or_else(|| format!("\"{shown}\" is not an image of a known format (OpenEXR, HDR, PNG, JPEG, BMP, TGA)"))?;
    Ok(Some(format))
}

/// Reads the image at `path`; the message says why it could not be read.
pub fn read(path: &Path) -> Result<Bitmap, String> {
    let bitmap = match detect(path)? {
        None => read_exr(path)?,
        Some(format) => read_other(path, format)?,
    };
    if bitmap.width == 0 || bitmap.height == 0 {
        return Err(format!("image \"{}\" is empty", path.display()));
    }
    Ok(bitmap)
}

fn read_exr(path: &Path) -> Result<Bitmap, String> {
    use exr::prelude::*;
    let meta = MetaData::read_from_file(path, false)
        .map_err(|e| format!("\"{}\" is not a readable OpenEXR image: {e}", path.display()))?;
    let too_big =
        meta.headers.iter().any(|h| (h.layer_size.width() as u64) * (h.layer_size.height() as u64) > MAX_PIXELS);
    if too_big {
        return Err(format!("OpenEXR image \"{}\" claims more than {MAX_PIXELS} pixels", path.display()));
    }
    let image = read_first_rgba_layer_from_file(
        path,
        |size, _| (size.width(), vec![Rgb::ZERO; size.width() * size.height()]),
        |(w, px): &mut (usize, Vec<Rgb>), pos, (r, g, b, _a): (f32, f32, f32, f32)| {
            px[pos.y() * *w + pos.x()] = Rgb::new(r, g, b);
        },
    )
    .map_err(|e| format!("cannot read OpenEXR image \"{}\" as RGB: {e}", path.display()))?;
    let layer = image.layer_data;
    let (width, pixels) = layer.channel_data.pixels;
    let height = pixels.len().checked_div(width).unwrap_or(0);
    Ok(Bitmap { width: width as u32, height: height as u32, pixels })
}

/// Decodes a PNG, JPEG, BMP, TGA or HDR image, its claimed size checked before decoding.
fn decode(path: &Path, format: image::ImageFormat) -> Result<image::DynamicImage, String> {
    let shown = path.display();
    let mut reader = image::ImageReader::open(path).map_err(|e| format!("cannot read image \"{shown}\": {e}"))?;
    reader.set_format(format);
    let decoder = reader.into_decoder().map_err(|e| format!("cannot read image \"{shown}\": {e}"))?;
    let (w, h) = image::ImageDecoder::dimensions(&decoder);
    if (w as u64) * (h as u64) > MAX_PIXELS {
        return Err(format!("image \"{shown}\" claims {w}x{h} pixels, more than {MAX_PIXELS}"));
    }
    image::DynamicImage::from_decoder(decoder).map_err(|e| format!("cannot decode image \"{shown}\": {e}"))
}

fn read_other(path: &Path, format: image::ImageFormat) -> Result<Bitmap, String> {
    let decoded = decode(path, format)?;
    let linear = matches!(decoded, image::DynamicImage::ImageRgb32F(_) | image::DynamicImage::ImageRgba32F(_));
    let rgb = decoded.to_rgb32f();
    let pixels = rgb
        .pixels()
        .map(|p| {
            let c = Rgb::new(p.0[0], p.0[1], p.0[2]);
            if linear {
                c
            } else {
                Rgb::new(srgb_to_linear(c.x), srgb_to_linear(c.y), srgb_to_linear(c.z))
            }
        })
        .collect();
    Ok(Bitmap { width: rgb.width(), height: rgb.height(), pixels })
}

/// The first texel of `t` that is not finite, as `(x, y)` from the top-left corner.
pub fn first_bad_texel(t: &Texels) -> Option<(u32, u32)> {
    let i = t.data.iter().position(|v| !v.is_finite())? / t.channels.max(1);
    let w = t.width.max(1) as usize;
    Some(((i % w) as u32, (i / w) as u32))
}
