//! Ray-scene intersection behind one trait, with interchangeable backends.
//!
//! All backends are built from the same [`Geometry`] and report the same [`Hit`]: Embree (features
//! `embree` and `embree4`), the native [`Octree`] after the report the project follows, and [`BruteForce`], the
//! reference the tests compare the others against.

mod brute;
#[cfg(embree)]
pub mod embree;
mod hints;
mod octree;

pub use brute::BruteForce;
pub use hints::{BuildHints, BuildQuality, HIGH_RAYS_PER_PRIMITIVE, LOW_RAYS_PER_PRIMITIVE};
pub use octree::Octree;

use crate::geometry::{intersect, Geometry, Hit, Ray, Shape};
use std::fmt;
use std::str::FromStr;

/// A ray query: the ray and the end of its interval `(0, t_max)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayQuery {
    /// The ray.
    pub ray: Ray,
    /// End of the interval.
    pub t_max: f32,
}

impl RayQuery {
    /// A query over `(0, t_max)`.
    pub fn new(ray: Ray, t_max: f32) -> Self {
        Self { ray, t_max }
    }
}

/// A ray-scene intersection structure, immutable once built and shared by all render threads.
///
/// Rays are tested on the open interval `(0, t_max)`; rays with a NaN or infinite origin or direction
/// never hit and never crash.
///
/// Besides single rays, a backend answers packets of up to [`Accel::packet_width`] rays at once (Embree's
/// `rtcIntersect4/8/16`); the others answer a packet ray by ray. A packet's answers may depend on which
/// rays share it only through ties between coincident primitives, so the render loop forms packets from
/// what a sample alone determines (see `render::wavefront`).
pub trait Accel: Send + Sync {
    /// The closest hit before `t_max`.
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Hit>;
    /// True when anything lies on the ray before `t_max` (shadow rays).
    fn occluded(&self, ray: &Ray, t_max: f32) -> bool;
    /// Most rays per packet query.
    fn packet_width(&self) -> usize {
        1
    }
    /// The closest hits of up to [`Accel::packet_width`] queries, best for coherent rays.
    fn intersect_packet(&self, queries: &[RayQuery], hits: &mut [Option<Hit>]) {
        debug_assert_eq!(queries.len(), hits.len());
        for (q, h) in queries.iter().zip(hits) {
            *h = self.intersect(&q.ray, q.t_max);
        }
    }
    /// [`Accel::occluded`] for up to [`Accel::packet_width`] queries.
    fn occluded_packet(&self, queries: &[RayQuery], occluded: &mut [bool]) {
        debug_assert_eq!(queries.len(), occluded.len());
        for (q, o) in queries.iter().zip(occluded) {
            *o = self.occluded(&q.ray, q.t_max);
        }
    }
    /// Short backend name for logs and summaries.
    fn name(&self) -> &'static str;
    /// The BVH build quality, for backends that have one.
    fn build_quality(&self) -> Option<BuildQuality> {
        None
    }
    /// User geometries attached (Embree: one per sphere), for backends that have them.
    fn user_geometries(&self) -> Option<usize> {
        None
    }
}

/// Which accelerator to build.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Backend {
    /// Debian's Embree (needs the `embree` feature).
    #[default]
    Embree,
    /// The native octree.
    Octree,
    /// Test every primitive (for tests).
    Brute,
}

impl Backend {
    /// Every backend with its name, as `--backend`, render identities and summaries spell it, in the order
    /// of declaration.
    pub const NAMES: [(Backend, &'static str); 3] =
        [(Backend::Embree, "embree"), (Backend::Octree, "octree"), (Backend::Brute, "brute")];

    /// The backend's name.
    pub const fn name(self) -> &'static str {
        Self::NAMES[self as usize].1
    }

    /// The backend named `name`.
    pub fn from_name(name: &str) -> Option<Backend> {
        Self::NAMES.iter().find(|(_, n)| *n == name).map(|&(b, _)| b)
    }
}

// `Backend::name` indexes the table by declaration order.
const _: () = {
    let mut i = 0;
    while i < Backend::NAMES.len() {
        assert!(Backend::NAMES[i].0 as usize == i);
        i += 1;
    }
};

impl FromStr for Backend {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Backend::from_name(s).ok_or_else(|| {
            let names: Vec<&str> = Backend::NAMES.iter().map(|(_, n)| *n).collect();
            let (last, rest) = names.split_last().expect("a backend");
            format!("unknown backend '{s}' (expected {} or {last})", rest.join(", "))
        })
    }
}

impl fmt::Display for Backend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Errors raised while building an accelerator.
#[derive(Debug, thiserror::Error)]
pub enum AccelError {
    /// The binary was built without Embree.
    #[error("this build of caustic has no Embree backend (built without the `embree` feature); use --backend octree")]
    EmbreeUnavailable,
    /// Embree reported an error.
    #[error("Embree: {0}")]
    Embree(String),
}

/// Builds the accelerator `backend` over `geometry` with default hints.
pub fn build(backend: Backend, geometry: &Geometry) -> Result<Box<dyn Accel>, AccelError> {
    build_with(backend, geometry, &BuildHints::default())
}

/// Builds the accelerator `backend` over `geometry`, using what `hints` say about the render.
pub fn build_with(backend: Backend, geometry: &Geometry, hints: &BuildHints) -> Result<Box<dyn Accel>, AccelError> {
    #[cfg(not(embree))]
    let _ = hints;
    match backend {
        #[cfg(embree)]
        Backend::Embree => Ok(Box::new(embree::EmbreeAccel::with_hints(geometry, hints)?)),
        #[cfg(not(embree))]
        Backend::Embree => Err(AccelError::EmbreeUnavailable),
        Backend::Octree => Ok(Box::new(Octree::new(geometry))),
        Backend::Brute => Ok(Box::new(BruteForce::new(geometry))),
    }
}

/// Tests one primitive of `shape` with the shared analytic routines.
#[inline]
pub(crate) fn intersect_prim(shape: &Shape, prim: u32, ray: &Ray, t_max: f32) -> Option<intersect::PrimHit> {
    match shape {
        Shape::Mesh(m) => {
            let [a, b, c] = m.triangle(prim);
            intersect::ray_triangle(ray, a, b, c, t_max)
        }
        Shape::Sphere(s) => intersect::ray_sphere(ray, s, t_max),
        Shape::Quad(q) => intersect::ray_quad(ray, q, t_max),
    }
}

#[cfg(test)]
mod tests {
    use super::Backend;

    #[test]
    fn backend_names_read_back() {
        for (b, name) in Backend::NAMES {
            assert_eq!(b.name(), name);
            assert_eq!(name.parse::<Backend>(), Ok(b));
            assert_eq!(b.to_string(), name);
        }
        let e = "bvh".parse::<Backend>().unwrap_err();
        assert_eq!(e, "unknown backend 'bvh' (expected embree, octree or brute)");
    }
}
