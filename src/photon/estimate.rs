//! The photon radiance estimate, the report's equation 16 (Jensen 1996): L = sum f(wi) dPhi / (pi r^2),
//! with an optional normalised filter kernel and a leak guard.

use super::grid::PhotonGrid;
use super::PhotonFilter;
use super::{Photon, PhotonMap};
use crate::color::Rgb;
use glam::Vec3;
use std::f32::consts::FRAC_1_PI;

/// Most photons a gather reads from a [`PhotonGrid`]'s cells; where they hold more, the kd-tree is searched.
pub const GRID_CANDIDATES: usize = 1024;

/// How the gather radius is chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Gather {
    /// Every photon within this fixed radius.
    Fixed(f32),
    /// The `k` nearest photons, the radius being the distance to the k-th, at most `max_radius` (which may
    /// be infinite). The k-th photon only sets the radius, so use k >= 2.
    Nearest {
        /// Number of photons.
        k: usize,
        /// Largest radius searched.
        max_radius: f32,
    },
}

/// Parameters of [`PhotonMap::estimate`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EstimateParams {
    /// How the radius is chosen.
    pub gather: Gather,
    /// Filter kernel.
    pub filter: PhotonFilter,
    /// Leak guard: photons whose stored normal has a cosine below this with the query normal are ignored
    /// (default 0.5, i.e. 60 degrees: a wall next to the floor or a thin surface's back side is rejected
    /// while a curved surface within the gather disk is kept).
    pub normal_cos_min: f32,
    /// Also ignore photons whose `wi` points below the query surface (default true).
    pub reject_below: bool,
}

impl EstimateParams {
    /// The `k` nearest photons within `max_radius`, with the default leak guard.
    pub fn nearest(k: usize, max_radius: f32, filter: PhotonFilter) -> Self {
        Self { gather: Gather::Nearest { k, max_radius }, filter, normal_cos_min: 0.5, reject_below: true }
    }

    /// A fixed radius `r`, with the default leak guard.
    pub fn fixed(r: f32, filter: PhotonFilter) -> Self {
        Self { gather: Gather::Fixed(r), filter, normal_cos_min: 0.5, reject_below: true }
    }

    /// The largest radius a gather may use (infinite for the k nearest without a bound).
    pub fn max_radius(&self) -> f32 {
        match self.gather {
            Gather::Fixed(r) => r,
            Gather::Nearest { max_radius, .. } => max_radius,
        }
    }
}

/// The filter kernel K at `s2 = d^2 / r^2`, normalised so that its integral over the unit disk is 1; the
/// estimate divides by r^2 to normalise over the disk of radius r.
///
/// - Box: K = 1 / pi (equation 16).
/// - Cone (Jensen, k = 1): w = 1 - d / (k r); its disk integral is pi r^2 (1 - 2 / (3k)), so K = 3 (1 - s) / pi.
/// - Epanechnikov: w = 2 (1 - s^2); the disk integral of 1 - s^2 is pi / 2, so K = 2 (1 - s^2) / pi.
pub fn kernel(filter: PhotonFilter, s2: f32) -> f32 {
    match filter {
        PhotonFilter::Box => FRAC_1_PI,
        PhotonFilter::Cone => 3.0 * FRAC_1_PI * (1.0 - s2.sqrt()).max(0.0),
        PhotonFilter::Epanechnikov => 2.0 * FRAC_1_PI * (1.0 - s2).max(0.0),
    }
}

impl PhotonMap {
    /// Reflected radiance at `p` (surface normal `n`, facing the viewer) from the photons:
    /// L = sum K(d / r) f_d(wi) dPhi / r^2 (equation 16 with a normalised kernel K, see [`kernel`]).
    ///
    /// `f_d(wi)` is the diffuse BSDF (without cosine) for a world-space `wi`; `f_d = 1` gives irradiance.
    /// With [`Gather::Nearest`] and k photons found, the k-th photon only sets the radius and is left out of
    /// the sum: the k - 1 photons inside are then uniform in the disk for locally uniform density, so
    /// E[(k - 1) / (pi r_k^2)] is exactly the density (E[1 / Gamma(k)] = 1 / (k - 1)), whereas equation 16 as
    /// written overestimates by k / (k - 1). With fewer than k found, r is `max_radius` and all are summed
    /// (if `max_radius` is infinite, the farthest photon found sets r and is left out).
    /// `scratch` holds the neighbours between calls (no allocation once grown).
    pub fn estimate(
        &self,
        p: Vec3,
        n: Vec3,
        f_d: impl Fn(Vec3) -> Rgb,
        params: &EstimateParams,
        scratch: &mut Vec<(f32, u32)>,
    ) -> Rgb {
        self.gather(p, n, |wi| f_d(wi.normalize_or(Vec3::Z)), params, scratch)
    }

    /// [`PhotonMap::estimate`] with `weight` given each photon's `wi` unnormalised (enough for a test of
    /// its side, as for a constant BSDF).
    pub(crate) fn gather(
        &self,
        p: Vec3,
        n: Vec3,
        weight: impl Fn(Vec3) -> Rgb,
        params: &EstimateParams,
        scratch: &mut Vec<(f32, u32)>,
    ) -> Rgb {
        self.gather_with(None, p, n, weight, params, scratch)
    }

    /// [`PhotonMap::gather`], searching `grid` (a [`PhotonGrid`] over the same photons) where the radius
    /// allows and its cells around `p` hold at most [`GRID_CANDIDATES`] photons, else the kd-tree. Both find
    /// the same photons (up to ties in the k-th distance); the sum runs in the order of the one searched.
    pub(crate) fn gather_with(
        &self,
        grid: Option<&PhotonGrid>,
        p: Vec3,
        n: Vec3,
        weight: impl Fn(Vec3) -> Rgb,
        params: &EstimateParams,
        scratch: &mut Vec<(f32, u32)>,
    ) -> Rgb {
        let mut sum = Rgb::ZERO;
        let r2;
        let grid = grid.filter(|g| params.max_radius() <= g.max_radius());
        match params.gather {
            Gather::Fixed(r) => {
                r2 = r * r;
                let mut add = |ph: &Photon, d2: f32| sum += contribution(ph, d2 / r2, n, &weight, params);
                let gridded =
                    grid.is_some_and(|g| g.within(p, r, GRID_CANDIDATES, |i, d2| add(&g.photons()[i as usize], d2)));
                if !gridded {
                    self.within_radius(p, r, add);
                }
            }
            Gather::Nearest { k, max_radius } => {
                let mut photons = self.photons();
                scratch.clear();
                let gridded = k > 0
                    && grid.is_some_and(|g| g.within(p, max_radius, GRID_CANDIDATES, |i, d2| scratch.push((d2, i))));
                let found = if gridded {
                    // Every photon within the radius: the k nearest by selection, the k-th setting the radius.
                    photons = grid.map_or(photons, PhotonGrid::photons);
                    if scratch.len() >= k {
                        scratch.select_nth_unstable_by(k - 1, |a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
                        r2 = scratch[k - 1].0;
                        &scratch[..k - 1]
                    } else {
                        r2 = max_radius * max_radius;
                        &scratch[..]
                    }
                } else {
                    // A max-heap: the farthest photon is first.
                    self.k_nearest_heap(p, k, max_radius, scratch);
                    if scratch.len() < k && max_radius.is_finite() {
                        r2 = max_radius * max_radius;
                        &scratch[..]
                    } else {
                        r2 = scratch.first().map_or(0.0, |&(d2, _)| d2);
                        scratch.get(1..).unwrap_or(&[])
                    }
                };
                for &(d2, i) in found {
                    sum += contribution(&photons[i as usize], d2 / r2, n, &weight, params);
                }
            }
        }
        if r2 > 0.0 && r2.is_finite() {
            sum / r2
        } else {
            Rgb::ZERO
        }
    }

    /// Irradiance at `p`: [`PhotonMap::estimate`] with `f_d = 1`.
    pub fn irradiance(&self, p: Vec3, n: Vec3, params: &EstimateParams, scratch: &mut Vec<(f32, u32)>) -> Rgb {
        self.estimate(p, n, |_| Rgb::ONE, params, scratch)
    }
}

/// One photon's term of the sum, `K weight(wi) dPhi`, or zero when the leak guard rejects it; the guard
/// compares the unnormalised decoded vectors, which keeps their signs and angles.
#[inline]
fn contribution(ph: &Photon, s2: f32, n: Vec3, weight: &impl Fn(Vec3) -> Rgb, params: &EstimateParams) -> Rgb {
    let normal = ph.normal_unnormalised();
    if normal.dot(n) < params.normal_cos_min * normal.length() {
        return Rgb::ZERO;
    }
    let wi = ph.wi_unnormalised();
    if params.reject_below && wi.dot(n) <= 0.0 {
        return Rgb::ZERO;
    }
    kernel(params.filter, s2) * weight(wi) * ph.flux()
}
