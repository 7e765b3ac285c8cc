//! The caustic photon map: compact photons, a balanced implicit kd-tree, the radiance estimate and
//! progressive radius reduction.
//!
//! A photon stores where it landed, the direction `wi` back toward where it came from (pbrt's convention:
//! the negated travel direction), its flux and the surface normal at the store point for the leak guard.
//! The tracing pass ([`trace_caustic_photons`]) builds a `Vec<Photon>` with [`Photon::new`] and hands it
//! to [`PhotonMap::build`]; [`CausticMap`] answers term 5 of the five-term integrator from it, and
//! [`ProgressiveCaustics`] traces a new map with a smaller radius for every render pass.

mod emit;
mod estimate;
mod grid;
mod kdtree;
mod lookup;
mod params;
mod progressive;
mod trace;

pub use emit::{Casters, ConeScratch};
pub use estimate::{kernel, EstimateParams, Gather, GRID_CANDIDATES};
pub use grid::PhotonGrid;
pub use kdtree::{PhotonMap, PhotonMapStats};
pub use lookup::{CausticLookup, CausticMap, DEEP_K, DEEP_RADIUS, DEEP_STRIDE};
pub use params::{CausticParams, PhotonFilter};
pub use progressive::{
    CausticTotals, ProgressiveAverage, ProgressiveCaustics, ProgressiveRadius, AUTO_RADIUS_CASTERS, AUTO_RADIUS_SCENE,
};
pub use trace::{plan, plan_with, trace_caustic_photons, CausticPass, Skip, DOMAIN_CAUSTIC, REACH_TRIES};
#[doc(hidden)]
pub use trace::{trace_photons_with, TraceOptions};

use crate::color::Rgb;
use glam::{Vec2, Vec3};

/// Errors of the photon-map parameters.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum PhotonError {
    /// The initial progressive radius is not a positive finite number.
    #[error("photon radius must be positive and finite, got {0}")]
    Radius(f32),
    /// The progressive alpha is outside (0, 1).
    #[error("progressive photon-mapping alpha must lie in (0, 1), got {0}")]
    Alpha(f32),
}

/// One stored photon: 32 bytes (position 3 x f32, flux 3 x f32, `wi` as 2 x u16 octahedral, normal as
/// 2 x 15-bit octahedral plus the kd-tree split axis in the last 2 bits).
///
/// Flux stays in full f32 precision: the estimate sums thousands of photons and is checked against analytic
/// irradiance, which RGBE-style shared exponents (relative error up to 2^-8 on the largest channel and worse
/// on the others) would bias for colored flux.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Photon {
    position: Vec3,
    flux: Rgb,
    wi: [u16; 2],
    normal_axis: u32,
}

const NORMAL_BITS: u32 = 15;
const NORMAL_MASK: u32 = (1 << NORMAL_BITS) - 1;
const AXIS_SHIFT: u32 = 2 * NORMAL_BITS;

impl Photon {
    /// A photon at `position` with flux `flux`; `wi` points from the store point back toward where the
    /// photon came from (the negated direction it travelled). `normal` is the surface normal there; it is
    /// flipped if needed to face `wi`'s side, so either orientation may be passed. Both are normalised.
    pub fn new(position: Vec3, wi: Vec3, normal: Vec3, flux: Rgb) -> Self {
        let wi = wi.normalize_or(Vec3::Z);
        let n = normal.normalize_or(wi);
        let n = if n.dot(wi) < 0.0 { -n } else { n };
        let [wx, wy] = oct_encode(wi, 16);
        let [nx, ny] = oct_encode(n, NORMAL_BITS);
        Self { position, flux, wi: [wx as u16, wy as u16], normal_axis: nx | (ny << NORMAL_BITS) }
    }

    /// Where the photon was stored.
    pub fn position(&self) -> Vec3 {
        self.position
    }

    /// Flux carried by the photon (watts per RGB channel).
    pub fn flux(&self) -> Rgb {
        self.flux
    }

    /// Unit direction from the store point back toward where the photon came from.
    pub fn wi(&self) -> Vec3 {
        self.wi_unnormalised().normalize_or(Vec3::Z)
    }

    /// Unit surface normal at the store point, on the side `wi` arrives from.
    pub fn normal(&self) -> Vec3 {
        self.normal_unnormalised().normalize_or(Vec3::Z)
    }

    /// [`Photon::wi`] before normalisation (length in `[1/sqrt(3), 1]`), for tests of its side only.
    pub(crate) fn wi_unnormalised(&self) -> Vec3 {
        oct_decode_unnormalised([self.wi[0] as u32, self.wi[1] as u32], 16)
    }

    /// [`Photon::normal`] before normalisation.
    pub(crate) fn normal_unnormalised(&self) -> Vec3 {
        let q = [self.normal_axis & NORMAL_MASK, (self.normal_axis >> NORMAL_BITS) & NORMAL_MASK];
        oct_decode_unnormalised(q, NORMAL_BITS)
    }

    /// Split axis of the kd-tree node this photon is (0, 1 or 2; meaningless for leaves).
    pub(crate) fn axis(&self) -> usize {
        (self.normal_axis >> AXIS_SHIFT) as usize % 3
    }

    pub(crate) fn set_axis(&mut self, axis: usize) {
        debug_assert!(axis < 3);
        self.normal_axis = (self.normal_axis & !(3 << AXIS_SHIFT)) | ((axis as u32) << AXIS_SHIFT);
    }
}

/// Octahedral map of a unit vector to two `bits`-bit integers (Cigolle et al. 2014, "A Survey of Efficient
/// Representations for Independent Unit Vectors").
fn oct_encode(v: Vec3, bits: u32) -> [u32; 2] {
    let p = Vec2::new(v.x, v.y) / (v.x.abs() + v.y.abs() + v.z.abs());
    let p = if v.z < 0.0 { (Vec2::ONE - Vec2::new(p.y.abs(), p.x.abs())) * sign_not_zero(p) } else { p };
    let scale = ((1u32 << bits) - 1) as f32;
    let q = ((p.clamp(Vec2::NEG_ONE, Vec2::ONE) * 0.5 + 0.5) * scale).round();
    [q.x as u32, q.y as u32]
}

/// Inverse of [`oct_encode`] up to the length (a point of the octahedron |x| + |y| + |z| = 1).
fn oct_decode_unnormalised(q: [u32; 2], bits: u32) -> Vec3 {
    let scale = ((1u32 << bits) - 1) as f32;
    let p = Vec2::new(q[0] as f32, q[1] as f32) / scale * 2.0 - 1.0;
    let z = 1.0 - p.x.abs() - p.y.abs();
    let xy = if z < 0.0 { (Vec2::ONE - Vec2::new(p.y.abs(), p.x.abs())) * sign_not_zero(p) } else { p };
    Vec3::new(xy.x, xy.y, z)
}

fn sign_not_zero(p: Vec2) -> Vec2 {
    Vec2::new(if p.x >= 0.0 { 1.0 } else { -1.0 }, if p.y >= 0.0 { 1.0 } else { -1.0 })
}
