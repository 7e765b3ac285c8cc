//! The render loop: passes of samples over small tiles in parallel, each tile traced in batches of paths
//! ([`wavefront`]) with the buffers of the worker thread that runs it, merged exactly into the film.

pub mod integrator;
pub mod wavefront;

pub use wavefront::PacketPolicy;

use crate::color::Rgb;
use crate::film::{Film, FilmTile};
use crate::scene::render_scene::RenderScene;
use glam::Vec2;
use integrator::Integrator;
use rayon::prelude::*;
use std::ops::{ControlFlow, Range};
use std::sync::Arc;
use std::time::{Duration, Instant};
use wavefront::{Batch, PerWorker};

/// Tile edge in pixels (the report found row-parallel loads unbalanced).
pub const TILE: u32 = 16;

/// Paths per batch by default: a tile's pixels times enough samples to reach this many.
pub const DEFAULT_BATCH: u32 = 1024;

/// How the sample loop runs; the sampler, its seed and the pixel filter are the camera's.
///
/// Serialised, it is the part of a render's identity that changes pixels (a farm's parts merge only when
/// it agrees): a field that cannot change the image is marked `#[serde(skip)]`, so that a new field counts
/// unless it is shown not to.
#[derive(Clone, Debug, serde::Serialize)]
pub struct RenderOptions {
    /// Samples per pixel, the camera's when `None`. With `time_limit` set this is the most to take, and
    /// `Some(0)` means no sample limit.
    #[serde(skip)]
    pub spp: Option<u32>,
    /// First sample index (to render a sample range).
    #[serde(skip)]
    pub first_sample: u32,
    /// Time budget; passes run until it is spent.
    #[serde(skip)]
    pub time_limit: Option<Duration>,
    /// Random positions inside the pixel (off: pixel centres).
    pub antialias: bool,
    /// Optional firefly clamp: a sample whose beauty value exceeds this in some channel is scaled down to
    /// it (all terms alike). Biased, so off (`None`) unless asked for.
    pub clamp: Option<f32>,
    /// Camera samples traced together in one batch (rounded to whole samples of a tile); the image does
    /// not depend on it.
    #[serde(skip)]
    pub batch: u32,
    /// Which queries go to the backend in packets; the image does not depend on it for backends whose
    /// packet answers equal their single-ray ones.
    pub packets: PacketPolicy,
    /// Called after every chunk of samples (at most a photon pass of them); it may end the render there.
    #[serde(skip)]
    pub after_chunk: Option<AfterChunk>,
}

/// A hook called after every chunk of samples with the film so far and the next sample index; returning
/// [`ControlFlow::Break`] ends the render there (the film then holds the samples done).
#[derive(Clone)]
pub struct AfterChunk(pub Arc<ChunkFn>);

/// The function an [`AfterChunk`] calls: the film so far and the next sample index.
pub type ChunkFn = dyn Fn(&Film, u32) -> ControlFlow<()> + Send + Sync;

impl std::fmt::Debug for AfterChunk {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("AfterChunk")
    }
}

impl RenderOptions {
    /// The samples per pixel this render takes when the camera asks for `camera_spp`: [`RenderOptions::spp`]
    /// if set, else the camera's (0: no limit, with a time budget).
    pub fn samples(&self, camera_spp: u32) -> u32 {
        self.spp.unwrap_or(camera_spp)
    }
}

impl Default for RenderOptions {
    /// The camera's samples from sample 0, anti-aliased, no clamp, batches of [`DEFAULT_BATCH`] paths.
    fn default() -> Self {
        Self {
            spp: None,
            first_sample: 0,
            time_limit: None,
            antialias: true,
            clamp: None,
            batch: DEFAULT_BATCH,
            packets: PacketPolicy::default(),
            after_chunk: None,
        }
    }
}

/// Reports progress in pixel-samples done (called from worker threads after each tile).
pub type Progress<'a> = &'a (dyn Fn(u64) + Sync);

/// What the render loop counted.
#[derive(Clone, Debug, Default)]
pub struct RenderStats {
    /// Rays traced (closest-hit and shadow).
    pub rays: u64,
    /// Samples whose value was NaN or infinite and was dropped.
    pub nan_samples: u64,
    /// Largest channel of any finite sample's beauty value (the sum of its groups), before any clamp: the
    /// firefly gauge.
    pub max_sample: f32,
    /// Samples scaled down by the clamp.
    pub clamped_samples: u64,
    /// Wall time of the sample loop.
    pub render_time: Duration,
    /// Passes run.
    pub passes: u32,
}

impl RenderStats {
    /// Adds the sample counters of `o` (rays, NaN and clamped samples, saturating; the largest sample), as
    /// batches, tiles, passes, a resumed render and the parts of a farm render add up. The wall time and the
    /// passes are the caller's to combine.
    pub fn add_counts(&mut self, o: &RenderStats) {
        self.rays = self.rays.saturating_add(o.rays);
        self.nan_samples = self.nan_samples.saturating_add(o.nan_samples);
        self.clamped_samples = self.clamped_samples.saturating_add(o.clamped_samples);
        self.max_sample = self.max_sample.max(o.max_sample);
    }
}

/// Adds one finished sample's `values` (one RGB per group), taken in tile pixel `pixel` at `offset` within
/// it, to `tile` (`covered`: its camera ray hit a surface): dropped when not finite, scaled down by the
/// clamp when asked.
pub(crate) fn commit_sample(
    tile: &mut FilmTile,
    pixel: (u32, u32),
    offset: Vec2,
    values: &mut [Rgb],
    covered: bool,
    opts: &RenderOptions,
    counts: &mut RenderStats,
) {
    if !values.iter().all(|v| v.is_finite()) {
        counts.nan_samples += 1;
        return;
    }
    let peak = values.iter().sum::<Rgb>().max_element();
    counts.max_sample = counts.max_sample.max(peak);
    if let Some(c) = opts.clamp.filter(|&c| peak > c) {
        values.iter_mut().for_each(|v| *v *= c / peak);
        counts.clamped_samples += 1;
    }
    tile.add(pixel, offset, values, covered);
}

/// Renders samples `samples` of every pixel into `film`, tile by tile in parallel, each tile in batches
/// of about `opts.batch` paths traced with its worker's buffers.
fn render_pass<I: Integrator>(
    scene: &RenderScene,
    integrator: &I,
    film: &mut Film,
    opts: &RenderOptions,
    samples: Range<u32>,
    workers: &PerWorker<I::State>,
    progress: Option<Progress>,
) -> RenderStats {
    let Range { start: s0, end: s1 } = samples;
    let (w, h) = (film.width as i32, film.height as i32);
    // Samples are taken in the film's pixels and, with the film's sample border, in a ring around them.
    let b = scene.camera.sample_border as i32;
    let (sw, sh) = ((w + 2 * b) as u32, (h + 2 * b) as u32);
    let tiles: Vec<(u32, u32)> =
        (0..sh.div_ceil(TILE)).flat_map(|ty| (0..sw.div_ceil(TILE)).map(move |tx| (tx, ty))).collect();
    let results: Vec<_> = tiles
        .par_iter()
        .map(|&(tx, ty)| {
            let (x0, y0) = (tx * TILE, ty * TILE);
            let (tw, th) = (TILE.min(sw - x0), TILE.min(sh - y0));
            let (x0, y0) = (x0 as i32 - b, y0 as i32 - b);
            let mut tile = film.tile(x0, y0, tw, th);
            let per_batch = (opts.batch / (tw * th)).max(1);
            let mut counts = RenderStats::default();
            workers.with(|wavefront| {
                let mut a = s0;
                while a < s1 {
                    let e = s1.min(a.saturating_add(per_batch));
                    let batch = Batch { tile: &mut tile, s0: a, s1: e };
                    counts.add_counts(&wavefront.render(scene, integrator, opts, batch));
                    a = e;
                }
            });
            if let Some(p) = progress {
                let inside = |lo: i32, n: u32, size: i32| ((lo + n as i32).min(size) - lo.max(0)).max(0) as u64;
                p(inside(x0, tw, w) * inside(y0, th, h) * (s1 - s0) as u64);
            }
            (tile, counts)
        })
        .collect();
    let mut counts = RenderStats::default();
    for (tile, c) in &results {
        film.merge_tile(tile);
        counts.add_counts(c);
    }
    film.spp += (s1 - s0) as u64;
    counts
}

/// Samples per photon pass: sample `s` of every pixel is always rendered with the integrator of pass
/// `s / PASS_SAMPLES`, so which photon map a sample sees depends on its index only (not on timing or on
/// how a render is split into sample ranges).
pub const PASS_SAMPLES: u32 = 16;

/// Renders the scene with its camera's sampler, seed and filter; with a time limit, chunks of growing size
/// (never crossing a pass) run until the budget is spent.
///
/// `integrator_for_pass(i)` gives the integrator of pass `i`, which renders samples
/// `[i PASS_SAMPLES, (i + 1) PASS_SAMPLES)` (progressive photon mapping builds a new photon map with a
/// smaller radius for every pass).
pub fn render<I: Integrator>(
    scene: &RenderScene,
    integrator_for_pass: &mut dyn FnMut(u32) -> Arc<I>,
    opts: &RenderOptions,
    progress: Option<Progress>,
) -> (Film, RenderStats) {
    let first_pass = opts.first_sample / PASS_SAMPLES;
    let mut current = (first_pass, integrator_for_pass(first_pass));
    let crop = scene.camera.crop;
    let reconstruction = scene.camera.reconstruction.clone();
    let alpha = scene.camera.pixel_format.has_alpha();
    let mut film =
        Film::new(crop.width, crop.height, current.1.groups(), scene.radiance_scale(), reconstruction, alpha);
    let mut stats = RenderStats { passes: 1, ..RenderStats::default() };
    let workers = PerWorker::new();
    let start = Instant::now();
    let spp = opts.samples(scene.camera.spp);
    let end = opts.first_sample as u64 + if spp == 0 { u32::MAX as u64 } else { spp as u64 };
    let end = end.min(u32::MAX as u64) as u32;
    let mut s0 = opts.first_sample;
    let mut chunk = if opts.time_limit.is_some() { 1 } else { PASS_SAMPLES };
    while s0 < end {
        let pass = s0 / PASS_SAMPLES;
        let pass_end = ((pass as u64 + 1) * PASS_SAMPLES as u64).min(end as u64) as u32;
        let s1 = pass_end.min(s0.saturating_add(chunk));
        if current.0 != pass {
            current = (pass, integrator_for_pass(pass));
            stats.passes += 1;
        }
        let counts = render_pass(scene, current.1.as_ref(), &mut film, opts, s0..s1, &workers, progress);
        stats.add_counts(&counts);
        s0 = s1;
        if let Some(hook) = &opts.after_chunk {
            if s0 < end && (hook.0)(&film, s0).is_break() {
                break;
            }
        }
        if let Some(limit) = opts.time_limit {
            let elapsed = start.elapsed();
            if elapsed >= limit {
                break;
            }
            // Size the next chunk to fit the remaining budget at the observed speed.
            let per_sample = elapsed.as_secs_f64() / (s0 - opts.first_sample) as f64;
            let left = (limit - elapsed).as_secs_f64();
            chunk = ((left / per_sample * 0.9) as u32).clamp(1, chunk.saturating_mul(2).min(PASS_SAMPLES));
        }
    }
    stats.render_time = start.elapsed();
    (film, stats)
}
