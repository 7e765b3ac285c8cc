//! The film: per-pixel sums of the samples, per term, with the variance estimate.
//!
//! Sums are kept in fixed point (`i64` per channel, squares in `i128`), so adding samples is exact and
//! associative: an image is bit-identical whatever the thread count, and renders of disjoint sample ranges
//! merge into exactly the image of the full render. The fixed-point unit is tied to the scene's brightest
//! emitter, so the resolution is relative (about 1e-10 of it) at every scene scale.
//!
//! With a box filter each sample belongs to the pixel it falls in and a pixel is the mean of its samples.
//! With a wider reconstruction filter a sample is splatted, as Mitsuba 3's image block does, into every
//! pixel whose filter it falls under, with the filter's weight `f(dx) f(dy)`, and a pixel is the
//! weighted mean `sum f L / sum f`; the weight sums are fixed point too.

mod desc;
pub(crate) mod hdrfilm;
mod output;
mod sums;

pub use desc::{Crop, FilmDesc, PixelFormat};
pub use output::{write_image, write_image_noted, OutputError};
pub use sums::SumsError;

use crate::color::Rgb;
use crate::filter::Kernel;
use glam::Vec2;
use std::sync::Arc;

/// Number of terms of the five-term split.
pub const TERMS: usize = 5;

/// Largest film the renderer agrees to allocate; the scene loader refuses larger images.
pub const MAX_FILM_BYTES: u128 = 8 << 30;

/// Largest magnitude of one sample, in units of the scene's reference radiance, before it is counted as
/// saturated (keeps every per-pixel sum far from `i64` overflow).
const MAX_SAMPLE: f64 = (1u64 << 20) as f64;
/// Fixed-point steps per reference radiance.
const STEPS: f64 = (1u64 << 32) as f64;
/// Fixed-point steps per unit of filter weight.
const WEIGHT_STEPS: f64 = (1u64 << 32) as f64;

/// How samples reach pixels: into their own pixel (a box filter), or splatted with a wider filter.
#[derive(Clone, Debug, Default)]
pub enum Reconstruction {
    /// Each sample counts once, in the pixel it falls in.
    #[default]
    Box,
    /// Each sample is spread over the pixels within the kernel's radius.
    Splat(Arc<dyn Kernel>),
}

impl Reconstruction {
    /// The reconstruction a filter asks for: a one-pixel constant filter needs no splatting.
    pub fn of(kernel: &Arc<dyn Kernel>) -> Self {
        if kernel.is_constant() && kernel.radius() == 0.5 {
            Reconstruction::Box
        } else {
            Reconstruction::Splat(kernel.clone())
        }
    }

    /// Pixels a splat reaches beyond the pixel its sample falls in.
    pub fn margin(&self) -> u32 {
        match self {
            Reconstruction::Box => 0,
            Reconstruction::Splat(k) => (k.radius() + 0.5).floor() as u32,
        }
    }
}

/// Accumulated samples of an image.
#[derive(Clone, Debug)]
pub struct Film {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Number of channels groups: 1 (beauty only) or [`TERMS`].
    pub groups: usize,
    unit: f64,
    /// `width * height * groups * 3` fixed-point sums.
    sums: Vec<i64>,
    /// `width * height * 3` sums of squared beauty values.
    squares: Vec<i128>,
    /// Splatting: `width * height` sums of filter weights.
    weights: Option<Vec<i64>>,
    /// With an alpha channel: `width * height` sums of coverage (in weight units).
    alpha: Option<Vec<i64>>,
    reconstruction: Reconstruction,
    /// Samples per pixel accumulated.
    pub spp: u64,
    /// Samples clamped because they exceeded the fixed-point range.
    pub saturated: u64,
}

/// The samples of a block of pixels, to be added to a [`Film`]. Its samples are taken in the pixels
/// `x0..x0 + w`, `y0..y0 + h` (film coordinates, which may reach beyond the film with the film's sample
/// border); it stores a margin around them that splats reach.
#[derive(Clone, Debug)]
pub struct FilmTile {
    /// Left column of the sampled pixels.
    pub x0: i32,
    /// Top row of the sampled pixels.
    pub y0: i32,
    /// Width of the sampled pixels.
    pub w: u32,
    /// Height of the sampled pixels.
    pub h: u32,
    margin: u32,
    groups: usize,
    unit: f64,
    sums: Vec<i64>,
    squares: Vec<i128>,
    weights: Option<Vec<i64>>,
    alpha: Option<Vec<i64>>,
    reconstruction: Reconstruction,
    /// Scratch for a splat's filter weights along x and y (pixel step, weight), reused between samples.
    weights_x: Vec<(i32, f32)>,
    weights_y: Vec<(i32, f32)>,
    saturated: u64,
}

impl Film {
    /// An empty film; `reference` is the scene's brightest emitted radiance (sets the fixed-point unit);
    /// `alpha` keeps the fraction of camera rays that hit a surface.
    pub fn new(
        width: u32,
        height: u32,
        groups: usize,
        reference: f32,
        reconstruction: Reconstruction,
        alpha: bool,
    ) -> Self {
        let reference = if reference.is_finite() && reference > 0.0 { reference as f64 } else { 1.0 };
        let n = width as usize * height as usize;
        let weights = matches!(reconstruction, Reconstruction::Splat(_)).then(|| vec![0; n]);
        Self {
            width,
            height,
            groups,
            unit: reference / STEPS,
            sums: vec![0; n * groups * 3],
            squares: vec![0; n * 3],
            weights,
            alpha: alpha.then(|| vec![0; n]),
            reconstruction,
            spp: 0,
            saturated: 0,
        }
    }

    /// Bytes the film needs for an image of this size (to refuse absurd sizes before allocating).
    pub fn bytes_needed(width: u32, height: u32, groups: usize) -> u128 {
        width as u128 * height as u128 * (groups as u128 * 3 * 8 + 3 * 16 + 8)
    }

    /// An empty tile for the samples of pixels `x0..x0 + w`, `y0..y0 + h`.
    pub fn tile(&self, x0: i32, y0: i32, w: u32, h: u32) -> FilmTile {
        let margin = self.reconstruction.margin();
        let n = ((w + 2 * margin) * (h + 2 * margin)) as usize;
        FilmTile {
            x0,
            y0,
            w,
            h,
            margin,
            groups: self.groups,
            unit: self.unit,
            sums: vec![0; n * self.groups * 3],
            squares: vec![0; n * 3],
            weights: self.weights.as_ref().map(|_| vec![0; n]),
            alpha: self.alpha.as_ref().map(|_| vec![0; n]),
            reconstruction: self.reconstruction.clone(),
            weights_x: Vec::new(),
            weights_y: Vec::new(),
            saturated: 0,
        }
    }

    /// Adds a finished tile; what it splatted beyond the film is dropped.
    pub fn merge_tile(&mut self, t: &FilmTile) {
        let (sw, sh) = t.stored();
        let g3 = self.groups * 3;
        for ty in 0..sh {
            let y = t.y0 - t.margin as i32 + ty as i32;
            if y < 0 || y >= self.height as i32 {
                continue;
            }
            for tx in 0..sw {
                let x = t.x0 - t.margin as i32 + tx as i32;
                if x < 0 || x >= self.width as i32 {
                    continue;
                }
                let src = (ty * sw + tx) as usize;
                let dst = (y as u32 * self.width + x as u32) as usize;
                for k in 0..g3 {
                    self.sums[dst * g3 + k] += t.sums[src * g3 + k];
                }
                for k in 0..3 {
                    self.squares[dst * 3 + k] += t.squares[src * 3 + k];
                }
                if let (Some(w), Some(tw)) = (&mut self.weights, &t.weights) {
                    w[dst] += tw[src];
                }
                if let (Some(a), Some(ta)) = (&mut self.alpha, &t.alpha) {
                    a[dst] += ta[src];
                }
            }
        }
        self.saturated += t.saturated;
    }

    /// Adds another film of the same scene (another sample range).
    pub fn merge(&mut self, o: &Film) {
        debug_assert_eq!((self.width, self.height, self.groups), (o.width, o.height, o.groups));
        self.sums.iter_mut().zip(&o.sums).for_each(|(a, b)| *a += b);
        self.squares.iter_mut().zip(&o.squares).for_each(|(a, b)| *a += b);
        if let (Some(w), Some(ow)) = (&mut self.weights, &o.weights) {
            w.iter_mut().zip(ow).for_each(|(a, b)| *a += b);
        }
        if let (Some(a), Some(oa)) = (&mut self.alpha, &o.alpha) {
            a.iter_mut().zip(oa).for_each(|(a, b)| *a += b);
        }
        self.spp += o.spp;
        self.saturated += o.saturated;
    }

    /// What a pixel's sums are divided by: its sample count, or its weight sum (in weight units) when
    /// splatting.
    fn norm(&self, pixel: usize) -> f64 {
        match &self.weights {
            None => self.spp.max(1) as f64,
            Some(w) if w[pixel] != 0 => w[pixel] as f64 / WEIGHT_STEPS,
            Some(_) => 1.0,
        }
    }

    fn to_rgb(&self, s: &[i64], pixel: usize) -> Rgb {
        let k = self.unit / self.norm(pixel);
        Rgb::new((s[0] as f64 * k) as f32, (s[1] as f64 * k) as f32, (s[2] as f64 * k) as f32)
    }

    /// Mean of group `g` at pixel `(x, y)`.
    pub fn group_mean(&self, x: u32, y: u32, g: usize) -> Rgb {
        let pixel = (y * self.width + x) as usize;
        let i = (pixel * self.groups + g) * 3;
        self.to_rgb(&self.sums[i..i + 3], pixel)
    }

    /// Fixed-point sums of the beauty value (all groups) at `(x, y)`.
    fn beauty_sums(&self, x: u32, y: u32) -> [i64; 3] {
        let i = (y * self.width + x) as usize * self.groups * 3;
        let mut s = [0i64; 3];
        for group in self.sums[i..i + self.groups * 3].chunks_exact(3) {
            s.iter_mut().zip(group).for_each(|(a, b)| *a += b);
        }
        s
    }

    /// Whether the film keeps an alpha channel.
    pub fn has_alpha(&self) -> bool {
        self.alpha.is_some()
    }

    /// The fraction of `(x, y)`'s (filter-weighted) camera rays that hit a surface; 1 without an alpha channel.
    pub fn alpha(&self, x: u32, y: u32) -> f32 {
        let Some(a) = &self.alpha else { return 1.0 };
        let pixel = (y * self.width + x) as usize;
        (a[pixel] as f64 / WEIGHT_STEPS / self.norm(pixel)) as f32
    }

    /// Mean of the beauty image (the sum of all groups) at `(x, y)`.
    pub fn mean(&self, x: u32, y: u32) -> Rgb {
        self.to_rgb(&self.beauty_sums(x, y), (y * self.width + x) as usize)
    }

    /// Unbiased sample variance of the beauty value at `(x, y)` (of one sample, not of the mean). When
    /// splatting, of the weighted contributions `f L` scaled by the mean weight per sample.
    pub fn variance(&self, x: u32, y: u32) -> Rgb {
        let n = self.spp as f64;
        if n < 2.0 {
            return Rgb::ZERO;
        }
        let pixel = (y * self.width + x) as usize;
        let sums = self.beauty_sums(x, y);
        let i = pixel * 3;
        let mean_weight = match &self.weights {
            None => 1.0,
            Some(_) => self.norm(pixel) / n,
        };
        // (sum x^2 - (sum x)^2 / n) / (n - 1), from the exact fixed-point sums, in units^2.
        let v = |c: usize| {
            let s = sums[c] as f64;
            ((self.squares[i + c] as f64 - s * s / n) / (n - 1.0)).max(0.0) * self.unit * self.unit
                / (mean_weight * mean_weight)
        };
        Rgb::new(v(0) as f32, v(1) as f32, v(2) as f32)
    }

    /// The beauty image as rows of RGB.
    pub fn beauty(&self) -> Vec<Rgb> {
        (0..self.height).flat_map(|y| (0..self.width).map(move |x| (x, y))).map(|(x, y)| self.mean(x, y)).collect()
    }
}

impl FilmTile {
    fn quantise(&mut self, v: f32) -> i64 {
        let q = v as f64 / self.unit;
        let lim = MAX_SAMPLE * STEPS;
        if q.abs() > lim {
            self.saturated += 1;
            return (lim.copysign(q)) as i64;
        }
        // Half away from zero, as `f64::round`, without its libm call (|q| < 2^53 here, so adding the
        // half is exact but for the one value below a half, which may round either way: still a fixed rule).
        (q + 0.5f64.copysign(q)) as i64
    }

    /// Width and height of the stored pixels (the sampled ones and the margin).
    fn stored(&self) -> (u32, u32) {
        (self.w + 2 * self.margin, self.h + 2 * self.margin)
    }

    /// Adds `values` (one RGB per group) times `weight` to stored pixel `p`, and the weight to its
    /// coverage when the camera ray hit a surface.
    fn put(&mut self, p: usize, values: &[Rgb], weight: f32, covered: bool) {
        if let (Some(a), true) = (&mut self.alpha, covered) {
            a[p] += weight_steps(weight);
        }
        let mut total = [0i64; 3];
        for (g, v) in values.iter().enumerate() {
            for c in 0..3 {
                let q = self.quantise(v[c] * weight);
                self.sums[(p * self.groups + g) * 3 + c] += q;
                total[c] += q;
            }
        }
        for (sq, t) in self.squares[p * 3..p * 3 + 3].iter_mut().zip(total) {
            *sq += t as i128 * t as i128;
        }
    }

    /// Adds one sample's values, one RGB per group: a sample of tile pixel `(tx, ty)` at `offset` within
    /// that pixel (in `[0, 1)^2`); `covered` when its camera ray hit a surface.
    pub fn add(&mut self, (tx, ty): (u32, u32), offset: Vec2, values: &[Rgb], covered: bool) {
        debug_assert_eq!(values.len(), self.groups);
        let (sw, _) = self.stored();
        let m = self.margin;
        let (px, py) = (tx + m, ty + m);
        let Reconstruction::Splat(kernel) = &self.reconstruction else {
            self.put((py * sw + px) as usize, values, 1.0, covered);
            return;
        };
        // The sample lies `d` from its pixel's centre, so `d - k` from the centre of the pixel `k` further
        // on: the weights depend on the offset and integer steps only, the same wherever the pixel is.
        let (r, m) = (kernel.radius(), m as i32);
        let d = offset - Vec2::splat(0.5);
        let steps = |d: f32| ((d - r).ceil() as i32).max(-m)..=((d + r).floor() as i32).min(m);
        let (mut wx, mut wy) = (std::mem::take(&mut self.weights_x), std::mem::take(&mut self.weights_y));
        wx.clear();
        wx.extend(steps(d.x).map(|k| (k, kernel.eval(d.x - k as f32))));
        wy.clear();
        wy.extend(steps(d.y).map(|k| (k, kernel.eval(d.y - k as f32))));
        for &(ky, wy) in &wy {
            let row = (py as i32 + ky) as u32 * sw;
            for &(kx, wx) in &wx {
                let w = wx * wy;
                if w == 0.0 {
                    continue;
                }
                let p = (row + (px as i32 + kx) as u32) as usize;
                self.put(p, values, w, covered);
                if let Some(weights) = &mut self.weights {
                    weights[p] += weight_steps(w);
                }
            }
        }
        (self.weights_x, self.weights_y) = (wx, wy);
    }
}

/// A filter weight in fixed point, rounded half away from zero.
fn weight_steps(w: f32) -> i64 {
    let q = w as f64 * WEIGHT_STEPS;
    (q + 0.5f64.copysign(q)) as i64
}
