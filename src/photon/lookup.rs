//! Term 5 of the five-term integrator from a photon map: the report's equation 16 through the non-delta
//! (diffuse and glossy) lobes of the BSDF at the query point, one progressive pass at a time.

use super::emit::Casters;
use super::trace::{plan_with, trace_photons_with, CausticPass, Skip, TraceOptions};
use super::CausticParams;
use super::{EstimateParams, Gather, Photon, PhotonGrid, PhotonMap, ProgressiveRadius};
use crate::bsdf::{Bsdf, Lobes, ShadingPoint};
use crate::color::Rgb;
use crate::geometry::Frame;
use crate::scene::render_scene::{Intersection, RenderScene};
use glam::Vec3;
use std::cell::RefCell;
use std::time::Instant;

/// Automatic initial radius: this fraction of the diagonal of the casters' bounds, at most
/// [`AUTO_RADIUS_SCENE`] of the scene's diagonal.
pub const AUTO_RADIUS_CASTERS: f32 = 0.02;

/// Cap of the automatic initial radius, as a fraction of the scene's bounds diagonal.
pub const AUTO_RADIUS_SCENE: f32 = 0.01;

/// The coarse map of the deep vertices keeps one photon in this many.
pub const DEEP_STRIDE: usize = 8;

/// The coarse map's largest gather radius, in radii of the first vertex's gather.
pub const DEEP_RADIUS: f32 = 2.0;

/// Photons the coarse map's gather takes at most (the nearest).
pub const DEEP_K: usize = 16;

thread_local! {
    static SCRATCH: RefCell<Vec<(f32, u32)>> = const { RefCell::new(Vec::new()) };
}

/// Caustic radiance at a diffuse point (term 5), from a photon map.
pub trait CausticLookup: Send + Sync {
    /// Outgoing caustic radiance towards `wo` (local) at `its` (whose shading point is `at`), through the
    /// non-delta lobes of `bsdf`.
    fn radiance(&self, its: &Intersection, frame: &Frame, at: &ShadingPoint, wo: Vec3, bsdf: &dyn Bsdf) -> Rgb;

    /// The same at a non-delta vertex behind the first, by a cheaper and coarser estimate; `None` where
    /// there is none for this vertex, whose caustic light is then traced.
    fn deep_radiance(
        &self,
        its: &Intersection,
        frame: &Frame,
        at: &ShadingPoint,
        wo: Vec3,
        bsdf: &dyn Bsdf,
    ) -> Option<Rgb>;
}

/// A photon map with its gather parameters, as term 5 queries it.
#[derive(Clone, Debug)]
pub struct CausticMap {
    /// The photons.
    pub map: PhotonMap,
    /// Radius, kernel and leak guard.
    pub params: EstimateParams,
    /// The photons again, gridded for gathers within the radius of `params` as built.
    grid: Option<PhotonGrid>,
    /// The coarse map for the non-delta vertices behind the first ([`CausticLookup::deep_radiance`]).
    deep: Option<Box<CausticMap>>,
}

impl CausticMap {
    /// The lookup of `map` with `params`, gridded for their radius.
    pub fn new(map: PhotonMap, params: EstimateParams) -> Self {
        let grid = PhotonGrid::build(map.photons(), params.max_radius());
        Self { map, params, grid, deep: None }
    }

    /// With the coarse map that [`CausticLookup::deep_radiance`] gathers from: every [`DEEP_STRIDE`]-th
    /// photon in the tree's order (consecutive photons are neighbours) with that many times its flux, which
    /// keeps the flux of every region, gathered from the [`DEEP_K`] nearest within [`DEEP_RADIUS`] times the
    /// radius of `params`. Where photons are sparse, most of the scene, that is a fixed-radius gather of a few
    /// photons; where they are dense, the k nearest bound its cost.
    pub fn with_deep(mut self) -> Self {
        let radius = DEEP_RADIUS * self.params.max_radius();
        let coarse: Vec<Photon> = self
            .map
            .photons()
            .iter()
            .step_by(DEEP_STRIDE)
            .map(|ph| Photon::new(ph.position(), ph.wi(), ph.normal(), ph.flux() * DEEP_STRIDE as f32))
            .collect();
        let params = EstimateParams { gather: Gather::Nearest { k: DEEP_K, max_radius: radius }, ..self.params };
        self.deep = Some(Box::new(CausticMap::new(PhotonMap::build(coarse), params)));
        self
    }

    /// The coarse map of [`CausticMap::with_deep`], if built.
    pub fn deep(&self) -> Option<&CausticMap> {
        self.deep.as_deref()
    }

    /// Irradiance at `p` on the side `n` faces, gathered as [`CausticLookup::radiance`] gathers (through the
    /// grid where it serves).
    pub fn irradiance(&self, p: Vec3, n: Vec3) -> Rgb {
        SCRATCH
            .with(|s| self.map.gather_with(self.grid.as_ref(), p, n, |_| Rgb::ONE, &self.params, &mut s.borrow_mut()))
    }

    /// Bytes held by the photons, their grid and the coarse map.
    pub fn bytes(&self) -> usize {
        self.map.bytes() + self.grid.as_ref().map_or(0, PhotonGrid::bytes) + self.deep.as_ref().map_or(0, |d| d.bytes())
    }

    /// The normal at `its` on the side of `wo` (local to `frame`), for the leak guard.
    fn facing(its: &Intersection, frame: &Frame, wo: Vec3) -> Vec3 {
        let ng = its.sp.ng;
        if ng.dot(frame.to_world(wo)) < 0.0 {
            -ng
        } else {
            ng
        }
    }
}

impl CausticLookup for CausticMap {
    /// L = sum K f_d(wo, wi_p) dPhi_p / r^2 over the photons near `its` (equation 16), with `wi_p` each
    /// photon's incoming direction and the leak guard on the geometric normal turned to the viewer.
    fn radiance(&self, its: &Intersection, frame: &Frame, at: &ShadingPoint, wo: Vec3, bsdf: &dyn Bsdf) -> Rgb {
        if self.map.is_empty() {
            return Rgb::ZERO;
        }
        let n = Self::facing(its, frame, wo);
        let grid = self.grid.as_ref();
        SCRATCH.with(|s| {
            let scratch = &mut s.borrow_mut();
            match bsdf.diffuse_constant(at, wo) {
                // f does not depend on wi: sum the photons arriving on wo's side and scale once.
                Some(f) if f == Rgb::ZERO => Rgb::ZERO,
                Some(f) => {
                    let side = if wo.z < 0.0 { -frame.n } else { frame.n };
                    let same_side = |wi: Vec3| if wi.dot(side) > 0.0 { Rgb::ONE } else { Rgb::ZERO };
                    f * self.map.gather_with(grid, its.sp.p, n, same_side, &self.params, scratch)
                }
                None => {
                    let f_d = |wi: Vec3| bsdf.eval(at, wo, frame.to_local(wi.normalize_or(Vec3::Z)), Lobes::NON_DELTA);
                    self.map.gather_with(grid, its.sp.p, n, f_d, &self.params, scratch)
                }
            }
        })
    }

    /// Equation 16 over the coarse map (see [`CausticMap::with_deep`]); `None` without one.
    fn deep_radiance(
        &self,
        its: &Intersection,
        frame: &Frame,
        at: &ShadingPoint,
        wo: Vec3,
        bsdf: &dyn Bsdf,
    ) -> Option<Rgb> {
        Some(self.deep.as_ref()?.radiance(its, frame, at, wo, bsdf))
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
