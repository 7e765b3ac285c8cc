//! Writing the film as PNG (sRGB, 8 bit) or as a float OpenEXR with one layer per term.
//!
//! The EXR's plain channels hold the beauty image in the film's `pixel_format`, as Mitsuba writes it
//! (`R`, `G`, `B`; `Y` for luminance; `X`, `Y`, `Z`; plus `A`), so every viewer shows it; each rendered
//! term and the per-pixel sample variance are RGB layers named `emission.R`, `direct.R`, ... `variance.R`.
//! A PNG holds sRGB-encoded RGB (or grey for the luminance formats), with a linear alpha channel when the
//! format has one.
//! Files are written to a temporary name and renamed, so a failed write leaves no partial output.

use super::{Film, TERMS};
use crate::color::{luminance, srgb_to_xyz, Rgb};
use crate::film::PixelFormat;
use std::path::{Path, PathBuf};

/// Layer names of the five terms, in order.
pub const TERM_LAYERS: [&str; TERMS] = ["emission", "direct", "indirect", "specular", "caustic"];

/// Errors writing an image.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The extension is neither `.png` nor `.exr`.
    #[error("{0}: unknown image format (use a .png or .exr file name)")]
    Format(PathBuf),
    /// The file could not be written.
    #[error("{path}: {msg}")]
    Write {
        /// Target file.
        path: PathBuf,
        /// What went wrong.
        msg: String,
    },
}

/// The sRGB transfer function (IEC 61966-2-1).
pub fn linear_to_srgb(v: f32) -> f32 {
    if !(v > 0.0) {
        0.0
    } else if v <= 0.003_130_8 {
        12.92 * v
    } else {
        (1.055 * v.powf(1.0 / 2.4) - 0.055).min(1.0)
    }
}

/// Writes `film` to `path` with the channels of `format`; the file format follows the extension. `terms`
/// (bit `i` for term `i + 1`) says which term layers hold data.
pub fn write_image(film: &Film, path: &Path, terms: u8, format: PixelFormat) -> Result<(), OutputError> {
    write_image_noted(film, path, terms, format, &[])
}

/// [`write_image`], with `notes` (name, ASCII text) as string attributes of an EXR's header (a PNG has
/// none); with no notes the file is the same as [`write_image`]'s.
pub fn write_image_noted(
    film: &Film,
    path: &Path,
    terms: u8,
    format: PixelFormat,
    notes: &[(&str, String)],
) -> Result<(), OutputError> {
    let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    let tmp = temp_path(path);
    let result = match ext.as_deref() {
        Some("png") => write_png(film, &tmp, format),
        Some("exr") => write_exr(film, &tmp, terms, format, notes),
        _ => return Err(OutputError::Format(path.to_path_buf())),
    }
    .and_then(|()| std::fs::rename(&tmp, path).map_err(|e| e.to_string()));
    result.map_err(|msg| {
        let _ = std::fs::remove_file(&tmp);
        OutputError::Write { path: path.to_path_buf(), msg }
    })
}

fn temp_path(path: &Path) -> PathBuf {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let ext = path.extension().map(|e| e.to_string_lossy().into_owned()).unwrap_or_default();
    path.with_file_name(format!(".{name}.{}.tmp.{ext}", std::process::id()))
}

fn write_png(film: &Film, path: &Path, format: PixelFormat) -> Result<(), String> {
    let grey = matches!(format, PixelFormat::Luminance | PixelFormat::LuminanceAlpha);
    let alpha = format.has_alpha();
    let srgb8 = |v: f32| (linear_to_srgb(v) * 255.0 + 0.5) as u8;
    let mut buf = Vec::with_capacity(film.width as usize * film.height as usize * 4);
    for y in 0..film.height {
        for x in 0..film.width {
            let c = film.mean(x, y);
            if grey {
                buf.push(srgb8(luminance(c)));
            } else {
                buf.extend(c.to_array().map(srgb8));
            }
            if alpha {
                buf.push((film.alpha(x, y).clamp(0.0, 1.0) * 255.0 + 0.5) as u8);
            }
        }
    }
    let color = match (grey, alpha) {
        (true, false) => image::ColorType::L8,
        (true, true) => image::ColorType::La8,
        (false, false) => image::ColorType::Rgb8,
        (false, true) => image::ColorType::Rgba8,
    };
    image::save_buffer_with_format(path, &buf, film.width, film.height, color, image::ImageFormat::Png)
        .map_err(|e| e.to_string())
}

fn write_exr(film: &Film, path: &Path, terms: u8, format: PixelFormat, notes: &[(&str, String)]) -> Result<(), String> {
    use exr::prelude::*;
    let (w, h) = (film.width, film.height);
    let pixels = |f: &dyn Fn(u32, u32) -> Rgb| -> [Vec<f32>; 3] {
        let mut ch = [Vec::new(), Vec::new(), Vec::new()];
        for y in 0..h {
            for x in 0..w {
                let c = f(x, y);
                for (k, v) in c.to_array().into_iter().enumerate() {
                    ch[k].push(v);
                }
            }
        }
        ch
    };
    let mut list: Vec<AnyChannel<FlatSamples>> = Vec::new();
    let push = |list: &mut Vec<AnyChannel<FlatSamples>>, prefix: &str, names: [&str; 3], data: [Vec<f32>; 3]| {
        for (name, samples) in names.into_iter().zip(data) {
            let full = if prefix.is_empty() { name.to_string() } else { format!("{prefix}.{name}") };
            list.push(AnyChannel::new(full.as_str(), FlatSamples::F32(samples)));
        }
    };
    let (w_, h_) = (w as usize, h as usize);
    let plane = |f: &dyn Fn(u32, u32) -> f32| -> Vec<f32> {
        (0..h_ * w_).map(|i| f((i % w_) as u32, (i / w_) as u32)).collect()
    };
    const RGB: [&str; 3] = ["R", "G", "B"];
    match format {
        PixelFormat::Rgb | PixelFormat::Rgba => push(&mut list, "", RGB, pixels(&|x, y| film.mean(x, y))),
        PixelFormat::Luminance | PixelFormat::LuminanceAlpha => {
            list.push(AnyChannel::new("Y", FlatSamples::F32(plane(&|x, y| luminance(film.mean(x, y))))))
        }
        PixelFormat::Xyz | PixelFormat::Xyza => {
            push(&mut list, "", ["X", "Y", "Z"], pixels(&|x, y| srgb_to_xyz(film.mean(x, y))))
        }
    }
    if format.has_alpha() {
        list.push(AnyChannel::new("A", FlatSamples::F32(plane(&|x, y| film.alpha(x, y)))));
    }
    if film.groups == TERMS {
        for (g, name) in TERM_LAYERS.iter().enumerate() {
            if terms & (1 << g) != 0 {
                push(&mut list, name, RGB, pixels(&|x, y| film.group_mean(x, y, g)));
            }
        }
    }
    push(&mut list, "variance", RGB, pixels(&|x, y| film.variance(x, y)));
    let channels = AnyChannels::sort(list.into());
    let mut attributes = LayerAttributes::default();
    for (name, text) in notes {
        let (Some(name), Some(text)) = (Text::new_or_none(name), Text::new_or_none(text)) else {
            return Err(format!("header attribute {name} is not ASCII"));
        };
        attributes.other.insert(name, AttributeValue::Text(text));
    }
    // Chunks in increasing order: the parallel compressor would otherwise write them in the order they finish,
    // and the same image would give different files.
    let encoding = Encoding { line_order: LineOrder::Increasing, ..Encoding::FAST_LOSSLESS };
    let layer = Layer::new((w as usize, h as usize), attributes, encoding, channels);
    Image::from_layer(layer).write().to_file(path).map_err(|e| e.to_string())
}
