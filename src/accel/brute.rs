//! The brute-force accelerator: every primitive against every ray. The reference for tests.

use super::{intersect_prim, Accel};
use crate::geometry::{Geometry, Hit, Ray};

/// Tests every primitive of the scene; O(n) per ray.
pub struct BruteForce {
    geometry: Geometry,
}

impl BruteForce {
    /// Keeps a copy of the geometry.
    pub fn new(geometry: &Geometry) -> Self {
        Self { geometry: geometry.clone() }
    }
}

impl Accel for BruteForce {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Hit> {
        if !ray.is_valid() {
            return None;
        }
        let mut best: Option<Hit> = None;
        let mut t_max = t_max;
        for (si, shape) in self.geometry.shapes.iter().enumerate() {
            for prim in 0..shape.prim_count() {
                if let Some(h) = intersect_prim(shape, prim, ray, t_max) {
                    t_max = h.t;
                    best = Some(Hit { t: h.t, shape: si as u32, prim, u: h.u, v: h.v });
                }
            }
        }
        best
    }

    fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        ray.is_valid()
            && self
                .geometry
                .shapes
                .iter()
                .any(|s| (0..s.prim_count()).any(|p| intersect_prim(s, p, ray, t_max).is_some()))
    }

    fn name(&self) -> &'static str {
        "brute"
    }
}
