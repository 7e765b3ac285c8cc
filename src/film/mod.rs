//! The film: per-pixel sums of the samples, per term, with the variance estimate.
//!
//! Sums are kept in fixed point (`i64` per channel, squares in `i128`), so adding samples is exact and
//! associative: an image is bit-identical whatever the thread count, and renders of disjoint sample ranges
//! merge into exactly the image of the full render. The fixed-point unit is tied to the scene's brightest
//! emitter, so the resolution is relative (about 1e-10 of it) at every scene scale.

mod output;

pub use output::{write_image, OutputError};

use crate::scene::desc::Rgb;

/// Number of terms of the five-term split.
pub const TERMS: usize = 5;

/// Largest film the renderer agrees to allocate; the scene loader refuses larger images.
pub const MAX_FILM_BYTES: u128 = 8 << 30;

/// Largest magnitude of one sample, in units of the scene's reference radiance, before it is counted as
/// saturated (keeps every per-pixel sum far from `i64` overflow).
const MAX_SAMPLE: f64 = (1u64 << 20) as f64;
/// Fixed-point steps per reference radiance.
const STEPS: f64 = (1u64 << 32) as f64;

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
    /// Samples per pixel accumulated.
    pub spp: u64,
    /// Samples clamped because they exceeded the fixed-point range.
    pub saturated: u64,
}

/// The samples of a block of pixels, to be added to a [`Film`].
#[derive(Clone, Debug)]
pub struct FilmTile {
    /// Left column.
    pub x0: u32,
    /// Top row.
    pub y0: u32,
    /// Width.
    pub w: u32,
    /// Height.
    pub h: u32,
    groups: usize,
    unit: f64,
    sums: Vec<i64>,
    squares: Vec<i128>,
    saturated: u64,
}

impl Film {
    /// An empty film; `reference` is the scene's brightest emitted radiance (sets the fixed-point unit).
    pub fn new(width: u32, height: u32, groups: usize, reference: f32) -> Self {
        let reference = if reference.is_finite() && reference > 0.0 { reference as f64 } else { 1.0 };
        let n = width as usize * height as usize;
        Self {
            width,
            height,
            groups,
            unit: reference / STEPS,
            sums: vec![0; n * groups * 3],
            squares: vec![0; n * 3],
            spp: 0,
            saturated: 0,
        }
    }

    /// Bytes the film needs for an image of this size (to refuse absurd sizes before allocating).
    pub fn bytes_needed(width: u32, height: u32, groups: usize) -> u128 {
        width as u128 * height as u128 * (groups as u128 * 3 * 8 + 3 * 16)
    }

    /// An empty tile matching this film.
    pub fn tile(&self, x0: u32, y0: u32, w: u32, h: u32) -> FilmTile {
        let n = (w * h) as usize;
        FilmTile {
            x0,
            y0,
            w,
            h,
            groups: self.groups,
            unit: self.unit,
            sums: vec![0; n * self.groups * 3],
            squares: vec![0; n * 3],
            saturated: 0,
        }
    }

    /// Adds a finished tile.
    pub fn merge_tile(&mut self, t: &FilmTile) {
        for ty in 0..t.h {
            for tx in 0..t.w {
                let src = (ty * t.w + tx) as usize;
                let dst = ((t.y0 + ty) * self.width + t.x0 + tx) as usize;
                let g3 = self.groups * 3;
                for k in 0..g3 {
                    self.sums[dst * g3 + k] += t.sums[src * g3 + k];
                }
                for k in 0..3 {
                    self.squares[dst * 3 + k] += t.squares[src * 3 + k];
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
        self.spp += o.spp;
        self.saturated += o.saturated;
    }

    fn to_rgb(&self, s: &[i64]) -> Rgb {
        let k = self.unit / self.spp.max(1) as f64;
        Rgb::new((s[0] as f64 * k) as f32, (s[1] as f64 * k) as f32, (s[2] as f64 * k) as f32)
    }

    /// Mean of group `g` at pixel `(x, y)`.
    pub fn group_mean(&self, x: u32, y: u32, g: usize) -> Rgb {
        let i = ((y * self.width + x) as usize * self.groups + g) * 3;
        self.to_rgb(&self.sums[i..i + 3])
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

    /// Mean of the beauty image (the sum of all groups) at `(x, y)`.
    pub fn mean(&self, x: u32, y: u32) -> Rgb {
        self.to_rgb(&self.beauty_sums(x, y))
    }

    /// Unbiased sample variance of the beauty value at `(x, y)` (of one sample, not of the mean).
    pub fn variance(&self, x: u32, y: u32) -> Rgb {
        let n = self.spp as f64;
        if n < 2.0 {
            return Rgb::ZERO;
        }
        let sums = self.beauty_sums(x, y);
        let i = (y * self.width + x) as usize * 3;
        // (sum x^2 - (sum x)^2 / n) / (n - 1), from the exact fixed-point sums, in units^2.
        let v = |c: usize| {
            let s = sums[c] as f64;
            ((self.squares[i + c] as f64 - s * s / n) / (n - 1.0)).max(0.0) * self.unit * self.unit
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

    /// Adds one sample's values, one RGB per group, at tile pixel `(tx, ty)`.
    pub fn add(&mut self, tx: u32, ty: u32, values: &[Rgb]) {
        debug_assert_eq!(values.len(), self.groups);
        let p = (ty * self.w + tx) as usize;
        let mut total = [0i64; 3];
        for (g, v) in values.iter().enumerate() {
            for c in 0..3 {
                let q = self.quantise(v[c]);
                self.sums[(p * self.groups + g) * 3 + c] += q;
                total[c] += q;
            }
        }
        for (sq, t) in self.squares[p * 3..p * 3 + 3].iter_mut().zip(total) {
            *sq += t as i128 * t as i128;
        }
    }
}
