//! What an `hdrfilm` element says: the film's size, crop window, reconstruction filter and output channels.

use crate::filter::Kernel;
use std::sync::Arc;

/// The window of the film that is rendered (Mitsuba's `crop_offset_x/y`, `crop_width/height`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Crop {
    /// Left column.
    pub x: u32,
    /// Top row.
    pub y: u32,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

/// The channels of the output image (Mitsuba's `pixel_format`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PixelFormat {
    /// Luminance (Rec. 709 weights).
    Luminance,
    /// Luminance and alpha.
    LuminanceAlpha,
    /// Linear sRGB.
    #[default]
    Rgb,
    /// Linear sRGB and alpha.
    Rgba,
    /// CIE XYZ.
    Xyz,
    /// CIE XYZ and alpha.
    Xyza,
}

impl PixelFormat {
    /// Whether the format has an alpha channel.
    pub fn has_alpha(self) -> bool {
        matches!(self, PixelFormat::LuminanceAlpha | PixelFormat::Rgba | PixelFormat::Xyza)
    }
}

/// The `hdrfilm` of a sensor.
#[derive(Clone, Debug)]
pub struct FilmDesc {
    /// Full width in pixels.
    pub width: u32,
    /// Full height in pixels.
    pub height: u32,
    /// The window that is rendered and written.
    pub crop: Crop,
    /// The reconstruction filter.
    pub filter: Arc<dyn Kernel>,
    /// Whether samples are also taken outside the window, so its edge pixels see the whole filter.
    pub sample_border: bool,
    /// The channels written.
    pub pixel_format: PixelFormat,
}

impl FilmDesc {
    /// A `width` x `height` film without crop window, with `filter` and RGB output.
    pub fn new(width: u32, height: u32, filter: Arc<dyn Kernel>) -> Self {
        let crop = Crop { x: 0, y: 0, width, height };
        Self { width, height, crop, filter, sample_border: false, pixel_format: PixelFormat::Rgb }
    }
}
