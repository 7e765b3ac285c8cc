//! Progressive radius reduction for consistent caustics (Knaus and Zwicker 2011, "Progressive Photon
//! Mapping: A Probabilistic Approach"): pass i gathers with radius r_i, r_{i+1}^2 = r_i^2 (i + alpha) / (i + 1),
//! and the per-pass estimates are averaged. [`ProgressiveCaustics`] traces a render's photon map of each pass
//! with that pass's radius, and [`CausticTotals`] adds up the passes' photon work.

use super::emit::Casters;
use super::trace::{plan_with, trace_photons_with, CausticPass, Skip, TraceOptions};
use super::CausticParams;
use super::{CausticMap, EstimateParams, Gather, PhotonError, PhotonMap};
use crate::color::Rgb;
use crate::scene::render_scene::RenderScene;
use crate::special::ln_gamma;
use std::time::Instant;

/// Automatic initial radius: this fraction of the diagonal of the casters' bounds, at most
/// [`AUTO_RADIUS_SCENE`] of the scene's diagonal.
pub const AUTO_RADIUS_CASTERS: f32 = 0.02;

/// Cap of the automatic initial radius, as a fraction of the scene's bounds diagonal.
pub const AUTO_RADIUS_SCENE: f32 = 0.01;

/// The radius schedule r_i of probabilistic progressive photon mapping; passes count from 1 (r_1 = r0).
///
/// For 0 < alpha < 1 the variance grows like 1 / r_i^2 ~ i^(1 - alpha) while the bias falls like r_i^2 ~
/// i^(alpha - 1), so the average of the passes converges (r_i -> 0 and sum r_i^2 diverges).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProgressiveRadius {
    /// Radius of the first pass.
    pub r0: f32,
    /// Fraction of new photons kept per pass, in (0, 1); 2/3 by default.
    pub alpha: f32,
}

impl ProgressiveRadius {
    /// A checked schedule.
    pub fn new(r0: f32, alpha: f32) -> Result<Self, PhotonError> {
        if !(r0 > 0.0 && r0.is_finite()) {
            return Err(PhotonError::Radius(r0));
        }
        if !(alpha > 0.0 && alpha < 1.0) {
            return Err(PhotonError::Alpha(alpha));
        }
        Ok(Self { r0, alpha })
    }

    /// r_i^2 in closed form: r0^2 prod_{j=1}^{i-1} (j + alpha) / (j + 1) = r0^2 Gamma(i + alpha) /
    /// (Gamma(1 + alpha) Gamma(i + 1)). Pass 0 is treated as pass 1.
    pub fn radius2(&self, pass: u32) -> f32 {
        let i = pass.max(1) as f64;
        let a = self.alpha as f64;
        let ratio = (ln_gamma(i + a) - ln_gamma(1.0 + a) - ln_gamma(i + 1.0)).exp();
        ((self.r0 as f64).powi(2) * ratio) as f32
    }

    /// r_i.
    pub fn radius(&self, pass: u32) -> f32 {
        self.radius2(pass).sqrt()
    }

    /// One step of the recurrence: r_{i+1}^2 from r_i^2.
    pub fn next_radius2(&self, r2: f32, pass: u32) -> f32 {
        let i = pass.max(1) as f32;
        r2 * (i + self.alpha) / (i + 1.0)
    }

    /// r_1^2, r_2^2, ... by the recurrence (carried in f64, so long runs do not drift).
    pub fn radii2(self) -> impl Iterator<Item = f32> {
        let alpha = self.alpha as f64;
        (1u32..).scan((self.r0 as f64).powi(2), move |r2, i| {
            let current = *r2;
            *r2 = current * (i as f64 + alpha) / (i as f64 + 1.0);
            Some(current as f32)
        })
    }
}

impl Default for ProgressiveRadius {
    fn default() -> Self {
        Self { r0: 1.0, alpha: 2.0 / 3.0 }
    }
}

/// Running mean of the per-pass estimates at one point (Knaus and Zwicker 2011).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ProgressiveAverage {
    mean: Rgb,
    passes: u32,
}

impl ProgressiveAverage {
    /// Adds one pass's estimate.
    pub fn add(&mut self, estimate: Rgb) {
        self.passes += 1;
        self.mean += (estimate - self.mean) / self.passes as f32;
    }

    /// Mean of the passes so far (zero before the first).
    pub fn mean(&self) -> Rgb {
        self.mean
    }

    /// Number of passes added.
    pub fn passes(&self) -> u32 {
        self.passes
    }
}

/// Progressive caustics for a render: the casters found once, then one photon map per render pass with
/// the radius of that pass.
#[derive(Clone, Debug)]
pub struct ProgressiveCaustics {
    casters: Casters,
    /// Aim the photons at the casters (false for a forced pass without casters).
    aim: bool,
    params: CausticParams,
    r0: f32,
    seed: u64,
}

impl ProgressiveCaustics {
    /// The plan for `scene`, or why it needs no photons.
    ///
    /// The initial radius is `params.radius`, or when `None` [`AUTO_RADIUS_CASTERS`] of the diagonal of the
    /// casters' bounds (a caustic has the scale of its caster), capped at [`AUTO_RADIUS_SCENE`] of the
    /// scene's diagonal.
    pub fn new(scene: &RenderScene, params: &CausticParams, seed: u64) -> Result<Self, Skip> {
        Self::with_force(scene, params, seed, false)
    }

    /// [`ProgressiveCaustics::new`], with `force` even where the scene needs no photons (see
    /// [`super::plan_with`]).
    pub fn with_force(scene: &RenderScene, params: &CausticParams, seed: u64, force: bool) -> Result<Self, Skip> {
        let (casters, aim) = plan_with(scene, params, seed, force)?;
        let r0 = params.radius.filter(|r| *r > 0.0 && r.is_finite()).unwrap_or_else(|| {
            let b = casters
                .shapes
                .iter()
                .fold(crate::geometry::Aabb::EMPTY, |b, &p| b.union(scene.geometry.placed_bounds(p)));
            let scene_cap = AUTO_RADIUS_SCENE * scene.bounds.extent().length();
            (AUTO_RADIUS_CASTERS * b.extent().length()).min(scene_cap).max(f32::MIN_POSITIVE)
        });
        Ok(Self { casters, aim, params: params.clone(), r0, seed })
    }

    /// Radius of render pass `pass` (from 0): r_{pass + 1} of the progressive schedule (Knaus and Zwicker
    /// 2011); alpha >= 1 keeps r0.
    pub fn radius(&self, pass: u32) -> f32 {
        match ProgressiveRadius::new(self.r0, self.params.alpha) {
            Ok(s) => s.radius(pass + 1),
            Err(_) => self.r0,
        }
    }

    /// Gather parameters of pass `pass`: the k nearest photons within r_i when `k_nearest >= 2`, else every
    /// photon within r_i. Once r_i falls below the k-th neighbour's distance both are the fixed-radius
    /// estimate, so the average over passes converges either way.
    pub fn gather(&self, pass: u32) -> EstimateParams {
        let r = self.radius(pass);
        let k = self.params.k_nearest as usize;
        let mut p = EstimateParams::fixed(r, self.params.filter);
        if k >= 2 {
            p.gather = Gather::Nearest { k, max_radius: r };
        }
        p
    }

    /// Traces the photon map of render pass `pass`.
    pub fn pass(&self, scene: &RenderScene, pass: u32) -> (CausticMap, CausticPass) {
        let start = Instant::now();
        let n = self.params.caustic_photons as u64;
        let opts = TraceOptions { aim: self.aim, ..TraceOptions::default() };
        let mut traced = trace_photons_with(scene, &self.casters, n, pass, self.seed, opts);
        let mut map = CausticMap::new(std::mem::take(&mut traced.map), self.gather(pass));
        if self.params.deep_lookup {
            map = map.with_deep();
        }
        traced.map = PhotonMap::default();
        traced.time = start.elapsed();
        (map, traced)
    }
}

/// Photon work summed over the passes of a render, for the summary.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CausticTotals {
    /// Photon passes traced.
    pub passes: u32,
    /// Photons emitted over all passes.
    pub emitted: u64,
    /// Photons stored over all passes.
    pub stored: u64,
    /// Emitted photons that stored nothing.
    pub wasted: u64,
    /// Largest photon map, bytes.
    pub max_bytes: usize,
    /// Gather radius of the last pass.
    pub last_radius: f32,
    /// Time spent planning and tracing photons.
    pub time: std::time::Duration,
}

impl CausticTotals {
    /// Adds one pass traced with gather radius `radius`.
    pub fn add(&mut self, pass: &CausticPass, map: &CausticMap, radius: f32) {
        self.passes += 1;
        self.emitted += pass.emitted;
        self.stored += pass.stored;
        self.wasted += pass.wasted;
        self.max_bytes = self.max_bytes.max(map.bytes());
        self.last_radius = radius;
        self.time += pass.time;
    }

    /// One line for the summary.
    pub fn note(&self) -> String {
        format!(
            "{} pass(es): {} emitted, {} stored, {} wasted; last radius {:.4}; largest map {:.1} MiB",
            self.passes,
            self.emitted,
            self.stored,
            self.wasted,
            self.last_radius,
            self.max_bytes as f64 / (1u64 << 20) as f64
        )
    }
}
