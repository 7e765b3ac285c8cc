//! Term 5 of the five-term integrator from a photon map: the report's equation 16 through the non-delta
//! (diffuse and glossy) lobes of the BSDF at the query point, from the map of one progressive pass (which
//! [`super::ProgressiveCaustics`] traces).

use super::{EstimateParams, Gather, Photon, PhotonGrid, PhotonMap};
use crate::bsdf::{Bsdf, Lobes, ShadingPoint};
use crate::color::Rgb;
use crate::geometry::Frame;
use crate::scene::render_scene::Intersection;
use glam::Vec3;
use std::cell::RefCell;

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
