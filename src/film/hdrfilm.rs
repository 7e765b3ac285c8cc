//! `hdrfilm`: the film's size, crop window, sample border, output channels and reconstruction filter,
//! with Mitsuba 3's defaults. The file format is chosen by the output name (`-o`), so `file_format` and
//! `component_format` are checked and otherwise do not change the image.

use crate::film::{Crop, FilmDesc, PixelFormat};
use crate::filter::{build_filter, default_filter};
use crate::plugin::xml::Ctx;
use crate::plugin::Result;
use crate::plugin::{Obj, Props};

/// Builds `<film type="hdrfilm">`.
pub(crate) fn build_film<'a, 'i>(ctx: &Ctx<'a, 'i>, obj: Obj<'a, 'i>) -> Result<FilmDesc> {
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    if p.ty != "hdrfilm" {
        return Err(ctx.attr_err(
            obj.node,
            "type",
            format!("unsupported film type \"{}\"; expected \"hdrfilm\"", p.ty),
        ));
    }
    // Mitsuba 3 film.cpp: width 768, height 576; the crop window is the whole film by default.
    let width = p.int_in("width", 768, 1, 1 << 16)? as u32;
    let height = p.int_in("height", 576, 1, 1 << 16)? as u32;
    let x = p.int_in("crop_offset_x", 0, 0, width as i64 - 1)? as u32;
    let y = p.int_in("crop_offset_y", 0, 0, height as i64 - 1)? as u32;
    let cw = p.int_in("crop_width", width as i64, 1, width as i64)? as u32;
    let ch = p.int_in("crop_height", height as i64, 1, height as i64)? as u32;
    if x + cw > width || y + ch > height {
        // Mitsuba 3 Film::set_crop_window refuses the same.
        return Err(ctx.err(
            obj.at,
            format!("the crop window ({x}, {y}) + ({cw}, {ch}) reaches beyond the {width}x{height} film"),
        ));
    }
    let sample_border = p.bool_or("sample_border", false)?;
    // Mitsuba 3 hdrfilm.cpp: openexr, rgb, float16; names are case-insensitive.
    choice(&p, "file_format", &["openexr", "exr", "rgbe", "pfm"])?;
    choice(&p, "component_format", &["float16", "float32", "uint32"])?;
    let pixel_format =
        match choice(&p, "pixel_format", &["luminance", "luminance_alpha", "rgb", "rgba", "xyz", "xyza"])?.as_deref() {
            Some("luminance") => PixelFormat::Luminance,
            Some("luminance_alpha") => PixelFormat::LuminanceAlpha,
            Some("rgba") => PixelFormat::Rgba,
            Some("xyz") => PixelFormat::Xyz,
            Some("xyza") => PixelFormat::Xyza,
            _ => PixelFormat::Rgb,
        };
    // Mitsuba 3 reads and ignores `banner` (Mitsuba 0.6's logo) and `compensate` (its accumulation is
    // exact here anyway: fixed-point sums).
    p.bool_or("banner", false)?;
    p.bool_or("compensate", false)?;
    let filter = match p.object("rfilter")? {
        // Mitsuba 3 film.cpp: a Gaussian filter if none is given.
        None => default_filter(),
        Some(f) => build_filter(ctx, f)?,
    };
    p.finish(&[
        "width",
        "height",
        "crop_offset_x",
        "crop_offset_y",
        "crop_width",
        "crop_height",
        "sample_border",
        "file_format",
        "pixel_format",
        "component_format",
        "banner",
        "compensate",
    ])?;
    let bytes = crate::film::Film::bytes_needed(cw, ch, crate::film::TERMS);
    if bytes > crate::film::MAX_FILM_BYTES {
        return Err(ctx.err(
            obj.at,
            format!(
                "a {cw}x{ch} film would need {:.1} GiB of memory (at most {} GiB)",
                bytes as f64 / (1u64 << 30) as f64,
                crate::film::MAX_FILM_BYTES >> 30
            ),
        ));
    }
    let crop = Crop { x, y, width: cw, height: ch };
    Ok(FilmDesc { width, height, crop, filter, sample_border, pixel_format })
}

/// A `<string>` that must be one of `options` (compared in lower case, as Mitsuba does).
fn choice(p: &Props, name: &str, options: &[&str]) -> Result<Option<String>> {
    let Some((s, n)) = p.string(name)? else { return Ok(None) };
    let lower = s.to_ascii_lowercase();
    if !options.contains(&lower.as_str()) {
        let msg = format!("`{name}` must be one of {}, found \"{s}\"", options.join(", "));
        return Err(p.ctx.attr_err(n, "value", msg));
    }
    Ok(Some(lower))
}
